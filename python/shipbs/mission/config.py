"""Reading and validating a mission file (TOML). Every unknown key or bad value is a
ValueError that names it, e.g. "guidance.method must be one of 'los', 'ilos', 'alos', got 'x'"."""

from __future__ import annotations

import math
import pathlib
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import _core
from ..files import read_toml

MODES = ("trajectory", "path_following", "setpoints")
TRAJECTORIES = ("route", "paper")
CONTROLLERS = _core.CONTROLLERS
METHODS = _core.LOS_METHODS
POSITIONS = ("auto", *_core.PATH_POSITIONS)
SPECTRA = _core.WAVE_SPECTRA


def _defaults(struct: type) -> dict[str, Any]:
    """{field: C++ default} of a bound struct, as TOML would hold it (lists, floats, str)."""
    values = {name: getattr(struct(), name) for name in struct.FIELDS}  # type: ignore[attr-defined]
    return {k: v.tolist() if isinstance(v, np.ndarray) else v for k, v in values.items()}


# Every section and its keys with defaults (None: required or derived).
SECTIONS: dict[str, dict[str, Any]] = {
    "mission": {
        "name": "mission",
        "mode": "trajectory",
        "controller": "nonsingular",
        "dt": 0.02,
        "duration": None,
        "eta0": [0.0, 0.0, 0.0],
        "nu0": [0.0, 0.0, 0.0],
        "substeps": 1,
    },
    "vessel": {"preset": "cybership2", "M": None, "damping": None},
    # gains: a table of values, "paper", "robust" or "lab" (shipbs.actuators.lab_gains at mission.dt);
    # saturation_aware: the nonsingular laws' saturation-aware filter and compensator (SPEC §12)
    "controller": {"gains": {}, "limits": None, "discretization": "implicit", "saturation_aware": False},
    # the fields of WaypointTrajectoryParams with its C++ defaults
    "route": {**_defaults(_core.WaypointTrajectoryParams), "waypoints": None},
    # mode = "trajectory": what is tracked, the route's waypoint trajectory or the paper's
    # ellipse (49) (then no route; docs/missions.md)
    "trajectory": {"reference": "route"},
    # The paper's disturbance (50) times paper_scale in the plant (0: none), added to the wave drift.
    "disturbance": {"paper_scale": 0.0},
    "guidance": {
        # The fields of LosGuidanceParams with its C++ defaults; the route is [route] waypoints.
        **{k: v for k, v in _defaults(_core.LosGuidanceParams).items() if k != "waypoints"},
        # where eta_d's position comes from: "measured", "virtual_target", or "auto" (the
        # virtual target for the singular law, which cannot follow z1 = 0; docs/missions.md)
        "position": "auto",
    },
    # The keys of these sections are the fields of the C++ structs, with their defaults.
    "reference_model": _defaults(_core.ReferenceModelParams),
    "setpoints": {"times": None, "values": None},
    "current": {**_defaults(_core.OceanCurrentParams), "direction_deg": None},
    "waves": _defaults(_core.WaveMotionParams),
    # duration: the mission's
    "wave_drift": {k: v for k, v in _defaults(_core.WaveDriftParams).items() if k != "duration"},
    "sensors": {"noise_eta_std": 0.0, "noise_nu_std": 0.0, "seed": 0, "velocity_through_water": False},
    # A sensor and state estimator in front of the controller (docs/sensing.md; the keys of
    # shipbs.simulate's sensor= and estimator=: a [sensor.<channel>] table per registered
    # channel); none by default: [sensors] full-state noise.
    "sensor": {**{name: None for name in _core.SENSOR_CHANNELS}, "wrap_heading": True, "seed": None},
    "estimator": {
        "kind": None,
        **{k: None for k in sorted({k for d in _core.estimator_defaults().values() for k in d})},
    },
    # Drive the plant through CyberShip II's actuators with allocation (SPEC §12).
    "actuators": {"enabled": False},
    "output": {"figure": True},
}
ENVIRONMENT = ("current", "waves", "wave_drift")


@dataclass
class MissionConfig:
    """A validated mission: one dict per section, defaults filled in."""

    sections: dict[str, dict[str, Any]]
    source: pathlib.Path | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    def __getitem__(self, name: str) -> dict[str, Any]:
        return self.sections[name]

    @property
    def waypoints(self) -> np.ndarray | None:
        w = self.sections["route"]["waypoints"]
        return None if w is None else np.asarray(w, dtype=float)


SEED_MAX = 2**63 - 1  # the C++ seeds are uint64; TOML integers are int64
GAIN_PRESETS = ("paper", "robust", "lab")


def _section(raw: Mapping[str, Any], name: str, where: str) -> dict[str, Any]:
    given = raw.get(name, {})
    if not isinstance(given, Mapping):
        raise ValueError(f"{where}{name} must be a table, got {type(given).__name__}")
    unknown = sorted(set(given) - set(SECTIONS[name]))
    if unknown:
        raise ValueError(f"{where}{name} has unknown key(s) {unknown}; known: {sorted(SECTIONS[name])}")
    for key, value in given.items():
        _check_type(value, SECTIONS[name][key], f"{where}{name}.{key}")
    out = dict(SECTIONS[name])
    out.update(given)
    return out


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _check_type(value: Any, default: Any, name: str) -> None:
    """A key's value has the kind of its default: true/false for a bool, an integer for an int
    (a seed in [0, SEED_MAX]), a number for a float, a number or 3 numbers for a vector, a
    string for a choice. Keys without a default (None) are checked where they are read."""
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise TypeError(f"{name} must be true or false, got {value!r}")
    elif isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise TypeError(f"{name} must be an integer, got {type(value).__name__} {value!r}")
        if name.endswith(".seed") and not 0 <= value <= SEED_MAX:
            raise ValueError(f"{name} must be an integer in [0, {SEED_MAX}], got {value!r}")
    elif isinstance(default, float):
        if not _is_number(value):
            raise TypeError(f"{name} must be a number, got {type(value).__name__} {value!r}")
    elif isinstance(default, list):
        _vec3(value, name)
    elif isinstance(default, str):
        if not isinstance(value, str):
            raise TypeError(f"{name} must be a string, got {type(value).__name__} {value!r}")
    elif isinstance(default, dict) and not isinstance(value, (Mapping, str)):
        raise TypeError(f"{name} must be a table, got {type(value).__name__} {value!r}")


def _vec3(value: Any, name: str) -> list[float]:
    items = value if isinstance(value, list) else [value]
    if not all(_is_number(v) for v in items):
        raise TypeError(f"{name} must be a number or 3 numbers, got {value!r}")
    a = np.asarray(value, dtype=float)
    if a.ndim == 0:
        a = np.full(3, float(a))
    if a.shape != (3,) or np.isnan(a).any():
        raise ValueError(f"{name} must be a number or 3 numbers, got {value!r}")
    return a.tolist()


def _std(value: Any, name: str) -> list[float]:
    """A noise std: a number or 3 numbers, each >= 0 and finite."""
    a = _vec3(value, name)
    if not all(math.isfinite(v) and v >= 0 for v in a):
        raise ValueError(f"{name} must be >= 0 and finite, got {value!r}")
    return a


def _positive(value: Any, name: str) -> float:
    if not _is_number(value):
        raise TypeError(f"{name} must be a number, got {type(value).__name__} {value!r}")
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be > 0 and finite, got {value!r}")
    return float(value)


def _choice(value: Any, options: tuple[str, ...], name: str) -> str:
    if value not in options:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, options))}, got {value!r}")
    return value


def from_dict(raw: Mapping[str, Any], source: pathlib.Path | None = None) -> MissionConfig:
    env = raw.get("environment", {})
    if not isinstance(env, Mapping):
        raise ValueError("environment must be a table")
    unknown = sorted(set(raw) - set(SECTIONS) - {"environment"} | set(env) - set(ENVIRONMENT))
    if unknown:
        raise ValueError(
            f"unknown section(s) {unknown}; known: {sorted(set(SECTIONS) - set(ENVIRONMENT))} "
            f"and environment.{{{', '.join(ENVIRONMENT)}}}"
        )
    s = {
        name: _section(env if name in ENVIRONMENT else raw, name, "environment." if name in ENVIRONMENT else "")
        for name in SECTIONS
    }
    m = s["mission"]
    _choice(m["mode"], MODES, "mission.mode")
    _choice(m["controller"], CONTROLLERS, "mission.controller")
    _choice(s["guidance"]["method"], METHODS, "guidance.method")
    _choice(s["guidance"]["position"], POSITIONS, "guidance.position")
    _choice(s["waves"]["spectrum"], SPECTRA, "environment.waves.spectrum")
    _positive(m["dt"], "mission.dt")
    if m["duration"] is not None:
        _positive(m["duration"], "mission.duration")
    if not 1 <= m["substeps"] <= 2**31 - 1:
        raise ValueError(f"mission.substeps must be an integer >= 1, got {m['substeps']!r}")
    m["eta0"], m["nu0"] = _vec3(m["eta0"], "mission.eta0"), _vec3(m["nu0"], "mission.nu0")
    for key in ("omega", "zeta", "max_velocity", "max_acceleration"):
        s["reference_model"][key] = _vec3(s["reference_model"][key], f"reference_model.{key}")
    for key in ("noise_eta_std", "noise_nu_std"):
        s["sensors"][key] = _std(s["sensors"][key], f"sensors.{key}")
    _controller_section(s["controller"])
    current = s["current"]
    if current["direction_deg"] is not None:
        if "direction" in env.get("current", {}):
            raise ValueError(
                "environment.current: direction and direction_deg both given: give direction (rad) or "
                "direction_deg, not both "
                f"(direction = {current['direction']!r}, direction_deg = {current['direction_deg']!r})"
            )
        if not _is_number(current["direction_deg"]):
            raise TypeError(
                f"environment.current.direction_deg must be a number (degrees), got {current['direction_deg']!r}"
            )
        current["direction"] = math.radians(float(current["direction_deg"]))
    trajectory = _choice(s["trajectory"]["reference"], TRAJECTORIES, "trajectory.reference")
    if trajectory == "paper" and m["mode"] != "trajectory":
        raise ValueError(
            f"trajectory.reference = 'paper' is the tracked trajectory of mission.mode = 'trajectory', "
            f"got mission.mode = {m['mode']!r}"
        )
    if trajectory == "paper" and s["route"]["waypoints"] is not None:
        raise ValueError(
            "trajectory.reference = 'paper' tracks the paper's ellipse (49), not a route: "
            "give route.waypoints or trajectory.reference = 'paper', not both"
        )
    scale = s["disturbance"]["paper_scale"]
    if not (math.isfinite(scale) and scale >= 0):
        raise ValueError(f"disturbance.paper_scale must be >= 0 and finite, got {scale!r}")
    if m["mode"] == "path_following" or (m["mode"] == "trajectory" and trajectory == "route"):
        w = s["route"]["waypoints"]
        a = _numbers(w, "route.waypoints")
        if a.ndim != 2 or a.shape[1] != 3 or len(a) < 2:
            raise ValueError(f"route.waypoints must be a list of at least 2 [x, y, speed] rows, got {w!r}")
    if m["mode"] == "setpoints":
        t, v = s["setpoints"]["times"], s["setpoints"]["values"]
        if t is None or v is None or not isinstance(t, list) or not isinstance(v, list) or len(t) != len(v) or not t:
            raise ValueError("setpoints.times and setpoints.values must be given, of the same non-zero length")
        if _numbers(t, "setpoints.times").ndim != 1 or _numbers(v, "setpoints.values").shape != (len(t), 3):
            raise ValueError("setpoints.times must be numbers and setpoints.values [x, y, psi] rows, one per time")
    v = s["vessel"]
    if v["M"] is None:
        _choice(v["preset"], ("cybership2", "cybership2_skjetne2004"), "vessel.preset")
    else:
        if _numbers(v["M"], "vessel.M").shape != (3, 3):
            raise ValueError(f"vessel.M must be 3 rows of 3 numbers, got {v['M']!r}")
        if v["damping"] is not None and not isinstance(v["damping"], Mapping):
            raise TypeError(f"vessel.damping must be a table, got {v['damping']!r}")
    return MissionConfig(s, source)


def _numbers(value: Any, name: str) -> np.ndarray:
    """A (nested) list of numbers as an array; TypeError naming the key for anything else."""
    flat = value if value is not None else []
    stack = [flat]
    while stack:
        x = stack.pop()
        if isinstance(x, list):
            stack.extend(x)
        elif not _is_number(x):
            raise TypeError(f"{name} must hold numbers, got {x!r}")
    try:
        return np.asarray(flat, dtype=float)
    except ValueError:  # ragged rows
        raise ValueError(f"{name} must have rows of equal length, got {value!r}") from None


def _controller_section(c: dict[str, Any]) -> None:
    gains = c["gains"]
    if isinstance(gains, str) and gains not in GAIN_PRESETS:
        raise ValueError(f"controller.gains must be a table of gain values, 'paper', 'robust' or 'lab', got {gains!r}")
    if not isinstance(gains, (str, Mapping)):
        raise TypeError(f"controller.gains must be a table of gain values, 'paper', 'robust' or 'lab', got {gains!r}")
    if c["limits"] is not None and not isinstance(c["limits"], Mapping):
        raise TypeError(f"controller.limits must be a table (magnitude, rate, bandwidth), got {c['limits']!r}")
    disc = c["discretization"]
    if isinstance(disc, str):
        _choice(disc, tuple(_core.DISCRETIZATIONS), "controller.discretization")


def load(path: str | pathlib.Path) -> MissionConfig:
    """Reads and validates a mission file."""
    p = pathlib.Path(path)
    raw = read_toml(p, "mission file")
    try:
        return from_dict(raw, p)
    except (TypeError, ValueError) as e:
        raise type(e)(f"{p}: {e}") from None
