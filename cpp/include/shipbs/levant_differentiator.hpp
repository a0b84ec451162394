// Finite-time command filter (27) built on Levant's first-order differentiator,
// per component (S-2):  beta' = z,  z = -l1 sig^1/2(beta - alpha) + w,
// w' = -l2 sign(beta - alpha). Outputs beta ~ alpha and z ~ alpha'.
#pragma once

#include "shipbs/parameter_error.hpp"
#include "shipbs/types.hpp"

namespace shipbs {

struct LevantDifferentiatorParams {
    Vec3 l1{Vec3::Constant(200.0)};   // paper: 200
    Vec3 l2{Vec3::Constant(4000.0)};  // paper: 4000
    Discretization discretization = Discretization::Implicit;
};

ParameterCheck check(const LevantDifferentiatorParams& p);

struct FilterOutput {
    Vec3 beta;      // filtered command, ~ alpha
    Vec3 beta_dot;  // its derivative z, ~ alpha'
};

class LevantDifferentiator {
public:
    explicit LevantDifferentiator(const LevantDifferentiatorParams& params = {});

    // beta(0) = alpha0, w(0) = 0 (SPEC §5).
    void reset(const Vec3& alpha0) noexcept;

    // One sample of period h with input alpha (SPEC §8). Implicit: returns the
    // new beta and (beta+ - beta)/h. Explicit: returns the current beta and z,
    // then advances by forward Euler.
    FilterOutput step(const Vec3& alpha, double h) noexcept;

    const Vec3& beta() const noexcept { return beta_; }
    const Vec3& w() const noexcept { return w_; }
    const LevantDifferentiatorParams& params() const noexcept { return params_; }

private:
    LevantDifferentiatorParams params_;
    Vec3 beta_{Vec3::Zero()}, w_{Vec3::Zero()};
};

}  // namespace shipbs
