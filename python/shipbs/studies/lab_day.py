"""A day in the lab (docs/lab_day.md): every piece on at once, measured against the autopilot goals.

Scenarios, each a mission (examples/missions/lab_day_*.toml; a test keeps them equal to the
dicts below): (a) the goal route of docs/missions.md by ALOS path following, (b) the same route
as a waypoint trajectory, (c) the paper's ellipse (49) with (50)/10. All with a pose-only sensor
(sigma = 1e-3 m / 1e-3 rad, 50 or 10 Hz, a delay of 5 control samples), the EKF or the passive
observer with its wave filter, CyberShip II's actuators with allocation and the command filter
(the lab preset, docs/actuators.md), JONSWAP waves on the measured pose and wave drift in the
plant; control at 1 kHz (a, b, c) and at 50 Hz (a, b).

run(out_dir, quick) writes a figure into out_dir and returns a Markdown section: the goal table
and the table of every run. ``python -m shipbs.studies.lab_day [--quick]`` prints it.
"""

from __future__ import annotations

import argparse
import copy
import math
import pathlib
import tempfile
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import _core, markdown, metrics
from ..mission import MissionConfig
from ..mission import run as run_mission
from ..mission.config import from_dict
from ..mission.runner import MissionResult
from .missions import GOAL

SIGMA = 1e-3  # pose noise std [m, m, rad]
DELAY = 5  # control samples
POSE_RATES = (50.0, 10.0)  # Hz
CONTROL_DT = {"a": (1e-3, 0.02), "b": (1e-3, 0.02), "c": (1e-3,)}
ESTIMATORS = ("ekf", "passive_observer")
AFTER = 20.0  # s: the transient, and the start of the windup check
# The statuses a goal run may show.
ALLOWED_STATUSES = {"Ok", "Saturated", "PoseDropout"}
# Laws whose saturation-aware filter and compensator exist (the others refuse it, docs/actuators.md).
SATURATION_AWARE_LAWS = ("nonsingular", "paper_literal")
# JONSWAP H_s 2.5 m, w0 0.6 rad/s at full scale, 1:70, moving x, y (1 m/m) and psi (0.3 rad/m),
# as the estimators study (docs/sensing.md); the wave drift of examples/missions/waves_jonswap.toml.
SEA = {
    "spectrum": "jonswap",
    "significant_height": 2.5,
    "peak_frequency": 0.6,
    "scale": 70.0,
    "rao": [1.0, 1.0, 0.3],
    "seed": 7,
}
DRIFT = {"mean": [0.3, 0.2, 0.0], "std": [0.1, 0.1, 0.02], "time_constant": 30.0, "seed": 3}
# The lab preset (shipbs.actuators.lab_scenario): lab gains at the mission's dt, the tau box and
# the command filter of LAB_LIMITS, the saturation-aware law, the modelled actuators.
LAB_CONTROLLER = {"gains": "lab", "limits": {"magnitude": [8.0, 3.0, 2.0], "bandwidth": 10.0}, "saturation_aware": True}
LIMITS = np.array(LAB_CONTROLLER["limits"]["magnitude"])  # type: ignore[index]


def _everything_on() -> dict[str, Any]:
    return {
        "controller": copy.deepcopy(LAB_CONTROLLER),
        "sensor": {"pose": {"rate": 50.0, "noise_std": SIGMA, "delay": DELAY}},
        "estimator": {"kind": "ekf", "wave_filter": True},
        "actuators": {"enabled": True},
        "environment": {"waves": dict(SEA), "wave_drift": dict(DRIFT)},
    }


def _route(name: str, mode: str) -> dict[str, Any]:
    goal: dict[str, Any] = copy.deepcopy(GOAL)
    raw = {**goal, **_everything_on()}
    raw["mission"] = {**raw["mission"], "name": name, "mode": mode, "dt": 1e-3}
    raw["environment"]["current"] = goal["environment"]["current"]
    raw["sensors"] = {"velocity_through_water": mode == "path_following"}
    if mode == "trajectory":
        del raw["guidance"], raw["reference_model"]
    return raw


# The three scenarios as mission dicts: examples/missions/<file> (tests/test_lab_day.py).
SCENARIOS: dict[str, tuple[str, dict[str, Any]]] = {
    "a": ("lab_day_route_alos.toml", _route("a day in the lab: (a) the goal route by ALOS", "path_following")),
    "b": (
        "lab_day_route_trajectory.toml",
        _route("a day in the lab: (b) the goal route as a trajectory", "trajectory"),
    ),
    "c": (
        "lab_day_ellipse.toml",
        {
            "mission": {
                "name": "a day in the lab: (c) the paper's ellipse with (50)/10",
                "mode": "trajectory",
                "controller": "nonsingular",
                "dt": 1e-3,
                "duration": 300.0,
                "eta0": [-0.5, 0.6, math.pi / 4],
            },
            "trajectory": {"reference": "paper"},
            "disturbance": {"paper_scale": 0.1},
            **_everything_on(),
        },
    ),
}


def config(
    scenario: str,
    *,
    rate: float = 50.0,
    estimator: str = "ekf",
    dt: float | None = None,
    law: str | None = None,
    waves: bool = True,
    wave_filter: bool = True,
    sensor: bool = True,
    duration: float | None = None,
) -> MissionConfig:
    """A scenario's mission with one thing changed: the pose rate, the estimator, the control
    period, the law; without the sea (waves and drift), the wave filter or the sensor (then the
    full state, noise-free). The wave filter is on only with the waves; its w0 and lambda are
    the sea's (the composition's rule, docs/sensing.md)."""
    raw = copy.deepcopy(SCENARIOS[scenario][1])
    m = raw["mission"]
    if dt is not None:
        m["dt"] = dt
    if duration is not None:
        m["duration"] = duration
    if law is not None:
        m["controller"] = law
        raw["controller"]["saturation_aware"] = law in SATURATION_AWARE_LAWS
    raw["sensor"]["pose"]["rate"] = rate
    raw["estimator"] = {"kind": estimator, "wave_filter": wave_filter and waves}
    if not waves:
        del raw["environment"]["waves"], raw["environment"]["wave_drift"]
    if not sensor:
        del raw["sensor"], raw["estimator"]
    return from_dict(raw)


# Rows of a run's trace kept for the figure (the run's own logs are dropped once measured).
TRACE_ROWS = 4000


@dataclass
class Case:
    """One run: what it measured, its status counts and a thinned trace (t and the error the
    figure shows: cross-track for (a), planar error otherwise)."""

    label: str
    scenario: str
    figures: dict[str, Any]
    status_counts: dict[str, int]
    trace: dict[str, np.ndarray] = field(repr=False)
    estimator: str | None = None


def _case(label: str, scenario: str, r: MissionResult, replay: bool = True) -> Case:
    a = r.arrays
    step = max(1, len(a["t"]) // TRACE_ROWS)
    error = a["cross_track"] if scenario == "a" else metrics.position_error(a["eta"], a["eta_d"])
    trace = {"t": a["t"][::step].copy(), "error": np.asarray(error)[::step].copy()}
    kind = r.config["estimator"]["kind"] if r.config["sensor"]["pose"] is not None else None
    return Case(label, scenario, measure(scenario, r, replay), dict(r.metrics["status_counts"]), trace, kind)


def _steady_mask(r: MissionResult, settle: float = 0.7) -> np.ndarray:
    """The rows of a route's legs used for the steady cross-track (runner.steady_cross_track):
    from `settle` of each leg's length to 1.5 m before its end."""
    a, w = r.arrays, r.config.waypoints
    assert w is not None
    legs = np.clip(np.asarray(a["guidance"][:, 1], dtype=int), 0, len(w) - 2)
    start = w[:-1, :2]
    d = w[1:, :2] - start
    length = np.linalg.norm(d, axis=1)
    s = np.einsum("nk,nk->n", a["eta"][:, :2] - start[legs], d[legs] / length[legs, None])
    return (s > settle * length[legs]) & (s < length[legs] - 1.5)


def replay_commands(r: MissionResult) -> tuple[np.ndarray, float]:
    """The actuator commands of a run (|n1|, |n2|, |delta1|, |delta2|, |n3| as shares of their
    limits, the largest per row), by running CyberShip II's ActuatorSystem again on the logged tau
    and the velocity the law used; and the largest |tau delivered - logged tau_applied|, which
    says the replay is the run's (0 to round-off)."""
    res = r.result
    assert res is not None
    nu = np.asarray(res.nu_hat) if "nu_hat" in res.fields else np.asarray(res.nu)
    system = _core.ActuatorSystem()
    p = system.actuators.params
    limit = np.array(
        [
            p[k]
            for k in (
                "propeller_speed_max",
                "propeller_speed_max",
                "rudder_angle_max",
                "rudder_angle_max",
                "tunnel_speed_max",
            )
        ]
    )
    tau, applied = np.asarray(res.tau), np.asarray(res.tau_applied)
    share, mismatch = np.empty(len(tau)), 0.0
    for k in range(len(tau)):
        out = system.step(tau[k], nu[k], res.dt)
        share[k] = float(np.max(np.abs(out["command"]) / limit))
        mismatch = max(mismatch, float(np.max(np.abs(out["tau_delivered"] - applied[k]))))
    return share, mismatch


def band_power(t: np.ndarray, x: np.ndarray, w0: float) -> np.ndarray:
    """Power of each column of x (after AFTER) in w0 +- 30 % (Welch, Hann windows of about 20 s)."""
    from scipy import signal  # type: ignore[import-untyped]

    h = float(t[1] - t[0])
    m = t >= AFTER
    n = 2 ** int(math.ceil(math.log2(20.0 / h)))
    f, S = signal.welch(x[m], fs=1.0 / h, nperseg=min(n, int(m.sum())), axis=0)
    band = (2 * math.pi * f >= 0.7 * w0) & (2 * math.pi * f <= 1.3 * w0)
    return np.asarray(np.trapezoid(S[band], f[band], axis=0))


def sea_peak_frequency() -> float:
    return float(
        _core.wave_model_scale(None, **{k: v for k, v in SEA.items() if k not in ("rao", "seed")})["peak_frequency"]
    )


def measure(scenario: str, r: MissionResult, replay: bool = True) -> dict[str, Any]:
    """The goal figures of one run."""
    a, res = r.arrays, r.result
    assert res is not None
    t = a["t"]
    late = t >= AFTER
    statuses = set(r.metrics["status_counts"])
    out: dict[str, Any] = {
        "statuses": statuses,
        "statuses_ok": statuses <= ALLOWED_STATUSES and not r.metrics["plant_diverged"],
        "diverged": bool(r.metrics["plant_diverged"]),
        "tau_demand_ratio": float(np.max(np.abs(a["tau_demand"][late]) / LIMITS)) if late.any() else float("nan"),
        "tau_rms": metrics.rms(a["tau"], t, AFTER),
    }
    if replay:
        share, mismatch = replay_commands(r)
        out["command_share"], out["replay_mismatch"] = float(share.max()), mismatch
    err = metrics.position_error(a["eta"], a["eta_d"])
    heading = metrics.heading_error(a["eta"], a["eta_d"])
    if scenario == "a":
        steady = _steady_mask(r)
        out["cross_track"] = r.metrics["steady_cross_track"]
        out["heading_rms"] = float(np.sqrt(np.mean(heading[steady] ** 2))) if steady.any() else float("nan")
        out["finished"] = bool(r.metrics.get("finished"))
    else:
        out["planar_rms"] = float(np.sqrt(np.mean(err[late] ** 2)))
        out["heading_rms"] = float(np.sqrt(np.mean(heading[late] ** 2)))
    return out


def _label(scenario: str, rate: float, estimator: str, dt: float, extra: str = "") -> str:
    return f"({scenario}) {estimator}, pose {rate:g} Hz, control {1 / dt:g} Hz{extra}"


def _durations(quick: bool) -> dict[str, float | None]:
    # quick: the first leg's steady part (a), the start of the route (b), 40 s of the ellipse (c)
    return {"a": 130.0, "b": 80.0, "c": 40.0} if quick else {"a": None, "b": None, "c": None}


def _goal_runs(quick: bool) -> list[Case]:
    """Every scenario x pose rate x estimator x control rate (quick: pose 50 Hz, control
    50 Hz for the routes, short runs)."""
    cases = []
    durations = _durations(quick)
    for scenario in ("a", "b", "c"):
        dts = (CONTROL_DT[scenario][-1],) if quick else CONTROL_DT[scenario]
        for dt in dts:
            for rate in POSE_RATES[:1] if quick else POSE_RATES:
                for est in ESTIMATORS:
                    r = run_mission(config(scenario, rate=rate, estimator=est, dt=dt, duration=durations[scenario]))
                    cases.append(_case(_label(scenario, rate, est, dt), scenario, r))
    return cases


def _law_runs(quick: bool) -> list[Case]:
    """Every law on (a) and (b): EKF, pose 50 Hz, control at the scenario's slowest rate (quick: 50 Hz)."""
    cases = []
    durations = _durations(quick)
    for scenario in ("a", "b"):
        dt = CONTROL_DT[scenario][-1]
        for law in _core.CONTROLLERS:
            r = run_mission(config(scenario, dt=dt, law=law, duration=durations[scenario]))
            cases.append(_case(_label(scenario, 50.0, "ekf", dt, f", {law}"), scenario, r, replay=False))
    return cases


def _wave_band(quick: bool) -> list[dict[str, Any]]:
    """tau's power in the wave band with and without the wave filter, and the wave motion in the
    pose samples the estimator received: pose 50 Hz, control 1 kHz (quick: (c), 40 s)."""
    w0 = sea_peak_frequency()
    wave = _core.wave_model_scale(None, **{k: v for k, v in SEA.items() if k not in ("rao", "seed")})
    expected = np.hypot(np.asarray(SEA["rao"]) * _core.wave_motion_std(wave["sigma"], wave["lambda"], w0), SIGMA)
    rows = []
    durations = _durations(quick)
    for scenario in ("c",) if quick else ("a", "b", "c"):
        for est in ESTIMATORS:
            runs = {
                wf: run_mission(config(scenario, estimator=est, dt=1e-3, wave_filter=wf, duration=durations[scenario]))
                for wf in (True, False)
            }
            power = {wf: band_power(r.arrays["t"], r.arrays["tau"], w0) for wf, r in runs.items()}
            res = runs[True].result
            assert res is not None
            y = np.asarray(res.eta_measured)
            got = np.isfinite(y[:, 0])
            rows.append(
                {
                    "scenario": scenario,
                    "estimator": est,
                    "ratio": power[False] / power[True],
                    "pose_wave_std": np.std(metrics.tracking_error(y[got], np.asarray(res.eta)[got]), axis=0),
                    "expected_std": expected,
                }
            )
    return rows


def _model_error(quick: bool) -> list[dict[str, Any]]:
    """(c) without the sea, pose at 1 kHz: tau RMS against the noise-free full-state run on the
    same plant, nominal and M, D +-20 %, per axis (quick: 40 s, nominal and +20 %)."""
    vessel = _core.cybership2()
    plants = {"nominal": None, "M, D +20 %": 1.2, "M, D -20 %": 0.8}
    if quick:
        plants = {"nominal": None, "M, D +20 %": 1.2}
    duration = _durations(quick)["c"]
    rows = []
    for name, factor in plants.items():
        plant = (
            None
            if factor is None
            else _core.VesselModel(np.asarray(vessel.M) * factor, np.asarray(vessel.damping) * factor)
        )
        base = run_mission(config("c", waves=False, sensor=False, duration=duration), plant=plant)
        for est in ESTIMATORS:
            r = run_mission(config("c", rate=1000.0, estimator=est, waves=False, duration=duration), plant=plant)
            ratio = measure("c", r, False)["tau_rms"] / measure("c", base, False)["tau_rms"]
            rows.append({"plant": name, "estimator": est, "ratio": ratio})
    return rows


def disturbance_share(scale: float, duration: float = 300.0) -> np.ndarray:
    """max over [0, duration] of abs((50) * scale) per axis, as a share of the tau box: above 1,
    no law can hold the ellipse's error small within the box."""
    d = _core.PaperDisturbance(scale)
    peak = np.max(np.abs([d.at(t) for t in np.arange(0.0, duration, 0.05)]), axis=0)
    return np.asarray(peak / LIMITS)


# The lab preset's disturbance, (50)/50 (shipbs.actuators.LAB_DISTURBANCE_SCALE), for (c) beside the goal's (50)/10.
LAB_SCALE = 1.0 / 50.0


def _feasible_ellipse(quick: bool) -> list[Case]:
    """(c) with the lab preset's disturbance (50)/50 instead of (50)/10, everything else the
    same (pose 50 Hz, control 1 kHz): not a goal, what the pipeline does when the box can hold it."""
    cases = []
    for est in ESTIMATORS[:1] if quick else ESTIMATORS:
        cfg = config("c", estimator=est, duration=_durations(quick)["c"])
        cfg["disturbance"]["paper_scale"] = LAB_SCALE
        cases.append(_case(_label("c", 50.0, est, 1e-3, ", (50)/50"), "c", run_mission(cfg)))
    return cases


def _wave_model_rule(quick: bool) -> list[dict[str, Any]]:
    """(a) at 50 Hz control with the estimators' wave model from the sea (the composition's rule)
    and with their constant defaults (w0 = 6.69 rad/s, lambda 0.1, the EKF's wave_std 8.8 mm on
    x, y): what the rule changes on a sea whose w0 is 5.02 rad/s."""
    from ..sensing import DEFAULTS

    rows = []
    for est in ESTIMATORS:
        keep = ("wave_frequency", "wave_damping") + (("wave_std",) if est == "ekf" else ())
        for name, given in (("the sea's", {}), ("defaults", {k: DEFAULTS[est][k].tolist() for k in keep})):
            cfg = config("a", estimator=est, dt=0.02, duration=_durations(quick)["a"])
            cfg["estimator"].update(given)
            f = measure("a", run_mission(cfg), False)
            rows.append(
                {"estimator": est, "wave_model": name, "cross_track": f["cross_track"], "heading_rms": f["heading_rms"]}
            )
    return rows


@dataclass
class Study:
    goal_runs: list[Case]
    law_runs: list[Case]
    wave_band: list[dict[str, Any]]
    model_error: list[dict[str, Any]]
    lab_ellipse: list[Case]
    wave_model: list[dict[str, Any]]


def measure_all(quick: bool) -> Study:
    return Study(
        _goal_runs(quick),
        _law_runs(quick),
        _wave_band(quick),
        _model_error(quick),
        _feasible_ellipse(quick),
        _wave_model_rule(quick),
    )


def goals(s: Study) -> list[dict[str, Any]]:
    """The goal table: goal, measured (worst case), how, met."""
    every = [c.figures for c in s.goal_runs]
    rows = []

    def worst_of(scenario: str, key: str, estimator: str) -> float:
        values = [
            float(np.max(c.figures[key])) for c in s.goal_runs if c.scenario == scenario and c.estimator == estimator
        ]
        return max(values) if values else float("nan")

    def per_estimator(scenario: str, key: str, unit: str) -> tuple[str, dict[str, float]]:
        w = {e: worst_of(scenario, key, e) for e in ESTIMATORS if any(c.estimator == e for c in s.goal_runs)}
        return "; ".join(f"{e} {v:.3g}{unit}" for e, v in w.items()), w

    text, xte = per_estimator("a", "cross_track", " m")
    rows.append(
        {
            "goal": "(a) steady cross-track <= 0.02 m on every leg",
            "measured": text + " (worst leg and run per estimator)",
            "how": "largest abs cross-track over each leg's steady part (70 % of its length to 1.5 m before its end)",
            "met": all(v <= 0.02 for v in xte.values()),
        }
    )
    text, hd = per_estimator("a", "heading_rms", " rad")
    rows.append(
        {
            "goal": "(a) heading error RMS <= 0.02 rad on the legs",
            "measured": text,
            "how": "RMS of ssa(psi - psi_d) over the same steady parts of the legs, worst run per estimator",
            "met": all(v <= 0.02 for v in hd.values()),
        }
    )
    for k in ("b", "c"):
        text_p, pr = per_estimator(k, "planar_rms", " m")
        text_h, hr = per_estimator(k, "heading_rms", " rad")
        rows.append(
            {
                "goal": f"({k}) RMS planar error after the transient <= 0.01 m, heading RMS <= 0.02 rad",
                "measured": f"{text_p}; heading {text_h}",
                "how": f"RMS of |p - p_d| and ssa(psi - psi_d) after {AFTER:g} s, worst run per estimator",
                "met": all(v <= 0.01 for v in pr.values()) and all(v <= 0.02 for v in hr.values()),
            }
        )
    worst = max(float(np.max(r["ratio"])) for r in s.model_error)
    rows.append(
        {
            "goal": "(c) no waves, pose 1 kHz, plant nominal and M, D +-20 %: tau RMS <= 1.5x the noise-free full-state run",
            "measured": f"{worst:.3g}x (worst axis, plant, estimator)",
            "how": f"tau RMS per axis after {AFTER:g} s over that of the full-state run (no sensor, no noise) on the same plant",
            "met": bool(worst <= 1.5),
        }
    )
    share = max(f["command_share"] for f in every)
    mismatch = max(f["replay_mismatch"] for f in every)
    rows.append(
        {
            "goal": "actuator commands within their limits",
            "measured": f"{share:.3g} of the limit (largest; replay differs from the run by {mismatch:.1e} N)",
            "how": "the ActuatorSystem run again on the logged tau and nu_hat; |n|/n_max, |delta|/delta_max",
            "met": bool(share <= 1.0 + 1e-9),
        }
    )
    demand = max(f["tau_demand_ratio"] for f in every + [c.figures for c in s.law_runs])
    rows.append(
        {
            "goal": f"tau_demand <= 1.5x the tau box after {AFTER:g} s (no windup)",
            "measured": f"{demand:.3g}x",
            "how": "max over axes and time of abs(tau_demand) / magnitude limit, every run",
            "met": bool(demand <= 1.5),
        }
    )
    runs = s.goal_runs + s.law_runs
    bad = sorted({st for c in runs for st in c.figures["statuses"]} - ALLOWED_STATUSES)
    bad += [f"plant diverged in {c.label}" for c in runs if c.figures["diverged"]]
    rows.append(
        {
            "goal": "statuses only Ok, Saturated, PoseDropout",
            "measured": "yes" if not bad else f"also {', '.join(bad)}",
            "how": "status counts of every run (plant divergence counts as a failure)",
            "met": not bad,
        }
    )
    unfinished = [c.label for c in s.law_runs if not c.figures["statuses_ok"] or c.figures.get("finished") is False]
    rows.append(
        {
            "goal": "every law completes (a) and (b)",
            "measured": "all" if not unfinished else f"not: {'; '.join(unfinished)}",
            "how": "(a) reaches the last waypoint, (b) runs to its end, with allowed statuses only",
            "met": not unfinished,
        }
    )
    carried = min(float(np.min(r["pose_wave_std"][:2] / r["expected_std"][:2])) for r in s.wave_band)
    ratio = {e: min(float(np.min(r["ratio"])) for r in s.wave_band if r["estimator"] == e) for e in ESTIMATORS}
    rows.append(
        {
            "goal": "the pose the estimator receives carries the wave motion",
            "measured": f"std(eta_measured - eta) / sqrt(wave std^2 + sigma^2) >= {carried:.2f} on x, y",
            "how": "the pose samples that arrived against the true pose, over the sea's stationary std (S-15)",
            "met": bool(carried >= 0.7),
        }
    )
    rows.append(
        {
            "goal": "wave filter: tau's power in w0 +- 30 % >= 10x below the same run without it",
            "measured": "; ".join(f"{e} {v:.3g}x" for e, v in ratio.items()) + " (worst axis and scenario)",
            "how": "Welch PSD of tau after 20 s integrated over the band, without / with wave_filter, pose 50 Hz, 1 kHz",
            "met": all(v >= 10.0 for v in ratio.values()),
        }
    )
    return rows


def _goal_table(rows: list[dict[str, Any]]) -> str:
    return markdown.table(
        ("goal", "measured", "how measured", "met"),
        [(r["goal"], r["measured"], r["how"], "yes" if r["met"] else "**no**") for r in rows],
    )


def _runs_table(s: Study) -> str:
    rows = []
    for c in s.goal_runs + s.law_runs:
        f = c.figures
        err = ", ".join(f"{x:.3g}" for x in f["cross_track"]) if "cross_track" in f else f"{f['planar_rms']:.3g}"
        if c.scenario == "a" and not f["finished"]:
            err += " (not finished)"
        share = f"{f['command_share']:.3g}" if "command_share" in f else "—"
        rows.append((c.label, _statuses(c), err, f"{f['heading_rms']:.3g}", f"{f['tau_demand_ratio']:.3g}", share))
    header = (
        "run",
        "statuses",
        "steady cross-track per leg [m] / planar RMS [m]",
        "heading RMS [rad]",
        "max tau_demand / box",
        "max command / limit",
    )
    return markdown.table(header, rows)


def _statuses(c: Any) -> str:
    return ", ".join(f"{k} {v}" for k, v in c.status_counts.items())


def _slashed(values: Any, fmt: str = ".3g", scale: float = 1.0) -> str:
    return " / ".join(f"{scale * x:{fmt}}" for x in values)


def _wave_table(s: Study) -> str:
    header = (
        "scenario",
        "estimator",
        "tau wave-band power without / with the wave filter (x, y, psi)",
        "std(eta_measured - eta) [mm, mm, mrad]",
        "expected [mm, mm, mrad]",
    )
    rows = [
        (
            f"({r['scenario']})",
            r["estimator"],
            _slashed(r["ratio"]),
            _slashed(r["pose_wave_std"], ".2f", 1e3),
            _slashed(r["expected_std"], ".2f", 1e3),
        )
        for r in s.wave_band
    ]
    return markdown.table(header, rows)


def _model_table(s: Study) -> str:
    return markdown.table(
        ("plant", "estimator", "tau RMS / full-state noise-free (x, y, psi)"),
        [(r["plant"], r["estimator"], _slashed(r["ratio"])) for r in s.model_error],
    )


def _wave_model_table(s: Study) -> str:
    return markdown.table(
        ("estimator", "wave model", "steady cross-track per leg [m]", "heading RMS [rad]"),
        [
            (
                r["estimator"],
                r["wave_model"],
                ", ".join(f"{x:.3g}" for x in r["cross_track"]),
                f"{r['heading_rms']:.3g}",
            )
            for r in s.wave_model
        ],
    )


def _box_text(s: Study) -> str:
    goal, lab = disturbance_share(0.1), disturbance_share(LAB_SCALE)
    header = ("run", "statuses", "planar RMS [m]", "heading RMS [rad]", "max tau_demand / box", "max command / limit")
    rows = [
        (
            c.label,
            _statuses(c),
            f"{c.figures['planar_rms']:.3g}",
            f"{c.figures['heading_rms']:.3g}",
            f"{c.figures['tau_demand_ratio']:.3g}",
            f"{c.figures['command_share']:.3g}",
        )
        for c in s.lab_ellipse
    ]
    return (
        f"Peak of abs(d) over 300 s as a share of the tau box [8, 3, 2]: (50)/10 "
        f"{_slashed(goal, '.2f')}, (50)/50 {_slashed(lab, '.2f')} (x, y, psi).\n\n" + markdown.table(header, rows)
    )


def _figure(s: Study, out: pathlib.Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    titles = {"a": "(a) route by ALOS", "b": "(b) route as a trajectory", "c": "(c) ellipse (49), (50)/10"}
    for scenario, ax in zip("abc", axes):
        for c in (c for c in s.goal_runs if c.scenario == scenario):
            if scenario == "a":
                ax.plot(c.trace["t"], c.trace["error"], lw=0.7, label=c.label[4:])
            else:
                ax.semilogy(c.trace["t"], np.maximum(c.trace["error"], 1e-6), lw=0.7, label=c.label[4:])
        ax.set_ylabel("cross-track error [m]" if scenario == "a" else "planar error [m]")
        if scenario == "a":
            ax.set_ylim(-0.1, 0.1)
        ax.axvline(AFTER, color="k", lw=0.5, ls=":")
        ax.set_xlabel("t [s]")
        ax.set_title(titles[scenario], fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(out / "lab_day.png", dpi=110)
    plt.close(fig)


def report(s: Study, out: pathlib.Path | None = None, quick: bool = False) -> str:
    if out is not None:
        _figure(s, out)
    return (
        "\n\n".join(
            [
                "## A day in the lab" + (" — quick form" if quick else ""),
                "### Goals",
                _goal_table(goals(s)),
                "### Every run",
                _runs_table(s),
                "### Wave filtering and the wave motion in the pose samples",
                _wave_table(s),
                "### (c) without the sea, pose at 1 kHz, plant error",
                _model_table(s),
                "### (c) and the tau box",
                _box_text(s),
                "### The estimators' wave model: the sea's or the defaults ((a), control 50 Hz)",
                _wave_model_table(s),
            ]
            + (["![lab day](lab_day.png)"] if out is not None else [])
        )
        + "\n"
    )


def run(out_dir: pathlib.Path, quick: bool = False) -> str:
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    return report(measure_all(quick), out, quick)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="one short run per scenario")
    ap.add_argument("--out", default=None, help="folder for the figure (default: a temporary one)")
    a = ap.parse_args(argv)
    if a.out:
        print(run(pathlib.Path(a.out), a.quick))
    else:
        with tempfile.TemporaryDirectory() as d:
            print(run(pathlib.Path(d), a.quick))


if __name__ == "__main__":
    main()
