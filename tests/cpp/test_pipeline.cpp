// The one sample pipeline of the simulator: what the sensor measures (waves, speed log),
// the reference a run with a sensor follows, and logs bounded by the one log table.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "test_support.hpp"

using namespace shipbs;

namespace {
SimulationConfig sensing_config(double duration) {
    SimulationConfig c;
    c.duration = duration;
    c.sensing.enabled = true;
    c.sensing.sensor.pose.noise_std.setZero();
    c.sensing.sensor.wrap_heading = false;
    return c;
}
}  // namespace

TEST_CASE("a log holding only tau_applied stops at its capacity (no write past it)") {
    const VesselModel model(cybership2());
    auto controller = make_controller(ControllerKind::Nonsingular, model);
    const PaperReference reference;
    const PaperDisturbance disturbance;
    SimulationConfig config;
    config.duration = 0.1;  // 101 samples
    ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);
    const double sentinel = -12345.0;
    std::vector<double> buffer(3 * 101, sentinel);  // large enough that a bug is seen, not UB
    SimulationLog log;
    log.capacity = 10;
    log.tau_applied = buffer.data();
    const SimulationSummary s = sim.run(test::paper_initial_state(), log);
    CHECK(s.rows == 10);
    CHECK(s.stopped_early);
    for (std::size_t i = 3 * 10; i < buffer.size(); ++i) REQUIRE(buffer[i] == sentinel);
}

TEST_CASE("every buffer of the log tables bounds the log by its capacity") {
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance;
    SimulationConfig config = sensing_config(0.1);
    for (const LogField* table : {kLogFields, kSensingLogFields}) {
        const std::size_t count = table == kLogFields ? kLogFieldCount : kSensingLogFieldCount;
        for (std::size_t f = 0; f < count; ++f) {
            CAPTURE(std::string(table[f].name));
            auto controller = make_controller(ControllerKind::Nonsingular, model);
            ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);
            std::vector<double> buffer(3 * 101, 7.0);
            SimulationLog log;
            log.capacity = 5;
            log.*table[f].buffer = buffer.data();
            const SimulationSummary s = sim.run(test::paper_initial_state(), log);
            CHECK(s.rows == 5);
            for (std::size_t i = 3 * 5; i < buffer.size(); ++i) REQUIRE(buffer[i] == 7.0);
        }
    }
}

TEST_CASE("each actuator log is its slice of the autopilot's command, bounded by the capacity") {
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance;
    SimulationConfig config;
    config.duration = 0.1;  // 101 samples
    config.drive_through_actuators = true;
    const std::size_t rows = 5;
    // One simulator steps sample by sample, the other runs with every actuator buffer.
    auto stepped_controller = make_controller(ControllerKind::Nonsingular, model);
    ClosedLoopSimulator stepped(*stepped_controller, model, reference, disturbance, config);
    stepped.reset(test::paper_initial_state());
    std::vector<ActuatorCommand> commands;
    for (std::size_t k = 0; k < rows; ++k) {
        stepped.step();
        commands.push_back(stepped.last_output().command);
    }
    auto controller = make_controller(ControllerKind::Nonsingular, model);
    ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);
    std::vector<std::vector<double>> buffers;
    SimulationLog log;
    log.capacity = rows;
    for (const ActuatorLogField& f : kActuatorLogFields) {
        buffers.emplace_back(f.width * 101, 7.0);
        log.*f.buffer = buffers.back().data();
    }
    const SimulationSummary s = sim.run(test::paper_initial_state(), log);
    CHECK(s.rows == rows);
    for (std::size_t j = 0; j < kActuatorLogFieldCount; ++j) {
        const ActuatorLogField& f = kActuatorLogFields[j];
        CAPTURE(std::string(f.name));
        for (std::size_t k = 0; k < rows; ++k)
            for (std::size_t i = 0; i < f.width; ++i)
                REQUIRE(buffers[j][f.width * k + i] == commands[k][static_cast<Eigen::Index>(f.first + i)]);
        for (std::size_t i = f.width * rows; i < buffers[j].size(); ++i) REQUIRE(buffers[j][i] == 7.0);
    }
    CHECK(commands.back().cwiseAbs().maxCoeff() > 0.0);  // the actuators were driven
}

TEST_CASE("with a sensor, the reference is the feedback reference (set-points through the model)") {
    const VesselModel model(cybership2());
    auto controller = make_controller(ControllerKind::Nonsingular, model);
    const PaperReference unused;
    const ConstantDisturbance calm(Vec3::Zero());
    SimulationConfig config = sensing_config(5.0);
    config.dt = 0.01;
    const Vec3 target(1.0, 2.0, 0.5);
    SetpointReference setpoints({0.0}, {target}, ReferenceModelParams{}, config.dt);
    // The same reference model run alone: what eta_d must be.
    ThirdOrderReferenceModel alone(ReferenceModelParams{}, config.dt);
    ClosedLoopSimulator sim(*controller, model, unused, calm, config);
    sim.set_feedback_reference(&setpoints);
    const std::size_t n = log_count(config);
    std::vector<double> eta_d(3 * n);
    SimulationLog log;
    log.capacity = n;
    log.eta_d = eta_d.data();
    VesselState x0;
    sim.run(x0, log);
    alone.reset(x0.eta);
    for (std::size_t k = 0; k < n; ++k) {
        for (int i = 0; i < 3; ++i) REQUIRE(eta_d[3 * k + i] == alone.output().eta[i]);
        alone.step(target);
    }
}

TEST_CASE("an AutopilotConfig is checked once: one of reference and guidance, both named when both are given") {
    const VesselModel model(cybership2());
    const PaperReference ref;
    SetpointReference setpoints({0.0}, {Vec3(1.0, 0.0, 0.0)}, ReferenceModelParams{}, 1e-3);
    AutopilotConfig c;
    CHECK(check(c, model).parameter == "guidance");  // neither
    c.reference = &ref;
    c.guidance = &setpoints;
    const ParameterCheck both = check(c, model);
    CHECK(both.parameter == "reference");
    CHECK(both.message.find("reference and guidance") != std::string::npos);
    CHECK_THROWS_AS(Autopilot(model, c), InvalidParameter);
    c.guidance = nullptr;
    c.use_estimator = true;
    c.estimator.ekf.q_b[1] = -1.0;
    CHECK(check(c, model).parameter.rfind("estimator.", 0) == 0);
    c.estimator.ekf.q_b[1] = 1.0;
    CHECK(check(c, model).ok());
    // An unregistered estimator kind is refused by name (not checked as the passive observer).
    c.estimator.kind = static_cast<EstimatorKind>(99);
    const ParameterCheck unknown = check(c, model);
    CHECK(unknown.parameter == "estimator.kind");
    CHECK(unknown.message.find("99") != std::string::npos);
}

TEST_CASE("the Autopilot without an estimator holds tau on a missing sample, as the law does for a dropped one") {
    const VesselModel model(cybership2());
    const PaperReference ref;
    AutopilotConfig c;
    c.reference = &ref;
    Autopilot ap(model, c);
    ap.reset(Vec3::Zero());
    AutopilotOutput out;
    Measurement m;
    m.has_pose = m.has_velocity = true;
    m.eta = Vec3(-0.5, 0.6, kPi / 4.0);
    CHECK(ap.step(0.0, m, out) != Status::NonFiniteInput);
    const Vec3 held = out.control.tau;
    m.has_velocity = false;
    CHECK(ap.step(1e-3, m, out) == Status::NonFiniteInput);
    CHECK(out.control.tau == held);
}

TEST_CASE("sample_status: an error beats a warning beats Ok, the estimator's warning beats the law's") {
    CHECK(sample_status(Status::Ok, Status::Ok) == Status::Ok);
    CHECK(sample_status(Status::Ok, Status::Saturated) == Status::Saturated);
    CHECK(sample_status(Status::EstimatorInconsistent, Status::Ok) == Status::EstimatorInconsistent);
    CHECK(sample_status(Status::EstimatorInconsistent, Status::Saturated) == Status::EstimatorInconsistent);
    CHECK(sample_status(Status::EstimatorInconsistent, Status::NonFiniteOutput) == Status::NonFiniteOutput);
    CHECK(sample_status(Status::EstimatorNoPose, Status::NonFiniteInput) == Status::EstimatorNoPose);
    CHECK(sample_status(Status::Ok, Status::NonFiniteInput) == Status::NonFiniteInput);
}

TEST_CASE("an inconsistent EKF reaches the closed-loop statuses, also while the law saturates") {
    // A NIS bound of 1 (a chi-square(3) innovation exceeds it ~80 % of the time) makes most
    // corrections inconsistent; the tau box makes the law report Saturated meanwhile. Each
    // sample's expected status is worked out from the EKF's own NIS and the applied tau.
    const VesselModel model(cybership2());
    ControllerParams p;
    p.limits.magnitude = Vec3(8.0, 3.0, 2.0);
    auto controller = make_controller(ControllerKind::Nonsingular, model, p);
    const PaperReference ref;
    const PaperDisturbance d;
    SimulationConfig config;
    config.duration = 5.0;
    config.sensing.enabled = true;
    config.sensing.sensor.pose.rate = 50.0;
    config.sensing.sensor.pose.noise_std = Vec3::Constant(1e-3);
    config.sensing.estimator.ekf.nis_bound = 1.0;
    ClosedLoopSimulator sim(*controller, model, ref, d, config);
    sim.reset(test::paper_initial_state());
    const auto* ekf = dynamic_cast<const ExtendedKalmanFilter*>(sim.autopilot().estimator());
    REQUIRE(ekf != nullptr);
    std::size_t inconsistent = 0, while_saturated = 0;
    for (std::size_t k = 0; k < sample_count(config); ++k) {  // the samples run() runs
        const Status s = sim.step();
        const AutopilotOutput& out = sim.last_output();
        const bool bad = out.estimate.corrected && ekf->last_nis() > config.sensing.estimator.ekf.nis_bound;
        CAPTURE(k);
        CAPTURE(static_cast<int>(s));
        REQUIRE((s == Status::EstimatorInconsistent) == bad);
        if (!bad) continue;
        ++inconsistent;
        if ((out.control.tau.cwiseAbs() - p.limits.magnitude).maxCoeff() >= 0.0) ++while_saturated;
    }
    CHECK(inconsistent > 100);  // 250 pose samples in 5 s
    CHECK(while_saturated > 0);

    // The run's log and summary carry it.
    sim.reset(test::paper_initial_state());
    std::vector<std::int32_t> status(log_count(config));
    SimulationLog log;
    log.capacity = status.size();
    log.status = status.data();
    const SimulationSummary summary = sim.run(test::paper_initial_state(), log);
    CHECK(summary.estimator_inconsistent == inconsistent);
    CHECK(std::count(status.begin(), status.end(), static_cast<std::int32_t>(Status::EstimatorInconsistent)) ==
          static_cast<std::ptrdiff_t>(inconsistent));
}

TEST_CASE("a true state the sensor cannot measure is the step's error, beating the autopilot's status") {
    // The velocity channel on and a non-finite true nu: the sensor returns NonFiniteInput with no
    // sample, and the autopilot reports what follows (its EKF, just reset, has no pose to start
    // from). The step reports the cause: before, the sensor's error was dropped.
    const VesselModel model(cybership2());
    auto controller = make_controller(ControllerKind::Nonsingular, model);
    const PaperReference reference;
    const PaperDisturbance disturbance;
    SimulationConfig config = sensing_config(0.1);
    config.sensing.sensor.velocity.enabled = true;
    ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);
    VesselState x0 = test::paper_initial_state();
    x0.nu[1] = std::numeric_limits<double>::quiet_NaN();
    sim.reset(x0);
    CHECK(sim.step() == Status::NonFiniteInput);
    CHECK(sim.last_output().status == Status::EstimatorNoPose);  // what the autopilot alone said
    CHECK_FALSE(sim.last_measurement().has_pose);
    CHECK_FALSE(sim.last_measurement().has_velocity);

    // A run from that state logs and counts it.
    std::vector<std::int32_t> status(101, -1);
    SimulationLog log;
    log.capacity = 101;
    log.status = status.data();
    const SimulationSummary s = sim.run(x0, log);
    CHECK(s.rows == 1);
    CHECK(s.non_finite_input == 1);
    CHECK(s.estimator_error == 0);
    CHECK(s.plant_diverged);  // the plant cannot integrate a non-finite state either
    CHECK(status[0] == static_cast<std::int32_t>(Status::NonFiniteInput));
}
