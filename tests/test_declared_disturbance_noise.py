"""The EKF's q_b from the disturbance a run declares (docs/equations.md (S-19), docs/sensing.md
"q_b from the declared disturbance").

- (S-19) q_b = 2 std^2 / T for the wave drift's Gauss-Markov part, against (1) a Monte Carlo of
  the C++ drift generator (the increments' variance per second) and (2) the exact discrete
  per-axis filter error: the random-walk filter with (S-19)'s q on the true Gauss-Markov
  process (a Lyapunov equation written here with scipy) is as good as the optimal filter that
  knows the process, and (S-19) is near the q that minimizes the velocity error.
- The rule: the drift's std changes q_b, (50)'s rate bound adds (S-17), an explicit q_b or
  disturbance_rate wins, a calm sea and the passive observer are left alone; the mission
  composition applies it.
"""

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.optimize
from shipbs import _core, sensing
from shipbs.mission import runner
from shipbs.studies import lab_day

MODEL = _core.cybership2()
M = np.asarray(MODEL.M)
DRIFT = _core.WaveDriftParams(mean=[0.3, 0.2, 0.0], std=[0.1, 0.1, 0.02], time_constant=30.0)


def test_s19_is_the_driving_noise_of_the_drift_generator():
    """Monte Carlo: increments of the C++ drift over tau (on its grid, so the interpolation does
    not enter) have variance 2 std^2 (1 - exp(-tau/T)) for a Gauss-Markov process; per second
    and for tau << T that is (S-19)'s 2 std^2 / T."""
    p = _core.WaveDriftParams(std=[0.1, 0.3, 0.02], time_constant=30.0, duration=60000.0, grid_dt=0.5, seed=11)
    d = _core.WaveDriftDisturbance(p)
    t = np.arange(0.0, 60000.0, 0.5)
    b = np.array([d.at(float(x)) for x in t])
    tau = 0.5
    measured = np.var(b[1:] - b[:-1], axis=0) / tau
    exact_gm = 2 * np.asarray(p.std) ** 2 * (1 - math.exp(-tau / 30.0)) / tau
    np.testing.assert_allclose(measured, exact_gm, rtol=0.03)  # ~1/sqrt(120000/2) sampling error
    np.testing.assert_allclose(sensing.drift_disturbance_noise(p), exact_gm, rtol=0.01)  # tau/(2T) = 0.8 %


def _filter_nu_error(m, r, h, std, T, q_model=None):
    """Steady-state variance of the filtered velocity error of a per-axis Kalman filter on
    eta' = nu, m nu' = b, b' = -b/T + w (E w w = 2 std^2 / T), position samples every h with
    variance r. q_model None: the optimal filter (it knows the process); else the filter that
    models b as a random walk of intensity q_model (the EKF's model), run on the true process."""
    q_true = 2 * std**2 / T

    def discrete(decay, q):
        Ac = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0 / m], [0.0, 0.0, -decay]])
        G = np.zeros((6, 6))  # Van Loan: Q_d = int e^(A s) Q e^(A' s) ds
        G[:3, :3], G[:3, 3:], G[3:, 3:] = -Ac, np.diag([0.0, 0.0, q]), Ac.T
        E = scipy.linalg.expm(G * h)
        A = E[3:, 3:].T
        return A, A @ E[:3, 3:]

    At, Qt = discrete(1.0 / T, q_true)
    Am, Qm = (At, Qt) if q_model is None else discrete(0.0, q_model)
    H = np.array([[1.0, 0.0, 0.0]])
    P = scipy.linalg.solve_discrete_are(Am.T, H.T, Qm, np.array([[r]]))  # predicted covariance
    K = P @ H.T / (H @ P @ H.T + r)
    IKH = np.eye(3) - K @ H
    # The predicted error e = x - x_hat- and the true b: e+ = Am (I-KH) e + (At-Am) x + w - Am K v,
    # where (At - Am) x only involves b (the models differ in b's decay).
    F = np.zeros((4, 4))
    F[:3, :3] = Am @ IKH
    F[:3, 3] = (At - Am)[:, 2]
    F[3, 3] = At[2, 2]
    Gw = np.zeros((4, 4))
    Gw[:3, :3], Gw[3, :3], Gw[:3, 3:] = np.eye(3), [0.0, 0.0, 1.0], -Am @ K
    W = scipy.linalg.block_diag(Qt, [[r]])
    S = scipy.linalg.solve_discrete_lyapunov(F, Gw @ W @ Gw.T)
    filtered = IKH @ S[:3, :3] @ IKH.T + K @ K.T * r  # x - x_hat+ = (I-KH) e - K v
    return filtered[1, 1]


@pytest.mark.parametrize("h", [1e-3, 0.02, 0.1])
def test_s19_makes_the_random_walk_filter_as_good_as_the_optimal_one(h):
    r = 1e-6
    for i, std in enumerate(DRIFT.std):
        m, T = M[i, i], DRIFT.time_constant
        q = sensing.drift_disturbance_noise(DRIFT)[i]
        optimal = _filter_nu_error(m, r, h, std, T)
        at_s19 = _filter_nu_error(m, r, h, std, T, q_model=q)
        assert at_s19 / optimal < 1.02, (i, h, at_s19 / optimal)  # measured 1.006-1.016 (RMS < 1 %)
        # the q that minimizes the velocity error is (S-19)'s, to the mismatch of b's decay
        res = scipy.optimize.minimize_scalar(
            lambda lq, m=m, std=std, T=T: _filter_nu_error(m, r, h, std, T, q_model=math.exp(lq)),
            bounds=(math.log(q) - 5, math.log(q) + 5),
            method="bounded",
        )
        assert abs(res.x - math.log(q)) < math.log(1.1), (i, h, math.exp(res.x) / q)  # measured 0.96-0.99
        # the default q_b = 1 is far from it: the error the lab-day study measured
        assert _filter_nu_error(m, r, h, std, T, q_model=1.0) / optimal > 10.0  # measured 18-97


def test_the_rule_follows_the_declared_drift_and_keeps_explicit_values():
    ekf = {"kind": "ekf", "wave_filter": True}
    q = sensing.with_declared_disturbance(ekf, MODEL, 0.02, drift=DRIFT)["q_b"]
    np.testing.assert_allclose(q, [2 * 0.1**2 / 30, 2 * 0.1**2 / 30, 2 * 0.02**2 / 30], rtol=1e-12)
    doubled = DRIFT.replace(std=2 * np.asarray(DRIFT.std))
    np.testing.assert_allclose(sensing.with_declared_disturbance(ekf, MODEL, 0.02, drift=doubled)["q_b"], 4 * q)
    # an analytic disturbance with a rate bound adds its (S-17) q_b
    rate = 0.1 * sensing.PAPER_RATE_BOUND
    s17 = np.asarray(_core.sized_disturbance_noise(MODEL, rate, sensing.DEFAULTS["ekf"]["r_eta"], 0.02))
    both = sensing.with_declared_disturbance(ekf, MODEL, 0.02, drift=DRIFT, rate_bound=rate)["q_b"]
    np.testing.assert_allclose(both, q + s17, rtol=1e-12)
    # the user's values win; a calm sea and the passive observer are left alone
    assert sensing.with_declared_disturbance({**ekf, "q_b": 0.5}, MODEL, 0.02, drift=DRIFT)["q_b"] == 0.5
    given = {**ekf, "disturbance_rate": [0.1, 0.1, 0.1]}
    assert sensing.with_declared_disturbance(given, MODEL, 0.02, drift=DRIFT) == given
    assert sensing.with_declared_disturbance(ekf, MODEL, 0.02) == ekf
    assert sensing.with_declared_disturbance(ekf, MODEL, 0.02, drift=DRIFT.replace(std=[0.0] * 3)) == ekf
    observer = {"kind": "passive_observer"}
    assert sensing.with_declared_disturbance(observer, MODEL, 0.02, drift=DRIFT) == observer


def test_the_paper_rate_bound_bounds_the_paper_disturbance():
    d = _core.PaperDisturbance(1.0)
    t = np.arange(0.0, 300.0, 1e-3)
    values = np.array([d.at(float(x)) for x in t[::10]])
    rate = np.abs(np.diff(values, axis=0)).max(axis=0) / 1e-2
    assert np.all(rate <= sensing.PAPER_RATE_BOUND) and np.all(rate >= 0.5 * sensing.PAPER_RATE_BOUND)


def test_a_mission_sizes_the_ekf_from_its_drift_unless_told():
    drift_q = sensing.drift_disturbance_noise(DRIFT)
    p = runner.prepare(lab_day.config("b"))
    np.testing.assert_allclose(p.sensing["estimator"]["q_b"], drift_q, rtol=1e-12)
    p = runner.prepare(lab_day.config("b", waves=False))  # calm: no drift, the EKF's default
    assert "q_b" not in p.sensing["estimator"]
    cfg = lab_day.config("b")
    cfg["estimator"]["q_b"] = [1.0, 1.0, 1.0]
    assert np.array_equal(runner.prepare(cfg).sensing["estimator"]["q_b"], [1.0, 1.0, 1.0])
    # (c): the drift and (50)/10's rate bound, sized at the 50 Hz pose interval
    rate = 0.1 * sensing.PAPER_RATE_BOUND
    s17 = np.asarray(_core.sized_disturbance_noise(MODEL, rate, sensing.DEFAULTS["ekf"]["r_eta"], 0.02))
    np.testing.assert_allclose(runner.prepare(lab_day.config("c")).sensing["estimator"]["q_b"], drift_q + s17)
