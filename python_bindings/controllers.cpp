// Bindings: the controllers, their parameters and the checked factory make_controller.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>

#include "conversions.hpp"
#include "in_use.hpp"
#include "structs.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

void bind_controllers(py::module_& m) {
    // -- controllers
    py::class_<ControllerOutput>(m, "ControllerOutput", "tau and the internals of one sample (read-only copies).")
        .def_property_readonly("tau", [](const ControllerOutput& o) { return out(o.tau); })
        .def_property_readonly("tau_demand", [](const ControllerOutput& o) { return out(o.tau_demand); })
        .def_property_readonly("alpha", [](const ControllerOutput& o) { return out(o.alpha); })
        .def_property_readonly("beta", [](const ControllerOutput& o) { return out(o.beta); })
        .def_property_readonly("beta_dot", [](const ControllerOutput& o) { return out(o.beta_dot); })
        .def_property_readonly("xi1", [](const ControllerOutput& o) { return out(o.xi1); })
        .def_property_readonly("xi2", [](const ControllerOutput& o) { return out(o.xi2); })
        .def_property_readonly("omega1", [](const ControllerOutput& o) { return out(o.omega1); })
        .def_property_readonly("omega2", [](const ControllerOutput& o) { return out(o.omega2); })
        .def_property_readonly("z1", [](const ControllerOutput& o) { return out(o.z1); })
        .def_property_readonly("z2", [](const ControllerOutput& o) { return out(o.z2); })
        .def_property_readonly("d_hat", [](const ControllerOutput& o) { return out(o.d_hat); })
        .def_property_readonly("status", [](const ControllerOutput& o) { return o.status; })
        .def("__repr__", [](const ControllerOutput& o) {
            std::ostringstream os;
            os << "ControllerOutput(tau=[" << o.tau.transpose() << "], status=" << static_cast<int>(o.status) << ")";
            return os.str();
        });

    py::class_<Controller>(m, "Controller", "A trajectory-tracking controller (SPEC §7); see make_controller.")
        .def_property_readonly(
            "kind", [](const Controller& c) { return std::string(to_string(c.kind())); },
            "The law's name (one of CONTROLLERS).")
        .def_property_readonly("model", [](const Controller& c) { return c.model(); })
        .def_property_readonly(
            "params", [](const Controller& c) -> ControllerParams { return c.params(); },
            "A copy of the ControllerParams it was built with.")
        .def_property_readonly("last_tau", [](const Controller& c) { return out(c.last_tau()); })
        .def_property_readonly(
            "last_delivered", [](const Controller& c) { return out(c.last_delivered()); },
            "the delivered tau the next step() uses (report_delivered), else the last command")
        .def(
            "report_delivered",
            [](Controller& c, const py::object& tau) {
                const InUse use(&c, "report_delivered");
                return c.report_delivered(vec3(tau, "tau"));
            },
            py::arg("tau"),
            "Actuator feedback: the tau the actuators delivered after the last step(); the FTDO and the "
            "saturation-aware deficit use it in place of the command. Non-finite: NonFiniteInput, nothing changed.")
        .def(
            "reset",
            [](Controller& c, OptionalArrayLike d_hat0, OptionalArrayLike tau0) {
                const Vec3 d = d_hat0.is_none() ? Vec3::Zero() : vec3(d_hat0, "d_hat0");
                const Vec3 t = tau0.is_none() ? Vec3::Zero() : vec3(tau0, "tau0");
                require_finite(d, "d_hat0");  // a NaN d_hat0 would make every later tau non-finite
                require_finite(t, "tau0");
                const InUse use(&c, "reset");
                c.reset(d, t);
            },
            py::arg("d_hat0") = py::none(), py::arg("tau0") = py::none(),
            "Back to the initial conditions; the next step() initializes the states from its sample.")
        .def(
            "step",
            [](Controller& c, ArrayLike eta, ArrayLike nu, ArrayLike eta_d, ArrayLike eta_d_dot, ArrayLike eta_d_ddot,
               Number dt_arg, OptionalArrayLike d_true) {
                // A float is taken as is (the common case, no array made); anything else converts or
                // raises TypeError naming dt.
                const double dt = PyFloat_Check(dt_arg.ptr()) ? PyFloat_AS_DOUBLE(dt_arg.ptr()) : scalar(dt_arg, "dt");
                ControlInput in;
                in.eta = vec3(eta, "eta");
                in.nu = vec3(nu, "nu");
                in.reference.eta = vec3(eta_d, "eta_d");
                in.reference.eta_dot = vec3(eta_d_dot, "eta_d_dot");
                in.reference.eta_ddot = vec3(eta_d_ddot, "eta_d_ddot");
                if (!d_true.is_none()) in.d_true = vec3(d_true, "d_true");
                ControllerOutput o;
                const InUse use(&c, "step");
                c.step(in, dt, o);
                return o;
            },
            py::arg("eta"), py::arg("nu"), py::arg("eta_d"), py::arg("eta_d_dot"), py::arg("eta_d_ddot"), py::arg("dt"),
            py::arg("d_true") = py::none(),
            "One real-time sample (never raises for NaN input or dt <= 0: see .status).\n"
            "dt is the time since the previous step (ignored on the first after reset).");

    py::list names;
    for (ControllerKind k : controller_kinds()) names.append(to_string(k));
    m.attr("CONTROLLERS") = py::tuple(names);
    m.def(
        "make_controller",
        [](const std::string& kind, const VesselModel& model, const py::object& params, const py::kwargs& changes) {
            const ControllerKind k = controller_kind(kind);
            return make_controller(k, model, params_or_default<ControllerParams>(params, changes));
        },
        py::arg("kind"), py::arg("model"), py::arg("params") = py::none(),
        "Checked factory: kind is one of CONTROLLERS; params a ControllerParams (default: the paper's,\n"
        "s1 = s2 = 1), changed by keyword (field or flat names: k1=0.1, kappa1=30, limits_rate=50, ...).\n"
        "ValueError names a rejected field and its value.");
}
