"""The scores of a run (SPEC §9) in plain NumPy: the test oracle of the C++ RunMetrics, which
shipbs.metrics.summarize, headline, the mission metrics and run_batch all use. Written from
the definitions in shipbs/metrics.py's docstring with its array helpers (each checked against
hand values in tests/test_metrics.py), never calling the extension."""

from __future__ import annotations

import math
from typing import Any, Dict

import numpy as np
from shipbs import metrics
from shipbs.metrics import (
    STATUS_NAMES,
    control_energy,
    max_abs,
    metric_names,
    peak_abs,
    rms,
    settling_time,
    status_counts,
    total_variation_rate,
    tracking_error,
)


def summarize(result: Any, *, after: float = 20.0, thresholds=(1e-2, 1e-3)) -> Dict[str, float]:
    """shipbs.metrics.summarize's dict, same keys and order, computed over the whole arrays."""
    t = np.asarray(result.t, dtype=float)
    e = tracking_error(result.eta, result.eta_d)
    pos, psi = np.hypot(e[:, 0], e[:, 1]), np.abs(e[:, 2])
    tau = np.asarray(result.tau, dtype=float)
    dd = np.asarray(result.d, dtype=float) - np.asarray(result.d_hat, dtype=float)
    out: Dict[str, float] = {}
    for name, err, unit in (("pos", pos, "m"), ("psi", psi, "rad")):
        out[f"rms_{name}_{unit}"] = float(rms(err))
        out[f"max_{name}_{unit}"] = float(max_abs(err))
        out[f"rms_{name}_after{after:g}s_{unit}"] = float(rms(err, t, after))
        out[f"max_{name}_after{after:g}s_{unit}"] = float(max_abs(err, t, after))
        for thr in thresholds:
            out[f"settle_{name}_{thr:g}_s"] = settling_time(t, err, thr)
    for i, v in enumerate(peak_abs(tau)):
        out[f"peak_tau{i + 1}"] = float(v)
    for i, v in enumerate(total_variation_rate(t, tau)):
        out[f"tv_tau{i + 1}_per_s"] = float(v)
    out["energy_N2s"] = control_energy(t, tau)
    for i, v in enumerate(np.atleast_1d(rms(dd, t, after))):
        out[f"rms_d_err{i + 1}_after{after:g}s"] = float(v)
    counts = status_counts(result.status)
    for code, name in STATUS_NAMES.items():
        if code != 0:
            out[f"n_{name}"] = counts.get(name, 0)
    assert list(out) == metric_names(after, thresholds)  # the declared names, in order
    return out


def headline(arrays: Dict[str, np.ndarray], after: float) -> Dict[str, float]:
    """shipbs.metrics.headline's dict over the whole arrays."""
    t = arrays["t"]
    m = t >= after
    e = metrics.tracking_error(arrays["eta"][m], arrays["eta_d"][m])
    de = arrays["d"][m] - arrays["d_hat"][m]
    tau_window = arrays["tau"][t >= 5.0]

    def mx(x: np.ndarray) -> float:
        return float(np.max(x)) if x.size else math.nan

    return {
        "max_position_error": mx(np.hypot(e[:, 0], e[:, 1])),
        "max_heading_error": mx(np.abs(e[:, 2])),
        "rms_d_error": float(np.sqrt(np.mean(de**2, axis=0)).max()) if de.size else math.nan,
        "peak_abs_tau_after_5s": mx(np.abs(tau_window)),
    }
