"""Summary plots of a sweep (matplotlib, Agg): an overview per controller, and per varied
field the error metric against the field and the success rate against the field."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np

from ..files import write_bytes
from ..labels import label

_BINS = 8  # success rate of a continuous field: equal-width bins
_MAX_DISTINCT = 12  # at most this many distinct values: one point per value
# Per group (controller): marker, line style, marker size. Sizes shrink and markers are hollow,
# so that a series lying exactly on another (two laws at 100 % success) stays visible.
_STYLES = [("o", "-", 9), ("s", "--", 6.5), ("^", ":", 4.5), ("D", "-.", 3.5)]


def _save(fig: Any, path: Path) -> Path:
    """A 64-colour palette PNG when Pillow is there (a quarter of the size), else plain."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    try:
        from PIL import Image
    except ImportError:
        return write_bytes(path, buf.getvalue())
    buf.seek(0)
    small = io.BytesIO()
    with Image.open(buf) as im:
        im.convert("RGB").quantize(colors=64, method=Image.Quantize.MEDIANCUT).save(small, format="png", optimize=True)
    return write_bytes(path, small.getvalue())


def _groups(table: np.ndarray) -> list[tuple[str, np.ndarray]]:
    if "controller" in (table.dtype.names or ()):
        return [(str(c), table["controller"] == c) for c in dict.fromkeys(table["controller"].tolist())]
    return [("all runs", np.ones(len(table), bool))]


def _x_columns(res: Any) -> list[tuple[str, np.ndarray]]:
    """Numeric or text columns of the varied fields (components of vectors), not constant."""
    cols = []
    for name in res.fields:
        if name in ("controller", "seed"):
            continue
        names = [name] if name in res.columns else [f"{name}_{i}" for i in range(3) if f"{name}_{i}" in res.columns]
        for c in names:
            v = res.table[c]
            if len(set(v.tolist())) > 1:
                cols.append((c, v))
    return cols


def _log_axis(x: np.ndarray) -> bool:
    """A positive field spanning a decade or more (a gain grid, a log-uniform draw)."""
    return x.dtype.kind in "fi" and x.size > 0 and x.min() > 0 and x.max() >= 10 * x.min()


def _success_curve(x: np.ndarray, ok: np.ndarray, log: bool) -> tuple[np.ndarray, np.ndarray]:
    values = np.unique(x)
    if len(values) <= _MAX_DISTINCT:
        return values, np.array([ok[x == v].mean() for v in values])
    edges = np.geomspace(x.min(), x.max(), _BINS + 1) if log else np.linspace(x.min(), x.max(), _BINS + 1)
    idx = np.clip(np.digitize(x, edges) - 1, 0, _BINS - 1)
    centers = np.sqrt(edges[:-1] * edges[1:]) if log else 0.5 * (edges[:-1] + edges[1:])
    has = np.array([np.any(idx == b) for b in range(_BINS)])
    rate = np.array([ok[idx == b].mean() if h else np.nan for b, h in enumerate(has)])
    return centers[has], rate[has]


def summary_plots(res: Any, out: Path, metric: str, log: bool = True) -> list[Path]:
    """Write overview.png and field_<name>.png into ``out``; returns the paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FormatStrFormatter, NullFormatter

    t = res.table
    groups = _groups(t)
    ok = t["outcome"] == "ok"
    written = []

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    for name, m in groups:
        e = np.sort(t[metric][m & ok])
        if e.size:
            a1.step(e, np.arange(1, e.size + 1) / m.sum(), where="post", label=f"{name} ({e.size} ok)")
    a1.set(xlabel=label(metric), ylabel=r"fraction of runs with error $\leq x$", title="error distribution")
    if log:
        a1.set_xscale("log")
    a1.grid(True, which="both", alpha=0.3)
    a1.legend(fontsize=8)
    names = [g[0] for g in groups]
    rates = [t["success"][m].mean() for _, m in groups]
    failed = [np.mean(~ok[m]) for _, m in groups]
    pos = np.arange(len(groups))
    a2.bar(pos - 0.2, rates, 0.4, label="success")
    a2.bar(pos + 0.2, failed, 0.4, label="failed run (not ok)", color="tab:red")
    a2.set_xticks(pos, names)
    a2.set(
        ylim=(0, 1.05),
        ylabel="fraction of runs",
        title=f"success: ok and errors <= {res.info.get('success_pos', '?')} m, "
        f"{res.info.get('success_psi', '?')} rad after {res.info.get('after', '?'):g} s",
    )
    a2.legend(fontsize=8)
    fig.suptitle(f"{len(t)} runs, varied: {', '.join(res.fields)}", fontsize=10)
    fig.tight_layout()
    written.append(_save(fig, out / "overview.png"))
    plt.close(fig)

    for col, x in _x_columns(res):
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
        numeric = x.dtype.kind in "fi"
        log_x = numeric and _log_axis(x)
        if not numeric:  # text values: categorical positions
            labels = list(dict.fromkeys(x.tolist()))
            x = np.array([labels.index(v) for v in x.tolist()], dtype=float)
        for k, (name, m) in enumerate(groups):
            marker, ls, size = _STYLES[k % len(_STYLES)]
            a1.plot(x[m & ok], t[metric][m & ok], ".", ms=3, alpha=0.6, label=name)
            xs, rate = _success_curve(x[m], t["success"][m], log_x)
            a2.plot(xs, rate, marker=marker, ls=ls, ms=size, mfc="none", mew=1.3, label=name, zorder=3 + k)
        bad = ~ok
        if np.any(bad):
            top = np.nanmax(t[metric][ok]) if np.any(ok) else 1.0
            a1.plot(x[bad], np.full(bad.sum(), top), "x", color="tab:red", label="failed run (at top)")
        a1.set(xlabel=label(col), ylabel=label(metric), title=f"{label(metric)} vs {label(col)}")
        if log and np.any(t[metric][ok] > 0):
            a1.set_yscale("log")
        a2.set(xlabel=label(col), ylabel="success rate", ylim=(-0.05, 1.05), title=f"success rate vs {label(col)}")
        if not numeric:
            for a in (a1, a2):
                a.set_xticks(range(len(labels)), labels)
        if log_x:
            values = np.unique(x)
            for a in (a1, a2):
                a.set_xscale("log")
                a.xaxis.set_minor_formatter(NullFormatter())  # minor labels overlap on short axes
                a.xaxis.set_major_formatter(FormatStrFormatter("%g"))
                if len(values) <= _MAX_DISTINCT:
                    a.set_xticks(values)
        for a in (a1, a2):
            a.grid(True, alpha=0.3)
            a.legend(fontsize=8)
        fig.tight_layout()
        written.append(_save(fig, out / f"field_{col}.png"))
        plt.close(fig)
    return written
