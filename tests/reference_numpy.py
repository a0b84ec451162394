"""A plain-NumPy reference of shipbs, written from SPEC.md and never calling the extension.

It reimplements the vessel model (SPEC §2), the paper's reference and disturbance (§3),
the FTDO (S-1), the command filter (S-2), the compensator (S-3), (S-4), the four control
laws (§7, (S-5)), the sample-and-hold loop and the plant's RK4 (§8). The sample ordering
follows the core's documented contract (controller.hpp, disturbance_observer.hpp): on
each sample the FTDO advances first over the elapsed period (drift at the previous
measurement, the sign part implicit or explicit), then the compensator over the same
period driven by the previous sample's filter error and R, then the law.

It is also the plain-NumPy baseline of bench/bench_python.py and bench/scipy_baseline.py
(what a user writes before reaching for shipbs): the one NumPy model of the loop.

The implicit steps are solved here by methods other than the core's closed forms:
- the super-twisting step (FTDO, filter) by Newton's method on the backward-Euler
  equation |e| + h l1 sqrt|e| = |b| - h^2 l2 (SPEC §8), not by the quadratic formula;
- (S-4) by cyclic coordinate descent on the equivalent lasso problem
  min 1/2 x'(M + hK2)x - c'x + h rho2 |x|_1, not by active-set enumeration.
"""

from __future__ import annotations

import math

import numpy as np

# ---- SPEC §2: CyberShip II -------------------------------------------------------------
M_CS2 = np.array([[25.8, 0.0, 0.0], [0.0, 33.8, 1.0115], [0.0, 1.0115, 2.76]])
# rows d11, d22, d23, d32, d33; columns c0, |u|, u^2, |v|, |r|  (SPEC §2 table)
DAMPING_CS2 = np.array(
    [
        [0.72253, 1.32742, 5.86643, 0.0, 0.0],
        [0.88965, 0.0, 0.0, 36.47287, 0.805],
        [7.250, 0.0, 0.0, 0.845, 3.450],
        [-0.03130, 0.0, 0.0, -3.95645, -0.130],
        [1.900, 0.0, 0.0, -0.080, 0.750],
    ]
)


# ---- SPEC §7 (the paper's gains; s1 = s2 = 1 is ours) and §9 (the initial pose) ------------
PAPER_GAINS = dict(
    k1=0.05, k2=120.0, s1=1.0, s2=1.0, gamma=0.6, rho1=10.0, rho2=10.0, kappa1=20.0, kappa2=6.0, l1=200.0, l2=4000.0
)
PAPER_ETA0 = (-0.5, 0.6, math.pi / 4)


def sig(x, a):
    """sig^a(x) = sign(x)|x|^a (SPEC §1)."""
    return np.sign(x) * np.abs(x) ** a


def ssa(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def R(psi):
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def S(r):
    return np.array([[0.0, -r, 0.0], [r, 0.0, 0.0], [0.0, 0.0, 0.0]])


class Model:
    """(1): eta' = R(psi) nu, M nu' + C(nu) nu + D(nu) nu = tau + d."""

    def __init__(self, M=M_CS2, damping=DAMPING_CS2):
        self.M = np.asarray(M, dtype=float)
        self.Minv = np.linalg.inv(self.M)
        self.damping = np.asarray(damping, dtype=float)

    def C(self, nu):
        u, v, r = nu
        m11, m22, m23 = self.M[0, 0], self.M[1, 1], self.M[1, 2]
        return np.array([[0.0, 0.0, -m22 * v - m23 * r], [0.0, 0.0, m11 * u], [m22 * v + m23 * r, -m11 * u, 0.0]])

    def D(self, nu):
        u, v, r = nu
        e = self.damping @ np.array([1.0, abs(u), u * u, abs(v), abs(r)])
        return np.array([[e[0], 0.0, 0.0], [0.0, e[1], e[2]], [0.0, e[3], e[4]]])

    def drift(self, nu):
        return (self.C(nu) + self.D(nu)) @ nu

    def dynamics(self, eta, nu, tau, d):
        return R(eta[2]) @ nu, self.Minv @ (tau + d - self.drift(nu))


# ---- SPEC §3 ------------------------------------------------------------------------------
def paper_reference(t):
    w = 0.02
    s, c = math.sin(w * t), math.cos(w * t)
    return (
        np.array([4 * s, 2.5 * (1 - c), w * t]),
        np.array([4 * w * c, 2.5 * w * s, w]),
        np.array([-4 * w * w * s, 2.5 * w * w * c, 0.0]),
    )


def paper_disturbance(t, scale=1.0):
    return scale * np.array(
        [
            13 + 20 * math.sin(0.02 * t) + 15 * math.sin(0.1 * t),
            -9 + 20 * math.sin(0.02 * t - math.pi / 6) + 15 * math.sin(0.3 * t),
            -10 * math.sin(0.09 * t + math.pi / 3) - 40 * math.sin(0.01 * t),
        ]
    )


def rk4(model, dist, t, eta, nu, tau, h):
    """Classical RK4 of (1) with tau held and d at the stage times (SPEC §8)."""

    def f(tt, e, n):
        return model.dynamics(e, n, tau, dist(tt))

    k1 = f(t, eta, nu)
    k2 = f(t + h / 2, eta + h / 2 * k1[0], nu + h / 2 * k1[1])
    k3 = f(t + h / 2, eta + h / 2 * k2[0], nu + h / 2 * k2[1])
    k4 = f(t + h, eta + h * k3[0], nu + h * k3[1])
    return (eta + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]), nu + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]))


# ---- the super-twisting step shared by (S-1) and (S-2) -----------------------------------
def st_implicit(x, w, a, f, l1, l2, h):
    """Backward Euler of x' = f - l1 sig^1/2(x - a) + w, w' = -l2 Sign(x - a), per component.

    With e = x+ - a and b = a - x - h(w + f): e + h l1 sig^1/2(e) + h^2 l2 Sign(e) ∋ -b.
    Returns (x+, w+, x'), x' = (x+ - x)/h.
    """
    x_new, w_new = np.empty(3), np.empty(3)
    for i in range(3):
        b = a[i] - x[i] - h * (w[i] + f[i])
        if abs(b) <= h * h * l2[i]:  # e = 0 is in the solution set: sliding
            e, w_new[i] = 0.0, w[i] + b / h
        else:  # |e| + h l1 sqrt|e| = |b| - h^2 l2 =: c, sign(e) = -sign(b); Newton on s = sqrt|e|
            c = abs(b) - h * h * l2[i]
            s = math.sqrt(c)  # s^2 + h l1 s = c has its root in (0, sqrt(c)]; Newton from above converges
            for _ in range(60):
                step = (s * s + h * l1[i] * s - c) / (2 * s + h * l1[i])
                s -= step
                if abs(step) <= 1e-17 * s:
                    break
            e = -math.copysign(s * s, b)
            w_new[i] = w[i] + h * l2[i] * math.copysign(1.0, b)
        x_new[i] = a[i] + e
    return x_new, w_new, (x_new - x) / h


def st_explicit(x, w, a, f, l1, l2, h):
    """Forward Euler from the current values; x' is the value before the update."""
    e = x - a
    xd = f - l1 * sig(e, 0.5) + w
    return x + h * xd, w - h * l2 * np.sign(e), xd


class FTDO:
    """(S-1) with p = M chi, Pi = M nu - p; p(0) = M nu(0), d_hat(0) = 0."""

    def __init__(self, model, kappa1=20.0, kappa2=6.0, discretization="implicit"):
        self.model, self.disc = model, discretization
        self.k1, self.k2 = np.broadcast_to(kappa1, 3).astype(float), np.broadcast_to(kappa2, 3).astype(float)

    def reset(self, nu0):
        self.p, self.d_hat, self.nu_prev = self.model.M @ nu0, np.zeros(3), np.array(nu0, dtype=float)

    def step(self, nu, tau, h):
        drift = tau - self.model.drift(self.nu_prev)  # known part, at the previous measurement
        if self.disc == "implicit":
            self.p, self.d_hat, _ = st_implicit(self.p, self.d_hat, self.model.M @ nu, drift, self.k1, self.k2, h)
        else:
            self.p, self.d_hat, _ = st_explicit(
                self.p, self.d_hat, self.model.M @ self.nu_prev, drift, self.k1, self.k2, h
            )
        self.nu_prev = np.array(nu, dtype=float)
        return self.d_hat


class Filter:
    """(S-2): beta' = -l1 sig^1/2(beta - alpha) + w, w' = -l2 sign(beta - alpha)."""

    def __init__(self, l1=200.0, l2=4000.0, discretization="implicit"):
        self.l1, self.l2 = np.broadcast_to(l1, 3).astype(float), np.broadcast_to(l2, 3).astype(float)
        self.disc = discretization

    def reset(self, alpha0):
        self.beta, self.w = np.array(alpha0, dtype=float), np.zeros(3)

    def step(self, alpha, h):
        """Returns (beta, beta'): implicit the new beta, explicit the current one."""
        if self.disc == "implicit":
            self.beta, self.w, bd = st_implicit(self.beta, self.w, alpha, np.zeros(3), self.l1, self.l2, h)
            return self.beta, bd
        beta = self.beta
        self.beta, self.w, bd = st_explicit(self.beta, self.w, alpha, np.zeros(3), self.l1, self.l2, h)
        return beta, bd


def soft(c, t):
    return np.sign(c) * np.maximum(np.abs(c) - t, 0.0)


def lasso_cd(A, c, lam, x0, tol=1e-16, max_sweeps=500):
    """argmin 1/2 x'Ax - c'x + sum lam_i |x_i| by cyclic coordinate descent (A SPD)."""
    x = np.array(x0, dtype=float)
    for _ in range(max_sweeps):
        change = 0.0
        for i in range(3):
            r = c[i] - A[i] @ x + A[i, i] * x[i]
            xi = math.copysign(max(abs(r) - lam[i], 0.0), r) / A[i, i]
            change = max(change, abs(xi - x[i]))
            x[i] = xi
        if change <= tol * (1.0 + np.abs(x).max()):
            break
    return x


class Compensator:
    """(S-3), (S-4) with xi(0) = 0."""

    def __init__(self, model, k1, k2, rho1, rho2, discretization="implicit"):
        self.M, self.Minv, self.disc = model.M, model.Minv, discretization
        self.k1, self.k2, self.rho1, self.rho2 = (np.broadcast_to(v, 3).astype(float) for v in (k1, k2, rho1, rho2))
        self.reset()

    def reset(self):
        self.xi1, self.xi2 = np.zeros(3), np.zeros(3)

    def step(self, Rm, filter_error, h):
        xi1, xi2 = self.xi1, self.xi2
        if self.disc == "explicit":
            d1 = -self.k1 * xi1 + Rm @ filter_error + Rm @ xi2 - self.rho1 * np.sign(xi1)
            d2 = self.Minv @ (-self.k2 * xi2 - Rm.T @ xi1 - self.rho2 * np.sign(xi2))
            self.xi1, self.xi2 = xi1 + h * d1, xi2 + h * d2
            return
        # (S-3) backward Euler in xi1 (xi2 from the previous sample): a soft-threshold
        self.xi1 = soft(xi1 + h * (Rm @ (filter_error + xi2)), h * self.rho1) / (1 + h * self.k1)
        # (S-4) backward Euler: (M + h K2) xi2+ + h rho2 Sign(xi2+) ∋ M xi2 - h R' xi1+
        A = self.M + h * np.diag(self.k2)
        self.xi2 = lasso_cd(A, self.M @ xi2 - h * (Rm.T @ self.xi1), h * self.rho2, xi2)


class Controller:
    """The four laws of SPEC §7 with the FTDO; discretization per component."""

    def __init__(
        self,
        kind,
        model,
        k1=PAPER_GAINS["k1"],
        k2=PAPER_GAINS["k2"],
        s1=PAPER_GAINS["s1"],
        s2=PAPER_GAINS["s2"],
        gamma=PAPER_GAINS["gamma"],
        rho1=PAPER_GAINS["rho1"],
        rho2=PAPER_GAINS["rho2"],
        kappa1=PAPER_GAINS["kappa1"],
        kappa2=PAPER_GAINS["kappa2"],
        l1=PAPER_GAINS["l1"],
        l2=PAPER_GAINS["l2"],
        discretization="implicit",
    ):
        disc = (
            discretization
            if isinstance(discretization, dict)
            else dict.fromkeys(("observer", "filter", "compensator"), discretization)
        )
        self.kind, self.model, self.gamma = kind, model, gamma
        self.k1, self.k2, self.s1, self.s2 = (np.broadcast_to(v, 3).astype(float) for v in (k1, k2, s1, s2))
        self.ftdo = FTDO(model, kappa1, kappa2, disc["observer"])
        self.filter = Filter(l1, l2, disc["filter"])
        self.comp = Compensator(model, k1, k2, rho1, rho2, disc["compensator"])
        self.first = True

    def step(self, eta, nu, ref, h, tau_prev):
        eta_d, eta_d_dot, eta_d_ddot = ref
        M, g = self.model.M, self.gamma
        if self.first:
            self.ftdo.reset(nu)
        else:
            self.ftdo.step(nu, tau_prev, h)
        d_hat = self.ftdo.d_hat.copy()
        Rm = R(eta[2])
        z1 = eta - eta_d
        z1[2] = ssa(z1[2])
        out = {"z1": z1, "d_hat": d_hat}
        if self.kind in ("traditional", "singular"):
            z1_dot = Rm @ nu - eta_d_dot
            if self.kind == "traditional":  # (46)
                alpha = Rm.T @ (-self.k1 * z1 + eta_d_dot)
                alpha_dot = -S(nu[2]) @ alpha + Rm.T @ (-self.k1 * z1_dot + eta_d_ddot)
                extra = 0.0
            else:  # (15), (23), (47)
                alpha = Rm.T @ (-self.k1 * z1 + eta_d_dot - self.s1 * sig(z1, g))
                with np.errstate(divide="ignore", invalid="ignore"):
                    singular = self.s1 * g * np.abs(z1) ** (g - 1) * z1_dot
                alpha_dot = -S(nu[2]) @ alpha + Rm.T @ (-self.k1 * z1_dot + eta_d_ddot - singular)
            z2 = nu - alpha
            if self.kind == "singular":
                extra = self.s2 * sig(z2, g)
            tau = self.model.drift(nu) + M @ alpha_dot - Rm.T @ z1 - self.k2 * z2 - d_hat - extra
            out.update(
                alpha=alpha,
                beta=alpha,
                beta_dot=alpha_dot,
                z2=z2,
                xi1=np.zeros(3),
                xi2=np.zeros(3),
                omega1=z1,
                omega2=z2,
            )
        else:  # nonsingular (26), (28), (S-2)...(S-5); paper_literal uses -R' omega1 in (38)
            if not self.first:
                self.comp.step(self.R_prev, self.filter_error_prev, h)
            xi1, xi2 = self.comp.xi1.copy(), self.comp.xi2.copy()
            omega1 = z1 - xi1
            alpha = Rm.T @ (-self.k1 * z1 + eta_d_dot - self.s1 * sig(omega1, g))
            if self.first:
                self.filter.reset(alpha)
                beta, beta_dot = alpha.copy(), np.zeros(3)
            else:
                beta, beta_dot = self.filter.step(alpha, h)
                beta = beta.copy()
            z2 = nu - beta
            omega2 = z2 - xi2
            coupling = Rm.T @ (omega1 if self.kind == "paper_literal" else z1)
            tau = self.model.drift(nu) + M @ beta_dot - coupling - self.k2 * z2 - d_hat - self.s2 * sig(omega2, g)
            self.R_prev, self.filter_error_prev = Rm, beta - alpha
            out.update(alpha=alpha, beta=beta, beta_dot=beta_dot, z2=z2, xi1=xi1, xi2=xi2, omega1=omega1, omega2=omega2)
        self.first = False
        out["tau"] = tau
        return out


def simulate(
    kind,
    duration,
    dt=1e-3,
    discretization="implicit",
    eta0=PAPER_ETA0,
    nu0=(0, 0, 0),
    model=None,
    **gains,
):
    """The paper scenario's closed loop (SPEC §9): sample every dt, hold tau, one RK4 step."""
    model = model or Model()
    ctrl = Controller(kind, model, discretization=discretization, **gains)
    n = int(round(duration / dt)) + 1
    keys = (
        "eta",
        "nu",
        "eta_d",
        "tau",
        "d",
        "d_hat",
        "z1",
        "z2",
        "alpha",
        "beta",
        "beta_dot",
        "xi1",
        "xi2",
        "omega1",
        "omega2",
    )
    log = {k: np.empty((n, 3)) for k in keys}
    log["t"] = np.arange(n) * dt
    eta, nu, tau = np.array(eta0, dtype=float), np.array(nu0, dtype=float), np.zeros(3)
    for k in range(n):
        t = k * dt
        ref = paper_reference(t)
        out = ctrl.step(eta, nu, ref, dt, tau)
        tau = out["tau"]
        for key, v in out.items():
            log[key][k] = v
        log["eta"][k], log["nu"][k], log["eta_d"][k], log["d"][k] = eta, nu, ref[0], paper_disturbance(t)
        eta, nu = rk4(model, paper_disturbance, t, eta, nu, tau, dt)
    return log
