"""shipbs.simulate: the closed loop of a Scenario, run in C++ with the GIL released."""

from __future__ import annotations

from typing import Any, Callable, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core, metrics, sensing
from .actuators import LAB_DISTURBANCE_SCALE, saturation_options
from .log_fields import ACTUATOR_FIELDS, LOG_WIDTHS
from .noise import NOISE_SIGNALS as NOISE_SIGNALS  # kept importable from here
from .noise import noise_per_signal as noise_per_signal
from .noise import noise_vectors as _noise
from .results import SENSING_FIELDS, VECTOR_FIELDS, RunSummary, SimulationResult
from .run_spec import RunSpec
from .scenario import GAIN_DEFAULTS, Gains, Scenario, flat_values

# The laws' names, from the C++ ControllerKind (to_string): the one list of them.
CONTROLLERS: tuple[str, ...] = _core.CONTROLLERS
# The measurement-noise generators (SimulationConfig.noise_generator): docs/monte_carlo.md.
NOISE_GENERATORS: tuple[str, ...] = _core.NOISE_GENERATORS
_COMPONENTS = {
    "observer": "observer_discretization",
    "filter": "filter_discretization",
    "compensator": "compensator_discretization",
}
# simulate() refuses a run whose log would need more memory than this (ValueError naming
# duration and the bytes needed, before anything is allocated). Raise it if you mean it.
MAX_LOG_BYTES = 2 * 1024**3
# The named disturbances built on (50): their factor on it. The one table of them (the
# sweep's fields read it too).
DISTURBANCE_PRESETS: dict[str, float] = {"paper": 1.0, "paper_tenth": 0.1, "paper_lab": LAB_DISTURBANCE_SCALE}
# The keys of make_controller(limits=...): the fields of the C++ ActuatorLimits (S-10 for bandwidth).
LIMIT_KEYS: tuple[str, ...] = tuple(_core.ActuatorLimits.FIELDS)


def _bytes_per_row(fields: Sequence[str]) -> int:
    return 8 + 4 + sum(LOG_WIDTHS.get(f, 3) for f in fields) * 8  # t, status and the (N, width) logs


def _log_bytes(cfg: _core.SimulationConfig, fields: Sequence[str]) -> int:
    rows = int(round(cfg.duration / cfg.dt)) // cfg.decimation + 1
    return rows * _bytes_per_row(fields)


def check_log_bytes(needed: int, what: str, remedy: str, kind: str = "log") -> None:
    """ValueError before anything is allocated when ``what`` needs more than MAX_LOG_BYTES of
    memory (``needed`` bytes); ``remedy`` says what to lower. Every entry point that keeps a
    log or evaluates a function on a grid asks this first."""
    if needed > MAX_LOG_BYTES:
        raise ValueError(
            f"{what} needs {needed} bytes of {kind}, more than MAX_LOG_BYTES = {MAX_LOG_BYTES} "
            f"(shipbs.simulation.MAX_LOG_BYTES): {remedy}"
        )


def controller_params(
    gains: Union[None, str, Gains, Mapping[str, Any]] = None,
    discretization: Union[str, Mapping[str, str]] = "implicit",
    limits: Optional[Mapping[str, Any]] = None,
    use_true_disturbance: bool = False,
    saturation_aware: Union[bool, Mapping[str, Any], None] = False,
    **gain_values: Any,
) -> _core.ControllerParams:
    """The C++ ControllerParams of make_controller's arguments (types and shapes checked here,
    values by the C++ check() when the controller is built)."""
    values = _gains(gains).as_dict()
    unknown = sorted(set(gain_values) - set(values))
    if unknown:
        raise TypeError(f"unknown gain(s) {', '.join(unknown)}; known: {', '.join(values)}")
    values.update(gain_values)
    for component, value in _discretization(discretization).items():
        values[_COMPONENTS[component]] = value
    for key, value in _limits(limits).items():
        values[key] = value  # "magnitude" / "rate" / "bandwidth": the flat names of ControllerParams.limits
    values["use_true_disturbance"] = use_true_disturbance
    # beta_rate_max defaults from tau_max / diag(M) of CyberShip II (pass a dict for another vessel)
    sat = saturation_options(saturation_aware, _limits(limits), _core.cybership2())
    if sat:
        values["saturation"] = _core.SaturationAwareParams(
            enabled=True, beta_max=sat["beta_max"], beta_rate_max=sat["beta_rate_max"]
        )
    return _core.ControllerParams(**values)


def make_controller(
    name: str = "nonsingular",
    model: Optional[_core.VesselModel] = None,
    *,
    gains: Union[None, str, Gains, Mapping[str, Any]] = None,
    discretization: Union[str, Mapping[str, str]] = "implicit",
    limits: Optional[Mapping[str, Any]] = None,
    use_true_disturbance: bool = False,
    saturation_aware: Union[bool, Mapping[str, Any], None] = False,
    **gain_values: Any,
) -> _core.Controller:
    """A controller by name (one of CONTROLLERS): "traditional" (46), "singular" (47),
    "nonsingular" (S-5) or "paper_literal" ((38) as printed). Gains from ``gains`` (a Gains)
    updated by keyword values (k1=..., l2=..., scalars or length-3); defaults are the paper's.
    ``model`` defaults to cybership2(). ``discretization`` is "implicit", "explicit" or a dict
    per component ("observer", "filter", "compensator"); ``limits`` a dict with "magnitude"
    and/or "rate" (scalars or length-3). ``saturation_aware`` (True or a dict with "beta_max"
    and/or "beta_rate_max") turns on the saturation-aware filter and compensator of the
    nonsingular laws (SPEC §12; defaults: shipbs.actuators.saturation_defaults). Raises
    ValueError naming a bad parameter. For the C++ struct itself: shipbs.ControllerParams and _core.make_controller(name, model, params).
    """
    if not isinstance(name, str):
        raise TypeError(f"controller must be a str, got {type(name).__name__}")
    if model is not None and not isinstance(model, _core.VesselModel):
        raise TypeError(f"model must be a shipbs.VesselModel (e.g. shipbs.cybership2()), got {type(model).__name__}")
    params = controller_params(gains, discretization, limits, use_true_disturbance, saturation_aware, **gain_values)
    return _core.make_controller(name, model if model is not None else _core.cybership2(), params)


def _fields(spec: Optional[Sequence[str]], sensing: bool = False, actuators: bool = False) -> tuple[str, ...]:
    """The logs to keep, in VECTOR_FIELDS order; None means all (with the SENSING_FIELDS
    when a run has a sensor, the ACTUATOR_FIELDS when it drives the plant through the actuators)."""
    known = VECTOR_FIELDS + SENSING_FIELDS + ACTUATOR_FIELDS
    if spec is None:
        return VECTOR_FIELDS + (SENSING_FIELDS if sensing else ()) + (ACTUATOR_FIELDS if actuators else ())
    if isinstance(spec, str) or not isinstance(spec, (list, tuple, set, frozenset)):
        raise TypeError(f"fields must be a list of field names, got {type(spec).__name__}")
    for f in spec:
        if not isinstance(f, str):
            raise TypeError(f"fields must hold str names, got {type(f).__name__}")
        if f not in known and f not in ("t", "status"):
            raise ValueError(f"fields: unknown field {f!r}; known: {', '.join(known)}")
    return tuple(f for f in known if f in spec)


def _gains(gains: Any, noise_std: Any = 1e-3, dt: float = 1e-3) -> Gains:
    """A Gains from None (the paper's), a Gains, a preset name ("paper"; "robust": Gains.robust
    for ``noise_std`` and ``dt``, docs/noise.md), or a dict of gain values."""
    if gains is None or (isinstance(gains, str) and gains == "paper"):
        return Gains()
    if isinstance(gains, Gains):
        return gains
    if isinstance(gains, str):
        if gains == "robust":
            return Gains.robust(noise_std if noise_std is not None else 0.0, dt)
        raise ValueError(f"gains must be a Gains, a dict, 'paper' or 'robust', got {gains!r}")
    if isinstance(gains, Mapping):
        known = Gains().as_dict()
        unknown = sorted(set(gains) - set(known), key=str)
        if unknown:
            raise TypeError(f"gains has unknown gain(s) {', '.join(map(str, unknown))}; known: {', '.join(known)}")
        return Gains(**gains)
    raise TypeError(
        f"gains must be a shipbs.Gains, a dict of gain values, 'paper' or 'robust', got {type(gains).__name__}"
    )


def _check_robust_replaces_paper_gains(own: Gains) -> None:
    """gains="robust" is the paper's gains made noise-proof: on a scenario with gains of its own
    (lab_scenario) it would throw them away without a word. Refused, naming what differs."""
    paper, mine = Gains().as_dict(), own.as_dict()
    differ = [k for k in paper if not np.array_equal(np.asarray(paper[k]), np.asarray(mine[k]))]
    if differ:
        raise ValueError(
            f"gains='robust' would replace scenario.gains, which are not the paper's (they differ in "
            f"{', '.join(differ)}): 'robust' is the paper's gains made noise-proof (docs/noise.md). Keep the "
            "scenario's gains (leave gains unset) or pass a Gains, e.g. Gains.robust(noise_std, dt), explicitly"
        )


def _discretization(spec: Union[str, Mapping[str, str]]) -> dict[str, str]:
    if isinstance(spec, str):
        if spec not in _core.DISCRETIZATIONS:
            raise ValueError(f"discretization must be 'implicit' or 'explicit' (or a dict per component), got {spec!r}")
        return dict.fromkeys(_COMPONENTS, spec)
    if isinstance(spec, Mapping):
        unknown = sorted(set(spec) - set(_COMPONENTS))
        if unknown:
            raise ValueError(f"discretization has unknown component(s) {unknown}; known: {list(_COMPONENTS)}")
        return dict(spec)
    raise TypeError(f"discretization must be a str or a dict, got {type(spec).__name__}")


def _limits(spec: Optional[Mapping[str, Any]]) -> dict[str, Any]:
    if spec is None:
        return {}
    if not isinstance(spec, Mapping):
        raise TypeError(f"limits must be a dict with 'magnitude', 'rate' and/or 'bandwidth', got {type(spec).__name__}")
    unknown = sorted(set(spec) - set(LIMIT_KEYS))
    if unknown:
        raise ValueError(f"limits has unknown key(s) {unknown}; known: {list(LIMIT_KEYS)}")
    return dict(spec)


def stage_grid(dt: float, substeps: int, duration: float) -> np.ndarray:
    """Every time at which the plant's RK4 stages (and the controller) read the reference or
    the disturbance: spacing dt / (2 substeps), from 0 to one sample past the end."""
    return np.arange(stage_points(dt, substeps, duration)) * (dt / (2 * substeps))


def stage_points(dt: float, substeps: int, duration: float) -> int:
    """The length of stage_grid(dt, substeps, duration), without building it."""
    return (int(round(duration / dt)) + 1) * 2 * substeps + 1


# Points per vectorized call of a user's function: bounds the memory of one call (a 300 s run
# at substeps=100 has 6e7 stage times) and the time until Ctrl-C is seen.
EVALUATION_CHUNK = 1 << 16


def _evaluate(fn: Callable, t: np.ndarray, width: int, name: str) -> np.ndarray:
    """fn on every t: vectorized calls on chunks of EVALUATION_CHUNK times when fn accepts
    arrays and agrees with scalar calls at a few points, else one Python call per point (the
    cost noted in docs/python.md). A vectorized fn may return (N, width) rows or (width, N)
    columns: the probe (PROBE_POINTS times, never ambiguous) decides which, and every chunk is
    read that way (no chunk is shorter than the probe). The user's exception is raised again as
    ValueError naming the time; MemoryError and KeyboardInterrupt pass through untouched."""

    def call(x: Any, when: str) -> np.ndarray:
        try:
            return np.asarray(fn(x), dtype=float)
        except (MemoryError, KeyboardInterrupt):
            raise
        except Exception as e:
            raise ValueError(f"{name} raised {type(e).__name__} at {when}: {e}") from e

    def scalar_rows(ts: np.ndarray) -> np.ndarray:
        return np.array([call(float(x), f"t = {float(x)!r}").reshape(-1) for x in ts])

    def vector(ts: np.ndarray) -> Optional[np.ndarray]:
        """One vectorized call on ts, or None if fn does not take arrays."""
        try:
            with np.errstate(all="ignore"):
                return np.asarray(fn(ts), dtype=float)
        except (MemoryError, KeyboardInterrupt):
            raise
        except Exception:
            return None

    def as_rows(v: Optional[np.ndarray], n: int, layout: str) -> Optional[np.ndarray]:
        if v is None:
            return None
        if layout == "rows" and v.shape == (n, width):
            return v
        if layout == "columns" and v.shape == (width, n):
            return v.T
        return None

    n_probe = min(PROBE_POINTS, len(t))
    probe = t[np.linspace(0, len(t) - 1, n_probe).round().astype(int)]
    expected = scalar_rows(probe)
    if expected.shape != (n_probe, width):
        raise ValueError(f"{name} must return {width} numbers per time, got shape {expected.shape[1:]}")
    if len(t) < 2 * PROBE_POINTS:  # a grid this short: the scalar calls cost nothing
        return scalar_rows(t)
    v = vector(probe)
    layout = next((lay for lay in ("rows", "columns") if as_rows(v, n_probe, lay) is not None), None)
    probed = as_rows(v, n_probe, layout) if layout else None
    if probed is None or not np.allclose(probed, expected, rtol=1e-12, atol=1e-12):
        return scalar_rows(t)
    out = np.empty((len(t), width))
    starts = list(range(0, len(t), EVALUATION_CHUNK))
    if len(starts) > 1 and len(t) - starts[-1] < PROBE_POINTS:
        starts.pop()  # the short tail joins the chunk before it
    for start, stop in zip(starts, [*starts[1:], len(t)]):
        chunk = t[start:stop]
        rows = as_rows(vector(chunk), len(chunk), layout)  # type: ignore[arg-type]
        if rows is None:  # vectorized on the probe, failing here: the error, with its times
            call(chunk, f"t in [{chunk[0]!r}, {chunk[-1]!r}]")
            raise ValueError(f"{name} returned a wrong shape for t in [{chunk[0]!r}, {chunk[-1]!r}]")
        out[start:stop] = rows
    return out


# Times of the probe that decides whether a callable is vectorized: more than any output's
# width (3 per output) so that (N, 3) and (3, N) cannot be confused.
PROBE_POINTS = 5


def _reference_columns(spec: Callable) -> Callable:
    """The reference callable as one function of t: its three outputs stacked to 9 numbers per
    time; per output (N, 3) rows are turned into (3, N) columns first (N != 3: see _evaluate)."""

    def stacked(t: Any) -> np.ndarray:
        outputs = [np.asarray(a, dtype=float) for a in spec(t)]
        n = np.size(t)
        if np.ndim(t):
            outputs = [a.T if a.shape == (n, 3) and n != 3 else a for a in outputs]
        return np.concatenate(outputs, axis=0)

    return stacked


def check_grid_bytes(points: int, width: int, name: str, dt: float, substeps: int, duration: float) -> None:
    """A Python callable's values on the stage grid (the grid, the values, the C++ copy of
    them) must fit under MAX_LOG_BYTES: refused, naming the run's sizes, before any call."""
    check_log_bytes(
        points * (8 + 2 * width * 8),
        f"evaluating the {name} on {points} stage times (duration={duration!r} s, dt={dt!r} s, substeps={substeps})",
        f"shorten duration, lower substeps or give the {name} as a shipbs Reference/Disturbance object",
        kind="memory",
    )


def _reference(spec: Any, grid: np.ndarray) -> _core.Reference:
    if isinstance(spec, _core.FeedbackReference):  # guidance: the run's reference is unused
        return _core.PaperReference()
    if isinstance(spec, str):
        if spec == "paper":
            return _core.PaperReference()
        raise ValueError(f"reference must be 'paper', a callable, a Reference or a dict of samples, got {spec!r}")
    if isinstance(spec, _core.Reference):
        return spec
    if isinstance(spec, Mapping):
        t0, h = _uniform(spec, "reference", ("eta", "eta_dot", "eta_ddot"))
        return _core.SampledReference(t0, h, spec["eta"], spec["eta_dot"], spec["eta_ddot"])
    if callable(spec):
        v = _evaluate(_reference_columns(spec), grid, 9, "reference")
        return _core.SampledReference(0.0, grid[1] - grid[0], v[:, 0:3], v[:, 3:6], v[:, 6:9])
    raise TypeError(f"reference must be 'paper', a callable, a Reference or a dict, got {type(spec).__name__}")


def _disturbance(spec: Any, grid: np.ndarray) -> _core.Disturbance:
    if spec is None:
        return _core.ConstantDisturbance(0.0)
    if isinstance(spec, str):
        if spec in DISTURBANCE_PRESETS:
            return _core.PaperDisturbance(DISTURBANCE_PRESETS[spec])
        if spec == "zero":
            return _core.ConstantDisturbance(0.0)
        raise ValueError(
            f"scenario.disturbance must be 'paper', 'paper_tenth', 'paper_lab', 'zero', a length-3 constant, "
            f"a callable, a Disturbance or a dict of samples, got {spec!r}"
        )
    if isinstance(spec, _core.Disturbance):
        return spec
    if isinstance(spec, Mapping):
        t0, h = _uniform(spec, "disturbance", ("d",))
        return _core.SampledDisturbance(t0, h, spec["d"])
    if callable(spec):
        return _core.SampledDisturbance(0.0, grid[1] - grid[0], _evaluate(spec, grid, 3, "disturbance"))
    return _constant_disturbance(spec)


def _constant_disturbance(spec: Any) -> _core.ConstantDisturbance:
    """A constant disturbance: a number or 3 finite numbers, checked naming scenario.disturbance."""
    try:
        d = np.asarray(spec, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(
            f"scenario.disturbance must be a preset name, a number or 3 numbers, a callable, a Disturbance "
            f"or a dict of samples, got {type(spec).__name__} {spec!r}"
        ) from None
    if d.shape not in ((), (3,)) or not np.all(np.isfinite(d)):
        raise ValueError(f"scenario.disturbance as a constant must be a number or 3 finite numbers, got {spec!r}")
    return _core.ConstantDisturbance(d if d.ndim else float(d))


def _uniform(spec: Mapping, name: str, values: Sequence[str]) -> tuple[float, float]:
    for key in ("t", *values):
        if key not in spec:
            raise ValueError(f"{name} samples need a {key!r} array")
    t = np.asarray(spec["t"], dtype=float)
    if t.ndim != 1 or len(t) < 2:
        raise ValueError(f"{name}['t'] must be 1-D with at least 2 times")
    for key in values:
        n = len(np.asarray(spec[key]))
        if n != len(t):
            raise ValueError(f"{name}[{key!r}] has {n} rows but {name}['t'] has {len(t)} times: one value row per time")
    h = np.diff(t)
    if not np.allclose(h, h[0], rtol=1e-9, atol=0.0) or h[0] <= 0:
        raise ValueError(f"{name}['t'] must be uniformly spaced and increasing")
    return float(t[0]), float(h[0])


def simulate(
    scenario: Optional[Scenario] = None,
    controller: Union[str, _core.Controller] = "nonsingular",
    *,
    dt: Optional[float] = None,
    substeps: Optional[int] = None,
    integrator: Optional[str] = None,
    discretization: Union[str, Mapping[str, str]] = "implicit",
    noise_std: Any = None,
    seed: Optional[int] = None,
    decimation: Optional[int] = None,
    duration: Optional[float] = None,
    plant: Optional[_core.VesselModel] = None,
    limits: Optional[Mapping[str, Any]] = None,
    use_true_disturbance: bool = False,
    wrap_heading: Optional[bool] = None,
    stop_on_error: Optional[bool] = None,
    fields: Optional[Sequence[str]] = None,
    divergence_bound: Optional[float] = None,
    config: Optional[_core.SimulationConfig] = None,
    gains: Union[None, str, Gains] = None,
    sensor: Optional[Mapping[str, Any]] = None,
    estimator: Union[str, Mapping[str, Any], None] = None,
    noise_generator: Optional[str] = None,
    saturation_aware: Union[None, bool, Mapping[str, Any]] = None,
    actuators: Union[None, bool, _core.ActuatorSystemParams] = None,
    environment: Optional[_core.Environment] = None,
) -> SimulationResult:
    """Run the closed loop of ``scenario`` (default: the paper's) with the named controller.

    The controller is sampled every ``dt`` (default 1 ms) with tau held; the plant is
    integrated with ``substeps`` RK4 (or "euler") steps per sample. ``noise_std`` is a float
    for every measured component or {"eta": len3, "nu": len3}; ``seed`` seeds it; ``noise_generator`` "ziggurat" (default) or
    "standard" (std::normal_distribution, the stream of earlier runs and of ``shipbs paper``; the
    same N(0, 1) law, 6x dearer; docs/monte_carlo.md). ``plant``
    is a VesselModel for the plant only (model-error studies; the controller keeps
    ``scenario.vessel``). ``duration`` overrides the scenario's. Returns a SimulationResult
    with every ``decimation``-th sample; ``fields`` names the (N, 3) logs to keep (default
    all of VECTOR_FIELDS; ``t`` and ``status`` always) — fewer fields, less memory and time
    for long runs. The run stops with ``summary["plant_diverged"]`` once a plant state
    component exceeds ``divergence_bound`` (default 1e9) in magnitude (or is non-finite).
    ``limits``, ``saturation_aware`` (see make_controller) and ``actuators`` (True, or a
    shipbs.ActuatorSystemParams for other actuator parameters or allocation weights: the plant
    receives what CyberShip II's actuators deliver, logged as ``tau_applied``, with the
    commands in ``propeller_speed``, ``rudder_angle`` and ``tunnel_thruster``) default to the
    scenario's. ``environment`` is a shipbs.Environment (SPEC §13, docs/missions.md): an ocean
    current in the plant, wave motion on the measured pose, wave-drift loads added to the
    plant's disturbance (``environment.wave_drift``), the velocity measured through the water
    (default: the config's, calm water).
    ``config`` is a shipbs.SimulationConfig to start from (the keywords above change it;
    defaults are the C++ struct's). The loop runs in C++ without the GIL, so threads run
    simulations in parallel; Ctrl-C stops it (KeyboardInterrupt). Python callables for the
    reference or disturbance are evaluated before the run, in bounded chunks, on all plant
    stage times (spacing dt / (2 substeps)).
    ``gains`` overrides ``scenario.gains``: a Gains, "paper", or "robust" (Gains.robust sized
    from this run's ``noise_std`` and ``dt``, docs/noise.md).
    ``sensor`` and/or ``estimator`` put a sensor model and a state estimator in front of the
    controller (shipbs.sensing, docs/sensing.md; then ``noise_std`` and ``wrap_heading`` must
    be left unset): eta_hat, nu_hat and the estimator's d_est are logged beside the truth.
    """
    # The arguments as given are the run's specification (RunSpec: the one list of the options).
    return simulate_spec(RunSpec.of(**dict(locals())))


def simulate_spec(spec: RunSpec) -> SimulationResult:
    """The run of a RunSpec (what simulate() builds from its arguments; sweeps and mission
    files build one too)."""
    if not isinstance(spec, RunSpec):
        raise TypeError(f"spec must be a shipbs.RunSpec, got {type(spec).__name__}")
    run = prepare(spec)
    # A second user of the same Controller meanwhile is refused by the bindings (RuntimeError).
    ctrl, plant_model, reference, disturbance, eta0, nu0 = run.core_args
    arrays, counts = _core.run_closed_loop(
        ctrl, plant_model, reference, disturbance, eta0, nu0, run.cfg, fields=list(run.logged), guidance=run.guidance
    )
    return _result(run, arrays, counts)


class _PreparedRun:
    """The checked inputs of one core run and what its SimulationResult records."""

    def __init__(
        self,
        core_args: tuple,
        cfg: Any,
        logged: tuple,
        ctrl: Any,
        name: str,
        limits: Any,
        plant_differs: bool,
        sensing_described: Any = None,
    ) -> None:
        self.core_args, self.cfg, self.logged, self.ctrl, self.name = core_args, cfg, logged, ctrl, name
        self.limits, self.plant_differs = limits, plant_differs
        self.sensing_described = sensing_described
        self.guidance: Any = None  # a FeedbackReference (path following, set-points) or None


def prepare(spec: RunSpec) -> _PreparedRun:
    """The core objects of a run, built from its RunSpec (fresh ones each call: a Controller
    holds one run's state) and checked by the C++ check()."""
    sc, controller, config = spec.scenario, spec.controller, spec.config
    noise_std, wrap_heading, sensor, estimator = spec.noise_std, spec.wrap_heading, spec.sensor, spec.estimator
    gains, limits, plant, fields = spec.gains, spec.limits, spec.plant, spec.fields
    duration, environment, actuators = spec.duration, spec.environment, spec.actuators
    noise_eta, noise_nu = _noise(noise_std)
    changes = {
        "dt": spec.dt,
        "substeps": spec.substeps,
        "integrator": spec.integrator,
        "seed": spec.seed,
        "decimation": spec.decimation,
        "wrap_measured_heading": wrap_heading,
        "stop_on_error": spec.stop_on_error,
        "divergence_bound": spec.divergence_bound,
        "noise_eta_std": noise_eta,
        "noise_nu_std": noise_nu,
        "noise_generator": spec.noise_generator,
    }
    act = sc.actuators if actuators is None else actuators
    if isinstance(act, _core.ActuatorSystemParams):
        changes["actuators"] = act
        act = True
    if not isinstance(act, bool):  # scenario.actuators (RunSpec checked the argument)
        raise TypeError(f"actuators must be a bool or a shipbs.ActuatorSystemParams, got {type(act).__name__}")
    if act:
        changes["drive_through_actuators"] = True  # SPEC §12: the plant gets what the actuators deliver
    changes["environment"] = environment
    cfg = (config if config is not None else _core.SimulationConfig()).replace(
        duration=sc.duration if duration is None else duration, **{k: v for k, v in changes.items() if v is not None}
    )
    if spec.has_sensor:  # RunSpec refused full-state measurement options beside it
        cfg.check()  # dt first: the sensor's rates are checked against it
        # the estimators' wave model is the sea's unless given (docs/sensing.md)
        cfg.sensing = sensing.sensing_config(sensor, estimator, cfg.dt, sc.vessel, cfg.environment.wave)
    cfg.check()  # the C++ check(): ValueError naming the field and its value
    logged = _fields(fields, cfg.sensing.enabled, cfg.drive_through_actuators)
    check_log_bytes(
        _log_bytes(cfg, logged),
        f"duration={cfg.duration!r} s at dt={cfg.dt!r} s with decimation={cfg.decimation}",
        "raise decimation or shorten duration",
    )
    if not isinstance(sc.vessel, _core.VesselModel):
        raise TypeError(f"scenario.vessel must be a VesselModel, got {type(sc.vessel).__name__}")

    if isinstance(controller, _core.Controller):  # RunSpec refused the options of a controller built here
        ctrl, name = controller, controller.kind
    else:
        if isinstance(gains, str) and gains == "robust":
            _check_robust_replaces_paper_gains(sc.gains)
        if isinstance(gains, str) and gains == "robust" and cfg.sensing.enabled:
            # With a sensor the preset is sized from what it measures: its noise and its rate.
            sigma, period = sensing.robust_noise(cfg.sensing, cfg.dt)
            run_gains = _gains(gains, sigma, period)
        else:
            run_gains = sc.gains if gains is None else _gains(gains, noise_std, cfg.dt)
        limits = sc.limits if limits is None else limits
        ctrl = make_controller(
            controller,
            sc.vessel,
            gains=run_gains,
            discretization=spec.discretization,
            limits=limits,
            use_true_disturbance=spec.use_true_disturbance,
            saturation_aware=sc.saturation_aware if spec.saturation_aware is None else spec.saturation_aware,
        )
        name = controller
    guidance = sc.reference if isinstance(sc.reference, _core.FeedbackReference) else None
    if guidance is not None and abs(guidance.period - cfg.dt) > 1e-9 * cfg.dt:
        # updated every dt: a reference model built for another period runs at the wrong speed
        raise ValueError(
            f"scenario.reference (a {type(guidance).__name__}) was built for h = {guidance.period!r} s, but the "
            f"run's dt = {cfg.dt!r} s: build it with h = dt"
        )
    needs_grid = (
        guidance is None
        and callable(sc.reference)
        and not isinstance(sc.reference, _core.Reference)
        or callable(sc.disturbance)
        and not isinstance(sc.disturbance, _core.Disturbance)
    )
    if needs_grid:
        points = stage_points(cfg.dt, cfg.substeps, cfg.duration)
        for what, signal, width in (("reference", sc.reference, 9), ("disturbance", sc.disturbance, 3)):
            if callable(signal) and not isinstance(signal, (_core.Reference, _core.Disturbance)):
                check_grid_bytes(points, width, what, cfg.dt, cfg.substeps, cfg.duration)
    grid = stage_grid(cfg.dt, cfg.substeps, cfg.duration) if needs_grid else np.zeros(2)
    reference = _reference(sc.reference, grid)
    disturbance = _disturbance(sc.disturbance, grid)

    core_args = (ctrl, plant if plant is not None else sc.vessel, reference, disturbance, sc.eta0, sc.nu0)
    described = (
        sensing.describe(sensor, estimator, cfg.environment.wave)
        if sensor is not None or estimator is not None
        else None
    )
    run = _PreparedRun(core_args, cfg, logged, ctrl, name, limits, plant is not None, described)
    run.guidance = guidance
    return run


def _result(run: _PreparedRun, arrays: dict, counts: dict) -> SimulationResult:
    cfg, ctrl, name, limits = run.cfg, run.ctrl, run.name, run.limits
    rows = counts["rows"]
    if rows < len(arrays["t"]):
        arrays = {k: v[:rows].copy() for k, v in arrays.items()}
    params = ctrl.params
    flat = flat_values(params)
    config_out = {
        "dt": cfg.dt,
        "substeps": cfg.substeps,
        "integrator": cfg.integrator,
        "duration": cfg.duration,
        "discretization": {c: flat[k] for c, k in _COMPONENTS.items()},
        "noise_std": {"eta": cfg.noise_eta_std.tolist(), "nu": cfg.noise_nu_std.tolist()},
        "seed": cfg.seed,
        "noise_generator": cfg.noise_generator,
        "decimation": cfg.decimation,
        "limits": limits,
        "plant_differs": run.plant_differs,
        "use_true_disturbance": params.use_true_disturbance,
        "wrap_heading": cfg.wrap_measured_heading,
        "stop_on_error": cfg.stop_on_error,
        "divergence_bound": cfg.divergence_bound,
        "gains": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in flat.items() if k in GAIN_DEFAULTS},
        "sensing": run.sensing_described,
        "environment": _plain_struct(cfg.environment),
    }
    return SimulationResult(arrays, name, cfg.dt, config_out, counts)


def _plain_struct(p: Any) -> dict[str, Any]:
    """A bound C++ struct as JSON-able nested dicts of its fields."""
    out: dict[str, Any] = {}
    for name in type(p).FIELDS:
        v = getattr(p, name)
        out[name] = _plain_struct(v) if hasattr(type(v), "FIELDS") else (v.tolist() if isinstance(v, np.ndarray) else v)
    return out


class ScoredRun:
    """One run of :func:`simulate_many`: ``metrics`` (the :func:`shipbs.metrics.summarize`
    dict, computed in C++ while simulating), ``summary`` (the status counts, as
    SimulationResult.summary), ``last_t`` (the time of the last row) and ``trace`` (the
    SimulationResult when traces were asked for, else None)."""

    __slots__ = ("metrics", "summary", "trace", "last_t")

    def __init__(self, metrics: dict, summary: RunSummary, trace: Optional[SimulationResult], last_t: float) -> None:
        self.metrics, self.summary, self.trace, self.last_t = metrics, summary, trace, last_t

    def __repr__(self) -> str:
        key = next((k for k in self.metrics if k.startswith("max_pos_after")), "max_pos_m")
        return f"ScoredRun({key}={self.metrics[key]:.3g}, samples={self.summary['samples']})"


def simulate_many(
    runs: Iterable[Any],
    *,
    threads: Optional[int] = None,
    traces: bool = False,
    after: float = 20.0,
    thresholds: Sequence[float] = (1e-2, 1e-3),
    **common: Any,
) -> list[ScoredRun]:
    """Many closed loops in one call, on C++ worker threads with the GIL released.

    Each item of ``runs`` is a Scenario, a ``(Scenario, kwargs)`` pair or a RunSpec; the kwargs
    are simulate()'s keyword arguments for that run, on top of ``common`` (shared by every run;
    ``controller`` may be among them, as a name: each run gets its own Controller). Returns a
    ScoredRun per run, in order, whose metrics equal ``shipbs.metrics.summarize(simulate(...),
    after=after, thresholds=thresholds)`` of the same run alone (to round-off; the
    simulation itself is bit-identical). Without ``traces`` no log is kept: a run costs its
    C++ loop and nothing else. ``threads``: worker threads (default: one per core). A guided
    scenario (``reference`` a PathFollowingReference or SetpointReference) may appear in many
    runs: each run starts from a copy of its own, and the object itself is left as it was.
    """
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1):
        raise ValueError(f"threads must be an int >= 1, got {threads!r}")
    prepared = []
    for i, item in enumerate(runs):
        try:
            prepared.append(prepare(_spec_of(item, common)))
        except TypeError as e:
            raise TypeError(f"runs[{i}]: {e}") from e
        except ValueError as e:
            raise ValueError(f"runs[{i}]: {e}") from e
    return _run_scored(prepared, traces, after, thresholds, threads)


def simulate_scored(
    scenario: Union[Scenario, RunSpec], *, traces: bool = False, after: float = 20.0, **options: Any
) -> ScoredRun:
    """One run of :func:`simulate_many` on the calling thread, its errors unprefixed (the
    message names simulate()'s parameter, as simulate's would): what a sweep runs. ``scenario``
    may be a RunSpec (then no options)."""
    if isinstance(scenario, RunSpec):
        spec = scenario.replace(**options) if options else scenario
    else:
        spec = RunSpec.of(scenario, **options)
    [scored] = _run_scored([prepare(spec)], traces, after, (1e-2, 1e-3), 1)
    return scored


def _spec_of(item: Any, common: Mapping[str, Any]) -> RunSpec:
    """The RunSpec of one item of simulate_many's runs: a RunSpec (``common`` applied on top), a
    Scenario, or a (Scenario, options) pair."""
    if isinstance(item, RunSpec):
        return item.replace(**common) if common else item
    scenario, options = (item, {}) if not isinstance(item, tuple) else item
    if not isinstance(options, Mapping):
        raise TypeError(f"must be a Scenario, a RunSpec or a (Scenario, dict) pair, got a {type(options).__name__}")
    return RunSpec.of(scenario, **{**common, **options})


def _run_scored(
    prepared: list[_PreparedRun], traces: bool, after: float, thresholds: Sequence[float], threads: Optional[int]
) -> list[ScoredRun]:
    thresholds = tuple(float(x) for x in thresholds)
    if traces:
        check_log_bytes(
            sum(_log_bytes(r.cfg, r.logged) for r in prepared),
            f"simulate_many of {len(prepared)} runs with traces=True",
            "run fewer at once, raise decimation, keep fewer fields or shorten duration",
            kind="logs in total",
        )
    # A guidance (scenario.reference = a FeedbackReference) is a prototype: each run copies it.
    core_runs = [(*r.core_args, r.cfg, list(r.logged) if traces else None, r.guidance) for r in prepared]
    outcomes = _core.run_batch(core_runs, after=float(after), thresholds=list(thresholds), threads=int(threads or 0))
    results = []
    for run, (arrays, counts, scores) in zip(prepared, outcomes):
        trace = _result(run, arrays, counts) if arrays is not None else None
        summary = trace.summary if trace is not None else RunSummary(counts)
        results.append(
            ScoredRun(
                metrics.from_scores(scores, after=after, thresholds=thresholds), summary, trace, float(scores["t_last"])
            )
        )
    return results
