// C++ per-call latency of every real-time piece of shipbs.
//
// Each case replays inputs recorded from a paper-scenario closed loop, warms up,
// then times every call individually with a fenced TSC read pair; the median
// cost of an empty timed region is subtracted. Prints a table and one JSON line
// per case (lines starting with '{').
//
//   shipbs_latency [--n N] [--warmup W] [--smoke] [--json] [--case SUBSTRING] [--cpu K]
//
// --smoke: tiny counts (for tests; the numbers mean nothing). --json: JSON lines only.
// --cpu K: pin to CPU K first (sched_setaffinity).
#include <sched.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "composed_sample.hpp"
#include "recording.hpp"
#include "shipbs/shipbs.hpp"
#include "timing.hpp"

using namespace shipbs;
using namespace shipbs_bench;

namespace {

constexpr double kH = 1e-3;  // controller sample period of the paper scenario

struct Options {
    std::size_t n = 200000;
    std::size_t warmup = 20000;
    int calibrate_ms = 200;
    bool json_only = false;
    std::string filter;
    int cpu = -1;
};

using Call = std::function<void(std::size_t)>;

// The timed call fn(i) and the untimed prepare(i) that loads its inputs.
struct Timed {
    Call call;
    Call prepare = [](std::size_t) {};
};

// Brings samples i and i+1 of a recording into L1 before call i.
inline Call touch_samples(const Sample* r) {
    return [r](std::size_t i) { touch(r + i, 2 * sizeof(Sample)); };
}

struct Case {
    const char* name;
    const char* what;
    std::function<Timed()> setup;  // builds its state from the recording
};

std::string json_line(const char* name, const Stats& s, double overhead_ns, double per_ns) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "{\"bench\": \"shipbs_latency\", \"case\": \"%s\", \"n\": %zu, \"median_ns\": %.1f, "
                  "\"p99_ns\": %.1f, \"p999_ns\": %.1f, \"max_ns\": %.1f, \"mean_ns\": %.1f, "
                  "\"min_ns\": %.1f, \"overhead_ns\": %.1f, \"tsc_ghz\": %.4f}",
                  name, s.n, s.median, s.p99, s.p999, s.max, s.mean, s.min, overhead_ns, per_ns);
    return buf;
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](const char* flag) -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "shipbs_latency: %s needs a value\n", flag);
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--n") {
            o.n = std::strtoull(value("--n"), nullptr, 10);
        } else if (a == "--warmup") {
            o.warmup = std::strtoull(value("--warmup"), nullptr, 10);
        } else if (a == "--smoke") {
            o.n = 200;
            o.warmup = 20;
            o.calibrate_ms = 5;
        } else if (a == "--json") {
            o.json_only = true;
        } else if (a == "--case") {
            o.filter = value("--case");
        } else if (a == "--cpu") {
            o.cpu = std::atoi(value("--cpu"));
        } else {
            std::fprintf(stderr,
                         "usage: shipbs_latency [--n N] [--warmup W] [--smoke] [--json] "
                         "[--case SUBSTRING] [--cpu K]\n  unknown argument: %s\n",
                         a.c_str());
            std::exit(2);
        }
    }
    if (o.n == 0) {
        std::fprintf(stderr, "shipbs_latency: --n must be >= 1\n");
        std::exit(2);
    }
    return o;
}

}  // namespace

int main(int argc, char** argv) {
    const Options opt = parse(argc, argv);
    if (opt.cpu >= 0) {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(opt.cpu, &set);
        if (sched_setaffinity(0, sizeof set, &set) != 0) std::perror("sched_setaffinity");
    }
    const std::size_t total = opt.warmup + opt.n;
    const VesselModel model(cybership2());
    const PaperReference reference;
    const PaperDisturbance disturbance;
    const ControllerParams params{};

    // One recording per controller kind, made on first use.
    std::vector<Sample> rec[4];
    auto recording = [&](ControllerKind kind) -> const std::vector<Sample>& {
        std::vector<Sample>& r = rec[static_cast<int>(kind)];
        if (r.empty()) r = record(kind, total + 1, kH);
        return r;
    };
    const auto& ns_rec = [&]() -> const std::vector<Sample>& { return recording(ControllerKind::Nonsingular); };

    auto observer_case = [&](Discretization disc) {
        return [&, disc]() -> Timed {
            const Sample* r = ns_rec().data();
            DisturbanceObserverParams p = params.observer;
            p.discretization = disc;
            auto obs = std::make_shared<FiniteTimeDisturbanceObserver>(model, p);
            obs->reset(r[0].in.nu);
            // Sample i+1: new measurement, tau held over the period before it.
            return {[obs, r](std::size_t i) { keep(obs->step(r[i + 1].in.nu, r[i].out.tau, kH)); }, touch_samples(r)};
        };
    };
    auto filter_case = [&](Discretization disc) {
        return [&, disc]() -> Timed {
            const Sample* r = ns_rec().data();
            LevantDifferentiatorParams p = params.filter;
            p.discretization = disc;
            auto f = std::make_shared<LevantDifferentiator>(p);
            f->reset(r[0].out.alpha);
            auto out = std::make_shared<FilterOutput>();
            return {[f, r, out](std::size_t i) { keep(f->step(r[i + 1].out.alpha, kH, *out)); }, touch_samples(r)};
        };
    };
    auto compensator_case = [&](Discretization disc) {
        return [&, disc]() -> Timed {
            const Sample* r = ns_rec().data();
            FilterCompensatorParams p;
            p.k1 = params.k1;
            p.k2 = params.k2;
            p.rho1 = params.rho1;
            p.rho2 = params.rho2;
            p.discretization = disc;
            auto c = std::make_shared<FilterErrorCompensator>(model, p);
            c->reset();
            // R(psi) is what the controller computes anyway; precomputed here.
            const std::size_t n = ns_rec().size();
            auto Rs = std::make_shared<std::vector<Mat3>>(n);
            auto errors = std::make_shared<std::vector<Vec3>>(n);
            for (std::size_t k = 0; k < n; ++k) {
                (*Rs)[k] = rotation(r[k].in.eta[2]);
                (*errors)[k] = r[k].out.beta - r[k].out.alpha;
            }
            return {[c, Rs, errors](std::size_t i) {
                        c->step((*Rs)[i], (*errors)[i], kH);
                        keep(c->xi2());
                    },
                    [Rs, errors](std::size_t i) {
                        touch(&(*Rs)[i], sizeof(Mat3));
                        touch(&(*errors)[i], sizeof(Vec3));
                    }};
        };
    };
    auto controller_case = [&](ControllerKind kind) {
        return [&, kind]() -> Timed {
            const Sample* r = recording(kind).data();
            std::shared_ptr<Controller> c = make_controller(kind, model, params);
            c->reset();
            auto out = std::make_shared<ControllerOutput>();
            return {[c, out, r](std::size_t i) { keep(c->step(r[i].in, kH, *out)); }, touch_samples(r)};
        };
    };
    // Sample i+1's pose every `period` samples (noise-free; the cost does not depend on it),
    // tau held over the period before it.
    auto estimator_case = [&](EstimatorKind kind, std::size_t period) {
        return [&, kind, period]() -> Timed {
            const Sample* r = ns_rec().data();
            EstimatorConfig cfg;
            cfg.kind = kind;
            std::shared_ptr<StateEstimator> e = make_estimator(cfg, model);
            auto out = std::make_shared<EstimatorOutput>();
            Measurement first;
            first.has_pose = true;
            first.eta = r[0].in.eta;
            e->step(first, Vec3::Zero(), kH, *out);
            auto m = std::make_shared<Measurement>();
            return {[e, out, m, r](std::size_t i) { keep(e->step(*m, r[i].out.tau, kH, *out)); },
                    [m, r, period](std::size_t i) {
                        touch(r + i, 2 * sizeof(Sample));
                        m->has_pose = (i + 1) % period == 0;
                        m->eta = r[i + 1].x.eta;
                    }};
        };
    };
    // The "robust" preset (docs/noise.md) on the same replayed inputs as the paper's gains.
    const ControllerParams robust = robust_gains();
    auto robust_case = [&]() -> Timed {
        const Sample* r = ns_rec().data();
        std::shared_ptr<Controller> c = make_controller(ControllerKind::Nonsingular, model, robust);
        c->reset();
        auto out = std::make_shared<ControllerOutput>();
        return {[c, out, r](std::size_t i) { keep(c->step(r[i].in, kH, *out)); }, touch_samples(r)};
    };
    // The same with the command filter on tau (S-10) at the lab preset's 10 rad/s, limits far away.
    ControllerParams filtered = robust;
    filtered.limits.magnitude = Vec3::Constant(1e3);
    filtered.limits.bandwidth = Vec3::Constant(10.0);
    auto filtered_case = [&]() -> Timed {
        const Sample* r = ns_rec().data();
        std::shared_ptr<Controller> c = make_controller(ControllerKind::Nonsingular, model, filtered);
        c->reset();
        auto out = std::make_shared<ControllerOutput>();
        return {[c, out, r](std::size_t i) { keep(c->step(r[i].in, kH, *out)); }, touch_samples(r)};
    };
    // noise: 0 for none, else std 1e-4 on all six measured components from `gen`
    auto closed_loop_case = [&](ControllerKind kind, Integrator integrator = Integrator::RK4, double noise = 0.0,
                                NoiseGenerator gen = NoiseGenerator::Standard) {
        return [&, kind, integrator, noise, gen]() -> Timed {
            std::shared_ptr<Controller> c = make_controller(kind, model, params);
            SimulationConfig config;
            config.dt = kH;
            config.substeps = 1;
            config.integrator = integrator;
            config.noise_eta_std = config.noise_nu_std = Vec3::Constant(noise);
            config.noise_generator = gen;
            config.duration = static_cast<double>(total + 1) * kH;
            auto sim = std::make_shared<ClosedLoopSimulator>(*c, model, reference, disturbance, config);
            sim->reset(paper_initial_state());
            auto out = std::make_shared<ControllerOutput>();
            return {[c, sim, out](std::size_t) { keep(sim->step(*out)); }};
        };
    };

    // The composed sample (bench/composed_sample.hpp, docs/benchmarks.md).
    auto composed_case = [&]() -> Timed {
        std::shared_ptr<Controller> c = make_controller(ControllerKind::Nonsingular, model,
                                                        composed::controller_params());
        SimulationConfig config;
        config.dt = kH;
        config.duration = static_cast<double>(total + 1) * kH;
        composed::configure(config);
        const LosGuidanceParams g = composed::route();
        auto path = std::make_shared<PathFollowingReference>(g, ReferenceModelParams{}, kH);
        auto lab = std::make_shared<PaperDisturbance>(composed::kLabDisturbanceScale);
        auto sim = std::make_shared<ClosedLoopSimulator>(*c, model, reference, *lab, config);
        sim->set_feedback_reference(path.get());
        VesselState x0;
        x0.eta = Vec3(0.0, -0.5, 0.0);
        sim->reset(x0);
        return {[c, path, lab, sim](std::size_t) { keep(sim->step()); }};
    };

    // Allocation: demands from the paper scenario's tau scaled into CyberShip II's envelope
    // (`scale` 0.05: mostly attainable; 1: far beyond), the bounds of a cruising state.
    const CyberShip2Actuators cs2;
    auto allocation_case = [&](double scale, bool constrained) {
        return [&, scale, constrained]() -> Timed {
            const Sample* r = ns_rec().data();
            auto alloc = std::make_shared<ThrustAllocator>(allocation_params(cs2));
            ActuatorCommand u;
            u << 20.0, 20.0, 0.0, 0.0, 0.0;
            const ForceBounds b = cs2.force_bounds(u, Vec3(0.1, 0.0, 0.0), 1.0);
            auto out = std::make_shared<AllocationResult>();
            if (!constrained)
                return {[alloc, r, scale](std::size_t i) { keep(alloc->pseudo_inverse(scale * r[i].out.tau)); },
                        touch_samples(r)};
            return {[alloc, out, r, scale, b](std::size_t i) {
                        keep(alloc->allocate(scale * r[i].out.tau, b.lower, b.upper, *out));
                    },
                    touch_samples(r)};
        };
    };

    const std::vector<Case> cases = {
        {"vessel_dynamics", "VesselModel::dynamics (1)",
         [&]() -> Timed {
             const Sample* r = ns_rec().data();
             return {[&model, r](std::size_t i) { keep(model.dynamics(r[i].x.eta, r[i].x.nu, r[i].out.tau, r[i].d)); },
                     touch_samples(r)};
         }},
        {"ftdo_step_implicit", "FTDO step (S-1), implicit", observer_case(Discretization::Implicit)},
        {"ftdo_step_explicit", "FTDO step (S-1), explicit", observer_case(Discretization::Explicit)},
        {"levant_step_implicit", "Levant filter step (S-2), implicit", filter_case(Discretization::Implicit)},
        {"levant_step_explicit", "Levant filter step (S-2), explicit", filter_case(Discretization::Explicit)},
        {"compensator_step_implicit", "compensator step (S-3),(S-4), implicit",
         compensator_case(Discretization::Implicit)},
        {"compensator_step_explicit", "compensator step (S-3),(S-4), explicit",
         compensator_case(Discretization::Explicit)},
        {"controller_traditional", "Controller::step, traditional (46)", controller_case(ControllerKind::Traditional)},
        {"controller_singular", "Controller::step, singular (47)", controller_case(ControllerKind::Singular)},
        {"controller_nonsingular", "Controller::step, nonsingular (S-5)", controller_case(ControllerKind::Nonsingular)},
        {"controller_nonsingular_robust", "Controller::step, nonsingular, gains robust_gains()", robust_case},
        {"controller_nonsingular_robust_filtered", "Controller::step, robust_gains() and the command filter (S-10)",
         filtered_case},
        {"controller_paper_literal", "Controller::step, nonsingular paper_literal",
         controller_case(ControllerKind::NonsingularPaperLiteral)},
        {"ekf_step_pose_1khz", "ExtendedKalmanFilter::step, a pose every sample",
         estimator_case(EstimatorKind::ExtendedKalmanFilter, 1)},
        {"ekf_step_pose_50hz", "ExtendedKalmanFilter::step, a pose every 20th sample",
         estimator_case(EstimatorKind::ExtendedKalmanFilter, 20)},
        {"passive_observer_step_1khz", "PassiveObserver::step, a pose every sample",
         estimator_case(EstimatorKind::PassiveObserver, 1)},
        {"passive_observer_step_50hz", "PassiveObserver::step, a pose every 20th sample",
         estimator_case(EstimatorKind::PassiveObserver, 20)},
        {"rk4_step", "rk4_step of (1) with PaperDisturbance",
         [&]() -> Timed {
             const Sample* r = ns_rec().data();
             return {[&model, &disturbance, r](std::size_t i) {
                         keep(rk4_step(model, disturbance, r[i].t, r[i].x, r[i].out.tau, kH));
                     },
                     touch_samples(r)};
         }},
        {"closed_loop_sample_traditional", "ClosedLoopSimulator::step, 1 RK4 substep, traditional",
         closed_loop_case(ControllerKind::Traditional)},
        {"closed_loop_sample_singular", "ClosedLoopSimulator::step, 1 RK4 substep, singular",
         closed_loop_case(ControllerKind::Singular)},
        {"closed_loop_sample_nonsingular", "ClosedLoopSimulator::step, 1 RK4 substep, nonsingular",
         closed_loop_case(ControllerKind::Nonsingular)},
        {"closed_loop_sample_composed",
         "ClosedLoopSimulator::step: ALOS guidance, EKF at 50 Hz, law, allocation, actuators, current, waves",
         composed_case},
        {"closed_loop_sample_nonsingular_noise_standard",
         "ClosedLoopSimulator::step, nonsingular, noise 1e-4 (standard generator)",
         closed_loop_case(ControllerKind::Nonsingular, Integrator::RK4, 1e-4, NoiseGenerator::Standard)},
        {"closed_loop_sample_nonsingular_noise_ziggurat",
         "ClosedLoopSimulator::step, nonsingular, noise 1e-4 (ziggurat generator)",
         closed_loop_case(ControllerKind::Nonsingular, Integrator::RK4, 1e-4, NoiseGenerator::Ziggurat)},
        {"sig_gamma_6_pow", "sig^gamma of omega1 and omega2 (6 values) by std::pow",
         [&]() -> Timed {
             const Sample* r = ns_rec().data();
             const double gamma = params.gamma;
             return {[r, gamma](std::size_t i) {
                         keep(sig(r[i].out.omega1, gamma));
                         keep(sig(r[i].out.omega2, gamma));
                     },
                     touch_samples(r)};
         }},
        {"sig_gamma_6_fixed_power", "sig^gamma of omega1 and omega2 (6 values) by FixedPower (the laws')",
         [&]() -> Timed {
             const Sample* r = ns_rec().data();
             auto power = std::make_shared<FixedPower>(params.gamma);
             return {[r, power](std::size_t i) {
                         keep(power->sig(r[i].out.omega1));
                         keep(power->sig(r[i].out.omega2));
                     },
                     touch_samples(r)};
         }},
        {"noise_6_draws_standard", "6 draws of std::normal_distribution on mt19937_64",
         []() -> Timed {
             auto g = std::make_shared<std::mt19937_64>(1);
             auto n = std::make_shared<std::normal_distribution<double>>(0.0, 1.0);
             return {[g, n](std::size_t) {
                 double s = 0.0;
                 for (int j = 0; j < 6; ++j) s += (*n)(*g);
                 keep(s);
             }};
         }},
        {"noise_6_draws_ziggurat", "6 draws of ZigguratNormal on Xoshiro256pp",
         []() -> Timed {
             auto g = std::make_shared<Xoshiro256pp>(1);
             auto n = std::make_shared<ZigguratNormal>();
             return {[g, n](std::size_t) {
                 double s = 0.0;
                 for (int j = 0; j < 6; ++j) s += (*n)(*g);
                 keep(s);
             }};
         }},
        {"allocation_pseudo_inverse", "ThrustAllocator::pseudo_inverse", allocation_case(0.05, false)},
        {"allocation_box_small_tau", "ThrustAllocator::allocate, tau x 0.05 (mostly attainable)",
         allocation_case(0.05, true)},
        {"allocation_box_large_tau", "ThrustAllocator::allocate, tau x 1 (unattainable: active set)",
         allocation_case(1.0, true)},
        {"actuator_system_step", "ActuatorSystem::step (bounds, allocation, commands, delivered tau)",
         [&]() -> Timed {
             const Sample* r = ns_rec().data();
             auto sys = std::make_shared<ActuatorSystem>();
             auto out = std::make_shared<ActuatorSystemOutput>();
             return {[sys, out, r](std::size_t i) { keep(sys->step(0.05 * r[i].out.tau, r[i].in.nu, kH, *out)); },
                     touch_samples(r)};
         }},
    };

    const double per_ns = tsc_per_ns(opt.calibrate_ms);
    // The empty region goes through the same std::function call as every case.
    const Timed empty{[](std::size_t i) { keep(i); }};
    const Stats overhead = summarize(time_calls(opt.warmup, opt.n, empty.prepare, empty.call), 0.0, per_ns);
    const double overhead_ticks = overhead.median * per_ns;

    if (!opt.json_only) {
        std::printf(
            "shipbs C++ latency: n = %zu timed calls per case after %zu warm-up calls, h = 1 ms,\n"
            "inputs replayed from the paper scenario; TSC %.3f GHz; timer overhead %.1f ns "
            "(median, subtracted)\n\n",
            opt.n, opt.warmup, per_ns, overhead.median);
        std::printf("%-32s %10s %10s %10s %10s %10s\n", "case", "median ns", "p99 ns", "p99.9 ns", "max ns", "mean ns");
    }
    std::vector<std::string> lines;
    double plain = 0.0, composed = 0.0;  // medians of the two closed-loop samples, for their ratio
    for (const Case& c : cases) {
        if (!opt.filter.empty() && std::string(c.name).find(opt.filter) == std::string::npos) continue;
        const Timed timed = c.setup();
        const Stats s = summarize(time_calls(opt.warmup, opt.n, timed.prepare, timed.call), overhead_ticks, per_ns);
        lines.push_back(json_line(c.name, s, overhead.median, per_ns));
        if (std::string(c.name) == "closed_loop_sample_nonsingular") plain = s.median;
        if (std::string(c.name) == "closed_loop_sample_composed") composed = s.median;
        if (opt.json_only) {
            std::printf("%s\n", lines.back().c_str());
        } else {
            std::printf("%-32s %10.1f %10.1f %10.1f %10.1f %10.1f\n", c.name, s.median, s.p99, s.p999, s.max, s.mean);
        }
        std::fflush(stdout);
    }
    if (!opt.json_only) {
        std::printf("\n");
        for (const std::string& l : lines) std::printf("%s\n", l.c_str());
    }
    if (plain > 0.0 && composed > 0.0 && !opt.json_only)  // goal: <= 4 (docs/benchmarks.md)
        std::printf("\ncomposed / plain nonsingular closed-loop sample (medians): %.2f\n", composed / plain);
    return 0;
}
