"""The sea, the sensing and the actuator parameters as structs of the one field list
(cpp/include/shipbs/sim/parameter_fields.hpp): each field round-trips Python <-> C++, reaches
shipbs.simulate, sweeps and TOML, is validated naming the field, and leaves a run
bit-identical when unused. The current's effect is checked against a NumPy computation."""

from __future__ import annotations

import math
import pickle

import metrics_numpy
import numpy as np
import pytest
import reference_numpy as ref
import shipbs
from shipbs import _core
from shipbs.sweep import sweep
from shipbs.sweep.config import ConfigError, parse
from shipbs.sweep.fields import ENVIRONMENT_FIELDS, FIELDS, STRUCT_FIELDS, WAVE_DRIFT_FIELDS, apply_fields

STRUCTS = (
    _core.OceanCurrentParams,
    _core.WaveMotionParams,
    _core.WaveDriftParams,
    shipbs.Environment,
    _core.ReferenceModelParams,
    _core.DropoutParams,
    _core.SensorChannelParams,
    _core.SensorParams,
    _core.ExtendedKalmanFilterParams,
    _core.PassiveObserverParams,
    _core.EstimatorConfig,
    _core.SensingConfig,
    _core.CyberShip2ActuatorParams,
    _core.ActuatorSystemParams,
)


def _other_value(v):
    """A value of the same kind as the default v, different from it."""
    if isinstance(v, bool):
        return not v
    if isinstance(v, int):
        return (v + 7) % 2**64  # a seed's default is DERIVED_SEED = 2**64 - 1
    if isinstance(v, float):
        return 0.5 * v + 0.3 if math.isfinite(v) else 3.5
    if isinstance(v, np.ndarray):
        return np.where(np.isfinite(v), 0.5 * v, 1.0) + np.arange(len(v)) * 0.5 + 0.125
    raise AssertionError(f"no other value for {v!r}")


def _leaves(struct, prefix=()):
    for name in struct.FIELDS:
        value = getattr(struct(), name)
        if hasattr(type(value), "FIELDS"):
            yield from _leaves(type(value), prefix + (name,))
        else:
            yield struct, prefix + (name,)


@pytest.mark.parametrize("cls", STRUCTS, ids=lambda c: c.__name__)
def test_every_field_round_trips_through_cpp_and_pickling(cls):
    for holder, path in _leaves(cls):
        p = cls()
        target = p
        for part in path[:-1]:
            target = getattr(target, part)  # a reference into p
        name = path[-1]
        default = getattr(target, name)
        if name in holder.CHOICES:
            value = next(c for c in holder.CHOICES[name] if c != default)
        else:
            value = _other_value(default)
        setattr(target, name, value)
        back = p
        for part in path:
            back = getattr(back, part)
        np.testing.assert_array_equal(back, value, err_msg=".".join(path))
        assert p != cls() and pickle.loads(pickle.dumps(p)) == p, path


def test_the_structs_are_reachable_from_simulation_config_and_its_flat_names():
    c = shipbs.SimulationConfig(current_speed=0.05, wave_significant_height=2.0, pose_dropout_period=30.0)
    assert c == shipbs.SimulationConfig(speed=0.05, significant_height=2.0, sensing_sensor_pose_dropout_period=30.0)
    assert c.environment.current.speed == 0.05 and c.environment.wave.significant_height == 2.0
    assert c.sensing.sensor.pose.dropout.period == 30.0
    assert c.actuators == shipbs.ActuatorSystemParams() and c.sensing.estimator == _core.EstimatorConfig()
    env = shipbs.Environment(current_speed=0.05, wave_spectrum="jonswap", wave_seed=3)  # the old keywords
    assert (env.current.speed, env.wave.spectrum, env.wave.seed) == (0.05, "jonswap", 3)
    assert shipbs.Environment.CHOICES == {} and _core.WaveMotionParams.CHOICES["spectrum"] == _core.WAVE_SPECTRA
    assert _core.EstimatorConfig.CHOICES["kind"] == ("ekf", "passive_observer")


def test_unused_defaults_leave_a_run_bit_identical():
    base = shipbs.simulate(duration=1.0)
    for kwargs in (
        {"environment": shipbs.Environment()},
        {"config": shipbs.SimulationConfig(environment=shipbs.Environment(), actuators=shipbs.ActuatorSystemParams())},
    ):
        r = shipbs.simulate(duration=1.0, **kwargs)
        for f in ("eta", "nu", "tau", "d_hat"):
            assert np.array_equal(getattr(r, f), getattr(base, f)), (kwargs, f)
    a = shipbs.simulate(duration=0.5, actuators=True)
    b = shipbs.simulate(duration=0.5, actuators=shipbs.ActuatorSystemParams())
    assert np.array_equal(a.tau_applied, b.tau_applied)


def _station_keeping(psi: float = 0.3) -> shipbs.Scenario:
    eta_d = np.array([0.0, 0.0, psi])
    t = np.array([0.0, 1000.0])
    reference = {"t": t, "eta": np.tile(eta_d, (2, 1)), "eta_dot": np.zeros((2, 3)), "eta_ddot": np.zeros((2, 3))}
    return shipbs.Scenario(eta0=eta_d, reference=reference, disturbance="zero", duration=80.0)


def test_a_constant_current_needs_the_force_numpy_predicts_to_hold_station():
    # At rest over ground in a constant current, nu_r = -R(psi) ' v_c and nu_r' = 0, so the
    # plant M nu_r' + (C + D)(nu_r) nu_r = tau needs tau = (C + D)(nu_r) nu_r (SPEC §13).
    V, beta, psi = 0.05, 1.0, 0.3
    env = shipbs.Environment(current_speed=V, current_direction=beta)
    r = shipbs.simulate(_station_keeping(psi), environment=env, dt=0.01, gains={"s1": 0.05, "s2": 0.05})
    nu_r = -ref.R(psi).T @ np.array([V * math.cos(beta), V * math.sin(beta), 0.0])
    expected = ref.Model().drift(nu_r)
    # tau chatters by ~3 % around its mean from sample to sample(the sign terms) : the mean of 2 s
    np.testing.assert_allclose(r.tau[-200:].mean(axis=0), expected, rtol=1e-5)
    assert np.abs(r.eta[-1] - [0.0, 0.0, psi]).max() < 1e-6 and np.abs(r.nu[-1]).max() < 1e-6
    calm = shipbs.simulate(_station_keeping(psi), dt=0.01, gains={"s1": 0.05, "s2": 0.05})
    assert np.abs(calm.tau[-200:]).max() < 1e-9 < np.abs(expected).min()


def test_a_mission_with_an_environment_equals_simulate_on_the_same_setup():
    from shipbs.mission.config import from_dict

    w = [[0.0, 0.0, 0.15], [5.0, 0.0, 0.15], [5.0, 5.0, 0.15]]
    cfg = from_dict(
        {
            "mission": {"mode": "trajectory", "dt": 0.01, "duration": 3.0},
            "route": {"waypoints": w},
            "environment": {
                "current": {"speed": 0.05, "direction": 2.0},
                "waves": {"significant_height": 2.0, "seed": 4},
            },
            "output": {"figure": False},
        }
    )
    from shipbs import mission

    m = mission.run(cfg)
    env = shipbs.Environment(current_speed=0.05, current_direction=2.0, wave_significant_height=2.0, wave_seed=4)
    sc = shipbs.Scenario(
        eta0=np.zeros(3),
        nu0=np.zeros(3),
        disturbance="zero",
        duration=3.0,
        reference=shipbs.WaypointTrajectory(np.array(w), turn_distance=1.0, ramp_time=10.0),
    )
    r = shipbs.simulate(sc, environment=env, dt=0.01)
    assert np.array_equal(r.eta, m.arrays["eta"]) and np.array_equal(r.tau, m.arrays["tau"])
    assert not np.array_equal(r.eta, shipbs.simulate(sc, dt=0.01).eta)


def test_environment_and_wave_drift_sweep_fields_come_from_the_field_lists():
    leaves = {
        "current_speed",
        "current_direction",
        "current_speed_amplitude",
        "current_direction_amplitude",
        "current_period",
        "wave_spectrum",
        "wave_significant_height",
        "wave_peak_frequency",
        "wave_scale",
        "wave_relative_damping",
        "wave_jonswap_gamma",
        "wave_rao",
        "wave_seed",
        "velocity_through_water",
    }
    assert set(ENVIRONMENT_FIELDS) == leaves
    assert set(WAVE_DRIFT_FIELDS) == {f"wave_drift_{k}" for k in ("mean", "std", "time_constant", "grid_dt", "seed")}
    assert set(STRUCT_FIELDS) <= set(FIELDS)


def test_a_sweep_row_with_environment_fields_equals_a_direct_simulate():
    fields = {
        "current_speed": 0.05,
        "current_direction": 1.2,
        "wave_significant_height": 2.0,
        "wave_spectrum": "jonswap",
        "wave_rao": [1.0, 1.0, 0.01],
        "velocity_through_water": True,
        "duration": 2.0,
    }
    res = sweep(runs=[fields, {"duration": 2.0}], after=1.0, progress=False)
    env = shipbs.Environment(
        current_speed=0.05,
        current_direction=1.2,
        wave_significant_height=2.0,
        wave_spectrum="jonswap",
        wave_rao=[1.0, 1.0, 0.01],
        velocity_through_water=True,
    )
    expected = metrics_numpy.summarize(shipbs.simulate(duration=2.0, environment=env), after=1.0)
    for k, value in expected.items():
        assert res.table[0][k] == pytest.approx(value, rel=1e-12, abs=1e-15), k
    assert res.table[0]["rms_pos_m"] != res.table[1]["rms_pos_m"]  # the current changed the run


def test_wave_drift_fields_add_the_seeded_load_to_the_disturbance():
    sc, kwargs = apply_fields(
        shipbs.paper_scenario(), {"wave_drift_mean": [0.5, 0.0, 0.1], "wave_drift_std": 0.2, "duration": 2.0}
    )
    assert isinstance(sc.disturbance, str) and sc.disturbance == "paper"  # the plant adds the drift
    paper = shipbs.PaperDisturbance(1.0)
    for seed in (3, 4):  # a drift seed left derived follows the run's seed
        own = _core.resolve_seed(_core.DERIVED_SEED, seed, "wave_drift")
        drift = shipbs.WaveDriftDisturbance(
            _core.WaveDriftParams(mean=[0.5, 0.0, 0.1], std=0.2, duration=3.0, seed=own)
        )
        plant = _core.SimulatedPlant(sc.vessel, paper, environment=kwargs["environment"], seed=seed)
        for x in np.linspace(0.0, 2.0, 9):
            np.testing.assert_array_equal(plant.disturbance_at(x), paper.at(x) + drift.at(x))
    r = shipbs.simulate(sc, **kwargs)
    assert r.summary["ok"] + r.summary["saturated"] == r.summary["samples"]


def test_a_sweeps_wave_drift_differs_between_run_seeds_unless_its_seed_is_given():
    """The drift's seed, left derived, follows the row's seed as the sensor noise does (before,
    every row of a sweep felt the same drift); an explicit wave_drift_seed holds it."""
    d = []
    for fields in ({"seed": 1}, {"seed": 2}, {"seed": 1, "wave_drift_seed": 9}, {"seed": 2, "wave_drift_seed": 9}):
        sc, kwargs = apply_fields(shipbs.paper_scenario(), {"wave_drift_std": 0.2, "duration": 3.0, **fields})
        assert kwargs["seed"] == fields["seed"]  # what the sweep gives simulate()
        d.append(shipbs.simulate(sc, **kwargs).d)
    assert not np.array_equal(d[0], d[1])
    np.testing.assert_array_equal(d[2], d[3])


def test_toml_sweep_with_environment_fields_runs_and_the_current_changes_the_result():
    doc = {
        "base": {"duration": 1.0, "wave_significant_height": 1.5, "wave_drift_std": 0.1},
        "grid": {"current_speed": [0.0, 0.08], "wave_spectrum": ["pierson_moskowitz", "jonswap"]},
    }
    kwargs, _ = parse(doc)
    res = sweep(**kwargs, progress=False)
    assert list(res.table["outcome"]) == ["ok"] * 4
    by_speed = {row["current_speed"]: row["peak_tau1"] for row in res.table if row["wave_spectrum"] == "jonswap"}
    assert by_speed[0.0] != by_speed[0.08]


@pytest.mark.parametrize(
    "doc,match",
    [
        ({"base": {"wave_spectrum": "bretschneider"}}, "base.wave_spectrum must be one of 'pierson_moskowitz'"),
        ({"base": {"velocity_through_water": 1}}, "base.velocity_through_water must be one of True, False"),
        ({"base": {"wave_seed": -1}}, r"base.wave_seed must be an integer in \[0, "),
        ({"base": {"current_speed": "fast"}}, "base.current_speed must be a number"),
        ({"grid": {"wave_rao": [[1, 2]]}}, r"grid.wave_rao\[0\] must be a number or a list of 3 numbers"),
    ],
)
def test_bad_environment_values_in_toml_name_the_key(doc, match):
    with pytest.raises(ConfigError, match=match):
        parse(doc)


def test_bad_environment_values_name_the_field_and_value():
    res = sweep(runs=[{"current_speed": -0.5, "duration": 0.1}], progress=False)
    row = res.table[0]
    assert row["outcome"] == "error" and "current.speed" in row["error"] and "-0.5" in row["error"]
    with pytest.raises(ValueError, match=r"environment.wave.peak_frequency must be > 0.*-1"):
        shipbs.simulate(duration=0.1, environment=shipbs.Environment(wave_peak_frequency=-1.0))
    with pytest.raises(ValueError, match=r"environment.wave.relative_damping \(lambda\) must be in \[0, 1\).*1.5"):
        shipbs.simulate(duration=0.1, environment=shipbs.Environment(wave_relative_damping=1.5))
    with pytest.raises(TypeError, match="wave.rao must be a number or an array"):
        shipbs.Environment(wave_rao="x")
    with pytest.raises(ValueError, match="wave_drift_time_constant must be > 0 and finite, got 0"):
        apply_fields(shipbs.paper_scenario(), {"wave_drift_time_constant": 0.0})
    with pytest.raises(TypeError, match="actuators must be a bool or a shipbs.ActuatorSystemParams"):
        shipbs.simulate(duration=0.1, actuators="yes")


def test_actuator_parameters_reach_simulate_and_are_checked():
    weak = shipbs.ActuatorSystemParams(tunnel_speed_max=20.0)
    a = shipbs.simulate(shipbs.lab_scenario(duration=2.0), actuators=weak)
    b = shipbs.simulate(shipbs.lab_scenario(duration=2.0), actuators=True)
    assert not np.array_equal(a.tau_applied, b.tau_applied)
    assert shipbs.ActuatorSystem(weak).actuators.params["tunnel_speed_max"] == 20.0
    # tunnel thrust at its 20 rev / s limit, by hand(SPEC §12) : 1.56822e-4 * 20 ^ 2 N
    np.testing.assert_allclose(
        shipbs.CyberShip2Actuators(weak.actuators).tau([0, 0, 0, 0, 20.0], [0, 0, 0])[1], 0.0627288
    )
    with pytest.raises(ValueError, match="tunnel_speed_max"):
        shipbs.simulate(duration=0.1, actuators=shipbs.ActuatorSystemParams(tunnel_speed_max=-1.0))


def test_a_sensing_config_in_the_simulation_config_equals_the_sensor_keywords():
    sensor = {"pose": {"rate": 50.0, "noise_std": 1e-3, "dropout": {"period": 1.0, "duration": 0.2}}}
    a = shipbs.simulate(duration=1.5, sensor=sensor, estimator="passive_observer")
    c = shipbs.sensing.sensing_config(sensor, "passive_observer", 1e-3, shipbs.cybership2())
    assert (c.enabled, c.estimator.kind, c.sensor.pose.rate, c.sensor.pose.dropout.period) == (
        True,
        "passive_observer",
        50.0,
        1.0,
    )
    b = shipbs.simulate(duration=1.5, config=shipbs.SimulationConfig(sensing=c))
    assert np.array_equal(a.eta, b.eta) and np.array_equal(a.nu_hat, b.nu_hat)
    with pytest.raises(ValueError, match="rate"):
        shipbs.sensing.sensing_config({"pose": {"rate": 300.0}}, "ekf", 1e-3, shipbs.cybership2())
