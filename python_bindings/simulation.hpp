// What run_closed_loop and run_batch share: a SimulationConfig from the keyword arguments,
// the initial state, the log buffers as NumPy arrays, and the summary as a dict.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shipbs/shipbs.hpp"

namespace shipbs_py {
namespace py = pybind11;

// Raises ValueError naming a bad noise_std, integrator or noise_generator (the rest is
// checked by check(SimulationConfig) when the simulator is built).
shipbs::SimulationConfig simulation_config(double dt, int substeps, const std::string& integrator_name,
                                           double duration, py::handle noise_eta_std, py::handle noise_nu_std,
                                           std::uint64_t seed, int decimation, bool wrap_heading, bool stop_on_error,
                                           double divergence_bound, const std::string& noise_generator);

shipbs::VesselState initial_state(py::handle eta0, py::handle nu0);

// Full-length arrays for t, status and the (N, 3) logs named in `fields` (all when empty
// optional); `log` points into them.
py::dict allocate_log(const shipbs::SimulationConfig& c, const std::optional<std::vector<std::string>>& fields,
                      shipbs::SimulationLog& log);

py::dict summary_dict(const shipbs::SimulationSummary& s);

}  // namespace shipbs_py
