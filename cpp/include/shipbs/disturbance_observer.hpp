// Finite-time disturbance observer, FTDO (9)-(11), SPEC §4:
//   p' = tau - C(nu)nu - D(nu)nu + kappa1 sig^1/2(Pi) + d_hat,  d_hat' = kappa2 sign(Pi),
//   Pi = M nu - p   (S-1): a super-twisting observer on the momentum.
#pragma once

#include "shipbs/parameter_error.hpp"
#include "shipbs/types.hpp"
#include "shipbs/vessel_model.hpp"

namespace shipbs {

struct DisturbanceObserverParams {
    Vec3 kappa1{Vec3::Constant(20.0)};  // paper: 20 per axis
    Vec3 kappa2{Vec3::Constant(6.0)};   // paper: 6 per axis
    Discretization discretization = Discretization::Implicit;
};

ParameterCheck check(const DisturbanceObserverParams& p);

class FiniteTimeDisturbanceObserver {
public:
    // Keeps a copy of the model (no reference to outlive). Throws InvalidParameter.
    FiniteTimeDisturbanceObserver(const VesselModel& model, const DisturbanceObserverParams& params = {});

    // p(0) = M nu0, d_hat(0) = d_hat0 (SPEC §4: 0).
    void reset(const Vec3& nu0, const Vec3& d_hat0 = Vec3::Zero()) noexcept;

    // Advances over one period h in which `tau_applied` was held, to the new
    // measurement `nu`. The drift tau - (C+D)nu is taken at the previous
    // measurement (IMEX: only the set-valued part is implicit). Returns d_hat.
    // Preconditions (checked by the controllers): finite inputs, h > 0.
    const Vec3& step(const Vec3& nu, const Vec3& tau_applied, double h) noexcept;

    const Vec3& d_hat() const noexcept { return d_hat_; }
    const Vec3& momentum_estimate() const noexcept { return p_; }
    // Pi = M nu - p at the last measurement: the observer's sliding variable.
    Vec3 momentum_error() const noexcept { return model_.M() * nu_prev_ - p_; }
    const DisturbanceObserverParams& params() const noexcept { return params_; }

private:
    VesselModel model_;
    DisturbanceObserverParams params_;
    Vec3 p_{Vec3::Zero()}, d_hat_{Vec3::Zero()}, nu_prev_{Vec3::Zero()};
};

}  // namespace shipbs
