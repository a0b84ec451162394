// The real-time contract, one test over every component (docs/architecture.md, "slots"):
// step() is noexcept and allocates nothing; a non-finite input gives an error status and
// changes no state; reset() restores the component bit for bit; a copy and a moved-to object
// go on exactly as the original; and the parameter check names the field of every NaN.
//
// A component enters by one Slot below (how to build it, a good and a bad input, its reset
// and a digest of its output) and one line in the SLOTS list at the end. It is built into the
// allocation test's executable, whose operator new is counted.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <shipbs/shipbs.hpp>

#include "allocation_counter.hpp"

using namespace shipbs;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kSamples = 400;  // per reference run
constexpr double kH = 1e-3;    // control period

const VesselModel& model() {
    static const VesselModel m(cybership2());
    return m;
}

// Measurements near the paper reference, as a component sees them in the loop.
ControlInput control_input(int k) {
    static const PaperReference reference;
    const double t = k * kH;
    ControlInput in;
    in.reference = reference.at(t);
    in.eta = in.reference.eta + Vec3(0.3 * std::exp(-t), -0.2 * std::exp(-t), 0.1 * std::cos(t));
    in.nu = rotation(in.eta[2]).transpose() * in.reference.eta_dot + Vec3(0.05 * std::sin(3 * t), 0.02, -0.01 * t);
    return in;
}

template <std::size_t N>
using Digest = std::array<double, N>;

template <class... V>
auto digest_of(const V&... v) {
    Digest<(sizeof(V) + ...) / sizeof(double)> d{};
    std::size_t i = 0;
    ((std::memcpy(d.data() + i, &v, sizeof(V)), i += sizeof(V) / sizeof(double)), ...);
    return d;
}

template <class D>
bool same_bits(const D& a, const D& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// ---- the slots: one per component --------------------------------------------------------
// Each gives: Component, Output, name(), make(), reset(c), step(c, k, out, h) with the k-th good
// input, step_bad(c, k, out) with a non-finite one, and digest(c, out): what a user reads after
// a step. kCountsRejectedTime: a rejected sample's period is added to the next good one (the
// controller and the estimators integrate over the time they could not use).

// Every registered law (control/laws.hpp), built by its make_law and copied as its class.
template <ControllerKind Kind, class Law>
struct ControllerSlot {
    using Component = Law;
    using Output = ControllerOutput;
    static constexpr bool kCountsRejectedTime = true;
    static const char* name() { return to_string(Kind); }
    static Component make() {
        const std::unique_ptr<Controller> made = make_law<Kind>(model(), ControllerParams{});
        REQUIRE(made->kind() == Kind);
        return dynamic_cast<const Law&>(*made);
    }
    static void reset(Component& c) noexcept { c.reset(); }
    static Status step(Component& c, int k, Output& out, double h = kH) noexcept {
        return c.step(control_input(k), h, out);
    }
    static Status step_bad(Component& c, int k, Output& out) noexcept {
        ControlInput in = control_input(k);
        in.nu[1] = kNaN;
        return c.step(in, kH, out);
    }
    static auto digest(const Component&, const Output& o) {
        return digest_of(o.tau, o.tau_demand, o.beta, o.beta_dot, o.xi1, o.xi2, o.d_hat);
    }
};

struct ObserverSlot {
    using Component = FiniteTimeDisturbanceObserver;
    struct Output {};
    static const char* name() { return "FiniteTimeDisturbanceObserver"; }
    static Component make() { return Component(model()); }
    static void reset(Component& c) noexcept { c.reset(control_input(0).nu); }
    static Vec3 tau(int k) noexcept { return Vec3(10 * std::sin(0.01 * k), 5.0, -2 * std::cos(0.02 * k)); }
    static Status step(Component& c, int k, Output&, double h = kH) noexcept {
        return c.step(control_input(k).nu, tau(k), h);
    }
    static Status step_bad(Component& c, int k, Output&) noexcept {
        return c.step(control_input(k).nu, Vec3(0, kNaN, 0), kH);
    }
    static auto digest(const Component& c, const Output&) { return digest_of(c.d_hat(), c.momentum_estimate()); }
};

template <CommandFilterKind Kind>
struct FilterSlot {
    using Component = LevantDifferentiator;
    using Output = FilterOutput;
    static const char* name() {
        switch (Kind) {
            case CommandFilterKind::Levant: return "levant";
            case CommandFilterKind::SecondOrder: return "second_order";
            case CommandFilterKind::Filtering: return "filtering";
            case CommandFilterKind::Linear: return "linear";
        }
        return "?";
    }
    static Component make() {
        LevantDifferentiatorParams p;
        p.kind = Kind;
        return Component(p);
    }
    static Vec3 alpha(int k) noexcept { return Vec3(std::sin(0.002 * k), 0.3 * std::cos(0.003 * k), 0.01 * k * kH); }
    static void reset(Component& c) noexcept { c.reset(alpha(0)); }
    static Status step(Component& c, int k, Output& out, double h = kH) noexcept { return c.step(alpha(k), h, out); }
    static Status step_bad(Component& c, int, Output& out) noexcept { return c.step(Vec3(kNaN, 0, 0), kH, out); }
    static auto digest(const Component&, const Output& o) { return digest_of(o.beta, o.beta_dot); }
};

struct CompensatorSlot {
    using Component = FilterErrorCompensator;
    struct Output {};
    static const char* name() { return "FilterErrorCompensator"; }
    static Component make() { return Component(model()); }
    static void reset(Component& c) noexcept { c.reset(); }
    static Vec3 error(int k) noexcept { return Vec3(0.01 * std::sin(0.01 * k), -0.02, 0.005 * std::cos(0.02 * k)); }
    static Status step(Component& c, int k, Output&, double h = kH) noexcept {
        return c.step(rotation(0.001 * k), error(k), h);
    }
    static Status step_bad(Component& c, int k, Output&) noexcept {
        return c.step(rotation(0.001 * k), Vec3(0, 0, kNaN), kH);
    }
    static auto digest(const Component& c, const Output&) { return digest_of(c.xi1(), c.xi2()); }
};

struct ReferenceModelSlot {
    using Component = ThirdOrderReferenceModel;
    struct Output {};
    static const char* name() { return "ThirdOrderReferenceModel"; }
    static Component make() {
        ReferenceModelParams p;
        p.max_velocity = Vec3(0.3, 0.3, 0.2);  // a limit active in the run
        return Component(p, kH);
    }
    static void reset(Component& c) noexcept { c.reset(Vec3(0.1, -0.2, 0.3)); }
    static Vec3 setpoint(int k) noexcept { return k < 200 ? Vec3(2, 1, 0.5) : Vec3(-1, 3, -0.5); }
    static Status step(Component& c, int k, Output&, double h = kH) noexcept {
        (void)h;  // its period is fixed at construction
        return c.step(setpoint(k));
    }
    static Status step_bad(Component& c, int, Output&) noexcept { return c.step(Vec3(kNaN, 0, 0)); }
    static auto digest(const Component& c, const Output&) {
        return digest_of(c.output().eta, c.output().eta_dot, c.output().eta_ddot);
    }
};

template <LosMethod Method>
struct GuidanceSlot {
    using Component = LosGuidance;
    using Output = GuidanceCommand;
    static const char* name() { return Method == LosMethod::Los ? "LOS" : Method == LosMethod::Ilos ? "ILOS" : "ALOS"; }
    static Component make() {
        LosGuidanceParams p;
        p.method = Method;
        p.waypoints = {{0, 0, 0.2}, {2, 0, 0.2}, {2, 2, 0.2}, {0, 2, 0.2}};
        return Component(p);
    }
    static void reset(Component& c) noexcept { c.reset(); }
    static Status step(Component& c, int k, Output& out, double h = kH) noexcept {
        return c.step(0.006 * k, 0.3 * std::sin(0.004 * k), h, out);
    }
    static Status step_bad(Component& c, int, Output& out) noexcept { return c.step(kNaN, 0.0, kH, out); }
    static auto digest(const Component&, const Output& o) {
        return digest_of(o.heading, o.speed, o.cross_track, o.along_track, static_cast<double>(o.leg));
    }
};

// The actuator loop with each registered allocator (actuation/allocators.hpp).
template <AllocatorKind Kind>
struct ActuatorSlot {
    using Component = ActuatorSystem;
    using Output = ActuatorSystemOutput;
    static const char* name() {
        static const std::string n = std::string("ActuatorSystem/") + to_string(Kind);
        return n.c_str();
    }
    static ActuatorSystemParams params() {
        ActuatorSystemParams p;
        p.allocator = Kind;
        return p;
    }
    static Component make() { return Component(params()); }
    static void reset(Component& c) noexcept { c.reset(); }
    static Vec3 tau(int k) noexcept { return Vec3(2 * std::sin(0.01 * k), 0.5, -0.3 * std::cos(0.02 * k)); }
    static Status step(Component& c, int k, Output& out, double h = kH) noexcept {
        return c.step(tau(k), Vec3(0.1, 0.0, 0.01), h, out);
    }
    static Status step_bad(Component& c, int k, Output& out) noexcept {
        return c.step(tau(k), Vec3(kNaN, 0, 0), kH, out);
    }
    static auto digest(const Component& c, const Output& o) { return digest_of(c.command(), o.tau); }
};

// Every registered allocator as its class, on a fixed box that the demands leave now and then.
template <AllocatorKind Kind, class Class>
struct AllocatorSlot {
    using Component = Class;
    using Output = AllocationResult;
    static_assert(noexcept(std::declval<const Class&>().allocate(std::declval<const Vec3&>(),
                                                                 std::declval<const Vec5&>(),
                                                                 std::declval<const Vec5&>(),
                                                                 std::declval<AllocationResult&>(), nullptr)),
                  "an allocator's allocate is noexcept");
    static const char* name() { return to_string(Kind); }
    static Component make() { return Component(allocation_params(CyberShip2Actuators())); }
    static void reset(Component&) noexcept {}
    static Vec5 bound() noexcept { return Vec5(2.0, 2.0, 1.0, 1.0, 1.5); }
    static Status step(Component& c, int k, Output& out, double = kH) noexcept {
        return c.allocate(ActuatorSlot<Kind>::tau(k) * (1.0 + 2.0 * std::sin(0.005 * k)), -bound(), bound(), out);
    }
    static Status step_bad(Component& c, int k, Output& out) noexcept {
        return c.allocate(Vec3(kNaN, 0.0, 0.1 * k), -bound(), bound(), out);
    }
    static auto digest(const Component&, const Output& o) {
        return digest_of(o.f, o.tau, static_cast<double>(o.status), static_cast<double>(o.iterations));
    }
};

// The simulated plant (sim/simulated_plant.hpp) in a sea with everything on: sensor noise and
// dropouts, a current, waves, wave drift; a step is one measure() and one advance(tau). A bad
// step offers a NaN wrench to advance(): refused, the sample is then taken as if it had not been.
struct PlantSlot {
    using Component = SimulatedPlant;
    using Output = Measurement;
    static const char* name() { return "SimulatedPlant"; }
    static Component make() {
        static const PaperDisturbance disturbance;
        SimulationConfig c;
        c.dt = kH;
        c.seed = 7;
        c.sensing.enabled = true;
        c.sensing.sensor.pose.rate = 50.0;
        c.sensing.sensor.pose.noise_std = Vec3::Constant(1e-3);
        c.sensing.sensor.pose.dropout.rate = 2.0;
        c.sensing.sensor.velocity.enabled = true;
        c.sensing.sensor.velocity.noise_std = Vec3::Constant(1e-3);
        c.environment.current.speed = 0.05;
        c.environment.waves.significant_height = 2.0;
        c.environment.velocity_through_water = true;
        c.environment.wave_drift.mean = Vec3(0.3, 0.2, 0.0);
        c.environment.wave_drift.std = Vec3(0.1, 0.1, 0.02);
        c.environment.wave_drift.duration = 10.0;
        return Component(model(), disturbance, c);
    }
    static void reset(Component& c) noexcept { c.reset(VesselState{Vec3(-0.5, 0.6, 0.8), Vec3(0.1, 0.0, 0.0)}); }
    static Vec3 tau(int k) noexcept { return Vec3(2 * std::sin(0.01 * k), 0.5, -0.3 * std::cos(0.02 * k)); }
    static Status step(Component& c, int k, Output& out, double = kH) noexcept {
        const Status measured = c.measure(out);
        const Status advanced = c.advance(tau(k));
        return advanced == Status::Ok ? measured : advanced;
    }
    static Status step_bad(Component& c, int, Output&) noexcept { return c.advance(Vec3(kNaN, 0, 0)); }
    static auto digest(const Component& c, const Output& m) {
        return digest_of(c.state().eta, c.state().nu, m.has_pose ? m.eta : Vec3::Zero(),
                         m.has_velocity ? m.nu : Vec3::Zero(), c.disturbance_at(c.time()));
    }
};

// The StateEstimator subclass of each registered estimator (sensing/estimators.hpp).
template <EstimatorKind Kind>
struct EstimatorClass;
#define SHIPBS_ESTIMATOR_CLASS(Kind, code, name, Params, member, Class) \
    template <>                                                         \
    struct EstimatorClass<EstimatorKind::Kind> {                        \
        using type = Class;                                             \
    };
SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_CLASS)
#undef SHIPBS_ESTIMATOR_CLASS

template <EstimatorKind Kind>
struct EstimatorSlot {
    using Component = typename EstimatorClass<Kind>::type;
    using Output = EstimatorOutput;
    static constexpr bool kCountsRejectedTime = true;
    static const char* name() { return to_string(Kind); }
    static Component make() { return Component(model()); }
    static void reset(Component& c) noexcept { c.reset(); }
    static Measurement measurement(int k) noexcept {
        Measurement m;
        m.eta = control_input(k).eta;
        m.has_pose = k % 20 == 0;  // 50 Hz pose, 1 kHz control
        return m;
    }
    static Status step(Component& c, int k, Output& out, double h = kH) noexcept {
        return c.step(measurement(k), ObserverSlot::tau(k), h, out);
    }
    static Status step_bad(Component& c, int k, Output& out) noexcept {
        Measurement m = measurement(k);
        m.has_pose = true;
        m.eta[2] = kNaN;
        return c.step(m, ObserverSlot::tau(k), kH, out);
    }
    static auto digest(const Component&, const Output& o) { return digest_of(o.eta_hat, o.nu_hat, o.d_hat); }
};

// The sensor with every registered channel on (sensing/sensor_channels.hpp): the first at every
// sample, the others at 50 Hz, each with noise, bias, delay and random dropouts, so that every
// draw of the two streams is in the digest.
struct SensorSlot {
    using Component = Sensor;
    using Output = Measurement;
    static const char* name() { return "Sensor"; }
    static Component make() {
        SensorParams p;
        p.seed = 7;
        int channel = 0;
        FieldsOf<SensorParams>::visit([&](const char*, auto member, const char*) {
            if constexpr (std::is_same_v<std::decay_t<decltype(p.*member)>, SensorChannelParams>) {
                SensorChannelParams& c = p.*member;
                c.enabled = true;
                c.rate = channel++ == 0 ? 0.0 : 50.0;
                c.noise_std = Vec3(1e-3, 2e-3, 3e-3);
                c.bias = Vec3(0.01, 0.0, -0.02);
                c.delay = 3;
                c.dropout.rate = 20.0;
                c.dropout.duration = 0.01;
            }
        });
        return Component(p, kH);
    }
    static void reset(Component& c) noexcept { c.reset(); }
    static VesselState state(int k) noexcept {
        const ControlInput in = control_input(k);
        return VesselState{in.eta + Vec3(0, 0, 4.0), in.nu};  // psi beyond pi: the wrap acts
    }
    static Status step(Component& c, int k, Output& out, double h = kH) noexcept {
        (void)h;  // its period is fixed at construction
        return c.sample(static_cast<std::size_t>(k), state(k), out);
    }
    static Status step_bad(Component& c, int k, Output& out) noexcept {
        VesselState x = state(k);
        x.nu[2] = kNaN;
        return c.sample(static_cast<std::size_t>(k), x, out);
    }
    // A channel's value is read only with its flag (between samples it is whatever it was).
    static auto digest(const Component&, const Output& o) {
        return digest_of(
#define SHIPBS_SENSOR_CHANNEL_DIGEST(member, value, measured, on, wrapped, dropped, doc, unit) \
    o.has_##member ? o.value : Vec3(Vec3::Zero()), static_cast<double>(o.has_##member),
            SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_DIGEST)
#undef SHIPBS_SENSOR_CHANNEL_DIGEST
                0.0);
    }
};

// ---- the contract -------------------------------------------------------------------------

template <class Slot, class = void>
struct counts_rejected_time : std::false_type {};
template <class Slot>
struct counts_rejected_time<Slot, std::void_t<decltype(Slot::kCountsRejectedTime)>> : std::true_type {};

constexpr bool faulted_sample(int k) { return k % 37 == 5; }

// The digests of a clean run. `as_faulted`: the run that the faulted one must equal, in which
// a component that counts rejected time takes the good sample after a rejected one over 2 h.
template <class Slot>
auto reference_run(bool as_faulted = false) {
    typename Slot::Component c = Slot::make();
    typename Slot::Output out{};
    Slot::reset(c);
    std::vector<decltype(Slot::digest(c, out))> digests;
    for (int k = 0; k < kSamples; ++k) {
        const bool longer = as_faulted && counts_rejected_time<Slot>::value && faulted_sample(k);
        Slot::step(c, k, out, longer ? 2 * kH : kH);
        digests.push_back(Slot::digest(c, out));
    }
    return digests;
}

// Steps `c` through samples [k0, kSamples) and compares each digest with the reference run.
template <class Slot, class Digests>
bool goes_on_as(typename Slot::Component& c, int k0, const Digests& expected) {
    typename Slot::Output out{};
    bool same = true;
    for (int k = k0; k < kSamples; ++k) {
        Slot::step(c, k, out);
        same = same && same_bits(Slot::digest(c, out), expected[static_cast<std::size_t>(k)]);
    }
    return same;
}

template <class Slot>
void check_contract() {
    using C = typename Slot::Component;
    using Out = typename Slot::Output;
    CAPTURE(std::string(Slot::name()));
    static_assert(noexcept(Slot::step(std::declval<C&>(), 0, std::declval<Out&>(), kH)));
    const auto expected = reference_run<Slot>();

    // reset() after use restores the component: it then runs as a new one, bit for bit.
    C used = Slot::make();
    Slot::reset(used);
    Out out{};
    for (int k = 0; k < kSamples; k += 3) Slot::step(used, k, out);
    Slot::reset(used);
    CHECK(goes_on_as<Slot>(used, 0, expected));

    // A non-finite input is an error status and changes nothing but the time it took: the run
    // goes on as if the bad sample had not been offered. Some samples are offered with a NaN
    // first.
    const auto expected_faulted = reference_run<Slot>(true);
    C faulted = Slot::make();
    Slot::reset(faulted);
    bool statuses = true, same = true;
    for (int k = 0; k < kSamples; ++k) {
        if (faulted_sample(k)) statuses = statuses && is_error(Slot::step_bad(faulted, k, out));
        Slot::step(faulted, k, out);
        same = same && same_bits(Slot::digest(faulted, out), expected_faulted[static_cast<std::size_t>(k)]);
    }
    CHECK(statuses);
    CHECK(same);

    // A copy and a moved-to object go on as the original.
    C original = Slot::make();
    Slot::reset(original);
    for (int k = 0; k < kSamples / 2; ++k) Slot::step(original, k, out);
    C copy = original;
    C moved = std::move(C(original));
    CHECK(goes_on_as<Slot>(copy, kSamples / 2, expected));
    CHECK(goes_on_as<Slot>(moved, kSamples / 2, expected));
    CHECK(goes_on_as<Slot>(original, kSamples / 2, expected));

    // No allocation in step(), good samples or bad.
    C fresh = Slot::make();
    Slot::reset(fresh);
    const long before = allocations_so_far();
    for (int k = 0; k < kSamples; ++k) {
        Slot::step(fresh, k, out);
        if (k % 50 == 7) Slot::step_bad(fresh, k, out);
    }
    CHECK(allocations_so_far() - before == 0);
}

template <class T, class = void>
struct is_fixed_size_matrix : std::false_type {};
template <class T>
struct is_fixed_size_matrix<T, std::enable_if_t<std::is_base_of_v<Eigen::MatrixBase<T>, T>>>
    : std::bool_constant<(T::SizeAtCompileTime > 0)> {};

// Every NaN field of a parameter struct (its FieldsOf list, scalars and fixed-size vectors)
// is refused by its check, which names the field.
template <class Params, class Check>
void check_every_nan_is_named(const char* struct_name, Check check_fn) {
    CAPTURE(std::string(struct_name));
    REQUIRE(check_fn(Params{}).ok());
    int fields = 0;
    FieldsOf<Params>::visit([&](const char* field, auto member, const char*) {
        using T = std::decay_t<decltype(Params{}.*member)>;
        Params p;
        if constexpr (std::is_same_v<T, double>) {
            p.*member = kNaN;
        } else if constexpr (is_fixed_size_matrix<T>::value) {
            (p.*member)(T::SizeAtCompileTime - 1) = kNaN;
        } else {
            return;  // enums, booleans, nested structs (they have their own list), sequences
        }
        ++fields;
        const ParameterCheck c = check_fn(p);
        CAPTURE(std::string(field));
        CHECK_FALSE(c.ok());
        CHECK(c.parameter.find(field) != std::string::npos);
    });
    CHECK(fields > 0);
}

}  // namespace

TEST_CASE("the real-time contract holds for every component") {
#define SHIPBS_LAW_CONTRACT(kind, code, name, command_filter, Class) \
    check_contract<ControllerSlot<ControllerKind::kind, Class>>();
    SHIPBS_CONTROL_LAWS(SHIPBS_LAW_CONTRACT)
#undef SHIPBS_LAW_CONTRACT
    check_contract<ObserverSlot>();
    check_contract<FilterSlot<CommandFilterKind::Levant>>();
    check_contract<FilterSlot<CommandFilterKind::SecondOrder>>();
    check_contract<FilterSlot<CommandFilterKind::Filtering>>();
    check_contract<FilterSlot<CommandFilterKind::Linear>>();
    check_contract<CompensatorSlot>();
    check_contract<ReferenceModelSlot>();
    check_contract<GuidanceSlot<LosMethod::Los>>();
    check_contract<GuidanceSlot<LosMethod::Ilos>>();
    check_contract<GuidanceSlot<LosMethod::Alos>>();
#define SHIPBS_ALLOCATOR_CONTRACT(Kind, code, name, Class)       \
    check_contract<AllocatorSlot<AllocatorKind::Kind, Class>>(); \
    check_contract<ActuatorSlot<AllocatorKind::Kind>>();
    SHIPBS_ALLOCATORS(SHIPBS_ALLOCATOR_CONTRACT)
#undef SHIPBS_ALLOCATOR_CONTRACT
    check_contract<PlantSlot>();
#define SHIPBS_ESTIMATOR_CONTRACT(Kind, code, name, Params, member, Class) \
    check_contract<EstimatorSlot<EstimatorKind::Kind>>();
    SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_CONTRACT)
#undef SHIPBS_ESTIMATOR_CONTRACT
    check_contract<SensorSlot>();
}

TEST_CASE("every parameter check names the field of a NaN") {
    check_every_nan_is_named<DisturbanceObserverParams>("DisturbanceObserverParams",
                                                        [](const auto& p) { return check(p); });
    check_every_nan_is_named<LevantDifferentiatorParams>("LevantDifferentiatorParams",
                                                         [](const auto& p) { return check(p); });
    check_every_nan_is_named<FilterCompensatorParams>("FilterCompensatorParams",
                                                      [](const auto& p) { return check(p); });
    check_every_nan_is_named<ActuatorLimits>("ActuatorLimits", [](const auto& p) { return check(p); });
    check_every_nan_is_named<SaturationAwareParams>("SaturationAwareParams", [](const auto& p) { return check(p); });
    check_every_nan_is_named<AdaptiveZoneParams>("AdaptiveZoneParams", [](const auto& p) { return check(p); });
    check_every_nan_is_named<ControllerParams>("ControllerParams", [](const auto& p) { return check(p); });
    check_every_nan_is_named<ReferenceModelParams>("ReferenceModelParams", [](const auto& p) { return check(p, kH); });
    check_every_nan_is_named<OceanCurrentParams>("OceanCurrentParams", [](const auto& p) { return check(p); });
    check_every_nan_is_named<WaveMotionParams>("WaveMotionParams", [](const auto& p) { return check(p); });
    check_every_nan_is_named<WaveDriftParams>("WaveDriftParams", [](const auto& p) { return check(p); });
#define SHIPBS_SENSOR_CHANNEL_NAN(member, value, measured, on, wrapped, dropped, doc, unit)     \
    check_every_nan_is_named<SensorChannelParams>("SensorParams::" #member, [](const auto& p) { \
        SensorParams s;                                                                         \
        s.member = p;                                                                           \
        const ParameterCheck c = check(s, kH);                                                  \
        CHECK((c.ok() || c.parameter.rfind(#member ".", 0) == 0));                              \
        return c;                                                                               \
    });
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_NAN)
#undef SHIPBS_SENSOR_CHANNEL_NAN
#define SHIPBS_ESTIMATOR_NAN_NAMED(Kind, code, name, Params, member, Class) \
    check_every_nan_is_named<Params>(#Params, [](const auto& p) { return check_estimator_params(p, model()); });
    SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_NAN_NAMED)
#undef SHIPBS_ESTIMATOR_NAN_NAMED
    check_every_nan_is_named<CyberShip2ActuatorParams>("CyberShip2ActuatorParams",
                                                       [](const auto& p) { return check(p); });
    check_every_nan_is_named<SimulationConfig>("SimulationConfig", [](const auto& p) { return check(p); });
#define SHIPBS_ALLOCATOR_PARAMS_NAMED(Kind, code, name, Class)                        \
    check_every_nan_is_named<ActuatorSystemParams>(name, [](ActuatorSystemParams p) { \
        p.allocator = AllocatorKind::Kind;                                            \
        return check(p);                                                              \
    });
    SHIPBS_ALLOCATORS(SHIPBS_ALLOCATOR_PARAMS_NAMED)
#undef SHIPBS_ALLOCATOR_PARAMS_NAMED
}

// The onboard object, composed of the components above (guidance, every registered estimator or
// none, the law, the actuators), keeps their contract where it applies to it: step() is
// noexcept and allocates nothing, reset() restores it bit for bit, a moved-to autopilot goes on
// as the original, and a non-finite sample is an error status that holds tau and leaves the
// estimate as it was. It is not copied (it owns its law and estimator; the guidance it follows
// is the caller's), so that part of the contract is not its.
TEST_CASE(
    "the Autopilot keeps the contract: noexcept, no allocation, reset bit for bit, move, a bad sample holds tau") {
    static_assert(noexcept(std::declval<Autopilot&>().step(
        0.0, std::declval<const Measurement&>(), std::declval<AutopilotOutput&>(), std::declval<const Vec3&>())));
    static_assert(!std::is_copy_constructible_v<Autopilot> && std::is_move_constructible_v<Autopilot>);
    LosGuidanceParams g;
    g.waypoints = {{0, 0, 0.15}, {3, 0, 0.15}, {3, 3, 0.15}};
    PathFollowingReference path(g, ReferenceModelParams{}, kH);
    std::vector<std::pair<bool, EstimatorKind>> estimators{{false, EstimatorKind{}}};
    for (EstimatorKind kind : kEstimatorKinds) estimators.emplace_back(true, kind);
    for (const auto& [use_estimator, kind] : estimators) {
        CAPTURE(std::string(use_estimator ? to_string(kind) : "none"));
        AutopilotConfig config;
        config.use_estimator = use_estimator;
        config.estimator.kind = kind;
        config.use_actuators = true;
        config.controller.limits.magnitude = Vec3(8.0, 3.0, 2.0);
        config.guidance = &path;
        Autopilot autopilot(model(), config);
        auto measurement = [&](int k) {
            Measurement m;
            m.eta = control_input(k).eta - control_input(0).eta;
            m.nu = control_input(k).nu;
            m.has_pose = !use_estimator || k % 20 == 0;
            m.has_velocity = !use_estimator;
            return m;
        };
        // Runs samples [k0, kSamples): the digests, and the allocations the step()s made.
        auto run_on = [&](Autopilot& a, int k0, auto&& before_step) {
            std::vector<Digest<20>> digests;
            digests.reserve(kSamples);
            AutopilotOutput out;
            const long before = allocations_so_far();
            for (int k = k0; k < kSamples; ++k) {
                before_step(k, out);
                a.step(k * kH, measurement(k), out);
                digests.push_back(digest_of(out.control.tau, out.estimate.eta_hat, out.estimate.nu_hat,
                                            out.reference.eta, out.command, Vec3(out.tau_delivered)));
            }
            return std::make_pair(digests, allocations_so_far() - before);
        };
        auto run = [&](auto&& before_step) { return run_on(autopilot, 0, before_step); };
        auto nothing = [](int, AutopilotOutput&) {};
        autopilot.reset(Vec3::Zero());
        const auto expected = run(nothing).first;

        // reset() after use: the same run again, bit for bit.
        autopilot.reset(Vec3::Zero());
        const auto [again, allocations] = run(nothing);
        CHECK(allocations == 0);
        bool same = true;
        for (std::size_t i = 0; i < expected.size(); ++i) same = same && same_bits(expected[i], again[i]);
        CHECK(same);

        // Moved halfway through a run, the new autopilot goes on as the original would have.
        autopilot.reset(Vec3::Zero());
        AutopilotOutput half;
        for (int k = 0; k < kSamples / 2; ++k) autopilot.step(k * kH, measurement(k), half);
        Autopilot moved(std::move(autopilot));
        const auto rest = run_on(moved, kSamples / 2, nothing).first;
        bool same_moved = true;
        for (std::size_t i = 0; i < rest.size(); ++i)
            same_moved = same_moved && same_bits(rest[i], expected[i + kSamples / 2]);
        CHECK(same_moved);
        Autopilot& ap = moved;

        // A NaN pose is an error: tau is held and the estimate is what it was.
        ap.reset(Vec3::Zero());
        bool statuses = true, held = true;
        const long faulted_allocations = run_on(ap, 0, [&](int k, AutopilotOutput& out) {
                                             if (k == 0 || !faulted_sample(k)) return;
                                             const Vec3 tau = out.control.tau;
                                             const EstimatorOutput estimate = ap.estimator() ? ap.estimator()->last()
                                                                                             : EstimatorOutput{};
                                             Measurement bad = measurement(k);
                                             bad.has_pose = true;
                                             bad.eta[1] = kNaN;
                                             statuses = statuses && is_error(ap.step(k * kH, bad, out));
                                             held = held && same_bits(digest_of(out.control.tau), digest_of(tau));
                                             if (ap.estimator())
                                                 held = held && same_bits(digest_of(ap.estimator()->last().eta_hat,
                                                                                    ap.estimator()->last().nu_hat),
                                                                          digest_of(estimate.eta_hat, estimate.nu_hat));
                                         }).second;
        CHECK(faulted_allocations == 0);
        CHECK(statuses);
        CHECK(held);
    }
}
