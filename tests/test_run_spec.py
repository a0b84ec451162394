"""RunSpec: the one run specification that simulate, simulate_many, sweeps and mission files
compile to; its option list is simulate()'s, and nonsensical combinations are refused once,
naming both fields."""

import inspect

import numpy as np
import pytest
import shipbs
from shipbs import RunSpec, run_spec
from shipbs.sweep.fields import apply_fields
from shipbs.sweep.fields import run_spec as sweep_run_spec

SHORT = {"duration": 0.5, "dt": 0.01}


def test_the_options_are_simulates_keywords_with_its_defaults():
    params = inspect.signature(shipbs.simulate).parameters
    keywords = {n: p.default for n, p in params.items() if p.kind is inspect.Parameter.KEYWORD_ONLY}
    assert list(keywords) == list(run_spec.OPTIONS)
    for name, default in keywords.items():
        assert run_spec.OPTIONS[name] == default, name
    assert params["controller"].default == RunSpec().controller


def test_a_spec_runs_as_simulate_bit_for_bit_and_simulate_many_takes_it():
    spec = RunSpec.of(shipbs.Scenario(), "singular", noise_std=1e-3, seed=4, **SHORT)
    direct = shipbs.simulate(shipbs.Scenario(), "singular", noise_std=1e-3, seed=4, **SHORT)
    via = shipbs.simulate_spec(spec)
    for field in ("eta", "tau", "d_hat"):
        np.testing.assert_array_equal(getattr(via, field), getattr(direct, field))
    [scored] = shipbs.simulate_many([spec], traces=True)
    np.testing.assert_array_equal(scored.trace.eta, direct.eta)
    # simulate_many's common options apply on top of a RunSpec item too
    [other] = shipbs.simulate_many([spec], traces=True, seed=5)
    assert not np.array_equal(other.trace.eta, direct.eta)
    assert spec.options() == {"noise_std": 1e-3, "seed": 4, **SHORT}


def test_a_sweep_row_and_a_mission_are_runspecs():
    spec = sweep_run_spec(shipbs.Scenario(duration=0.5), {"k1": 0.1, "dt": 0.01, "controller": "traditional"})
    assert isinstance(spec, RunSpec) and spec.controller == "traditional" and spec.dt == 0.01
    sc, kwargs = apply_fields(shipbs.Scenario(duration=0.5), {"k1": 0.1, "dt": 0.01, "controller": "traditional"})
    np.testing.assert_array_equal(shipbs.simulate_spec(spec).eta, shipbs.simulate(sc, **kwargs).eta)


def test_an_unknown_option_is_refused_by_name():
    with pytest.raises(TypeError, match="unknown run option.*noise_sd"):
        RunSpec.of(noise_sd=1e-3)
    with pytest.raises(TypeError, match=r"runs\[1\]: unknown run option.*dtt"):
        shipbs.simulate_many([shipbs.Scenario(), (shipbs.Scenario(), {"dtt": 0.01})])


@pytest.mark.parametrize(
    "options, first, second",
    [
        ({"sensor": {"pose": {"rate": 50}}, "noise_std": 1e-3}, "noise_std", "sensor"),
        ({"estimator": "ekf", "wrap_heading": True}, "wrap_heading", "sensor"),
        ({"sensor": {"pose": {"rate": 50}}, "noise_generator": "standard"}, "noise_generator", "sensor"),
        ({"controller": None, "limits": {"magnitude": 5.0}}, "limits", "Controller"),
        ({"controller": None, "gains": "robust"}, "gains", "Controller"),
    ],
)
def test_a_combination_that_makes_no_sense_is_refused_naming_both_fields(options, first, second):
    if options.get("controller", "") is None:
        options = {**options, "controller": shipbs.make_controller()}
    for build in (lambda: RunSpec.of(**options), lambda: shipbs.simulate(**options, duration=0.01)):
        with pytest.raises(ValueError) as e:
            build()
        assert first in str(e.value) and second in str(e.value)


def test_a_sensor_with_noise_generator_was_silently_unused():
    """The combination refused above did nothing before: the sensor draws its own noise."""
    kw = {"sensor": {"pose": {"rate": 50, "noise_std": 1e-3}}, "estimator": "ekf", **SHORT}
    a = shipbs.simulate(**kw)
    with pytest.raises(ValueError, match="noise_generator"):
        shipbs.simulate(**kw, noise_generator="standard")
    assert a.summary["samples"] > 0


def test_replace_checks_again_and_types_are_checked_once():
    spec = RunSpec.of(**SHORT)
    assert spec.replace(seed=3).seed == 3
    with pytest.raises(ValueError, match="noise_std.*sensor"):
        spec.replace(noise_std=1e-3, sensor={"pose": {}})
    with pytest.raises(TypeError, match="scenario must be a shipbs.Scenario"):
        RunSpec.of("paper")
    with pytest.raises(TypeError, match="plant must be a VesselModel"):
        RunSpec.of(plant="cs2")


def test_a_callable_disturbance_keeps_the_controllers_name():
    """The grid check's loop variable overwrote the controller's name in the result."""
    r = shipbs.simulate(shipbs.Scenario(disturbance=lambda t: np.zeros(3)), "traditional", duration=0.05)
    assert r.controller == "traditional"
