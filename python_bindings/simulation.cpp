// Bindings: the plant integrators and the closed-loop simulator (GIL released).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "conversions.hpp"
#include "in_use.hpp"
#include "shipbs/sim/log_fields.hpp"
#include "signal_check.hpp"
#include "simulation.hpp"
#include "structs.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

namespace {

py::tuple run_closed_loop(Controller& controller, const VesselModel& plant, const Reference& reference,
                          const Disturbance& disturbance, ArrayLike eta0, ArrayLike nu0, const py::object& config,
                          const std::optional<std::vector<std::string>>& fields,
                          const std::optional<SensingConfig>& sensing, const FeedbackReference* guidance,
                          const py::kwargs& changes) {
    SimulationConfig c = config.is_none() ? SimulationConfig{} : from_python<SimulationConfig>(config, "config");
    assign(c, changes);
    if (sensing) c.sensing = *sensing;
    VesselState x0;
    x0.eta = vec3(eta0, "eta0");
    x0.nu = vec3(nu0, "nu0");
    require_finite(x0.eta, "eta0");
    require_finite(x0.nu, "nu0");
    ClosedLoopSimulator sim(controller, plant, reference, disturbance, c);  // checks c
    // The run follows a copy of the guidance of its own, from its initial state (as run_batch):
    // the caller's object is left as it was, and may serve other runs meanwhile.
    const std::unique_ptr<FeedbackReference> own = guidance ? guidance->clone() : nullptr;
    sim.set_feedback_reference(own.get());  // null: the reference

    SimulationLog log;
    py::dict arrays = allocate_log(c, fields, log);

    const InUse use(&controller, "run_closed_loop");
    PythonSignals signals;  // polled by the C++ loop every 256 samples
    SimulationSummary s;
    {
        py::gil_scoped_release release;  // the run touches only C++ objects and the buffers above
        s = sim.run(x0, log, &signals);
    }
    if (s.interrupted) throw py::error_already_set();  // KeyboardInterrupt (or a signal handler's error)
    return py::make_tuple(arrays, summary_dict(s));
}

}  // namespace

namespace shipbs_py {

py::dict allocate_log(const SimulationConfig& c, const std::optional<std::vector<std::string>>& fields,
                      SimulationLog& log) {
    if (fields) {  // unknown names are an error, not silently nothing
        for (const std::string& f : *fields) {
            const auto named = [&](const LogField& l) { return f == l.name; };
            const bool known = f == "t" || f == "status" ||
                               std::any_of(std::begin(kLogFields), std::end(kLogFields), named) ||
                               std::any_of(std::begin(kSensingLogFields), std::end(kSensingLogFields), named) ||
                               std::any_of(std::begin(kActuatorLogFields), std::end(kActuatorLogFields),
                                           [&](const ActuatorLogField& l) { return f == l.name; });
            if (!known) throw py::value_error("fields: unknown field '" + f + "'");
        }
    }
    const auto n = static_cast<py::ssize_t>(log_count(c));
    py::dict arrays;
    py::array_t<double> t(n);
    py::array_t<std::int32_t> status(n);
    log = SimulationLog{};
    log.capacity = static_cast<std::size_t>(n);
    log.t = t.mutable_data();
    log.status = status.mutable_data();
    arrays["t"] = t;
    for (const LogField& f : kLogFields) {
        // A field not asked for stays a null pointer: the C++ loop skips it, and no memory is touched.
        if (fields && std::find(fields->begin(), fields->end(), f.name) == fields->end()) continue;
        py::array_t<double> a({n, py::ssize_t(3)});
        log.*f.buffer = a.mutable_data();
        arrays[f.name] = a;
    }
    for (const LogField& f : kSensingLogFields) {
        // Named in fields, or (without fields) when the run has a sensor.
        if (fields ? std::find(fields->begin(), fields->end(), f.name) == fields->end() : !c.sensing.enabled) continue;
        py::array_t<double> a({n, py::ssize_t(3)});
        log.*f.buffer = a.mutable_data();
        arrays[f.name] = a;
    }
    for (const ActuatorLogField& f : kActuatorLogFields) {
        // Named in fields, or (without fields) when the run drives the plant through the actuators.
        if (fields ? std::find(fields->begin(), fields->end(), f.name) == fields->end() : !c.drive_through_actuators)
            continue;
        py::array_t<double> a({n, static_cast<py::ssize_t>(f.width)});
        log.*f.buffer = a.mutable_data();
        arrays[f.name] = a;
    }
    arrays["status"] = status;
    return arrays;
}

// Every field of SimulationSummary but `interrupted` (which raises KeyboardInterrupt instead).
py::dict summary_dict(const SimulationSummary& s) {
    py::dict summary = output_dict(s);
    summary.attr("pop")("interrupted");
    return summary;
}

}  // namespace shipbs_py

void bind_simulation(py::module_& m) {
    // -- integrators and simulation
    m.def(
        "integrate",
        // Every argument is taken as an object and converted here, so that a wrong type is a
        // TypeError naming the argument rather than pybind11's list of signatures.
        [](InstanceOf<VesselModel> model_arg, InstanceOf<Disturbance> dist_arg, Number t_arg, ArrayLike eta,
           ArrayLike nu, ArrayLike tau, Number h_arg, Integer substeps_arg, Text method_arg,
           const py::object& current_arg) {
            const VesselModel& model = instance<VesselModel>(model_arg, "model", "a shipbs.VesselModel");
            const Disturbance& dist = instance<Disturbance>(dist_arg, "disturbance", "a shipbs.Disturbance");
            const double t = scalar(t_arg, "t");
            const double h = scalar(h_arg, "h");
            const long long substeps = as_integer(substeps_arg, "substeps", std::numeric_limits<int>::min(),
                                                  std::numeric_limits<int>::max());
            if (substeps < 1) throw py::value_error("substeps must be >= 1, got " + std::to_string(substeps));
            const std::string method = text(method_arg, "integrator", "'rk4' or 'euler'");
            require_positive_h(h);
            const VesselState x{vec3(eta, "eta"), vec3(nu, "nu")};
            const Vec3 u = vec3(tau, "tau");
            if (!std::isfinite(t)) throw py::value_error("t must be finite, got " + detail::format_value(t));
            require_finite(x.eta, "eta");
            require_finite(x.nu, "nu");
            require_finite(u, "tau");
            if (!current_arg.is_none() && !py::isinstance<OceanCurrent>(current_arg))
                throw py::type_error("current must be a shipbs._core.OceanCurrent or None, got " +
                                     std::string(py::str(py::type::handle_of(current_arg).attr("__name__"))));
            const OceanCurrent* current = current_arg.is_none() ? nullptr : &current_arg.cast<const OceanCurrent&>();
            VesselState y = x;
            // As the simulator steps its plant (simulator.cpp): the current's kernel only when active.
            const Status s = current && current->active()
                                 ? integrate(integrator(method), model, dist, *current, t, y, u, h,
                                             static_cast<int>(substeps))
                                 : integrate(integrator(method), model, dist, t, y, u, h, static_cast<int>(substeps));
            if (s != Status::Ok) throw py::value_error(std::string("integrate rejected: ") + status_message(s));
            return state_out(y);
        },
        py::arg("model"), py::arg("disturbance"), py::arg("t"), py::arg("eta"), py::arg("nu"), py::arg("tau"),
        py::arg("h"), py::arg("substeps") = 1, py::arg("integrator") = "rk4", py::arg("current") = py::none(),
        "Plant (1) over h with tau held, d at the stage times; returns (eta, nu). current: an\n"
        "OceanCurrent in the plant (SPEC §13), as in simulate(environment=...).");

    m.def("interrupt_runs", &interrupt_runs,
          "Stop every simulate / run_batch run now in progress, in any thread, with KeyboardInterrupt\n"
          "at its next poll (within 50 ms); runs started later are not affected. For a thread pool's\n"
          "runs, which cannot see Ctrl-C (Python handles signals in the main thread only).");

    py::list log_fields;
    for (const LogField& f : kLogFields) log_fields.append(py::make_tuple(f.name, f.unit, f.description));
    m.attr("LOG_FIELDS") = py::tuple(log_fields);
    py::list sensing_log_fields;
    for (const LogField& f : kSensingLogFields)
        sensing_log_fields.append(py::make_tuple(f.name, f.unit, f.description));
    m.attr("SENSING_LOG_FIELDS") = py::tuple(sensing_log_fields);
    py::list actuator_log_fields;  // (name, unit, description, width)
    for (const ActuatorLogField& f : kActuatorLogFields)
        actuator_log_fields.append(py::make_tuple(f.name, f.unit, f.description, f.width));
    m.attr("ACTUATOR_LOG_FIELDS") = py::tuple(actuator_log_fields);
    // One seed per run (core/seeds.hpp): the streams, their derived seeds, the sentinel.
    py::list streams;
    for (int k = 0; k < kRandomStreamCount; ++k) streams.append(to_string(static_cast<RandomStream>(k)));
    m.attr("RANDOM_STREAMS") = py::tuple(streams);
    m.attr("DERIVED_SEED") = py::int_(kDerivedSeed);
    const auto stream_of = [](const std::string& name) {
        for (int k = 0; k < kRandomStreamCount; ++k)
            if (name == to_string(static_cast<RandomStream>(k))) return static_cast<RandomStream>(k);
        throw py::value_error("stream must be one of RANDOM_STREAMS, got '" + name + "'");
    };
    m.def(
        "stream_seed",
        [stream_of](std::uint64_t run_seed, const std::string& stream) {
            return stream_seed(run_seed, stream_of(stream));
        },
        py::arg("run_seed"), py::arg("stream"),
        "The seed of one random stream of a run (core/seeds.hpp): the run's seed itself for\n"
        "'measurement_noise', splitmix64(run_seed + k * 0x9E3779B97F4A7C15) for stream k >= 1.");
    m.def(
        "resolve_seed",
        [stream_of](std::uint64_t component_seed, std::uint64_t run_seed, const std::string& stream) {
            return resolve_seed(component_seed, run_seed, stream_of(stream));
        },
        py::arg("component_seed"), py::arg("run_seed"), py::arg("stream"),
        "component_seed, unless it is DERIVED_SEED: then stream_seed(run_seed, stream).");
    m.def("run_closed_loop", &run_closed_loop, py::arg("controller"), py::arg("plant"), py::arg("reference"),
          py::arg("disturbance"), py::arg("eta0"), py::arg("nu0"), py::arg("config") = py::none(), py::kw_only(),
          py::arg("fields") = py::none(), py::arg("sensing") = py::none(), py::arg("guidance") = py::none(),
          "Run the closed loop in C++ with the GIL released. config: a SimulationConfig (default: its\n"
          "C++ defaults), changed by keyword (dt=..., duration=...). Returns (arrays, summary): arrays is a\n"
          "dict of full-length buffers (t, status and the (N, 3) logs of LOG_FIELDS named in `fields`, all\n"
          "when None; only the first summary['rows'] rows are written). Ctrl-C stops it (KeyboardInterrupt);\n"
          "a second user of the same controller meanwhile is refused (RuntimeError). sensing: a\n"
          "SensingConfig (sensor and state estimator, docs/sensing.md); its logs (SENSING_LOG_FIELDS) are\n"
          "kept by default only with it. guidance: a FeedbackReference (PathFollowingReference,\n"
          "SetpointReference) run on the pose the controller is given; it replaces `reference`. The run\n"
          "follows a copy of it: the object is left as it was.");
}
