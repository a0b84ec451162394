// The registered state estimators, one line each: X(Kind, code, "name", Params, member, Class).
//   Kind    the EstimatorKind enumerator;
//   code    its number (Python, TOML and logs keep it);
//   "name"  to_string(kind): Python's ESTIMATORS, the estimator_defaults() keys, the TOML and
//           sweep estimator names;
//   Params  its parameter struct, with check(params) or check(params, model) and its field list
//           FieldsOf<Params> (with kDoc, the Python class's docstring) beside it;
//   member  the EstimatorConfig member that holds Params, also its field name (Python, the
//           TOML [estimator] keys, the sweep's <member>_* values);
//   Class   the StateEstimator subclass, built as Class(model, params).
// From this list follow the enum, to_string, kEstimatorKinds, the EstimatorConfig members and
// their field list, make_estimator, the autopilot's estimator check, the bindings' ESTIMATORS,
// ESTIMATOR_FIELDS, the parameter classes and estimator_defaults(), and the contract test's run
// over every estimator. An estimator's own files are a pair in the slot folders,
// sensing/estimators/<estimator>.hpp (Params, its check and field list, the Class) and
// cpp/src/sensing/estimators/<estimator>.cpp; CMake finds both without a line of its own, and
// shipbs/sensing/all_estimators.hpp (generated) includes every header.
// Recipe: docs/architecture.md, "An estimator" (tests/test_new_estimator.py adds one).
#pragma once

// clang-format off
#define SHIPBS_ESTIMATORS(X)                                                                       \
    /* EKF on [eta, nu, b] with the vessel model */                                                \
    X(ExtendedKalmanFilter, 0, "ekf", ExtendedKalmanFilterParams, ekf, ExtendedKalmanFilter)       \
    /* Fossen & Strand (1999), with or without the wave filter */                                  \
    X(PassiveObserver, 1, "passive_observer", PassiveObserverParams, observer, PassiveObserver)    \
    /* a new estimator: one line above this one (every line of the list ends in a backslash) */
// clang-format on
