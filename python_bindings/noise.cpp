// Bindings of the noise options of the nonsingular law (docs/noise.md): the command-filter
// kind and its parameters, the linear zones, and the robust gain selection. make_controller
// passes its `options` dict through apply_noise_options; params_dict reports them back.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "shipbs/shipbs.hpp"

namespace py = pybind11;
using namespace shipbs;

namespace {

Vec3 option_vec3(py::handle v, const std::string& name) {
    if (py::isinstance<py::str>(v) || py::isinstance<py::bool_>(v) || v.is_none())
        throw py::type_error(name + " must be a number or a length-3 array, got " +
                             std::string(py::str(py::type::of(v).attr("__name__"))));
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
    if (!a) {
        PyErr_Clear();
        throw py::type_error(name + " must be a number or a length-3 array");
    }
    if (a.ndim() == 0) return Vec3::Constant(*a.data());
    if (a.ndim() != 1 || a.shape(0) != 3) throw py::value_error(name + " must be a scalar or have shape (3,)");
    return Vec3(a.data()[0], a.data()[1], a.data()[2]);
}

double option_scalar(py::handle v, const std::string& name) {
    if (py::isinstance<py::str>(v) || py::isinstance<py::bool_>(v) || !py::isinstance<py::float_>(v) && !py::isinstance<py::int_>(v) &&
                                                                          !py::hasattr(v, "__float__"))
        throw py::type_error(name + " must be a number, got " + std::string(py::str(py::type::of(v).attr("__name__"))));
    return v.cast<double>();
}

const char* const kFilterNames[] = {"levant", "second_order", "filtering", "linear"};
const char* const kDerivativeNames[] = {"sliding", "integral"};

template <typename Enum, std::size_t N>
Enum named(py::handle v, const char* const (&names)[N], const std::string& what) {
    const std::string s = py::isinstance<py::str>(v) ? v.cast<std::string>() : std::string();
    for (std::size_t i = 0; i < N; ++i)
        if (s == names[i]) return static_cast<Enum>(i);
    std::string known;
    for (std::size_t i = 0; i < N; ++i) known += std::string(i ? ", '" : "'") + names[i] + "'";
    throw py::value_error(what + " must be one of " + known + ", got " + std::string(py::repr(v)));
}

}  // namespace

void apply_noise_options(ControllerParams& p, const py::dict& options) {
    LevantDifferentiatorParams& f = p.filter;
    for (const auto& item : options) {
        const std::string key = py::str(item.first);
        const py::handle v = item.second;
        if (key == "filter") f.kind = named<CommandFilterKind>(v, kFilterNames, "filter");
        else if (key == "derivative") f.derivative = named<DerivativeEstimate>(v, kDerivativeNames, "derivative");
        else if (key == "l1_initial") f.l1_initial = option_vec3(v, key);
        else if (key == "l2_initial") f.l2_initial = option_vec3(v, key);
        else if (key == "schedule_time") f.schedule_time = option_scalar(v, key);
        else if (key == "lipschitz") f.lipschitz = option_vec3(v, key);
        else if (key == "omega") f.omega = option_vec3(v, key);
        else if (key == "zeta") f.zeta = option_scalar(v, key);
        else if (key == "linear_zone1") p.linear_zone1 = option_vec3(v, key);
        else if (key == "linear_zone2") p.linear_zone2 = option_vec3(v, key);
        else
            throw py::type_error("unknown filter option '" + key +
                                 "'; known: filter, derivative, l1_initial, l2_initial, schedule_time, lipschitz, "
                                 "omega, zeta, linear_zone1, linear_zone2");
    }
}

static py::array_t<double> out3(const Vec3& v) {
    py::array_t<double> a(3);
    for (int i = 0; i < 3; ++i) a.mutable_data()[i] = v[i];
    return a;
}

void add_noise_options(py::dict& d, const ControllerParams& p) {
    const LevantDifferentiatorParams& f = p.filter;
    d["filter"] = kFilterNames[static_cast<int>(f.kind)];
    d["derivative"] = kDerivativeNames[static_cast<int>(f.derivative)];
    d["l1_initial"] = out3(f.l1_initial);
    d["l2_initial"] = out3(f.l2_initial);
    d["schedule_time"] = f.schedule_time;
    d["lipschitz"] = out3(f.lipschitz);
    d["omega"] = out3(f.omega);
    d["zeta"] = f.zeta;
    d["linear_zone1"] = out3(p.linear_zone1);
    d["linear_zone2"] = out3(p.linear_zone2);
}

void bind_noise(py::module_& m) {
    m.def(
        "robust_gains",
        [](double sigma_position, double sigma_heading, double sigma_velocity, double sigma_yaw_rate, double h,
           double alpha_ddot_bound, double disturbance_rate_bound) {
            RobustGainInputs in;
            in.noise = {sigma_position, sigma_heading, sigma_velocity, sigma_yaw_rate};
            in.h = h;
            in.alpha_ddot_bound = alpha_ddot_bound;
            in.disturbance_rate_bound = disturbance_rate_bound;
            const ControllerParams p = robust_gains(in);
            py::dict d;
            d["k1"] = out3(p.k1);
            d["k2"] = out3(p.k2);
            d["s1"] = out3(p.s1);
            d["s2"] = out3(p.s2);
            d["gamma"] = p.gamma;
            d["rho1"] = out3(p.rho1);
            d["rho2"] = out3(p.rho2);
            d["kappa1"] = out3(p.observer.kappa1);
            d["kappa2"] = out3(p.observer.kappa2);
            d["l1"] = out3(p.filter.l1);
            d["l2"] = out3(p.filter.l2);
            add_noise_options(d, p);
            return d;
        },
        py::kw_only(), py::arg("sigma_position") = 1e-3, py::arg("sigma_heading") = 1e-3,
        py::arg("sigma_velocity") = 1e-3, py::arg("sigma_yaw_rate") = 1e-3, py::arg("h") = 1e-3,
        py::arg("alpha_ddot_bound") = RobustGainInputs{}.alpha_ddot_bound,
        py::arg("disturbance_rate_bound") = RobustGainInputs{}.disturbance_rate_bound,
        "The 'robust' gains of the nonsingular law (C++ robust_gains, docs/noise.md) as a dict of\n"
        "make_controller keywords. Raises ValueError naming a bad input.");
}
