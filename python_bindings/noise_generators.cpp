// Bindings: draws of the simulator's measurement-noise generators, for statistical tests.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <random>
#include <string>

#include "conversions.hpp"

namespace py = pybind11;
using namespace shipbs;

void bind_noise_generators(py::module_& m) {
    m.def(
        "normal_draws",
        [](py::ssize_t n, std::uint64_t seed, const std::string& generator) {
            if (n < 0) throw py::value_error("n must be >= 0, got " + std::to_string(n));
            if (generator != "standard" && generator != "ziggurat")
                throw py::value_error("generator must be 'standard' or 'ziggurat', got '" + generator + "'");
            py::array_t<double> a(n);
            double* x = a.mutable_data();
            {
                py::gil_scoped_release release;
                if (generator == "ziggurat") {
                    Xoshiro256pp g(seed);
                    ZigguratNormal normal;
                    for (py::ssize_t i = 0; i < n; ++i) x[i] = normal(g);
                } else {  // what ClosedLoopSimulator draws with NoiseGenerator::Standard
                    std::mt19937_64 g(seed);
                    std::normal_distribution<double> normal(0.0, 1.0);
                    for (py::ssize_t i = 0; i < n; ++i) x[i] = normal(g);
                }
            }
            return shipbs_py::readonly(a);
        },
        py::arg("n"), py::arg("seed") = 0, py::arg("generator") = "ziggurat",
        "n N(0, 1) draws of the simulator's noise generator 'standard' or 'ziggurat', from `seed`.");
}
