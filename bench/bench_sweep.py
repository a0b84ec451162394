"""Sweep throughput: runs per second of the paper scenario shortened to 30 s
(nonsingular controller, dt = 1 ms, RK4, k2 drawn per run), each run reduced to its metrics.

Cases: a plain Python loop over shipbs.simulate + shipbs.metrics.summarize (the baseline),
shipbs.sweep on its thread pool with 1 and 2 workers, on a process pool of 2, and on a
Dask LocalCluster (2 threads in-process; 2 worker processes). Executor start-up is kept
out of the timed part and reported on its own. The machine is shared and its load
changes quickly: every case is timed in --repeat rounds, each time between two 1-thread
sweeps; reported are its best time and the median of its per-round speed-ups over the
bracketing 1-thread sweeps.

    python bench/bench_sweep.py [--runs 60] [--duration 30] [--repeat 3] [--json] [--smoke]
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import json
import logging
import os
import platform
import statistics
import time

import shipbs
from shipbs import metrics
from shipbs.sweep import sweep


def machine() -> dict:
    cpu = platform.processor() or ""
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")), cpu)
    except OSError:
        pass
    return {
        "case": "machine",
        "cpus": os.cpu_count(),
        "cpu": cpu,
        "python": platform.python_version(),
        "load_avg_1min": os.getloadavg()[0],
    }


def loop(n: int, duration: float) -> float:
    """The baseline: one run after another, in Python."""
    sc = shipbs.paper_scenario()
    start = time.perf_counter()
    for i in range(n):
        r = shipbs.simulate(sc.replace(gains=sc.gains.replace(k2=100.0 + i)), "nonsingular", duration=duration)
        metrics.summarize(r)
    return time.perf_counter() - start


def timed_sweep(n: int, duration: float, **kwargs) -> tuple[float, object]:
    start = time.perf_counter()
    res = sweep(
        base={"duration": duration, "controller": "nonsingular"},
        random={"k2": ("uniform", 100, 140)},
        samples=n,
        seed=1,
        progress=False,
        **kwargs,
    )
    wall = time.perf_counter() - start
    bad = int((res["outcome"] != "ok").sum())
    if bad:
        raise RuntimeError(f"{bad} runs failed: {sorted(set(res['error'].tolist()))[:3]}")
    return wall, res


def warm(executor: cf.Executor, k: int) -> None:
    """Start the workers and import shipbs in them before timing."""
    list(cf.as_completed([executor.submit(_import_shipbs) for _ in range(4 * k)]))


def _import_shipbs() -> str:
    import shipbs as s

    return s.__version__


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=60)
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--json", action="store_true", help="one JSON object per line")
    ap.add_argument("--smoke", action="store_true", help="4 runs of 0.5 s: checks that every case works")
    ap.add_argument("--repeat", type=int, default=5, help="rounds per case")
    ap.add_argument("--no-dask", action="store_true")
    a = ap.parse_args()
    n, dur = (4, 0.5) if a.smoke else (a.runs, a.duration)
    if a.smoke:
        a.repeat = 1
    rows = [machine()]

    def report(case: str, wall: float, **extra) -> None:
        row = {"case": case, "runs": n, "duration_s": dur, "wall_s": wall, "runs_per_s": n / wall, **extra}
        rows.append(row)
        if a.json:
            print(json.dumps(row), flush=True)
        else:
            more = "  ".join(
                f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}"
                for k, v in extra.items()
                if k != "speedup_per_round"
            )
            print(f"{case:<22} {n / wall:8.2f} runs/s  ({wall:6.2f} s)  {more}", flush=True)

    if a.json:
        print(json.dumps(rows[0]), flush=True)
    else:
        m = rows[0]
        print(f"{m['cpu']}, {m['cpus']} CPUs, Python {m['python']}, load average {m['load_avg_1min']:.2f}")
        print(f"{n} runs of the paper scenario, {dur:g} s each (nonsingular, dt = 1 ms, RK4)")
    loop(2, min(dur, 1.0))  # warm caches and lazy imports
    # The machine is shared, and its load changes from second to second. Each case is
    # timed in `repeat` rounds; in every round it is bracketed by two 1-thread sweeps, and
    # its speed-up is the mean of the two brackets over its own time. Reported: the best
    # time of each case and the median of its per-round speed-ups.
    best: dict[str, float] = {}
    ratios: dict[str, list] = {}
    startup: dict[str, float] = {}

    def one_thread() -> float:
        wall = timed_sweep(n, dur, workers=1)[0]
        best["sweep_threads_1"] = min(best.get("sweep_threads_1", float("inf")), wall)
        return wall

    def bracketed(case: str, run) -> None:
        before = one_thread()
        wall = run()
        after = one_thread()
        best[case] = min(best.get(case, float("inf")), wall)
        ratios.setdefault(case, []).append(0.5 * (before + after) / wall)

    clusters = []
    if not a.no_dask:
        from distributed import Client, LocalCluster

        for case, opts in (
            ("dask_threads_2", dict(n_workers=1, threads_per_worker=2, processes=False)),
            ("dask_processes_2", dict(n_workers=2, threads_per_worker=1, processes=True)),
        ):
            start = time.perf_counter()
            cluster = LocalCluster(dashboard_address=":0", silence_logs=logging.ERROR, **opts)
            client = Client(cluster)
            ex = client.get_executor()
            warm(ex, 2)
            startup[case] = time.perf_counter() - start
            clusters.append((case, cluster, client, ex))
    start = time.perf_counter()
    pool = cf.ProcessPoolExecutor(2)
    warm(pool, 2)
    startup["sweep_processes_2"] = time.perf_counter() - start
    try:
        for _ in range(a.repeat):
            bracketed("python_loop", lambda: loop(n, dur))
            bracketed("sweep_threads_2", lambda: timed_sweep(n, dur, workers=2)[0])
            bracketed("sweep_processes_2", lambda: timed_sweep(n, dur, executor=pool)[0])
            for case, _, _, ex in clusters:
                bracketed(case, lambda: timed_sweep(n, dur, executor=ex)[0])
    finally:
        pool.shutdown()
        logging.getLogger("distributed").setLevel(logging.CRITICAL)  # close-time chatter
        for _, cluster, client, _ in clusters:
            client.close()
            cluster.close()
    for case in ["python_loop", "sweep_threads_1"] + [c for c in best if c not in ("python_loop", "sweep_threads_1")]:
        extra = {}
        if case in ratios:
            extra["speedup_vs_1_thread_median"] = statistics.median(ratios[case])
            extra["speedup_per_round"] = [round(r, 3) for r in ratios[case]]
        if case in startup:
            extra["startup_s"] = startup[case]
        report(case, best[case], **extra)
    end = {"case": "machine_end", "load_avg_1min": os.getloadavg()[0]}
    print(json.dumps(end) if a.json else f"load average at the end {end['load_avg_1min']:.2f}")


if __name__ == "__main__":
    main()
