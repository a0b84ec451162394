"""
shipbs C++ core: vessel model, FTDO, Levant filter, compensator, controllers, simulator.
"""
from __future__ import annotations
import collections.abc
import enum
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ActuatorLimits', 'ActuatorSystem', 'AdaptiveZoneParams', 'CONTROLLERS', 'ConstantDisturbance', 'Controller', 'ControllerOutput', 'ControllerParams', 'CyberShip2Actuators', 'DERIVATIVES', 'DISCRETIZATIONS', 'DampingCoefficients', 'DampingEntry', 'Disturbance', 'DisturbanceObserverParams', 'Environment', 'ExtendedKalmanFilter', 'FILTER_KINDS', 'FeedbackReference', 'FilterCompensatorParams', 'FilterErrorCompensator', 'FiniteTimeDisturbanceObserver', 'INTEGRATORS', 'L1QuadraticSolver3', 'LOG_FIELDS', 'LevantDifferentiator', 'LevantDifferentiatorParams', 'LosGuidance', 'NOISE_GENERATORS', 'PaperDisturbance', 'PaperReference', 'PassiveObserver', 'PathFollowingReference', 'Reference', 'ReferenceModel', 'SENSING_LOG_FIELDS', 'SampledDisturbance', 'SampledReference', 'SaturationAwareParams', 'SensingConfig', 'Sensor', 'SetpointReference', 'SimulationConfig', 'SinusoidalDisturbance', 'StateEstimator', 'Status', 'SumDisturbance', 'ThrustAllocator', 'VesselModel', 'VesselParams', 'WaveDriftDisturbance', 'WaveMotion', 'WaypointTrajectory', 'coriolis_damping_jacobian', 'cybership2', 'cybership2_skjetne2004', 'estimator_defaults', 'integrate', 'make_controller', 'make_estimator', 'normal_draws', 'passive_observer_gains', 'robust_gains', 'rotation', 'run_batch', 'run_closed_loop', 'run_mission', 'ssa', 'status_message', 'wave_model_scale', 'wave_spectrum']
class Status(enum.IntEnum):
    """
    Outcome of a real-time step: 0 ok, > 0 warning, < 0 error.
    """
    AllocationNotConverged: typing.ClassVar[Status]
    EstimatorNoPose: typing.ClassVar[Status]
    EstimatorNonFinite: typing.ClassVar[Status]
    InvalidActuatorBounds: typing.ClassVar[Status]
    InvalidArgument: typing.ClassVar[Status]
    InvalidTimeStep: typing.ClassVar[Status]
    NonFiniteInput: typing.ClassVar[Status]
    NonFiniteOutput: typing.ClassVar[Status]
    Ok: typing.ClassVar[Status]
    PoseDropout: typing.ClassVar[Status]
    ReferenceLimited: typing.ClassVar[Status]
    Saturated: typing.ClassVar[Status]
    TimeStepTooLarge: typing.ClassVar[Status]
    Unattainable: typing.ClassVar[Status]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class DampingEntry:
    """
    One damping entry: c0 + abs_u|u| + u2 u^2 + abs_v|v| + abs_r|r|.
    """
    FIELDS: typing.ClassVar[tuple] = ('c0', 'abs_u', 'u2', 'abs_v', 'abs_r')
    FLAT_FIELDS: typing.ClassVar[dict] = {'c0': ('c0'), 'abs_u': ('abs_u'), 'u2': ('u2'), 'abs_v': ('abs_v'), 'abs_r': ('abs_r')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> DampingEntry:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DampingEntry:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> DampingEntry:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def abs_r(self) -> typing.Any:
        """
        coefficient of |r|
        """
    @abs_r.setter
    def abs_r(self, arg1: typing.Any) -> None:
        ...
    @property
    def abs_u(self) -> typing.Any:
        """
        coefficient of |u|
        """
    @abs_u.setter
    def abs_u(self, arg1: typing.Any) -> None:
        ...
    @property
    def abs_v(self) -> typing.Any:
        """
        coefficient of |v|
        """
    @abs_v.setter
    def abs_v(self, arg1: typing.Any) -> None:
        ...
    @property
    def c0(self) -> typing.Any:
        """
        constant (linear) damping coefficient
        """
    @c0.setter
    def c0(self, arg1: typing.Any) -> None:
        ...
    @property
    def u2(self) -> typing.Any:
        """
        coefficient of u^2
        """
    @u2.setter
    def u2(self, arg1: typing.Any) -> None:
        ...
class DampingCoefficients:
    """
    The entries of D(nu) (SPEC §2).
    """
    FIELDS: typing.ClassVar[tuple] = ('d11', 'd22', 'd23', 'd32', 'd33')
    FLAT_FIELDS: typing.ClassVar[dict] = {'d11_c0': ('d11', 'c0'), 'd11_abs_u': ('d11', 'abs_u'), 'd11_u2': ('d11', 'u2'), 'd11_abs_v': ('d11', 'abs_v'), 'd11_abs_r': ('d11', 'abs_r'), 'd22_c0': ('d22', 'c0'), 'd22_abs_u': ('d22', 'abs_u'), 'd22_u2': ('d22', 'u2'), 'd22_abs_v': ('d22', 'abs_v'), 'd22_abs_r': ('d22', 'abs_r'), 'd23_c0': ('d23', 'c0'), 'd23_abs_u': ('d23', 'abs_u'), 'd23_u2': ('d23', 'u2'), 'd23_abs_v': ('d23', 'abs_v'), 'd23_abs_r': ('d23', 'abs_r'), 'd32_c0': ('d32', 'c0'), 'd32_abs_u': ('d32', 'abs_u'), 'd32_u2': ('d32', 'u2'), 'd32_abs_v': ('d32', 'abs_v'), 'd32_abs_r': ('d32', 'abs_r'), 'd33_c0': ('d33', 'c0'), 'd33_abs_u': ('d33', 'abs_u'), 'd33_u2': ('d33', 'u2'), 'd33_abs_v': ('d33', 'abs_v'), 'd33_abs_r': ('d33', 'abs_r')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> DampingCoefficients:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DampingCoefficients:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> DampingCoefficients:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def d11(self) -> DampingEntry:
        """
        D(nu)[0, 0]
        """
    @d11.setter
    def d11(self, arg1: typing.Any) -> None:
        ...
    @property
    def d22(self) -> DampingEntry:
        """
        D(nu)[1, 1]
        """
    @d22.setter
    def d22(self, arg1: typing.Any) -> None:
        ...
    @property
    def d23(self) -> DampingEntry:
        """
        D(nu)[1, 2]
        """
    @d23.setter
    def d23(self, arg1: typing.Any) -> None:
        ...
    @property
    def d32(self) -> DampingEntry:
        """
        D(nu)[2, 1]
        """
    @d32.setter
    def d32(self, arg1: typing.Any) -> None:
        ...
    @property
    def d33(self) -> DampingEntry:
        """
        D(nu)[2, 2]
        """
    @d33.setter
    def d33(self, arg1: typing.Any) -> None:
        ...
class VesselParams:
    """
    Inertia and damping of a vessel (SPEC §2); see cybership2().params.
    """
    FIELDS: typing.ClassVar[tuple] = ('M', 'damping')
    FLAT_FIELDS: typing.ClassVar[dict] = {'M': ('M'), 'd11_c0': ('damping', 'd11', 'c0'), 'd11_abs_u': ('damping', 'd11', 'abs_u'), 'd11_u2': ('damping', 'd11', 'u2'), 'd11_abs_v': ('damping', 'd11', 'abs_v'), 'd11_abs_r': ('damping', 'd11', 'abs_r'), 'd22_c0': ('damping', 'd22', 'c0'), 'd22_abs_u': ('damping', 'd22', 'abs_u'), 'd22_u2': ('damping', 'd22', 'u2'), 'd22_abs_v': ('damping', 'd22', 'abs_v'), 'd22_abs_r': ('damping', 'd22', 'abs_r'), 'd23_c0': ('damping', 'd23', 'c0'), 'd23_abs_u': ('damping', 'd23', 'abs_u'), 'd23_u2': ('damping', 'd23', 'u2'), 'd23_abs_v': ('damping', 'd23', 'abs_v'), 'd23_abs_r': ('damping', 'd23', 'abs_r'), 'd32_c0': ('damping', 'd32', 'c0'), 'd32_abs_u': ('damping', 'd32', 'abs_u'), 'd32_u2': ('damping', 'd32', 'u2'), 'd32_abs_v': ('damping', 'd32', 'abs_v'), 'd32_abs_r': ('damping', 'd32', 'abs_r'), 'd33_c0': ('damping', 'd33', 'c0'), 'd33_abs_u': ('damping', 'd33', 'abs_u'), 'd33_u2': ('damping', 'd33', 'u2'), 'd33_abs_v': ('damping', 'd33', 'abs_v'), 'd33_abs_r': ('damping', 'd33', 'abs_r')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> VesselParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> VesselParams:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> VesselParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def M(self) -> typing.Any:
        """
        inertia matrix, symmetric positive definite (rigid body + added mass)
        """
    @M.setter
    def M(self, arg1: typing.Any) -> None:
        ...
    @property
    def damping(self) -> DampingCoefficients:
        """
        the damping entries of D(nu) (SPEC §2)
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
class VesselModel:
    """
    The 3-DOF surface-vessel model (1), SPEC §2.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def C(self, nu: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Coriolis-centripetal matrix C(nu), skew-symmetric.
        """
    def D(self, nu: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        """
        Damping matrix D(nu).
        """
    @typing.overload
    def __init__(self, params: VesselParams) -> None:
        """
        From a VesselParams (checked: M symmetric positive definite, coefficients finite).
        """
    @typing.overload
    def __init__(self, M: numpy.typing.ArrayLike, damping: typing.Any = {}) -> None:
        """
        M: (3, 3) symmetric positive definite inertia (rigid body + added mass).
        damping: dict {'d11': [c0, abs_u, u2, abs_v, abs_r], 'd22', 'd23', 'd32', 'd33'}
        (missing entries are zero) or a (5, 5) array with those rows.
        """
    def __reduce__(self) -> tuple[type, tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]]:
        ...
    def __repr__(self) -> str:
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
    @property
    def params(self) -> VesselParams:
        """
        A copy of its VesselParams.
        """
class Reference:
    """
    A desired trajectory: eta_d, eta_d', eta_d'' at time t.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (eta_d, eta_d_dot, eta_d_ddot) at time t.
        """
class PaperReference(Reference):
    """
    (49) with analytic derivatives.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, amplitude_x: typing.SupportsFloat | typing.SupportsIndex = 4.0, amplitude_y: typing.SupportsFloat | typing.SupportsIndex = 2.5, omega: typing.SupportsFloat | typing.SupportsIndex = 0.02) -> None:
        ...
class SampledReference(Reference):
    """
    Uniform-grid samples t0 + i dt, linearly interpolated, held beyond the ends.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, t0: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, eta: numpy.typing.ArrayLike, eta_dot: numpy.typing.ArrayLike, eta_ddot: numpy.typing.ArrayLike) -> None:
        ...
class Disturbance:
    """
    A lumped body-frame disturbance d(t).
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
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
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, scale: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
class ConstantDisturbance(Disturbance):
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, d: numpy.typing.ArrayLike) -> None:
        ...
class SinusoidalDisturbance(Disturbance):
    """
    offset + amplitude sin(omega t + phase), per axis.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, offset: numpy.typing.ArrayLike, amplitude: numpy.typing.ArrayLike, omega: numpy.typing.ArrayLike, phase: numpy.typing.ArrayLike = 0.0) -> None:
        ...
class SampledDisturbance(Disturbance):
    """
    Uniform-grid samples t0 + i dt, linearly interpolated, held beyond the ends.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, t0: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, d: numpy.typing.ArrayLike) -> None:
        ...
class DisturbanceObserverParams:
    """
    Gains of the finite-time disturbance observer (9)-(11).
    """
    FIELDS: typing.ClassVar[tuple] = ('kappa1', 'kappa2', 'discretization')
    FLAT_FIELDS: typing.ClassVar[dict] = {'kappa1': ('kappa1'), 'kappa2': ('kappa2'), 'discretization': ('discretization')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> DisturbanceObserverParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DisturbanceObserverParams:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> DisturbanceObserverParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def discretization(self) -> typing.Any:
        """
        'implicit' (default) or 'explicit' (SPEC §8)
        """
    @discretization.setter
    def discretization(self, arg1: typing.Any) -> None:
        ...
    @property
    def kappa1(self) -> typing.Any:
        """
        FTDO gain on sig^(1/2) of the momentum error, per axis (9)-(11)
        """
    @kappa1.setter
    def kappa1(self, arg1: typing.Any) -> None:
        ...
    @property
    def kappa2(self) -> typing.Any:
        """
        FTDO gain on sign of the momentum error, per axis (9)-(11)
        """
    @kappa2.setter
    def kappa2(self, arg1: typing.Any) -> None:
        ...
class LevantDifferentiatorParams:
    """
    Gains of the command filter (27).
    """
    FIELDS: typing.ClassVar[tuple] = ('l1', 'l2', 'discretization', 'filter_kind', 'derivative', 'l1_initial', 'l2_initial', 'schedule_time', 'lipschitz', 'omega', 'zeta')
    FLAT_FIELDS: typing.ClassVar[dict] = {'l1': ('l1'), 'l2': ('l2'), 'discretization': ('discretization'), 'filter_kind': ('filter_kind'), 'derivative': ('derivative'), 'l1_initial': ('l1_initial'), 'l2_initial': ('l2_initial'), 'schedule_time': ('schedule_time'), 'lipschitz': ('lipschitz'), 'omega': ('omega'), 'zeta': ('zeta')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> LevantDifferentiatorParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LevantDifferentiatorParams:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> LevantDifferentiatorParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def derivative(self) -> typing.Any:
        """
        Levant's beta': 'sliding' (z, the paper's) or 'integral' (w)
        """
    @derivative.setter
    def derivative(self, arg1: typing.Any) -> None:
        ...
    @property
    def discretization(self) -> typing.Any:
        """
        'implicit' (default) or 'explicit' (SPEC §8)
        """
    @discretization.setter
    def discretization(self, arg1: typing.Any) -> None:
        ...
    @property
    def filter_kind(self) -> typing.Any:
        """
        'levant' (S-2, the paper's), 'second_order', 'filtering' (S-6) or 'linear' (S-7) (docs/noise.md)
        """
    @filter_kind.setter
    def filter_kind(self, arg1: typing.Any) -> None:
        ...
    @property
    def l1(self) -> typing.Any:
        """
        command-filter gain l1, per axis (27)
        """
    @l1.setter
    def l1(self, arg1: typing.Any) -> None:
        ...
    @property
    def l1_initial(self) -> typing.Any:
        """
        Levant gain schedule: l1 at reset, per axis (docs/noise.md)
        """
    @l1_initial.setter
    def l1_initial(self, arg1: typing.Any) -> None:
        ...
    @property
    def l2(self) -> typing.Any:
        """
        command-filter gain l2, per axis (27)
        """
    @l2.setter
    def l2(self, arg1: typing.Any) -> None:
        ...
    @property
    def l2_initial(self) -> typing.Any:
        """
        Levant gain schedule: l2 at reset, per axis
        """
    @l2_initial.setter
    def l2_initial(self, arg1: typing.Any) -> None:
        ...
    @property
    def lipschitz(self) -> typing.Any:
        """
        L of 'second_order' and 'filtering' (S-6), per axis
        """
    @lipschitz.setter
    def lipschitz(self, arg1: typing.Any) -> None:
        ...
    @property
    def omega(self) -> typing.Any:
        """
        'linear' filter natural frequency [rad/s] (S-7), per axis
        """
    @omega.setter
    def omega(self, arg1: typing.Any) -> None:
        ...
    @property
    def schedule_time(self) -> typing.Any:
        """
        Levant gains go from the initial ones to l1, l2 over this [s] (0: off)
        """
    @schedule_time.setter
    def schedule_time(self, arg1: typing.Any) -> None:
        ...
    @property
    def zeta(self) -> typing.Any:
        """
        'linear' filter damping ratio (S-7)
        """
    @zeta.setter
    def zeta(self, arg1: typing.Any) -> None:
        ...
class AdaptiveZoneParams:
    """
    The nonsingular law's linear zone sized online from the measured noise (S-8).
    """
    FIELDS: typing.ClassVar[tuple] = ('adaptive_zone_gain', 'adaptive_zone_max_sigma', 'noise_time_constant', 'adaptive_zone_filter_gain')
    FLAT_FIELDS: typing.ClassVar[dict] = {'adaptive_zone_gain': ('adaptive_zone_gain'), 'adaptive_zone_max_sigma': ('adaptive_zone_max_sigma'), 'noise_time_constant': ('noise_time_constant'), 'adaptive_zone_filter_gain': ('adaptive_zone_filter_gain')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> AdaptiveZoneParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> AdaptiveZoneParams:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> AdaptiveZoneParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def adaptive_zone_filter_gain(self) -> typing.Any:
        """
        linear zone of the Levant filter: this * the noise std of alpha (S-9); 0: off
        """
    @adaptive_zone_filter_gain.setter
    def adaptive_zone_filter_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def adaptive_zone_gain(self) -> typing.Any:
        """
        linear_zone1 widened to this * the measured noise (S-8); 0: off
        """
    @adaptive_zone_gain.setter
    def adaptive_zone_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def adaptive_zone_max_sigma(self) -> typing.Any:
        """
        the declared noise std: the zone never opens wider than gain * this
        """
    @adaptive_zone_max_sigma.setter
    def adaptive_zone_max_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def noise_time_constant(self) -> typing.Any:
        """
        time constant of the noise estimate [s] (S-8)
        """
    @noise_time_constant.setter
    def noise_time_constant(self, arg1: typing.Any) -> None:
        ...
class ActuatorLimits:
    """
    Actuator magnitude and rate limits (inf: none).
    """
    FIELDS: typing.ClassVar[tuple] = ('magnitude', 'rate')
    FLAT_FIELDS: typing.ClassVar[dict] = {'magnitude': ('magnitude'), 'rate': ('rate')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> ActuatorLimits:
        ...
    def __deepcopy__(self, memo: typing.Any) -> ActuatorLimits:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> ActuatorLimits:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def magnitude(self) -> typing.Any:
        """
        |tau_i| limit [N, N, N m] (inf: none)
        """
    @magnitude.setter
    def magnitude(self, arg1: typing.Any) -> None:
        ...
    @property
    def rate(self) -> typing.Any:
        """
        |dtau_i/dt| limit [N/s, N/s, N m/s] (inf: none)
        """
    @rate.setter
    def rate(self, arg1: typing.Any) -> None:
        ...
class SaturationAwareParams:
    """
    Saturation-aware command filter and compensator (S-4') (SPEC §12).
    """
    FIELDS: typing.ClassVar[tuple] = ('enabled', 'beta_max', 'beta_rate_max')
    FLAT_FIELDS: typing.ClassVar[dict] = {'enabled': ('enabled'), 'beta_max': ('beta_max'), 'beta_rate_max': ('beta_rate_max')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> SaturationAwareParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> SaturationAwareParams:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> SaturationAwareParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def beta_max(self) -> typing.Any:
        """
        |beta_i| limit of the command filter [m/s, m/s, rad/s] (inf: none)
        """
    @beta_max.setter
    def beta_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def beta_rate_max(self) -> typing.Any:
        """
        |beta_i'| limit of the command filter [m/s2, m/s2, rad/s2] (inf: none)
        """
    @beta_rate_max.setter
    def beta_rate_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def enabled(self) -> typing.Any:
        """
        saturation-aware filter and compensator (S-4') of the nonsingular laws (SPEC §12)
        """
    @enabled.setter
    def enabled(self, arg1: typing.Any) -> None:
        ...
class FilterCompensatorParams:
    """
    Gains of the filter-error compensator (S-3), (S-4).
    """
    FIELDS: typing.ClassVar[tuple] = ('k1', 'k2', 'rho1', 'rho2', 'discretization')
    FLAT_FIELDS: typing.ClassVar[dict] = {'k1': ('k1'), 'k2': ('k2'), 'rho1': ('rho1'), 'rho2': ('rho2'), 'discretization': ('discretization')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> FilterCompensatorParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> FilterCompensatorParams:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> FilterCompensatorParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def discretization(self) -> typing.Any:
        """
        'implicit' (default) or 'explicit' (SPEC §8)
        """
    @discretization.setter
    def discretization(self, arg1: typing.Any) -> None:
        ...
    @property
    def k1(self) -> typing.Any:
        """
        compensator gain k1, per axis (S-3)
        """
    @k1.setter
    def k1(self, arg1: typing.Any) -> None:
        ...
    @property
    def k2(self) -> typing.Any:
        """
        compensator gain k2, per axis (S-4)
        """
    @k2.setter
    def k2(self, arg1: typing.Any) -> None:
        ...
    @property
    def rho1(self) -> typing.Any:
        """
        compensator sign gain rho1, per axis (S-3)
        """
    @rho1.setter
    def rho1(self, arg1: typing.Any) -> None:
        ...
    @property
    def rho2(self) -> typing.Any:
        """
        compensator sign gain rho2, per axis (S-4)
        """
    @rho2.setter
    def rho2(self, arg1: typing.Any) -> None:
        ...
class ControllerParams:
    """
    Every parameter of a controller (SPEC §7); defaults are the paper's, s1 = s2 = 1.
    """
    FIELDS: typing.ClassVar[tuple] = ('k1', 'k2', 's1', 's2', 'gamma', 'rho1', 'rho2', 'observer', 'filter', 'compensator_discretization', 'limits', 'saturation', 'use_true_disturbance', 'linear_zone1', 'linear_zone2', 'adaptive_zone', 'max_period')
    FLAT_FIELDS: typing.ClassVar[dict] = {'k1': ('k1'), 'k2': ('k2'), 's1': ('s1'), 's2': ('s2'), 'gamma': ('gamma'), 'rho1': ('rho1'), 'rho2': ('rho2'), 'compensator_discretization': ('compensator_discretization'), 'use_true_disturbance': ('use_true_disturbance'), 'linear_zone1': ('linear_zone1'), 'linear_zone2': ('linear_zone2'), 'max_period': ('max_period'), 'kappa1': ('observer', 'kappa1'), 'kappa2': ('observer', 'kappa2'), 'observer_discretization': ('observer', 'discretization'), 'l1': ('filter', 'l1'), 'l2': ('filter', 'l2'), 'filter_discretization': ('filter', 'discretization'), 'filter_kind': ('filter', 'filter_kind'), 'derivative': ('filter', 'derivative'), 'l1_initial': ('filter', 'l1_initial'), 'l2_initial': ('filter', 'l2_initial'), 'schedule_time': ('filter', 'schedule_time'), 'lipschitz': ('filter', 'lipschitz'), 'omega': ('filter', 'omega'), 'zeta': ('filter', 'zeta'), 'magnitude': ('limits', 'magnitude'), 'rate': ('limits', 'rate'), 'enabled': ('saturation', 'enabled'), 'beta_max': ('saturation', 'beta_max'), 'beta_rate_max': ('saturation', 'beta_rate_max'), 'adaptive_zone_gain': ('adaptive_zone', 'adaptive_zone_gain'), 'adaptive_zone_max_sigma': ('adaptive_zone', 'adaptive_zone_max_sigma'), 'noise_time_constant': ('adaptive_zone', 'noise_time_constant'), 'adaptive_zone_filter_gain': ('adaptive_zone', 'adaptive_zone_filter_gain')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> ControllerParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> ControllerParams:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> ControllerParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def adaptive_zone(self) -> AdaptiveZoneParams:
        """
        linear_zone1 sized online from the measured noise (S-8)
        """
    @adaptive_zone.setter
    def adaptive_zone(self, arg1: typing.Any) -> None:
        ...
    @property
    def compensator_discretization(self) -> typing.Any:
        """
        'implicit' (default) or 'explicit' for the compensator (SPEC §8)
        """
    @compensator_discretization.setter
    def compensator_discretization(self, arg1: typing.Any) -> None:
        ...
    @property
    def filter(self) -> LevantDifferentiatorParams:
        """
        the Levant command filter (27)
        """
    @filter.setter
    def filter(self, arg1: typing.Any) -> None:
        ...
    @property
    def gamma(self) -> typing.Any:
        """
        finite-time exponent, 0 < gamma < 1 (26), (38)
        """
    @gamma.setter
    def gamma(self, arg1: typing.Any) -> None:
        ...
    @property
    def k1(self) -> typing.Any:
        """
        position-error gain k1, per axis (26), (S-3)
        """
    @k1.setter
    def k1(self, arg1: typing.Any) -> None:
        ...
    @property
    def k2(self) -> typing.Any:
        """
        velocity-error gain k2, per axis (38), (S-4)
        """
    @k2.setter
    def k2(self, arg1: typing.Any) -> None:
        ...
    @property
    def limits(self) -> ActuatorLimits:
        """
        actuator magnitude and rate limits
        """
    @limits.setter
    def limits(self, arg1: typing.Any) -> None:
        ...
    @property
    def linear_zone1(self) -> typing.Any:
        """
        linear zone of sig^gamma(omega1) in alpha, per axis (SPEC §11); 0: the paper's
        """
    @linear_zone1.setter
    def linear_zone1(self, arg1: typing.Any) -> None:
        ...
    @property
    def linear_zone2(self) -> typing.Any:
        """
        linear zone of sig^gamma(omega2) in tau, per axis (SPEC §11); 0: the paper's
        """
    @linear_zone2.setter
    def linear_zone2(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_period(self) -> typing.Any:
        """
        largest accepted sample period h [s]; longer: TimeStepTooLarge
        """
    @max_period.setter
    def max_period(self, arg1: typing.Any) -> None:
        ...
    @property
    def observer(self) -> DisturbanceObserverParams:
        """
        the finite-time disturbance observer (9)-(11)
        """
    @observer.setter
    def observer(self, arg1: typing.Any) -> None:
        ...
    @property
    def rho1(self) -> typing.Any:
        """
        compensator sign gain rho1, per axis (S-3)
        """
    @rho1.setter
    def rho1(self, arg1: typing.Any) -> None:
        ...
    @property
    def rho2(self) -> typing.Any:
        """
        compensator sign gain rho2, per axis (S-4)
        """
    @rho2.setter
    def rho2(self, arg1: typing.Any) -> None:
        ...
    @property
    def s1(self) -> typing.Any:
        """
        nonsingular term gain s1 on sig^gamma(omega1), per axis (26)
        """
    @s1.setter
    def s1(self, arg1: typing.Any) -> None:
        ...
    @property
    def s2(self) -> typing.Any:
        """
        nonsingular term gain s2 on sig^gamma(omega2), per axis (38)
        """
    @s2.setter
    def s2(self, arg1: typing.Any) -> None:
        ...
    @property
    def saturation(self) -> SaturationAwareParams:
        """
        saturation-aware command filter and compensator (SPEC §12)
        """
    @saturation.setter
    def saturation(self, arg1: typing.Any) -> None:
        ...
    @property
    def use_true_disturbance(self) -> typing.Any:
        """
        diagnostic: feed forward the true d instead of d_hat
        """
    @use_true_disturbance.setter
    def use_true_disturbance(self, arg1: typing.Any) -> None:
        ...
class SimulationConfig:
    """
    How a closed loop is simulated (SPEC §8).
    """
    FIELDS: typing.ClassVar[tuple] = ('dt', 'substeps', 'integrator', 'duration', 'noise_eta_std', 'noise_nu_std', 'seed', 'noise_generator', 'decimation', 'wrap_measured_heading', 'stop_on_error', 'divergence_bound', 'drive_through_actuators')
    FLAT_FIELDS: typing.ClassVar[dict] = {'dt': ('dt'), 'substeps': ('substeps'), 'integrator': ('integrator'), 'duration': ('duration'), 'noise_eta_std': ('noise_eta_std'), 'noise_nu_std': ('noise_nu_std'), 'seed': ('seed'), 'noise_generator': ('noise_generator'), 'decimation': ('decimation'), 'wrap_measured_heading': ('wrap_measured_heading'), 'stop_on_error': ('stop_on_error'), 'divergence_bound': ('divergence_bound'), 'drive_through_actuators': ('drive_through_actuators')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> SimulationConfig:
        ...
    def __deepcopy__(self, memo: typing.Any) -> SimulationConfig:
        ...
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __init__(self, **kwargs) -> None:
        """
        The C++ defaults, changed by keyword (field names or flat names, see FLAT_FIELDS).
        """
    def __reduce__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> None:
        """
        ValueError naming the field and value if the C++ check() rejects these values.
        """
    def replace(self, **kwargs) -> SimulationConfig:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def decimation(self) -> typing.Any:
        """
        log every decimation-th sample
        """
    @decimation.setter
    def decimation(self, arg1: typing.Any) -> None:
        ...
    @property
    def divergence_bound(self) -> typing.Any:
        """
        stop as diverged once any |eta_i| or |nu_i| exceeds this
        """
    @divergence_bound.setter
    def divergence_bound(self, arg1: typing.Any) -> None:
        ...
    @property
    def drive_through_actuators(self) -> typing.Any:
        """
        the plant receives what CyberShip II's actuators deliver (default actuator parameters; SPEC §12)
        """
    @drive_through_actuators.setter
    def drive_through_actuators(self, arg1: typing.Any) -> None:
        ...
    @property
    def dt(self) -> typing.Any:
        """
        controller sample period h [s]
        """
    @dt.setter
    def dt(self, arg1: typing.Any) -> None:
        ...
    @property
    def duration(self) -> typing.Any:
        """
        simulated time [s]; samples at t = k dt, k = 0 .. round(duration / dt)
        """
    @duration.setter
    def duration(self, arg1: typing.Any) -> None:
        ...
    @property
    def integrator(self) -> typing.Any:
        """
        'rk4' (default) or 'euler'
        """
    @integrator.setter
    def integrator(self, arg1: typing.Any) -> None:
        ...
    @property
    def noise_eta_std(self) -> typing.Any:
        """
        measurement noise std on [x, y, psi]
        """
    @noise_eta_std.setter
    def noise_eta_std(self, arg1: typing.Any) -> None:
        ...
    @property
    def noise_generator(self) -> typing.Any:
        """
        'standard' (default, std::normal_distribution) or 'ziggurat'
        """
    @noise_generator.setter
    def noise_generator(self, arg1: typing.Any) -> None:
        ...
    @property
    def noise_nu_std(self) -> typing.Any:
        """
        measurement noise std on [u, v, r]
        """
    @noise_nu_std.setter
    def noise_nu_std(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        seed of the measurement noise
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def stop_on_error(self) -> typing.Any:
        """
        stop at the first error status
        """
    @stop_on_error.setter
    def stop_on_error(self, arg1: typing.Any) -> None:
        ...
    @property
    def substeps(self) -> typing.Any:
        """
        plant integration steps per sample
        """
    @substeps.setter
    def substeps(self, arg1: typing.Any) -> None:
        ...
    @property
    def wrap_measured_heading(self) -> typing.Any:
        """
        feed the controller ssa(psi), as a compass does
        """
    @wrap_measured_heading.setter
    def wrap_measured_heading(self, arg1: typing.Any) -> None:
        ...
class FiniteTimeDisturbanceObserver:
    """
    FTDO (9)-(11), (S-1): a super-twisting observer on the momentum.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, model: VesselModel | None = None, params: typing.Any = None, **kwargs) -> None:
        """
        params: DisturbanceObserverParams (default: the paper's), changed by keyword (kappa1=...).
        """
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
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, params: typing.Any = None, **kwargs) -> None:
        """
        params: LevantDifferentiatorParams (default: the paper's), changed by keyword (l1=...).
        """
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
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, model: VesselModel | None = None, params: typing.Any = None, **kwargs) -> None:
        """
        params: FilterCompensatorParams (default: the paper's), changed by keyword (k1=...).
        """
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
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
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
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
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
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def report_delivered(self, tau: typing.Any) -> Status:
        """
        Actuator feedback: the tau the actuators delivered after the last step(); the FTDO and the saturation-aware deficit use it in place of the command. Non-finite: NonFiniteInput, nothing changed.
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
        """
        The law's name (one of CONTROLLERS).
        """
    @property
    def last_delivered(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        the delivered tau the next step() uses (report_delivered), else the last command
        """
    @property
    def last_tau(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def model(self) -> VesselModel:
        ...
    @property
    def params(self) -> ControllerParams:
        """
        A copy of the ControllerParams it was built with.
        """
class ReferenceModel:
    """
    Fossen's third-order reference model (SPEC §13), exact for the period h.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, h: typing.SupportsFloat | typing.SupportsIndex, omega: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., zeta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., max_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., max_acceleration: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., shortest_turn: bool = True) -> None:
        ...
    def reset(self, eta0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        """
        eta_d = eta0 at rest.
        """
    def step(self, r: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> int:
        """
        One period with r held; returns the status code (0 ok, 20 limited, -1 non-finite).
        """
    @property
    def output(self) -> tuple:
        """
        (eta_d, eta_d_dot, eta_d_ddot).
        """
    @property
    def period(self) -> float:
        ...
class WaypointTrajectory(Reference):
    """
    A route as a smooth time-parametrised reference (SPEC §13).
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, waypoints: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], turn_distance: typing.SupportsFloat | typing.SupportsIndex = 0.5, ramp_time: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> None:
        """
        waypoints: (N, 3) rows [x, y, speed of the leg that starts there].
        """
    @property
    def duration(self) -> float:
        ...
class LosGuidance:
    """
    LOS / ILOS / ALOS guidance along a route (SPEC §13).
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, waypoints: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], method: str = 'alos', lookahead: typing.SupportsFloat | typing.SupportsIndex = 1.0, kappa: typing.SupportsFloat | typing.SupportsIndex = 1.0, gamma: typing.SupportsFloat | typing.SupportsIndex = 0.002, acceptance_radius: typing.SupportsFloat | typing.SupportsIndex = 0.5, along_track_switching: bool = True) -> None:
        ...
    def reset(self) -> None:
        ...
    def step(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex, h: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        One sample at the measured position; a dict of the command.
        """
    @property
    def integral_state(self) -> float:
        ...
class FeedbackReference:
    """
    A reference that needs the measured pose each sample.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
class PathFollowingReference(FeedbackReference):
    """
    LOS guidance through the reference model: a heading-and-speed reference.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, guidance: LosGuidance, h: typing.SupportsFloat | typing.SupportsIndex, omega: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., zeta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., max_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., max_acceleration: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> None:
        """
        Axis 0 of the model filters the speed, axis 2 the heading (axis 1 unused).
        """
    def reset(self, eta0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    def update(self, t: typing.SupportsFloat | typing.SupportsIndex, eta_measured: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> tuple:
        ...
    @property
    def command(self) -> dict:
        ...
class SetpointReference(FeedbackReference):
    """
    Set-points from given times on, through the reference model.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, times: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], setpoints: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], h: typing.SupportsFloat | typing.SupportsIndex, omega: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., zeta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., max_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., max_acceleration: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> None:
        ...
class WaveMotion:
    """
    First-order wave motion on the measured pose (SPEC §13).
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, h: typing.SupportsFloat | typing.SupportsIndex, spectrum: str = 'pierson_moskowitz', significant_height: typing.SupportsFloat | typing.SupportsIndex = 0.0, peak_frequency: typing.SupportsFloat | typing.SupportsIndex = 0.8, scale: typing.SupportsFloat | typing.SupportsIndex = 70.0, lambda_: typing.SupportsFloat | typing.SupportsIndex = 0.0, jonswap_gamma: typing.SupportsFloat | typing.SupportsIndex = 3.3, rao: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., seed: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        ...
    def reset(self) -> None:
        ...
    def sample(self, n: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        The next n samples, shape (n, 3).
        """
class WaveDriftDisturbance(Disturbance):
    """
    Slowly varying wave-drift loads (SPEC §13), seeded.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, mean: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., std: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., time_constant: typing.SupportsFloat | typing.SupportsIndex = 60.0, duration: typing.SupportsFloat | typing.SupportsIndex = 600.0, grid_dt: typing.SupportsFloat | typing.SupportsIndex = 0.5, seed: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        ...
class SumDisturbance(Disturbance):
    """
    a + b (both kept alive).
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, a: Disturbance, b: Disturbance) -> None:
        ...
class Environment:
    """
    The sea of a simulation (SPEC §13): current in the plant, wave motion on the
    measured pose, velocity measured through the water or over ground.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, *, current_speed: typing.SupportsFloat | typing.SupportsIndex = 0.0, current_direction: typing.SupportsFloat | typing.SupportsIndex = 0.0, current_speed_amplitude: typing.SupportsFloat | typing.SupportsIndex = 0.0, current_direction_amplitude: typing.SupportsFloat | typing.SupportsIndex = 0.0, current_period: typing.SupportsFloat | typing.SupportsIndex = 600.0, velocity_through_water: bool = False, wave_spectrum: str = 'pierson_moskowitz', significant_height: typing.SupportsFloat | typing.SupportsIndex = 0.0, peak_frequency: typing.SupportsFloat | typing.SupportsIndex = 0.8, scale: typing.SupportsFloat | typing.SupportsIndex = 70.0, lambda_: typing.SupportsFloat | typing.SupportsIndex = 0.0, jonswap_gamma: typing.SupportsFloat | typing.SupportsIndex = 3.3, rao: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., wave_seed: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        Defaults: calm water. Current direction beta_c [rad] is where it flows to; wave parameters
        are full scale, Froude-scaled by `scale`.
        """
    @property
    def current_speed(self) -> float:
        ...
    @property
    def significant_height(self) -> float:
        ...
    @property
    def velocity_through_water(self) -> bool:
        ...
class SensingConfig:
    """
    Sensor + state estimator of a closed-loop run (built by shipbs.sensing).
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, *, dt: typing.SupportsFloat | typing.SupportsIndex, pose_rate: typing.SupportsFloat | typing.SupportsIndex, pose_noise_std: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], pose_bias: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], pose_delay: typing.SupportsInt | typing.SupportsIndex, pose_dropout: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], pose_dropout_rate: typing.SupportsFloat | typing.SupportsIndex, velocity_enabled: bool, velocity_rate: typing.SupportsFloat | typing.SupportsIndex, velocity_noise_std: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], velocity_bias: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], velocity_delay: typing.SupportsInt | typing.SupportsIndex, velocity_dropout: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], velocity_dropout_rate: typing.SupportsFloat | typing.SupportsIndex, wrap_heading: bool, seed: typing.SupportsInt | typing.SupportsIndex, estimator: str, q_eta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], q_nu: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], q_b: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], r_eta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], r_nu: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], p0_eta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], p0_nu: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], p0_b: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], bandwidth: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], bias_time_constant: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], model: VesselModel) -> None:
        """
        Checked against dt (sensor rates must divide 1/dt) and the estimator's model.
        """
    @property
    def estimator(self) -> str:
        ...
    @property
    def pose_period(self) -> float:
        ...
class Sensor:
    """
    Pose (and velocity) sensor: rate, noise, bias, delay, dropouts (seeded).
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, config: SensingConfig, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def reset(self) -> None:
        """
        Forget the history and reseed.
        """
    def sample(self, k: typing.SupportsInt | typing.SupportsIndex, eta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], nu: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> tuple[typing.Any, typing.Any, int]:
        """
        Samples at control step k of the true state: (eta or None, nu or None, status).
        """
    @property
    def pose_period(self) -> int:
        ...
    @property
    def velocity_period(self) -> int:
        ...
class StateEstimator:
    """
    EKF or passive observer (see make_estimator).
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def reset(self) -> None:
        """
        The next step initializes from its pose.
        """
    def step(self, eta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] | None, nu: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] | None, tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], h: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        Predict over h with tau held, correct with the samples given (None: no sample).
        Returns {eta_hat, nu_hat, d_hat, corrected, status}.
        """
    @property
    def kind(self) -> str:
        ...
class ExtendedKalmanFilter(StateEstimator):
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    @property
    def covariance(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def state(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class PassiveObserver(StateEstimator):
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    @property
    def gains(self) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        ...
class CyberShip2Actuators:
    """
    CyberShip II's propellers, rudders and tunnel thruster (SPEC §12).
    Commands u = [n1, n2, delta1, delta2, n3] (rev/s, rad); generalised forces
    f = [T1, T2, L1, L2, T3] (N) with tau = B f. Keyword arguments override the
    published / derived / chosen defaults (see .params and docs/actuators.md).
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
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
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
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
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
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
def _struct_from_fields(arg0: typing.Any, arg1: dict) -> typing.Any:
    """
    Unpickling helper: type(**fields).
    """
def coriolis_damping_jacobian(model: VesselModel, nu: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> numpy.typing.NDArray[numpy.float64]:
    """
    d/dnu of (C(nu) + D(nu)) nu, analytic.
    """
def cybership2() -> VesselModel:
    """
    The paper's CyberShip II (m23 = 1.0115).
    """
def cybership2_skjetne2004() -> VesselModel:
    """
    CyberShip II with m23 = m xg = 1.0948 (Skjetne et al. 2004).
    """
def estimator_defaults() -> dict:
    """
    The C++ defaults of each estimator's parameters: {kind: {name: array}}.
    """
def integrate(model: VesselModel, disturbance: Disturbance, t: typing.SupportsFloat | typing.SupportsIndex, eta: numpy.typing.ArrayLike, nu: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike, h: typing.SupportsFloat | typing.SupportsIndex, substeps: typing.SupportsInt | typing.SupportsIndex = 1, integrator: str = 'rk4') -> tuple:
    """
    Plant (1) over h with tau held, d at the stage times; returns (eta, nu).
    """
def make_controller(kind: str, model: VesselModel, params: typing.Any = None, **kwargs) -> Controller:
    """
    Checked factory: kind is one of CONTROLLERS; params a ControllerParams (default: the paper's,
    s1 = s2 = 1), changed by keyword (field or flat names: k1=0.1, kappa1=30, limits_rate=50, ...).
    ValueError names a rejected field and its value.
    """
def make_estimator(config: SensingConfig, model: VesselModel) -> StateEstimator:
    """
    The estimator of a SensingConfig on the given model.
    """
def normal_draws(n: typing.SupportsInt | typing.SupportsIndex, seed: typing.SupportsInt | typing.SupportsIndex = 0, generator: str = 'ziggurat') -> numpy.typing.NDArray[numpy.float64]:
    """
    n N(0, 1) draws of the simulator's noise generator 'standard' or 'ziggurat', from `seed`.
    """
def passive_observer_gains(model: VesselModel, bandwidth: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
    """
    (k2, k3, k4) of the triple-pole tuning rule.
    """
def robust_gains(*, sigma_position: typing.SupportsFloat | typing.SupportsIndex = 0.001, sigma_heading: typing.SupportsFloat | typing.SupportsIndex = 0.001, sigma_velocity: typing.SupportsFloat | typing.SupportsIndex = 0.001, sigma_yaw_rate: typing.SupportsFloat | typing.SupportsIndex = 0.001, h: typing.SupportsFloat | typing.SupportsIndex = 0.001, alpha_ddot_bound: typing.SupportsFloat | typing.SupportsIndex = 4.0, disturbance_rate_bound: typing.SupportsFloat | typing.SupportsIndex = 5.454545454545454) -> ControllerParams:
    """
    The 'robust' ControllerParams of the nonsingular law (C++ robust_gains, docs/noise.md).
    Raises ValueError naming a bad input.
    """
def rotation(psi: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
    """
    R(psi) of (1), body -> earth.
    """
def run_batch(runs: list, *, after: typing.SupportsFloat | typing.SupportsIndex = 20.0, thresholds: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [0.01, 0.001], threads: typing.SupportsInt | typing.SupportsIndex = 0) -> list:
    """
    Many closed loops on `threads` C++ worker threads (0: one per core) with the GIL released.
    runs: (controller, plant, reference, disturbance, eta0, nu0, config, fields) tuples; config
    a SimulationConfig, fields None (scores only) or the logged (N, 3)
    fields (t and status always). Returns per run (arrays or None, summary, scores), scores
    computed on the logged rows with shipbs.metrics' definitions. A controller may appear in one run only.
    """
def run_closed_loop(controller: Controller, plant: VesselModel, reference: Reference, disturbance: Disturbance, eta0: numpy.typing.ArrayLike, nu0: numpy.typing.ArrayLike, config: typing.Any = None, *, fields: collections.abc.Sequence[str] | None = None, sensing: SensingConfig | None = None, **kwargs) -> tuple:
    """
    Run the closed loop in C++ with the GIL released. config: a SimulationConfig (default: its
    C++ defaults), changed by keyword (dt=..., duration=...). Returns (arrays, summary): arrays is a
    dict of full-length buffers (t, status and the (N, 3) logs of LOG_FIELDS named in `fields`, all
    when None; only the first summary['rows'] rows are written). Ctrl-C stops it (KeyboardInterrupt);
    a second user of the same controller meanwhile is refused (RuntimeError). sensing: a
    SensingConfig (sensor and state estimator, docs/sensing.md); its logs (SENSING_LOG_FIELDS) are
    kept by default only with it.
    """
def run_mission(controller: Controller, plant: VesselModel, disturbance: Disturbance, reference: Reference, feedback: FeedbackReference, eta0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], nu0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], *, dt: typing.SupportsFloat | typing.SupportsIndex = 0.05, duration: typing.SupportsFloat | typing.SupportsIndex = 100.0, substeps: typing.SupportsInt | typing.SupportsIndex = 1, noise_eta_std: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., noise_nu_std: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., seed: typing.SupportsInt | typing.SupportsIndex = 0, environment: Environment | None = None) -> dict:
    """
    A whole mission in C++ with the GIL released: the closed loop with a reference (or a feedback
    reference: guidance), a current in the plant and wave motion on the measurement. Returns a dict of
    (N, 3) logs (eta, nu true; eta_measured, eta_d, eta_d_dot, tau, tau_demand, d_hat), t, status,
    guidance (N, 5: cross-track, leg, heading command, integral state, finished; NaN without guidance).
    """
def ssa(angle: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Smallest signed angle, wrapped to [-pi, pi).
    """
def status_message(status: typing.SupportsInt | typing.SupportsIndex) -> str:
    """
    Human-readable text of a status code.
    """
def wave_model_scale(spectrum: str, significant_height: typing.SupportsFloat | typing.SupportsIndex, peak_frequency: typing.SupportsFloat | typing.SupportsIndex, scale: typing.SupportsFloat | typing.SupportsIndex = 70.0, lambda_: typing.SupportsFloat | typing.SupportsIndex = 0.0, jonswap_gamma: typing.SupportsFloat | typing.SupportsIndex = 3.3) -> dict:
    """
    Model-scale H_s, w0, lambda and sigma.
    """
def wave_spectrum(omega: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], spectrum: str, significant_height: typing.SupportsFloat | typing.SupportsIndex, peak_frequency: typing.SupportsFloat | typing.SupportsIndex, jonswap_gamma: typing.SupportsFloat | typing.SupportsIndex = 3.3) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    S(omega) [m^2 s] of the spectrum (full scale, no Froude scaling).
    """
CONTROLLERS: tuple = ('traditional', 'singular', 'nonsingular', 'paper_literal')
DERIVATIVES: tuple = ('sliding', 'integral')
DISCRETIZATIONS: tuple = ('implicit', 'explicit')
FILTER_KINDS: tuple = ('levant', 'second_order', 'filtering', 'linear')
INTEGRATORS: tuple = ('rk4', 'euler')
LOG_FIELDS: tuple = (('eta', 'm, m, rad', 'plant pose [x, y, psi] at t (true, before noise)'), ('nu', 'm/s, m/s, rad/s', 'plant body velocity [u, v, r] at t'), ('eta_d', 'm, m, rad', 'reference pose eta_d(t)'), ('tau', 'N, N, N m', 'command applied from t to t + dt (after limits)'), ('tau_demand', 'N, N, N m', "the law's command before limits (may be non-finite)"), ('d', 'N, N, N m', 'true disturbance d(t)'), ('d_hat', 'N, N, N m', 'FTDO estimate of d'), ('z1', 'm, m, rad', 'position tracking error eta - eta_d (heading wrapped)'), ('z2', 'm/s, m/s, rad/s', 'velocity error nu - beta'), ('alpha', 'm/s, m/s, rad/s', 'virtual control alpha'), ('beta', 'm/s, m/s, rad/s', 'command-filter output beta (= alpha without a filter)'), ('beta_dot', 'm/s2, m/s2, rad/s2', "command-filter derivative beta'"), ('xi1', 'm, m, rad', 'filter-error compensator state xi1'), ('xi2', 'm/s, m/s, rad/s', 'filter-error compensator state xi2'), ('omega1', 'm, m, rad', 'compensated error z1 - xi1'), ('omega2', 'm/s, m/s, rad/s', 'compensated error z2 - xi2'), ('tau_applied', 'N, N, N m', 'what the plant received: tau, or what the actuators delivered (SPEC §12)'))
NOISE_GENERATORS: tuple = ('standard', 'ziggurat')
SENSING_LOG_FIELDS: tuple = (('eta_hat', 'm, m, rad', 'pose the controller used: the estimate, or the measurement'), ('nu_hat', 'm/s, m/s, rad/s', 'velocity the controller used: the estimate, or the measurement'), ('d_est', 'N, N, N m', "the state estimator's own disturbance estimate (0 without one)"))
__version__: str = '0.1.0'
