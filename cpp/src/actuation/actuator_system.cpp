#include "shipbs/actuation/actuator_system.hpp"

#include <cmath>
#include <string>

namespace shipbs {

ParameterCheck check(const ActuatorSystemParams& p) {
    ParameterCheck c = check(p.actuators);
    if (c.ok() && !is_registered(p.allocator)) {
        c.parameter = "allocator";
        c.message = "allocator must be a registered allocator, got code " +
                    std::to_string(static_cast<std::int32_t>(p.allocator));
    }
    if (c.ok()) {
        AllocationParams a;
        a.B = Mat35::Identity();  // the weights only; B is checked with the actuators
        a.effort_weight = p.effort_weight;
        a.error_weight = p.error_weight;
        c = check(a);
    }
    if (!c.ok()) {
        c.parameter = "actuators." + c.parameter;
        c.message = "actuators." + c.message;
    }
    return c;
}

ActuatorSystem::ActuatorSystem(const ActuatorSystemParams& params)
    : params_(params),
      model_((check(params).throw_if_invalid(), params.actuators)),
      allocator_(params.allocator, allocation_params(model_, params.effort_weight, params.error_weight)) {}

Status ActuatorSystem::step(const Vec3& tau_command, const Vec3& nu, double h, ActuatorSystemOutput& out) noexcept {
    // A sample that fails changes no state: the commands are held, and out reports them.
    const auto hold = [&](Status s) {
        out.command = u_;
        out.allocation.status = s;
        out.tau = nu.allFinite() ? model_.tau(u_, nu) : Vec3::Zero();
        return s;
    };
    if (!tau_command.allFinite() || !nu.allFinite()) return hold(Status::NonFiniteInput);
    if (!(std::isfinite(h) && h > 0.0)) return hold(Status::InvalidTimeStep);
    const ForceBounds b = model_.force_bounds(u_, nu, h);
    const Status s = allocator_.allocate(tau_command, b.lower, b.upper, out.allocation,
                                         warm_ ? &working_set_ : nullptr);
    if (is_error(s)) return hold(s);  // e.g. bounds that overflow at an absurd nu
    const ActuatorCommand u = model_.commands(out.allocation.f, nu, u_, h);
    if (!u.allFinite()) return hold(Status::NonFiniteOutput);
    u_ = u;
    warm_ = s != Status::Ok;
    working_set_ = out.allocation.working_set;
    out.command = u_;
    out.tau = model_.tau(u_, nu);
    return s;
}

}  // namespace shipbs
