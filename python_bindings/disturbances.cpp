// Bindings: body-frame disturbances (the paper's (50), constant, sinusoidal, sampled).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "conversions.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

void bind_disturbances(py::module_& m) {
    py::class_<Disturbance>(m, "Disturbance", "A lumped body-frame disturbance d(t).")
        .def(
            "at", [](const Disturbance& d, double t) { return out(d.at(t)); }, py::arg("t"), "d at time t.")
        .def(
            "sample",
            [](const Disturbance& d, ArrayLike t) {
                auto ta = as_double_array(t, "t");
                if (ta.ndim() != 1) throw py::value_error("t must be one-dimensional, got shape " + shape_text(ta));
                py::array_t<double> a({ta.shape(0), py::ssize_t(3)});
                for (py::ssize_t i = 0; i < ta.shape(0); ++i) {
                    const Vec3 v = d.at(ta.data()[i]);
                    for (int j = 0; j < 3; ++j) a.mutable_data()[3 * i + j] = v[j];
                }
                return readonly(a);
            },
            py::arg("t"), "d at each time of a 1-D array: shape (N, 3).");
    py::class_<PaperDisturbance, Disturbance>(m, "PaperDisturbance", "(50) times scale (0.1: the literature form).")
        .def(py::init<double>(), py::arg("scale") = 1.0);
    py::class_<ConstantDisturbance, Disturbance>(m, "ConstantDisturbance")
        .def(py::init([](ArrayLike d) { return std::make_unique<ConstantDisturbance>(vec3(d, "d", true)); }),
             py::arg("d"));
    py::class_<SinusoidalDisturbance, Disturbance>(m, "SinusoidalDisturbance",
                                                   "offset + amplitude sin(omega t + phase), per axis.")
        .def(py::init([](ArrayLike o, ArrayLike a, ArrayLike w, ArrayLike p) {
                 return std::make_unique<SinusoidalDisturbance>(vec3(o, "offset", true), vec3(a, "amplitude", true),
                                                                vec3(w, "omega", true), vec3(p, "phase", true));
             }),
             py::arg("offset"), py::arg("amplitude"), py::arg("omega"), py::arg("phase") = 0.0);
    py::class_<SampledDisturbance, Disturbance>(
        m, "SampledDisturbance", "Uniform-grid samples t0 + i dt, linearly interpolated, held beyond the ends.")
        .def(py::init([](double t0, double dt, ArrayLike d) {
                 const auto a = rows3(d, "d");
                 std::vector<Vec3> s(static_cast<std::size_t>(a.shape(0)));
                 for (std::size_t i = 0; i < s.size(); ++i) s[i] = Eigen::Map<const Vec3>(a.data() + 3 * i);
                 return std::make_unique<SampledDisturbance>(t0, dt, std::move(s));
             }),
             py::arg("t0"), py::arg("dt"), py::arg("d"));
}
