#include "shipbs/controller.hpp"

#include <limits>

#include "shipbs/math.hpp"
#include "shipbs/nonsingular_backstepping.hpp"
#include "shipbs/singular_backstepping.hpp"
#include "shipbs/traditional_backstepping.hpp"

namespace shipbs {

const char* to_string(ControllerKind kind) noexcept {
    switch (kind) {
        case ControllerKind::Traditional: return "traditional";
        case ControllerKind::Singular: return "singular";
        case ControllerKind::Nonsingular: return "nonsingular";
        case ControllerKind::NonsingularPaperLiteral: return "paper_literal";
    }
    return "unknown";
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
    for (const ParameterCheck& sub : {check(p.observer), check(p.filter), check(p.limits), check(p.saturation)}) {
        if (c.ok() && !sub.ok()) c = sub;
    }
    return c;
}

Controller::Controller(const VesselModel& model, const ControllerParams& params)
    // The comma expression validates every parameter before any member is built from them.
    : model_(model), params_(params), observer_((check(params).throw_if_invalid(), model), params.observer) {}

void Controller::reset(const Vec3& d_hat0, const Vec3& tau0) noexcept {
    d_hat0_ = d_hat0;
    tau_prev_ = tau0;
    pending_dt_ = 0.0;
    first_ = true;
    reset_law();
}

static bool finite_input(const ControlInput& in, bool need_d) noexcept {
    return in.eta.allFinite() && in.nu.allFinite() && in.reference.eta.allFinite() &&
           in.reference.eta_dot.allFinite() && in.reference.eta_ddot.allFinite() &&
           (!need_d || in.d_true.allFinite());
}

Status Controller::step(const ControlInput& in, double h, ControllerOutput& out) noexcept {
    const bool h_ok = first_ || (std::isfinite(h) && h > 0.0);
    if (!h_ok || !finite_input(in, params_.use_true_disturbance)) {
        if (h_ok && !first_) pending_dt_ += h;  // the next good sample spans the dropped one
        out.tau = tau_prev_;
        out.status = h_ok ? Status::NonFiniteInput : Status::InvalidTimeStep;
        return out.status;
    }
    const double h_eff = h + pending_dt_;
    pending_dt_ = 0.0;

    if (first_)
        observer_.reset(in.nu, d_hat0_);  // (S-1) initial conditions from the first sample
    else
        observer_.step(in.nu, tau_prev_, h_eff);
    out.d_hat = observer_.d_hat();
    const Vec3& d = params_.use_true_disturbance ? in.d_true : out.d_hat;

    compute(in, h_eff, d, first_, out);
    if (!out.tau_demand.allFinite()) {
        out.tau = tau_prev_;
        out.status = Status::NonFiniteOutput;
        first_ = false;
        return out.status;
    }
    commit();
    first_ = false;
    out.tau = out.tau_demand;
    // On the first sample h may be meaningless: the rate limit then starts next sample.
    const double rate_h = (std::isfinite(h) && h > 0.0) ? h_eff : std::numeric_limits<double>::infinity();
    const bool limited = apply_limits(params_.limits, tau_prev_, rate_h, out.tau);
    tau_prev_ = out.tau;
    out.status = limited ? Status::Saturated : Status::Ok;
    return out.status;
}

// ---- (46) and (47): the laws with an analytic alpha' ------------------------------

// Traditional backstepping (46) is (47) without its finite-time terms; `finite_time`
// adds -s1 sig^g(z1) to alpha (15), its analytic derivative, and -s2 sig^g(z2) to tau (47).
static void analytic_backstepping(const VesselModel& model, const ControllerParams& p, bool finite_time,
                                  const ControlInput& in, const Vec3& d, ControllerOutput& out) noexcept {
    const ReferenceSample& ref = in.reference;
    const Mat3 R = rotation(in.eta[2]);
    const Mat3 Rt = R.transpose();
    out.z1 = pose_error(in.eta, ref.eta);
    const Vec3 z1_dot = R * in.nu - ref.eta_dot;
    Vec3 virtual_rate = -p.k1.cwiseProduct(out.z1) + ref.eta_dot;        // R alpha
    Vec3 virtual_rate_dot = -p.k1.cwiseProduct(z1_dot) + ref.eta_ddot;   // d/dt of it
    if (finite_time) {
        virtual_rate -= p.s1.cwiseProduct(sig(out.z1, p.gamma));
        for (int i = 0; i < 3; ++i)  // s1 gamma |z1|^(gamma-1) z1': unbounded at z1_i = 0
            virtual_rate_dot[i] -= p.s1[i] * p.gamma * std::pow(std::abs(out.z1[i]), p.gamma - 1.0) * z1_dot[i];
    }
    out.alpha = Rt * virtual_rate;
    out.beta_dot = -skew_yaw(in.nu[2]) * out.alpha + Rt * virtual_rate_dot;  // analytic alpha'
    out.beta = out.alpha;
    out.z2 = in.nu - out.alpha;
    out.omega1 = out.z1;
    out.omega2 = out.z2;
    out.xi1.setZero();
    out.xi2.setZero();
    out.tau_demand = model.coriolis_damping_force(in.nu) + model.M() * out.beta_dot - Rt * out.z1 -
                     p.k2.cwiseProduct(out.z2) - d;
    if (finite_time) out.tau_demand -= p.s2.cwiseProduct(sig(out.z2, p.gamma));
}

void TraditionalBackstepping::compute(const ControlInput& in, double, const Vec3& d, bool,
                                      ControllerOutput& out) noexcept {
    analytic_backstepping(model_, params_, false, in, d, out);  // (46)
}

void SingularFiniteTimeBackstepping::compute(const ControlInput& in, double, const Vec3& d, bool,
                                             ControllerOutput& out) noexcept {
    analytic_backstepping(model_, params_, true, in, d, out);  // (15), (23), (47)
}

// ---- (48) nonsingular finite-time backstepping, corrected (S-5) --------------------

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
                                                                     const ControllerParams& params,
                                                                     bool paper_literal)
    : Controller(model, params),
      paper_literal_(paper_literal),
      filter_(params.filter),
      filter_staged_(params.filter),
      compensator_(model, compensator_params(params)) {}

void NonsingularFiniteTimeBackstepping::reset_law() noexcept {
    compensator_.reset();  // xi(0) = 0; the filter is reset from alpha(0) at the first step
    tau_demand_.setZero();
    beta_limited_.setZero();
}

void NonsingularFiniteTimeBackstepping::compute(const ControlInput& in, double h, const Vec3& d,
                                                bool first, ControllerOutput& out) noexcept {
    const ControllerParams& p = params_;
    const ReferenceSample& ref = in.reference;
    // (S-3), (S-4) over the elapsed period, driven by the last committed sample.
    const SaturationAwareParams& sat = p.saturation;
    if (!first) {
        if (sat.enabled)
            compensator_.step(R_, filter_error_, h, last_tau() - tau_demand_);  // SPEC §12: deficit
        else
            compensator_.step(R_, filter_error_, h);
    }
    const Mat3 R = rotation(in.eta[2]);
    const Mat3 Rt = R.transpose();
    out.z1 = pose_error(in.eta, ref.eta);
    out.xi1 = compensator_.xi1();
    out.xi2 = compensator_.xi2();
    out.omega1 = out.z1 - out.xi1;                                                            // (28)
    out.alpha = Rt * (-p.k1.cwiseProduct(out.z1) + ref.eta_dot - p.s1.cwiseProduct(sig(out.omega1, p.gamma)));  // (26)
    filter_staged_ = filter_;
    if (first) {
        filter_staged_.reset(out.alpha);  // beta(0) = alpha(0), w(0) = 0: beta' = 0
        // Saturation-aware: beta(0) = nu(0) (z2(0) = 0), then rate-limited towards the filter.
        out.beta = sat.enabled ? in.nu.cwiseMax(-sat.beta_max).cwiseMin(sat.beta_max) : out.alpha;
        out.beta_dot.setZero();
    } else {
        FilterOutput f = filter_staged_.step(out.alpha, h);                                  // (S-2)
        if (sat.enabled) f = limit_command(sat, beta_limited_, filter_.beta(), f, h);        // SPEC §12
        out.beta = f.beta;
        out.beta_dot = f.beta_dot;
    }
    out.z2 = in.nu - out.beta;
    out.omega2 = out.z2 - out.xi2;
    const Vec3 position_coupling = Rt * (paper_literal_ ? out.omega1 : out.z1);
    // (S-5); saturation-aware: -k2 omega2 in place of -k2 z2, the pair of (S-4') (SPEC §12).
    const Vec3& velocity_error = sat.enabled ? out.omega2 : out.z2;
    out.tau_demand = model_.coriolis_damping_force(in.nu) + model_.M() * out.beta_dot - position_coupling -
                     p.k2.cwiseProduct(velocity_error) - d - p.s2.cwiseProduct(sig(out.omega2, p.gamma));
    staged_filter_error_ = out.beta - out.alpha;
    staged_R_ = R;
    staged_beta_limited_ = out.beta;
    staged_tau_demand_ = out.tau_demand;
}

void NonsingularFiniteTimeBackstepping::commit() noexcept {
    filter_ = filter_staged_;
    R_ = staged_R_;
    filter_error_ = staged_filter_error_;
    beta_limited_ = staged_beta_limited_;
    tau_demand_ = staged_tau_demand_;
}

std::unique_ptr<Controller> make_controller(ControllerKind kind, const VesselModel& model,
                                            const ControllerParams& params) {
    switch (kind) {
        case ControllerKind::Traditional: return std::make_unique<TraditionalBackstepping>(model, params);
        case ControllerKind::Singular: return std::make_unique<SingularFiniteTimeBackstepping>(model, params);
        case ControllerKind::Nonsingular:
            return std::make_unique<NonsingularFiniteTimeBackstepping>(model, params, false);
        case ControllerKind::NonsingularPaperLiteral:
            return std::make_unique<NonsingularFiniteTimeBackstepping>(model, params, true);
    }
    throw InvalidParameter("kind", "unknown controller kind " + std::to_string(static_cast<int>(kind)));
}

}  // namespace shipbs
