"""SimulationResult.plot(): one figure for a quick look at a run (matplotlib, object API only,
so it works without a display and leaves pyplot's state alone)."""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

from .labels import label
from .metrics import heading_error, position_error

AXIS_COLORS = ("tab:blue", "tab:orange", "tab:green")


def plot_result(r: Any, path: Optional[Any] = None):
    """Path in the plane with the reference; position and heading errors (log y); tau; d and
    d_hat per axis. Returns the Figure; also written to ``path`` (PNG, written whole) if given."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11, 7.5), layout="constrained")
    (a_path, a_err), (a_tau, a_d) = fig.subplots(2, 2)
    t = r.t

    a_path.plot(r.eta_d[:, 1], r.eta_d[:, 0], "k--", lw=1.0, label=r"reference $\eta_d$")
    a_path.plot(r.eta[:, 1], r.eta[:, 0], color="tab:blue", lw=1.2, label=r"vessel $\eta$")
    a_path.plot(r.eta[0, 1], r.eta[0, 0], "o", color="tab:blue", ms=4, label="start")
    a_path.set(xlabel="east $y$ [m]", ylabel="north $x$ [m]", title=f"path ({r.controller})")
    a_path.set_aspect("equal", adjustable="datalim")
    a_path.legend(fontsize=8, loc="best")

    tiny = 1e-12  # keeps exact zeros on a log axis
    a_err.semilogy(t, np.maximum(position_error(r.eta, r.eta_d), tiny), label=r"position $|(x, y) - (x_d, y_d)|$ [m]")
    a_err.semilogy(t, np.maximum(heading_error(r.eta, r.eta_d), tiny), label=r"heading $|\psi - \psi_d|$ [rad]")
    a_err.set(xlabel="$t$ [s]", ylabel="tracking error", title="tracking errors")
    a_err.legend(fontsize=8, loc="best")

    for i, c in enumerate(AXIS_COLORS):
        a_tau.plot(t, r.tau[:, i], color=c, lw=0.8, label=label(f"tau_{i}"))
        a_d.plot(t, r.d[:, i], color=c, lw=2.2, alpha=0.35, label=label(f"d_{i}"))
        a_d.plot(t, r.d_hat[:, i], color=c, lw=0.8, ls="--", label=label(f"d_hat_{i}"))
    a_tau.set(xlabel="$t$ [s]", ylabel=label("tau"), title=r"control input $\tau$")
    a_d.set(xlabel="$t$ [s]", ylabel=label("d"), title=r"disturbance $d$ (wide) and estimate $\hat d$ (dashed)")
    a_tau.legend(fontsize=8, loc="best")
    a_d.legend(fontsize=7, loc="best", ncol=2)
    for ax in (a_path, a_err, a_tau, a_d):
        ax.grid(alpha=0.3)
    if path is not None:
        import io

        from .files import write_bytes

        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=100)
        write_bytes(path, buf.getvalue())
    return fig
