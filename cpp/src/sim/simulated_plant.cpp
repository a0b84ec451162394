#include "shipbs/sim/simulated_plant.hpp"

#include "shipbs/sim/simulator.hpp"  // SimulationConfig

namespace shipbs {

// Validates before the members that need a valid config are built.
static SimulationConfig checked_and_resolved(const SimulationConfig& c) {
    check(c).throw_if_invalid();
    return with_resolved_seeds(c);
}

static std::shared_ptr<const WaveDriftDisturbance> wave_drift(const WaveDriftParams& p) {
    return p.active() ? std::make_shared<const WaveDriftDisturbance>(p) : nullptr;
}

SimulatedPlant::SimulatedPlant(const VesselModel& model, const Disturbance& disturbance, const SimulationConfig& config)
    : SimulatedPlant(model, disturbance, checked_and_resolved(config), 0) {}

SimulatedPlant::SimulatedPlant(const VesselModel& model, const Disturbance& disturbance, const SimulationConfig& c, int)
    : settings_{c.dt,
                c.substeps,
                c.integrator,
                c.noise_eta_std,
                c.noise_nu_std,
                c.seed,
                c.noise_generator == NoiseGenerator::Ziggurat,
                c.wrap_measured_heading,
                c.environment.velocity_through_water},
      model_(model),
      own_(disturbance),
      drift_(wave_drift(c.environment.wave_drift)),
      current_(c.environment.current),
      waves_(c.environment.waves, c.dt) {
    if (drift_) with_drift_.emplace(own_, *drift_);
    if (c.sensing.enabled) sensor_.emplace(c.sensing.sensor, c.dt);
    reset(VesselState{});
}

void SimulatedPlant::reset(const VesselState& x0) noexcept {
    x_ = x0;
    k_ = 0;
    rng_.seed(settings_.seed);
    normal_.reset();
    fast_rng_.seed(settings_.seed);
    waves_.reset();
    if (sensor_) sensor_->reset();
}

}  // namespace shipbs
