// shipbs._core: the pybind11 bindings of the C++ core, one file per area (conversions.hpp
// holds the Python <-> core conversions they share). InvalidParameter from the core maps
// to ValueError; see conversions.hpp for how arrays go in and out.
#include <pybind11/pybind11.h>

namespace py = pybind11;

// In the order the types are used: a signature names only types bound before it.
void bind_status(py::module_& m);
void bind_model(py::module_& m);
void bind_references(py::module_& m);
void bind_disturbances(py::module_& m);
void bind_params(py::module_& m);
void bind_components(py::module_& m);
void bind_controllers(py::module_& m);
void bind_missions(py::module_& m);  // before simulation: it takes an Environment
void bind_actuators(py::module_& m);
void bind_simulation(py::module_& m);
void bind_sensing(py::module_& m);  // needs VesselModel (model.cpp)
void bind_batch(py::module_& m);
void bind_scores(py::module_& m);
void bind_noise_generators(py::module_& m);
void bind_noise(py::module_& m);
void bind_simulated_plant(py::module_& m);    // after simulation: it takes a SimulationConfig
void refuse_use_before_init(py::module_& m);  // last: covers every class above

PYBIND11_MODULE(_core, m) {
    m.doc() = "shipbs C++ core: vessel model, FTDO, Levant filter, compensator, controllers, simulator.";
    bind_status(m);
    bind_model(m);
    bind_references(m);
    bind_disturbances(m);
    bind_params(m);
    bind_components(m);
    bind_controllers(m);
    bind_missions(m);
    bind_sensing(m);  // before bind_simulation: run_closed_loop takes a SensingConfig
    bind_actuators(m);
    bind_simulation(m);
    bind_simulated_plant(m);
    bind_batch(m);
    bind_scores(m);
    bind_noise_generators(m);
    bind_noise(m);
    refuse_use_before_init(m);
    m.attr("__version__") = "0.1.0";
}
