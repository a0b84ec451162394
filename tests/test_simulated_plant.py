"""The simulated plant (C++ SimulatedPlant, bound as _core.SimulatedPlant) and the ROS plant
node's SimulatedVessel that wraps it: driven by a simulator run's recorded applied wrench, they
give that run's plant state and measurements bit for bit, in a sea with everything on (sensor
noise, current, waves, speed log, wave drift); the environment's wave drift is the mission's
drift disturbance; a failed sample changes nothing."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import shipbs
from shipbs import _core, sensing
from shipbs.ros import parameters
from shipbs.ros.vessel import SimulatedVessel

DT, SEED, DURATION = 0.02, 11, 4.0
SENSOR = {"pose": {"rate": 25, "noise_std": 1e-3}, "velocity": {"rate": 50, "noise_std": 1e-3}}
DRIFT = {"mean": [1.0, -0.5, 0.1], "std": [0.5, 0.5, 0.05], "time_constant": 2.0, "duration": DURATION + 1.0}


def _sea(drift: bool = True) -> _core.Environment:
    env = shipbs.Environment(
        current_speed=0.05, current_direction=2.0, wave_significant_height=2.0, velocity_through_water=True
    )
    if drift:
        env.wave_drift = _core.WaveDriftParams(**DRIFT)
    return env


def _run(env, **kw):
    sc = shipbs.paper_scenario()
    return sc, shipbs.simulate(sc, dt=DT, duration=DURATION, environment=env, seed=SEED, **kw)


def _replay(measure, advance, state, tau):
    """The plant fed the run's applied wrench sample by sample: (eta, nu, pose, velocity) per sample."""
    rows: dict[str, list] = {"eta": [], "nu": [], "pose": [], "velocity": []}
    nan = np.full(3, np.nan)
    for k in range(len(tau)):
        eta, nu = state()
        rows["eta"].append(eta)
        rows["nu"].append(nu)
        p, v, _ = measure()
        rows["pose"].append(nan if p is None else p)
        rows["velocity"].append(nan if v is None else v)
        advance(tau[k])
    return {k: np.array(v) for k, v in rows.items()}


def _same_as_run(rows, r):
    assert rows["eta"].tobytes() == r.eta.tobytes() and rows["nu"].tobytes() == r.nu.tobytes()
    assert rows["pose"].tobytes() == r.eta_measured.tobytes()
    assert rows["velocity"].tobytes() == r.nu_measured.tobytes()


def _bound_plant(sc, env, **kw):
    plant = _core.SimulatedPlant(sc.vessel, _core.PaperDisturbance(), dt=DT, environment=env, seed=SEED, **kw)
    plant.reset(sc.eta0, sc.nu0)
    return plant


def _replay_plant(plant, tau):
    return _replay(plant.measure, plant.advance, lambda: (plant.eta, plant.nu), tau)


def _replay_vessel(vessel, tau):
    return _replay(vessel.sample, vessel.advance, lambda: (vessel.eta, vessel.nu), tau)


def _vessel(sc, env):
    cfg = sensing.sensing_config(SENSOR, "ekf", DT, sc.vessel, env.wave)
    return SimulatedVessel(sc.vessel, _core.PaperDisturbance(), cfg, DT, sc.eta0, sc.nu0, environment=env, seed=SEED)


def test_the_plant_and_the_vessel_replay_a_run_with_sensor_current_waves_and_drift_bit_for_bit():
    env = _sea()
    sc, r = _run(env, sensor=SENSOR, estimator="ekf")
    cfg = sensing.sensing_config(SENSOR, "ekf", DT, sc.vessel, env.wave)
    _same_as_run(_replay_plant(_bound_plant(sc, env, sensing=cfg), r.tau_applied), r)
    # the ROS plant node's vessel: the same (the old Python re-implementation had no wave drift)
    _same_as_run(_replay_vessel(_vessel(sc, env), r.tau_applied), r)


def test_measure_channels_gives_every_channel_as_measure_does_and_as_the_run_logged_it():
    # Two twin plants fed the run's applied wrench: one through measure_channels, one through
    # measure; the run's <value>_measured logs as a third reading (NaN where no sample arrived).
    env = _sea()
    sensor = {**SENSOR, "pose": {**SENSOR["pose"], "dropout": {"period": 1.0, "start": 0.5, "duration": 0.1}}}
    sc, r = _run(env, sensor=sensor, estimator="ekf")
    cfg = sensing.sensing_config(sensor, "ekf", DT, sc.vessel, env.wave)
    a, b = _bound_plant(sc, env, sensing=cfg), _bound_plant(sc, env, sensing=cfg)
    logged = {"pose": r.eta_measured, "velocity": r.nu_measured}
    assert list(_core.SENSOR_CHANNELS) == list(logged)
    statuses = set()
    for k, tau in enumerate(r.tau_applied):
        channels, status = a.measure_channels()
        pose, velocity, expected_status = b.measure()
        assert list(channels) == list(_core.SENSOR_CHANNELS) and status == expected_status
        statuses.add(status)
        for name, expected in (("pose", pose), ("velocity", velocity)):
            got = channels[name]
            assert (got is None) == (expected is None) and (got is None or got.tobytes() == expected.tobytes())
            assert (np.full(3, np.nan) if got is None else got).tobytes() == logged[name][k].tobytes()
        assert a.advance(tau) == b.advance(tau) == _core.Status.Ok
    assert statuses == {_core.Status.Ok, _core.Status.PoseDropout}  # the dropouts are seen
    # without a sensor: the full state, every sample, in every channel it fills
    full = _bound_plant(sc, env)
    channels, status = full.measure_channels()
    assert status == _core.Status.Ok and all(channels[c] is not None for c in ("pose", "velocity"))


def test_the_plant_replays_a_run_with_the_full_state_noise_bit_for_bit():
    env = _sea()
    for generator in ("ziggurat", "standard"):
        fields = ["eta", "nu", "tau_applied", "eta_measured", "nu_measured"]
        sc, r = _run(env, noise_std=0.01, noise_generator=generator, wrap_heading=True, fields=fields)
        plant = _bound_plant(
            sc, env, noise_eta_std=0.01, noise_nu_std=0.01, noise_generator=generator, wrap_measured_heading=True
        )
        _same_as_run(_replay_plant(plant, r.tau_applied), r)


def test_the_environments_wave_drift_is_the_drift_disturbance_added_to_the_plants():
    # Independent of SimulatedPlant: the drift as the disturbance a mission builds (its seed derived
    # from the run's by hand) gives the same run, its logged d included; and the drift is felt.
    env, calm = _sea(), _sea(drift=False)
    _, r = _run(env, sensor=SENSOR, estimator="ekf")
    seed = _core.resolve_seed(_core.DERIVED_SEED, SEED, "wave_drift")
    drift = _core.WaveDriftDisturbance(_core.WaveDriftParams(**DRIFT, seed=seed))
    paper = _core.PaperDisturbance()
    sc = shipbs.paper_scenario().replace(disturbance=_core.SumDisturbance(paper, drift))
    r_sum = shipbs.simulate(sc, dt=DT, duration=DURATION, environment=calm, seed=SEED, sensor=SENSOR, estimator="ekf")
    assert r.eta.tobytes() == r_sum.eta.tobytes() and r.d.tobytes() == r_sum.d.tobytes()
    t = r.t[::7]
    expected = np.array([np.asarray(paper.at(s)) + np.asarray(drift.at(s)) for s in t])
    assert np.array_equal(r.d[::7], expected)
    _, r_calm = _run(calm, sensor=SENSOR, estimator="ekf")
    assert np.abs(r_calm.eta - r.eta).max() > 1e-3
    # a plant without the drift does not replay the run (the old SimulatedVessel's case)
    sc0 = shipbs.paper_scenario()
    cfg = sensing.sensing_config(SENSOR, "ekf", DT, sc0.vessel, calm.wave)
    rows = _replay_plant(_bound_plant(sc0, calm, sensing=cfg), r.tau_applied)
    assert np.abs(rows["eta"] - r.eta).max() > 1e-3


def test_a_failed_sample_changes_neither_the_state_nor_the_time():
    sc = shipbs.paper_scenario()
    plant = _bound_plant(sc, _sea())
    plant.measure()
    eta, nu, t = plant.eta, plant.nu, plant.t
    assert plant.advance([np.nan, 0.0, 0.0]) == _core.Status.NonFiniteInput
    assert plant.eta.tobytes() == eta.tobytes() and plant.nu.tobytes() == nu.tobytes() and plant.t == t
    assert plant.advance([1.0, 0.0, 0.0]) == _core.Status.Ok and plant.k == 1 and plant.t == DT
    vessel = _vessel(sc, _sea())
    with pytest.raises(ValueError, match="non-finite"):
        vessel.advance([np.inf, 0.0, 0.0])
    assert vessel.t == 0.0 and vessel.eta.tobytes() == np.asarray(sc.eta0, dtype=float).tobytes()


def test_a_bad_plant_configuration_is_named():
    sc = shipbs.paper_scenario()
    env = _sea()
    env.wave_drift.time_constant = -1.0
    with pytest.raises(ValueError, match=r"environment\.wave_drift\.time_constant.*-1"):
        _core.SimulatedPlant(sc.vessel, _core.PaperDisturbance(), dt=DT, environment=env)
    with pytest.raises(TypeError, match="disturbance"):
        _core.SimulatedPlant(sc.vessel, None, dt=DT)
    with pytest.raises(TypeError, match="no field 'dtt'"):
        _core.SimulatedPlant(sc.vessel, _core.PaperDisturbance(), dtt=DT)


def test_the_plant_nodes_wave_drift_parameters_reach_its_plant():
    values = {"rate": 1.0 / DT, "seed": SEED, "disturbance": "zero", "environment.wave_drift.mean": [0.3, 0.2, 0.0]}
    vessel = parameters.build_plant(parameters.configure("plant", values))
    assert parameters.plant_defaults()["environment.wave_drift.seed"] == parameters.ROS_DERIVED_SEED
    seed = _core.resolve_seed(_core.DERIVED_SEED, SEED, "wave_drift")
    drift = _core.WaveDriftDisturbance(_core.WaveDriftParams(mean=[0.3, 0.2, 0.0], seed=seed))
    for t in (0.0, 0.7, 3.3):
        assert np.array_equal(vessel.plant.disturbance_at(t), drift.at(t))
    assert np.array_equal(vessel.disturbance_now(), [0.3, 0.2, 0.0])
    with pytest.raises(ValueError, match="environment.wave_drift.grid_dt"):
        parameters.configure("plant", {"environment.wave_drift.grid_dt": 0.0})


def test_a_missions_wave_drift_reaches_the_plant_node(tmp_path):
    from shipbs.mission.config import load
    from shipbs.mission.runner import prepare

    base = (Path(__file__).parents[1] / "examples" / "missions" / "trajectory_waypoints.toml").read_text()
    path = tmp_path / "drift.toml"
    path.write_text(base + "\n[environment.wave_drift]\nmean = [0.3, 0.2, 0.0]\nstd = [0.1, 0.1, 0.02]\n")
    _, plant = parameters.mission_parameters(str(path))
    vessel = parameters.build_plant(parameters.configure("plant", plant))
    mission = prepare(load(str(path)))  # no paper_scale: its plant feels zero plus the environment's drift
    drift = _core.WaveDriftDisturbance(mission.environment.wave_drift)
    assert mission.environment.wave_drift.duration == mission.duration + 1.0
    for t in np.linspace(0.0, mission.duration, 9):
        assert np.array_equal(vessel.plant.disturbance_at(t), mission.disturbance.at(t) + drift.at(t))
