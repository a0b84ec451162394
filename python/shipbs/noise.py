"""Measurement noise, the one specification (MeasurementNoise) every spelling is read into:
simulate()'s noise_std (a float, {"eta", "nu"} or per signal {"position", "heading", "velocity",
"yaw_rate"}), a sensor's channels, the sweep fields' and the robust preset's per-signal forms."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _core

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


def noise_vectors(spec: Any) -> tuple[Any, Any]:
    """noise_std (any form MeasurementNoise.parse reads) as the (eta, nu) std of the simulator."""
    noise = MeasurementNoise.parse(spec)
    return noise.eta, noise.nu


def noise_per_signal(spec: Any) -> dict[str, Any]:
    """noise_std (any form simulate takes) as the std of each signal: "position" and
    "velocity" as pairs (x, y) and (u, v), "heading" and "yaw_rate" as floats."""
    return MeasurementNoise.parse(spec).per_signal()
