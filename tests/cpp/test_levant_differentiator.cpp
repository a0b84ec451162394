// Levant command filter (S-2), SPEC §5 and §8. Expectations:
//  - implicit, h = 1 ms: once sliding, beta = alpha exactly and beta' is the backward
//    difference (alpha_k - alpha_{k-1}) / h, so |beta' - alpha'| <= h/2 max|alpha''|
//    (Taylor); the test checks both, after a settling time measured below.
//  - explicit, h = 1 ms: a two-step limit cycle on beta' of amplitude of order l1^2 h / 2.
#include <doctest/doctest.h>

#include <functional>

#include "test_support.hpp"

using namespace shipbs;

namespace {

struct Signal {
    std::function<double(double)> f, f_dot;
    double max_f_ddot;  // bound of |f''| on the run
};

struct FilterRun {
    double settle_time = -1.0;           // first t after which |beta' - alpha'| stays <= tol
    double max_error_after = 0.0;        // max |beta' - alpha'| for t >= t_check
    double max_backward_diff_gap = 0.0;  // max |beta' - backward difference| for t >= t_check (implicit)
    double max_beta_gap = 0.0;           // max |beta - alpha| for t >= t_check
    double alternation = 0.0;            // fraction of samples where the error changes direction
    double error_rms_after = 0.0;
};

// Component 0 carries the signal, 1 and 2 a scaled copy, to exercise every axis.
FilterRun run_filter(Discretization disc, const Signal& s, double h, double duration, double t_check, double tol) {
    LevantDifferentiatorParams p;
    p.discretization = disc;
    LevantDifferentiator filter(p);
    const Vec3 scale(1.0, -0.5, 2.0);
    filter.reset(s.f(0.0) * scale);
    FilterRun r;
    const long n = std::lround(duration / h);
    double last_bad = 0.0, prev_e = 0.0, prev_de = 0.0, sum2 = 0.0;
    long turns = 0, count = 0;
    for (long k = 1; k <= n; ++k) {
        const double t = static_cast<double>(k) * h;
        FilterOutput out;
        REQUIRE(filter.step(s.f(t) * scale, h, out) == Status::Ok);
        // Explicit returns the pre-update state, i.e. the estimate at the previous sample.
        const double t_est = disc == Discretization::Implicit ? t : t - h;
        for (int i = 0; i < 3; ++i) {
            const double e = out.beta_dot[i] / scale[i] - s.f_dot(t_est);
            if (std::abs(e) > tol) last_bad = t;
            if (t >= t_check) {
                r.max_error_after = std::max(r.max_error_after, std::abs(e));
                r.max_beta_gap = std::max(r.max_beta_gap, std::abs(out.beta[i] / scale[i] - s.f(t_est)));
                const double backward = (s.f(t) - s.f(t - h)) / h;
                r.max_backward_diff_gap = std::max(r.max_backward_diff_gap,
                                                   std::abs(out.beta_dot[i] / scale[i] - backward));
            }
            if (i == 0 && t >= t_check) {
                const double de = e - prev_e;
                if (de * prev_de < 0.0) ++turns;
                ++count;
                sum2 += e * e;
                prev_de = de;
            }
            if (i == 0) prev_e = e;
        }
    }
    r.settle_time = last_bad;
    r.alternation = count ? static_cast<double>(turns) / static_cast<double>(count) : 0.0;
    r.error_rms_after = count ? std::sqrt(sum2 / static_cast<double>(count)) : 0.0;
    return r;
}

const Signal kSine{[](double t) { return 2.0 * std::sin(1.5 * t); }, [](double t) { return 3.0 * std::cos(1.5 * t); },
                   4.5};
// Cubic: f'' = 0.6 t + 1, |f''| <= 4 on [0, 5].
const Signal kCubic{[](double t) { return 0.1 * t * t * t + 0.5 * t * t - t + 0.3; },
                    [](double t) { return 0.3 * t * t + t - 1.0; }, 4.0};

}  // namespace

TEST_CASE("implicit Levant filter: derivative error on sin and cubic inputs at h = 1 ms") {
    const double h = 1e-3;
    for (const Signal* s : {&kSine, &kCubic}) {
        const FilterRun r = run_filter(Discretization::Implicit, *s, h, 5.0, 0.5, 0.5 * h * s->max_f_ddot * 1.001);
        MESSAGE("implicit: settle ", r.settle_time, " s, max err after 0.5 s ", r.max_error_after,
                ", backward-difference gap ", r.max_backward_diff_gap, ", beta gap ", r.max_beta_gap);
        CHECK(r.settle_time < 0.5);
        CHECK(r.max_error_after <= 0.5 * h * s->max_f_ddot * 1.001);  // Taylor bound of the backward difference
        CHECK(r.max_backward_diff_gap <= 1e-9);                       // sliding: exactly the backward difference
        CHECK(r.max_beta_gap <= 1e-12);                               // sliding: beta = alpha exactly
    }
}

TEST_CASE("explicit Levant filter oscillates with period two steps at h = 1 ms; implicit does not") {
    const double h = 1e-3;
    const FilterRun ex = run_filter(Discretization::Explicit, kSine, h, 5.0, 0.5, 0.01);
    const FilterRun im = run_filter(Discretization::Implicit, kSine, h, 5.0, 0.5, 0.01);
    const double l1 = 200.0, cycle = l1 * l1 * h / 2.0;  // SPEC §8: amplitude ~ l1^2 h / 2 = 20
    MESSAGE("explicit: max err after 0.5 s ", ex.max_error_after, " (l1^2 h/2 = ", cycle, "), rms ", ex.error_rms_after,
            ", direction changes per sample ", ex.alternation, "; implicit: max err ", im.max_error_after,
            ", direction changes ", im.alternation);
    CHECK(ex.max_error_after >= 0.1 * cycle);
    CHECK(ex.max_error_after <= 10.0 * cycle);
    CHECK(ex.alternation >= 0.9);                              // the error flips direction every sample
    CHECK(ex.max_error_after >= 1000.0 * im.max_error_after);  // the contrast
    CHECK(im.alternation <= 0.05);
}
