"""Running a mission: the route, guidance, environment, sensor, estimator and actuators of a
MissionConfig compiled to one shipbs.simulate run (the one runner: the C++ Autopilot against
the plant), its metrics, and the files it writes."""

from __future__ import annotations

import contextlib
import json
import os
import pathlib
import tempfile
from dataclasses import dataclass
from typing import Any, Callable, Iterator, Optional

import numpy as np

from .. import _core, simulation
from .. import sensing as sensing_mod
from ..files import check_writable_dir, deferred_interrupt
from ..noise import MeasurementNoise
from ..results import SimulationResult
from ..run_spec import RunSpec
from ..scenario import GAIN_DEFAULTS, Gains, Scenario
from ..simulation import make_controller, simulate_spec
from .config import MissionConfig, load

# Bytes per sample of the mission run's log (the largest of its arrays): t, status and the nine
# (N, 3) fields that _run_prepared asks simulate() for (and nu_hat with a sensor); and the cross-track error of a route.
LOG_ROW_BYTES = 8 + 4 + 9 * 3 * 8
NU_HAT_ROW_BYTES = 3 * 8  # with a sensor
CROSS_TRACK_ROW_BYTES = 8


def cross_track_error(positions: np.ndarray, waypoints: np.ndarray, legs: np.ndarray | None = None) -> np.ndarray:
    """Signed distance of each (x, y) to its leg's line (positive to starboard of the leg), a
    plain NumPy computation independent of the C++ guidance. `legs` gives the leg index per
    row; without it, the leg is followed along the route (follow_legs). Memory and time
    O(rows + legs)."""
    p = np.asarray(positions, dtype=float)[:, :2]
    w = np.asarray(waypoints, dtype=float)
    if legs is None:
        legs = follow_legs(p, w)
    k = np.clip(np.asarray(legs, dtype=int), 0, len(w) - 2)
    a, t, _ = _leg_frames(w)
    rel = p - a[k]
    return t[k, 0] * rel[:, 1] - t[k, 1] * rel[:, 0]


def _leg_frames(w: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Start, unit tangent and length of every leg."""
    a = w[:-1, :2]
    d = w[1:, :2] - a
    length = np.linalg.norm(d, axis=1)
    return a, d / length[:, None], length


# Rows examined at once when following the legs (doubled while no switch is found).
FOLLOW_WINDOW = 256


def follow_legs(positions: np.ndarray, waypoints: np.ndarray) -> np.ndarray:
    """The leg of each row of a path sailed along the route, in order: it starts on the first
    leg and moves on to the next leg at the first row nearer (distance to the leg segment) to
    it than to the current one. Each leg looks at its own rows only (a window doubled until the
    switch is found), so time and memory are O(rows + legs), not rows x legs."""
    p = np.asarray(positions, dtype=float)[:, :2]
    a, t, length = _leg_frames(np.asarray(waypoints, dtype=float))

    def distance(rows: np.ndarray, k: int) -> np.ndarray:
        rel = rows - a[k]
        along = np.clip(rel @ t[k], 0.0, length[k])
        return np.hypot(rel[:, 0] - along * t[k, 0], rel[:, 1] - along * t[k, 1])

    out = np.empty(len(p), dtype=int)
    i, k, n_legs = 0, 0, len(length)
    while i < len(p):
        if k == n_legs - 1:
            out[i:] = k
            break
        window, j = FOLLOW_WINDOW, len(p)
        while True:
            stop = min(len(p), i + window)
            rows = p[i:stop]
            nearer = np.flatnonzero(distance(rows, k + 1) < distance(rows, k))
            if nearer.size:
                j = i + int(nearer[0])
                break
            if stop == len(p):
                break
            window *= 2
        out[i:j] = k
        i, k = j, k + 1
    return out


def _vessel(cfg: MissionConfig) -> _core.VesselModel:
    v = cfg["vessel"]
    if v["M"] is not None:
        return _core.VesselModel(np.asarray(v["M"], dtype=float), v["damping"] or {})
    return getattr(_core, v["preset"])()


def _route_time(w: np.ndarray, ramp: float) -> float:
    legs = np.linalg.norm(np.diff(w[:, :2], axis=0), axis=1)
    return float(np.sum(legs / w[:-1, 2]) + ramp)


@dataclass
class MissionResult:
    """A mission's run: ``result`` is the SimulationResult of the run (plot, to_pandas,
    save/load, metrics like any other); ``arrays`` its logs up to the end of the mission with
    the cross-track error and the guidance columns; ``metrics`` the mission's."""

    config: MissionConfig
    arrays: dict[str, np.ndarray]
    metrics: dict[str, Any]
    result: SimulationResult | None = None

    def save(self, out_dir: str | pathlib.Path) -> list[pathlib.Path]:
        """Writes result.npz, metrics.json and (unless output.figure = false) mission.png into
        out_dir: a complete result or none. Every file is first written to a temporary name;
        only when all are written are they renamed into place (Ctrl-C held meanwhile). Any
        failure or Ctrl-C before that removes the temporaries and leaves out_dir as it was."""
        out = pathlib.Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        logs = {k: v for k, v in self.arrays.items() if isinstance(v, np.ndarray)}
        writers: dict[str, Callable[[str], Any]] = {
            "result.npz": lambda p: np.savez_compressed(p, **logs),  # type: ignore[arg-type]
            "metrics.json": lambda p: pathlib.Path(p).write_text(json.dumps(self.metrics, indent=2) + "\n"),
        }
        if self.config["output"]["figure"]:
            from . import plot

            writers["mission.png"] = lambda p: plot.mission_figure(self, p)
        with _temporaries(out) as temporary:
            staged = [(temporary(name, write), out / name) for name, write in writers.items()]
            with deferred_interrupt():
                for tmp, target in staged:
                    os.replace(tmp, target)
        return [target for _, target in staged]


@contextlib.contextmanager
def _temporaries(out: pathlib.Path) -> Iterator[Callable[[str, Callable[[str], Any]], str]]:
    """temporary(name, write): `write` fills a new hidden file beside out/name, whose path is
    returned. Every such file still there when the block ends (not renamed) is removed."""
    made: list[str] = []

    def temporary(name: str, write: Callable[[str], Any]) -> str:
        fd, tmp = tempfile.mkstemp(dir=out, prefix=f".{name}.", suffix=pathlib.Path(name).suffix)
        made.append(tmp)
        os.close(fd)
        write(tmp)
        return tmp

    try:
        yield temporary
    finally:
        for tmp in made:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(tmp)


@dataclass
class PreparedMission:
    """Every object of a mission's run, built and checked: what its simulate() run is given."""

    config: MissionConfig
    controller: _core.Controller
    controller_name: str
    method: str
    model: _core.VesselModel
    reference: Optional[_core.Reference]
    feedback: Optional[_core.FeedbackReference]
    disturbance: _core.Disturbance
    environment: _core.Environment
    duration: float
    cut_at_finish: bool  # path following without a duration: ends 10 s after the last waypoint
    sensing: dict[str, Any]  # simulate()'s sensor= and estimator= ({} without a [sensor] section)


@contextlib.contextmanager
def _named(prefix: str, sep: str = ": ") -> Iterator[None]:
    """A TypeError/ValueError raised inside names the mission key it came from."""
    try:
        yield
    except (TypeError, ValueError) as e:
        raise type(e)(f"{prefix}{sep}{e}") from None


def _gains(cfg: MissionConfig) -> dict[str, Any]:
    """make_controller's gains keywords of controller.gains: a table of values, or a preset
    ("robust": Gains.robust for the mission's sensor noise and dt, docs/noise.md)."""
    gains = cfg["controller"]["gains"]
    if isinstance(gains, str):
        if gains == "paper":
            return {"gains": Gains()}
        if gains == "lab":  # the CyberShip II lab preset (docs/actuators.md), sized for the mission's dt
            from ..actuators import lab_gains

            return {"gains": lab_gains(_vessel(cfg), dt=float(cfg["mission"]["dt"]))}
        sens = cfg["sensors"]
        noise = MeasurementNoise(sens["noise_eta_std"], sens["noise_nu_std"])
        return {"gains": Gains.robust(noise, float(cfg["mission"]["dt"]))}
    unknown = sorted(set(gains) - set(GAIN_DEFAULTS))
    if unknown:
        raise ValueError(f"unknown gain(s) {unknown}; known: {', '.join(GAIN_DEFAULTS)}")
    return dict(gains)


def prepare(
    cfg: MissionConfig, *, controller: str | None = None, duration: float | None = None, method: str | None = None
) -> PreparedMission:
    """Builds and checks every object of the mission (no sample is run): a bad value is a
    ValueError/TypeError naming its key; a log beyond shipbs.simulation.MAX_LOG_BYTES is
    refused with the bytes it needs. `controller`, `duration` and `method` override the file's."""
    m, g, rm = cfg["mission"], cfg["guidance"], cfg["reference_model"]
    drift = cfg["wave_drift"]
    dt = float(m["dt"])
    with _named("vessel"):
        model = _vessel(cfg)
    ctrl_name = controller or m["controller"]
    c = cfg["controller"]
    with _named("controller.gains"):
        gains = _gains(cfg)
        make_controller(ctrl_name, model, discretization=c["discretization"], **gains)
    with _named("controller.limits"):
        make_controller(ctrl_name, model, limits=c["limits"], discretization=c["discretization"], **gains)
    with _named("controller.saturation_aware"):
        ctrl = make_controller(
            ctrl_name,
            model,
            limits=c["limits"],
            discretization=c["discretization"],
            saturation_aware=bool(c["saturation_aware"]),
            **gains,
        )
    # config.from_dict requires a route in the modes that read it.
    w = cfg.waypoints if cfg.waypoints is not None else np.zeros((0, 3))
    reference: _core.Reference | None = None
    feedback: _core.FeedbackReference | None = None
    mode = m["mode"]
    model_kw = {name: rm[name] for name in _core.ReferenceModelParams.FIELDS if name in rm}
    if mode == "trajectory" and cfg["trajectory"]["reference"] == "paper":
        reference = _core.PaperReference()  # the ellipse (49)
        planned = 300.0  # the paper's run
    elif mode == "trajectory":
        with _named("route"):
            reference = _core.WaypointTrajectory(
                w, turn_distance=cfg["route"]["turn_distance"], ramp_time=cfg["route"]["ramp_time"]
            )
        planned = reference.duration + 20.0
    elif mode == "path_following":
        with _named("guidance"):
            los = {k: g[k] for k in _core.LosGuidanceParams.FIELDS if k not in ("waypoints", "method")}
            guidance = _core.LosGuidance(w, method or g["method"], **los)
        with _named("reference_model"):
            feedback = _core.PathFollowingReference(
                guidance, dt, position=path_position(g["position"], ctrl_name), **model_kw
            )
        planned = _route_time(w, 40.0) * 1.2
    else:
        sp = cfg["setpoints"]
        with _named("setpoints"):
            feedback = _core.SetpointReference(
                list(map(float, sp["times"])), np.asarray(sp["values"], dtype=float), dt, **model_kw
            )
        planned = float(sp["times"][-1]) + 60.0
    T = float(duration or m["duration"] or planned)
    rows = int(round(T / dt)) + 1
    simulation.check_log_bytes(
        rows
        * (
            LOG_ROW_BYTES
            + (CROSS_TRACK_ROW_BYTES if len(w) else 0)
            + (NU_HAT_ROW_BYTES if cfg["sensor"]["pose"] is not None else 0)
        ),
        f"the mission ({rows} samples: mission.duration = {T!r} s at mission.dt = {dt!r} s)",
        "shorten mission.duration or raise mission.dt",
    )
    disturbance: _core.Disturbance = _core.ConstantDisturbance(0.0)
    drift_params: _core.WaveDriftParams | None = None
    if np.any(np.asarray(drift["mean"]) != 0) or np.any(np.asarray(drift["std"]) != 0):
        with _named("environment.wave_drift", "."):
            drift_seed = _core.resolve_seed(int(drift["seed"]), int(cfg["sensors"]["seed"]), "wave_drift")
            drift_params = _core.WaveDriftParams(
                **{**{k: drift[k] for k in drift}, "duration": T + 1.0, "seed": drift_seed}
            )
            drift_params.check()
        simulation.check_log_bytes(
            int((T + 1.0) / drift_params.grid_dt + 2) * 3 * 8 * 2,
            f"the wave drift over {T + 1.0!r} s at environment.wave_drift.grid_dt = {drift_params.grid_dt!r} s",
            "raise environment.wave_drift.grid_dt",
            kind="memory",
        )
    scale = float(cfg["disturbance"]["paper_scale"])
    if scale > 0:  # (50) times paper_scale; the plant adds the wave drift to it (environment.wave_drift)
        disturbance = _core.PaperDisturbance(scale)
    try:
        env = environment(cfg)
        if drift_params is not None:
            env.wave_drift = drift_params
        env.check()
        _core.WaveMotion(dt, env.wave)  # its discretization's range at this dt
    except (TypeError, ValueError) as e:  # the C++ names Environment's fields: name the file's sections
        text = str(e)
        section = "environment." if text.startswith(("current.", "wave.")) else "environment.waves."
        raise type(e)(section + text.replace("wave.", "waves.", 1)) from None
    sens = cfg["sensors"]
    sensing = _sensing(cfg)
    if sensing:  # the EKF's q_b from the declared drift and (50)'s rate bound (S-19, S-17)
        rate = float(sensing["sensor"]["pose"].get("rate", 0.0))
        sensing["estimator"] = sensing_mod.with_declared_disturbance(
            sensing["estimator"],
            model,
            1.0 / rate if rate > 0 else dt,
            drift=drift_params,
            rate_bound=scale * sensing_mod.PAPER_RATE_BOUND if scale > 0 else None,
        )
    if sensing and (np.any(np.asarray(sens["noise_eta_std"]) != 0) or np.any(np.asarray(sens["noise_nu_std"]) != 0)):
        raise ValueError(
            "sensor and sensors.noise_eta_std/noise_nu_std both give the measurement noise: "
            "with a [sensor] section give its noise in sensor.pose.noise_std"
        )
    return PreparedMission(
        cfg,
        ctrl,
        ctrl_name,
        method or g["method"],
        model,
        reference,
        feedback,
        disturbance,
        env,
        T,
        mode == "path_following" and duration is None and m["duration"] is None,
        sensing,
    )


def run(
    cfg: MissionConfig,
    *,
    controller: str | None = None,
    duration: float | None = None,
    method: str | None = None,
    plant: _core.VesselModel | None = None,
) -> MissionResult:
    """Runs a mission; `controller`, `duration` and `method` override the file's; `plant` is
    a VesselModel for the plant only (model-error studies: the controller and the estimator
    keep the mission's vessel)."""
    return _run_prepared(prepare(cfg, controller=controller, duration=duration, method=method), plant)


def _run_prepared(p: PreparedMission, plant: _core.VesselModel | None = None) -> MissionResult:
    cfg = p.config
    m, sens = cfg["mission"], cfg["sensors"]
    dt = float(m["dt"])
    w = cfg.waypoints if cfg.waypoints is not None else np.zeros((0, 3))
    mode = m["mode"]
    tracked = p.reference if p.reference is not None else p.feedback
    assert tracked is not None  # every mode sets one of them
    scenario = Scenario(
        vessel=p.model,
        eta0=np.array(m["eta0"]),
        nu0=np.array(m["nu0"]),
        reference=tracked,
        disturbance=p.disturbance,
        duration=p.duration,
    )
    spec = RunSpec.of(
        scenario,
        p.controller,
        dt=dt,
        substeps=int(m["substeps"]),
        noise_std=None if p.sensing else MeasurementNoise(_vec(sens["noise_eta_std"]), _vec(sens["noise_nu_std"])),
        seed=int(sens["seed"]),
        environment=p.environment,
        actuators=_core.ActuatorSystemParams(allocator=cfg["actuators"]["allocator"])
        if cfg["actuators"]["enabled"]
        else False,
        fields=["eta", "nu", "eta_d", "tau", "tau_demand", "d_hat", "tau_applied", "eta_hat", "eta_measured"]
        + (["nu_hat"] if p.sensing else []),
        plant=plant,
        **p.sensing,
    )
    result = simulate_spec(spec)  # a mission is one RunSpec, run as simulate runs it
    arrays = _arrays(result, cfg, mode)
    arrays = dict(arrays)
    if p.cut_at_finish:
        done = np.flatnonzero(arrays["guidance"][:, 4] > 0)
        if len(done):  # path following ends at the last waypoint: keep 10 s after it
            end = min(len(arrays["t"]), done[0] + int(round(10.0 / dt)) + 1)
            arrays = {k: (v[:end] if isinstance(v, np.ndarray) else v) for k, v in arrays.items()}
    if len(w):
        # the leg of each sample: the guidance's, or the one the reference is on
        legs = arrays["guidance"][:, 1] if mode == "path_following" else follow_legs(arrays["eta_d"], w)
        arrays["cross_track"] = cross_track_error(arrays["eta"], w, legs)
    metrics = _metrics(cfg, arrays, p.controller_name, p.method)
    if isinstance(p.feedback, _core.PathFollowingReference):
        metrics["path_position"] = p.feedback.position
    return MissionResult(cfg, arrays, metrics, result)


def _sensing(cfg: MissionConfig) -> dict[str, Any]:
    """simulate()'s sensor= and estimator= of the [sensor] and [estimator] sections (none: {})."""
    sensor, estimator = cfg["sensor"], cfg["estimator"]
    if sensor["pose"] is None and estimator["kind"] is None:
        return {}
    if sensor["pose"] is None:
        raise ValueError("estimator.kind needs a sensor: give [sensor] with at least sensor.pose")
    spec: dict[str, Any] = {name: dict(sensor[name]) for name in _core.SENSOR_CHANNELS if sensor[name] is not None}
    spec["wrap_heading"] = bool(sensor["wrap_heading"])
    if sensor["seed"] is not None:
        spec["seed"] = int(sensor["seed"])
    kind = estimator["kind"] or "ekf"
    params = {k: v for k, v in estimator.items() if k != "kind" and v is not None}
    return {"sensor": spec, "estimator": {"kind": kind, **params}}


def _arrays(result: SimulationResult, cfg: MissionConfig, mode: str) -> dict[str, Any]:
    """The mission's logs from the run: the SimulationResult's, eta_measured (what the pose
    sensor delivered, or the full-state measurement), and the guidance columns [cross-track,
    leg, heading command (NaN), integral state (NaN), finished] computed from the route."""
    a: dict[str, Any] = {
        k: np.asarray(getattr(result, k)) for k in ("t", "eta", "nu", "eta_d", "tau", "tau_demand", "d_hat", "status")
    }
    measured = np.asarray(result.eta_measured)
    a["eta_measured"] = np.where(np.isnan(measured), np.asarray(result.eta_hat), measured)
    a["plant_diverged"] = bool(result.summary["plant_diverged"])
    w = cfg.waypoints
    n = len(a["t"])
    guidance = np.full((n, 5), np.nan)
    guidance[:, 4] = 0.0
    if mode == "path_following" and w is not None:
        radius = cfg["guidance"]["acceptance_radius"]
        legs = _legs_sailed(a["eta"], w, radius)
        guidance[:, 0] = cross_track_error(a["eta"], w, legs)
        guidance[:, 1] = legs
        done = np.linalg.norm(a["eta"][:, :2] - w[-1, :2], axis=1) < radius
        guidance[:, 4] = np.maximum.accumulate(done & (legs == len(w) - 2)).astype(float)
    a["guidance"] = guidance
    return a


def _legs_sailed(eta: np.ndarray, w: np.ndarray, radius: float) -> np.ndarray:
    """The leg index per row as the guidance switches (SPEC §13): from leg k to k + 1 once the
    position is inside the acceptance circle of its end or past (length - radius) along it."""
    a, b = w[:-1, :2], w[1:, :2]
    d = b - a
    length = np.linalg.norm(d, axis=1)
    t = d / length[:, None]
    legs = np.empty(len(eta), dtype=int)
    k = 0
    for i, p in enumerate(eta[:, :2]):
        while k < len(length) - 1 and (
            np.linalg.norm(p - b[k]) < radius or float((p - a[k]) @ t[k]) > length[k] - radius
        ):
            k += 1
        legs[i] = k
    return legs


def path_position(position: str, controller: str) -> str:
    """The PathFollowingReference position of a mission's guidance.position: "auto" is the
    virtual target for the singular law (47), whose alpha' has |z1|^(gamma - 1) and so cannot
    follow a reference that holds z1 = 0 in x and y, and the measured position otherwise (the
    guidance then decides the path alone; docs/missions.md gives the measurements)."""
    if position != "auto":
        return position
    return "virtual_target" if controller == "singular" else "measured"


def environment(cfg: MissionConfig) -> _core.Environment:
    """The mission's current, waves and velocity sensor as a shipbs.Environment (its
    sections' keys are the fields of OceanCurrentParams and WaveMotionParams)."""
    env = _core.Environment(velocity_through_water=bool(cfg["sensors"]["velocity_through_water"]))
    for name in _core.OceanCurrentParams.FIELDS:
        setattr(env.current, name, cfg["current"][name])
    for name in _core.WaveMotionParams.FIELDS:
        setattr(env.wave, name, cfg["waves"][name])
    return env


def _vec(v: Any) -> list[float]:
    a = np.asarray(v, dtype=float)
    return (np.full(3, float(a)) if a.ndim == 0 else a).tolist()


def _metrics(cfg: MissionConfig, a: dict[str, Any], controller: str, method: str) -> dict[str, Any]:
    status = a["status"]
    mode = cfg["mission"]["mode"]
    # statuses, peak |tau| and the trajectory errors: the C++ RunMetrics (shipbs.metrics)
    zero = np.zeros((len(status), 3))  # d is not logged here; no d score is read
    scores = _core.score_log(a["t"], a["eta"], a["eta_d"], a["tau"], zero, zero, status, thresholds=[])
    rows = scores["status_rows"]
    out: dict[str, Any] = {
        "name": cfg["mission"]["name"],
        "mode": mode,
        "controller": controller,
        "samples": len(status),
        "status_counts": {str(_core.Status(code).name): int(rows[code]) for code in sorted(rows)},
        "only_ok_or_saturated": sum(rows.values()) == rows.get(0, 0) + rows.get(1, 0)
        and not scores["other_status_rows"],
        "plant_diverged": bool(a["plant_diverged"]),
        "tau_abs_max": [float(v) for v in scores["peak_tau"]],
        "final_eta": a["eta"][-1].tolist(),
    }
    if mode == "path_following":
        out["guidance"] = method
        done = np.flatnonzero(a["guidance"][:, 4] > 0)
        out["finished"] = bool(len(done))
        out["finish_time"] = float(a["t"][done[0]]) if len(done) else None
    if mode == "trajectory":
        out["position_error_max"] = float(scores["max_pos"])
        out["position_error_rms"] = float(scores["rms_pos"])
    if "cross_track" in a and cfg.waypoints is not None:
        out["steady_cross_track"] = steady_cross_track(a, cfg.waypoints, mode)
    return out


def steady_cross_track(a: dict[str, Any], w: np.ndarray, mode: str, settle: float = 0.7) -> list[float]:
    """Largest |cross-track error| per leg over its steady part: from `settle` of its length to
    1.5 m before its end (where turns begin: turn distance or acceptance radius), NaN if not
    sailed. A row's leg is the guidance's in path following, else the leg the reference (or
    the path sailed) follows along the route (follow_legs); one pass over the rows."""
    eta = np.asarray(a["eta"], dtype=float)
    if mode == "path_following":
        legs = np.asarray(a["guidance"][:, 1], dtype=int)
    else:  # the leg the reference is on (the path sailed when there is none)
        legs = follow_legs(np.asarray(a["eta_d"] if "eta_d" in a else eta, dtype=float), w)
    k = np.clip(legs, 0, len(w) - 2)
    start, tangent, length = _leg_frames(np.asarray(w, dtype=float))
    s = np.einsum("nk,nk->n", eta[:, :2] - start[k], tangent[k])
    xte = np.abs(a["cross_track"]) if "cross_track" in a else np.abs(cross_track_error(eta, w, k))
    on = (legs >= 0) & (legs < len(length)) & (s > settle * length[k]) & (s < length[k] - 1.5)
    peak = np.full(len(length), -np.inf)
    np.maximum.at(peak, k[on], xte[on])
    return [float(v) if np.isfinite(v) else float("nan") for v in peak]


def run_file(path: str | pathlib.Path, **overrides: Any) -> MissionResult:
    return run(load(path), **overrides)


def main(
    path: str,
    out_dir: str | None = None,
    *,
    controller: str | None = None,
    duration: float | None = None,
    mcap: str | None = None,
) -> int:
    """`shipbs run FILE.toml`: checks the file, the mission's objects and the output directory
    (a mistake: one line on stderr, exit status 2, before anything runs), runs the mission,
    writes its files (and an MCAP file at `mcap`), prints the metrics. Exit status 1 if the
    plant diverged."""
    from ..arguments import usage_error

    out = pathlib.Path(out_dir) if out_dir else pathlib.Path(path).with_suffix("")
    try:
        cfg = load(path)
        prepared = prepare(cfg, controller=controller, duration=duration)
        check_writable_dir(out, "--out")
    except (TypeError, ValueError) as e:
        return usage_error("run", str(e))
    r = _run_prepared(prepared)
    files = r.save(out)
    if mcap is not None:
        from ..mcap_log import write_mcap

        files.append(write_mcap(mcap, r.arrays, {"kind": "mission", "metrics": r.metrics}))
    print(json.dumps(r.metrics, indent=2))
    for f in files:
        print(f"wrote {f}")
    return 1 if r.metrics["plant_diverged"] else 0
