"""The fields a sweep can vary: their names, the kind of value each takes, and how a run's
field values are applied to a base scenario (``apply_fields``)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .. import _core
from ..noise import noise_per_signal
from ..run_spec import RunSpec
from ..scenario import GAIN_DEFAULTS, Scenario
from ..sensing import ESTIMATORS
from ..simulation import CONTROLLERS, DISTURBANCE_PRESETS, NOISE_GENERATORS
from ..struct_fields import (
    ENVIRONMENT_FIELDS,
    ESTIMATOR_PARAMS,
    SENSING_STRUCT_FIELDS,
    STRUCT_FIELDS,
    WAVE_DRIFT_FIELDS,
    doc,
)

# Every gain of the C++ ControllerParams (shipbs.scenario.GAIN_DEFAULTS), by its flat name.
GAIN_FIELDS = tuple(GAIN_DEFAULTS)
# Scalar components of the initial state, for sampling one of them.
STATE_COMPONENTS = {f"eta0_{c}": ("eta0", i) for i, c in enumerate(("x", "y", "psi"))}
STATE_COMPONENTS.update({f"nu0_{c}": ("nu0", i) for i, c in enumerate(("u", "v", "r"))})
DISCRETIZATION_FIELDS = ("observer_discretization", "filter_discretization", "compensator_discretization")
# Passed to shipbs.simulate under the same name.
SIMULATE_FIELDS = (
    "controller",
    "dt",
    "substeps",
    "integrator",
    "duration",
    "noise_std",
    "seed",
    "decimation",
    "noise_generator",
)
OTHER_FIELDS = {
    "discretization": "'implicit' or 'explicit' for observer, filter and compensator",
    "disturbance": "'paper', 'paper_tenth', 'zero' or a constant length-3 vector",
    "disturbance_scale": "factor on the disturbance (applied to the paper preset or a constant)",
    "eta0": "initial eta [x, y, psi]",
    "nu0": "initial nu [u, v, r]",
    "plant_M_scale": "factor on M in the plant only (the controller keeps the nominal model)",
    "plant_D_scale": "factor on every damping coefficient in the plant only",
    "magnitude_limit": "actuator magnitude limit per axis [N, N m]",
    "rate_limit": "actuator rate limit per axis [N/s, N m/s]",
    "bandwidth": "command-filter bandwidth w per axis [rad/s] (S-10; inf: no filter)",
    **{
        f"noise_{k}": f"measurement noise std of the {k.replace('_', ' ')} (overrides noise_std for it)"
        for k in ("position", "heading", "velocity", "yaw_rate")
    },
    "saturation_aware": "true: the saturation-aware filter and compensator (SPEC §12)",
    "actuators": "true: drive the plant through CyberShip II's actuators",
    "allocator": " or ".join(map(repr, _core.ALLOCATORS))
    + " (default 'box_qp'): the thrust allocator (docs/actuators.md); drives the plant through the actuators",
}


SENSING_FIELDS = {
    "estimator": " or ".join(repr(e) for e in ESTIMATORS) + " (default 'ekf')",
    **{k: doc(struct, path[-1]) for k, (struct, path) in SENSING_STRUCT_FIELDS.items()},
}
OTHER_FIELDS.update(SENSING_FIELDS)
# Path following (the base scenario's reference a PathFollowingReference): the guidance's
# fields, given to PathFollowingReference.replace; each run follows a guidance of its own.
GUIDANCE_FIELDS = {
    "los_method": "'los', 'ilos' or 'alos' (path-following guidance)",
    "los_lookahead": "LOS lookahead distance Delta [m]",
    "los_kappa": "ILOS integral gain kappa",
    "los_gamma": "ALOS adaptation gain gamma",
    "los_acceptance_radius": "radius of the circle of acceptance [m]",
    "los_along_track_switching": "true: also switch legs once past (leg length - radius) along track",
}
OTHER_FIELDS.update(GUIDANCE_FIELDS)
OTHER_FIELDS.update(
    {k: doc(struct, path[-1]) for k, (struct, path) in {**ENVIRONMENT_FIELDS, **WAVE_DRIFT_FIELDS}.items()}
)
FIELDS = GAIN_FIELDS + tuple(STATE_COMPONENTS) + DISCRETIZATION_FIELDS + SIMULATE_FIELDS + tuple(OTHER_FIELDS)


def _default(struct: type, path: tuple[str, ...]) -> Any:
    return getattr(struct(), path[-1])


def _struct_choices() -> dict[str, tuple]:
    """The options of the enum and bool fields of the field lists."""
    out: dict[str, tuple] = {}
    for name, (struct, path) in STRUCT_FIELDS.items():
        if path[-1] in struct.CHOICES:  # type: ignore[attr-defined]
            out[name] = struct.CHOICES[path[-1]]  # type: ignore[attr-defined]
        elif isinstance(_default(struct, path), bool):
            out[name] = (True, False)
    return out


# Value kinds, for validating a TOML sweep before it runs (ranges are checked by the run itself).
# The option names come from the bindings (_core.INTEGRATORS, _core.DISCRETIZATIONS).
CHOICES = {
    "controller": CONTROLLERS,
    "integrator": _core.INTEGRATORS,
    "noise_generator": NOISE_GENERATORS,
    "discretization": _core.DISCRETIZATIONS,
    "estimator": ESTIMATORS,
    "filter_kind": _core.FILTER_KINDS,
    "derivative": _core.DERIVATIVES,
    **dict.fromkeys(DISCRETIZATION_FIELDS, _core.DISCRETIZATIONS),
    "saturation_aware": (True, False),
    "actuators": (True, False),
    "allocator": _core.ALLOCATORS,
    "los_method": ("los", "ilos", "alos"),
    "los_along_track_switching": (True, False),
    **_struct_choices(),
}
# What the C++ side and the table's int64 columns hold (seeds: 2**63 - 1, the int64 columns').
INTEGER_RANGES = {
    "substeps": (1, 2**31 - 1),
    "decimation": (1, 2**31 - 1),
    "seed": (0, 2**63 - 1),
    "pose_delay": (0, 255),
    **{
        k: (0, 2**63 - 1)
        for k, (struct, path) in STRUCT_FIELDS.items()
        if path[-1] == "seed" and isinstance(_default(struct, path), int)
    },
}
INTEGER_FIELDS = tuple(INTEGER_RANGES)
VECTOR_FIELDS = ("eta0", "nu0")
NUMBER_OR_VECTOR_FIELDS = (
    tuple(
        g
        for g in GAIN_FIELDS
        if g not in ("gamma", "filter_kind", "derivative", "schedule_time", "zeta", "noise_time_constant", "max_period")
    )
    + ("noise_std", "magnitude_limit", "rate_limit", "bandwidth")
    + tuple(k for k, (struct, path) in STRUCT_FIELDS.items() if isinstance(_default(struct, path), np.ndarray))
)


def check_value(name: str, value: Any, where: str) -> None:
    """TypeError/ValueError naming ``where`` if value has the wrong kind for field ``name``."""

    def is_number(x: Any) -> bool:
        return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, bool)

    def is_vector(x: Any) -> bool:
        return isinstance(x, (list, tuple)) and len(x) == 3 and all(is_number(v) for v in x)

    if name in CHOICES:
        if value not in CHOICES[name] or (CHOICES[name] == (True, False)) != isinstance(value, bool):
            raise ValueError(f"{where} must be one of {', '.join(map(repr, CHOICES[name]))}, got {value!r}")
    elif name == "disturbance":
        if value not in ("paper", "paper_tenth", "paper_lab", "zero") and not is_vector(value):
            raise ValueError(
                f"{where} must be 'paper', 'paper_tenth', 'paper_lab', 'zero' or a length-3 list, got {value!r}"
            )
    elif name in INTEGER_FIELDS:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"{where} must be an integer, got {value!r}")
        low, high = INTEGER_RANGES[name]
        if not low <= value <= high:
            raise ValueError(f"{where} must be an integer in [{low}, {high}], got {value!r}")
    elif name in VECTOR_FIELDS:
        if not is_vector(value):
            raise TypeError(f"{where} must be a list of 3 numbers, got {value!r}")
    elif name in NUMBER_OR_VECTOR_FIELDS:
        if not (is_number(value) or is_vector(value)):
            raise TypeError(f"{where} must be a number or a list of 3 numbers, got {value!r}")
    elif not is_number(value):
        raise TypeError(f"{where} must be a number, got {value!r}")


def check_field(name: Any) -> str:
    if not isinstance(name, str) or name not in FIELDS:
        raise ValueError(f"unknown sweep field {name!r}; known: {', '.join(FIELDS)}")
    return name


def run_spec(scenario: Scenario, fields: dict[str, Any]) -> RunSpec:
    """The checked RunSpec of one run of the sweep: its fields applied to the base scenario."""
    sc, kwargs = apply_fields(scenario, fields)
    return RunSpec.of(sc, **kwargs)


def apply_fields(scenario: Scenario, fields: dict[str, Any]) -> tuple[Scenario, dict[str, Any]]:
    """The scenario and the simulate() keyword arguments of one run."""
    for name in fields:
        check_field(name)
    kwargs = {k: fields[k] for k in SIMULATE_FIELDS if k in fields}
    gains = {k: fields[k] for k in GAIN_FIELDS if k in fields}
    changes: dict[str, Any] = {}
    if gains:
        changes["gains"] = scenario.gains.replace(**gains)
    for vec in ("eta0", "nu0"):
        value = np.array(fields.get(vec, getattr(scenario, vec)), dtype=float)
        if value.shape != (3,):
            raise ValueError(f"{vec} must have 3 components, got shape {value.shape}")
        for name, (target, i) in STATE_COMPONENTS.items():
            if target == vec and name in fields:
                value[i] = _number(fields[name], name)
        changes[vec] = value
    disturbance = fields.get("disturbance", scenario.disturbance)
    if "disturbance_scale" in fields:
        disturbance = _scaled_disturbance(disturbance, _number(fields["disturbance_scale"], "disturbance_scale"))
    changes["disturbance"] = disturbance

    disc = {"observer": "implicit", "filter": "implicit", "compensator": "implicit"}
    if "discretization" in fields:
        disc = dict.fromkeys(disc, fields["discretization"])
    for name in DISCRETIZATION_FIELDS:
        if name in fields:
            disc[name.split("_")[0]] = fields[name]
    kwargs["discretization"] = disc
    per_signal = {
        k[len("noise_") :]: fields[k]
        for k in ("noise_position", "noise_heading", "noise_velocity", "noise_yaw_rate")
        if k in fields
    }
    if per_signal:  # each signal's std: its own field, else noise_std's value for it
        base = noise_per_signal(kwargs.get("noise_std"))
        merged = {
            k: _number(per_signal[k], f"noise_{k}") if k in per_signal else max(np.atleast_1d(v))
            for k, v in base.items()
        }
        kwargs["noise_std"] = merged
    limits = {k.split("_")[0]: fields[k] for k in ("magnitude_limit", "rate_limit", "bandwidth") if k in fields}
    if limits:
        kwargs["limits"] = limits
    for flag in ("saturation_aware", "actuators"):
        if flag in fields:
            kwargs[flag] = bool(fields[flag])
    if "allocator" in fields:
        kwargs["actuators"] = _allocator(scenario, fields)
    if "plant_M_scale" in fields or "plant_D_scale" in fields:
        sm = _number(fields.get("plant_M_scale", 1.0), "plant_M_scale")
        sd = _number(fields.get("plant_D_scale", 1.0), "plant_D_scale")
        if not (sm > 0 and math.isfinite(sm)):
            raise ValueError(f"plant_M_scale must be > 0 and finite, got {sm!r}")
        if not math.isfinite(sd):
            raise ValueError(f"plant_D_scale must be finite, got {sd!r}")
        v = scenario.vessel
        kwargs["plant"] = _core.VesselModel(v.M * sm, v.damping * sd)
    guidance = {k[len("los_") :]: fields[k] for k in GUIDANCE_FIELDS if k in fields}
    if guidance:
        changes["reference"] = _guidance(scenario.reference, guidance)
    if any(k in fields for k in SENSING_FIELDS):
        kwargs.update(_sensing(fields))
    if any(k in fields for k in {**ENVIRONMENT_FIELDS, **WAVE_DRIFT_FIELDS}):
        env = _core.Environment()
        for name, (_, path) in ENVIRONMENT_FIELDS.items():
            if name in fields:
                _set_path(env, path, fields[name], name)
        kwargs["environment"] = env
    if any(k in fields for k in WAVE_DRIFT_FIELDS):
        duration = _number(fields.get("duration", scenario.duration), "duration")
        drift = _core.WaveDriftParams(duration=duration + 1.0)  # covers the last sample's RK4 stages
        for name, (_, path) in WAVE_DRIFT_FIELDS.items():
            if name in fields:
                _set_path(drift, path, fields[name], name)
        try:
            drift.check()
        except ValueError as e:  # the C++ message names the field of WaveDriftParams: name the sweep's
            raise ValueError(f"wave_drift_{e}") from None
        # The plant adds it to the scenario's disturbance (environment.wave_drift); a seed left
        # derived follows the run's, as the sensor's and the waves' do.
        kwargs["environment"].wave_drift = drift
    return scenario.replace(**changes), kwargs


def _allocator(scenario: Scenario, fields: dict[str, Any]) -> _core.ActuatorSystemParams:
    """The run's actuator parameters (the scenario's, or the defaults) with its allocator."""
    if fields.get("actuators", True) is False:
        raise ValueError(f"allocator = {fields['allocator']!r} needs the actuators, but actuators is false")
    base = scenario.actuators if isinstance(scenario.actuators, _core.ActuatorSystemParams) else None
    params = base.replace() if base is not None else _core.ActuatorSystemParams()
    try:
        params.allocator = fields["allocator"]
    except ValueError as e:  # the bindings' message names the options
        raise ValueError(f"sweep field {e}") from None
    return params


def _set_path(struct: Any, path: tuple[str, ...], value: Any, name: str) -> None:
    """struct.<path> = value; the bindings' TypeError/ValueError then names the sweep field."""
    for part in path[:-1]:
        struct = getattr(struct, part)
    try:
        setattr(struct, path[-1], value)
    except (TypeError, ValueError) as e:
        raise type(e)(f"{name}: {e}") from None


def _guidance(reference: Any, changes: dict[str, Any]) -> _core.PathFollowingReference:
    """A path-following reference of the run's own with the guidance fields changed."""
    names = ", ".join(f"los_{k}" for k in changes)
    if not isinstance(reference, _core.PathFollowingReference):
        raise ValueError(
            f"{names} change the path-following guidance, but scenario.reference is "
            f"{type(reference).__name__} {reference!r}: give the base scenario a shipbs.PathFollowingReference"
        )
    for key in ("lookahead", "kappa", "gamma", "acceptance_radius"):
        if key in changes:
            changes[key] = _number(changes[key], f"los_{key}")
    try:
        return reference.replace(**changes)
    except (TypeError, ValueError) as e:  # the C++ message names the LosGuidanceParams field
        raise type(e)(f"los_{e}" if str(e).split(" ")[0] in changes else f"{names}: {e}") from None


def _sensing(fields: dict[str, Any]) -> dict[str, Any]:
    """simulate()'s sensor and estimator from the flat sweep fields."""
    sensor: dict[str, dict[str, Any]] = {"pose": {}}  # a pose sensor always; other channels when given
    for name, (_, path) in SENSING_STRUCT_FIELDS.items():
        channel = next((c for c in _core.SENSOR_CHANNELS if name.startswith(c + "_")), None)
        if name in fields and channel is not None:
            values = sensor.setdefault(channel, {})
            if len(path) == 1:
                values[path[0]] = fields[name]
            else:  # dropout_*
                values.setdefault(path[0], {})[path[1]] = fields[name]
    kind = fields.get("estimator", "ekf")
    estimator: dict[str, Any] = {"kind": kind}
    owners = {struct: owner for owner, struct in ESTIMATOR_PARAMS.items()}
    for name, (struct, path) in SENSING_STRUCT_FIELDS.items():
        if name in fields and struct in owners:
            if kind != owners[struct]:
                raise ValueError(f"{name} configures the {owners[struct]!r} estimator, but estimator is {kind!r}")
            estimator[path[-1]] = fields[name]
    return {"sensor": sensor, "estimator": estimator}


def _number(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number, got {type(value).__name__} {value!r}")
    return float(value)


def _scaled_disturbance(spec: Any, scale: float) -> Any:
    if not math.isfinite(scale):
        raise ValueError(f"disturbance_scale must be finite, got {scale!r}")
    if isinstance(spec, str) and spec in DISTURBANCE_PRESETS:
        return _core.PaperDisturbance(DISTURBANCE_PRESETS[spec] * scale)  # (50) times the factor
    if spec is None or (isinstance(spec, str) and spec == "zero"):
        return spec
    if isinstance(spec, (list, tuple, np.ndarray, int, float, np.number)) and not isinstance(spec, bool):
        # a constant disturbance, per axis or the same on all three
        return np.asarray(spec, dtype=float) * scale
    raise ValueError(f"disturbance_scale needs disturbance 'paper', 'paper_tenth', 'zero' or a constant, got {spec!r}")


def plain(value: Any) -> Any:
    """A field value as plain Python data (lists, floats, ints, str) for tables and pickling."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    return value
