// An object made by Type.__new__(Type) without __init__ has no C++ value yet: using it would
// read uninitialized memory (a crash, or garbage such as an uninitialized VesselModel.M).
// Type(...) calls the type's tp_new slot directly, but Type.__new__ is looked up in the
// type's dict: replacing that entry (and only it, not the slot) refuses the bare __new__ with
// TypeError while construction, subclassing and pickling (__reduce__ -> Type(...)) still work.
#include <pybind11/pybind11.h>

#include <string>

namespace py = pybind11;

void refuse_use_before_init(py::module_& m) {
    for (auto item : m.attr("__dict__").cast<py::dict>()) {
        if (!PyType_Check(item.second.ptr())) continue;
        auto* type = reinterpret_cast<PyTypeObject*>(item.second.ptr());
        if (py::detail::get_type_info(type) == nullptr) continue;  // not a bound C++ class (e.g. Status)
        const std::string name = py::str(item.first);
        py::cpp_function refuse(
            [name](const py::args&, const py::kwargs&) -> py::object {
                throw py::type_error("shipbs." + name + ".__new__ alone makes an object without its C++ value; " +
                                     "create it with shipbs." + name + "(...) or the factory that returns it");
            },
            py::name("__new__"));
        if (PyDict_SetItemString(type->tp_dict, "__new__", refuse.ptr()) != 0) throw py::error_already_set();
        PyType_Modified(type);
    }
}
