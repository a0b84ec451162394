"""A new control law is its file pair and one registration line (docs/architecture.md, "add a law").

The test copies the C++ tree (cpp/, CMakeLists.txt, cmake/; tests/slot_tree.py, shared with
tests/test_new_estimator.py) to a temporary folder, adds a toy law there ("zero": tau_demand =
0, Status Ok) as a maintainer would, with no edit anywhere else but its line in
control/laws.hpp, counts what changed against the original tree and builds the core library with
a small program: the shared contract test (tests/cpp/test_contract.cpp, which runs every
registered law through noexcept step, no allocation, NaN input, reset bit for bit, copy and
move), the registry test (tests/cpp/test_laws.cpp) and a check that make_controller(kind) builds
the toy law, to_string names it and its tau is 0. Only the core library (a unity build, Release)
and that program are built, nothing else of the project: 37 s on 2 cores without ccache (load
4), 4 s with a warm ccache (CCACHE_BASEDIR makes the copies' paths no obstacle).
"""

from __future__ import annotations

import pathlib
import shutil

import pytest
from slot_tree import build_and_run_toy, changes, listed_test_cases, register, toy_tree

LAWS = "cpp/include/shipbs/control/laws.hpp"

ZERO_HPP = """\
// A toy law for tests/test_new_law.py: tau_demand = 0.
#pragma once

#include "shipbs/control/controller.hpp"

namespace shipbs {

class ZeroLaw final : public Controller {
public:
    explicit ZeroLaw(const VesselModel& model, const ControllerParams& params = {}) : Controller(model, params) {}
    ControllerKind kind() const noexcept override { return ControllerKind::Zero; }

protected:
    Status compute(const ControlInput& in, double, const Vec3&, const Vec3&, bool, ControllerOutput& out) noexcept override {
        out.z1 = in.eta - in.reference.eta;
        out.tau_demand.setZero();
        return Status::Ok;
    }
};

}  // namespace shipbs
"""

ZERO_CPP = """\
#include "shipbs/control/laws/zero_law.hpp"

namespace shipbs {

template <>
std::unique_ptr<Controller> make_law<ControllerKind::Zero>(const VesselModel& model, const ControllerParams& params) {
    return std::make_unique<ZeroLaw>(model, params);
}

}  // namespace shipbs
"""

REGISTRATION = '    X(Zero, 4, "zero", false, ZeroLaw)                                                             \\\n'

TOY_CHECK = """\
#include <doctest/doctest.h>

#include <cstring>
#include <type_traits>

#include <shipbs/shipbs.hpp>

using namespace shipbs;

TEST_CASE("the toy law is built by kind, named and gives tau = 0") {
    const VesselModel model(cybership2());
    const std::unique_ptr<Controller> law = make_controller(ControllerKind::Zero, model);
    CHECK(law->kind() == ControllerKind::Zero);
    CHECK(dynamic_cast<ZeroLaw*>(law.get()) != nullptr);  // its header came in by shipbs.hpp
    CHECK(std::strcmp(to_string(ControllerKind::Zero), "zero") == 0);
    CHECK(std::strcmp(kControlLaws[std::size(kControlLaws) - 1].name, "zero") == 0);
    ControlInput in;
    in.eta = Vec3(1.0, -2.0, 0.3);
    ControllerOutput out;
    static_assert(noexcept(law->step(in, 1e-3, out)));
    REQUIRE(law->reset() == Status::Ok);
    for (int k = 0; k < 5; ++k) {
        CHECK(law->step(in, 1e-3, out) == Status::Ok);
        CHECK(out.tau == Vec3::Zero());
    }
}
"""


def add_toy_law(tree: pathlib.Path) -> None:
    """What a maintainer writes: the law's two files and its registration line."""
    (tree / "cpp/include/shipbs/control/laws/zero_law.hpp").write_text(ZERO_HPP)
    (tree / "cpp/src/control/laws/zero_law.cpp").write_text(ZERO_CPP)
    register(tree / LAWS, "a new law: one line above", REGISTRATION)


def test_counting_sees_every_kind_of_change(tmp_path: pathlib.Path) -> None:
    """The count itself, on a made-up change: one new file, one edited file with two lines."""
    (tmp_path / "a").mkdir()
    (tmp_path / "a/x.txt").write_text("1\n2\n3\n")
    shutil.copytree(tmp_path / "a", tmp_path / "b")
    (tmp_path / "b/x.txt").write_text("1\n2\n4\n")
    (tmp_path / "b/y.txt").write_text("new\n")
    assert changes(tmp_path / "a", tmp_path / "b") == (["y.txt"], ["x.txt"], 2)


@pytest.mark.slow
def test_a_toy_law_is_two_files_and_one_line(tmp_path: pathlib.Path) -> None:
    tree, new, edited, lines = toy_tree(tmp_path, add_toy_law, "law")
    assert new == ["cpp/include/shipbs/control/laws/zero_law.hpp", "cpp/src/control/laws/zero_law.cpp"]
    assert edited == [LAWS] and lines == 1

    # The shared contract (over every registered law, the toy's too), the registry's two test
    # cases, the allocation test's and the toy's own.
    build_and_run_toy(tmp_path, tree, ["test_allocations.cpp", "test_contract.cpp", "test_laws.cpp"], TOY_CHECK)
    listed = listed_test_cases(tmp_path)
    assert "the real-time contract holds for every component" in listed
    assert "the toy law is built by kind, named and gives tau = 0" in listed
