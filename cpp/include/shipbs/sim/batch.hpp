// Many closed loops at once (Monte Carlo, sweeps): each run is a ClosedLoopSimulator of
// its own, scored by RunMetrics while it runs and optionally logged; worker threads take
// the runs in order from a shared counter. A run's result does not depend on the thread
// count or on the other runs: the same as ClosedLoopSimulator::run alone.
#pragma once

#include <cstddef>
#include <vector>

#include "shipbs/sim/run_metrics.hpp"
#include "shipbs/sim/simulator.hpp"

namespace shipbs {

// One run. The pointed-to objects must outlive run_batch; a controller may appear in one
// run only (it holds that loop's state). `log` may be empty (metrics only). `guidance`
// (optional: path following, set-points; ClosedLoopSimulator::set_feedback_reference) is a
// prototype: the run gets a copy of its own (FeedbackReference::clone), so the same
// guidance may serve many runs, which share no state, and the prototype is left untouched.
struct BatchRun {
    Controller* controller = nullptr;
    const VesselModel* plant = nullptr;
    const Reference* reference = nullptr;
    const Disturbance* disturbance = nullptr;
    const FeedbackReference* guidance = nullptr;
    VesselState x0{};
    SimulationConfig config{};
    SimulationLog log{};
};

struct BatchResult {
    SimulationSummary summary{};
    RunScores scores{};
};

// Valid runs: non-null objects, distinct controllers, a guidance built for the run's dt,
// each config passing check().
// Returns the index of the first bad run and why, in the ParameterCheck (parameter
// "runs[i].<field>").
ParameterCheck check(const std::vector<BatchRun>& runs);

// Runs every run on `threads` worker threads (each run's guidance copied before any starts) (<= 0: std::thread::hardware_concurrency();
// never more than the runs) and returns their results in order. Throws InvalidParameter
// when check(runs) or check(metrics) fails, before any run starts.
// `monitor` (optional) is polled on the calling thread only (the Python bindings run the
// signal handlers there): within each of its runs as ClosedLoopSimulator::run polls, and
// while it waits for the other workers. Once it returns false every worker stops at its
// next poll and no further run starts: those runs have summary.interrupted set.
std::vector<BatchResult> run_batch(const std::vector<BatchRun>& runs, const RunMetricsParams& metrics = {},
                                   int threads = 0, RunMonitor* monitor = nullptr);

}  // namespace shipbs
