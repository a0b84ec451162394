"""bench/bench_batch.py and shipbs_throughput in smoke mode: every case runs and reports
well-formed numbers (no speed is asserted: docs/benchmarks.md has the measurements)."""

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BINARY = Path(os.environ.get("SHIPBS_THROUGHPUT_BIN", ROOT / "build/release/bench/shipbs_throughput"))


def test_bench_batch_smoke():
    if not BINARY.exists():
        if os.environ.get("CI"):
            pytest.fail(f"{BINARY} not built (scripts/test.sh builds it)")
        pytest.skip("shipbs_throughput not built: set SHIPBS_THROUGHPUT_BIN or build the bench targets")
    out = subprocess.run(
        [sys.executable, str(ROOT / "bench/bench_batch.py"), "--smoke", "--json", "--throughput", str(BINARY)],
        capture_output=True,
        text=True,
        timeout=600,
        check=True,
    )
    rows = [json.loads(line) for line in out.stdout.splitlines() if line.startswith("{")]
    cases = {r["case"] for r in rows}
    for gen in ("standard", "ziggurat"):
        for case in (
            "raw_cpp_1",
            "raw_cpp_2",
            "simulate+summarize",
            "simulate_many_1",
            "simulate_many_2",
            "sweep_1",
            "sweep_2",
        ):
            row = next(r for r in rows if r["case"] == f"{gen}/{case}")
            assert row["cpu_ns_per_sample"] > 0 and math.isfinite(row["rate_vs_raw_cpp"]), row
        assert f"{gen}/scaling_1_to_2_threads" in cases
        assert f"robustness_study_{gen}" in cases
    three = next(r for r in rows if r["case"] == "three_300s_runs_full_logs")
    assert three["python_cpu_s"] > 0 and three["cpp_cpu_s"] > 0


def test_bench_batch_composed_smoke():
    """--composed: simulate_many and `shipbs_throughput --composed` run the same composed runs
    (their summed position RMS agrees), and the ratio is reported."""
    if not BINARY.exists():
        if os.environ.get("CI"):
            pytest.fail(f"{BINARY} not built (scripts/test.sh builds it)")
        pytest.skip("shipbs_throughput not built: set SHIPBS_THROUGHPUT_BIN or build the bench targets")
    out = subprocess.run(
        [sys.executable, str(ROOT / "bench/bench_batch.py"), "--composed", "--smoke", "--json"]
        + ["--throughput", str(BINARY)],
        capture_output=True,
        text=True,
        timeout=600,
        check=True,
    )
    rows = [json.loads(line) for line in out.stdout.splitlines() if line.startswith("{")]
    row = next(r for r in rows if r["case"] == "composed/simulate_many_1")
    assert row["cpu_ns_per_sample"] > 0 and row["raw_cpp_cpu_ns_per_sample"] > 0, row
    assert math.isfinite(row["rate_vs_raw_cpp"]), row
    assert row["checksum_relative_difference"] <= 1e-12, row
