// One sample of the scalar super-twisting structure shared by the FTDO (S-1)
// and the Levant command filter (S-2):
//     x' = f - l1 sig^1/2(x - a) + w,     w' = -l2 sign(x - a),
// with input a, known drift f, held over one period h (SPEC §8).
#pragma once

#include <cmath>

#include "shipbs/math.hpp"
#include "shipbs/types.hpp"

namespace shipbs::detail {

// Implicit (backward) Euler with the set-valued sign, closed form (SPEC §8):
//   x+ = x + h (f - l1 sig^1/2(x+ - a) + w+),  w+ = w - h l2 Sign(x+ - a).
// With b = a - x - h (w + f): |b| <= h^2 l2 gives x+ = a exactly (sliding);
// otherwise x+ - a = -sign(b) s^2 with s^2 + h l1 s + h^2 l2 = |b|.
// Updates x and w; returns the derivative estimate x' = (x+ - x) / h.
inline double super_twisting_implicit(double& x, double& w, double a, double f, double l1, double l2,
                                      double h) noexcept {
    const double b = a - x - h * (w + f);
    const double h2l2 = h * h * l2;
    if (std::abs(b) <= h2l2) {
        const double x_dot = (a - x) / h;
        w += b / h;
        x = a;
        return x_dot;
    }
    const double hl1 = h * l1;
    const double c = std::abs(b) - h2l2;  // > 0 here
    // The positive root of s^2 + h l1 s = c, in the form without cancellation
    // (-hl1 + sqrt(...) loses digits when s << h l1, i.e. just outside sliding).
    // Where hl1^2 + 4c overflows (|b| near the largest double) the same root in hypot form.
    const double disc = hl1 * hl1 + 4.0 * c;
    const double s = std::isfinite(disc) ? 2.0 * c / (hl1 + std::sqrt(disc))
                                         : c / (0.5 * hl1 + std::hypot(0.5 * hl1, std::sqrt(c)));
    const double sb = sign(b);
    w += h * l2 * sb;
    const double x_dot = f + w + l1 * s * sb;
    x += h * x_dot;
    return x_dot;
}

// Forward Euler from the current values; returns x' evaluated before the update.
inline double super_twisting_explicit(double& x, double& w, double a, double f, double l1, double l2,
                                      double h) noexcept {
    const double e = x - a;
    const double x_dot = f - l1 * sig_half(e) + w;
    x += h * x_dot;
    w -= h * l2 * sign(e);
    return x_dot;
}

}  // namespace shipbs::detail
