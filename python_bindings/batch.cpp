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
#include "in_use.hpp"
#include "signal_check.hpp"
#include "simulation.hpp"
#include "structs.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

void bind_batch(py::module_& m) {
    m.def(
        "run_batch",
        [](const py::list& runs, double after, const std::vector<double>& thresholds, int threads) {
            const RunMetricsParams mp = metrics_params(after, thresholds);

            std::vector<BatchRun> batch(runs.size());
            std::vector<py::object> arrays(runs.size(), py::none());
            for (std::size_t i = 0; i < runs.size(); ++i) {
                const std::string where = "runs[" + std::to_string(i) + "]";
                const auto item = runs[i].cast<py::tuple>();
                if (item.size() != 8 && item.size() != 9)
                    throw py::value_error(where +
                                          " must be (controller, plant, reference, disturbance, eta0, nu0, "
                                          "config, fields[, guidance]), got " +
                                          std::to_string(item.size()) + " items");
                BatchRun& r = batch[i];
                r.controller = &item[0].cast<Controller&>();
                r.plant = &item[1].cast<const VesselModel&>();
                r.reference = &item[2].cast<const Reference&>();
                r.disturbance = &item[3].cast<const Disturbance&>();
                r.x0.eta = vec3(item[4], where + ".eta0");
                r.x0.nu = vec3(item[5], where + ".nu0");
                r.config = from_python<SimulationConfig>(item[6], where + ".config");
                if (item.size() == 9 && !item[8].is_none()) {  // a prototype: the run copies it
                    if (!py::isinstance<FeedbackReference>(item[8]))
                        throw py::type_error(where +
                                             ".guidance must be a FeedbackReference (PathFollowingReference, "
                                             "SetpointReference) or None, got " +
                                             std::string(py::str(py::type::of(item[8]).attr("__name__"))));
                    r.guidance = &item[8].cast<const FeedbackReference&>();
                }
                if (!item[7].is_none()) {  // logged: the arrays stay alive in `arrays`
                    const auto fields = item[7].cast<std::vector<std::string>>();
                    arrays[i] = allocate_log(r.config, fields, r.log);
                }
            }
            check(batch).throw_if_invalid();             // before the GIL goes: errors name the run
            std::vector<std::unique_ptr<InUse>> in_use;  // RuntimeError for a controller already running
            for (const BatchRun& r : batch) in_use.push_back(std::make_unique<InUse>(r.controller, "run_batch"));
            std::vector<BatchResult> results;
            PythonSignals signals;  // Ctrl-C: every worker stops within a poll (docs/reliability.md)
            {
                py::gil_scoped_release release;  // only C++ objects, held alive by `runs`, and the buffers
                results = run_batch(batch, mp, threads, &signals);
            }
            for (const BatchResult& r : results)
                if (r.summary.interrupted) throw py::error_already_set();  // KeyboardInterrupt
            py::list outcome;
            for (std::size_t i = 0; i < results.size(); ++i)
                outcome.append(
                    py::make_tuple(arrays[i], summary_dict(results[i].summary), scores_dict(results[i].scores, mp)));
            return outcome;
        },
        py::arg("runs"), py::kw_only(), py::arg("after") = 20.0,
        py::arg("thresholds") = std::vector<double>{1e-2, 1e-3}, py::arg("threads") = 0,
        "Many closed loops on `threads` C++ worker threads (0: one per core) with the GIL released.\n"
        "runs: (controller, plant, reference, disturbance, eta0, nu0, config, fields[, guidance]) tuples;\n"
        "config a SimulationConfig, fields None (scores only) or the logged (N, 3)\n"
        "fields (t and status always), guidance None or a FeedbackReference: each run runs a copy of\n"
        "its own (the same one may serve many runs; it is left as it was). Returns per run (arrays or None, summary, "
        "scores), scores\n"
        "computed on the logged rows with shipbs.metrics' definitions. A controller may appear in one run only.\n"
        "Ctrl-C stops every run (KeyboardInterrupt).");
}
