// Whole-run throughput of the raw C++ closed loop: the baseline the Python layers are
// measured against (bench/bench_batch.py runs this binary in the same session).
//
//   shipbs_throughput [--runs N] [--duration S] [--noise none|standard|ziggurat]
//                     [--std X] [--threads K] [--logs none|metrics|full]
//                     [--integrator rk4|euler] [--composed] [--json]
//
// Each run is the paper scenario (SPEC §9) with the nonsingular controller, dt = 1 ms, RK4,
// k2 varied per run, measurement noise of std X on every measured component. --logs none:
// nothing recorded; metrics: scored while running (RunMetrics), no log; full: every log
// field into preallocated buffers (what shipbs.simulate writes by default) and no metrics.
// --threads K > 1 runs the N runs with run_batch on K threads. Prints samples per second
// (wall) and per core (samples / (wall * threads)) and the process CPU time.
// --composed: every run is the composed sample of docs/benchmarks.md on the paper's
// trajectory (49) (simulate_many takes no guidance): the pose at 50 Hz (sigma 1e-3, 5-sample
// delay) into the EKF, the law with the tau box [8, 3, 2] and the 10 rad/s command filter,
// allocation onto CyberShip II's actuators, (50)/50, a 0.05 m/s current and JONSWAP waves
// (H_s 2.5 m) on the measured pose; --noise and --std do not apply. bench/bench_batch.py
// --composed runs the same runs through shipbs.simulate_many and compares the checksums.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "composed_sample.hpp"
#include "shipbs/shipbs.hpp"

using namespace shipbs;

namespace {

struct Options {
    int runs = 20;
    double duration = 30.0;
    std::string noise = "standard";
    double std_dev = 1e-4;
    int threads = 1;
    std::string logs = "metrics";
    std::string integrator = "rk4";
    bool composed = false;
    bool json = false;
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "shipbs_throughput: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--runs")
            o.runs = std::atoi(value());
        else if (a == "--duration")
            o.duration = std::atof(value());
        else if (a == "--noise")
            o.noise = value();
        else if (a == "--std")
            o.std_dev = std::atof(value());
        else if (a == "--threads")
            o.threads = std::atoi(value());
        else if (a == "--logs")
            o.logs = value();
        else if (a == "--integrator")
            o.integrator = value();
        else if (a == "--json")
            o.json = true;
        else if (a == "--composed")
            o.composed = true;
        else {
            std::fprintf(stderr, "shipbs_throughput: unknown option %s\n", a.c_str());
            std::exit(2);
        }
    }
    return o;
}

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The 16 (N, 3) logs, t and status of one run, allocated as shipbs.simulate does.
struct FullLog {
    std::vector<double> t, v[16];
    std::vector<std::int32_t> status;
    SimulationLog log;
    explicit FullLog(std::size_t n) : t(n), status(n) {
        for (auto& x : v) x.resize(3 * n);
        double** slots[] = {&log.eta,   &log.nu,  &log.eta_d,  &log.tau,   &log.tau_demand, &log.d,
                            &log.d_hat, &log.z1,  &log.z2,     &log.alpha, &log.beta,       &log.beta_dot,
                            &log.xi1,   &log.xi2, &log.omega1, &log.omega2};
        for (int i = 0; i < 16; ++i) *slots[i] = v[i].data();
        log.capacity = n;
        log.t = t.data();
        log.status = status.data();
    }
};

}  // namespace

int main(int argc, char** argv) {
    const Options o = parse(argc, argv);
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance(o.composed ? composed::kLabDisturbanceScale : 1.0);  // "paper_lab" when composed
    SimulationConfig config;
    config.duration = o.duration;
    config.integrator = o.integrator == "euler" ? Integrator::Euler : Integrator::RK4;
    if (o.composed) {
        composed::configure(config);
    } else if (o.noise != "none") {
        config.noise_eta_std = config.noise_nu_std = Vec3::Constant(o.std_dev);
        config.noise_generator = o.noise == "ziggurat" ? NoiseGenerator::Ziggurat : NoiseGenerator::Standard;
    }
    VesselState x0;
    x0.eta = Vec3(-0.5, 0.6, kPi / 4.0);
    std::vector<std::unique_ptr<Controller>> controllers;
    std::vector<BatchRun> runs;
    for (int i = 0; i < o.runs; ++i) {
        ControllerParams p = o.composed ? composed::controller_params() : ControllerParams{};
        p.k2 = Vec3::Constant(100.0 + 40.0 * i / std::max(1, o.runs));
        controllers.push_back(make_controller(ControllerKind::Nonsingular, model, p));
        BatchRun r{controllers.back().get(), &model, &reference, &disturbance, nullptr, x0, config, {}};
        r.config.seed = static_cast<std::uint64_t>(i);
        runs.push_back(r);
    }
    const std::size_t samples_per_run = sample_count(config);
    const auto start = std::chrono::steady_clock::now();
    const double cpu0 = cpu_seconds();
    double checksum = 0.0;
    if (o.threads > 1) {
        for (const BatchResult& r : run_batch(runs, {}, o.threads)) checksum += r.scores.pos.rms;
    } else {
        for (const BatchRun& r : runs) {
            ClosedLoopSimulator sim(*r.controller, *r.plant, *r.reference, *r.disturbance, r.config);
            if (o.logs == "full") {
                FullLog log(log_count(r.config));  // allocated per run, as a Python run does
                sim.run(r.x0, log.log);
                checksum += log.v[0][3 * (log.t.size() - 1)];
            } else if (o.logs == "metrics") {
                RunMetrics m;
                sim.run(r.x0, SimulationLog{}, m);
                checksum += m.scores().pos.rms;
            } else {
                sim.run(r.x0, SimulationLog{});
                checksum += sim.state().eta[0];
            }
        }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = cpu_seconds() - cpu0;
    const double samples = static_cast<double>(samples_per_run) * o.runs;
    if (o.json)
        std::printf(
            "{\"bench\": \"shipbs_throughput\", \"runs\": %d, \"duration_s\": %g, \"noise\": \"%s\", \"composed\": %s, "
            "\"threads\": %d, \"logs\": \"%s\", \"wall_s\": %.6f, \"cpu_s\": %.6f, \"samples\": %.0f, "
            "\"samples_per_s\": %.1f, \"samples_per_s_per_core\": %.1f, \"checksum\": %.17g}\n",
            o.runs, o.duration, o.noise.c_str(), o.composed ? "true" : "false", o.threads, o.logs.c_str(), wall, cpu,
            samples, samples / wall, samples / (wall * o.threads), checksum);
    else
        std::printf(
            "%d runs x %g s, noise %s, %d thread(s), logs %s: %.3f s wall, %.3f s CPU, "
            "%.3g samples/s, %.3g per core (%.0f ns per sample per core)\n",
            o.runs, o.duration, o.noise.c_str(), o.threads, o.logs.c_str(), wall, cpu, samples / wall,
            samples / (wall * o.threads), 1e9 * wall * o.threads / samples);
    return 0;
}
