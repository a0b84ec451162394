// Waypoint trajectory (SPEC §13): passes along the legs at their speeds, starts and
// ends at rest, and its derivatives are consistent (central differences).
#include <doctest/doctest.h>

#include "test_support.hpp"

using namespace shipbs;

static WaypointTrajectoryParams square_route() {
    WaypointTrajectoryParams p;
    p.waypoints = {{0.0, 0.0, 0.15}, {6.0, 0.0, 0.1}, {6.0, 6.0, 0.2}, {0.0, 6.0, 0.15}, {0.0, 0.0, 0.0}};
    p.turn_distance = 0.6;
    p.ramp_time = 8.0;
    return p;
}

TEST_CASE("waypoint trajectory: starts and ends at rest, sails the straight parts at the leg speed") {
    const WaypointTrajectory traj(square_route());
    const ReferenceSample s0 = traj.at(0.0), s_end = traj.at(traj.duration() + 5.0);
    CHECK(s0.eta.head<2>().norm() == 0.0);
    CHECK(s0.eta_dot.norm() == 0.0);
    CHECK(s_end.eta.head<2>().norm() < 1e-9);
    CHECK(s_end.eta_dot.norm() == 0.0);
    // Middle of leg 0 (y = 0, heading 0) and of leg 1 (x = 6, heading pi/2, 0.1 m/s).
    int checked0 = 0, checked1 = 0;
    for (double t = 0.0; t < traj.duration(); t += 0.25) {
        const ReferenceSample s = traj.at(t);
        if (s.eta[0] > 1.5 && s.eta[0] < 5.0 && std::abs(s.eta[1]) < 1e-6) {
            CHECK(std::abs(s.eta[1]) < 1e-12);
            CHECK(s.eta_dot.head<2>().norm() == doctest::Approx(0.15).epsilon(1e-9));
            CHECK(s.eta[2] == doctest::Approx(0.0));
            ++checked0;
        }
        if (std::abs(s.eta[0] - 6.0) < 1e-9 && s.eta[1] > 1.0 && s.eta[1] < 5.0) {
            CHECK(s.eta_dot.head<2>().norm() == doctest::Approx(0.1).epsilon(1e-9));
            CHECK(s.eta[2] == doctest::Approx(kPi / 2.0));
            ++checked1;
        }
    }
    CHECK(checked0 > 50);
    CHECK(checked1 > 50);
}

TEST_CASE("waypoint trajectory: heading is the velocity direction and derivatives are consistent") {
    const WaypointTrajectory traj(square_route());
    const double h = 1e-3;
    double worst_v = 0.0, worst_a = 0.0, worst_heading = 0.0, prev_psi = traj.at(0.0).eta[2];
    for (double t = h; t < traj.duration() - h; t += 0.01) {
        const ReferenceSample a = traj.at(t - h), s = traj.at(t), b = traj.at(t + h);
        const Vec3 fd1 = (b.eta - a.eta) / (2.0 * h), fd2 = (b.eta_dot - a.eta_dot) / (2.0 * h);
        worst_v = std::max(worst_v, (fd1 - s.eta_dot).cwiseAbs().maxCoeff());
        worst_a = std::max(worst_a, (fd2 - s.eta_ddot).cwiseAbs().maxCoeff());
        if (s.eta_dot.head<2>().norm() > 1e-3)
            worst_heading = std::max(worst_heading, std::abs(ssa(s.eta[2] - std::atan2(s.eta_dot[1], s.eta_dot[0]))));
        CHECK(std::abs(s.eta[2] - prev_psi) < 0.05);  // unwrapped: no 2 pi jumps
        prev_psi = s.eta[2];
    }
    CHECK(worst_v < 1e-6);
    // psi'' is only piecewise continuous (jumps where a turn meets a leg): one sample of O(h).
    CHECK(worst_a < 5e-3);
    CHECK(worst_heading < 1e-9);
    // Three right turns of pi/2 (x north, y east): the unwrapped heading ends at 3 pi / 2.
    CHECK(traj.at(traj.duration()).eta[2] == doctest::Approx(1.5 * kPi).epsilon(1e-9));
}

TEST_CASE("waypoint trajectory: bad routes are rejected with the parameter named") {
    WaypointTrajectoryParams p = square_route();
    p.waypoints[1].speed = 0.0;
    CHECK(check(p).parameter == "waypoints[1].speed");
    p = square_route();
    p.waypoints.resize(1);
    CHECK(check(p).parameter == "waypoints");
    p = square_route();
    p.waypoints[2] = p.waypoints[1];
    CHECK(check(p).parameter == "waypoints[1]");
    p = square_route();
    p.ramp_time = 200.0;  // ramp longer than the first leg
    CHECK_THROWS_AS(WaypointTrajectory{p}, InvalidParameter);
    p = square_route();
    p.waypoints = {{0, 0, 0.1}, {5, 0, 0.1}, {0.2, 0.3, 0.1}, {0.2, 5, 0.1}};  // a hairpin
    CHECK_THROWS_AS(WaypointTrajectory{p}, InvalidParameter);
}
