// run_batch: every run's result equals the same run alone, for any thread count; bad
// batches are rejected before anything runs, naming the run.
#include <doctest/doctest.h>

#include <memory>
#include <thread>
#include <vector>

#include "test_support.hpp"

using namespace shipbs;

namespace {

struct Runs {
    VesselModel model{cybership2()};
    PaperReference reference;
    PaperDisturbance disturbance;
    std::vector<std::unique_ptr<Controller>> controllers;
    std::vector<BatchRun> runs;

    explicit Runs(int n) {
        for (int i = 0; i < n; ++i) {
            ControllerParams p;
            p.k1 = Vec3::Constant(0.05 * (1.0 + 0.2 * i));
            controllers.push_back(
                make_controller(i % 3 == 2 ? ControllerKind::Traditional : ControllerKind::Nonsingular, model, p));
            BatchRun r;
            r.controller = controllers.back().get();
            r.plant = &model;
            r.reference = &reference;
            r.disturbance = &disturbance;
            r.x0 = test::paper_initial_state();
            r.config.duration = 5.0;
            r.config.noise_eta_std = Vec3::Constant(1e-4 * i);
            r.config.noise_generator = i % 2 ? NoiseGenerator::Ziggurat : NoiseGenerator::Standard;
            r.config.seed = static_cast<std::uint64_t>(i);
            runs.push_back(r);
        }
    }
};

RunMetricsParams after_2s() {
    RunMetricsParams p;
    p.after = 2.0;  // inside the 5 s runs
    return p;
}

void check_same(const BatchResult& a, const BatchResult& b) {
    CHECK(a.summary.samples == b.summary.samples);
    CHECK(a.summary.saturated == b.summary.saturated);
    CHECK(a.scores.rows == b.scores.rows);
    CHECK(a.scores.pos.rms == b.scores.pos.rms);  // bit-identical
    CHECK(a.scores.psi.max == b.scores.psi.max);
    CHECK(a.scores.pos.settle[0] == b.scores.pos.settle[0]);
    CHECK(a.scores.energy == b.scores.energy);
    CHECK(a.scores.tv_tau_per_s == b.scores.tv_tau_per_s);
    CHECK(a.scores.rms_d_err_after == b.scores.rms_d_err_after);
    CHECK(std::isfinite(a.scores.rms_d_err_after[0]));
}

}  // namespace

TEST_CASE("run_batch: results equal each run alone, on 1, 2 and 5 threads" * doctest::test_suite("closed_loop")) {
    Runs batch(5);
    std::vector<BatchResult> alone;
    for (const BatchRun& r : batch.runs) {
        ClosedLoopSimulator sim(*r.controller, *r.plant, *r.reference, *r.disturbance, r.config);
        RunMetrics m(after_2s());
        BatchResult res;
        res.summary = sim.run(r.x0, SimulationLog{}, m);
        res.scores = m.scores();
        alone.push_back(res);
    }
    for (int threads : {1, 2, 5}) {
        const std::vector<BatchResult> results = run_batch(batch.runs, after_2s(), threads);
        REQUIRE(results.size() == alone.size());
        for (std::size_t i = 0; i < results.size(); ++i) check_same(results[i], alone[i]);
    }
    // the runs differ from each other (not one run copied five times)
    CHECK(alone[0].scores.pos.rms != alone[1].scores.pos.rms);
    CHECK(run_batch({}).empty());
}

TEST_CASE("run_batch: a shared controller, a null object or a bad config is rejected, naming the run") {
    Runs batch(3);
    std::vector<BatchRun> runs = batch.runs;
    runs[2].controller = runs[0].controller;
    CHECK(check(runs).parameter == "runs[2].controller");
    CHECK_THROWS_AS(run_batch(runs), InvalidParameter);
    runs = batch.runs;
    runs[1].config.dt = -1.0;
    CHECK(check(runs).parameter == "runs[1].dt");
    runs = batch.runs;
    runs[0].plant = nullptr;
    CHECK(check(runs).parameter == "runs[0]");
    runs = batch.runs;
    runs[1].x0.nu[0] = std::nan("");
    CHECK(check(runs).parameter == "runs[1].x0");
    RunMetricsParams bad;
    bad.thresholds[0] = 0.0;
    CHECK_THROWS_AS(run_batch(batch.runs, bad), InvalidParameter);
}

namespace {

// Asks to stop at its `calls`-th poll; counts the polls and the threads that made them.
class StopAfter final : public RunMonitor {
public:
    explicit StopAfter(int calls) : left_(calls) {}
    bool keep_going() noexcept override {
        ++polls;
        if (std::this_thread::get_id() != owner) foreign = true;
        return --left_ > 0;
    }
    int polls = 0;
    bool foreign = false;
    std::thread::id owner = std::this_thread::get_id();

private:
    int left_;
};

}  // namespace

TEST_CASE("run_batch: a monitor polled on the calling thread stops every worker and every run not started") {
    Runs b(6);
    for (auto& r : b.runs) r.config.duration = 60.0;  // long enough that stopping shows
    for (int threads : {1, 3}) {
        StopAfter monitor(3);
        const auto results = run_batch(b.runs, after_2s(), threads, &monitor);
        CHECK(monitor.polls >= 3);
        CHECK_FALSE(monitor.foreign);  // only the calling thread polls it
        for (const BatchResult& r : results) {
            CHECK(r.summary.interrupted);
            CHECK(r.summary.samples < sample_count(b.runs[0].config));
        }
    }
    StopAfter never(1 << 30);  // never stops: the same results as without a monitor
    Runs c(3);
    const auto with = run_batch(c.runs, after_2s(), 2, &never);
    const auto without = run_batch(c.runs, after_2s(), 2);
    for (std::size_t i = 0; i < with.size(); ++i) {
        CHECK_FALSE(with[i].summary.interrupted);
        check_same(with[i], without[i]);
    }
}

namespace {

LosGuidanceParams square_route() {
    LosGuidanceParams p;
    p.waypoints = {{0.0, 0.0, 0.15}, {4.0, 0.0, 0.15}, {4.0, 4.0, 0.15}};
    p.method = LosMethod::Alos;
    p.gamma = 0.05;  // an adaptation state that moves within the runs
    return p;
}

BatchResult alone_with(const BatchRun& r, FeedbackReference& guidance) {
    ClosedLoopSimulator sim(*r.controller, *r.plant, *r.reference, *r.disturbance, r.config);
    sim.set_feedback_reference(&guidance);
    RunMetrics m(after_2s());
    BatchResult res;
    res.summary = sim.run(r.x0, SimulationLog{}, m);
    res.scores = m.scores();
    return res;
}

}  // namespace

TEST_CASE("run_batch: a guidance serves many runs, each from a copy of its own, bit for bit as alone" *
          doctest::test_suite("closed_loop")) {
    Runs batch(4);
    const double dt = batch.runs[0].config.dt;
    PathFollowingReference path(square_route(), ReferenceModelParams{}, dt);
    SetpointReference setpoints({0.0, 2.0}, {Vec3(0.5, 0.5, 0.0), Vec3(1.0, 0.0, 0.5)}, ReferenceModelParams{}, dt);
    // The prototypes are not in their initial state: a run must start from reset, not from them.
    ReferenceSample scratch;
    for (int k = 0; k < 50; ++k) path.update(k * dt, Vec3(0.1 * k, -0.5, 0.2), scratch);
    const GuidanceCommand before = path.command();
    const double integral_before = path.guidance().integral_state();
    for (std::size_t i = 0; i < batch.runs.size(); ++i) {
        batch.runs[i].guidance = i == 3 ? static_cast<const FeedbackReference*>(&setpoints) : &path;
        batch.runs[i].x0.eta = Vec3(0.0, -0.3 - 0.1 * static_cast<double>(i), 0.0);
    }
    std::vector<BatchResult> alone;
    for (std::size_t i = 0; i < batch.runs.size(); ++i) {
        PathFollowingReference fresh_path(square_route(), ReferenceModelParams{}, dt);
        SetpointReference fresh_setpoints({0.0, 2.0}, {Vec3(0.5, 0.5, 0.0), Vec3(1.0, 0.0, 0.5)},
                                          ReferenceModelParams{}, dt);
        alone.push_back(alone_with(batch.runs[i], i == 3 ? static_cast<FeedbackReference&>(fresh_setpoints)
                                                         : static_cast<FeedbackReference&>(fresh_path)));
    }
    for (int threads : {1, 3}) {
        const std::vector<BatchResult> results = run_batch(batch.runs, after_2s(), threads);
        REQUIRE(results.size() == alone.size());
        for (std::size_t i = 0; i < results.size(); ++i) check_same(results[i], alone[i]);
    }
    // The prototypes are left as they were.
    CHECK(path.command().heading == before.heading);
    CHECK(path.command().cross_track == before.cross_track);
    CHECK(path.guidance().integral_state() == integral_before);
    // The guidance is what the runs follow: without it run 0 tracks the paper's ellipse instead.
    BatchRun unguided = batch.runs[0];
    unguided.guidance = nullptr;
    const std::vector<BatchResult> plain = run_batch({unguided}, after_2s(), 1);
    CHECK(plain[0].scores.pos.rms != alone[0].scores.pos.rms);
    // Different starts on one route: the runs are not one run copied.
    CHECK(alone[0].scores.pos.rms != alone[1].scores.pos.rms);
}

TEST_CASE("FeedbackReference::clone copies configuration and state") {
    const double dt = 0.01;
    PathFollowingReference path(square_route(), ReferenceModelParams{}, dt);
    ReferenceSample a, b;
    for (int k = 0; k < 30; ++k) path.update(k * dt, Vec3(0.05 * k, -0.4, 0.1), a);
    const std::unique_ptr<FeedbackReference> copy = path.clone();
    for (int k = 30; k < 60; ++k) {
        path.update(k * dt, Vec3(0.05 * k, -0.4, 0.1), a);
        copy->update(k * dt, Vec3(0.05 * k, -0.4, 0.1), b);
        CHECK(a.eta == b.eta);
        CHECK(a.eta_dot == b.eta_dot);
        CHECK(a.eta_ddot == b.eta_ddot);
    }
}

TEST_CASE("run_batch: a guidance built for another period than the run's dt is refused, naming both") {
    Runs batch(2);
    PathFollowingReference path(square_route(), ReferenceModelParams{}, 10.0 * batch.runs[1].config.dt);
    batch.runs[1].guidance = &path;
    const ParameterCheck c = check(batch.runs);
    CHECK(c.parameter == "runs[1].guidance");
    CHECK(c.message.find("runs[1].config.dt") != std::string::npos);
    CHECK_THROWS_AS(run_batch(batch.runs), InvalidParameter);
    PathFollowingReference matching(square_route(), ReferenceModelParams{}, batch.runs[1].config.dt);
    batch.runs[1].guidance = &matching;
    CHECK(check(batch.runs).ok());
}
