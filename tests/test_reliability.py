"""Reliability from Python (docs/reliability.md): every bad input to every public
function gives a ValueError/TypeError naming the parameter; the safe tau (last finite one
held); the singular law's non-finite output kept out of the plant; actuator limits never
exceeded; NaN/inf bursts in the measurements of the paper scenario; determinism (twice
the same, and a Python loop of step() calls = simulate in C++); threads = sequential;
the log-memory limit."""

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import shipbs
from shipbs import simulation

NAN, INF = math.nan, math.inf
Z = np.zeros(3)
H = 1e-3


def ctrl(name="nonsingular", **kw):
    return shipbs.make_controller(name, **kw)


def step(c, eta=Z, nu=Z, eta_d=Z, eta_d_dot=Z, eta_d_ddot=Z, dt=H):
    return c.step(eta, nu, eta_d, eta_d_dot, eta_d_ddot, dt)


VM, REF, DIST = shipbs.cybership2(), shipbs.PaperReference(), shipbs.PaperDisturbance()
EYE = np.eye(3)
S3 = np.zeros((2, 3))

# (label, call, exception, words the message must contain). The audit behind the table in
# docs/reliability.md: NaN/inf/negative/zero gains, gamma outside (0, 1), wrong shapes
# ((2,), (3, 3), () where (3,) is meant), strings, None, bool and complex where numbers go,
# unknown names, M not SPD, dt <= 0, substeps < 1, memory beyond the limit, ...
BAD_INPUTS = [
    # make_controller / Gains
    ("k1 NaN", lambda: ctrl(k1=NAN), ValueError, "k1[0] must be > 0 and finite, got nan"),
    ("k2 inf", lambda: ctrl(k2=INF), ValueError, "k2[0] must be > 0 and finite, got inf"),
    ("s1 negative", lambda: ctrl(s1=[1, -1, 1]), ValueError, "s1[1] must be > 0"),
    ("s2 zero", lambda: ctrl(s2=0.0), ValueError, "s2[0] must be > 0"),
    ("rho1 -inf", lambda: ctrl(rho1=-INF), ValueError, "rho1[0]"),
    ("rho2 NaN in one axis", lambda: ctrl(rho2=[1, 1, NAN]), ValueError, "rho2[2]"),
    ("kappa1 zero", lambda: ctrl(kappa1=0), ValueError, "kappa1[0] must be > 0"),
    ("kappa2 negative", lambda: ctrl(kappa2=-6), ValueError, "kappa2[0]"),
    ("l1 NaN", lambda: ctrl(l1=NAN), ValueError, "l1[0]"),
    ("l2 inf", lambda: ctrl(l2=INF), ValueError, "l2[0]"),
    ("gamma 0", lambda: ctrl(gamma=0.0), ValueError, "gamma must be in (0, 1), got 0"),
    ("gamma 1", lambda: ctrl(gamma=1.0), ValueError, "gamma must be in (0, 1), got 1"),
    ("gamma NaN", lambda: ctrl(gamma=NAN), ValueError, "gamma must be in (0, 1), got nan"),
    ("gamma (3,)", lambda: ctrl(gamma=[0.5] * 3), ValueError, "gamma must be a scalar"),
    ("k1 shape (2,)", lambda: ctrl(k1=[1, 2]), ValueError, "k1 must have shape (3,) or be a scalar, got shape (2,)"),
    ("k2 shape (3,3)", lambda: ctrl(k2=EYE), ValueError, "k2 must have shape (3,) or be a scalar, got shape (3,"),
    ("s1 string", lambda: ctrl(s1="1"), TypeError, "s1 must be a number or an array of numbers, got str"),
    ("kappa1 None", lambda: ctrl(kappa1=None), TypeError, "kappa1"),
    ("k1 bool", lambda: ctrl(k1=True), TypeError, "k1 must be a number, got bool"),
    ("l1 bool array", lambda: ctrl(l1=np.array([True, True, False])), TypeError, "l1 must be real numbers, got bool"),
    ("k2 complex", lambda: ctrl(k2=[1j, 1, 1]), TypeError, "k2 must be real numbers, got complex"),
    ("unknown gain", lambda: ctrl(kappa3=1.0), TypeError, "unknown gain(s) kappa3"),
    ("unknown controller", lambda: ctrl("pid"), ValueError, "controller must be one of"),
    ("controller not a str", lambda: shipbs.make_controller(2), TypeError, "controller must be a str, got int"),
    ("discretization unknown", lambda: ctrl(discretization="rk4"), ValueError, "must be 'implicit' or 'explicit'"),
    ("discretization component", lambda: ctrl(discretization={"ftdo": "implicit"}), ValueError, "ftdo"),
    ("discretization type", lambda: ctrl(discretization=1), TypeError, "discretization must be a str or a dict"),
    ("limit magnitude 0", lambda: ctrl(limits={"magnitude": 0}), ValueError, "limits.magnitude[0] must be > 0"),
    ("limit magnitude NaN", lambda: ctrl(limits={"magnitude": NAN}), ValueError, "limits.magnitude[0]"),
    ("limit rate negative", lambda: ctrl(limits={"rate": [1, 1, -1]}), ValueError, "limits.rate[2]"),
    ("limit rate shape", lambda: ctrl(limits={"rate": [1, 1]}), ValueError, "limits.rate must have shape (3,)"),
    ("limits unknown key", lambda: ctrl(limits={"slew": 1}), ValueError, "slew"),
    ("limits not a dict", lambda: ctrl(limits=5.0), TypeError, "limits must be a dict"),
    # VesselModel
    ("M NaN", lambda: shipbs.VesselModel(np.full((3, 3), NAN)), ValueError, "M must be finite"),
    (
        "M not symmetric",
        lambda: shipbs.VesselModel(np.array([[1.0, 1, 0], [0, 1, 0], [0, 0, 1]])),
        ValueError,
        "M must be symmetric",
    ),
    ("M indefinite", lambda: shipbs.VesselModel(np.diag([1.0, -1.0, 1.0])), ValueError, "M must be positive definite"),
    ("M singular", lambda: shipbs.VesselModel(np.diag([1.0, 0.0, 1.0])), ValueError, "M must be positive definite"),
    ("M shape (3,)", lambda: shipbs.VesselModel(Z), ValueError, "M must have shape (3, 3), got shape (3,)"),
    ("M string", lambda: shipbs.VesselModel("M"), TypeError, "M must be a number or an array"),
    ("damping unknown entry", lambda: shipbs.VesselModel(EYE, {"d13": [0] * 5}), ValueError, "unknown entry 'd13'"),
    ("damping entry shape", lambda: shipbs.VesselModel(EYE, {"d11": [1, 2]}), ValueError, "damping['d11']"),
    ("damping inf", lambda: shipbs.VesselModel(EYE, {"d22": [INF, 0, 0, 0, 0]}), ValueError, "damping.d22"),
    ("damping shape", lambda: shipbs.VesselModel(EYE, np.zeros((5, 4))), ValueError, "shape (5, 5)"),
    # references and disturbances
    ("PaperReference amplitude NaN", lambda: shipbs.PaperReference(NAN), ValueError, "amplitude_x must be finite"),
    ("PaperReference omega inf", lambda: shipbs.PaperReference(omega=INF), ValueError, "omega must be finite, got inf"),
    ("PaperDisturbance scale NaN", lambda: shipbs.PaperDisturbance(NAN), ValueError, "scale must be finite, got nan"),
    ("ConstantDisturbance inf", lambda: shipbs.ConstantDisturbance([0, INF, 0]), ValueError, "d[1] must be finite"),
    (
        "SinusoidalDisturbance NaN",
        lambda: shipbs.SinusoidalDisturbance(0, 1, NAN),
        ValueError,
        "omega[0] must be finite",
    ),
    ("SampledReference dt 0", lambda: shipbs.SampledReference(0, 0, S3, S3, S3), ValueError, "dt must be > 0"),
    (
        "SampledReference NaN sample",
        lambda: shipbs.SampledReference(0, 1, S3 + NAN, S3, S3),
        ValueError,
        "reference sample 0 is not finite",
    ),
    (
        "SampledReference row mismatch",
        lambda: shipbs.SampledReference(0, 1, S3, np.zeros((3, 3)), S3),
        ValueError,
        "same number of rows",
    ),
    ("SampledDisturbance empty", lambda: shipbs.SampledDisturbance(0, 1, np.zeros((0, 3))), ValueError, "N >= 1"),
    ("SampledDisturbance t0 inf", lambda: shipbs.SampledDisturbance(INF, 1, S3), ValueError, "t0 must be finite"),
    ("Disturbance.sample 2-D t", lambda: DIST.sample(np.zeros((2, 2))), ValueError, "t must be one-dimensional"),
    # components
    ("FTDO kappa2 NaN", lambda: shipbs.FiniteTimeDisturbanceObserver(kappa2=NAN), ValueError, "kappa2[0]"),
    ("FTDO h 0", lambda: shipbs.FiniteTimeDisturbanceObserver().step(Z, Z, 0.0), ValueError, "h must be > 0"),
    (
        "FTDO nu NaN",
        lambda: shipbs.FiniteTimeDisturbanceObserver().step([NAN, 0, 0], Z, H),
        ValueError,
        "nu must be finite",
    ),
    (
        "FTDO reset NaN",
        lambda: shipbs.FiniteTimeDisturbanceObserver().reset([NAN, 0, 0]),
        ValueError,
        "nu0 must be finite",
    ),
    (
        "FTDO reset d_hat0 inf",
        lambda: shipbs.FiniteTimeDisturbanceObserver().reset(Z, [INF, 0, 0]),
        ValueError,
        "d_hat0 must be finite",
    ),
    ("Levant l1 negative", lambda: shipbs.LevantDifferentiator(l1=-1), ValueError, "l1[0]"),
    (
        "Levant h NaN",
        lambda: shipbs.LevantDifferentiator().step(Z, NAN),
        ValueError,
        "h must be > 0 and finite, got nan",
    ),
    ("Levant reset inf", lambda: shipbs.LevantDifferentiator().reset([0, INF, 0]), ValueError, "alpha0 must be finite"),
    ("compensator psi NaN", lambda: shipbs.FilterErrorCompensator().step(NAN, Z, H), ValueError, "psi must be finite"),
    (
        "compensator filter_error inf",
        lambda: shipbs.FilterErrorCompensator().step(0, [INF, 0, 0], H),
        ValueError,
        "filter_error must be finite",
    ),
    (
        "L1 solver A not SPD",
        lambda: shipbs.L1QuadraticSolver3(-EYE),
        ValueError,
        "A must be symmetric positive definite",
    ),
    ("L1 solver lam negative", lambda: shipbs.L1QuadraticSolver3(EYE).solve(Z, -1), ValueError, "lam must be >= 0"),
    ("L1 solver c NaN", lambda: shipbs.L1QuadraticSolver3(EYE).solve([NAN, 0, 0], 1), ValueError, "c must be finite"),
    # controller
    ("step eta shape (2,)", lambda: step(ctrl(), eta=[1, 2]), ValueError, "eta must have shape (3,), got shape (2,)"),
    ("step nu shape (3,3)", lambda: step(ctrl(), nu=EYE), ValueError, "nu must have shape (3,), got shape (3,"),
    ("step eta_d string", lambda: step(ctrl(), eta_d="north"), TypeError, "eta_d must be a number or an array"),
    ("step eta_d_dot complex", lambda: step(ctrl(), eta_d_dot=np.zeros(3, complex)), TypeError, "eta_d_dot"),
    ("step dt string", lambda: step(ctrl(), dt="1ms"), TypeError, "dt"),
    (
        "reset d_hat0 NaN",
        lambda: ctrl().reset(d_hat0=[NAN, 0, 0]),
        ValueError,
        "d_hat0 must be finite, got [nan, 0, 0]",
    ),
    ("reset tau0 inf", lambda: ctrl().reset(tau0=[0, 0, INF]), ValueError, "tau0 must be finite"),
    ("reset tau0 shape", lambda: ctrl().reset(tau0=[0, 0]), ValueError, "tau0 must have shape (3,)"),
    # integrate
    ("integrate h -1", lambda: shipbs.integrate(VM, DIST, 0, Z, Z, Z, -1.0), ValueError, "h must be > 0"),
    ("integrate substeps 0", lambda: shipbs.integrate(VM, DIST, 0, Z, Z, Z, H, 0), ValueError, "substeps must be >= 1"),
    ("integrate substeps float", lambda: shipbs.integrate(VM, DIST, 0, Z, Z, Z, H, 2.5), TypeError, "substeps"),
    (
        "integrate unknown method",
        lambda: shipbs.integrate(VM, DIST, 0, Z, Z, Z, H, 1, "rk45"),
        ValueError,
        "integrator must be 'rk4' or 'euler'",
    ),
    (
        "integrate tau NaN",
        lambda: shipbs.integrate(VM, DIST, 0, Z, Z, [NAN, 0, 0], H),
        ValueError,
        "tau must be finite",
    ),
    (
        "integrate eta inf",
        lambda: shipbs.integrate(VM, DIST, 0, [INF, 0, 0], Z, Z, H),
        ValueError,
        "eta must be finite",
    ),
    ("integrate t NaN", lambda: shipbs.integrate(VM, DIST, NAN, Z, Z, Z, H), ValueError, "t must be finite"),
    ("integrate model None", lambda: shipbs.integrate(None, DIST, 0, Z, Z, Z, H), TypeError, "model"),
    # simulate
    ("simulate dt 0", lambda: shipbs.simulate(dt=0.0), ValueError, "dt must be > 0 and finite, got 0"),
    ("simulate dt NaN", lambda: shipbs.simulate(dt=NAN), ValueError, "dt must be > 0 and finite"),
    ("simulate dt bool", lambda: shipbs.simulate(dt=True), TypeError, "dt must be a number, got bool"),
    ("simulate duration -1", lambda: shipbs.simulate(duration=-1.0), ValueError, "duration must be > 0"),
    ("simulate duration string", lambda: shipbs.simulate(duration="300"), TypeError, "duration must be a number"),
    ("simulate substeps 0", lambda: shipbs.simulate(substeps=0), ValueError, "substeps must be >= 1, got 0"),
    ("simulate substeps bool", lambda: shipbs.simulate(substeps=True), TypeError, "substeps must be an int, got bool"),
    ("simulate decimation float", lambda: shipbs.simulate(decimation=2.0), TypeError, "decimation must be an int"),
    ("simulate seed negative", lambda: shipbs.simulate(seed=-1), ValueError, "seed must be >= 0"),
    ("simulate integrator", lambda: shipbs.simulate(integrator="rk45", duration=0.01), ValueError, "integrator"),
    ("simulate noise NaN", lambda: shipbs.simulate(noise_std=NAN, duration=0.01), ValueError, "noise_eta_std[0]"),
    (
        "simulate noise negative",
        lambda: shipbs.simulate(noise_std={"nu": -1.0}, duration=0.01),
        ValueError,
        "noise_nu_std[0]",
    ),
    ("simulate noise unknown key", lambda: shipbs.simulate(noise_std={"psi": 1}), ValueError, "noise_std has unknown"),
    (
        "simulate eta0 NaN",
        lambda: shipbs.simulate(shipbs.Scenario(eta0=[NAN, 0, 0]), duration=0.01),
        ValueError,
        "eta0 must be finite",
    ),
    (
        "simulate nu0 shape",
        lambda: shipbs.simulate(shipbs.Scenario(nu0=np.zeros(2)), duration=0.01),
        ValueError,
        "nu0 must have shape (3,)",
    ),
    (
        "simulate gains NaN",
        lambda: shipbs.simulate(shipbs.Scenario(gains=shipbs.Gains(l2=NAN)), duration=0.01),
        ValueError,
        "l2[0]",
    ),
    (
        "simulate disturbance name",
        lambda: shipbs.simulate(shipbs.Scenario(disturbance="wind")),
        ValueError,
        "disturbance must be",
    ),
    (
        "simulate disturbance NaN",
        lambda: shipbs.simulate(shipbs.Scenario(disturbance=[0, NAN, 0]), duration=0.01),
        ValueError,
        "scenario.disturbance as a constant must be a number or 3 finite numbers, got [0, nan, 0]",
    ),
    (
        "simulate reference name",
        lambda: shipbs.simulate(shipbs.Scenario(reference="circle")),
        ValueError,
        "reference must be",
    ),
    (
        "simulate reference callable NaN",
        lambda: shipbs.simulate(shipbs.Scenario(reference=lambda t: (Z + NAN, Z, Z)), duration=0.01),
        ValueError,
        "reference sample 0 is not finite",
    ),
    (
        "simulate reference callable raises",
        lambda: shipbs.simulate(shipbs.Scenario(reference=lambda t: 1 / 0), duration=0.01),
        ValueError,
        "reference raised ZeroDivisionError",
    ),
    (
        "simulate scenario type",
        lambda: shipbs.simulate({"duration": 1}),
        TypeError,
        "scenario must be a shipbs.Scenario",
    ),
    ("simulate vessel type", lambda: shipbs.simulate(shipbs.Scenario(vessel="cs2")), TypeError, "scenario.vessel"),
    (
        "simulate plant type",
        lambda: shipbs.simulate(plant=EYE, duration=0.01),
        TypeError,
        "plant must be a VesselModel",
    ),
    (
        "simulate duration / dt too large",
        lambda: shipbs.simulate(dt=1e-9, duration=1e4),
        ValueError,
        "duration / dt must be < 1e12",
    ),
    (
        "simulate log beyond the memory limit",
        lambda: shipbs.simulate(duration=1e5),
        ValueError,
        "duration=100000.0 s at dt=0.001 s with decimation=1 needs 42000000420 bytes",
    ),
]


@pytest.mark.parametrize("label, call, exc, words", BAD_INPUTS, ids=[b[0] for b in BAD_INPUTS])
def test_bad_input_names_the_parameter(label, call, exc, words):
    with pytest.raises(exc) as e:
        call()
    assert words in str(e.value)


def test_bad_input_table_counts():
    """The numbers docs/reliability.md quotes: keep them in step with the table above."""
    assert len(BAD_INPUTS) == 109
    assert sum(exc is TypeError for _, _, exc, _ in BAD_INPUTS) == 22


def test_memory_limit_uses_the_real_row_size(monkeypatch):
    """_bytes_per_row against the buffers run_closed_loop actually allocates."""
    c = ctrl()
    row = simulation._bytes_per_row(simulation.VECTOR_FIELDS)
    arrays, _ = shipbs._core.run_closed_loop(c, VM, REF, DIST, [0, 0, 0], Z, dt=H, duration=0.009)
    assert sum(a.nbytes for a in arrays.values()) == 10 * row
    arrays, _ = shipbs._core.run_closed_loop(c, VM, REF, DIST, [0, 0, 0], Z, dt=H, duration=0.009, fields=["tau"])
    assert sum(a.nbytes for a in arrays.values()) == 10 * simulation._bytes_per_row(["tau"])
    monkeypatch.setattr(simulation, "MAX_LOG_BYTES", 10 * row)
    assert len(shipbs.simulate(duration=0.009).t) == 10  # exactly at the limit: runs
    with pytest.raises(ValueError, match=r"needs 4620 bytes of log, more than MAX_LOG_BYTES = 4200"):
        shipbs.simulate(duration=0.010)
    assert len(shipbs.simulate(duration=0.019, decimation=2).t) == 10  # decimation brings it back
    assert len(shipbs.simulate(duration=0.010, fields=["tau"]).t) == 11  # so do fewer fields


# ---- the safe tau and the dropped sample -------------------------------------------------------

SAMPLES = [
    (np.array([0.2 + 0.01 * k, -0.1, 0.3 + 0.002 * k]), np.array([0.05, 0.01 * k, -0.02]), REF.at(k * H))
    for k in range(12)
]
CORRUPTIONS = [
    ("eta", 0, NAN),
    ("eta", 2, INF),
    ("nu", 1, -INF),
    ("nu", 2, NAN),
    ("eta_d", 1, NAN),
    ("eta_d_dot", 0, INF),
    ("eta_d_ddot", 2, -INF),
]


@pytest.mark.parametrize("name", shipbs.CONTROLLERS)
@pytest.mark.parametrize("field, index, value", CORRUPTIONS)
def test_non_finite_sample_holds_last_tau_and_is_dropped(name, field, index, value):
    """Documented choice: the last finite tau is held (not zero). The next good sample then
    gives exactly what a controller gets that never saw the bad one and a 2h step."""
    c, twin = ctrl(name), ctrl(name)
    taus, twin_taus = [], []
    for k, (eta, nu, (ed, edd, eddd)) in enumerate(SAMPLES):
        args = dict(eta=eta, nu=nu, eta_d=ed, eta_d_dot=edd, eta_d_ddot=eddd)
        if k in (5, 9):  # two single bad samples
            args[field] = args[field].copy()
            args[field][index] = value
            before = c.last_tau
            out = step(c, **args)
            assert out.status == shipbs.Status.NonFiniteInput
            np.testing.assert_array_equal(out.tau, before)
            assert np.isfinite(out.tau).all() and np.abs(out.tau).max() > 0  # held, not zeroed
            continue
        taus.append(step(c, **args).tau)
        twin_taus.append(step(twin, **args, dt=2 * H if k in (6, 10) else H).tau)
    np.testing.assert_array_equal(np.array(taus), np.array(twin_taus))


def test_invalid_time_step_holds_tau_and_keeps_states():
    c, twin = ctrl(), ctrl()
    eta, nu, ref = SAMPLES[0]
    for x in (c, twin):
        step(x, eta, nu, *ref)
    held = c.last_tau
    for bad in (0.0, -H, NAN, INF, -INF):
        out = step(c, *SAMPLES[1][:2], *SAMPLES[1][2], dt=bad)
        assert out.status == shipbs.Status.InvalidTimeStep
        np.testing.assert_array_equal(out.tau, held)
    a, b = step(c, *SAMPLES[1][:2], *SAMPLES[1][2]), step(twin, *SAMPLES[1][:2], *SAMPLES[1][2])
    np.testing.assert_array_equal(a.tau, b.tau)  # a bad h leaves no trace (it is not accumulated)


def test_singular_non_finite_output_never_reaches_the_plant():
    """Start with z1_x = 0 and z1_x' = -0.08 m/s: |z1_x|^(gamma - 1) = inf (SPEC §7)."""
    sc = shipbs.Scenario(eta0=np.array([0.0, 0.6, math.pi / 4]))
    r = shipbs.simulate(sc, "singular", duration=3.0)
    assert r.status[0] == shipbs.Status.NonFiniteOutput
    assert not np.isfinite(r.tau_demand[0]).all()
    np.testing.assert_array_equal(r.tau[0], Z)  # tau0 of reset() held
    assert np.isfinite(r.tau).all() and np.isfinite(r.eta).all() and np.isfinite(r.nu).all()
    assert r.summary["non_finite_output"] >= 1 and not r.summary["plant_diverged"]
    # the same input to the nonsingular law is fine: only the singular term blows up
    assert shipbs.simulate(sc, "nonsingular", duration=0.01).status[0] == shipbs.Status.Ok


@pytest.mark.parametrize("name", shipbs.CONTROLLERS)
def test_actuator_limits_never_exceeded_in_simulate(name):
    mag, rate = np.array([25.0, 25.0, 10.0]), np.array([400.0, 400.0, 150.0])
    r = shipbs.simulate(shipbs.paper_scenario(), name, duration=6.0, limits={"magnitude": mag, "rate": rate})
    tau = r.tau
    assert (np.abs(tau) <= mag).all()
    steps = np.abs(np.diff(np.vstack([Z, tau]), axis=0))  # from tau0 = 0
    assert (steps <= rate * H * (1 + 1e-12)).all()
    assert np.isfinite(tau).all()
    sat, ok = r.status == shipbs.Status.Saturated, r.status == shipbs.Status.Ok
    assert sat.sum() > 10 and ok.sum() > 10
    limited = np.any(tau != r.tau_demand, axis=1)
    assert limited[sat].all() and not limited[ok].any()  # Saturated exactly where a limit acted


# ---- a Python autopilot loop: determinism and fault injection ------------------------------------


def autopilot_loop(name, duration, bursts=(), dt=H, substeps=1, scenario=None, **controller_kw):
    """The paper scenario as a loop of step() calls with the plant integrated through the
    bindings, the measurement corrupted over `bursts` = [(k0, k1, slot, value)] (slot
    0-2 eta, 3-5 nu, 6 all six). A twin controller gets only the good samples, with dt
    spanning the dropped ones. Returns the logs and the twin's disagreements."""
    sc = scenario or shipbs.paper_scenario()
    c, twin = ctrl(name, **controller_kw), ctrl(name, **controller_kw)
    ref, dist = shipbs.PaperReference(), shipbs.PaperDisturbance()
    eta, nu = np.asarray(sc.eta0, float), np.asarray(sc.nu0, float)
    n = int(round(duration / dt)) + 1
    log = {k: np.empty((n, 3)) for k in ("eta", "nu", "tau", "eta_d")}
    status = np.empty(n, np.int32)
    skipped, mismatches = 0.0, 0
    for k in range(n):
        t = k * dt  # as the C++ simulator: static_cast<double>(k) * dt
        ed, edd, eddd = ref.at(t)
        m = np.concatenate([eta, nu])
        bad = False
        for k0, k1, slot, value in bursts:
            if k0 <= k < k1:
                m[slice(None) if slot == 6 else slot] = value
                bad = True
        out = c.step(m[:3], m[3:], ed, edd, eddd, dt)
        if bad:
            skipped += dt
        else:
            tw = twin.step(m[:3], m[3:], ed, edd, eddd, dt + skipped)
            skipped = 0.0
            mismatches += not (np.array_equal(tw.tau, out.tau) and np.array_equal(tw.d_hat, out.d_hat))
        log["eta"][k], log["nu"][k], log["tau"][k], log["eta_d"][k], status[k] = eta, nu, out.tau, ed, out.status
        eta, nu = shipbs.integrate(VM, dist, t, eta, nu, out.tau, dt, substeps)
    log["status"] = status
    return log, mismatches


@pytest.mark.parametrize("name", ["nonsingular", "singular"])
def test_python_step_loop_is_bit_identical_to_simulate(name):
    sim = shipbs.simulate(shipbs.paper_scenario(), name, duration=3.0)
    log, _ = autopilot_loop(name, 3.0)
    for k in ("eta", "nu", "tau", "eta_d", "status"):
        np.testing.assert_array_equal(log[k], getattr(sim, k), err_msg=k)
    assert log["eta"].tobytes() == sim.eta.tobytes()


def test_same_scenario_and_seed_twice_bit_identical():
    kw = dict(duration=3.0, noise_std={"eta": [1e-3, 1e-3, 1e-4], "nu": 1e-3}, seed=7)
    a, b = shipbs.simulate(**kw), shipbs.simulate(**kw)
    for k in ("eta", "nu", "tau", "d_hat", "z1", "xi2", "status"):
        assert getattr(a, k).tobytes() == getattr(b, k).tobytes(), k
    assert not np.array_equal(shipbs.simulate(**{**kw, "seed": 8}).eta, a.eta)  # the seed matters


def position_error(log, t0, dt=H):
    k0 = int(round(t0 / dt))
    e = log["eta"][k0:] - log["eta_d"][k0:]
    return np.hypot(e[:, 0], e[:, 1]).max(), np.abs(np.vectorize(shipbs.ssa)(e[:, 2])).max()


@pytest.mark.slow
def test_fault_injection_bursts_in_the_paper_scenario():
    """NaN/inf bursts (2 ms to 0.3 s; one component, all six) at 1 s (transient) and
    from 20 s (steady state): NonFiniteInput for every bad sample, the last tau held, no
    trace in the states (the twin agrees bit for bit), and 2 s after the last burst the
    error is back below the no-fault bound of the nonsingular law after 20 s, 1e-6 m/rad."""
    bursts = [
        (1000, 1002, 0, NAN),
        (1500, 1550, 4, INF),
        (20000, 20300, 6, NAN),
        (21000, 21001, 2, -INF),
        (22000, 22100, 6, INF),
        (23000, 23020, 5, NAN),
    ]
    injected = sum(k1 - k0 for k0, k1, _, _ in bursts)
    clean, _ = autopilot_loop("nonsingular", 27.0)
    log, mismatches = autopilot_loop("nonsingular", 27.0, bursts)
    bad = np.zeros(len(log["status"]), bool)
    for k0, k1, _, _ in bursts:
        bad[k0:k1] = True
    assert injected == 473
    assert (log["status"][bad] == shipbs.Status.NonFiniteInput).all()
    assert (log["status"][~bad] >= 0).all()
    assert mismatches == 0
    assert np.isfinite(log["tau"]).all()
    held = np.flatnonzero(bad)
    np.testing.assert_array_equal(log["tau"][held], log["tau"][held - 1])  # tau held through each burst
    for run in (clean, log):
        pos, head = position_error(run, 23.02 + 2.0)
        assert pos < 1e-6 and head < 1e-6
    assert position_error(log, 20.0)[0] > position_error(clean, 20.0)[0]  # the faults did do something


# ---- threads --------------------------------------------------------------------------------------


def test_threads_running_different_scenarios_equal_sequential():
    """simulate releases the GIL; each run owns its Controller. The VesselModel, reference and
    disturbance objects are shared read-only by all runs (docs/reliability.md)."""
    shared_vm, shared_ref = shipbs.cybership2(), shipbs.PaperReference()
    jobs = [
        ("nonsingular", 1.0, 1e-3, 0.0),
        ("singular", 0.1, 2e-3, 1e-3),
        ("traditional", 3.0, 5e-3, 0.0),
        ("paper_literal", 2.0, 1e-3, 0.0),
        ("nonsingular", 0.5, 1e-2, 1e-2),
        ("singular", 1.0, 1e-3, 0.0),
    ]

    def run(job):
        name, scale, dt, noise = job
        sc = shipbs.Scenario(
            vessel=shared_vm, reference=shared_ref, disturbance=shipbs.PaperDisturbance(scale), duration=4.0
        )
        r = shipbs.simulate(sc, name, dt=dt, noise_std=noise, seed=3)
        return np.concatenate([r.eta, r.tau, r.d_hat]).tobytes()

    sequential = [run(j) for j in jobs]
    with ThreadPoolExecutor(max_workers=len(jobs)) as pool:
        parallel = list(pool.map(run, jobs))
    assert parallel == sequential
    assert len(set(sequential)) == len(jobs)  # they are different scenarios


# ---- the documented numeric range (docs/reliability.md) -------------------------------------------


def max_position_error_after_20s(**kw):
    dt = kw.get("dt", H)
    r = shipbs.simulate(
        kw.pop("scenario", shipbs.paper_scenario()),
        dt=dt,
        decimation=max(1, int(round(1e-2 / dt))),
        **{k: v for k, v in kw.items() if k != "dt"},
    )
    e = (r.eta - r.eta_d)[r.t >= 20.0]
    return np.hypot(e[:, 0], e[:, 1]).max()


def test_sample_period_range_boundary():
    """Paper gains: the sampled velocity loop needs h k2 / m33 well below 2 (m33 = 2.76 kg m^2,
    k2 = 120: h < 46 ms); tracking holds at 20 ms and is lost at 50 ms."""
    assert max_position_error_after_20s(dt=2e-2) < 1e-4  # measured 2.7e-5 m
    assert max_position_error_after_20s(dt=5e-2) > 0.1  # measured 2.8 m


@pytest.mark.slow
def test_disturbance_rate_range_boundary():
    """The FTDO (S-1) is exact while max |d_i'| < kappa2 (super-twisting condition): (50) has
    max |d2'| = 0.4 + 4.5 = 4.9 N/s, so scale 1.2 (5.9) holds and 1.5 (7.4) does not; raising
    kappa2 brings it back."""
    paper = shipbs.paper_scenario()
    scaled = lambda s, **g: paper.replace(disturbance=shipbs.PaperDisturbance(s), gains=shipbs.Gains(**g))  # noqa: E731
    assert max_position_error_after_20s(scenario=scaled(1.2)) < 1e-6  # measured 3.2e-8 m
    assert max_position_error_after_20s(scenario=scaled(1.5)) > 1e-3  # measured 2.6e-3 m
    assert max_position_error_after_20s(scenario=scaled(3.0, kappa2=20.0)) < 1e-6  # measured 1.8e-7 m


@pytest.mark.parametrize("psi0", [math.pi - 1e-9, -math.pi, 3 * math.pi, 1e6])
@pytest.mark.parametrize("wrap", [False, True])
def test_heading_range(psi0, wrap):
    """Any initial heading up to 1e6 rad, the measured heading raw or wrapped: the heading
    error is wrapped (ssa), so tracking is as in the paper scenario (2.3e-8 m, 9.7e-9 rad)."""
    sc = shipbs.paper_scenario().replace(eta0=np.array([-0.5, 0.6, psi0]), duration=40.0)
    r = shipbs.simulate(sc, decimation=10, wrap_heading=wrap)
    e = (r.eta - r.eta_d)[r.t >= 20.0]
    assert np.hypot(e[:, 0], e[:, 1]).max() < 1e-6
    assert np.abs(np.vectorize(shipbs.ssa)(e[:, 2])).max() < 1e-6


def test_speed_range():
    """Reference (49) 25 times faster (2 m/s): still tracked to 2e-7 m (docs/reliability.md)."""
    sc = shipbs.paper_scenario().replace(reference=shipbs.PaperReference(4.0, 2.5, 0.5), duration=60.0)
    assert max_position_error_after_20s(scenario=sc) < 1e-6


def test_a_plant_past_the_stability_limit_stops_as_diverged():
    """h = 100 ms (past h k2 / m33 = 2): the state grows without bound while still finite; the
    run stops as diverged once a component passes divergence_bound, instead of logging 1e80 m."""
    r = shipbs.simulate(dt=0.1)
    assert r.summary["plant_diverged"] and r.summary["stopped_early"]
    assert r.t[-1] < 10.0
    assert np.abs(r.eta).max() <= 1e9
    tight = shipbs.simulate(dt=0.1, divergence_bound=10.0)
    assert tight.t[-1] < r.t[-1] and np.abs(tight.eta).max() <= 10.0
    assert not shipbs.simulate(duration=5.0).summary["plant_diverged"]
    with pytest.raises(ValueError, match="divergence_bound must be > 0"):
        shipbs.simulate(duration=1.0, divergence_bound=0.0)
