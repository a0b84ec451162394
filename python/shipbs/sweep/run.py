"""One run of a sweep: the work function that applies a run's fields to a base scenario,
simulates and reduces the result to its metrics.

``run_task`` is a module-level function of plain data (a Scenario of strings, arrays and a
VesselModel, a dict of field values), so that process pools and Dask can pickle it.
"""
from __future__ import annotations

import time
from typing import Any

import numpy as np

from .. import metrics
from ..scenario import Scenario
from ..simulation import simulate
from .fields import apply_fields

OUTCOMES = ("ok", "non_finite", "diverged", "error")


def run_task(scenario: Scenario, fields: dict[str, Any], keep_trace: Any, after: float,
             success_pos: float, success_psi: float) -> dict[str, Any]:
    """Simulate one run and reduce it; never raises for a bad run (the outcome says what failed).

    Outcomes: "ok"; "non_finite" (the controller reported non-finite values at some samples,
    the plant stayed finite); "diverged" (plant state or metrics not finite); "error" (the
    parameters were rejected, or anything else raised; ``error`` holds the message).
    """
    start = time.perf_counter()
    out: dict[str, Any] = {"outcome": "error", "error": "", "success": False, "steps": 0,
                           "metrics": None, "trace": None}
    try:
        sc, kwargs = apply_fields(scenario, fields)
        result = simulate(sc, **kwargs)
        m = metrics.summarize(result, after=after)
    except Exception as e:  # a bad run is data, not a reason to stop the sweep
        out["error"] = f"{type(e).__name__}: {e}"
        out["wall_s"] = time.perf_counter() - start
        return out
    s = result.summary
    key_pos, key_psi = f"max_pos_after{after:g}s_m", f"max_psi_after{after:g}s_rad"
    if s["plant_diverged"] or not (np.isfinite(result.eta).all() and np.isfinite(result.nu).all()):
        out["outcome"] = "diverged"
        out["error"] = f"plant diverged at t = {result.t[-1]:.6g} s" if len(result.t) else "plant diverged"
    elif result.error_count():
        n_bad = result.error_count()
        out["outcome"] = "non_finite"
        out["error"] = f"controller error status at {n_bad} samples"
    else:
        out["outcome"] = "ok"
    # NaN (no sample after `after`) compares False: not a success.
    out["success"] = bool(out["outcome"] == "ok" and m[key_pos] <= success_pos and m[key_psi] <= success_psi)
    out["steps"] = int(s["samples"])
    out["metrics"] = m
    keep = keep_trace is True or (keep_trace == "failed" and out["outcome"] != "ok")
    out["trace"] = result if keep else None
    out["wall_s"] = time.perf_counter() - start
    return out
