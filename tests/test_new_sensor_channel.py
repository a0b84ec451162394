"""A new sensor channel is one registration line (docs/architecture.md, "A sensor channel").

The test copies the C++ tree (cpp/, CMakeLists.txt, cmake/) to a temporary folder, registers a
toy channel there ("heading": a compass that measures psi alone, [psi, 0, 0], off by default,
its heading wrapped) with one line in sensing/sensor_channels.hpp and no other edit, counts
what changed against the original tree and builds the core library with a small program: the
shared contract test (tests/cpp/test_contract.cpp, which runs the Sensor with every registered
channel on through noexcept sample, no allocation, NaN state, reset bit for bit, copy and move,
and names the field of every NaN channel parameter), the sensor's own tests
(tests/cpp/test_sensor.cpp: with the toy channel off, every existing number is unchanged) and a
check of the toy channel against an independent computation (the sample of psi at k - delay,
wrapped, at its own rate), of its names and of the pose samples next to it. The count and the
copy and the build come from tests/slot_tree.py (shared with tests/test_new_law.py and
tests/test_new_estimator.py).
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

CHANNELS = "cpp/include/shipbs/sensing/sensor_channels.hpp"

REGISTRATION = (
    '    X(heading, heading, (Vec3(x.eta[2], 0.0, 0.0)), false, 0, Ok, "compass heading [psi, 0, 0]", "rad, -, -") \\\n'
)

TOY_CHECK = """\
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <shipbs/shipbs.hpp>

using namespace shipbs;

namespace {
VesselState truth(std::size_t k) {  // psi from 3 rad on, past pi
    const double t = 1e-3 * static_cast<double>(k);
    return VesselState{Vec3(t, -t, 3.0 + 2.0 * t), Vec3(0.1, 0.0, 2.0)};
}
double wrapped(double a) { return std::atan2(std::sin(a), std::cos(a)); }  // not ssa: independent
}  // namespace

TEST_CASE("the toy heading channel is registered, named and samples psi at its own rate") {
    CHECK(std::strcmp(kSensorChannels[kSensorChannelCount - 1].name, "heading") == 0);
    CHECK_FALSE(kSensorChannels[kSensorChannelCount - 1].enabled);
    CHECK_FALSE(SensorParams{}.heading.enabled);
    std::string names;
    FieldsOf<SensorParams>::visit([&](const char* name, auto, const char*) { names += std::string(name) + " "; });
    CHECK(names == "pose velocity heading wrap_heading seed ");

    SensorParams p;
    p.seed = 3;
    p.pose.rate = 50.0;
    p.pose.noise_std = Vec3(1e-3, 1e-3, 1e-3);
    SensorParams with = p;
    with.heading.enabled = true;
    with.heading.rate = 10.0;  // every 100 control samples
    with.heading.delay = 2;
    Sensor plain(p, 1e-3), compass(with, 1e-3);
    CHECK(compass.heading_period() == 100);
    CHECK(compass.period(SensorChannel::heading) == 100);
    int samples = 0;
    for (std::size_t k = 0; k < 1000; ++k) {
        Measurement a, b;
        CHECK(plain.sample(k, truth(k), a) == Status::Ok);
        CHECK(compass.sample(k, truth(k), b) == Status::Ok);
        // The pose channel before it draws the same numbers: a noiseless channel draws none.
        CHECK(a.has_pose == b.has_pose);
        if (a.has_pose) CHECK(a.eta == b.eta);
        CHECK_FALSE(a.has_heading);
        CHECK(b.has_heading == (k % 100 == 0));
        if (b.has_heading) {
            ++samples;
            const double psi = truth(k >= 2 ? k - 2 : 0).eta[2];
            CHECK(b.heading[0] == doctest::Approx(wrapped(psi)).epsilon(1e-14));
            CHECK(b.heading[1] == 0.0);
            CHECK(std::abs(b.heading[0]) <= std::acos(-1.0));
        }
    }
    CHECK(samples == 10);

    with.heading.rate = std::nan("");
    const ParameterCheck c = check(with, 1e-3);
    CHECK(c.parameter == "heading.rate");
}

TEST_CASE("the toy heading channel's samples are logged by the simulator as heading_measured") {
    const LogField& row = kSensingLogFields[kSensingLogFieldCount - 1];
    CHECK(std::strcmp(row.name, "heading_measured") == 0);
    CHECK(std::strcmp(row.unit, "rad, -, -") == 0);
    CHECK(row.buffer == &SimulationLog::heading_measured);

    const VesselModel model(cybership2());
    auto controller = make_controller(ControllerKind::Nonsingular, model);
    const PaperReference reference;
    const PaperDisturbance disturbance;
    SimulationConfig config;
    config.duration = 0.25;  // 251 samples at 1 kHz
    config.sensing.enabled = true;
    config.sensing.sensor.heading.enabled = true;
    config.sensing.sensor.heading.rate = 10.0;  // every 100 control samples
    ClosedLoopSimulator sim(*controller, model, reference, disturbance, config);
    std::vector<double> eta(3 * 251), heading(3 * 251, 7.0);
    SimulationLog log;
    log.capacity = 251;
    log.eta = eta.data();
    log.heading_measured = heading.data();
    const VesselState x0{Vec3(0.5, -0.3, 3.1), Vec3(0.1, 0.0, 0.2)};  // psi passes pi
    CHECK(sim.run(x0, log).rows == 251);
    for (std::size_t k = 0; k < 251; ++k) {
        CAPTURE(k);
        if (k % 100 == 0) {
            CHECK(heading[3 * k] == doctest::Approx(wrapped(eta[3 * k + 2])).epsilon(1e-14));
            CHECK(heading[3 * k + 1] == 0.0);
        } else {
            CHECK(std::isnan(heading[3 * k]));
        }
    }
}
"""


def registered() -> dict[str, bool]:
    """The list as its header has it, read as text: {name: on by default}."""
    text = (ROOT / CHANNELS).read_text()
    return {m[1]: m[2] == "true" for m in re.finditer(r"^    X\((\w+), \w+, .*?, (true|false), ", text, re.M)}


def logged() -> dict[str, str]:
    """The list as its header has it, read as text: {value: unit of its log}."""
    text = (ROOT / CHANNELS).read_text()
    return {m[1]: m[2] for m in re.finditer(r'^    X\(\w+, (\w+), .*, "([^"]*)"\) *\\$', text, re.M)}


def test_every_registered_channel_is_logged_as_its_value_measured(tmp_path: pathlib.Path) -> None:
    units = logged()
    assert units == {"eta": "m, m, rad", "nu": "m/s, m/s, rad/s"}  # the parse itself sees the list
    rows = {name: unit for name, unit, _ in _core.SENSING_LOG_FIELDS if name.endswith("_measured")}
    assert rows == {f"{value}_measured": unit for value, unit in units.items()}
    assert list(rows) == ["eta_measured", "nu_measured"]  # the names of earlier logs, in order
    sensor = {"pose": {"rate": 250.0}, "velocity": {"rate": 500.0}}
    r = shipbs.simulate(shipbs.paper_scenario(), duration=0.02, sensor=sensor, estimator="ekf")
    header = r.to_csv(tmp_path / "run.csv").read_text().splitlines()[0].split(",")
    for name, period in (("eta_measured", 4), ("nu_measured", 2)):
        a = getattr(r, name)
        assert a.shape == (21, 3) and all(np.isfinite(a[k]).all() == (k % period == 0) for k in range(21))
        assert {f"{name}_{i}" for i in range(3)} <= set(header)


def test_every_registered_channel_reaches_python_toml_and_sweeps() -> None:
    channels = registered()
    assert channels == {"pose": True, "velocity": False}  # the parse itself sees the list
    assert _core.SENSOR_CHANNELS == channels and list(_core.SENSOR_CHANNELS) == list(channels)
    model = shipbs.cybership2()
    sensor = _core.Sensor(sensing_config({"pose": {}}, "ekf", 1e-3, model), 1e-3)
    for name, on in channels.items():
        assert list(SECTIONS["sensor"]).count(name) == 1  # the mission file's [sensor.<name>]
        default = sensing_config({}, "ekf", 1e-3, model).sensor
        assert getattr(default, name).enabled == on
        given = sensing_config({name: {"rate": 50.0, "delay": 3}}, "ekf", 1e-3, model).sensor
        assert getattr(given, name).enabled and getattr(given, name).rate == 50.0 and getattr(given, name).delay == 3
        assert getattr(sensor, f"{name}_period") == 1
        assert {f"{name}_rate", f"{name}_dropout_period"} <= set(SENSING_FIELDS)
        assert _sensing({f"{name}_rate": 25.0, f"{name}_dropout_rate": 0.5})["sensor"][name] == {
            "rate": 25.0,
            "dropout": {"rate": 0.5},
        }
        with pytest.raises(ValueError, match=f"^{name}.rate must divide the control rate"):
            sensing_config({name: {"rate": 300.0}}, "ekf", 1e-3, model)


def test_sample_channels_gives_every_channel_as_sample_does_and_as_computed() -> None:
    """Both channels on (pose at 50 Hz, 3 samples late, with a bias; velocity at 100 Hz): each
    sample against the true state of k - delay plus bias, psi wrapped, computed here in NumPy."""
    c = sensing_config(
        {"pose": {"rate": 50.0, "delay": 3, "bias": [0.1, 0.0, 0.2]}, "velocity": {"rate": 100.0}},
        "ekf",
        1e-3,
        shipbs.cybership2(),
    )
    a, b = _core.Sensor(c, 1e-3), _core.Sensor(c, 1e-3)
    assert (a.pose_period, a.velocity_period) == (20, 10)

    def state(k: int) -> tuple[np.ndarray, np.ndarray]:
        return np.array([1e-3 * k, -2e-3 * k, 3.0 + 1e-3 * k]), np.array([0.1, 1e-4 * k, -0.2])

    for k in range(200):
        eta, nu = state(k)
        pose, velocity, status = a.sample(k, eta, nu)
        channels, status_b = b.sample_channels(k, eta, nu)
        assert list(channels) == list(_core.SENSOR_CHANNELS) and status == status_b == 0
        for got, expected in ((channels["pose"], pose), (channels["velocity"], velocity)):
            assert (got is None) == (expected is None) and (got is None or np.array_equal(got, expected))
        assert (pose is not None) == (k % 20 == 0) and (velocity is not None) == (k % 10 == 0)
        if pose is not None:
            late = state(max(k - 3, 0))[0] + [0.1, 0.0, 0.2]
            late[2] = (late[2] + np.pi) % (2 * np.pi) - np.pi
            np.testing.assert_allclose(pose, late, rtol=0, atol=1e-12)
        if velocity is not None:
            np.testing.assert_array_equal(velocity, nu)
    eta, nu = state(200)
    nu[1] = np.nan
    assert b.sample_channels(200, eta, nu) == ({"pose": None, "velocity": None}, int(_core.Status.NonFiniteInput))


def add_toy_channel(tree: pathlib.Path) -> None:
    """What a maintainer writes: the channel's registration line."""
    register(tree / CHANNELS, "a new channel: one line above", REGISTRATION)


@pytest.mark.slow
def test_a_toy_channel_is_one_line(tmp_path: pathlib.Path) -> None:
    tree, new, edited, lines = toy_tree(tmp_path, add_toy_channel, "channel")
    assert new == [] and edited == [CHANNELS] and lines == 1

    ran = build_and_run_toy(tmp_path, tree, ["test_allocations.cpp", "test_contract.cpp", "test_sensor.cpp"], TOY_CHECK)
    listed = listed_test_cases(tmp_path)
    assert "the real-time contract holds for every component" in listed
    assert "the toy heading channel is registered, named and samples psi at its own rate" in listed
    assert "the toy heading channel's samples are logged by the simulator as heading_measured" in listed
    assert "0 failed" in ran.stdout and "test cases:" in ran.stdout
