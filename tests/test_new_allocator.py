"""A new thrust allocator is its file pair and one registration line (docs/architecture.md,
"An allocator").

The test copies the C++ tree to a temporary folder (tests/slot_tree.py), adds a toy allocator
there ("zero_force": f = 0 clamped into the box; Ok only when that delivers tau) as a
maintainer would, with no edit anywhere else but its line in actuation/allocators.hpp, counts
what changed against the original tree and builds the core library with a small program: the
shared contract test (tests/cpp/test_contract.cpp, which runs every registered allocator, alone
and inside the ActuatorSystem, through noexcept, no allocation, NaN input, copy and move, and
the parameter check's field names), the registry test (tests/cpp/test_allocators.cpp) and a
check that Allocator(kind) and ActuatorSystemParams::allocator build the toy, to_string names
it and its f is 0.
"""

from __future__ import annotations

import pathlib

import pytest
from slot_tree import ROOT, build_and_run_toy, listed_test_cases, register, toy_tree

ALLOCATORS = "cpp/include/shipbs/actuation/allocators.hpp"

ZERO_HPP = """\
// A toy allocator for tests/test_new_allocator.py: f = 0 within the box.
#pragma once

#include "shipbs/actuation/allocation.hpp"

namespace shipbs {

class ZeroForceAllocator {
public:
    explicit ZeroForceAllocator(const AllocationParams& params);
    Status allocate(const Vec3& tau, const Vec5& lower, const Vec5& upper, AllocationResult& out,
                    const WorkingSet* warm_start = nullptr) const noexcept;
    const AllocationParams& params() const noexcept { return params_; }

private:
    AllocationParams params_;
};

}  // namespace shipbs
"""

ZERO_CPP = """\
#include "shipbs/actuation/allocators/zero_force.hpp"

namespace shipbs {

ZeroForceAllocator::ZeroForceAllocator(const AllocationParams& params) : params_(params) {
    check(params).throw_if_invalid();
}

Status ZeroForceAllocator::allocate(const Vec3& tau, const Vec5& lower, const Vec5& upper, AllocationResult& out,
                                    const WorkingSet*) const noexcept {
    out.iterations = 0;
    out.working_set.fill(0);
    if (const Status refused = refuse_invalid_sample(params_.B, tau, lower, upper, out); refused != Status::Ok)
        return refused;
    out.f = Vec5::Zero().cwiseMax(lower).cwiseMin(upper);
    out.tau = params_.B * out.f;
    out.status = delivers(params_.B, out.f, tau) ? Status::Ok : Status::Unattainable;
    return out.status;
}

}  // namespace shipbs
"""

REGISTRATION = '    X(ZeroForce, 2, "zero_force", ZeroForceAllocator)                                              \\\n'

TOY_CHECK = """\
#include <doctest/doctest.h>

#include <cstring>

#include <shipbs/shipbs.hpp>

using namespace shipbs;

TEST_CASE("the toy allocator is built by kind, named and gives f = 0") {
    const AllocationParams p = allocation_params(CyberShip2Actuators());
    const Allocator a(AllocatorKind::ZeroForce, p);
    CHECK(a.get_if<ZeroForceAllocator>() != nullptr);  // its header came in by shipbs.hpp
    CHECK(std::strcmp(to_string(AllocatorKind::ZeroForce), "zero_force") == 0);
    CHECK(kAllocatorKinds[std::size(kAllocatorKinds) - 1] == AllocatorKind::ZeroForce);
    AllocationResult r;
    const Vec3 tau = Vec3::Zero();
    const Vec5 lower = -Vec5::Ones(), upper = Vec5::Ones();
    static_assert(noexcept(a.allocate(tau, lower, upper, r)));
    CHECK(a.allocate(Vec3(1.0, 0.0, 0.0), -Vec5::Ones(), Vec5::Ones(), r) == Status::Unattainable);
    CHECK(r.f == Vec5::Zero());
    CHECK(a.allocate(Vec3::Zero(), -Vec5::Ones(), Vec5::Ones(), r) == Status::Ok);
    ActuatorSystemParams sp;
    sp.allocator = AllocatorKind::ZeroForce;
    ActuatorSystem system(sp);
    CHECK(system.allocator().kind() == AllocatorKind::ZeroForce);
    ActuatorSystemOutput out;
    CHECK(system.step(Vec3(1.0, 0.5, 0.1), Vec3::Zero(), 1e-3, out) == Status::Unattainable);
    CHECK(out.allocation.f == Vec5::Zero());
}
"""


def add_toy_allocator(tree: pathlib.Path) -> None:
    """What a maintainer writes: the allocator's two files and its registration line."""
    (tree / "cpp/include/shipbs/actuation/allocators/zero_force.hpp").write_text(ZERO_HPP)
    (tree / "cpp/src/actuation/allocators/zero_force.cpp").write_text(ZERO_CPP)
    register(tree / ALLOCATORS, "a new allocator: one line above", REGISTRATION)


def test_the_registration_line_has_the_width_of_the_list() -> None:
    """The toy's line ends in its backslash where the list's lines do (clang-format leaves the
    list alone, so a maintainer aligns it by hand; the test keeps the toy honest)."""
    listed = [line for line in (ROOT / ALLOCATORS).read_text().splitlines() if line.startswith("    X(")]
    assert listed and all(len(line) == len(REGISTRATION.rstrip("\n")) for line in listed)


@pytest.mark.slow
def test_a_toy_allocator_is_two_files_and_one_line(tmp_path: pathlib.Path) -> None:
    tree, new, edited, lines = toy_tree(tmp_path, add_toy_allocator, "allocator")
    assert new == [
        "cpp/include/shipbs/actuation/allocators/zero_force.hpp",
        "cpp/src/actuation/allocators/zero_force.cpp",
    ]
    assert edited == [ALLOCATORS] and lines == 1

    # The shared contract (over every registered allocator, the toy's too), the registry's, the
    # allocation test's and the toy's own.
    build_and_run_toy(tmp_path, tree, ["test_allocations.cpp", "test_contract.cpp", "test_allocators.cpp"], TOY_CHECK)
    listed = listed_test_cases(tmp_path)
    assert "the real-time contract holds for every component" in listed
    assert "every parameter check names the field of a NaN" in listed
    assert "every registered allocator is named, built and selected from its registration line" in listed
    assert "the toy allocator is built by kind, named and gives f = 0" in listed
