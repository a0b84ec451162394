// Optional per-axis actuator magnitude and rate limits (SPEC §7; the paper's
// "future work"). Infinite limits (the default) disable them.
#pragma once

#include <limits>

#include "shipbs/parameter_error.hpp"
#include "shipbs/types.hpp"

namespace shipbs {

struct ActuatorLimits {
    Vec3 magnitude{Vec3::Constant(std::numeric_limits<double>::infinity())};  // |tau_i| <=  [N, N, N m]
    Vec3 rate{Vec3::Constant(std::numeric_limits<double>::infinity())};       // |dtau_i/dt| <= [per s]
};

ParameterCheck check(const ActuatorLimits& p);

// Clamps `tau` to the rate limit around `tau_prev` over h, then to the magnitude
// limit; returns Saturated if either limit changed it, else Ok. Limits that
// check() rejects (a limit <= 0 or NaN) or an h that is NaN or < 0: InvalidArgument,
// tau unchanged.
Status apply_limits(const ActuatorLimits& limits, const Vec3& tau_prev, double h, Vec3& tau) noexcept;

}  // namespace shipbs
