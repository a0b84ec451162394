// Every member of a struct is in its field list (shipbs/sim/parameter_fields.hpp and
// output_fields.hpp), so the Python classes and dicts built from the lists miss none. The
// members of an aggregate are counted the way aggregate initialisation does: the largest n
// for which T{x1, ..., xn} compiles with xi convertible to any type.
#include <doctest/doctest.h>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "shipbs/sim/output_fields.hpp"
#include "shipbs/sim/parameter_fields.hpp"

using namespace shipbs;

namespace {

template <class T>
struct is_initializer_list : std::false_type {};
template <class T>
struct is_initializer_list<std::initializer_list<T>> : std::true_type {};

// Converts to any member type (not to an initializer_list: a std::vector member would be ambiguous).
struct AnyMember {
    template <class T, class = std::enable_if_t<!is_initializer_list<T>::value>>
    operator T() const;  // never defined: used only in unevaluated contexts
};

template <class T, class Indices, class = void>
struct initializable : std::false_type {};
template <class T, std::size_t... I>
struct initializable<T, std::index_sequence<I...>, std::void_t<decltype(T{(void(I), AnyMember{})...})>>
    : std::true_type {};

template <class T, std::size_t N = 0>
constexpr std::size_t member_count() {
    if constexpr (N > 64 || !initializable<T, std::make_index_sequence<N + 1>>::value)
        return N;
    else
        return member_count<T, N + 1>();
}

template <class T>
std::size_t listed_count() {
    std::size_t n = 0;
    FieldsOf<T>::visit([&](const char*, auto, const char*) { ++n; });
    return n;
}

template <class T>
void check_every_member_listed(const std::string& name) {
    CAPTURE(name);
    static_assert(std::is_aggregate_v<T>, "members are counted by aggregate initialisation");
    CHECK(listed_count<T>() == member_count<T>());
}

struct ThreeMembers {
    double a = 0.0;
    Vec3 b{Vec3::Zero()};
    std::vector<Waypoint> c;
};

}  // namespace

TEST_CASE("the member count sees every member") {
    CHECK(member_count<ThreeMembers>() == 3);
    CHECK(member_count<Waypoint>() == 3);
}

#define SHIPBS_EVERY_MEMBER_LISTED(T) check_every_member_listed<T>(#T)

TEST_CASE("every member of an output struct is in its field list") {
    SHIPBS_EVERY_MEMBER_LISTED(SimulationSummary);
    SHIPBS_EVERY_MEMBER_LISTED(GuidanceCommand);
    SHIPBS_EVERY_MEMBER_LISTED(ErrorScores);
    SHIPBS_EVERY_MEMBER_LISTED(RunScores);
    SHIPBS_EVERY_MEMBER_LISTED(AllocationResult);
    SHIPBS_EVERY_MEMBER_LISTED(EstimatorOutput);
    SHIPBS_EVERY_MEMBER_LISTED(WaveModelScale);
}

TEST_CASE("every member of a parameter struct is in its field list") {
    SHIPBS_EVERY_MEMBER_LISTED(DampingEntry);
    SHIPBS_EVERY_MEMBER_LISTED(DampingCoefficients);
    SHIPBS_EVERY_MEMBER_LISTED(VesselParams);
    SHIPBS_EVERY_MEMBER_LISTED(DisturbanceObserverParams);
    SHIPBS_EVERY_MEMBER_LISTED(LevantDifferentiatorParams);
    SHIPBS_EVERY_MEMBER_LISTED(AdaptiveZoneParams);
    SHIPBS_EVERY_MEMBER_LISTED(ActuatorLimits);
    SHIPBS_EVERY_MEMBER_LISTED(SaturationAwareParams);
    SHIPBS_EVERY_MEMBER_LISTED(FilterCompensatorParams);
    SHIPBS_EVERY_MEMBER_LISTED(ControllerParams);
    SHIPBS_EVERY_MEMBER_LISTED(ReferenceModelParams);
    SHIPBS_EVERY_MEMBER_LISTED(WaypointTrajectoryParams);
    SHIPBS_EVERY_MEMBER_LISTED(LosGuidanceParams);
    SHIPBS_EVERY_MEMBER_LISTED(OceanCurrentParams);
    SHIPBS_EVERY_MEMBER_LISTED(WaveMotionParams);
    SHIPBS_EVERY_MEMBER_LISTED(WaveDriftParams);
    SHIPBS_EVERY_MEMBER_LISTED(EnvironmentParams);
    SHIPBS_EVERY_MEMBER_LISTED(DropoutParams);
    SHIPBS_EVERY_MEMBER_LISTED(SensorChannelParams);
    SHIPBS_EVERY_MEMBER_LISTED(SensorParams);
    SHIPBS_EVERY_MEMBER_LISTED(ExtendedKalmanFilterParams);
    SHIPBS_EVERY_MEMBER_LISTED(PassiveObserverParams);
    SHIPBS_EVERY_MEMBER_LISTED(EstimatorConfig);
    SHIPBS_EVERY_MEMBER_LISTED(SensingConfig);
    SHIPBS_EVERY_MEMBER_LISTED(CyberShip2ActuatorParams);
    SHIPBS_EVERY_MEMBER_LISTED(ActuatorSystemParams);
    SHIPBS_EVERY_MEMBER_LISTED(AllocationParams);
    SHIPBS_EVERY_MEMBER_LISTED(RunMetricsParams);
    SHIPBS_EVERY_MEMBER_LISTED(AutopilotConfig);
    SHIPBS_EVERY_MEMBER_LISTED(SimulationConfig);
}
