// Shared helpers of the C++ tests: the paper scenario with full logs, seeded
// random draws, and the property-test case count.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/QR>
#include <shipbs/shipbs.hpp>

namespace shipbs::test {

extern long g_property_cases;  // set by main.cpp from --property-cases / SHIPBS_PROPERTY_CASES

inline long property_cases(long default_cases) { return g_property_cases > 0 ? g_property_cases : default_cases; }

// SPEC §9 initial state.
inline VesselState paper_initial_state() {
    VesselState x;
    x.eta = Vec3(-0.5, 0.6, kPi / 4.0);
    x.nu = Vec3::Zero();
    return x;
}

// Row-major n x 3 log of one closed-loop run.
struct ScenarioLog {
    std::vector<double> t, eta, eta_d, tau, tau_demand, d, d_hat, z1, xi1;
    std::vector<std::int32_t> status;
    SimulationSummary summary;
    std::size_t rows() const { return t.size(); }
    Vec3 row(const std::vector<double>& v, std::size_t i) const { return Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); }
};

inline ScenarioLog run_scenario(ControllerKind kind, const ControllerParams& params, double duration, double dt = 1e-3,
                                const Disturbance* disturbance = nullptr) {
    const VesselModel model(cybership2());
    auto controller = make_controller(kind, model, params);
    const PaperReference reference;
    const PaperDisturbance paper_disturbance;
    SimulationConfig config;
    config.dt = dt;
    config.duration = duration;
    ClosedLoopSimulator sim(*controller, model, reference, disturbance ? *disturbance : paper_disturbance, config);
    const std::size_t n = log_count(config);
    ScenarioLog log;
    log.t.resize(n);
    for (auto* v : {&log.eta, &log.eta_d, &log.tau, &log.tau_demand, &log.d, &log.d_hat, &log.z1, &log.xi1})
        v->resize(3 * n);
    log.status.resize(n);
    SimulationLog buffers;
    buffers.capacity = n;
    buffers.t = log.t.data();
    buffers.eta = log.eta.data();
    buffers.eta_d = log.eta_d.data();
    buffers.tau = log.tau.data();
    buffers.tau_demand = log.tau_demand.data();
    buffers.d = log.d.data();
    buffers.d_hat = log.d_hat.data();
    buffers.z1 = log.z1.data();
    buffers.xi1 = log.xi1.data();
    buffers.status = log.status.data();
    log.summary = sim.run(paper_initial_state(), buffers);
    return log;
}

inline ControllerParams explicit_params() {
    ControllerParams p;
    p.observer.discretization = Discretization::Explicit;
    p.filter.discretization = Discretization::Explicit;
    p.compensator_discretization = Discretization::Explicit;
    return p;
}

// Uniform in [lo, hi] and log-uniform in [lo, hi] (lo > 0).
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline double log_uniform(std::mt19937_64& rng, double lo, double hi) {
    return std::exp(uniform(rng, std::log(lo), std::log(hi)));
}
inline Vec3 uniform3(std::mt19937_64& rng, double lo, double hi) {
    return Vec3(uniform(rng, lo, hi), uniform(rng, lo, hi), uniform(rng, lo, hi));
}
inline Vec3 log_uniform3(std::mt19937_64& rng, double lo, double hi) {
    return Vec3(log_uniform(rng, lo, hi), log_uniform(rng, lo, hi), log_uniform(rng, lo, hi));
}

// A random symmetric positive definite matrix Q diag(e) Q' with eigenvalues in [lo, hi].
inline Mat3 random_spd(std::mt19937_64& rng, double lo, double hi) {
    Mat3 A;
    for (int i = 0; i < 9; ++i) A(i / 3, i % 3) = uniform(rng, -1.0, 1.0);
    const Eigen::HouseholderQR<Mat3> qr(A);
    const Mat3 Q = qr.householderQ();
    return Q * Vec3(uniform(rng, lo, hi), uniform(rng, lo, hi), uniform(rng, lo, hi)).asDiagonal() * Q.transpose();
}

}  // namespace shipbs::test
