// Scores of a closed-loop run computed while it runs (SPEC §9), with exactly the
// definitions of python/shipbs/metrics.py `summarize`, in O(1) memory: a sweep run needs
// no log to be scored. Feed it every logged row (the simulator does, when given one).
//
//   - position error |(x, y) - (x_d, y_d)| [m], heading error |ssa(psi - psi_d)| [rad];
//   - RMS and max over all rows and over the rows with t >= after (NaN when none);
//   - settling time per threshold: the first row time after which the error stays below
//     the threshold to the end; t[0] if always below, inf if the last row is not below
//     (streamed: the time of the row after the last one not below);
//   - peak |tau_i|; total variation rate sum |tau[k+1] - tau[k]| / (t[-1] - t[0]);
//   - control energy: the left rectangle rule of |tau|^2 over the row times (tau is held);
//   - RMS of d - d_hat per axis after `after`; the logged status of each row counted.
// NaN propagates into max and peak the way numpy.max does.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "shipbs/core/parameter_error.hpp"
#include "shipbs/core/types.hpp"

namespace shipbs {

struct RunMetricsParams {
    static constexpr int kMaxThresholds = 4;
    double after = 20.0;  // [s] start of the "after" window
    int n_thresholds = 2;
    std::array<double, kMaxThresholds> thresholds{1e-2, 1e-3, 0.0, 0.0};  // settling thresholds (> 0)
};

ParameterCheck check(const RunMetricsParams& p);

// Per error signal (position or heading).
struct ErrorScores {
    double rms = 0.0, max = 0.0;                                    // over all rows
    double rms_after = 0.0, max_after = 0.0;                        // over rows with t >= after
    std::array<double, RunMetricsParams::kMaxThresholds> settle{};  // [s]
};

// Rows per logged status code in [-kSpan, kSpan] (index code + kSpan): a type of its own so
// that its dict form ({code: rows}) follows from the field list (sim/output_fields.hpp).
struct StatusRows : std::array<std::size_t, 2 * 31 + 1> {
    static constexpr int kSpan = 31;
};

struct RunScores {
    std::size_t rows = 0;
    double t_first = 0.0, t_last = 0.0;
    ErrorScores pos, psi;
    Vec3 peak_tau{Vec3::Zero()};
    Vec3 tv_tau_per_s{Vec3::Zero()};
    double energy = 0.0;  // [N^2 s]
    Vec3 rms_d_err_after{Vec3::Zero()};
    // Rows per logged status code; codes outside [-kStatusSpan, kStatusSpan] go to `other_status`.
    static constexpr int kStatusSpan = StatusRows::kSpan;
    StatusRows status_rows{};
    std::size_t other_status = 0;
    std::size_t rows_with(Status s) const noexcept;
};

class RunMetrics {
public:
    // Throws InvalidParameter naming the field.
    explicit RunMetrics(const RunMetricsParams& params = {});

    void reset() noexcept;

    // One logged row: its time, the plant pose, the reference pose, tau, d, d_hat, status.
    void add(double t, const Vec3& eta, const Vec3& eta_d, const Vec3& tau, const Vec3& d, const Vec3& d_hat,
             Status status) noexcept;

    // The scores of the rows so far (NaN where no row qualifies).
    RunScores scores() const noexcept;

    const RunMetricsParams& params() const noexcept { return params_; }

private:
    struct ErrorSums {
        double sum2 = 0.0, max = 0.0, sum2_after = 0.0, max_after = 0.0;
        std::array<bool, RunMetricsParams::kMaxThresholds> ever_above{}, pending{};
        std::array<double, RunMetricsParams::kMaxThresholds> settle{};
        void add(double e, double t, bool after, const RunMetricsParams& p) noexcept;
        ErrorScores scores(std::size_t n, std::size_t n_after, double t_first,
                           const RunMetricsParams& p) const noexcept;
    };

    RunMetricsParams params_;
    std::size_t rows_ = 0, rows_after_ = 0;
    double t_first_ = 0.0, t_prev_ = 0.0;
    ErrorSums pos_, psi_;
    Vec3 tau_prev_{Vec3::Zero()}, peak_tau_{Vec3::Zero()}, tv_sum_{Vec3::Zero()};
    double energy_ = 0.0;
    Vec3 d_err_sum2_{Vec3::Zero()};
    StatusRows status_rows_{};
    std::size_t other_status_ = 0;
};

}  // namespace shipbs
