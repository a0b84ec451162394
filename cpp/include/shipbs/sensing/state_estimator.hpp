// What every state estimator shares (docs/sensing.md): from the sensor's samples and the
// command tau held over the last period, an estimate of the pose eta, the body velocity nu
// and the lumped disturbance d (body frame). Each estimator predicts with the known tau
// every control sample and corrects when a pose (or velocity) sample arrives.
#pragma once

#include <memory>
#include <type_traits>
#include <utility>

#include "shipbs/core/parameter_error.hpp"
#include "shipbs/core/types.hpp"
#include "shipbs/model/vessel_model.hpp"
#include "shipbs/sensing/estimators.hpp"
#include "shipbs/sensing/sensor.hpp"

namespace shipbs {

// The registered estimators (sensing/estimators.hpp).
enum class EstimatorKind : std::int32_t {
#define SHIPBS_ESTIMATOR_KIND(Kind, code, name, Params, member, Class) Kind = code,
    SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_KIND)
#undef SHIPBS_ESTIMATOR_KIND
};

inline constexpr EstimatorKind kEstimatorKinds[] = {
#define SHIPBS_ESTIMATOR_KIND(Kind, code, name, Params, member, Class) EstimatorKind::Kind,
    SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_KIND)
#undef SHIPBS_ESTIMATOR_KIND
};

const char* to_string(EstimatorKind kind) noexcept;

// A registered estimator's parameter check (sensing/estimators.hpp: check(params) or
// check(params, model)), called with the model if it takes one: the autopilot's config check
// and the contract test's.
namespace detail {
template <class Params, class = void>
struct ChecksWithModel : std::false_type {};
template <class Params>
struct ChecksWithModel<Params,
                       std::void_t<decltype(check(std::declval<const Params&>(), std::declval<const VesselModel&>()))>>
    : std::true_type {};
}  // namespace detail

template <class Params>
ParameterCheck check_estimator_params(const Params& p, const VesselModel& model) {
    if constexpr (detail::ChecksWithModel<Params>::value) {
        return check(p, model);
    } else {
        return check(p);
    }
}

struct EstimatorOutput {
    Vec3 eta_hat{Vec3::Zero()};
    Vec3 nu_hat{Vec3::Zero()};
    Vec3 d_hat{Vec3::Zero()};  // the estimator's own disturbance (bias) estimate, body frame
    bool corrected = false;    // a measurement was used in this sample
    Status status = Status::Ok;
};

class StateEstimator {
public:
    virtual ~StateEstimator() = default;
    virtual EstimatorKind kind() const noexcept = 0;

    // The next step() initializes from its measurement (eta_hat = the pose, nu_hat = the
    // velocity sample or 0, d_hat = 0); until a pose arrives it reports EstimatorNoPose.
    void reset() noexcept;

    // One control sample: predict over h (time since the previous step; ignored on the
    // first after reset) with tau_held, the command applied over that period, then correct
    // with the samples in m. Never throws, never allocates; a sample that fails changes no
    // state (InvalidTimeStep, NonFiniteInput; EstimatorNonFinite when the update would not be
    // finite). The time of a dropped sample is added to the next good one. A warning
    // (EstimatorInconsistent: the EKF's innovation beyond its NIS bound) updates the estimate.
    Status step(const Measurement& m, const Vec3& tau_held, double h, EstimatorOutput& out) noexcept;

    const EstimatorOutput& last() const noexcept { return last_; }
    const VesselModel& model() const noexcept { return model_; }

protected:
    explicit StateEstimator(const VesselModel& model) : model_(model) {}
    // Implementations stage into their own copies and commit only when finite.
    virtual void initialize(const Measurement& m) noexcept = 0;
    // Predict over h with tau, correct with m (`since_correction`: time since the last
    // correction). Returns EstimatorNonFinite, changing nothing, when the result would be
    // non-finite; Ok or a warning (EstimatorInconsistent) otherwise.
    virtual Status update(const Measurement& m, const Vec3& tau, double h, double since_correction) noexcept = 0;
    virtual void write(EstimatorOutput& out) const noexcept = 0;

    VesselModel model_;

private:
    EstimatorOutput last_{};
    double pending_dt_ = 0.0;
    double since_correction_ = 0.0;
    bool initialized_ = false;
    bool first_ = true;
};

}  // namespace shipbs
