#include "shipbs/sim/simulator.hpp"

#include <cmath>
#include <limits>

#include "core/parameter_checks.hpp"
#include "shipbs/sim/log_fields.hpp"

namespace shipbs {

ParameterCheck check(const SimulationConfig& c) {
    ParameterCheck r;
    detail::require_positive(r, "dt", c.dt);
    detail::require_positive(r, "duration", c.duration);
    if (r.ok() && c.substeps < 1) {
        r.parameter = "substeps";
        r.message = "substeps must be >= 1, got " + std::to_string(c.substeps);
    }
    if (r.ok() && c.decimation < 1) {
        r.parameter = "decimation";
        r.message = "decimation must be >= 1, got " + std::to_string(c.decimation);
    }
    detail::require_positive(r, "divergence_bound", c.divergence_bound);
    if (r.ok()) r = check(c.actuators);
    detail::require_nonnegative(r, "noise_eta_std", c.noise_eta_std);
    detail::require_finite(r, "noise_eta_std", c.noise_eta_std);
    detail::require_nonnegative(r, "noise_nu_std", c.noise_nu_std);
    detail::require_finite(r, "noise_nu_std", c.noise_nu_std);
    if (r.ok()) {
        r = check(c.environment);
        if (!r.ok()) {
            r.parameter = "environment." + r.parameter;
            r.message = "environment." + r.message;
        }
    }
    if (r.ok() && c.sensing.enabled) {
        const ParameterCheck sensor = check(c.sensing.sensor, c.dt);
        if (!sensor.ok()) r = sensor;
    }
    if (r.ok() && !(c.duration / c.dt < 1e12)) {
        r.parameter = "duration";
        r.message = "duration / dt must be < 1e12, got " + detail::format_value(c.duration / c.dt);
    }
    return r;
}

ParameterCheck check(const SimulationConfig& c, const Controller& controller) {
    ParameterCheck r = check(c);
    if (r.ok() && c.dt > controller.params().max_period) {  // every sample would be TimeStepTooLarge
        r.parameter = "dt";
        r.message = "dt must be <= the controller's max_period " +
                    detail::format_value(controller.params().max_period) + ", got " + detail::format_value(c.dt);
    }
    return r;
}

std::size_t sample_count(const SimulationConfig& c) noexcept {
    return static_cast<std::size_t>(std::llround(c.duration / c.dt)) + 1;
}

std::size_t log_count(const SimulationConfig& c) noexcept {
    return (sample_count(c) - 1) / static_cast<std::size_t>(c.decimation) + 1;
}

SimulationConfig with_resolved_seeds(const SimulationConfig& c) noexcept {
    SimulationConfig r = c;
    r.sensing.sensor.seed = resolve_seed(c.sensing.sensor.seed, c.seed, RandomStream::SensorNoise);
    r.environment.waves.seed = resolve_seed(c.environment.waves.seed, c.seed, RandomStream::Waves);
    r.environment.wave_drift.seed = resolve_seed(c.environment.wave_drift.seed, c.seed, RandomStream::WaveDrift);
    return r;
}

// Validates before the members that need a valid config are built.
static SimulationConfig resolved(const SimulationConfig& c, const Controller& controller) {
    check(c, controller).throw_if_invalid();
    return with_resolved_seeds(c);
}

// The autopilot of a run: the simulator's controller, the sensing's estimator, the actuators.
static AutopilotConfig autopilot_config(const SimulationConfig& c, const Reference& reference) {
    AutopilotConfig a;
    a.dt = c.dt;
    a.use_estimator = c.sensing.enabled;
    a.estimator = c.sensing.estimator;
    a.use_actuators = c.drive_through_actuators;
    a.actuators = c.actuators;
    a.reference = &reference;
    return a;
}

ClosedLoopSimulator::ClosedLoopSimulator(Controller& controller, const VesselModel& plant, const Reference& reference,
                                         const Disturbance& disturbance, const SimulationConfig& config)
    : controller_(controller),
      reference_(reference),
      config_(resolved(config, controller)),
      plant_(plant, disturbance, config_),
      autopilot_(controller, autopilot_config(config_, reference)) {}

void ClosedLoopSimulator::set_feedback_reference(FeedbackReference* r) noexcept { autopilot_.set_guidance(r); }

void ClosedLoopSimulator::reset(const VesselState& x0) noexcept {
    plant_.reset(x0);
    plant_failed_ = false;
    autopilot_.reset(x0.eta);
    tau_applied_.setZero();
}

Status ClosedLoopSimulator::step(ControllerOutput& out) noexcept {
    const Status s = step();
    out = autopilot_out_.control;
    return s;
}

// Error beats warning beats ok.
static int severity(Status s) noexcept { return s == Status::Ok ? 0 : (is_error(s) ? 2 : 1); }

Status ClosedLoopSimulator::step() noexcept {
    const double t = time();
    const Status sensed = plant_.measure(measurement_);
    const Vec3 d_true = controller_.params().use_true_disturbance ? plant_.disturbance_at(t) : Vec3::Zero();
    Status s = autopilot_.step(t, measurement_, autopilot_out_, d_true);
    // The plant receives what the autopilot's commands deliver, held over the sample.
    tau_applied_ = autopilot_out_.tau_delivered;
    plant_failed_ = plant_.advance(tau_applied_) != Status::Ok;
    // The sensor's status beats the autopilot's when more severe (a PoseDropout over Ok), and its
    // error always: a true state it cannot measure (NonFiniteInput) is the cause of whatever the
    // autopilot then says of the missing sample (an estimator waiting for its first pose, ...).
    if (is_error(sensed) || severity(sensed) > severity(s)) s = sensed;
    return s;
}

static void put(double* buffer, std::size_t row, const Vec3& v) noexcept {
    if (buffer) {
        buffer[3 * row + 0] = v[0];
        buffer[3 * row + 1] = v[1];
        buffer[3 * row + 2] = v[2];
    }
}

// A log without any buffer (a metrics-only run) has no capacity to run out of. Its buffers
// are those of the log tables (log_fields.hpp), t and status.
static bool has_buffers(const SimulationLog& l) noexcept {
    if (l.t || l.status) return true;
    for (const LogField& f : kLogFields)
        if (l.*f.buffer) return true;
    for (const LogField& f : kSensingLogFields)
        if (l.*f.buffer) return true;
    for (const ActuatorLogField& f : kActuatorLogFields)
        if (l.*f.buffer) return true;
    return false;
}

// A sample that arrived, or NaN.
static Vec3 sample_or_nan(bool arrived, const Vec3& v) noexcept {
    return arrived ? v : Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
}

SimulationSummary ClosedLoopSimulator::run(const VesselState& x0, const SimulationLog& log, RunMonitor* monitor,
                                           std::size_t poll_every) noexcept {
    return run_impl(x0, log, nullptr, monitor, poll_every);
}

SimulationSummary ClosedLoopSimulator::run(const VesselState& x0, const SimulationLog& log, RunMetrics& metrics,
                                           RunMonitor* monitor, std::size_t poll_every) noexcept {
    return run_impl(x0, log, &metrics, monitor, poll_every);
}

SimulationSummary ClosedLoopSimulator::run_impl(const VesselState& x0, const SimulationLog& log, RunMetrics* metrics,
                                                RunMonitor* monitor, std::size_t poll_every) noexcept {
    SimulationSummary summary;
    reset(x0);
    if (metrics) metrics->reset();
    const std::size_t n = sample_count(config_);
    const std::size_t dec = static_cast<std::size_t>(config_.decimation);
    Status window = Status::Ok;  // most severe status since the last logged row
    const bool bounded = has_buffers(log);
    const ControllerOutput& out = autopilot_out_.control;
    const ControlInput& input = autopilot_.last_input();
    for (std::size_t k = 0; k < n; ++k) {
        const VesselState x = plant_.state();
        const double t = time();
        const Status s = step();
        switch (s) {
            case Status::Ok: ++summary.ok; break;
            case Status::Saturated: ++summary.saturated; break;
            case Status::NonFiniteInput: ++summary.non_finite_input; break;
            case Status::NonFiniteOutput: ++summary.non_finite_output; break;
            case Status::InvalidTimeStep:
            case Status::TimeStepTooLarge:  // cannot occur: dt <= max_period is checked at construction
            case Status::InvalidArgument: ++summary.invalid_time_step; break;
            case Status::PoseDropout: ++summary.pose_dropout; break;
            case Status::EstimatorInconsistent: ++summary.estimator_inconsistent; break;
            case Status::EstimatorNonFinite:
            case Status::EstimatorNoPose: ++summary.estimator_error; break;
            default: break;  // statuses that controllers do not return (ReferenceLimited)
        }
        if (severity(s) > severity(window)) window = s;
        ++summary.samples;
        if (k % dec == 0) {
            const std::size_t row = summary.rows;
            if (bounded && row >= log.capacity) {
                summary.stopped_early = true;
                break;
            }
            if (log.t) log.t[row] = t;
            put(log.eta, row, x.eta);
            put(log.nu, row, x.nu);
            put(log.eta_d, row, input.reference.eta);
            put(log.tau, row, out.tau);
            put(log.tau_demand, row, out.tau_demand);
            if (log.d || metrics) {
                const Vec3 d = plant_.disturbance_at(t);
                put(log.d, row, d);
                if (metrics) metrics->add(t, x.eta, input.reference.eta, out.tau, d, out.d_hat, window);
            }
            put(log.d_hat, row, out.d_hat);
            put(log.z1, row, out.z1);
            put(log.z2, row, out.z2);
            put(log.alpha, row, out.alpha);
            put(log.beta, row, out.beta);
            put(log.beta_dot, row, out.beta_dot);
            put(log.xi1, row, out.xi1);
            put(log.xi2, row, out.xi2);
            put(log.omega1, row, out.omega1);
            put(log.omega2, row, out.omega2);
            put(log.eta_hat, row, autopilot_out_.estimate.eta_hat);
            put(log.nu_hat, row, autopilot_out_.estimate.nu_hat);
            put(log.d_est, row, autopilot_out_.estimate.d_hat);
            put(log.tau_applied, row, tau_applied_);
#define SHIPBS_SENSOR_CHANNEL_LOG_WRITE(member, value, measured, on, wrapped, dropped, doc, unit) \
    if (log.value##_measured)                                                                     \
        put(log.value##_measured, row, sample_or_nan(measurement_.has_##member, measurement_.value));
            SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_LOG_WRITE)
#undef SHIPBS_SENSOR_CHANNEL_LOG_WRITE
            for (const ActuatorLogField& f : kActuatorLogFields)
                if (double* b = log.*f.buffer)
                    for (std::size_t i = 0; i < f.width; ++i)
                        b[f.width * row + i] = autopilot_out_.command[static_cast<Eigen::Index>(f.first + i)];
            if (log.status) log.status[row] = static_cast<std::int32_t>(window);
            window = Status::Ok;
            ++summary.rows;
        }
        const double bound = config_.divergence_bound;  // the negated test also catches NaN
        const VesselState& now = plant_.state();
        if (plant_failed_ || !(now.eta.cwiseAbs().maxCoeff() <= bound && now.nu.cwiseAbs().maxCoeff() <= bound)) {
            summary.plant_diverged = summary.stopped_early = true;
            break;
        }
        if (config_.stop_on_error && is_error(s)) {
            summary.stopped_early = true;
            break;
        }
        if (monitor && poll_every > 0 && (k + 1) % poll_every == 0 && !monitor->keep_going()) {
            summary.interrupted = summary.stopped_early = true;
            break;
        }
    }
    // Samples after the last row (the tail of a decimated run, or the sample that stopped
    // it) fold into that row's status, so no error is lost from the log.
    if (log.status && summary.rows > 0 &&
        severity(window) > severity(static_cast<Status>(log.status[summary.rows - 1])))
        log.status[summary.rows - 1] = static_cast<std::int32_t>(window);
    return summary;
}

}  // namespace shipbs
