// What a vessel measures (docs/sensing.md): the registered channels (sensor_channels.hpp: a
// pose sensor, motion capture or GNSS plus a compass, and an optional velocity sensor), each
// sampled at its own rate, with per-axis Gaussian noise, a constant bias, a constant delay and
// bursts of missing samples (dropouts). Seeded and allocation-free; the heading is wrapped as a
// compass gives it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>

#include "shipbs/core/parameter_error.hpp"
#include "shipbs/core/seeds.hpp"
#include "shipbs/core/types.hpp"
#include "shipbs/plant/integrators.hpp"
#include "shipbs/sensing/sensor_channels.hpp"

namespace shipbs {

// The longest delay a sensor channel supports, in control samples (the ring buffer's size).
inline constexpr int kMaxSensorDelay = 255;

// Bursts of missing samples: a deterministic schedule (a burst of `duration` every
// `period` seconds from `start`) and/or seeded random bursts starting at `rate` per second
// (Poisson), each of `duration` seconds.
struct DropoutParams {
    double period = 0.0;    // [s]; 0: no scheduled bursts
    double start = 0.0;     // [s] first scheduled burst
    double duration = 0.0;  // [s] length of each burst (scheduled and random)
    double rate = 0.0;      // [1/s] random bursts; 0: none
};

struct SensorChannelParams {
    bool enabled = true;
    double rate = 0.0;  // [Hz]; 0: every control sample. Must divide the control rate.
    Vec3 noise_std{Vec3::Zero()};
    Vec3 bias{Vec3::Zero()};  // added to every sample
    int delay = 0;            // [control samples] 0 .. kMaxSensorDelay
    DropoutParams dropout{};
};

inline SensorChannelParams channel_enabled(bool enabled) {
    SensorChannelParams c;
    c.enabled = enabled;
    return c;
}

inline SensorChannelParams disabled_channel() { return channel_enabled(false); }

// The registered channels, in list order: SensorChannel::pose, ::velocity, ...
enum class SensorChannel : int {
#define SHIPBS_SENSOR_CHANNEL_ENUM(member, value, measured, on, wrapped, dropped, doc, unit) member,
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_ENUM)
#undef SHIPBS_SENSOR_CHANNEL_ENUM
};

struct SensorChannelInfo {
    const char* name;  // SensorParams' member: the Python and TOML key
    bool enabled;      // on by default
};

// One entry per registered channel, in list order.
inline constexpr SensorChannelInfo kSensorChannels[] = {
#define SHIPBS_SENSOR_CHANNEL_INFO(member, value, measured, on, wrapped, dropped, doc, unit) {#member, on},
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_INFO)
#undef SHIPBS_SENSOR_CHANNEL_INFO
};
inline constexpr std::size_t kSensorChannelCount = std::size(kSensorChannels);

struct SensorParams {
    // One SensorChannelParams per registered channel: pose [x, y, psi], velocity [u, v, r] (off
    // by default), ...
#define SHIPBS_SENSOR_CHANNEL_MEMBER(member, value, measured, on, wrapped, dropped, doc, unit) \
    SensorChannelParams member = channel_enabled(on);
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_MEMBER)
#undef SHIPBS_SENSOR_CHANNEL_MEMBER
    bool wrap_heading = true;  // report ssa(psi), as a compass does
    // Noise stream; the random dropouts use stream_seed(seed, SensorDropouts). kDerivedSeed (the
    // default): in a simulation, derived from the run's seed (core/seeds.hpp).
    std::uint64_t seed = kDerivedSeed;
};

// Checks against the control period dt (a channel's rate must divide 1/dt).
ParameterCheck check(const SensorParams& p, double dt);

// One control sample's measurements, a value and a flag per registered channel (eta, nu, ...;
// has_pose, has_velocity, ...); a channel without a new sample has `has_* = false` and its
// value as it was.
struct Measurement {
#define SHIPBS_SENSOR_CHANNEL_VALUE(member, value, measured, on, wrapped, dropped, doc, unit) Vec3 value{Vec3::Zero()};
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_VALUE)
#undef SHIPBS_SENSOR_CHANNEL_VALUE
#define SHIPBS_SENSOR_CHANNEL_FLAG(member, value, measured, on, wrapped, dropped, doc, unit) bool has_##member = false;
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_FLAG)
#undef SHIPBS_SENSOR_CHANNEL_FLAG
};

class Sensor {
public:
    // Throws InvalidParameter naming the field and value.
    Sensor(const SensorParams& params, double dt);

    // Forget the history, reseed (noise and random dropouts).
    void reset() noexcept;

    // The measurements at control sample k (time k dt) of the true state x. Call once per
    // sample with k = 0, 1, 2, ... after reset(). Before `delay` samples have passed, a
    // delayed channel reports the state at k = 0. Returns PoseDropout when a pose sample
    // was due but fell in a dropout (the first channel's `dropped` status of the list), else
    // Ok; NonFiniteInput when what an enabled channel measures of x is not finite: then no
    // channel has a sample and nothing changes (no history, no random draw).
    Status sample(std::size_t k, const VesselState& x, Measurement& out) noexcept;

    const SensorParams& params() const noexcept { return params_; }
    // Control samples between two samples of a channel: period(SensorChannel::pose) or
    // pose_period(), velocity_period(), ...
    int period(SensorChannel c) const noexcept { return channels_[static_cast<std::size_t>(c)].period; }
#define SHIPBS_SENSOR_CHANNEL_PERIOD(member, value, measured, on, wrapped, dropped, doc, unit) \
    int member##_period() const noexcept { return period(SensorChannel::member); }
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_PERIOD)
#undef SHIPBS_SENSOR_CHANNEL_PERIOD

private:
    struct Channel {
        SensorChannelParams p;
        int period = 1;
        std::array<Vec3, kMaxSensorDelay + 1> history{};  // ring buffer of true values
        std::size_t random_burst_end = 0;                 // first sample after a random burst
    };
    enum class Reading { None, Sample, Dropped };
    Reading read(Channel& c, std::size_t k, const Vec3& truth, Vec3& out) noexcept;
    bool in_dropout(Channel& c, std::size_t k) noexcept;

    SensorParams params_;
    double dt_;
    std::array<Channel, kSensorChannelCount> channels_;  // in list order
    std::mt19937_64 noise_rng_, dropout_rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace shipbs
