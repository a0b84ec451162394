// Traditional backstepping with FTDO compensation, (46) (SPEC §7):
//   alpha = R'(-k1 z1 + eta_d'),  z2 = nu - alpha,
//   tau = (C+D)nu + M alpha' - R' z1 - k2 z2 - d_hat,
//   alpha' = -S(r) alpha + R'(-k1 (R nu - eta_d') + eta_d'').
#pragma once

#include "shipbs/control/controller.hpp"

namespace shipbs {

class TraditionalBackstepping final : public Controller {
public:
    explicit TraditionalBackstepping(const VesselModel& model, const ControllerParams& params = {})
        : Controller(model, params) {
        check(ControllerKind::Traditional, params).throw_if_invalid();  // saturation-aware: refused
    }
    ControllerKind kind() const noexcept override { return ControllerKind::Traditional; }

protected:
    Status compute(const ControlInput& in, double h, const Vec3& d, const Vec3& coriolis_damping, bool first,
                   ControllerOutput& out) noexcept override;
};

}  // namespace shipbs
