"""Missions (SPEC §13): the goals of docs/missions.md measured on the goal route, the wave
spectrum of the wave-motion model, and the mission files."""

from __future__ import annotations

import copy
import json
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from scipy import signal
from shipbs import _core, mission
from shipbs.mission.config import from_dict
from shipbs.studies import missions as study

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples" / "missions"
GOAL = EXAMPLES / "route_current_alos.toml"
CONTROLLERS = ("traditional", "singular", "nonsingular", "paper_literal")
LIMITS = np.array([8.0, 2.5, 2.0])


def goal(mode: str = "path_following", method: str = "alos") -> mission.MissionConfig:
    # Starts off the route: (47) is singular where z1 = 0.
    return study.goal_config(mode, method)


def test_the_study_goal_is_the_example_file() -> None:
    assert from_dict(copy.deepcopy(study.GOAL)).sections == mission.load(GOAL).sections


def test_goal_route_is_cybership2_scale_with_right_angle_turns() -> None:
    w = mission.load(GOAL).waypoints
    legs = np.diff(w[:, :2], axis=0)
    headings = np.arctan2(legs[:, 1], legs[:, 0])
    assert len(w) >= 4 and np.all((w[:-1, 2] >= 0.1) & (w[:-1, 2] <= 0.2))
    assert np.allclose(np.abs(np.angle(np.exp(1j * np.diff(headings)))), np.pi / 2)
    cur = mission.load(GOAL)["current"]
    assert cur["speed"] == 0.05 and abs(np.sin(cur["direction"] - headings[0])) == pytest.approx(1.0)


def test_los_shows_the_crab_offset_that_ilos_and_alos_remove() -> None:
    steady = {m: mission.run(goal(method=m)).metrics["steady_cross_track"] for m in ("los", "ilos", "alos")}
    # Plain LOS: in steady state U sin(psi - pi_h) cancels the cross current V, so
    # y_e / sqrt(Delta^2 + y_e^2) = V / U: y_e = Delta (V/U) / sqrt(1 - (V/U)^2) (by hand).
    V, U, delta = 0.05, 0.15, 1.0
    crab = delta * (V / U) / math.sqrt(1.0 - (V / U) ** 2)
    for leg in (0, 2):  # the legs across the current
        assert steady["los"][leg] == pytest.approx(crab, rel=0.02)
    for m in ("ilos", "alos"):
        assert max(steady[m]) < 0.01, (m, steady[m])
    assert min(steady["los"][0], steady["los"][2]) > 30 * max(steady["ilos"] + steady["alos"])


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_every_controller_completes_the_trajectory_mission(controller: str) -> None:
    r = mission.run(goal("trajectory"), controller=controller)
    m = r.metrics
    assert m["only_ok_or_saturated"], m["status_counts"]
    assert not m["plant_diverged"]
    assert np.all(np.abs(r.arrays["tau"]) <= LIMITS + 1e-12)
    assert np.linalg.norm(r.arrays["eta"][-1, :2] - r.config.waypoints[-1, :2]) < 0.01
    assert max(m["steady_cross_track"]) < 0.01


# The lab-day missions (every piece on at once) are measured against their own goals by
# shipbs.studies.lab_day and tests/test_lab_day.py (docs/lab_day.md), not against these.
GOAL_EXAMPLES = [p for p in sorted(EXAMPLES.glob("*.toml")) if not p.stem.startswith("lab_day_")]
PATH_FOLLOWING_EXAMPLES = [p for p in GOAL_EXAMPLES if mission.load(p)["mission"]["mode"] == "path_following"]


@pytest.mark.parametrize("controller", CONTROLLERS)
@pytest.mark.parametrize("path", PATH_FOLLOWING_EXAMPLES, ids=lambda p: p.stem)
def test_every_law_completes_every_path_following_example(controller: str, path: pathlib.Path) -> None:
    r = mission.run(mission.load(path), controller=controller)
    assert r.metrics["only_ok_or_saturated"], r.metrics["status_counts"]
    assert r.metrics["finished"] and not r.metrics["plant_diverged"]
    assert max(r.metrics["steady_cross_track"]) < 0.01
    # "auto": the virtual target for the singular law only
    assert r.metrics["path_position"] == ("virtual_target" if controller == "singular" else "measured")


@pytest.mark.parametrize("method", ("ilos", "alos"))
def test_the_singular_law_meets_the_cross_track_goal_behind_the_virtual_target(method: str) -> None:
    r = mission.run(goal(method=method), controller="singular")
    assert r.metrics["only_ok_or_saturated"], r.metrics["status_counts"]
    assert r.metrics["finished"] and max(r.metrics["steady_cross_track"]) < 0.01
    assert np.all(np.abs(r.arrays["tau"]) <= LIMITS + 1e-12)


def test_singular_law_cannot_follow_the_measured_position_reference() -> None:
    # With position = "measured" eta_d holds z1 = 0 in x, y; (47)'s alpha' has |z1|^(gamma - 1).
    cfg = goal()
    cfg["guidance"]["position"] = "measured"
    r = mission.run(cfg, controller="singular", duration=5.0)
    assert set(r.metrics["status_counts"]) == {"NonFiniteOutput"}


def test_a_virtual_target_removes_the_los_crab_offset_so_auto_keeps_it_for_the_others() -> None:
    # Behind the virtual target every law tracks a position: plain LOS no longer crabs (measured
    # 5e-6 m on leg 1 against 0.35 m), the contrast that ILOS/ALOS exist for is gone.
    cfg = goal(method="los")
    cfg["guidance"]["position"] = "virtual_target"
    steady = mission.run(cfg).metrics["steady_cross_track"]
    assert max(steady) < 0.01
    assert mission.run(goal(method="los")).metrics["steady_cross_track"][0] > 0.3


def _spectrum_by_hand(w: np.ndarray, kind: str, Hs: float, w0: float, gamma: float = 3.3) -> np.ndarray:
    pm = 5.0 / 16.0 * Hs**2 * w0**4 / w**5 * np.exp(-1.25 * (w0 / w) ** 4)
    if kind == "pierson_moskowitz":
        return pm
    s = np.where(w <= w0, 0.07, 0.09)
    return (1 - 0.287 * np.log(gamma)) * pm * gamma ** np.exp(-((w - w0) ** 2) / (2 * s**2 * w0**2))


@pytest.mark.parametrize("kind", ("pierson_moskowitz", "jonswap"))
def test_wave_spectra_match_the_formulas_and_hold_hs(kind: str) -> None:
    w = np.linspace(0.05, 6.0, 20000)
    S = _core.wave_spectrum(w, spectrum=kind, significant_height=3.0, peak_frequency=0.7)
    assert np.allclose(S, _spectrum_by_hand(w, kind, 3.0, 0.7), rtol=1e-12, atol=0)
    assert 4 * math.sqrt(np.trapezoid(S, w)) == pytest.approx(3.0, rel=0.02)  # H_s = 4 sqrt(m0)
    assert w[np.argmax(S)] == pytest.approx(0.7, rel=1e-3)


@pytest.mark.parametrize("kind", ("pierson_moskowitz", "jonswap"))
def test_wave_motion_spectrum_peaks_at_w0_with_the_chosen_height(kind: str) -> None:
    Hs, w0, scale, h = 2.5, 0.6, 70.0, 0.02
    waves = _core.WaveMotionParams(spectrum=kind, significant_height=Hs, peak_frequency=w0, scale=scale)
    ms = _core.wave_model_scale(waves)
    wave = _core.WaveMotion(h, waves, rao=[1.0, 0.0, 0.0], seed=11)
    y = wave.sample(2**20)[:, 0]
    f, P = signal.welch(y, fs=1.0 / h, nperseg=2**13)
    omega, S = 2 * np.pi * f, P / (2 * np.pi)  # one-sided, per rad/s
    w0_model = w0 * math.sqrt(scale)
    assert ms["peak_frequency"] == pytest.approx(w0_model)
    assert omega[np.argmax(S)] == pytest.approx(w0_model, rel=0.04)
    # The lambda-model's spectrum equals S_max = sigma^2 at w0 (Froude-scaled by hand).
    s_max = _spectrum_by_hand(np.array([w0]), kind, Hs, w0)[0] / scale**2.5
    assert ms["sigma"] ** 2 == pytest.approx(s_max)
    assert S.max() == pytest.approx(s_max, rel=0.15)
    # Its variance is pi lambda w0 sigma^2 (integral of |h(jw)|^2): H_s = 4 std.
    hs_model = 4 * math.sqrt(math.pi * ms["lambda"] * w0_model * s_max)
    assert 4 * y.std() == pytest.approx(hs_model, rel=0.03)
    # Against the chosen H_s: JONSWAP (lambda fitted to gamma, (S-11)) holds the spectrum's m0,
    # 4 sqrt(m0) = 1.001 H_s at gamma = 3.3; PM with SPEC's lambda = 0.26 is 8 % high (the
    # variance-matching lambda would be e^(5/4) / (5 pi) = 0.222).
    expected = 1.001 if kind == "jonswap" else 1.082
    assert 4 * y.std() / (Hs / scale) == pytest.approx(expected, rel=0.03)


def _mss_jonswap(w: np.ndarray, Hs: float, w0: float, gamma: float) -> np.ndarray:
    """MSS waveSpectrum.m, case 7 (JONSWAP with the DNV correction), as printed there."""
    g = 9.81
    alpha = (5 / 16) * Hs**2 * w0**4 / g**2
    sigma = np.where(w < w0, 0.07, 0.09)
    S1 = alpha * g**2 * w**-5.0 * np.exp(-(5 / 4) * (w0 / w) ** 4)
    S2 = gamma ** np.exp(-((w - w0) ** 2) / (2 * (sigma * w0) ** 2))
    return (1 - 0.287 * np.log(gamma)) * S1 * S2


@pytest.mark.parametrize("gamma", (1.0, 1.5, 2.0, 3.3, 5.0, 7.0))
def test_jonswap_lambda_holds_the_spectrum_variance_for_every_gamma(gamma: float) -> None:
    # m0 by an independent quadrature of MSS's form; the lambda-model's variance is
    # pi lambda w0 S(w0) (the integral of |h(jw)|^2 with a one-sided unit input), so the model
    # holds m0, and H_s = 4 sqrt(m0), when lambda = m0 / (pi w0 S(w0)). Before: lambda = 0.10
    # for every gamma, 4 sigma / H_s from 0.67 (gamma = 1) to 1.18 (gamma = 7).
    from scipy.integrate import quad

    Hs, w0, scale = 2.5, 0.6, 70.0
    pieces = ((0.2 * w0, w0), (w0, 3 * w0), (3 * w0, math.inf))  # below 0.2 w0: S < e^-780
    m0 = sum(quad(lambda w: _mss_jonswap(np.array([w]), Hs, w0, gamma)[0], a, b, limit=400)[0] for a, b in pieces)
    waves = _core.WaveMotionParams(
        spectrum="jonswap", significant_height=Hs, peak_frequency=w0, scale=scale, jonswap_gamma=gamma
    )
    ms = _core.wave_model_scale(waves)
    s_max = _mss_jonswap(np.array([w0]), Hs, w0, gamma)[0]
    assert ms["lambda"] == pytest.approx(m0 / (math.pi * w0 * s_max), rel=1e-8)
    # Model scale: the variance pi lambda w0_m sigma_m^2 is m0 / scale^2 (Froude).
    variance = math.pi * ms["lambda"] * ms["peak_frequency"] * ms["sigma"] ** 2
    assert variance == pytest.approx(m0 / scale**2, rel=1e-8)
    # So 4 sigma / H_s is the DNV form's own 4 sqrt(m0) / H_s: within 1 % for gamma in [1, 7].
    assert 4 * math.sqrt(variance) / (Hs / scale) == pytest.approx(1.0, abs=0.01)


def test_jonswap_simulated_wave_height_is_the_chosen_one_at_the_ends_of_gamma() -> None:
    # The simulated process itself, over many seeds at once (it starts stationary): 4 std / H_s.
    Hs, w0, scale, h = 2.5, 0.6, 70.0, 0.05
    for gamma in (1.0, 7.0):
        waves = _core.WaveMotionParams(
            spectrum="jonswap", significant_height=Hs, peak_frequency=w0, scale=scale, jonswap_gamma=gamma
        )
        y = np.concatenate(
            [_core.WaveMotion(h, waves, rao=[1.0, 0.0, 0.0], seed=s).sample(400)[::20, 0] for s in range(1, 401)]
        )
        assert 4 * y.std() / (Hs / scale) == pytest.approx(1.0, abs=0.04)  # 8000 draws: 1.6 % std error


@pytest.mark.parametrize("kind", ("pierson_moskowitz", "jonswap"))
def test_wave_motion_starts_stationary(kind: str) -> None:
    # At t = 0, over many seeds, the output's variance is the stationary one of
    # h(s) = 2 lambda w0 sigma s / (s^2 + 2 lambda w0 s + w0^2) with a one-sided unit input:
    # the integral of |h(jw)|^2 over w > 0, pi lambda w0 sigma^2 (derived by hand: the integral
    # of w^2 / ((w0^2 - w^2)^2 + (2 lambda w0 w)^2) is pi / (4 lambda w0)). Before: 0 at t = 0.
    Hs, w0, scale, h = 2.0, 0.8, 70.0, 0.02
    waves = _core.WaveMotionParams(spectrum=kind, significant_height=Hs, peak_frequency=w0, scale=scale)
    ms = _core.wave_model_scale(waves)
    stationary = math.pi * ms["lambda"] * ms["peak_frequency"] * ms["sigma"] ** 2
    first = np.array([_core.WaveMotion(h, waves, rao=[1.0, 0.5, 0.0], seed=s).sample(26) for s in range(1, 8001)])
    for k in (0, 1, 25):  # t = 0, one sample, half a second: the same variance
        var = first[:, k, 0].var()
        assert var == pytest.approx(stationary, rel=0.06)  # 8000 seeds: 1.6 % std error
        assert first[:, k, 1].var() == pytest.approx(0.25 * stationary, rel=0.06)  # rao 0.5
        assert abs(first[:, k, 0].mean()) < 4 * math.sqrt(stationary / 8000)


def test_wave_motion_is_seeded_and_reproducible() -> None:
    a = _core.WaveMotion(0.02, significant_height=2.0, seed=5).sample(500)
    b = _core.WaveMotion(0.02, significant_height=2.0, seed=5).sample(500)
    c = _core.WaveMotion(0.02, significant_height=2.0, seed=6).sample(500)
    assert np.array_equal(a, b) and not np.array_equal(a, c)


@pytest.mark.parametrize("path", GOAL_EXAMPLES, ids=lambda p: p.stem)
def test_every_example_mission_runs(path: pathlib.Path) -> None:
    r = mission.run_file(path)
    assert r.metrics["only_ok_or_saturated"], r.metrics["status_counts"]
    assert not r.metrics["plant_diverged"]
    if "steady_cross_track" in r.metrics:
        assert max(r.metrics["steady_cross_track"]) < 0.01


@pytest.mark.slow
def test_study_quick_returns_its_tables_and_figures(tmp_path: pathlib.Path) -> None:
    md = study.run(tmp_path, quick=True)
    assert "| ALOS |" in md and "| singular | path_following (measured) | NonFiniteOutput" in md
    assert "| singular | path_following (virtual_target) | Ok" in md
    for name in ("missions_guidance.png", "missions_waves.png", "goal_alos/mission.png"):
        assert (tmp_path / name).stat().st_size > 10_000


@pytest.mark.slow
def test_shipbs_run_writes_result_metrics_and_figure(tmp_path: pathlib.Path) -> None:
    out = tmp_path / "out"
    p = subprocess.run(
        [sys.executable, "-m", "shipbs", "run", str(EXAMPLES / "setpoints_reference_model.toml"), "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert p.returncode == 0, p.stderr
    assert {f.name for f in out.iterdir()} == {"result.npz", "metrics.json", "mission.png"}
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["mode"] == "setpoints"
    with np.load(out / "result.npz") as z:
        assert z["eta"].shape == (metrics["samples"], 3)
    assert (out / "mission.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_custom_vessel_from_the_file() -> None:
    cfg = mission.load(EXAMPLES / "custom_vessel.toml")
    r = mission.run(cfg, duration=2.0)
    from shipbs.mission.runner import _vessel

    v = _vessel(cfg)
    assert np.array_equal(v.M, np.array(cfg["vessel"]["M"]))
    assert v.damping[1, 3] == 20.0  # d22's |v| coefficient
    assert r.metrics["samples"] == 101


@pytest.mark.parametrize(
    "raw,match",
    [
        ({"mission": {"mode": "fly"}}, "mission.mode"),
        ({"mission": {"mode": "trajectory"}}, "route.waypoints"),
        ({"guidance": {"method": "x"}, "route": {"waypoints": [[0, 0, 1], [1, 0, 1]]}}, "guidance.method"),
        ({"guidance": {"lookahed": 1}}, "lookahed"),
        ({"guidance": {"position": "carrot"}, "route": {"waypoints": [[0, 0, 1], [1, 0, 1]]}}, "guidance.position"),
        ({"environment": {"waves": {"spectrum": "bretschneider"}}}, "environment.waves.spectrum"),
        ({"mission": {"eta0": [0, 0]}}, "mission.eta0"),
        ({"sea": {}}, "unknown section"),
    ],
)
def test_bad_mission_files_name_the_field(raw: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        cfg = from_dict(raw)
        mission.run(cfg)


def test_bad_component_values_raise_value_error_naming_them() -> None:
    w = np.array([[0, 0, 0.1], [5, 0, 0.1], [5, 5, 0.1]])
    with pytest.raises(ValueError, match="lookahead"):
        _core.LosGuidance(w, "alos", lookahead=-1.0)
    with pytest.raises(ValueError, match=r"waypoints\[1\].speed"):
        _core.WaypointTrajectory(np.array([[0, 0, 0.1], [5, 0, 0.0], [5, 5, 0.1]]))
    with pytest.raises(ValueError, match="omega"):
        _core.ReferenceModel(0.1, omega=np.array([0.1, -1.0, 0.1]))
    with pytest.raises(ValueError, match="significant_height"):
        _core.WaveMotion(0.1, significant_height=-1.0)


def test_environment_is_validated() -> None:
    import shipbs

    with pytest.raises(ValueError, match=r"current.speed must be >= \|speed_amplitude\|.*-0.1"):
        shipbs.Environment(current_speed=-0.1).check()
    with pytest.raises(ValueError, match=r"environment.wave.significant_height.*-1"):
        shipbs.simulate(duration=0.01, environment=shipbs.Environment(wave_significant_height=-1.0))
    with pytest.raises(ValueError, match=r"wave.spectrum must be 'pierson_moskowitz' or 'jonswap', got 'x'"):
        shipbs.Environment(wave_spectrum="x")
    with pytest.raises(TypeError, match="environment must be a shipbs.Environment"):
        shipbs.simulate(duration=0.01, environment={"current_speed": 0.05})


def test_waypoint_trajectory_is_a_reference_for_simulate() -> None:
    import shipbs

    w = np.array([[0, 0, 0.15], [6, 0, 0.15], [6, 6, 0.15]])
    traj = shipbs.WaypointTrajectory(w, turn_distance=1.0, ramp_time=8.0)
    sc = shipbs.Scenario(reference=traj, disturbance="zero", eta0=[-0.2, 0.1, 0.0], duration=traj.duration + 10)
    r = shipbs.simulate(sc, dt=0.01)
    assert np.linalg.norm(r.eta[-1, :2] - w[-1, :2]) < 0.01


def test_mission_benchmark_smoke() -> None:
    bench = pathlib.Path(__file__).resolve().parents[1] / "bench" / "bench_missions.py"
    p = subprocess.run(
        [sys.executable, str(bench), "--quick", "--repeats", "1", "--json"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert p.returncode == 0, p.stderr
    rows = {r["case"]: r for r in map(json.loads, p.stdout.splitlines())}
    assert set(rows) == {"machine", "mission", "plain_closed_loop", "ratio"}
    assert rows["mission"]["samples"] == 3001 and rows["ratio"]["mission_over_plain"] > 0
