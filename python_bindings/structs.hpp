// A Python class for each C++ parameter/config struct, built from its field list
// (shipbs/parameter_fields.hpp): one attribute per field, keyword construction, a readable
// repr, equality, pickling and replace(**changes). Values are converted (type and shape)
// here; their ranges are checked only by the struct's C++ check() (method .check(), and
// when a component is built from it). Defaults are those of the C++ struct.
//
// Fields of a nested struct are also reachable by a flat name: "<member>_<field>" always,
// and "<field>" alone when no other field has that name (ControllerParams(kappa1=30) sets
// observer.kappa1; "discretization" is ambiguous, so it is observer_discretization). An
// ambiguous field deeper down is named by its whole path (SensorParams: pose_dropout_period).
#pragma once

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "conversions.hpp"
#include "shipbs/sim/output_fields.hpp"
#include "shipbs/sim/parameter_fields.hpp"

namespace shipbs_py {

template <class T, class = void>
struct has_check : std::false_type {};
template <class T>
struct has_check<T, std::void_t<decltype(shipbs::check(std::declval<const T&>()))>> : std::true_type {};

// ValueError naming the field if T's C++ check() rejects p (T without a check(): nothing to check).
template <class T>
void check_values(const T& p) {
    if constexpr (has_check<T>::value) shipbs::check(p).throw_if_invalid();
}

template <class T, class = void>
struct has_fields : std::false_type {};
template <class T>
struct has_fields<T, std::void_t<decltype(sizeof(shipbs::FieldsOf<T>))>> : std::true_type {};

template <class T>
struct is_double_array : std::false_type {};
template <std::size_t N>
struct is_double_array<std::array<double, N>> : std::true_type {};

template <class M>
struct member_value;
template <class T, class V>
struct member_value<V T::*> {
    using type = V;
};
template <class M>
using member_value_t = typename member_value<M>::type;

std::string type_name(py::handle obj);
std::string repr_double(double x);
bool as_bool(py::handle obj, const std::string& name);
long long as_integer(py::handle obj, const std::string& name, long long low, long long high);
std::uint64_t as_uint64(py::handle obj, const std::string& name);
// A route: an (N, 3) array of rows [x, y, speed] (N = 0: none yet); its checks are the C++ ones.
std::vector<shipbs::Waypoint> waypoints_from(py::handle obj, const std::string& name);
py::array_t<double> waypoints_out(const std::vector<shipbs::Waypoint>& w);

template <class V>
V from_python(py::handle obj, const std::string& name) {
    using namespace shipbs;
    if constexpr (std::is_same_v<V, Vec3>) {
        return vec3(obj, name, true);
    } else if constexpr (std::is_same_v<V, Vec5>) {
        return vec5(obj, name);
    } else if constexpr (std::is_same_v<V, Mat3>) {
        return mat3(obj, name);
    } else if constexpr (std::is_same_v<V, double>) {
        return scalar(obj, name);
    } else if constexpr (std::is_same_v<V, bool>) {
        return as_bool(obj, name);
    } else if constexpr (std::is_same_v<V, std::uint64_t>) {
        return as_uint64(obj, name);
    } else if constexpr (std::is_same_v<V, int>) {
        return static_cast<int>(
            as_integer(obj, name, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
    } else if constexpr (std::is_same_v<V, std::vector<Waypoint>>) {
        return waypoints_from(obj, name);
    } else if constexpr (is_named_enum<V>) {
        if (!py::isinstance<py::str>(obj)) throw py::type_error(name + " must be a str, got " + type_name(obj));
        return from_text(obj.cast<std::string>(), name, static_cast<V*>(nullptr));
    } else {
        static_assert(has_fields<V>::value, "a field type without a conversion");
        if (!py::isinstance<V>(obj))
            throw py::type_error(name + " must be a " + std::string(py::str(py::type::of<V>().attr("__name__"))) +
                                 ", got " + type_name(obj));
        return obj.cast<V>();
    }
}

template <class V>
py::object to_python(const V& v) {
    using namespace shipbs;
    if constexpr (std::is_same_v<V, Vec3> || std::is_same_v<V, Vec5> || std::is_same_v<V, Mat3>) {
        return out(v);
    } else if constexpr (std::is_same_v<V, double>) {
        return py::float_(v);
    } else if constexpr (std::is_same_v<V, bool>) {
        return py::bool_(v);
    } else if constexpr (std::is_integral_v<V>) {
        return py::int_(v);
    } else if constexpr (std::is_same_v<V, std::vector<Waypoint>>) {
        return waypoints_out(v);
    } else if constexpr (is_named_enum<V>) {
        return py::str(to_text(v));
    } else if constexpr (std::is_same_v<V, StatusRows>) {  // {code: rows} of the codes with rows
        py::dict d;
        for (int code = -StatusRows::kSpan; code <= StatusRows::kSpan; ++code)
            if (const std::size_t n = v[static_cast<std::size_t>(code + StatusRows::kSpan)]) d[py::int_(code)] = n;
        return d;
    } else if constexpr (is_double_array<V>::value) {
        py::tuple t(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) t[i] = v[i];
        return t;
    } else {
        return py::cast(v);
    }
}

template <class V>
std::string repr_value(const V& v) {
    if constexpr (std::is_same_v<V, shipbs::Vec3>) {
        if (v[0] == v[1] && v[1] == v[2]) return repr_double(v[0]);
        return "[" + repr_double(v[0]) + ", " + repr_double(v[1]) + ", " + repr_double(v[2]) + "]";
    } else if constexpr (std::is_same_v<V, double>) {
        return repr_double(v);
    } else {
        return std::string(py::repr(to_python(v)));
    }
}

template <class T>
std::string struct_name() {
    return std::string(py::str(py::type::of<T>().attr("__name__")));
}

template <class T>
std::string repr_struct(const T& p) {
    std::ostringstream os;
    os << struct_name<T>() << "(";
    const char* sep = "";
    shipbs::FieldsOf<T>::visit([&](const char* name, auto member, const char*) {
        using V = member_value_t<decltype(member)>;
        if constexpr (has_fields<V>::value)
            os << sep << name << "=" << repr_struct(p.*member);
        else
            os << sep << name << "=" << repr_value(p.*member);
        sep = ", ";
    });
    os << ")";
    return os.str();
}

template <class T>
bool equal(const T& a, const T& b) {
    bool same = true;
    shipbs::FieldsOf<T>::visit([&](const char*, auto member, const char*) {
        using V = member_value_t<decltype(member)>;
        if constexpr (has_fields<V>::value)
            same = same && equal(a.*member, b.*member);
        else
            same = same && a.*member == b.*member;
    });
    return same;
}

// Sets the field at `path` (a field name, then the names inside nested structs); false if
// no such field.
template <class T>
bool set_path(T& p, const std::vector<std::string>& path, std::size_t i, py::handle value, const std::string& where) {
    bool found = false;
    shipbs::FieldsOf<T>::visit([&](const char* name, auto member, const char*) {
        using V = member_value_t<decltype(member)>;
        if (found || path[i] != name) return;
        if (i + 1 == path.size()) {
            p.*member = from_python<V>(value, where);
            found = true;
        } else if constexpr (has_fields<V>::value) {
            found = set_path(p.*member, path, i + 1, value, where);
        }
    });
    return found;
}

// Flat name -> path: own fields by name; nested fields as "<member>_<field>" and, when
// unique, "<field>". The preferred flat names (FLAT_FIELDS) are the short ones.
template <class T>
std::vector<std::pair<std::string, std::vector<std::string>>> flat_fields(bool with_long_aliases) {
    std::vector<std::pair<std::string, std::vector<std::string>>> own, nested;
    shipbs::FieldsOf<T>::visit([&](const char* name, auto member, const char*) {
        using V = member_value_t<decltype(member)>;
        if constexpr (has_fields<V>::value) {
            if (with_long_aliases) own.emplace_back(name, std::vector<std::string>{name});  // the whole struct
            // With the aliases, the nested struct's own aliases too (SimulationConfig(current_speed=...)).
            for (auto& [leaf, path] : flat_fields<V>(with_long_aliases)) {
                std::vector<std::string> full{name};
                full.insert(full.end(), path.begin(), path.end());
                nested.emplace_back(leaf, full);
            }
        } else {
            own.emplace_back(name, std::vector<std::string>{name});
        }
    });
    std::map<std::string, std::set<std::vector<std::string>>> paths;  // a name is unique if it has one path
    for (auto& f : own) paths[f.first].insert(f.second);
    for (auto& f : nested) paths[f.first].insert(f.second);
    std::map<std::string, std::size_t> count;
    for (auto& [flat, p] : paths) count[flat] = p.size();
    std::vector<std::pair<std::string, std::vector<std::string>>> result = own;
    std::set<std::pair<std::string, std::vector<std::string>>> seen(own.begin(), own.end());
    const auto add = [&](const std::string& flat, const std::vector<std::string>& path) {
        if (seen.insert({flat, path}).second) result.emplace_back(flat, path);
    };
    for (auto& [leaf, path] : nested) {
        if (count[leaf] == 1) {
            add(leaf, path);
            if (with_long_aliases) add(path[0] + "_" + leaf, path);
        } else {
            std::string joined;  // the whole path: pose_dropout_period, not pose_period
            for (const auto& part : path) joined += (joined.empty() ? "" : "_") + part;
            add(joined, path);
        }
    }
    return result;
}

// Applies keyword changes (field names or flat names) to p; TypeError for an unknown name.
template <class T>
void assign(T& p, const py::dict& changes) {
    static const auto names = flat_fields<T>(true);
    for (auto item : changes) {
        const std::string key = py::str(item.first);
        const std::vector<std::string>* path = nullptr;
        for (auto& [flat, full] : names)
            if (flat == key) path = &full;
        if (!path) {
            std::string known;
            for (auto& f : flat_fields<T>(false)) known += (known.empty() ? "" : ", ") + f.first;
            throw py::type_error(struct_name<T>() + " has no field '" + key + "'; fields: " + known);
        }
        std::string where;  // the dotted path: limits.rate, observer.kappa1
        for (const auto& part : *path) where += (where.empty() ? "" : ".") + part;
        set_path(p, *path, 0, item.second, where);
    }
}

// None (the C++ defaults) or a T, then keyword changes; checked by the C++ check().
template <class T>
T params_or_default(const py::object& params, const py::kwargs& changes) {
    T p = params.is_none() ? T{} : from_python<T>(params, "params");
    assign(p, changes);
    check_values(p);
    return p;
}

template <class T>
py::dict state(const T& p) {
    py::dict d;
    shipbs::FieldsOf<T>::visit([&](const char* name, auto member, const char*) { d[name] = to_python(p.*member); });
    return d;
}

// The dict of an output struct (a summary, a command, scores) from its field list
// (shipbs/sim/output_fields.hpp). A nested struct's fields are spliced in, each named by its
// own name with "{}" replaced by the member's (ErrorScores "rms_{}_after" in RunScores::pos:
// "rms_pos_after"), or "<member>_<name>" when it has no "{}".
template <class T>
void put_fields(py::dict& d, const T& s, const std::string& member = "") {
    shipbs::FieldsOf<T>::visit([&](const char* name, auto field, const char*) {
        using V = member_value_t<decltype(field)>;
        std::string key = name;
        if (!member.empty()) {
            const auto at = key.find("{}");
            key = at == std::string::npos ? member + "_" + key : key.replace(at, 2, member);
        }
        if constexpr (has_fields<V>::value)
            put_fields(d, s.*field, key);
        else
            d[py::str(key)] = to_python(s.*field);
    });
}

template <class T>
py::dict output_dict(const T& s) {
    py::dict d;
    put_fields(d, s);
    return d;
}

// The keys output_dict gives (for Python's OUTPUT_FIELDS and the tests).
template <class T>
py::tuple output_keys() {
    return py::tuple(output_dict(T{}).attr("keys")());
}

template <class T>
py::class_<T> bind_struct(py::module_& m, const char* name, const char* doc) {
    py::class_<T> cls(m, name, doc);
    cls.def(py::init([](const py::kwargs& changes) {
                T p;
                assign(p, changes);
                return p;
            }),
            "The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).");
    py::list names;
    py::dict choices;  // field -> the names a named enum takes
    shipbs::FieldsOf<T>::visit([&](const char* fname, auto member, const char* fdoc) {
        using V = member_value_t<decltype(member)>;
        names.append(fname);
        if constexpr (is_named_enum<V>) {
            py::list options;
            for (const auto& option : names_of(static_cast<V*>(nullptr))) options.append(option.first);
            choices[fname] = py::tuple(options);
        }
        const std::string where = fname;
        auto set = [member, where](T& p, const py::object& v) { p.*member = from_python<V>(v, where); };
        if constexpr (has_fields<V>::value) {
            // A reference into the parent, so that params.observer.kappa1 = 30 changes params.
            cls.def_property(fname,
                             py::cpp_function([member](T& p) -> V& { return p.*member; },
                                              py::return_value_policy::reference_internal),
                             set, fdoc);
        } else {
            cls.def_property(
                fname, [member](const T& p) { return to_python(p.*member); }, set, fdoc);
        }
    });
    py::dict flat;  // flat name -> path of field names
    for (auto& [name, path] : flat_fields<T>(false)) flat[py::str(name)] = py::tuple(py::cast(path));
    cls.attr("FIELDS") = py::tuple(names);
    cls.attr("CHOICES") = choices;
    cls.attr("FLAT_FIELDS") = flat;
    cls.def(
           "replace",
           [](const T& p, const py::kwargs& changes) {
               T copy = p;
               assign(copy, changes);
               return copy;
           },
           "A copy with the given fields (or flat names) changed.")
        .def(
            "check", [](const T& p) { check_values(p); },
            "ValueError naming the field and value if the C++ check() rejects these values.")
        .def("__repr__", [](const T& p) { return repr_struct(p); })
        .def("__eq__",
             [](const T& a, const py::object& b) -> py::object {
                 if (!py::isinstance<T>(b)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
                 return py::bool_(equal(a, b.cast<const T&>()));
             })
        .def("__copy__", [](const T& p) { return p; })
        .def(
            "__deepcopy__", [](const T& p, const py::object&) { return p; }, py::arg("memo"))
        .def("__reduce__", [m](const py::object& self) -> py::tuple {
            // Type(**fields) rebuilds it (through a module function: pickle names it).
            const py::object rebuild = m.attr("_struct_from_fields");
            return py::make_tuple(rebuild, py::make_tuple(py::type::of(self), state(self.cast<const T&>())));
        });
    return cls;
}

}  // namespace shipbs_py
