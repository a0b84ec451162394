// Thrust allocation against an independent brute force: every assignment of the five
// variables to {lower, upper, free} is solved in closed form (Eigen's dense solvers), and
// the feasible candidate of least cost is the optimum of the convex problem.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cstring>
#include <limits>
#include <random>

#include "test_support.hpp"

using namespace shipbs;

namespace {

const CyberShip2Actuators kActuators{};

AllocationParams params_with(const Vec5& w, const Vec3& q) { return allocation_params(kActuators, w, q); }

// min 1/2 f' W f s.t. B f = tau, lo <= f <= hi, by enumeration; false if infeasible.
bool brute_attainable(const AllocationParams& p, const Vec3& tau, const Vec5& lo, const Vec5& hi, Vec5& best) {
    double best_cost = std::numeric_limits<double>::infinity();
    for (int code = 0; code < 243; ++code) {
        int c = code, state[5];
        for (int i = 0; i < 5; ++i) state[i] = c % 3, c /= 3;  // 0 free, 1 lower, 2 upper
        Vec5 f = Vec5::Zero();
        std::vector<int> free;
        for (int i = 0; i < 5; ++i) {
            if (state[i] == 0)
                free.push_back(i);
            else
                f[i] = state[i] == 1 ? lo[i] : hi[i];
        }
        if (!f.allFinite()) continue;  // an infinite bound (no bound) is never active
        const Vec3 r = tau - p.B * f;
        Eigen::MatrixXd BF(3, free.size());
        Eigen::VectorXd wi(free.size());
        for (std::size_t k = 0; k < free.size(); ++k)
            BF.col(k) = p.B.col(free[k]), wi[k] = 1.0 / p.effort_weight[free[k]];
        if (free.empty()) {
            if (r.norm() > 1e-9) continue;
        } else {
            const Eigen::MatrixXd S = BF * wi.asDiagonal() * BF.transpose();
            Eigen::FullPivLU<Eigen::MatrixXd> lu(S);
            if (lu.rank() < 3) {  // lower-rank face: W-least-norm solve, accepted if exact
                const Eigen::VectorXd sw = wi.cwiseSqrt();
                const Eigen::MatrixXd Y = BF * sw.asDiagonal();
                const Eigen::VectorXd x = sw.asDiagonal() * Y.completeOrthogonalDecomposition().solve(r);
                if ((BF * x - r).norm() > 1e-9) continue;
                for (std::size_t k = 0; k < free.size(); ++k) f[free[k]] = x[k];
            } else {
                const Eigen::VectorXd x = wi.asDiagonal() * BF.transpose() * lu.solve(r);
                for (std::size_t k = 0; k < free.size(); ++k) f[free[k]] = x[k];
            }
        }
        if (((f - lo).array() < -1e-9).any() || ((f - hi).array() > 1e-9).any()) continue;
        const double cost = 0.5 * f.dot(p.effort_weight.cwiseProduct(f));
        if (cost < best_cost) best_cost = cost, best = f;
    }
    return std::isfinite(best_cost);
}

// min 1/2 |B f - tau|_Q^2 + mu/2 f' W f over the box, by enumeration.
Vec5 brute_least_squares(const AllocationParams& p, const Vec3& tau, const Vec5& lo, const Vec5& hi) {
    const Mat5 H = p.B.transpose() * p.error_weight.asDiagonal() * p.B +
                   Mat5(p.tie_break * p.effort_weight.asDiagonal());
    const Vec5 g = -p.B.transpose() * p.error_weight.asDiagonal() * tau;
    double best_cost = std::numeric_limits<double>::infinity();
    Vec5 best = Vec5::Zero();
    for (int code = 0; code < 243; ++code) {
        int c = code, state[5];
        for (int i = 0; i < 5; ++i) state[i] = c % 3, c /= 3;
        Vec5 f = Vec5::Zero();
        std::vector<int> free;
        for (int i = 0; i < 5; ++i) {
            if (state[i] == 0)
                free.push_back(i);
            else
                f[i] = state[i] == 1 ? lo[i] : hi[i];
        }
        if (!free.empty()) {
            Eigen::MatrixXd HF(free.size(), free.size());
            Eigen::VectorXd rhs(free.size());
            const Vec5 gf = g + H * f;
            for (std::size_t a = 0; a < free.size(); ++a) {
                rhs[a] = -gf[free[a]];
                for (std::size_t b = 0; b < free.size(); ++b) HF(a, b) = H(free[a], free[b]);
            }
            const Eigen::VectorXd x = HF.llt().solve(rhs);
            for (std::size_t k = 0; k < free.size(); ++k) f[free[k]] = x[k];
        }
        if (((f - lo).array() < -1e-12).any() || ((f - hi).array() > 1e-12).any()) continue;
        const double cost = 0.5 * f.dot(H * f) + g.dot(f);
        if (cost < best_cost) best_cost = cost, best = f;
    }
    return best;
}

struct Draw {
    Vec3 tau;
    Vec5 lo, hi;
};

Draw random_draw(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Draw d;
    for (int i = 0; i < 5; ++i) {
        const double a = -4.0 * u(rng), b = 4.0 * u(rng);
        d.lo[i] = a;
        d.hi[i] = u(rng) < 0.1 ? a : b;  // sometimes a fixed actuator
    }
    d.tau = Vec3(12.0 * (u(rng) - 0.5), 8.0 * (u(rng) - 0.5), 4.0 * (u(rng) - 0.5));
    return d;
}

}  // namespace

TEST_CASE("pseudo-inverse: B f = tau and the minimum-effort solution") {
    const Vec5 w(1.0, 2.0, 0.5, 1.0, 3.0);
    const ThrustAllocator a(params_with(w, Vec3::Ones()));
    const Vec3 tau(1.0, -0.5, 0.3);
    const Vec5 f = a.pseudo_inverse(tau);
    CHECK((kActuators.configuration() * f - tau).norm() < 1e-12);
    // Any other solution f + N z costs more: gradient W f is orthogonal to the null space.
    const Eigen::Matrix<double, 5, Eigen::Dynamic> K = Eigen::FullPivLU<Mat35>(kActuators.configuration()).kernel();
    CHECK((K.transpose() * w.cwiseProduct(f)).norm() < 1e-12);
    CHECK((kActuators.configuration() * a.null_space()).norm() < 1e-12);
    CHECK((a.null_space().transpose() * w.asDiagonal() * a.null_space() - Eigen::Matrix2d::Identity()).norm() < 1e-12);
}

TEST_CASE("constrained allocation equals the brute-force optimum on random demands and boxes") {
    std::mt19937_64 rng(7);
    const long cases = test::property_cases(2000);
    int attainable = 0, unattainable = 0;
    for (long k = 0; k < cases; ++k) {
        std::uniform_real_distribution<double> u(0.2, 3.0);
        const Vec5 w(u(rng), u(rng), u(rng), u(rng), u(rng));
        const Vec3 q(u(rng), u(rng), u(rng));
        const AllocationParams p = params_with(w, q);
        const ThrustAllocator a(p);
        const Draw d = random_draw(rng);
        AllocationResult r;
        const Status s = a.allocate(d.tau, d.lo, d.hi, r);
        REQUIRE(((r.f - d.lo).array() >= 0.0).all());
        REQUIRE(((d.hi - r.f).array() >= 0.0).all());
        Vec5 expected;
        if (brute_attainable(p, d.tau, d.lo, d.hi, expected)) {
            ++attainable;
            CHECK(s == Status::Ok);
            CHECK((r.tau - d.tau).cwiseAbs().maxCoeff() <= 1e-9);
            CHECK((r.f - expected).cwiseAbs().maxCoeff() <= 1e-7);
        } else {
            ++unattainable;
            CHECK(s == Status::Unattainable);
            expected = brute_least_squares(p, d.tau, d.lo, d.hi);
            CHECK((r.f - expected).cwiseAbs().maxCoeff() <= 1e-7);
            CHECK(r.iterations <= p.max_iterations);
        }
    }
    CHECK(attainable > cases / 10);  // both branches exercised
    CHECK(unattainable > cases / 10);
}

TEST_CASE("a demand at a corner of the attainable set is attainable (the prefilter's margin)") {
    // tau = B f with every f_i at a bound: on the edge of what the box reaches, where the
    // necessary-condition prefilter must not refuse it on round-off.
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<int> coin(0, 1);
    const long cases = test::property_cases(2000);
    for (long k = 0; k < cases; ++k) {
        std::uniform_real_distribution<double> u(0.2, 3.0);
        const AllocationParams p = params_with(Vec5(u(rng), u(rng), u(rng), u(rng), u(rng)), Vec3::Ones());
        const ThrustAllocator a(p);
        const Draw d = random_draw(rng);
        Vec5 corner;
        for (int i = 0; i < 5; ++i) corner[i] = coin(rng) ? d.hi[i] : d.lo[i];
        const Vec3 tau = p.B * corner;
        AllocationResult r;
        REQUIRE(a.allocate(tau, d.lo, d.hi, r) == Status::Ok);
        CHECK((r.tau - tau).cwiseAbs().maxCoeff() <= 1e-9);
    }
}

TEST_CASE("a warm-started allocation reaches the brute-force optimum from any working set") {
    // The actuator loop starts each sample's active set from the previous one: whatever the
    // start, the result is the optimum (to round-off) with the same status.
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<int> side(-1, 1);
    const long cases = test::property_cases(1000);
    const AllocationParams p = params_with(Vec5::Ones(), Vec3::Ones());
    const ThrustAllocator a(p);
    int unattainable = 0, fewer = 0;
    for (long k = 0; k < cases; ++k) {
        const Draw d = random_draw(rng);
        AllocationResult cold;
        const Status s = a.allocate(d.tau, d.lo, d.hi, cold);
        for (int start = 0; start < 4; ++start) {
            WorkingSet w;
            for (auto& x : w) x = static_cast<std::int8_t>(start == 0 ? 0 : side(rng));
            if (start == 3) w = cold.working_set;  // the optimum's own: one iteration
            AllocationResult warm;
            REQUIRE(a.allocate(d.tau, d.lo, d.hi, warm, &w) == s);
            REQUIRE(((warm.f - d.lo).array() >= 0.0).all());
            REQUIRE(((d.hi - warm.f).array() >= 0.0).all());
            CHECK((warm.f - cold.f).cwiseAbs().maxCoeff() <= 1e-9);
            if (s == Status::Unattainable) {
                CHECK((warm.f - brute_least_squares(p, d.tau, d.lo, d.hi)).cwiseAbs().maxCoeff() <= 1e-7);
                if (start == 3) {
                    CHECK(warm.iterations == 1);
                    fewer += warm.iterations < cold.iterations;
                }
            }
        }
        unattainable += s == Status::Unattainable;
    }
    CHECK(unattainable > cases / 10);
    CHECK(fewer > 0);
}

TEST_CASE("bad bounds or demand: a status, f within the box when there is one") {
    const ThrustAllocator a(allocation_params(kActuators));
    AllocationResult r;
    Vec5 lo = -Vec5::Ones(), hi = Vec5::Ones();
    CHECK(a.allocate(Vec3(std::nan(""), 0, 0), lo, hi, r) == Status::NonFiniteInput);
    CHECK(r.f.isZero());
    lo[2] = 2.0;
    CHECK(a.allocate(Vec3::Zero(), lo, hi, r) == Status::InvalidActuatorBounds);
    CHECK(r.f.allFinite());
    AllocationParams p = allocation_params(kActuators);
    p.B.row(2) = p.B.row(1);
    CHECK(check(p).parameter == "B");
    p = allocation_params(kActuators);
    p.effort_weight[3] = 0.0;
    CHECK(check(p).parameter == "effort_weight[3]");
}

TEST_CASE("bounds of 1e12 and more: the brute-force optimum with those bounds removed, B f = tau, status") {
    // Users write big numbers where they mean "no limit" (inf is refused by the actuator
    // parameters). The reference solves the same problem with those bounds as +-inf: they
    // are never active there, so it is the optimum of the problem with them too.
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const long cases = test::property_cases(2000);
    int attainable = 0, unattainable = 0;
    double worst_ok = 0.0;
    for (long k = 0; k < cases; ++k) {
        const AllocationParams p = params_with(Vec5::Ones(), Vec3::Ones());
        const ThrustAllocator a(p);
        Draw d = random_draw(rng);
        Vec5 lo_ref = d.lo, hi_ref = d.hi;
        for (int i = 0; i < 5; ++i) {
            const double big = std::pow(10.0, 12.0 + 4.0 * u(rng));
            if (u(rng) < 0.4) d.lo[i] = -big, lo_ref[i] = -std::numeric_limits<double>::infinity();
            if (u(rng) < 0.4) d.hi[i] = big, hi_ref[i] = std::numeric_limits<double>::infinity();
        }
        AllocationResult r;
        const Status s = a.allocate(d.tau, d.lo, d.hi, r);
        REQUIRE(((r.f - d.lo).array() >= 0.0).all());
        REQUIRE(((d.hi - r.f).array() >= 0.0).all());
        if (s == Status::Ok) worst_ok = std::max(worst_ok, (p.B * r.f - d.tau).cwiseAbs().maxCoeff());
        Vec5 expected;
        if (brute_attainable(p, d.tau, lo_ref, hi_ref, expected)) {
            ++attainable;
            CHECK(s == Status::Ok);
            CHECK((p.B * r.f - d.tau).cwiseAbs().maxCoeff() <= 1e-9);
            CHECK((r.f - expected).cwiseAbs().maxCoeff() <= 1e-7);
        } else {
            ++unattainable;
            CHECK(s == Status::Unattainable);
        }
    }
    CHECK(worst_ok <= 1e-9);  // Ok means B f = tau
    CHECK(attainable > cases / 10);
    CHECK(unattainable > cases / 20);
}

TEST_CASE("actuator system: a sample whose allocation fails changes no command, bit for bit") {
    ActuatorSystem sys;
    ActuatorSystemOutput out;
    REQUIRE(!is_error(sys.step(Vec3(1.0, 0.5, 0.2), Vec3(0.1, 0.0, 0.0), 0.01, out)));
    const ActuatorCommand before = sys.command();
    REQUIRE(!before.isZero());
    for (const Vec3& nu : {Vec3(1e308, 0.0, 0.0), Vec3(-1e308, 0.0, 0.0), Vec3(1e200, 1e200, 1e200)}) {
        const Status s = sys.step(Vec3(1.0, 0.5, 0.2), nu, 0.01, out);
        CHECK(is_error(s));
        CHECK(std::memcmp(sys.command().data(), before.data(), sizeof(double) * 5) == 0);
        CHECK(std::memcmp(out.command.data(), before.data(), sizeof(double) * 5) == 0);
    }
    // h that is not a period: InvalidTimeStep, nothing moves.
    for (const double h : {0.0, -1.0, std::nan("")}) {
        CHECK(sys.step(Vec3(1.0, 0.5, 0.2), Vec3(0.1, 0.0, 0.0), h, out) == Status::InvalidTimeStep);
        CHECK(std::memcmp(sys.command().data(), before.data(), sizeof(double) * 5) == 0);
    }
    // And the next good sample goes on from there.
    CHECK(!is_error(sys.step(Vec3(1.0, 0.5, 0.2), Vec3(0.1, 0.0, 0.0), 0.01, out)));
}
