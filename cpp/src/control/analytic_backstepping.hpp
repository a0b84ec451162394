// The backstepping laws with an analytic alpha' (46), (47), shared by the traditional and
// singular laws (control/laws/).
#pragma once

#include "shipbs/control/controller.hpp"
#include "shipbs/detail/fixed_power.hpp"

namespace shipbs {

// Traditional backstepping (46) is (47) without its finite-time terms; `power` (sig^g)
// adds -s1 sig^g(z1) to alpha (15), its analytic derivative, and -s2 sig^g(z2) to tau (47).
void analytic_backstepping(const VesselModel& model, const ControllerParams& p, const FixedPower* power,
                           const ControlInput& in, const Vec3& d, const Vec3& coriolis_damping,
                           ControllerOutput& out) noexcept;

}  // namespace shipbs
