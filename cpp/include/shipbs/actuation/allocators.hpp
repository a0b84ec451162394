// The registered thrust allocators, one line each: X(Kind, code, "name", Class).
//   Kind    the AllocatorKind enumerator;
//   code    its number (Python, TOML and logs keep it);
//   "name"  to_string(kind): Python's ALLOCATORS, ActuatorSystemParams.allocator, the TOML
//           [actuators] allocator and the sweep's allocator values;
//   Class   the allocator: Class(const AllocationParams&) (throws InvalidParameter) and
//           Status allocate(tau, lower, upper, AllocationResult&, const WorkingSet*) const noexcept,
//           const AllocationParams& params() const noexcept.
// From this list follow the enum, to_string, kAllocatorKinds, the Allocator that holds any of
// them (actuation/allocator.hpp, what ActuatorSystem runs), the bindings' ALLOCATORS and one
// Python class per allocator (named Class), and the contract test's run over every allocator.
// An allocator's own files are a pair in the slot folders, actuation/allocators/<name>.hpp and
// cpp/src/actuation/allocators/<name>.cpp; CMake finds both without a line of its own, and
// shipbs/actuation/all_allocators.hpp (generated) includes every header.
// Recipe: docs/architecture.md, "An allocator" (tests/test_new_allocator.py adds one).
#pragma once

// clang-format off
#define SHIPBS_ALLOCATORS(X)                                                                       \
    /* the exact box-constrained optimum (the default) */                                          \
    X(BoxQp, 0, "box_qp", ThrustAllocator)                                                         \
    /* Fossen 2021 (11.38), then clipping to the box */                                            \
    X(PseudoInverse, 1, "pseudo_inverse", PseudoInverseAllocator)                                  \
    /* a new allocator: one line above this one (every line of the list ends in a backslash) */
// clang-format on
