#include "shipbs/levant_differentiator.hpp"

#include <cmath>

#include "shipbs/second_order_differentiator.hpp"
#include "shipbs/super_twisting.hpp"

namespace shipbs {

ParameterCheck check(const LevantDifferentiatorParams& p) {
    ParameterCheck c;
    detail::require_positive(c, "l1", p.l1);
    detail::require_positive(c, "l2", p.l2);
    if (p.schedule_time != 0.0) {
        detail::require_positive(c, "schedule_time", p.schedule_time);
        detail::require_positive(c, "l1_initial", p.l1_initial);
        detail::require_positive(c, "l2_initial", p.l2_initial);
    }
    detail::require_positive(c, "lipschitz", p.lipschitz);
    detail::require_positive(c, "omega", p.omega);
    detail::require_positive(c, "zeta", p.zeta);
    const int kind = static_cast<int>(p.kind);
    if (c.ok() && (kind < 0 || kind > 3)) {
        c.parameter = "kind";
        c.message = "kind must be a CommandFilterKind, got " + std::to_string(kind);
    }
    if (c.ok() && p.kind != CommandFilterKind::Levant && p.discretization != Discretization::Implicit) {
        c.parameter = "discretization";
        c.message = "discretization must be implicit for every filter kind but Levant";
    }
    return c;
}

LevantDifferentiator::LevantDifferentiator(const LevantDifferentiatorParams& params) : params_(params) {
    check(params).throw_if_invalid();
}

void LevantDifferentiator::reset(const Vec3& alpha0) noexcept {
    beta_ = alpha0;
    w_.setZero();
    z2_.setZero();
    if (params_.kind == CommandFilterKind::Filtering) {
        beta_.setZero();  // z0 - integral of alpha
        w_ = alpha0;      // z1 ~ alpha
    }
    elapsed_ = 0.0;
}

FilterOutput LevantDifferentiator::step_levant(const Vec3& alpha, double h) noexcept {
    const LevantDifferentiatorParams& p = params_;
    Vec3 l1 = p.l1, l2 = p.l2;
    if (p.schedule_time > 0.0 && elapsed_ < p.schedule_time) {
        const double q = elapsed_ / p.schedule_time;  // geometric interpolation in L
        for (int i = 0; i < 3; ++i) {
            l1[i] = p.l1_initial[i] * std::pow(p.l1[i] / p.l1_initial[i], q);
            l2[i] = p.l2_initial[i] * std::pow(p.l2[i] / p.l2_initial[i], q);
        }
    }
    elapsed_ += h;
    const bool integral = p.derivative == DerivativeEstimate::Integral;
    FilterOutput out;
    if (p.discretization == Discretization::Implicit) {
        for (int i = 0; i < 3; ++i) {
            out.beta_dot[i] = detail::super_twisting_implicit(beta_[i], w_[i], alpha[i], 0.0, l1[i], l2[i], h);
            if (integral) out.beta_dot[i] = w_[i];
        }
        out.beta = beta_;
    } else {
        out.beta = beta_;
        for (int i = 0; i < 3; ++i) {
            const double w_before = w_[i];
            out.beta_dot[i] = detail::super_twisting_explicit(beta_[i], w_[i], alpha[i], 0.0, l1[i], l2[i], h);
            if (integral) out.beta_dot[i] = w_before;
        }
    }
    return out;
}

FilterOutput LevantDifferentiator::step(const Vec3& alpha, double h) noexcept {
    FilterOutput out;
    switch (params_.kind) {
        case CommandFilterKind::Levant: return step_levant(alpha, h);
        case CommandFilterKind::SecondOrder:  // (S-6) on alpha: z0 = beta_, z1 = w_
            for (int i = 0; i < 3; ++i) {
                const double b = beta_[i] + h * w_[i] + h * h * z2_[i] - alpha[i];
                beta_[i] = alpha[i] + detail::second_order_implicit(b, w_[i], z2_[i], params_.lipschitz[i], h);
            }
            out.beta = beta_;
            out.beta_dot = w_;
            return out;
        case CommandFilterKind::Filtering:  // (S-6) on the integral of alpha, rectangle rule
            for (int i = 0; i < 3; ++i) {
                const double b = beta_[i] + h * w_[i] + h * h * z2_[i] - h * alpha[i];
                beta_[i] = detail::second_order_implicit(b, w_[i], z2_[i], params_.lipschitz[i], h);
            }
            out.beta = w_;
            out.beta_dot = z2_;
            return out;
        case CommandFilterKind::Linear:  // (S-7) by backward Euler, exact 2x2 solve
            for (int i = 0; i < 3; ++i) {
                const double om = params_.omega[i], z = params_.zeta;
                w_[i] = (w_[i] - h * om * om * (beta_[i] - alpha[i])) / (1.0 + 2.0 * z * om * h + om * om * h * h);
                beta_[i] += h * w_[i];
            }
            out.beta = beta_;
            out.beta_dot = w_;
            return out;
    }
    out.beta = beta_;
    out.beta_dot.setZero();
    return out;
}

}  // namespace shipbs
