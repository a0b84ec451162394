"""Position-only sensing for simulate(): a sensor (rate, noise, bias, delay, dropouts) and a
state estimator ("ekf" or "passive_observer") in front of the controller (docs/sensing.md).

    simulate(sc, "nonsingular", sensor={"pose": {"rate": 50, "noise_std": 1e-3}}, estimator="ekf")

``sensor`` is a dict {"pose": channel, "velocity": channel or None, "wrap_heading": bool,
"seed": int} (a key per registered channel, CHANNELS; one on by default is on unless given
None, the others are off unless given); a channel is {"rate": Hz (0: every control sample), "noise_std", "bias"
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
from typing import Any

import numpy as np

from . import _core
from .noise import NOISE_SIGNALS as NOISE_SIGNALS  # kept importable from here
from .noise import MeasurementNoise as MeasurementNoise

ESTIMATORS: tuple[str, ...] = _core.ESTIMATORS  # to_string(EstimatorKind) of the core
# The C++ defaults of each registered estimator's parameters, one source of truth.
DEFAULTS: dict[str, dict[str, np.ndarray]] = _core.estimator_defaults()
# The EstimatorConfig field that holds each estimator's parameters ("passive_observer": "observer").
FIELDS: dict[str, str] = _core.ESTIMATOR_FIELDS
# The registered sensor channels (sensing/sensor_channels.hpp): {name: on by default}, in order.
CHANNELS: dict[str, bool] = _core.SENSOR_CHANNELS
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
    params = {k: v for defaults in DEFAULTS.values() for k, v in defaults.items()}
    params.update(values)
    return kind, {k: _parameter(v, _default_of(k), f"estimator[{k!r}]") for k, v in params.items()}


def _default_of(name: str) -> Any:
    """The C++ default of an estimator parameter (the first kind's that has it; shared names agree)."""
    return next(defaults[name] for defaults in DEFAULTS.values() if name in defaults)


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
    sensor: Mapping[str, Any] | None,
    estimator: str | Mapping[str, Any] | None,
    dt: float,
    model: _core.VesselModel,
    sea: _core.WaveMotionParams | None = None,
) -> _core.SensingConfig:
    """The checked C++ SensingConfig of a run (ValueError naming a bad field). With ``sea``
    (the run's wave motion) the estimators' wave model is the sea's where the user left it
    unset (wave_model_from_sea)."""
    spec = _keys(sensor if sensor is not None else {"pose": {}}, (*CHANNELS, "wrap_heading", "seed"), "sensor")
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
    for name, on_by_default in CHANNELS.items():  # a channel on by default is on unless given None
        _channel(spec.get(name, {} if on_by_default else None), name, getattr(c.sensor, name))
    given = set(estimator) - {"kind"} if isinstance(estimator, Mapping) else set()
    params.update({k: v for k, v in wave_model_from_sea(sea).items() if k not in given})
    for estimator_kind, defaults in DEFAULTS.items():
        member = getattr(c.estimator, FIELDS[estimator_kind])
        for k in defaults:
            setattr(member, k, params[k])
    _core.check_sensing(c, float(dt), model)
    return c


def wave_model_from_sea(sea: _core.WaveMotionParams | None) -> dict[str, np.ndarray]:
    """The estimators' wave-filter parameters of a sea (docs/sensing.md, "Wave model from the
    sea"): with waves on (H_s > 0 and a non-zero RAO), wave_frequency = the sea's model-scale
    peak frequency w0 and wave_damping = its lambda on every axis, and the EKF's wave_std =
    rao * wave_motion_std(sigma, lambda, w0) (S-15); {} in calm water. The composition
    (sensing_config) applies them where the user gave no value of their own."""
    if sea is None or sea.significant_height <= 0 or not np.any(np.asarray(sea.rao) != 0):
        return {}
    scale = _core.wave_model_scale(sea)
    w0, lam = float(scale["peak_frequency"]), float(scale["lambda"])
    std = np.abs(np.asarray(sea.rao, dtype=float)) * _core.wave_motion_std(scale["sigma"], lam, w0)
    return {"wave_frequency": np.full(3, w0), "wave_damping": np.full(3, lam), "wave_std": std}


def describe(
    sensor: Mapping[str, Any] | None,
    estimator: str | Mapping[str, Any] | None,
    sea: _core.WaveMotionParams | None = None,
) -> dict[str, Any]:
    """A JSON-able record of the sensing setup, for a result's config (the wave model taken
    from ``sea`` included, as sensing_config applies it)."""

    def plain(v: Any) -> Any:
        if isinstance(v, Mapping):
            return {k: plain(x) for k, x in v.items()}
        if isinstance(v, np.ndarray):
            return v.tolist()
        return v

    kind, params = estimator_parameters(estimator if estimator is not None else "ekf")
    given = set(estimator) - {"kind"} if isinstance(estimator, Mapping) else set()
    params.update({k: v for k, v in wave_model_from_sea(sea).items() if k not in given})
    keep = DEFAULTS[kind]
    return {
        "sensor": plain(sensor if sensor is not None else {"pose": {}}),
        "estimator": {"kind": kind, **{k: _plain(params[k]) for k in keep}},
    }


def robust_noise(c: _core.SensingConfig, dt: float) -> tuple[dict[str, float], float]:
    """What the "robust" preset is sized from in a run with this sensor: the std of each measured
    signal (a channel that is off measures nothing: 0) and the pose channel's sample period."""
    pose = c.sensor.pose
    return MeasurementNoise.of_sensor(c).sigma(), (1.0 / pose.rate if pose.rate > 0 else dt)


def _plain(v: Any) -> Any:
    return v.tolist() if isinstance(v, np.ndarray) else v


# (50)'s rate bound per body axis (the sum of each axis' sines' amplitude * frequency, SPEC §3);
# (50) times s has s times it.
PAPER_RATE_BOUND = np.array([1.9, 4.9, 1.3])


def drift_disturbance_noise(drift: _core.WaveDriftParams) -> np.ndarray:
    """The EKF's q_b for wave drift (S-19): the drift's Gauss-Markov part b' = -b/T + w with
    stationary std s has a driving noise of intensity 2 s^2 / T [N^2/s], the random walk the
    EKF models (its mean is a constant: no rate)."""
    return 2.0 * np.asarray(drift.std, dtype=float) ** 2 / float(drift.time_constant)


def declared_disturbance_noise(
    model: _core.VesselModel,
    r_eta: Any,
    pose_period: float,
    *,
    drift: _core.WaveDriftParams | None = None,
    rate_bound: Any = None,
) -> np.ndarray | None:
    """The EKF's q_b for the disturbance a run declares: S-19 for its wave drift plus S-17 for
    an analytic disturbance with a known rate bound [N/s, N/s, N m/s] (independent parts: their
    noise intensities add); None when the run declares neither (the EKF keeps its q_b)."""
    parts = []
    if drift is not None and np.any(np.asarray(drift.std) != 0):
        parts.append(drift_disturbance_noise(drift))
    if rate_bound is not None and np.any(np.asarray(rate_bound) != 0):
        r = np.broadcast_to(np.asarray(r_eta, dtype=float), (3,))
        parts.append(np.asarray(_core.sized_disturbance_noise(model, np.asarray(rate_bound, float), r, pose_period)))
    return np.sum(parts, axis=0) if parts else None


def with_declared_disturbance(
    estimator: Mapping[str, Any],
    model: _core.VesselModel,
    pose_period: float,
    *,
    drift: _core.WaveDriftParams | None = None,
    rate_bound: Any = None,
) -> dict[str, Any]:
    """``estimator`` ({"kind": ..., **parameters}) with the EKF's q_b sized from the run's
    declared disturbance (declared_disturbance_noise, docs/sensing.md "q_b from the declared
    disturbance") unless the user gave q_b or disturbance_rate; anything else unchanged."""
    out = dict(estimator)
    if out.get("kind", "ekf") != "ekf" or "q_b" in out or "disturbance_rate" in out:
        return out
    r_eta = out.get("r_eta", DEFAULTS["ekf"]["r_eta"])
    q_b = declared_disturbance_noise(model, r_eta, pose_period, drift=drift, rate_bound=rate_bound)
    if q_b is not None:
        out["q_b"] = q_b
    return out
