#include "shipbs/control/laws/singular_backstepping.hpp"

#include "control/analytic_backstepping.hpp"

namespace shipbs {

Status SingularFiniteTimeBackstepping::compute(const ControlInput& in, double, const Vec3& d,
                                               const Vec3& coriolis_damping, bool, ControllerOutput& out) noexcept {
    analytic_backstepping(model_, params_, &power_, in, d, coriolis_damping, out);  // (15), (23), (47)
    return Status::Ok;
}

template <>
std::unique_ptr<Controller> make_law<ControllerKind::Singular>(const VesselModel& model,
                                                               const ControllerParams& params) {
    return std::make_unique<SingularFiniteTimeBackstepping>(model, params);
}

}  // namespace shipbs
