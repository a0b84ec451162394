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
    bind_struct<ActuatorLimits>(
        m, "ActuatorLimits", "Actuator magnitude and rate limits and the command filter bandwidth (S-10) (inf: none).");
    bind_struct<SaturationAwareParams>(m, "SaturationAwareParams",
                                       "Saturation-aware command filter and compensator (S-4') (SPEC §12).");
    bind_struct<FilterCompensatorParams>(m, "FilterCompensatorParams",
                                         "Gains of the filter-error compensator (S-3), (S-4).");
    bind_struct<ControllerParams>(m, "ControllerParams",
                                  "Every parameter of a controller (SPEC §7); defaults are the paper's, s1 = s2 = 1.");
    py::list spectra, estimators;
    for (const auto& w : wave_spectrum_names()) spectra.append(w.first);
    for (const auto& e : estimator_kind_names()) estimators.append(e.first);
    m.attr("WAVE_SPECTRA") = py::tuple(spectra);
    m.attr("ESTIMATORS") = py::tuple(estimators);
    bind_struct<ReferenceModelParams>(m, "ReferenceModelParams",
                                      "Fossen's third-order reference model per axis (SPEC §13).");
    bind_struct<WaypointTrajectoryParams>(m, "WaypointTrajectoryParams",
                                          "A route as a smooth time-parametrised reference (SPEC §13).");
    py::list los_methods;
    for (const auto& l : los_method_names()) los_methods.append(l.first);
    m.attr("LOS_METHODS") = py::tuple(los_methods);
    bind_struct<LosGuidanceParams>(m, "LosGuidanceParams",
                                   "LOS / ILOS / ALOS guidance along a route (SPEC §13); defaults: docs/missions.md.");
    bind_struct<OceanCurrentParams>(m, "OceanCurrentParams",
                                    "An ocean current, constant or slowly varying (SPEC §13).");
    bind_struct<WaveMotionParams>(m, "WaveMotionParams",
                                  "First-order wave motion on the measured pose: spectrum, H_s, w0 (SPEC §13).");
    bind_struct<WaveDriftParams>(m, "WaveDriftParams", "Slowly varying wave-drift loads (SPEC §13), seeded.");
    bind_struct<EnvironmentParams>(m, "Environment",
                                   "The sea of a simulation (SPEC §13): current in the plant, wave motion on the\n"
                                   "measured pose, velocity measured through the water or over ground. Defaults: calm\n"
                                   "water. Flat names: current_speed, current_direction, wave_significant_height, ...");
    bind_struct<DropoutParams>(m, "DropoutParams", "Bursts of missing sensor samples, scheduled and/or random.");
    bind_struct<SensorChannelParams>(m, "SensorChannelParams",
                                     "One sensor channel: rate, noise, bias, delay, dropouts (docs/sensing.md).");
    bind_struct<SensorParams>(m, "SensorParams", "The pose (and optional velocity) sensor (docs/sensing.md).");
    // Each registered estimator's parameters (sensing/estimators.hpp), named as the C++ struct.
#define SHIPBS_ESTIMATOR_PARAMS(Kind, code, name, Params, member, Class) \
    bind_struct<Params>(m, #Params, FieldsOf<Params>::kDoc);
    SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_PARAMS)
#undef SHIPBS_ESTIMATOR_PARAMS
    bind_struct<EstimatorConfig>(m, "EstimatorConfig", "Which state estimator runs, with each kind's parameters.");
    bind_struct<SensingConfig>(
        m, "SensingConfig", "Sensor + state estimator in front of the controller (docs/sensing.md); off by default.");
    bind_struct<CyberShip2ActuatorParams>(m, "CyberShip2ActuatorParams",
                                          "CyberShip II's actuators: geometry, coefficients, limits (SPEC §12).");
    py::list allocators;
    for (const auto& a : allocator_kind_names()) allocators.append(a.first);
    m.attr("ALLOCATORS") = py::tuple(allocators);
    bind_struct<ActuatorSystemParams>(m, "ActuatorSystemParams",
                                      "The actuator loop: actuator parameters and allocation weights (SPEC §12).");
    bind_struct<SimulationConfig>(m, "SimulationConfig", "How a closed loop is simulated (SPEC §8).");
    // The keys of each output struct's dict, from its field list (shipbs/sim/output_fields.hpp).
    py::dict outputs;
    outputs["SimulationSummary"] = output_keys<SimulationSummary>();
    outputs["GuidanceCommand"] = output_keys<GuidanceCommand>();
    outputs["RunScores"] = output_keys<RunScores>();
    outputs["AllocationResult"] = output_keys<AllocationResult>();
    outputs["EstimatorOutput"] = output_keys<EstimatorOutput>();
    outputs["WaveModelScale"] = output_keys<WaveModelScale>();
    m.attr("OUTPUT_FIELDS") = outputs;
}
