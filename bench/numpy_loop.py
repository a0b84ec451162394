"""The paper-scenario closed loop written in plain NumPy: the baseline of bench_python.py.

Independent of the shipbs package (written from SPEC, not from its sources): the
CyberShip II model (1) (SPEC §2), reference (49) and disturbance (50) (SPEC §3), the FTDO
(S-1), the Levant command filter (S-2) and the compensator (S-3), (S-4), each with the
implicit (backward-Euler) closed forms of SPEC §8, the three control laws (46), (47) and
(S-5), and a fixed-step RK4 plant with tau held over each sample h and d evaluated at the
stage times. One Python iteration per sample, small NumPy arrays: what a user writes
before reaching for shipbs.

    python bench/numpy_loop.py [--controller nonsingular] [--duration 10]
"""

from __future__ import annotations

import argparse
import itertools
import math
import time

import numpy as np

# --- model, SPEC §2 (cybership2) ------------------------------------------------------
M = np.array([[25.8, 0.0, 0.0], [0.0, 33.8, 1.0115], [0.0, 1.0115, 2.76]])
M_INV = np.linalg.inv(M)
# Rows d11, d22, d23, d32, d33; columns constant, |u|, u^2, |v|, |r|.
DAMPING = np.array(
    [
        [0.72253, 1.32742, 5.86643, 0.0, 0.0],
        [0.88965, 0.0, 0.0, 36.47287, 0.805],
        [7.250, 0.0, 0.0, 0.845, 3.450],
        [-0.03130, 0.0, 0.0, -3.95645, -0.130],
        [1.900, 0.0, 0.0, -0.080, 0.750],
    ]
)

# --- paper gains, SPEC §4, §5, §7 ----------------------------------------------------------
K1, K2, S1, S2, GAMMA = 0.05, 120.0, 1.0, 1.0, 0.6
RHO1, RHO2, KAPPA1, KAPPA2, L1, L2 = 10.0, 10.0, 20.0, 6.0, 200.0, 4000.0
ETA0 = np.array([-0.5, 0.6, math.pi / 4.0])  # SPEC §9


def rotation(psi: float) -> np.ndarray:
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def coriolis_damping(nu: np.ndarray) -> np.ndarray:
    """(C(nu) + D(nu)) nu, SPEC §2."""
    u, v, r = nu
    a = M[1, 1] * v + M[1, 2] * r
    b = M[0, 0] * u
    C = np.array([[0.0, 0.0, -a], [0.0, 0.0, b], [a, -b, 0.0]])
    d = DAMPING @ np.array([1.0, abs(u), u * u, abs(v), abs(r)])
    D = np.array([[d[0], 0.0, 0.0], [0.0, d[1], d[2]], [0.0, d[3], d[4]]])
    return (C + D) @ nu


def reference(t: float):
    """(49) and its analytic derivatives."""
    w = 0.02
    s, c = math.sin(w * t), math.cos(w * t)
    return (
        np.array([4.0 * s, 2.5 * (1.0 - c), w * t]),
        np.array([4.0 * w * c, 2.5 * w * s, w]),
        np.array([-4.0 * w * w * s, 2.5 * w * w * c, 0.0]),
    )


def disturbance(t: float) -> np.ndarray:
    """(50), body frame."""
    return np.array(
        [
            13.0 + 20.0 * math.sin(0.02 * t) + 15.0 * math.sin(0.1 * t),
            -9.0 + 20.0 * math.sin(0.02 * t - math.pi / 6.0) + 15.0 * math.sin(0.3 * t),
            -10.0 * math.sin(0.09 * t + math.pi / 3.0) - 40.0 * math.sin(0.01 * t),
        ]
    )


def sig(x: np.ndarray, a: float) -> np.ndarray:
    return np.sign(x) * np.abs(x) ** a


def ssa(a: float) -> float:
    a = math.fmod(a + math.pi, 2.0 * math.pi)
    return (a + 2.0 * math.pi if a < 0.0 else a) - math.pi


def super_twisting_implicit(x, w, a, f, l1, l2, h):
    """Backward Euler of x' = f - l1 sig^1/2(x - a) + w, w' = -l2 sign(x - a) (SPEC §8),
    vectorized over components. Returns the new x, w and x' = (x+ - x) / h."""
    b = a - x - h * (w + f)
    sliding = np.abs(b) <= h * h * l2
    hl1 = h * l1
    s = 0.5 * (-hl1 + np.sqrt(hl1 * hl1 + 4.0 * np.maximum(np.abs(b) - h * h * l2, 0.0)))
    sb = np.sign(b)
    w_new = np.where(sliding, w + b / h, w + h * l2 * sb)
    x_dot = np.where(sliding, (a - x) / h, f + w_new + l1 * s * sb)
    x_new = np.where(sliding, a, x + h * x_dot)
    return x_new, w_new, x_dot


def l1_quadratic(A: np.ndarray, c: np.ndarray, lam: np.ndarray) -> np.ndarray:
    """The unique x with A x + lam .* Sign(x) ∋ c (A SPD): every support and sign pattern."""
    if np.all(np.abs(c) <= lam):
        return np.zeros(3)
    best, best_cost = np.zeros(3), 0.0
    for support in (s for n in (1, 2, 3) for s in itertools.combinations(range(3), n)):
        idx = list(support)
        for signs in itertools.product((1.0, -1.0), repeat=len(idx)):
            x = np.zeros(3)
            x[idx] = np.linalg.solve(A[np.ix_(idx, idx)], c[idx] - lam[idx] * np.array(signs))
            g = c - A @ x
            off = [i for i in range(3) if i not in support]
            if np.all(x[idx] * np.array(signs) > 0.0) and np.all(np.abs(g[off]) <= lam[off]):
                return x
            cost = 0.5 * x @ A @ x - c @ x + lam @ np.abs(x)
            if cost < best_cost:
                best, best_cost = x, cost
    return best


class Loop:
    """One controller with FTDO, stepped once per sample as on an autopilot."""

    def __init__(self, controller: str, h: float):
        self.kind, self.h = controller, h
        self.first = True
        self.A2 = M + h * K2 * np.eye(3)  # (S-4) implicit matrix

    def step(self, eta, nu, ref) -> np.ndarray:
        h = self.h
        eta_d, eta_d_dot, eta_d_ddot = ref
        if self.first:  # p(0) = M nu, d_hat(0) = 0 (SPEC §4)
            self.p, self.d_hat, self.xi1, self.xi2 = M @ nu, np.zeros(3), np.zeros(3), np.zeros(3)
        else:  # (S-1), drift at the previous measurement
            drift = self.tau - coriolis_damping(self.nu_prev)
            self.p, self.d_hat, _ = super_twisting_implicit(self.p, self.d_hat, M @ nu, drift, KAPPA1, KAPPA2, h)
        self.nu_prev = nu
        R = rotation(eta[2])
        z1 = eta - eta_d
        z1[2] = ssa(z1[2])
        if self.kind == "nonsingular":
            if not self.first:  # (S-3), (S-4) over the elapsed period, last sample's inputs
                c1 = self.xi1 + h * (self.R_prev @ (self.filter_error + self.xi2))
                self.xi1 = np.sign(c1) * np.maximum(np.abs(c1) - h * RHO1, 0.0) / (1.0 + h * K1)
                self.xi2 = l1_quadratic(self.A2, M @ self.xi2 - h * (self.R_prev.T @ self.xi1), np.full(3, h * RHO2))
            omega1 = z1 - self.xi1
            alpha = R.T @ (-K1 * z1 + eta_d_dot - S1 * sig(omega1, GAMMA))  # (26)
            if self.first:  # beta(0) = alpha(0), w(0) = 0
                self.beta, self.w, beta_dot = alpha.copy(), np.zeros(3), np.zeros(3)
            else:  # (S-2)
                self.beta, self.w, beta_dot = super_twisting_implicit(self.beta, self.w, alpha, 0.0, L1, L2, h)
            z2 = nu - self.beta
            tau = (
                coriolis_damping(nu) + M @ beta_dot - R.T @ z1 - K2 * z2 - self.d_hat - S2 * sig(z2 - self.xi2, GAMMA)
            )  # (S-5)
            self.filter_error, self.R_prev = self.beta - alpha, R
        else:
            S = np.array([[0.0, -nu[2], 0.0], [nu[2], 0.0, 0.0], [0.0, 0.0, 0.0]])
            z1_dot = R @ nu - eta_d_dot
            if self.kind == "traditional":  # (46)
                alpha = R.T @ (-K1 * z1 + eta_d_dot)
                alpha_dot = -S @ alpha + R.T @ (-K1 * z1_dot + eta_d_ddot)
                extra = 0.0
            else:  # singular (15), (47)
                alpha = R.T @ (-K1 * z1 + eta_d_dot - S1 * sig(z1, GAMMA))
                with np.errstate(all="ignore"):
                    singular = S1 * GAMMA * np.abs(z1) ** (GAMMA - 1.0) * z1_dot
                alpha_dot = -S @ alpha + R.T @ (-K1 * z1_dot + eta_d_ddot - singular)
                extra = S2 * sig(nu - alpha, GAMMA)
            z2 = nu - alpha
            tau = coriolis_damping(nu) + M @ alpha_dot - R.T @ z1 - K2 * z2 - self.d_hat - extra
        self.first = False
        if np.all(np.isfinite(tau)):  # a non-finite law output holds the last tau
            self.tau = tau
        return self.tau


def plant_rhs(eta, nu, tau, d):
    """(1): eta' = R(psi) nu, M nu' = tau + d - (C + D) nu."""
    return rotation(eta[2]) @ nu, M_INV @ (tau + d - coriolis_damping(nu))


def rk4(t, eta, nu, tau, h):
    d0, d_mid, d1 = disturbance(t), disturbance(t + 0.5 * h), disturbance(t + h)
    k1e, k1n = plant_rhs(eta, nu, tau, d0)
    k2e, k2n = plant_rhs(eta + 0.5 * h * k1e, nu + 0.5 * h * k1n, tau, d_mid)
    k3e, k3n = plant_rhs(eta + 0.5 * h * k2e, nu + 0.5 * h * k2n, tau, d_mid)
    k4e, k4n = plant_rhs(eta + h * k3e, nu + h * k3n, tau, d1)
    return (eta + (h / 6.0) * (k1e + 2.0 * k2e + 2.0 * k3e + k4e), nu + (h / 6.0) * (k1n + 2.0 * k2n + 2.0 * k3n + k4n))


def simulate(controller: str = "nonsingular", duration: float = 300.0, h: float = 1e-3):
    """Samples t = k h, k = 0 .. round(duration / h); returns t, eta, nu, tau (one row per sample,
    eta and nu before the sample's control, as shipbs.simulate logs them)."""
    if controller not in ("traditional", "singular", "nonsingular"):
        raise ValueError(f"controller must be 'traditional', 'singular' or 'nonsingular', got {controller!r}")
    n = int(round(duration / h)) + 1
    loop = Loop(controller, h)
    eta, nu = ETA0.copy(), np.zeros(3)
    T, E, V, U = np.empty(n), np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
    for k in range(n):
        t = k * h
        tau = loop.step(eta, nu, reference(t))
        T[k], E[k], V[k], U[k] = t, eta, nu, tau
        eta, nu = rk4(t, eta, nu, tau, h)
    return T, E, V, U


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--controller", default="nonsingular", choices=["traditional", "singular", "nonsingular"])
    ap.add_argument("--duration", type=float, default=10.0)
    a = ap.parse_args()
    t0 = time.perf_counter()
    t, eta, _, tau = simulate(a.controller, a.duration)
    dt = time.perf_counter() - t0
    print(f"{a.controller}: {a.duration} s in {dt:.2f} s wall; final eta {eta[-1]}, tau {tau[-1]}")


if __name__ == "__main__":
    main()
