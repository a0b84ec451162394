"""Beyond the paper: actuator saturation without windup (docs/actuators.md, SPEC §12).

The nonsingular law under CyberShip II's tau limits, clip-only (ActuatorLimits) against
saturation-aware (limited command filter + the deficit tau - tau_demand in the
compensator, Farrell et al. 2009): feasible limits [8, 6, 6] and infeasible [8, 3, 2]
with the one-tenth disturbance; recovery after a disturbance pulse beyond the actuators
in the lab preset; and the lab preset driven through the actuator model and allocation.
``run(out_dir, quick)`` writes PNGs and returns a Markdown section with the goal table.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from .. import _core, markdown
from ..actuators import LAB_DISTURBANCE_SCALE, LAB_LIMITS, lab_gains, lab_scenario
from ..scenario import Gains, Scenario
from ..simulation import simulate

AFTER = 20.0  # s: goals measured after the finite-time transient
FEASIBLE = [8.0, 6.0, 6.0]
INFEASIBLE = [8.0, 3.0, 2.0]
LOGGED = ["eta", "eta_d", "tau", "tau_demand", "z1", "tau_applied", "xi2"]
PULSE = (100.0, 120.0, np.array([0.0, 3.0, 2.0]))  # start, end [s], extra body force [N, N, N m]
SMALL_PULSE = np.array([0.0, 1.5, 1.0])  # the same window, a pulse just beyond the actuators


def _position_error(r: Any) -> np.ndarray:
    return np.hypot(r.z1[:, 0], r.z1[:, 1])


def _run(
    scenario: Scenario,
    limits: list[float] | dict[str, Any] | None,
    aware: bool,
    duration: float,
    controller: str = "nonsingular",
    actuators: bool = False,
) -> Any:
    """limits: the magnitudes (a list), a limits dict (the lab preset's, with its command
    filter) or None."""
    return simulate(
        scenario,
        controller,
        duration=duration,
        decimation=10,
        fields=LOGGED,
        limits=None if limits is None else (dict(limits) if isinstance(limits, dict) else {"magnitude": limits}),
        saturation_aware=aware,
        actuators=actuators,
    )


def _row(label: str, r: Any, limits: list[float] | None) -> dict[str, Any]:
    after = r.t >= AFTER
    pos = _position_error(r)
    lim = np.asarray(limits if limits is not None else [np.inf] * 3)
    return {
        "run": label,
        "max abs(z1) after 20 s [m]": float(np.abs(r.z1[after]).max()),
        "RMS position error after 20 s [m]": float(np.sqrt(np.mean(pos[after] ** 2))),
        "max position error after 20 s [m]": float(pos[after].max()),
        "max abs(τ_demand) / limit": float((np.abs(r.tau_demand) / lim).max()) if limits else float("nan"),
        "saturated samples [%]": 100.0 * float(np.mean(r.status == int(_core.Status.Saturated))),
    }


def pulse_disturbance(pulse: tuple[float, float, np.ndarray] = PULSE, scale: float = LAB_DISTURBANCE_SCALE):
    """(50) x scale plus the pulse's body force between its start and end (vectorised)."""
    base = _core.PaperDisturbance(scale)
    t0, t1, extra = pulse

    def d(t):
        t = np.asarray(t, dtype=float)
        values = np.array([base.at(float(x)) for x in np.atleast_1d(t)])
        on = ((np.atleast_1d(t) >= t0) & (np.atleast_1d(t) < t1))[:, None]
        out = values + on * extra
        return out[0] if t.ndim == 0 else out

    return d


def recovery_time(r: Any, t_feasible: float, threshold: float = 0.01) -> float:
    """Seconds from t_feasible until the position error is below threshold for good (inf if never)."""
    pos = _position_error(r)
    late = r.t >= t_feasible
    above = np.nonzero(late & (pos >= threshold))[0]
    if len(above) == 0:
        return 0.0
    last = above[-1]
    return float(r.t[last + 1] - t_feasible) if last + 1 < len(r.t) else float("inf")


def _fmt(v: Any) -> str:
    if isinstance(v, str):
        return v
    if not np.isfinite(v):
        return "—" if np.isnan(v) else "∞"
    return f"{v:.3g}" if abs(v) >= 1e-3 or v == 0 else f"{v:.2e}"


def _table(rows: list[dict[str, Any]]) -> str:
    keys = list(rows[0])
    return markdown.table(keys, [[_fmt(r[k]) for k in keys] for r in rows])


def _figure_infeasible(runs: dict[str, Any], limits: list[float], path: Path) -> None:
    fig = Figure(figsize=(9, 7.5))
    axes = fig.subplots(4, 1, sharex=True)
    for label, r in runs.items():
        axes[0].semilogy(r.t, np.maximum(_position_error(r), 1e-9), label=label, lw=0.8)
        for i, ax in enumerate(axes[1:]):
            ax.plot(r.t, r.tau_demand[:, i], lw=0.6, label=f"{label}: τ_demand")
    for i, (ax, name) in enumerate(zip(axes[1:], ("surge [N]", "sway [N]", "yaw [N m]"))):
        ax.axhline(limits[i], color="k", ls="--", lw=0.6)
        ax.axhline(-limits[i], color="k", ls="--", lw=0.6)
        ax.set_ylim(-4 * limits[i], 4 * limits[i])
        ax.set_ylabel(name)
    axes[0].set_ylabel("position error [m]")
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(
        f"Limits {limits}, (50)/10: clip-only vs saturation-aware (τ_demand clipped to ±4× limit in view)", fontsize=9
    )
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def _figure_recovery(runs: dict[str, Any], path: Path, pulse: tuple[float, float, np.ndarray]) -> None:
    fig = Figure(figsize=(9, 4))
    ax = fig.subplots()
    for label, r in runs.items():
        ax.semilogy(r.t, np.maximum(_position_error(r), 1e-9), label=label, lw=0.8)
    ax.axvspan(pulse[0], pulse[1], color="0.9", label="pulse beyond the actuators")
    ax.axhline(0.01, color="k", ls=":", lw=0.6)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("position error [m]")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def run(out_dir: Path, quick: bool = False) -> str:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    duration = 60.0 if quick else 300.0
    tenth = Scenario(disturbance="paper_tenth")
    rows: list[dict[str, Any]] = []
    free = _run(tenth, None, False, duration)
    rows.append(_row("no limits", free, None))
    infeasible: dict[str, Any] = {}
    for limits in (FEASIBLE, INFEASIBLE):
        for aware in (False, True):
            label = f"{limits} {'saturation-aware' if aware else 'clip-only'}"
            r = _run(tenth, limits, aware, duration)
            rows.append(_row(label, r, limits))
            if limits is INFEASIBLE:
                infeasible["saturation-aware" if aware else "clip-only"] = r
    for limits in (FEASIBLE, INFEASIBLE):
        rows.append(
            _row(f"{limits} traditional clip-only", _run(tenth, limits, False, duration, "traditional"), limits)
        )
    feasible_aware = _run(tenth, FEASIBLE, True, duration)
    same = float(np.abs(feasible_aware.z1 - free.z1)[free.t >= AFTER].max())

    # Recovery: the lab preset (through the actuators) with a pulse beyond them.
    pulse_duration = min(duration, 160.0) if not quick else 60.0
    window = (PULSE[0], PULSE[1]) if not quick else (20.0, 35.0)
    recovery: dict[str, Any] = {}
    rec_rows = []
    for extra in (SMALL_PULSE, PULSE[2]):
        pulse = (window[0], window[1], extra)
        sc = lab_scenario(disturbance=pulse_disturbance(pulse))
        for aware in (False, True):
            label = "saturation-aware" if aware else "clip-only"
            r = _run(sc, sc.limits, aware, pulse_duration, actuators=True)
            if extra is PULSE[2]:
                recovery[label] = r
            during = (r.t >= pulse[0]) & (r.t < pulse[1])
            rec_rows.append(
                {
                    "run": f"pulse {extra.tolist()}, {label}",
                    "max position error in the pulse [m]": float(_position_error(r)[during].max()),
                    "max position error after it [m]": float(_position_error(r)[r.t >= pulse[1]].max()),
                    "max abs(τ_demand) / limit": float((np.abs(r.tau_demand) / LAB_LIMITS["magnitude"]).max()),
                    "back below 1 cm after the pulse [s]": recovery_time(r, pulse[1]),
                }
            )
    _figure_recovery(recovery, out_dir / "actuators_recovery.png", (window[0], window[1], PULSE[2]))

    # The lab preset: through the actuator model and allocation (the preset), with the tau
    # box only, and with the paper's gains through the actuators.
    lab_rows = []
    for label, sc in (
        ("lab preset (through the actuators)", lab_scenario()),
        ("lab preset, τ box only", lab_scenario(actuators=False)),
        ("lab preset with the paper's gains", lab_scenario(gains=Gains())),
    ):
        r = _run(sc, sc.limits, True, duration, actuators=sc.actuators)
        row = _row(label, r, LAB_LIMITS["magnitude"])
        row["below 1 cm from [s]"] = recovery_time(r, 0.0)
        row["max abs(τ_applied − τ) after 20 s"] = float(np.abs(r.tau_applied - r.tau)[r.t >= AFTER].max())
        lab_rows.append(row)

    noise_rows = noise_table(300.0 if not quick else 50.0)

    _figure_infeasible(infeasible, INFEASIBLE, out_dir / "actuators_infeasible.png")
    return "\n".join(
        [
            "## Actuator saturation without windup",
            "",
            (
                f"Nonsingular law (paper gains), {duration:g} s, dt = 1 ms, one-tenth disturbance unless named. "
                "Clip-only: today's ActuatorLimits; saturation-aware: limited command filter and the deficit "
                "τ − τ_demand in (S-4') (SPEC §12; docs/actuators.md)."
            ),
            "",
            _table(rows),
            "",
            f"Feasible limits, saturation-aware against no limits: max abs(Δz1) after 20 s = {same:.2e} m.",
            "",
            "![infeasible limits](actuators_infeasible.png)",
            "",
            (
                "Recovery: the lab preset (through CS2's actuators, (50)/50, lab gains) with an extra body force "
                f"from {window[0]:g} s to {window[1]:g} s beyond the sway and yaw authority."
            ),
            "",
            _table(rec_rows),
            "",
            "![recovery](actuators_recovery.png)",
            "",
            "The lab preset (shipbs.lab_scenario(): (50)/50, lab gains, saturation-aware, driven through "
            "CyberShip II's actuators), with the τ box only, and with the paper's gains:",
            "",
            _table(lab_rows),
            "",
            (
                "Measurement noise through the actuators (seed 1, errors of the plant against the reference, "
                f"after {NOISE_AFTER:g} s; τ noise: RMS of τ minus its 1 s moving average after 20 s):"
            ),
            "",
            _table(noise_rows),
            "",
        ]
    )


NOISE_AFTER = 40.0  # s: the noise goals are measured after the lab transient
NOISE_LEVELS = (1e-4, 1e-3)


def noise_cases() -> list[tuple[str, Scenario]]:
    """The lab preset against the earlier one (the paper's observer and filter, no command
    filter) and the preset without its command filter (S-10)."""
    magnitude = {"magnitude": list(LAB_LIMITS["magnitude"])}
    return [
        ("lab preset", lab_scenario()),
        ("lab preset without the command filter", lab_scenario(limits=magnitude)),
        ("earlier lab preset", lab_scenario(gains=lab_gains(_core.cybership2(), noise_std=None), limits=magnitude)),
        (
            "earlier lab preset, τ box only",
            lab_scenario(gains=lab_gains(_core.cybership2(), noise_std=None), limits=magnitude, actuators=False),
        ),
    ]


def _tau_noise(r: Any) -> np.ndarray:
    """RMS of tau minus its 1 s moving average after 20 s, per axis."""
    k = max(1, int(round(1.0 / (r.t[1] - r.t[0]))))
    kernel = np.ones(k) / k
    smooth = np.column_stack([np.convolve(r.tau[:, i], kernel, mode="same") for i in range(3)])
    keep = np.nonzero(r.t >= AFTER)[0][k:-k]
    return np.sqrt(np.mean((r.tau - smooth)[keep] ** 2, axis=0))


def noise_table(duration: float, seed: int = 1) -> list[dict[str, Any]]:
    rows = []
    for sigma in NOISE_LEVELS:
        for label, sc in noise_cases():
            r = simulate(
                sc, duration=duration, noise_std=sigma, seed=seed, fields=["eta", "eta_d", "tau", "tau_demand"]
            )
            e = r.eta - r.eta_d
            late = r.t >= NOISE_AFTER
            pos = np.hypot(e[late, 0], e[late, 1])
            heading = np.abs((e[late, 2] + np.pi) % (2 * np.pi) - np.pi)
            rows.append(
                {
                    "run": f"σ = {sigma:g}, {label}",
                    f"max position error after {NOISE_AFTER:g} s [m]": float(pos.max()),
                    f"RMS position error after {NOISE_AFTER:g} s [m]": float(np.sqrt(np.mean(pos**2))),
                    f"max heading error after {NOISE_AFTER:g} s [rad]": float(heading.max()),
                    "τ noise RMS [N, N, N m]": " / ".join(f"{v:.2g}" for v in _tau_noise(r)),
                    "max abs(τ_demand) / limit": float((np.abs(r.tau_demand) / LAB_LIMITS["magnitude"]).max()),
                }
            )
    return rows
