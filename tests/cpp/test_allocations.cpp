// Zero heap allocations in the real-time path (the real-time contract): global
// operator new/delete are replaced in this binary (hence its own executable) and
// counted around 1e5 samples of ClosedLoopSimulator::step for each controller.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>
#include <vector>

#include <shipbs/shipbs.hpp>

#include "allocation_counter.hpp"
#include "composed_sample.hpp"

namespace {
std::atomic<long> g_allocations{0};

void* counted_alloc(std::size_t n) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* counted_aligned_alloc(std::size_t n, std::align_val_t a) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    const std::size_t al = static_cast<std::size_t>(a);
    if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
    throw std::bad_alloc();
}
}  // namespace

long allocations_so_far() noexcept { return g_allocations.load(); }

void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    return std::malloc(n ? n : 1);
}
void* operator new(std::size_t n, std::align_val_t a) { return counted_aligned_alloc(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_aligned_alloc(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace shipbs;

namespace {
const ControllerKind kKinds[] = {ControllerKind::Traditional, ControllerKind::Singular, ControllerKind::Nonsingular,
                                 ControllerKind::NonsingularPaperLiteral};
}

TEST_CASE("the counter sees allocations (so a zero below means something)") {
    const long before = g_allocations.load();
    std::vector<double>* v = new std::vector<double>(100);
    delete v;
    CHECK(g_allocations.load() - before == 2);
}

TEST_CASE("zero allocations across 1e5 samples of ClosedLoopSimulator::step, per controller") {
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance;
    SimulationConfig config;
    config.noise_eta_std = Vec3(1e-3, 1e-3, 1e-4);  // exercise the noise path too
    config.noise_nu_std = Vec3(1e-3, 1e-3, 1e-4);
    for (ControllerKind kind : kKinds) {
        CAPTURE(std::string(to_string(kind)));
        ControllerParams p;
        p.limits.magnitude = Vec3(60.0, 60.0, 30.0);
        p.limits.rate = Vec3(1e4, 1e4, 1e4);
        auto controller = make_controller(kind, model, p);  // set-up: may allocate
        ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);
        VesselState x0;
        x0.eta = Vec3(-0.5, 0.6, kPi / 4.0);
        ControllerOutput out;
        const long before = g_allocations.load();
        sim.reset(x0);
        long errors = 0;
        for (int k = 0; k < 100000; ++k) errors += is_error(sim.step(out));
        const long during = g_allocations.load() - before;
        CHECK(during == 0);
        CHECK(std::isfinite(sim.state().eta[0]));
        MESSAGE(std::string(to_string(kind)), ": ", during, " allocations in 1e5 samples, ", errors, " error statuses");
    }
}

TEST_CASE("zero allocations: saturation-aware law driving the plant through the actuator loop") {
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance(1.0 / 30.0);
    SimulationConfig config;
    config.drive_through_actuators = true;        // allocation, commands, delivered tau every sample
    config.noise_eta_std = Vec3::Constant(1e-3);  // and the lab preset's noise
    config.noise_nu_std = Vec3::Constant(1e-3);
    ControllerParams p;
    p.limits.magnitude = Vec3(8.0, 3.0, 2.0);
    p.limits.bandwidth = Vec3::Constant(10.0);  // the command filter (S-10)
    p.saturation.enabled = true;
    p.saturation.beta_max = Vec3(0.5, 0.25, 0.5);
    p.saturation.beta_rate_max = Vec3(0.9, 0.27, 2.2);
    auto controller = make_controller(ControllerKind::Nonsingular, model, p);
    ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);
    VesselState x0;
    x0.eta = Vec3(-0.5, 0.6, kPi / 4.0);
    ControllerOutput out;
    const long before = g_allocations.load();
    sim.reset(x0);
    for (int k = 0; k < 100000; ++k) sim.step(out);
    CHECK(g_allocations.load() - before == 0);
    CHECK(sim.state().eta.allFinite());
    const ActuatorCommand& u = sim.actuators().command();
    CHECK(std::abs(u[0]) <= sim.actuators().actuators().params().propeller_speed_max);
    CHECK(std::abs(u[4]) <= sim.actuators().actuators().params().tunnel_speed_max);
}

TEST_CASE("zero allocations in run() with caller buffers, and in steps with faulty input") {
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance;
    SimulationConfig config;
    config.duration = 20.0;
    config.decimation = 10;
    const std::size_t n = log_count(config);
    std::vector<double> t(n), eta(3 * n), tau(3 * n), d_hat(3 * n);
    std::vector<std::int32_t> status(n);
    SimulationLog log;
    log.capacity = n;
    log.t = t.data();
    log.eta = eta.data();
    log.tau = tau.data();
    log.d_hat = d_hat.data();
    log.status = status.data();
    for (ControllerKind kind : kKinds) {
        auto controller = make_controller(kind, model);
        ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);
        VesselState x0;
        const long before = g_allocations.load();
        const SimulationSummary s = sim.run(x0, log);
        ControlInput in;
        ControllerOutput out;
        controller->reset();
        for (int k = 0; k < 1000; ++k) {
            in.eta = Vec3(k % 3 ? 0.1 * k : std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
            controller->step(in, k % 7 ? 1e-3 : -1.0, out);
        }
        CHECK(g_allocations.load() - before == 0);
        CHECK(s.rows == n);
    }
}

TEST_CASE("zero allocations in a mission: guidance, reference models, current and waves per sample") {
    const VesselModel model(cybership2());
    const PaperReference unused;
    WaveDriftParams drift_params;
    drift_params.mean = Vec3(0.2, 0.1, 0.0);
    drift_params.std = Vec3(0.05, 0.05, 0.01);
    const WaveDriftDisturbance drift(drift_params);  // set-up: allocates its samples
    SimulationConfig config;
    config.dt = 0.02;
    config.environment.current.speed = 0.05;
    config.environment.current.direction_amplitude = 0.3;
    config.environment.waves.significant_height = 2.0;
    config.environment.velocity_through_water = true;
    LosGuidanceParams g;
    g.waypoints = {{0, 0, 0.15}, {20, 0, 0.15}, {20, 20, 0.15}, {0, 20, 0.15}};
    const WaypointTrajectory trajectory({g.waypoints, 1.0, 10.0});
    for (LosMethod method : {LosMethod::Los, LosMethod::Ilos, LosMethod::Alos}) {
        g.method = method;
        PathFollowingReference path(g, ReferenceModelParams{}, config.dt);
        SetpointReference setpoints({1.0, 50.0}, {Vec3(1, 1, 0), Vec3(0, 2, 1)}, ReferenceModelParams{}, config.dt);
        for (FeedbackReference* feedback :
             {static_cast<FeedbackReference*>(&path), static_cast<FeedbackReference*>(&setpoints),
              static_cast<FeedbackReference*>(nullptr)}) {
            auto controller = make_controller(ControllerKind::Nonsingular, model);
            ClosedLoopSimulator sim(*controller, model, feedback ? static_cast<const Reference&>(unused) : trajectory,
                                    drift, config);
            sim.set_feedback_reference(feedback);
            ControllerOutput out;
            VesselState x0;
            x0.eta = Vec3(-0.3, 0.2, 0.1);
            const long before = g_allocations.load();
            sim.reset(x0);
            for (int k = 0; k < 20000; ++k) sim.step(out);
            CHECK(g_allocations.load() - before == 0);
            CHECK(std::isfinite(sim.state().eta[0]));
        }
    }
}

TEST_CASE("zero allocations across 1e5 samples with a sensor and each state estimator") {
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance;
    for (int variant = 0; variant < 4; ++variant) {
        // The EKF and the passive observer, each without and with the wave filter (the EKF's
        // with its q_b sized from a rate bound, S-17).
        const EstimatorKind kind = variant % 2 ? EstimatorKind::PassiveObserver : EstimatorKind::ExtendedKalmanFilter;
        const bool waves = variant >= 2;
        CAPTURE(std::string(to_string(kind)));
        CAPTURE(waves);
        SimulationConfig config;
        config.sensing.estimator.ekf.wave_filter = waves;
        config.sensing.estimator.observer.wave_filter = waves;
        if (waves) config.sensing.estimator.ekf.disturbance_rate = Vec3(1.9, 4.9, 1.3);
        config.sensing.enabled = true;
        config.sensing.sensor.pose.rate = 50.0;
        config.sensing.sensor.pose.noise_std = Vec3::Constant(1e-3);
        config.sensing.sensor.pose.delay = 5;
        config.sensing.sensor.pose.dropout = {30.0, 20.0, 0.5, 0.05};
        config.sensing.sensor.velocity.enabled = true;
        config.sensing.sensor.velocity.rate = 10.0;
        config.sensing.sensor.velocity.noise_std = Vec3::Constant(1e-2);
        config.sensing.estimator.kind = kind;
        auto controller = make_controller(ControllerKind::Nonsingular, model);
        ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);  // set-up: may allocate
        VesselState x0;
        x0.eta = Vec3(-0.5, 0.6, kPi / 4.0);
        ControllerOutput out;
        const long before = g_allocations.load();
        sim.reset(x0);
        long errors = 0;
        for (int k = 0; k < 100000; ++k) errors += is_error(sim.step(out));
        CHECK(g_allocations.load() - before == 0);
        CHECK(errors == 0);
        CHECK(std::isfinite(sim.state().eta[0]));
    }
}

TEST_CASE("a scored run without a log and with ziggurat noise allocates nothing") {
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance;
    SimulationConfig config;
    config.duration = 5.0;
    config.noise_eta_std = config.noise_nu_std = Vec3::Constant(1e-4);
    config.noise_generator = NoiseGenerator::Ziggurat;
    auto controller = make_controller(ControllerKind::Nonsingular, model);
    ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);
    RunMetrics metrics;
    ZigguratNormal::tables();  // the tables are built once, on first use
    const long before = g_allocations.load();
    const SimulationSummary s = sim.run(VesselState{}, SimulationLog{}, metrics);
    const RunScores scores = metrics.scores();
    CHECK(g_allocations.load() - before == 0);
    CHECK(s.samples == sample_count(config));
    CHECK(scores.rows == s.samples);
}

TEST_CASE("zero allocations in Autopilot::step: guidance, EKF, law, allocation onto the actuators") {
    const VesselModel model(cybership2());
    LosGuidanceParams g;
    g.waypoints = {{0, 0, 0.15}, {20, 0, 0.15}, {20, 20, 0.15}, {0, 20, 0.15}};
    PathFollowingReference path(g, ReferenceModelParams{}, 1e-3);
    for (EstimatorKind kind : {EstimatorKind::ExtendedKalmanFilter, EstimatorKind::PassiveObserver}) {
        AutopilotConfig config;
        config.use_estimator = true;
        config.estimator.kind = kind;
        config.use_actuators = true;
        config.controller.limits.magnitude = Vec3(8.0, 3.0, 2.0);
        config.controller.limits.bandwidth = Vec3::Constant(10.0);
        config.guidance = &path;
        Autopilot autopilot(model, config);  // set-up: allocates
        AutopilotOutput out;
        Measurement m;
        const long before = g_allocations.load();
        autopilot.reset(Vec3::Zero());
        long errors = 0;
        for (int k = 0; k < 100000; ++k) {
            m.has_pose = k % 20 == 0;
            m.eta = Vec3(1e-6 * k, 0.0, 0.0);
            errors += is_error(autopilot.step(1e-3 * k, m, out));
        }
        CHECK(g_allocations.load() - before == 0);
        CHECK(errors == 0);
        CHECK(out.command.allFinite());
    }
}

TEST_CASE("zero allocations in the composed sample: guidance, EKF at 50 Hz, law, actuators, current, waves") {
    const VesselModel model(cybership2());
    const PaperReference unused;
    const PaperDisturbance lab(composed::kLabDisturbanceScale);
    auto controller = make_controller(ControllerKind::Nonsingular, model, composed::controller_params());
    SimulationConfig config;
    composed::configure(config);
    const LosGuidanceParams g = composed::route();
    PathFollowingReference path(g, ReferenceModelParams{}, config.dt);
    ClosedLoopSimulator sim(*controller, model, unused, lab, config);
    sim.set_feedback_reference(&path);
    VesselState x0;
    x0.eta = Vec3(0.0, -0.5, 0.0);
    const long before = g_allocations.load();
    sim.reset(x0);
    long errors = 0;
    for (int k = 0; k < 100000; ++k) errors += is_error(sim.step());
    CHECK(g_allocations.load() - before == 0);
    CHECK(errors == 0);
    CHECK(std::isfinite(sim.state().eta[0]));
}
