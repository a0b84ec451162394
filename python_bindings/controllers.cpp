// Bindings: the controllers, their parameters and the checked factory make_controller.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>

#include "conversions.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

namespace {

ControllerParams controller_params(ArrayLike k1, ArrayLike k2, ArrayLike s1, ArrayLike s2, ArrayLike gamma,
                                   ArrayLike rho1, ArrayLike rho2, ArrayLike kappa1, ArrayLike kappa2,
                                   ArrayLike l1, ArrayLike l2, const std::string& observer_d,
                                   const std::string& filter_d, const std::string& compensator_d,
                                   OptionalArrayLike magnitude, OptionalArrayLike rate,
                                   bool use_true_disturbance, bool saturation_aware, OptionalArrayLike beta_max,
                                   OptionalArrayLike beta_rate_max) {
    ControllerParams p;
    p.k1 = vec3(k1, "k1", true);
    p.k2 = vec3(k2, "k2", true);
    p.s1 = vec3(s1, "s1", true);
    p.s2 = vec3(s2, "s2", true);
    p.gamma = scalar(gamma, "gamma");
    p.rho1 = vec3(rho1, "rho1", true);
    p.rho2 = vec3(rho2, "rho2", true);
    p.observer.kappa1 = vec3(kappa1, "kappa1", true);
    p.observer.kappa2 = vec3(kappa2, "kappa2", true);
    p.observer.discretization = discretization(observer_d, "discretization['observer']");
    p.filter.l1 = vec3(l1, "l1", true);
    p.filter.l2 = vec3(l2, "l2", true);
    p.filter.discretization = discretization(filter_d, "discretization['filter']");
    p.compensator_discretization = discretization(compensator_d, "discretization['compensator']");
    if (!magnitude.is_none()) p.limits.magnitude = vec3(magnitude, "limits['magnitude']", true);
    if (!rate.is_none()) p.limits.rate = vec3(rate, "limits['rate']", true);
    p.use_true_disturbance = use_true_disturbance;
    p.saturation.enabled = saturation_aware;
    if (!beta_max.is_none()) p.saturation.beta_max = vec3(beta_max, "saturation['beta_max']", true);
    if (!beta_rate_max.is_none()) p.saturation.beta_rate_max = vec3(beta_rate_max, "saturation['beta_rate_max']", true);
    check(p).throw_if_invalid();
    return p;
}

py::dict params_dict(const ControllerParams& p) {
    py::dict d;
    d["k1"] = out(p.k1);
    d["k2"] = out(p.k2);
    d["s1"] = out(p.s1);
    d["s2"] = out(p.s2);
    d["gamma"] = p.gamma;
    d["rho1"] = out(p.rho1);
    d["rho2"] = out(p.rho2);
    d["kappa1"] = out(p.observer.kappa1);
    d["kappa2"] = out(p.observer.kappa2);
    d["l1"] = out(p.filter.l1);
    d["l2"] = out(p.filter.l2);
    py::dict disc;
    disc["observer"] = to_text(p.observer.discretization);
    disc["filter"] = to_text(p.filter.discretization);
    disc["compensator"] = to_text(p.compensator_discretization);
    d["discretization"] = disc;
    py::dict limits;
    limits["magnitude"] = out(p.limits.magnitude);
    limits["rate"] = out(p.limits.rate);
    d["limits"] = limits;
    d["use_true_disturbance"] = p.use_true_disturbance;
    py::dict saturation;
    saturation["enabled"] = p.saturation.enabled;
    saturation["beta_max"] = out(p.saturation.beta_max);
    saturation["beta_rate_max"] = out(p.saturation.beta_rate_max);
    d["saturation"] = saturation;
    return d;
}

}  // namespace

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
        .def_property_readonly("kind", [](const Controller& c) { return std::string(to_string(c.kind())); })
        .def_property_readonly("model", [](const Controller& c) { return c.model(); })
        .def_property_readonly("params", [](const Controller& c) { return params_dict(c.params()); },
                               "The parameters as a dict of read-only arrays.")
        .def_property_readonly("last_tau", [](const Controller& c) { return out(c.last_tau()); })
        .def(
            "reset",
            [](Controller& c, OptionalArrayLike d_hat0, OptionalArrayLike tau0) {
                const Vec3 d = d_hat0.is_none() ? Vec3::Zero() : vec3(d_hat0, "d_hat0");
                const Vec3 t = tau0.is_none() ? Vec3::Zero() : vec3(tau0, "tau0");
                require_finite(d, "d_hat0");  // a NaN d_hat0 would make every later tau non-finite
                require_finite(t, "tau0");
                c.reset(d, t);
            },
            py::arg("d_hat0") = py::none(), py::arg("tau0") = py::none(),
            "Back to the initial conditions; the next step() initializes the states from its sample.")
        .def(
            "step",
            [](Controller& c, ArrayLike eta, ArrayLike nu, ArrayLike eta_d, ArrayLike eta_d_dot,
               ArrayLike eta_d_ddot, Number dt_arg, OptionalArrayLike d_true) {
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
                c.step(in, dt, o);
                return o;
            },
            py::arg("eta"), py::arg("nu"), py::arg("eta_d"), py::arg("eta_d_dot"), py::arg("eta_d_ddot"),
            py::arg("dt"), py::arg("d_true") = py::none(),
            "One real-time sample (never raises for NaN input or dt <= 0: see .status).\n"
            "dt is the time since the previous step (ignored on the first after reset).");

    m.def(
        "make_controller",
        [](const std::string& kind, const VesselModel& model, ArrayLike k1, ArrayLike k2, ArrayLike s1,
           ArrayLike s2, ArrayLike gamma, ArrayLike rho1, ArrayLike rho2, ArrayLike kappa1, ArrayLike kappa2,
           ArrayLike l1, ArrayLike l2, const std::string& observer_d, const std::string& filter_d,
           const std::string& compensator_d, OptionalArrayLike magnitude, OptionalArrayLike rate,
           bool use_true_disturbance, bool saturation_aware, OptionalArrayLike beta_max,
           OptionalArrayLike beta_rate_max) {
            const ControllerKind k = controller_kind(kind);
            const ControllerParams p =
                controller_params(k1, k2, s1, s2, gamma, rho1, rho2, kappa1, kappa2, l1, l2, observer_d, filter_d,
                                  compensator_d, magnitude, rate, use_true_disturbance, saturation_aware, beta_max,
                                  beta_rate_max);
            return make_controller(k, model, p);
        },
        py::arg("kind"), py::arg("model"), py::kw_only(), py::arg("k1") = 0.05, py::arg("k2") = 120.0,
        py::arg("s1") = 1.0, py::arg("s2") = 1.0, py::arg("gamma") = 0.6, py::arg("rho1") = 10.0,
        py::arg("rho2") = 10.0, py::arg("kappa1") = 20.0, py::arg("kappa2") = 6.0, py::arg("l1") = 200.0,
        py::arg("l2") = 4000.0, py::arg("observer_discretization") = "implicit",
        py::arg("filter_discretization") = "implicit", py::arg("compensator_discretization") = "implicit",
        py::arg("magnitude_limit") = py::none(), py::arg("rate_limit") = py::none(),
        py::arg("use_true_disturbance") = false, py::arg("saturation_aware") = false,
        py::arg("beta_max") = py::none(), py::arg("beta_rate_max") = py::none(),
        "Checked factory: kind is 'traditional', 'singular', 'nonsingular' or 'paper_literal'.\n"
        "Gains are scalars or length-3 (per axis); defaults are the paper's, s1 = s2 = 1.\n"
        "saturation_aware: the limited command filter (beta_max, beta_rate_max) and the deficit\n"
        "tau - tau_demand in the compensator (nonsingular laws; SPEC §12).");
}
