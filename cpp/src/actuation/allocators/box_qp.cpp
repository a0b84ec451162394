#include "shipbs/actuation/allocators/box_qp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace shipbs {

ThrustAllocator::ThrustAllocator(const AllocationParams& params) : params_(params) {
    check(params).throw_if_invalid();
    const Mat35& B = params.B;
    P_ = weighted_pseudo_inverse(B, params.effort_weight);  // Fossen 2021 (11.38)
    // Null space of B, made W-orthonormal (Gram-Schmidt in <a, b> = a' W b).
    const Eigen::FullPivLU<Mat35> lu(B);
    Eigen::Matrix<double, 5, Eigen::Dynamic> K = lu.kernel();  // construction only: may allocate
    const auto inner = [&](const Vec5& a, const Vec5& b) { return a.dot(params.effort_weight.cwiseProduct(b)); };
    Vec5 n0 = K.col(0);
    n0 /= std::sqrt(inner(n0, n0));
    Vec5 n1 = K.col(1);
    n1 -= inner(n0, n1) * n0;
    n1 /= std::sqrt(inner(n1, n1));
    N_.col(0) = n0;
    N_.col(1) = n1;
    G_ = B.transpose() * params.error_weight.asDiagonal();
    H_ = G_ * B;
    H_.diagonal() += params.tie_break * params.effort_weight;
    // The attainable case's candidate lines and corners (see attainable()).
    const double n_scale = N_.cwiseAbs().maxCoeff();
    int k = 0;
    for (int i = 0; i < 5; ++i) {
        const double a0 = N_(i, 0), a1 = N_(i, 1), aa = a0 * a0 + a1 * a1;
        line_ok_[i] = aa > 1e-24 * n_scale * n_scale;
        foot_.row(i) = line_ok_[i] ? Eigen::RowVector2d(a0 / aa, a1 / aa) : Eigen::RowVector2d::Zero();
        for (int j = i + 1; j < 5; ++j, ++k) {
            const double c0 = N_(j, 0), c1 = N_(j, 1), det = a0 * c1 - a1 * c0;
            const bool ok = std::abs(det) > 1e-12 * std::sqrt(aa * (c0 * c0 + c1 * c1));
            corners_[k] = ok ? Corner{c1 / det, a1 / det, a0 / det, c0 / det, true} : Corner{0, 0, 0, 0, false};
        }
    }
    // The least-squares subproblems: H's free block inverted once per free set. H is
    // symmetric positive definite (mu W > 0), so is every principal block.
    for (int mask = 1; mask < 32; ++mask) {
        int idx[5], m = 0;
        for (int i = 0; i < 5; ++i)
            if (mask & (1 << i)) idx[m++] = i;
        Eigen::MatrixXd block(m, m);  // construction only: may allocate
        for (int r = 0; r < m; ++r)
            for (int c = 0; c < m; ++c) block(r, c) = H_(idx[r], idx[c]);
        const Eigen::MatrixXd inverse = block.ldlt().solve(Eigen::MatrixXd::Identity(m, m));
        Mat5& out = h_free_inverse_[static_cast<std::size_t>(mask)];
        out.setZero();
        for (int r = 0; r < m; ++r)
            for (int c = 0; c < m; ++c) out(idx[r], idx[c]) = inverse(r, c);
    }
}

// Attainable case: f = f_p + N z with f_p = P tau (W-orthogonal to N), so the effort is
// const + |z|^2 / 2 and the problem is the projection of z = 0 onto the polygon
// {z : lower - f_p <= N z <= upper - f_p}. Its minimiser is z = 0, the foot of the
// perpendicular on one of the 10 boundary lines, or one of the 40 line intersections:
// the feasible candidate of least norm. No feasible candidate: the polygon is empty.
bool ThrustAllocator::attainable(const Vec3& tau, const Vec5& lower, const Vec5& upper, Vec5& f) const noexcept {
    // A cheap necessary condition first (under rate limits most demands fail it): each
    // tau_r must lie in the range of B_r f over the box. Its margin (1e-9 of the sizes)
    // exceeds the round-off accepted below, so it never refuses what the search accepts.
    const Mat35& B = params_.B;
    const Vec5 magnitude = lower.cwiseAbs().cwiseMax(upper.cwiseAbs());
    const Vec3 reach = B.cwiseAbs() * magnitude;
    const double margin = 1e-9 * (1.0 + tau.cwiseAbs().maxCoeff() + reach.maxCoeff());
    for (int r = 0; r < 3; ++r) {
        const Vec5 lo_r = B.row(r).transpose().cwiseProduct(lower), hi_r = B.row(r).transpose().cwiseProduct(upper);
        if (tau[r] < lo_r.cwiseMin(hi_r).sum() - margin || tau[r] > lo_r.cwiseMax(hi_r).sum() + margin) return false;
    }
    const Vec5 fp = P_ * tau;
    Vec5 lo = lower - fp, hi = upper - fp, tol_lo, tol_hi;
    // Round-off tolerance of each side, from that side's own size: a far bound (1e12 where a
    // user means "none") must not widen the tolerance of the near one, which the clamp
    // below would then turn into an error in B f.
    for (int i = 0; i < 5; ++i) {
        tol_lo[i] = 1e-12 * (1.0 + std::abs(lower[i]) + std::abs(fp[i]));
        tol_hi[i] = 1e-12 * (1.0 + std::abs(upper[i]) + std::abs(fp[i]));
    }
    const auto feasible = [&](double z0, double z1) {
        for (int i = 0; i < 5; ++i) {
            const double v = N_(i, 0) * z0 + N_(i, 1) * z1;
            if (v < lo[i] - tol_lo[i] || v > hi[i] + tol_hi[i]) return false;
        }
        return true;
    };
    double best = std::numeric_limits<double>::infinity();
    double bz0 = 0.0, bz1 = 0.0;
    const auto consider = [&](double z0, double z1) {
        const double n2 = z0 * z0 + z1 * z1;
        if (n2 < best && feasible(z0, z1)) {
            best = n2;
            bz0 = z0;
            bz1 = z1;
        }
    };
    consider(0.0, 0.0);
    if (best > 0.0) {
        // Feet and corners from the coefficients built at construction (foot_, corners_).
        int k = 0;
        for (int i = 0; i < 5; ++i) {
            if (!line_ok_[i]) {  // f_i fixed by tau: checked by feasible()
                k += 4 - i;
                continue;
            }
            for (const double b : {lo[i], hi[i]}) consider(b * foot_(i, 0), b * foot_(i, 1));
            for (int j = i + 1; j < 5; ++j) {
                const Corner& c = corners_[static_cast<std::size_t>(k++)];
                if (!c.ok) continue;  // parallel
                for (const double b : {lo[i], hi[i]})
                    for (const double d : {lo[j], hi[j]}) consider(b * c.p0 - d * c.q0, d * c.p1 - b * c.q1);
            }
        }
    }
    if (!std::isfinite(best)) return false;
    f = (fp + N_.col(0) * bz0 + N_.col(1) * bz1).cwiseMax(lower).cwiseMin(upper);
    // Attainable means B f = tau: to round-off of the sizes involved, checked, not assumed.
    return delivers(params_.B, f, tau);
}

// Unattainable case: primal active-set method for the strictly convex box QP
// 1/2 f' H f + g' f (Nocedal & Wright 2006, Alg. 16.3, with bounds as the constraints).
// Returns the iterations used, or -1 if the bound was hit (f feasible, not optimal).
int ThrustAllocator::least_squares(const Vec3& tau, const Vec5& lower, const Vec5& upper, const WorkingSet* warm_start,
                                   Vec5& f, WorkingSet& working_set) const noexcept {
    const Vec5 g = -G_ * tau;
    // Start from the clamped unconstrained minimiser with the clamped ones as the working
    // set, or from the given working set (its free variables at the clamped minimiser):
    // either is a feasible start, which is all the method needs.
    const Vec5 x0 = h_free_inverse_[31] * (-g);
    int fixed[5];  // 0 free, -1 at lower, +1 at upper
    for (int i = 0; i < 5; ++i) {
        if (warm_start)
            fixed[i] = (*warm_start)[i] < 0 ? -1 : ((*warm_start)[i] > 0 ? 1 : 0);
        else
            fixed[i] = x0[i] < lower[i] ? -1 : (x0[i] > upper[i] ? 1 : 0);
        if (lower[i] == upper[i]) fixed[i] = -1;
        f[i] = fixed[i] < 0 ? lower[i] : (fixed[i] > 0 ? upper[i] : std::clamp(x0[i], lower[i], upper[i]));
    }
    const auto finish = [&](int result) {
        for (int i = 0; i < 5; ++i) working_set[i] = static_cast<std::int8_t>(fixed[i]);
        return result;
    };
    const double scale = 1.0 + H_.diagonal().maxCoeff() * (f.cwiseAbs().maxCoeff() + 1.0) + g.cwiseAbs().maxCoeff();
    for (int it = 1; it <= params_.max_iterations; ++it) {
        // Minimiser over the free variables F with the fixed ones held:
        // target_F = H_FF^-1 (-g - H held)_F, target = f elsewhere.
        Vec5 held = Vec5::Zero();
        int mask = 0;
        for (int i = 0; i < 5; ++i) {
            if (fixed[i] != 0)
                held[i] = f[i];
            else
                mask |= 1 << i;
        }
        const Vec5 target = h_free_inverse_[static_cast<std::size_t>(mask)] * (-g - H_ * held) + held;
        // Longest step towards it that stays in the box.
        double step = 1.0;
        int blocking = -1;
        for (int i = 0; i < 5; ++i) {
            if (fixed[i] != 0) continue;
            const double p = target[i] - f[i];
            if (p < 0.0 && target[i] < lower[i]) {
                const double s = (lower[i] - f[i]) / p;
                if (s < step) step = s, blocking = i;
            } else if (p > 0.0 && target[i] > upper[i]) {
                const double s = (upper[i] - f[i]) / p;
                if (s < step) step = s, blocking = i;
            }
        }
        if (blocking >= 0) {
            const Vec5 next = f + step * (target - f);
            for (int i = 0; i < 5; ++i)
                if (fixed[i] == 0) f[i] = std::clamp(next[i], lower[i], upper[i]);
            const bool to_upper = target[blocking] > upper[blocking];
            f[blocking] = to_upper ? upper[blocking] : lower[blocking];
            fixed[blocking] = to_upper ? 1 : -1;
            continue;
        }
        for (int i = 0; i < 5; ++i)
            if (fixed[i] == 0) f[i] = target[i];
        // Subspace minimiser: optimal if every fixed variable's multiplier has the right sign.
        const Vec5 grad = H_ * f + g;
        int release = -1;
        double worst = -1e-13 * scale;
        for (int i = 0; i < 5; ++i) {
            if (fixed[i] == 0 || lower[i] == upper[i]) continue;
            const double lambda = fixed[i] < 0 ? grad[i] : -grad[i];  // >= 0 at the optimum
            if (lambda < worst) worst = lambda, release = i;
        }
        if (release < 0) return finish(it);
        fixed[release] = 0;
    }
    return finish(-1);
}

Status ThrustAllocator::allocate(const Vec3& tau, const Vec5& lower, const Vec5& upper, AllocationResult& out,
                                 const WorkingSet* warm_start) const noexcept {
    out.iterations = 0;
    out.working_set.fill(0);
    if (const Status refused = refuse_invalid_sample(params_.B, tau, lower, upper, out); refused != Status::Ok)
        return refused;
    if (attainable(tau, lower, upper, out.f)) {
        out.status = Status::Ok;
    } else {
        const int it = least_squares(tau, lower, upper, warm_start, out.f, out.working_set);
        out.iterations = it < 0 ? params_.max_iterations : it;
        out.status = it < 0 ? Status::AllocationNotConverged : Status::Unattainable;
    }
    out.tau = params_.B * out.f;
    return out.status;
}

}  // namespace shipbs
