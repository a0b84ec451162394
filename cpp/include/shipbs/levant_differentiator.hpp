// Finite-time command filter (27) built on Levant's first-order differentiator,
// per component (S-2):  beta' = z,  z = -l1 sig^1/2(beta - alpha) + w,
// w' = -l2 sign(beta - alpha). Outputs beta ~ alpha and z ~ alpha'.
//
// Options against measurement noise (SPEC §11, docs/noise.md), all off by default:
//  - derivative = Integral outputs w in place of z: equal to z while sliding (so exact
//    noise-free), but w moves at most h l2 per sample, where z passes l1 sig^1/2 of the
//    noise straight through;
//  - scheduled gains: from (l1_initial, l2_initial) at reset to (l1, l2) at schedule_time;
//  - kind selects another filter: Levant's second-order differentiator (S-6), its filtering
//    form, or Farrell's linear second-order filter (S-7). These are implicit only.
#pragma once

#include "shipbs/parameter_error.hpp"
#include "shipbs/types.hpp"

namespace shipbs {

enum class CommandFilterKind : std::int32_t {
    Levant = 0,       // first order (S-2): the paper's
    SecondOrder = 1,  // Levant n = 2 (S-6) fed with alpha: beta = z0, beta' = z1
    Filtering = 2,    // (S-6) fed with the integral of alpha (Levant & Livne 2020): beta = z1, beta' = z2
    Linear = 3,       // Farrell et al. 2009: beta'' = -2 zeta omega beta' - omega^2 (beta - alpha)  (S-7)
};

enum class DerivativeEstimate : std::int32_t {
    Sliding = 0,   // z of (S-2): the paper's
    Integral = 1,  // w of (S-2)
};

struct LevantDifferentiatorParams {
    Vec3 l1{Vec3::Constant(200.0)};   // paper: 200
    Vec3 l2{Vec3::Constant(4000.0)};  // paper: 4000
    Discretization discretization = Discretization::Implicit;
    CommandFilterKind kind = CommandFilterKind::Levant;
    DerivativeEstimate derivative = DerivativeEstimate::Sliding;  // Levant only
    // Levant only: gains go geometrically from the initial ones (at reset) to l1, l2 (at
    // schedule_time, and after). schedule_time = 0: constant l1, l2.
    Vec3 l1_initial{Vec3::Constant(200.0)}, l2_initial{Vec3::Constant(4000.0)};
    double schedule_time = 0.0;
    Vec3 lipschitz{Vec3::Constant(1.0)};  // SecondOrder, Filtering: L of (S-6)
    Vec3 omega{Vec3::Constant(10.0)};     // Linear: natural frequency [rad/s]
    double zeta = 1.0;                    // Linear: damping ratio
};

ParameterCheck check(const LevantDifferentiatorParams& p);

// Levant's first-order gains from the Lipschitz bound L of alpha' (SPEC §11):
// l1 = c1 sqrt(L), l2 = c2 L with c1 = 1.5, c2 = 1.1.
inline constexpr double kLevantC1 = 1.5, kLevantC2 = 1.1;

struct FilterOutput {
    Vec3 beta;      // filtered command, ~ alpha
    Vec3 beta_dot;  // its derivative z, ~ alpha'
};

class LevantDifferentiator {
public:
    explicit LevantDifferentiator(const LevantDifferentiatorParams& params = {});

    // beta(0) = alpha0, w(0) = 0 (SPEC §5); the other kinds start at rest on alpha0.
    void reset(const Vec3& alpha0) noexcept;

    // One sample of period h with input alpha (SPEC §8). Implicit: returns the
    // new beta and (beta+ - beta)/h. Explicit: returns the current beta and z,
    // then advances by forward Euler.
    FilterOutput step(const Vec3& alpha, double h) noexcept;

    const Vec3& beta() const noexcept { return beta_; }
    const Vec3& w() const noexcept { return w_; }
    const LevantDifferentiatorParams& params() const noexcept { return params_; }

private:
    FilterOutput step_levant(const Vec3& alpha, double h) noexcept;

    LevantDifferentiatorParams params_;
    // Levant: beta, w. SecondOrder: z0, z1, z2. Filtering: z0 - integral of alpha, z1, z2.
    // Linear: beta, beta'.
    Vec3 beta_{Vec3::Zero()}, w_{Vec3::Zero()}, z2_{Vec3::Zero()};
    double elapsed_ = 0.0;  // since reset, for the gain schedule
};

}  // namespace shipbs
