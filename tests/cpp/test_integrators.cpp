// Fixed-step integrators (SPEC §8): convergence order on a smooth problem,
// against a fine-step reference (RK4 with h/256), by the error ratio when halving h.
#include <doctest/doctest.h>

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
