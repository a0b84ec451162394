// Bindings: run_batch (many closed loops on C++ worker threads, the GIL released, each
// scored while it runs and logged only when asked) and the scores of one run as a dict.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "conversions.hpp"
#include "simulation.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

namespace {

template <class T>
T option(const py::dict& d, const char* key, T fallback) {
    return d.contains(key) ? d[key].cast<T>() : fallback;
}

py::object option_object(const py::dict& d, const char* key, py::object fallback) {
    return d.contains(key) ? py::reinterpret_borrow<py::object>(d[key]) : fallback;
}

const char* const kOptions[] = {"dt", "substeps", "integrator", "duration", "noise_eta_std", "noise_nu_std", "seed",
                                "decimation", "wrap_heading", "stop_on_error", "divergence_bound",
                                "noise_generator"};

// run_closed_loop's keyword arguments (except fields) from a dict; unknown keys are an error.
SimulationConfig config_from(const py::dict& d, const std::string& where) {
    for (auto item : d) {
        const std::string key = py::str(item.first);
        if (std::find(std::begin(kOptions), std::end(kOptions), key) == std::end(kOptions))
            throw py::value_error(where + ": unknown option '" + key + "'");
    }
    const SimulationConfig defaults;
    try {
        return simulation_config(option(d, "dt", defaults.dt), option(d, "substeps", defaults.substeps),
                                 option<std::string>(d, "integrator", "rk4"), option(d, "duration", defaults.duration),
                                 option_object(d, "noise_eta_std", py::float_(0.0)),
                                 option_object(d, "noise_nu_std", py::float_(0.0)),
                                 option<std::uint64_t>(d, "seed", 0), option(d, "decimation", defaults.decimation),
                                 option(d, "wrap_heading", false), option(d, "stop_on_error", false),
                                 option(d, "divergence_bound", defaults.divergence_bound),
                                 option<std::string>(d, "noise_generator", "standard"));
    } catch (const py::cast_error& e) {
        throw py::type_error(where + ": " + e.what());
    }
}

py::tuple settle_tuple(const ErrorScores& e, int n) {
    py::tuple t(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = e.settle[static_cast<std::size_t>(i)];
    return t;
}

void put_error(py::dict& d, const char* name, const ErrorScores& e, int n_thresholds) {
    const std::string n = name;
    d[py::str("rms_" + n)] = e.rms;
    d[py::str("max_" + n)] = e.max;
    d[py::str("rms_" + n + "_after")] = e.rms_after;
    d[py::str("max_" + n + "_after")] = e.max_after;
    d[py::str("settle_" + n)] = settle_tuple(e, n_thresholds);
}

}  // namespace

namespace shipbs_py {

py::dict scores_dict(const RunScores& s, const RunMetricsParams& p) {
    py::dict d;
    d["rows"] = s.rows;
    d["t_first"] = s.t_first;
    d["t_last"] = s.t_last;
    put_error(d, "pos", s.pos, p.n_thresholds);
    put_error(d, "psi", s.psi, p.n_thresholds);
    d["peak_tau"] = out(s.peak_tau);
    d["tv_tau_per_s"] = out(s.tv_tau_per_s);
    d["energy"] = s.energy;
    d["rms_d_err_after"] = out(s.rms_d_err_after);
    py::dict status;
    for (int code = -RunScores::kStatusSpan; code <= RunScores::kStatusSpan; ++code) {
        const std::size_t n = s.status_rows[static_cast<std::size_t>(code + RunScores::kStatusSpan)];
        if (n) status[py::int_(code)] = n;
    }
    d["status_rows"] = status;
    d["other_status_rows"] = s.other_status;
    return d;
}

}  // namespace shipbs_py

void bind_batch(py::module_& m) {
    m.def(
        "run_batch",
        [](const py::list& runs, double after, const std::vector<double>& thresholds, int threads) {
            RunMetricsParams mp;
            mp.after = after;
            if (thresholds.size() > static_cast<std::size_t>(RunMetricsParams::kMaxThresholds))
                throw py::value_error("thresholds: at most " + std::to_string(RunMetricsParams::kMaxThresholds) +
                                      " values, got " + std::to_string(thresholds.size()));
            mp.n_thresholds = static_cast<int>(thresholds.size());
            std::copy(thresholds.begin(), thresholds.end(), mp.thresholds.begin());
            check(mp).throw_if_invalid();

            std::vector<BatchRun> batch(runs.size());
            std::vector<py::object> arrays(runs.size(), py::none());
            for (std::size_t i = 0; i < runs.size(); ++i) {
                const std::string where = "runs[" + std::to_string(i) + "]";
                const auto item = runs[i].cast<py::tuple>();
                if (item.size() != 8)
                    throw py::value_error(where + " must be (controller, plant, reference, disturbance, eta0, nu0, "
                                          "options, fields), got " + std::to_string(item.size()) + " items");
                BatchRun& r = batch[i];
                r.controller = &item[0].cast<Controller&>();
                r.plant = &item[1].cast<const VesselModel&>();
                r.reference = &item[2].cast<const Reference&>();
                r.disturbance = &item[3].cast<const Disturbance&>();
                r.x0 = initial_state(item[4], item[5]);
                r.config = config_from(item[6].cast<py::dict>(), where);
                if (!item[7].is_none()) {  // logged: the arrays stay alive in `arrays`
                    const auto fields = item[7].cast<std::vector<std::string>>();
                    arrays[i] = allocate_log(r.config, fields, r.log);
                }
            }
            check(batch).throw_if_invalid();  // before the GIL goes: errors name the run
            std::vector<BatchResult> results;
            {
                py::gil_scoped_release release;  // only C++ objects, held alive by `runs`, and the buffers
                results = run_batch(batch, mp, threads);
            }
            py::list outcome;
            for (std::size_t i = 0; i < results.size(); ++i)
                outcome.append(py::make_tuple(arrays[i], summary_dict(results[i].summary),
                                              scores_dict(results[i].scores, mp)));
            return outcome;
        },
        py::arg("runs"), py::kw_only(), py::arg("after") = 20.0,
        py::arg("thresholds") = std::vector<double>{1e-2, 1e-3}, py::arg("threads") = 0,
        "Many closed loops on `threads` C++ worker threads (0: one per core) with the GIL released.\n"
        "runs: (controller, plant, reference, disturbance, eta0, nu0, options, fields) tuples; options\n"
        "holds run_closed_loop's keyword arguments, fields None (scores only) or the logged (N, 3)\n"
        "fields (t and status always). Returns per run (arrays or None, summary, scores), scores\n"
        "computed on the logged rows with shipbs.metrics' definitions. A controller may appear in one run only.");
}
