// The registered state estimators, one line each: X(Kind, code, "name", Params, member, Class).
//   Kind    the EstimatorKind enumerator;
//   code    its number (Python, TOML and logs keep it);
//   "name"  to_string(kind): Python's ESTIMATORS, the estimator_defaults() keys, the TOML and
//           sweep estimator names;
//   Params  its parameter struct, with check(params) or check(params, model);
//   member  the EstimatorConfig member that holds Params;
//   Class   the StateEstimator subclass, built as Class(model, params).
// From this list follow the enum, to_string, kEstimatorKinds, the EstimatorConfig members,
// make_estimator, the autopilot's estimator check, the bindings' ESTIMATORS, ESTIMATOR_PARAMS
// and estimator_defaults(), and the contract test's run over every estimator.
// Recipe: docs/architecture.md, "add an estimator".
#pragma once

// clang-format off
#define SHIPBS_ESTIMATORS(X)                                                                       \
    /* EKF on [eta, nu, b] with the vessel model */                                                \
    X(ExtendedKalmanFilter, 0, "ekf", ExtendedKalmanFilterParams, ekf, ExtendedKalmanFilter)       \
    /* Fossen & Strand (1999), with or without the wave filter */                                  \
    X(PassiveObserver, 1, "passive_observer", PassiveObserverParams, passive, PassiveObserver)     \
    /* a new estimator: one line above this one (every line of the list ends in a backslash) */
// clang-format on
