#include "shipbs/sensing/sensor.hpp"

#include <cmath>
#include <string>

#include "core/parameter_checks.hpp"
#include "shipbs/core/math.hpp"

namespace shipbs {

static void check_channel(ParameterCheck& c, const std::string& name, const SensorChannelParams& p, double dt) {
    if (!p.enabled) return;
    if (c.ok() && !(std::isfinite(p.rate) && p.rate >= 0.0)) {
        c.parameter = name + ".rate";
        c.message = c.parameter + " must be >= 0 and finite, got " + detail::format_value(p.rate);
    }
    if (c.ok() && p.rate > 0.0) {
        const double samples = 1.0 / (p.rate * dt);  // control samples per sensor sample
        if (!(std::abs(samples - std::round(samples)) <= 1e-9 * samples && std::round(samples) >= 1.0)) {
            c.parameter = name + ".rate";
            c.message = c.parameter + " must divide the control rate 1/dt = " + detail::format_value(1.0 / dt) +
                        " Hz, got " + detail::format_value(p.rate);
        }
    }
    detail::require_nonnegative(c, name + ".noise_std", p.noise_std);
    detail::require_finite(c, name + ".noise_std", p.noise_std);
    detail::require_finite(c, name + ".bias", p.bias);
    if (c.ok() && !(p.delay >= 0 && p.delay <= kMaxSensorDelay)) {
        c.parameter = name + ".delay";
        c.message = c.parameter + " must be in [0, " + std::to_string(kMaxSensorDelay) + "] samples, got " +
                    std::to_string(p.delay);
    }
    const DropoutParams& d = p.dropout;
    const std::string dn = name + ".dropout";
    for (const auto& [field, v] : {std::pair<const char*, double>{"period", d.period},
                                   {"start", d.start},
                                   {"duration", d.duration},
                                   {"rate", d.rate}}) {
        if (c.ok() && !(std::isfinite(v) && v >= 0.0)) {
            c.parameter = dn + "." + field;
            c.message = c.parameter + " must be >= 0 and finite, got " + detail::format_value(v);
        }
    }
    if (c.ok() && d.period > 0.0 && !(d.duration < d.period)) {
        c.parameter = dn + ".duration";
        c.message = c.parameter + " must be < dropout.period = " + detail::format_value(d.period) + ", got " +
                    detail::format_value(d.duration);
    }
}

ParameterCheck check(const SensorParams& p, double dt) {
    ParameterCheck c;
    detail::require_positive(c, "dt", dt);
#define SHIPBS_CHECK_SENSOR_CHANNEL(member, value, measured, on, wrapped, dropped, doc, unit) \
    check_channel(c, #member, p.member, dt);
    SHIPBS_SENSOR_CHANNELS(SHIPBS_CHECK_SENSOR_CHANNEL)
#undef SHIPBS_CHECK_SENSOR_CHANNEL
    return c;
}

static constexpr std::size_t index(SensorChannel c) { return static_cast<std::size_t>(c); }

// The heading as a compass reports it: component `i` of v wrapped by ssa (i < 0: none).
static void wrap_component(Vec3& v, int i) noexcept {
    if (i >= 0) v[i] = ssa(v[i]);
}

static int period_of(const SensorChannelParams& p, double dt) {
    return p.rate > 0.0 ? static_cast<int>(std::lround(1.0 / (p.rate * dt))) : 1;
}

Sensor::Sensor(const SensorParams& params, double dt) : params_(params), dt_(dt) {
    check(params, dt).throw_if_invalid();
#define SHIPBS_SENSOR_CHANNEL_SETUP(member, value, measured, on, wrapped, dropped, doc, unit) \
    channels_[index(SensorChannel::member)].p = params.member;
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_SETUP)
#undef SHIPBS_SENSOR_CHANNEL_SETUP
    for (Channel& c : channels_) c.period = period_of(c.p, dt);
    reset();
}

void Sensor::reset() noexcept {
    // Two streams: random dropouts do not change the noise of the samples that remain.
    noise_rng_.seed(params_.seed);
    dropout_rng_.seed(stream_seed(params_.seed, RandomStream::SensorDropouts));
    normal_.reset();
    uniform_.reset();
    for (Channel& c : channels_) c.random_burst_end = 0;
}

bool Sensor::in_dropout(Channel& c, std::size_t k) noexcept {
    const DropoutParams& d = c.p.dropout;
    if (d.duration <= 0.0) return false;
    const double t = static_cast<double>(k) * dt_;
    // A small tolerance so that a burst of 0.5 s at 1 ms is exactly 500 samples.
    const double eps = 1e-9 * dt_;
    bool dropped = false;
    if (d.period > 0.0 && t + eps >= d.start) {
        const double phase = std::fmod(t - d.start + eps, d.period);
        dropped = phase < d.duration;
    }
    if (d.rate > 0.0) {
        if (k < c.random_burst_end) {
            dropped = true;
        } else if (uniform_(dropout_rng_) < d.rate * dt_) {  // a burst starts here (Poisson, per sample)
            c.random_burst_end = k + static_cast<std::size_t>(std::llround(d.duration / dt_));
            dropped = dropped || k < c.random_burst_end;
        }
    }
    return dropped;
}

Sensor::Reading Sensor::read(Channel& c, std::size_t k, const Vec3& truth, Vec3& out) noexcept {
    if (!c.p.enabled) return Reading::None;
    const std::size_t size = c.history.size();
    c.history[k % size] = truth;
    // The random-burst draw happens every sample, so the schedule does not depend on the rate.
    const bool dropped = in_dropout(c, k);
    if (k % static_cast<std::size_t>(c.period) != 0) return Reading::None;
    if (dropped) return Reading::Dropped;
    const std::size_t delay = static_cast<std::size_t>(c.p.delay);
    const Vec3& delayed = c.history[(k >= delay ? k - delay : 0) % size];
    for (int i = 0; i < 3; ++i)
        out[i] = delayed[i] + c.p.bias[i] + (c.p.noise_std[i] > 0.0 ? c.p.noise_std[i] * normal_(noise_rng_) : 0.0);
    return Reading::Sample;
}

Status Sensor::sample(std::size_t k, const VesselState& x, Measurement& out) noexcept {
    // What each channel measures of x; a non-finite one changes nothing (no history, no draw).
    std::array<Vec3, kSensorChannelCount> truth;
    bool finite = true;
#define SHIPBS_SENSOR_CHANNEL_TRUTH(member, value, measured, on, wrapped, dropped, doc, unit) \
    truth[index(SensorChannel::member)] = (measured);                                         \
    finite = finite && (!params_.member.enabled || truth[index(SensorChannel::member)].allFinite());
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_TRUTH)
#undef SHIPBS_SENSOR_CHANNEL_TRUTH
    if (!finite) {
#define SHIPBS_SENSOR_CHANNEL_NONE(member, value, measured, on, wrapped, dropped, doc, unit) out.has_##member = false;
        SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_NONE)
#undef SHIPBS_SENSOR_CHANNEL_NONE
        return Status::NonFiniteInput;
    }
    // The channels in list order: the draws from the shared streams keep that order.
    Status status = Status::Ok;
#define SHIPBS_SENSOR_CHANNEL_READ(member, value, measured, on, wrapped, dropped, doc, unit) \
    {                                                                                        \
        const std::size_t i = index(SensorChannel::member);                                  \
        const Reading reading = read(channels_[i], k, truth[i], out.value);                  \
        out.has_##member = reading == Reading::Sample;                                       \
        if (out.has_##member && params_.wrap_heading) wrap_component(out.value, wrapped);    \
        if (reading == Reading::Dropped && status == Status::Ok) status = Status::dropped;   \
    }
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_READ)
#undef SHIPBS_SENSOR_CHANNEL_READ
    return status;
}

}  // namespace shipbs
