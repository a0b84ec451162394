// Bindings of the noise options of the nonsingular law (docs/noise.md): the command-filter
// kind and its parameters, the linear zones, and the robust gain selection. make_controller
// passes its `options` dict through apply_noise_options; params_dict reports them back.
#include "noise.hpp"

#include <pybind11/stl.h>

#include <string>

#include "conversions.hpp"

namespace py = pybind11;
using namespace shipbs;
using namespace shipbs_py;

namespace {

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
        else if (key == "l1_initial") f.l1_initial = vec3(v, key, true);
        else if (key == "l2_initial") f.l2_initial = vec3(v, key, true);
        else if (key == "schedule_time") f.schedule_time = scalar(v, key);
        else if (key == "lipschitz") f.lipschitz = vec3(v, key, true);
        else if (key == "omega") f.omega = vec3(v, key, true);
        else if (key == "zeta") f.zeta = scalar(v, key);
        else if (key == "linear_zone1") p.linear_zone1 = vec3(v, key, true);
        else if (key == "linear_zone2") p.linear_zone2 = vec3(v, key, true);
        else if (key == "adaptive_zone_gain") p.adaptive_zone.gain = vec3(v, key, true);
        else if (key == "adaptive_zone_max_sigma") p.adaptive_zone.max_sigma = vec3(v, key, true);
        else if (key == "noise_time_constant") p.adaptive_zone.time_constant = scalar(v, key);
        else
            throw py::type_error("unknown filter option '" + key +
                                 "'; known: filter, derivative, l1_initial, l2_initial, schedule_time, lipschitz, "
                                 "omega, zeta, linear_zone1, linear_zone2, adaptive_zone_gain, adaptive_zone_max_sigma, "
                                 "noise_time_constant");
    }
}

void add_noise_options(py::dict& d, const ControllerParams& p) {
    const LevantDifferentiatorParams& f = p.filter;
    d["filter"] = kFilterNames[static_cast<int>(f.kind)];
    d["derivative"] = kDerivativeNames[static_cast<int>(f.derivative)];
    d["l1_initial"] = out(f.l1_initial);
    d["l2_initial"] = out(f.l2_initial);
    d["schedule_time"] = f.schedule_time;
    d["lipschitz"] = out(f.lipschitz);
    d["omega"] = out(f.omega);
    d["zeta"] = f.zeta;
    d["linear_zone1"] = out(p.linear_zone1);
    d["linear_zone2"] = out(p.linear_zone2);
    d["adaptive_zone_gain"] = out(p.adaptive_zone.gain);
    d["adaptive_zone_max_sigma"] = out(p.adaptive_zone.max_sigma);
    d["noise_time_constant"] = p.adaptive_zone.time_constant;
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
            return params_dict(robust_gains(in));
        },
        py::kw_only(), py::arg("sigma_position") = 1e-3, py::arg("sigma_heading") = 1e-3,
        py::arg("sigma_velocity") = 1e-3, py::arg("sigma_yaw_rate") = 1e-3, py::arg("h") = 1e-3,
        py::arg("alpha_ddot_bound") = RobustGainInputs{}.alpha_ddot_bound,
        py::arg("disturbance_rate_bound") = RobustGainInputs{}.disturbance_rate_bound,
        "The 'robust' parameters of the nonsingular law (C++ robust_gains, docs/noise.md), as\n"
        "Controller.params gives them. Raises ValueError naming a bad input.");
}
