// Per-call latency measurement: a fenced time-stamp-counter read around each
// call, the TSC calibrated against steady_clock, the median cost of an empty
// timed region subtracted, and order statistics of the samples.
#pragma once

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#define SHIPBS_BENCH_TSC 1
#endif

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace shipbs_bench {

// lfence before and after rdtsc keeps the timed call from overlapping the reads
// (Intel's recommended pattern without serializing cpuid).
// Elsewhere: steady_clock nanoseconds (coarser, and calibrates to 1 tick per ns).
inline std::uint64_t tsc_now() noexcept {
#ifdef SHIPBS_BENCH_TSC
    _mm_lfence();
    const std::uint64_t t = __rdtsc();
    _mm_lfence();
    return t;
#else
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count());
#endif
}

// Keeps a value alive so the optimizer cannot drop the call that made it.
template <class T>
inline void keep(const T& value) noexcept {
    asm volatile("" : : "r,m"(value) : "memory");
}

// TSC ticks per nanosecond, measured over `ms` milliseconds of steady_clock.
inline double tsc_per_ns(int ms) {
    using clock = std::chrono::steady_clock;
    const auto c0 = clock::now();
    const std::uint64_t t0 = tsc_now();
    while (clock::now() - c0 < std::chrono::milliseconds(ms)) {
    }
    const auto c1 = clock::now();
    const std::uint64_t t1 = tsc_now();
    return static_cast<double>(t1 - t0) / std::chrono::duration<double, std::nano>(c1 - c0).count();
}

struct Stats {
    std::size_t n = 0;
    double median = 0, p99 = 0, p999 = 0, max = 0, mean = 0, min = 0;  // ns, overhead subtracted
};

// Nearest-rank percentile of sorted samples, q in [0, 1].
inline double percentile(const std::vector<double>& sorted, double q) {
    if (sorted.empty()) return 0.0;
    const std::size_t rank = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
    return sorted[std::min(rank, sorted.size() - 1)];
}

// ticks: raw per-call TSC deltas; overhead_ticks: median of an empty timed region.
inline Stats summarize(const std::vector<std::uint64_t>& ticks, double overhead_ticks, double per_ns) {
    std::vector<double> ns(ticks.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < ticks.size(); ++i) {
        ns[i] = std::max(0.0, (static_cast<double>(ticks[i]) - overhead_ticks) / per_ns);
        sum += ns[i];
    }
    std::sort(ns.begin(), ns.end());
    Stats s;
    s.n = ns.size();
    if (s.n == 0) return s;
    s.median = percentile(ns, 0.5);
    s.p99 = percentile(ns, 0.99);
    s.p999 = percentile(ns, 0.999);
    s.max = ns.back();
    s.min = ns.front();
    s.mean = sum / static_cast<double>(s.n);
    return s;
}

// Loads every cache line of [p, p + bytes) so a timed call finds its inputs in
// L1, as an autopilot finds the measurement it has just received.
inline void touch(const void* p, std::size_t bytes) noexcept {
    const volatile char* c = static_cast<const volatile char*>(p);
    for (std::size_t k = 0; k < bytes; k += 64) (void)c[k];
    (void)c[bytes - 1];
}

// Times `warmup` then `n` calls of fn(i), i = 0 .. warmup + n - 1, one TSC pair
// per call; prepare(i) runs untimed just before call i.
template <class P, class F>
std::vector<std::uint64_t> time_calls(std::size_t warmup, std::size_t n, P&& prepare, F&& fn) {
    std::vector<std::uint64_t> ticks(n);  // value-initialized: no page faults while timing
    for (std::size_t i = 0; i < warmup; ++i) {
        prepare(i);
        fn(i);
    }
    for (std::size_t i = 0; i < n; ++i) {
        prepare(warmup + i);
        const std::uint64_t t0 = tsc_now();
        fn(warmup + i);
        const std::uint64_t t1 = tsc_now();
        ticks[i] = t1 - t0;
    }
    return ticks;
}

}  // namespace shipbs_bench
