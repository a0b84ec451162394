#include "shipbs/actuation/allocation.hpp"

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "core/parameter_checks.hpp"

namespace shipbs {

ParameterCheck check(const AllocationParams& p) {
    ParameterCheck c;
    for (int i = 0; i < 5; ++i) {
        if (!(std::isfinite(p.effort_weight[i]) && p.effort_weight[i] > 0.0))
            detail::require_positive(c, "effort_weight[" + std::to_string(i) + "]", p.effort_weight[i]);
    }
    detail::require_positive(c, "error_weight", p.error_weight);
    detail::require_positive(c, "tie_break", p.tie_break);
    if (c.ok() && p.max_iterations < 5) {
        c.parameter = "max_iterations";
        c.message = "max_iterations must be >= 5, got " + std::to_string(p.max_iterations);
    }
    if (c.ok() && !p.B.allFinite()) {
        c.parameter = "B";
        c.message = "B must be finite";
    }
    if (c.ok()) {
        Eigen::FullPivLU<Mat35> lu(p.B);
        lu.setThreshold(1e-9);
        if (lu.rank() < 3) {
            c.parameter = "B";
            c.message = "B must have rank 3, got rank " + std::to_string(lu.rank());
        }
    }
    return c;
}

Mat53 weighted_pseudo_inverse(const Mat35& B, const Vec5& effort_weight) {
    const Vec5 w_inv = effort_weight.cwiseInverse();
    const Mat53 WiBt = w_inv.asDiagonal() * B.transpose();
    return WiBt * (B * WiBt).inverse();  // Fossen 2021 (11.38)
}

Status refuse_invalid_sample(const Mat35& B, const Vec3& tau, const Vec5& lower, const Vec5& upper,
                             AllocationResult& out) noexcept {
    const bool bounds_ok = lower.allFinite() && upper.allFinite() && (lower.array() <= upper.array()).all();
    if (tau.allFinite() && bounds_ok) return Status::Ok;
    out.iterations = 0;
    out.working_set.fill(0);
    out.f = bounds_ok ? Vec5(Vec5::Zero().cwiseMax(lower).cwiseMin(upper)) : Vec5(Vec5::Zero());
    out.tau = B * out.f;
    out.status = bounds_ok ? Status::NonFiniteInput : Status::InvalidActuatorBounds;
    return out.status;
}

bool delivers(const Mat35& B, const Vec5& f, const Vec3& tau) noexcept {
    const Vec3 residual = B * f - tau;
    const double size = 1.0 + tau.cwiseAbs().maxCoeff() + (B.cwiseAbs() * f.cwiseAbs()).maxCoeff();
    return residual.cwiseAbs().maxCoeff() <= 1e-11 * size;
}

}  // namespace shipbs
