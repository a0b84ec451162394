"""sweep(): many closed-loop runs, each reduced to its metrics, on a thread pool or any
concurrent.futures.Executor (shipbs.simulate releases the GIL, so threads use every core)."""

from __future__ import annotations

import concurrent.futures as cf
import hashlib
import math
import os
import pickle
import sys
import time
from pathlib import Path
from typing import Any, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from .. import _core
from ..metrics import metric_names
from ..results import SimulationResult
from ..scenario import Gains, Scenario, paper_scenario
from .fields import plain
from .journal import Journal, fingerprint
from .plan import MAX_RUNS, check_rows, plan
from .run import run_task
from .table import PathLike, SweepResult, build_table


def sweep(
    scenario: Optional[Scenario] = None,
    *,
    base: Optional[Mapping[str, Any]] = None,
    grid: Optional[Mapping[str, Sequence]] = None,
    random: Optional[Mapping[str, Any]] = None,
    samples: Optional[int] = None,
    seed: int = 0,
    runs: Optional[Sequence[Mapping[str, Any]]] = None,
    keep: Union[Iterable[int], str] = (),
    after: float = 20.0,
    success_pos: float = 0.1,
    success_psi: float = 0.1,
    executor: Union[None, str, cf.Executor] = None,
    workers: Optional[int] = None,
    max_pending: Optional[int] = None,
    progress: Optional[bool] = None,
    journal: Optional[PathLike] = None,
    resume: bool = False,
    max_runs: int = MAX_RUNS,
) -> SweepResult:
    """Run every combination of ``grid`` values times ``samples`` draws of the ``random`` fields
    on ``scenario`` (default: the paper's) with ``base`` field values; or the explicit ``runs``.

    Fields (FIELDS): any gain (k1, k2, s1, s2, gamma, rho1, rho2, kappa1, kappa2, l1, l2),
    controller, dt, substeps, integrator, duration, discretization (or observer_/filter_/
    compensator_discretization), noise_std, seed (the noise seed), noise_generator, decimation, disturbance,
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
    journal: a file (JSON lines, started afresh unless ``resume``) to which every finished run
    is appended and flushed as it finishes, so that a crash, a kill or Ctrl-C keeps it; kept
    traces go to ``traces/run_<i>.npz`` beside it. resume: read the journal first and run only
    the runs it does not hold (it must be this sweep's: same runs, same criteria); the table is
    the uninterrupted sweep's.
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
    rows, fields, sample_index = plan(
        base, grid, random, samples, seed, runs, max_runs=_positive_int(max_runs, "max_runs")
    )
    check_rows(rows)
    # Runs that end before `after` have no sample to score: summary() says why they fail.
    short = sum(1 for r in rows if _number_or(r.get("duration"), sc.duration) < after)
    keep_flags = _keep_flags(keep, len(rows))
    names = metric_names(after)
    pending = _positive_int(max_pending, "max_pending") if max_pending is not None else None
    book = None
    results: list = [None] * len(rows)
    if journal is not None:
        settings = {
            "after": float(after),
            "success_pos": float(success_pos),
            "success_psi": float(success_psi),
            "scenario": _scenario_key(sc),
        }
        book = Journal(journal, len(rows), fingerprint(rows, settings), resume)
        traces_dir = Path(journal).parent / "traces"
        for i, r in book.done.items():
            trace = traces_dir / f"run_{i}.npz"
            results[i] = {**r, "trace": SimulationResult.load(trace) if keep_flags[i] and trace.exists() else None}
    todo = [i for i in range(len(rows)) if results[i] is None]

    own = executor is None or isinstance(executor, str)
    try:
        ex, description, capacity = _executor(executor, workers)
    except BaseException:
        if book is not None:
            book.close()
        raise
    pending_limit = pending if pending is not None else 4 * capacity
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
                f = ex.submit(
                    run_task,
                    sc,
                    rows[next_run],
                    keep_flags[next_run],
                    float(after),
                    float(success_pos),
                    float(success_psi),
                )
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
                    results[i] = {
                        "outcome": "error",
                        "error": f"{type(e).__name__}: {e}",
                        "success": False,
                        "steps": 0,
                        "metrics": None,
                        "trace": None,
                        "wall_s": math.nan,
                    }
                if book is not None:
                    if results[i]["trace"] is not None:
                        traces_dir.mkdir(exist_ok=True)
                        results[i]["trace"].save(traces_dir / f"run_{i}.npz")
                    book.append(i, results[i], executor_error=failed)
                if bar is not None:
                    bar.update(1)
    except KeyboardInterrupt:
        # The pool's threads cannot see Ctrl-C: stop their runs (our own, or a caller's
        # executor's), so that the exit does not wait for running runs to finish.
        _core.interrupt_runs()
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

    table = build_table(rows, fields, sample_index, results, names)
    traces = {i: r["trace"] for i, r in enumerate(results) if r.get("trace") is not None}
    info = {
        "n_runs": len(rows),
        "short_runs": short,
        "resumed": len(rows) - len(todo),
        "seed": int(seed),
        "samples": samples,
        "base": plain(dict(base or {})),
        "grid": plain(dict(grid or {})),
        "random": {k: plain(v) for k, v in (random or {}).items()},
        "after": float(after),
        "success_pos": float(success_pos),
        "success_psi": float(success_psi),
        "error_metric": f"max_pos_after{after:g}s_m",
        "executor": description,
        "wall_s": wall,
    }
    return SweepResult(table, fields, names, traces, info)


# -- helpers ---------------------------------------------------------------------------------


def _number_or(value: Any, default: float) -> float:
    """A run's duration field, or the scenario's when absent or not a number (the run reports it)."""
    ok = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)
    return float(value) if ok else float(default)


def _scenario_key(sc: Scenario) -> str:
    """What identifies the base scenario in a journal's fingerprint: its fields as text, arrays
    in full. An object without a stable text (a bound C++ disturbance, a callable) counts by
    its pickle if it has one, else by its type or qualified name only."""

    def text(x: Any) -> str:
        if x is None or isinstance(x, (str, int, float, list, tuple, np.ndarray, Gains)):
            return repr(x)
        try:
            return hashlib.sha256(pickle.dumps(x)).hexdigest()
        except Exception:  # not picklable: a lambda, most bound objects
            return getattr(x, "__qualname__", type(x).__qualname__)

    with np.printoptions(threshold=sys.maxsize, floatmode="unique"):
        return "|".join(
            text(x)
            for x in (
                sc.vessel.M,
                sc.vessel.damping,
                np.asarray(sc.eta0),
                np.asarray(sc.nu0),
                sc.reference,
                sc.disturbance,
                sc.gains,
                sc.duration,
            )
        )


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
