"""The composition gives the estimators' wave filters the sea's w0 and lambda (and the EKF the
sea's wave_std) unless the user set them (docs/sensing.md, "Wave model from the sea")."""

import math

import numpy as np
import pytest
import shipbs
from shipbs import _core, simulation
from shipbs.run_spec import RunSpec

SENSOR = {"pose": {"rate": 50, "noise_std": 1e-3}}


def sea(peak_frequency: float, spectrum: str = "pierson_moskowitz", height: float = 2.5) -> _core.Environment:
    env = _core.Environment()
    env.wave.spectrum = spectrum
    env.wave.significant_height = height
    env.wave.peak_frequency = peak_frequency
    env.wave.rao = [1.0, 0.5, 0.2]
    return env


def used(estimator: object, env: _core.Environment) -> _core.SensingConfig:
    """The C++ SensingConfig a simulate() run of these arguments is given."""
    spec = RunSpec.of(None, "nonsingular", sensor=SENSOR, estimator=estimator, environment=env, duration=1.0)
    return simulation.prepare(spec).cfg.sensing


@pytest.mark.parametrize("kind", ["ekf", "passive_observer"])
def test_the_seas_peak_frequency_reaches_the_estimators(kind: str) -> None:
    for w0 in (0.6, 0.9):
        c = used({"kind": kind, "wave_filter": True}, sea(w0))
        # Froude scaling at 1:70 by hand; Pierson-Moskowitz's lambda is 0.26 (wave_motion.hpp)
        for p in (c.estimator.ekf, c.estimator.observer):
            np.testing.assert_allclose(p.wave_frequency, np.full(3, w0 * math.sqrt(70.0)), rtol=1e-12)
            np.testing.assert_allclose(p.wave_damping, np.full(3, 0.26), rtol=1e-12)


def test_the_ekf_wave_std_is_the_seas_motion_std() -> None:
    env = sea(0.6, "jonswap")
    c = used({"kind": "ekf", "wave_filter": True}, env)
    # the stationary std of the simulator's own wave motion, measured on a long sample
    motion = _core.WaveMotion(0.02, env.wave).sample(2**18)
    np.testing.assert_allclose(c.estimator.ekf.wave_std[:2], motion.std(axis=0)[:2], rtol=0.05)
    assert c.estimator.ekf.wave_std[2] == pytest.approx(0.2 * c.estimator.ekf.wave_std[0], rel=1e-12)


def test_an_explicit_value_is_kept() -> None:
    c = used({"kind": "ekf", "wave_filter": True, "wave_frequency": 4.0, "wave_std": [0.01, 0.01, 0.0]}, sea(0.6))
    np.testing.assert_array_equal(c.estimator.ekf.wave_frequency, np.full(3, 4.0))
    np.testing.assert_array_equal(c.estimator.ekf.wave_std, [0.01, 0.01, 0.0])
    np.testing.assert_allclose(c.estimator.ekf.wave_damping, np.full(3, 0.26), rtol=1e-12)  # not given: the sea's


def test_calm_water_keeps_the_defaults() -> None:
    defaults = shipbs.sensing.DEFAULTS
    for env in (_core.Environment(), sea(0.6, height=0.0)):
        c = used({"kind": "passive_observer", "wave_filter": True}, env)
        np.testing.assert_array_equal(
            c.estimator.observer.wave_frequency, defaults["passive_observer"]["wave_frequency"]
        )
        np.testing.assert_array_equal(c.estimator.ekf.wave_std, defaults["ekf"]["wave_std"])


def test_every_entry_point_records_the_seas_values() -> None:
    env = sea(0.9)
    expected = [0.9 * math.sqrt(70.0)] * 3
    estimator = {"kind": "ekf", "wave_filter": True}
    r = shipbs.simulate(duration=0.5, sensor=SENSOR, estimator=estimator, environment=env, fields=["eta"])
    np.testing.assert_allclose(r.config["sensing"]["estimator"]["wave_frequency"], expected, rtol=1e-12)
    [scored] = shipbs.simulate_many(
        [shipbs.Scenario(duration=0.5)], traces=True, sensor=SENSOR, estimator=estimator, environment=env
    )
    assert scored.trace is not None
    np.testing.assert_allclose(scored.trace.config["sensing"]["estimator"]["wave_frequency"], expected, rtol=1e-12)
