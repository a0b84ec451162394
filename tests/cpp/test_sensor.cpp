// The sensor model measured from its own output: rate, delay, bias, noise statistics,
// dropout schedule (deterministic and seeded random), heading wrap, seeding.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "test_support.hpp"

using namespace shipbs;

namespace {
// A known true state at sample k: a ramp in every component, heading beyond pi.
VesselState truth(std::size_t k) {
    const double t = 1e-3 * static_cast<double>(k);
    VesselState x;
    x.eta = Vec3(t, 2.0 * t, 3.0 + t);
    x.nu = Vec3(-t, 0.5 * t, 0.1 * t);
    return x;
}
}  // namespace

TEST_CASE("sensor: rate, delay and bias as configured, exactly, without noise") {
    SensorParams p;
    p.pose.rate = 50.0;  // every 20 control samples at 1 kHz
    p.pose.delay = 7;
    p.pose.bias = Vec3(0.1, -0.2, 0.0);
    p.velocity.enabled = true;
    p.velocity.rate = 10.0;
    p.velocity.delay = 0;
    p.wrap_heading = false;
    Sensor s(p, 1e-3);
    CHECK(s.pose_period() == 20);
    CHECK(s.velocity_period() == 100);
    std::size_t poses = 0, velocities = 0;
    Measurement m;
    for (std::size_t k = 0; k < 1000; ++k) {
        CHECK(s.sample(k, truth(k), m) == Status::Ok);
        CHECK(m.has_pose == (k % 20 == 0));
        CHECK(m.has_velocity == (k % 100 == 0));
        if (m.has_pose) {
            ++poses;
            const std::size_t delayed = k >= 7 ? k - 7 : 0;
            CHECK((m.eta - (truth(delayed).eta + p.pose.bias)).cwiseAbs().maxCoeff() == doctest::Approx(0.0));
        }
        if (m.has_velocity) {
            ++velocities;
            CHECK((m.nu - truth(k).nu).cwiseAbs().maxCoeff() == 0.0);
        }
    }
    CHECK(poses == 50);
    CHECK(velocities == 10);
}

TEST_CASE("sensor: the noise has the configured mean (the bias) and std per component, and is seeded") {
    SensorParams p;
    p.pose.noise_std = Vec3(1e-3, 2e-3, 5e-4);
    p.pose.bias = Vec3(0.0, 1e-3, 0.0);
    p.wrap_heading = false;
    p.seed = 42;
    Sensor s(p, 1e-3);
    const std::size_t n = 200000;
    Vec3 sum = Vec3::Zero(), sum2 = Vec3::Zero();
    std::vector<double> first(n);
    Measurement m;
    const VesselState x = truth(0);
    for (std::size_t k = 0; k < n; ++k) {
        s.sample(k, x, m);
        const Vec3 e = m.eta - x.eta;
        sum += e;
        sum2 += e.cwiseProduct(e);
        first[k] = m.eta[0];
    }
    const Vec3 mean = sum / double(n);
    const Vec3 std = (sum2 / double(n) - mean.cwiseProduct(mean)).cwiseSqrt();
    for (int i = 0; i < 3; ++i) {
        // 5 standard errors: sigma / sqrt(n) for the mean, sigma / sqrt(2n) for the std
        CHECK(std::abs(mean[i] - p.pose.bias[i]) < 5.0 * p.pose.noise_std[i] / std::sqrt(double(n)));
        CHECK(std::abs(std[i] - p.pose.noise_std[i]) < 5.0 * p.pose.noise_std[i] / std::sqrt(2.0 * double(n)));
    }
    s.reset();  // the same seed gives the same samples
    for (std::size_t k = 0; k < 1000; ++k) {
        s.sample(k, x, m);
        CHECK(m.eta[0] == first[k]);
    }
}

TEST_CASE("sensor: scheduled dropouts remove exactly the configured bursts and report PoseDropout") {
    SensorParams p;
    p.pose.dropout = {30.0, 20.0, 0.5, 0.0};  // 0.5 s every 30 s from t = 20 s
    Sensor s(p, 1e-3);
    Measurement m;
    std::size_t missing = 0;
    for (std::size_t k = 0; k <= 90000; ++k) {
        const double t = 1e-3 * double(k);
        const bool expected_missing = (t >= 20.0 - 1e-12 && std::fmod(t - 20.0 + 1e-12, 30.0) < 0.5);
        const Status st = s.sample(k, truth(k), m);
        CHECK(m.has_pose == !expected_missing);
        CHECK((st == Status::PoseDropout) == expected_missing);
        missing += !m.has_pose;
    }
    CHECK(missing == 3 * 500);  // bursts at 20, 50, 80 s of 500 samples each
}

TEST_CASE("sensor: random dropouts come in bursts of the configured length at the configured rate") {
    SensorParams p;
    p.pose.dropout.rate = 0.2;      // bursts per second
    p.pose.dropout.duration = 0.1;  // 100 samples
    p.seed = 3;
    Sensor s(p, 1e-3);
    Measurement m;
    std::size_t bursts = 0, run = 0;
    std::vector<std::size_t> lengths;
    const std::size_t n = 2000000;  // 2000 s: ~400 bursts
    for (std::size_t k = 0; k < n; ++k) {
        s.sample(k, truth(0), m);
        if (!m.has_pose) {
            ++run;
        } else if (run > 0) {
            lengths.push_back(run);
            ++bursts;
            run = 0;
        }
    }
    const double expected = 0.2 * 2000.0 * (1.0 - 0.2 * 0.1);  // no new burst starts inside one
    CHECK(std::abs(double(bursts) - expected) < 5.0 * std::sqrt(expected));
    std::size_t exact = 0;
    for (std::size_t len : lengths) exact += (len % 100 == 0);  // back-to-back bursts merge
    CHECK(exact == lengths.size());
}

TEST_CASE("sensor: the heading is wrapped to [-pi, pi) like a compass; checks name the field") {
    SensorParams p;
    Sensor s(p, 1e-3);
    Measurement m;
    VesselState x;
    x.eta = Vec3(0.0, 0.0, 3.0 * kPi + 0.25);
    s.sample(0, x, m);
    CHECK(m.eta[2] == doctest::Approx(-kPi + 0.25));
    SensorParams bad;
    bad.pose.rate = 300.0;  // does not divide 1 kHz
    CHECK(check(bad, 1e-3).parameter == "pose.rate");
    bad = SensorParams{};
    bad.pose.delay = kMaxSensorDelay + 1;
    CHECK(check(bad, 1e-3).parameter == "pose.delay");
    bad = SensorParams{};
    bad.velocity.enabled = true;
    bad.velocity.noise_std[1] = -1.0;
    CHECK(check(bad, 1e-3).parameter == "velocity.noise_std[1]");
    bad = SensorParams{};
    bad.pose.dropout = {1.0, 0.0, 2.0, 0.0};
    CHECK(check(bad, 1e-3).parameter == "pose.dropout.duration");
    CHECK_THROWS_AS(Sensor(bad, 1e-3), InvalidParameter);
}
