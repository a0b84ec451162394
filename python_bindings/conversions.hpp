// Conversions between Python objects and the core's types, shared by every binding file.
// NumPy in and out: every vector argument accepts a float (where a per-axis gain is meant)
// or anything of shape (3,); every returned array is a fresh, read-only copy, so that
// writing into it raises instead of silently changing nothing. Bad input raises ValueError
// or TypeError naming the parameter.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "shipbs/shipbs.hpp"

namespace shipbs_py {
namespace py = pybind11;

// A parameter that takes anything NumPy converts (a float, a sequence, an array): the
// conversion and its error messages are ours (vec3, mat3, ...). Typed for the stubs.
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
// A float parameter converted by scalar(), so that a wrong kind (text, None) is a TypeError
// naming the parameter instead of pybind11's dump of every signature.
class Number : public py::object {
public:
    PYBIND11_OBJECT_DEFAULT(Number, py::object, accept_any)
};

// Parameters of a bound class T, an int and a str, converted by instance(), as_integer() and
// text(), for the same reason as Number; typed for the stubs.
template <class T>
class InstanceOf : public py::object {
public:
    PYBIND11_OBJECT_DEFAULT(InstanceOf, py::object, accept_any)
};
class Integer : public py::object {
public:
    PYBIND11_OBJECT_DEFAULT(Integer, py::object, accept_any)
};
class Text : public py::object {
public:
    PYBIND11_OBJECT_DEFAULT(Text, py::object, accept_any)
};

// obj as a T (a bound class), or TypeError "<name> must be <what>, got <type>" (pybind11 would
// otherwise answer a wrong type with its list of every signature).
template <class T>
const T& instance(const py::handle obj, const char* name, const char* what) {
    if (!py::isinstance<T>(obj))
        throw py::type_error(std::string(name) + " must be " + what + ", got " +
                             std::string(py::str(py::type::of(obj).attr("__name__"))));
    return obj.cast<const T&>();
}
std::string text(py::handle obj, const std::string& name, const char* what);

std::string shape_text(const py::array& a);
// A C-contiguous float64 array of obj; TypeError for None, text, bool and complex.
py::array_t<double> as_double_array(py::handle obj, const std::string& name);
// A length-3 vector; a scalar is broadcast when `scalar_ok` (per-axis gains).
shipbs::Vec3 vec3(py::handle obj, const std::string& name, bool scalar_ok = false);
shipbs::Mat3 mat3(py::handle obj, const std::string& name);
// A length-5 vector (the actuators' generalised forces); a scalar is broadcast.
shipbs::Vec5 vec5(py::handle obj, const std::string& name);
double scalar(py::handle obj, const std::string& name);
// An (N, 3) array of samples.
py::array_t<double> rows3(py::handle obj, const std::string& name);

py::array_t<double> readonly(py::array_t<double> a);
py::array_t<double> out(const shipbs::Vec3& v);
py::array_t<double> out(const shipbs::Mat3& m);
py::array_t<double> out(const shipbs::Vec5& v);
py::tuple state_out(const shipbs::VesselState& x);

const std::vector<std::pair<const char*, shipbs::Discretization>>& discretization_names();
const std::vector<std::pair<const char*, shipbs::Integrator>>& integrator_names();
shipbs::Discretization discretization(const std::string& s, const std::string& name);
const char* to_text(shipbs::Discretization d);
const char* to_text(shipbs::Integrator i);
shipbs::Integrator integrator(const std::string& s, const std::string& name = "integrator");
const std::vector<std::pair<const char*, shipbs::NoiseGenerator>>& noise_generator_names();
const char* to_text(shipbs::NoiseGenerator g);
shipbs::NoiseGenerator noise_generator(const std::string& s, const std::string& name = "noise_generator");
const std::vector<std::pair<const char*, shipbs::CommandFilterKind>>& filter_kind_names();
const std::vector<std::pair<const char*, shipbs::DerivativeEstimate>>& derivative_names();
const char* to_text(shipbs::CommandFilterKind k);
const char* to_text(shipbs::DerivativeEstimate d);
// The named enums of the parameter structs, by type: from_text(s, name, (E*)nullptr).
shipbs::Discretization from_text(const std::string& s, const std::string& name, shipbs::Discretization*);
shipbs::Integrator from_text(const std::string& s, const std::string& name, shipbs::Integrator*);
shipbs::CommandFilterKind from_text(const std::string& s, const std::string& name, shipbs::CommandFilterKind*);
shipbs::DerivativeEstimate from_text(const std::string& s, const std::string& name, shipbs::DerivativeEstimate*);
shipbs::NoiseGenerator from_text(const std::string& s, const std::string& name, shipbs::NoiseGenerator*);
const std::vector<std::pair<const char*, shipbs::WaveSpectrum>>& wave_spectrum_names();
const std::vector<std::pair<const char*, shipbs::EstimatorKind>>& estimator_kind_names();
const char* to_text(shipbs::WaveSpectrum s);
const char* to_text(shipbs::EstimatorKind k);
shipbs::WaveSpectrum from_text(const std::string& s, const std::string& name, shipbs::WaveSpectrum*);
shipbs::EstimatorKind from_text(const std::string& s, const std::string& name, shipbs::EstimatorKind*);
const std::vector<std::pair<const char*, shipbs::LosMethod>>& los_method_names();
const std::vector<std::pair<const char*, shipbs::AllocatorKind>>& allocator_kind_names();
const char* to_text(shipbs::AllocatorKind k);
shipbs::AllocatorKind from_text(const std::string& s, const std::string& name, shipbs::AllocatorKind*);
const char* to_text(shipbs::LosMethod m);
shipbs::LosMethod from_text(const std::string& s, const std::string& name, shipbs::LosMethod*);
const std::vector<std::pair<const char*, shipbs::PathPosition>>& path_position_names();
shipbs::PathPosition from_text(const std::string& s, const std::string& name, shipbs::PathPosition*);
// The names of each named enum, by type: names_of((E*)nullptr).
inline const auto& names_of(shipbs::Discretization*) { return discretization_names(); }
inline const auto& names_of(shipbs::Integrator*) { return integrator_names(); }
inline const auto& names_of(shipbs::CommandFilterKind*) { return filter_kind_names(); }
inline const auto& names_of(shipbs::DerivativeEstimate*) { return derivative_names(); }
inline const auto& names_of(shipbs::NoiseGenerator*) { return noise_generator_names(); }
inline const auto& names_of(shipbs::WaveSpectrum*) { return wave_spectrum_names(); }
inline const auto& names_of(shipbs::EstimatorKind*) { return estimator_kind_names(); }
inline const auto& names_of(shipbs::LosMethod*) { return los_method_names(); }
inline const auto& names_of(shipbs::AllocatorKind*) { return allocator_kind_names(); }
template <class V>
inline constexpr bool is_named_enum = std::is_same_v<V, shipbs::Discretization> ||
                                      std::is_same_v<V, shipbs::Integrator> ||
                                      std::is_same_v<V, shipbs::CommandFilterKind> ||
                                      std::is_same_v<V, shipbs::DerivativeEstimate> ||
                                      std::is_same_v<V, shipbs::NoiseGenerator> ||
                                      std::is_same_v<V, shipbs::WaveSpectrum> ||
                                      std::is_same_v<V, shipbs::EstimatorKind> ||
                                      std::is_same_v<V, shipbs::LosMethod> || std::is_same_v<V, shipbs::AllocatorKind>;
const std::vector<shipbs::ControllerKind>& controller_kinds();
shipbs::ControllerKind controller_kind(const std::string& s);

void require_positive_h(double h, const char* name = "h");
void require_finite(const shipbs::Vec3& v, const std::string& name);

// The component constructors default to the paper's vessel.
shipbs::VesselModel model_or_default(const std::optional<shipbs::VesselModel>& m);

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
template <class T>
struct handle_type_name<shipbs_py::InstanceOf<T>> {
    static constexpr auto name = make_caster<T>::name;
};
template <>
struct handle_type_name<shipbs_py::Integer> {
    static constexpr auto name = const_name("typing.SupportsIndex");
};
template <>
struct handle_type_name<shipbs_py::Text> {
    static constexpr auto name = const_name("str");
};
template <>
struct handle_type_name<shipbs_py::Number> {
    static constexpr auto name = const_name("typing.SupportsFloat | typing.SupportsIndex");
};
}  // namespace pybind11::detail
