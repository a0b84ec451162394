// Status behaviour of the real-time step (controller.hpp):
// NonFiniteInput, InvalidTimeStep, NonFiniteOutput and Saturated, each against the
// contract: what tau is sent, which states move, and how the next sample continues.
#include <doctest/doctest.h>

#include <limits>

#include "test_support.hpp"

using namespace shipbs;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const ControllerKind kKinds[] = {ControllerKind::Traditional, ControllerKind::Singular, ControllerKind::Nonsingular,
                                 ControllerKind::NonsingularPaperLiteral};

// A smooth synthetic measurement sequence near the paper reference.
ControlInput sample(double t) {
    static const PaperReference reference;
    ControlInput in;
    in.reference = reference.at(t);
    in.eta = in.reference.eta + Vec3(0.3 * std::exp(-t), -0.2 * std::exp(-t), 0.1 * std::cos(t));
    in.nu = rotation(in.eta[2]).transpose() * in.reference.eta_dot + Vec3(0.05 * std::sin(3 * t), 0.02, -0.01 * t);
    in.d_true = Vec3(1.0, -2.0, 0.5 * t);
    return in;
}

// Every internal state a dropped sample must leave alone.
struct Snapshot {
    Vec3 p, d_hat, tau, beta, w, xi1, xi2;
    bool operator==(const Snapshot& o) const {
        return p == o.p && d_hat == o.d_hat && tau == o.tau && beta == o.beta && w == o.w && xi1 == o.xi1 &&
               xi2 == o.xi2;
    }
};

Snapshot snapshot(const Controller& c) {
    Snapshot s{c.state().observer.p, c.state().observer.d_hat, c.last_tau(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
               Vec3::Zero()};
    if (const auto* n = dynamic_cast<const NonsingularFiniteTimeBackstepping*>(&c)) {
        s.beta = n->law_state().filter.beta;
        s.w = n->law_state().filter.w;
        s.xi1 = n->law_state().compensator.xi1;
        s.xi2 = n->law_state().compensator.xi2;
    }
    return s;
}

bool same_output(const ControllerOutput& a, const ControllerOutput& b) {
    return a.tau == b.tau && a.tau_demand == b.tau_demand && a.d_hat == b.d_hat && a.beta == b.beta &&
           a.beta_dot == b.beta_dot && a.xi1 == b.xi1 && a.xi2 == b.xi2 && a.status == b.status;
}

using Corrupt = void (*)(ControlInput&);
const Corrupt kCorruptions[] = {
    [](ControlInput& in) { in.eta[0] = kNaN; },
    [](ControlInput& in) { in.eta[2] = kInf; },
    [](ControlInput& in) { in.nu[1] = -kInf; },
    [](ControlInput& in) { in.nu[2] = kNaN; },
    [](ControlInput& in) { in.reference.eta[1] = kNaN; },
    [](ControlInput& in) { in.reference.eta_dot[0] = kInf; },
    [](ControlInput& in) { in.reference.eta_ddot[2] = kNaN; },
};

}  // namespace

TEST_CASE("NonFiniteInput holds tau, leaves states untouched; the next sample continues as if it was dropped") {
    const VesselModel model(cybership2());
    const double h = 1e-3;
    const int n = 400, bad = 250;
    for (ControllerKind kind : kKinds) {
        for (const Corrupt& corrupt : kCorruptions) {
            CAPTURE(std::string(to_string(kind)));
            auto faulty = make_controller(kind, model);
            auto clean = make_controller(kind, model);  // never sees the bad sample
            faulty->reset();
            clean->reset();
            ControllerOutput a, b;
            bool all_same_after = true;
            for (int k = 0; k < n; ++k) {
                ControlInput in = sample(k * h);
                if (k == bad) {
                    corrupt(in);
                    const Snapshot before = snapshot(*faulty);
                    const Vec3 tau_before = faulty->last_tau();
                    const Status s = faulty->step(in, h, a);
                    CHECK(s == Status::NonFiniteInput);
                    CHECK(a.status == Status::NonFiniteInput);
                    CHECK(a.tau == tau_before);  // the last finite tau is held
                    CHECK(a.tau.allFinite());
                    CHECK(snapshot(*faulty) == before);
                    continue;
                }
                faulty->step(in, h, a);
                clean->step(in, k == bad + 1 ? 2.0 * h : h, b);  // spans the dropped sample
                if (k > bad) all_same_after &= same_output(a, b);
            }
            CHECK(all_same_after);
        }
    }
}

TEST_CASE("use_true_disturbance: a non-finite d_true is a NonFiniteInput too") {
    const VesselModel model;
    ControllerParams p;
    p.use_true_disturbance = true;
    auto c = make_controller(ControllerKind::Nonsingular, model, p);
    c->reset();
    ControllerOutput out;
    CHECK(c->step(sample(0.0), 1e-3, out) == Status::Ok);
    ControlInput in = sample(1e-3);
    in.d_true[1] = kNaN;
    CHECK(c->step(in, 1e-3, out) == Status::NonFiniteInput);
    // Without the diagnostic mode d_true is not read.
    auto normal = make_controller(ControllerKind::Nonsingular, model);
    normal->reset();
    CHECK(normal->step(in, 1e-3, out) == Status::Ok);
}

TEST_CASE("a bad first sample after reset is dropped; the next one becomes the first") {
    const VesselModel model;
    for (ControllerKind kind : kKinds) {
        auto faulty = make_controller(kind, model);
        auto clean = make_controller(kind, model);
        faulty->reset(Vec3::Zero(), Vec3(1.0, 2.0, 3.0));
        clean->reset(Vec3::Zero(), Vec3(1.0, 2.0, 3.0));
        ControllerOutput a, b;
        ControlInput in = sample(0.0);
        in.nu[0] = kNaN;
        CHECK(faulty->step(in, 1e-3, a) == Status::NonFiniteInput);
        CHECK(a.tau == Vec3(1.0, 2.0, 3.0));  // tau0 of reset() is held
        for (int k = 1; k < 50; ++k) {
            faulty->step(sample(k * 1e-3), 1e-3, a);
            clean->step(sample(k * 1e-3), 1e-3, b);
            CHECK(same_output(a, b));
        }
    }
}

TEST_CASE("InvalidTimeStep: h <= 0 or non-finite drops the sample; h is ignored on the first step") {
    const VesselModel model;
    const double h = 1e-3;
    for (ControllerKind kind : kKinds) {
        for (double bad_h : {0.0, -1e-3, kNaN, kInf, -kInf}) {
            CAPTURE(std::string(to_string(kind)));
            CAPTURE(bad_h);
            auto faulty = make_controller(kind, model);
            auto clean = make_controller(kind, model);
            faulty->reset();
            clean->reset();
            ControllerOutput a, b;
            // First step: h is meaningless and ignored.
            CHECK(faulty->step(sample(0.0), bad_h, a) == clean->step(sample(0.0), h, b));
            CHECK(same_output(a, b));
            bool same = true;
            for (int k = 1; k < 300; ++k) {
                if (k == 150) {
                    const Snapshot before = snapshot(*faulty);
                    CHECK(faulty->step(sample(k * h), bad_h, a) == Status::InvalidTimeStep);
                    CHECK(a.tau == before.tau);
                    CHECK(snapshot(*faulty) == before);
                }
                faulty->step(sample(k * h), h, a);
                clean->step(sample(k * h), h, b);
                same &= same_output(a, b);
            }
            CHECK(same);
        }
    }
}

TEST_CASE("NonFiniteOutput: the singular law at z1_i = 0 with nonzero rate holds the last tau") {
    const VesselModel model;
    auto c = make_controller(ControllerKind::Singular, model);
    c->reset();
    ControllerOutput out;
    ControlInput in = sample(0.0);
    REQUIRE(c->step(in, 1e-3, out) == Status::Ok);
    const Vec3 held = out.tau;
    in = sample(1e-3);
    in.eta[0] = in.reference.eta[0];  // z1_x = 0 exactly; |0|^(gamma-1) = inf (SPEC §7)
    REQUIRE((rotation(in.eta[2]) * in.nu - in.reference.eta_dot)[0] != 0.0);
    CHECK(c->step(in, 1e-3, out) == Status::NonFiniteOutput);
    CHECK_FALSE(out.tau_demand.allFinite());
    CHECK(out.tau == held);
    CHECK(c->last_tau() == held);
    CHECK(c->step(sample(2e-3), 1e-3, out) == Status::Ok);  // recovers at the next regular sample
    CHECK(out.tau.allFinite());
    // The nonsingular law has no such term: same input, finite output.
    auto n = make_controller(ControllerKind::Nonsingular, model);
    n->reset();
    n->step(sample(0.0), 1e-3, out);
    CHECK(n->step(in, 1e-3, out) == Status::Ok);
}

// Suite "closed_loop": long simulations, run by `unit` (and ASan) but not under valgrind.
TEST_CASE("Saturated: magnitude and rate limits are never exceeded in the closed loop" *
          doctest::test_suite("closed_loop")) {
    ControllerParams p;
    p.limits.magnitude = Vec3(30.0, 30.0, 15.0);
    p.limits.rate = Vec3(500.0, 500.0, 200.0);  // per s
    const double h = 1e-3;
    for (ControllerKind kind : kKinds) {
        CAPTURE(std::string(to_string(kind)));
        const test::ScenarioLog log = test::run_scenario(kind, p, 20.0, h);
        Vec3 prev = Vec3::Zero();  // tau0 of reset()
        long ok = 0, saturated = 0, violations = 0, status_mismatch = 0;
        for (std::size_t k = 0; k < log.rows(); ++k) {
            const Vec3 tau = log.row(log.tau, k), demand = log.row(log.tau_demand, k);
            for (int i = 0; i < 3; ++i) {
                violations += std::abs(tau[i]) > p.limits.magnitude[i];
                violations += std::abs(tau[i] - prev[i]) > p.limits.rate[i] * h * (1.0 + 1e-12);
            }
            const Status s = static_cast<Status>(log.status[k]);
            saturated += s == Status::Saturated;
            ok += s == Status::Ok;
            if (s == Status::Ok) status_mismatch += tau != demand;
            if (s == Status::Saturated) status_mismatch += tau == demand;
            prev = tau;
        }
        MESSAGE(std::string(to_string(kind)), ": ", saturated, " saturated, ", ok, " ok of ", log.rows(), " samples");
        CHECK(violations == 0);
        CHECK(status_mismatch == 0);
        CHECK(saturated > 10);
        CHECK(ok > 10);
        CHECK(log.summary.saturated == static_cast<std::size_t>(saturated));
    }
}

namespace {

// The paper reference, with NaN for t in [t0, t1): a guidance or sensor outage.
class FaultyReference final : public Reference {
public:
    FaultyReference(double t0, double t1) : t0_(t0), t1_(t1) {}
    ReferenceSample at(double t) const noexcept override {
        ReferenceSample r = paper_.at(t);
        if (t >= t0_ && t < t1_) r.eta[0] = std::numeric_limits<double>::quiet_NaN();
        return r;
    }

private:
    PaperReference paper_;
    double t0_, t1_;
};

}  // namespace

TEST_CASE("the simulator records every status, recovers after a NaN burst, and can stop on error" *
          doctest::test_suite("closed_loop")) {
    const VesselModel model;
    auto c = make_controller(ControllerKind::Nonsingular, model);
    const FaultyReference reference(30.0, 30.2);  // 200 bad samples at h = 1 ms
    const PaperDisturbance disturbance;
    SimulationConfig config;
    config.duration = 45.0;
    ClosedLoopSimulator sim(*c, model, reference, disturbance, config);
    const std::size_t n = log_count(config);
    std::vector<double> t(n), z1(3 * n);
    std::vector<std::int32_t> status(n);
    SimulationLog log;
    log.capacity = n;
    log.t = t.data();
    log.z1 = z1.data();
    log.status = status.data();
    const SimulationSummary s = sim.run(test::paper_initial_state(), log);
    CHECK(s.non_finite_input == 200);
    CHECK(s.samples == n);
    CHECK_FALSE(s.stopped_early);
    long bad_rows = 0;
    double worst_after = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const bool in_burst = t[k] >= 30.0 && t[k] < 30.2;
        bad_rows += status[k] == static_cast<std::int32_t>(Status::NonFiniteInput);
        CHECK((status[k] == static_cast<std::int32_t>(Status::NonFiniteInput)) == in_burst);
        if (t[k] >= 35.0) worst_after = std::max(worst_after, std::hypot(z1[3 * k], z1[3 * k + 1]));
    }
    MESSAGE("after a 0.2 s NaN burst at 30 s: max position error over 35-45 s ", worst_after, " m");
    CHECK(bad_rows == 200);
    CHECK(worst_after < 1e-3);  // the no-fault bound of the paper scenario

    config.stop_on_error = true;
    ClosedLoopSimulator stopping(*c, model, reference, disturbance, config);
    const SimulationSummary s2 = stopping.run(test::paper_initial_state(), log);
    CHECK(s2.stopped_early);
    CHECK(s2.non_finite_input == 1);
    CHECK(s2.samples == 30001);  // t = 30.000 s is sample 30000, the 30001st
}

TEST_CASE("a plant that blows up is stopped as diverged, finite or not" * doctest::test_suite("closed_loop")) {
    // h = 100 ms is past the sampled velocity loop's stability limit (h k2 / m33 > 2,
    // docs/reliability.md): the state grows without bound long before it is non-finite.
    const test::ScenarioLog run = test::run_scenario(ControllerKind::Nonsingular, ControllerParams{}, 300.0, 0.1);
    CHECK(run.summary.plant_diverged);
    CHECK(run.summary.stopped_early);
    CHECK(run.summary.rows < 100);  // stopped within 10 s, not after 300 s of garbage
    for (std::size_t i = 0; i < run.summary.rows; ++i)
        CHECK(run.row(run.eta, i).cwiseAbs().maxCoeff() <= SimulationConfig{}.divergence_bound);

    SimulationConfig bad;
    bad.divergence_bound = 0.0;
    CHECK(check(bad).parameter == "divergence_bound");
    // A stable run never trips it.
    CHECK_FALSE(test::run_scenario(ControllerKind::Nonsingular, ControllerParams{}, 5.0).summary.plant_diverged);
}
