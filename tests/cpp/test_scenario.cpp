// The paper's scenario (SPEC §9): eta(0) = [-0.5, 0.6, pi/4], nu(0) = 0, reference
// (49), disturbance (50), paper gains, s1 = s2 = 1, h = 1 ms, RK4, 300 s.
// Suite "scenario": run by its own ctest entry (about 0.25 s per run in Release).
#include <doctest/doctest.h>

#include "test_support.hpp"

using namespace shipbs;

namespace {

struct Metrics {
    double max_position_error = 0.0;  // max |(x, y) error| for t >= t_from [m]
    double max_heading_error = 0.0;   // max |psi error| for t >= t_from [rad]
    Vec3 rms_d_error = Vec3::Zero();  // RMS(d - d_hat) for t >= t_from [N, N, N m]
    double peak_tau = 0.0;            // max |tau_i| for t >= t_tau
};

Metrics metrics(const test::ScenarioLog& log, double t_from, double t_tau) {
    Metrics m;
    Vec3 sum2 = Vec3::Zero();
    long n = 0;
    for (std::size_t k = 0; k < log.rows(); ++k) {
        const Vec3 z1 = pose_error(log.row(log.eta, k), log.row(log.eta_d, k));  // recomputed from the states
        if (log.t[k] >= t_tau) m.peak_tau = std::max(m.peak_tau, log.row(log.tau, k).cwiseAbs().maxCoeff());
        if (log.t[k] < t_from) continue;
        m.max_position_error = std::max(m.max_position_error, std::hypot(z1[0], z1[1]));
        m.max_heading_error = std::max(m.max_heading_error, std::abs(z1[2]));
        sum2 += (log.row(log.d, k) - log.row(log.d_hat, k)).cwiseAbs2();
        ++n;
    }
    m.rms_d_error = (sum2 / static_cast<double>(n)).cwiseSqrt();
    return m;
}

}  // namespace

TEST_SUITE("scenario") {
    TEST_CASE("paper scenario, implicit: nonsingular tracks to < 1e-3, estimates d, beats singular and traditional") {
        const ControllerParams p;
        const test::ScenarioLog ns = test::run_scenario(ControllerKind::Nonsingular, p, 300.0);
        const test::ScenarioLog sg = test::run_scenario(ControllerKind::Singular, p, 300.0);
        const test::ScenarioLog tr = test::run_scenario(ControllerKind::Traditional, p, 300.0);
        REQUIRE(ns.summary.samples == 300001);
        const Metrics mn = metrics(ns, 20.0, 5.0), ms = metrics(sg, 20.0, 5.0), mt = metrics(tr, 20.0, 5.0);
        MESSAGE("after 20 s: position error nonsingular ", mn.max_position_error, " m, singular ",
                ms.max_position_error, " m, traditional ", mt.max_position_error, " m; heading nonsingular ",
                mn.max_heading_error, " rad, singular ", ms.max_heading_error, ", traditional ", mt.max_heading_error);
        MESSAGE("RMS(d - d_hat) over 20-300 s: nonsingular [", mn.rms_d_error.transpose(), "], singular [",
                ms.rms_d_error.transpose(), "], traditional [", mt.rms_d_error.transpose(), "]; peak |tau| after 5 s ",
                mn.peak_tau, ", ", ms.peak_tau, ", ", mt.peak_tau);
        CHECK(ns.summary.ok + ns.summary.saturated == ns.summary.samples);
        CHECK(mn.max_position_error < 1e-3);
        CHECK(mn.max_heading_error < 1e-3);
        CHECK(mn.rms_d_error.maxCoeff() < 0.05);
        CHECK(ms.rms_d_error.maxCoeff() < 0.05);
        CHECK(mt.rms_d_error.maxCoeff() < 0.05);
        // The paper's ordering (Fig. 3, 6, 8): nonsingular < singular < traditional.
        CHECK(ms.max_position_error < 1e-3);
        CHECK(mn.max_position_error < ms.max_position_error);
        CHECK(mt.max_position_error > 0.05);
        CHECK(mt.max_position_error > 100.0 * mn.max_position_error);
    }

    TEST_CASE("paper scenario, explicit discretizations: the command chatters (peak |tau| >= 10x implicit)") {
        const test::ScenarioLog im = test::run_scenario(ControllerKind::Nonsingular, ControllerParams{}, 300.0);
        const test::ScenarioLog ex = test::run_scenario(ControllerKind::Nonsingular, test::explicit_params(), 300.0);
        const Metrics mi = metrics(im, 20.0, 5.0), me = metrics(ex, 20.0, 5.0);
        MESSAGE("peak |tau| after 5 s: explicit ", me.peak_tau, ", implicit ", mi.peak_tau, " (ratio ",
                me.peak_tau / mi.peak_tau, "); explicit max position error after 20 s ", me.max_position_error, " m");
        CHECK(me.peak_tau >= 10.0 * mi.peak_tau);
    }

    TEST_CASE("paper_literal (-R' omega1) gives the corrected law's result with the implicit compensator") {
        // xi1 stays exactly 0 at the samples (SPEC §8 soft-threshold), so omega1 = z1.
        const test::ScenarioLog c = test::run_scenario(ControllerKind::Nonsingular, ControllerParams{}, 60.0);
        const test::ScenarioLog l = test::run_scenario(ControllerKind::NonsingularPaperLiteral, ControllerParams{},
                                                       60.0);
        double max_xi1 = 0.0;
        for (double v : l.xi1) max_xi1 = std::max(max_xi1, std::abs(v));
        CHECK(max_xi1 == 0.0);
        CHECK(c.tau == l.tau);
        CHECK(c.eta == l.eta);
    }

}  // TEST_SUITE("scenario")
