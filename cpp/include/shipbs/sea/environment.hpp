// The sea a simulation sails in (SPEC §13): an ocean current in the plant, first-order
// wave motion on the measured pose and slowly varying wave-drift loads added to the
// plant's disturbance (wave_drift.hpp). The defaults are calm water: a simulation without
// them is bit-identical to one that never heard of them.
#pragma once

#include "shipbs/sea/ocean_current.hpp"
#include "shipbs/sea/wave_drift.hpp"
#include "shipbs/sea/wave_motion.hpp"

namespace shipbs {

struct EnvironmentParams {
    OceanCurrentParams current{};
    WaveMotionParams waves{};
    // In the plant when its mean or std is not zero (WaveDriftParams::active); generated
    // once when the plant is built, over wave_drift.duration, held after it.
    WaveDriftParams wave_drift{};
    // The measured nu is the velocity through the water nu - nu_c (a speed log and a
    // rate gyro), not over ground; position and heading stay as measured.
    bool velocity_through_water = false;
};

ParameterCheck check(const EnvironmentParams& p);

}  // namespace shipbs
