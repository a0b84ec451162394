"""Figures of the paper reproduction (paper Fig. 3-9 and two studies it leaves out).

Every function takes the reduced traces of shipbs.paper.runs (min/max envelopes,
so spikes survive decimation) and writes one small PNG. Only the object-oriented
matplotlib API is used (no pyplot state), rendered by Agg.
"""

from __future__ import annotations

import io
import math
from typing import Any, Dict, Sequence

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter, LogLocator
from PIL import Image  # a dependency of matplotlib

from ..files import write_bytes

COLORS = {
    "reference": "k",
    "traditional": "tab:green",
    "singular": "tab:red",
    "nonsingular": "tab:blue",
    "paper_literal": "tab:orange",
}
AXES = ("surge", "sway", "yaw")
TAU_UNITS = ("N", "N", "N·m")
DPI = 90
NARROW_LOG_SPAN = 3.0  # a log axis spanning less than this factor gets a tick every half step
_MEDIANCUT = getattr(getattr(Image, "Quantize", Image), "MEDIANCUT", 0)  # Pillow < 9.1 has no enum


def _figure(w: float, h: float, **adjust) -> Figure:
    # Fixed margins: constrained layout doubles the drawing time of log-scale ticks.
    fig = Figure(figsize=(w, h))
    fig.subplots_adjust(**{**dict(left=0.09, right=0.98, bottom=0.08, top=0.9, hspace=0.15, wspace=0.25), **adjust})
    return fig


def _tick_label(v: float, _pos=None) -> str:
    """Plain tick labels for log axes: matplotlib's default 10^n labels go through mathtext,
    which is most of the drawing time of these figures."""
    if v == 0:
        return "0"
    e = math.log10(abs(v))
    if abs(e - round(e)) > 1e-9:
        return f"{v:g}"
    e = int(round(e))
    sign = "-" if v < 0 else ""
    return f"{v:g}" if -2 <= e <= 3 else f"{sign}1e{e}"


def _minor_formatter(axis) -> FuncFormatter:
    """Label the 2, 3 and 5 minor ticks only on a log axis spanning under ~1.5 decades,
    where there may be no major tick at all (every minor tick under half a decade)."""

    def label(v: float, _pos=None) -> str:
        lo, hi = axis.get_view_interval()
        if axis.get_scale() != "log" or min(lo, hi) <= 0 or max(lo, hi) / min(lo, hi) > 30 or v <= 0:
            return ""
        m = v / 10 ** math.floor(math.log10(v) + 1e-12)
        if max(lo, hi) / min(lo, hi) <= NARROW_LOG_SPAN:  # every tick of the finer locator below
            return f"{v:g}"
        return f"{v:g}" if abs(m - round(m)) < 1e-6 and round(m) in (2, 3, 5) else ""

    return FuncFormatter(label)


def _plain_log_ticks(fig: Figure) -> None:
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            if axis.get_scale() in ("log", "symlog"):
                axis.set_major_formatter(FuncFormatter(_tick_label))
                lo, hi = axis.get_view_interval()
                if axis.get_scale() == "log" and min(lo, hi) > 0 and max(lo, hi) / min(lo, hi) <= NARROW_LOG_SPAN:
                    # 130-300 holds only the minor ticks 200 and 300: add the halves (150, 250).
                    axis.set_minor_locator(LogLocator(base=10, subs=[1.0 + 0.5 * k for k in range(18)]))
                axis.set_minor_formatter(_minor_formatter(axis))


def _save(fig: Figure, path: str) -> None:
    _plain_log_ticks(fig)
    # A 64-colour palette PNG: a quarter of the size, no visible loss for line plots.
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI)
    buf.seek(0)
    small = io.BytesIO()
    with Image.open(buf) as im:
        im.convert("RGB").quantize(colors=64, method=_MEDIANCUT).save(small, format="png", optimize=True)
    write_bytes(path, small.getvalue())


def _line(ax, env, col, **kw):
    t, x = env
    ax.plot(t[:, col], x[:, col], lw=0.9, **kw)


def trajectory(traces, keys: Sequence[str], path: str, title: str) -> None:
    """Fig. 3 / Fig. 6: the path in the plane with the reference, for s = 1 and s = 10."""
    fig = _figure(10, 4.8, bottom=0.11, top=0.86)
    axes = fig.subplots(1, 2)
    widths = [2.2, 1.0]  # the first law drawn wide underneath, so that overlap stays visible
    for ax, s in zip(axes, ("1", "10")):
        ref = traces[f"nonsingular_s{s}"].env["eta_d"]
        ax.plot(ref[1][:, 1], ref[1][:, 0], "k--", lw=1.0, label="reference (49)", zorder=3)
        for key, lw in zip(keys, widths):
            tr = traces[key.format(s=s)]
            _, eta = tr.env["eta"]
            ax.plot(eta[:, 1], eta[:, 0], color=COLORS[tr.spec.controller], lw=lw, label=tr.spec.controller)
        start = traces[f"nonsingular_s{s}"].env["eta"][1][0]
        ax.plot(start[1], start[0], "ko", ms=4, label=r"start $\eta(0)$")
        ax.set_xlabel("east $y$ [m]")
        ax.set_ylabel("north $x$ [m]")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(f"$s_1 = s_2 = {s}$, 0-{traces[keys[-1].format(s=s)].spec.duration:g} s")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
        _inset_start(ax, traces, keys, widths, s)
    fig.suptitle(title)
    _save(fig, path)


def _inset_start(ax, traces, keys, widths, s) -> None:
    """Zoom on the first seconds (full-rate head of the log), where the laws differ."""
    ins = ax.inset_axes([0.43, 0.3, 0.3, 0.4])
    for key, lw in zip(keys, widths):
        head = traces[key.format(s=s)].head
        ins.plot(head["eta"][:, 1], head["eta"][:, 0], color=COLORS[traces[key.format(s=s)].spec.controller], lw=lw)
    head = traces[f"nonsingular_s{s}"].head
    ins.plot(head["eta_d"][:, 1], head["eta_d"][:, 0], "k--", lw=1.0)
    ins.set_title(f"first {head['t'][-1]:.3g} s", fontsize=7)
    ins.tick_params(labelsize=6)
    ins.set_aspect("equal", adjustable="datalim")


def control_input(traces, controller: str, path: str, title: str) -> None:
    """Fig. 4 / Fig. 5: tau1-tau3, the first seconds at full rate and the whole run."""
    fig = _figure(10, 7)
    axes = fig.subplots(3, 2, sharex="col")
    styles: Dict[str, Dict[str, Any]] = {
        "10": dict(color="tab:red", alpha=0.6),
        "1": dict(color="tab:blue"),
    }  # s = 1 on top
    for s, style in styles.items():
        tr = traces[f"{controller}_s{s}"]
        head = tr.head
        for i in range(3):
            axes[i, 0].plot(head["t"], head["tau"][:, i], lw=0.8, label=f"$s_1 = s_2 = {s}$", **style)
            _line(axes[i, 1], tr.env["tau"], i, label=f"$s_1 = s_2 = {s}$", **style)
    for i in range(3):
        for j in range(2):
            ax = axes[i, j]
            ax.set_yscale("symlog", linthresh=10.0)
            ax.set_ylabel(f"$\\tau_{i + 1}$ ({AXES[i]}) [{TAU_UNITS[i]}]")
            ax.grid(alpha=0.3)
    axes[0, 0].set_title(f"first {head['t'][-1]:.3g} s, every sample (h = 1 ms)")
    axes[0, 1].set_title("whole run (min/max envelope)")
    axes[2, 0].set_xlabel("$t$ [s]")
    axes[2, 1].set_xlabel("$t$ [s]")
    axes[0, 1].legend(fontsize=8, loc="upper right")
    fig.suptitle(title + "  (symlog y: linear within ±10)")
    _save(fig, path)


def position_error(traces, keys: Sequence[tuple[str, Dict[str, Any]]], path: str, title: str) -> None:
    """Fig. 8: |x - x_d|, |y - y_d|, |psi - psi_d| on a log scale."""
    fig = _figure(9, 7)
    axes = fig.subplots(3, 1, sharex=True)
    names = (r"$|x - x_d|$ [m]", r"$|y - y_d|$ [m]", r"$|\psi - \psi_d|$ [rad]")
    for key, style in keys:
        tr = traces[key]
        lbl = tr.spec.controller + ("" if tr.spec.controller == "traditional" else f", $s_1 = s_2 = {tr.spec.s:g}$")
        for i in range(3):
            t, x = tr.env["abs_err"]
            axes[i].semilogy(t[:, i], np.maximum(x[:, i], 1e-12), lw=0.8, label=lbl, **style)
    for i in range(3):
        axes[i].set_ylabel(names[i])
        axes[i].grid(alpha=0.3, which="both")
        axes[i].set_ylim(1e-12, 10)
    axes[2].set_xlabel("$t$ [s]")
    axes[0].legend(fontsize=8, loc="upper right")
    fig.suptitle(title)
    _save(fig, path)


def disturbance(traces, pairs: Sequence[tuple[str, str, Dict[str, Any]]], path: str, title: str) -> None:
    """Fig. 7 / Fig. 9: d and d_hat per axis, and |d - d_hat| on a log scale."""
    fig = _figure(10, 7, wspace=0.3)
    axes = fig.subplots(3, 2, sharex="col")
    ref = traces[pairs[0][0]]
    for i in range(3):
        _line(axes[i, 0], ref.env["d"], i, color="k", ls="--", label="$d$ (50)")
        for key, label, style in pairs:
            tr = traces[key]
            _line(axes[i, 0], tr.env["d_hat"], i, label=rf"$\hat d$, {label}", **style)
            t, x = tr.env["abs_d_err"]
            axes[i, 1].semilogy(t[:, i], np.maximum(x[:, i], 1e-9), lw=0.8, label=label, **style)
        axes[i, 0].set_ylabel(f"$d_{i + 1}$ ({AXES[i]}) [{TAU_UNITS[i]}]")
        axes[i, 1].set_ylabel(rf"$|d_{i + 1} - \hat d_{i + 1}|$ [{TAU_UNITS[i]}]")
        for j in range(2):
            axes[i, j].grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[0, 1].legend(fontsize=7, loc="upper right")
    axes[2, 0].set_xlabel("$t$ [s]")
    axes[2, 1].set_xlabel("$t$ [s]")
    fig.suptitle(title)
    _save(fig, path)


def discretization(traces, keys: Dict[str, Dict[str, str]], path: str, title: str) -> None:
    """Explicit vs implicit observer + filter at h = 1 ms and 10 ms: tau1, beta_dot1, error."""
    fig = _figure(11, 7.5)
    axes = fig.subplots(3, 2, sharex=True)
    styles: Dict[str, Dict[str, Any]] = {
        "implicit": dict(color="tab:blue"),
        "explicit": dict(color="tab:red", alpha=0.6),
    }
    for j, h in enumerate(("1", "10")):
        for disc in ("explicit", "implicit"):
            tr = traces[keys[h][disc]]
            lbl = disc + _diverged_note(tr)
            _line(axes[0, j], tr.env["tau"], 0, label=lbl, **styles[disc])
            _line(axes[1, j], tr.env["beta_dot"], 0, label=lbl, **styles[disc])
            t, e = tr.env["abs_err"]
            axes[2, j].semilogy(t[:, 0], np.maximum(e[:, 0], 1e-12), lw=0.8, label=lbl, **styles[disc])
        axes[0, j].set_title(f"h = {h} ms")
        axes[0, j].set_yscale("symlog", linthresh=100.0)
        axes[1, j].set_yscale("symlog", linthresh=0.1)
        axes[2, j].set_xlabel("$t$ [s]")
        axes[0, j].legend(fontsize=8, loc="upper right")
    axes[0, 0].set_ylabel(r"$\tau_1$ (surge) [N]")
    axes[1, 0].set_ylabel(r"$\dot\beta_1$ (surge) [m/s²]")
    axes[2, 0].set_ylabel(r"$|x - x_d|$ [m]")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    _save(fig, path)


def _diverged_note(tr) -> str:
    n = tr.metrics.get("n_non_finite_output", 0) + tr.metrics.get("n_non_finite_input", 0)
    return f" ({n} non-finite samples)" if n else ""


def singularity(rows, path: str, title: str) -> None:
    """Peak |tau| and peak |beta_dot| against the sample period h, log-log, s = 1 and 10."""
    fig = _figure(10, 6.5, bottom=0.09, top=0.9, hspace=0.12, wspace=0.15, left=0.1)
    axes = fig.subplots(2, 2, sharex=True)
    for j, s in enumerate((1.0, 10.0)):
        for controller, marker in (("singular", "o"), ("nonsingular", "s")):
            sel = sorted((r for r in rows if r["controller"] == controller and r["s"] == s), key=lambda r: r["h_s"])
            h = [r["h_s"] * 1e3 for r in sel]
            axes[0, j].loglog(
                h,
                [r["peak_tau_norm_inf"] for r in sel],
                marker=marker,
                ms=4,
                color=COLORS[controller],
                label=controller,
            )
            axes[1, j].loglog(
                h,
                [r["peak_beta_dot"] for r in sel],
                marker=marker,
                ms=4,
                color=COLORS[controller],
                label=r"analytic $\dot\alpha$ (47)" if controller == "singular" else r"filter $\dot\beta$ (S-2)",
            )
        axes[0, j].set_title(f"$s_1 = s_2 = {s:g}$")
        axes[1, j].set_xlabel("sample period $h$ [ms]  ($h$ shrinks to the right)")
        for ax in axes[:, j]:
            ax.grid(alpha=0.3, which="both")
            ax.legend(fontsize=8)
    axes[0, 0].invert_xaxis()
    axes[0, 0].set_ylabel(r"peak $\max_i |\tau_i|$ [N, N·m]")
    axes[1, 0].set_ylabel(r"peak max$_i$ $|\dot\alpha_i|$ or $|\dot\beta_i|$ [m/s², rad/s²]")
    fig.suptitle(title)
    _save(fig, path)
