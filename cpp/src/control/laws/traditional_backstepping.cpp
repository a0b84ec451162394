#include "shipbs/control/laws/traditional_backstepping.hpp"

#include "control/analytic_backstepping.hpp"

namespace shipbs {

Status TraditionalBackstepping::compute(const ControlInput& in, double, const Vec3& d, const Vec3& coriolis_damping,
                                        bool, ControllerOutput& out) noexcept {
    analytic_backstepping(model_, params_, nullptr, in, d, coriolis_damping, out);  // (46)
    return Status::Ok;
}

template <>
std::unique_ptr<Controller> make_law<ControllerKind::Traditional>(const VesselModel& model,
                                                                  const ControllerParams& params) {
    return std::make_unique<TraditionalBackstepping>(model, params);
}

}  // namespace shipbs
