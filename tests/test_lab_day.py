"""A day in the lab (docs/lab_day.md): the study's scenarios are the mission files, the mission
keys they need (the paper's ellipse, (50) in the plant, the lab preset) work and are checked,
and the goals the study meets are asserted (those it does not meet are in the docs' table)."""

import copy
import math
import pathlib

import numpy as np
import pytest
import shipbs
from reference_numpy import paper_disturbance
from shipbs import _core, mission
from shipbs.actuators import lab_gains
from shipbs.mission.config import from_dict
from shipbs.mission.runner import prepare
from shipbs.studies import lab_day

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples" / "missions"


@pytest.mark.parametrize("scenario", sorted(lab_day.SCENARIOS))
def test_the_studys_scenarios_are_the_mission_files(scenario: str) -> None:
    name, raw = lab_day.SCENARIOS[scenario]
    assert mission.load(EXAMPLES / name).sections == from_dict(copy.deepcopy(raw)).sections


ELLIPSE = {
    "mission": {"mode": "trajectory", "dt": 1e-3, "duration": 3.0, "eta0": [-0.5, 0.6, math.pi / 4]},
    "trajectory": {"reference": "paper"},
    "disturbance": {"paper_scale": 0.1},
}


def test_the_ellipse_mission_is_the_paper_scenario_with_a_tenth_of_50() -> None:
    r = mission.run(from_dict(copy.deepcopy(ELLIPSE)))
    direct = shipbs.simulate(shipbs.Scenario(disturbance="paper_tenth"), duration=3.0)
    np.testing.assert_array_equal(r.arrays["eta"], direct.eta)
    np.testing.assert_array_equal(r.arrays["tau"], direct.tau)


def test_paper_scale_adds_50_to_the_wave_drift() -> None:
    drift = {"mean": [0.3, 0.2, 0.0], "std": [0.0, 0.0, 0.0]}  # a constant drift: 0.3, 0.2 N
    with_drift = copy.deepcopy(ELLIPSE) | {"environment": {"wave_drift": drift}}
    r = mission.run(from_dict(with_drift))
    plain = shipbs.simulate(shipbs.Scenario(disturbance=lambda t: _paper_tenth(t) + [0.3, 0.2, 0.0]), duration=3.0)
    np.testing.assert_allclose(r.arrays["eta"], plain.eta, rtol=0, atol=1e-9)
    assert not np.allclose(r.arrays["eta"], mission.run(from_dict(copy.deepcopy(ELLIPSE))).arrays["eta"], atol=1e-9)


def _paper_tenth(t: float) -> np.ndarray:
    """(50) / 10, the NumPy reference's (tests/reference_numpy.py)."""
    return np.asarray(paper_disturbance(t, 0.1))


def test_paper_tenth_written_out_is_the_libraries() -> None:
    d = _core.PaperDisturbance(0.1)
    for t in (0.0, 1.7, 123.4):
        np.testing.assert_allclose(d.at(t), _paper_tenth(t), atol=1e-12)


@pytest.mark.parametrize(
    "change, error, words",
    [
        ({"mission": {"mode": "path_following"}}, ValueError, ["trajectory.reference", "mission.mode"]),
        ({"route": {"waypoints": [[0, 0, 0.1], [5, 0, 0.1]]}}, ValueError, ["trajectory.reference", "route.waypoints"]),
        ({"trajectory": {"reference": "circle"}}, ValueError, ["trajectory.reference", "'route', 'paper'"]),
        ({"disturbance": {"paper_scale": -0.1}}, ValueError, ["disturbance.paper_scale", "-0.1"]),
        ({"disturbance": {"paper_scale": "big"}}, TypeError, ["disturbance.paper_scale"]),
        ({"controller": {"gains": "fast"}}, ValueError, ["controller.gains", "'lab'"]),
        ({"controller": {"saturation_aware": 1}}, TypeError, ["controller.saturation_aware"]),
    ],
)
def test_the_new_mission_keys_are_checked(change: dict, error: type, words: list[str]) -> None:
    raw = copy.deepcopy(ELLIPSE)
    for section, values in change.items():
        raw.setdefault(section, {}).update(values)
    with pytest.raises(error) as e:
        prepare(from_dict(raw))
    for w in words:
        assert w in str(e.value)


def test_lab_gains_and_saturation_awareness_reach_the_law() -> None:
    raw = copy.deepcopy(ELLIPSE) | {
        "controller": {"gains": "lab", "saturation_aware": True, "limits": {"magnitude": [8, 3, 2]}}
    }
    raw["mission"]["dt"] = 0.02
    p = prepare(from_dict(raw))
    expected = lab_gains(shipbs.cybership2(), dt=0.02).as_dict()
    got = shipbs.scenario.flat_values(p.controller.params)
    for k, v in expected.items():
        assert np.all(np.asarray(got[k]) == np.asarray(v)), k
    # sized for the mission's dt, not the 1 ms default
    assert not np.array_equal(lab_gains(shipbs.cybership2(), dt=1e-3).linear_zone1, expected["linear_zone1"])
    assert p.controller.params.saturation.enabled
    raw["controller"]["saturation_aware"] = False
    assert not prepare(from_dict(raw)).controller.params.saturation.enabled


@pytest.fixture(scope="module")
def quick() -> lab_day.Study:
    return lab_day.measure_all(quick=True)


def test_quick_study_meets_the_goals_it_meets(quick: lab_day.Study) -> None:
    # (c) without the sea, pose at 1 kHz: tau RMS within 1.5x of the full-state run, both estimators
    assert {(r["plant"], r["estimator"]) for r in quick.model_error} >= {
        ("nominal", "ekf"),
        ("nominal", "passive_observer"),
    }
    for r in quick.model_error:
        assert np.all(r["ratio"] <= 1.5), r
    for c in quick.goal_runs:
        f = c.figures
        assert f["command_share"] <= 1.0 + 1e-9, c.label  # actuator commands within their limits
        assert f["replay_mismatch"] < 1e-9, c.label  # ...as the run itself commanded them
        assert f["statuses_ok"], (c.label, f["statuses"])
    for r in quick.wave_band:  # the pose samples carry the wave motion (x, y: RAO 1)
        assert np.all(r["pose_wave_std"][:2] >= 0.7 * r["expected_std"][:2]), r


def test_quick_report_has_every_goal_row(quick: lab_day.Study, tmp_path: pathlib.Path) -> None:
    md = lab_day.report(quick, tmp_path, quick=True)
    rows = lab_day.goals(quick)
    assert len(rows) == 11
    for r in rows:
        assert f"| {r['goal']} |" in md
    assert (tmp_path / "lab_day.png").stat().st_size > 10_000


def test_the_study_is_a_beyond_the_paper_section() -> None:
    from shipbs.paper.beyond import STUDIES

    assert "lab_day" in STUDIES


# ---- the full form's goals that are met (docs/lab_day.md) ---------------------------------------


@pytest.mark.slow
def test_the_passive_observer_meets_the_route_goals_at_1khz() -> None:
    # (a) with everything on, pose 50 Hz, control 1 kHz: measured 0.0158 m and 7.5e-3 rad
    r = mission.run(lab_day.config("a", estimator="passive_observer"))
    f = lab_day.measure("a", r)
    assert r.metrics["finished"] and f["statuses_ok"], f["statuses"]
    assert max(f["cross_track"]) <= 0.02 and f["heading_rms"] <= 0.02
    assert f["command_share"] <= 1.0 + 1e-9 and f["replay_mismatch"] < 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("rate", lab_day.POSE_RATES)
def test_the_ekf_sized_from_the_declared_drift_meets_the_route_goals(rate: float) -> None:
    # (a) with everything on, control 50 Hz: q_b from the wave drift (S-19); measured 0.0127 m,
    # 3.7e-3 rad (pose 50 Hz), 0.0143 m, 3.3e-3 rad (10 Hz); with the default q_b = 1: 0.32 m, 0.45 rad
    r = mission.run(lab_day.config("a", rate=rate, estimator="ekf", dt=0.02))
    f = lab_day.measure("a", r)
    assert r.metrics["finished"] and f["statuses_ok"], f["statuses"]
    assert max(f["cross_track"]) <= 0.02 and f["heading_rms"] <= 0.02, (f["cross_track"], f["heading_rms"])


@pytest.mark.slow
@pytest.mark.parametrize("estimator", lab_day.ESTIMATORS)
@pytest.mark.parametrize("factor", [None, 1.2, 0.8])
def test_ellipse_without_the_sea_keeps_tau_rms_within_1_5x_of_the_full_state_run(estimator: str, factor) -> None:
    v = shipbs.cybership2()
    plant = None if factor is None else _core.VesselModel(np.asarray(v.M) * factor, np.asarray(v.damping) * factor)
    base = mission.run(lab_day.config("c", waves=False, sensor=False), plant=plant)
    r = mission.run(lab_day.config("c", rate=1000.0, estimator=estimator, waves=False), plant=plant)
    ratio = lab_day.measure("c", r, False)["tau_rms"] / lab_day.measure("c", base, False)["tau_rms"]
    assert np.all(ratio <= 1.5), ratio


@pytest.mark.slow
@pytest.mark.parametrize("estimator", lab_day.ESTIMATORS)
def test_the_wave_filter_keeps_the_waves_out_of_tau_on_the_route(estimator: str) -> None:
    # measured (200 s): EKF 387 / 180 / 13.1 (5-6 on psi with the default q_b = 1)
    w0 = lab_day.sea_peak_frequency()
    power = {}
    for wf in (True, False):
        r = mission.run(lab_day.config("a", estimator=estimator, wave_filter=wf, duration=200.0))
        power[wf] = lab_day.band_power(r.arrays["t"], r.arrays["tau"], w0)
    assert np.all(power[False] / power[True] >= 10.0), power[False] / power[True]


def _synthetic(xte: float, status: str, wave_ratio: float) -> lab_day.Study:
    """A Study of made-up figures: every goal met except where the arguments say otherwise."""
    common = {
        "statuses": {status},
        "statuses_ok": status in lab_day.ALLOWED_STATUSES,
        "diverged": False,
        "tau_demand_ratio": 1.2,
        "command_share": 0.9,
        "replay_mismatch": 0.0,
        "heading_rms": 0.01,
    }
    trace = {"t": np.zeros(1), "error": np.zeros(1)}
    cases = [
        lab_day.Case("a", "a", {**common, "cross_track": [xte] * 4, "finished": True}, {status: 1}, trace, e)
        for e in lab_day.ESTIMATORS
    ]
    cases += [
        lab_day.Case(k, k, {**common, "planar_rms": 0.005}, {status: 1}, trace, e)
        for k in ("b", "c")
        for e in lab_day.ESTIMATORS
    ]
    wave = [
        {
            "estimator": e,
            "ratio": np.full(3, wave_ratio),
            "pose_wave_std": np.full(3, 0.009),
            "expected_std": np.full(3, 0.009),
        }
        for e in lab_day.ESTIMATORS
    ]
    model = [{"plant": "nominal", "estimator": e, "ratio": np.ones(3)} for e in lab_day.ESTIMATORS]
    return lab_day.Study(cases, cases[:2], wave, model, [], [])


def test_the_goal_table_says_met_only_within_each_bound() -> None:
    def met(study: lab_day.Study) -> dict[str, bool]:
        return {r["goal"]: r["met"] for r in lab_day.goals(study)}

    assert all(met(_synthetic(0.019, "Ok", 11.0)).values())
    worse = met(_synthetic(0.021, "NonFiniteOutput", 9.0))
    assert [g for g, ok in worse.items() if not ok] == [
        "(a) steady cross-track <= 0.02 m on every leg",
        "statuses only Ok, Saturated, PoseDropout",
        "every law completes (a) and (b)",
        "wave filter: tau's power in w0 +- 30 % >= 10x below the same run without it",
    ]
