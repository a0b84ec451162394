// A route of waypoints with speeds as a smooth, time-parametrised reference (SPEC §13).
//
// Construction: straight legs sailed at constant speed, joined at each inner waypoint
// by a turn that leaves the incoming leg `turn_distance` before the waypoint and
// joins the outgoing leg `turn_distance` after it; the route starts from rest and
// ends at rest with ramps of `ramp_time`. Every piece is a quintic Hermite polynomial
// in time per axis, matching position, velocity and zero acceleration at both ends:
// x_d, y_d are C2 (so the velocity and acceleration are continuous), the straight
// pieces are exactly straight, and the heading psi_d = atan2(y_d', x_d') (the path
// tangent, unwrapped) is C1 with a bounded, piecewise continuous psi_d''.
#pragma once

#include <vector>

#include "shipbs/guidance/route.hpp"
#include "shipbs/model/reference.hpp"

namespace shipbs {

struct WaypointTrajectoryParams {
    std::vector<Waypoint> waypoints;
    double turn_distance = 1.0;  // [m] where a turn leaves / joins the legs (shortened on short legs)
    double ramp_time = 10.0;     // [s] from rest to the first speed, and from the last to rest
};

ParameterCheck check(const WaypointTrajectoryParams& p);

class WaypointTrajectory final : public Reference {
public:
    // Throws InvalidParameter (a route too short for its ramps, a turn that would stop).
    explicit WaypointTrajectory(const WaypointTrajectoryParams& params);
    ReferenceSample at(double t) const noexcept override;  // held beyond both ends
    double duration() const noexcept { return pieces_.back().t0 + pieces_.back().T; }

private:
    struct Piece {
        double t0, T;
        Eigen::Matrix<double, 2, 6> c;  // x, y polynomial coefficients in (t - t0)
        double heading;                 // unwrapped tangent at the start
        bool straight;
    };
    std::vector<Piece> pieces_;
};

}  // namespace shipbs
