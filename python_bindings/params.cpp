// Bindings: the parameter and configuration structs, each a Python class built from its C++
// field list (structs.hpp, shipbs/parameter_fields.hpp).
#include <pybind11/pybind11.h>

#include "structs.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

void bind_params(py::module_& m) {
    py::list discretizations, integrators, noise_generators;
    for (const auto& d : discretization_names()) discretizations.append(d.first);
    for (const auto& i : integrator_names()) integrators.append(i.first);
    m.attr("DISCRETIZATIONS") = py::tuple(discretizations);
    m.attr("INTEGRATORS") = py::tuple(integrators);
    py::list filter_kinds, derivatives;
    for (const auto& k : filter_kind_names()) filter_kinds.append(k.first);
    for (const auto& d : derivative_names()) derivatives.append(d.first);
    m.attr("FILTER_KINDS") = py::tuple(filter_kinds);
    m.attr("DERIVATIVES") = py::tuple(derivatives);
    for (const auto& g : noise_generator_names()) noise_generators.append(g.first);
    m.attr("NOISE_GENERATORS") = py::tuple(noise_generators);
    m.def(
        "_struct_from_fields", [](const py::object& type, const py::dict& fields) { return type(**fields); },
        "Unpickling helper: type(**fields).");
    bind_struct<DisturbanceObserverParams>(m, "DisturbanceObserverParams",
                                           "Gains of the finite-time disturbance observer (9)-(11).");
    bind_struct<LevantDifferentiatorParams>(m, "LevantDifferentiatorParams", "Gains of the command filter (27).");
    bind_struct<AdaptiveZoneParams>(m, "AdaptiveZoneParams",
                                    "The nonsingular law's linear zone sized online from the measured noise (S-8).");
    bind_struct<ActuatorLimits>(m, "ActuatorLimits", "Actuator magnitude and rate limits (inf: none).");
    bind_struct<SaturationAwareParams>(m, "SaturationAwareParams",
                                       "Saturation-aware command filter and compensator (S-4') (SPEC §12).");
    bind_struct<FilterCompensatorParams>(m, "FilterCompensatorParams",
                                         "Gains of the filter-error compensator (S-3), (S-4).");
    bind_struct<ControllerParams>(m, "ControllerParams",
                                  "Every parameter of a controller (SPEC §7); defaults are the paper's, s1 = s2 = 1.");
    bind_struct<SimulationConfig>(m, "SimulationConfig", "How a closed loop is simulated (SPEC §8).");
}
