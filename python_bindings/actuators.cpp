// Bindings of CyberShip II's actuators, the thrust allocator and the actuator loop
// (SPEC §12). Vectors in and out as NumPy arrays of shape (3,) or (5,); returned
// arrays are fresh read-only copies. Bad input raises ValueError naming the argument.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include "shipbs/shipbs.hpp"
#include "structs.hpp"

namespace py = pybind11;
using namespace shipbs;

namespace {

template <int N>
Eigen::Matrix<double, N, 1> vector_arg(const py::object& obj, const std::string& name, bool finite = true) {
    if (obj.is_none() || py::isinstance<py::str>(obj))
        throw py::type_error(name + " must be an array of " + std::to_string(N) + " numbers");
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
    if (!a) {
        PyErr_Clear();
        throw py::type_error(name + " must be an array of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> v;
    if (a.ndim() == 0) {
        v.setConstant(*a.data());
    } else if (a.ndim() == 1 && a.shape(0) == N) {
        for (int i = 0; i < N; ++i) v[i] = a.data()[i];
    } else {
        throw py::value_error(name + " must have shape (" + std::to_string(N) + ",) or be a scalar");
    }
    if (finite && !v.allFinite()) throw py::value_error(name + " must be finite");
    return v;
}

template <typename Derived>
py::array_t<double> array_out(const Eigen::MatrixBase<Derived>& m) {
    py::array_t<double> a = m.cols() == 1 ? py::array_t<double>(m.rows()) : py::array_t<double>({m.rows(), m.cols()});
    for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index j = 0; j < m.cols(); ++j) a.mutable_data()[i * m.cols() + j] = m(i, j);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

double period(double h) {
    if (!(std::isfinite(h) && h > 0.0))
        throw py::value_error("h must be > 0 and finite, got " + detail::format_value(h));
    return h;
}

// CyberShip2ActuatorParams from keyword changes of its defaults (its field list), checked.
CyberShip2ActuatorParams actuator_params(const py::object& params, const py::kwargs& kw) {
    return shipbs_py::params_or_default<CyberShip2ActuatorParams>(params, kw);
}

py::dict allocation_dict(const AllocationResult& r) { return shipbs_py::output_dict(r); }

template <class A, class = void>
struct has_pseudo_inverse : std::false_type {};
template <class A>
struct has_pseudo_inverse<A, std::void_t<decltype(std::declval<const A&>().pseudo_inverse(Vec3()))>> : std::true_type {
};
template <class A, class = void>
struct has_null_space : std::false_type {};
template <class A>
struct has_null_space<A, std::void_t<decltype(std::declval<const A&>().null_space())>> : std::true_type {};

// A registered allocator's Python class: built from B and the weights, allocate() into a
// dict; the pseudo-inverse and the null space where the class has them.
template <class A>
py::object bind_allocator(py::module_& m, const char* python_name, AllocatorKind kind) {
    const std::string doc = std::string("The registered allocator '") + to_string(kind) +
                            "' (actuation/allocators.hpp, docs/actuators.md): allocate(tau, lower, upper)\n"
                            "gives f within lower <= f <= upper; status Ok when B f = tau, else Unattainable.";
    py::class_<A> cls(m, python_name, doc.c_str());
    cls.def(py::init([](py::object B, py::object effort_weight, py::object error_weight, double tie_break) {
                AllocationParams p;
                const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(B);
                if (!a || a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 5) {
                    PyErr_Clear();
                    throw py::value_error("B must have shape (3, 5)");
                }
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 5; ++j) p.B(i, j) = a.data()[5 * i + j];
                p.effort_weight = vector_arg<5>(effort_weight, "effort_weight", false);
                p.error_weight = vector_arg<3>(error_weight, "error_weight", false);
                p.tie_break = tie_break;
                return A(p);
            }),
            py::arg("B"), py::arg("effort_weight") = 1.0, py::arg("error_weight") = 1.0,
            py::arg("tie_break") = AllocationParams{}.tie_break)
        .def_property_readonly("B", [](const A& t) { return array_out(t.params().B); })
        .def_property_readonly(
            "name", [kind](const A&) { return std::string(to_string(kind)); }, "Its name in ALLOCATORS.")
        .def(
            "allocate",
            [](const A& t, py::object tau, py::object lower, py::object upper) {
                AllocationResult r;
                t.allocate(vector_arg<3>(tau, "tau", false), vector_arg<5>(lower, "lower", false),
                           vector_arg<5>(upper, "upper", false), r);
                return allocation_dict(r);
            },
            py::arg("tau"), py::arg("lower"), py::arg("upper"),
            "f within lower <= f <= upper: dict f, tau (= B f), iterations, status, working_set.");
    if constexpr (has_pseudo_inverse<A>::value)
        cls.def(
            "pseudo_inverse",
            [](const A& t, py::object tau) { return array_out(t.pseudo_inverse(vector_arg<3>(tau, "tau"))); },
            py::arg("tau"), "f = W^-1 B' (B W^-1 B')^-1 tau (no limits).");
    if constexpr (has_null_space<A>::value)
        cls.def_property_readonly("null_space", [](const A& t) { return array_out(t.null_space()); });
    return std::move(cls);
}

}  // namespace

void bind_actuators(py::module_& m) {
    py::class_<CyberShip2Actuators>(m, "CyberShip2Actuators",
                                    "CyberShip II's propellers, rudders and tunnel thruster (SPEC §12).\n"
                                    "Commands u = [n1, n2, delta1, delta2, n3] (rev/s, rad); generalised forces\n"
                                    "f = [T1, T2, L1, L2, T3] (N) with tau = B f. Keyword arguments override the\n"
                                    "published / derived / chosen defaults (see .params and docs/actuators.md).")
        .def(py::init([](const py::object& params, const py::kwargs& kw) {
                 return CyberShip2Actuators(actuator_params(params, kw));
             }),
             py::arg("params") = py::none(),
             "params: a CyberShip2ActuatorParams (default: its C++ defaults), changed by keyword.")
        .def_property_readonly(
            "params", [](const CyberShip2Actuators& a) { return shipbs_py::state(a.params()); },
            "The actuator parameters as a dict {field: value} (CyberShip2ActuatorParams.FIELDS).")
        .def_property_readonly(
            "B", [](const CyberShip2Actuators& a) { return array_out(a.configuration()); },
            "(3, 5) configuration matrix: tau = B f.")
        .def_property_readonly("rudder_angle_effective_max", &CyberShip2Actuators::rudder_angle_effective_max)
        .def(
            "forces",
            [](const CyberShip2Actuators& a, py::object u, py::object nu) {
                return array_out(a.forces(vector_arg<5>(u, "u"), vector_arg<3>(nu, "nu")));
            },
            py::arg("u"), py::arg("nu"), "Generalised forces f of commands u at body velocity nu.")
        .def(
            "tau",
            [](const CyberShip2Actuators& a, py::object u, py::object nu) {
                return array_out(a.tau(vector_arg<5>(u, "u"), vector_arg<3>(nu, "nu")));
            },
            py::arg("u"), py::arg("nu"), "tau delivered by commands u at body velocity nu.")
        .def(
            "force_bounds",
            [](const CyberShip2Actuators& a, py::object u, py::object nu, double h) {
                const ForceBounds b = a.force_bounds(vector_arg<5>(u, "u"), vector_arg<3>(nu, "nu"), period(h));
                return py::make_tuple(array_out(b.lower), array_out(b.upper));
            },
            py::arg("u"), py::arg("nu"), py::arg("h"), "(lower, upper) of f reachable within h from commands u.")
        .def(
            "commands",
            [](const CyberShip2Actuators& a, py::object f, py::object nu, py::object u_prev, double h) {
                return array_out(a.commands(vector_arg<5>(f, "f"), vector_arg<3>(nu, "nu"),
                                            vector_arg<5>(u_prev, "u_prev"), period(h)));
            },
            py::arg("f"), py::arg("nu"), py::arg("u_prev"), py::arg("h"),
            "Commands producing f, limited to what is reachable from u_prev within h.");

    // One Python class per registered allocator (actuation/allocators.hpp), named as its class.
    // ALLOCATOR_CLASSES: {name: class}.
    py::dict allocator_classes;
#define SHIPBS_ALLOCATOR_BINDING(Kind, code, name, Class) \
    allocator_classes[name] = bind_allocator<Class>(m, #Class, AllocatorKind::Kind);
    SHIPBS_ALLOCATORS(SHIPBS_ALLOCATOR_BINDING)
#undef SHIPBS_ALLOCATOR_BINDING
    m.attr("ALLOCATOR_CLASSES") = allocator_classes;

    py::class_<ActuatorSystem>(m, "ActuatorSystem",
                               "The actuator loop: allocate tau within one period's reach, command the actuators,\n"
                               "deliver their tau. Pass to run_closed_loop(actuators=...) to drive the plant.")
        .def(py::init([](const py::object& params, const py::kwargs& kw) {
                 return ActuatorSystem(shipbs_py::params_or_default<ActuatorSystemParams>(params, kw));
             }),
             py::arg("params") = py::none(),
             "params: an ActuatorSystemParams (default: its C++ defaults), changed by keyword: effort_weight,\n"
             "error_weight and the actuator fields by name (tunnel_speed_max=...).")
        .def_property_readonly("actuators", [](const ActuatorSystem& s) { return s.actuators(); })
        .def_property_readonly("command", [](const ActuatorSystem& s) { return array_out(s.command()); })
        .def(
            "reset", [](ActuatorSystem& s) { s.reset(); }, "Commands back to zero.")
        .def(
            "step",
            [](ActuatorSystem& s, py::object tau, py::object nu, double h) {
                ActuatorSystemOutput o;
                s.step(vector_arg<3>(tau, "tau", false), vector_arg<3>(nu, "nu", false), period(h), o);
                py::dict d = allocation_dict(o.allocation);
                d["command"] = array_out(o.command);
                d["tau_delivered"] = array_out(o.tau);
                return d;
            },
            py::arg("tau"), py::arg("nu"), py::arg("h"),
            "One period: returns dict f, tau (allocated), command, tau_delivered, iterations, status.");
}
