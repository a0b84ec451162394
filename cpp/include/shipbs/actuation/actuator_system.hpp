// The actuator loop of CyberShip II (SPEC §12): a commanded tau is allocated to the
// generalised forces within what the actuators reach in one period, turned into
// propeller/tunnel speeds and rudder angles (rate- and magnitude-limited), and the
// tau those commands deliver is what drives the plant.
#pragma once

#include "shipbs/actuation/allocator.hpp"
#include "shipbs/actuation/cybership2_actuators.hpp"

namespace shipbs {

struct ActuatorSystemParams {
    CyberShip2ActuatorParams actuators{};
    Vec5 effort_weight{Vec5::Ones()};                // W of the allocation
    Vec3 error_weight{Vec3::Ones()};                 // Q of the allocation
    AllocatorKind allocator = AllocatorKind::BoxQp;  // a registered allocator (actuation/allocators.hpp)
};

ParameterCheck check(const ActuatorSystemParams& p);

struct ActuatorSystemOutput {
    ActuatorCommand command{ActuatorCommand::Zero()};  // [n1, n2, delta1, delta2, n3] after limits
    AllocationResult allocation{};                     // allocated f and B f
    Vec3 tau{Vec3::Zero()};                            // delivered by `command` at nu
};

class ActuatorSystem {
public:
    explicit ActuatorSystem(const ActuatorSystemParams& params = {});  // throws InvalidParameter

    void reset(const ActuatorCommand& u0 = ActuatorCommand::Zero()) noexcept {
        u_ = u0;
        warm_ = false;
        working_set_.fill(0);
    }

    // One period h: allocate tau_command at the measured velocity nu, update the commands.
    // Returns the allocation's status. A sample that fails changes no state: a non-finite
    // tau_command or nu (NonFiniteInput), an h that is not finite and > 0 (InvalidTimeStep),
    // bounds that are not finite at this nu (InvalidActuatorBounds, e.g. nu = 1e308) or
    // commands that would not be finite (NonFiniteOutput) hold the commands bit for bit.
    Status step(const Vec3& tau_command, const Vec3& nu, double h, ActuatorSystemOutput& out) noexcept;

    const ActuatorCommand& command() const noexcept { return u_; }
    const ActuatorSystemParams& params() const noexcept { return params_; }
    const CyberShip2Actuators& actuators() const noexcept { return model_; }
    const Allocator& allocator() const noexcept { return allocator_; }

private:
    ActuatorSystemParams params_;
    CyberShip2Actuators model_;
    Allocator allocator_;
    ActuatorCommand u_{ActuatorCommand::Zero()};
    // The last unattainable sample's working set: the next allocation starts from it.
    bool warm_ = false;
    WorkingSet working_set_{};
};

}  // namespace shipbs
