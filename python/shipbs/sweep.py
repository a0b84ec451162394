"""Monte Carlo and parameter sweeps: many closed-loop runs, each reduced to its metrics.

    from shipbs.sweep import sweep
    res = sweep(base={"duration": 30.0},
                grid={"controller": ["traditional", "singular", "nonsingular"]},
                random={"plant_M_scale": ("uniform", 0.8, 1.2)}, samples=100, seed=1)
    res.table            # structured NumPy array, one row per run, in run order
    res.to_pandas()      # the same as a DataFrame (needs pandas)

A run is the base scenario with some fields changed (see FIELDS, docs/sweeps.md): grid
fields take every combination of their values, random fields ``samples`` seeded draws,
the same draws at every grid point. Runs go to a thread pool by default (shipbs.simulate
releases the GIL, so threads use every core) or to any concurrent.futures.Executor,
e.g. a ProcessPoolExecutor or a Dask ``client.get_executor()``. A run that fails (bad
parameters, non-finite output, diverged plant) is a row with its outcome, never an
exception. The ``shipbs sweep CONFIG.toml --out DIR`` command runs a sweep from TOML.
"""
from __future__ import annotations

import concurrent.futures as cf
import csv
import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from ._sweep_journal import Journal, fingerprint
from ._sweep_plan import DISTRIBUTIONS, MAX_RUNS, check_rows, plan
from ._sweep_run import FIELDS, OUTCOMES, metric_names, plain, run_task
from .files import atomic_open
from .results import SimulationResult, _jsonable, npz_path
from .scenario import Scenario, paper_scenario

__all__ = ["DISTRIBUTIONS", "FIELDS", "MAX_RUNS", "OUTCOMES", "SweepResult", "sweep", "add_arguments", "main"]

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

    def __init__(self, table: np.ndarray, fields: Sequence[str], metrics: Sequence[str],
                 traces: Optional[dict] = None, info: Optional[dict] = None) -> None:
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
        return self.table.dtype.names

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
            lines[0] += (f"; {self.info['wall_s']:.1f} s wall, {len(t) / self.info['wall_s']:.1f} runs/s "
                         f"on {self.info.get('executor', '?')}")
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
            np.savez_compressed(f, table=self.table, meta=np.array(json.dumps(meta, default=_jsonable)))
        return path

    @classmethod
    def load(cls, path: PathLike) -> "SweepResult":
        with np.load(Path(path), allow_pickle=False) as f:
            meta = json.loads(str(f["meta"]))
            table = f["table"]
        return cls(table, meta["fields"], meta["metrics"], None, meta["info"])


def sweep(scenario: Optional[Scenario] = None, *, base: Optional[Mapping[str, Any]] = None,
          grid: Optional[Mapping[str, Sequence]] = None, random: Optional[Mapping[str, Any]] = None,
          samples: Optional[int] = None, seed: int = 0, runs: Optional[Sequence[Mapping[str, Any]]] = None,
          keep: Union[Iterable[int], str] = (), after: float = 20.0, success_pos: float = 0.1,
          success_psi: float = 0.1, executor: Union[None, str, cf.Executor] = None,
          workers: Optional[int] = None, max_pending: Optional[int] = None,
          progress: Optional[bool] = None, journal: Optional[PathLike] = None, resume: bool = False,
          max_runs: int = MAX_RUNS) -> SweepResult:
    """Run every combination of ``grid`` values times ``samples`` draws of the ``random`` fields
    on ``scenario`` (default: the paper's) with ``base`` field values; or the explicit ``runs``.

    Fields (FIELDS): any gain (k1, k2, s1, s2, gamma, rho1, rho2, kappa1, kappa2, l1, l2),
    controller, dt, substeps, integrator, duration, discretization (or observer_/filter_/
    compensator_discretization), noise_std, seed (the noise seed), decimation, disturbance,
    disturbance_scale, eta0, nu0 (or eta0_x, eta0_y, eta0_psi, nu0_u, nu0_v, nu0_r),
    plant_M_scale, plant_D_scale (the plant only), magnitude_limit, rate_limit. Random fields
    take a distribution: ("uniform", low, high), ("loguniform", low, high), ("normal", mean,
    std), ("integers", low, high) or ("choice", [values]); {"uniform": [low, high]} also works.

    keep: run indices whose full SimulationResult is kept in ``.traces``, or "failed" / "all".
    after, success_pos [m], success_psi [rad]: a run succeeds when its outcome is "ok" and its
    max position and heading errors over t >= after are within these.
    executor: None or "threads" (a thread pool of ``workers`` threads, default os.cpu_count()),
    "processes" (a process pool), or any concurrent.futures.Executor (not shut down here; for
    a process pool or Dask the scenario must be picklable: presets, arrays, dicts).
    max_pending: futures in flight at once (default 4 per worker), so that Ctrl-C stops
    promptly: pending runs are cancelled and KeyboardInterrupt is raised again.
    progress: a progress bar on stderr (tqdm if installed); None = only on a terminal.
    journal: a file (JSON lines) to which every finished run is appended and flushed as it
    finishes, so that a crash, a kill or Ctrl-C keeps it; kept traces go to ``traces/run_<i>.npz``
    beside it. resume: read the journal first and run only the runs it does not hold (it must
    be this sweep's: same runs, same criteria); the table is the uninterrupted sweep's.
    max_runs: a sweep of more runs is refused before anything is built (ValueError with the
    count); raise it to run a bigger one.
    """
    sc = scenario if scenario is not None else paper_scenario()
    if not isinstance(sc, Scenario):
        raise TypeError(f"scenario must be a shipbs.Scenario, got {type(sc).__name__}")
    for name, value in (("after", after), ("success_pos", success_pos), ("success_psi", success_psi)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
            raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")
    if not isinstance(resume, bool):
        raise TypeError(f"resume must be True or False, got {resume!r}")
    if resume and journal is None:
        raise ValueError("resume=True needs the journal file of the interrupted sweep (journal=...)")
    rows, fields, sample_index = plan(base, grid, random, samples, seed, runs,
                                      max_runs=_positive_int(max_runs, "max_runs"))
    check_rows(rows)
    keep_flags = _keep_flags(keep, len(rows))
    names = metric_names(after)
    book = None
    results: list = [None] * len(rows)
    if journal is not None:
        settings = {"after": float(after), "success_pos": float(success_pos), "success_psi": float(success_psi),
                    "scenario": _scenario_key(sc)}
        book = Journal(journal, len(rows), fingerprint(rows, settings), resume)
        traces_dir = Path(journal).parent / "traces"
        for i, r in book.done.items():
            trace = traces_dir / f"run_{i}.npz"
            results[i] = {**r, "trace": SimulationResult.load(trace) if keep_flags[i] and trace.exists() else None}
    todo = [i for i in range(len(rows)) if results[i] is None]

    own = executor is None or isinstance(executor, str)
    ex, description, capacity = _executor(executor, workers)
    pending_limit = _positive_int(max_pending, "max_pending") if max_pending is not None else 4 * capacity
    bar = _progress_bar(len(rows), progress)
    if bar is not None and len(todo) < len(rows):
        bar.update(len(rows) - len(todo))
    start = time.perf_counter()
    futures: dict = {}
    try:
        queue = iter(todo)
        next_run = next(queue, None)
        while next_run is not None or futures:
            while next_run is not None and len(futures) < pending_limit:
                f = ex.submit(run_task, sc, rows[next_run], keep_flags[next_run], float(after),
                              float(success_pos), float(success_psi))
                futures[f] = next_run
                next_run = next(queue, None)
            # A timeout keeps the main thread responsive to Ctrl-C whatever the executor.
            done, _ = cf.wait(futures, timeout=0.2, return_when=cf.FIRST_COMPLETED)
            for f in done:
                i = futures.pop(f)
                failed = False
                try:
                    results[i] = f.result()
                except Exception as e:  # the executor failed the run (pickling, a lost worker)
                    failed = True
                    results[i] = {"outcome": "error", "error": f"{type(e).__name__}: {e}", "success": False,
                                  "steps": 0, "metrics": None, "trace": None, "wall_s": math.nan}
                if book is not None:
                    if results[i]["trace"] is not None:
                        (Path(journal).parent / "traces").mkdir(exist_ok=True)
                        results[i]["trace"].save(Path(journal).parent / "traces" / f"run_{i}.npz")
                    book.append(i, results[i], executor_error=failed)
                if bar is not None:
                    bar.update(1)
    except KeyboardInterrupt:
        for f in futures:
            f.cancel()
        if own:
            ex.shutdown(wait=False, cancel_futures=True)
            own = False
        raise
    finally:
        if bar is not None:
            bar.close()
        if own:
            ex.shutdown(wait=True)
        if book is not None:
            book.close()
    wall = time.perf_counter() - start

    table = _table(rows, fields, sample_index, results, names)
    traces = {i: r["trace"] for i, r in enumerate(results) if r.get("trace") is not None}
    info = {"n_runs": len(rows), "resumed": len(rows) - len(todo), "seed": int(seed), "samples": samples, "base": plain(dict(base or {})),
            "grid": plain(dict(grid or {})), "random": {k: plain(v) for k, v in (random or {}).items()},
            "after": float(after), "success_pos": float(success_pos), "success_psi": float(success_psi),
            "error_metric": f"max_pos_after{after:g}s_m", "executor": description, "wall_s": wall}
    return SweepResult(table, fields, names, traces, info)


# -- helpers ---------------------------------------------------------------------------------

def _scenario_key(sc: Scenario) -> str:
    """What identifies the base scenario in a journal's fingerprint: its fields as text, with
    arrays in full (a callable is named by its qualified name only)."""
    with np.printoptions(threshold=sys.maxsize, floatmode="unique"):
        return repr([sc.vessel.M, sc.vessel.damping, sc.eta0, sc.nu0, sc.reference, sc.disturbance,
                     sc.gains, sc.duration])


def _positive_int(value: Any, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise ValueError(f"{name} must be an int >= 1, got {value!r}")
    return int(value)


def _executor(executor: Any, workers: Optional[int]) -> tuple[cf.Executor, str, int]:
    """(executor, description, worker count) — the count sizes the window of pending futures."""
    n = _positive_int(workers, "workers") if workers is not None else (os.cpu_count() or 1)
    if executor is None or executor == "threads":
        return cf.ThreadPoolExecutor(max_workers=n, thread_name_prefix="shipbs-sweep"), f"{n} threads", n
    if executor == "processes":
        return cf.ProcessPoolExecutor(max_workers=n), f"{n} processes", n
    if isinstance(executor, str):
        raise ValueError(f"executor must be 'threads', 'processes' or a concurrent.futures.Executor, got {executor!r}")
    if not isinstance(executor, cf.Executor):
        raise TypeError(f"executor must be a concurrent.futures.Executor, got {type(executor).__name__}")
    count = getattr(executor, "_max_workers", None)
    client = getattr(executor, "_client", None)  # distributed.ClientExecutor
    if client is not None:
        try:
            count = sum(client.nthreads().values())
        except Exception:  # scheduler unreachable: a moderate window
            count = None
    count = int(count) if count else 16
    return executor, f"{type(executor).__name__} ({count} workers)", count


def _keep_flags(keep: Any, n: int) -> list:
    if isinstance(keep, str):
        if keep not in ("failed", "all"):
            raise ValueError(f"keep must be run indices, 'failed' or 'all', got {keep!r}")
        return [True if keep == "all" else "failed"] * n
    flags: list = [False] * n
    for i in keep:
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 0 <= i < n:
            raise ValueError(f"keep must hold run indices 0 <= i < {n}, got {i!r}")
        flags[int(i)] = True
    return flags


def _progress_bar(total: int, enabled: Optional[bool]):
    if enabled is None:
        enabled = sys.stderr.isatty()
    if not enabled:
        return None
    try:
        from tqdm import tqdm
    except ImportError:
        return _TextProgress(total)
    return tqdm(total=total, desc="sweep", unit="run", file=sys.stderr, dynamic_ncols=True)


class _TextProgress:
    """A minimal stand-in for tqdm: "sweep 120/1000" on stderr, rewritten in place."""

    def __init__(self, total: int) -> None:
        self.total, self.n = total, 0

    def update(self, k: int) -> None:
        self.n += k
        sys.stderr.write(f"\rsweep {self.n}/{self.total}")
        sys.stderr.flush()

    def close(self) -> None:
        sys.stderr.write("\n")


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
    if present and all(isinstance(v, (int, float)) and not isinstance(v, bool) or
                       (isinstance(v, list) and len(v) == 3) for v in present):
        return "vector", None
    width = max(1, max(len(json.dumps(v)) for v in values))
    return "text", f"U{width}"


def _table(rows: list, fields: list, sample_index: list, results: list, names: list) -> np.ndarray:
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
    columns += [("outcome", "U10", [r["outcome"] for r in results]),
                ("success", "?", [r["success"] for r in results]),
                ("error", f"U{max([1] + [len(e) for e in errors])}", errors),
                ("steps", "i8", [r["steps"] for r in results]),
                ("wall_s", "f8", [r["wall_s"] for r in results])]
    for key in names:
        is_count = key.startswith("n_")
        fill = -1 if is_count else math.nan
        columns.append((key, "i8" if is_count else "f8",
                        [fill if r["metrics"] is None else r["metrics"][key] for r in results]))
    table = np.zeros(n, dtype=[(c[0], c[1]) for c in columns])
    for name, _, values in columns:
        table[name] = values
    return table


# -- command line ------------------------------------------------------------------------------

def add_arguments(parser) -> None:
    """Arguments of `shipbs sweep` (called by shipbs.cli)."""
    from ._sweep_config import add_arguments as add
    add(parser)


def main(args) -> int:
    """`shipbs sweep CONFIG.toml --out DIR`: returns the exit code."""
    from ._sweep_config import main as run
    return run(args)
