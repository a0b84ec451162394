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

Modules (each imports only those above it):

    fields   the fields a run can vary, their value kinds, apply_fields()
    plan     grid x random draws (DISTRIBUTIONS) -> the list of runs, counted and checked first
    journal  finished runs appended to a JSON-lines file as they finish (resume)
    run      run_task(): one run, simulated and reduced to its metrics
    table    SweepResult and how its table is built
    runner   sweep(): the runs on an executor
    config   the TOML description, checked before anything runs
    plots    summary figures of a SweepResult (needs matplotlib)
    command  `shipbs sweep CONFIG.toml --out DIR`
"""

from __future__ import annotations

from .command import add_arguments, main
from .fields import FIELDS
from .plan import DISTRIBUTIONS, MAX_RUNS
from .run import OUTCOMES
from .runner import sweep
from .table import SweepResult

__all__ = ["DISTRIBUTIONS", "FIELDS", "MAX_RUNS", "OUTCOMES", "SweepResult", "sweep", "add_arguments", "main"]
