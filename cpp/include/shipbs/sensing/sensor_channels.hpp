// The registered sensor channels, one line each:
//   X(member, value, measured, on, wrapped, dropped, "doc", "unit")
//   member    the channel: SensorParams::member (its SensorChannelParams), Measurement::has_member
//             (a sample arrived), Sensor::member_period() and SensorChannel::member; #member is its
//             name in Python and TOML (sensor={"pose": ...}, [sensor.pose]), in the bindings'
//             SENSOR_CHANNELS, the flat field names (pose_rate) and parameter errors ("pose.rate");
//   value     the Measurement member (a Vec3) that holds its sample;
//   measured  what it measures: a Vec3 expression of the VesselState `x` the sensor is given
//             (in parentheses when it has a comma);
//   on        the channel is on by default (SensorChannelParams::enabled);
//   wrapped   the component reported as ssa() when SensorParams::wrap_heading (a compass's
//             heading); -1: none;
//   dropped   the Status that Sensor::sample returns when a due sample fell in a dropout (Ok: none);
//   "doc"     its line in FieldsOf<SensorParams> (Python's docs, the TOML schema);
//   "unit"    the units of the sample's three components, for its log (below).
// From this list follow SensorParams' channel members, their field list and parameter check,
// the Measurement's values and flags, the Sensor's channels, sampling loop and periods, and the
// bindings' names, and the simulation log of the samples that arrived: SimulationLog::value_measured
// and its row "value_measured" in kSensingLogFields (sim/log_fields.hpp: SimulationResult, CSV, MCAP). The channels draw their noise and random dropouts from two shared streams in
// this order each sample, so a channel appended at the end leaves every existing one's numbers
// as they were while it is off (and shifts them once enabled). Recipe: docs/architecture.md,
// "A sensor channel" (tests/test_new_sensor_channel.py adds one).
#pragma once

// clang-format off
#define SHIPBS_SENSOR_CHANNELS(X)                                                                  \
    X(pose, eta, x.eta, true, 2, PoseDropout, "pose channel [x, y, psi]", "m, m, rad")             \
    X(velocity, nu, x.nu, false, -1, Ok, "velocity channel [u, v, r]; off by default", "m/s, m/s, rad/s") \
    /* a new channel: one line above this one (every line of the list ends in a backslash) */
// clang-format on
