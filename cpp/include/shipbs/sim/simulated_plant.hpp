// The simulated plant (SPEC §8, §13): the one definition of what the closed-loop simulator
// (simulator.hpp) and the ROS plant node (python/shipbs/ros/vessel.py) sail. It owns the
// vessel model (1), the sea (an ocean current in the plant, wave motion on the measured
// pose, wave-drift loads added to the disturbance), the measurement (the Sensor, or the
// full state with the run's seeded noise) and the integrator. Per control sample k, at
// t = k dt: measure() once, then advance(tau) with tau held over [t, t + dt].
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>

#include "shipbs/core/math.hpp"
#include "shipbs/detail/normal_generator.hpp"
#include "shipbs/model/disturbance.hpp"
#include "shipbs/model/vessel_model.hpp"
#include "shipbs/plant/integrators.hpp"
#include "shipbs/sea/ocean_current.hpp"
#include "shipbs/sea/wave_drift.hpp"
#include "shipbs/sea/wave_motion.hpp"
#include "shipbs/sensing/sensor.hpp"

namespace shipbs {

struct SimulationConfig;  // simulator.hpp

class SimulatedPlant {
public:
    // Keeps a copy of the model and a reference to `disturbance` (it must outlive the plant
    // and its copies); reads dt, substeps, integrator, the noise, the sensing's sensor, the
    // environment and the seed of `config` (component seeds resolved as with_resolved_seeds).
    // Throws InvalidParameter on check(config). The wave drift is generated here. Starts at
    // rest at the origin: reset(x0) to start elsewhere.
    SimulatedPlant(const VesselModel& model, const Disturbance& disturbance, const SimulationConfig& config);

    // The true state to x0 at t = 0; noise, waves and sensor reseeded.
    void reset(const VesselState& x0) noexcept;

    // The measurement of the current sample (call once per sample, before advance): the wave
    // motion on the pose, the velocity over ground or through the water, then the Sensor or
    // the full state with the seeded noise. PoseDropout when a pose sample was due but lost.
    Status measure(Measurement& out) noexcept;

    // The plant over one dt with tau held (current and wave drift in it) and on to the next
    // sample. An error (NonFiniteInput, NonFiniteOutput, ...) changes no state, not the time.
    Status advance(const Vec3& tau) noexcept;

    // What the plant feels at t: the disturbance plus the wave drift.
    Vec3 disturbance_at(double t) const noexcept { return in_plant().at(t); }

    double time() const noexcept { return static_cast<double>(k_) * settings_.dt; }
    std::size_t sample_index() const noexcept { return k_; }
    const VesselState& state() const noexcept { return x_; }
    const VesselModel& model() const noexcept { return model_; }
    double dt() const noexcept { return settings_.dt; }

private:
    // What the integrator is given: the disturbance itself, or its sum with the wave drift
    // (shared and immutable, on the heap: a copy of the plant refers to the same one).
    const Disturbance& in_plant() const noexcept {
        return with_drift_ ? static_cast<const Disturbance&>(*with_drift_) : own_;
    }

    // What the samples read of the configuration.
    struct Settings {
        double dt;
        int substeps;
        Integrator integrator;
        Vec3 noise_eta_std, noise_nu_std;
        std::uint64_t seed;
        bool fast_noise;  // NoiseGenerator::Ziggurat
        bool wrap_measured_heading;
        bool velocity_through_water;
    };
    // The constructor's work, on the checked configuration with its seeds resolved.
    SimulatedPlant(const VesselModel& model, const Disturbance& disturbance, const SimulationConfig& resolved, int);

    Settings settings_;
    VesselModel model_;
    const Disturbance& own_;
    std::shared_ptr<const WaveDriftDisturbance> drift_;  // null without a wave drift
    std::optional<SumDisturbance> with_drift_;           // own_ + drift_
    OceanCurrent current_;
    WaveMotion waves_;
    std::optional<Sensor> sensor_;  // SimulationConfig::sensing.enabled; none otherwise
    VesselState x_;
    std::size_t k_ = 0;
    std::mt19937_64 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    Xoshiro256pp fast_rng_;
    ZigguratNormal ziggurat_;
};

// The two calls of every sample are defined here so that the simulator's step inlines them:
// out of line, the composed sample (shipbs_throughput --composed) ran 5 % slower per CPU second.

inline Status SimulatedPlant::measure(Measurement& m) noexcept {
    // SPEC §13: the wave motion is on the measured pose; a speed log measures nu - nu_c.
    const double t = time();
    const bool waves = waves_.active(), through_water = settings_.velocity_through_water;
    const Vec3 wave = waves ? waves_.step() : Vec3::Zero();
    const Vec3 nu_c = through_water ? current_.body_velocity(t, x_.eta[2]) : Vec3::Zero();
    if (sensor_) {
        const VesselState measured{waves ? Vec3(x_.eta + wave) : x_.eta, through_water ? Vec3(x_.nu - nu_c) : x_.nu};
        return sensor_->sample(k_, measured, m);
    }
    // The full state every sample, with the run's noise (added before the waves: the order of
    // earlier runs, kept bit for bit).
    const bool fast = settings_.fast_noise;
    const auto draw = [&]() noexcept { return fast ? ziggurat_(fast_rng_) : normal_(rng_); };
    for (int i = 0; i < 3; ++i) {  // draw order eta_i, nu_i per axis: fixed, seeds stay reproducible
        m.eta[i] = x_.eta[i] + (settings_.noise_eta_std[i] > 0.0 ? settings_.noise_eta_std[i] * draw() : 0.0);
        m.nu[i] = x_.nu[i] + (settings_.noise_nu_std[i] > 0.0 ? settings_.noise_nu_std[i] * draw() : 0.0);
    }
    if (waves) m.eta += wave;
    if (through_water) m.nu -= nu_c;
    if (settings_.wrap_measured_heading) m.eta[2] = ssa(m.eta[2]);
    m.has_pose = m.has_velocity = true;
    return Status::Ok;
}

inline Status SimulatedPlant::advance(const Vec3& tau) noexcept {
    const double t = time();
    const Disturbance& d = in_plant();
    const Status s = current_.active()
                         ? integrate(settings_.integrator, model_, d, current_, t, x_, tau, settings_.dt,
                                     settings_.substeps)
                         : integrate(settings_.integrator, model_, d, t, x_, tau, settings_.dt, settings_.substeps);
    if (s == Status::Ok) ++k_;  // integrate() leaves x unchanged on an error
    return s;
}

}  // namespace shipbs
