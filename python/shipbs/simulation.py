"""shipbs.simulate: the closed loop of a Scenario, run in C++ with the GIL released."""
from __future__ import annotations

import inspect
import math
import threading
from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core, metrics
from .results import VECTOR_FIELDS, RunSummary, SimulationResult
from .scenario import Gains, Scenario

CONTROLLERS = ("traditional", "singular", "nonsingular", "paper_literal")
NOISE_GENERATORS = ("standard", "ziggurat")
_COMPONENTS = ("observer", "filter", "compensator")
_DISCRETIZATIONS = ("implicit", "explicit")
# What the core's int parameters hold (C++ int, uint64 seed).
_INT_RANGES = {"substeps": (1, 2**31 - 1), "decimation": (1, 2**31 - 1), "seed": (0, 2**64 - 1)}
# simulate() refuses a run whose log would need more memory than this (ValueError naming
# duration and the bytes needed, before anything is allocated). Raise it if you mean it.
MAX_LOG_BYTES = 2 * 1024**3
def _bytes_per_row(fields: Sequence[str]) -> int:
    return 8 + 4 + len(fields) * 3 * 8  # t, status and the (N, 3) logs
# Controllers inside a simulate() run: the run is outside the GIL and a Controller holds the
# loop's state, so a second run of the same object at once would race (docs/reliability.md).
_RUNNING: set[int] = set()
_RUNNING_LOCK = threading.Lock()


def make_controller(name: str = "nonsingular", model: Optional[_core.VesselModel] = None, *,
                    gains: Optional[Gains] = None, discretization: Union[str, Mapping[str, str]] = "implicit",
                    limits: Optional[Mapping[str, Any]] = None, use_true_disturbance: bool = False,
                    **gain_values: Any) -> _core.Controller:
    """A controller by name: "traditional" (46), "singular" (47), "nonsingular" (S-5) or
    "paper_literal" ((38) as printed). Gains from ``gains`` (a Gains) updated by keyword
    values (k1=..., l2=..., scalars or length-3); defaults are the paper's. ``model``
    defaults to cybership2(). ``discretization`` is "implicit", "explicit" or a dict per
    component ("observer", "filter", "compensator"); ``limits`` a dict with "magnitude"
    and/or "rate" (scalars or length-3). Raises ValueError naming a bad parameter.
    """
    if not isinstance(name, str):
        raise TypeError(f"controller must be a str, got {type(name).__name__}")
    if name not in CONTROLLERS:
        raise ValueError(f"controller must be one of {', '.join(map(repr, CONTROLLERS))}, got {name!r}")
    values = _gains(gains).as_dict()
    unknown = sorted(set(gain_values) - set(values))
    if unknown:
        raise TypeError(f"unknown gain(s) {', '.join(unknown)}; known: {', '.join(values)}")
    values.update(gain_values)
    disc = _discretization(discretization)
    lim = _limits(limits)
    return _core.make_controller(
        name, model if model is not None else _core.cybership2(), **values,
        observer_discretization=disc["observer"], filter_discretization=disc["filter"],
        compensator_discretization=disc["compensator"], magnitude_limit=lim.get("magnitude"),
        rate_limit=lim.get("rate"), use_true_disturbance=bool(use_true_disturbance))


def _fields(spec: Optional[Sequence[str]]) -> tuple[str, ...]:
    """The (N, 3) logs to keep, in VECTOR_FIELDS order; None means all."""
    if spec is None:
        return VECTOR_FIELDS
    if isinstance(spec, str) or not isinstance(spec, (list, tuple, set, frozenset)):
        raise TypeError(f"fields must be a list of field names, got {type(spec).__name__}")
    for f in spec:
        if not isinstance(f, str):
            raise TypeError(f"fields must hold str names, got {type(f).__name__}")
        if f not in VECTOR_FIELDS and f not in ("t", "status"):
            raise ValueError(f"fields: unknown field {f!r}; known: {', '.join(VECTOR_FIELDS)}")
    return tuple(f for f in VECTOR_FIELDS if f in spec)


def _gains(gains: Any) -> Gains:
    """A Gains from None (the paper's), a Gains, or a dict of gain values."""
    if gains is None:
        return Gains()
    if isinstance(gains, Gains):
        return gains
    if isinstance(gains, Mapping):
        known = Gains().as_dict()
        unknown = sorted(set(gains) - set(known), key=str)
        if unknown:
            raise TypeError(f"gains has unknown gain(s) {', '.join(map(str, unknown))}; known: {', '.join(known)}")
        return Gains(**gains)
    raise TypeError(f"gains must be a shipbs.Gains or a dict of gain values, got {type(gains).__name__}")


def _discretization(spec: Union[str, Mapping[str, str]]) -> dict[str, str]:
    if isinstance(spec, str):
        if spec not in _DISCRETIZATIONS:
            raise ValueError(f"discretization must be 'implicit' or 'explicit' (or a dict per component), got {spec!r}")
        return {c: spec for c in _COMPONENTS}
    if isinstance(spec, Mapping):
        unknown = sorted(set(spec) - set(_COMPONENTS))
        if unknown:
            raise ValueError(f"discretization has unknown component(s) {unknown}; known: {list(_COMPONENTS)}")
        return {c: spec.get(c, "implicit") for c in _COMPONENTS}
    raise TypeError(f"discretization must be a str or a dict, got {type(spec).__name__}")


def _limits(spec: Optional[Mapping[str, Any]]) -> dict[str, Any]:
    if spec is None:
        return {}
    if not isinstance(spec, Mapping):
        raise TypeError(f"limits must be a dict with 'magnitude' and/or 'rate', got {type(spec).__name__}")
    unknown = sorted(set(spec) - {"magnitude", "rate"})
    if unknown:
        raise ValueError(f"limits has unknown key(s) {unknown}; known: ['magnitude', 'rate']")
    return dict(spec)


def _noise(spec: Any) -> tuple[Any, Any]:
    if spec is None:
        return 0.0, 0.0
    if isinstance(spec, Mapping):
        unknown = sorted(set(spec) - {"eta", "nu"})
        if unknown:
            raise ValueError(f"noise_std has unknown key(s) {unknown}; known: ['eta', 'nu']")
        return spec.get("eta", 0.0), spec.get("nu", 0.0)
    return spec, spec


def stage_grid(dt: float, substeps: int, duration: float) -> np.ndarray:
    """Every time at which the plant's RK4 stages (and the controller) read the reference or
    the disturbance: spacing dt / (2 substeps), from 0 to one sample past the end."""
    n_samples = int(round(duration / dt)) + 1
    m = 2 * substeps
    return np.arange(n_samples * m + 1) * (dt / m)


def _evaluate(fn: Callable, t: np.ndarray, width: int, name: str) -> np.ndarray:
    """fn on every t: one vectorized call when fn accepts arrays and agrees with scalar calls
    at a few points, else one Python call per point (the cost noted in docs/python.md)."""
    def scalar_rows(ts: np.ndarray) -> np.ndarray:
        return np.array([np.asarray(fn(float(x)), dtype=float).reshape(-1) for x in ts])

    probe = t[[0, len(t) // 2, -1]]
    try:
        expected = scalar_rows(probe)
    except Exception as e:  # the user's function failed: say which input
        raise ValueError(f"{name} raised {type(e).__name__}: {e}") from e
    if expected.shape != (3, width):
        raise ValueError(f"{name} must return {width} numbers per time, got shape {expected.shape[1:]}")
    try:
        with np.errstate(all="ignore"):
            v = np.asarray(fn(t), dtype=float)
        v = v.reshape(len(t), width) if v.shape == (len(t), width) else np.moveaxis(v, -1, 0).reshape(len(t), width)
        if np.allclose(v[[0, len(t) // 2, -1]], expected, rtol=1e-12, atol=1e-12):
            return v
    except Exception:  # not vectorized: fall back to scalar calls
        pass
    return scalar_rows(t)


def _reference(spec: Any, grid: np.ndarray) -> _core.Reference:
    if isinstance(spec, str):
        if spec == "paper":
            return _core.PaperReference()
        raise ValueError(f"reference must be 'paper', a callable, a Reference or a dict of samples, got {spec!r}")
    if isinstance(spec, _core.Reference):
        return spec
    if isinstance(spec, Mapping):
        t0, h = _uniform(spec, "reference")
        return _core.SampledReference(t0, h, spec["eta"], spec["eta_dot"], spec["eta_ddot"])
    if callable(spec):
        v = _evaluate(lambda t: np.concatenate([np.asarray(a, dtype=float) for a in spec(t)], axis=0),
                      grid, 9, "reference")
        return _core.SampledReference(0.0, grid[1] - grid[0], v[:, 0:3], v[:, 3:6], v[:, 6:9])
    raise TypeError(f"reference must be 'paper', a callable, a Reference or a dict, got {type(spec).__name__}")


def _disturbance(spec: Any, grid: np.ndarray) -> _core.Disturbance:
    if spec is None:
        return _core.ConstantDisturbance(0.0)
    if isinstance(spec, str):
        presets = {"paper": 1.0, "paper_tenth": 0.1}
        if spec in presets:
            return _core.PaperDisturbance(presets[spec])
        if spec == "zero":
            return _core.ConstantDisturbance(0.0)
        raise ValueError(f"disturbance must be 'paper', 'paper_tenth', 'zero', a length-3 constant, "
                         f"a callable, a Disturbance or a dict of samples, got {spec!r}")
    if isinstance(spec, _core.Disturbance):
        return spec
    if isinstance(spec, Mapping):
        t0, h = _uniform(spec, "disturbance")
        return _core.SampledDisturbance(t0, h, spec["d"])
    if callable(spec):
        return _core.SampledDisturbance(0.0, grid[1] - grid[0], _evaluate(spec, grid, 3, "disturbance"))
    return _core.ConstantDisturbance(np.asarray(spec, dtype=float) if not np.isscalar(spec) else spec)


def _uniform(spec: Mapping, name: str) -> tuple[float, float]:
    if "t" not in spec:
        raise ValueError(f"{name} samples need a 't' array")
    t = np.asarray(spec["t"], dtype=float)
    if t.ndim != 1 or len(t) < 2:
        raise ValueError(f"{name}['t'] must be 1-D with at least 2 times")
    h = np.diff(t)
    if not np.allclose(h, h[0], rtol=1e-9, atol=0.0) or h[0] <= 0:
        raise ValueError(f"{name}['t'] must be uniformly spaced and increasing")
    return float(t[0]), float(h[0])


def simulate(scenario: Optional[Scenario] = None, controller: Union[str, _core.Controller] = "nonsingular", *,
             dt: float = 1e-3, substeps: int = 1, integrator: str = "rk4",
             discretization: Union[str, Mapping[str, str]] = "implicit", noise_std: Any = None, seed: int = 0,
             decimation: int = 1, duration: Optional[float] = None, plant: Optional[_core.VesselModel] = None,
             limits: Optional[Mapping[str, Any]] = None, use_true_disturbance: bool = False,
             wrap_heading: bool = False, stop_on_error: bool = False,
             fields: Optional[Sequence[str]] = None, divergence_bound: float = 1e9,
             noise_generator: str = "standard") -> SimulationResult:
    """Run the closed loop of ``scenario`` (default: the paper's) with the named controller.

    The controller is sampled every ``dt`` with tau held; the plant is integrated with
    ``substeps`` RK4 (or "euler") steps per sample. ``noise_std`` is a float for every
    measured component or {"eta": len3, "nu": len3}; ``seed`` seeds it; ``noise_generator`` "standard" (std::normal_distribution,
    the default) or "ziggurat" (the same N(0, 1) law from another stream, about 10x faster:
    docs/benchmarks.md). ``plant`` is a
    VesselModel for the plant only (model-error studies; the controller keeps
    ``scenario.vessel``). ``duration`` overrides the scenario's. Returns a SimulationResult
    with every ``decimation``-th sample; ``fields`` names the (N, 3) logs to keep (default
    all of VECTOR_FIELDS; ``t`` and ``status`` always) — fewer fields, less memory and time
    for long runs. The run stops with ``summary["plant_diverged"]`` once a plant state
    component exceeds ``divergence_bound`` in magnitude (or is non-finite). The loop runs in
    C++ without the GIL, so threads
    run simulations in parallel. Python callables for the reference or disturbance are
    evaluated once, before the run, on all plant stage times (spacing dt / (2 substeps)).
    """
    run = _prepare(scenario, controller, dt=dt, substeps=substeps, integrator=integrator,
                   discretization=discretization, noise_std=noise_std, seed=seed, decimation=decimation,
                   duration=duration, plant=plant, limits=limits, use_true_disturbance=use_true_disturbance,
                   wrap_heading=wrap_heading, stop_on_error=stop_on_error, fields=fields,
                   divergence_bound=divergence_bound, noise_generator=noise_generator)
    with _running(run):
        arrays, counts = _core.run_closed_loop(*run.core_args, **run.options, fields=list(run.logged))
    return _result(run, arrays, counts)


class _PreparedRun:
    """The checked inputs of one core run and what its SimulationResult records."""

    def __init__(self, core_args: tuple, options: dict, logged: tuple, ctrl: _core.Controller, name: str,
                 config: dict) -> None:
        self.core_args, self.options, self.logged = core_args, options, logged
        self.ctrl, self.name, self.config = ctrl, name, config


class _running:
    """Marks the controllers of the runs as running for the duration of a with block."""

    def __init__(self, *runs: _PreparedRun) -> None:
        self.ids = [id(r.ctrl) for r in runs]

    def __enter__(self) -> None:
        with _RUNNING_LOCK:
            if any(i in _RUNNING for i in self.ids) or len(set(self.ids)) < len(self.ids):
                raise RuntimeError("this Controller is already running in another simulate() call; it holds the "
                                   "loop's state: give each thread its own (or pass the controller's name)")
            _RUNNING.update(self.ids)

    def __exit__(self, *exc: Any) -> None:
        with _RUNNING_LOCK:
            _RUNNING.difference_update(self.ids)


def _prepare(scenario: Optional[Scenario], controller: Union[str, _core.Controller], *, dt: float, substeps: int,
             integrator: str, discretization: Union[str, Mapping[str, str]], noise_std: Any, seed: int,
             decimation: int, duration: Optional[float], plant: Optional[_core.VesselModel],
             limits: Optional[Mapping[str, Any]], use_true_disturbance: bool, wrap_heading: bool,
             stop_on_error: bool, fields: Optional[Sequence[str]], divergence_bound: float,
             noise_generator: str) -> _PreparedRun:
    """Checks simulate()'s arguments and builds the core objects of the run."""
    sc = scenario if scenario is not None else Scenario()
    if not isinstance(sc, Scenario):
        raise TypeError(f"scenario must be a shipbs.Scenario, got {type(sc).__name__}")
    dur = sc.duration if duration is None else duration
    for name, value in (("dt", dt), ("duration", dur), ("divergence_bound", divergence_bound)):
        if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
            raise TypeError(f"{name} must be a number, got {type(value).__name__}")
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be > 0 and finite, got {value!r}")
    for name, value in (("substeps", substeps), ("decimation", decimation), ("seed", seed)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"{name} must be an int, got {type(value).__name__}")
        low, high = _INT_RANGES[name]
        if value < low:
            raise ValueError(f"{name} must be >= {low}, got {value}")
        if value > high:
            raise ValueError(f"{name} must be at most {high} (what the core holds), got {value}")
    logged = _fields(fields)
    if dur / dt < 1e12:  # larger ratios: the core's own check names duration / dt
        rows = int(round(dur / dt)) // decimation + 1
        if rows * _bytes_per_row(logged) > MAX_LOG_BYTES:
            raise ValueError(f"duration={dur!r} s at dt={dt!r} s with decimation={decimation} needs "
                             f"{rows * _bytes_per_row(logged)} bytes of log, more than MAX_LOG_BYTES = {MAX_LOG_BYTES} "
                             f"(shipbs.simulation.MAX_LOG_BYTES): raise decimation or shorten duration")
    if not isinstance(sc.vessel, _core.VesselModel):
        raise TypeError(f"scenario.vessel must be a VesselModel, got {type(sc.vessel).__name__}")
    if plant is not None and not isinstance(plant, _core.VesselModel):
        raise TypeError(f"plant must be a VesselModel, got {type(plant).__name__}")

    if isinstance(controller, _core.Controller):
        if discretization != "implicit" or limits is not None or use_true_disturbance:
            raise ValueError("discretization, limits and use_true_disturbance configure a controller built by "
                             "simulate; pass them to make_controller when giving a Controller")
        ctrl, name = controller, controller.kind
    else:
        ctrl = make_controller(controller, sc.vessel, gains=sc.gains, discretization=discretization,
                               limits=limits, use_true_disturbance=use_true_disturbance)
        name = controller
    needs_grid = callable(sc.reference) and not isinstance(sc.reference, _core.Reference) or \
        callable(sc.disturbance) and not isinstance(sc.disturbance, _core.Disturbance)
    grid = stage_grid(float(dt), int(substeps), float(dur)) if needs_grid else np.zeros(2)
    reference = _reference(sc.reference, grid)
    disturbance = _disturbance(sc.disturbance, grid)
    noise_eta, noise_nu = _noise(noise_std)
    if noise_generator not in NOISE_GENERATORS:
        raise ValueError(f"noise_generator must be one of {', '.join(map(repr, NOISE_GENERATORS))}, "
                         f"got {noise_generator!r}")
    options = dict(dt=float(dt), substeps=int(substeps), integrator=integrator, duration=float(dur),
                   noise_eta_std=noise_eta, noise_nu_std=noise_nu, seed=int(seed), decimation=int(decimation),
                   wrap_heading=bool(wrap_heading), stop_on_error=bool(stop_on_error),
                   divergence_bound=float(divergence_bound), noise_generator=noise_generator)

    # the result's config is built after the run: the core checks noise_std's shape first
    config = dict(limits=limits, plant_differs=plant is not None)
    core_args = (ctrl, plant if plant is not None else sc.vessel, reference, disturbance, sc.eta0, sc.nu0)
    return _PreparedRun(core_args, options, logged, ctrl, name, config)


def _result(run: _PreparedRun, arrays: dict, counts: dict) -> SimulationResult:
    rows = counts["rows"]
    if rows < len(arrays["t"]):
        arrays = {k: v[:rows].copy() for k, v in arrays.items()}
    o, ctrl = run.options, run.ctrl
    config = {
        "dt": o["dt"], "substeps": o["substeps"], "integrator": o["integrator"], "duration": o["duration"],
        "discretization": ctrl.params["discretization"],
        "noise_std": {"eta": np.broadcast_to(o["noise_eta_std"], 3).tolist(),
                      "nu": np.broadcast_to(o["noise_nu_std"], 3).tolist()},
        "seed": o["seed"], "noise_generator": o["noise_generator"], "decimation": o["decimation"],
        "limits": run.config["limits"], "plant_differs": run.config["plant_differs"],
        "use_true_disturbance": bool(ctrl.params["use_true_disturbance"]), "wrap_heading": o["wrap_heading"],
        "stop_on_error": o["stop_on_error"], "divergence_bound": o["divergence_bound"],
        "gains": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in ctrl.params.items()
                  if k not in ("discretization", "limits", "use_true_disturbance")},
    }
    return SimulationResult(arrays, run.name, o["dt"], config, counts)


class ScoredRun:
    """One run of :func:`simulate_many`: ``metrics`` (the :func:`shipbs.metrics.summarize`
    dict, computed in C++ while simulating), ``summary`` (the status counts, as
    SimulationResult.summary) and ``trace`` (the SimulationResult when traces were asked for,
    else None)."""

    __slots__ = ("metrics", "summary", "trace", "last_t")

    def __init__(self, metrics: dict, summary: RunSummary, trace: Optional[SimulationResult], last_t: float) -> None:
        self.metrics, self.summary, self.trace, self.last_t = metrics, summary, trace, last_t

    def __repr__(self) -> str:
        key = next((k for k in self.metrics if k.startswith("max_pos_after")), "max_pos_m")
        return f"ScoredRun({key}={self.metrics[key]:.3g}, samples={self.summary['samples']})"


def simulate_many(runs: Iterable[Any], *, threads: Optional[int] = None, traces: bool = False,
                  after: float = 20.0, thresholds: Sequence[float] = (1e-2, 1e-3), **common: Any) -> list[ScoredRun]:
    """Many closed loops in one call, on C++ worker threads with the GIL released.

    Each item of ``runs`` is a Scenario or a ``(Scenario, kwargs)`` pair; the kwargs are
    simulate()'s keyword arguments for that run, on top of ``common`` (shared by every run;
    ``controller`` may be among them, as a name: each run gets its own Controller). Returns a
    ScoredRun per run, in order, whose metrics equal ``shipbs.metrics.summarize(simulate(...),
    after=after, thresholds=thresholds)`` of the same run alone (to round-off; the
    simulation itself is bit-identical). Without ``traces`` no log is kept: a run costs its
    C++ loop and nothing else. ``threads``: worker threads (default: one per core).
    """
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1):
        raise ValueError(f"threads must be an int >= 1, got {threads!r}")
    thresholds = tuple(float(x) for x in thresholds)
    prepared = []
    for i, item in enumerate(runs):
        scenario, kwargs = (item, {}) if not isinstance(item, tuple) else item
        if not isinstance(kwargs, Mapping):
            raise TypeError(f"runs[{i}] must be a Scenario or a (Scenario, dict) pair, got a {type(kwargs).__name__}")
        options = {**common, **kwargs}
        controller = options.pop("controller", "nonsingular")
        try:
            prepared.append(_prepare(scenario, controller, **{**_SIMULATE_DEFAULTS, **options}))
        except TypeError as e:
            raise TypeError(f"runs[{i}]: {e}") from e
        except ValueError as e:
            raise ValueError(f"runs[{i}]: {e}") from e
    core_runs = [(*r.core_args, r.options, list(r.logged) if traces else None) for r in prepared]
    with _running(*prepared):
        outcomes = _core.run_batch(core_runs, after=float(after), thresholds=list(thresholds),
                                   threads=int(threads or 0))
    results = []
    for run, (arrays, counts, scores) in zip(prepared, outcomes):
        trace = _result(run, arrays, counts) if arrays is not None else None
        summary = trace.summary if trace is not None else RunSummary(counts)
        results.append(ScoredRun(metrics.from_scores(scores, after=after, thresholds=thresholds), summary, trace,
                                 float(scores["t_last"])))
    return results


_SIMULATE_DEFAULTS = {name: p.default for name, p in inspect.signature(simulate).parameters.items()
                      if p.kind is inspect.Parameter.KEYWORD_ONLY}
