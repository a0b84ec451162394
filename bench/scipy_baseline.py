"""The traditional controller's closed loop through scipy.integrate.solve_ivp with a Python RHS.

The smooth comparison of bench_python.py. solve_ivp integrates a continuous-time system,
so the loop here is the continuous one: plant (1) with the traditional law (46) evaluated
at every RHS call. The FTDO (S-1) has a sign(Pi) term, a discontinuous right-hand side on
which an adaptive solver chatters with tiny steps; so the default feeds the law the true
d (shipbs's named diagnostic mode use_true_disturbance) and the RHS is smooth.
``with_observer=True`` integrates the FTDO as ODE states too (12 states), to measure that
cost. Model, gains, reference and disturbance come from tests/reference_numpy.py, the plain-NumPy
model of the loop (written from SPEC, independent of shipbs).

    python bench/scipy_baseline.py [--duration 300] [--with-observer]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import reference_numpy as ref  # noqa: E402

MODEL = ref.Model()
M, M_INV, coriolis_damping = MODEL.M, MODEL.Minv, MODEL.drift
reference, disturbance, rotation, ssa = ref.paper_reference, ref.paper_disturbance, ref.R, ref.ssa
K1, K2, KAPPA1, KAPPA2 = (ref.PAPER_GAINS[k] for k in ("k1", "k2", "kappa1", "kappa2"))
ETA0 = np.array(ref.PAPER_ETA0)


def traditional_tau(t: float, eta: np.ndarray, nu: np.ndarray, d_hat: np.ndarray) -> np.ndarray:
    """(46) with analytic alpha'."""
    eta_d, eta_d_dot, eta_d_ddot = reference(t)
    R = rotation(eta[2])
    z1 = eta - eta_d
    z1[2] = ssa(z1[2])
    alpha = R.T @ (-K1 * z1 + eta_d_dot)
    S = np.array([[0.0, -nu[2], 0.0], [nu[2], 0.0, 0.0], [0.0, 0.0, 0.0]])
    alpha_dot = -S @ alpha + R.T @ (-K1 * (R @ nu - eta_d_dot) + eta_d_ddot)
    return coriolis_damping(nu) + M @ alpha_dot - R.T @ z1 - K2 * (nu - alpha) - d_hat


def rhs_true_d(t: float, x: np.ndarray) -> np.ndarray:
    eta, nu = x[:3], x[3:]
    d = disturbance(t)
    tau = traditional_tau(t, eta, nu, d)
    return np.concatenate([rotation(eta[2]) @ nu, M_INV @ (tau + d - coriolis_damping(nu))])


def rhs_observer(t: float, x: np.ndarray) -> np.ndarray:
    """Plant, law and the continuous FTDO (S-1): states eta, nu, p, d_hat."""
    eta, nu, p, d_hat = x[:3], x[3:6], x[6:9], x[9:]
    tau = traditional_tau(t, eta, nu, d_hat)
    cd = coriolis_damping(nu)
    pi = M @ nu - p
    p_dot = tau - cd + KAPPA1 * np.sign(pi) * np.sqrt(np.abs(pi)) + d_hat
    d_hat_dot = KAPPA2 * np.sign(pi)
    nu_dot = M_INV @ (tau + disturbance(t) - cd)
    return np.concatenate([rotation(eta[2]) @ nu, nu_dot, p_dot, d_hat_dot])


def simulate(
    duration: float = 300.0,
    h: float = 1e-3,
    with_observer: bool = False,
    rtol: float = 1e-8,
    atol: float = 1e-10,
    method: str = "RK45",
):
    """solve_ivp over [0, duration], dense output sampled every h; returns (t, eta, sol)."""
    n = int(round(duration / h)) + 1
    t_eval = np.arange(n) * h
    x0 = np.concatenate([ETA0, np.zeros(3)])
    if with_observer:
        x0 = np.concatenate([x0, np.zeros(3), np.zeros(3)])  # p(0) = M nu(0) = 0, d_hat(0) = 0
    sol = solve_ivp(
        rhs_observer if with_observer else rhs_true_d,
        (0.0, t_eval[-1]),
        x0,
        method=method,
        t_eval=t_eval,
        rtol=rtol,
        atol=atol,
    )
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    return sol.t, sol.y[:3].T, sol


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=300.0)
    ap.add_argument("--with-observer", action="store_true")
    a = ap.parse_args()
    t0 = time.perf_counter()
    _, eta, sol = simulate(a.duration, with_observer=a.with_observer)
    print(
        f"solve_ivp: {a.duration} s in {time.perf_counter() - t0:.2f} s wall, {sol.nfev} RHS calls; final eta {eta[-1]}"
    )


if __name__ == "__main__":
    main()
