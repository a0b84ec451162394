// Streaming run scores against hand computations, and against the same run scored from
// its log (metrics-only runs must see exactly the rows a full log holds).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"

using namespace shipbs;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Four rows, errors and tau chosen so every score is a short hand computation.
RunScores four_rows() {
    RunMetricsParams p;
    p.after = 1.5;
    RunMetrics m(p);
    const Vec3 zero = Vec3::Zero();
    m.add(0.0, Vec3(3.0, 4.0, 0.0), zero, Vec3(1.0, 0.0, 0.0), zero, zero, Status::Ok);
    m.add(1.0, Vec3(0.0, 0.005, 0.1), zero, Vec3(2.0, 0.0, 0.0), zero, zero, Status::Saturated);
    // heading 2 pi - 5e-4 against 0: the wrapped error is 5e-4
    m.add(2.0, Vec3(0.002, 0.0, 2.0 * kPi - 5e-4), zero, Vec3(0.0, -1.0, 0.0), Vec3(1.0, 0.0, 0.0), zero,
          Status::Saturated);
    m.add(3.0, Vec3(1.0, 1.0, 1.0), Vec3(1.0, 1.0 - 1e-4, 1.0), Vec3(0.0, 0.0, 3.0), Vec3(0.0, 2.0, 0.0), zero,
          Status::NonFiniteOutput);
    return m.scores();
}

}  // namespace

TEST_CASE("run metrics: four rows by hand") {
    const RunScores s = four_rows();
    CHECK(s.rows == 4);
    CHECK(s.pos.rms == doctest::Approx(std::sqrt((25.0 + 0.005 * 0.005 + 0.002 * 0.002 + 1e-8) / 4.0)).epsilon(1e-12));
    CHECK(s.pos.max == 5.0);
    CHECK(s.pos.rms_after == doctest::Approx(std::sqrt((0.002 * 0.002 + 1e-8) / 2.0)).epsilon(1e-9));
    CHECK(s.pos.max_after == doctest::Approx(0.002).epsilon(1e-12));
    CHECK(s.psi.max == doctest::Approx(0.1).epsilon(1e-12));
    CHECK(s.psi.max_after == doctest::Approx(5e-4).epsilon(1e-9));
    CHECK(s.psi.rms == doctest::Approx(std::sqrt((0.01 + 25e-8) / 4.0)).epsilon(1e-9));
    // settling: pos is above 1e-2 only at t = 0 -> 1; above 1e-3 up to t = 2 -> 3
    CHECK(s.pos.settle[0] == 1.0);
    CHECK(s.pos.settle[1] == 3.0);
    CHECK(s.psi.settle[0] == 2.0);  // 0.1 at t = 1
    CHECK(s.psi.settle[1] == 2.0);  // 5e-4 < 1e-3 at t = 2
    CHECK(s.peak_tau == Vec3(2.0, 1.0, 3.0));
    // |dtau| sums (3, 2, 3) over a span of 3 s
    CHECK(s.tv_tau_per_s[0] == doctest::Approx(1.0));
    CHECK(s.tv_tau_per_s[1] == doctest::Approx(2.0 / 3.0));
    CHECK(s.tv_tau_per_s[2] == doctest::Approx(1.0));
    CHECK(s.energy == doctest::Approx(1.0 + 4.0 + 1.0));  // the last row's tau is held past the end
    CHECK(s.rms_d_err_after[0] == doctest::Approx(std::sqrt(0.5)));
    CHECK(s.rms_d_err_after[1] == doctest::Approx(std::sqrt(2.0)));
    CHECK(s.rms_d_err_after[2] == 0.0);
    CHECK(s.rows_with(Status::Ok) == 1);
    CHECK(s.rows_with(Status::Saturated) == 2);
    CHECK(s.rows_with(Status::NonFiniteOutput) == 1);
    CHECK(s.rows_with(Status::NonFiniteInput) == 0);
}

TEST_CASE("run metrics: settling when always below, last row above, NaN; empty windows are NaN") {
    RunMetricsParams p;
    p.after = 10.0;
    RunMetrics m(p);
    const Vec3 z = Vec3::Zero();
    m.add(0.5, Vec3(1e-4, 0.0, 0.0), z, z, z, z, Status::Ok);
    m.add(1.5, Vec3(0.0, 0.0, 0.0), z, z, z, z, Status::Ok);
    RunScores s = m.scores();
    CHECK(s.pos.settle[0] == 0.5);  // always below: the first time
    CHECK(s.pos.settle[1] == 0.5);
    CHECK(std::isnan(s.pos.rms_after));  // no row with t >= 10
    CHECK(std::isnan(s.pos.max_after));
    CHECK(std::isnan(s.rms_d_err_after[0]));
    m.add(2.5, Vec3(0.5, 0.0, 0.0), z, z, z, z, Status::Ok);
    s = m.scores();
    CHECK(s.pos.settle[0] == kInf);  // the last row is not below
    m.add(3.5, Vec3(std::nan(""), 0.0, 0.0), z, z, z, z, Status::Ok);
    m.add(4.5, Vec3(0.0, 0.0, 0.0), z, Vec3(std::nan(""), 0.0, 0.0), z, z, Status::Ok);
    s = m.scores();
    CHECK(s.pos.settle[0] == 4.5);  // NaN counts as not settled
    CHECK(std::isnan(s.pos.max));   // NaN propagates like numpy.max
    CHECK(std::isnan(s.peak_tau[0]));
    CHECK(s.peak_tau[1] == 0.0);

    RunMetrics one(p);
    one.add(0.0, z, z, Vec3(1.0, 1.0, 1.0), z, z, Status::Ok);
    CHECK(std::isnan(one.scores().tv_tau_per_s[0]));  // no time span
    CHECK(one.scores().energy == 0.0);
    CHECK(std::isnan(RunMetrics(p).scores().pos.rms));
}

TEST_CASE("run metrics: bad parameters are rejected, naming the field") {
    RunMetricsParams p;
    p.thresholds[1] = -1.0;
    CHECK(check(p).parameter == "thresholds[1]");
    CHECK_THROWS_AS(RunMetrics{p}, InvalidParameter);
    p = RunMetricsParams{};
    p.n_thresholds = 9;
    CHECK(check(p).parameter == "n_thresholds");
    p = RunMetricsParams{};
    p.after = std::nan("");
    CHECK(check(p).parameter == "after");
}

TEST_CASE("run metrics in the simulator: a metrics-only run scores the rows a full log holds") {
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance;
    SimulationConfig c;
    c.duration = 30.0;
    c.decimation = 7;
    c.noise_eta_std = Vec3::Constant(1e-4);
    c.seed = 3;
    auto controller = make_controller(ControllerKind::Nonsingular, model);
    ClosedLoopSimulator sim(*controller, model, reference, disturbance, c);
    const std::size_t n = log_count(c);
    std::vector<double> t(n), eta(3 * n), eta_d(3 * n), tau(3 * n), d(3 * n), d_hat(3 * n);
    std::vector<std::int32_t> status(n);
    SimulationLog log;
    log.capacity = n;
    log.t = t.data();
    log.eta = eta.data();
    log.eta_d = eta_d.data();
    log.tau = tau.data();
    log.d = d.data();
    log.d_hat = d_hat.data();
    log.status = status.data();
    RunMetrics with_log, without_log;
    const SimulationSummary a = sim.run(test::paper_initial_state(), log, with_log);
    const SimulationSummary b = sim.run(test::paper_initial_state(), SimulationLog{}, without_log);
    CHECK(a.rows == n);
    CHECK(b.rows == a.rows);
    CHECK(b.samples == a.samples);
    CHECK_FALSE(b.stopped_early);

    // the log re-scored row by row gives the same numbers to the last bit
    RunMetrics replay;
    auto row = [](const std::vector<double>& v, std::size_t k) { return Vec3(v[3 * k], v[3 * k + 1], v[3 * k + 2]); };
    for (std::size_t k = 0; k < n; ++k)
        replay.add(t[k], row(eta, k), row(eta_d, k), row(tau, k), row(d, k), row(d_hat, k),
                   static_cast<Status>(status[k]));
    const RunScores x = without_log.scores(), y = with_log.scores(), z = replay.scores();
    for (const RunScores* s : {&y, &z}) {
        CHECK(s->pos.rms == x.pos.rms);
        CHECK(s->psi.max_after == x.psi.max_after);
        CHECK(s->pos.settle[1] == x.pos.settle[1]);
        CHECK(s->energy == x.energy);
        CHECK(s->tv_tau_per_s == x.tv_tau_per_s);
        CHECK(s->rms_d_err_after == x.rms_d_err_after);
        CHECK(s->status_rows == x.status_rows);
    }
    CHECK(x.t_last == doctest::Approx(t[n - 1]));
    CHECK(x.pos.max_after < 1e-2);  // and the run tracks
}
