"""Measurement noise as simulate() takes it (noise_std): a float, {"eta", "nu"} or per
signal {"position", "heading", "velocity", "yaw_rate"}, read into the simulator's std vectors."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

NOISE_SIGNALS = ("position", "heading", "velocity", "yaw_rate")


def noise_vectors(spec: Any) -> tuple[Any, Any]:
    """noise_std as the (eta, nu) std vectors of the simulator. A float is every signal; a dict
    has "eta" and/or "nu" (each a float or length 3), or per signal "position" (x, y),
    "heading" (psi), "velocity" (u, v), "yaw_rate" (r); a missing key is 0."""
    if spec is None:
        return 0.0, 0.0
    if isinstance(spec, Mapping):
        per_signal = set(spec) & set(NOISE_SIGNALS)
        unknown = sorted(set(spec) - {"eta", "nu"} - set(NOISE_SIGNALS))
        if unknown or (per_signal and set(spec) & {"eta", "nu"}):
            raise ValueError(
                f"noise_std has unknown or mixed key(s) {sorted(spec)}; known: either "
                f"['eta', 'nu'] or {list(NOISE_SIGNALS)}"
            )
        if per_signal:
            s = {k: _noise_scalar(spec.get(k, 0.0), k) for k in NOISE_SIGNALS}
            return ([s["position"], s["position"], s["heading"]], [s["velocity"], s["velocity"], s["yaw_rate"]])
        return spec.get("eta", 0.0), spec.get("nu", 0.0)
    return spec, spec


def _noise_scalar(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"noise_std[{name!r}] must be a number, got {type(value).__name__}")
    if not (math.isfinite(value) and value >= 0):
        raise ValueError(f"noise_std[{name!r}] must be >= 0 and finite, got {value!r}")
    return float(value)


def noise_per_signal(spec: Any) -> dict[str, Any]:
    """noise_std (any form simulate takes) as the std of each signal: "position" and
    "velocity" as pairs (x, y) and (u, v), "heading" and "yaw_rate" as floats."""
    eta, nu = (np.broadcast_to(np.asarray(v, dtype=float), 3) for v in noise_vectors(spec))
    return {
        "position": (float(eta[0]), float(eta[1])),
        "heading": float(eta[2]),
        "velocity": (float(nu[0]), float(nu[1])),
        "yaw_rate": float(nu[2]),
    }
