// Singular finite-time backstepping, (15), (23), (47) (SPEC §7):
//   alpha = R'(-k1 z1 + eta_d' - s1 sig^g(z1)),
//   tau = (C+D)nu + M alpha' - R' z1 - k2 z2 - d_hat - s2 sig^g(z2),
//   alpha' = -S(r) alpha + R'(-k1 z1' + eta_d'' - s1 g |z1|^(g-1) .* z1'),  z1' = R nu - eta_d'.
// |z1|^(g-1) is unbounded as z1_i crosses 0: the singularity the paper shows.
// Implemented faithfully; a non-finite value is reported as NonFiniteOutput.
#pragma once

#include "shipbs/control/controller.hpp"
#include "shipbs/detail/fixed_power.hpp"

namespace shipbs {

class SingularFiniteTimeBackstepping final : public Controller {
public:
    explicit SingularFiniteTimeBackstepping(const VesselModel& model, const ControllerParams& params = {})
        : Controller(model, params) {
        check(ControllerKind::Singular, params).throw_if_invalid();  // saturation-aware: refused
    }
    ControllerKind kind() const noexcept override { return ControllerKind::Singular; }

protected:
    Status compute(const ControlInput& in, double h, const Vec3& d, const Vec3& coriolis_damping, bool first,
                   ControllerOutput& out) noexcept override;

private:
    FixedPower power_{params_.gamma};  // sig^gamma (params_ is checked by then)
};

}  // namespace shipbs
