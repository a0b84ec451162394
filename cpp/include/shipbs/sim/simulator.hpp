// Closed-loop simulation (SPEC §8): the onboard Autopilot (autopilot.hpp) run against the
// SimulatedPlant (simulated_plant.hpp). Each sample: the plant's measurement (the sea on it,
// then the Sensor or the full state with seeded noise), one Autopilot::step (estimator,
// reference or guidance, law, limits, allocation), and the plant advanced over the sample
// with what the autopilot's commands deliver held. One code path for every combination; the
// plant model may differ from the controller's. Logs go into caller-provided buffers.
#pragma once

#include <cstddef>
#include <cstdint>

#include "shipbs/actuation/actuator_system.hpp"
#include "shipbs/autopilot/autopilot.hpp"
#include "shipbs/control/controller.hpp"
#include "shipbs/core/seeds.hpp"
#include "shipbs/guidance/feedback_reference.hpp"
#include "shipbs/model/disturbance.hpp"
#include "shipbs/model/reference.hpp"
#include "shipbs/plant/integrators.hpp"
#include "shipbs/sea/environment.hpp"
#include "shipbs/sensing/sensor.hpp"
#include "shipbs/sim/run_metrics.hpp"
#include "shipbs/sim/simulated_plant.hpp"

namespace shipbs {

// Where the measurement noise comes from; both draw N(0, 1), from different streams.
enum class NoiseGenerator : std::int32_t {
    Standard = 0,  // std::normal_distribution on std::mt19937_64 (the stream of earlier runs and of `shipbs paper`)
    Ziggurat = 1,  // ZigguratNormal on Xoshiro256pp (the default): about 6x faster (docs/monte_carlo.md)
};

// Position-only sensing in the closed-loop simulator: off by default (the controller then
// gets eta and nu of every sample, with SimulationConfig's noise, as before).
struct SensingConfig {
    bool enabled = false;
    SensorParams sensor{};
    EstimatorConfig estimator{};
};

struct SimulationConfig {
    double dt = 1e-3;  // controller sample period h [s]
    int substeps = 1;  // plant steps per sample
    Integrator integrator = Integrator::RK4;
    double duration = 300.0;           // [s]; samples at t = k dt, k = 0 .. round(duration / dt)
    Vec3 noise_eta_std{Vec3::Zero()};  // measurement noise std on [x, y, psi]
    Vec3 noise_nu_std{Vec3::Zero()};   // measurement noise std on [u, v, r]
    // The run's seed: the measurement noise's, and every component seed left at kDerivedSeed
    // (sensor, waves, wave drift) is derived from it by stream_seed (core/seeds.hpp).
    std::uint64_t seed = 0;
    NoiseGenerator noise_generator = NoiseGenerator::Ziggurat;
    int decimation = 1;                  // log every decimation-th sample
    bool wrap_measured_heading = false;  // feed the controller ssa(psi), as a compass does
    bool stop_on_error = false;          // stop at the first error status
    // The run stops as diverged once any |eta_i| or |nu_i| of the plant exceeds this (or is
    // non-finite): a state of 1e80 m is as useless as NaN and would otherwise run to the end.
    double divergence_bound = 1e9;
    EnvironmentParams environment{};  // current, waves, wave drift (SPEC §13); default: calm water
    // Sensor + state estimator in front of the controller (docs/sensing.md); when enabled,
    // noise_*_std and wrap_measured_heading are not used (the sensor has its own).
    SensingConfig sensing{};
    // Drive the plant through CyberShip II's actuators (SPEC §12): the controller's tau is
    // allocated, and the plant receives the tau the actuator commands deliver (held over
    // the sample). Off (default): the plant receives the controller's tau.
    bool drive_through_actuators = false;
    ActuatorSystemParams actuators{};
};

ParameterCheck check(const SimulationConfig& c);
// The configuration with every component seed left at kDerivedSeed (sensor, waves, wave
// drift) derived from the run's seed (core/seeds.hpp).
SimulationConfig with_resolved_seeds(const SimulationConfig& c) noexcept;
// check(c), and c.dt within the controller's max_period.
ParameterCheck check(const SimulationConfig& c, const Controller& controller);

std::size_t sample_count(const SimulationConfig& c) noexcept;  // samples in a run
std::size_t log_count(const SimulationConfig& c) noexcept;     // rows a full log needs

// Row-major n x 3 buffers of at least `capacity` rows (n x 1 for t and status).
// A null pointer means "not logged"; a log without any buffer never stops a run. The
// logged status of a row is the most severe status since the previous row (error > warning
// > ok; the first of equal severity); the last row's status also covers every sample run
// after it.
struct SimulationLog {
    std::size_t capacity = 0;
    double* t = nullptr;
    double* eta = nullptr;
    double* nu = nullptr;
    double* eta_d = nullptr;
    double* tau = nullptr;
    double* tau_demand = nullptr;
    double* d = nullptr;
    double* d_hat = nullptr;
    double* z1 = nullptr;
    double* z2 = nullptr;
    double* alpha = nullptr;
    double* beta = nullptr;
    double* beta_dot = nullptr;
    double* xi1 = nullptr;
    double* xi2 = nullptr;
    double* omega1 = nullptr;
    double* omega2 = nullptr;
    double* eta_hat = nullptr;  // what the controller used: the estimate, or the measurement
    double* nu_hat = nullptr;
    double* d_est = nullptr;        // the state estimator's own disturbance estimate (0 without one)
    double* tau_applied = nullptr;  // what the plant received (tau unless drive_through_actuators)
    // Per sensor channel (sensing/sensor_channels.hpp), the sample that arrived (NaN when none):
    // <value>_measured, so eta_measured (pose) and nu_measured (velocity).
#define SHIPBS_SENSOR_CHANNEL_LOG_BUFFER(member, value, measured, on, wrapped, dropped, doc, unit) \
    double* value##_measured = nullptr;
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_LOG_BUFFER)
#undef SHIPBS_SENSOR_CHANNEL_LOG_BUFFER
    // The actuator commands (drive_through_actuators): n x 2, n x 2 and n x 1 buffers.
    double* propeller_speed = nullptr;  // [n1, n2] rev/s
    double* rudder_angle = nullptr;     // [delta1, delta2] rad
    double* tunnel_thruster = nullptr;  // [n3] rev/s
    std::int32_t* status = nullptr;
};

struct SimulationSummary {
    std::size_t samples = 0;  // samples run
    std::size_t rows = 0;     // rows written
    std::size_t ok = 0, saturated = 0, non_finite_input = 0, non_finite_output = 0, invalid_time_step = 0;
    std::size_t pose_dropout = 0, estimator_error = 0;
    std::size_t estimator_inconsistent = 0;  // EKF innovation beyond its NIS bound (S-16): a warning
    bool stopped_early = false;              // stop_on_error, a full log, or a diverged plant
    bool plant_diverged = false;             // plant state non-finite or beyond divergence_bound
    bool interrupted = false;                // a RunMonitor asked to stop
};

// Polled by run() every `poll_every` samples, never inside a sample: returning false stops
// the run (stopped_early and interrupted). The Python bindings check for Ctrl-C here.
class RunMonitor {
public:
    virtual ~RunMonitor() = default;
    virtual bool keep_going() noexcept = 0;
};

class ClosedLoopSimulator {
public:
    // Keeps references to controller, reference and disturbance (they must outlive
    // the simulator) and a copy of the plant; the Autopilot runs the controller. Throws
    // InvalidParameter on config, or if config.dt exceeds the controller's max_period.
    ClosedLoopSimulator(Controller& controller, const VesselModel& plant, const Reference& reference,
                        const Disturbance& disturbance, const SimulationConfig& config);

    // Plant to x0 at t = 0 (noise, waves and sensor reseeded), controller reset.
    void reset(const VesselState& x0) noexcept;

    // Optional: a reference that needs the measured pose (guidance, a reference model
    // run per sample); it replaces `reference` while set (nullptr: back to it). It must
    // outlive the simulator; reset() resets it at the initial pose.
    void set_feedback_reference(FeedbackReference* r) noexcept;

    // One sample: measure, one Autopilot::step, hold what it delivers and integrate to the
    // next sample. `out` is the law's output (also in last_output().control).
    Status step(ControllerOutput& out) noexcept;
    Status step() noexcept;

    // reset(x0) then every sample of the configured duration, logged into `log`.
    SimulationSummary run(const VesselState& x0, const SimulationLog& log, RunMonitor* monitor = nullptr,
                          std::size_t poll_every = 256) noexcept;
    // The same, every logged row also added to `metrics` (reset first): a log without any
    // buffer gives a scored run with no memory per sample.
    SimulationSummary run(const VesselState& x0, const SimulationLog& log, RunMetrics& metrics,
                          RunMonitor* monitor = nullptr, std::size_t poll_every = 256) noexcept;

    double time() const noexcept { return plant_.time(); }
    std::size_t sample_index() const noexcept { return plant_.sample_index(); }
    const VesselState& state() const noexcept { return plant_.state(); }
    // The last step's plant integration was rejected (non-finite); the state and the time are
    // those before it.
    bool plant_failed() const noexcept { return plant_failed_; }
    const SimulatedPlant& plant() const noexcept { return plant_; }
    // The configuration as run: component seeds resolved (no kDerivedSeed left).
    const SimulationConfig& config() const noexcept { return config_; }
    // What the controller was given in the last step(): measured pose and velocity, reference.
    const ControlInput& last_input() const noexcept { return autopilot_.last_input(); }
    // What the sensor (or the full-state measurement) delivered in the last step.
    const Measurement& last_measurement() const noexcept { return measurement_; }
    const AutopilotOutput& last_output() const noexcept { return autopilot_out_; }
    const Vec3& tau_applied() const noexcept { return tau_applied_; }  // of the last step
    const ActuatorSystem& actuators() const noexcept { return autopilot_.actuators(); }
    const Autopilot& autopilot() const noexcept { return autopilot_; }

private:
    SimulationSummary run_impl(const VesselState& x0, const SimulationLog& log, RunMetrics* metrics,
                               RunMonitor* monitor, std::size_t poll_every) noexcept;

    Controller& controller_;
    const Reference& reference_;
    SimulationConfig config_;
    SimulatedPlant plant_;       // the plant side of every sample: the measurement and the plant
    bool plant_failed_ = false;  // the last integration was rejected (non-finite plant)
    Autopilot autopilot_;
    Measurement measurement_{};
    AutopilotOutput autopilot_out_{};
    Vec3 tau_applied_{Vec3::Zero()};
};

}  // namespace shipbs
