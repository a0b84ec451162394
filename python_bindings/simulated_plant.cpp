// Bindings: the simulated plant (sim/simulated_plant.hpp), the one the closed-loop simulator
// sails and the ROS plant node wraps (python/shipbs/ros/vessel.py).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "conversions.hpp"
#include "shipbs/sim/simulator.hpp"  // SimulatedPlant, SimulationConfig
#include "structs.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

namespace {

py::object sample_or_none(bool arrived, const Vec3& v) { return arrived ? py::object(out(v)) : py::none(); }

// {channel: its sample or None} for every registered channel (sensing/sensor_channels.hpp).
py::dict channel_samples(const Measurement& m) {
    py::dict d;
#define SHIPBS_SENSOR_CHANNEL_SAMPLE(member, value, measured, on, wrapped, dropped, doc, unit) \
    d[#member] = sample_or_none(m.has_##member, m.value);
    SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_SAMPLE)
#undef SHIPBS_SENSOR_CHANNEL_SAMPLE
    return d;
}

}  // namespace

void bind_simulated_plant(py::module_& m) {
    py::class_<SimulatedPlant>(
        m, "SimulatedPlant",
        "The simulated plant of run_closed_loop (SPEC §8, §13): the vessel model, the disturbance plus the\n"
        "environment's wave drift, the current, the wave motion on the measured pose, the sensor (sensing\n"
        "enabled) or the full state with the seeded noise, and the integrator. Per sample: measure() once,\n"
        "then advance(tau). Starts at rest at the origin; reset(eta0, nu0) to start elsewhere.")
        .def(py::init([](InstanceOf<VesselModel> model_arg, InstanceOf<Disturbance> dist_arg, const py::object& config,
                         const std::optional<SensingConfig>& sensing, const py::kwargs& changes) {
                 const VesselModel& model = instance<VesselModel>(model_arg, "model", "a shipbs.VesselModel");
                 const Disturbance& dist = instance<Disturbance>(dist_arg, "disturbance", "a shipbs.Disturbance");
                 SimulationConfig c = config.is_none() ? SimulationConfig{}
                                                       : from_python<SimulationConfig>(config, "config");
                 assign(c, changes);
                 if (sensing) c.sensing = *sensing;
                 return std::make_unique<SimulatedPlant>(model, dist, c);  // checks c
             }),
             py::arg("model"), py::arg("disturbance"), py::arg("config") = py::none(), py::kw_only(),
             py::arg("sensing") = py::none(), py::keep_alive<1, 3>(),
             "config: a SimulationConfig (default: its defaults), then keyword changes of its fields\n"
             "(dt=, substeps=, environment=, seed=, ...) and sensing= as in run_closed_loop; ValueError naming\n"
             "a bad field. The plant reads dt, substeps, integrator, the noise, sensing.sensor, environment and\n"
             "seed; component seeds left at DERIVED_SEED are derived from seed as the simulator derives them.")
        .def(
            "reset",
            [](SimulatedPlant& p, ArrayLike eta0, ArrayLike nu0) {
                const VesselState x0{vec3(eta0, "eta0"), vec3(nu0, "nu0")};
                require_finite(x0.eta, "eta0");
                require_finite(x0.nu, "nu0");
                p.reset(x0);
            },
            py::arg("eta0"), py::arg("nu0") = py::make_tuple(0.0, 0.0, 0.0),
            "The true state to (eta0, nu0) at t = 0; noise, waves and sensor reseeded.")
        .def(
            "measure",
            [](SimulatedPlant& p) {
                Measurement s;
                const Status st = p.measure(s);
                return py::make_tuple(sample_or_none(s.has_pose, s.eta), sample_or_none(s.has_velocity, s.nu), st);
            },
            "The measurement of the current sample (call once per sample, before advance):\n"
            "(eta or None, nu or None, status); PoseDropout when a pose sample was due but lost.")
        .def(
            "measure_channels",
            [](SimulatedPlant& p) {
                Measurement s;
                const Status st = p.measure(s);
                return py::make_tuple(channel_samples(s), st);
            },
            "measure() with every registered sensor channel (SENSOR_CHANNELS): ({channel: its sample or None},\n"
            "status), in place of measure() for the sample (each draws the sample's noise and waves).")
        .def(
            "advance", [](SimulatedPlant& p, ArrayLike tau) { return p.advance(vec3(tau, "tau")); }, py::arg("tau"),
            "The plant over one dt with tau held (current and wave drift in it), on to the next sample.\n"
            "Returns the status: an error (non-finite tau or result) changes neither the state nor the time.")
        .def(
            "disturbance_at", [](const SimulatedPlant& p, double t) { return out(p.disturbance_at(t)); }, py::arg("t"),
            "What the plant feels at t: the disturbance plus the wave drift.")
        .def_property_readonly("t", &SimulatedPlant::time, "Time of the current sample, k dt [s].")
        .def_property_readonly("k", &SimulatedPlant::sample_index, "Index of the current sample.")
        .def_property_readonly("dt", &SimulatedPlant::dt)
        .def_property_readonly(
            "eta", [](const SimulatedPlant& p) { return out(p.state().eta); }, "True pose.")
        .def_property_readonly(
            "nu", [](const SimulatedPlant& p) { return out(p.state().nu); }, "True velocity.");
}
