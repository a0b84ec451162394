"""The ROS parameters of the nodes, declared from the C++ field lists (no list written again).

A parameter of a C++ struct is named by its path in the struct: ``controller.k1``,
``controller.observer.kappa1``, ``estimator.ekf.q_eta``, ``sensor.pose.rate``; the paths and
defaults are the bound structs' ``FLAT_FIELDS`` and their C++ defaults, so a field added in C++
is a ROS parameter with no edit here. The nodes' own parameters (rate, topics, reference, ...)
are the tables ``AUTOPILOT`` and ``PLANT`` below. A ``ros__parameters`` YAML file
(``load_parameter_file``) and the values are checked before a node starts: an unknown name, a
wrong type or a value the C++ ``check()`` rejects is a ValueError naming the parameter.
"""

from __future__ import annotations

import difflib
import math
import re
from pathlib import Path
from typing import Any, Mapping, Optional, Union

import numpy as np

from .. import _core
from ..simulation import CONTROLLERS
from .step import AutopilotStep, TopicReference

Value = Union[bool, int, float, str, list]

# NTNU's CyberShip II suite: measurement/odom in, control/force/command out.
AUTOPILOT: dict[str, Value] = {
    "rate": 50.0,  # control cycles per second (timer trigger); the nominal h otherwise
    "trigger": "timer",  # "timer": a fixed-rate cycle on the newest pose; "odometry": a cycle per pose
    "vessel": "cybership2",
    "topics.odometry": "measurement/odom",
    "topics.wrench": "control/force/command",
    "topics.status": "control/status",
    "topics.estimate": "control/estimate",
    "topics.disturbance": "control/disturbance_estimate",
    "topics.reference": "control/reference",
    "topics.reference_command": "control/reference_command",  # in, with reference.kind topic
    "topics.actuator_commands": "control/actuator_commands",  # with allocation.enabled
    "topics.delivered": "control/force/delivered",  # the wrench the actuators deliver (allocation.enabled)
    # "paper": the ellipse (49); "setpoint": reference.setpoint held; "mission": the route of
    # the trajectory-mode mission file reference.mission (docs/missions.md); "topic": the
    # newest nav_msgs/Odometry on topics.reference_command (reference.setpoint until then)
    "reference.kind": "paper",
    "reference.setpoint": [0.0, 0.0, 0.0],
    "reference.mission": "",
    "controller.kind": "nonsingular",
    "estimator.enabled": True,
    "allocation.enabled": False,  # allocate tau onto CyberShip II's actuators (SPEC §12)
    "stats_file": "",  # where to write the cycle statistics as JSON at exit ("" : nowhere)
    "autostart": True,  # configure and activate the (lifecycle) node at start
}
PLANT: dict[str, Value] = {
    "rate": 50.0,  # plant steps (and sensor ticks) per second of wall clock; dt = 1 / rate
    "substeps": 1,
    "vessel": "cybership2",
    "disturbance": "paper",  # "paper" (50), "paper_tenth" or "zero"
    "eta0": [-0.5, 0.6, math.pi / 4],  # the paper's initial pose
    "nu0": [0.0, 0.0, 0.0],
    "duration": 0.0,  # stop after this much simulated time (0: run until stopped)
    # the run's seed, as SimulationConfig.seed: sensor.seed and environment.wave.seed left at -1
    # (derived) are derived from it as simulate derives them (core/seeds.hpp)
    "seed": 0,
    "topics.odometry": "measurement/odom",
    "topics.wrench": "control/force/command",
    "topics.state": "plant/state",
    "topics.disturbance": "plant/disturbance",
    "topics.applied": "plant/applied_wrench",
    "stats_file": "",
}
DISTURBANCES = {"paper": 1.0, "paper_tenth": 0.1, "zero": 0.0}
REFERENCES = ("paper", "setpoint", "mission", "topic")
TRIGGERS = ("timer", "odometry")
VESSELS = ("cybership2", "cybership2_skjetne2004")


# A ROS integer parameter is an int64: a seed left to be derived from the run's (the C++
# DERIVED_SEED, 2^64 - 1) is -1 there.
ROS_DERIVED_SEED = -1


def _plain(value: Any) -> Value:
    """A C++ default as a ROS parameter value: a list of 3 floats, a float, an int, a bool or a str."""
    if isinstance(value, np.ndarray):
        return [float(x) for x in value]
    if isinstance(value, int) and not isinstance(value, bool) and value == _core.DERIVED_SEED:
        return ROS_DERIVED_SEED
    if isinstance(value, (bool, int, float, str)):
        return value
    raise TypeError(f"no ROS parameter type for {type(value).__name__}")


def struct_parameters(prefix: str, struct: Any) -> dict[str, Value]:
    """{prefix.path: default} of a bound C++ struct, from its FLAT_FIELDS."""
    out: dict[str, Value] = {}
    for path in type(struct).FLAT_FIELDS.values():
        value = struct
        for part in path:
            value = getattr(value, part)
        out[prefix + "." + ".".join(path)] = _plain(value)
    return out


def autopilot_defaults() -> dict[str, Value]:
    """Every parameter of the autopilot node with its default."""
    return {
        **AUTOPILOT,
        **struct_parameters("controller", _core.ControllerParams()),
        **struct_parameters("estimator", _core.EstimatorConfig()),
        **struct_parameters("allocation", _core.ActuatorSystemParams()),
    }


def plant_defaults() -> dict[str, Value]:
    """Every parameter of the plant node with its default (the sensor: a 50 Hz pose sensor; the
    sea: calm water, the C++ Environment's defaults)."""
    sensor = _core.SensorParams()
    sensor.pose.enabled, sensor.pose.rate = True, 50.0
    return {**PLANT, **struct_parameters("sensor", sensor), **struct_parameters("environment", _core.Environment())}


def _kind(value: Any) -> str:
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "double"
    if isinstance(value, str):
        return "string"
    if isinstance(value, (list, tuple)) and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in value):
        return "double array"
    return type(value).__name__


def check_values(values: Mapping[str, Any], defaults: Mapping[str, Value]) -> dict[str, Value]:
    """The defaults updated by ``values``: ValueError naming an unknown parameter or a value of
    the wrong type (an int is taken for a double; a double for a 3-vector of the same value)."""
    out = dict(defaults)
    for name, value in values.items():
        if name not in defaults:
            close = difflib.get_close_matches(name, list(defaults), n=3)
            hint = f"did you mean {', '.join(close)}?" if close else f"known: {', '.join(sorted(defaults))}"
            raise ValueError(f"unknown parameter {name!r} ({hint})")
        want, got = _kind(defaults[name]), _kind(value)
        if want == got:
            out[name] = list(map(float, value)) if want == "double array" else value
        elif want == "double" and got == "int":
            out[name] = float(value)
        elif want == "double array" and got in ("double", "int"):
            out[name] = [float(value)] * len(defaults[name])  # type: ignore[arg-type]
        else:
            raise ValueError(f"parameter {name!r} must be a {want}, got {value!r}")
        if want == "double array" and len(out[name]) != len(defaults[name]):  # type: ignore[arg-type]
            raise ValueError(f"parameter {name!r} must have {len(defaults[name])} values, got {value!r}")  # type: ignore[arg-type]
    return out


def _flatten(tree: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in tree.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            out.update(_flatten(value, name + "."))
        else:
            out[name] = value
    return out


def load_parameter_file(path: Union[str, Path], node_name: str) -> dict[str, Any]:
    """The parameters of ``node_name`` (or of ``/**``) in a ROS 2 ``ros__parameters`` YAML file,
    by dotted name (nested keys are joined with dots, as ROS does)."""
    import yaml

    try:
        tree = yaml.safe_load(Path(path).read_text())
    except OSError as e:
        raise ValueError(f"parameter file {str(path)!r}: {e.strerror or e}") from None
    except yaml.YAMLError as e:
        raise ValueError(f"parameter file {str(path)!r} is not YAML: {str(e).splitlines()[0]}") from None
    if not isinstance(tree, Mapping):
        raise ValueError(f"parameter file {str(path)!r} must map node names to {{ros__parameters: ...}}")
    out: dict[str, Any] = {}
    for node, section in tree.items():
        if str(node).lstrip("/") not in ("**", node_name):
            continue
        if not isinstance(section, Mapping) or "ros__parameters" not in section:
            raise ValueError(f"parameter file {str(path)!r}: {node!r} has no ros__parameters")
        out.update(_flatten(section["ros__parameters"] or {}))
    return out


def _set_struct(struct: Any, prefix: str, values: Mapping[str, Value]) -> None:
    """Set the fields of a bound struct from the values under ``prefix.``."""
    for path in type(struct).FLAT_FIELDS.values():
        target = struct
        for part in path[:-1]:
            target = getattr(target, part)
        name = prefix + "." + ".".join(path)
        value = values[name]
        if value == ROS_DERIVED_SEED and getattr(target, path[-1]) == _core.DERIVED_SEED:
            value = _core.DERIVED_SEED
        try:
            setattr(target, path[-1], value)
        except (TypeError, ValueError) as e:
            raise ValueError(f"parameter {name!r}: {e}") from None


def _choice(values: Mapping[str, Value], name: str, choices: Any) -> Any:
    if values[name] not in choices:
        raise ValueError(f"parameter {name!r} must be one of {list(choices)}, got {values[name]!r}")
    return values[name]


def _positive(values: Mapping[str, Value], name: str) -> float:
    v = values[name]
    if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
        raise ValueError(f"parameter {name!r} must be a finite number > 0, got {v!r}")
    return float(v)


def _checked(prefix: str, build: Any) -> Any:
    """build(), its ValueError (the C++ check, which names the field first) prefixed with the
    ROS parameter of that field."""
    try:
        return build()
    except ValueError as e:
        raise ValueError(f"parameter {_parameter_of(prefix, str(e))!r}: {e}") from None


def _parameter_of(prefix: str, message: str) -> str:
    """The parameter under ``prefix`` whose name ends in the field a C++ message starts with
    ("kappa1[1] must be ..." -> "controller.observer.kappa1"); ``prefix.*`` if none or several."""
    match = re.match(r"[A-Za-z_][\w.]*", message)
    field = match.group(0) if match else ""
    defaults = {**autopilot_defaults(), **plant_defaults()}
    names = [n for n in defaults if n.startswith(prefix + ".") and (n + ".").endswith("." + field + ".")]
    return names[0] if len(names) == 1 else prefix + ".*"


def vessel_model(values: Mapping[str, Value]) -> _core.VesselModel:
    return getattr(_core, _choice(values, "vessel", VESSELS))()


def build_autopilot(values: Mapping[str, Value]) -> AutopilotStep:
    """The AutopilotStep of checked parameter values (check_values' output)."""
    rate = _positive(values, "rate")
    _choice(values, "trigger", TRIGGERS)
    model = vessel_model(values)
    kind = _choice(values, "controller.kind", CONTROLLERS)
    params = _core.ControllerParams()
    _set_struct(params, "controller", values)
    params.max_period = max(params.max_period, 2.0 / rate)  # a late cycle is integrated, not refused
    controller = _checked("controller", lambda: _core.make_controller(kind, model, params))
    estimator = None
    if values["estimator.enabled"]:
        sensing = _core.SensingConfig(enabled=True)
        _set_struct(sensing.estimator, "estimator", values)
        estimator = _checked("estimator", lambda: _core.make_estimator(sensing, model))
    actuators = None
    if values["allocation.enabled"]:
        allocation = _core.ActuatorSystemParams()
        _set_struct(allocation, "allocation", values)
        actuators = _checked("allocation", lambda: _core.ActuatorSystem(allocation))
    ref_kind = _choice(values, "reference.kind", REFERENCES)
    reference: Union[_core.Reference, TopicReference]
    if ref_kind == "paper":
        reference = _core.PaperReference()
    elif ref_kind == "mission":
        reference = mission_reference(str(values["reference.mission"]))
    elif ref_kind == "topic":
        reference = TopicReference(values["reference.setpoint"])
    else:
        sp = np.asarray(values["reference.setpoint"], dtype=float)
        reference = _core.SampledReference(0.0, 1.0, np.array([sp, sp]), np.zeros((2, 3)), np.zeros((2, 3)))
    return AutopilotStep(controller, reference, estimator, actuators)


def mission_reference(path: str) -> _core.Reference:
    """The route of a trajectory-mode mission file as a WaypointTrajectory (ValueError naming
    reference.mission)."""
    from ..mission.config import load

    try:
        cfg = load(path)
    except OSError as e:
        raise ValueError(f"parameter 'reference.mission': {path!r}: {e.strerror or e}") from None
    except ValueError as e:
        raise ValueError(f"parameter 'reference.mission': {e}") from None
    if cfg["mission"]["mode"] != "trajectory":
        raise ValueError(
            f"parameter 'reference.mission': {path!r} is a {cfg['mission']['mode']!r} mission; "
            "the autopilot follows a 'trajectory' one (its route as a reference)"
        )
    route, waypoints = cfg["route"], cfg.waypoints
    assert waypoints is not None  # the mission's checks require a route in trajectory mode
    return _core.WaypointTrajectory(waypoints, turn_distance=route["turn_distance"], ramp_time=route["ramp_time"])


def mission_parameters(path: str) -> tuple[dict[str, Value], dict[str, Value]]:
    """(autopilot, plant) parameters of a trajectory-mode mission file: its route as the
    reference, its controller, gains and limits, its dt, vessel preset and initial state, and
    its current, waves, wave drift and velocity sensor (environment.*) with its sensor seed."""
    from ..mission.config import load
    from ..mission.runner import _gains as mission_gains
    from ..mission.runner import prepare

    mission_reference(path)  # the checks, with their messages
    cfg = load(path)
    m, c = cfg["mission"], cfg["controller"]
    flat = _core.ControllerParams.FLAT_FIELDS
    autopilot: dict[str, Value] = {
        "reference.kind": "mission",
        "reference.mission": str(Path(path).resolve()),
        "controller.kind": m["controller"],
        "rate": 1.0 / float(m["dt"]),
    }
    gains = c["gains"]
    if isinstance(gains, str):  # a preset ("paper", "robust", "lab"): its values, as the mission's run sizes them
        gains = mission_gains(cfg)["gains"].as_dict()
    for name, value in {**gains, **(c["limits"] or {})}.items():
        key = "controller." + ".".join(flat[name]) if name in flat else f"controller.limits.{name}"
        autopilot[key] = value if not isinstance(value, (list, tuple)) else [float(x) for x in value]
    plant: dict[str, Value] = {
        "rate": 1.0 / float(m["dt"]),
        "substeps": int(m["substeps"]),
        "eta0": [float(x) for x in m["eta0"]],
        "nu0": [float(x) for x in m["nu0"]],
        "disturbance": "zero",
        **struct_parameters("environment", prepare(cfg).environment),  # its wave drift too, as the run has it
    }
    if cfg["sensors"]["seed"] is not None:
        plant["seed"] = int(cfg["sensors"]["seed"])
    if cfg["vessel"]["M"] is None:
        autopilot["vessel"] = plant["vessel"] = cfg["vessel"]["preset"]
    return autopilot, plant


def build_plant(values: Mapping[str, Value]) -> Any:
    """The SimulatedVessel of checked plant-node parameter values."""
    from .vessel import SimulatedVessel

    dt = 1.0 / _positive(values, "rate")
    substeps = values["substeps"]
    if not isinstance(substeps, int) or substeps < 1:
        raise ValueError(f"parameter 'substeps' must be an int >= 1, got {substeps!r}")
    _choice(values, "disturbance", DISTURBANCES)
    duration = values["duration"]
    if not (isinstance(duration, float) and math.isfinite(duration) and duration >= 0):
        raise ValueError(f"parameter 'duration' must be a number >= 0, got {duration!r}")
    model = vessel_model(values)
    scale = DISTURBANCES[str(values["disturbance"])]
    disturbance = _core.PaperDisturbance(scale) if scale else _core.ConstantDisturbance(0.0)
    sensing = _core.SensingConfig(enabled=True)
    _set_struct(sensing.sensor, "sensor", values)
    _checked("sensor", lambda: _core.check_sensing(sensing, dt, model))
    seed = values["seed"]
    if not isinstance(seed, int) or seed < 0:
        raise ValueError(f"parameter 'seed' must be an int >= 0, got {seed!r}")
    environment = _core.Environment()
    _set_struct(environment, "environment", values)
    _checked("environment", environment.check)
    return SimulatedVessel(
        model, disturbance, sensing, dt, values["eta0"], values["nu0"], substeps, environment=environment, seed=seed
    )


def configure(
    kind: str, values: Optional[Mapping[str, Any]] = None, parameter_file: Optional[Union[str, Path]] = None
) -> dict[str, Value]:
    """The checked parameter values of a node ("autopilot" or "plant"): defaults, then the
    file's (for the node named shipbs_<kind>), then ``values``; ValueError naming a bad one."""
    defaults = autopilot_defaults() if kind == "autopilot" else plant_defaults()
    given = load_parameter_file(parameter_file, node_name(kind)) if parameter_file else {}
    merged = check_values({**given, **(values or {})}, defaults)
    (build_autopilot if kind == "autopilot" else build_plant)(merged)  # the values' C++ checks
    return merged


def node_name(kind: str) -> str:
    return f"shipbs_{kind}"
