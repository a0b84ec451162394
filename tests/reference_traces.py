"""Reference traces: short runs of every law on the paper scenario and a small sweep, saved
to tests/data/ from the code as it was before the one-source-of-truth refactor, so that
tests/test_reference_traces.py can show that the refactor changed no result bit.

Regenerate only when a change of results is intended:  python tests/reference_traces.py
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import shipbs

DATA = Path(__file__).resolve().parent / "data"
TRACES = DATA / "reference_traces.npz"
SWEEP_TABLE = DATA / "reference_sweep.csv"

# name -> simulate() keyword arguments, on the paper scenario.
CASES = {
    "traditional": dict(controller="traditional"),
    "singular": dict(controller="singular"),
    "nonsingular": dict(controller="nonsingular"),
    "paper_literal": dict(controller="paper_literal"),
    "nonsingular_noise_limits_explicit": dict(
        controller="nonsingular",
        noise_std=1e-3,
        seed=7,
        noise_generator="standard",  # the saved trace's stream (the default was "standard" then)
        discretization="explicit",
        limits={"magnitude": [3.0, 3.0, 1.0], "rate": 50.0},
        substeps=2,
    ),
}
DURATION, DECIMATION = 10.0, 100
SWEEP = dict(
    base={"duration": 3.0, "decimation": 10},
    grid={"controller": ["traditional", "singular", "nonsingular"]},
    random={"plant_M_scale": ("uniform", 0.8, 1.2), "s1": ("choice", [0.8, 1.0])},
    samples=2,
    seed=3,
    after=1.0,
    workers=1,
    progress=False,
)


def run_case(name: str) -> shipbs.SimulationResult:
    kwargs = dict(CASES[name])
    return shipbs.simulate(
        shipbs.paper_scenario(), kwargs.pop("controller"), duration=DURATION, decimation=DECIMATION, **kwargs
    )


def sweep_rows() -> list[list[str]]:
    """The small sweep's table as text (floats as repr: exact), without the wall time."""
    table = shipbs.sweep(**SWEEP).table
    names = [n for n in table.dtype.names if n != "wall_s"]
    rows = [names]
    for row in table[names].tolist():
        rows.append([repr(v) if isinstance(v, float) else str(v) for v in row])
    return rows


def main() -> None:
    DATA.mkdir(exist_ok=True)
    arrays = {}
    for name in CASES:
        r = run_case(name)
        for field in ("t", "status") + shipbs.results.VECTOR_FIELDS:
            arrays[f"{name}/{field}"] = getattr(r, field)
    np.savez_compressed(TRACES, **arrays)
    with open(SWEEP_TABLE, "w", newline="") as f:
        csv.writer(f).writerows(sweep_rows())


if __name__ == "__main__":
    main()
