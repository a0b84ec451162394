"""The runs of the paper reproduction and their reduction to small traces.

A 300 s run at h = 1 ms logs 300 001 rows of 17 (N, 3) arrays (~120 MB), so each
run is scored (shipbs.metrics) on the full-rate log and then kept only as a
min/max envelope for plotting plus a full-rate head (the first seconds, where the
spikes are). simulate() releases the GIL, so runs go to a thread pool.
"""

from __future__ import annotations

import dataclasses
import functools
import sys
import threading
import time
from collections.abc import Mapping
from concurrent.futures import Executor, Future
from typing import Any, Callable, Dict, List, Optional, Sequence

import numpy as np

from .. import metrics

# Explicit = forward Euler of the observer (S-1) and the command filter (S-2); the
# compensator (S-3, S-4) stays implicit so that the study isolates those two.
EXPLICIT = {"observer": "explicit", "filter": "explicit", "compensator": "implicit"}
# all_explicit adds the compensator (S-3, S-4): what a naive port of the paper runs.
DISCRETIZATIONS = {"implicit": "implicit", "explicit": EXPLICIT, "all_explicit": "explicit"}
NOISE_STD = 1e-3  # std on every measured component of eta and nu (m, rad, m/s, rad/s)
# Sample periods of the singularity sweep: 10 ms to 0.1 ms, 6 per decade.
SWEEP_DTS = tuple(float(h) for h in np.logspace(-2, -4, 13))
HEAD_SECONDS = 5.0  # full-rate part of the log kept for zoomed plots
ENVELOPE_POINTS = 1200  # points per plotted line
CHATTER_WINDOW = 1.0  # s: tau minus its 1 s moving average is its high-frequency part
TRANSIENT_FROM = 0.5  # s: the first samples' start-up kick is over (tau is then below 100 N)


@dataclasses.dataclass(frozen=True)
class RunSpec:
    key: str  # unique, used in file and table rows
    controller: str  # "traditional" | "singular" | "nonsingular" | "paper_literal"
    s: float  # s1 = s2 (SPEC §7: not given in the paper)
    discretization: str = "implicit"  # a key of DISCRETIZATIONS
    dt: float = 1e-3
    noise: float = 0.0
    duration: float = 300.0
    sweep: bool = False  # only peak |tau| is kept
    keep_eta: bool = False  # keep the full-rate eta (paper_literal comparison)

    @property
    def label(self) -> str:
        parts = [self.controller]
        if self.controller != "traditional":
            parts.append(f"s={self.s:g}")
        parts.append(self.discretization)
        parts.append(f"h={self.dt * 1e3:g}ms")
        if self.noise:
            parts.append(f"noise={self.noise:g}")
        return ", ".join(parts)


@dataclasses.dataclass
class Trace:
    spec: RunSpec
    metrics: Dict[str, float]
    env: Dict[str, tuple]  # name -> (t (K, 3), x (K, 3)) envelope
    head: Dict[str, np.ndarray]  # name -> full-rate rows with t <= HEAD_SECONDS ("t" included)
    extra: Dict[str, Any]
    seconds: float  # wall time of the simulate call


def build_specs(duration: float, sweep_duration: float) -> List[RunSpec]:
    """Every run the reproduction needs, largest first."""
    specs = [RunSpec("traditional", "traditional", 1.0, duration=duration)]
    for s in (1.0, 10.0):
        tag = f"s{s:g}"
        specs += [
            RunSpec(f"singular_{tag}", "singular", s, duration=duration),
            RunSpec(f"nonsingular_{tag}", "nonsingular", s, duration=duration, keep_eta=True),
            RunSpec(f"paper_literal_{tag}", "paper_literal", s, duration=duration, keep_eta=True),
            RunSpec(
                f"nonsingular_{tag}_noise", "nonsingular", s, noise=NOISE_STD, duration=duration, keep_eta=(s == 1.0)
            ),
        ]
    # paper_literal differs from the corrected law only through xi1. The implicit
    # compensator soft-thresholds xi1 by h rho1, so xi1 stays exactly 0 while
    # |beta - alpha| < rho1; only an explicit compensator lets it move.
    for c in ("nonsingular", "paper_literal"):
        specs.append(RunSpec(f"{c}_s1_all_explicit", c, 1.0, "all_explicit", duration=duration, keep_eta=True))
    specs.append(
        RunSpec("paper_literal_s1_noise", "paper_literal", 1.0, noise=NOISE_STD, duration=duration, keep_eta=True)
    )
    # Discretization study (nonsingular, default s = 1); implicit, 1 ms, no noise is above.
    for dt in (1e-3, 1e-2):
        for disc in ("implicit", "explicit"):
            for noise in (0.0, NOISE_STD):
                if dt == 1e-3 and disc == "implicit":
                    continue
                key = f"disc_{disc}_h{dt * 1e3:g}ms" + ("_noise" if noise else "")
                specs.append(RunSpec(key, "nonsingular", 1.0, disc, dt, noise, duration))
    sweep_t = min(sweep_duration, duration)
    for s in (1.0, 10.0):
        for controller in ("singular", "nonsingular"):
            for dt in SWEEP_DTS:
                key = f"sweep_{controller}_s{s:g}_h{dt * 1e3:.3g}ms"
                specs.append(RunSpec(key, controller, s, dt=dt, duration=sweep_t, sweep=True))
    return sorted(specs, key=lambda r: -r.duration / r.dt)


def envelope(t: np.ndarray, x: np.ndarray, points: int = ENVELOPE_POINTS):
    """Per column, the min and max of each of points/2 bins in time order, so that
    a plotted line keeps every spike. Returns (t (K, 3), x (K, 3))."""
    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    n, m = x.shape
    b = max(1, n // max(1, points // 2))
    if b == 1:
        return np.repeat(t[:, None], m, axis=1), x
    nb = n // b
    xb = x[: nb * b].reshape(nb, b, m)
    # A bin with a NaN yields that NaN (a gap in the plot), which is what a diverged run shows.
    imin, imax = np.argmin(xb, axis=1), np.argmax(xb, axis=1)
    idx = np.stack([np.minimum(imin, imax), np.maximum(imin, imax)], axis=1)  # (nb, 2, m)
    idx = (idx + (np.arange(nb) * b)[:, None, None]).reshape(2 * nb, m)
    tail = np.repeat(np.arange(nb * b, n)[:, None], m, axis=1)
    idx = np.concatenate([idx, tail])
    return t[idx], np.take_along_axis(x, idx, axis=0)


def scenario_for(base, spec: RunSpec):
    gains = base.gains.replace(s1=spec.s, s2=spec.s)
    return base.replace(gains=gains)


def _simulate(simulate: Callable, base, spec: RunSpec):
    return simulate(
        scenario_for(base, spec),
        controller=spec.controller,
        dt=spec.dt,
        discretization=DISCRETIZATIONS[spec.discretization],
        noise_std=spec.noise if spec.noise else None,
        seed=0,
        noise_generator="standard",  # the stream the committed figures were made with
        duration=spec.duration,
    )


def reduce(spec: RunSpec, r, seconds: float, after: float) -> Trace:
    """Score the full-rate result and keep what the figures and summary need."""
    t = np.asarray(r.t, dtype=float)
    tau = np.asarray(r.tau, dtype=float)
    extra: Dict[str, Any] = {}
    if spec.sweep:
        peak = metrics.peak_abs(tau)
        k = int(np.argmax(np.max(np.abs(tau), axis=1)))
        m = {f"peak_tau{i + 1}": float(v) for i, v in enumerate(peak)}
        m["peak_tau_norm_inf"] = float(np.max(peak))
        m["t_peak_s"] = float(t[k])
        # For the singular law beta_dot is the analytic alpha' (the singular term);
        # for the nonsingular law it is the command filter's estimate.
        m["peak_beta_dot"] = float(np.max(np.abs(np.asarray(r.beta_dot, dtype=float))))
        m.update({f"n_{n}": v for n, v in metrics.status_counts(r.status).items()})
        return Trace(spec, m, {}, {}, extra, seconds)
    m = metrics.summarize(r, after=after)
    err = np.abs(metrics.tracking_error(r.eta, r.eta_d))
    d = np.asarray(r.d, dtype=float)
    d_err = d - np.asarray(r.d_hat, dtype=float)
    late = t >= after
    extra["d_rms"] = metrics.rms(d, t, after)  # scale for the estimation claims
    extra["d_err_mean_after"] = np.mean(d_err[late], axis=0) if late.any() else np.full(3, np.nan)
    extra["d_err_settle_1pct"] = [
        metrics.settling_time(t, np.abs(d_err[:, i]), 0.01 * float(extra["d_rms"][i])) for i in range(3)
    ]
    after5 = t >= 5.0
    extra["peak_tau_after5"] = metrics.peak_abs(tau[after5]) if after5.any() else np.full(3, np.nan)
    # Chattering: the part of tau faster than 1 Hz, against tau's RMS (SPEC §9, Fig. 5).
    # A short test run gets a shorter window: at least four fit after `after`.
    window = min(CHATTER_WINDOW, (spec.duration - after) / 4)
    extra["tau_hf_rms"] = metrics.high_frequency_rms(t, tau, window, after)
    extra["tau_rms_after"] = metrics.rms(tau, t, after)
    # The largest transient after the start-up kick of the first samples (the same for every law).
    w = (t >= TRANSIENT_FROM) & (t <= HEAD_SECONDS)
    if w.any():
        k = int(np.argmax(np.max(np.abs(tau[w]), axis=1)))
        extra["transient_peak"] = (float(np.max(np.abs(tau[w][k]))), float(t[w][k]))
    else:
        extra["transient_peak"] = (np.nan, np.nan)
    if spec.keep_eta:
        extra["eta"] = np.asarray(r.eta, dtype=float).copy()
    env = {
        "eta": envelope(t, r.eta),
        "eta_d": envelope(t, r.eta_d),
        "tau": envelope(t, tau),
        "d": envelope(t, d),
        "d_hat": envelope(t, r.d_hat),
        "abs_d_err": envelope(t, np.abs(d_err)),
        "abs_err": envelope(t, err),
        "beta_dot": envelope(t, r.beta_dot),
    }
    h = t <= HEAD_SECONDS
    head = {
        "t": t[h].copy(),
        "tau": tau[h].copy(),
        "beta_dot": np.asarray(r.beta_dot)[h].copy(),
        "abs_err": err[h].copy(),
        "eta": np.asarray(r.eta)[h].copy(),
        "eta_d": np.asarray(r.eta_d)[h].copy(),
    }
    return Trace(spec, m, env, head, extra, seconds)


def run_one(simulate: Callable, base, spec: RunSpec, after: float) -> Trace:
    t0 = time.perf_counter()
    r = _simulate(simulate, base, spec)
    return reduce(spec, r, time.perf_counter() - t0, after)


class Runs(Mapping):
    """Every spec submitted to a thread pool at once; ``runs[key]`` waits for that run, so
    figures can be drawn (in the calling thread) while the others still simulate."""

    def __init__(
        self,
        pool: Executor,
        simulate: Callable,
        base,
        specs: Sequence[RunSpec],
        after: float,
        progress: Optional[Callable[[str], None]] = None,
    ):
        self._futures: Dict[str, Future] = {}
        self._done = 0
        self._lock = threading.Lock()
        for spec in specs:
            f = pool.submit(run_one, simulate, base, spec, after)
            if progress:
                f.add_done_callback(functools.partial(self._report, n=len(specs), progress=progress))
            self._futures[spec.key] = f

    def _report(self, f: Future, n: int, progress: Callable[[str], None]) -> None:
        if f.exception() is not None:
            return
        with self._lock:  # callbacks run in the worker threads
            self._done += 1
            tr = f.result()
            progress(f"[{self._done:2d}/{n}] {tr.spec.key} ({tr.seconds:.2f} s)")

    def __getitem__(self, key: str) -> Trace:
        return self._futures[key].result()

    def __iter__(self):
        return iter(self._futures)

    def __len__(self) -> int:
        return len(self._futures)


def stderr_progress(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)
