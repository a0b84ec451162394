// Environment (SPEC §13): the ocean current in the plant, wave-drift loads and the
// simulator hooks (calm water unchanged; a drifting vessel moves with the current).
#include <doctest/doctest.h>

#include <Eigen/LU>

#include "test_support.hpp"

using namespace shipbs;

TEST_CASE("current: a vessel at rest in the water drifts with the current, unforced") {
    const VesselModel model(cybership2());
    OceanCurrentParams p;
    p.speed = 0.05;
    p.direction = 0.7;
    const OceanCurrent current(p);
    const ConstantDisturbance none;
    VesselState x;
    x.eta = Vec3(1.0, 2.0, 0.3);
    x.nu = current.body_velocity(0.0, x.eta[2]);  // nu_r = 0
    for (int k = 0; k < 1000; ++k)
        REQUIRE(integrate(Integrator::RK4, model, none, current, 0.1 * k, x, Vec3::Zero(), 0.1, 1) == Status::Ok);
    CHECK(x.eta[0] == doctest::Approx(1.0 + 100.0 * 0.05 * std::cos(0.7)).epsilon(1e-9));
    CHECK(x.eta[1] == doctest::Approx(2.0 + 100.0 * 0.05 * std::sin(0.7)).epsilon(1e-9));
    CHECK(x.eta[2] == doctest::Approx(0.3));
}

TEST_CASE("current: the relative-velocity dynamics by hand, with a turning vessel and varying current") {
    const VesselModel model(cybership2());
    OceanCurrentParams p;
    p.speed = 0.1;
    p.direction = -0.4;
    p.speed_amplitude = 0.03;
    p.direction_amplitude = 0.2;
    p.period = 50.0;
    const OceanCurrent current(p);
    const double t = 7.0, psi = 1.1;
    const Vec3 nu(0.3, -0.05, 0.2), tau(1.0, 0.5, -0.2), d(0.1, 0.0, 0.05);
    const StateDerivative got = current.dynamics(model, t, Vec3(0.0, 0.0, psi), nu, tau, d);
    // nu_c(t, psi) by hand, its time derivative by a central difference along the motion.
    auto nu_c = [&](double tt, double ps) {
        const double V = 0.1 + 0.03 * std::sin(2 * kPi * tt / 50.0), b = -0.4 + 0.2 * std::sin(2 * kPi * tt / 50.0);
        return Vec3(V * std::cos(b - ps), V * std::sin(b - ps), 0.0);
    };
    const double e = 1e-6;
    const Vec3 nu_c_dot = (nu_c(t + e, psi + e * nu[2]) - nu_c(t - e, psi - e * nu[2])) / (2 * e);
    const Vec3 nu_r = nu - nu_c(t, psi);
    const Vec3 expected = model.M().inverse() * (tau + d - (model.C(nu_r) + model.D(nu_r)) * nu_r) + nu_c_dot;
    CHECK((got.nu_dot - expected).cwiseAbs().maxCoeff() < 1e-8);
    p.speed = -1.0;
    CHECK(check(p).parameter == "speed");
}

TEST_CASE("current: a steady one (no amplitude: its velocity from constants) by hand as well") {
    const VesselModel model(cybership2());
    OceanCurrentParams p;
    p.speed = 0.1;
    p.direction = -0.4;
    const OceanCurrent current(p);
    const double t = 7.0, psi = 1.1;
    const Vec3 nu(0.3, -0.05, 0.2), tau(1.0, 0.5, -0.2), d(0.1, 0.0, 0.05);
    const StateDerivative got = current.dynamics(model, t, Vec3(0.0, 0.0, psi), nu, tau, d);
    auto nu_c = [&](double ps) { return Vec3(0.1 * std::cos(-0.4 - ps), 0.1 * std::sin(-0.4 - ps), 0.0); };
    const double e = 1e-6;
    const Vec3 nu_c_dot = (nu_c(psi + e * nu[2]) - nu_c(psi - e * nu[2])) / (2 * e);  // the turn alone
    const Vec3 nu_r = nu - nu_c(psi);
    const Vec3 expected = model.M().inverse() * (tau + d - (model.C(nu_r) + model.D(nu_r)) * nu_r) + nu_c_dot;
    CHECK((got.nu_dot - expected).cwiseAbs().maxCoeff() < 1e-8);
    CHECK(current.acceleration(t) == Eigen::Vector2d::Zero());
    CHECK((current.velocity(123.4) - Eigen::Vector2d(0.1 * std::cos(-0.4), 0.1 * std::sin(-0.4))).norm() == 0.0);
}

TEST_CASE("wave drift: seeded, reproducible, with the stationary mean and std asked for") {
    WaveDriftParams p;
    p.mean = Vec3(0.5, -0.2, 0.0);
    p.std = Vec3(0.1, 0.2, 0.05);
    p.time_constant = 20.0;
    p.duration = 200000.0;
    p.grid_dt = 1.0;
    const WaveDriftDisturbance a(p), b(p);
    CHECK(a.at(1234.5) == b.at(1234.5));
    Vec3 sum = Vec3::Zero(), sq = Vec3::Zero();
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
        const Vec3 v = a.at(k * 1.0) - p.mean;
        sum += v;
        sq += v.cwiseProduct(v);
    }
    const Vec3 mean = sum / n, std = (sq / n - mean.cwiseProduct(mean)).cwiseSqrt();
    for (int i = 0; i < 3; ++i) {
        CHECK(std::abs(mean[i]) < 0.05 * p.std[i] * 3);  // correlated samples: ~n/(2T) independent
        CHECK(std[i] == doctest::Approx(p.std[i]).epsilon(0.05));
    }
    p.seed = 2;
    CHECK(WaveDriftDisturbance(p).at(1234.5) != a.at(1234.5));
}

TEST_CASE("wave motion and trajectories reject what they cannot discretize") {
    WaveMotionParams w;
    w.significant_height = 2.0;
    w.peak_frequency = 1e200;
    CHECK_THROWS_AS(WaveMotion(w, 0.02), InvalidParameter);
    // a huge but finite H_s is blamed on itself, not on the discretization it overflows
    WaveMotionParams high;
    high.significant_height = 1e200;
    CHECK(check(high).parameter == "significant_height");
    try {
        WaveMotion(high, 0.02);
        FAIL("accepted");
    } catch (const InvalidParameter& e) {
        CHECK(e.parameter() == "significant_height");
    }
    high.significant_height = 1e150;  // finite spectrum: accepted
    CHECK(check(high).ok());
    WaypointTrajectoryParams p;
    p.waypoints = {{0, 0, 0.1}, {5, 0, 0.1}, {5, 5, 0.1}};
    p.ramp_time = 1e-300;
    CHECK_THROWS_AS(WaypointTrajectory{p}, InvalidParameter);
}

TEST_CASE("simulator: calm-water environment fields leave a run bit-identical; a current changes it") {
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance(0.1);
    SimulationConfig c;
    c.dt = 0.01;
    c.duration = 20.0;
    auto run = [&](const SimulationConfig& config) {
        auto ctrl = make_controller(ControllerKind::Nonsingular, model);
        ClosedLoopSimulator sim(*ctrl, model, reference, disturbance, config);
        ControllerOutput out;
        sim.reset(test::paper_initial_state());
        for (int k = 0; k < 2000; ++k) sim.step(out);
        return sim.state();
    };
    const VesselState plain = run(c);
    SimulationConfig calm = c;
    calm.environment.waves.seed = 99;          // no waves (H_s = 0): the seed is irrelevant
    calm.environment.current.direction = 1.0;  // no speed: no current
    const VesselState same = run(calm);
    CHECK(same.eta == plain.eta);
    CHECK(same.nu == plain.nu);
    SimulationConfig wet = c;
    wet.environment.current.speed = 0.05;
    CHECK(run(wet).eta != plain.eta);
    SimulationConfig bad = c;
    bad.environment.waves.peak_frequency = -1.0;
    CHECK(check(bad).parameter == "environment.wave.peak_frequency");
}
