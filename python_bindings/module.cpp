// shipbs._core: the pybind11 bindings of the C++ core. NumPy in and out: every
// vector argument accepts a float (where a per-axis gain is meant) or anything of
// shape (3,); every returned array is a fresh, read-only copy, so that writing into
// it raises instead of silently changing nothing. Bad input raises ValueError or
// TypeError naming the parameter; InvalidParameter from the core maps to ValueError.
#include <pybind11/pybind11.h>
#include <pybind11/native_enum.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "shipbs/shipbs.hpp"

namespace py = pybind11;
using namespace shipbs;

// A parameter that takes anything NumPy converts (a float, a sequence, an array): the
// conversion and its error messages are ours (vec3, mat3, ...). Typed for the stubs.
namespace shipbs_py {
inline int accept_any(PyObject*) { return 1; }
class ArrayLike : public py::object {
public:
    PYBIND11_OBJECT_DEFAULT(ArrayLike, py::object, accept_any)
};
// The same, for parameters whose default is None.
class OptionalArrayLike : public py::object {
public:
    PYBIND11_OBJECT_DEFAULT(OptionalArrayLike, py::object, accept_any)
};
}  // namespace shipbs_py
namespace pybind11::detail {
template <>
struct handle_type_name<shipbs_py::ArrayLike> {
    static constexpr auto name = const_name("numpy.typing.ArrayLike");
};
template <>
struct handle_type_name<shipbs_py::OptionalArrayLike> {
    static constexpr auto name = const_name("numpy.typing.ArrayLike | None");
};
}  // namespace pybind11::detail
using shipbs_py::ArrayLike;
using shipbs_py::OptionalArrayLike;

void bind_actuators(py::module_& m);  // actuators.cpp

namespace {

// ---- conversions --------------------------------------------------------------------

std::string shape_text(const py::array& a) {
    std::ostringstream os;
    os << "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) os << a.shape(i) << (a.ndim() == 1 || i + 1 < a.ndim() ? "," : "");
    os << ")";
    return os.str();
}

py::array_t<double> as_double_array(py::handle obj, const std::string& name) {
    if (obj.is_none() || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj))
        throw py::type_error(name + " must be a number or an array of numbers, got " +
                             std::string(py::str(py::type::of(obj).attr("__name__"))));
    // bool and complex would convert silently (True -> 1.0, the imaginary part dropped).
    const py::array raw = py::array::ensure(obj);
    if (raw && (raw.dtype().kind() == 'b' || raw.dtype().kind() == 'c'))
        throw py::type_error(name + " must be real numbers, got " +
                             (raw.dtype().kind() == 'b' ? "bool" : "complex") + " (dtype " +
                             std::string(py::str(raw.dtype())) + ")");
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
    if (!a) {
        PyErr_Clear();
        throw py::type_error(name + " must be a number or an array of numbers, got " +
                             std::string(py::str(py::type::of(obj).attr("__name__"))));
    }
    return a;
}

// A length-3 vector; a scalar is broadcast when `scalar_ok` (per-axis gains).
Vec3 vec3(py::handle obj, const std::string& name, bool scalar_ok = false) {
    const auto a = as_double_array(obj, name);
    if (a.ndim() == 0 && scalar_ok) return Vec3::Constant(*a.data());
    if (a.ndim() != 1 || a.shape(0) != 3)
        throw py::value_error(name + " must have shape (3,)" + (scalar_ok ? std::string(" or be a scalar") : "") +
                              ", got shape " + shape_text(a));
    return Vec3(a.data()[0], a.data()[1], a.data()[2]);
}

Mat3 mat3(py::handle obj, const std::string& name) {
    const auto a = as_double_array(obj, name);
    if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
        throw py::value_error(name + " must have shape (3, 3), got shape " + shape_text(a));
    Mat3 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m(i, j) = a.data()[3 * i + j];
    return m;
}

double scalar(py::handle obj, const std::string& name) {
    const auto a = as_double_array(obj, name);
    if (a.ndim() != 0) throw py::value_error(name + " must be a scalar, got shape " + shape_text(a));
    return *a.data();
}

// An (N, 3) array of samples.
py::array_t<double> rows3(py::handle obj, const std::string& name) {
    auto a = as_double_array(obj, name);
    if (a.ndim() != 2 || a.shape(1) != 3 || a.shape(0) < 1)
        throw py::value_error(name + " must have shape (N, 3) with N >= 1, got shape " + shape_text(a));
    return a;
}

py::array_t<double> readonly(py::array_t<double> a) {
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

py::array_t<double> out(const Vec3& v) {
    py::array_t<double> a(3);
    for (int i = 0; i < 3; ++i) a.mutable_data()[i] = v[i];
    return readonly(a);
}

py::array_t<double> out(const Mat3& m) {
    py::array_t<double> a({3, 3});
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a.mutable_data()[3 * i + j] = m(i, j);
    return readonly(a);
}

Discretization discretization(const std::string& s, const std::string& name) {
    if (s == "implicit") return Discretization::Implicit;
    if (s == "explicit") return Discretization::Explicit;
    throw py::value_error(name + " must be 'implicit' or 'explicit', got '" + s + "'");
}

const char* to_text(Discretization d) { return d == Discretization::Implicit ? "implicit" : "explicit"; }

Integrator integrator(const std::string& s) {
    if (s == "rk4") return Integrator::RK4;
    if (s == "euler") return Integrator::Euler;
    throw py::value_error("integrator must be 'rk4' or 'euler', got '" + s + "'");
}

ControllerKind controller_kind(const std::string& s) {
    for (ControllerKind k : {ControllerKind::Traditional, ControllerKind::Singular, ControllerKind::Nonsingular,
                             ControllerKind::NonsingularPaperLiteral})
        if (s == to_string(k)) return k;
    throw py::value_error("controller must be one of 'traditional', 'singular', 'nonsingular', 'paper_literal', got '" +
                          s + "'");
}

// ---- vessel model ---------------------------------------------------------------------

const char* const kDampingNames[5] = {"d11", "d22", "d23", "d32", "d33"};
const char* const kDampingTerms = "[c0, abs_u, u2, abs_v, abs_r]";

DampingEntry& entry(DampingCoefficients& d, int i) {
    DampingEntry* e[5] = {&d.d11, &d.d22, &d.d23, &d.d32, &d.d33};
    return *e[i];
}

DampingEntry damping_entry(py::handle obj, const std::string& name) {
    const auto a = as_double_array(obj, name);
    if (a.ndim() != 1 || a.shape(0) != 5)
        throw py::value_error(name + " must have shape (5,) " + kDampingTerms + ", got shape " + shape_text(a));
    const double* p = a.data();
    return DampingEntry{p[0], p[1], p[2], p[3], p[4]};
}

// damping: a dict {"d11": [c0, abs_u, u2, abs_v, abs_r], ...} (missing entries are 0)
// or an array of shape (5, 5) whose rows are d11, d22, d23, d32, d33.
DampingCoefficients damping(py::handle obj) {
    DampingCoefficients d;
    if (py::isinstance<py::dict>(obj)) {
        for (auto item : py::reinterpret_borrow<py::dict>(obj)) {
            const std::string key = py::str(item.first);
            int i = 0;
            while (i < 5 && key != kDampingNames[i]) ++i;
            if (i == 5) throw py::value_error("damping has unknown entry '" + key + "'; expected d11, d22, d23, d32, d33");
            entry(d, i) = damping_entry(item.second, "damping['" + key + "']");
        }
        return d;
    }
    const auto a = as_double_array(obj, "damping");
    if (a.ndim() != 2 || a.shape(0) != 5 || a.shape(1) != 5)
        throw py::value_error("damping must be a dict or have shape (5, 5), got shape " + shape_text(a));
    for (int i = 0; i < 5; ++i) {
        const double* p = a.data() + 5 * i;
        entry(d, i) = DampingEntry{p[0], p[1], p[2], p[3], p[4]};
    }
    return d;
}

py::array_t<double> damping_array(const DampingCoefficients& d0) {
    DampingCoefficients d = d0;
    py::array_t<double> a({5, 5});
    for (int i = 0; i < 5; ++i) {
        const DampingEntry& e = entry(d, i);
        const double v[5] = {e.c0, e.abs_u, e.u2, e.abs_v, e.abs_r};
        for (int j = 0; j < 5; ++j) a.mutable_data()[5 * i + j] = v[j];
    }
    return readonly(a);
}

VesselModel make_vessel(ArrayLike M, py::object d) {
    VesselParams p;
    p.M = mat3(M, "M");
    p.damping = damping(d);
    return VesselModel(p);
}

// ---- controllers ------------------------------------------------------------------------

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

void require_positive_h(double h, const char* name = "h") {
    if (!(std::isfinite(h) && h > 0.0))
        throw py::value_error(std::string(name) + " must be > 0 and finite, got " + detail::format_value(h));
}

void require_finite(const Vec3& v, const std::string& name) {
    if (!v.allFinite())
        throw py::value_error(name + " must be finite, got [" + detail::format_value(v[0]) + ", " +
                              detail::format_value(v[1]) + ", " + detail::format_value(v[2]) + "]");
}

// ---- simulation -------------------------------------------------------------------------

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

// The component constructors default to the paper's vessel.
VesselModel model_or_default(const std::optional<VesselModel>& m) { return m ? *m : VesselModel(cybership2()); }

py::tuple state_out(const VesselState& x) { return py::make_tuple(out(x.eta), out(x.nu)); }

}  // namespace

PYBIND11_MODULE(_core, m) {
    m.doc() = "shipbs C++ core: vessel model, FTDO, Levant filter, compensator, controllers, simulator.";

    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InvalidParameter& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });

    // A real enum.IntEnum, so that it compares with the int32 status arrays of a run.
    py::native_enum<Status>(m, "Status", "enum.IntEnum",
                            "Outcome of a real-time step: 0 ok, > 0 warning, < 0 error.")
        .value("Ok", Status::Ok)
        .value("Saturated", Status::Saturated)
        .value("NonFiniteInput", Status::NonFiniteInput)
        .value("NonFiniteOutput", Status::NonFiniteOutput)
        .value("InvalidTimeStep", Status::InvalidTimeStep)
        .value("Unattainable", Status::Unattainable)
        .value("AllocationNotConverged", Status::AllocationNotConverged)
        .value("InvalidActuatorBounds", Status::InvalidActuatorBounds)
        .finalize();
    m.def("status_message", [](int s) { return std::string(status_message(static_cast<Status>(s))); },
          py::arg("status"), "Human-readable text of a status code.");

    m.def("ssa", [](double a) { return ssa(a); }, py::arg("angle"), "Smallest signed angle, wrapped to [-pi, pi).");
    m.def("rotation", [](double psi) { return out(rotation(psi)); }, py::arg("psi"), "R(psi) of (1), body -> earth.");

    // -- vessel model
    py::class_<VesselModel>(m, "VesselModel", "The 3-DOF surface-vessel model (1), SPEC §2.")
        .def(py::init(&make_vessel), py::arg("M"), py::arg("damping") = py::dict(),
             "M: (3, 3) symmetric positive definite inertia (rigid body + added mass).\n"
             "damping: dict {'d11': [c0, abs_u, u2, abs_v, abs_r], 'd22', 'd23', 'd32', 'd33'}\n"
             "(missing entries are zero) or a (5, 5) array with those rows.")
        .def_property_readonly("M", [](const VesselModel& v) { return out(v.M()); }, "Inertia matrix M.")
        .def_property_readonly("M_inv", [](const VesselModel& v) { return out(v.M_inv()); }, "M^-1.")
        .def_property_readonly("damping", [](const VesselModel& v) { return damping_array(v.params().damping); },
                               "(5, 5): rows d11, d22, d23, d32, d33; columns c0, |u|, u^2, |v|, |r|.")
        .def("C", [](const VesselModel& v, ArrayLike nu) { return out(v.C(vec3(nu, "nu"))); }, py::arg("nu"),
             "Coriolis-centripetal matrix C(nu), skew-symmetric.")
        .def("D", [](const VesselModel& v, ArrayLike nu) { return out(v.D(vec3(nu, "nu"))); }, py::arg("nu"),
             "Damping matrix D(nu).")
        .def("coriolis_damping_force",
             [](const VesselModel& v, ArrayLike nu) { return out(v.coriolis_damping_force(vec3(nu, "nu"))); },
             py::arg("nu"), "(C(nu) + D(nu)) nu.")
        .def(
            "dynamics",
            [](const VesselModel& v, ArrayLike eta, ArrayLike nu, ArrayLike tau, OptionalArrayLike d) {
                const StateDerivative s = v.dynamics(vec3(eta, "eta"), vec3(nu, "nu"), vec3(tau, "tau"),
                                                     d.is_none() ? Vec3::Zero() : vec3(d, "d"));
                return py::make_tuple(out(s.eta_dot), out(s.nu_dot));
            },
            py::arg("eta"), py::arg("nu"), py::arg("tau"), py::arg("d") = py::none(),
            "(1): returns (eta_dot, nu_dot) = (R(psi) nu, M^-1 (tau + d - C nu - D nu)).")
        .def(py::pickle(
            [](const VesselModel& v) { return py::make_tuple(out(v.M()), damping_array(v.params().damping)); },
            [](py::tuple t) { return make_vessel(ArrayLike(t[0]), py::object(t[1])); }))
        .def("__repr__", [](const VesselModel& v) {
            std::ostringstream os;
            os << "VesselModel(M diag = [" << v.M()(0, 0) << ", " << v.M()(1, 1) << ", " << v.M()(2, 2)
               << "], m23 = " << v.M()(1, 2) << ")";
            return os.str();
        });
    m.def("cybership2", []() { return VesselModel(cybership2()); }, "The paper's CyberShip II (m23 = 1.0115).");
    m.def("cybership2_skjetne2004", []() { return VesselModel(cybership2_skjetne2004()); },
          "CyberShip II with m23 = m xg = 1.0948 (Skjetne et al. 2004).");

    // -- references and disturbances
    py::class_<Reference>(m, "Reference", "A desired trajectory: eta_d, eta_d', eta_d'' at time t.")
        .def(
            "at",
            [](const Reference& r, double t) {
                const ReferenceSample s = r.at(t);
                return py::make_tuple(out(s.eta), out(s.eta_dot), out(s.eta_ddot));
            },
            py::arg("t"), "(eta_d, eta_d_dot, eta_d_ddot) at time t.");
    py::class_<PaperReference, Reference>(m, "PaperReference", "(49) with analytic derivatives.")
        .def(py::init<double, double, double>(), py::arg("amplitude_x") = 4.0, py::arg("amplitude_y") = 2.5,
             py::arg("omega") = 0.02);
    py::class_<SampledReference, Reference>(m, "SampledReference",
                                            "Uniform-grid samples t0 + i dt, linearly interpolated, held beyond the ends.")
        .def(py::init([](double t0, double dt, ArrayLike eta, ArrayLike eta_dot, ArrayLike eta_ddot) {
                 const auto a = rows3(eta, "eta"), b = rows3(eta_dot, "eta_dot"), c = rows3(eta_ddot, "eta_ddot");
                 if (b.shape(0) != a.shape(0) || c.shape(0) != a.shape(0))
                     throw py::value_error("eta, eta_dot and eta_ddot must have the same number of rows");
                 std::vector<ReferenceSample> s(static_cast<std::size_t>(a.shape(0)));
                 for (std::size_t i = 0; i < s.size(); ++i) {
                     s[i].eta = Eigen::Map<const Vec3>(a.data() + 3 * i);
                     s[i].eta_dot = Eigen::Map<const Vec3>(b.data() + 3 * i);
                     s[i].eta_ddot = Eigen::Map<const Vec3>(c.data() + 3 * i);
                 }
                 return std::make_unique<SampledReference>(t0, dt, std::move(s));
             }),
             py::arg("t0"), py::arg("dt"), py::arg("eta"), py::arg("eta_dot"), py::arg("eta_ddot"));

    py::class_<Disturbance>(m, "Disturbance", "A lumped body-frame disturbance d(t).")
        .def("at", [](const Disturbance& d, double t) { return out(d.at(t)); }, py::arg("t"), "d at time t.")
        .def(
            "sample",
            [](const Disturbance& d, ArrayLike t) {
                auto ta = as_double_array(t, "t");
                if (ta.ndim() != 1) throw py::value_error("t must be one-dimensional, got shape " + shape_text(ta));
                py::array_t<double> a({ta.shape(0), py::ssize_t(3)});
                for (py::ssize_t i = 0; i < ta.shape(0); ++i) {
                    const Vec3 v = d.at(ta.data()[i]);
                    for (int j = 0; j < 3; ++j) a.mutable_data()[3 * i + j] = v[j];
                }
                return a;
            },
            py::arg("t"), "d at each time of a 1-D array: shape (N, 3).");
    py::class_<PaperDisturbance, Disturbance>(m, "PaperDisturbance", "(50) times scale (0.1: the literature form).")
        .def(py::init<double>(), py::arg("scale") = 1.0);
    py::class_<ConstantDisturbance, Disturbance>(m, "ConstantDisturbance")
        .def(py::init([](ArrayLike d) { return std::make_unique<ConstantDisturbance>(vec3(d, "d", true)); }),
             py::arg("d"));
    py::class_<SinusoidalDisturbance, Disturbance>(m, "SinusoidalDisturbance",
                                                   "offset + amplitude sin(omega t + phase), per axis.")
        .def(py::init([](ArrayLike o, ArrayLike a, ArrayLike w, ArrayLike p) {
                 return std::make_unique<SinusoidalDisturbance>(vec3(o, "offset", true), vec3(a, "amplitude", true),
                                                                vec3(w, "omega", true), vec3(p, "phase", true));
             }),
             py::arg("offset"), py::arg("amplitude"), py::arg("omega"), py::arg("phase") = 0.0);
    py::class_<SampledDisturbance, Disturbance>(m, "SampledDisturbance",
                                                "Uniform-grid samples t0 + i dt, linearly interpolated, held beyond the ends.")
        .def(py::init([](double t0, double dt, ArrayLike d) {
                 const auto a = rows3(d, "d");
                 std::vector<Vec3> s(static_cast<std::size_t>(a.shape(0)));
                 for (std::size_t i = 0; i < s.size(); ++i) s[i] = Eigen::Map<const Vec3>(a.data() + 3 * i);
                 return std::make_unique<SampledDisturbance>(t0, dt, std::move(s));
             }),
             py::arg("t0"), py::arg("dt"), py::arg("d"));

    // -- components
    py::class_<FiniteTimeDisturbanceObserver>(m, "FiniteTimeDisturbanceObserver",
                                              "FTDO (9)-(11), (S-1): a super-twisting observer on the momentum.")
        .def(py::init([](const std::optional<VesselModel>& model, ArrayLike kappa1, ArrayLike kappa2, const std::string& disc) {
                 DisturbanceObserverParams p;
                 p.kappa1 = vec3(kappa1, "kappa1", true);
                 p.kappa2 = vec3(kappa2, "kappa2", true);
                 p.discretization = discretization(disc, "discretization");
                 return std::make_unique<FiniteTimeDisturbanceObserver>(model_or_default(model), p);
             }),
             py::arg("model") = py::none(), py::arg("kappa1") = 20.0, py::arg("kappa2") = 6.0,
             py::arg("discretization") = "implicit")
        .def(
            "reset",
            [](FiniteTimeDisturbanceObserver& o, ArrayLike nu0, OptionalArrayLike d_hat0) {
                const Vec3 n = vec3(nu0, "nu0"), d = d_hat0.is_none() ? Vec3::Zero() : vec3(d_hat0, "d_hat0");
                require_finite(n, "nu0");  // a non-finite initial state would never recover
                require_finite(d, "d_hat0");
                o.reset(n, d);
            },
            py::arg("nu0"), py::arg("d_hat0") = py::none(), "p(0) = M nu0, d_hat(0) = d_hat0 (default 0).")
        .def(
            "step",
            [](FiniteTimeDisturbanceObserver& o, ArrayLike nu, ArrayLike tau, double h) {
                require_positive_h(h);
                const Vec3 n = vec3(nu, "nu"), t = vec3(tau, "tau_applied");
                require_finite(n, "nu");
                require_finite(t, "tau_applied");
                return out(o.step(n, t, h));
            },
            py::arg("nu"), py::arg("tau_applied"), py::arg("h"),
            "Advance over a period h with tau_applied held, to the new measurement nu; returns d_hat.")
        .def_property_readonly("d_hat", [](const FiniteTimeDisturbanceObserver& o) { return out(o.d_hat()); })
        .def_property_readonly("momentum_estimate",
                               [](const FiniteTimeDisturbanceObserver& o) { return out(o.momentum_estimate()); })
        .def_property_readonly("momentum_error",
                               [](const FiniteTimeDisturbanceObserver& o) { return out(o.momentum_error()); });

    py::class_<LevantDifferentiator>(m, "LevantDifferentiator", "Finite-time command filter (27), (S-2).")
        .def(py::init([](ArrayLike l1, ArrayLike l2, const std::string& disc) {
                 LevantDifferentiatorParams p;
                 p.l1 = vec3(l1, "l1", true);
                 p.l2 = vec3(l2, "l2", true);
                 p.discretization = discretization(disc, "discretization");
                 check(p).throw_if_invalid();
                 return std::make_unique<LevantDifferentiator>(p);
             }),
             py::arg("l1") = 200.0, py::arg("l2") = 4000.0, py::arg("discretization") = "implicit")
        .def(
            "reset",
            [](LevantDifferentiator& f, ArrayLike a) {
                const Vec3 a0 = vec3(a, "alpha0");
                require_finite(a0, "alpha0");
                f.reset(a0);
            },
            py::arg("alpha0"),
             "beta(0) = alpha0, w(0) = 0.")
        .def(
            "step",
            [](LevantDifferentiator& f, ArrayLike alpha, double h) {
                require_positive_h(h);
                const Vec3 a = vec3(alpha, "alpha");
                require_finite(a, "alpha");
                const FilterOutput o = f.step(a, h);
                return py::make_tuple(out(o.beta), out(o.beta_dot));
            },
            py::arg("alpha"), py::arg("h"), "One sample; returns (beta, beta_dot).")
        .def_property_readonly("beta", [](const LevantDifferentiator& f) { return out(f.beta()); })
        .def_property_readonly("w", [](const LevantDifferentiator& f) { return out(f.w()); });

    py::class_<FilterErrorCompensator>(m, "FilterErrorCompensator", "Filter-error compensation (S-3), (S-4).")
        .def(py::init([](const std::optional<VesselModel>& model, ArrayLike k1, ArrayLike k2, ArrayLike rho1, ArrayLike rho2,
                         const std::string& disc) {
                 FilterCompensatorParams p;
                 p.k1 = vec3(k1, "k1", true);
                 p.k2 = vec3(k2, "k2", true);
                 p.rho1 = vec3(rho1, "rho1", true);
                 p.rho2 = vec3(rho2, "rho2", true);
                 p.discretization = discretization(disc, "discretization");
                 check(p).throw_if_invalid();
                 return std::make_unique<FilterErrorCompensator>(model_or_default(model), p);
             }),
             py::arg("model") = py::none(), py::arg("k1") = 0.05, py::arg("k2") = 120.0, py::arg("rho1") = 10.0,
             py::arg("rho2") = 10.0, py::arg("discretization") = "implicit")
        .def("reset", &FilterErrorCompensator::reset, "xi(0) = 0.")
        .def(
            "step",
            [](FilterErrorCompensator& c, double psi, ArrayLike filter_error, double h) {
                require_positive_h(h);
                const Vec3 e = vec3(filter_error, "filter_error");
                require_finite(e, "filter_error");
                if (!std::isfinite(psi)) throw py::value_error("psi must be finite, got " + detail::format_value(psi));
                c.step(rotation(psi), e, h);
                return py::make_tuple(out(c.xi1()), out(c.xi2()));
            },
            py::arg("psi"), py::arg("filter_error"), py::arg("h"),
            "Advance xi over h with R = R(psi) and filter_error = beta - alpha; returns (xi1, xi2).")
        .def_property_readonly("xi1", [](const FilterErrorCompensator& c) { return out(c.xi1()); })
        .def_property_readonly("xi2", [](const FilterErrorCompensator& c) { return out(c.xi2()); });

    py::class_<L1QuadraticSolver3>(m, "L1QuadraticSolver3",
                                   "Exact minimizer of 1/2 x'Ax - c'x + sum lambda_i |x_i| (A SPD, 3 variables).")
        .def(py::init([](ArrayLike A) {
                 const Mat3 a = mat3(A, "A");
                 if (!a.allFinite() || (a - a.transpose()).cwiseAbs().maxCoeff() > 1e-12 * a.cwiseAbs().maxCoeff() ||
                     a.llt().info() != Eigen::Success)
                     throw py::value_error("A must be symmetric positive definite and finite");
                 auto s = std::make_unique<L1QuadraticSolver3>();
                 s->set_matrix(a);
                 return s;
             }),
             py::arg("A"))
        .def_property_readonly("A", [](const L1QuadraticSolver3& s) { return out(s.matrix()); })
        .def(
            "solve",
            [](const L1QuadraticSolver3& s, ArrayLike c, ArrayLike lam) {
                const Vec3 l = vec3(lam, "lam", true);
                if (!(l.array() >= 0.0).all() || !l.allFinite())
                    throw py::value_error("lam must be >= 0 and finite");
                const Vec3 cv = vec3(c, "c");
                require_finite(cv, "c");
                return out(s.solve(cv, l));
            },
            py::arg("c"), py::arg("lam"))
        .def(
            "optimality_residual",
            [](const L1QuadraticSolver3& s, ArrayLike x, ArrayLike c, ArrayLike lam) {
                return s.optimality_residual(vec3(x, "x"), vec3(c, "c"), vec3(lam, "lam", true));
            },
            py::arg("x"), py::arg("c"), py::arg("lam"))
        .def(
            "cost",
            [](const L1QuadraticSolver3& s, ArrayLike x, ArrayLike c, ArrayLike lam) {
                return s.cost(vec3(x, "x"), vec3(c, "c"), vec3(lam, "lam", true));
            },
            py::arg("x"), py::arg("c"), py::arg("lam"));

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
               ArrayLike eta_d_ddot, double dt, OptionalArrayLike d_true) {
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
            return state_out(integrate(integrator(method), model, dist, t, x, u, h, substeps));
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

    bind_actuators(m);

    m.attr("__version__") = "0.1.0";
}
