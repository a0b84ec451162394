"""The EKF's covariance update, its consistency status and its disturbance noise sizing
(docs/sensing.md, docs/equations.md (S-16), (S-17)).

- Joseph form, symmetric by construction: with p0_b = 1e16 ... 1e20 the estimate is right
  (before: 2-10 m off with status Ok) and P stays symmetric positive semidefinite.
- NIS: a sample inconsistent with the filter's own covariance returns EstimatorInconsistent;
  the NIS equals e' S^-1 e of a dense NumPy EKF written here.
- q_b of (S-17): the closed form against the steady-state Riccati solution of the per-axis
  triple integrator (scipy's solve_continuous_are) and a numerical minimization; the EKF
  uses it from the pose interval it sees; on (50)/10 it is as good as the best of a grid.
"""

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.optimize
import shipbs
from shipbs import _core

MODEL = _core.cybership2()
M = np.asarray(MODEL.M)
M_INV = np.linalg.inv(M)
INCONSISTENT = int(_core.Status.EstimatorInconsistent)


def ssa(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def rot(psi):
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def ekf(**params):
    cfg = shipbs.sensing.sensing_config({"pose": {}}, {"kind": "ekf", **params}, 1e-3, MODEL)
    return _core.make_estimator(cfg, MODEL)


@pytest.mark.parametrize("p0_b", [1e16, 1e18, 1e20])
def test_a_huge_initial_disturbance_covariance_still_estimates_the_pose(p0_b):
    r = shipbs.simulate(
        duration=30.0, sensor={"pose": {"rate": 50, "noise_std": 1e-3}}, estimator={"kind": "ekf", "p0_b": p0_b}
    )
    assert not r.summary["plant_diverged"]
    m = r.t >= 5.0
    assert np.abs(r.eta_hat[m] - r.eta[m])[:, :2].max() < 5e-3
    assert set(np.unique(r.status)) <= {0, 1}


def test_the_covariance_stays_symmetric_and_becomes_positive_semidefinite():
    """Symmetric at every correction; positive semidefinite once the first samples have
    brought P_bb down from 1e20 (its rounding, ~1e-16 * 1e20, is then gone)."""
    est = ekf(p0_b=1e20)
    rng = np.random.default_rng(1)
    eta = np.array([0.1, 0.2, 0.3])
    est.step(eta, None, np.zeros(3), 1e-3)
    for k in range(1, 2000):
        y = eta + rng.normal(0, 1e-3, 3) if k % 20 == 0 else None
        est.step(y, None, np.array([1.0, 0.5, 0.1]), 1e-3)
        if y is not None:
            P = est.covariance
            np.testing.assert_array_equal(P, P.T)
            if k >= 1000:
                w = np.linalg.eigvalsh(P)
                assert w.min() > -1e-12 * w.max(), k


class DenseEkf:
    """Textbook EKF of [eta, nu, b]: dense F P F' + h Q, batch update with S^-1, NIS e' S^-1 e."""

    def __init__(self, p, eta):
        self.p = p
        self.x = np.concatenate([eta, np.zeros(6)])
        self.P = np.diag(np.concatenate([p["p0_eta"], p["p0_nu"], p["p0_b"]]))

    def step(self, y, tau, h):
        eta, nu, b = self.x[:3], self.x[3:6], self.x[6:]
        psi = eta[2]
        drift = np.asarray(MODEL.coriolis_damping_force(nu))
        x = np.concatenate([eta + h * rot(psi) @ nu, nu + h * M_INV @ (tau + b - drift), b])
        A = np.zeros((9, 9))
        dR = np.array([[-math.sin(psi), -math.cos(psi), 0], [math.cos(psi), -math.sin(psi), 0], [0, 0, 0]])
        A[0:3, 2] = dR @ nu
        A[0:3, 3:6] = rot(psi)
        A[3:6, 3:6] = -M_INV @ np.asarray(_core.coriolis_damping_jacobian(MODEL, nu))
        A[3:6, 6:9] = M_INV
        F = np.eye(9) + h * A
        P = F @ self.P @ F.T + h * np.diag(np.concatenate([self.p["q_eta"], self.p["q_nu"], self.p["q_b"]]))
        nis = None
        if y is not None:
            H = np.hstack([np.eye(3), np.zeros((3, 6))])
            e = y - x[:3]
            e[2] = ssa(e[2])
            S = H @ P @ H.T + np.diag(self.p["r_eta"])
            K = P @ H.T @ np.linalg.inv(S)
            x, P = x + K @ e, (np.eye(9) - K @ H) @ P
            nis = float(e @ np.linalg.solve(S, e))
        self.x, self.P = x, P
        return nis


def test_an_inconsistent_innovation_gives_a_warning_and_the_nis_of_a_dense_ekf():
    est = ekf()
    _, full = shipbs.sensing.estimator_parameters("ekf")
    eta = np.array([0.3, -0.2, 1.0])
    ref = DenseEkf(full, eta)
    rng = np.random.default_rng(4)
    est.step(eta, None, np.zeros(3), 1e-3)
    statuses = []
    for k in range(1, 6001):
        y = None
        if k % 20 == 0:
            y = eta + rng.normal(0, 1e-3, 3)
            if k == 5000:
                y[1] += 0.1  # 100 sigma: a glitch of the position fix
        out = est.step(y, None, np.zeros(3), 1e-3)
        nis = ref.step(y, np.zeros(3), 1e-3)
        if y is not None:
            assert est.last_nis == pytest.approx(nis, rel=1e-6), k
            statuses.append((k, out["status"]))
    bad = [k for k, s in statuses if s != 0]
    assert bad and bad[0] == 5000 and bad[-1] < 5500  # flagged, and consistent again within 0.5 s
    assert dict(statuses)[5000] == INCONSISTENT
    assert est.step(eta, None, np.zeros(3), 1e-3)["status"] in (0, INCONSISTENT)  # it goes on


def test_nis_bound_inf_switches_the_check_off_and_a_bad_bound_is_refused():
    est = ekf(nis_bound=math.inf)
    est.step(np.zeros(3), None, np.zeros(3), 1e-3)
    assert est.step(np.array([1.0, 0.0, 0.0]), None, np.zeros(3), 1e-3)["status"] == 0
    assert ekf().step(np.zeros(3), None, np.zeros(3), 1e-3)["status"] == 0
    e = ekf()
    e.step(np.zeros(3), None, np.zeros(3), 1e-3)
    assert e.step(np.array([1.0, 0.0, 0.0]), None, np.zeros(3), 1e-3)["status"] == INCONSISTENT
    with pytest.raises(ValueError, match="nis_bound"):
        ekf(nis_bound=0.0)


def triple_integrator_optimum(c, m, r, T):
    """q minimizing the quasi-static nu error (lag of a disturbance rate c + noise) of the
    per-axis loop, from the steady-state continuous Kalman filter (Riccati), numerically."""
    A = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0 / m], [0.0, 0.0, 0.0]])  # eta, nu, b
    H = np.array([[1.0, 0.0, 0.0]])
    R = r * T  # noise density of samples of variance r every T

    def cost(log_q):
        q = math.exp(log_q)
        P = scipy.linalg.solve_continuous_are(A.T, H.T, np.diag([0.0, 0.0, q]), np.array([[R]]))
        K = P @ H.T / R
        lag = np.linalg.solve(A - K @ H, -np.array([0.0, 0.0, c]))  # steady error under b' = c
        return lag[1] ** 2 + P[1, 1]

    res = scipy.optimize.minimize_scalar(cost, bounds=(-30.0, 20.0), method="bounded", options={"xatol": 1e-10})
    return math.exp(res.x)


def test_sized_disturbance_noise_is_the_riccati_optimum_of_the_per_axis_loop():
    rate = np.array([0.19, 0.49, 0.13])  # (50) / 10: sum of each axis' amplitude * frequency
    r_eta = np.array([1e-6, 1e-6, 1e-6])
    for T in (1e-3, 0.02, 0.1):
        q = np.asarray(_core.sized_disturbance_noise(MODEL, rate, r_eta, T))
        expected = [triple_integrator_optimum(rate[i] / math.sqrt(2), M[i, i], r_eta[i], T) for i in range(3)]
        np.testing.assert_allclose(q, expected, rtol=1e-3)
    with pytest.raises(ValueError, match="pose_period"):
        _core.sized_disturbance_noise(MODEL, rate, r_eta, 0.0)
    with pytest.raises(ValueError, match=r"rate_bound\[1\]"):
        _core.sized_disturbance_noise(MODEL, [0.1, -1.0, 0.1], r_eta, 0.02)


def test_the_ekf_sizes_q_b_from_the_pose_interval_it_sees():
    rate = [0.19, 0.0, 0.13]  # sway keeps its q_b
    est = ekf(disturbance_rate=rate, q_b=[1.0, 2.0, 3.0])
    est.step(np.zeros(3), None, np.zeros(3), 1e-3)
    for k in range(1, 61):
        est.step(np.zeros(3) if k % 20 == 0 else None, None, np.zeros(3), 1e-3)
    sized = np.asarray(_core.sized_disturbance_noise(MODEL, [0.19, 0.0, 0.13], [1e-6] * 3, 0.02))
    np.testing.assert_allclose(est.disturbance_noise, [sized[0], 2.0, sized[2]], rtol=1e-12)
    assert np.array_equal(ekf().disturbance_noise, [1.0, 1.0, 1.0])


def test_sized_q_b_on_the_tenth_disturbance_is_as_good_as_the_best_of_a_grid():
    """(50)/10, pose at 50 Hz with sigma = 1e-3: nu_hat RMS of the sized q_b against q_b three
    times larger and smaller and the default, on the same measurements."""
    sc = shipbs.paper_scenario().replace(disturbance="paper_tenth")
    truth = shipbs.simulate(sc, duration=120.0, fields=["eta", "nu", "tau"])
    n = len(truth.t)
    rng = np.random.default_rng(8)
    ys = [None] * n
    for k in range(0, n, 20):
        ys[k] = truth.eta[k] + rng.normal(0, 1e-3, 3)
    tau_prev = np.vstack([np.zeros(3), truth.tau[:-1]])
    m = truth.t >= 20.0
    rate = [0.19, 0.49, 0.13]
    sized = np.asarray(_core.sized_disturbance_noise(MODEL, rate, [1e-6] * 3, 0.02))

    def nu_rms(**params):
        est = ekf(**params)
        nu_hat = np.zeros((n, 3))
        for k in range(n):
            nu_hat[k] = est.step(ys[k], None, tau_prev[k], 1e-3)["nu_hat"]
        return np.sqrt(np.mean((nu_hat[m] - truth.nu[m]) ** 2, axis=0))

    e_sized = nu_rms(disturbance_rate=rate)
    e_default = nu_rms()
    grid = [nu_rms(q_b=sized * f) for f in (1 / 3, 3.0)]
    assert np.all(e_sized < e_default / 1.3), (e_sized, e_default)
    for e in grid:
        assert np.all(e_sized <= 1.1 * e), (e_sized, e)


def test_an_inconsistent_ekf_reaches_the_run_statuses():
    """A filter that believes the pose 100x more precise than it is (r_eta for sigma 1e-5 m,
    the sensor's sigma is 1e-3 m): most corrections exceed the NIS bound, and the run's
    status array says so. The same samples replayed through a standalone EKF give the
    expected status of every row (before, the law's Ok hid every one of them)."""
    est_kw = {"kind": "ekf", "r_eta": 1e-10}
    r = shipbs.simulate(
        duration=5.0,
        sensor={"pose": {"rate": 50, "noise_std": 1e-3}},
        estimator=est_kw,
        fields=["eta_measured", "tau_applied", "eta_hat"],
    )
    est = ekf(**{k: v for k, v in est_kw.items() if k != "kind"})
    expected = []
    for k in range(len(r.t)):
        y = r.eta_measured[k]
        out = est.step(None if np.isnan(y).any() else y, None, r.tau_applied[k - 1] if k else np.zeros(3), 1e-3)
        np.testing.assert_array_equal(out["eta_hat"], r.eta_hat[k])
        expected.append(out["status"])
    expected = np.array(expected)
    assert (expected == INCONSISTENT).sum() > 200  # of 250 pose samples
    np.testing.assert_array_equal(r.status, expected)  # the law's status is Ok throughout
    assert r.summary["estimator_inconsistent"] == (r.status == INCONSISTENT).sum()
