#include "shipbs/control/controller.hpp"

#include <limits>
#include <string>

#include "core/parameter_checks.hpp"

namespace shipbs {

// The registered law of a kind (control/laws.hpp), null for an unregistered value.
static const ControlLaw* law_of(ControllerKind kind) noexcept {
    for (const ControlLaw& law : kControlLaws)
        if (law.kind == kind) return &law;
    return nullptr;
}

const char* to_string(ControllerKind kind) noexcept {
    const ControlLaw* law = law_of(kind);
    return law ? law->name : "unknown";
}

ParameterCheck check(const ControllerParams& p) {
    ParameterCheck c;
    detail::require_positive(c, "k1", p.k1);
    detail::require_positive(c, "k2", p.k2);
    detail::require_positive(c, "s1", p.s1);
    detail::require_positive(c, "s2", p.s2);
    detail::require_open_unit(c, "gamma", p.gamma);
    detail::require_positive(c, "rho1", p.rho1);
    detail::require_positive(c, "rho2", p.rho2);
    detail::require_positive(c, "max_period", p.max_period);
    detail::require_nonnegative(c, "linear_zone1", p.linear_zone1);
    detail::require_nonnegative(c, "linear_zone2", p.linear_zone2);
    for (const ParameterCheck& sub :
         {check(p.observer), check(p.filter), check(p.limits), check(p.adaptive_zone), check(p.saturation)}) {
        if (c.ok() && !sub.ok()) c = sub;
    }
    return c;
}

ParameterCheck check(ControllerKind kind, const ControllerParams& p) {
    ParameterCheck c = check(p);
    const ControlLaw* law = law_of(kind);
    const bool has_command_filter = law && law->command_filter;
    if (c.ok() && p.saturation.enabled && !has_command_filter) {
        c.parameter = "saturation.enabled";
        c.message = std::string(
                        "saturation.enabled (saturation_aware) needs a command filter and compensator, which the ") +
                    to_string(kind) + " law has not: use the nonsingular law, or leave it off";
    }
    return c;
}

Controller::Controller(const VesselModel& model, const ControllerParams& params)
    // The comma expression validates every parameter before any member is built from them.
    : model_(model),
      params_(params),
      observer_((check(params).throw_if_invalid(), model), params.observer),
      has_limits_(params.limits.magnitude.array().isFinite().any() || params.limits.rate.array().isFinite().any() ||
                  params.limits.bandwidth.array().isFinite().any()) {}

Status Controller::reset(const Vec3& d_hat0, const Vec3& tau0) noexcept {
    if (!d_hat0.allFinite() || !tau0.allFinite()) return Status::NonFiniteInput;
    current_ = 0;
    State& s = states_[0];
    s = State{};
    s.d_hat0 = d_hat0;
    s.tau_prev = tau0;
    s.tau_delivered = tau0;
    reset_law();
    return Status::Ok;
}

Status Controller::report_delivered(const Vec3& tau) noexcept {
    if (!tau.allFinite()) return Status::NonFiniteInput;
    states_[current_].tau_delivered = tau;
    return Status::Ok;
}

static bool finite_input(const ControlInput& in, bool need_d) noexcept {
    return in.eta.allFinite() && in.nu.allFinite() && in.reference.eta.allFinite() &&
           in.reference.eta_dot.allFinite() && in.reference.eta_ddot.allFinite() && (!need_d || in.d_true.allFinite());
}

// Why the sample must be dropped before anything is computed (Ok if it need not).
static Status sample_fault(const ControlInput& in, double h, bool first, const ControllerParams& p) noexcept {
    if (!first && !(std::isfinite(h) && h > 0.0)) return Status::InvalidTimeStep;
    if (!first && h > p.max_period) return Status::TimeStepTooLarge;
    if (!finite_input(in, p.use_true_disturbance)) return Status::NonFiniteInput;
    return Status::Ok;
}

Status Controller::step(const ControlInput& in, double h, ControllerOutput& out) noexcept {
    State& now = states_[current_];
    const bool first = now.first;
    Status s = sample_fault(in, h, first, params_);
    const double h_eff = h + now.pending_dt;
    // The candidate next state, every field written below; `now` changes only for a dropped sample.
    State& next = states_[current_ ^ 1];
    if (s == Status::Ok) {
        s = first ? observer_.initial_state(in.nu, now.d_hat0, next.observer)  // (S-1) from the first sample
                  : observer_.advance(now.observer, in.nu, now.tau_delivered, h_eff, next.observer);
        if (s != Status::Ok) s = Status::NonFiniteOutput;  // inputs and h were checked above
    }
    if (s == Status::Ok) {
        out.d_hat = next.observer.d_hat;
        const Vec3& d = params_.use_true_disturbance ? in.d_true : out.d_hat;
        s = compute(in, h_eff, d, next.observer.coriolis_damping_prev, first, out);
        if (s == Status::Ok && !out.tau_demand.allFinite()) s = Status::NonFiniteOutput;
    }
    if (s != Status::Ok) {
        // Time passes for dropped measurements and rejected outputs, not for a wrong h.
        const bool time_passed = !first && (s == Status::NonFiniteInput || s == Status::NonFiniteOutput);
        if (time_passed) now.pending_dt += h;
        out.tau = now.tau_prev;
        out.status = s;
        return out.status;
    }
    out.tau = out.tau_demand;
    // On the first sample h may be meaningless: the rate limit then starts next sample.
    const double rate_h = (std::isfinite(h) && h > 0.0) ? h_eff : std::numeric_limits<double>::infinity();
    const Status limited = has_limits_ ? apply_limits(params_.limits, now.tau_prev, rate_h, out.tau) : Status::Ok;
    next.tau_prev = out.tau;
    next.tau_delivered = out.tau;  // until report_delivered() says otherwise
    next.d_hat0 = now.d_hat0;
    next.pending_dt = 0.0;
    next.first = false;
    current_ ^= 1;  // commit: the base state and the law's, both after every check passed
    commit();
    out.status = limited;
    return out.status;
}

Checked<std::unique_ptr<Controller>> try_make_controller(ControllerKind kind, const VesselModel& model,
                                                         const ControllerParams& params) {
    ParameterCheck c = check(kind, params);
    if (!c.ok()) return c;
    switch (kind) {  // one case per registered law (control/laws.hpp)
#define SHIPBS_LAW_CASE(kind_name, code, name, command_filter, Class) \
    case ControllerKind::kind_name:                                   \
        return Checked<std::unique_ptr<Controller>>(std::in_place, make_law<ControllerKind::kind_name>(model, params));
        SHIPBS_CONTROL_LAWS(SHIPBS_LAW_CASE)
#undef SHIPBS_LAW_CASE
    }
    c.parameter = "kind";
    c.message = "unknown controller kind " + std::to_string(static_cast<int>(kind));
    return c;
}

std::unique_ptr<Controller> make_controller(ControllerKind kind, const VesselModel& model,
                                            const ControllerParams& params) {
    Checked<std::unique_ptr<Controller>> c = try_make_controller(kind, model, params);
    c.check().throw_if_invalid();
    return std::move(c.value());
}

}  // namespace shipbs
