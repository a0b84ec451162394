// Filter-error compensation (28), (33), corrected (SPEC §6):
//   xi1' = -k1 xi1 + R (beta - alpha) + R xi2 - rho1 sign(xi1)     (S-3)
//   M xi2' = -k2 xi2 - R' xi1 - rho2 sign(xi2)                      (S-4)
#pragma once

#include "shipbs/l1_quadratic.hpp"
#include "shipbs/parameter_error.hpp"
#include "shipbs/types.hpp"
#include "shipbs/vessel_model.hpp"

namespace shipbs {

struct FilterCompensatorParams {
    Vec3 k1{Vec3::Constant(0.05)};
    Vec3 k2{Vec3::Constant(120.0)};
    Vec3 rho1{Vec3::Constant(10.0)};
    Vec3 rho2{Vec3::Constant(10.0)};
    Discretization discretization = Discretization::Implicit;
};

ParameterCheck check(const FilterCompensatorParams& p);

class FilterErrorCompensator {
public:
    FilterErrorCompensator(const VesselModel& model, const FilterCompensatorParams& params = {});

    // xi(0) = 0 (SPEC §6).
    void reset() noexcept;

    // Advances xi over one period h with the filter error beta - alpha and R = R(psi).
    // Implicit: (S-3) as a componentwise soft-threshold by h rho1 with xi2 from the
    // previous sample, then (S-4) as the l1-regularized problem
    //   (M + h K2) xi2+ + h rho2 Sign(xi2+) ∋ M xi2 - h R' xi1+   solved exactly.
    void step(const Mat3& R, const Vec3& filter_error, double h) noexcept { advance(R, filter_error, h, nullptr); }

    // Saturation-aware (S-4'), with the actuator deficit tau - tau_demand of the period
    // (Farrell et al. 2009; SPEC §12):  M xi2' = -R' xi1 - rho2 sign(xi2) + (tau - tau_demand).
    // Its -k2 xi2 moves into the law as -k2 omega2 (same omega dynamics as (S-4) with
    // -k2 z2), so xi2 integrates the deficit until the demand is what the actuators
    // deliver, and decays in finite time (rho2) once they deliver it.
    void step(const Mat3& R, const Vec3& filter_error, double h, const Vec3& tau_deficit) noexcept {
        advance(R, filter_error, h, &tau_deficit);
    }

    const Vec3& xi1() const noexcept { return xi1_; }
    const Vec3& xi2() const noexcept { return xi2_; }
    const FilterCompensatorParams& params() const noexcept { return params_; }

private:
    void advance(const Mat3& R, const Vec3& filter_error, double h, const Vec3* tau_deficit) noexcept;

    Mat3 M_, M_inv_;
    FilterCompensatorParams params_;
    Vec3 xi1_{Vec3::Zero()}, xi2_{Vec3::Zero()};
    L1QuadraticSolver3 solver_;
    L1QuadraticSolver3 deficit_solver_;  // for M: the implicit step of (S-4')
    double solver_h_ = 0.0;  // h for which solver_ holds M + h K2
};

// Componentwise soft-threshold: sign(c) max(|c| - t, 0).
inline Vec3 soft_threshold(const Vec3& c, const Vec3& t) noexcept {
    Vec3 out;
    for (int i = 0; i < 3; ++i) {
        const double m = std::abs(c[i]) - t[i];
        out[i] = m > 0.0 ? (c[i] > 0.0 ? m : -m) : 0.0;
    }
    return out;
}

}  // namespace shipbs
