#include "shipbs/sim/simulated_plant.hpp"

#include "shipbs/core/math.hpp"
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
      total_(&disturbance, wave_drift(c.environment.wave_drift)),
      current_(c.environment.current),
      waves_(c.environment.waves, c.dt) {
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

Status SimulatedPlant::measure(Measurement& m) noexcept {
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

Status SimulatedPlant::advance(const Vec3& tau) noexcept {
    const double t = time();
    const Disturbance& d = total_.in_plant();
    const Status s = current_.active()
                         ? integrate(settings_.integrator, model_, d, current_, t, x_, tau, settings_.dt,
                                     settings_.substeps)
                         : integrate(settings_.integrator, model_, d, t, x_, tau, settings_.dt, settings_.substeps);
    if (s == Status::Ok) ++k_;  // integrate() leaves x unchanged on an error
    return s;
}

}  // namespace shipbs
