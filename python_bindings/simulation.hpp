// What run_closed_loop and run_batch share: the log buffers as NumPy arrays, and the
// summary as a dict.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "shipbs/shipbs.hpp"

namespace shipbs_py {
namespace py = pybind11;

// Full-length arrays for t, status and the (N, 3) logs named in `fields` (all when empty
// optional; ValueError for an unknown name); `log` points into them.
py::dict allocate_log(const shipbs::SimulationConfig& c, const std::optional<std::vector<std::string>>& fields,
                      shipbs::SimulationLog& log);

py::dict summary_dict(const shipbs::SimulationSummary& s);

// The metrics' parameters (ValueError naming a bad one) and a run's scores as a dict (scores.cpp).
shipbs::RunMetricsParams metrics_params(double after, const std::vector<double>& thresholds);
py::dict scores_dict(const shipbs::RunScores& s, const shipbs::RunMetricsParams& p);

}  // namespace shipbs_py
