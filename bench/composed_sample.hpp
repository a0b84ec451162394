// The composed sample of the benchmarks and the allocation test (docs/benchmarks.md): the pose
// at 50 Hz (sigma 1e-3, 5-sample delay) into the EKF, the nonsingular law with the lab's tau
// box and command filter, allocation onto CyberShip II's actuators, the plant in a 0.05 m/s
// current with JONSWAP waves on the measured pose; ALOS path following on the 20 m square
// where a guidance is wanted. One definition, so that what is timed is what is checked.
#pragma once

#include "shipbs/shipbs.hpp"

namespace shipbs::composed {

inline ControllerParams controller_params() {
    ControllerParams p;
    p.limits.magnitude = Vec3(8.0, 3.0, 2.0);
    p.limits.bandwidth = Vec3::Constant(10.0);
    return p;
}

// The sensing, actuators, current and waves of the composed sample, set on `config`.
inline void configure(SimulationConfig& config) {
    config.sensing.enabled = true;
    config.sensing.sensor.pose.rate = 50.0;
    config.sensing.sensor.pose.noise_std = Vec3::Constant(1e-3);
    config.sensing.sensor.pose.delay = 5;
    config.drive_through_actuators = true;
    config.environment.current.speed = 0.05;
    config.environment.current.direction = 0.5;
    config.environment.waves.spectrum = WaveSpectrum::Jonswap;
    config.environment.waves.significant_height = 2.5;
}

// The goal route of docs/missions.md, ALOS with the C++ defaults.
inline LosGuidanceParams route() {
    LosGuidanceParams g;
    g.waypoints = {{0, 0, 0.15}, {20, 0, 0.15}, {20, 20, 0.15}, {0, 20, 0.15}, {0, 0, 0.15}};
    return g;
}

// The lab scale of shipbs.lab_scenario: (50)/50.
constexpr double kLabDisturbanceScale = 1.0 / 50.0;

}  // namespace shipbs::composed
