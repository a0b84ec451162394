"""Monte Carlo throughput: samples per second per core of shipbs.simulate, simulate_many and
sweep against the raw C++ closed loop (bench/throughput.cpp) measured in the same session.

Cases (runs of the paper scenario shortened to --duration s, nonsingular, dt = 1 ms, RK4,
measurement noise 1e-4 on every component, k2 varied per run):
  raw C++            shipbs_throughput: one loop after another, scored while running
  simulate+summarize a Python loop of shipbs.simulate (full logs) + metrics.summarize: the
                     path a sweep took before it scored in C++
  simulate_many      one call, no logs, 1 and 2 C++ threads
  sweep              shipbs.sweep on its thread pool, 1 and 2 workers
each for the standard and the ziggurat noise generator. Then: three 300 s runs with default
(full) logs from Python against the same in C++, and the 1002-run robustness study
(examples/sweep_robustness.toml, 2 workers).

--composed: only the composed runs (docs/benchmarks.md, "Composed runs"): the pose at 50 Hz
into the EKF, the law with the lab's tau box and command filter, CyberShip II's actuators,
(50)/50, a current and waves, on the paper's trajectory; simulate_many on 1 thread against
`shipbs_throughput --composed`, the same runs (their checksums, the summed position RMS,
must agree).

The machine is shared: every case is timed --repeat times, interleaved with the raw C++
loop, and reported as the median of its CPU time per sample (process CPU time of all
threads, which other jobs' load inflates much less than wall time) and the median of its
per-round ratio to the raw loop of the same round. Wall times and the load average are
reported alongside.

    python bench/bench_batch.py [--runs 20] [--duration 30] [--repeat 3] [--json] [--smoke]
                                [--throughput build/release/bench/shipbs_throughput]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import time
from pathlib import Path

import shipbs
from shipbs import metrics
from shipbs.sweep import sweep
from shipbs.sweep.config import load

ROOT = Path(__file__).resolve().parents[1]
NOISE = 1e-4


# The noise generator and integrator of each configuration.
CONFIGS = {"standard": ("standard", "rk4"), "ziggurat": ("ziggurat", "rk4")}


def raw(
    binary: str,
    runs: int,
    duration: float,
    config: str,
    threads: int = 1,
    logs: str = "metrics",
    composed: bool = False,
) -> dict:
    noise, integrator = CONFIGS.get(config, (config, "rk4"))
    out = subprocess.run(
        [
            *([binary, "--composed"] if composed else [binary]),
            "--runs",
            str(runs),
            "--duration",
            str(duration),
            "--noise",
            noise,
            "--std",
            str(NOISE),
            "--threads",
            str(threads),
            "--logs",
            logs,
            "--integrator",
            integrator,
            "--json",
        ],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    r = json.loads(out.strip().splitlines()[-1])
    return {"wall_s": r["wall_s"], "cpu_s": r["cpu_s"], "samples": r["samples"], "checksum": r["checksum"]}


def timed(fn) -> dict:
    w0, c0 = time.perf_counter(), time.process_time()
    samples = fn()
    return {"wall_s": time.perf_counter() - w0, "cpu_s": time.process_time() - c0, "samples": samples}


def scenarios(n: int, duration: float, config: str) -> list:
    sc = shipbs.paper_scenario()
    gen, integrator = CONFIGS[config]
    return [
        (
            sc.replace(gains=sc.gains.replace(k2=100.0 + 40.0 * i / n)),
            dict(duration=duration, noise_std=NOISE, seed=i, noise_generator=gen, integrator=integrator),
        )
        for i in range(n)
    ]


def composed_runs(n: int, duration: float) -> list:
    """The runs of `shipbs_throughput --composed` (bench/throughput.cpp), as simulate_many takes them."""
    sc = shipbs.paper_scenario().replace(
        disturbance="paper_lab", limits={"magnitude": [8.0, 3.0, 2.0], "bandwidth": 10.0}, actuators=True
    )
    env = shipbs.Environment(
        current_speed=0.05, current_direction=0.5, wave_spectrum="jonswap", wave_significant_height=2.5
    )
    common = dict(
        duration=duration,
        sensor={"pose": {"rate": 50.0, "noise_std": 1e-3, "delay": 5}},
        estimator="ekf",
        environment=env,
    )
    return [(sc.replace(gains=sc.gains.replace(k2=100.0 + 40.0 * i / n)), dict(common, seed=i)) for i in range(n)]


def composed_case(binary: str, n: int, duration: float, repeat: int, emit) -> None:
    """simulate_many (1 thread) against the raw C++ loop over the same composed runs, interleaved."""
    runs = composed_runs(n, duration)
    pairs = []
    for _ in range(repeat):
        base = raw(binary, n, duration, "none", composed=True)
        scored: list = []

        def many() -> int:
            scored[:] = shipbs.simulate_many(runs, threads=1)
            return sum(x.summary["samples"] for x in scored)

        r = timed(many)
        r["checksum"] = sum(x.metrics["rms_pos_m"] for x in scored)
        pairs.append((r, base))
    ns = [1e9 * r["cpu_s"] / r["samples"] for r, _ in pairs]
    raw_ns = [1e9 * b["cpu_s"] / b["samples"] for _, b in pairs]
    emit(
        "composed/simulate_many_1",
        cpu_ns_per_sample=statistics.median(ns),
        raw_cpp_cpu_ns_per_sample=statistics.median(raw_ns),
        rate_vs_raw_cpp=statistics.median(b / r for r, b in zip(ns, raw_ns)),
        checksum_relative_difference=abs(pairs[0][0]["checksum"] / pairs[0][1]["checksum"] - 1.0),
        wall_s=statistics.median(r["wall_s"] for r, _ in pairs),
        raw_cpp_wall_s=statistics.median(b["wall_s"] for _, b in pairs),
    )


def simulate_loop(runs: list) -> int:
    samples = 0
    for sc, kw in runs:
        r = shipbs.simulate(sc, **kw)
        metrics.summarize(r)
        samples += r.summary["samples"]
    return samples


def simulate_many(runs: list, threads: int) -> int:
    return sum(r.summary["samples"] for r in shipbs.simulate_many(runs, threads=threads))


def sweep_case(n: int, duration: float, config: str, workers: int) -> int:
    gen, integrator = CONFIGS[config]
    res = sweep(
        base={
            "duration": duration,
            "controller": "nonsingular",
            "noise_std": NOISE,
            "noise_generator": gen,
            "integrator": integrator,
        },
        random={"k2": ("uniform", 100, 140), "seed": ("integers", 0, 10**6)},
        samples=n,
        seed=1,
        workers=workers,
        progress=False,
    )
    assert (res["outcome"] == "ok").all()
    return int(res["steps"].sum())


class _OldScored:
    """simulate + metrics.summarize on the full log: a sweep run before simulate_many."""

    def __init__(self, result, after: float) -> None:
        self.metrics, self.summary = metrics.summarize(result, after=after), result.summary
        self.last_t, self.trace = float(result.t[-1]), result


def _old_simulate_scored(scenario, kwargs, keep_trace, after):
    r = _OldScored(shipbs.simulate(scenario, **kwargs), after)
    if keep_trace is not True:
        r.trace = None  # (only timed: "failed" traces are not kept here)
    return r


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--smoke", action="store_true", help="tiny counts: checks that every case works")
    ap.add_argument("--throughput", default=str(ROOT / "build/release/bench/shipbs_throughput"))
    ap.add_argument("--no-study", action="store_true", help="skip the 1002-run robustness study")
    ap.add_argument("--study-only", action="store_true", help="only the robustness study")
    ap.add_argument("--composed", action="store_true", help="only the composed runs against the raw C++ loop")
    ap.add_argument(
        "--old-path",
        action="store_true",
        help="also the study on the previous sweep path (full logs + metrics.summarize per run)",
    )
    a = ap.parse_args()
    n, dur = (2, 0.2) if a.smoke else (a.runs, a.duration)
    repeat = 1 if a.smoke else a.repeat
    rows: list[dict] = []

    def emit(case: str, **values) -> None:
        row = {"case": case, **values}
        rows.append(row)
        if a.json:
            print(json.dumps(row), flush=True)
        else:
            text = "  ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in values.items())
            print(f"{case:<28} {text}", flush=True)

    emit("machine", cpus=os.cpu_count(), load_avg_1min=os.getloadavg()[0], runs=n, duration_s=dur)
    shipbs.simulate(duration=0.1)  # lazy imports, first-call costs
    if a.composed:
        composed_case(a.throughput, n, dur, repeat, emit)
        emit("machine_end", load_avg_1min=os.getloadavg()[0])
        return
    for gen in [] if a.study_only else CONFIGS:
        runs = scenarios(n, dur, gen)
        cases = {
            "simulate+summarize": lambda: timed(lambda: simulate_loop(runs)),
            "simulate_many_1": lambda: timed(lambda: simulate_many(runs, 1)),
            "simulate_many_2": lambda: timed(lambda: simulate_many(runs, 2)),
            "sweep_1": lambda: timed(lambda: sweep_case(n, dur, gen, 1)),
            "sweep_2": lambda: timed(lambda: sweep_case(n, dur, gen, 2)),
            "raw_cpp_2": lambda: raw(a.throughput, n, dur, gen, threads=2),
        }
        per: dict[str, list] = {c: [] for c in ["raw_cpp_1", *cases]}
        for _ in range(repeat):
            for case, fn in cases.items():
                base = raw(a.throughput, n, dur, gen)  # the raw loop of this round
                per["raw_cpp_1"].append((base, base))
                per[case].append((fn(), base))
        for case, pairs in per.items():
            ns = [1e9 * r["cpu_s"] / r["samples"] for r, _ in pairs]
            ratio = [(b["cpu_s"] / b["samples"]) / (r["cpu_s"] / r["samples"]) for r, b in pairs]
            emit(
                f"{gen}/{case}",
                cpu_ns_per_sample=statistics.median(ns),
                rate_vs_raw_cpp=statistics.median(ratio),
                samples_per_s_per_core=1e9 / statistics.median(ns),
                wall_s=statistics.median(r["wall_s"] for r, _ in pairs),
            )
        two = [r for r, _ in per["simulate_many_2"]]
        one = [r for r, _ in per["simulate_many_1"]]
        emit(
            f"{gen}/scaling_1_to_2_threads",
            simulate_many_wall_speedup=statistics.median(o["wall_s"] / t["wall_s"] for o, t in zip(one, two)),
            sweep_wall_speedup=statistics.median(
                o["wall_s"] / t["wall_s"] for (o, _), (t, _) in zip(per["sweep_1"], per["sweep_2"])
            ),
            raw_cpp_wall_speedup=statistics.median(b["wall_s"] / r["wall_s"] for r, b in per["raw_cpp_2"]),
        )

    # three 300 s runs with the default (full) logs
    long_dur = 3.0 if a.smoke else 300.0
    py, cpp = [], []
    for _ in range(0 if a.study_only else repeat):
        cpp.append(raw(a.throughput, 3, long_dur, "none", logs="full"))
        py.append(timed(lambda: sum(shipbs.simulate(duration=long_dur).summary["samples"] for _ in range(3))))
    if py:
        emit(
            "three_300s_runs_full_logs",
            python_wall_s=statistics.median(r["wall_s"] for r in py),
            python_cpu_s=statistics.median(r["cpu_s"] for r in py),
            cpp_wall_s=statistics.median(r["wall_s"] for r in cpp),
            cpp_cpu_s=statistics.median(r["cpu_s"] for r in cpp),
            python_over_cpp_cpu=statistics.median(p["cpu_s"] / c["cpu_s"] for p, c in zip(py, cpp)),
            python_over_cpp_wall=statistics.median(p["wall_s"] / c["wall_s"] for p, c in zip(py, cpp)),
        )

    if not a.no_study:
        kwargs, _ = load(ROOT / "examples/sweep_robustness.toml")
        configs = dict(CONFIGS, old_path=("standard", "rk4")) if a.old_path else CONFIGS
        for gen, (noise, integrator) in configs.items():
            kw = dict(kwargs, base={**kwargs.get("base", {}), "noise_generator": noise, "integrator": integrator})
            if a.smoke:
                kw.update(samples=2, keep=[0], base={**kw["base"], "duration": 0.2})
            load0 = os.getloadavg()[0]
            if gen == "old_path":  # what a sweep run did before it was scored in C++
                from shipbs.sweep import run as sweep_run

                kept, sweep_run.simulate_scored = sweep_run.simulate_scored, _old_simulate_scored
            r = timed(lambda: int(sweep(**kw, workers=2, progress=False)["steps"].sum()))
            if gen == "old_path":
                sweep_run.simulate_scored = kept
            emit(
                f"robustness_study_{gen}",
                wall_s=r["wall_s"],
                cpu_s=r["cpu_s"],
                samples=r["samples"],
                cpu_ns_per_sample=1e9 * r["cpu_s"] / r["samples"],
                load_before=load0,
                load_after=os.getloadavg()[0],
            )
    emit("machine_end", load_avg_1min=os.getloadavg()[0])


if __name__ == "__main__":
    main()
