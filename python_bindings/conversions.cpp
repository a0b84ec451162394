#include "conversions.hpp"

#include <cstdint>
#include <sstream>
#include <vector>

namespace shipbs_py {
using namespace shipbs;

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
    if (raw && raw.dtype().kind() == 'b' && raw.ndim() == 0) throw py::type_error(name + " must be a number, got bool");
    if (raw && (raw.dtype().kind() == 'b' || raw.dtype().kind() == 'c'))
        throw py::type_error(name + " must be real numbers, got " + (raw.dtype().kind() == 'b' ? "bool" : "complex") +
                             " (dtype " + std::string(py::str(raw.dtype())) + ")");
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
    if (!a) {
        PyErr_Clear();
        throw py::type_error(name + " must be a number or an array of numbers, got " +
                             std::string(py::str(py::type::of(obj).attr("__name__"))));
    }
    return a;
}

Vec3 vec3(py::handle obj, const std::string& name, bool scalar_ok) {
    const auto a = as_double_array(obj, name);
    if (a.ndim() == 0 && scalar_ok) return Vec3::Constant(*a.data());
    if (a.ndim() != 1 || a.shape(0) != 3)
        throw py::value_error(name + " must have shape (3,)" + (scalar_ok ? std::string(" or be a scalar") : "") +
                              ", got shape " + shape_text(a));
    return Vec3(a.data()[0], a.data()[1], a.data()[2]);
}

Vec5 vec5(py::handle obj, const std::string& name) {
    const auto a = as_double_array(obj, name);
    if (a.ndim() == 0) return Vec5::Constant(*a.data());
    if (a.ndim() != 1 || a.shape(0) != 5)
        throw py::value_error(name + " must have shape (5,) or be a scalar, got shape " + shape_text(a));
    Vec5 v;
    for (int i = 0; i < 5; ++i) v[i] = a.data()[i];
    return v;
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

std::string text(py::handle obj, const std::string& name, const char* what) {
    if (!py::isinstance<py::str>(obj))
        throw py::type_error(name + " must be a str (" + what + "), got " +
                             std::string(py::str(py::type::of(obj).attr("__name__"))));
    return obj.cast<std::string>();
}

double scalar(py::handle obj, const std::string& name) {
    const auto a = as_double_array(obj, name);
    if (a.ndim() != 0) throw py::value_error(name + " must be a scalar, got shape " + shape_text(a));
    return *a.data();
}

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

py::array_t<double> out(const Vec5& v) {
    py::array_t<double> a(5);
    for (int i = 0; i < 5; ++i) a.mutable_data()[i] = v[i];
    return readonly(a);
}

py::array_t<double> out(const Mat3& m) {
    py::array_t<double> a({3, 3});
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a.mutable_data()[3 * i + j] = m(i, j);
    return readonly(a);
}

// The Python names of the core's option enums: one table each, for parsing, printing and
// the module's DISCRETIZATIONS / INTEGRATORS.
const std::vector<std::pair<const char*, Discretization>>& discretization_names() {
    static const std::vector<std::pair<const char*, Discretization>> names{{"implicit", Discretization::Implicit},
                                                                           {"explicit", Discretization::Explicit}};
    return names;
}

const std::vector<std::pair<const char*, Integrator>>& integrator_names() {
    static const std::vector<std::pair<const char*, Integrator>> names{{"rk4", Integrator::RK4},
                                                                       {"euler", Integrator::Euler}};
    return names;
}

const std::vector<std::pair<const char*, NoiseGenerator>>& noise_generator_names() {
    static const std::vector<std::pair<const char*, NoiseGenerator>> names{{"standard", NoiseGenerator::Standard},
                                                                           {"ziggurat", NoiseGenerator::Ziggurat}};
    return names;
}

template <class E>
static E parse(const std::vector<std::pair<const char*, E>>& names, const std::string& s, const std::string& name) {
    std::string known;
    for (const auto& [text, value] : names) {
        if (s == text) return value;
        known += std::string(known.empty() ? "'" : " or '") + text + "'";
    }
    throw py::value_error(name + " must be " + known + ", got '" + s + "'");
}

template <class E>
static const char* text_of(const std::vector<std::pair<const char*, E>>& names, E e) {
    for (const auto& [text, value] : names)
        if (value == e) return text;
    return "unknown";
}

Discretization discretization(const std::string& s, const std::string& name) {
    return parse(discretization_names(), s, name);
}
const char* to_text(Discretization d) { return text_of(discretization_names(), d); }
Integrator integrator(const std::string& s, const std::string& name) { return parse(integrator_names(), s, name); }
const char* to_text(Integrator i) { return text_of(integrator_names(), i); }
NoiseGenerator noise_generator(const std::string& s, const std::string& name) {
    return parse(noise_generator_names(), s, name);
}
const char* to_text(NoiseGenerator g) { return text_of(noise_generator_names(), g); }

const std::vector<std::pair<const char*, CommandFilterKind>>& filter_kind_names() {
    static const std::vector<std::pair<const char*, CommandFilterKind>> names{
        {"levant", CommandFilterKind::Levant},
        {"second_order", CommandFilterKind::SecondOrder},
        {"filtering", CommandFilterKind::Filtering},
        {"linear", CommandFilterKind::Linear}};
    return names;
}
const std::vector<std::pair<const char*, DerivativeEstimate>>& derivative_names() {
    static const std::vector<std::pair<const char*, DerivativeEstimate>> names{
        {"sliding", DerivativeEstimate::Sliding}, {"integral", DerivativeEstimate::Integral}};
    return names;
}
const char* to_text(CommandFilterKind k) { return text_of(filter_kind_names(), k); }
const char* to_text(DerivativeEstimate d) { return text_of(derivative_names(), d); }
Discretization from_text(const std::string& s, const std::string& name, Discretization*) {
    return parse(discretization_names(), s, name);
}
Integrator from_text(const std::string& s, const std::string& name, Integrator*) {
    return parse(integrator_names(), s, name);
}
CommandFilterKind from_text(const std::string& s, const std::string& name, CommandFilterKind*) {
    return parse(filter_kind_names(), s, name);
}
DerivativeEstimate from_text(const std::string& s, const std::string& name, DerivativeEstimate*) {
    return parse(derivative_names(), s, name);
}
NoiseGenerator from_text(const std::string& s, const std::string& name, NoiseGenerator*) {
    return noise_generator(s, name);
}

const std::vector<std::pair<const char*, WaveSpectrum>>& wave_spectrum_names() {
    static const std::vector<std::pair<const char*, WaveSpectrum>> names{
        {"pierson_moskowitz", WaveSpectrum::PiersonMoskowitz}, {"jonswap", WaveSpectrum::Jonswap}};
    return names;
}
const std::vector<std::pair<const char*, EstimatorKind>>& estimator_kind_names() {
    // The registered estimators (sensing/estimators.hpp), named by to_string(EstimatorKind).
    static const std::vector<std::pair<const char*, EstimatorKind>> names = [] {
        std::vector<std::pair<const char*, EstimatorKind>> n;
        for (const EstimatorKind k : kEstimatorKinds) n.emplace_back(to_string(k), k);
        return n;
    }();
    return names;
}
const std::vector<std::pair<const char*, LosMethod>>& los_method_names() {
    // Named by to_string(LosMethod), the core's one list of names.
    static const std::vector<std::pair<const char*, LosMethod>> names{{to_string(LosMethod::Los), LosMethod::Los},
                                                                      {to_string(LosMethod::Ilos), LosMethod::Ilos},
                                                                      {to_string(LosMethod::Alos), LosMethod::Alos}};
    return names;
}
const char* to_text(LosMethod m) { return text_of(los_method_names(), m); }
LosMethod from_text(const std::string& s, const std::string& name, LosMethod*) {
    return parse(los_method_names(), s, name);
}
const std::vector<std::pair<const char*, AllocatorKind>>& allocator_kind_names() {
    // The registered allocators (actuation/allocators.hpp), named by to_string(AllocatorKind).
    static const std::vector<std::pair<const char*, AllocatorKind>> names = [] {
        std::vector<std::pair<const char*, AllocatorKind>> n;
        for (const AllocatorKind k : kAllocatorKinds) n.emplace_back(to_string(k), k);
        return n;
    }();
    return names;
}
const char* to_text(AllocatorKind k) { return text_of(allocator_kind_names(), k); }
AllocatorKind from_text(const std::string& s, const std::string& name, AllocatorKind*) {
    return parse(allocator_kind_names(), s, name);
}
const std::vector<std::pair<const char*, PathPosition>>& path_position_names() {
    static const std::vector<std::pair<const char*, PathPosition>> names{
        {"measured", PathPosition::Measured}, {"virtual_target", PathPosition::VirtualTarget}};
    return names;
}
PathPosition from_text(const std::string& s, const std::string& name, PathPosition*) {
    return parse(path_position_names(), s, name);
}
const char* to_text(WaveSpectrum s) { return text_of(wave_spectrum_names(), s); }
const char* to_text(EstimatorKind k) { return text_of(estimator_kind_names(), k); }
WaveSpectrum from_text(const std::string& s, const std::string& name, WaveSpectrum*) {
    return parse(wave_spectrum_names(), s, name);
}
EstimatorKind from_text(const std::string& s, const std::string& name, EstimatorKind*) {
    return parse(estimator_kind_names(), s, name);
}

const std::vector<ControllerKind>& controller_kinds() {
    // The registered laws (control/laws.hpp), the one list of them.
    static const std::vector<ControllerKind> kinds = [] {
        std::vector<ControllerKind> k;
        for (const ControlLaw& law : kControlLaws) k.push_back(law.kind);
        return k;
    }();
    return kinds;
}

ControllerKind controller_kind(const std::string& s) {
    std::string names;
    for (ControllerKind k : controller_kinds()) {
        if (s == to_string(k)) return k;
        names += std::string(names.empty() ? "'" : ", '") + to_string(k) + "'";
    }
    throw py::value_error("controller must be one of " + names + ", got '" + s + "'");
}

void require_positive_h(double h, const char* name) {
    if (!(std::isfinite(h) && h > 0.0))
        throw py::value_error(std::string(name) + " must be > 0 and finite, got " + detail::format_value(h));
}

void require_finite(const Vec3& v, const std::string& name) {
    if (!v.allFinite())
        throw py::value_error(name + " must be finite, got [" + detail::format_value(v[0]) + ", " +
                              detail::format_value(v[1]) + ", " + detail::format_value(v[2]) + "]");
}

VesselModel model_or_default(const std::optional<VesselModel>& m) { return m ? *m : VesselModel(cybership2()); }

py::tuple state_out(const VesselState& x) { return py::make_tuple(out(x.eta), out(x.nu)); }

}  // namespace shipbs_py
