#include "shipbs/control/controller.hpp"

#include <limits>
#include <string>

#include "control/linear_zone.hpp"
#include "core/parameter_checks.hpp"
#include "shipbs/control/nonsingular_backstepping.hpp"
#include "shipbs/control/singular_backstepping.hpp"
#include "shipbs/control/traditional_backstepping.hpp"
#include "shipbs/core/math.hpp"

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

// ---- (46) and (47): the laws with an analytic alpha' ------------------------------

// Traditional backstepping (46) is (47) without its finite-time terms; `power` (sig^g)
// adds -s1 sig^g(z1) to alpha (15), its analytic derivative, and -s2 sig^g(z2) to tau (47).
static void analytic_backstepping(const VesselModel& model, const ControllerParams& p, const FixedPower* power,
                                  const ControlInput& in, const Vec3& d, const Vec3& coriolis_damping,
                                  ControllerOutput& out) noexcept {
    const bool finite_time = power != nullptr;
    const ReferenceSample& ref = in.reference;
    const Mat3 R = rotation(in.eta[2]);
    const Mat3 Rt = R.transpose();
    out.z1 = pose_error(in.eta, ref.eta);
    const Vec3 z1_dot = R * in.nu - ref.eta_dot;
    Vec3 virtual_rate = -p.k1.cwiseProduct(out.z1) + ref.eta_dot;       // R alpha
    Vec3 virtual_rate_dot = -p.k1.cwiseProduct(z1_dot) + ref.eta_ddot;  // d/dt of it
    if (finite_time) {
        virtual_rate -= p.s1.cwiseProduct(power->sig(out.z1));
        for (int i = 0; i < 3; ++i) {
            // s1 gamma |z1|^(gamma-1) z1': unbounded at z1_i = 0 with z1_i' != 0 (reported as
            // NonFiniteOutput). At z1_i = z1_i' = 0 (a set-point reached at rest) it is 0 * inf:
            // the term is |z1|^(gamma-1) z1' = d/dt sig^gamma(z1) / gamma, and sig^gamma(z1_i)
            // stays 0 along such a trajectory, so its limit 0 is used.
            if (out.z1[i] == 0.0 && z1_dot[i] == 0.0) continue;
            const double magnitude = std::abs(out.z1[i]);  // |z1|^(gamma-1) = |z1|^gamma / |z1|
            const double slope = magnitude > 0.0 ? power->of_magnitude(magnitude) / magnitude
                                                 : std::numeric_limits<double>::infinity();
            virtual_rate_dot[i] -= p.s1[i] * p.gamma * slope * z1_dot[i];
        }
    }
    out.alpha = Rt * virtual_rate;
    out.beta_dot = -skew_yaw(in.nu[2]) * out.alpha + Rt * virtual_rate_dot;  // analytic alpha'
    out.beta = out.alpha;
    out.z2 = in.nu - out.alpha;
    out.omega1 = out.z1;
    out.omega2 = out.z2;
    out.xi1.setZero();
    out.xi2.setZero();
    out.tau_demand = coriolis_damping + model.M() * out.beta_dot - Rt * out.z1 - p.k2.cwiseProduct(out.z2) - d;
    if (finite_time) out.tau_demand -= p.s2.cwiseProduct(power->sig(out.z2));
}

Status TraditionalBackstepping::compute(const ControlInput& in, double, const Vec3& d, const Vec3& coriolis_damping,
                                        bool, ControllerOutput& out) noexcept {
    analytic_backstepping(model_, params_, nullptr, in, d, coriolis_damping, out);  // (46)
    return Status::Ok;
}

Status SingularFiniteTimeBackstepping::compute(const ControlInput& in, double, const Vec3& d,
                                               const Vec3& coriolis_damping, bool, ControllerOutput& out) noexcept {
    analytic_backstepping(model_, params_, &power_, in, d, coriolis_damping, out);  // (15), (23), (47)
    return Status::Ok;
}

// ---- (48) nonsingular finite-time backstepping, corrected (S-5) --------------------

// R(psi)' v from sin and cos of psi, written out: the value of the Mat3 product, without it.
static Vec3 to_body(const SinCos& psi, const Vec3& v) noexcept {
    return Vec3(psi.c * v[0] + psi.s * v[1], -psi.s * v[0] + psi.c * v[1], v[2]);
}

static FilterCompensatorParams compensator_params(const ControllerParams& p) {
    FilterCompensatorParams c;
    c.k1 = p.k1;
    c.k2 = p.k2;
    c.rho1 = p.rho1;
    c.rho2 = p.rho2;
    c.discretization = p.compensator_discretization;
    return c;
}

NonsingularFiniteTimeBackstepping::NonsingularFiniteTimeBackstepping(const VesselModel& model,
                                                                     const ControllerParams& params, bool paper_literal)
    : Controller(model, params),
      paper_literal_(paper_literal),
      filter_(params.filter),
      compensator_(model, compensator_params(params)) {
    reset_law();
}

void NonsingularFiniteTimeBackstepping::reset_law() noexcept {
    law_current_ = 0;
    State& law = law_states_[0];
    law = State{};  // xi(0) = 0; the filter starts from alpha(0) at the first step
    law.noise = NoiseLevelEstimator(params_.adaptive_zone.time_constant);
    law_states_[1].noise = law.noise;  // never written without an adaptive zone
}

Status NonsingularFiniteTimeBackstepping::compute(const ControlInput& in, double h, const Vec3& d,
                                                  const Vec3& coriolis_damping, bool first,
                                                  ControllerOutput& out) noexcept {
    const ControllerParams& p = params_;
    const SaturationAwareParams& sat = p.saturation;
    const ReferenceSample& ref = in.reference;
    const State& law = law_states_[law_current_];
    // The candidate, written whole below (what a field is not written from comes from `law`).
    State& next = law_states_[law_current_ ^ 1];
    if (first) next.compensator = law.compensator;  // not advanced on the first sample
    if (adaptive_zone_) next.noise = law.noise;     // updated in place below
    // (S-3), (S-4) over the elapsed period, driven by the last committed sample; saturation-aware:
    // (S-4') with the deficit tau - tau_demand of that sample, tau as delivered (SPEC §12).
    const Vec3 deficit = last_delivered() - law.tau_demand;
    if (!first && compensator_.advance(law.compensator, law.R, law.filter_error, h, next.compensator,
                                       sat.enabled ? &deficit : nullptr) != Status::Ok)
        return Status::NonFiniteOutput;
    const SinCos psi = sin_cos(in.eta[2]);
    Mat3& R = next.R;  // R(psi), kept for the compensator's next period
    R << psi.c, -psi.s, 0.0, psi.s, psi.c, 0.0, 0.0, 0.0, 1.0;
    out.z1 = pose_error(in.eta, ref.eta);
    out.xi1 = next.compensator.xi1;
    out.xi2 = next.compensator.xi2;
    out.omega1 = out.z1 - out.xi1;  // (28)
    Vec3 zone1 = p.linear_zone1;
    Vec3 filter_zone = Vec3::Zero();
    if (adaptive_zone_) {  // (S-8): the zone follows the measured noise, capped by the declared one
        const Vec3 sigma = next.noise.update(out.z1, R * in.nu - ref.eta_dot, h).cwiseMin(p.adaptive_zone.max_sigma);
        zone1 = zone1.cwiseMax(p.adaptive_zone.gain.cwiseProduct(sigma));
        filter_zone = shipbs::filter_zone(p.adaptive_zone, sigma, zone1, p.k1, p.s1, p.gamma);  // (S-9)
    }
    out.alpha = to_body(psi, -p.k1.cwiseProduct(out.z1) + ref.eta_dot -
                                 p.s1.cwiseProduct(sig_linear_zone(out.omega1, power_, zone1)));  // (26)
    if (first) {
        // beta(0) = alpha(0), w(0) = 0: beta' = 0
        if (filter_.initial_state(out.alpha, next.filter) != Status::Ok) return Status::NonFiniteOutput;
        // Saturation-aware: beta(0) = nu(0) (z2(0) = 0), then rate-limited towards the filter.
        out.beta = sat.enabled ? Vec3(in.nu.cwiseMax(-sat.beta_max).cwiseMin(sat.beta_max)) : out.alpha;
        out.beta_dot.setZero();
    } else {
        FilterOutput f;
        if (filter_.advance(law.filter, out.alpha, h, filter_zone, next.filter, f) != Status::Ok)  // (S-2)
            return Status::NonFiniteOutput;
        if (sat.enabled) f = limit_command(sat, law.beta_limited, law.filter.beta, f, h);  // SPEC §12
        out.beta = f.beta;
        out.beta_dot = f.beta_dot;
    }
    out.z2 = in.nu - out.beta;
    out.omega2 = out.z2 - out.xi2;
    const Vec3 position_coupling = to_body(psi, paper_literal_ ? out.omega1 : out.z1);
    // (S-5); saturation-aware: -k2 omega2 in place of -k2 z2, the pair of (S-4') (SPEC §12).
    const Vec3& velocity_error = sat.enabled ? out.omega2 : out.z2;
    out.tau_demand = coriolis_damping + model_.M() * out.beta_dot - position_coupling -
                     p.k2.cwiseProduct(velocity_error) - d -
                     p.s2.cwiseProduct(sig_linear_zone(out.omega2, power_, p.linear_zone2));  // (S-5)
    next.filter_error = out.beta - out.alpha;
    next.beta_limited = out.beta;
    next.tau_demand = out.tau_demand;
    return next.filter_error.allFinite() ? Status::Ok : Status::NonFiniteOutput;
}

void NonsingularFiniteTimeBackstepping::commit() noexcept { law_current_ ^= 1; }

template <>
std::unique_ptr<Controller> make_law<ControllerKind::Traditional>(const VesselModel& model,
                                                                  const ControllerParams& params) {
    return std::make_unique<TraditionalBackstepping>(model, params);
}

template <>
std::unique_ptr<Controller> make_law<ControllerKind::Singular>(const VesselModel& model,
                                                               const ControllerParams& params) {
    return std::make_unique<SingularFiniteTimeBackstepping>(model, params);
}

template <>
std::unique_ptr<Controller> make_law<ControllerKind::Nonsingular>(const VesselModel& model,
                                                                  const ControllerParams& params) {
    return std::make_unique<NonsingularFiniteTimeBackstepping>(model, params, false);
}

template <>
std::unique_ptr<Controller> make_law<ControllerKind::NonsingularPaperLiteral>(const VesselModel& model,
                                                                              const ControllerParams& params) {
    return std::make_unique<NonsingularFiniteTimeBackstepping>(model, params, true);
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
