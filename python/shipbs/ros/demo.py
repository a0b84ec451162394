"""`shipbs ros demo`: the autopilot node and the plant node as two processes over DDS, a
recorder in this process, then the result (as ``shipbs run --save``), an MCAP file and the
measured goals beside the in-process simulation of the same configuration.

Files in --out: autopilot.yaml and plant.yaml (the checked parameters each node was started
with), result.npz (SimulationResult.load), run.mcap (shipbs.read_mcap), metrics.json (tracking
errors over DDS and in process, lost and late cycles, odometry -> wrench latency, stop times),
and each node's stats.
"""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional

import numpy as np

from .. import _core, metrics
from ..files import check_writable_dir, write_text
from . import parameters

STARTUP_TIMEOUT = 30.0  # s for both nodes to come up and the first pose to be recorded
STOP_TIMEOUT = 5.0  # s after SIGINT before a node is killed (the goal is 1 s)


@dataclass
class DemoSetup:
    autopilot: dict[str, Any]
    plant: dict[str, Any]
    duration: float
    out: Path
    realtime: int = 0  # SCHED_FIFO priority of the two nodes (0: none)


def check_demo(
    params_file: Optional[str],
    overrides: dict[str, Any],
    trigger: str,
    duration: float,
    out: str,
    realtime: int = 0,
    mission: Optional[str] = None,
) -> DemoSetup:
    """Both nodes' checked parameters: a mission file's (parameters.mission_parameters), then
    each -p to the node(s) that have the parameter; the plant runs until the demo stops it;
    ValueError naming a bad parameter, the mission or --out."""
    ap_defaults, plant_defaults = parameters.autopilot_defaults(), parameters.plant_defaults()
    unknown = sorted(k for k in overrides if k not in ap_defaults and k not in plant_defaults)
    if unknown:
        parameters.check_values({unknown[0]: overrides[unknown[0]]}, {**ap_defaults, **plant_defaults})
    out_dir = Path(out).resolve()  # made (and proved writable) once the parameters are good
    ap_mission, plant_mission = parameters.mission_parameters(mission) if mission else ({}, {})
    ap = parameters.configure(
        "autopilot",
        {
            **ap_mission,
            "trigger": trigger,
            **{k: v for k, v in overrides.items() if k in ap_defaults},
            "stats_file": str(out_dir / "autopilot_stats.json"),
        },
        params_file,
    )
    plant = parameters.configure(
        "plant",
        {
            **plant_mission,
            **{k: v for k, v in overrides.items() if k in plant_defaults},
            "duration": 0.0,
            "stats_file": str(out_dir / "plant_stats.json"),
        },
        params_file,
    )
    if not ap["estimator.enabled"]:
        raise ValueError(
            "parameter 'estimator.enabled': the demo compares with the in-process run, which has the estimator"
        )
    if ap["reference.kind"] == "topic":
        raise ValueError(
            "parameter 'reference.kind': the demo has no reference publisher; use paper, setpoint or mission"
        )
    if ap["topics.odometry"] != plant["topics.odometry"] or ap["topics.wrench"] != plant["topics.wrench"]:
        raise ValueError("the autopilot's and the plant's topics.odometry and topics.wrench must be the same")
    check_writable_dir(out_dir, "--out")
    return DemoSetup(ap, plant, float(duration), out_dir, realtime)


def _yaml(node: str, values: dict[str, Any]) -> str:
    """A ros__parameters file of dotted names, nested by their parts."""
    import yaml

    tree: dict[str, Any] = {}
    for name, value in values.items():
        *parents, leaf = name.split(".")
        branch = tree
        for part in parents:
            branch = branch.setdefault(part, {})
        branch[leaf] = value
    return yaml.safe_dump({node: {"ros__parameters": tree}}, sort_keys=False)


def _start(kind: str, setup: DemoSetup) -> subprocess.Popen:
    """The node as a process, with the parameter file it gets and its output in KIND.log."""
    values = setup.autopilot if kind == "autopilot" else setup.plant
    path = write_text(setup.out / f"{kind}.yaml", _yaml(parameters.node_name(kind), values))
    cmd = [sys.executable, "-m", "shipbs", "ros", kind, "--params-file", str(path), "--realtime", str(setup.realtime)]
    with open(setup.out / f"{kind}.log", "w") as log:  # the child keeps its own descriptor
        return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)


def stop(process: subprocess.Popen) -> float:
    """SIGINT, then the seconds until the process exited (killed after STOP_TIMEOUT: inf)."""
    if process.poll() is not None:
        return math.nan
    start = time.perf_counter()
    process.send_signal(signal.SIGINT)
    try:
        process.wait(STOP_TIMEOUT)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()
        return math.inf
    return time.perf_counter() - start


class Recorder:
    """A node of this process that keeps every message of the demo's topics by stamp."""

    def __init__(self, setup: DemoSetup) -> None:
        from geometry_msgs.msg import WrenchStamped
        from nav_msgs.msg import Odometry
        from rclpy.node import Node
        from std_msgs.msg import Int32

        from . import messages

        self.node = Node("shipbs_demo_recorder")
        self.state: dict[int, tuple] = {}
        self.applied: dict[int, np.ndarray] = {}
        self.disturbance: dict[int, np.ndarray] = {}
        self.estimate: list[tuple[int, np.ndarray, Any]] = []
        self.d_hat: list[tuple[int, np.ndarray]] = []
        self.status: list[int] = []
        ap, plant = setup.autopilot, setup.plant
        ns = lambda t: int(round(t * 1e9))  # noqa: E731

        def on_state(m: Odometry) -> None:
            t, eta, nu = messages.pose_of(m)
            self.state[ns(t)] = (eta, nu)

        def on_wrench(store: dict) -> Any:
            def f(m: WrenchStamped) -> None:
                t, tau = messages.tau_of(m)
                store[ns(t)] = tau

            return f

        def on_estimate(m: Odometry) -> None:
            t, eta, nu = messages.pose_of(m)
            self.estimate.append((ns(t), eta, nu))

        def on_d_hat(m: WrenchStamped) -> None:
            t, d = messages.tau_of(m)
            self.d_hat.append((ns(t), d))

        def on_status(m: Int32) -> None:
            self.status.append(m.data)

        depth = 1000
        n = self.node
        n.create_subscription(Odometry, plant["topics.state"], on_state, depth)
        n.create_subscription(WrenchStamped, plant["topics.applied"], on_wrench(self.applied), depth)
        n.create_subscription(WrenchStamped, plant["topics.disturbance"], on_wrench(self.disturbance), depth)
        n.create_subscription(Odometry, ap["topics.estimate"], on_estimate, depth)
        n.create_subscription(WrenchStamped, ap["topics.disturbance"], on_d_hat, depth)
        n.create_subscription(Int32, ap["topics.status"], on_status, depth)

    def last_time(self) -> float:
        return max(self.state) * 1e-9 if self.state else -math.inf


def _latest(stamps: np.ndarray, t_ns: np.ndarray) -> np.ndarray:
    """Index of the latest stamp <= each t (clipped to 0)."""
    return np.clip(np.searchsorted(stamps, t_ns, side="right") - 1, 0, None)


def result_arrays(rec: Recorder, reference: _core.Reference, duration: float) -> dict[str, np.ndarray]:
    """The rows t_k of the plant with the wrench it applied over [t_k, t_k+1], the reference at
    t_k, and the autopilot's latest estimate at or before t_k."""
    keys = np.array(
        sorted(k for k in rec.state if k in rec.applied and k in rec.disturbance and k <= duration * 1e9 + 1)
    )
    t = keys * 1e-9
    eta = np.array([rec.state[k][0] for k in keys])
    nu = np.array([rec.state[k][1] for k in keys])
    eta_d = np.array([reference.at(float(x))[0] for x in t])
    # one status per estimate, both in publishing order (reliable, in-order topics)
    n = min(len(rec.estimate), len(rec.status))
    paired = sorted(zip(rec.estimate[:n], rec.status[:n]), key=lambda e: e[0][0])
    status = np.array([s for _, s in paired], dtype=np.int32)
    est = [e for e, _ in paired]
    est_ns = np.array([e[0] for e in est])
    i = _latest(est_ns, keys)
    d_hat = sorted(rec.d_hat, key=lambda e: e[0])
    j = _latest(np.array([e[0] for e in d_hat]), keys)
    tau = np.array([rec.applied[k] for k in keys])
    return {
        "t": t,
        "eta": eta,
        "nu": nu,
        "eta_d": eta_d,
        "tau": tau,
        "tau_applied": tau,
        "d": np.array([rec.disturbance[k] for k in keys]),
        "d_hat": np.array([d_hat[x][1] for x in j]),
        "eta_hat": np.array([est[x][1] for x in i]),
        "nu_hat": np.array([est[x][2] for x in i]),
        "status": status[i] if len(status) else np.zeros(len(keys), dtype=np.int32),
    }


def position_errors(t: np.ndarray, eta: np.ndarray, eta_d: np.ndarray, after: float) -> dict[str, float]:
    e = np.hypot(*(eta - eta_d)[t >= after, :2].T)
    return {"max": float(e.max()), "rms": float(np.sqrt(np.mean(e**2)))}


def _reference(step: Any) -> _core.Reference:
    reference = step.reference
    assert isinstance(reference, _core.Reference)  # check_demo refuses reference.kind topic
    return reference


def in_process(setup: DemoSetup) -> Any:
    """The same configuration simulated in one process (shipbs.simulate): the plant's dt, sensor
    and sea, the autopilot's controller, estimator and reference."""
    from ..scenario import Scenario
    from ..simulation import simulate

    ap, plant = setup.autopilot, setup.plant
    step = parameters.build_autopilot(ap)
    vessel = parameters.build_plant(plant)
    cfg = _core.SimulationConfig(dt=vessel.dt, substeps=int(plant["substeps"]), duration=setup.duration)
    sensing = _core.SensingConfig(enabled=True)
    parameters._set_struct(sensing.sensor, "sensor", plant)
    parameters._set_struct(sensing.estimator, "estimator", ap)
    cfg.sensing = sensing
    cfg.seed, cfg.environment = int(plant["seed"]), vessel.environment  # the plant's sea and seed
    sc = Scenario(
        vessel=parameters.vessel_model(plant),
        reference=_reference(step),
        disturbance=vessel.disturbance,
        eta0=np.asarray(plant["eta0"], dtype=float),
        nu0=np.asarray(plant["nu0"], dtype=float),
        duration=setup.duration,
    )
    return simulate(sc, step.controller, config=cfg)


def run_demo(setup: DemoSetup) -> int:
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    from ..results import SimulationResult

    rclpy.init()
    processes: dict[str, subprocess.Popen] = {}
    stop_s: dict[str, float] = {}
    try:
        rec = Recorder(setup)
        executor = SingleThreadedExecutor()
        executor.add_node(rec.node)
        processes["autopilot"] = _start("autopilot", setup)
        processes["plant"] = _start("plant", setup)
        begin = time.perf_counter()
        while rec.last_time() < setup.duration + 2.0 / float(setup.plant["rate"]):
            executor.spin_once(timeout_sec=0.05)
            failed = [k for k, p in processes.items() if p.poll() is not None]
            if failed:
                raise RuntimeError(f"the {failed[0]} node exited early (see {setup.out / (failed[0] + '.log')})")
            if not rec.state and time.perf_counter() - begin > STARTUP_TIMEOUT:
                raise RuntimeError(f"no plant state within {STARTUP_TIMEOUT:g} s: the nodes did not come up")
        for kind in ("plant", "autopilot"):
            stop_s[kind] = stop(processes[kind])
        for _ in range(5):
            executor.spin_once(timeout_sec=0.05)
        rec.node.destroy_node()
    finally:
        for p in processes.values():
            if p.poll() is None:
                p.kill()
                p.wait()
        if rclpy.ok():
            rclpy.shutdown()

    reference = _reference(parameters.build_autopilot(setup.autopilot))
    arrays = result_arrays(rec, reference, setup.duration)
    counts: dict[str, Any] = {
        name: int(np.sum(arrays["status"] == code)) for code, name in metrics.STATUS_NAMES.items()
    }
    counts.update(plant_diverged=False, stopped_early=False)
    dt = 1.0 / float(setup.plant["rate"])
    config = {"autopilot": setup.autopilot, "plant": setup.plant, "over": "dds"}
    result = SimulationResult(arrays, str(setup.autopilot["controller.kind"]), dt, config, counts)
    result.save(setup.out / "result.npz")
    result.to_mcap(setup.out / "run.mcap", rate=None)

    direct = in_process(setup)
    after = min(20.0, setup.duration / 2)
    ap_stats = json.loads((setup.out / "autopilot_stats.json").read_text())
    plant_stats = json.loads((setup.out / "plant_stats.json").read_text())
    dds = position_errors(result.t, result.eta, result.eta_d, after)
    ref = position_errors(direct.t, direct.eta, direct.eta_d, after)
    goals = {
        "duration_s": setup.duration,
        "trigger": setup.autopilot["trigger"],
        "rows": len(result.t),
        "position_error_after_s": after,
        "position_error_dds_m": dds,
        "position_error_in_process_m": ref,
        "position_error_ratio_max": dds["max"] / ref["max"],
        "position_error_ratio_rms": dds["rms"] / ref["rms"],
        "late_plant_ticks": plant_stats["late_ticks"],
        "plant_ticks": plant_stats["ticks"],
        "late_plant_ticks_fraction": plant_stats["late_ticks"] / max(1, plant_stats["ticks"]),
        "autopilot": ap_stats,
        "stop_after_sigint_s": stop_s,
        "realtime_priority": setup.realtime,
        "load_average": os.getloadavg(),
    }
    write_text(setup.out / "metrics.json", json.dumps(goals, indent=2) + "\n")
    print(result.summary())
    print(
        f"over DDS: max position error after {after:g} s {dds['max']:.3g} m (in process {ref['max']:.3g} m, "
        f"ratio {goals['position_error_ratio_max']:.3g}); late plant ticks {plant_stats['late_ticks']} of "
        f"{plant_stats['ticks']}; odometry -> wrench median {ap_stats['odometry_to_wrench_us']['median']:.0f} us "
        f"(step {ap_stats['step_us']['median']:.0f} us); stop after SIGINT "
        + ", ".join(f"{k} {v:.2f} s" for k, v in stop_s.items())
    )
    print(f"wrote {setup.out / 'result.npz'}, {setup.out / 'run.mcap'}, {setup.out / 'metrics.json'}")
    return 0
