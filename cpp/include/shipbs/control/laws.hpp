// The registered control laws, one line each: X(Kind, code, "name", command_filter, Class).
//   Kind            the ControllerKind enumerator;
//   code            its number (Python, TOML and logs keep it);
//   "name"          to_string(kind): Python's CONTROLLERS, the TOML and sweep controller names;
//   command_filter  the law has the command filter and compensator the saturation-aware
//                   options need (check(kind, params) refuses them otherwise);
//   Class           the Controller subclass (the contract test builds and copies it).
// From this list follow the enum, to_string, kControlLaws and the factory
// (try_make_controller / make_controller). A law's own files are a pair in the slot folders,
// control/laws/<law>.hpp (the Controller subclass) and cpp/src/control/laws/<law>.cpp (its
// compute and make_law<ControllerKind::Kind>, the one function the factory calls for it);
// CMake finds both without a line of its own, and shipbs/control/all_laws.hpp (generated)
// includes every header. A registered law without its make_law is a link error naming it.
// Recipe: docs/architecture.md, "add a law" (tests/test_new_law.py adds one).
#pragma once

// clang-format off
#define SHIPBS_CONTROL_LAWS(X)                                                                  \
    /* (46) */                                                                                     \
    X(Traditional, 0, "traditional", false, TraditionalBackstepping)                               \
    /* (15), (23), (47) */                                                                         \
    X(Singular, 1, "singular", false, SingularFiniteTimeBackstepping)                              \
    /* (26), (38), (48) corrected: (S-5) */                                                        \
    X(Nonsingular, 2, "nonsingular", true, NonsingularFiniteTimeBackstepping)                      \
    /* (38) as printed: -R' omega1 in place of -R' z1 */                                           \
    X(NonsingularPaperLiteral, 3, "paper_literal", true, NonsingularFiniteTimeBackstepping)        \
    /* a new law: one line above this one (every line of the list ends in a backslash) */
// clang-format on
