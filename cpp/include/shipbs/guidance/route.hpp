// A route: waypoints in the earth frame (north x, east y) with the speed to sail on
// the leg that starts at each waypoint (SPEC §13). Shared by the time-parametrised
// waypoint trajectory and by LOS path following.
#pragma once

#include <vector>

#include "shipbs/core/parameter_error.hpp"
#include "shipbs/core/types.hpp"

namespace shipbs {

struct Waypoint {
    double x = 0.0, y = 0.0;  // [m]
    double speed = 0.0;       // [m/s] on the leg from this waypoint to the next (last: unused)
};

inline bool operator==(const Waypoint& a, const Waypoint& b) noexcept {
    return a.x == b.x && a.y == b.y && a.speed == b.speed;
}

// At least two waypoints, finite coordinates, consecutive waypoints apart, leg speeds > 0.
ParameterCheck check(const std::vector<Waypoint>& route);

}  // namespace shipbs
