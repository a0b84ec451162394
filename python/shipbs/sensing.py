"""Position-only sensing for simulate(): a sensor (rate, noise, bias, delay, dropouts) and a
state estimator ("ekf" or "passive_observer") in front of the controller (docs/sensing.md).

    simulate(sc, "nonsingular", sensor={"pose": {"rate": 50, "noise_std": 1e-3}}, estimator="ekf")

``sensor`` is a dict {"pose": channel, "velocity": channel or None, "wrap_heading": bool,
"seed": int}; a channel is {"rate": Hz (0: every control sample), "noise_std", "bias"
(scalars or length 3), "delay": control samples, "dropout": {"period", "start", "duration",
"rate"}}; without a "seed" the sensor's is derived from the run's seed. ``estimator`` is a name
or {"kind": name, **parameters}: the EKF's q_eta, q_nu, q_b, r_eta, r_nu, p0_eta, p0_nu, p0_b,
disturbance_rate, nis_bound, wave_filter, wave_frequency, wave_damping, wave_std, or the passive
observer's bandwidth, bias_time_constant, wave_filter, wave_frequency, wave_damping,
notch_damping (vectors: scalars or length 3; wave_filter a bool, nis_bound a number).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _core

ESTIMATORS: tuple[str, ...] = _core.ESTIMATORS  # to_string(EstimatorKind) of the core
# The C++ defaults (ExtendedKalmanFilterParams, PassiveObserverParams), one source of truth.
DEFAULTS: dict[str, dict[str, np.ndarray]] = _core.estimator_defaults()
_CHANNEL_KEYS = ("rate", "noise_std", "bias", "delay", "dropout")
_DROPOUT_KEYS = ("period", "start", "duration", "rate")


def _vec(value: Any, name: str) -> np.ndarray:
    if isinstance(value, (bool, str)) or value is None:
        raise TypeError(f"{name} must be a number or a length-3 sequence, got {type(value).__name__}")
    a = np.asarray(value, dtype=float)
    if a.shape not in ((), (3,)):
        raise ValueError(f"{name} must be a scalar or have shape (3,), got shape {a.shape}")
    a = np.broadcast_to(a, (3,)).astype(float)
    if not np.all(np.isfinite(a)) and not name.endswith("bias_time_constant"):
        raise ValueError(f"{name} must be finite, got {a.tolist()}")
    return a


def _number(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number, got {type(value).__name__}")
    return float(value)


def _keys(spec: Any, known: tuple[str, ...], name: str) -> Mapping[str, Any]:
    if not isinstance(spec, Mapping):
        raise TypeError(f"{name} must be a dict, got {type(spec).__name__}")
    unknown = sorted(set(spec) - set(known))
    if unknown:
        raise ValueError(f"{name} has unknown key(s) {unknown}; known: {list(known)}")
    return spec


def _channel(spec: Mapping[str, Any] | None, name: str, channel: Any) -> None:
    """Sets the SensorChannelParams ``channel`` (a reference into the SensingConfig) from ``spec``."""
    enabled = spec is not None
    c = _keys(spec if enabled else {}, _CHANNEL_KEYS, f"sensor[{name!r}]")
    d = _keys(c.get("dropout", {}), _DROPOUT_KEYS, f"sensor[{name!r}]['dropout']")
    delay = c.get("delay", 0)
    if isinstance(delay, bool) or not isinstance(delay, (int, np.integer)):
        raise TypeError(f"sensor[{name!r}]['delay'] must be an int (control samples), got {type(delay).__name__}")
    channel.enabled = enabled
    channel.rate = _number(c.get("rate", 0.0), f"sensor[{name!r}]['rate']")
    channel.noise_std = _vec(c.get("noise_std", 0.0), f"sensor[{name!r}]['noise_std']")
    channel.bias = _vec(c.get("bias", 0.0), f"sensor[{name!r}]['bias']")
    channel.delay = int(delay)
    for k in _DROPOUT_KEYS:
        setattr(channel.dropout, k, _number(d.get(k, 0.0), f"sensor[{name!r}]['dropout'][{k!r}]"))


def estimator_parameters(estimator: str | Mapping[str, Any]) -> tuple[str, dict[str, Any]]:
    """(kind, every parameter of both estimators) with the defaults filled in."""
    if isinstance(estimator, str):
        kind, values = estimator, {}
    elif isinstance(estimator, Mapping):
        if "kind" not in estimator:
            raise ValueError(f"estimator dict needs a 'kind': one of {list(ESTIMATORS)}")
        kind, values = estimator["kind"], {k: v for k, v in estimator.items() if k != "kind"}
    else:
        raise TypeError(f"estimator must be a str or a dict, got {type(estimator).__name__}")
    if kind not in ESTIMATORS:
        raise ValueError(f"estimator must be one of {list(ESTIMATORS)}, got {kind!r}")
    known = DEFAULTS[kind]
    unknown = sorted(set(values) - set(known))
    if unknown:
        raise ValueError(f"estimator {kind!r} has unknown parameter(s) {unknown}; known: {list(known)}")
    params = {**DEFAULTS["ekf"], **DEFAULTS["passive_observer"], **values}
    return kind, {k: _parameter(v, _default_of(k), f"estimator[{k!r}]") for k, v in params.items()}


def _default_of(name: str) -> Any:
    """The C++ default of an estimator parameter (either kind's; shared names agree)."""
    return DEFAULTS["ekf"][name] if name in DEFAULTS["ekf"] else DEFAULTS["passive_observer"][name]


def _parameter(value: Any, default: Any, name: str) -> Any:
    """An estimator parameter checked by the type of its default: bool (the wave_filter
    switches), float (nis_bound, inf allowed) or a length-3 vector."""
    if isinstance(default, bool):
        if not isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{name} must be a bool, got {type(value).__name__}")
        return bool(value)
    if isinstance(default, float):
        v = _number(value, name)
        if math.isnan(v):
            raise ValueError(f"{name} must be a number, got nan")
        return v
    return _vec(value, name)


def sensing_config(
    sensor: Mapping[str, Any] | None, estimator: str | Mapping[str, Any] | None, dt: float, model: _core.VesselModel
) -> _core.SensingConfig:
    """The checked C++ SensingConfig of a run (ValueError naming a bad field)."""
    spec = _keys(sensor if sensor is not None else {"pose": {}}, ("pose", "velocity", "wrap_heading", "seed"), "sensor")
    # Without a seed of its own the sensor's is derived from the run's (docs/monte_carlo.md).
    seed = spec.get("seed", _core.DERIVED_SEED)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"sensor['seed'] must be an int >= 0, got {seed!r}")
    kind, params = estimator_parameters(estimator if estimator is not None else "ekf")
    if not math.isfinite(dt) or dt <= 0:
        raise ValueError(f"dt must be > 0 and finite, got {dt!r}")
    wrap = spec.get("wrap_heading", True)
    if not isinstance(wrap, (bool, np.bool_)):
        raise TypeError(f"sensor.wrap_heading must be True or False, got {wrap!r}")
    c = _core.SensingConfig(enabled=True, kind=kind, wrap_heading=bool(wrap))
    c.sensor.seed = int(seed)
    _channel(spec.get("pose", {}), "pose", c.sensor.pose)
    _channel(spec.get("velocity"), "velocity", c.sensor.velocity)
    for k in DEFAULTS["ekf"]:
        setattr(c.estimator.ekf, k, params[k])
    for k in DEFAULTS["passive_observer"]:
        setattr(c.estimator.observer, k, params[k])
    _core.check_sensing(c, float(dt), model)
    return c


def describe(sensor: Mapping[str, Any] | None, estimator: str | Mapping[str, Any] | None) -> dict[str, Any]:
    """A JSON-able record of the sensing setup, for a result's config."""

    def plain(v: Any) -> Any:
        if isinstance(v, Mapping):
            return {k: plain(x) for k, x in v.items()}
        if isinstance(v, np.ndarray):
            return v.tolist()
        return v

    kind, params = estimator_parameters(estimator if estimator is not None else "ekf")
    keep = DEFAULTS[kind]
    return {
        "sensor": plain(sensor if sensor is not None else {"pose": {}}),
        "estimator": {"kind": kind, **{k: _plain(params[k]) for k in keep}},
    }


NOISE_SIGNALS = ("position", "heading", "velocity", "yaw_rate")


@dataclass(frozen=True)
class MeasurementNoise:
    """The one specification of measurement noise: the std of each measured component,
    ``eta`` of [x, y, psi] and ``nu`` of [u, v, r], each a float (every component) or 3 values,
    as SimulationConfig's noise_eta_std / noise_nu_std and a sensor channel's noise_std hold
    them (their values are checked there, by the C++ conversion, naming the field). Every other
    spelling is read into it: :meth:`parse` takes simulate's ``noise_std``, :meth:`of_sensor` a
    SensingConfig's channels; :meth:`per_signal` and :meth:`sigma` give the per-signal forms of
    the sweep fields and the robust preset."""

    eta: Any = 0.0
    nu: Any = 0.0

    @classmethod
    def parse(cls, spec: Any, name: str = "noise_std") -> "MeasurementNoise":
        """None (no noise), a MeasurementNoise, a float (every signal), {"eta", "nu"} (a missing
        key is 0), or per signal {"position" (x, y), "heading" (psi), "velocity" (u, v),
        "yaw_rate" (r)} (a missing signal is 0). Unknown or mixed keys: ValueError naming them."""
        if spec is None:
            return cls()
        if isinstance(spec, MeasurementNoise):
            return spec
        if not isinstance(spec, Mapping):
            return cls(spec, spec)
        per_signal = set(spec) & set(NOISE_SIGNALS)
        unknown = sorted(set(spec) - {"eta", "nu"} - set(NOISE_SIGNALS))
        if unknown or (per_signal and set(spec) & {"eta", "nu"}):
            raise ValueError(
                f"{name} has unknown or mixed key(s) {sorted(spec)}; known: either "
                f"['eta', 'nu'] or {list(NOISE_SIGNALS)}"
            )
        if per_signal:
            v = {k: _noise_scalar(spec.get(k, 0.0), f"{name}[{k!r}]") for k in NOISE_SIGNALS}
            return cls([v["position"], v["position"], v["heading"]], [v["velocity"], v["velocity"], v["yaw_rate"]])
        return cls(spec.get("eta", 0.0), spec.get("nu", 0.0))

    @classmethod
    def of_sensor(cls, c: _core.SensingConfig) -> "MeasurementNoise":
        """What a sensor measures with: its pose channel's noise_std, its velocity channel's (0
        for a channel that is off: it measures nothing)."""
        pose, vel = c.sensor.pose, c.sensor.velocity
        return cls(
            np.asarray(pose.noise_std, dtype=float), np.asarray(vel.noise_std, dtype=float) if vel.enabled else 0.0
        )

    def per_signal(self) -> dict[str, Any]:
        """The std of each signal: "position" and "velocity" as pairs (x, y) and (u, v),
        "heading" and "yaw_rate" as floats."""
        eta, nu = (np.broadcast_to(np.asarray(v, dtype=float), 3) for v in (self.eta, self.nu))
        return {
            "position": (float(eta[0]), float(eta[1])),
            "heading": float(eta[2]),
            "velocity": (float(nu[0]), float(nu[1])),
            "yaw_rate": float(nu[2]),
        }

    def sigma(self) -> dict[str, float]:
        """One std per signal, the larger of a pair: what the robust preset is sized from."""
        return {k: float(max(np.atleast_1d(v))) for k, v in self.per_signal().items()}


def _noise_scalar(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number, got {type(value).__name__}")
    if not (math.isfinite(value) and value >= 0):
        raise ValueError(f"{name} must be >= 0 and finite, got {value!r}")
    return float(value)


def robust_noise(c: _core.SensingConfig, dt: float) -> tuple[dict[str, float], float]:
    """What the "robust" preset is sized from in a run with this sensor: the std of each measured
    signal (a channel that is off measures nothing: 0) and the pose channel's sample period."""
    pose = c.sensor.pose
    return MeasurementNoise.of_sensor(c).sigma(), (1.0 / pose.rate if pose.rate > 0 else dt)


def _plain(v: Any) -> Any:
    return v.tolist() if isinstance(v, np.ndarray) else v
