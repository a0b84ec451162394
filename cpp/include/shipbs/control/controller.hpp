// What all three trajectory-tracking controllers share (SPEC §7): parameters,
// the per-sample input and output, the FTDO, actuator limits and the status
// handling of the real-time step. Each law is a subclass.
#pragma once

#include <memory>
#include <string>

#include "shipbs/control/actuator_limits.hpp"
#include "shipbs/control/disturbance_observer.hpp"
#include "shipbs/control/laws.hpp"
#include "shipbs/control/levant_differentiator.hpp"
#include "shipbs/control/noise_level.hpp"
#include "shipbs/control/saturation_aware.hpp"
#include "shipbs/core/checked.hpp"
#include "shipbs/core/parameter_error.hpp"
#include "shipbs/core/types.hpp"
#include "shipbs/model/reference.hpp"
#include "shipbs/model/vessel_model.hpp"

namespace shipbs {

// The laws of control/laws.hpp (one registration line each).
enum class ControllerKind : std::int32_t {
#define SHIPBS_LAW_ENUMERATOR(kind, code, name, command_filter, Class) kind = code,
    SHIPBS_CONTROL_LAWS(SHIPBS_LAW_ENUMERATOR)
#undef SHIPBS_LAW_ENUMERATOR
};

struct ControlLaw {
    ControllerKind kind;
    const char* name;     // to_string(kind)
    bool command_filter;  // has the command filter and compensator (saturation-aware options)
};

// Every registered law, in the order of control/laws.hpp.
inline constexpr ControlLaw kControlLaws[] = {
#define SHIPBS_LAW_ENTRY(kind, code, name, command_filter, Class) {ControllerKind::kind, name, command_filter},
    SHIPBS_CONTROL_LAWS(SHIPBS_LAW_ENTRY)
#undef SHIPBS_LAW_ENTRY
};

const char* to_string(ControllerKind kind) noexcept;  // "unknown" for an unregistered value

// Gains are per axis (diagonal); defaults are the paper's (SPEC §7), s1 = s2 = 1.
struct ControllerParams {
    Vec3 k1{Vec3::Constant(0.05)};
    Vec3 k2{Vec3::Constant(120.0)};
    Vec3 s1{Vec3::Constant(1.0)};
    Vec3 s2{Vec3::Constant(1.0)};
    double gamma = 0.6;
    Vec3 rho1{Vec3::Constant(10.0)};
    Vec3 rho2{Vec3::Constant(10.0)};
    // Nonsingular law: linear zones of sig^gamma(omega1) in alpha and sig^gamma(omega2) in
    // tau (linear_zone.hpp, SPEC §11); 0 (default) is the paper's sig^gamma.
    Vec3 linear_zone1{Vec3::Zero()};
    Vec3 linear_zone2{Vec3::Zero()};
    // Nonsingular law: widens linear_zone1 to gain * the measured noise (noise_level.hpp).
    AdaptiveZoneParams adaptive_zone{};
    DisturbanceObserverParams observer{};
    LevantDifferentiatorParams filter{};
    Discretization compensator_discretization = Discretization::Implicit;
    ActuatorLimits limits{};
    // Saturation-aware command filter and compensator (nonsingular laws); off: clip only.
    SaturationAwareParams saturation{};
    // Diagnostic only: feed forward the true d (ControlInput::d_true) instead of d_hat.
    bool use_true_disturbance = false;
    // Largest accepted sample period h [s]; a longer one is TimeStepTooLarge. Far above
    // any real control rate: it keeps an absurd h (1e308) out of the integrators.
    double max_period = 1.0;
};

ParameterCheck check(const ControllerParams& p);
// check(p) and what the law of `kind` can do with it: the saturation-aware options need the
// command filter and compensator of the nonsingular laws (traditional and singular: refused).
ParameterCheck check(ControllerKind kind, const ControllerParams& p);

// One sample of measurements and reference.
struct ControlInput {
    Vec3 eta{Vec3::Zero()};  // measured pose [x, y, psi]; psi may be wrapped
    Vec3 nu{Vec3::Zero()};   // measured body velocity [u, v, r]
    ReferenceSample reference{};
    Vec3 d_true{Vec3::Zero()};  // read only when use_true_disturbance
};

// tau and the internals of one sample, for logging. Laws without a command
// filter report beta = alpha, beta_dot = analytic alpha', xi = 0, omega = z.
struct ControllerOutput {
    Vec3 tau{Vec3::Zero()};         // command sent to the actuators (limited, finite)
    Vec3 tau_demand{Vec3::Zero()};  // the law's value before limits (may be non-finite)
    Vec3 alpha{Vec3::Zero()}, beta{Vec3::Zero()}, beta_dot{Vec3::Zero()};
    Vec3 xi1{Vec3::Zero()}, xi2{Vec3::Zero()};
    Vec3 omega1{Vec3::Zero()}, omega2{Vec3::Zero()};
    Vec3 z1{Vec3::Zero()}, z2{Vec3::Zero()};
    Vec3 d_hat{Vec3::Zero()};
    Status status = Status::Ok;
};

class Controller {
public:
    // What the base class evolves; each law adds its own State (docs/cpp.md).
    struct State {
        FiniteTimeDisturbanceObserver::State observer{};
        Vec3 tau_prev{Vec3::Zero()};       // the last command sent (the rate limit's start)
        Vec3 tau_delivered{Vec3::Zero()};  // what the vessel got over the last period (report_delivered)
        Vec3 d_hat0{Vec3::Zero()};         // d_hat(0) for the first sample
        double pending_dt = 0.0;           // time of dropped samples since the last good one
        bool first = true;                 // the next good sample is the first after reset()
    };

    // Throws InvalidParameter naming the field and value.
    Controller(const VesselModel& model, const ControllerParams& params);
    virtual ~Controller() = default;

    virtual ControllerKind kind() const noexcept = 0;

    // Back to the initial conditions of SPEC §4-§6, every state of the law included.
    // The next step() takes its measurement as the initial state: p(0) = M nu(0),
    // d_hat(0) = d_hat0, beta(0) = alpha(0), w(0) = 0, xi(0) = 0. tau0 is the command
    // assumed held before that step (the rate limit's starting point). Non-finite
    // d_hat0 or tau0: NonFiniteInput, nothing changed.
    Status reset(const Vec3& d_hat0 = Vec3::Zero(), const Vec3& tau0 = Vec3::Zero()) noexcept;

    // One real-time sample; h is the time since the previous step() (ignored on the
    // first one after reset()). Never throws, never allocates. An error status means
    // the sample changed no state and the last finite tau is held (docs/reliability.md):
    //  - h not finite or <= 0: InvalidTimeStep;  h > params().max_period: TimeStepTooLarge.
    //  - non-finite measurement/reference: NonFiniteInput; the next good sample
    //    integrates over the dropped time.
    //  - a state or the command would be non-finite: NonFiniteOutput; likewise. A first
    //    sample that fails leaves the controller waiting for its first sample.
    //  - a limit active: Saturated.
    Status step(const ControlInput& in, double h, ControllerOutput& out) noexcept;

    const VesselModel& model() const noexcept { return model_; }
    const ControllerParams& params() const noexcept { return params_; }
    const State& state() const noexcept { return states_[current_]; }
    const Vec3& last_tau() const noexcept { return state().tau_prev; }

    // Actuator feedback (SPEC §12): the generalised force the actuators actually delivered
    // over the period that followed the last step() (e.g. from measured propeller speeds and
    // rudder angles). The FTDO's drift and the saturation-aware deficit use it in place of
    // the command; without a report they use the command (each step() resets it to tau).
    // Non-finite: NonFiniteInput, nothing changed.
    Status report_delivered(const Vec3& tau) noexcept;
    const Vec3& last_delivered() const noexcept { return state().tau_delivered; }

protected:
    // Computes out.tau_demand and the internals from the sample and the law's
    // candidate next state; `first` marks the first sample after reset; `coriolis_damping`
    // is (C(nu) + D(nu)) nu at the measured nu (the observer's, computed once). Returns Ok or
    // NonFiniteOutput (a candidate state is not finite). commit() makes the candidate
    // the law's state (one assignment); reset_law() returns it to its initial value.
    virtual Status compute(const ControlInput& in, double h, const Vec3& d, const Vec3& coriolis_damping, bool first,
                           ControllerOutput& out) noexcept = 0;
    virtual void commit() noexcept {}
    virtual void reset_law() noexcept {}

    VesselModel model_;
    ControllerParams params_;

private:
    FiniteTimeDisturbanceObserver observer_;  // the kernel; its state lives in states_
    bool has_limits_;                         // a finite magnitude, rate or bandwidth: apply_limits() has work
    // The state and the candidate of the sample being computed (written whole by step());
    // a sample that succeeds makes the candidate current by flipping the index, not by a copy.
    State states_[2];
    int current_ = 0;
};

// The law of one registered kind, built from parameters check(kind, params) accepted; each
// law's source defines its specialization (control/laws.hpp).
template <ControllerKind Kind>
std::unique_ptr<Controller> make_law(const VesselModel& model, const ControllerParams& params);

// Without exceptions: any kind; an unknown kind fails with parameter "kind".
Checked<std::unique_ptr<Controller>> try_make_controller(ControllerKind kind, const VesselModel& model,
                                                         const ControllerParams& params = {});
// Checked factory by kind. Throws InvalidParameter.
std::unique_ptr<Controller> make_controller(ControllerKind kind, const VesselModel& model,
                                            const ControllerParams& params = {});

}  // namespace shipbs
