"""The paper's claims (SPEC §9) as functions of the metrics: every verdict in
summary.md is computed here from numbers, never written by hand.

Each claim is checked for s1 = s2 = 1 and s1 = s2 = 10 (SPEC §7). The thresholds
below are our reading of the paper's words; they are printed with the verdicts.
"""

from __future__ import annotations

import math
from typing import Dict, List

import numpy as np

from .runs import NOISE_STD, TRANSIENT_FROM

SUPPORTED, PARTLY, NOT_SUPPORTED = "supported", "partly supported", "not supported"

# A law is nonsingular if its peak |tau| has a limit as h -> 0: over the three finest
# sample periods of the sweep (0.1-0.2 ms) it may change by at most this factor. A
# singular law's peak depends on how close a sample lands to a zero crossing of z1
# (the term |z1|^(gamma-1)), so it keeps changing as h shrinks.
CONVERGED_SPREAD = 1.25
FINEST = 3
ESTIMATE_CLOSE = 1e-2  # RMS(d - d_hat) below 1 % of RMS(d): d_hat has converged to d
NOISE_CLOSE = 0.1  # with noise: RMS(d - d_hat) below 10 % of RMS(d) is "close"
EQUAL = 0.05  # two errors or settling times within 5 % (or 2 ms for times) are a tie
NOISE_BIAS = 1e-2  # with noise: |mean(d - d_hat)| below 1 % of RMS(d) is a "small bias"
# Chattering: the part of tau faster than ~1 Hz (tau minus its 1 s moving average) has an RMS
# above this fraction of tau's RMS on some axis. The reference and disturbance have periods of
# 60-300 s, so a law that only follows them has a fraction near 0.01; chattering gives ~1.
CHATTER_FRACTION = 0.1


def verdict(passed: List[bool]) -> str:
    if all(passed):
        return SUPPORTED
    return PARTLY if any(passed) else NOT_SUPPORTED


def g(x: float) -> str:
    """A number for the tables: 3 significant digits; inf (a time never reached) is "never"."""
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if not math.isfinite(x):
        return "never" if x == math.inf else str(x)
    return f"{x:.3g}"


def _lower(a: float, b: float, tol: float) -> int:
    """-1 if a is clearly below b, 0 if equal within EQUAL (relative) or tol, 1 if above."""
    if a == b or (math.isfinite(a) and math.isfinite(b) and abs(a - b) <= max(EQUAL * max(abs(a), abs(b)), tol)):
        return 0
    return -1 if a < b else 1


def _compare(m, s, other, keys, better, what, tol=0.0):
    ns, ot = m[f"nonsingular_s{s}"], m[other]
    name = "traditional" if other == "traditional" else "singular"
    cmp = [_lower(ns[k], ot[k], tol) for k, _ in keys]
    parts = [f"{label}: {g(ns[k])} vs {g(ot[k])}" for k, label in keys]
    counts = f"{cmp.count(-1)} lower, {cmp.count(0)} equal within {EQUAL:.0%}, {cmp.count(1)} higher"
    return dict(
        claim=f"nonsingular tracks {better} than {name}",
        figure=what,
        checks=[c < 0 for c in cmp],
        evidence=f"nonsingular vs {name} ({counts}): " + "; ".join(parts),
    )


def _accuracy(m, s, other, after, figure) -> Dict:
    a = f"{after:g}"
    keys = [
        (f"rms_pos_after{a}s_m", f"RMS position error after {a} s [m]"),
        (f"max_pos_after{a}s_m", f"max position error after {a} s [m]"),
        (f"rms_psi_after{a}s_rad", f"RMS heading error after {a} s [rad]"),
        (f"max_psi_after{a}s_rad", f"max heading error after {a} s [rad]"),
    ]
    return _compare(m, s, other, keys, "more accurately", figure)


def _speed(m, s, other, figure) -> Dict:
    keys = [
        ("settle_pos_0.01_s", "position error < 1e-2 m from [s]"),
        ("settle_pos_0.001_s", "position error < 1e-3 m from [s]"),
        ("settle_psi_0.01_s", "heading error < 1e-2 rad from [s]"),
        ("settle_psi_0.001_s", "heading error < 1e-3 rad from [s]"),
    ]
    return _compare(m, s, other, keys, "faster", figure, tol=2e-3)  # two samples at 1 ms


def sweep_limit(sweep, controller, s):
    """(rows finest first, spread of peak |tau| over the FINEST finest h, h = 1 ms row)."""
    rows = sorted((r for r in sweep if r["controller"] == controller and r["s"] == float(s)), key=lambda r: r["h_s"])
    peaks = [r["peak_tau_norm_inf"] for r in rows[:FINEST]]
    spread = max(peaks) / min(peaks)
    at_1ms = min(rows, key=lambda r: abs(math.log(r["h_s"] / 1e-3)))
    return rows, spread, at_1ms


def loglog_slope(sweep, controller, s, key) -> float:
    """Least-squares slope of log(key) against log(h): gamma - 1 for a singular term."""
    rows = [r for r in sweep if r["controller"] == controller and r["s"] == float(s)]
    return float(np.polyfit(np.log([r["h_s"] for r in rows]), np.log([r[key] for r in rows]), 1)[0])


def _sweep_text(rows, spread, controller):
    fine = rows[:FINEST]
    nf = sum(r.get("n_non_finite_output", 0) for r in rows)
    hs = ", ".join(g(r["h_s"] * 1e3) for r in fine)
    peaks = ", ".join(g(r["peak_tau_norm_inf"]) for r in fine)
    coarse = rows[-1]
    return (
        f"{controller} peak |tau| at h = {hs} ms: {peaks} (spread x{g(spread)}; a limit as h -> 0 "
        f"if <= x{CONVERGED_SPREAD:g}); at h = {g(coarse['h_s'] * 1e3)} ms {g(coarse['peak_tau_norm_inf'])}; "
        f"{nf} non-finite outputs"
    )


def _spikes(sweep, s) -> Dict:
    rows, spread, one = sweep_limit(sweep, "singular", s)
    _, _, ns_one = sweep_limit(sweep, "nonsingular", s)
    nf = sum(r.get("n_non_finite_output", 0) for r in rows)
    ev = (
        _sweep_text(rows, spread, "singular") + f"; at h = 1 ms its peak is {g(one['peak_tau_norm_inf'])} "
        f"(t = {g(one['t_peak_s'])} s) vs nonsingular {g(ns_one['peak_tau_norm_inf'])} "
        f"(t = {g(ns_one['t_peak_s'])} s)"
    )
    return dict(
        claim="the singular controller's input has spikes (no limit as h -> 0)",
        figure="Fig. 4",
        checks=[spread > CONVERGED_SPREAD or nf > 0],
        evidence=ev,
    )


def _no_spikes(sweep, extra, s) -> Dict:
    rows, spread, _ = sweep_limit(sweep, "nonsingular", s)
    nf = sum(r.get("n_non_finite_output", 0) for r in rows)
    ev = _sweep_text(rows, spread, "nonsingular")
    (ns, ns_t), (sg, sg_t) = extra[f"nonsingular_s{s}"]["transient_peak"], extra[f"singular_s{s}"]["transient_peak"]
    if ns > sg * (1 + EQUAL):
        ev += (
            f"; but its transient is larger than the singular law's: after the start-up kick "
            f"(t >= {TRANSIENT_FROM:g} s, h = 1 ms) peak |tau| {g(ns)} at t = {g(ns_t)} s vs {g(sg)} at "
            f"t = {g(sg_t)} s"
        )
    return dict(
        claim="the nonsingular controller's input has no spikes (a limit as h -> 0)",
        figure="Fig. 5",
        checks=[spread <= CONVERGED_SPREAD and nf == 0],
        evidence=ev,
    )


def chattering_fraction(extra, key) -> np.ndarray:
    """Per axis: RMS of tau's part faster than ~1 Hz over RMS of tau, after `after`."""
    return np.asarray(extra[key]["tau_hf_rms"]) / np.asarray(extra[key]["tau_rms_after"])


def _no_chattering(extra, s, after) -> Dict:
    key = f"nonsingular_s{s}"
    frac = chattering_fraction(extra, key)
    hf = np.asarray(extra[key]["tau_hf_rms"])
    ev = (
        f"after {after:g} s, RMS of tau minus its 1 s moving average per axis {', '.join(g(x) for x in hf)} "
        f"N, N, N m = {', '.join(g(x) for x in frac)} of RMS(tau) (chattering if > {CHATTER_FRACTION:g} on "
        f"an axis; spikes and chattering differ: a law can have a limit as h -> 0 and still chatter)"
    )
    return dict(
        claim="the nonsingular controller's input does not chatter",
        figure="Fig. 5",
        checks=[bool(np.all(frac <= CHATTER_FRACTION))],
        evidence=ev,
    )


def _estimate(m, extra, s, after) -> Dict:
    key = f"nonsingular_s{s}"
    d_rms = np.asarray(extra[key]["d_rms"])
    err = np.array([m[key][f"rms_d_err{i}_after{after:g}s"] for i in (1, 2, 3)])
    rel = err / d_rms
    settle = extra[key]["d_err_settle_1pct"]
    ev = (
        f"RMS(d - d_hat) after {after:g} s per axis {', '.join(g(x) for x in err)} "
        f"= {', '.join(g(x) for x in rel)} of RMS(d) (close if < {ESTIMATE_CLOSE:g}); "
        f"|d - d_hat| stays below 1 % of RMS(d) after {', '.join(g(x) for x in settle)} s"
    )
    return dict(
        claim="d_hat converges to d in finite time",
        figure="Fig. 7",
        checks=[bool(np.all(rel < ESTIMATE_CLOSE))],
        evidence=ev,
    )


def _noise(m, extra, s, after) -> Dict:
    key = f"nonsingular_s{s}_noise"
    d_rms = np.asarray(extra[key]["d_rms"])
    err = np.array([m[key][f"rms_d_err{i}_after{after:g}s"] for i in (1, 2, 3)])
    bias = np.abs(np.asarray(extra[key]["d_err_mean_after"]))
    checks = [bool(np.all(err / d_rms < NOISE_CLOSE)), bool(np.all(bias / d_rms < NOISE_BIAS))]
    ev = (
        f"noise std {NOISE_STD:g} on eta and nu: RMS(d - d_hat) after {after:g} s = "
        f"{', '.join(g(x) for x in err / d_rms)} of RMS(d) (close if < {NOISE_CLOSE:g}); "
        f"|mean(d - d_hat)| = {', '.join(g(x) for x in bias / d_rms)} of RMS(d) "
        f"(small bias if < {NOISE_BIAS:g})"
    )
    return dict(
        claim="with measurement noise d_hat stays close with a small bias", figure="Fig. 9", checks=checks, evidence=ev
    )


def evaluate(metrics: Dict[str, Dict], extra: Dict[str, Dict], sweep: List[Dict], after: float) -> List[Dict]:
    """One row per (claim, s): claim, figure, s, verdict, evidence."""
    rows = []
    for s in (1, 10):
        for c in (
            _accuracy(metrics, s, f"singular_s{s}", after, "Fig. 3"),
            _accuracy(metrics, s, "traditional", after, "Fig. 6, 8"),
            _speed(metrics, s, f"singular_s{s}", "Fig. 3"),
            _speed(metrics, s, "traditional", "Fig. 6, 8"),
            _spikes(sweep, s),
            _no_spikes(sweep, extra, s),
            _no_chattering(extra, s, after),
            _estimate(metrics, extra, s, after),
            _noise(metrics, extra, s, after),
        ):
            c["s"] = s
            c["verdict"] = verdict(c.pop("checks"))
            rows.append(c)
    return rows


def findings(metrics: Dict[str, Dict], extra: Dict[str, Dict], sweep: List[Dict], after: float) -> List[str]:
    """What the paper does not say, in numbers (discretization, s, paper_literal, singularity)."""
    out = []
    for s in (1, 10):
        sl = {c: loglog_slope(sweep, c, s, "peak_beta_dot") for c in ("singular", "nonsingular")}
        sp = {c: sweep_limit(sweep, c, s)[1] for c in ("singular", "nonsingular")}
        out.append(
            f"Singularity, s = {s}: log-log slope of peak |alpha'| against h for the singular law "
            f"{g(sl['singular'])} (the |z1|^(gamma-1) term alone: -0.4), of the filter's peak "
            f"|beta_dot| {g(sl['nonsingular'])}; peak |tau| spread over the {FINEST} finest h "
            f"x{g(sp['singular'])} singular vs x{g(sp['nonsingular'])} nonsingular."
        )
    for h in ("1", "10"):
        imp = "nonsingular_s1" if h == "1" else f"disc_implicit_h{h}ms"
        exp = f"disc_explicit_h{h}ms"
        pi = max(np.asarray(extra[imp]["peak_tau_after5"]))
        pe = max(np.asarray(extra[exp]["peak_tau_after5"]))
        tvi = metrics[imp]["tv_tau1_per_s"]
        tve = metrics[exp]["tv_tau1_per_s"]
        ei = metrics[imp][f"rms_pos_after{after:g}s_m"]
        ee = metrics[exp][f"rms_pos_after{after:g}s_m"]
        out.append(
            f"Discretization, h = {h} ms (nonsingular, s = 1): peak |tau| after 5 s "
            f"{g(pe)} explicit vs {g(pi)} implicit; total variation of tau1 {g(tve)} vs {g(tvi)} N/s; "
            f"RMS position error after {after:g} s {g(ee)} vs {g(ei)} m."
        )
    pairs = [(f"nonsingular_s{s}", f"paper_literal_s{s}", f"s = {s}") for s in (1, 10)]
    pairs += [
        ("nonsingular_s1_noise", "paper_literal_s1_noise", f"s = 1, noise std {NOISE_STD:g}"),
        (
            "nonsingular_s1_all_explicit",
            "paper_literal_s1_all_explicit",
            "s = 1, explicit observer + filter + compensator",
        ),
    ]
    for ns_key, lit_key, what in pairs:
        d = np.max(np.abs(np.asarray(extra[ns_key]["eta"]) - np.asarray(extra[lit_key]["eta"])))
        out.append(
            f"paper_literal (-R' omega1 in (38)), {what}: max |eta_literal - eta_corrected| over the "
            f"run = {g(float(d))}; RMS position error after {after:g} s "
            f"{g(metrics[lit_key][f'rms_pos_after{after:g}s_m'])} vs "
            f"{g(metrics[ns_key][f'rms_pos_after{after:g}s_m'])} m."
        )
    for c in ("singular", "nonsingular"):
        a, b = metrics[f"{c}_s1"], metrics[f"{c}_s10"]
        out.append(
            f"s1 = s2 = 10 vs 1, {c}: total variation of tau1 {g(b['tv_tau1_per_s'])} vs "
            f"{g(a['tv_tau1_per_s'])} N/s; RMS position error after {after:g} s "
            f"{g(b[f'rms_pos_after{after:g}s_m'])} vs {g(a[f'rms_pos_after{after:g}s_m'])} m; "
            f"control energy {g(b['energy_N2s'])} vs {g(a['energy_N2s'])} N²s."
        )
    return out
