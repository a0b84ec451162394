"""shipbs.simulate: the closed loop of a Scenario, run in C++ with the GIL released."""
from __future__ import annotations

import math
import threading
from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core
from .results import VECTOR_FIELDS, SimulationResult
from .scenario import Gains, Scenario

CONTROLLERS = ("traditional", "singular", "nonsingular", "paper_literal")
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
                    saturation_aware: Union[bool, Mapping[str, Any]] = False,
                    **gain_values: Any) -> _core.Controller:
    """A controller by name: "traditional" (46), "singular" (47), "nonsingular" (S-5) or
    "paper_literal" ((38) as printed). Gains from ``gains`` (a Gains) updated by keyword
    values (k1=..., l2=..., scalars or length-3); defaults are the paper's. ``model``
    defaults to cybership2(). ``discretization`` is "implicit", "explicit" or a dict per
    component ("observer", "filter", "compensator"); ``limits`` a dict with "magnitude"
    and/or "rate" (scalars or length-3). ``saturation_aware`` (True or a dict with "beta_max"
    and/or "beta_rate_max") turns on the saturation-aware filter and compensator of the
    nonsingular laws (SPEC §12; defaults in shipbs.actuators.saturation_defaults). Raises
    ValueError naming a bad parameter.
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
    vessel = model if model is not None else _core.cybership2()
    from .actuators import saturation_options  # the saturation-aware defaults live there
    sat = saturation_options(saturation_aware, lim, vessel)
    return _core.make_controller(
        name, vessel, **values,
        observer_discretization=disc["observer"], filter_discretization=disc["filter"],
        compensator_discretization=disc["compensator"], magnitude_limit=lim.get("magnitude"),
        rate_limit=lim.get("rate"), use_true_disturbance=bool(use_true_disturbance), **sat)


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
        presets = {"paper": 1.0, "paper_tenth": 0.1, "paper_lab": 1.0 / 30.0}
        if spec in presets:
            return _core.PaperDisturbance(presets[spec])
        if spec == "zero":
            return _core.ConstantDisturbance(0.0)
        raise ValueError(f"disturbance must be 'paper', 'paper_tenth', 'paper_lab', 'zero', a length-3 constant, "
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
             saturation_aware: Union[None, bool, Mapping[str, Any]] = None,
             actuators: Union[None, bool, _core.ActuatorSystem] = None) -> SimulationResult:
    """Run the closed loop of ``scenario`` (default: the paper's) with the named controller.

    The controller is sampled every ``dt`` with tau held; the plant is integrated with
    ``substeps`` RK4 (or "euler") steps per sample. ``noise_std`` is a float for every
    measured component or {"eta": len3, "nu": len3}; ``seed`` seeds it. ``plant`` is a
    VesselModel for the plant only (model-error studies; the controller keeps
    ``scenario.vessel``). ``duration`` overrides the scenario's. Returns a SimulationResult
    with every ``decimation``-th sample; ``fields`` names the (N, 3) logs to keep (default
    all of VECTOR_FIELDS; ``t`` and ``status`` always) — fewer fields, less memory and time
    for long runs. The run stops with ``summary["plant_diverged"]`` once a plant state
    component exceeds ``divergence_bound`` in magnitude (or is non-finite). ``limits``,
    ``saturation_aware`` (see make_controller) and ``actuators`` (True or an ActuatorSystem:
    the plant receives what CyberShip II's actuators deliver, logged as ``tau_applied``)
    default to the scenario's. The loop runs in
    C++ without the GIL, so threads
    run simulations in parallel. Python callables for the reference or disturbance are
    evaluated once, before the run, on all plant stage times (spacing dt / (2 substeps)).
    """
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
        if discretization != "implicit" or limits is not None or use_true_disturbance or saturation_aware is not None:
            raise ValueError("discretization, limits, use_true_disturbance and saturation_aware configure a "
                             "controller built by simulate; pass them to make_controller when giving a Controller")
        ctrl, name = controller, controller.kind
    else:
        limits = sc.limits if limits is None else limits
        ctrl = make_controller(controller, sc.vessel, gains=sc.gains, discretization=discretization,
                               limits=limits, use_true_disturbance=use_true_disturbance,
                               saturation_aware=sc.saturation_aware if saturation_aware is None else saturation_aware)
        name = controller
    act = sc.actuators if actuators is None else actuators
    if act is True:
        act = _core.ActuatorSystem()
    elif act is False:
        act = None
    elif not isinstance(act, _core.ActuatorSystem):
        raise TypeError(f"actuators must be a bool or a shipbs.ActuatorSystem, got {type(act).__name__}")
    needs_grid = callable(sc.reference) and not isinstance(sc.reference, _core.Reference) or \
        callable(sc.disturbance) and not isinstance(sc.disturbance, _core.Disturbance)
    grid = stage_grid(float(dt), int(substeps), float(dur)) if needs_grid else np.zeros(2)
    reference = _reference(sc.reference, grid)
    disturbance = _disturbance(sc.disturbance, grid)
    noise_eta, noise_nu = _noise(noise_std)

    with _RUNNING_LOCK:
        if id(ctrl) in _RUNNING:
            raise RuntimeError("this Controller is already running in another simulate() call; it holds the "
                               "loop's state: give each thread its own (or pass the controller's name)")
        _RUNNING.add(id(ctrl))
    try:
        arrays, counts = _core.run_closed_loop(
            ctrl, plant if plant is not None else sc.vessel, reference, disturbance, sc.eta0, sc.nu0,
            dt=float(dt), substeps=int(substeps), integrator=integrator, duration=float(dur),
            noise_eta_std=noise_eta, noise_nu_std=noise_nu, seed=int(seed), decimation=int(decimation),
            wrap_heading=bool(wrap_heading), stop_on_error=bool(stop_on_error), fields=list(logged),
            divergence_bound=float(divergence_bound), actuators=act)
    finally:
        with _RUNNING_LOCK:
            _RUNNING.discard(id(ctrl))
    rows = counts["rows"]
    if rows < len(arrays["t"]):
        arrays = {k: v[:rows].copy() for k, v in arrays.items()}
    config = {
        "dt": float(dt), "substeps": int(substeps), "integrator": integrator, "duration": float(dur),
        "discretization": ctrl.params["discretization"], "noise_std": {"eta": np.broadcast_to(noise_eta, 3).tolist(),
                                                                       "nu": np.broadcast_to(noise_nu, 3).tolist()},
        "seed": int(seed), "decimation": int(decimation), "limits": limits, "plant_differs": plant is not None,
        "use_true_disturbance": bool(ctrl.params["use_true_disturbance"]), "wrap_heading": bool(wrap_heading),
        "stop_on_error": bool(stop_on_error), "divergence_bound": float(divergence_bound),
        "saturation_aware": bool(ctrl.params["saturation"]["enabled"]), "actuators": act is not None,
        "gains": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in ctrl.params.items()
                  if k not in ("discretization", "limits", "use_true_disturbance", "saturation")},
    }
    return SimulationResult(arrays, name, float(dt), config, counts)
