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
    Vec3 beta{Vec3::Zero()};      // filtered command, ~ alpha
    Vec3 beta_dot{Vec3::Zero()};  // its derivative z, ~ alpha'
};

class LevantDifferentiator {
public:
    struct State {
        Vec3 beta{Vec3::Zero()}, w{Vec3::Zero()};
    };

    explicit LevantDifferentiator(const LevantDifferentiatorParams& params = {});

    // beta(0) = alpha0, w(0) = 0 (SPEC §5). NonFiniteInput leaves `s` as it was.
    static Status initial_state(const Vec3& alpha0, State& s) noexcept;

    // One sample of period h with input alpha from `s` into `next` and `out` (SPEC §8).
    // Implicit: out = the new beta and (beta+ - beta)/h. Explicit: out = the current
    // beta and z, then forward Euler. Pure: `s` is read only. Errors leave `next` and
    // `out` as they were: InvalidTimeStep (h not finite or <= 0), NonFiniteInput
    // (alpha), NonFiniteOutput (the new state or the output would not be finite).
    Status advance(const State& s, const Vec3& alpha, double h, State& next, FilterOutput& out) const noexcept;

    // The held state, committed only on Ok.
    Status reset(const Vec3& alpha0) noexcept;
    Status step(const Vec3& alpha, double h, FilterOutput& out) noexcept;

    const State& state() const noexcept { return state_; }
    const Vec3& beta() const noexcept { return state_.beta; }
    const Vec3& w() const noexcept { return state_.w; }
    const LevantDifferentiatorParams& params() const noexcept { return params_; }

private:
    LevantDifferentiatorParams params_;
    State state_;
};

}  // namespace shipbs
