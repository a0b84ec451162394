// FTDO (S-1), SPEC §4, open loop: a plant driven by a known, held tau under a known
// disturbance; the observer sees only nu and tau. Expectations:
//  - d_hat moves at most h kappa2 per sample (d_hat' = kappa2 sign(Pi)), so it cannot
//    reach |d_i| before |d_i| / kappa2: a lower bound on the convergence time;
//  - it converges in finite time (measured, bounded below) and then stays within a
//    small band (measured, bounded below).
#include <doctest/doctest.h>

#include "test_support.hpp"

using namespace shipbs;

namespace {

struct ObserverRun {
    double converge_time = 0.0;    // last t with max_i |d_i - d_hat_i| > tol
    double max_error_after = 0.0;  // max over t >= t_check
    double max_rate = 0.0;         // max |d_hat_{k+1} - d_hat_k| / h
    double max_momentum_error_after = 0.0;
};

ObserverRun run_observer(const Disturbance& d, double duration, double tol, double t_check) {
    const double h = 1e-3;
    const VesselModel model(cybership2());
    FiniteTimeDisturbanceObserver observer(model);
    VesselState x;
    x.nu = Vec3(0.2, -0.1, 0.05);
    observer.reset(x.nu);
    ObserverRun r;
    const long n = std::lround(duration / h);
    for (long k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) * h;
        const Vec3 tau(5.0 + 3.0 * std::sin(0.5 * t), 2.0 * std::cos(0.3 * t), 0.5 * std::sin(0.7 * t));
        REQUIRE(integrate(Integrator::RK4, model, d, t, x, tau, h, 4) == Status::Ok);  // tau held over the sample
        const Vec3 before = observer.d_hat();
        REQUIRE(observer.step(x.nu, tau, h) == Status::Ok);
        const Vec3& d_hat = observer.d_hat();
        r.max_rate = std::max(r.max_rate, (d_hat - before).cwiseAbs().maxCoeff() / h);
        const double err = (d.at(t + h) - d_hat).cwiseAbs().maxCoeff();
        if (err > tol) r.converge_time = t + h;
        if (t + h >= t_check) {
            r.max_error_after = std::max(r.max_error_after, err);
            r.max_momentum_error_after = std::max(r.max_momentum_error_after,
                                                  observer.momentum_error().cwiseAbs().maxCoeff());
        }
    }
    return r;
}

}  // namespace

TEST_CASE("FTDO converges to a constant disturbance in finite time") {
    const Vec3 d(10.0, -8.0, 5.0);
    const ConstantDisturbance disturbance(d);
    const double kappa2 = 6.0, tol = 0.05;
    const ObserverRun r = run_observer(disturbance, 10.0, tol, 5.0);
    MESSAGE("constant d: converged (|d - d_hat| <= ", tol, " N) at ", r.converge_time, " s; lower bound ",
            (d.cwiseAbs().maxCoeff() - tol) / kappa2, " s; max error after 5 s ", r.max_error_after,
            " N; max |Pi| after 5 s ", r.max_momentum_error_after, "; max rate ", r.max_rate);
    CHECK(r.max_rate <= kappa2 * (1.0 + 1e-9));                                 // d_hat' = kappa2 sign(Pi)
    CHECK(r.converge_time >= (d.cwiseAbs().maxCoeff() - tol) / kappa2 - 1e-3);  // cannot be faster
    CHECK(r.converge_time <= 3.0);
    CHECK(r.max_error_after <= 2e-3);  // measured 1.0e-3: the IMEX drift lags one sample
}

TEST_CASE("FTDO tracks a sinusoidal disturbance after a finite time") {
    // |d'| <= 2, 2.4, 0.8 N/s < kappa2 = 6: within the observer's reach.
    const SinusoidalDisturbance disturbance(Vec3(5.0, -3.0, 0.0), Vec3(4.0, 3.0, 2.0), Vec3(0.5, 0.8, 0.4),
                                            Vec3(0.0, 1.0, 0.0));
    const double tol = 0.05;
    const ObserverRun r = run_observer(disturbance, 15.0, tol, 5.0);
    MESSAGE("sinusoidal d: converged (|d - d_hat| <= ", tol, " N) at ", r.converge_time, " s; max error after 5 s ",
            r.max_error_after, " N; max |Pi| after 5 s ", r.max_momentum_error_after);
    CHECK(r.max_rate <= 6.0 * (1.0 + 1e-9));
    CHECK(r.converge_time <= 3.0);
    CHECK(r.max_error_after <= 0.02);  // measured 9.2e-3
}

TEST_CASE("FTDO with a disturbance faster than kappa2 cannot follow it (the bound is real)") {
    // d' = 20 N/s amplitude > kappa2 = 6: d_hat lags; the same check must fail here.
    const SinusoidalDisturbance disturbance(Vec3::Zero(), Vec3(10.0, 10.0, 10.0), Vec3(2.0, 2.0, 2.0), Vec3::Zero());
    const ObserverRun r = run_observer(disturbance, 8.0, 0.05, 5.0);
    MESSAGE("fast d: max error after 5 s ", r.max_error_after, " N");
    CHECK(r.max_error_after > 1.0);
}
