// Bindings: desired trajectories (the paper's (49) and sampled ones).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "conversions.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

void bind_references(py::module_& m) {
    // -- references and disturbances
    py::class_<Reference>(m, "Reference", "A desired trajectory: eta_d, eta_d', eta_d'' at time t.")
        .def(
            "at",
            [](const Reference& r, double t) {
                const ReferenceSample s = r.at(t);
                return py::make_tuple(out(s.eta), out(s.eta_dot), out(s.eta_ddot));
            },
            py::arg("t"), "(eta_d, eta_d_dot, eta_d_ddot) at time t.");
    py::class_<PaperReference, Reference>(m, "PaperReference", "(49) with analytic derivatives.")
        .def(py::init<double, double, double>(), py::arg("amplitude_x") = 4.0, py::arg("amplitude_y") = 2.5,
             py::arg("omega") = 0.02);
    py::class_<SampledReference, Reference>(
        m, "SampledReference", "Uniform-grid samples t0 + i dt, linearly interpolated, held beyond the ends.")
        .def(py::init([](double t0, double dt, ArrayLike eta, ArrayLike eta_dot, ArrayLike eta_ddot) {
                 const auto a = rows3(eta, "eta"), b = rows3(eta_dot, "eta_dot"), c = rows3(eta_ddot, "eta_ddot");
                 if (b.shape(0) != a.shape(0) || c.shape(0) != a.shape(0))
                     throw py::value_error("eta, eta_dot and eta_ddot must have the same number of rows");
                 std::vector<ReferenceSample> s(static_cast<std::size_t>(a.shape(0)));
                 for (std::size_t i = 0; i < s.size(); ++i) {
                     s[i].eta = Eigen::Map<const Vec3>(a.data() + 3 * i);
                     s[i].eta_dot = Eigen::Map<const Vec3>(b.data() + 3 * i);
                     s[i].eta_ddot = Eigen::Map<const Vec3>(c.data() + 3 * i);
                 }
                 return std::make_unique<SampledReference>(t0, dt, std::move(s));
             }),
             py::arg("t0"), py::arg("dt"), py::arg("eta"), py::arg("eta_dot"), py::arg("eta_ddot"));
}
