"""`shipbs sweep CONFIG.toml --out DIR`: load and check the TOML description, run the sweep,
write the table (CSV, NPZ), a summary, the kept traces and the summary plots."""
from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from .config import ConfigError, load
from .runner import sweep


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.description = "Run a sweep described in a TOML file; write the table (CSV, NPZ), a summary and plots."
    p.add_argument("config", help="the sweep description (.toml; see docs/sweeps.md)")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (created)")
    p.add_argument("--workers", type=int, default=None, help="workers (overrides sweep.workers)")
    p.add_argument("--executor", choices=["threads", "processes"], default=None,
                   help="overrides sweep.executor (default threads)")
    p.add_argument("--dask", metavar="ADDRESS", default=None,
                   help="run on a Dask scheduler at ADDRESS ('local' starts a LocalCluster)")
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                   help="progress bar (default: only on a terminal)")
    p.add_argument("--no-plots", action="store_true", help="write only the table and the summary")


def main(args: argparse.Namespace) -> int:
    try:
        kwargs, plot_opts = load(args.config)
    except ConfigError as e:
        print(f"shipbs sweep: {e}", file=sys.stderr)
        return 2
    if args.workers is not None:
        kwargs["workers"] = args.workers
    if args.executor is not None:
        kwargs["executor"] = args.executor
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    client = cluster = None
    try:
        if args.dask:
            from distributed import Client, LocalCluster
            if args.dask == "local":
                cluster = LocalCluster(n_workers=kwargs.get("workers"), dashboard_address=":0",
                                       silence_logs=logging.ERROR)
                client = Client(cluster)
            else:
                client = Client(args.dask)
            kwargs["executor"] = client.get_executor()
            kwargs.pop("workers", None)
        res = sweep(progress=args.progress, **kwargs)
    except KeyboardInterrupt:
        print("shipbs sweep: interrupted; pending runs cancelled", file=sys.stderr)
        return 130
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    written = [res.to_csv(out / "table.csv"), res.save(out / "table.npz")]
    (out / "summary.txt").write_text(res.summary() + "\n")
    written.append(out / "summary.txt")
    if res.traces:
        (out / "traces").mkdir(exist_ok=True)
        written += [t.save(out / "traces" / f"run_{i}.npz") for i, t in sorted(res.traces.items())]
    if not args.no_plots:
        from .plots import summary_plots  # needs matplotlib: imported only when plotting

        written += summary_plots(res, out, **plot_opts)
    print(res.summary())
    print("wrote " + ", ".join(str(p) for p in written[:8]) + (" ..." if len(written) > 8 else ""))
    return 0
