#include "shipbs/levant_differentiator.hpp"

#include <cmath>

#include "parameter_checks.hpp"
#include "super_twisting.hpp"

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

Status LevantDifferentiator::initial_state(const Vec3& alpha0, State& s) noexcept {
    if (!alpha0.allFinite()) return Status::NonFiniteInput;
    s = State{alpha0, Vec3::Zero()};
    return Status::Ok;
}

Status LevantDifferentiator::advance(const State& s, const Vec3& alpha, double h, State& next,
                                     FilterOutput& out) const noexcept {
    if (!(std::isfinite(h) && h > 0.0)) return Status::InvalidTimeStep;
    if (!alpha.allFinite()) return Status::NonFiniteInput;
    State x = s;
    FilterOutput y;
    if (params_.discretization == Discretization::Implicit) {
        for (int i = 0; i < 3; ++i)
            y.beta_dot[i] = detail::super_twisting_implicit(x.beta[i], x.w[i], alpha[i], 0.0, params_.l1[i],
                                                            params_.l2[i], h);
        y.beta = x.beta;
    } else {
        y.beta = x.beta;
        for (int i = 0; i < 3; ++i)
            y.beta_dot[i] = detail::super_twisting_explicit(x.beta[i], x.w[i], alpha[i], 0.0, params_.l1[i],
                                                            params_.l2[i], h);
    }
    if (!x.beta.allFinite() || !x.w.allFinite() || !y.beta_dot.allFinite()) return Status::NonFiniteOutput;
    next = x;
    out = y;
    return Status::Ok;
}

Status LevantDifferentiator::reset(const Vec3& alpha0) noexcept { return initial_state(alpha0, state_); }

Status LevantDifferentiator::step(const Vec3& alpha, double h, FilterOutput& out) noexcept {
    return advance(state_, alpha, h, state_, out);
}

}  // namespace shipbs
