#include "shipbs/control/laws/nonsingular_backstepping.hpp"

#include "control/linear_zone.hpp"
#include "shipbs/core/math.hpp"

namespace shipbs {

// (48) nonsingular finite-time backstepping, corrected (S-5).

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
std::unique_ptr<Controller> make_law<ControllerKind::Nonsingular>(const VesselModel& model,
                                                                  const ControllerParams& params) {
    return std::make_unique<NonsingularFiniteTimeBackstepping>(model, params, false);
}

template <>
std::unique_ptr<Controller> make_law<ControllerKind::NonsingularPaperLiteral>(const VesselModel& model,
                                                                              const ControllerParams& params) {
    return std::make_unique<NonsingularFiniteTimeBackstepping>(model, params, true);
}

}  // namespace shipbs
