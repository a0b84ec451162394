// Fixed-step integrators (SPEC §8): convergence order on a smooth problem,
// against a fine-step reference (RK4 with h/256), by the error ratio when halving h.
#include <doctest/doctest.h>

#include <limits>

#include "test_support.hpp"

using namespace shipbs;

namespace {

const Vec3 kTau(8.0, 3.0, 0.5);

// CyberShip II without its |u|, |v|, |r| damping terms: a smooth right-hand side
// (|.| would cap the order where a velocity crosses zero).
VesselModel smooth_model() {
    VesselParams p = cybership2();
    for (DampingEntry* e : {&p.damping.d11, &p.damping.d22, &p.damping.d23, &p.damping.d32, &p.damping.d33})
        e->abs_u = e->abs_v = e->abs_r = 0.0;
    return VesselModel(p);
}

VesselState start() {
    VesselState x;
    x.eta = Vec3(0.3, -0.2, 0.4);
    x.nu = Vec3(1.0, 0.4, 0.3);
    return x;
}

VesselState solve(Integrator method, double h, double T, const Disturbance& d) {
    const VesselModel model = smooth_model();
    VesselState x = start();
    const long n = std::lround(T / h);
    for (long k = 0; k < n; ++k) {
        REQUIRE(integrate(method, model, d, static_cast<double>(k) * h, x, kTau, h, 1) == Status::Ok);
    }
    return x;
}

double error(const VesselState& a, const VesselState& b) {
    return std::max((a.eta - b.eta).cwiseAbs().maxCoeff(), (a.nu - b.nu).cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("RK4 is 4th order and Euler 1st order on a smooth problem") {
    const SinusoidalDisturbance d(Vec3(1.0, 0.5, 0.1), Vec3(2.0, 1.0, 0.3), Vec3(1.3, 0.7, 2.1), Vec3(0.2, 0.0, 1.0));
    const double T = 2.0, h = 0.02;
    const VesselState ref = solve(Integrator::RK4, h / 256.0, T, d);
    const double rk_1 = error(solve(Integrator::RK4, h, T, d), ref);
    const double rk_2 = error(solve(Integrator::RK4, h / 2.0, T, d), ref);
    const double rk_4 = error(solve(Integrator::RK4, h / 4.0, T, d), ref);
    const double eu_1 = error(solve(Integrator::Euler, h, T, d), ref);
    const double eu_2 = error(solve(Integrator::Euler, h / 2.0, T, d), ref);
    const double eu_4 = error(solve(Integrator::Euler, h / 4.0, T, d), ref);
    MESSAGE("RK4 errors ", rk_1, ", ", rk_2, ", ", rk_4, " ratios ", rk_1 / rk_2, ", ", rk_2 / rk_4, "; Euler errors ",
            eu_1, ", ", eu_2, ", ", eu_4, " ratios ", eu_1 / eu_2, ", ", eu_2 / eu_4);
    CHECK(rk_1 / rk_2 == doctest::Approx(16.0).epsilon(0.1));
    CHECK(rk_2 / rk_4 == doctest::Approx(16.0).epsilon(0.1));
    CHECK(eu_1 / eu_2 == doctest::Approx(2.0).epsilon(0.1));
    CHECK(eu_2 / eu_4 == doctest::Approx(2.0).epsilon(0.1));
}

TEST_CASE("integrate with n substeps equals n single steps of h/n") {
    const VesselModel model(cybership2());
    const PaperDisturbance d;
    const VesselState x0 = start();
    for (Integrator method : {Integrator::RK4, Integrator::Euler}) {
        VesselState manual = x0;
        const double h = 0.01, t0 = 3.0;
        for (int i = 0; i < 5; ++i)
            manual = method == Integrator::RK4 ? rk4_step(model, d, t0 + i * h / 5, manual, kTau, h / 5)
                                               : euler_step(model, d, t0 + i * h / 5, manual, kTau, h / 5);
        VesselState sub = x0;
        REQUIRE(integrate(method, model, d, t0, sub, kTau, h, 5) == Status::Ok);
        CHECK(error(manual, sub) <= 1e-15);
    }
}

TEST_CASE("Euler step is x + h f(t, x)") {
    const VesselModel model(cybership2());
    const PaperDisturbance d;
    const VesselState x0 = start();
    const double t = 1.7, h = 0.05;
    const StateDerivative f = model.dynamics(x0.eta, x0.nu, kTau, d.at(t));
    const VesselState x1 = euler_step(model, d, t, x0, kTau, h);
    CHECK((x1.eta - (x0.eta + h * f.eta_dot)).cwiseAbs().maxCoeff() <= 1e-15);
    CHECK((x1.nu - (x0.nu + h * f.nu_dot)).cwiseAbs().maxCoeff() <= 1e-15);
}

// The RK4 stages share their trigonometry (math.hpp sin_cos_shifted, PaperDisturbance::at_stages):
// against long double sinl/cosl of the same angles, independent of both.
TEST_CASE("sin_cos_shifted is sin and cos of a + b to 4e-16, small and large b" * doctest::test_suite("long_double")) {
    std::mt19937_64 rng(5);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        const double a = test::uniform(rng, -100.0, 100.0);
        const double b = i % 3 ? test::uniform(rng, -1e-3, 1e-3) : test::uniform(rng, -3.0, 3.0);
        const SinCos r = sin_cos_shifted(sin_cos(a), b);
        const long double sum = static_cast<long double>(a) + static_cast<long double>(b);
        worst = std::max({worst, static_cast<double>(std::abs(r.s - std::sin(sum))),
                          static_cast<double>(std::abs(r.c - std::cos(sum)))});
    }
    MESSAGE("largest |error| " << worst);
    CHECK(worst <= 4e-16);
}

TEST_CASE("PaperDisturbance::at_stages is (50) at t, t + h/2, t + h to round-off") {
    const PaperDisturbance d;
    // (50) in long double from its equation (SPEC §10), at the exact stage time.
    auto truth = [](long double t) {
        const long double pi = 3.141592653589793238462643383279502884L;
        return Eigen::Matrix<long double, 3, 1>(
            13.0L + 20.0L * std::sin(0.02L * t) + 15.0L * std::sin(0.1L * t),
            -9.0L + 20.0L * std::sin(0.02L * t - pi / 6.0L) + 15.0L * std::sin(0.3L * t),
            -10.0L * std::sin(0.09L * t + pi / 3.0L) - 40.0L * std::sin(0.01L * t));
    };
    std::mt19937_64 rng(9);
    double worst_stages = 0.0, worst_at = 0.0;
    for (int i = 0; i < 20000; ++i) {
        const double t = i % 2 ? test::uniform(rng, 0.0, 300.0) : test::uniform(rng, 0.0, 1e4);
        const double h = test::log_uniform(rng, 1e-5, 0.1);
        Vec3 stage[3];
        d.at_stages(t, h, stage[0], stage[1], stage[2]);
        const double times[3] = {t, t + 0.5 * h, t + h};
        for (int k = 0; k < 3; ++k) {
            const auto exact = truth(static_cast<long double>(times[k]));
            // the error a double evaluation of the phase 0.3 t must make: |d'| * ulp(t)
            const double scale = 40.0 * (1.0 + 0.3 * times[k]) * std::numeric_limits<double>::epsilon();
            worst_stages = std::max(
                worst_stages,
                static_cast<double>((stage[k].cast<long double>() - exact).cwiseAbs().maxCoeff()) / scale);
            worst_at = std::max(
                worst_at,
                static_cast<double>((d.at(times[k]).cast<long double>() - exact).cwiseAbs().maxCoeff()) / scale);
        }
    }
    MESSAGE("largest error / (40 (1 + 0.3 t) eps): at_stages " << worst_stages << ", at() " << worst_at);
    CHECK(worst_stages <= 2.0);
    CHECK(worst_at <= 2.0);
}

TEST_CASE("rk4_step with shared trigonometry is the classical RK4 of (1) to round-off") {
    // The textbook RK4 written out here, with libm sin/cos and d(t) at each stage.
    const VesselModel model(cybership2());
    const PaperDisturbance d;
    auto f = [&](double t, const VesselState& x) {
        const StateDerivative dx = model.dynamics(x.eta, x.nu, kTau, d.at(t));
        return VesselState{dx.eta_dot, dx.nu_dot};
    };
    auto plus = [](const VesselState& x, double a, const VesselState& k) {
        return VesselState{x.eta + a * k.eta, x.nu + a * k.nu};
    };
    std::mt19937_64 rng(3);
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i) {
        VesselState x;
        x.eta = test::uniform3(rng, -20.0, 20.0);
        x.nu = test::uniform3(rng, -2.0, 2.0);
        const double t = test::uniform(rng, 0.0, 300.0), h = test::log_uniform(rng, 1e-4, 0.05);
        const VesselState k1 = f(t, x), k2 = f(t + h / 2, plus(x, h / 2, k1)), k3 = f(t + h / 2, plus(x, h / 2, k2)),
                          k4 = f(t + h, plus(x, h, k3));
        const VesselState expected{x.eta + h / 6 * (k1.eta + 2 * k2.eta + 2 * k3.eta + k4.eta),
                                   x.nu + h / 6 * (k1.nu + 2 * k2.nu + 2 * k3.nu + k4.nu)};
        const VesselState got = rk4_step(model, d, t, x, kTau, h);
        // relative to the step's size: the increment is what carries the round-off
        const double increment = std::max((expected.eta - x.eta).cwiseAbs().maxCoeff(),
                                          (expected.nu - x.nu).cwiseAbs().maxCoeff());
        worst = std::max(worst, error(got, expected) / (std::numeric_limits<double>::epsilon() *
                                                        (increment + x.eta.cwiseAbs().maxCoeff())));
    }
    MESSAGE("largest |rk4_step - textbook RK4| / (eps (|increment| + |eta|)): " << worst);
    CHECK(worst <= 8.0);
}
