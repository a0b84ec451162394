"""One run of a sweep: the work function that applies a run's fields to a base scenario,
simulates and reduces the result to its metrics.

``run_task`` is a module-level function of plain data (a Scenario of strings, arrays and a
VesselModel, a dict of field values), so that process pools and Dask can pickle it.
"""

from __future__ import annotations

import time
from typing import Any

from .. import metrics
from ..run_spec import RunSpec
from ..scenario import Scenario
from ..simulation import ScoredRun, simulate_spec
from ..simulation import simulate_scored as simulate_one
from .fields import run_spec

OUTCOMES = ("ok", "non_finite", "diverged", "error")


def _diverged(summary: Any) -> bool:
    # The logged plant state is finite up to a divergence (x0 is checked finite, and the run
    # stops at the first state past divergence_bound), so the flag says it all.
    return bool(summary["plant_diverged"])


def _error_count(summary: Any) -> int:
    """Samples with an error status, as SimulationResult.error_count."""
    return sum(int(summary.get(name, 0)) for code, name in metrics.STATUS_NAMES.items() if code < 0)


def simulate_scored(spec: RunSpec, keep_trace: Any, after: float) -> ScoredRun:
    """One run scored in C++ while it runs (as shipbs.simulate_many, no log kept) unless its
    trace is kept: keep_trace True, or "failed" and the run failed, which runs it once more
    with logs (the run is deterministic: the same trace)."""
    if spec.has_sensor:
        # a run with a sensor is scored from its log (the table's metrics as they always were)
        r = simulate_spec(spec)
        s = r.summary
        keep = keep_trace is True or (keep_trace == "failed" and (_diverged(s) or _error_count(s) > 0))
        return ScoredRun(metrics.summarize(r, after=after), s, r if keep else None, float(r.t[-1]) if len(r.t) else 0.0)
    scored = simulate_one(spec, traces=keep_trace is True, after=after)
    s = scored.summary
    failed = _diverged(s) or _error_count(s) > 0
    if keep_trace == "failed" and failed:
        scored = simulate_one(spec, traces=True, after=after)
    return scored


def run_task(
    scenario: Scenario, fields: dict[str, Any], keep_trace: Any, after: float, success_pos: float, success_psi: float
) -> dict[str, Any]:
    """Simulate one run and reduce it; never raises for a bad run (the outcome says what failed).

    Outcomes: "ok"; "non_finite" (the controller reported non-finite values at some samples,
    the plant stayed finite); "diverged" (plant state or metrics not finite); "error" (the
    parameters were rejected, or anything else raised; ``error`` holds the message).
    """
    start = time.perf_counter()
    out: dict[str, Any] = {
        "outcome": "error",
        "error": "",
        "success": False,
        "steps": 0,
        "metrics": None,
        "trace": None,
    }
    try:
        scored = simulate_scored(run_spec(scenario, fields), keep_trace, after)
        m = scored.metrics
    except Exception as e:  # a bad run is data, not a reason to stop the sweep
        out["error"] = f"{type(e).__name__}: {e}"
        out["wall_s"] = time.perf_counter() - start
        return out
    s = scored.summary
    key_pos, key_psi = f"max_pos_after{after:g}s_m", f"max_psi_after{after:g}s_rad"
    if _diverged(s):
        out["outcome"] = "diverged"
        out["error"] = f"plant diverged at t = {scored.last_t:.6g} s" if s["rows"] else "plant diverged"
    elif _error_count(s):
        n_bad = _error_count(s)
        out["outcome"] = "non_finite"
        out["error"] = f"controller error status at {n_bad} samples"
    else:
        out["outcome"] = "ok"
    # NaN (no sample after `after`) compares False: not a success.
    out["success"] = bool(out["outcome"] == "ok" and m[key_pos] <= success_pos and m[key_psi] <= success_psi)
    out["steps"] = int(s["samples"])
    out["metrics"] = m
    out["trace"] = scored.trace
    out["wall_s"] = time.perf_counter() - start
    return out
