#include "shipbs/levant_differentiator.hpp"

#include "shipbs/super_twisting.hpp"

namespace shipbs {

ParameterCheck check(const LevantDifferentiatorParams& p) {
    ParameterCheck c;
    detail::require_positive(c, "l1", p.l1);
    detail::require_positive(c, "l2", p.l2);
    return c;
}

LevantDifferentiator::LevantDifferentiator(const LevantDifferentiatorParams& params) : params_(params) {
    check(params).throw_if_invalid();
}

void LevantDifferentiator::reset(const Vec3& alpha0) noexcept {
    beta_ = alpha0;
    w_.setZero();
}

FilterOutput LevantDifferentiator::step(const Vec3& alpha, double h) noexcept {
    FilterOutput out;
    if (params_.discretization == Discretization::Implicit) {
        for (int i = 0; i < 3; ++i)
            out.beta_dot[i] = detail::super_twisting_implicit(beta_[i], w_[i], alpha[i], 0.0,
                                                              params_.l1[i], params_.l2[i], h);
        out.beta = beta_;
    } else {
        out.beta = beta_;
        for (int i = 0; i < 3; ++i)
            out.beta_dot[i] = detail::super_twisting_explicit(beta_[i], w_[i], alpha[i], 0.0,
                                                              params_.l1[i], params_.l2[i], h);
    }
    return out;
}

}  // namespace shipbs
