"""
shipbs C++ core: vessel model, FTDO, Levant filter, compensator, controllers, simulator.
"""
from __future__ import annotations
import collections.abc
import enum
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ActuatorSystem', 'ConstantDisturbance', 'Controller', 'ControllerOutput', 'CyberShip2Actuators', 'Disturbance', 'FilterErrorCompensator', 'FiniteTimeDisturbanceObserver', 'L1QuadraticSolver3', 'LevantDifferentiator', 'PaperDisturbance', 'PaperReference', 'Reference', 'SampledDisturbance', 'SampledReference', 'SinusoidalDisturbance', 'Status', 'ThrustAllocator', 'VesselModel', 'cybership2', 'cybership2_skjetne2004', 'integrate', 'make_controller', 'rotation', 'run_closed_loop', 'ssa', 'status_message']
class Status(enum.IntEnum):
    """
    Outcome of a real-time step: 0 ok, > 0 warning, < 0 error.
    """
    AllocationNotConverged: typing.ClassVar[Status]
    InvalidActuatorBounds: typing.ClassVar[Status]
    InvalidArgument: typing.ClassVar[Status]
    InvalidTimeStep: typing.ClassVar[Status]
    NonFiniteInput: typing.ClassVar[Status]
    NonFiniteOutput: typing.ClassVar[Status]
    Ok: typing.ClassVar[Status]
    Saturated: typing.ClassVar[Status]
    TimeStepTooLarge: typing.ClassVar[Status]
    Unattainable: typing.ClassVar[Status]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class VesselModel:
    """
    The 3-DOF surface-vessel model (1), SPEC §2.
    """
    def C(self, nu: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Coriolis-centripetal matrix C(nu), skew-symmetric.
        """
    def D(self, nu: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Damping matrix D(nu).
        """
    def __getstate__(self) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        ...
    def __init__(self, M: numpy.typing.ArrayLike, damping: typing.Any = {}) -> None:
        """
        M: (3, 3) symmetric positive definite inertia (rigid body + added mass).
        damping: dict {'d11': [c0, abs_u, u2, abs_v, abs_r], 'd22', 'd23', 'd32', 'd33'}
        (missing entries are zero) or a (5, 5) array with those rows.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def coriolis_damping_force(self, nu: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        (C(nu) + D(nu)) nu.
        """
    def dynamics(self, eta: numpy.typing.ArrayLike, nu: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike, d: numpy.typing.ArrayLike | None = None) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (1): returns (eta_dot, nu_dot) = (R(psi) nu, M^-1 (tau + d - C nu - D nu)).
        """
    @property
    def M(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Inertia matrix M.
        """
    @property
    def M_inv(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        M^-1.
        """
    @property
    def damping(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (5, 5): rows d11, d22, d23, d32, d33; columns c0, |u|, u^2, |v|, |r|.
        """
class Reference:
    """
    A desired trajectory: eta_d, eta_d', eta_d'' at time t.
    """
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (eta_d, eta_d_dot, eta_d_ddot) at time t.
        """
class PaperReference(Reference):
    """
    (49) with analytic derivatives.
    """
    def __init__(self, amplitude_x: typing.SupportsFloat | typing.SupportsIndex = 4.0, amplitude_y: typing.SupportsFloat | typing.SupportsIndex = 2.5, omega: typing.SupportsFloat | typing.SupportsIndex = 0.02) -> None:
        ...
class SampledReference(Reference):
    """
    Uniform-grid samples t0 + i dt, linearly interpolated, held beyond the ends.
    """
    def __init__(self, t0: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, eta: numpy.typing.ArrayLike, eta_dot: numpy.typing.ArrayLike, eta_ddot: numpy.typing.ArrayLike) -> None:
        ...
class Disturbance:
    """
    A lumped body-frame disturbance d(t).
    """
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        d at time t.
        """
    def sample(self, t: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        d at each time of a 1-D array: shape (N, 3).
        """
class PaperDisturbance(Disturbance):
    """
    (50) times scale (0.1: the literature form).
    """
    def __init__(self, scale: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
class ConstantDisturbance(Disturbance):
    def __init__(self, d: numpy.typing.ArrayLike) -> None:
        ...
class SinusoidalDisturbance(Disturbance):
    """
    offset + amplitude sin(omega t + phase), per axis.
    """
    def __init__(self, offset: numpy.typing.ArrayLike, amplitude: numpy.typing.ArrayLike, omega: numpy.typing.ArrayLike, phase: numpy.typing.ArrayLike = 0.0) -> None:
        ...
class SampledDisturbance(Disturbance):
    """
    Uniform-grid samples t0 + i dt, linearly interpolated, held beyond the ends.
    """
    def __init__(self, t0: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, d: numpy.typing.ArrayLike) -> None:
        ...
class FiniteTimeDisturbanceObserver:
    """
    FTDO (9)-(11), (S-1): a super-twisting observer on the momentum.
    """
    def __init__(self, model: VesselModel | None = None, kappa1: numpy.typing.ArrayLike = 20.0, kappa2: numpy.typing.ArrayLike = 6.0, discretization: str = 'implicit') -> None:
        ...
    def reset(self, nu0: numpy.typing.ArrayLike, d_hat0: numpy.typing.ArrayLike | None = None) -> None:
        """
        p(0) = M nu0, d_hat(0) = d_hat0 (default 0).
        """
    def step(self, nu: numpy.typing.ArrayLike, tau_applied: numpy.typing.ArrayLike, h: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        Advance over a period h with tau_applied held, to the new measurement nu; returns d_hat.
        """
    @property
    def d_hat(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def momentum_error(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def momentum_estimate(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class LevantDifferentiator:
    """
    Finite-time command filter (27), (S-2).
    """
    def __init__(self, l1: numpy.typing.ArrayLike = 200.0, l2: numpy.typing.ArrayLike = 4000.0, discretization: str = 'implicit') -> None:
        ...
    def reset(self, alpha0: numpy.typing.ArrayLike) -> None:
        """
        beta(0) = alpha0, w(0) = 0.
        """
    def step(self, alpha: numpy.typing.ArrayLike, h: typing.SupportsFloat | typing.SupportsIndex) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        One sample; returns (beta, beta_dot).
        """
    @property
    def beta(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def w(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class FilterErrorCompensator:
    """
    Filter-error compensation (S-3), (S-4).
    """
    def __init__(self, model: VesselModel | None = None, k1: numpy.typing.ArrayLike = 0.05, k2: numpy.typing.ArrayLike = 120.0, rho1: numpy.typing.ArrayLike = 10.0, rho2: numpy.typing.ArrayLike = 10.0, discretization: str = 'implicit') -> None:
        ...
    def reset(self) -> None:
        """
        xi(0) = 0.
        """
    def step(self, psi: typing.SupportsFloat | typing.SupportsIndex, filter_error: numpy.typing.ArrayLike, h: typing.SupportsFloat | typing.SupportsIndex) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        Advance xi over h with R = R(psi) and filter_error = beta - alpha; returns (xi1, xi2).
        """
    @property
    def xi1(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def xi2(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class L1QuadraticSolver3:
    """
    Exact minimizer of 1/2 x'Ax - c'x + sum lambda_i |x_i| (A SPD, 3 variables).
    """
    def __init__(self, A: numpy.typing.ArrayLike) -> None:
        ...
    def cost(self, x: numpy.typing.ArrayLike, c: numpy.typing.ArrayLike, lam: numpy.typing.ArrayLike) -> float:
        ...
    def optimality_residual(self, x: numpy.typing.ArrayLike, c: numpy.typing.ArrayLike, lam: numpy.typing.ArrayLike) -> float:
        ...
    def solve(self, c: numpy.typing.ArrayLike, lam: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def A(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class ControllerOutput:
    """
    tau and the internals of one sample (read-only copies).
    """
    def __repr__(self) -> str:
        ...
    @property
    def alpha(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def beta(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def beta_dot(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def d_hat(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def omega1(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def omega2(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def status(self) -> Status:
        ...
    @property
    def tau(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def tau_demand(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def xi1(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def xi2(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def z1(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def z2(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class Controller:
    """
    A trajectory-tracking controller (SPEC §7); see make_controller.
    """
    def reset(self, d_hat0: numpy.typing.ArrayLike | None = None, tau0: numpy.typing.ArrayLike | None = None) -> None:
        """
        Back to the initial conditions; the next step() initializes the states from its sample.
        """
    def step(self, eta: numpy.typing.ArrayLike, nu: numpy.typing.ArrayLike, eta_d: numpy.typing.ArrayLike, eta_d_dot: numpy.typing.ArrayLike, eta_d_ddot: numpy.typing.ArrayLike, dt: typing.SupportsFloat | typing.SupportsIndex, d_true: numpy.typing.ArrayLike | None = None) -> ControllerOutput:
        """
        One real-time sample (never raises for NaN input or dt <= 0: see .status).
        dt is the time since the previous step (ignored on the first after reset).
        """
    @property
    def kind(self) -> str:
        ...
    @property
    def last_tau(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def model(self) -> VesselModel:
        ...
    @property
    def params(self) -> dict:
        """
        The parameters as a dict of read-only arrays.
        """
class CyberShip2Actuators:
    """
    CyberShip II's propellers, rudders and tunnel thruster (SPEC §12).
    Commands u = [n1, n2, delta1, delta2, n3] (rev/s, rad); generalised forces
    f = [T1, T2, L1, L2, T3] (N) with tau = B f. Keyword arguments override the
    published / derived / chosen defaults (see .params and docs/actuators.md).
    """
    def __init__(self, **kwargs) -> None:
        ...
    def commands(self, f: typing.Any, nu: typing.Any, u_prev: typing.Any, h: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        Commands producing f, limited to what is reachable from u_prev within h.
        """
    def force_bounds(self, u: typing.Any, nu: typing.Any, h: typing.SupportsFloat | typing.SupportsIndex) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (lower, upper) of f reachable within h from commands u.
        """
    def forces(self, u: typing.Any, nu: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Generalised forces f of commands u at body velocity nu.
        """
    def tau(self, u: typing.Any, nu: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        tau delivered by commands u at body velocity nu.
        """
    @property
    def B(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (3, 5) configuration matrix: tau = B f.
        """
    @property
    def params(self) -> dict:
        ...
    @property
    def rudder_angle_effective_max(self) -> float:
        ...
class ThrustAllocator:
    """
    Weighted pseudo-inverse and exact box-constrained allocation (SPEC §12).
    Optimum: attainable tau -> min f'Wf/2 s.t. B f = tau within the box;
    otherwise min |B f - tau|_Q^2/2 + tie_break f'Wf/2 within the box.
    """
    def __init__(self, B: typing.Any, effort_weight: typing.Any = 1.0, error_weight: typing.Any = 1.0, tie_break: typing.SupportsFloat | typing.SupportsIndex = 1e-06) -> None:
        ...
    def allocate(self, tau: typing.Any, lower: typing.Any, upper: typing.Any) -> dict:
        """
        The documented optimum within lower <= f <= upper: dict f, tau (= B f), iterations, status.
        """
    def pseudo_inverse(self, tau: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        f = W^-1 B' (B W^-1 B')^-1 tau (no limits).
        """
    @property
    def B(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def null_space(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class ActuatorSystem:
    """
    The actuator loop: allocate tau within one period's reach, command the actuators,
    deliver their tau. Pass to run_closed_loop(actuators=...) to drive the plant.
    """
    def __init__(self, effort_weight: typing.Any = 1.0, error_weight: typing.Any = 1.0, **kwargs) -> None:
        ...
    def reset(self) -> None:
        """
        Commands back to zero.
        """
    def step(self, tau: typing.Any, nu: typing.Any, h: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        One period: returns dict f, tau (allocated), command, tau_delivered, iterations, status.
        """
    @property
    def actuators(self) -> CyberShip2Actuators:
        ...
    @property
    def command(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
def cybership2() -> VesselModel:
    """
    The paper's CyberShip II (m23 = 1.0115).
    """
def cybership2_skjetne2004() -> VesselModel:
    """
    CyberShip II with m23 = m xg = 1.0948 (Skjetne et al. 2004).
    """
def integrate(model: VesselModel, disturbance: Disturbance, t: typing.SupportsFloat | typing.SupportsIndex, eta: numpy.typing.ArrayLike, nu: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike, h: typing.SupportsFloat | typing.SupportsIndex, substeps: typing.SupportsInt | typing.SupportsIndex = 1, integrator: str = 'rk4') -> tuple:
    """
    Plant (1) over h with tau held, d at the stage times; returns (eta, nu).
    """
def make_controller(kind: str, model: VesselModel, *, k1: numpy.typing.ArrayLike = 0.05, k2: numpy.typing.ArrayLike = 120.0, s1: numpy.typing.ArrayLike = 1.0, s2: numpy.typing.ArrayLike = 1.0, gamma: numpy.typing.ArrayLike = 0.6, rho1: numpy.typing.ArrayLike = 10.0, rho2: numpy.typing.ArrayLike = 10.0, kappa1: numpy.typing.ArrayLike = 20.0, kappa2: numpy.typing.ArrayLike = 6.0, l1: numpy.typing.ArrayLike = 200.0, l2: numpy.typing.ArrayLike = 4000.0, observer_discretization: str = 'implicit', filter_discretization: str = 'implicit', compensator_discretization: str = 'implicit', magnitude_limit: numpy.typing.ArrayLike | None = None, rate_limit: numpy.typing.ArrayLike | None = None, use_true_disturbance: bool = False, saturation_aware: bool = False, beta_max: numpy.typing.ArrayLike | None = None, beta_rate_max: numpy.typing.ArrayLike | None = None) -> Controller:
    """
    Checked factory: kind is 'traditional', 'singular', 'nonsingular' or 'paper_literal'.
    Gains are scalars or length-3 (per axis); defaults are the paper's, s1 = s2 = 1.
    saturation_aware: the limited command filter (beta_max, beta_rate_max) and the deficit
    tau - tau_demand in the compensator (nonsingular laws; SPEC §12).
    """
def rotation(psi: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
    """
    R(psi) of (1), body -> earth.
    """
def run_closed_loop(controller: Controller, plant: VesselModel, reference: Reference, disturbance: Disturbance, eta0: numpy.typing.ArrayLike, nu0: numpy.typing.ArrayLike, *, dt: typing.SupportsFloat | typing.SupportsIndex = 0.001, substeps: typing.SupportsInt | typing.SupportsIndex = 1, integrator: str = 'rk4', duration: typing.SupportsFloat | typing.SupportsIndex = 300.0, noise_eta_std: numpy.typing.ArrayLike = 0.0, noise_nu_std: numpy.typing.ArrayLike = 0.0, seed: typing.SupportsInt | typing.SupportsIndex = 0, decimation: typing.SupportsInt | typing.SupportsIndex = 1, wrap_heading: bool = False, stop_on_error: bool = False, fields: collections.abc.Sequence[str] | None = None, divergence_bound: typing.SupportsFloat | typing.SupportsIndex = 1000000000.0, actuators: ActuatorSystem = None) -> tuple:
    """
    Run the closed loop in C++ with the GIL released. Returns (arrays, summary): arrays is a dict
    of full-length buffers (t, status and the (N, 3) logs named in `fields`, all when None; only
    the first summary['rows'] rows are written). Do not step the same controller from another
    thread meanwhile. actuators: an ActuatorSystem (its parameters) drives the plant through
    CyberShip II's actuators; tau_applied logs what the plant received.
    """
def ssa(angle: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Smallest signed angle, wrapped to [-pi, pi).
    """
def status_message(status: typing.SupportsInt | typing.SupportsIndex) -> str:
    """
    Human-readable text of a status code.
    """
__version__: str = '0.1.0'
