#include "shipbs/filter_compensator.hpp"

#include "shipbs/math.hpp"

namespace shipbs {

ParameterCheck check(const FilterCompensatorParams& p) {
    ParameterCheck c;
    detail::require_positive(c, "k1", p.k1);
    detail::require_positive(c, "k2", p.k2);
    detail::require_positive(c, "rho1", p.rho1);
    detail::require_positive(c, "rho2", p.rho2);
    return c;
}

FilterErrorCompensator::FilterErrorCompensator(const VesselModel& model,
                                               const FilterCompensatorParams& params)
    : M_(model.M()), M_inv_(model.M_inv()), params_(params) {
    check(params).throw_if_invalid();
    deficit_solver_.set_matrix(M_);
}

void FilterErrorCompensator::reset() noexcept {
    xi1_.setZero();
    xi2_.setZero();
}

void FilterErrorCompensator::advance(const Mat3& R, const Vec3& filter_error, double h,
                                     const Vec3* tau_deficit) noexcept {
    const FilterCompensatorParams& p = params_;
    if (p.discretization == Discretization::Explicit) {
        const Vec3 xi1_dot = -p.k1.cwiseProduct(xi1_) + R * filter_error + R * xi2_ -
                             p.rho1.cwiseProduct(sign(xi1_));                        // (S-3)
        const Vec3 force = tau_deficit ? Vec3(-R.transpose() * xi1_ - p.rho2.cwiseProduct(sign(xi2_)) +
                                              *tau_deficit)  // (S-4'), SPEC §12
                                       : Vec3(-p.k2.cwiseProduct(xi2_) - R.transpose() * xi1_ -
                                              p.rho2.cwiseProduct(sign(xi2_)));  // (S-4)
        const Vec3 xi2_dot = M_inv_ * force;
        xi1_ += h * xi1_dot;
        xi2_ += h * xi2_dot;
        return;
    }
    // (S-3) implicit: (1 + h k1) xi1+ + h rho1 Sign(xi1+) ∋ xi1 + h R (beta - alpha + xi2).
    const Vec3 c1 = xi1_ + h * (R * (filter_error + xi2_));
    xi1_ = soft_threshold(c1, h * p.rho1).cwiseQuotient(Vec3::Ones() + h * p.k1);
    // (S-4') implicit: M xi2+ + h rho2 Sign(xi2+) ∋ M xi2 - h R' xi1+ + h (tau - tau_demand).
    if (tau_deficit) {
        xi2_ = deficit_solver_.solve(M_ * xi2_ - h * (R.transpose() * xi1_) + h * *tau_deficit, h * p.rho2);
        return;
    }
    // (S-4) implicit, coupled through M: an exact 3-variable l1 problem.
    if (h != solver_h_) {
        solver_.set_matrix(M_ + h * Mat3(p.k2.asDiagonal()));
        solver_h_ = h;
    }
    xi2_ = solver_.solve(M_ * xi2_ - h * (R.transpose() * xi1_), h * p.rho2);
}

}  // namespace shipbs
