"""Smoke runs of the benchmarks: tiny counts, no timing assertions.

Checks the output format (every JSON line parses, every case is present, percentiles are
ordered) and that the plain-NumPy baseline computes the same closed loop as shipbs.
The C++ binary is found through $SHIPBS_LATENCY_BIN or build/release/bench/shipbs_latency
(scripts/test.sh builds it there before running pytest).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

CPP_CASES = {
    "vessel_dynamics",
    "ftdo_step_implicit",
    "ftdo_step_explicit",
    "levant_step_implicit",
    "levant_step_explicit",
    "compensator_step_implicit",
    "compensator_step_explicit",
    "controller_traditional",
    "controller_singular",
    "controller_nonsingular",
    "controller_nonsingular_robust",
    "controller_nonsingular_robust_filtered",
    "controller_paper_literal",
    "rk4_step",
    "closed_loop_sample_traditional",
    "closed_loop_sample_singular",
    "closed_loop_sample_nonsingular",
    "closed_loop_sample_composed",
    "ekf_step_pose_1khz",
    "ekf_step_pose_50hz",
    "passive_observer_step_1khz",
    "passive_observer_step_50hz",
    "closed_loop_sample_nonsingular_noise_standard",
    "closed_loop_sample_nonsingular_noise_ziggurat",
    "noise_6_draws_standard",
    "noise_6_draws_ziggurat",
    "sig_gamma_6_pow",
    "sig_gamma_6_fixed_power",
    "allocation_pseudo_inverse",
    "allocation_box_small_tau",
    "allocation_box_large_tau",
    "actuator_system_step",
}
PY_CASES = {
    "machine",
    "simulate",
    "simulate_all_three",
    "numpy_loop",
    "scipy_solve_ivp",
    "python_step",
    "python_call_floor",
    "duration_scaling",
    "decimation",
    "machine_end",
}
CONTROLLERS = {"traditional", "singular", "nonsingular"}


def json_lines(stdout: str) -> list[dict]:
    lines = [ln for ln in stdout.splitlines() if ln.strip()]
    assert lines, "no output"
    return [json.loads(ln) for ln in lines]  # --json: every line is JSON


def latency_binary() -> Path | None:
    env = os.environ.get("SHIPBS_LATENCY_BIN")
    if env:
        return Path(env)
    p = ROOT / "build" / "release" / "bench" / "shipbs_latency"
    return p if p.exists() else None


def test_cpp_latency_smoke() -> None:
    binary = latency_binary()
    if binary is None:
        if os.environ.get("CI"):
            pytest.fail("build/release/bench/shipbs_latency not built (scripts/test.sh builds it)")
        pytest.skip("C++ latency benchmark not built: set SHIPBS_LATENCY_BIN or run scripts/test.sh")
    proc = subprocess.run([str(binary), "--smoke", "--json"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    records = json_lines(proc.stdout)
    assert {r["case"] for r in records} == CPP_CASES
    assert len(records) == len(CPP_CASES)
    for r in records:
        assert r["bench"] == "shipbs_latency"
        assert r["n"] == 200
        values = [r[k] for k in ("min_ns", "median_ns", "p99_ns", "p999_ns", "max_ns")]
        assert all(math.isfinite(v) and v >= 0.0 for v in values), r
        assert values == sorted(values), f"order statistics out of order: {r}"
        assert r["min_ns"] <= r["mean_ns"] <= r["max_ns"]
        assert r["tsc_ghz"] > 0.0


def test_cpp_latency_rejects_bad_arguments() -> None:
    binary = latency_binary()
    if binary is None:
        if os.environ.get("CI"):
            pytest.fail("build/release/bench/shipbs_latency not built (scripts/test.sh builds it)")
        pytest.skip("C++ latency benchmark not built: set SHIPBS_LATENCY_BIN or run scripts/test.sh")
    proc = subprocess.run([str(binary), "--bogus"], capture_output=True, text=True, timeout=30)
    assert proc.returncode == 2 and "--bogus" in proc.stderr


@pytest.mark.slow
def test_python_bench_smoke() -> None:
    proc = subprocess.run(
        [sys.executable, str(ROOT / "bench" / "bench_python.py"), "--smoke", "--json"],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr
    records = json_lines(proc.stdout)
    assert {r["case"] for r in records} == PY_CASES
    assert all(r["bench"] == "shipbs_python" for r in records)
    by_case: dict[str, list[dict]] = {}
    for r in records:
        by_case.setdefault(r["case"], []).append(r)
    assert {r["controller"] for r in by_case["simulate"]} == CONTROLLERS
    assert {r["controller"] for r in by_case["python_step"]} == CONTROLLERS
    for r in by_case["simulate"] + by_case["duration_scaling"] + by_case["decimation"]:
        assert r["median_s"] > 0.0 and math.isfinite(r["ns_per_sample"])
    # The NumPy baseline is an independent implementation of the same loop: it must agree
    # with shipbs to round-off (the singular law amplifies it only near z1_i = 0).
    numpy_runs = {r["controller"]: r for r in by_case["numpy_loop"]}
    assert set(numpy_runs) == CONTROLLERS
    for c, r in numpy_runs.items():
        assert r["max_abs_eta_diff_m"] <= 1e-9, (c, r["max_abs_eta_diff_m"])
        assert r["ratio"] > 0.0
    # Continuous (solve_ivp) against sampled-data loop at h = 1 ms: close, not equal.
    (sp,) = by_case["scipy_solve_ivp"]
    assert 0.0 < sp["max_abs_eta_diff_m"] < 1e-3 and sp["nfev"] > 0
