"""SweepResult: the table of a sweep (one row per run, in run order), its export, and how the
table is built from the runs' results (``build_table``)."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Any, Optional, Sequence, Union

import numpy as np

from ..files import atomic_open
from ..results import jsonable, npz_path
from .fields import plain
from .run import OUTCOMES

PathLike = Union[str, Path]


class SweepResult:
    """The table of a sweep (one row per run, in run order) and the traces that were kept.

    Columns: ``run``, ``sample`` (random-sample index, -1 without random fields), the varied
    fields (a length-3 value as ``name_0..2``), ``outcome`` (one of OUTCOMES), ``success``
    (ok and within the error tolerances), ``error`` (message), ``steps`` (controller samples
    simulated), ``wall_s`` (the run's wall time, the one column that differs between
    identical sweeps), then the shipbs.metrics.summarize scores (NaN, or -1 for the counts,
    when the run raised).
    """

    def __init__(
        self,
        table: np.ndarray,
        fields: Sequence[str],
        metrics: Sequence[str],
        traces: Optional[dict] = None,
        info: Optional[dict] = None,
    ) -> None:
        self.table = table
        self.fields = list(fields)
        self.metrics = list(metrics)
        self.traces = dict(traces or {})
        self.info = dict(info or {})

    def __len__(self) -> int:
        return len(self.table)

    def __getitem__(self, key: Any) -> Any:
        return self.table[key]

    def __repr__(self) -> str:
        counts = ", ".join(f"{o} {int(np.sum(self.table['outcome'] == o))}" for o in OUTCOMES)
        return f"<SweepResult {len(self)} runs ({counts}), varied {self.fields}>"

    @property
    def columns(self) -> tuple:
        return self.table.dtype.names or ()

    def success_rate(self, by: Optional[str] = None) -> Any:
        """Fraction of successful runs, overall or {value: fraction} per value of column ``by``."""
        ok = self.table["success"]
        if by is None:
            return float(np.mean(ok)) if len(ok) else math.nan
        col = self.table[by]
        return {plain(v): float(np.mean(ok[col == v])) for v in _unique(col)}

    def summary(self) -> str:
        """A short text report: outcomes, success rates and median errors per controller."""
        t = self.table
        lines = [f"{len(t)} runs, varied: {', '.join(self.fields) or '-'}"]
        if self.info.get("wall_s"):
            lines[0] += (
                f"; {self.info['wall_s']:.1f} s wall, {len(t) / self.info['wall_s']:.1f} runs/s "
                f"on {self.info.get('executor', '?')}"
            )
        lines.append("outcomes: " + ", ".join(f"{o} {int(np.sum(t['outcome'] == o))}" for o in OUTCOMES))
        key = self.info.get("error_metric")
        groups = [("all", np.ones(len(t), bool))]
        if "controller" in self.columns:
            groups = [(str(c), t["controller"] == c) for c in _unique(t["controller"])]
        for name, m in groups:
            text = f"  {name}: success {np.mean(t['success'][m]):.1%} of {int(m.sum())}"
            e = t[key][m & (t["outcome"] == "ok")] if key in self.columns else np.zeros(0)
            e = e[np.isfinite(e)]  # NaN: no sample after `after`
            if e.size:
                text += f"; {key} median {np.median(e):.3g}, 95th pct {np.percentile(e, 95):.3g}, max {e.max():.3g}"
            lines.append(text)
        if self.info.get("short_runs"):
            lines.append(
                f"  note: {self.info['short_runs']} of {len(t)} runs end before after = "
                f"{self.info.get('after', 0):g} s: they have no sample to score and cannot succeed; "
                f"lower after (TOML: sweep.after)"
            )
        errors = sorted({str(e) for e in t["error"][t["outcome"] == "error"]})
        for e in errors[:5]:
            lines.append(f"  error: {e}")
        return "\n".join(lines)

    # -- export
    def to_pandas(self):
        """The table as a pandas DataFrame (ImportError if pandas is not installed)."""
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError("SweepResult.to_pandas needs pandas (pip install pandas)") from e
        return pd.DataFrame.from_records(self.table)

    def to_csv(self, path: PathLike) -> Path:
        """One line per run, header first; floats written exactly (repr)."""
        path = Path(path)
        with atomic_open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(self.columns)
            for row in self.table.tolist():
                w.writerow([repr(v) if isinstance(v, float) else v for v in row])
        return path

    def save(self, path: PathLike) -> Path:
        """The table and its description in a compressed .npz (no pickle); see load()."""
        path = npz_path(path)
        meta = {"fields": self.fields, "metrics": self.metrics, "info": self.info}
        with atomic_open(path, "wb") as f:
            np.savez_compressed(f, table=self.table, meta=np.array(json.dumps(meta, default=jsonable)))
        return path

    @classmethod
    def load(cls, path: PathLike) -> "SweepResult":
        with np.load(Path(path), allow_pickle=False) as f:
            meta = json.loads(str(f["meta"]))
            table = f["table"]
        return cls(table, meta["fields"], meta["metrics"], None, meta["info"])


def _unique(col: np.ndarray) -> list:
    """Distinct values in order of first appearance."""
    return list(dict.fromkeys(col.tolist()))


def _column_dtype(values: list) -> tuple[str, Any]:
    """('scalar', dtype) or ('vector', None) for the values of one varied field."""
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, str) for v in present):
        return "scalar", f"U{max(1, max(len(v) for v in present))}"
    if present and all(isinstance(v, bool) for v in present):
        return "scalar", "?"
    if present and len(present) == len(values) and all(isinstance(v, int) and not isinstance(v, bool) for v in present):
        return "scalar", "i8"
    if present and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
        return "scalar", "f8"
    if present and all(
        isinstance(v, (int, float)) and not isinstance(v, bool) or (isinstance(v, list) and len(v) == 3)
        for v in present
    ):
        return "vector", None
    width = max(1, max(len(json.dumps(v)) for v in values))
    return "text", f"U{width}"


def build_table(rows: list, fields: list, sample_index: list, results: list, names: list) -> np.ndarray:
    n = len(rows)
    columns: list[tuple[str, Any, list]] = [("run", "i8", list(range(n))), ("sample", "i8", sample_index)]
    for name in fields:
        values = [r.get(name) for r in rows]
        kind, dtype = _column_dtype(values)
        if kind == "vector":
            vecs = [np.broadcast_to(np.asarray(v if v is not None else math.nan, dtype=float), 3) for v in values]
            columns += [(f"{name}_{i}", "f8", [v[i] for v in vecs]) for i in range(3)]
        elif kind == "text":
            columns.append((name, dtype, [json.dumps(v) for v in values]))
        else:
            fill = "" if dtype.startswith("U") else math.nan
            columns.append((name, dtype, [fill if v is None else v for v in values]))
    errors = [r["error"] for r in results]
    columns += [
        ("outcome", "U10", [r["outcome"] for r in results]),
        ("success", "?", [r["success"] for r in results]),
        ("error", f"U{max([1] + [len(e) for e in errors])}", errors),
        ("steps", "i8", [r["steps"] for r in results]),
        ("wall_s", "f8", [r["wall_s"] for r in results]),
    ]
    for key in names:
        is_count = key.startswith("n_")
        fill = -1 if is_count else math.nan
        columns.append(
            (key, "i8" if is_count else "f8", [fill if r["metrics"] is None else r["metrics"][key] for r in results])
        )
    table = np.zeros(n, dtype=[(c[0], c[1]) for c in columns])
    for name, _, values in columns:
        table[name] = values
    return table
