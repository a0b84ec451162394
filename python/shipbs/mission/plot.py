"""The mission figure: route and path sailed, cross-track error, tau."""

from __future__ import annotations

from typing import Any

import numpy as np


def mission_figure(result: Any, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    a, cfg = result.arrays, result.config
    w = cfg.waypoints
    fig = plt.figure(figsize=(11, 6.5))
    ax = fig.add_subplot(1, 2, 1)
    if w is not None:
        ax.plot(w[:, 1], w[:, 0], "o--", color="0.6", label="route")
    ax.plot(a["eta_d"][:, 1], a["eta_d"][:, 0], color="C1", lw=1, label="reference")
    ax.plot(a["eta"][:, 1], a["eta"][:, 0], color="C0", lw=1.5, label="path sailed")
    cur = cfg["current"]
    if cur["speed"] > 0:
        c = np.array([np.cos(cur["direction"]), np.sin(cur["direction"])])
        x0, y0 = w[:, :2].mean(axis=0) if w is not None else a["eta"][0, :2]
        ax.annotate(
            "", xy=(y0 + 2 * c[1], x0 + 2 * c[0]), xytext=(y0, x0), arrowprops=dict(arrowstyle="->", color="C2")
        )
        ax.text(y0, x0, f" current {cur['speed']:.3g} m/s", color="C2", fontsize=8)
    ax.set_xlabel("y (east) [m]")
    ax.set_ylabel("x (north) [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=8)
    m = result.metrics
    ax.set_title(
        f"{m['name']}: {m['mode']}, {m['controller']}" + (f", {m['guidance']}" if "guidance" in m else ""), fontsize=9
    )
    t = a["t"]
    ax2 = fig.add_subplot(2, 2, 2)
    if "cross_track" in a:
        ax2.plot(t, a["cross_track"], lw=1)
        ax2.set_ylabel("cross-track error [m]")
    else:
        ax2.plot(t, a["eta"] - a["eta_d"], lw=1)
        ax2.set_ylabel("eta - eta_d")
    ax2.grid(alpha=0.3)
    ax3 = fig.add_subplot(2, 2, 4, sharex=ax2)
    for i, name in enumerate(("tau1 [N]", "tau2 [N]", "tau3 [N m]")):
        ax3.plot(t, a["tau"][:, i], lw=0.8, label=name)
    ax3.set_xlabel("t [s]")
    ax3.legend(fontsize=8)
    ax3.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110, format="png")
    plt.close(fig)
