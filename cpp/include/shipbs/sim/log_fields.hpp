// The one table of the simulator's (N, 3) logs: name, unit, meaning and the SimulationLog
// buffer of each. The Python bindings (_core.LOG_FIELDS), SimulationResult, its CSV header
// and docs/python.md all read this table; a buffer added to SimulationLog without a row here
// fails the static_assert below.
#pragma once

#include <cstddef>
#include <cstdint>

#include "shipbs/sim/simulator.hpp"

namespace shipbs {

struct LogField {
    const char* name;
    const char* unit;
    const char* description;
    double* SimulationLog::*buffer;
};

inline constexpr LogField kLogFields[] = {
    {"eta", "m, m, rad", "plant pose [x, y, psi] at t (true, before noise)", &SimulationLog::eta},
    {"nu", "m/s, m/s, rad/s", "plant body velocity [u, v, r] at t", &SimulationLog::nu},
    {"eta_d", "m, m, rad", "reference pose eta_d(t)", &SimulationLog::eta_d},
    {"tau", "N, N, N m", "command applied from t to t + dt (after limits)", &SimulationLog::tau},
    {"tau_demand", "N, N, N m", "the law's command before limits (may be non-finite)", &SimulationLog::tau_demand},
    {"d", "N, N, N m", "true disturbance d(t)", &SimulationLog::d},
    {"d_hat", "N, N, N m", "FTDO estimate of d", &SimulationLog::d_hat},
    {"z1", "m, m, rad", "position tracking error eta - eta_d (heading wrapped)", &SimulationLog::z1},
    {"z2", "m/s, m/s, rad/s", "velocity error nu - beta", &SimulationLog::z2},
    {"alpha", "m/s, m/s, rad/s", "virtual control alpha", &SimulationLog::alpha},
    {"beta", "m/s, m/s, rad/s", "command-filter output beta (= alpha without a filter)", &SimulationLog::beta},
    {"beta_dot", "m/s2, m/s2, rad/s2", "command-filter derivative beta'", &SimulationLog::beta_dot},
    {"xi1", "m, m, rad", "filter-error compensator state xi1", &SimulationLog::xi1},
    {"xi2", "m/s, m/s, rad/s", "filter-error compensator state xi2", &SimulationLog::xi2},
    {"omega1", "m, m, rad", "compensated error z1 - xi1", &SimulationLog::omega1},
    {"omega2", "m/s, m/s, rad/s", "compensated error z2 - xi2", &SimulationLog::omega2},
    {"tau_applied", "N, N, N m", "what the plant received: tau, or what the actuators delivered (SPEC §12)",
     &SimulationLog::tau_applied},
};
inline constexpr std::size_t kLogFieldCount = sizeof(kLogFields) / sizeof(kLogFields[0]);

// The logs of a run with a sensor and a state estimator (SimulationConfig::sensing): what the
// controller used, the estimator's own disturbance estimate and what each sensor channel measured. Python logs them by default
// only in such runs (or when named in `fields`).
inline constexpr LogField kSensingLogFields[] = {
    {"eta_hat", "m, m, rad", "pose the controller used: the estimate, or the measurement", &SimulationLog::eta_hat},
    {"nu_hat", "m/s, m/s, rad/s", "velocity the controller used: the estimate, or the measurement",
     &SimulationLog::nu_hat},
    {"d_est", "N, N, N m", "the state estimator's own disturbance estimate (0 without one)", &SimulationLog::d_est},
// One row per sensor channel (sensing/sensor_channels.hpp): its samples that arrived.
#define SHIPBS_SENSOR_CHANNEL_LOG_FIELD(member, value, measured, on, wrapped, dropped, doc, unit) \
    {#value "_measured", unit, "the " #member " sample that arrived (NaN when none)", &SimulationLog::value##_measured},
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_LOG_FIELD)
#undef SHIPBS_SENSOR_CHANNEL_LOG_FIELD
};
inline constexpr std::size_t kSensingLogFieldCount = sizeof(kSensingLogFields) / sizeof(kSensingLogFields[0]);

// The logs of a run through the actuators (SimulationConfig::drive_through_actuators): the
// autopilot's ActuatorCommand [n1, n2, delta1, delta2, n3] (SPEC §12), one buffer per kind of
// actuator, each (N, width) with the command's entries first .. first + width - 1. Python logs
// them by default only in such runs (or when named in `fields`).
struct ActuatorLogField {
    const char* name;
    const char* unit;
    const char* description;
    double* SimulationLog::*buffer;
    std::size_t first;  // the command entry of the buffer's first column
    std::size_t width;  // columns
};

inline constexpr ActuatorLogField kActuatorLogFields[] = {
    {"propeller_speed", "rev/s, rev/s", "main propeller speed commands [n1, n2] (after the actuator limits)",
     &SimulationLog::propeller_speed, 0, 2},
    {"rudder_angle", "rad, rad", "rudder angle commands [delta1, delta2] (after the limits)",
     &SimulationLog::rudder_angle, 2, 2},
    {"tunnel_thruster", "rev/s", "bow tunnel thruster speed command [n3] (after the limits)",
     &SimulationLog::tunnel_thruster, 4, 1},
};
inline constexpr std::size_t kActuatorLogFieldCount = sizeof(kActuatorLogFields) / sizeof(kActuatorLogFields[0]);

// The actuator table covers the whole command, each entry once.
constexpr bool covers_command(std::size_t k = 0, std::size_t next = 0) {
    return k == kActuatorLogFieldCount
               ? next == std::size_t(ActuatorCommand::RowsAtCompileTime)
               : kActuatorLogFields[k].first == next && covers_command(k + 1, next + kActuatorLogFields[k].width);
}
static_assert(covers_command(), "kActuatorLogFields must split ActuatorCommand in order (log_fields.hpp)");

// SimulationLog is capacity, t, one buffer per row of the three tables, and status.
static_assert(sizeof(SimulationLog) ==
                  sizeof(std::size_t) +
                      (kLogFieldCount + kSensingLogFieldCount + kActuatorLogFieldCount + 1) * sizeof(double*) +
                      sizeof(std::int32_t*),
              "a SimulationLog buffer has no row in kLogFields, kSensingLogFields or kActuatorLogFields "
              "(log_fields.hpp)");

}  // namespace shipbs
