#include "shipbs/sim/batch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <unordered_set>

namespace shipbs {

namespace {

// One stop flag for the whole batch: the calling thread's monitor sets it, every worker
// reads it (a relaxed load per poll: the runs share nothing else).
class BatchStop final : public RunMonitor {
public:
    BatchStop(std::atomic<bool>& stop, RunMonitor* caller) : stop_(stop), caller_(caller) {}
    bool keep_going() noexcept override {
        if (stop_.load(std::memory_order_relaxed)) return false;
        if (caller_ && !caller_->keep_going()) {
            stop_.store(true, std::memory_order_relaxed);
            return false;
        }
        return true;
    }

private:
    std::atomic<bool>& stop_;
    RunMonitor* caller_;  // null on the other workers
};

// A guidance is updated every dt: it must have been built for that period (to round-off).
bool same_period(double h, double dt) noexcept { return std::abs(h - dt) <= 1e-9 * std::abs(dt); }

// How often the calling thread polls the monitor once its own share of runs is done.
constexpr std::chrono::milliseconds kWaitPoll{10};

}  // namespace

ParameterCheck check(const std::vector<BatchRun>& runs) {
    ParameterCheck r;
    std::unordered_set<const Controller*> controllers;
    for (std::size_t i = 0; i < runs.size() && r.ok(); ++i) {
        const BatchRun& run = runs[i];
        const std::string where = "runs[" + std::to_string(i) + "]";
        if (!run.controller || !run.plant || !run.reference || !run.disturbance) {
            r.parameter = where;
            r.message = where + " needs a controller, a plant, a reference and a disturbance";
        } else if (!controllers.insert(run.controller).second) {
            r.parameter = where + ".controller";
            r.message = where + " uses a controller of an earlier run: give each run its own";
        } else if (run.guidance && !same_period(run.guidance->period(), run.config.dt)) {
            r.parameter = where + ".guidance";
            r.message = where + ".guidance runs at h = " + detail::format_value(run.guidance->period()) + " s, but " +
                        where + ".config.dt = " + detail::format_value(run.config.dt) +
                        " s: build the guidance with the run's dt";
        } else if (!(run.x0.eta.allFinite() && run.x0.nu.allFinite())) {
            r.parameter = where + ".x0";
            r.message = where + ".x0 must be finite";
        } else {
            const ParameterCheck c = check(run.config);
            if (!c.ok()) {
                r.parameter = where + "." + c.parameter;
                r.message = where + ": " + c.message;
            }
        }
    }
    return r;
}

std::vector<BatchResult> run_batch(const std::vector<BatchRun>& runs, const RunMetricsParams& metrics, int threads,
                                   RunMonitor* monitor) {
    check(runs).throw_if_invalid();
    check(metrics).throw_if_invalid();
    std::vector<BatchResult> results(runs.size());
    // Each run's own guidance, copied here (it allocates, so may throw) rather than in a worker.
    std::vector<std::unique_ptr<FeedbackReference>> guidance(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i)
        if (runs[i].guidance) guidance[i] = runs[i].guidance->clone();
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    const auto work = [&](RunMonitor& m) noexcept {
        RunMetrics scores(metrics);  // checked above: cannot throw
        for (std::size_t i = next++; i < runs.size(); i = next++) {
            if (!m.keep_going()) {  // stopped: the runs not started are marked, not run
                results[i].summary.interrupted = results[i].summary.stopped_early = true;
                continue;
            }
            const BatchRun& run = runs[i];
            ClosedLoopSimulator sim(*run.controller, *run.plant, *run.reference, *run.disturbance, run.config);
            sim.set_feedback_reference(guidance[i].get());  // null: the run's reference
            results[i].summary = sim.run(run.x0, run.log, scores, &m);
            results[i].scores = scores.scores();
        }
    };
    std::size_t n = threads > 0 ? static_cast<std::size_t>(threads) : std::max(1u, std::thread::hardware_concurrency());
    n = std::min(n, runs.size());
    std::atomic<std::size_t> busy{n > 0 ? n - 1 : 0};
    std::vector<std::thread> pool;
    for (std::size_t k = 1; k < n; ++k)
        pool.emplace_back([&]() noexcept {
            BatchStop shared(stop, nullptr);
            work(shared);
            busy.fetch_sub(1);
        });
    BatchStop caller(stop, monitor);
    work(caller);                         // the calling thread is the first worker
    while (monitor && busy.load() > 0) {  // keep polling while the others finish
        std::this_thread::sleep_for(kWaitPoll);
        caller.keep_going();
    }
    for (auto& t : pool) t.join();
    return results;
}

}  // namespace shipbs
