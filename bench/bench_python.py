"""Whole-scenario speed from Python, all timed in this one process.

  1. shipbs.simulate, the 300 s paper scenario at h = 1 ms, per controller (median of runs);
  2. the same closed loop in plain NumPy (tests/reference_numpy.py, the test oracle: a fixed-step Python loop) over a
     shorter run, scaled to 300 s (a fixed-step loop costs the same per sample throughout),
     with its agreement with shipbs over that run as the check that it is the same loop;
  3. scipy.integrate.solve_ivp with a Python RHS for the traditional controller
     (scipy_baseline.py; true d, the smooth loop) against shipbs in the same mode;
  4. the cost of one Controller.step() call from Python (the binding overhead);
  5. simulate time against the duration (30, 300, 3000 s) and the logging decimation.

Prints tables and one JSON line per measurement (lines starting with '{').

    python bench/bench_python.py              # about 2-3 minutes on 2 cores
    python bench/bench_python.py --smoke      # seconds; tiny runs, the numbers mean nothing
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Callable

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import reference_numpy  # noqa: E402  (the one plain-NumPy model of the loop: the baseline)
import scipy_baseline  # noqa: E402
import shipbs  # noqa: E402

CONTROLLERS = ("traditional", "singular", "nonsingular")


def timed(fn: Callable[[], object], repeat: int) -> tuple[float, list[float], object, float]:
    """Median wall time of `repeat` calls (after gc), all the wall times, the last result and
    the median CPU time of this process (less sensitive to other jobs on a shared machine)."""
    times, cpu, result = [], [], None
    for _ in range(repeat):
        gc.collect()
        c0, t0 = time.process_time(), time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(times), times, result, statistics.median(cpu)


class Report:
    def __init__(self, json_only: bool) -> None:
        self.json_only = json_only
        self.lines: list[str] = []

    def text(self, s: str = "") -> None:
        if not self.json_only:
            print(s, flush=True)

    def record(self, case: str, **values: object) -> None:
        line = json.dumps({"bench": "shipbs_python", "case": case, **values})
        self.lines.append(line)
        if self.json_only:
            print(line, flush=True)

    def finish(self) -> None:
        if not self.json_only:
            print()
            for line in self.lines:
                print(line)


def machine() -> dict[str, object]:
    info: dict[str, object] = {
        "python": platform.python_version(),
        "numpy": np.__version__,
        "shipbs": shipbs.__version__,
        "cpus": os.cpu_count(),
        "load_average": [round(x, 2) for x in os.getloadavg()],
    }
    try:
        import scipy

        info["scipy"] = scipy.__version__
    except ImportError:
        pass
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, timeout=10).stdout
        info["cpu"] = next((ln.split(":", 1)[1].strip() for ln in out.splitlines() if ln.startswith("Model name")), "")
    except (OSError, subprocess.SubprocessError):
        info["cpu"] = platform.processor()
    return info


def bench_simulate(rep: Report, sc, duration: float, repeat: int) -> tuple[dict[str, float], dict[str, float]]:
    """Full logs (every field, every sample), then the same runs logging every 10th sample."""
    n = int(round(duration / 1e-3)) + 1
    results = {}
    for decimation in (1, 10):
        rep.text(
            f"## shipbs.simulate, paper scenario, {duration:g} s at h = 1 ms, RK4, every field logged "
            f"every {decimation} sample(s) (median of {repeat})"
        )
        rep.text(f"{'controller':<14} {'median s':>10} {'cpu s':>10} {'ns/sample':>10}")
        medians, cpus = {}, {}
        for c in CONTROLLERS:
            med, times, _, cpu = timed(lambda: shipbs.simulate(sc, c, duration=duration, decimation=decimation), repeat)
            medians[c], cpus[c] = med, cpu
            rep.text(f"{c:<14} {med:>10.4f} {cpu:>10.4f} {med / n * 1e9:>10.0f}")
            rep.record(
                "simulate",
                controller=c,
                duration_s=duration,
                decimation=decimation,
                median_s=med,
                times_s=times,
                cpu_s=cpu,
                ns_per_sample=med / n * 1e9,
            )
        total = sum(medians.values())
        rep.text(f"{'all three':<14} {total:>10.4f} {sum(cpus.values()):>10.4f}   (target <= 0.5 s for 300 s)")
        rep.record(
            "simulate_all_three",
            duration_s=duration,
            decimation=decimation,
            total_median_s=total,
            total_cpu_s=sum(cpus.values()),
        )
        results[decimation] = (medians, cpus)
    return results[1]


def bench_numpy(
    rep: Report,
    sc,
    np_duration: float,
    full_duration: float,
    repeat: int,
    shipbs_full: dict[str, float],
    shipbs_cpu: dict[str, float],
) -> None:
    scale = full_duration / np_duration
    rep.text(
        f"\n## plain NumPy loop (tests/reference_numpy.py) over {np_duration:g} s, scaled x{scale:g} "
        f"to {full_duration:g} s (median of {repeat})"
    )
    rep.text(
        f"{'controller':<14} {'numpy s':>10} {'-> scaled':>10} {'shipbs s':>10} {'ratio':>8} "
        f"{'cpu ratio':>10} {'same-run ratio':>15} {'max|d eta| m':>13}"
    )
    for c in CONTROLLERS:
        med, times, log, cpu = timed(lambda: reference_numpy.simulate(c, np_duration), repeat)
        eta_np = log["eta"]
        short, _, res, _ = timed(lambda: shipbs.simulate(sc, c, duration=np_duration), max(repeat, 3))
        diff = float(np.max(np.abs(eta_np - res.eta)))
        ratio, cpu_ratio = med * scale / shipbs_full[c], cpu * scale / shipbs_cpu[c]
        rep.text(
            f"{c:<14} {med:>10.3f} {med * scale:>10.1f} {shipbs_full[c]:>10.4f} {ratio:>7.0f}x "
            f"{cpu_ratio:>9.0f}x {med / short:>14.0f}x {diff:>13.1e}"
        )
        rep.record(
            "numpy_loop",
            controller=c,
            duration_s=np_duration,
            median_s=med,
            times_s=times,
            cpu_s=cpu,
            scaled_to_s=full_duration,
            scaled_s=med * scale,
            shipbs_s=shipbs_full[c],
            ratio=ratio,
            shipbs_cpu_s=shipbs_cpu[c],
            cpu_ratio=cpu_ratio,
            shipbs_same_duration_s=short,
            same_duration_ratio=med / short,
            max_abs_eta_diff_m=diff,
        )
    rep.text(
        "  (ratio: scaled NumPy wall time / shipbs 300 s wall time; cpu ratio: the same in process CPU"
        " time; same-run ratio: both over the short run; target >= 200x)"
    )


def bench_scipy(rep: Report, sc, duration: float, repeat: int, observer_duration: float) -> None:
    rep.text(
        f"\n## scipy.integrate.solve_ivp (RK45, rtol 1e-8, atol 1e-10, Python RHS), traditional (46), "
        f"true d, {duration:g} s (median of {repeat})"
    )
    med, times, (_, eta_sp, sol), _ = timed(lambda: scipy_baseline.simulate(duration), repeat)
    short, _, res, _ = timed(
        lambda: shipbs.simulate(sc, "traditional", duration=duration, use_true_disturbance=True), max(repeat, 3)
    )
    diff = float(np.max(np.abs(eta_sp - res.eta)))
    rep.text(
        f"solve_ivp {med:.3f} s ({sol.nfev} RHS calls); shipbs.simulate (use_true_disturbance) "
        f"{short:.4f} s; ratio {med / short:.0f}x; max |eta_scipy - eta_shipbs| = {diff:.1e} m "
        "(continuous vs sampled-data loop)"
    )
    rep.record(
        "scipy_solve_ivp",
        controller="traditional",
        duration_s=duration,
        median_s=med,
        times_s=times,
        nfev=int(sol.nfev),
        shipbs_s=short,
        ratio=med / short,
        max_abs_eta_diff_m=diff,
        with_observer=False,
    )
    if observer_duration > 0:
        t0 = time.perf_counter()
        _, _, sol = scipy_baseline.simulate(observer_duration, with_observer=True)
        el = time.perf_counter() - t0
        rep.text(f"with the FTDO's sign() in the RHS: {observer_duration:g} s took {el:.1f} s, {sol.nfev} RHS calls")
        rep.record(
            "scipy_solve_ivp",
            controller="traditional",
            duration_s=observer_duration,
            median_s=el,
            nfev=int(sol.nfev),
            with_observer=True,
        )


def bench_step(rep: Report, sc, n_calls: int) -> None:
    """Controller.step from Python on inputs recorded from a paper-scenario run."""
    n = min(n_calls, 20000)
    res = shipbs.simulate(sc, "nonsingular", duration=(n - 1) * 1e-3)
    refs = [reference_numpy.paper_reference(t) for t in res.t]
    args = [(res.eta[k], res.nu[k], refs[k][0], refs[k][1], refs[k][2]) for k in range(len(res.t))]
    rep.text(f"\n## one Controller.step() call from Python ({n_calls} calls, numpy float64 inputs)")
    rep.text(f"{'call':<34} {'median ns':>10} {'p99 ns':>10}")
    batch = 100

    def per_call(fn: Callable[[int], object]) -> tuple[float, float]:
        samples = []
        done = 0
        while done < n_calls:
            t0 = time.perf_counter_ns()
            for i in range(done, done + batch):
                fn(i)
            samples.append((time.perf_counter_ns() - t0) / batch)
            done += batch
        samples.sort()
        return statistics.median(samples), samples[min(len(samples) - 1, int(0.99 * len(samples)))]

    for c in CONTROLLERS:
        ctrl = shipbs.make_controller(c)
        ctrl.reset()
        step = ctrl.step
        med, p99 = per_call(lambda i: step(*args[i % n], 1e-3))
        rep.text(f"{'Controller.step, ' + c:<34} {med:>10.0f} {p99:>10.0f}")
        rep.record("python_step", controller=c, calls=n_calls, batch=batch, median_ns=med, p99_ns=p99)
    floor_med, floor_p99 = per_call(lambda i: shipbs.ssa(0.1))
    rep.text(f"{'shipbs.ssa(0.1) (floor: any call)':<34} {floor_med:>10.0f} {floor_p99:>10.0f}")
    rep.record("python_call_floor", function="shipbs.ssa", calls=n_calls, median_ns=floor_med, p99_ns=floor_p99)
    rep.text(
        f"  (per-call times of batches of {batch}; compare the C++ latency of the same step, bench/shipbs_latency)"
    )


def bench_scaling(
    rep: Report, sc, durations: list[float], decimations: list[int], dec_duration: float, repeat: int
) -> None:
    rep.text(f"\n## simulate time against duration, nonsingular (median of {repeat}; 3000 s once)")
    rep.text(f"{'duration s':>10} {'decimation':>10} {'median s':>10} {'cpu s':>10} {'ns/sample':>10}")
    for dec in (1, 100):
        for d in durations:
            r = 1 if d >= 3000 else repeat
            med, times, _, cpu = timed(lambda: shipbs.simulate(sc, "nonsingular", duration=d, decimation=dec), r)
            n = int(round(d / 1e-3)) + 1
            rep.text(f"{d:>10g} {dec:>10d} {med:>10.4f} {cpu:>10.4f} {med / n * 1e9:>10.0f}")
            rep.record(
                "duration_scaling",
                controller="nonsingular",
                duration_s=d,
                decimation=dec,
                median_s=med,
                times_s=times,
                cpu_s=cpu,
                ns_per_sample=med / n * 1e9,
            )
    rep.text(f"\n## simulate time against logging decimation, nonsingular, {dec_duration:g} s (median of {repeat})")
    rep.text(f"{'decimation':>10} {'median s':>10} {'cpu s':>10} {'ns/sample':>10}")
    n = int(round(dec_duration / 1e-3)) + 1
    for dec in decimations:
        med, times, _, cpu = timed(
            lambda: shipbs.simulate(sc, "nonsingular", duration=dec_duration, decimation=dec), repeat
        )
        rep.text(f"{dec:>10d} {med:>10.4f} {cpu:>10.4f} {med / n * 1e9:>10.0f}")
        rep.record(
            "decimation",
            controller="nonsingular",
            duration_s=dec_duration,
            decimation=dec,
            median_s=med,
            times_s=times,
            cpu_s=cpu,
            ns_per_sample=med / n * 1e9,
        )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help="tiny runs for tests (numbers mean nothing)")
    ap.add_argument("--json", action="store_true", help="JSON lines only")
    ap.add_argument("--repeat", type=int, default=5, help="runs per shipbs timing (median)")
    ap.add_argument("--numpy-duration", type=float, default=10.0, help="simulated seconds of the NumPy loop")
    ap.add_argument(
        "--scipy-observer-duration",
        type=float,
        default=0.0,
        help="also run solve_ivp with the FTDO in the RHS for this long (slow: minutes per second)",
    )
    a = ap.parse_args(argv)
    for name in ("repeat",):
        if getattr(a, name) < 1:
            ap.error(f"--{name} must be >= 1")
    if a.numpy_duration <= 0:
        ap.error("--numpy-duration must be > 0")
    if a.smoke:
        full, np_dur, sp_dur, rep_n, np_rep, calls = 0.2, 0.02, 0.2, 1, 1, 200
        durations, decimations, dec_dur = [0.03, 0.3], [1, 10], 0.2
    else:
        full, np_dur, sp_dur, rep_n, np_rep, calls = 300.0, a.numpy_duration, 300.0, a.repeat, 3, 100000
        durations, decimations, dec_dur = [30.0, 300.0, 3000.0], [1, 10, 100, 1000], 300.0
    rep = Report(a.json)
    info = machine()
    rep.text(f"shipbs Python benchmarks{' (SMOKE: tiny runs)' if a.smoke else ''}; {json.dumps(info)}\n")
    rep.record("machine", smoke=a.smoke, **info)
    sc = shipbs.paper_scenario()
    shipbs.simulate(sc, "nonsingular", duration=0.1)  # import and first-call costs out of the timings
    full_medians, full_cpu = bench_simulate(rep, sc, full, rep_n)
    bench_numpy(rep, sc, np_dur, full, np_rep, full_medians, full_cpu)
    bench_scipy(rep, sc, sp_dur, 1 if a.smoke else 3, 0.0 if a.smoke else a.scipy_observer_duration)
    bench_step(rep, sc, calls)
    bench_scaling(rep, sc, durations, decimations, dec_dur, rep_n)
    rep.record("machine_end", load_average=[round(x, 2) for x in os.getloadavg()])
    rep.finish()
    return 0


if __name__ == "__main__":
    sys.exit(main())
