// Reliability (docs/reliability.md): measurement-fault bursts in the paper
// scenario against a twin controller that simply never saw the bad samples, the
// singular law's non-finite output kept out of the plant, determinism, several
// threads = one after another, and the analytic signals' parameter checks.
#include <doctest/doctest.h>

#include <cstring>
#include <limits>
#include <string>
#include <thread>

#include "test_support.hpp"

using namespace shipbs;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// One burst: samples [k0, k1) get `value` in component `slot` (0-2 eta, 3-5 nu, 6 = all six).
struct Burst {
    std::size_t k0, k1;
    int slot;
    double value;
};

void corrupt(const Burst& b, ControlInput& in) {
    for (int s = 0; s < 6; ++s)
        if (b.slot == 6 || b.slot == s) (s < 3 ? in.eta[s] : in.nu[s - 3]) = b.value;
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

struct FaultRun {
    long faults = 0, dropped_ok = 0, twin_mismatch = 0, tau_non_finite = 0;
    double max_pos_error_after = 0.0, max_heading_error_after = 0.0;
};

// The paper scenario as an autopilot loop: measure, corrupt by the bursts, step the
// controller, integrate the plant with the tau it sent. A twin controller gets only
// the good samples, with h spanning the dropped ones (the documented contract): after
// every good sample both must agree bit for bit, so the bad ones left no trace.
FaultRun run_with_bursts(ControllerKind kind, const std::vector<Burst>& bursts, double duration, double check_from) {
    const double h = 1e-3;
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance;
    auto c = make_controller(kind, model);
    auto twin = make_controller(kind, model);
    c->reset();
    twin->reset();
    VesselState x = test::paper_initial_state();
    FaultRun r;
    double skipped = 0.0;
    const auto n = static_cast<std::size_t>(std::llround(duration / h));
    ControllerOutput out, twin_out;
    for (std::size_t k = 0; k <= n; ++k) {
        const double t = static_cast<double>(k) * h;
        ControlInput in;
        in.eta = x.eta;
        in.nu = x.nu;
        in.reference = reference.at(t);
        bool bad = false;
        for (const Burst& b : bursts)
            if (k >= b.k0 && k < b.k1) {
                corrupt(b, in);
                bad = true;
            }
        const Vec3 held = c->last_tau();
        const Status s = c->step(in, h, out);
        if (bad) {
            ++r.faults;
            r.dropped_ok += s == Status::NonFiniteInput && same_bits(out.tau, held);
            skipped += h;
        } else {
            twin->step(in, h + skipped, twin_out);
            skipped = 0.0;
            r.twin_mismatch += !(same_bits(out.tau, twin_out.tau) && same_bits(out.d_hat, twin_out.d_hat) &&
                                 same_bits(out.beta, twin_out.beta) && same_bits(out.xi2, twin_out.xi2) &&
                                 out.status == twin_out.status);
        }
        r.tau_non_finite += !out.tau.allFinite();
        if (t >= check_from) {
            const Vec3 e = pose_error(x.eta, in.reference.eta);
            r.max_pos_error_after = std::max(r.max_pos_error_after, std::hypot(e[0], e[1]));
            r.max_heading_error_after = std::max(r.max_heading_error_after, std::abs(e[2]));
        }
        REQUIRE(integrate(Integrator::RK4, model, disturbance, t, x, out.tau, h, 1) == Status::Ok);
    }
    return r;
}

}  // namespace

// Suite "scenario" (ctest entry `scenario`, Release and ASan/UBSan): 40 s loops, too slow for valgrind.
TEST_CASE("measurement bursts of NaN/inf in the paper scenario: no state corruption, tracking recovers" *
          doctest::test_suite("scenario")) {
    // Bursts from 2 ms to 0.5 s, one component or all six, NaN, +inf and -inf, during
    // the transient (1 s) and in steady state (from 20 s); sample index = t / 1 ms.
    const std::vector<Burst> bursts = {
        {1000, 1002, 0, kNaN},   {1500, 1600, 5, kInf},    {20000, 20001, 2, -kInf}, {21000, 21500, 6, kNaN},
        {22000, 22050, 3, kInf}, {23000, 23300, 1, -kInf}, {24000, 24010, 4, kNaN},  {24500, 24750, 6, kInf},
    };
    long injected = 0;
    for (const Burst& b : bursts) injected += static_cast<long>(b.k1 - b.k0);
    // 10 s after the last burst: the no-fault bound of the nonsingular law after 20 s
    // (docs/cpp.md: 2.3e-8 m, 9.7e-9 rad measured; 1e-6 stated).
    const FaultRun clean = run_with_bursts(ControllerKind::Nonsingular, {}, 40.0, 24.75 + 10.0);
    REQUIRE(clean.max_pos_error_after < 1e-6);
    REQUIRE(clean.max_heading_error_after < 1e-6);
    for (ControllerKind kind : {ControllerKind::Traditional, ControllerKind::Singular, ControllerKind::Nonsingular}) {
        CAPTURE(std::string(to_string(kind)));
        const FaultRun r = run_with_bursts(kind, bursts, 40.0, 24.75 + 10.0);
        CHECK(r.faults == injected);
        CHECK(r.dropped_ok == injected);  // NonFiniteInput, last tau held
        CHECK(r.twin_mismatch == 0);      // bit-identical to never having seen them
        CHECK(r.tau_non_finite == 0);
        if (kind == ControllerKind::Nonsingular) {
            MESSAGE("nonsingular after ", injected, " faulty samples: max position error 34.75-40 s ",
                    r.max_pos_error_after, " m, heading ", r.max_heading_error_after, " rad");
            CHECK(r.max_pos_error_after < 1e-6);
            CHECK(r.max_heading_error_after < 1e-6);
        }
    }
}

TEST_CASE("the singular law's non-finite output never reaches the plant") {
    // Start exactly on the reference in x with a nonzero rate: z1_x = 0, z1_x' = -0.08 m/s,
    // so |z1_x|^(gamma-1) = inf at the first sample (SPEC §7).
    const VesselModel model(cybership2());
    auto c = make_controller(ControllerKind::Singular, model);
    const PaperReference reference;
    const PaperDisturbance disturbance;
    SimulationConfig config;
    config.duration = 5.0;
    ClosedLoopSimulator sim(*c, model, reference, disturbance, config);
    const std::size_t n = log_count(config);
    std::vector<double> tau(3 * n), tau_demand(3 * n), eta(3 * n);
    std::vector<std::int32_t> status(n);
    SimulationLog log;
    log.capacity = n;
    log.tau = tau.data();
    log.tau_demand = tau_demand.data();
    log.eta = eta.data();
    log.status = status.data();
    VesselState x0;
    x0.eta = Vec3(0.0, 0.6, kPi / 4.0);
    const SimulationSummary s = sim.run(x0, log);
    CHECK(status[0] == static_cast<std::int32_t>(Status::NonFiniteOutput));
    CHECK_FALSE(std::isfinite(tau_demand[0]));
    CHECK(Vec3(tau[0], tau[1], tau[2]) == Vec3::Zero());  // tau0 of reset(), held
    CHECK(s.non_finite_output >= 1);
    CHECK_FALSE(s.plant_diverged);
    long non_finite = 0;
    for (std::size_t i = 0; i < 3 * n; ++i) non_finite += !std::isfinite(tau[i]) + !std::isfinite(eta[i]);
    CHECK(non_finite == 0);
}

namespace {

struct Job {
    ControllerKind kind;
    double scale;  // disturbance (50) times scale
    double dt;
    double noise;  // measurement noise std on every component
    std::uint64_t seed;
};

std::vector<double> simulate_job(const Job& j, const VesselModel& model, const Reference& reference) {
    auto c = make_controller(j.kind, model);
    const PaperDisturbance disturbance(j.scale);
    SimulationConfig config;
    config.dt = j.dt;
    config.duration = 8.0;
    config.noise_eta_std = Vec3::Constant(j.noise);
    config.noise_nu_std = Vec3::Constant(j.noise);
    config.seed = j.seed;
    ClosedLoopSimulator sim(*c, model, reference, disturbance, config);
    const std::size_t n = log_count(config);
    std::vector<double> v(9 * n);  // eta | tau | d_hat
    SimulationLog log;
    log.capacity = n;
    log.eta = v.data();
    log.tau = v.data() + 3 * n;
    log.d_hat = v.data() + 6 * n;
    sim.run(test::paper_initial_state(), log);
    return v;
}

}  // namespace

TEST_CASE("determinism: the same scenario and seed give bit-identical logs; another seed does not") {
    const VesselModel model(cybership2());
    const PaperReference reference;
    const Job j{ControllerKind::Nonsingular, 1.0, 1e-3, 1e-3, 42};
    const std::vector<double> a = simulate_job(j, model, reference), b = simulate_job(j, model, reference);
    CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
    Job other = j;
    other.seed = 43;
    CHECK(simulate_job(other, model, reference) != a);
}

TEST_CASE("threads: different scenarios at once, sharing model and reference, equal one after another" *
          doctest::test_suite("scenario")) {
    // Shared read-only: VesselModel, Reference, Disturbance (const, no mutable state).
    // Per thread: Controller and ClosedLoopSimulator (they hold the loop's state).
    const VesselModel model(cybership2());
    const PaperReference reference;
    const std::vector<Job> jobs = {
        {ControllerKind::Nonsingular, 1.0, 1e-3, 0.0, 0},  {ControllerKind::Singular, 0.1, 2e-3, 1e-3, 1},
        {ControllerKind::Traditional, 1.0, 5e-3, 0.0, 2},  {ControllerKind::NonsingularPaperLiteral, 3.0, 1e-3, 0.0, 3},
        {ControllerKind::Nonsingular, 0.5, 1e-2, 1e-2, 4}, {ControllerKind::Singular, 1.0, 1e-3, 0.0, 5},
    };
    std::vector<std::vector<double>> sequential, parallel(jobs.size());
    for (const Job& j : jobs) sequential.push_back(simulate_job(j, model, reference));
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < jobs.size(); ++i)
        threads.emplace_back([&, i] { parallel[i] = simulate_job(jobs[i], model, reference); });
    for (std::thread& t : threads) t.join();
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        CAPTURE(i);
        REQUIRE(parallel[i].size() == sequential[i].size());
        CHECK(std::memcmp(parallel[i].data(), sequential[i].data(), parallel[i].size() * sizeof(double)) == 0);
    }
}

TEST_CASE("analytic references and disturbances reject non-finite parameters, naming them") {
    auto parameter_of = [](auto&& make) -> std::string {
        try {
            make();
        } catch (const InvalidParameter& e) {
            return e.parameter() + ": " + e.what();
        }
        return "accepted";
    };
    const Vec3 ok = Vec3::Ones(), bad(1.0, kNaN, 1.0);
    CHECK(parameter_of([] { (void)PaperReference(kNaN); }) == "amplitude_x: amplitude_x must be finite, got nan");
    CHECK(parameter_of([] { (void)PaperReference(4.0, kInf); }) == "amplitude_y: amplitude_y must be finite, got inf");
    CHECK(parameter_of([] { (void)PaperReference(4.0, 2.5, -kInf); }) == "omega: omega must be finite, got -inf");
    CHECK(parameter_of([] { (void)PaperDisturbance(kNaN); }) == "scale: scale must be finite, got nan");
    CHECK(parameter_of([&] { (void)ConstantDisturbance(bad); }) == "d[1]: d[1] must be finite, got nan");
    CHECK(parameter_of([&] { (void)SinusoidalDisturbance(ok, ok, bad, ok); }) ==
          "omega[1]: omega[1] must be finite, got nan");
    CHECK(parameter_of([&] { (void)SinusoidalDisturbance(ok, ok, ok, Vec3::Constant(kInf)); }).rfind("phase[0]", 0) ==
          0);
    CHECK(parameter_of([] { (void)PaperReference(-4.0, 0.0, -0.1); }) == "accepted");  // signs and zero are fine
    CHECK(parameter_of([] { (void)PaperDisturbance(0.0); }) == "accepted");
}
