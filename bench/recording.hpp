// Realistic, varying benchmark inputs: every sample of a paper-scenario closed
// loop (SPEC §9, h = 1 ms, RK4, 1 substep) with the state, the controller's
// input and its output, so each component can be replayed on the data it sees
// in a real run (branches are not trivially predicted).
#pragma once

#include <memory>
#include <vector>

#include "shipbs/shipbs.hpp"

namespace shipbs_bench {

struct Sample {
    double t;
    shipbs::VesselState x;         // plant state at t (measured without noise)
    shipbs::ControlInput in;       // what the controller saw at t
    shipbs::ControllerOutput out;  // what it returned
    shipbs::Vec3 d;                // true disturbance at t
};

inline shipbs::VesselState paper_initial_state() {
    shipbs::VesselState x0;
    x0.eta << -0.5, 0.6, shipbs::kPi / 4.0;  // SPEC §9
    return x0;
}

// The first `n` samples of the paper scenario under controller `kind`.
inline std::vector<Sample> record(shipbs::ControllerKind kind, std::size_t n, double h = 1e-3) {
    using namespace shipbs;
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance;
    std::unique_ptr<Controller> controller = make_controller(kind, model, ControllerParams{});
    SimulationConfig config;
    config.dt = h;
    config.duration = static_cast<double>(n) * h;
    ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);
    sim.reset(paper_initial_state());
    std::vector<Sample> samples(n);
    for (std::size_t k = 0; k < n; ++k) {
        Sample& s = samples[k];
        s.t = sim.time();
        s.x = sim.state();
        s.in.eta = s.x.eta;
        s.in.nu = s.x.nu;
        s.in.reference = reference.at(s.t);
        s.d = disturbance.at(s.t);
        sim.step(s.out);
    }
    return samples;
}

}  // namespace shipbs_bench
