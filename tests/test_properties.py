"""Property-based tests (hypothesis): random parameters, states, references and
disturbances give either a clear error at construction or finite outputs and a status;
random garbage (NaN, +-inf, huge, tiny, wrong shapes, strings, None, bools) into every
public function gives a result or a ValueError/TypeError, never a crash, a hang or another
exception.

Profiles: "ci" (the default; derandomized, so CI is reproducible) and "thorough" (random,
many more examples). Choose with SHIPBS_HYPOTHESIS_PROFILE=thorough, or set the count with
SHIPBS_HYPOTHESIS_EXAMPLES=5000 (docs/reliability.md).
"""

import math
import os

import numpy as np
import pytest
import shipbs
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shipbs import _core

_EXAMPLES = os.environ.get("SHIPBS_HYPOTHESIS_EXAMPLES")
settings.register_profile(
    "ci",
    max_examples=int(_EXAMPLES or 40),
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "thorough", max_examples=int(_EXAMPLES or 2000), deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
PROFILE = settings.get_profile(os.environ.get("SHIPBS_HYPOTHESIS_PROFILE", "ci"))

VALID_STATUSES = {int(s) for s in shipbs.Status}
ALLOWED = (ValueError, TypeError)

# ---- strategies -----------------------------------------------------------------------------

special = st.sampled_from([math.nan, math.inf, -math.inf, 0.0, -0.0, 1e308, -1e308, 5e-324, 1e-300, -1.0])
any_float = st.one_of(special, st.floats(allow_nan=True, allow_infinity=True))


def vec(elements):
    return st.lists(elements, min_size=3, max_size=3).map(np.array)


# A gain: usually plausible (log-uniform 1e-3..1e4), sometimes garbage, scalar or per axis.
plausible_gain = st.floats(-3, 4).map(lambda e: 10.0**e)
gain = st.one_of(plausible_gain, vec(plausible_gain), special, vec(st.one_of(plausible_gain, special)))

garbage = st.one_of(
    any_float,
    st.integers(-(2**70), 2**70),
    st.booleans(),
    st.none(),
    st.text(max_size=4),
    st.binary(max_size=4),
    st.lists(any_float, max_size=5),  # wrong lengths, (3,) too
    st.lists(st.lists(any_float, min_size=3, max_size=3), min_size=1, max_size=4).map(np.array),  # (N, 3)
    st.sampled_from(
        [
            np.eye(3),
            np.zeros((2, 3)),
            np.zeros((0,)),
            np.zeros((3, 1)),
            np.array(1.0),
            np.zeros(3, dtype=complex),
            np.array(["a", "b", "c"]),
            np.array([1, None, 2], dtype=object),
            {"d11": [1, 2, 3, 4, 5]},
            {"x": 1},
            (1, 2, 3),
            [[1, 2], [3]],
            object(),
        ]
    ),
)

# ---- random parameters, states, references, disturbances -----------------------------------


@settings(PROFILE)
@given(
    name=st.sampled_from(shipbs.CONTROLLERS),
    k1=gain,
    k2=gain,
    s1=gain,
    s2=gain,
    gamma=st.one_of(st.floats(-0.5, 1.5), special),
    rho1=gain,
    rho2=gain,
    kappa1=gain,
    kappa2=gain,
    l1=gain,
    l2=gain,
    disc=st.sampled_from(["implicit", "explicit"]),
    limits=st.one_of(st.none(), st.fixed_dictionaries({"magnitude": gain}), st.fixed_dictionaries({"rate": gain})),
    seed=st.integers(0, 2**32 - 1),
)
@pytest.mark.slow
def test_random_parameters_error_at_construction_or_finite_steps(
    name, k1, k2, s1, s2, gamma, rho1, rho2, kappa1, kappa2, l1, l2, disc, limits, seed
):
    values = dict(
        k1=k1, k2=k2, s1=s1, s2=s2, gamma=gamma, rho1=rho1, rho2=rho2, kappa1=kappa1, kappa2=kappa2, l1=l1, l2=l2
    )
    try:
        c = shipbs.make_controller(name, discretization=disc, limits=limits, **values)
    except ValueError as e:
        # a clear error: names one of the parameters (or its component) and is about a real fault
        assert any(str(e).startswith(p) for p in list(values) + ["limits"]), str(e)
        bad = [p for p, v in values.items() if not (np.all(np.isfinite(v)) and np.all(np.asarray(v) > 0))]
        bad += ["gamma"] if not 0 < gamma < 1 else []
        lim = next(iter(limits.values())) if limits else 1.0
        assert bad or not np.all(np.asarray(lim) > 0), str(e)
        return
    # the constructor accepted: every gain was valid
    assert 0 < gamma < 1
    rng = np.random.default_rng(seed)
    h = 10.0 ** rng.uniform(-4, -1)
    for _ in range(25):
        eta = rng.normal(0, 10, 3)
        nu = rng.normal(0, 2, 3)
        out = c.step(eta, nu, rng.normal(0, 10, 3), rng.normal(0, 2, 3), rng.normal(0, 1, 3), h)
        assert int(out.status) in VALID_STATUSES
        assert np.isfinite(out.tau).all()
        if limits and "magnitude" in limits:
            assert (np.abs(out.tau) <= np.broadcast_to(limits["magnitude"], 3)).all()


@settings(PROFILE)
@given(
    name=st.sampled_from(shipbs.CONTROLLERS),
    eta0=vec(st.floats(-50, 50)),
    nu0=vec(st.floats(-2, 2)),
    amplitude=st.floats(-20, 20),
    omega=st.floats(-0.5, 0.5),
    scale=st.floats(-5, 5),
    d_const=vec(st.floats(-100, 100)),
    dt=st.sampled_from([1e-4, 1e-3, 1e-2, 1e-1]),
    noise=st.sampled_from([0.0, 1e-3]),
    seed=st.integers(0, 2**63),
)
def test_random_scenarios_give_finite_logs_and_statuses(
    name, eta0, nu0, amplitude, omega, scale, d_const, dt, noise, seed
):
    """Random initial states, references (49) of any size and speed, paper disturbances
    scaled by up to 5 plus a constant: the run ends with every logged tau finite and
    every status valid; if the plant leaves the finite range the run says so."""
    dist = (
        shipbs.SampledDisturbance(0.0, 1.0, np.outer(np.ones(2), d_const))
        if scale == 0
        else shipbs.PaperDisturbance(scale)
    )
    sc = shipbs.Scenario(
        eta0=eta0,
        nu0=nu0,
        reference=shipbs.PaperReference(amplitude, amplitude / 2, omega),
        disturbance=dist,
        duration=0.5 if dt < 1e-3 else 2.0,
    )
    r = shipbs.simulate(sc, name, dt=dt, noise_std=noise, seed=seed)
    n = len(r.t)
    assert n >= 1 and set(np.unique(r.status)) <= VALID_STATUSES
    assert np.isfinite(r.tau).all()
    assert (
        sum(r.summary[k] for k in ("ok", "saturated", "non_finite_input", "non_finite_output", "invalid_time_step"))
        == r.summary["samples"]
    )
    if not r.summary["plant_diverged"]:
        assert n == int(round(sc.duration / dt)) + 1 and np.isfinite(r.eta).all()


# ---- garbage into every public function -----------------------------------------------------

VM, REF, DIST = shipbs.cybership2(), shipbs.PaperReference(), shipbs.PaperDisturbance()


def _stepped_controller():
    c = _controller()
    c.step(np.ones(3), np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3), 1e-3)
    return c


def _short(x, lo, hi, to):
    """Valid run lengths are work, not faults: a number in (lo, hi), where the run would be
    accepted and long (up to the 2 GiB log limit), becomes `to`; garbage passes through."""
    real = isinstance(x, (int, float)) and not isinstance(x, bool)
    return to if real and lo < x < hi else x


def _controller():
    return shipbs.make_controller("nonsingular")


# name -> (callable, number of positional arguments to fill with garbage). Integer
# arguments that set an amount of work (substeps, decimation) are given separately below
# with bounded values: a valid 2**31 - 1 substeps is a long computation, not a fault.
PUBLIC = {
    "ssa": (shipbs.ssa, 1),
    "LosGuidance": (shipbs.LosGuidance, 2),
    "PathFollowingReference": (
        lambda a, b: shipbs.PathFollowingReference(shipbs.LosGuidance([[0, 0, 0.2], [5, 0, 0.2]]), a, position=b),
        2,
    ),
    "SetpointReference": (shipbs.SetpointReference, 3),
    "rotation": (shipbs.rotation, 1),
    "status_message": (shipbs.status_message, 1),
    "VesselModel": (shipbs.VesselModel, 2),
    "VesselModel.C": (VM.C, 1),
    "VesselModel.D": (VM.D, 1),
    "VesselModel.coriolis_damping_force": (VM.coriolis_damping_force, 1),
    "VesselModel.dynamics": (VM.dynamics, 4),
    "PaperReference": (shipbs.PaperReference, 3),
    "Reference.at": (REF.at, 1),
    "SampledReference": (shipbs.SampledReference, 5),
    "PaperDisturbance": (shipbs.PaperDisturbance, 1),
    "ConstantDisturbance": (shipbs.ConstantDisturbance, 1),
    "SinusoidalDisturbance": (shipbs.SinusoidalDisturbance, 4),
    "SampledDisturbance": (shipbs.SampledDisturbance, 3),
    "Disturbance.at": (DIST.at, 1),
    "Disturbance.sample": (DIST.sample, 1),
    "FiniteTimeDisturbanceObserver": (
        lambda a, b, c: shipbs.FiniteTimeDisturbanceObserver(None, kappa1=a, kappa2=b, discretization=c),
        3,
    ),
    "FiniteTimeDisturbanceObserver.reset": (lambda *a: shipbs.FiniteTimeDisturbanceObserver().reset(*a), 2),
    "FiniteTimeDisturbanceObserver.step": (lambda *a: shipbs.FiniteTimeDisturbanceObserver().step(*a), 3),
    "LevantDifferentiator": (lambda a, b, c: shipbs.LevantDifferentiator(l1=a, l2=b, discretization=c), 3),
    "LevantDifferentiator.reset": (lambda *a: shipbs.LevantDifferentiator().reset(*a), 1),
    "LevantDifferentiator.step": (lambda *a: shipbs.LevantDifferentiator().step(*a), 2),
    "FilterErrorCompensator": (
        lambda a, b, c, d, e: shipbs.FilterErrorCompensator(None, k1=a, k2=b, rho1=c, rho2=d, discretization=e),
        5,
    ),
    "FilterErrorCompensator.step": (lambda *a: shipbs.FilterErrorCompensator().step(*a), 3),
    "L1QuadraticSolver3": (shipbs.L1QuadraticSolver3, 1),
    "SaturationAwareParams": (lambda a, b: shipbs.SaturationAwareParams(beta_max=a, beta_rate_max=b), 2),
    "CyberShip2Actuators.forces": (lambda *a: shipbs.CyberShip2Actuators().forces(*a), 2),
    "CyberShip2Actuators.tau": (lambda *a: shipbs.CyberShip2Actuators().tau(*a), 2),
    "CyberShip2Actuators.force_bounds": (lambda *a: shipbs.CyberShip2Actuators().force_bounds(*a), 3),
    "CyberShip2Actuators.commands": (lambda *a: shipbs.CyberShip2Actuators().commands(*a), 4),
    "ThrustAllocator": (shipbs.ThrustAllocator, 4),
    "ThrustAllocator.allocate": (lambda *a: shipbs.ThrustAllocator(shipbs.CyberShip2Actuators().B).allocate(*a), 3),
    "ThrustAllocator.pseudo_inverse": (
        lambda *a: shipbs.ThrustAllocator(shipbs.CyberShip2Actuators().B).pseudo_inverse(*a),
        1,
    ),
    "PseudoInverseAllocator": (shipbs.PseudoInverseAllocator, 4),
    "PseudoInverseAllocator.allocate": (
        lambda *a: shipbs.PseudoInverseAllocator(shipbs.CyberShip2Actuators().B).allocate(*a),
        3,
    ),
    "ActuatorSystem": (shipbs.ActuatorSystem, 2),
    "ActuatorSystem.step": (lambda *a: shipbs.ActuatorSystem().step(*a), 3),
    "lab_scenario": (lambda *a: shipbs.simulate(shipbs.lab_scenario(eta0=a[0]), duration=0.01), 1),
    "L1QuadraticSolver3.solve": (lambda *a: shipbs.L1QuadraticSolver3(np.eye(3)).solve(*a), 2),
    "L1QuadraticSolver3.cost": (lambda *a: shipbs.L1QuadraticSolver3(np.eye(3)).cost(*a), 3),
    "L1QuadraticSolver3.optimality_residual": (
        lambda *a: shipbs.L1QuadraticSolver3(np.eye(3)).optimality_residual(*a),
        3,
    ),
    "make_controller": (lambda name, model: shipbs.make_controller(name, model), 2),
    "make_controller gains": (
        lambda k1, gamma, l2, lim: shipbs.make_controller(
            "nonsingular", k1=k1, gamma=gamma, l2=l2, limits={"magnitude": lim}
        ),
        4,
    ),
    "Controller.reset": (lambda *a: _controller().reset(*a), 2),
    "Controller.step": (lambda *a: _controller().step(*a), 6),
    "Controller.step after a good one": (lambda *a: _stepped_controller().step(*a), 6),
    "integrate": (lambda *a: shipbs.integrate(VM, DIST, *a), 5),
    "Scenario + simulate": (
        lambda eta0, nu0, dist, dt: shipbs.simulate(
            shipbs.Scenario(eta0=eta0, nu0=nu0, disturbance=dist, duration=0.05), dt=_short(dt, 5e-14, 1e-4, 1e-4)
        ),
        4,
    ),
    "simulate options": (
        lambda dur, noise, seed, integ: shipbs.simulate(
            duration=_short(dur, 0.0, 1e9, 0.05), noise_std=noise, seed=seed, integrator=integ
        ),
        4,
    ),
    "WaypointTrajectory": (lambda w, a, b: shipbs.WaypointTrajectory(w, turn_distance=a, ramp_time=b), 3),
    "WaypointTrajectoryParams": (lambda w, a: shipbs.WaypointTrajectoryParams(waypoints=w, ramp_time=a).check(), 2),
    "LosGuidanceParams": (lambda w, m, k: shipbs.LosGuidanceParams(waypoints=w, method=m, kappa=k).check(), 3),
    "Environment": (
        lambda a, b, c, d: shipbs.Environment(
            current_speed=a, current_direction=b, significant_height=c, peak_frequency=d
        ),
        4,
    ),
    "WaveDriftDisturbance": (lambda m, s, T: shipbs.WaveDriftDisturbance(m, s, T, duration=10.0), 3),
    "WaveDriftParams": (lambda m, T: shipbs.WaveDriftDisturbance(shipbs.WaveDriftParams(mean=m, time_constant=T)), 2),
    "OceanCurrentParams": (lambda a, b: shipbs.OceanCurrentParams(speed=a, period=b).check(), 2),
    "WaveMotionParams": (lambda a, b, c: shipbs.WaveMotionParams(spectrum=a, rao=b, seed=c).check(), 3),
    "ReferenceModelParams": (lambda a, b: shipbs.ReferenceModelParams(omega=a, shortest_turn=b).check(), 2),
    "Environment + simulate": (
        lambda a, b: shipbs.simulate(duration=0.02, environment=shipbs.Environment(current_speed=a, wave_rao=b)),
        2,
    ),
    "SensingConfig + DropoutParams + SensorChannelParams + SensorParams + EstimatorConfig": (
        lambda rate, delay, period, kind: _core.check_sensing(
            shipbs.SensingConfig(
                sensor=shipbs.SensorParams(
                    pose=shipbs.SensorChannelParams(rate=rate, delay=delay, dropout=shipbs.DropoutParams(period=period))
                ),
                estimator=shipbs.EstimatorConfig(kind=kind),
            ),
            1e-3,
            VM,
        ),
        4,
    ),
    "ExtendedKalmanFilterParams + PassiveObserverParams": (
        lambda a, b: _core.check_sensing(
            shipbs.SensingConfig(
                ekf=shipbs.ExtendedKalmanFilterParams(q_b=a), observer=shipbs.PassiveObserverParams(bandwidth=b)
            ),
            1e-3,
            VM,
        ),
        2,
    ),
    "CyberShip2ActuatorParams + ActuatorSystemParams": (
        lambda a, b: shipbs.ActuatorSystem(
            shipbs.ActuatorSystemParams(actuators=shipbs.CyberShip2ActuatorParams(tunnel_x=a), effort_weight=b)
        ),
        2,
    ),
    "ControllerParams": (lambda a, b, c: shipbs.ControllerParams(k1=a, gamma=b, use_true_disturbance=c).check(), 3),
    "ControllerParams.replace": (lambda a, b: shipbs.ControllerParams().replace(kappa1=a, rate=b).check(), 2),
    "DisturbanceObserverParams": (lambda a, b: shipbs.DisturbanceObserverParams(kappa1=a, discretization=b).check(), 2),
    "LevantDifferentiatorParams": (lambda a, b: shipbs.LevantDifferentiatorParams(l1=a, l2=b).check(), 2),
    "FilterCompensatorParams": (lambda a, b: shipbs.FilterCompensatorParams(k1=a, rho2=b).check(), 2),
    "ActuatorLimits": (lambda a, b: shipbs.ActuatorLimits(magnitude=a, rate=b).check(), 2),
    "SimulationConfig": (lambda a, b, c, d: shipbs.SimulationConfig(dt=a, substeps=b, seed=c, integrator=d).check(), 4),
    "VesselParams": (lambda a, b: shipbs.VesselModel(shipbs.VesselParams(M=a, d11_c0=b)), 2),
    "DampingCoefficients": (lambda a: shipbs.DampingCoefficients(d22_abs_v=a).check(), 1),
    "DampingEntry": (lambda a, b: shipbs.DampingEntry(c0=a, u2=b).check(), 2),
    "controller_params": (lambda a, b: shipbs.controller_params(discretization=a, limits=b), 2),
    "simulate_many": (
        lambda dur, noise, gen, after: shipbs.simulate_many(
            [
                (
                    shipbs.paper_scenario(),
                    dict(duration=_short(dur, 0.0, 1e9, 0.05), noise_std=noise, noise_generator=gen),
                )
            ],
            after=after,
        ),
        4,
    ),
    "Gains + make_controller": (
        lambda a, b: shipbs.make_controller("singular", gains=shipbs.Gains(kappa1=a, rho2=b)),
        2,
    ),
    "RunSpec.of + simulate_spec": (
        lambda a, b, c, d: shipbs.simulate_spec(
            shipbs.RunSpec.of(a, duration=_short(b, 0.0, 1e9, 0.05), sensor=c, noise_generator=d)
        ),
        4,
    ),
    "RunSpec.replace": (lambda a, b: shipbs.RunSpec.of(duration=0.02).replace(estimator=a, wrap_heading=b), 2),
}


def _check_outcome(fn, args):
    try:
        out = fn(*args)
    except ALLOWED as e:
        assert str(e), "an error must say what is wrong"
        return
    except OverflowError as e:  # pragma: no cover - would be a finding
        raise AssertionError(f"OverflowError instead of ValueError/TypeError: {e}") from e
    if isinstance(out, shipbs.ControllerOutput):
        assert int(out.status) in VALID_STATUSES and np.isfinite(out.tau).all()


@pytest.mark.slow
@settings(PROFILE, max_examples=PROFILE.max_examples * 4)
@given(name=st.sampled_from(sorted(PUBLIC)), data=st.data())
def test_garbage_into_every_public_function(name, data):
    fn, n = PUBLIC[name]
    args = [data.draw(garbage, label=f"arg{i}") for i in range(n)]
    _check_outcome(fn, args)


@pytest.mark.slow
@settings(PROFILE)
@given(
    substeps=st.one_of(st.integers(-3, 8), st.sampled_from([2**31, 2**63, -(2**31) - 1]), garbage),
    decimation=st.one_of(st.integers(-3, 8), st.sampled_from([2**31, 2**64]), garbage),
    integ=st.one_of(st.sampled_from(["rk4", "euler", "RK4", ""]), garbage),
)
def test_garbage_work_amounts(substeps, decimation, integ):
    _check_outcome(
        lambda: shipbs.integrate(VM, DIST, 0.0, np.zeros(3), np.zeros(3), np.ones(3), 1e-3, substeps, integ), []
    )
    _check_outcome(
        lambda: shipbs.simulate(duration=0.02, substeps=substeps, decimation=decimation, integrator=integ), []
    )


def test_every_public_callable_is_fuzzed():
    """A new public function or class must join PUBLIC (or be listed here with the reason)."""
    not_callables = {"CONTROLLERS", "NOISE_GENERATORS", "LOG_FIELDS", "Status", "__version__"}
    no_arguments = {"cybership2", "cybership2_skjetne2004", "paper_scenario", "interrupt_runs"}
    base_or_result_types = {
        "Controller",
        "ControllerOutput",
        "Reference",
        "Disturbance",
        "SimulationResult",
        "RunSummary",
        "ScoredRun",
    }  # instances come from the functions above; their methods are in PUBLIC
    unvalidated_helper = {"stage_grid"}  # simulate's grid; simulate validates its arguments first
    modules = {"metrics"}  # pure NumPy scores, tested in tests/test_metrics.py
    sweep_api = {"sweep", "SweepResult"}  # bad sweep descriptions: tests/test_sweep.py, _cli.py
    files = {"read_mcap"}  # a file reader: its bad arguments in tests/test_mcap.py
    base_or_result_types |= {"FeedbackReference"}  # the base of the guidance references above
    fuzzed = {w for k in PUBLIC for w in k.replace(".", " ").split()}
    missing = (
        set(shipbs.__all__)
        - not_callables
        - no_arguments
        - base_or_result_types
        - unvalidated_helper
        - modules
        - sweep_api
        - files
        - fuzzed
    )
    assert not missing, f"not fuzzed: {sorted(missing)}"
    assert _core.__name__ == "shipbs._core"


# ---- random fault patterns: the dropped-sample contract -------------------------------------

FIELDS = ("eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot")
non_finite = st.sampled_from([math.nan, math.inf, -math.inf])
bad_dt = st.sampled_from([0.0, -1e-3, math.nan, math.inf, -math.inf])
sample_kind = st.one_of(
    st.just(None),  # good
    st.tuples(st.just("input"), st.sampled_from(FIELDS), st.integers(0, 2), non_finite),
    st.tuples(st.just("dt"), bad_dt),
)


@pytest.mark.slow
@settings(PROFILE)
@given(
    name=st.sampled_from(shipbs.CONTROLLERS),
    kinds=st.lists(sample_kind, min_size=5, max_size=40),
    dt=st.sampled_from([1e-3, 1e-2]),
    limited=st.booleans(),
)
def test_random_fault_patterns_equal_a_controller_that_never_saw_them(name, kinds, dt, limited):
    """Any interleaving of good samples, non-finite inputs and invalid sample periods: every
    bad sample holds the last tau, and the good ones are bit for bit those of a twin that
    only ever got the good samples, with the period of every non-finite-input sample added
    to the next good one (an invalid period is not time that passed)."""
    limits = {"magnitude": 40.0, "rate": 2000.0} if limited else None
    c, twin = shipbs.make_controller(name, limits=limits), shipbs.make_controller(name, limits=limits)
    started, pending = False, 0.0
    for k, kind in enumerate(kinds):
        t = k * dt
        ref = REF.at(t)
        args = {
            "eta": ref[0] + [0.3 * math.cos(t), -0.2, 0.1],
            "nu": np.array([0.1, 0.05 * math.sin(t), 0.02]),
            "eta_d": ref[0],
            "eta_d_dot": ref[1],
            "eta_d_ddot": ref[2],
        }
        h = dt
        if kind is not None and kind[0] == "input":
            args[kind[1]] = np.array(args[kind[1]], dtype=float)
            args[kind[1]][kind[2]] = kind[3]
        elif kind is not None:
            h = kind[1]
        before = c.last_tau
        out = c.step(**args, dt=h)
        assert np.isfinite(out.tau).all()
        if limited:
            assert (np.abs(out.tau) <= 40.0).all()
        input_ok = kind is None or kind[0] == "dt"
        if not started and not input_ok:  # bad before the first good sample: dropped, no time
            assert out.status == shipbs.Status.NonFiniteInput
            continue
        if started and kind is not None and kind[0] == "dt":
            assert out.status == shipbs.Status.InvalidTimeStep
            np.testing.assert_array_equal(out.tau, before)
            continue
        if not input_ok:
            assert out.status == shipbs.Status.NonFiniteInput
            np.testing.assert_array_equal(out.tau, before)
            pending += h
            continue
        # on the first sample h only sets the rate limit's span (an invalid h: none), as for c
        ref_out = twin.step(**args, dt=h + pending)
        started, pending = True, 0.0
        assert int(out.status) == int(ref_out.status)
        assert out.tau.tobytes() == ref_out.tau.tobytes() and out.d_hat.tobytes() == ref_out.d_hat.tobytes()
