#include "shipbs/disturbance_observer.hpp"

#include "shipbs/super_twisting.hpp"

namespace shipbs {

ParameterCheck check(const DisturbanceObserverParams& p) {
    ParameterCheck c;
    detail::require_positive(c, "kappa1", p.kappa1);
    detail::require_positive(c, "kappa2", p.kappa2);
    return c;
}

FiniteTimeDisturbanceObserver::FiniteTimeDisturbanceObserver(const VesselModel& model,
                                                             const DisturbanceObserverParams& params)
    : model_(model), params_(params) {
    check(params).throw_if_invalid();
}

void FiniteTimeDisturbanceObserver::reset(const Vec3& nu0, const Vec3& d_hat0) noexcept {
    p_ = model_.M() * nu0;
    d_hat_ = d_hat0;
    nu_prev_ = nu0;
}

const Vec3& FiniteTimeDisturbanceObserver::step(const Vec3& nu, const Vec3& tau_applied, double h) noexcept {
    // In x = p, a = M nu, w = d_hat, f = drift: p' = f - kappa1 sig^1/2(p - M nu) + d_hat (S-1).
    const Vec3 drift = tau_applied - model_.coriolis_damping_force(nu_prev_);
    const bool implicit = params_.discretization == Discretization::Implicit;
    const Vec3 momentum = model_.M() * (implicit ? nu : nu_prev_);
    for (int i = 0; i < 3; ++i) {
        if (implicit)
            detail::super_twisting_implicit(p_[i], d_hat_[i], momentum[i], drift[i],
                                            params_.kappa1[i], params_.kappa2[i], h);
        else
            detail::super_twisting_explicit(p_[i], d_hat_[i], momentum[i], drift[i],
                                            params_.kappa1[i], params_.kappa2[i], h);
    }
    nu_prev_ = nu;
    return d_hat_;
}

}  // namespace shipbs
