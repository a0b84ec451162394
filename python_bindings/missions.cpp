// Bindings of the mission components (SPEC §13): reference model, waypoint trajectory,
// LOS guidance, feedback references, environment. Missions run through shipbs.simulate (the
// one closed loop: ClosedLoopSimulator and its Autopilot). Vectors go in
// and out as NumPy arrays through pybind11's Eigen casters (copies).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shipbs/shipbs.hpp"
#include "structs.hpp"

namespace py = pybind11;
using namespace shipbs;

namespace {

// A struct from its field list: the defaults, or `params`, changed by keyword (structs.hpp).
template <class T>
T changed(const py::object& params, const py::kwargs& changes) {
    T p = params.is_none() ? T{} : shipbs_py::from_python<T>(params, "params");
    shipbs_py::assign(p, changes);
    return p;
}

WaveMotionParams checked_waves(const py::object& params, const py::kwargs& changes) {
    WaveMotionParams p = changed<WaveMotionParams>(params, changes);
    check(p).throw_if_invalid();
    return p;
}

py::tuple sample_tuple(const ReferenceSample& s) {
    return py::make_tuple(Vec3(s.eta), Vec3(s.eta_dot), Vec3(s.eta_ddot));
}

py::dict command_dict(const GuidanceCommand& c) { return shipbs_py::output_dict(c); }

// LosGuidanceParams by its field list but the route, for replace() and guidance_fields.
py::dict guidance_fields(const PathFollowingReference& r) {
    py::dict d = shipbs_py::output_dict(r.guidance().params());
    d.attr("pop")("waypoints");
    return d;
}

std::unique_ptr<PathFollowingReference> replaced_guidance(const PathFollowingReference& r, const py::kwargs& changes) {
    if (changes.contains("waypoints"))
        throw py::type_error("replace() changes the guidance's fields, not its route (waypoints): build a new one");
    LosGuidanceParams p = r.guidance().params();
    shipbs_py::assign(p, changes);  // TypeError/ValueError naming an unknown field or a bad value
    return std::make_unique<PathFollowingReference>(p, r.model().params(), r.model().period(), r.position());
}

}  // namespace

void bind_missions(py::module_& m) {
    py::class_<ThirdOrderReferenceModel>(m, "ReferenceModel",
                                         "Fossen's third-order reference model (SPEC §13), exact for the period h.")
        .def(py::init([](double h, const py::object& params, const py::kwargs& changes) {
                 return std::make_unique<ThirdOrderReferenceModel>(changed<ReferenceModelParams>(params, changes), h);
             }),
             py::arg("h"), py::arg("params") = py::none(),
             "params: a ReferenceModelParams (default: its C++ defaults), changed by keyword (omega=...).")
        .def("reset", py::overload_cast<const Vec3&>(&ThirdOrderReferenceModel::reset), py::arg("eta0"),
             "eta_d = eta0 at rest.")
        .def(
            "step", [](ThirdOrderReferenceModel& r, const Vec3& x) { return static_cast<int>(r.step(x)); },
            py::arg("r"), "One period with r held; returns the status code (0 ok, 20 limited, -1 non-finite).")
        .def_property_readonly(
            "output", [](const ThirdOrderReferenceModel& r) { return sample_tuple(r.output()); },
            "(eta_d, eta_d_dot, eta_d_ddot).")
        .def_property_readonly("period", &ThirdOrderReferenceModel::period);

    py::class_<WaypointTrajectory, Reference>(m, "WaypointTrajectory",
                                              "A route as a smooth time-parametrised reference (SPEC §13).")
        .def(py::init([](const py::object& w, const py::kwargs& changes) {
                 WaypointTrajectoryParams p = changed<WaypointTrajectoryParams>(py::none(), changes);
                 p.waypoints = shipbs_py::waypoints_from(w, "waypoints");
                 return std::make_unique<WaypointTrajectory>(p);
             }),
             py::arg("waypoints"),
             "waypoints: (N, 3) rows [x, y, speed of the leg that starts there]; the other fields of\n"
             "WaypointTrajectoryParams (turn_distance, ramp_time) by keyword, default its C++ defaults.")
        .def_property_readonly("duration", &WaypointTrajectory::duration);

    py::class_<LosGuidance>(m, "LosGuidance", "LOS / ILOS / ALOS guidance along a route (SPEC §13).")
        .def(py::init([](const py::object& w, const py::object& method, const py::kwargs& changes) {
                 LosGuidanceParams p = changed<LosGuidanceParams>(py::none(), changes);
                 p.waypoints = shipbs_py::waypoints_from(w, "waypoints");
                 if (!method.is_none()) p.method = shipbs_py::from_python<LosMethod>(method, "method");
                 return std::make_unique<LosGuidance>(p);
             }),
             py::arg("waypoints"), py::arg("method") = py::none(),
             "waypoints: (N, 3) rows [x, y, speed]; method 'los', 'ilos' or 'alos' (None: the default);\n"
             "the other fields of LosGuidanceParams (lookahead, kappa, gamma, acceptance_radius,\n"
             "along_track_switching) by keyword, default its C++ defaults.")
        .def_property_readonly("params", &LosGuidance::params, "The LosGuidanceParams it runs.")
        .def("reset", &LosGuidance::reset)
        .def(
            "step",
            [](LosGuidance& g, double x, double y, double h) {
                GuidanceCommand c;
                const Status s = g.step(x, y, h, c);
                py::dict d = command_dict(c);
                d["status"] = static_cast<int>(s);
                return d;
            },
            py::arg("x"), py::arg("y"), py::arg("h"), "One sample at the measured position; a dict of the command.")
        .def_property_readonly("integral_state", &LosGuidance::integral_state);

    py::class_<FeedbackReference>(m, "FeedbackReference", "A reference that needs the measured pose each sample.")
        .def("copy", &FeedbackReference::clone, "A copy: configuration and state (what each run follows).")
        .def_property_readonly("period", &FeedbackReference::period, "The sample period h it was built for [s].")
        .def("__copy__", &FeedbackReference::clone)
        .def(
            "__deepcopy__", [](const FeedbackReference& r, const py::dict&) { return r.clone(); }, py::arg("memo"));
    py::class_<PathFollowingReference, FeedbackReference>(
        m, "PathFollowingReference", "LOS guidance through the reference model: a heading-and-speed reference.")
        .def(py::init([](const LosGuidance& g, double h, const py::object& model, const std::string& position,
                         const py::kwargs& changes) {
                 return std::make_unique<PathFollowingReference>(
                     g.params(), changed<ReferenceModelParams>(model, changes), h,
                     shipbs_py::from_text(position, "position", static_cast<PathPosition*>(nullptr)));
             }),
             py::arg("guidance"), py::arg("h"), py::arg("model") = py::none(), py::arg("position") = "measured",
             "Axis 0 of the reference model (a ReferenceModelParams, changed by keyword: omega=...) filters the\n"
             "speed, axis 2 the heading (axis 1 unused). position: 'measured' (eta_d's position is the measured\n"
             "one) or 'virtual_target' (a target sailing eta_d' from the initial position, docs/missions.md).")
        .def("reset", &PathFollowingReference::reset, py::arg("eta0"))
        .def(
            "update",
            [](PathFollowingReference& r, double t, const Vec3& eta, const Vec3& nu) {
                ReferenceSample s;
                r.update(t, eta, nu, s);
                return sample_tuple(s);
            },
            py::arg("t"), py::arg("eta_measured"), py::arg("nu_measured") = Vec3::Zero())
        .def_property_readonly("command", [](const PathFollowingReference& r) { return command_dict(r.command()); })
        .def("replace", &replaced_guidance,
             "A new PathFollowingReference with the same route, reference model, h and position and the\n"
             "guidance's fields changed by keyword (method, lookahead, kappa, gamma, acceptance_radius,\n"
             "along_track_switching), in its initial state. What a sweep of a guidance field runs.")
        .def_property_readonly("guidance_fields", &guidance_fields,
                               "The guidance's fields replace() takes, as a dict (method as its name).")
        .def_property_readonly("position", [](const PathFollowingReference& r) {
            for (const auto& [text, value] : shipbs_py::path_position_names())
                if (value == r.position()) return std::string(text);
            return std::string("unknown");
        });
    py::list positions;
    for (const auto& p : shipbs_py::path_position_names()) positions.append(p.first);
    m.attr("PATH_POSITIONS") = py::tuple(positions);
    py::class_<SetpointReference, FeedbackReference>(m, "SetpointReference",
                                                     "Set-points from given times on, through the reference model.")
        .def(py::init([](const std::vector<double>& times, const Eigen::MatrixXd& setpoints, double h,
                         const py::object& model, const py::kwargs& changes) {
                 if (setpoints.cols() != 3) throw py::value_error("setpoints must have shape (N, 3)");
                 std::vector<Vec3> s(static_cast<std::size_t>(setpoints.rows()));
                 for (Eigen::Index i = 0; i < setpoints.rows(); ++i) s[i] = setpoints.row(i).transpose();
                 return std::make_unique<SetpointReference>(times, s, changed<ReferenceModelParams>(model, changes), h);
             }),
             py::arg("times"), py::arg("setpoints"), py::arg("h"), py::arg("model") = py::none(),
             "model: a ReferenceModelParams, changed by keyword (omega=...).");

    m.def(
        "wave_spectrum",
        [](const Eigen::VectorXd& omega, const py::object& params, const py::kwargs& changes) {
            const WaveMotionParams p = checked_waves(params, changes);
            Eigen::VectorXd S(omega.size());
            for (Eigen::Index i = 0; i < omega.size(); ++i) S[i] = wave_spectrum(p, omega[i]);
            return S;
        },
        py::arg("omega"), py::arg("params") = py::none(),
        "S(omega) [m^2 s] of the spectrum of a WaveMotionParams (changed by keyword: spectrum=...,\n"
        "significant_height=..., peak_frequency=...), full scale (no Froude scaling).");
    py::class_<WaveMotion>(m, "WaveMotion", "First-order wave motion on the measured pose (SPEC §13).")
        .def(py::init([](double h, const py::object& params, const py::kwargs& changes) {
                 return std::make_unique<WaveMotion>(checked_waves(params, changes), h);
             }),
             py::arg("h"), py::arg("params") = py::none(),
             "params: a WaveMotionParams (default: calm), changed by keyword (significant_height=...).")
        .def("reset", &WaveMotion::reset)
        .def_property_readonly("active", &WaveMotion::active, "False in calm water (H_s = 0): no samples drawn")
        .def(
            "sample",
            [](WaveMotion& w, py::ssize_t n) {
                if (n < 1) throw py::value_error("n must be >= 1, got " + std::to_string(n));
                Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> y(n, 3);
                for (py::ssize_t k = 0; k < n; ++k) y.row(k) = w.step().transpose();
                return y;
            },
            py::arg("n"), "The next n samples, shape (n, 3).");
    py::class_<OceanCurrent>(m, "OceanCurrent",
                             "An ocean current in the plant (SPEC §13): for integrate(current=...) and\n"
                             "the velocity a speed log measures through the water.")
        .def(py::init([](const py::object& params, const py::kwargs& changes) {
                 return std::make_unique<OceanCurrent>(changed<OceanCurrentParams>(params, changes));
             }),
             py::arg("params") = py::none(),
             "params: an OceanCurrentParams (default: none), changed by keyword (speed=...).")
        .def_property_readonly("active", &OceanCurrent::active)
        .def("body_velocity", &OceanCurrent::body_velocity, py::arg("t"), py::arg("psi"),
             "nu_c = R(psi)' [V_cx, V_cy, 0] at t (SPEC §13).");
    m.def(
        "wave_model_scale",
        [](const py::object& params, const py::kwargs& changes) {
            return shipbs_py::output_dict(model_scale(checked_waves(params, changes)));
        },
        py::arg("params") = py::none(), "Model-scale H_s, w0, lambda and sigma of a WaveMotionParams.");

    py::class_<WaveDriftDisturbance, Disturbance>(m, "WaveDriftDisturbance",
                                                  "Slowly varying wave-drift loads (SPEC §13), seeded.")
        .def(py::init([](const WaveDriftParams& p) { return std::make_unique<WaveDriftDisturbance>(p); }),
             py::arg("params"))
        .def(py::init(
                 [](const Vec3& mean, const Vec3& std, double T, double duration, double grid_dt, std::uint64_t seed) {
                     WaveDriftParams p{mean, std, T, duration, grid_dt, seed};
                     return std::make_unique<WaveDriftDisturbance>(p);
                 }),
             py::arg("mean") = WaveDriftParams{}.mean, py::arg("std") = WaveDriftParams{}.std,
             py::arg("time_constant") = WaveDriftParams{}.time_constant,
             py::arg("duration") = WaveDriftParams{}.duration, py::arg("grid_dt") = WaveDriftParams{}.grid_dt,
             py::arg("seed") = WaveDriftParams{}.seed);
    py::class_<SumDisturbance, Disturbance>(m, "SumDisturbance", "a + b (both kept alive).")
        .def(py::init<const Disturbance&, const Disturbance&>(), py::arg("a"), py::arg("b"), py::keep_alive<1, 2>(),
             py::keep_alive<1, 3>());
}
