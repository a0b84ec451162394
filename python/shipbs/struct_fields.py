"""The fields of the bound C++ structs that sweeps, labels and the TOML schema read by name:
every leaf of a struct's field list (FIELDS), by its path joined with "_"."""

from __future__ import annotations

from . import _core


def struct_leaves(struct: type, prefix: tuple[str, ...] = ()) -> dict[str, tuple[type, tuple[str, ...]]]:
    """{"<path joined by _>": (the struct that holds the leaf, the path)} of every leaf field of
    a bound C++ struct, read from its field list (FIELDS; a field whose value has FIELDS is a
    struct and is walked into)."""
    out: dict[str, tuple[type, tuple[str, ...]]] = {}
    default = struct()
    for name in struct.FIELDS:  # type: ignore[attr-defined]
        value = getattr(default, name)
        if hasattr(type(value), "FIELDS"):
            out.update(struct_leaves(type(value), prefix + (name,)))
        else:
            out["_".join(prefix + (name,))] = (struct, prefix + (name,))
    return out


def doc(struct: type, name: str) -> str:
    return getattr(struct, name).__doc__ or ""


# The sea (shipbs.Environment, SPEC §13): every leaf of its field list, by its path
# (current_speed, wave_significant_height, ..., velocity_through_water), but its wave_drift:
# a sweep's drift is WAVE_DRIFT_FIELDS below, generated over the run's duration.
ENVIRONMENT_FIELDS = {k: v for k, v in struct_leaves(_core.Environment).items() if v[1][0] != "wave_drift"}
# Slow wave-drift loads added to the scenario's disturbance (WaveDriftParams; its duration
# is the run's).
WAVE_DRIFT_FIELDS = {f"wave_drift_{k}": v for k, v in struct_leaves(_core.WaveDriftParams).items() if k != "duration"}
# Position-only sensing (shipbs.sensing): any of these puts a pose sensor and an estimator in
# front of the controller. Each registered channel's fields (SensorChannelParams) as
# <channel>_* (pose_rate, velocity_rate; a channel off by default is on once one is given) and each
# registered estimator's, prefixed by its EstimatorConfig field (ExtendedKalmanFilterParams
# as ekf_*, PassiveObserverParams as observer_*).
_ESTIMATOR_CONFIG = _core.SensingConfig().estimator
# Each registered estimator's parameter struct: {"ekf": ExtendedKalmanFilterParams, ...}.
ESTIMATOR_PARAMS: dict[str, type] = {
    kind: type(getattr(_ESTIMATOR_CONFIG, field)) for kind, field in _core.ESTIMATOR_FIELDS.items()
}
SENSING_STRUCT_FIELDS = {
    **{
        f"{channel}_{k}": v
        for channel in _core.SENSOR_CHANNELS
        for k, v in struct_leaves(_core.SensorChannelParams).items()
        if k != "enabled"
    },
    **{
        f"{_core.ESTIMATOR_FIELDS[kind]}_{k}": v
        for kind, struct in ESTIMATOR_PARAMS.items()
        for k, v in struct_leaves(struct).items()
    },
}
# Every field read from a C++ field list: {sweep name: (struct, path)}.
STRUCT_FIELDS = {**ENVIRONMENT_FIELDS, **WAVE_DRIFT_FIELDS, **SENSING_STRUCT_FIELDS}
