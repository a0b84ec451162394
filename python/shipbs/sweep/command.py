"""`shipbs sweep CONFIG.toml --out DIR`: load and check the TOML description, run the sweep
(every finished run journaled to DIR/runs.jsonl, so that --resume continues an interrupted
one), write the table (CSV, NPZ), a summary, the kept traces and the summary plots."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path
from typing import Optional

from ..arguments import positive_float, positive_int, usage_error
from ..files import check_writable_dir, write_text
from .config import ConfigError, load
from .journal import JournalError, count
from .plan import MAX_RUNS
from .runner import sweep


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.description = (
        "Run a sweep described in a TOML file; write the table (CSV, NPZ), a summary and plots. "
        "Every finished run is appended to DIR/runs.jsonl as it finishes: after Ctrl-C or a "
        "crash, the same command with --resume runs only what is missing."
    )
    p.epilog = "example: shipbs sweep examples/sweep_gains.toml --out sweep-out --workers 2"
    p.formatter_class = argparse.ArgumentDefaultsHelpFormatter
    p.add_argument("config", help="the sweep description (.toml; see docs/sweeps.md)")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (created)")
    p.add_argument(
        "--workers", type=positive_int, default=None, help="workers (overrides sweep.workers; default all cores)"
    )
    p.add_argument(
        "--executor", choices=["threads", "processes"], default=None, help="overrides sweep.executor (default threads)"
    )
    p.add_argument(
        "--dask",
        metavar="ADDRESS",
        default=None,
        help="run on a Dask scheduler at ADDRESS ('local' starts a LocalCluster)",
    )
    p.add_argument(
        "--progress",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="progress bar (default: only on a terminal)",
    )
    p.add_argument("--no-plots", action="store_true", help="write only the table and the summary")
    p.add_argument(
        "--resume",
        action="store_true",
        help="continue the interrupted sweep in DIR: run only the runs DIR/runs.jsonl lacks",
    )
    p.add_argument(
        "--overwrite",
        "--fresh",
        dest="overwrite",
        action="store_true",
        help="start over in a DIR that is not empty (a finished or interrupted sweep's files are replaced)",
    )
    p.add_argument(
        "--max-runs",
        type=positive_int,
        default=None,
        metavar="N",
        help=f"refuse a sweep of more than N runs (overrides sweep.max_runs; default {MAX_RUNS})",
    )
    p.add_argument(
        "--dask-timeout", type=positive_float, default=10.0, metavar="S", help="seconds to wait for the Dask scheduler"
    )


def _usage_error(message: str) -> int:
    return usage_error("sweep", message)


def _check_args(args: argparse.Namespace) -> Optional[str]:
    """The first command-line mistake that argparse cannot see, as one line, or None."""
    if args.resume and args.overwrite:
        return "--resume and --overwrite (--fresh) exclude each other"
    out = Path(args.out)
    if out.is_dir() and any(out.iterdir()) and not (args.resume or args.overwrite):
        journal = out / "runs.jsonl"
        found = count(journal) if journal.exists() else None
        if found is not None and found[0] < found[1]:
            return (
                f"--out {str(out)!r} holds an interrupted sweep ({found[0]} of {found[1]} runs "
                f"in {journal.name}): add --resume to continue it or --overwrite to start over"
            )
        return f"--out {str(out)!r} is not empty: add --resume to continue the sweep in it or --overwrite to replace it"
    try:
        check_writable_dir(args.out, "--out")
    except ValueError as e:
        return str(e)
    return None


def _connect(address: str, workers: Optional[int], timeout: float):
    """(client, cluster or None) for --dask; OSError/TimeoutError if unreachable."""
    from distributed import Client, LocalCluster

    if address == "local":
        cluster = LocalCluster(n_workers=workers, dashboard_address=":0", silence_logs=logging.ERROR)
        return Client(cluster), cluster
    return Client(address, timeout=f"{timeout}s"), None


def main(args: argparse.Namespace) -> int:
    problem = _check_args(args)
    if problem:
        return _usage_error(problem)
    try:
        kwargs, plot_opts = load(args.config, args.max_runs)
    except ConfigError as e:
        return _usage_error(str(e))
    if args.workers is not None:
        kwargs["workers"] = args.workers
    if args.executor is not None:
        kwargs["executor"] = args.executor
    out = Path(args.out)
    journal = out / "runs.jsonl"
    client = cluster = None
    try:
        if args.dask:
            try:
                client, cluster = _connect(args.dask, kwargs.get("workers"), args.dask_timeout)
            except (OSError, TimeoutError) as e:
                return _usage_error(f"--dask {args.dask!r}: no scheduler reachable ({type(e).__name__}: {e})")
            kwargs["executor"] = client.get_executor()
            kwargs.pop("workers", None)
        res = sweep(progress=args.progress, journal=journal, resume=args.resume, **kwargs)
    except JournalError as e:
        return _usage_error(str(e))
    except KeyboardInterrupt:
        found = count(journal)
        saved = f"{found[0]} of {found[1]} runs" if found else "the finished runs"
        print(
            f"shipbs sweep: interrupted; {saved} are saved in {journal}; to continue: "
            f"shipbs sweep {args.config} --out {args.out} --resume",
            file=sys.stderr,
        )
        return 130
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    written = [
        res.to_csv(out / "table.csv"),
        res.save(out / "table.npz"),
        write_text(out / "summary.txt", res.summary() + "\n"),
    ]
    if res.traces:
        written += sorted((out / "traces").glob("run_*.npz"))
    if not args.no_plots:
        from .plots import summary_plots  # needs matplotlib: imported only when plotting

        written += summary_plots(res, out, **plot_opts)
    print(res.summary())
    if res.info.get("resumed"):
        print(f"resumed: {res.info['resumed']} runs from {journal}, {len(res) - res.info['resumed']} run now")
    print("wrote " + ", ".join(str(p) for p in written[:8]) + (" ..." if len(written) > 8 else ""))
    return _no_run_ok(res)


def _no_run_ok(res) -> int:
    """Exit status 1, with one line on stderr, when no run finished "ok" (every run was
    refused, diverged or reported errors): a sweep that produced no result is a failure."""
    outcomes = res.table["outcome"]
    if len(outcomes) == 0 or (outcomes == "ok").any():
        return 0
    errors = [str(e) for e, o in zip(res.table["error"], outcomes) if o != "ok" and str(e)]
    first = f"; the first: {errors[0]}" if errors else ""
    print(f"shipbs sweep: no run finished ok ({len(outcomes)} runs){first}", file=sys.stderr)
    return 1
