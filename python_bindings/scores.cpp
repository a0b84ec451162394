// Bindings: the scores of a run (SPEC §9) from its logged rows, by the C++ RunMetrics
// (shipbs/sim/run_metrics.hpp): the one definition of each score. run_batch computes the
// same while it runs; shipbs.metrics.summarize and headline call score_log.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "conversions.hpp"
#include "simulation.hpp"
#include "structs.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

namespace {

// An (n, 3) float array (n = 0 allowed), ValueError naming it otherwise.
py::array_t<double> rows_of(py::handle obj, const std::string& name, py::ssize_t n) {
    auto a = as_double_array(obj, name);
    if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != 3)
        throw py::value_error(name + " must have shape (" + std::to_string(n) + ", 3) like t, got shape " +
                              shape_text(a));
    return a;
}

Vec3 row(const py::array_t<double>& a, py::ssize_t k) {
    const double* p = a.data() + 3 * k;
    return Vec3(p[0], p[1], p[2]);
}

}  // namespace

namespace shipbs_py {

RunMetricsParams metrics_params(double after, const std::vector<double>& thresholds) {
    RunMetricsParams mp;
    mp.after = after;
    if (thresholds.size() > static_cast<std::size_t>(RunMetricsParams::kMaxThresholds))
        throw py::value_error("thresholds: at most " + std::to_string(RunMetricsParams::kMaxThresholds) +
                              " values, got " + std::to_string(thresholds.size()));
    mp.n_thresholds = static_cast<int>(thresholds.size());
    std::copy(thresholds.begin(), thresholds.end(), mp.thresholds.begin());
    check(mp).throw_if_invalid();
    return mp;
}

// From RunScores' field list (sim/output_fields.hpp); the settling times of the thresholds in use.
py::dict scores_dict(const RunScores& s, const RunMetricsParams& p) {
    py::dict d = output_dict(s);
    for (const char* key : {"settle_pos", "settle_psi"})
        d[key] = d[key].cast<py::tuple>()[py::slice(0, p.n_thresholds, 1)];
    return d;
}

}  // namespace shipbs_py

void bind_scores(py::module_& m) {
    m.def(
        "score_log",
        [](ArrayLike t_in, ArrayLike eta_in, ArrayLike eta_d_in, ArrayLike tau_in, ArrayLike d_in, ArrayLike d_hat_in,
           ArrayLike status_in, double after, const std::vector<double>& thresholds) {
            const RunMetricsParams mp = metrics_params(after, thresholds);
            const auto t = as_double_array(t_in, "t");
            if (t.ndim() != 1) throw py::value_error("t must be 1-D, got shape " + shape_text(t));
            const py::ssize_t n = t.shape(0);
            const auto eta = rows_of(eta_in, "eta", n), eta_d = rows_of(eta_d_in, "eta_d", n);
            const auto tau = rows_of(tau_in, "tau", n), d = rows_of(d_in, "d", n),
                       d_hat = rows_of(d_hat_in, "d_hat", n);
            const auto status = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>::ensure(status_in);
            if (!status || status.ndim() != 1 || status.shape(0) != n)
                throw py::value_error("status must be " + std::to_string(n) + " integer codes like t");
            RunMetrics metrics(mp);
            for (py::ssize_t k = 0; k < n; ++k)
                metrics.add(t.data()[k], row(eta, k), row(eta_d, k), row(tau, k), row(d, k), row(d_hat, k),
                            static_cast<Status>(status.data()[k]));
            return scores_dict(metrics.scores(), mp);
        },
        py::arg("t"), py::arg("eta"), py::arg("eta_d"), py::arg("tau"), py::arg("d"), py::arg("d_hat"),
        py::arg("status"), py::kw_only(), py::arg("after") = RunMetricsParams{}.after,
        py::arg("thresholds") = std::vector<double>{1e-2, 1e-3},
        "The scores of logged rows (t (N,), (N, 3) eta, eta_d, tau, d, d_hat, status (N,)) by the C++\n"
        "RunMetrics: the dict run_batch returns per run (shipbs.metrics.from_scores names them).");
}
