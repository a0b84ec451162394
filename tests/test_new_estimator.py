"""A new state estimator is its file pair and one registration line (docs/architecture.md,
"An estimator").

The test copies the C++ tree to a temporary folder (tests/slot_tree.py, shared with
tests/test_new_law.py), adds a toy estimator there ("passthrough": the estimate is the last pose
sample plus a fixed offset and the last velocity sample, d_hat = 0) as a maintainer would, with
no edit anywhere else but its line in sensing/estimators.hpp, counts what changed against the
original tree and builds the core library with one program: the shared contract test
(tests/cpp/test_contract.cpp: every registered estimator through noexcept step, no allocation,
NaN input, reset bit for bit, copy and move, and every NaN field of its parameters named), the
registry test (tests/cpp/test_estimators.cpp) and a check that make_estimator builds the toy,
to_string names it, its estimate is the sample and its parameters are an EstimatorConfig field
named by its member, the field list the bindings, sweeps and mission files read. The
bindings are not built (minutes): the Python side follows from the same list (ESTIMATORS,
estimator_defaults, the parameter class, the sweep's <member>_* values, the mission's
[estimator] keys; test_every_registered_estimator_reaches_python_toml_and_sweeps checks them
for the registered estimators). 33 s on 2 cores without ccache (load 3.6), 2 s with a warm
ccache.
"""

from __future__ import annotations

import pathlib
import re

import numpy as np
import pytest
import shipbs
from shipbs import _core
from shipbs.mission.config import SECTIONS
from shipbs.sensing import sensing_config
from shipbs.sweep.fields import SENSING_FIELDS, _sensing
from slot_tree import ROOT, build_and_run_toy, listed_test_cases, register, toy_tree

ESTIMATORS = "cpp/include/shipbs/sensing/estimators.hpp"

PASSTHROUGH_HPP = """\
// A toy estimator for tests/test_new_estimator.py: the last pose sample plus pose_offset, the
// last velocity sample (0 before one), d_hat = 0.
#pragma once

#include "shipbs/core/fields_of.hpp"
#include "shipbs/sensing/state_estimator.hpp"

namespace shipbs {

struct PassthroughParams {
    Vec3 pose_offset{Vec3::Zero()};  // added to each pose sample [m, m, rad]
};

ParameterCheck check(const PassthroughParams& p);

template <>
struct FieldsOf<PassthroughParams> {
    static constexpr const char* kDoc = "The toy estimator's offset.";
    template <class F>
    static void visit(F&& f) {
        f("pose_offset", &PassthroughParams::pose_offset, "added to each pose sample [m, m, rad]");
    }
};

class PassthroughEstimator final : public StateEstimator {
public:
    explicit PassthroughEstimator(const VesselModel& model, const PassthroughParams& params = {});
    EstimatorKind kind() const noexcept override { return EstimatorKind::Passthrough; }

protected:
    void initialize(const Measurement& m) noexcept override;
    Status update(const Measurement& m, const Vec3& tau, double h, double since_correction) noexcept override;
    void write(EstimatorOutput& out) const noexcept override;

private:
    PassthroughParams params_;
    Vec3 eta_{Vec3::Zero()};
    Vec3 nu_{Vec3::Zero()};
};

}  // namespace shipbs
"""

PASSTHROUGH_CPP = """\
#include "shipbs/sensing/estimators/passthrough.hpp"

#include <cmath>
#include <string>

namespace shipbs {

ParameterCheck check(const PassthroughParams& p) {
    ParameterCheck r;
    for (int i = 0; i < 3 && r.ok(); ++i)
        if (!std::isfinite(p.pose_offset[i])) {
            r.parameter = "pose_offset[" + std::to_string(i) + "]";
            r.message = r.parameter + " must be finite";
        }
    return r;
}

PassthroughEstimator::PassthroughEstimator(const VesselModel& model, const PassthroughParams& params)
    : StateEstimator(model), params_(params) {
    check(params).throw_if_invalid();
}

void PassthroughEstimator::initialize(const Measurement& m) noexcept {
    eta_ = m.eta + params_.pose_offset;
    nu_ = m.has_velocity ? m.nu : Vec3::Zero();
}

Status PassthroughEstimator::update(const Measurement& m, const Vec3&, double, double) noexcept {
    if (m.has_pose) eta_ = m.eta + params_.pose_offset;
    if (m.has_velocity) nu_ = m.nu;
    return Status::Ok;
}

void PassthroughEstimator::write(EstimatorOutput& out) const noexcept {
    out.eta_hat = eta_;
    out.nu_hat = nu_;
    out.d_hat.setZero();
}

}  // namespace shipbs
"""

REGISTRATION = (
    '    X(Passthrough, 2, "passthrough", PassthroughParams, passthrough, PassthroughEstimator)'.ljust(99) + "\\\n"
)

TOY_CHECK = """\
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <iterator>
#include <string>

#include <shipbs/shipbs.hpp>

using namespace shipbs;

TEST_CASE("the toy estimator is built by kind, named, estimates the sample and has its field") {
    const VesselModel model(cybership2());
    EstimatorConfig config;
    config.kind = EstimatorKind::Passthrough;
    config.passthrough.pose_offset = Vec3(0.5, -0.25, 0.0);
    const std::unique_ptr<StateEstimator> made = make_estimator(config, model);
    CHECK(made->kind() == EstimatorKind::Passthrough);
    CHECK(dynamic_cast<PassthroughEstimator*>(made.get()) != nullptr);  // its header came in by shipbs.hpp
    CHECK(std::strcmp(to_string(EstimatorKind::Passthrough), "passthrough") == 0);
    CHECK(kEstimatorKinds[std::size(kEstimatorKinds) - 1] == EstimatorKind::Passthrough);
    Measurement m;
    m.has_pose = m.has_velocity = true;
    EstimatorOutput out;
    for (int k = 0; k < 5; ++k) {
        m.eta = Vec3(1.0 + k, -2.0, 0.3);
        m.nu = Vec3(0.1 * k, 0.0, -0.01);
        CHECK(made->step(m, Vec3::Zero(), 1e-3, out) == Status::Ok);
        CHECK(out.eta_hat == Vec3(1.5 + k, -2.25, 0.3));
        CHECK(out.nu_hat == m.nu);
        CHECK(out.d_hat == Vec3::Zero());
    }
    config.passthrough.pose_offset[1] = std::nan("");
    CHECK_THROWS_AS(make_estimator(config, model), InvalidParameter);
    // Its parameters are the EstimatorConfig field named by its member (Python, TOML, sweeps).
    std::string doc;
    FieldsOf<EstimatorConfig>::visit([&](const char* field, auto, const char* d) {
        if (std::string(field) == "passthrough") doc = d;
    });
    CHECK(doc == "The toy estimator's offset.");
}
"""


def registered() -> list[tuple[str, str, str]]:
    """The list as its header has it, read as text: [(name, Params, member)]."""
    text = (ROOT / ESTIMATORS).read_text()
    return re.findall(r'^    X\(\w+, \d+, "(\w+)", (\w+), (\w+), \w+\)', text, re.M)


def test_every_registered_estimator_reaches_python_toml_and_sweeps() -> None:
    """What follows from each registration line on the Python side: the name, the
    EstimatorConfig field named as the member (its docstring the class's kDoc), the parameter
    class named as the struct with the defaults' names, the mission's [estimator] keys, the
    sweep's <member>_* values, and a run of simulate()'s sensing with it."""
    estimators = registered()
    assert [name for name, _, _ in estimators] == ["ekf", "passive_observer"]  # the parse sees the list
    assert _core.ESTIMATORS == tuple(name for name, _, _ in estimators)
    assert _core.ESTIMATOR_FIELDS == {name: member for name, _, member in estimators}
    assert _core.EstimatorConfig.FIELDS == ("kind", *(member for _, _, member in estimators))
    model = shipbs.cybership2()
    for name, params, member in estimators:
        cls = getattr(_core, params)
        assert type(getattr(_core.EstimatorConfig(), member)) is cls
        assert getattr(_core.EstimatorConfig, member).__doc__.strip() == cls.__doc__.strip() != ""
        assert tuple(_core.estimator_defaults()[name]) == cls.FIELDS
        assert set(cls.FIELDS) <= set(SECTIONS["estimator"])
        first = cls.FIELDS[0]
        assert f"{member}_{first}" in SENSING_FIELDS
        value = np.asarray(_core.estimator_defaults()[name][first]) * 1.5
        spec = _sensing({"estimator": name, f"{member}_{first}": value})["estimator"]
        assert spec["kind"] == name and np.array_equal(spec[first], value)
        c = sensing_config({"pose": {"rate": 50.0}}, {"kind": name, first: value}, 1e-3, model)
        assert np.array_equal(np.asarray(getattr(getattr(c.estimator, member), first)), np.broadcast_to(value, (3,)))
        assert _core.make_estimator(c, model).kind == name


def add_toy_estimator(tree: pathlib.Path) -> None:
    """What a maintainer writes: the estimator's two files and its registration line."""
    (tree / "cpp/include/shipbs/sensing/estimators/passthrough.hpp").write_text(PASSTHROUGH_HPP)
    (tree / "cpp/src/sensing/estimators/passthrough.cpp").write_text(PASSTHROUGH_CPP)
    register(tree / ESTIMATORS, "a new estimator: one line above", REGISTRATION)


@pytest.mark.slow
def test_a_toy_estimator_is_two_files_and_one_line(tmp_path: pathlib.Path) -> None:
    tree, new, edited, lines = toy_tree(tmp_path, add_toy_estimator, "estimator")
    assert new == [
        "cpp/include/shipbs/sensing/estimators/passthrough.hpp",
        "cpp/src/sensing/estimators/passthrough.cpp",
    ]
    assert edited == [ESTIMATORS] and lines == 1

    tests = ["test_allocations.cpp", "test_contract.cpp", "test_estimators.cpp"]
    build_and_run_toy(tmp_path, tree, tests, TOY_CHECK)
    listed = listed_test_cases(tmp_path)
    assert "the real-time contract holds for every component" in listed
    assert "every parameter check names the field of a NaN" in listed
    assert "every registered estimator is named, built and checked from its registration line" in listed
    assert "the toy estimator is built by kind, named, estimates the sample and has its field" in listed
