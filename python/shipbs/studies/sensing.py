"""Position-only sensing study (docs/sensing.md): the issue's goals, measured.

Paper scenario (SPEC §9), nonsingular law, metrics after 20 s. Every run closes the loop
through a sensor and a state estimator except the two baselines the goals are relative to:
the nonsingular law on the noise-free full state, and the traditional law on the full state
with noise sigma = 1e-3. Both estimators are measured on every goal.

run(out_dir, quick) writes the figures and returns the Markdown section.
"""

from __future__ import annotations

import pathlib
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from .. import markdown, metrics
from .._core import VesselModel
from ..paper.figures import _save
from ..scenario import Gains, Scenario
from ..simulation import simulate

AFTER = 20.0
SIGMA = 1e-3
ESTIMATORS = ("ekf", "passive_observer")
LABELS = {"ekf": "EKF", "passive_observer": "passive observer"}
DROPOUT = {"period": 30.0, "start": 30.0, "duration": 0.5}


def robust_scenario() -> Scenario:
    """The paper scenario with the noise-robust preset (docs/noise.md) sized for sigma at 1 kHz."""
    return Scenario(gains=Gains.robust(SIGMA, 1e-3))


def scaled_plant(vessel: VesselModel, factor: float) -> VesselModel:
    """The plant with M and every damping coefficient times factor (the controller and the
    estimator keep the nominal model)."""
    return VesselModel(np.asarray(vessel.M) * factor, np.asarray(vessel.damping) * factor)


def figures_of(r: Any) -> dict[str, Any]:
    """Goal metrics of one run (after AFTER s)."""
    m = r.t >= AFTER
    e = metrics.position_error(r.eta, r.eta_d)
    dtau = metrics.total_variation_rate(r.t[m], r.tau[m])
    return {
        "stable": not r.summary["plant_diverged"] and bool(np.isfinite(e).all()),
        "pos_rms": float(np.sqrt(np.mean(e[m] ** 2))),
        "tau_rms": np.sqrt(np.mean(r.tau[m] ** 2, axis=0)),
        "dtau": float(np.mean(dtau)),
        "nu_rms": np.sqrt(np.mean((r.nu_hat[m] - r.nu[m]) ** 2, axis=0)) if "nu_hat" in r.fields else None,
        "d_rms": np.sqrt(np.mean((r.d_hat[m] - r.d[m]) ** 2, axis=0)),
        "error": e,
    }


def recovery(r: Any, level: float, duration: float) -> tuple[float, float]:
    """(worst RMS position error over [end + 2 s, end + 4 s] of a dropout, over `level`;
    peak error in or just after a dropout)."""
    e = metrics.position_error(r.eta, r.eta_d)
    worst, peak = 0.0, 0.0
    start = DROPOUT["start"]
    while start + DROPOUT["duration"] + 4.0 <= duration:
        end = start + DROPOUT["duration"]
        w = (r.t >= end + 2.0) & (r.t < end + 4.0)
        worst = max(worst, float(np.sqrt(np.mean(e[w] ** 2))) / level)
        near = (r.t >= start) & (r.t < end + 2.0)
        peak = max(peak, float(e[near].max()))
        start += DROPOUT["period"]
    return worst, peak


def _pose(**extra: Any) -> dict[str, Any]:
    return {"pose": {"noise_std": SIGMA, **extra}}


def run_all(duration: float) -> dict[Any, Any]:
    sc = robust_scenario()
    kw: dict[str, Any] = {"duration": duration, "decimation": 1}
    out: dict[Any, Any] = {
        "clean": figures_of(simulate(sc, "nonsingular", **kw)),
        "traditional_noise": figures_of(simulate(sc, "traditional", noise_std=SIGMA, **kw)),
        "full_state_noise": figures_of(simulate(sc, "nonsingular", noise_std=SIGMA, **kw)),
    }
    cases: dict[str, dict[str, Any]] = {
        "pose_1khz": {"sensor": _pose()},
        "pose_50hz": {"sensor": _pose(rate=50.0)},
        "delay_5": {"sensor": _pose(delay=5)},
        "delay_5_50hz": {"sensor": _pose(rate=50.0, delay=5)},
        "dropout": {"sensor": _pose(dropout=DROPOUT)},
        "dropout_50hz": {"sensor": _pose(rate=50.0, dropout=DROPOUT)},
        "plant_plus20": {"sensor": _pose(), "plant": scaled_plant(sc.vessel, 1.2)},
        "plant_minus20": {"sensor": _pose(), "plant": scaled_plant(sc.vessel, 0.8)},
    }
    runs: dict[Any, Any] = {}
    for est in ESTIMATORS:
        for name, case in cases.items():
            r = simulate(sc, "nonsingular", estimator=est, **kw, **case)
            out[(est, name)] = figures_of(r)
            if name in ("pose_50hz", "dropout"):
                runs[(est, name)] = r
        level = out[(est, "pose_1khz")]["pos_rms"]
        out[(est, "recovery")] = recovery(runs[(est, "dropout")], level, duration)
        level50 = out[(est, "pose_50hz")]["pos_rms"]
        out[(est, "recovery_50hz")] = recovery(
            simulate(sc, "nonsingular", estimator=est, **kw, **cases["dropout_50hz"]), level50, duration
        )
    out["runs"] = runs
    return out


def _fmt(x: Any, digits: int = 3) -> str:
    if isinstance(x, (list, tuple, np.ndarray)):
        return " / ".join(_fmt(v, digits) for v in x)
    return f"{x:.{digits}g}"


def goal_rows(res: dict[Any, Any]) -> list[tuple[str, str, str, str]]:
    """(goal, estimator, measured, met?) rows."""
    clean, trad = res["clean"], res["traditional_noise"]
    rows = []

    def ok(b: bool) -> str:
        return "yes" if b else "**no**"

    for est in ESTIMATORS:
        L = LABELS[est]
        g = res[(est, "pose_1khz")]
        ratio = g["tau_rms"] / clean["tau_rms"]
        rows += [
            ("pose 1 kHz: RMS position error <= 2e-3 m", L, f"{g['pos_rms']:.3g} m", ok(g["pos_rms"] <= 2e-3)),
            (
                "pose 1 kHz: tau RMS <= 1.5x noise-free full state, per axis",
                L,
                f"{_fmt(ratio)} x ({_fmt(g['tau_rms'])} vs {_fmt(clean['tau_rms'])})",
                ok(bool(np.all(ratio <= 1.5))),
            ),
            (
                "pose 1 kHz: mean abs(dtau/dt) <= 3x traditional with noise",
                L,
                f"{g['dtau'] / trad['dtau']:.3g} x ({g['dtau']:.4g} vs {trad['dtau']:.4g} N/s)",
                ok(g["dtau"] <= 3 * trad["dtau"]),
            ),
        ]
        g50 = res[(est, "pose_50hz")]
        rows.append(
            (
                "pose 50 Hz: stable, RMS position error <= 5e-3 m",
                L,
                f"{g50['pos_rms']:.3g} m, {'stable' if g50['stable'] else 'unstable'}",
                ok(g50["stable"] and g50["pos_rms"] <= 5e-3),
            )
        )
        for name, text in (
            ("delay_5", "5-sample pose delay (1 kHz): stable"),
            ("delay_5_50hz", "5-sample pose delay at 50 Hz: stable"),
        ):
            d = res[(est, name)]
            rows.append((text, L, f"{d['pos_rms']:.3g} m RMS", ok(d["stable"])))
        for name, rec, text in (
            ("dropout", "recovery", "0.5 s dropouts every 30 s (1 kHz): back within 2x 2 s after"),
            ("dropout_50hz", "recovery_50hz", "0.5 s dropouts every 30 s (50 Hz): back within 2x 2 s after"),
        ):
            worst, peak = res[(est, rec)]
            d = res[(est, name)]
            rows.append(
                (text, L, f"{worst:.3g} x the no-fault RMS (peak {peak:.3g} m)", ok(d["stable"] and worst <= 2.0))
            )
        for name, text in (
            ("plant_plus20", "+20 % on M and D: stable, within 2x nominal"),
            ("plant_minus20", "-20 % on M and D: stable, within 2x nominal"),
        ):
            d = res[(est, name)]
            pr = d["pos_rms"] / g["pos_rms"]
            tr = float(np.max(d["tau_rms"] / g["tau_rms"]))
            vr = d["dtau"] / g["dtau"]
            rows.append(
                (
                    text,
                    L,
                    f"position {pr:.3g} x, tau RMS {tr:.3g} x, dtau/dt {vr:.3g} x",
                    ok(d["stable"] and max(pr, tr, vr) <= 2.0),
                )
            )
    return rows


def detail_rows(res: dict[Any, Any]) -> list[tuple[str, ...]]:
    rows: list[tuple[str, ...]] = []
    for name in ("clean", "full_state_noise", "traditional_noise"):
        g = res[name]
        rows.append(
            (
                name.replace("_", " "),
                "-",
                f"{g['pos_rms']:.3g}",
                _fmt(g["tau_rms"]),
                f"{g['dtau']:.4g}",
                "-",
                _fmt(g["d_rms"]),
            )
        )
    for est in ESTIMATORS:
        for name in (
            "pose_1khz",
            "pose_50hz",
            "delay_5",
            "delay_5_50hz",
            "dropout",
            "dropout_50hz",
            "plant_plus20",
            "plant_minus20",
        ):
            g = res[(est, name)]
            rows.append(
                (
                    name.replace("_", " "),
                    LABELS[est],
                    f"{g['pos_rms']:.3g}",
                    _fmt(g["tau_rms"]),
                    f"{g['dtau']:.4g}",
                    _fmt(g["nu_rms"]),
                    _fmt(g["d_rms"]),
                )
            )
    return rows


def plot_estimates(res: dict[Any, Any], path: pathlib.Path, window: tuple[float, float]) -> None:
    fig = Figure(figsize=(9, 6))
    fig.subplots_adjust(left=0.09, right=0.98, bottom=0.08, top=0.93, hspace=0.3, wspace=0.25)
    axes = fig.subplots(3, 2)
    for col, est in enumerate(ESTIMATORS):
        r = res["runs"][(est, "pose_50hz")]
        m = (r.t >= window[0]) & (r.t <= window[0] + 4.0)  # velocities: 4 s, to see the samples
        for row, (i, name, unit) in enumerate(((1, "sway v", "m/s"), (2, "yaw r", "rad/s"))):
            ax = axes[row, col]
            ax.plot(r.t[m], r.nu[m, i], lw=1.2, color="k", label="true")
            ax.plot(r.t[m], r.nu_hat[m, i], lw=0.8, color="C1", label="estimate")
            ax.set_ylabel(f"{name} [{unit}]")
            if row == 0:
                ax.set_title(f"{LABELS[est]}, pose at 50 Hz, sigma = 1e-3")
                ax.legend(loc="upper right", fontsize=8)
        ax = axes[2, col]
        m = (r.t >= window[0]) & (r.t <= window[1])
        ax.plot(r.t[m], r.d[m, 1], lw=1.2, color="k", label="d2 true")
        ax.plot(r.t[m], r.d_est[m, 1], lw=0.8, color="C2", label="estimator's d_est")
        ax.plot(r.t[m], r.d_hat[m, 1], lw=0.8, color="C1", label="FTDO d_hat on nu_hat")
        ax.set_ylabel("sway d [N]")
        ax.set_xlabel("t [s]")
        ax.legend(loc="upper right", fontsize=7)
    _save(fig, str(path))


def plot_dropout(res: dict[Any, Any], path: pathlib.Path) -> None:
    fig = Figure(figsize=(9, 3.2))
    fig.subplots_adjust(left=0.09, right=0.98, bottom=0.15, top=0.88)
    ax = fig.subplots()
    start = DROPOUT["start"]
    for est, color in zip(ESTIMATORS, ("C0", "C3")):
        r = res["runs"][(est, "dropout")]
        e = metrics.position_error(r.eta, r.eta_d)
        m = (r.t >= start - 2.0) & (r.t <= start + 6.0)
        ax.semilogy(r.t[m], e[m], lw=0.8, color=color, label=LABELS[est])
        ax.axhline(2 * res[(est, "pose_1khz")]["pos_rms"], color=color, ls=":", lw=0.8)
    ax.axvspan(start, start + DROPOUT["duration"], color="0.85", label="dropout")
    ax.axvline(start + DROPOUT["duration"] + 2.0, color="0.5", ls="--", lw=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("position error [m]")
    ax.set_title("0.5 s pose dropout, pose at 1 kHz (dotted: 2x no-fault RMS; dashed: 2 s after)")
    ax.legend(fontsize=8)
    _save(fig, str(path))


def run(out_dir: pathlib.Path, quick: bool = False) -> str:
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    duration = 40.0 if quick else 300.0
    res = run_all(duration)
    plot_estimates(res, out_dir / "sensing_estimates.png", (20.0, 40.0) if quick else (100.0, 160.0))
    plot_dropout(res, out_dir / "sensing_dropout.png")
    goals = markdown.table(("goal", "estimator", "measured", "met"), goal_rows(res))
    details = markdown.table(
        (
            "run",
            "estimator",
            "pos RMS [m]",
            "tau RMS [N, N, N·m]",
            "mean abs(dtau/dt) [N/s]",
            "nu_hat RMS error",
            "d_hat RMS error (FTDO)",
        ),
        detail_rows(res),
    )
    return f"""## Position-only sensing

Paper scenario, nonsingular law, {duration:g} s, metrics after {AFTER:g} s; pose noise sigma =
{SIGMA:g} m / rad. Controller gains: the noise-robust preset, Gains.robust({SIGMA:g}, 1e-3)
(docs/noise.md), for every run including the baselines.
Dropouts: {DROPOUT["duration"]:g} s every {DROPOUT["period"]:g} s from t = {DROPOUT["start"]:g} s.

{goals}

All runs:

{details}

![estimates](sensing_estimates.png)

![dropout](sensing_dropout.png)
"""


def main(argv: list[str] | None = None) -> None:
    import sys

    args = sys.argv[1:] if argv is None else argv
    out = pathlib.Path(args[0]) if args else pathlib.Path("docs/figures")
    print(run(out, quick="--quick" in args))


if __name__ == "__main__":
    main()
