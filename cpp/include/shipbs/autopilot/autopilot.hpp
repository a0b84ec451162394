// The onboard autopilot (docs/cpp.md, docs/architecture.md): one object an onboard program
// holds, built once from one checked AutopilotConfig. Each control period, step() takes the
// sensor samples that arrived and runs the one sample pipeline
//   state estimator (none, EKF, passive observer) -> reference or guidance -> law (limits,
//   command filter) -> allocation onto CyberShip II's actuators,
// returning the actuator commands beside tau and a Status. The closed-loop simulator runs
// exactly this object against the plant: there is no other sample path.
//
// Without an estimator the law gets the samples themselves (a missing one holds tau, as a
// dropped measurement does). With one, the estimator predicts over the last period with the
// command the law held (or what the actuators delivered), corrects with the samples, and the
// law runs on (eta_hat, nu_hat): its FTDO then observes M nu_hat (docs/sensing.md).
#pragma once

#include <memory>

#include "shipbs/actuation/actuator_system.hpp"
#include "shipbs/control/controller.hpp"
#include "shipbs/guidance/feedback_reference.hpp"
#include "shipbs/sensing/kalman_filter.hpp"  // the registered estimators' headers (sensing/estimators.hpp)
#include "shipbs/sensing/passive_observer.hpp"
#include "shipbs/sensing/state_estimator.hpp"

namespace shipbs {

// Which estimator an autopilot runs, with each kind's parameters (one member per registered
// estimator, sensing/estimators.hpp).
struct EstimatorConfig {
    EstimatorKind kind = EstimatorKind::ExtendedKalmanFilter;
#define SHIPBS_ESTIMATOR_MEMBER(Kind, code, name, Params, member, Class) Params member{};
    SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_MEMBER)
#undef SHIPBS_ESTIMATOR_MEMBER
};

// Checked factory. Throws InvalidParameter.
std::unique_ptr<StateEstimator> make_estimator(const EstimatorConfig& config, const VesselModel& model);

struct AutopilotConfig {
    double dt = 1e-3;  // control period h [s]: step() is called once per period
    ControllerKind law = ControllerKind::Nonsingular;
    ControllerParams controller{};  // gains, limits and command filter (S-10), saturation-aware filter
    bool use_estimator = false;     // false: the law gets the samples (pose and velocity every period)
    EstimatorConfig estimator{};
    bool use_actuators = false;  // allocate tau onto CyberShip II's actuators (SPEC §12)
    ActuatorSystemParams actuators{};
    // What to track: a trajectory, or a reference that needs the estimated pose each sample
    // (LOS/ILOS/ALOS path following, set-points through the reference model). Exactly one;
    // not owned: it must outlive the autopilot.
    const Reference* reference = nullptr;
    FeedbackReference* guidance = nullptr;
};

// The fields of the config itself (dt, the reference, the actuators, the estimator on `model`);
// the law's parameters are checked when the law is built.
ParameterCheck check(const AutopilotConfig& c, const VesselModel& model);

struct AutopilotOutput {
    EstimatorOutput estimate{};  // what the law used: (eta_hat, nu_hat), or the samples themselves
    ReferenceSample reference{};
    ControllerOutput control{};  // tau (after limits) and the law's internals
    // [n1, n2, delta1, delta2, n3]: propeller speeds [rev/s], rudder angles [rad], tunnel
    // thruster [rev/s] (SPEC §12); zero without actuators.
    ActuatorCommand command{ActuatorCommand::Zero()};
    Vec3 tau_delivered{Vec3::Zero()};  // what `command` delivers at nu_hat (tau without actuators)
    Status status = Status::Ok;
};

// What one sample reports from the estimator's and the law's statuses: an error beats a warning
// beats Ok (the estimator's error first: the law's error is then its consequence); between two
// warnings the estimator's, because EstimatorInconsistent says that what the law acted on is
// suspect, which a Saturated from the law would otherwise hide for as long as tau is limited.
constexpr Status sample_status(Status estimator, Status law) noexcept {
    if (is_error(estimator)) return estimator;
    if (is_error(law)) return law;
    return estimator != Status::Ok ? estimator : law;
}

class Autopilot {
public:
    // Builds the law, the estimator and the actuators of `config` on the controller's model.
    // Throws InvalidParameter naming the field and value.
    Autopilot(const VesselModel& model, const AutopilotConfig& config);
    // The same around a law the caller owns (it must outlive the autopilot); config.law and
    // config.controller are not used. This is how the simulator runs a caller's Controller.
    Autopilot(Controller& law, const AutopilotConfig& config);

    // Back to the start at the initial pose eta0: estimator (it initializes from its first pose),
    // law, actuators at rest, guidance at eta0.
    void reset(const Vec3& eta0) noexcept;

    // One control period at time t with the samples that arrived (either may be absent).
    // `d_true` is read only by a law in the use_true_disturbance diagnostic mode. Never throws,
    // never allocates. Returns the most severe of the estimator's and the law's statuses
    // (sample_status below): an error of either (EstimatorNoPose, EstimatorNonFinite: tau and
    // the commands are held; a law error holds tau), else the estimator's warning
    // (EstimatorInconsistent: the law's input is suspect), else the law's (Ok, Saturated). The
    // allocation's own status is in actuators().
    Status step(double t, const Measurement& m, AutopilotOutput& out, const Vec3& d_true = Vec3::Zero()) noexcept;

    // Replaces what is tracked while set (nullptr: back to config.reference): how the
    // simulator's set_feedback_reference reaches its autopilot. Not during a step.
    void set_guidance(FeedbackReference* guidance) noexcept { config_.guidance = guidance; }

    const AutopilotConfig& config() const noexcept { return config_; }
    Controller& law() noexcept { return law_; }
    const Controller& law() const noexcept { return law_; }
    const StateEstimator* estimator() const noexcept { return estimator_.get(); }
    const ActuatorSystem& actuators() const noexcept { return actuators_; }
    // What the law was given in the last step: pose, velocity, reference.
    const ControlInput& last_input() const noexcept { return input_; }

private:
    Autopilot(std::unique_ptr<Controller> owned, Controller* law, const AutopilotConfig& config);

    AutopilotConfig config_;
    std::unique_ptr<Controller> owned_law_;  // null when the law is the caller's
    Controller& law_;
    std::unique_ptr<StateEstimator> estimator_;  // null without one
    ActuatorSystem actuators_;
    ActuatorSystemOutput actuator_output_{};
    ControlInput input_{};
};

}  // namespace shipbs
