// The field list of a parameter or configuration struct: FieldsOf<T>::visit(f) calls
// f(name, &T::member, doc) for each field of T, in order. The Python bindings build their
// classes from these lists (attributes, repr, equality, pickling, replace), so a field added
// to a list appears in Python, in sweeps and in the TOML schema without another edit.
// Declared here, in core, so that a component can give its own struct's list beside the
// struct (an estimator's header does: sensing/estimators/); the others are in
// sim/parameter_fields.hpp.
#pragma once

namespace shipbs {

template <class T>
struct FieldsOf;  // specialized for each struct that has a field list

}  // namespace shipbs
