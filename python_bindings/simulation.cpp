// Bindings: the plant integrators and the closed-loop simulator (GIL released).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "conversions.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

namespace {

const char* const kLogNames[] = {"eta",   "nu",       "eta_d", "tau", "tau_demand", "d",      "d_hat", "z1",
                                 "z2",    "alpha",    "beta",  "beta_dot", "xi1",   "xi2",    "omega1", "omega2", "tau_applied"};

py::tuple run_closed_loop(Controller& controller, const VesselModel& plant, const Reference& reference,
                          const Disturbance& disturbance, ArrayLike eta0, ArrayLike nu0, double dt, int substeps,
                          const std::string& integrator_name, double duration, ArrayLike noise_eta_std,
                          ArrayLike noise_nu_std, std::uint64_t seed, int decimation, bool wrap_heading,
                          bool stop_on_error, const std::optional<std::vector<std::string>>& fields,
                          double divergence_bound, const ActuatorSystem* actuators) {
    SimulationConfig c;
    c.dt = dt;
    c.substeps = substeps;
    c.integrator = integrator(integrator_name);
    c.duration = duration;
    c.noise_eta_std = vec3(noise_eta_std, "noise_std['eta']", true);
    c.noise_nu_std = vec3(noise_nu_std, "noise_std['nu']", true);
    c.seed = seed;
    c.decimation = decimation;
    c.wrap_measured_heading = wrap_heading;
    c.stop_on_error = stop_on_error;
    c.divergence_bound = divergence_bound;
    if (actuators) {
        c.drive_through_actuators = true;
        c.actuators = actuators->params();
    }
    VesselState x0;
    x0.eta = vec3(eta0, "eta0");
    x0.nu = vec3(nu0, "nu0");
    require_finite(x0.eta, "eta0");
    require_finite(x0.nu, "nu0");
    ClosedLoopSimulator sim(controller, plant, reference, disturbance, c);  // checks c

    const auto n = static_cast<py::ssize_t>(log_count(c));
    py::dict arrays;
    py::array_t<double> t(n);
    py::array_t<std::int32_t> status(n);
    SimulationLog log;
    log.capacity = static_cast<std::size_t>(n);
    log.t = t.mutable_data();
    log.status = status.mutable_data();
    double** slots[] = {&log.eta, &log.nu,    &log.eta_d, &log.tau,      &log.tau_demand, &log.d,
                        &log.d_hat, &log.z1,  &log.z2,    &log.alpha,    &log.beta,       &log.beta_dot,
                        &log.xi1, &log.xi2,   &log.omega1, &log.omega2, &log.tau_applied};
    arrays["t"] = t;
    const std::size_t n_logs = sizeof(slots) / sizeof(slots[0]);
    if (fields) {  // unknown names are an error, not silently nothing
        for (const std::string& f : *fields) {
            if (f != "t" && f != "status" &&
                std::find(std::begin(kLogNames), std::end(kLogNames), f) == std::end(kLogNames))
                throw py::value_error("fields: unknown field '" + f + "'");
        }
    }
    for (std::size_t i = 0; i < n_logs; ++i) {
        // A field not asked for stays a null pointer: the C++ loop skips it, and no memory is touched.
        if (fields && std::find(fields->begin(), fields->end(), kLogNames[i]) == fields->end()) continue;
        py::array_t<double> a({n, py::ssize_t(3)});
        *slots[i] = a.mutable_data();
        arrays[kLogNames[i]] = a;
    }
    arrays["status"] = status;

    SimulationSummary s;
    {
        py::gil_scoped_release release;  // the run touches only C++ objects and the buffers above
        s = sim.run(x0, log);
    }
    py::dict summary;
    summary["samples"] = s.samples;
    summary["rows"] = s.rows;
    summary["ok"] = s.ok;
    summary["saturated"] = s.saturated;
    summary["non_finite_input"] = s.non_finite_input;
    summary["non_finite_output"] = s.non_finite_output;
    summary["invalid_time_step"] = s.invalid_time_step;
    summary["stopped_early"] = s.stopped_early;
    summary["plant_diverged"] = s.plant_diverged;
    return py::make_tuple(arrays, summary);
}

}  // namespace

void bind_simulation(py::module_& m) {
    // -- integrators and simulation
    m.def(
        "integrate",
        [](const VesselModel& model, const Disturbance& dist, double t, ArrayLike eta, ArrayLike nu,
           ArrayLike tau, double h, int substeps, const std::string& method) {
            require_positive_h(h);
            if (substeps < 1) throw py::value_error("substeps must be >= 1, got " + std::to_string(substeps));
            const VesselState x{vec3(eta, "eta"), vec3(nu, "nu")};
            const Vec3 u = vec3(tau, "tau");
            if (!std::isfinite(t)) throw py::value_error("t must be finite, got " + detail::format_value(t));
            require_finite(x.eta, "eta");
            require_finite(x.nu, "nu");
            require_finite(u, "tau");
            VesselState y = x;
            const Status s = integrate(integrator(method), model, dist, t, y, u, h, substeps);
            if (s != Status::Ok) throw py::value_error(std::string("integrate rejected: ") + status_message(s));
            return state_out(y);
        },
        py::arg("model"), py::arg("disturbance"), py::arg("t"), py::arg("eta"), py::arg("nu"), py::arg("tau"),
        py::arg("h"), py::arg("substeps") = 1, py::arg("integrator") = "rk4",
        "Plant (1) over h with tau held, d at the stage times; returns (eta, nu).");

    m.def("run_closed_loop", &run_closed_loop, py::arg("controller"), py::arg("plant"), py::arg("reference"),
          py::arg("disturbance"), py::arg("eta0"), py::arg("nu0"), py::kw_only(), py::arg("dt") = 1e-3,
          py::arg("substeps") = 1, py::arg("integrator") = "rk4", py::arg("duration") = 300.0,
          py::arg("noise_eta_std") = 0.0, py::arg("noise_nu_std") = 0.0, py::arg("seed") = 0,
          py::arg("decimation") = 1, py::arg("wrap_heading") = false, py::arg("stop_on_error") = false,
          py::arg("fields") = py::none(), py::arg("divergence_bound") = SimulationConfig{}.divergence_bound,
          py::arg("actuators") = py::none(),
          "Run the closed loop in C++ with the GIL released. Returns (arrays, summary): arrays is a dict\n"
          "of full-length buffers (t, status and the (N, 3) logs named in `fields`, all when None; only\n"
          "the first summary['rows'] rows are written). Do not step the same controller from another\n"
          "thread meanwhile. actuators: an ActuatorSystem (its parameters) drives the plant through\n"
          "CyberShip II's actuators; tau_applied logs what the plant received.");
}
