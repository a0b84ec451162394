// Line-of-sight path following along a route of straight legs (SPEC §13):
//   LOS  (Fossen 2021 §12.4):               psi_d = pi_h - atan(y_e / Delta)
//   ILOS (Borhaug, Pavlov, Pettersen 2008): psi_d = pi_h - atan((y_e + kappa y_int) / Delta),
//                                           y_int' = Delta y_e / (Delta^2 + (y_e + kappa y_int)^2)
//   ALOS (Fossen, IEEE TCST 2023):          psi_d = pi_h - beta_hat - atan(y_e / Delta),
//                                           beta_hat' = gamma Delta y_e / sqrt(Delta^2 + y_e^2)
// pi_h is the leg's tangent, y_e the cross-track error (positive to starboard of the
// leg, i.e. to the right looking along it, x north / y east). The integral states are
// integrated by forward Euler once per sample. Switching to the next leg: when the
// vessel is inside the circle of acceptance of the leg's end waypoint, or (along-track
// switching) when its along-track distance passes the leg length minus that radius.
#pragma once

#include <vector>

#include "shipbs/core/types.hpp"
#include "shipbs/guidance/route.hpp"

namespace shipbs {

enum class LosMethod : std::int32_t { Los = 0, Ilos = 1, Alos = 2 };

const char* to_string(LosMethod m) noexcept;

// kappa and gamma default to the gains of docs/missions.md's goal route (CS2 at model scale),
// where both meet the steady cross-track goal (< 1 cm against a 0.05 m/s cross current). The
// one place these defaults live: the bindings and the mission file read them from here.
struct LosGuidanceParams {
    std::vector<Waypoint> waypoints;
    LosMethod method = LosMethod::Alos;
    double lookahead = 1.0;             // Delta [m], a few ship lengths (CS2: 1.255 m)
    double kappa = 0.075;               // ILOS integral gain (> 0)
    double gamma = 0.075;               // ALOS adaptation gain (> 0)
    double acceptance_radius = 0.5;     // [m] circle of acceptance
    bool along_track_switching = true;  // also switch when past (leg length - radius) along track
};

ParameterCheck check(const LosGuidanceParams& p);

struct GuidanceCommand {
    double heading = 0.0;      // psi_d [rad], unwrapped near the leg tangent
    double speed = 0.0;        // U_d [m/s]: the leg's speed, 0 once the route is done
    double cross_track = 0.0;  // y_e [m]
    double along_track = 0.0;  // [m] from the leg's start
    double path_angle = 0.0;   // pi_h [rad]
    int leg = 0;               // index of the leg being followed
    bool finished = false;     // inside the acceptance circle of the last waypoint
};

class LosGuidance {
public:
    explicit LosGuidance(const LosGuidanceParams& params);  // throws InvalidParameter
    void reset() noexcept;                                  // first leg, integral states zero
    // One sample at the measured position; h > 0 integrates the ILOS/ALOS state.
    // NonFiniteInput / InvalidTimeStep leave the state untouched and keep the last command.
    Status step(double x, double y, double h, GuidanceCommand& out) noexcept;

    double integral_state() const noexcept { return method_state_; }  // y_int (ILOS) or beta_hat (ALOS)
    const LosGuidanceParams& params() const noexcept { return params_; }

private:
    LosGuidanceParams params_;
    int leg_ = 0;
    bool finished_ = false;
    double method_state_ = 0.0;
    GuidanceCommand last_;
};

}  // namespace shipbs
