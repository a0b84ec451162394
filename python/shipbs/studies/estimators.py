"""The estimators' wave filter and q_b sizing, measured (docs/sensing.md).

Every comparison runs the estimators offline on the same measurements: the true motion of a
closed loop (paper scenario, robust preset, full state, no noise), pose samples of it with
sigma = 1e-3 noise, and the command tau that loop applied.

    python -m shipbs.studies.estimators [--quick]

prints the Markdown tables of docs/sensing.md ("Wave filtering", "Sizing q_b").
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from .. import _core, markdown
from ..scenario import Gains, Scenario
from ..sensing import sensing_config
from ..simulation import simulate

H = 1e-3
SIGMA = 1e-3
AFTER = 20.0
MODEL = _core.cybership2()
# (50) and (50) / 10: each axis' rate bound, the sum of its sines' amplitude * frequency (SPEC §3).
RATE_BOUND = {"paper": np.array([1.9, 4.9, 1.3]), "paper_tenth": np.array([0.19, 0.49, 0.13])}


def truth_of(disturbance: str, duration: float) -> Any:
    sc = Scenario(gains=Gains.robust(SIGMA, H), disturbance=disturbance)
    return simulate(sc, duration=duration, fields=["eta", "nu", "tau"])


def poses(truth: Any, period: int, extra: np.ndarray | None = None, seed: int = 11) -> list[Any]:
    """Pose samples every `period` control samples: the true pose (+ extra) + noise, heading wrapped."""
    rng = np.random.default_rng(seed)
    ys: list[Any] = [None] * len(truth.t)
    for k in range(0, len(truth.t), period):
        y = truth.eta[k] + (extra[k] if extra is not None else 0.0) + rng.normal(0.0, SIGMA, 3)
        y[2] = (y[2] + math.pi) % (2 * math.pi) - math.pi
        ys[k] = y
    return ys


def estimate(truth: Any, ys: list[Any], spec: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray, set[int]]:
    params = dict(spec)
    cfg = sensing_config({"pose": {}}, {"kind": params.pop("kind"), **params}, H, MODEL)
    est = _core.make_estimator(cfg, MODEL)
    n = len(truth.t)
    tau_prev = np.vstack([np.zeros(3), truth.tau[:-1]])
    eta_hat, nu_hat = np.zeros((n, 3)), np.zeros((n, 3))
    statuses: set[int] = set()
    for k in range(n):
        o = est.step(ys[k], None, tau_prev[k], H)
        eta_hat[k], nu_hat[k] = o["eta_hat"], o["nu_hat"]
        statuses.add(int(o["status"]))
    return eta_hat, nu_hat, statuses


def band_power(x: np.ndarray, w0: float) -> np.ndarray:
    """Power of each column of x in w0 +- 30 % (Welch, Hann windows of 2^14 samples)."""
    from scipy import signal  # type: ignore[import-untyped]

    f, S = signal.welch(x, fs=1.0 / H, nperseg=2**14, axis=0)
    band = (2 * math.pi * f >= 0.7 * w0) & (2 * math.pi * f <= 1.3 * w0)
    return np.trapezoid(S[band], f[band], axis=0)


def wave_table(duration: float) -> str:
    sea = {"spectrum": "jonswap", "significant_height": 2.5, "rao": [1.0, 1.0, 0.3], "seed": 3}
    scale = _core.wave_model_scale(None, **{k: v for k, v in sea.items() if k != "rao"})
    w0 = scale["peak_frequency"]
    std = np.asarray(sea["rao"]) * _core.wave_motion_std(scale["sigma"], scale["lambda"], w0)
    truth = truth_of("paper", duration)
    waves = np.asarray(_core.WaveMotion(H, None, **sea).sample(len(truth.t)))
    m = truth.t >= AFTER
    header = (
        "estimator",
        "pose rate",
        "wave-band power ratio, eta_hat x / y / psi",
        "nu_hat u / v / r",
        "pose error RMS without / with wave states [mm, mm, mrad]",
        "statuses",
    )
    rows = []
    for rate, period in ((50, 20), (10, 100)):
        ys = poses(truth, period, waves)
        for kind, extra in (("ekf", {"wave_std": std}), ("passive_observer", {})):
            eta0, nu0, _ = estimate(truth, ys, {"kind": kind})
            eta1, nu1, st = estimate(truth, ys, {"kind": kind, "wave_filter": True, **extra})
            r_eta = band_power(eta0[m], w0) / band_power(eta1[m], w0)
            r_nu = band_power(nu0[m], w0) / band_power(nu1[m], w0)
            e0 = 1e3 * np.sqrt(np.mean((eta0[m] - truth.eta[m]) ** 2, axis=0))
            e1 = 1e3 * np.sqrt(np.mean((eta1[m] - truth.eta[m]) ** 2, axis=0))
            rows.append(
                (
                    kind,
                    f"{rate} Hz",
                    " / ".join(f"{x:.0f}" for x in r_eta),
                    " / ".join(f"{x:.0f}" for x in r_nu),
                    f"{' / '.join(f'{x:.2f}' for x in e0)} → {' / '.join(f'{x:.2f}' for x in e1)}",
                    str(sorted(st)),
                )
            )
    return markdown.table(header, rows)


def qb_table(duration: float, grid: np.ndarray) -> str:
    header = (
        "disturbance",
        "pose rate",
        "nu_hat RMS, default q_b = 1 [mm/s, mm/s, mrad/s]",
        "sized (S-17)",
        "best of grid (q_b per axis)",
        "sized / best",
    )
    rows = []
    for disturbance in ("paper_tenth", "paper"):
        truth = truth_of(disturbance, duration)
        m = truth.t >= AFTER

        def nu_rms(spec: Mapping[str, Any], ys: list[Any], truth: Any = truth, m: np.ndarray = m) -> np.ndarray:
            return 1e3 * np.sqrt(np.mean((estimate(truth, ys, spec)[1][m] - truth.nu[m]) ** 2, axis=0))

        for rate, period in ((1000, 1), (50, 20), (10, 100)):
            ys = poses(truth, period)
            default = nu_rms({"kind": "ekf"}, ys)
            sized = nu_rms({"kind": "ekf", "disturbance_rate": RATE_BOUND[disturbance]}, ys)
            errs = np.array([nu_rms({"kind": "ekf", "q_b": q}, ys) for q in grid])
            best, best_q = errs.min(axis=0), grid[errs.argmin(axis=0)]

            def fmt(v: np.ndarray) -> str:
                return " / ".join(f"{x:.3f}" for x in v)

            rows.append(
                (
                    disturbance,
                    f"{rate} Hz",
                    fmt(default),
                    fmt(sized),
                    f"{fmt(best)} ({' / '.join(f'{q:.3g}' for q in best_q)})",
                    " / ".join(f"{x:.2f}" for x in sized / best),
                )
            )
    return markdown.table(header, rows)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="60 s runs and a coarse q_b grid")
    a = ap.parse_args(argv)
    duration = 60.0 if a.quick else 300.0
    grid = 10.0 ** np.arange(-4.0, 1.01, 1.0 if a.quick else 0.25)
    print(wave_table(min(duration, 120.0)))
    print()
    print(qb_table(duration, grid))


if __name__ == "__main__":
    main()
