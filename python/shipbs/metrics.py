"""Scores for a closed-loop run (SPEC §9).

The scores of a run (:func:`summarize`, :func:`headline`, the mission metrics and the
sweeps' scores) have one definition: the C++ streaming ``RunMetrics``
(cpp/include/shipbs/sim/run_metrics.hpp), which ``run_batch`` runs inside the loop and
``_core.score_log`` over logged rows. :func:`from_scores` names its dict for a table. The
plain-NumPy version of the same definitions is the test oracle (tests/metrics_numpy.py).
The array helpers below (:func:`rms`, :func:`settling_time`, ...) are for other signals and
windows (an estimate's error, a study's own window); they follow the same conventions.

Conventions, chosen so that each number means one thing:

- Position error is the planar distance ``|(x, y) - (x_d, y_d)|`` in m; heading
  error is ``|ssa(psi - psi_d)|`` in rad (SPEC §1: the heading error is wrapped).
- "After T" means the samples with ``t >= T``; RMS is over samples (the log is
  uniform in time).
- tau is held between samples (zero-order hold, SPEC §8), so integrals over
  tau use the left rectangle rule on the sample grid, which is exact for it.
- A settling time is the first logged time after which the error stays below
  the threshold for the rest of the log; ``inf`` if the last sample is not below.
"""

from __future__ import annotations

import math
import re
from types import SimpleNamespace
from typing import Any, Dict, Mapping, Optional

import numpy as np

from . import _core

__all__ = [
    "STATUS_NAMES",
    "ssa",
    "tracking_error",
    "position_error",
    "heading_error",
    "rms",
    "max_abs",
    "settling_time",
    "peak_abs",
    "total_variation_rate",
    "high_frequency_rms",
    "control_energy",
    "status_counts",
    "scores",
    "summarize",
    "metric_names",
    "headline",
    "from_scores",
]


def _snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


# The C++ Status codes by their snake_case names (NonFiniteInput -> non_finite_input), from
# the bound enum: a status added in C++ appears here with no other edit.
STATUS_NAMES: Dict[int, str] = {int(s): _snake(s.name) for s in _core.Status}


def ssa(angle: Any) -> np.ndarray:
    """Smallest signed angle, wrapped to [-pi, pi) (SPEC §1): the C++ shipbs::ssa
    (cpp/include/shipbs/core/math.hpp) operation for operation, so the two agree bit for bit."""
    a = np.fmod(np.asarray(angle, dtype=float) + math.pi, 2.0 * math.pi)
    a = np.where(a < 0.0, a + 2.0 * math.pi, a)
    a = np.where(a >= 2.0 * math.pi, 0.0, a)  # a tiny negative a rounds to 2 pi above: that is -pi
    return a - math.pi


def tracking_error(eta: Any, eta_d: Any) -> np.ndarray:
    """z1 = eta - eta_d with the heading component wrapped, shape (N, 3)."""
    e = np.asarray(eta, dtype=float) - np.asarray(eta_d, dtype=float)
    e = e.copy()
    e[:, 2] = ssa(e[:, 2])
    return e


def position_error(eta: Any, eta_d: Any) -> np.ndarray:
    """Planar distance to the reference in m, shape (N,)."""
    e = tracking_error(eta, eta_d)
    return np.hypot(e[:, 0], e[:, 1])


def heading_error(eta: Any, eta_d: Any) -> np.ndarray:
    """|ssa(psi - psi_d)| in rad, shape (N,)."""
    return np.abs(tracking_error(eta, eta_d)[:, 2])


def _after(t: Any, x: Any, after: Optional[float]) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if after is None:
        return x
    t = np.asarray(t, dtype=float)
    if t.shape[0] != x.shape[0]:
        raise ValueError(f"t has {t.shape[0]} samples but the signal has {x.shape[0]}")
    return x[t >= after]


def rms(x: Any, t: Any = None, after: Optional[float] = None) -> Any:
    """Root mean square over samples (per column for 2-D x); NaN if no sample."""
    x = _after(t, x, after)
    if x.shape[0] == 0:
        return np.full(x.shape[1:], np.nan) if x.ndim > 1 else math.nan
    return np.sqrt(np.mean(np.square(x), axis=0))


def max_abs(x: Any, t: Any = None, after: Optional[float] = None) -> Any:
    """max |x| over samples (per column for 2-D x); NaN if no sample."""
    x = _after(t, x, after)
    if x.shape[0] == 0:
        return np.full(x.shape[1:], np.nan) if x.ndim > 1 else math.nan
    return np.max(np.abs(x), axis=0)


def peak_abs(x: Any, t: Any = None, after: Optional[float] = None) -> np.ndarray:
    """Peak |x| per axis of an (N, 3) signal, e.g. tau."""
    return np.asarray(max_abs(np.atleast_2d(np.asarray(x, dtype=float)), t, after))


def settling_time(t: Any, err: Any, threshold: float) -> float:
    """First logged time after which err < threshold for the rest of the log.

    t[0] if the error is always below; inf if the last sample is not below.
    """
    t = np.asarray(t, dtype=float)
    err = np.asarray(err, dtype=float)
    if t.shape != err.shape or t.ndim != 1 or t.size == 0:
        raise ValueError(f"t and err must be equal-length 1-D arrays, got {t.shape} and {err.shape}")
    if not threshold > 0:
        raise ValueError(f"threshold must be > 0, got {threshold!r}")
    above = np.flatnonzero(~(err < threshold))  # NaN counts as not settled
    if above.size == 0:
        return float(t[0])
    last = above[-1]
    return math.inf if last == t.size - 1 else float(t[last + 1])


def total_variation_rate(t: Any, x: Any) -> np.ndarray:
    """sum_k |x[k+1] - x[k]| / (t[-1] - t[0]) per axis: a chattering measure (units/s)."""
    t = np.asarray(t, dtype=float)
    x = np.atleast_2d(np.asarray(x, dtype=float))
    span = t[-1] - t[0] if t.size > 1 else 0.0
    if not span > 0:
        return np.full(x.shape[1], np.nan)
    return np.sum(np.abs(np.diff(x, axis=0)), axis=0) / span


def high_frequency_rms(t: Any, x: Any, window: float = 1.0, after: Optional[float] = None) -> np.ndarray:
    """RMS per axis of x minus its centred moving average over ``window`` seconds, over t >= after:
    the part of a signal faster than about 1/window Hz, a chattering measure (units of x).

    A slow signal (the paper's reference and disturbance have periods of 60-300 s) gives about
    0; a sample-to-sample oscillation of amplitude A gives A. The first and last half windows
    are left out (the average is not centred there). NaN if fewer than two windows remain.
    """
    t = np.asarray(t, dtype=float)
    x = _after(t, x, after)
    x = x[:, None] if x.ndim == 1 else x
    if after is not None:
        t = t[t >= after]
    if t.size < 2 or not window > 0:
        return np.full(x.shape[1], np.nan)
    n = int(round(window / ((t[-1] - t[0]) / (t.size - 1))))  # samples per window (uniform log)
    half = n // 2
    if n < 1 or t.size < 2 * n + 1:
        return np.full(x.shape[1], np.nan)
    c = np.concatenate([np.zeros((1, x.shape[1])), np.cumsum(x, axis=0)])
    width = 2 * half + 1
    mean = (c[width:] - c[:-width]) / width  # mean of x[k - half .. k + half], k = half .. N-1-half
    residual = x[half : x.shape[0] - half] - mean
    return np.sqrt(np.mean(np.square(residual), axis=0))


def control_energy(t: Any, tau: Any) -> float:
    """Integral of |tau|^2 dt over [t[0], t[-1]] with tau held between samples (N^2 s)."""
    t = np.asarray(t, dtype=float)
    tau = np.atleast_2d(np.asarray(tau, dtype=float))
    return float(np.sum(np.sum(np.square(tau[:-1]), axis=1) * np.diff(t)))


def status_counts(status: Any) -> Dict[str, int]:
    """Number of samples per non-Ok status name (Ok itself is left out)."""
    codes, counts = np.unique(np.asarray(status).astype(int), return_counts=True)
    return {STATUS_NAMES.get(int(c), f"status_{int(c)}"): int(n) for c, n in zip(codes, counts) if c != 0}


def metric_names(after: float = 20.0, thresholds=(1e-2, 1e-3)) -> list[str]:
    """The keys of :func:`summarize`, in its order (the columns of a sweep table)."""
    names = []
    for name, unit in (("pos", "m"), ("psi", "rad")):
        names += [
            f"rms_{name}_{unit}",
            f"max_{name}_{unit}",
            f"rms_{name}_after{after:g}s_{unit}",
            f"max_{name}_after{after:g}s_{unit}",
        ]
        names += [f"settle_{name}_{thr:g}_s" for thr in thresholds]
    names += [f"peak_tau{i}" for i in (1, 2, 3)] + [f"tv_tau{i}_per_s" for i in (1, 2, 3)] + ["energy_N2s"]
    names += [f"rms_d_err{i}_after{after:g}s" for i in (1, 2, 3)]
    names += [f"n_{name}" for code, name in STATUS_NAMES.items() if code != 0]
    return names


def scores(result: Any, *, after: float = 20.0, thresholds=(1e-2, 1e-3)) -> Dict[str, Any]:
    """The C++ RunMetrics dict of one logged run (``t, eta, eta_d, tau, d, d_hat, status``):
    the same dict ``run_batch`` returns per run."""
    return _core.score_log(
        result.t,
        result.eta,
        result.eta_d,
        result.tau,
        result.d,
        result.d_hat,
        result.status,
        after=float(after),
        thresholds=[float(x) for x in thresholds],
    )


def summarize(result: Any, *, after: float = 20.0, thresholds=(1e-2, 1e-3)) -> Dict[str, float]:
    """All scores of one run as a flat {name: value} dict (names carry the unit), computed by
    the C++ RunMetrics over the logged rows. ``result`` needs ``t, eta, eta_d, tau, d, d_hat,
    status``."""
    return from_scores(scores(result, after=after, thresholds=thresholds), after=after, thresholds=thresholds)


def headline(arrays: Dict[str, np.ndarray], after: float) -> Dict[str, float]:
    """The four scores of SimulationResult.metrics and its text summary, from its arrays:
    max position and heading error and the largest per-axis RMS(d - d_hat) over t >= after,
    and peak |tau| over t >= 5 s (past the initial transient, whatever ``after``). The C++
    RunMetrics computes them (the peak over the rows with t >= 5 s)."""
    t = np.asarray(arrays["t"], dtype=float)
    names = ("eta", "eta_d", "tau", "d", "d_hat")

    def scored(rows: np.ndarray, from_t: float) -> Dict[str, Any]:
        run = SimpleNamespace(t=t[rows], status=np.zeros(int(rows.sum()), np.int32))
        for k in names:
            setattr(run, k, np.asarray(arrays[k], dtype=float)[rows])
        return scores(run, after=from_t, thresholds=())

    s = scored(np.ones(t.size, dtype=bool), after)
    late = t >= 5.0
    return {
        "max_position_error": float(s["max_pos_after"]),
        "max_heading_error": float(s["max_psi_after"]),
        "rms_d_error": float(np.max(s["rms_d_err_after"])),
        "peak_abs_tau_after_5s": float(np.max(scored(late, 5.0)["peak_tau"])) if late.any() else math.nan,
    }


def from_scores(scores: Mapping[str, Any], *, after: float = 20.0, thresholds=(1e-2, 1e-3)) -> Dict[str, float]:
    """The :func:`summarize` dict (same keys, same order) from the scores the C++ core
    computed (``run_batch`` while simulating, ``shipbs.simulate_many``; ``score_log`` over
    logged rows). ``after`` and ``thresholds`` must be the ones the scores were computed with.
    """
    settle = {name: tuple(scores[f"settle_{name}"]) for name in ("pos", "psi")}
    if any(len(v) != len(thresholds) for v in settle.values()):
        raise ValueError(f"the scores have {len(settle['pos'])} settling thresholds, thresholds has {len(thresholds)}")
    out: Dict[str, float] = {}
    for name, unit in (("pos", "m"), ("psi", "rad")):
        out[f"rms_{name}_{unit}"] = float(scores[f"rms_{name}"])
        out[f"max_{name}_{unit}"] = float(scores[f"max_{name}"])
        out[f"rms_{name}_after{after:g}s_{unit}"] = float(scores[f"rms_{name}_after"])
        out[f"max_{name}_after{after:g}s_{unit}"] = float(scores[f"max_{name}_after"])
        for thr, value in zip(thresholds, settle[name]):
            out[f"settle_{name}_{thr:g}_s"] = float(value)
    for key, prefix, suffix in (("peak_tau", "peak_tau", ""), ("tv_tau_per_s", "tv_tau", "_per_s")):
        for i, v in enumerate(scores[key]):
            out[f"{prefix}{i + 1}{suffix}"] = float(v)
    out["energy_N2s"] = float(scores["energy"])
    for i, v in enumerate(scores["rms_d_err_after"]):
        out[f"rms_d_err{i + 1}_after{after:g}s"] = float(v)
    rows = scores["status_rows"]
    for code, name in STATUS_NAMES.items():
        if code != 0:
            out[f"n_{name}"] = int(rows.get(code, 0))
    return out
