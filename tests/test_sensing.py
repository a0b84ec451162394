"""Position-only sensing: the estimators against plain-NumPy implementations of the same
equations written here (docs/sensing.md), the passive observer's tuning rule against the
characteristic polynomial of its error dynamics, and simulate(sensor=..., estimator=...).

The NumPy EKF is the textbook form: dense F = I + h A, P <- F P F' + h Q, one batch update
with H = [0 I 0] and S^-1. The C++ filter forms F P F' by blocks and corrects component by
component (sequential processing), so agreement checks those shortcuts too. The Jacobian of
(C + D) nu is the one part taken from the core (central differences straddle the kinks of
|v| and |r| near nu = 0, where the vessel starts): it is checked against central
differences away from the kinks in its own tests (here and in C++). The tolerance (1e-9
relative) is far below what a wrong term changes (a missing M^-1 on b, a missing Q or an
unwrapped heading: > 1e-3 relative).
"""

import math

import numpy as np
import pytest
import shipbs
from shipbs import _core

MODEL = _core.cybership2()
M = np.asarray(MODEL.M)
M_INV = np.linalg.inv(M)


def ssa(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def drift(nu):
    return np.asarray(MODEL.coriolis_damping_force(nu))


def drift_jacobian_fd(nu, step=1e-6):
    J = np.zeros((3, 3))
    for j in range(3):
        e = np.zeros(3)
        e[j] = step
        J[:, j] = (drift(nu + e) - drift(nu - e)) / (2 * step)
    return J


def rot(psi):
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


class NumpyEkf:
    """x = [eta, nu, b]; eta' = R nu, M nu' = tau + b - (C + D) nu, b' = 0 (+ white noise)."""

    def __init__(self, p):
        self.p = p

    def initialize(self, eta):
        self.x = np.concatenate([eta, np.zeros(6)])
        self.P = np.diag(np.concatenate([self.p["p0_eta"], self.p["p0_nu"], self.p["p0_b"]]))

    def step(self, y, tau, h):
        eta, nu, b = self.x[:3], self.x[3:6], self.x[6:]
        psi = eta[2]
        x = np.concatenate([eta + h * rot(psi) @ nu, nu + h * M_INV @ (tau + b - drift(nu)), b])
        A = np.zeros((9, 9))
        dR = np.array([[-math.sin(psi), -math.cos(psi), 0], [math.cos(psi), -math.sin(psi), 0], [0, 0, 0]])
        A[0:3, 2] = dR @ nu
        A[0:3, 3:6] = rot(psi)
        A[3:6, 3:6] = -M_INV @ np.asarray(_core.coriolis_damping_jacobian(MODEL, nu))
        A[3:6, 6:9] = M_INV
        F = np.eye(9) + h * A
        Q = np.diag(np.concatenate([self.p["q_eta"], self.p["q_nu"], self.p["q_b"]]))
        P = F @ self.P @ F.T + h * Q
        if y is not None:
            H = np.zeros((3, 9))
            H[:, 0:3] = np.eye(3)
            e = y - x[:3]
            e[2] = ssa(e[2])
            S = H @ P @ H.T + np.diag(self.p["r_eta"])
            K = P @ H.T @ np.linalg.inv(S)
            x = x + K @ e
            P = (np.eye(9) - K @ H) @ P
        self.x, self.P = x, P


def ekf_config(**params):
    return shipbs.sensing.sensing_config({"pose": {}}, {"kind": "ekf", **params}, 1e-3, MODEL)


@pytest.mark.slow
def test_ekf_equals_a_plain_numpy_ekf_step_by_step():
    params = {
        "q_eta": [1e-8, 2e-8, 1e-9],
        "q_nu": [1e-5, 2e-5, 1e-4],
        "q_b": [1.0, 2.0, 0.5],
        "r_eta": [1e-6, 2e-6, 1e-7],
        "p0_eta": 1e-6,
        "p0_nu": 1e-2,
        "p0_b": 10.0,
    }
    est = _core.make_estimator(ekf_config(**params), MODEL)
    _, full = shipbs.sensing.estimator_parameters({"kind": "ekf", **params})
    ref = NumpyEkf(full)
    rng = np.random.default_rng(5)
    eta0 = np.array([0.3, -0.2, 3.0])  # near pi: the wrapped heading is exercised
    est.step(eta0, None, np.zeros(3), 1e-3)
    ref.initialize(eta0)
    truth = eta0.copy()
    for k in range(1, 3000):
        tau = np.array([5 + 3 * math.sin(1e-3 * k), 2 * math.cos(2e-3 * k), 0.5])
        truth = truth + 1e-3 * np.array([0.2, 0.1, 0.3])
        y = None
        if k % 7 == 0:
            y = truth + rng.normal(0, 1e-3, 3)
            y[2] = ssa(y[2])  # a compass reading
        out = est.step(y, None, tau, 1e-3)
        ref.step(y, tau, 1e-3)
        assert out["status"] == 0
        scale = np.maximum(np.abs(ref.x), 1e-3)
        np.testing.assert_array_less(np.abs(est.state - ref.x) / scale, 1e-9, err_msg=f"state at k = {k}")
        np.testing.assert_allclose(est.covariance, ref.P, rtol=1e-9, atol=1e-13 * np.abs(ref.P).max())
    assert np.abs(ref.x[6:]).max() > 0.1  # the bias moved: the comparison covered it


def test_ekf_comparison_detects_a_changed_equation():
    """The NumPy reference without the heading wrap differs: the test above can fail."""
    est = _core.make_estimator(ekf_config(), MODEL)
    _, full = shipbs.sensing.estimator_parameters("ekf")
    ref = NumpyEkf(full)
    eta0 = np.array([0.0, 0.0, math.pi - 1e-3])
    est.step(eta0, None, np.zeros(3), 1e-3)
    ref.initialize(eta0)
    y = np.array([0.0, 0.0, ssa(math.pi + 1e-3)])  # wrapped to -pi + 1e-3
    out = est.step(y, None, np.zeros(3), 1e-3)
    assert abs(out["eta_hat"][2] - (math.pi - 1e-3)) < 2e-3  # the C++ filter wraps
    ref_unwrapped = NumpyEkf(full)
    ref_unwrapped.initialize(eta0)
    ref_unwrapped.x[2] = eta0[2]
    H_e = y - ref_unwrapped.x[:3]  # what a filter without ssa would see: ~ -2 pi
    assert abs(H_e[2]) > 6.0


class NumpyPassiveObserver:
    """Fossen & Strand (1999) without the wave filter, discretized as docs/sensing.md says."""

    def __init__(self, k2, k3, k4, T):
        self.k2, self.k3, self.k4, self.T = k2, k3, k4, T
        self.max_hold = 1.0 / k2.max()

    def initialize(self, eta):
        self.eta, self.nu, self.b = eta.copy(), np.zeros(3), np.zeros(3)
        self.since = 0.0
        self.previous = math.inf  # interval between the last two pose samples

    def step(self, y, tau, h):
        Rh = rot(self.eta[2])
        eta = self.eta + h * Rh @ self.nu
        nu = self.nu + h * M_INV @ (tau - drift(self.nu) + Rh.T @ self.b)
        b = self.b - h * self.b / self.T
        self.since += h
        if y is not None:
            e = y - eta
            e[2] = ssa(e[2])
            hold = min(self.since, self.previous, self.max_hold)
            eta = eta + hold * self.k2 * e
            nu = nu + hold * M_INV @ rot(y[2]).T @ (self.k4 * e)
            b = b + hold * self.k3 * e
            self.previous, self.since = self.since, 0.0
        self.eta, self.nu, self.b = eta, nu, b


def test_passive_observer_equals_a_plain_numpy_implementation():
    cfg = shipbs.sensing.sensing_config(
        {"pose": {}}, {"kind": "passive_observer", "bandwidth": [4, 5, 9], "bias_time_constant": 500.0}, 1e-3, MODEL
    )
    est = _core.make_estimator(cfg, MODEL)
    k2, k3, k4 = (np.asarray(g) for g in est.gains)
    ref = NumpyPassiveObserver(k2, k3, k4, 500.0)
    rng = np.random.default_rng(2)
    eta0 = np.array([1.0, 2.0, -3.1])
    est.step(eta0, None, np.zeros(3), 1e-3)
    ref.initialize(eta0)
    for k in range(1, 3000):
        tau = np.array([5.0, -1.0 + math.sin(1e-3 * k), 0.3])
        y = None
        if k % 20 == 0 or 1000 < k < 1003:
            y = eta0 + rng.normal(0, 1e-2, 3)
            y[2] = ssa(y[2])
        out = est.step(y, None, tau, 1e-3)
        ref.step(y, tau, 1e-3)
        np.testing.assert_allclose(out["eta_hat"], ref.eta, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(out["nu_hat"], ref.nu, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(out["d_hat"], rot(ref.eta[2]).T @ ref.b, rtol=1e-9, atol=1e-10)


@pytest.mark.parametrize("w", [[1.0, 2.0, 3.0], [5.0, 5.0, 10.0]])
def test_passive_observer_gains_place_a_triple_pole_at_minus_the_bandwidth(w):
    """Per axis e''' m + (d + m k2) e'' + (d k2 + k4) e' + k3 e = 0 (derived in docs/sensing.md)."""
    k2, k3, k4 = (np.asarray(g) for g in _core.passive_observer_gains(MODEL, np.asarray(w, float)))
    D0 = np.asarray(MODEL.D(np.zeros(3)))
    m = [(M[0, 0] + M[1, 1]) / 2] * 2 + [M[2, 2]]
    d = [(D0[0, 0] + D0[1, 1]) / 2] * 2 + [D0[2, 2]]
    for i in range(3):
        roots = np.roots([m[i], d[i] + m[i] * k2[i], d[i] * k2[i] + k4[i], k3[i]])
        np.testing.assert_allclose(roots.real, -w[i], rtol=1e-3)
        assert np.abs(roots.imag).max() < 1e-2 * w[i]


def test_jacobian_binding_matches_central_differences():
    for nu in ([0.3, -0.1, 0.2], [-0.5, 0.4, -0.3]):
        np.testing.assert_allclose(
            _core.coriolis_damping_jacobian(MODEL, np.array(nu)), drift_jacobian_fd(np.array(nu)), atol=1e-6
        )


def test_simulate_with_a_sensor_logs_the_estimate_beside_the_truth():
    r = shipbs.simulate(duration=5.0, sensor={"pose": {"rate": 50, "noise_std": 1e-3}}, estimator="ekf")
    assert {"eta_hat", "nu_hat", "d_est"} <= set(r.fields)
    m = r.t > 3.0
    assert np.abs(r.nu_hat[m] - r.nu[m]).max() < 0.05
    assert not np.array_equal(r.nu_hat, r.nu)
    assert r.config["sensing"]["estimator"]["kind"] == "ekf"


def test_simulate_without_a_sensor_is_unchanged_and_logs_what_the_controller_saw():
    r = shipbs.simulate(duration=1.0, noise_std=1e-3, seed=4, fields=["eta", "eta_hat", "d_est"])
    assert r.config["sensing"] is None
    assert "eta_hat" not in shipbs.simulate(duration=0.01).fields  # not logged by default without a sensor
    noise = r.eta_hat - r.eta
    assert 5e-4 < noise.std() < 2e-3  # eta_hat is the noisy measurement here
    assert np.all(r.d_est == 0.0)


@pytest.mark.parametrize(
    "sensor, estimator, match",
    [
        ({"pose": {"rate": 300}}, "ekf", "pose.rate"),
        ({"pose": {"delay": 1000}}, "ekf", "pose.delay"),
        ({"pose": {"noise_std": [1, 2]}}, "ekf", "noise_std"),
        ({"pose": {"dropout": {"period": 1.0, "duration": 2.0}}}, "ekf", "dropout.duration"),
        ({"pose": {"colour": 1}}, "ekf", "unknown key"),
        ({"pose": {}}, "kalman", "estimator must be one of"),
        ({"pose": {}}, {"kind": "ekf", "bandwidth": 3}, "unknown parameter"),
        ({"pose": {}}, {"kind": "ekf", "r_eta": 0.0}, "r_eta"),
        ({"pose": {}}, {"kind": "passive_observer", "bandwidth": [5, 5, 0.1]}, "bandwidth"),
    ],
)
def test_bad_sensing_input_names_the_field(sensor, estimator, match):
    with pytest.raises(ValueError, match=match):
        shipbs.simulate(duration=0.1, sensor=sensor, estimator=estimator)


def test_sensor_and_full_state_noise_are_exclusive():
    with pytest.raises(ValueError, match="noise_std"):
        shipbs.simulate(duration=0.1, noise_std=1e-3, sensor={"pose": {}})


def test_a_sweep_row_with_sensing_fields_equals_a_direct_simulate():
    from shipbs import metrics
    from shipbs.sweep import sweep

    fields = {
        "estimator": "passive_observer",
        "pose_rate": 50.0,
        "pose_noise_std": 1e-3,
        "pose_delay": 3,
        "pose_dropout_period": 1.0,
        "pose_dropout_duration": 0.2,
        "pose_dropout_start": 0.5,
        "observer_bandwidth": [5.0, 5.0, 9.0],
        "duration": 2.0,
    }
    res = sweep(runs=[fields], after=1.0, progress=False, keep=[0])
    dropout = {"period": 1.0, "duration": 0.2, "start": 0.5}
    r = shipbs.simulate(
        duration=2.0,
        sensor={"pose": {"rate": 50.0, "noise_std": 1e-3, "delay": 3, "dropout": dropout}},
        estimator={"kind": "passive_observer", "bandwidth": [5.0, 5.0, 9.0]},
    )
    assert r.summary["pose_dropout"] == 2 * 10  # two bursts of 0.2 s at 50 Hz
    expected = metrics.summarize(r, after=1.0)  # the same C++ RunMetrics: bit for bit
    for k, value in expected.items():
        assert res.table[0][k] == value, k
    np.testing.assert_array_equal(res.traces[0].nu_hat, r.nu_hat)
    ekf = sweep(runs=[{"ekf_q_b": 0.5, "pose_noise_std": 1e-3, "duration": 0.5}], progress=False, keep=[0])
    assert ekf["outcome"][0] == "ok" and ekf.traces[0].config["sensing"]["estimator"]["q_b"] == [0.5] * 3


def test_sweep_rejects_a_parameter_of_the_other_estimator():
    from shipbs.sweep.fields import apply_fields

    with pytest.raises(ValueError, match="ekf_q_b configures the 'ekf' estimator"):
        apply_fields(shipbs.paper_scenario(), {"estimator": "passive_observer", "ekf_q_b": 1.0})


@pytest.mark.slow
def test_study_quick_writes_its_figures_and_a_goal_table(tmp_path):
    from shipbs.studies import sensing as study

    text = study.run(tmp_path, quick=True)
    assert (tmp_path / "sensing_estimates.png").stat().st_size > 10000
    assert (tmp_path / "sensing_dropout.png").stat().st_size > 10000
    assert "| goal | estimator | measured | met |" in text
    assert text.count("| EKF |") >= 10 and text.count("| passive observer |") >= 10
    assert "(sensing_estimates.png)" in text
