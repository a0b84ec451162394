"""Beyond the paper: measurement noise (docs/noise.md, SPEC §11).

For each law and each command-filter option: tau RMS, mean |dtau/dt| and the TRUE tracking
error (plant minus reference, not the logged z1, which holds the noise) against the noise std
sigma on all six measured signals, the noise-free transient, and a Pareto plot of tracking
error against tau activity. Then the goal table of the recommended setting (gains="robust")
on the paper scenario and on the robustness cases (one-tenth disturbance, +-20 % M and D, a
reference of our own). ``run(out_dir, quick)`` writes PNGs and returns a Markdown section.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from .. import _core, markdown
from ..metrics import ssa
from ..scenario import Gains, Scenario, paper_scenario
from ..simulation import simulate

AFTER = 20.0  # s: the goals are measured after the finite-time transient
AXES = ("surge", "sway", "yaw")
LOGGED = ["eta", "eta_d", "tau", "d", "d_hat"]


# (label, controller, gains): the laws with the paper's gains, the recommended preset, and
# the options studied and not kept (docs/noise.md says with numbers why).
def _options() -> list[tuple[str, str, Callable[[Any], Gains]]]:
    paper = Gains()
    return [
        ("traditional", "traditional", lambda s: paper),
        ("singular", "singular", lambda s: paper),
        ("nonsingular (paper gains)", "nonsingular", lambda s: paper),
        ("nonsingular robust", "nonsingular", lambda s: Gains.robust(1e-3)),
    ]


def previous_preset(sigma: float) -> Gains:
    """The preset before the filter zone (S-9): zone 10 sigma, kappa1 = 1.5 sqrt(D), no filter zone."""
    return Gains.robust(sigma).replace(
        adaptive_zone_gain=10.0, adaptive_zone_filter_gain=0.0, kappa1=1.5 * math.sqrt(6.0 / 1.1)
    )


def _rejected() -> list[tuple[str, Gains]]:
    """The options studied and not kept: variants of the preset, then the older options on top
    of the previous preset's FTDO gains."""
    r = Gains.robust(1e-3)
    p = previous_preset(1e-3)
    base = Gains().replace(kappa1=p.kappa1, kappa2=p.kappa2)
    lev = {"l1": 1.5 * 2.0, "l2": 1.1 * 4.0}
    return [
        ("previous preset (zone 10σ, no filter zone)", p),
        ("robust without the filter zone", r.replace(adaptive_zone_filter_gain=0.0)),
        ("robust, FTDO kappa1 = 1.5 sqrt(D)", r.replace(kappa1=p.kappa1)),
        ("robust, zone 10σ", r.replace(adaptive_zone_gain=10.0)),
        ("Levant L=4, z output", base.replace(**lev)),
        ("Levant L=4, w output, no zone", base.replace(**lev, derivative="integral")),
        ("previous preset, scheduled L 3600->1", p.replace(l1=1.5, l2=1.1, schedule_time=5.0)),
        ("fixed zone 3e-3 on omega1, omega2", p.replace(adaptive_zone_gain=0.0, linear_zone1=3e-3, linear_zone2=3e-3)),
        (
            "previous preset with a fixed zone 10 sigma on psi",
            p.replace(adaptive_zone_gain=0.0, linear_zone1=[_first(p.linear_zone1)] * 2 + [1e-2]),
        ),
        ("second order, L=100", base.replace(filter_kind="second_order", lipschitz=100.0)),
        ("filtering, L=10", base.replace(filter_kind="filtering", lipschitz=10.0)),
        ("linear, omega=20", base.replace(filter_kind="linear", omega=20.0)),
        ("linear, omega=50", base.replace(filter_kind="linear", omega=50.0)),
    ]


def _first(v: Any) -> float:
    return float(np.atleast_1d(np.asarray(v, dtype=float))[0])


def metrics(r: Any, after: float = AFTER) -> dict[str, Any]:
    """Per-axis goal metrics of one run after ``after`` s, from the TRUE plant state."""
    m = r.t >= after
    e = r.eta - r.eta_d
    e[:, 2] = ssa(e[:, 2])
    pos = np.hypot(e[:, 0], e[:, 1])
    above = np.nonzero(pos >= 1e-2)[0]
    t_1cm = 0.0 if len(above) == 0 else (float(r.t[above[-1] + 1]) if above[-1] + 1 < len(r.t) else math.inf)
    return {
        "tau_rms": np.sqrt(np.mean(r.tau[m] ** 2, axis=0)),
        "tau_rate": np.mean(np.abs(np.diff(r.tau[m], axis=0)), axis=0) / r.dt,
        "max_error": np.max(np.abs(e[m]), axis=0),
        "planar_rms": float(np.sqrt(np.mean(pos[m] ** 2))),
        "d_error_rms": np.sqrt(np.mean((r.d[m] - r.d_hat[m]) ** 2, axis=0)),
        "t_1cm": t_1cm,
        "peak_tau_after_5": np.max(np.abs(r.tau[r.t >= 5.0]), axis=0),
    }


def _run(
    controller: str,
    gains: Gains,
    sigma: float,
    duration: float,
    scenario: Scenario | None = None,
    plant: _core.VesselModel | None = None,
    fields: Sequence[str] = LOGGED,
) -> Any:
    sc = scenario if scenario is not None else paper_scenario()
    return simulate(
        sc,
        controller,
        gains=gains,
        noise_std=sigma if sigma > 0 else None,
        duration=duration,
        plant=plant,
        fields=list(fields),
    )


def _v(x: Any, fmt: str = "{:.3g}") -> str:
    return " / ".join(fmt.format(v) for v in np.atleast_1d(x))


def other_reference(t: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A figure-eight with a slow heading oscillation: differs from (49) in shape and speed."""
    t = np.asarray(t, dtype=float)
    w = 0.05
    eta = np.stack([3 * np.sin(w * t), 1.5 * np.sin(2 * w * t), 0.3 * np.sin(0.03 * t)])
    eta_dot = np.stack([3 * w * np.cos(w * t), 3 * w * np.cos(2 * w * t), 0.009 * np.cos(0.03 * t)])
    eta_ddot = np.stack([-3 * w * w * np.sin(w * t), -6 * w * w * np.sin(2 * w * t), -0.00027 * np.sin(0.03 * t)])
    return eta, eta_dot, eta_ddot


# ---- figures --------------------------------------------------------------------------


def _sweep_figure(path: Path, sigmas: Sequence[float], table: dict[str, list[dict[str, Any]]]) -> None:
    fig = Figure(figsize=(11, 7.5))
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.07, top=0.93, hspace=0.35, wspace=0.3)
    rows = [("tau_rms", "τ RMS"), ("tau_rate", "mean |dτ/dt|"), ("max_error", "true max |η − η_d|")]
    for i, (key, title) in enumerate(rows):
        for j, axis in enumerate(AXES):
            ax = fig.add_subplot(3, 3, 3 * i + j + 1)
            for label, ms in table.items():
                ax.loglog(sigmas, [m[key][j] for m in ms], marker="o", ms=3, label=label)
            ax.set_title(f"{title}, {axis}", fontsize=9)
            ax.tick_params(labelsize=7)
            if i == 2:
                ax.set_xlabel("σ (all six signals)", fontsize=8)
    fig.axes[0].legend(fontsize=7)
    fig.suptitle(f"measurement noise: paper scenario, h = 1 ms, after {AFTER:g} s", fontsize=10)
    fig.savefig(path, dpi=80)


def _transient_figure(path: Path, runs: dict[str, Any]) -> None:
    fig = Figure(figsize=(10, 6))
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.08, top=0.93, hspace=0.3)
    ax = fig.add_subplot(2, 1, 1)
    for label, r in runs.items():
        e = r.eta - r.eta_d
        ax.semilogy(r.t, np.maximum(np.hypot(e[:, 0], e[:, 1]), 1e-12), label=label, lw=0.8)
    ax.axhline(1e-2, color="k", lw=0.5, ls=":")
    ax.set_ylabel("position error [m]", fontsize=8)
    ax.legend(fontsize=7)
    ax.set_title("noise-free transient", fontsize=10)
    ax2 = fig.add_subplot(2, 1, 2)
    for label, r in runs.items():
        ax2.plot(r.t, r.tau[:, 1], label=label, lw=0.8)
    ax2.set_ylabel("τ2 [N]", fontsize=8)
    ax2.set_xlabel("t [s]", fontsize=8)
    fig.savefig(path, dpi=80)


def _pareto_figure(path: Path, points: dict[str, dict[str, Any]], sigma: float) -> None:
    fig = Figure(figsize=(8, 5.5))
    fig.subplots_adjust(left=0.1, right=0.98, bottom=0.1, top=0.93)
    ax = fig.add_subplot(1, 1, 1)
    for label, m in points.items():
        x, y = float(np.sum(m["tau_rate"])), m["planar_rms"]
        ax.loglog(x, y, "o")
        ax.annotate(label, (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("τ activity: Σ mean |dτ/dt| over the axes [N/s]", fontsize=8)
    ax.set_ylabel("true planar RMS position error [m]", fontsize=8)
    ax.set_title(f"Pareto at σ = {sigma:g}, after {AFTER:g} s (lower left is better)", fontsize=10)
    fig.savefig(path, dpi=80)


# ---- the study ------------------------------------------------------------------------


def run(out_dir: Path, quick: bool = False) -> str:
    """Runs the study, writes noise_*.png into out_dir, returns the Markdown section."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    duration = 25.0 if quick else 300.0
    sigmas = [1e-4, 1e-3] if quick else [1e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2]
    options = _options() if not quick else [o for o in _options() if o[0] in ("traditional", "nonsingular robust")]
    md: list[str] = [
        "## Beyond the paper: measurement noise",
        "",
        (
            f"Paper scenario, h = 1 ms, implicit, {duration:g} s; metrics after {AFTER:g} s, per axis "
            "(surge / sway / yaw); errors are true errors (plant − reference). Mechanism and design: "
            "docs/noise.md."
        ),
        "",
    ]

    # sigma sweep of every law and the preset
    table: dict[str, list[dict[str, Any]]] = {}
    for label, ctrl, gains in options:
        table[label] = [metrics(_run(ctrl, gains(s), s, duration)) for s in sigmas]
    _sweep_figure(out_dir / "noise_sweep.png", sigmas, table)
    md.append(
        markdown.table(
            ("law", "σ", "τ RMS", "mean abs(dτ/dt) [N/s]", "true max abs(η − η_d)", "planar RMS [m]"),
            [
                (label, f"{s:g}", _v(m["tau_rms"]), _v(m["tau_rate"]), _v(m["max_error"]), f"{m['planar_rms']:.3g}")
                for label, ms in table.items()
                for s, m in zip(sigmas, ms)
            ],
        )
    )
    md += ["", "![noise sweep](noise_sweep.png)", ""]

    # noise-free transient
    clean = {
        label: _run(ctrl, gains(0.0), 0.0, min(duration, 30.0), fields=["eta", "eta_d", "tau"])
        for label, ctrl, gains in options
    }
    _transient_figure(out_dir / "noise_transient.png", clean)
    md += ["![noise-free transient](noise_transient.png)", ""]

    # Pareto at sigma = 1e-3 with the rejected options
    s = 1e-3
    points = {label: table[label][sigmas.index(s)] for label in table}
    if not quick:
        for label, g in _rejected():
            points[label] = metrics(_run("nonsingular", g, s, duration))
    _pareto_figure(out_dir / "noise_pareto.png", points, s)
    md.append(
        markdown.table(
            ("option (σ = 1e-3)", "τ RMS", "mean abs(dτ/dt)", "true max error", "planar RMS"),
            [
                (label, _v(m["tau_rms"]), _v(m["tau_rate"]), _v(m["max_error"]), f"{m['planar_rms']:.3g}")
                for label, m in points.items()
            ],
        )
    )
    md += ["", "![Pareto](noise_pareto.png)", ""]

    # goal table of the preset on the robustness cases
    md += goal_table(duration, quick)
    return "\n".join(md) + "\n"


def goal_table(duration: float, quick: bool = False) -> list[str]:
    """The goals of docs/noise.md for gains="robust" at sigma = 1e-3 on each case (and on the
    paper case at 1e-4 and 1e-2), each with the previous preset's row below it."""
    sc = paper_scenario()
    v = sc.vessel
    cases: list[tuple[str, Scenario, _core.VesselModel | None, float]] = [("paper", sc, None, 1e-3)]
    if not quick:
        cases += [
            ("one-tenth disturbance", sc.replace(disturbance="paper_tenth"), None, 1e-3),
            ("plant M, D +20 %", sc, _core.VesselModel(v.M * 1.2, v.damping * 1.2), 1e-3),
            ("plant M, D −20 %", sc, _core.VesselModel(v.M * 0.8, v.damping * 0.8), 1e-3),
            ("other reference", sc.replace(reference=other_reference, eta0=np.array([-0.5, 0.6, 0.5])), None, 1e-3),
            ("paper, σ = 1e-4", sc, None, 1e-4),
            ("paper, σ = 1e-2", sc, None, 1e-2),
        ]
    presets: list[tuple[str, Callable[[float], Gains]]] = [("", Gains.robust)]
    if not quick:
        presets.append((" (previous preset)", previous_preset))
    header = (
        "case",
        "τ RMS / noise-free",
        "mean abs(dτ/dt) / traditional's",
        "max error / singular's",
        "planar RMS [m]",
        "noise-free max error after 20 s",
        "position < 1 cm by [s]",
        "peak abs(τ) after 5 s",
    )
    rows = []
    for name, scen, plant, sigma in cases:
        trad = metrics(_run("traditional", Gains(), sigma, duration, scen, plant))
        sing = metrics(_run("singular", Gains(), sigma, duration, scen, plant))
        for suffix, preset in presets:
            gains = preset(sigma)
            noisy = metrics(_run("nonsingular", gains, sigma, duration, scen, plant))
            clean = metrics(_run("nonsingular", gains, 0.0, duration, scen, plant))
            rows.append(
                (
                    f"{name}{suffix}",
                    _v(noisy["tau_rms"] / clean["tau_rms"], "{:.2f}"),
                    _v(noisy["tau_rate"] / trad["tau_rate"], "{:.2f}"),
                    _v(noisy["max_error"] / sing["max_error"], "{:.2f}"),
                    f"{noisy['planar_rms']:.3g}",
                    _v(clean["max_error"]),
                    f"{clean['t_1cm']:.3g}",
                    _v(clean["peak_tau_after_5"]),
                )
            )
    lines = [
        markdown.table(header, rows),
        "",
        (
            "Goals (at σ = 1e-3): τ RMS ratio ≤ 1.2, dτ/dt ratio ≤ 2, error ratio ≤ 1, planar RMS ≤ 1.5e-3 m, "
            "noise-free max error ≤ 1e-7 m, < 1 cm by 1.8 s, peak ≤ 55 N."
        ),
        "",
    ]
    return lines
