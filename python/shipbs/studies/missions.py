"""Missions study (SPEC §13, docs/missions.md): the goals measured on the goal route.

run(out_dir, quick) writes figures into out_dir and returns a Markdown section with the tables."""

from __future__ import annotations

import copy
import math
import pathlib

import numpy as np

from .. import _core, markdown, mission
from ..mission.config import from_dict

# The goal mission, as examples/missions/route_current_alos.toml (a test keeps them equal).
GOAL = {
    "mission": {
        "name": "square route in a cross current, ALOS",
        "mode": "path_following",
        "controller": "nonsingular",
        "dt": 0.02,
        "eta0": [0.0, 0.0, 0.0],
    },
    "controller": {"gains": {"s1": 0.05, "s2": 0.05}, "limits": {"magnitude": [8.0, 2.5, 2.0]}},
    "route": {"waypoints": [[0, 0, 0.15], [20, 0, 0.15], [20, 20, 0.15], [0, 20, 0.15], [0, 0, 0.15]]},
    "guidance": {"method": "alos", "lookahead": 1.0, "gamma": 0.075},
    "reference_model": {"omega": [0.25, 0.25, 1.0]},
    "environment": {"current": {"speed": 0.05, "direction_deg": 90}},
    "sensors": {"velocity_through_water": True},
}
CONTROLLERS = ("traditional", "singular", "nonsingular", "paper_literal")
LIMITS = np.array([8.0, 2.5, 2.0])


def goal_config(mode: str = "path_following", method: str = "alos") -> mission.MissionConfig:
    cfg = from_dict(copy.deepcopy(GOAL))
    cfg["mission"]["mode"] = mode
    cfg["guidance"]["method"] = method
    cfg["mission"]["eta0"] = [-0.3, 0.2, 0.1]
    cfg["sensors"]["velocity_through_water"] = mode == "path_following"
    return cfg


def _guidance_comparison(out: pathlib.Path) -> tuple[str, dict]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    results = {m: mission.run(goal_config(method=m)) for m in ("los", "ilos", "alos")}
    V, U, delta = 0.05, 0.15, 1.0
    crab = delta * (V / U) / math.sqrt(1 - (V / U) ** 2)
    rows = markdown.table(
        ("guidance", "steady cross-track, legs 1-4 [m]", "statuses", "max abs(tau) [N, N, N m]"),
        [
            (
                m.upper(),
                ", ".join(f"{x:.2g}" for x in r.metrics["steady_cross_track"]),
                ", ".join(f"{k} {v}" for k, v in r.metrics["status_counts"].items()),
                ", ".join(f"{x:.2f}" for x in r.metrics["tau_abs_max"]),
            )
            for m, r in results.items()
        ],
    )
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    w = results["los"].config.waypoints
    assert w is not None
    axes[0].plot(w[:, 1], w[:, 0], "o--", color="0.6", label="route")
    for m, r in results.items():
        axes[0].plot(r.arrays["eta"][:, 1], r.arrays["eta"][:, 0], lw=1.2, label=m.upper())
        axes[1].plot(r.arrays["t"], r.arrays["cross_track"], lw=1, label=m.upper())
    axes[1].axhline(crab, color="k", lw=0.6, ls=":", label="LOS crab offset (by hand)")
    axes[1].axhline(-crab, color="k", lw=0.6, ls=":")
    axes[0].set_aspect("equal", adjustable="datalim")
    axes[0].set_xlabel("y (east) [m]")
    axes[0].set_ylabel("x (north) [m]")
    axes[0].legend(fontsize=8)
    axes[1].set_xlabel("t [s]")
    axes[1].set_ylabel("cross-track error [m]")
    axes[1].legend(fontsize=8)
    axes[1].set_ylim(-1.2, 1.2)
    axes[1].grid(alpha=0.3)
    fig.suptitle("Square route, 0.15 m/s, 0.05 m/s current to the east (across legs 1 and 3)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "missions_guidance.png", dpi=110)
    plt.close(fig)
    results["alos"].save(out / "goal_alos")
    text = f"LOS crab offset by hand, Delta (V/U) / sqrt(1 - (V/U)^2) = {crab:.4f} m.\n\n" + rows
    return text, results


def _controllers() -> str:
    rows = []
    cases = [("trajectory", c, "auto") for c in CONTROLLERS]
    cases += [("path_following", c, p) for p in ("measured", "virtual_target") for c in CONTROLLERS]
    for mode, c, position in cases:
        cfg = goal_config(mode)
        cfg["guidance"]["position"] = position
        # measured: the singular law fails at every sample (docs/missions.md); 5 s show it
        r = mission.run(cfg, controller=c, duration=5.0 if (c, position) == ("singular", "measured") else None)
        m = r.metrics
        st = ", ".join(f"{k} {v}" for k, v in m["status_counts"].items())
        within = bool(np.all(np.abs(r.arrays["tau"]) <= LIMITS + 1e-12))
        xte = max(m["steady_cross_track"]) if np.all(np.isfinite(m["steady_cross_track"])) else float("nan")
        label = mode if mode == "trajectory" else f"{mode} ({position})"
        rows.append((c, label, st, "yes" if within else "no", f"{xte:.2g}"))
    header = ("controller", "mode", "statuses", "max abs(tau) within [8, 2.5, 2]", "steady cross-track max [m]")
    return markdown.table(header, rows)


def _waves(out: pathlib.Path, quick: bool) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from scipy import signal  # type: ignore[import-untyped]

    Hs, w0, scale, h = 2.5, 0.6, 70.0, 0.02
    header = (
        "spectrum",
        "w0 model [rad/s]",
        "measured peak [rad/s]",
        "S_max [m^2 s]",
        "measured peak PSD",
        "H_s model [m]",
        "measured 4 std [m]",
    )
    rows = []
    fig, ax = plt.subplots(figsize=(6, 4))
    for kind in ("pierson_moskowitz", "jonswap"):
        waves = _core.WaveMotionParams(spectrum=kind, significant_height=Hs, peak_frequency=w0, scale=scale)
        ms = _core.wave_model_scale(waves)
        y = _core.WaveMotion(h, waves, rao=[1.0, 0.0, 0.0], seed=11).sample(2**17 if quick else 2**20)[:, 0]
        f, P = signal.welch(y, fs=1 / h, nperseg=2**13)
        om, S = 2 * np.pi * f, P / (2 * np.pi)
        grid = np.linspace(0.5, 15, 400)
        target = _core.wave_spectrum(grid / math.sqrt(scale), waves) / scale**2.5
        ax.plot(om, S, lw=1, label=f"{kind}: lambda-model, measured")
        ax.plot(grid, target, lw=0.8, ls="--", label=f"{kind}: spectrum (scaled)")
        rows.append(
            (
                kind,
                f"{ms['peak_frequency']:.3f}",
                f"{om[np.argmax(S)]:.3f}",
                f"{ms['sigma'] ** 2:.3g}",
                f"{S.max():.3g}",
                f"{ms['significant_height']:.4f}",
                f"{4 * y.std():.4f}",
            )
        )
    ax.set_xlim(0, 15)
    ax.set_xlabel("omega [rad/s] (model scale)")
    ax.set_ylabel("S [m^2 s]")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "missions_waves.png", dpi=110)
    plt.close(fig)
    return markdown.table(header, rows)


def run(out_dir: pathlib.Path, quick: bool = False) -> str:
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    guidance, _ = _guidance_comparison(out)
    return (
        "\n\n".join(
            [
                "## Missions: guidance, reference models and environment (SPEC §13)",
                "### LOS, ILOS and ALOS in a cross current",
                guidance,
                "![guidance](missions_guidance.png) ![mission](goal_alos/mission.png)",
                "### Every controller on the goal route",
                _controllers(),
                "### Wave-induced motion (H_s = 2.5 m, w0 = 0.6 rad/s full scale, 1:70)",
                _waves(out, quick),
                "![waves](missions_waves.png)",
            ]
        )
        + "\n"
    )
