// The registered thrust allocators compared on the same demand sequences (docs/actuators.md,
// "Choosing an allocator"): per allocator and sequence, the share of samples with status Ok,
// the tau error |B f - tau| on the samples box_qp finds unattainable (median and max), the
// mean effort f' f, and the ns per allocation: the median over 9 passes of a pass's time over
// the whole sequence divided by its length (steady_clock; the per-call TSC pairs of
// bench/timing.hpp cost about as much as the pseudo-inverse itself), with its ratio to box_qp
// measured in the same process. Every allocator runs through
// Allocator, as ActuatorSystem calls it; a new registered allocator is measured without an
// edit here.
//   shipbs_allocators [--n N]   (default 20000 demands per sequence)
// Sequences (seeded, CyberShip II's B and actuators):
//   cruise_inside  bounds of a cruising state (20 rev/s ahead, u = 0.1 m/s, reach over 1 s),
//                  demands uniform in +-[0.4, 0.15, 0.1] (5 % of the lab envelope)
//   cruise_edge    the same bounds, demands uniform in +-[2, 0.8, 0.5] (around the edge of what
//                  the box delivers)
//   cruise_lab     the same bounds, demands uniform in the lab envelope +-[8, 3, 2] [N, N, N m]
//   one_period     the bounds of one 1 ms period from that state (rate-limited), lab demands
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "shipbs/shipbs.hpp"
#include "timing.hpp"

using namespace shipbs;
using namespace shipbs_bench;

namespace {

struct Sequence {
    const char* name;
    ForceBounds bounds;
    Vec3 half_range;
};

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t n = 20000;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--n") == 0) n = std::stoul(argv[i + 1]);
    const CyberShip2Actuators cs2;
    const AllocationParams params = allocation_params(cs2);
    ActuatorCommand u;
    u << 20.0, 20.0, 0.0, 0.0, 0.0;
    const Vec3 nu(0.1, 0.0, 0.0);
    const std::vector<Sequence> sequences = {
        {"cruise_inside", cs2.force_bounds(u, nu, 1.0), Vec3(0.4, 0.15, 0.1)},
        {"cruise_edge", cs2.force_bounds(u, nu, 1.0), Vec3(2.0, 0.8, 0.5)},
        {"cruise_lab", cs2.force_bounds(u, nu, 1.0), Vec3(8.0, 3.0, 2.0)},
        {"one_period", cs2.force_bounds(u, nu, 1e-3), Vec3(8.0, 3.0, 2.0)},
    };
    std::printf("%-14s %-15s %8s %12s %12s %10s %10s %8s\n", "sequence", "allocator", "ok", "err_median", "err_max",
                "effort", "ns_median", "ratio");
    for (const Sequence& s : sequences) {
        std::mt19937_64 rng(2026);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        std::vector<Vec3> tau(n);
        for (Vec3& t : tau) t = Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(s.half_range);
        // The samples box_qp cannot deliver: where the tau error is compared.
        const Allocator reference(AllocatorKind::BoxQp, params);
        std::vector<char> unattainable(n);
        AllocationResult r;
        for (std::size_t i = 0; i < n; ++i)
            unattainable[i] = reference.allocate(tau[i], s.bounds.lower, s.bounds.upper, r) != Status::Ok;
        double box_ns = 0.0;
        for (const AllocatorKind kind : kAllocatorKinds) {
            const Allocator a(kind, params);
            std::size_t ok = 0;
            double effort = 0.0;
            std::vector<double> errors;
            for (std::size_t i = 0; i < n; ++i) {
                ok += a.allocate(tau[i], s.bounds.lower, s.bounds.upper, r) == Status::Ok;
                effort += r.f.squaredNorm();
                if (unattainable[i]) errors.push_back((params.B * r.f - tau[i]).norm());
            }
            const double err_max = errors.empty() ? 0.0 : *std::max_element(errors.begin(), errors.end());
            std::vector<double> passes;
            for (int pass = 0; pass < 10; ++pass) {
                const auto t0 = std::chrono::steady_clock::now();
                for (std::size_t i = 0; i < n; ++i) keep(a.allocate(tau[i], s.bounds.lower, s.bounds.upper, r));
                const auto t1 = std::chrono::steady_clock::now();
                if (pass > 0)  // the first warms the caches
                    passes.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() /
                                     static_cast<double>(n));
            }
            const double ns = median(passes);
            if (kind == AllocatorKind::BoxQp) box_ns = ns;
            std::printf("%-14s %-15s %7.1f%% %12.4g %12.4g %10.4g %10.1f %8.2f\n", s.name, to_string(kind),
                        100.0 * static_cast<double>(ok) / static_cast<double>(n), median(errors), err_max,
                        effort / static_cast<double>(n), ns, box_ns > 0.0 ? ns / box_ns : 0.0);
        }
        std::printf("%-14s (%zu of %zu demands unattainable for box_qp)\n", s.name,
                    static_cast<std::size_t>(std::count(unattainable.begin(), unattainable.end(), 1)), n);
    }
    return 0;
}
