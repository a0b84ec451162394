"""`shipbs sweep CONFIG.toml --out DIR`: a sweep described in TOML, checked before it runs.

    [sweep]                     # optional: how to run (keys in SWEEP_KEYS)
    samples = 334               # random draws, the same at every grid point
    seed = 1
    [base]                      # field values of every run
    duration = 30.0
    [grid]                      # every combination of these values
    controller = ["traditional", "singular", "nonsingular"]
    [random]                    # seeded draws: uniform, loguniform, normal, integers, choice
    plant_M_scale = { uniform = [0.8, 1.2] }
    [plots]                     # optional
    metric = "max_pos_after20s_m"

Instead of [grid]/[random], [[runs]] tables list the runs one by one. Errors name the key
(e.g. "random.plant_M_scale: unknown distribution 'unifrom'").
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional

from .. import _core
from ..actuators import lab_scenario
from ..files import read_toml
from ..metrics import metric_names
from ..scenario import paper_scenario
from .fields import CHOICES, INTEGER_FIELDS, check_value
from .plan import MAX_RUNS, check_fields, check_rows, parse_distribution, plan

SWEEP_KEYS = {
    "samples": "random draws per grid point (int >= 1 with [random])",
    "seed": "seed of the random draws (int >= 0)",
    "after": "metrics window start [s] (default 20)",
    "success_pos": "success tolerance on the max position error after `after` [m] (default 0.1)",
    "success_psi": "success tolerance on the max heading error after `after` [rad] (default 0.1)",
    "keep": "run indices whose full traces are saved, or 'failed' / 'all'",
    "executor": "'threads' (default) or 'processes'",
    "workers": "number of workers (default: all cores)",
    "vessel": "'cybership2' (default) or 'cybership2_skjetne2004'",
    "max_runs": "refuse a sweep of more runs than this before building it (default 100000)",
    "scenario": "'paper' (default) or 'lab' (shipbs.actuators.lab_scenario: CS2 actuators, lab gains, saturation-aware, (50)/50)",
}
PLOT_KEYS = {"metric": "the table column on the y axis of the error plots", "log": "log y axis (default true)"}
TABLES = ("sweep", "base", "grid", "random", "runs", "plots")


class ConfigError(ValueError):
    """A sweep configuration error; the message names the file and the key."""


def _table(doc: dict, key: str) -> dict:
    value = doc.get(key, {})
    if not isinstance(value, dict):
        raise ConfigError(f"[{key}] must be a table, got {type(value).__name__}")
    return value


def _int(value: Any, where: str, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        raise ConfigError(f"{where} must be an integer >= {low}, got {value!r}")
    return value


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value >= 0:
        raise ConfigError(f"{where} must be a number >= 0, got {value!r}")
    return float(value)


def parse(doc: dict, max_runs: Optional[int] = None) -> tuple[dict, dict]:
    """(keyword arguments of shipbs.sweep.sweep, plot options) from a parsed TOML document;
    ``max_runs`` (the command line's) overrides sweep.max_runs."""
    unknown = sorted(set(doc) - set(TABLES))
    if unknown:
        raise ConfigError(f"unknown table(s) {unknown}; known: {list(TABLES)}")
    opts = _table(doc, "sweep")
    bad = sorted(set(opts) - set(SWEEP_KEYS))
    if bad:
        raise ConfigError(f"sweep: unknown key(s) {bad}; known: {', '.join(SWEEP_KEYS)}")
    kwargs: dict[str, Any] = {}
    if "samples" in opts:
        kwargs["samples"] = _int(opts["samples"], "sweep.samples", 1)
    kwargs["seed"] = _int(opts.get("seed", 0), "sweep.seed", 0)
    for key in ("after", "success_pos", "success_psi"):
        if key in opts:
            kwargs[key] = _number(opts[key], f"sweep.{key}")
    if "workers" in opts:
        kwargs["workers"] = _int(opts["workers"], "sweep.workers", 1)
    if "executor" in opts:
        if opts["executor"] not in ("threads", "processes"):
            raise ConfigError(f"sweep.executor must be 'threads' or 'processes', got {opts['executor']!r}")
        kwargs["executor"] = opts["executor"]
    if "keep" in opts:
        keep = opts["keep"]
        if not (
            keep in ("failed", "all")
            or isinstance(keep, list)
            and all(isinstance(i, int) and not isinstance(i, bool) and i >= 0 for i in keep)
        ):
            raise ConfigError(f"sweep.keep must be a list of run indices, 'failed' or 'all', got {keep!r}")
        kwargs["keep"] = keep
    kwargs["max_runs"] = max_runs if max_runs is not None else _int(opts.get("max_runs", MAX_RUNS), "sweep.max_runs", 1)
    vessel = opts.get("vessel", "cybership2")
    if vessel not in ("cybership2", "cybership2_skjetne2004"):
        raise ConfigError(f"sweep.vessel must be 'cybership2' or 'cybership2_skjetne2004', got {vessel!r}")
    preset = opts.get("scenario", "paper")
    if preset not in ("paper", "lab"):
        raise ConfigError(f"sweep.scenario must be 'paper' or 'lab', got {preset!r}")
    base_scenario = paper_scenario() if preset == "paper" else lab_scenario()
    kwargs["scenario"] = base_scenario.replace(vessel=getattr(_core, vessel)())

    try:
        base = check_fields(_table(doc, "base"), "base")
        for name, value in base.items():
            check_value(name, value, f"base.{name}")
        grid = check_fields(_table(doc, "grid"), "grid")
        for name, values in grid.items():
            if not isinstance(values, list) or not values:
                raise ConfigError(f"grid.{name} must be a non-empty list of values, got {values!r}")
            for i, v in enumerate(values):
                check_value(name, v, f"grid.{name}[{i}]")
        random = check_fields(_table(doc, "random"), "random")
        for name, spec in random.items():
            _check_random(name, spec)
        runs = doc.get("runs")
        if runs is not None:
            if not isinstance(runs, list) or not all(isinstance(r, dict) for r in runs):
                raise ConfigError("runs must be an array of tables ([[runs]])")
            for i, r in enumerate(runs):
                for name, value in check_fields(r, f"runs[{i}]").items():
                    check_value(name, value, f"runs[{i}].{name}")
        kwargs.update(base=base, grid=grid, random=random, runs=runs)
        rows, _, _ = plan(base, grid, random, kwargs.get("samples"), kwargs["seed"], runs, kwargs["max_runs"])
        check_rows(rows)
    except ConfigError:
        raise
    except (TypeError, ValueError) as e:
        raise ConfigError(str(e)) from None
    if isinstance(kwargs.get("keep"), list):
        for i in kwargs["keep"]:
            if i >= len(rows):
                raise ConfigError(f"sweep.keep: run index {i} is out of range (the sweep has {len(rows)} runs)")

    plots = _table(doc, "plots")
    bad = sorted(set(plots) - set(PLOT_KEYS))
    if bad:
        raise ConfigError(f"plots: unknown key(s) {bad}; known: {', '.join(PLOT_KEYS)}")
    names = metric_names(kwargs.get("after", 20.0))
    metric = plots.get("metric", f"max_pos_after{kwargs.get('after', 20.0):g}s_m")
    if metric not in names + ["wall_s"]:
        raise ConfigError(f"plots.metric must be a metric column, got {metric!r}; known: {', '.join(names)}")
    if not isinstance(plots.get("log", True), bool):
        raise ConfigError(f"plots.log must be true or false, got {plots['log']!r}")
    return kwargs, {"metric": metric, "log": plots.get("log", True)}


def _check_random(name: str, spec: Any) -> None:
    where = f"random.{name}"
    kind, args = parse_distribution(spec, where)
    if kind == "choice":
        for i, v in enumerate(args[0]):
            check_value(name, v, f"{where}.choice[{i}]")
    elif name in CHOICES or name == "disturbance":
        raise ConfigError(f"{where}: a text field takes only a choice distribution, got {kind}")
    elif name in INTEGER_FIELDS and kind != "integers":
        raise ConfigError(f"{where}: an integer field takes an integers or choice distribution, got {kind}")


def load(path: Any, max_runs: Optional[int] = None) -> tuple[dict, dict]:
    """parse() of a TOML file; ConfigError names the file."""
    path = Path(path)
    doc = read_toml(path, "TOML file", ConfigError)
    try:
        return parse(doc, max_runs)
    except ConfigError as e:
        raise ConfigError(f"{path}: {e}") from None
