"""The runs of a sweep: a base, grid points (Cartesian product) times seeded random samples.

Every random field has its own generator, seeded from (seed, crc32(field name)), so adding
or removing a field leaves the samples of the others unchanged; the same samples are used
at every grid point (common random numbers: a comparison of controllers sees the same
perturbations).
"""

from __future__ import annotations

import itertools
import json
import math
import zlib
from typing import Any, Mapping, Optional, Sequence

import numpy as np

from .fields import INTEGER_RANGES, check_field, plain

# The largest sweep built without being asked: its rows alone take about 1 kB each.
MAX_RUNS = 100_000

# name -> (argument names, help)
DISTRIBUTIONS = {
    "uniform": (("low", "high"), "uniform on [low, high)"),
    "loguniform": (("low", "high"), "log-uniform on [low, high), 0 < low"),
    "normal": (("mean", "std"), "Gaussian"),
    "integers": (("low", "high"), "integers low <= n < high"),
    "choice": (("values",), "one of the listed values, equally likely"),
}


def _where(section: str, name: str) -> str:
    return f"{section}.{name}"


def check_fields(values: Any, section: str) -> dict[str, Any]:
    if values is None:
        return {}
    if not isinstance(values, Mapping):
        raise TypeError(f"{section} must be a dict of field -> value, got {type(values).__name__}")
    for name in values:
        try:
            check_field(name)
        except ValueError as e:
            raise ValueError(f"{section}: {e}") from None
    return dict(values)


def check_grid(grid: Any) -> dict[str, list]:
    grid = check_fields(grid, "grid")
    out = {}
    for name, values in grid.items():
        if isinstance(values, (str, bytes, Mapping)) or not isinstance(values, (Sequence, np.ndarray)):
            raise TypeError(f"{_where('grid', name)} must be a list of values, got {type(values).__name__} {values!r}")
        values = [plain(v) for v in values]
        if not values:
            raise ValueError(f"{_where('grid', name)} must not be empty")
        out[name] = values
    return out


def parse_distribution(spec: Any, where: str) -> tuple[str, tuple]:
    """("uniform", low, high) or {"uniform": [low, high]} -> ("uniform", (low, high)), checked."""
    if isinstance(spec, Mapping):
        if len(spec) != 1:
            raise ValueError(f"{where} must have exactly one distribution key, got {sorted(spec)}")
        ((kind, args),) = spec.items()
        args = tuple(args) if kind != "choice" else (args,)
    elif isinstance(spec, (list, tuple)) and spec and isinstance(spec[0], str):
        kind, args = spec[0], tuple(spec[1:])
    else:
        raise TypeError(
            f"{where} must be a distribution such as ('uniform', 0.8, 1.2) or {{uniform = [0.8, 1.2]}}, got {spec!r}"
        )
    if kind not in DISTRIBUTIONS:
        raise ValueError(f"{where}: unknown distribution {kind!r}; known: {', '.join(DISTRIBUTIONS)}")
    names = DISTRIBUTIONS[kind][0]
    if len(args) != len(names):
        raise ValueError(f"{where}: {kind} takes {len(names)} argument(s) ({', '.join(names)}), got {len(args)}")
    if kind == "choice":
        values = args[0]
        if isinstance(values, (str, bytes)) or not isinstance(values, (Sequence, np.ndarray)) or len(values) == 0:
            raise ValueError(f"{where}: choice needs a non-empty list of values, got {values!r}")
        return kind, ([plain(v) for v in values],)
    try:
        a, b = (np.asarray(x, dtype=float) for x in args)
    except (TypeError, ValueError):
        raise TypeError(f"{where}: {kind} arguments must be numbers (or length-3 lists), got {list(args)!r}") from None
    finite = np.all(np.isfinite(a)) and np.all(np.isfinite(b))
    if a.shape not in ((), (3,)) or b.shape not in ((), (3,)) or not finite:
        raise ValueError(f"{where}: {kind} arguments must be finite numbers or length-3 lists, got {list(args)!r}")
    if kind in ("uniform", "loguniform", "integers") and not np.all(a < b):
        raise ValueError(f"{where}: {kind} needs low < high, got low={plain(a)!r}, high={plain(b)!r}")
    if kind == "loguniform" and not np.all(a > 0):
        raise ValueError(f"{where}: loguniform needs low > 0, got {plain(a)!r}")
    if kind == "normal" and not np.all(b >= 0):
        raise ValueError(f"{where}: normal needs std >= 0, got {plain(b)!r}")
    if kind == "integers" and not (np.all(a == np.round(a)) and np.all(b == np.round(b))):
        raise ValueError(f"{where}: integers needs whole-number bounds, got {list(args)!r}")
    return kind, (a, b)


def draw(name: str, kind: str, args: tuple, n: int, seed: int) -> list:
    """n samples of one field, from its own generator (see the module docstring)."""
    rng = np.random.default_rng([seed, zlib.crc32(name.encode())])
    if kind == "choice":
        values = args[0]
        return [values[i] for i in rng.integers(0, len(values), n)]
    a, b = args
    size = (n,) + np.broadcast_shapes(a.shape, b.shape)
    x: np.ndarray  # float draws, or int64 for "integers"
    if kind == "uniform":
        x = rng.uniform(a, b, size)
    elif kind == "loguniform":
        x = np.exp(rng.uniform(np.log(a), np.log(b), size))
    elif kind == "normal":
        x = rng.normal(a, b, size)
    else:
        x = rng.integers(a.astype(np.int64), b.astype(np.int64), size)
    return [plain(v) for v in x]


def count_runs(grid: Mapping[str, list], samples: int) -> int:
    return math.prod(len(v) for v in grid.values()) * samples


def check_count(n: int, max_runs: int) -> None:
    if n > max_runs:
        raise ValueError(
            f"the sweep has {n:,} runs, more than the limit of {max_runs:,}; to run it, raise "
            f"the limit: max_runs= (Python), sweep.max_runs (TOML) or --max-runs (command line)"
        )


def check_rows(rows: list[dict]) -> None:
    """Every run's fields fit the table and the journal: JSON data, integers in range.
    Raised before the first run, naming the run and the field."""
    for i, row in enumerate(rows):
        for name, value in row.items():
            if name in INTEGER_RANGES and isinstance(value, int) and not isinstance(value, bool):
                low, high = INTEGER_RANGES[name]
                if not low <= value <= high:
                    raise ValueError(f"run {i}: {name} must be an integer in [{low}, {high}], got {value!r}")
            try:
                json.dumps(value, allow_nan=True)
            except (TypeError, ValueError):
                raise TypeError(
                    f"run {i}: {name} must be plain data (numbers, strings, lists), "
                    f"got {type(value).__name__} {value!r}"
                ) from None


def plan(
    base: Optional[Mapping],
    grid: Optional[Mapping],
    random: Optional[Mapping],
    samples: Optional[int],
    seed: int,
    runs: Optional[Sequence[Mapping]] = None,
    max_runs: int = MAX_RUNS,
) -> tuple[list[dict], list[str], list[int]]:
    """The field values of every run (base overridden), the varied field names, and each
    run's random-sample index (-1 without random fields). The runs are counted before any is
    built: more than ``max_runs`` is a ValueError giving the count."""
    base = check_fields(base, "base")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be an int >= 0, got {seed!r}")
    if runs is not None:
        if grid or random or samples:
            raise ValueError("runs is an explicit list of runs: give it without grid, random or samples")
        if isinstance(runs, (str, Mapping)) or not isinstance(runs, Sequence):
            raise TypeError(f"runs must be a list of dicts of field values, got {type(runs).__name__}")
        check_count(len(runs), max_runs)
        rows = [check_fields(r, f"runs[{i}]") for i, r in enumerate(runs)]
        columns = list(dict.fromkeys(k for r in rows for k in r))
        return [{**base, **{k: plain(v) for k, v in r.items()}} for r in rows], columns, [-1] * len(rows)

    grid = check_grid(grid)
    random = check_fields(random, "random")
    both = sorted(set(grid) & set(random))
    if both:
        raise ValueError(f"field(s) {both} are in both grid and random; give each in one")
    if random and (isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 1):
        raise ValueError(f"samples must be an int >= 1 when random fields are given, got {samples!r}")
    if not random and samples:
        raise ValueError(f"samples={samples!r} needs random fields (identical runs would repeat)")
    n = int(samples) if random and samples is not None else 1
    check_count(count_runs(grid, n), max_runs)
    drawn = {
        name: draw(name, *parse_distribution(spec, _where("random", name)), n, int(seed))
        for name, spec in random.items()
    }
    rows, sample_index = [], []
    for point in itertools.product(*grid.values()):
        for i in range(n):
            row = dict(base)
            row.update(zip(grid, point))
            row.update({name: values[i] for name, values in drawn.items()})
            rows.append(row)
            sample_index.append(i if random else -1)
    return rows, list(grid) + list(random), sample_index
