#include "structs.hpp"

#include <limits>

namespace shipbs_py {

std::string type_name(py::handle obj) { return std::string(py::str(py::type::of(obj).attr("__name__"))); }

std::string repr_double(double x) { return std::string(py::repr(py::float_(x))); }

bool as_bool(py::handle obj, const std::string& name) {
    // Only True and False: "no" or 0.0 would otherwise be truthy or falsy by accident.
    if (!PyBool_Check(obj.ptr()) && !py::isinstance(obj, py::module_::import("numpy").attr("bool_")))
        throw py::type_error(name + " must be True or False, got " + type_name(obj) + " " + std::string(py::repr(obj)));
    return PyObject_IsTrue(obj.ptr()) == 1;
}

static py::int_ integer(py::handle obj, const std::string& name) {
    if (PyBool_Check(obj.ptr()) || !PyIndex_Check(obj.ptr()))
        throw py::type_error(name + " must be an int, got " + type_name(obj) + " " + std::string(py::repr(obj)));
    PyObject* i = PyNumber_Index(obj.ptr());  // NULL for e.g. an array of several numbers
    if (i == nullptr) {
        PyErr_Clear();
        throw py::type_error(name + " must be an int, got " + type_name(obj) + " " + std::string(py::repr(obj)));
    }
    return py::reinterpret_steal<py::int_>(i);
}

long long as_integer(py::handle obj, const std::string& name, long long low, long long high) {
    const py::int_ i = integer(obj, name);
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
    if (overflow != 0 || v < low || v > high)
        throw py::value_error(name + " must be an int in [" + std::to_string(low) + ", " + std::to_string(high) +
                              "], got " + std::string(py::repr(i)));
    return v;
}

std::uint64_t as_uint64(py::handle obj, const std::string& name) {
    const py::int_ i = integer(obj, name);
    const unsigned long long v = PyLong_AsUnsignedLongLong(i.ptr());
    if (PyErr_Occurred()) {  // negative or >= 2**64
        PyErr_Clear();
        throw py::value_error(name + " must be >= 0 and < 2**64, got " + std::string(py::repr(i)));
    }
    return static_cast<std::uint64_t>(v);
}

std::vector<shipbs::Waypoint> waypoints_from(py::handle obj, const std::string& name) {
    const auto a = as_double_array(obj, name);
    if (a.size() == 0) return {};
    if (a.ndim() != 2 || a.shape(1) != 3)
        throw py::value_error(name + " must have shape (N, 3) with columns x, y, speed, got shape " + shape_text(a));
    std::vector<shipbs::Waypoint> w(static_cast<std::size_t>(a.shape(0)));
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = {a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]};
    return w;
}

py::array_t<double> waypoints_out(const std::vector<shipbs::Waypoint>& w) {
    py::array_t<double> a({static_cast<py::ssize_t>(w.size()), py::ssize_t(3)});
    for (std::size_t i = 0; i < w.size(); ++i) {
        a.mutable_data()[3 * i] = w[i].x;
        a.mutable_data()[3 * i + 1] = w[i].y;
        a.mutable_data()[3 * i + 2] = w[i].speed;
    }
    return readonly(a);
}

}  // namespace shipbs_py
