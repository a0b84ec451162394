"""
shipbs C++ core: vessel model, FTDO, Levant filter, compensator, controllers, simulator.
"""
from __future__ import annotations
import collections.abc
import enum
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ACTUATOR_LOG_FIELDS', 'ALLOCATORS', 'ALLOCATOR_CLASSES', 'ActuatorLimits', 'ActuatorSystem', 'ActuatorSystemParams', 'AdaptiveZoneParams', 'CONTROLLERS', 'ConstantDisturbance', 'Controller', 'ControllerOutput', 'ControllerParams', 'CyberShip2ActuatorParams', 'CyberShip2Actuators', 'DERIVATIVES', 'DERIVED_SEED', 'DISCRETIZATIONS', 'DampingCoefficients', 'DampingEntry', 'Disturbance', 'DisturbanceObserverParams', 'DropoutParams', 'ESTIMATORS', 'ESTIMATOR_FIELDS', 'Environment', 'EstimatorConfig', 'ExtendedKalmanFilter', 'ExtendedKalmanFilterParams', 'FILTER_KINDS', 'FeedbackReference', 'FilterCompensatorParams', 'FilterErrorCompensator', 'FiniteTimeDisturbanceObserver', 'INTEGRATORS', 'L1QuadraticSolver3', 'LOG_FIELDS', 'LOS_METHODS', 'LevantDifferentiator', 'LevantDifferentiatorParams', 'LosGuidance', 'LosGuidanceParams', 'NOISE_GENERATORS', 'OUTPUT_FIELDS', 'OceanCurrent', 'OceanCurrentParams', 'PATH_POSITIONS', 'PaperDisturbance', 'PaperReference', 'PassiveObserver', 'PassiveObserverParams', 'PathFollowingReference', 'PseudoInverseAllocator', 'RANDOM_STREAMS', 'Reference', 'ReferenceModel', 'ReferenceModelParams', 'SENSING_LOG_FIELDS', 'SENSOR_CHANNELS', 'SampledDisturbance', 'SampledReference', 'SaturationAwareParams', 'SensingConfig', 'Sensor', 'SensorChannelParams', 'SensorParams', 'SetpointReference', 'SimulatedPlant', 'SimulationConfig', 'SinusoidalDisturbance', 'StateEstimator', 'Status', 'SumDisturbance', 'ThrustAllocator', 'VesselModel', 'VesselParams', 'WAVE_SPECTRA', 'WaveDriftDisturbance', 'WaveDriftParams', 'WaveMotion', 'WaveMotionParams', 'WaypointTrajectory', 'WaypointTrajectoryParams', 'check_sensing', 'coriolis_damping_jacobian', 'cybership2', 'cybership2_skjetne2004', 'estimator_defaults', 'integrate', 'interrupt_runs', 'make_controller', 'make_estimator', 'normal_draws', 'passive_observer_gains', 'resolve_seed', 'robust_gains', 'rotation', 'run_batch', 'run_closed_loop', 'score_log', 'sized_disturbance_noise', 'ssa', 'status_message', 'stream_seed', 'wave_model_scale', 'wave_motion_std', 'wave_spectrum']
class Status(enum.IntEnum):
    """
    Outcome of a real-time step: 0 ok, > 0 warning, < 0 error.
    """
    AllocationNotConverged: typing.ClassVar[Status]
    EstimatorInconsistent: typing.ClassVar[Status]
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
    CHOICES: typing.ClassVar[dict] = {}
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
    CHOICES: typing.ClassVar[dict] = {}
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
    CHOICES: typing.ClassVar[dict] = {}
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
    CHOICES: typing.ClassVar[dict] = {'discretization': ('implicit', 'explicit')}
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
    CHOICES: typing.ClassVar[dict] = {'discretization': ('implicit', 'explicit'), 'filter_kind': ('levant', 'second_order', 'filtering', 'linear'), 'derivative': ('sliding', 'integral')}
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
    CHOICES: typing.ClassVar[dict] = {}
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
    Actuator magnitude and rate limits and the command filter bandwidth (S-10) (inf: none).
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('magnitude', 'rate', 'bandwidth')
    FLAT_FIELDS: typing.ClassVar[dict] = {'magnitude': ('magnitude'), 'rate': ('rate'), 'bandwidth': ('bandwidth')}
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
    def bandwidth(self) -> typing.Any:
        """
        first-order command filter on tau, bandwidth [rad/s] (S-10; inf: none)
        """
    @bandwidth.setter
    def bandwidth(self, arg1: typing.Any) -> None:
        ...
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
    CHOICES: typing.ClassVar[dict] = {}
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
    CHOICES: typing.ClassVar[dict] = {'discretization': ('implicit', 'explicit')}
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
    CHOICES: typing.ClassVar[dict] = {'compensator_discretization': ('implicit', 'explicit')}
    FIELDS: typing.ClassVar[tuple] = ('k1', 'k2', 's1', 's2', 'gamma', 'rho1', 'rho2', 'observer', 'filter', 'compensator_discretization', 'limits', 'saturation', 'use_true_disturbance', 'linear_zone1', 'linear_zone2', 'adaptive_zone', 'max_period')
    FLAT_FIELDS: typing.ClassVar[dict] = {'k1': ('k1'), 'k2': ('k2'), 's1': ('s1'), 's2': ('s2'), 'gamma': ('gamma'), 'rho1': ('rho1'), 'rho2': ('rho2'), 'compensator_discretization': ('compensator_discretization'), 'use_true_disturbance': ('use_true_disturbance'), 'linear_zone1': ('linear_zone1'), 'linear_zone2': ('linear_zone2'), 'max_period': ('max_period'), 'kappa1': ('observer', 'kappa1'), 'kappa2': ('observer', 'kappa2'), 'observer_discretization': ('observer', 'discretization'), 'l1': ('filter', 'l1'), 'l2': ('filter', 'l2'), 'filter_discretization': ('filter', 'discretization'), 'filter_kind': ('filter', 'filter_kind'), 'derivative': ('filter', 'derivative'), 'l1_initial': ('filter', 'l1_initial'), 'l2_initial': ('filter', 'l2_initial'), 'schedule_time': ('filter', 'schedule_time'), 'lipschitz': ('filter', 'lipschitz'), 'omega': ('filter', 'omega'), 'zeta': ('filter', 'zeta'), 'magnitude': ('limits', 'magnitude'), 'rate': ('limits', 'rate'), 'bandwidth': ('limits', 'bandwidth'), 'enabled': ('saturation', 'enabled'), 'beta_max': ('saturation', 'beta_max'), 'beta_rate_max': ('saturation', 'beta_rate_max'), 'adaptive_zone_gain': ('adaptive_zone', 'adaptive_zone_gain'), 'adaptive_zone_max_sigma': ('adaptive_zone', 'adaptive_zone_max_sigma'), 'noise_time_constant': ('adaptive_zone', 'noise_time_constant'), 'adaptive_zone_filter_gain': ('adaptive_zone', 'adaptive_zone_filter_gain')}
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
class ReferenceModelParams:
    """
    Fossen's third-order reference model per axis (SPEC §13).
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('omega', 'zeta', 'max_velocity', 'max_acceleration', 'shortest_turn')
    FLAT_FIELDS: typing.ClassVar[dict] = {'omega': ('omega'), 'zeta': ('zeta'), 'max_velocity': ('max_velocity'), 'max_acceleration': ('max_acceleration'), 'shortest_turn': ('shortest_turn')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> ReferenceModelParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> ReferenceModelParams:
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
    def replace(self, **kwargs) -> ReferenceModelParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def max_acceleration(self) -> typing.Any:
        """
        |eta_d''| limit per axis (inf: none)
        """
    @max_acceleration.setter
    def max_acceleration(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_velocity(self) -> typing.Any:
        """
        |eta_d'| limit per axis (inf: none)
        """
    @max_velocity.setter
    def max_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def omega(self) -> typing.Any:
        """
        natural frequency per axis [rad/s] (Fossen 2021 eq. 12.10, SPEC §13)
        """
    @omega.setter
    def omega(self, arg1: typing.Any) -> None:
        ...
    @property
    def shortest_turn(self) -> typing.Any:
        """
        the heading axis turns the shortest way
        """
    @shortest_turn.setter
    def shortest_turn(self, arg1: typing.Any) -> None:
        ...
    @property
    def zeta(self) -> typing.Any:
        """
        relative damping per axis (1: critically damped)
        """
    @zeta.setter
    def zeta(self, arg1: typing.Any) -> None:
        ...
class WaypointTrajectoryParams:
    """
    A route as a smooth time-parametrised reference (SPEC §13).
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('waypoints', 'turn_distance', 'ramp_time')
    FLAT_FIELDS: typing.ClassVar[dict] = {'waypoints': ('waypoints'), 'turn_distance': ('turn_distance'), 'ramp_time': ('ramp_time')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> WaypointTrajectoryParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> WaypointTrajectoryParams:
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
    def replace(self, **kwargs) -> WaypointTrajectoryParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def ramp_time(self) -> typing.Any:
        """
        from rest to the first speed, and from the last to rest [s]
        """
    @ramp_time.setter
    def ramp_time(self, arg1: typing.Any) -> None:
        ...
    @property
    def turn_distance(self) -> typing.Any:
        """
        where a turn leaves / joins the legs [m] (shortened on short legs)
        """
    @turn_distance.setter
    def turn_distance(self, arg1: typing.Any) -> None:
        ...
    @property
    def waypoints(self) -> typing.Any:
        """
        the route: rows [x, y, speed of the leg that starts there] (SPEC §13)
        """
    @waypoints.setter
    def waypoints(self, arg1: typing.Any) -> None:
        ...
class LosGuidanceParams:
    """
    LOS / ILOS / ALOS guidance along a route (SPEC §13); defaults: docs/missions.md.
    """
    CHOICES: typing.ClassVar[dict] = {'method': ('los', 'ilos', 'alos')}
    FIELDS: typing.ClassVar[tuple] = ('waypoints', 'method', 'lookahead', 'kappa', 'gamma', 'acceptance_radius', 'along_track_switching')
    FLAT_FIELDS: typing.ClassVar[dict] = {'waypoints': ('waypoints'), 'method': ('method'), 'lookahead': ('lookahead'), 'kappa': ('kappa'), 'gamma': ('gamma'), 'acceptance_radius': ('acceptance_radius'), 'along_track_switching': ('along_track_switching')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> LosGuidanceParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> LosGuidanceParams:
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
    def replace(self, **kwargs) -> LosGuidanceParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def acceptance_radius(self) -> typing.Any:
        """
        circle of acceptance around each waypoint [m]
        """
    @acceptance_radius.setter
    def acceptance_radius(self, arg1: typing.Any) -> None:
        ...
    @property
    def along_track_switching(self) -> typing.Any:
        """
        also switch legs when past (leg length - acceptance_radius) along track
        """
    @along_track_switching.setter
    def along_track_switching(self, arg1: typing.Any) -> None:
        ...
    @property
    def gamma(self) -> typing.Any:
        """
        ALOS adaptation gain (> 0)
        """
    @gamma.setter
    def gamma(self, arg1: typing.Any) -> None:
        ...
    @property
    def kappa(self) -> typing.Any:
        """
        ILOS integral gain (> 0)
        """
    @kappa.setter
    def kappa(self, arg1: typing.Any) -> None:
        ...
    @property
    def lookahead(self) -> typing.Any:
        """
        lookahead distance Delta [m], a few ship lengths
        """
    @lookahead.setter
    def lookahead(self, arg1: typing.Any) -> None:
        ...
    @property
    def method(self) -> typing.Any:
        """
        'los', 'ilos' or 'alos' (SPEC §13)
        """
    @method.setter
    def method(self, arg1: typing.Any) -> None:
        ...
    @property
    def waypoints(self) -> typing.Any:
        """
        the route: rows [x, y, speed of the leg that starts there] (SPEC §13)
        """
    @waypoints.setter
    def waypoints(self, arg1: typing.Any) -> None:
        ...
class OceanCurrentParams:
    """
    An ocean current, constant or slowly varying (SPEC §13).
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('speed', 'direction', 'speed_amplitude', 'direction_amplitude', 'period')
    FLAT_FIELDS: typing.ClassVar[dict] = {'speed': ('speed'), 'direction': ('direction'), 'speed_amplitude': ('speed_amplitude'), 'direction_amplitude': ('direction_amplitude'), 'period': ('period')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> OceanCurrentParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> OceanCurrentParams:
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
    def replace(self, **kwargs) -> OceanCurrentParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def direction(self) -> typing.Any:
        """
        mean direction beta_c [rad] the current flows to (from north, x)
        """
    @direction.setter
    def direction(self, arg1: typing.Any) -> None:
        ...
    @property
    def direction_amplitude(self) -> typing.Any:
        """
        amplitude of the slow direction variation [rad]
        """
    @direction_amplitude.setter
    def direction_amplitude(self, arg1: typing.Any) -> None:
        ...
    @property
    def period(self) -> typing.Any:
        """
        period of the slow variation [s]
        """
    @period.setter
    def period(self, arg1: typing.Any) -> None:
        ...
    @property
    def speed(self) -> typing.Any:
        """
        mean current speed V_c [m/s] (SPEC §13)
        """
    @speed.setter
    def speed(self, arg1: typing.Any) -> None:
        ...
    @property
    def speed_amplitude(self) -> typing.Any:
        """
        amplitude of the slow sinusoidal speed variation [m/s]
        """
    @speed_amplitude.setter
    def speed_amplitude(self, arg1: typing.Any) -> None:
        ...
class WaveMotionParams:
    """
    First-order wave motion on the measured pose: spectrum, H_s, w0 (SPEC §13).
    """
    CHOICES: typing.ClassVar[dict] = {'spectrum': ('pierson_moskowitz', 'jonswap')}
    FIELDS: typing.ClassVar[tuple] = ('spectrum', 'significant_height', 'peak_frequency', 'scale', 'relative_damping', 'jonswap_gamma', 'rao', 'seed')
    FLAT_FIELDS: typing.ClassVar[dict] = {'spectrum': ('spectrum'), 'significant_height': ('significant_height'), 'peak_frequency': ('peak_frequency'), 'scale': ('scale'), 'relative_damping': ('relative_damping'), 'jonswap_gamma': ('jonswap_gamma'), 'rao': ('rao'), 'seed': ('seed')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> WaveMotionParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> WaveMotionParams:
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
    def replace(self, **kwargs) -> WaveMotionParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def jonswap_gamma(self) -> typing.Any:
        """
        JONSWAP peak enhancement gamma
        """
    @jonswap_gamma.setter
    def jonswap_gamma(self, arg1: typing.Any) -> None:
        ...
    @property
    def peak_frequency(self) -> typing.Any:
        """
        w0 [rad/s], full scale
        """
    @peak_frequency.setter
    def peak_frequency(self, arg1: typing.Any) -> None:
        ...
    @property
    def rao(self) -> typing.Any:
        """
        response per metre of wave elevation [m/m, m/m, rad/m]
        """
    @rao.setter
    def rao(self, arg1: typing.Any) -> None:
        ...
    @property
    def relative_damping(self) -> typing.Any:
        """
        lambda of the wave model; 0: 0.26 (PM) or fitted to gamma (JONSWAP, (S-11))
        """
    @relative_damping.setter
    def relative_damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def scale(self) -> typing.Any:
        """
        Froude scale 1:scale to the model (1: none)
        """
    @scale.setter
    def scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        seed of the wave noise
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def significant_height(self) -> typing.Any:
        """
        H_s [m], full scale; 0: no wave motion
        """
    @significant_height.setter
    def significant_height(self, arg1: typing.Any) -> None:
        ...
    @property
    def spectrum(self) -> typing.Any:
        """
        'pierson_moskowitz' or 'jonswap' (SPEC §13)
        """
    @spectrum.setter
    def spectrum(self, arg1: typing.Any) -> None:
        ...
class WaveDriftParams:
    """
    Slowly varying wave-drift loads (SPEC §13), seeded.
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('mean', 'std', 'time_constant', 'duration', 'grid_dt', 'seed')
    FLAT_FIELDS: typing.ClassVar[dict] = {'mean': ('mean'), 'std': ('std'), 'time_constant': ('time_constant'), 'duration': ('duration'), 'grid_dt': ('grid_dt'), 'seed': ('seed')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> WaveDriftParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> WaveDriftParams:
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
    def replace(self, **kwargs) -> WaveDriftParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def duration(self) -> typing.Any:
        """
        time generated [s]; held after it
        """
    @duration.setter
    def duration(self, arg1: typing.Any) -> None:
        ...
    @property
    def grid_dt(self) -> typing.Any:
        """
        spacing of the generated samples [s] (linearly interpolated)
        """
    @grid_dt.setter
    def grid_dt(self, arg1: typing.Any) -> None:
        ...
    @property
    def mean(self) -> typing.Any:
        """
        mean wave-drift load, body frame [N, N, N m] (SPEC §13)
        """
    @mean.setter
    def mean(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        seed of the slow load
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def std(self) -> typing.Any:
        """
        stationary std of the slowly varying part [N, N, N m]
        """
    @std.setter
    def std(self, arg1: typing.Any) -> None:
        ...
    @property
    def time_constant(self) -> typing.Any:
        """
        Gauss-Markov time constant T [s]
        """
    @time_constant.setter
    def time_constant(self, arg1: typing.Any) -> None:
        ...
class Environment:
    """
    The sea of a simulation (SPEC §13): current in the plant, wave motion on the
    measured pose, velocity measured through the water or over ground. Defaults: calm
    water. Flat names: current_speed, current_direction, wave_significant_height, ...
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('current', 'wave', 'wave_drift', 'velocity_through_water')
    FLAT_FIELDS: typing.ClassVar[dict] = {'velocity_through_water': ('velocity_through_water'), 'speed': ('current', 'speed'), 'direction': ('current', 'direction'), 'speed_amplitude': ('current', 'speed_amplitude'), 'direction_amplitude': ('current', 'direction_amplitude'), 'period': ('current', 'period'), 'spectrum': ('wave', 'spectrum'), 'significant_height': ('wave', 'significant_height'), 'peak_frequency': ('wave', 'peak_frequency'), 'scale': ('wave', 'scale'), 'relative_damping': ('wave', 'relative_damping'), 'jonswap_gamma': ('wave', 'jonswap_gamma'), 'rao': ('wave', 'rao'), 'wave_seed': ('wave', 'seed'), 'mean': ('wave_drift', 'mean'), 'std': ('wave_drift', 'std'), 'time_constant': ('wave_drift', 'time_constant'), 'duration': ('wave_drift', 'duration'), 'grid_dt': ('wave_drift', 'grid_dt'), 'wave_drift_seed': ('wave_drift', 'seed')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> Environment:
        ...
    def __deepcopy__(self, memo: typing.Any) -> Environment:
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
    def replace(self, **kwargs) -> Environment:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def current(self) -> OceanCurrentParams:
        """
        ocean current in the plant (relative velocity, SPEC §13)
        """
    @current.setter
    def current(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity_through_water(self) -> typing.Any:
        """
        the controller gets nu - nu_c (a speed log), not nu over ground
        """
    @velocity_through_water.setter
    def velocity_through_water(self, arg1: typing.Any) -> None:
        ...
    @property
    def wave(self) -> WaveMotionParams:
        """
        first-order wave motion added to the measured pose (SPEC §13)
        """
    @wave.setter
    def wave(self, arg1: typing.Any) -> None:
        ...
    @property
    def wave_drift(self) -> WaveDriftParams:
        """
        slowly varying wave-drift loads added to the plant's disturbance (SPEC §13)
        """
    @wave_drift.setter
    def wave_drift(self, arg1: typing.Any) -> None:
        ...
class DropoutParams:
    """
    Bursts of missing sensor samples, scheduled and/or random.
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('period', 'start', 'duration', 'rate')
    FLAT_FIELDS: typing.ClassVar[dict] = {'period': ('period'), 'start': ('start'), 'duration': ('duration'), 'rate': ('rate')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> DropoutParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> DropoutParams:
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
    def replace(self, **kwargs) -> DropoutParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def duration(self) -> typing.Any:
        """
        length of each burst, scheduled and random [s]
        """
    @duration.setter
    def duration(self, arg1: typing.Any) -> None:
        ...
    @property
    def period(self) -> typing.Any:
        """
        a scheduled burst of missing samples every ... [s]; 0: none
        """
    @period.setter
    def period(self, arg1: typing.Any) -> None:
        ...
    @property
    def rate(self) -> typing.Any:
        """
        random bursts per second (Poisson starts); 0: none
        """
    @rate.setter
    def rate(self, arg1: typing.Any) -> None:
        ...
    @property
    def start(self) -> typing.Any:
        """
        first scheduled burst [s]
        """
    @start.setter
    def start(self, arg1: typing.Any) -> None:
        ...
class SensorChannelParams:
    """
    One sensor channel: rate, noise, bias, delay, dropouts (docs/sensing.md).
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('enabled', 'rate', 'noise_std', 'bias', 'delay', 'dropout')
    FLAT_FIELDS: typing.ClassVar[dict] = {'enabled': ('enabled'), 'rate': ('rate'), 'noise_std': ('noise_std'), 'bias': ('bias'), 'delay': ('delay'), 'period': ('dropout', 'period'), 'start': ('dropout', 'start'), 'duration': ('dropout', 'duration'), 'dropout_rate': ('dropout', 'rate')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> SensorChannelParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> SensorChannelParams:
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
    def replace(self, **kwargs) -> SensorChannelParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def bias(self) -> typing.Any:
        """
        constant bias added to every sample
        """
    @bias.setter
    def bias(self, arg1: typing.Any) -> None:
        ...
    @property
    def delay(self) -> typing.Any:
        """
        constant delay [control samples], 0 .. 255
        """
    @delay.setter
    def delay(self, arg1: typing.Any) -> None:
        ...
    @property
    def dropout(self) -> DropoutParams:
        """
        bursts of missing samples
        """
    @dropout.setter
    def dropout(self, arg1: typing.Any) -> None:
        ...
    @property
    def enabled(self) -> typing.Any:
        """
        the channel samples
        """
    @enabled.setter
    def enabled(self, arg1: typing.Any) -> None:
        ...
    @property
    def noise_std(self) -> typing.Any:
        """
        Gaussian noise std per component
        """
    @noise_std.setter
    def noise_std(self, arg1: typing.Any) -> None:
        ...
    @property
    def rate(self) -> typing.Any:
        """
        sample rate [Hz]; 0: every control sample; must divide the control rate
        """
    @rate.setter
    def rate(self, arg1: typing.Any) -> None:
        ...
class SensorParams:
    """
    The pose (and optional velocity) sensor (docs/sensing.md).
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('pose', 'velocity', 'wrap_heading', 'seed')
    FLAT_FIELDS: typing.ClassVar[dict] = {'wrap_heading': ('wrap_heading'), 'seed': ('seed'), 'pose_enabled': ('pose', 'enabled'), 'pose_rate': ('pose', 'rate'), 'pose_noise_std': ('pose', 'noise_std'), 'pose_bias': ('pose', 'bias'), 'pose_delay': ('pose', 'delay'), 'pose_dropout_period': ('pose', 'dropout', 'period'), 'pose_dropout_start': ('pose', 'dropout', 'start'), 'pose_dropout_duration': ('pose', 'dropout', 'duration'), 'pose_dropout_rate': ('pose', 'dropout', 'rate'), 'velocity_enabled': ('velocity', 'enabled'), 'velocity_rate': ('velocity', 'rate'), 'velocity_noise_std': ('velocity', 'noise_std'), 'velocity_bias': ('velocity', 'bias'), 'velocity_delay': ('velocity', 'delay'), 'velocity_dropout_period': ('velocity', 'dropout', 'period'), 'velocity_dropout_start': ('velocity', 'dropout', 'start'), 'velocity_dropout_duration': ('velocity', 'dropout', 'duration'), 'velocity_dropout_rate': ('velocity', 'dropout', 'rate')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> SensorParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> SensorParams:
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
    def replace(self, **kwargs) -> SensorParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def pose(self) -> SensorChannelParams:
        """
        pose channel [x, y, psi]
        """
    @pose.setter
    def pose(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> typing.Any:
        """
        seed of the sensor noise and random dropouts
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity(self) -> SensorChannelParams:
        """
        velocity channel [u, v, r]; off by default
        """
    @velocity.setter
    def velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def wrap_heading(self) -> typing.Any:
        """
        report ssa(psi), as a compass does
        """
    @wrap_heading.setter
    def wrap_heading(self, arg1: typing.Any) -> None:
        ...
class ExtendedKalmanFilterParams:
    """
    Noise densities and initial covariance of the EKF (docs/sensing.md).
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('q_eta', 'q_nu', 'q_b', 'r_eta', 'r_nu', 'p0_eta', 'p0_nu', 'p0_b', 'disturbance_rate', 'nis_bound', 'wave_filter', 'wave_frequency', 'wave_damping', 'wave_std')
    FLAT_FIELDS: typing.ClassVar[dict] = {'q_eta': ('q_eta'), 'q_nu': ('q_nu'), 'q_b': ('q_b'), 'r_eta': ('r_eta'), 'r_nu': ('r_nu'), 'p0_eta': ('p0_eta'), 'p0_nu': ('p0_nu'), 'p0_b': ('p0_b'), 'disturbance_rate': ('disturbance_rate'), 'nis_bound': ('nis_bound'), 'wave_filter': ('wave_filter'), 'wave_frequency': ('wave_frequency'), 'wave_damping': ('wave_damping'), 'wave_std': ('wave_std')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> ExtendedKalmanFilterParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> ExtendedKalmanFilterParams:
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
    def replace(self, **kwargs) -> ExtendedKalmanFilterParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def disturbance_rate(self) -> typing.Any:
        """
        rate bound of d per body axis [N/s, N/s, N m/s]: q_b sized by (S-17); 0: q_b as given
        """
    @disturbance_rate.setter
    def disturbance_rate(self, arg1: typing.Any) -> None:
        ...
    @property
    def nis_bound(self) -> typing.Any:
        """
        NIS above which a correction returns EstimatorInconsistent (S-16); inf: never
        """
    @nis_bound.setter
    def nis_bound(self, arg1: typing.Any) -> None:
        ...
    @property
    def p0_b(self) -> typing.Any:
        """
        initial disturbance covariance diagonal
        """
    @p0_b.setter
    def p0_b(self, arg1: typing.Any) -> None:
        ...
    @property
    def p0_eta(self) -> typing.Any:
        """
        initial pose covariance diagonal
        """
    @p0_eta.setter
    def p0_eta(self, arg1: typing.Any) -> None:
        ...
    @property
    def p0_nu(self) -> typing.Any:
        """
        initial velocity covariance diagonal
        """
    @p0_nu.setter
    def p0_nu(self, arg1: typing.Any) -> None:
        ...
    @property
    def q_b(self) -> typing.Any:
        """
        disturbance random-walk density [N^2/s]
        """
    @q_b.setter
    def q_b(self, arg1: typing.Any) -> None:
        ...
    @property
    def q_eta(self) -> typing.Any:
        """
        pose process noise density [m^2/s, rad^2/s]
        """
    @q_eta.setter
    def q_eta(self, arg1: typing.Any) -> None:
        ...
    @property
    def q_nu(self) -> typing.Any:
        """
        unmodelled acceleration density [(m/s)^2/s]
        """
    @q_nu.setter
    def q_nu(self, arg1: typing.Any) -> None:
        ...
    @property
    def r_eta(self) -> typing.Any:
        """
        pose sample variance [m^2, rad^2]
        """
    @r_eta.setter
    def r_eta(self, arg1: typing.Any) -> None:
        ...
    @property
    def r_nu(self) -> typing.Any:
        """
        velocity sample variance [(m/s)^2]
        """
    @r_nu.setter
    def r_nu(self, arg1: typing.Any) -> None:
        ...
    @property
    def wave_damping(self) -> typing.Any:
        """
        wave model relative damping lambda per axis, in (0, 1) (S-14)
        """
    @wave_damping.setter
    def wave_damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def wave_filter(self) -> typing.Any:
        """
        carry the first-order wave states (S-14): the estimate is low-frequency
        """
    @wave_filter.setter
    def wave_filter(self, arg1: typing.Any) -> None:
        ...
    @property
    def wave_frequency(self) -> typing.Any:
        """
        wave peak frequency w0 per earth axis, model scale [rad/s] (S-14)
        """
    @wave_frequency.setter
    def wave_frequency(self, arg1: typing.Any) -> None:
        ...
    @property
    def wave_std(self) -> typing.Any:
        """
        stationary std of the wave motion on the pose [m, m, rad] (S-15)
        """
    @wave_std.setter
    def wave_std(self, arg1: typing.Any) -> None:
        ...
class PassiveObserverParams:
    """
    Bandwidth and bias time constant of the passive observer (docs/sensing.md).
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('bandwidth', 'bias_time_constant', 'wave_filter', 'wave_frequency', 'wave_damping', 'notch_damping', 'cutoff_ratio', 'low_frequency_bandwidth')
    FLAT_FIELDS: typing.ClassVar[dict] = {'bandwidth': ('bandwidth'), 'bias_time_constant': ('bias_time_constant'), 'wave_filter': ('wave_filter'), 'wave_frequency': ('wave_frequency'), 'wave_damping': ('wave_damping'), 'notch_damping': ('notch_damping'), 'cutoff_ratio': ('cutoff_ratio'), 'low_frequency_bandwidth': ('low_frequency_bandwidth')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> PassiveObserverParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> PassiveObserverParams:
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
    def replace(self, **kwargs) -> PassiveObserverParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def bandwidth(self) -> typing.Any:
        """
        triple-pole bandwidth per earth axis [rad/s] (docs/sensing.md)
        """
    @bandwidth.setter
    def bandwidth(self, arg1: typing.Any) -> None:
        ...
    @property
    def bias_time_constant(self) -> typing.Any:
        """
        bias time constant T [s]; huge: a pure integrator
        """
    @bias_time_constant.setter
    def bias_time_constant(self, arg1: typing.Any) -> None:
        ...
    @property
    def cutoff_ratio(self) -> typing.Any:
        """
        with the wave filter: K2 = w_c = this * w0, > 1 (S-18)
        """
    @cutoff_ratio.setter
    def cutoff_ratio(self, arg1: typing.Any) -> None:
        ...
    @property
    def low_frequency_bandwidth(self) -> typing.Any:
        """
        with the wave filter: velocity-loop crossover w_lf [rad/s] < w0 / 2, K4 = m w_lf w_c (S-18)
        """
    @low_frequency_bandwidth.setter
    def low_frequency_bandwidth(self, arg1: typing.Any) -> None:
        ...
    @property
    def notch_damping(self) -> typing.Any:
        """
        notch damping zeta_n per axis, > wave_damping (S-18)
        """
    @notch_damping.setter
    def notch_damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def wave_damping(self) -> typing.Any:
        """
        wave model relative damping lambda per axis, in (0, 1) (S-14)
        """
    @wave_damping.setter
    def wave_damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def wave_filter(self) -> typing.Any:
        """
        Fossen & Strand's wave filter (S-14), (S-18): the estimate is low-frequency
        """
    @wave_filter.setter
    def wave_filter(self, arg1: typing.Any) -> None:
        ...
    @property
    def wave_frequency(self) -> typing.Any:
        """
        wave peak frequency w0 per earth axis, model scale [rad/s] (S-14)
        """
    @wave_frequency.setter
    def wave_frequency(self, arg1: typing.Any) -> None:
        ...
class EstimatorConfig:
    """
    Which state estimator runs, with each kind's parameters.
    """
    CHOICES: typing.ClassVar[dict] = {'kind': ('ekf', 'passive_observer')}
    FIELDS: typing.ClassVar[tuple] = ('kind', 'ekf', 'observer')
    FLAT_FIELDS: typing.ClassVar[dict] = {'kind': ('kind'), 'q_eta': ('ekf', 'q_eta'), 'q_nu': ('ekf', 'q_nu'), 'q_b': ('ekf', 'q_b'), 'r_eta': ('ekf', 'r_eta'), 'r_nu': ('ekf', 'r_nu'), 'p0_eta': ('ekf', 'p0_eta'), 'p0_nu': ('ekf', 'p0_nu'), 'p0_b': ('ekf', 'p0_b'), 'disturbance_rate': ('ekf', 'disturbance_rate'), 'nis_bound': ('ekf', 'nis_bound'), 'ekf_wave_filter': ('ekf', 'wave_filter'), 'ekf_wave_frequency': ('ekf', 'wave_frequency'), 'ekf_wave_damping': ('ekf', 'wave_damping'), 'wave_std': ('ekf', 'wave_std'), 'bandwidth': ('observer', 'bandwidth'), 'bias_time_constant': ('observer', 'bias_time_constant'), 'observer_wave_filter': ('observer', 'wave_filter'), 'observer_wave_frequency': ('observer', 'wave_frequency'), 'observer_wave_damping': ('observer', 'wave_damping'), 'notch_damping': ('observer', 'notch_damping'), 'cutoff_ratio': ('observer', 'cutoff_ratio'), 'low_frequency_bandwidth': ('observer', 'low_frequency_bandwidth')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> EstimatorConfig:
        ...
    def __deepcopy__(self, memo: typing.Any) -> EstimatorConfig:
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
    def replace(self, **kwargs) -> EstimatorConfig:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def ekf(self) -> ExtendedKalmanFilterParams:
        """
        Noise densities and initial covariance of the EKF (docs/sensing.md).
        """
    @ekf.setter
    def ekf(self, arg1: typing.Any) -> None:
        ...
    @property
    def kind(self) -> typing.Any:
        """
        the estimator that runs, registered (sensing/estimators.hpp): 'ekf' 'passive_observer'
        """
    @kind.setter
    def kind(self, arg1: typing.Any) -> None:
        ...
    @property
    def observer(self) -> PassiveObserverParams:
        """
        Bandwidth and bias time constant of the passive observer (docs/sensing.md).
        """
    @observer.setter
    def observer(self, arg1: typing.Any) -> None:
        ...
class SensingConfig:
    """
    Sensor + state estimator in front of the controller (docs/sensing.md); off by default.
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('enabled', 'sensor', 'estimator')
    FLAT_FIELDS: typing.ClassVar[dict] = {'enabled': ('enabled'), 'wrap_heading': ('sensor', 'wrap_heading'), 'seed': ('sensor', 'seed'), 'pose_enabled': ('sensor', 'pose', 'enabled'), 'pose_rate': ('sensor', 'pose', 'rate'), 'pose_noise_std': ('sensor', 'pose', 'noise_std'), 'pose_bias': ('sensor', 'pose', 'bias'), 'pose_delay': ('sensor', 'pose', 'delay'), 'pose_dropout_period': ('sensor', 'pose', 'dropout', 'period'), 'pose_dropout_start': ('sensor', 'pose', 'dropout', 'start'), 'pose_dropout_duration': ('sensor', 'pose', 'dropout', 'duration'), 'pose_dropout_rate': ('sensor', 'pose', 'dropout', 'rate'), 'velocity_enabled': ('sensor', 'velocity', 'enabled'), 'velocity_rate': ('sensor', 'velocity', 'rate'), 'velocity_noise_std': ('sensor', 'velocity', 'noise_std'), 'velocity_bias': ('sensor', 'velocity', 'bias'), 'velocity_delay': ('sensor', 'velocity', 'delay'), 'velocity_dropout_period': ('sensor', 'velocity', 'dropout', 'period'), 'velocity_dropout_start': ('sensor', 'velocity', 'dropout', 'start'), 'velocity_dropout_duration': ('sensor', 'velocity', 'dropout', 'duration'), 'velocity_dropout_rate': ('sensor', 'velocity', 'dropout', 'rate'), 'kind': ('estimator', 'kind'), 'q_eta': ('estimator', 'ekf', 'q_eta'), 'q_nu': ('estimator', 'ekf', 'q_nu'), 'q_b': ('estimator', 'ekf', 'q_b'), 'r_eta': ('estimator', 'ekf', 'r_eta'), 'r_nu': ('estimator', 'ekf', 'r_nu'), 'p0_eta': ('estimator', 'ekf', 'p0_eta'), 'p0_nu': ('estimator', 'ekf', 'p0_nu'), 'p0_b': ('estimator', 'ekf', 'p0_b'), 'disturbance_rate': ('estimator', 'ekf', 'disturbance_rate'), 'nis_bound': ('estimator', 'ekf', 'nis_bound'), 'ekf_wave_filter': ('estimator', 'ekf', 'wave_filter'), 'ekf_wave_frequency': ('estimator', 'ekf', 'wave_frequency'), 'ekf_wave_damping': ('estimator', 'ekf', 'wave_damping'), 'wave_std': ('estimator', 'ekf', 'wave_std'), 'bandwidth': ('estimator', 'observer', 'bandwidth'), 'bias_time_constant': ('estimator', 'observer', 'bias_time_constant'), 'observer_wave_filter': ('estimator', 'observer', 'wave_filter'), 'observer_wave_frequency': ('estimator', 'observer', 'wave_frequency'), 'observer_wave_damping': ('estimator', 'observer', 'wave_damping'), 'notch_damping': ('estimator', 'observer', 'notch_damping'), 'cutoff_ratio': ('estimator', 'observer', 'cutoff_ratio'), 'low_frequency_bandwidth': ('estimator', 'observer', 'low_frequency_bandwidth')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> SensingConfig:
        ...
    def __deepcopy__(self, memo: typing.Any) -> SensingConfig:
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
    def replace(self, **kwargs) -> SensingConfig:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def enabled(self) -> typing.Any:
        """
        a sensor and an estimator in front of the controller
        """
    @enabled.setter
    def enabled(self, arg1: typing.Any) -> None:
        ...
    @property
    def estimator(self) -> EstimatorConfig:
        """
        the state estimator
        """
    @estimator.setter
    def estimator(self, arg1: typing.Any) -> None:
        ...
    @property
    def sensor(self) -> SensorParams:
        """
        the pose (and velocity) sensor
        """
    @sensor.setter
    def sensor(self, arg1: typing.Any) -> None:
        ...
class CyberShip2ActuatorParams:
    """
    CyberShip II's actuators: geometry, coefficients, limits (SPEC §12).
    """
    CHOICES: typing.ClassVar[dict] = {}
    FIELDS: typing.ClassVar[tuple] = ('propeller_x', 'propeller_y', 'rudder_x', 'tunnel_x', 'thrust_forward', 'thrust_reverse', 'tunnel_coefficient', 'lift_forward', 'lift_forward_quadratic', 'lift_reverse', 'lift_reverse_quadratic', 'propeller_speed_max', 'tunnel_speed_max', 'rudder_angle_max', 'propeller_acceleration_max', 'tunnel_acceleration_max', 'rudder_rate_max', 'wash_coefficient')
    FLAT_FIELDS: typing.ClassVar[dict] = {'propeller_x': ('propeller_x'), 'propeller_y': ('propeller_y'), 'rudder_x': ('rudder_x'), 'tunnel_x': ('tunnel_x'), 'thrust_forward': ('thrust_forward'), 'thrust_reverse': ('thrust_reverse'), 'tunnel_coefficient': ('tunnel_coefficient'), 'lift_forward': ('lift_forward'), 'lift_forward_quadratic': ('lift_forward_quadratic'), 'lift_reverse': ('lift_reverse'), 'lift_reverse_quadratic': ('lift_reverse_quadratic'), 'propeller_speed_max': ('propeller_speed_max'), 'tunnel_speed_max': ('tunnel_speed_max'), 'rudder_angle_max': ('rudder_angle_max'), 'propeller_acceleration_max': ('propeller_acceleration_max'), 'tunnel_acceleration_max': ('tunnel_acceleration_max'), 'rudder_rate_max': ('rudder_rate_max'), 'wash_coefficient': ('wash_coefficient')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> CyberShip2ActuatorParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> CyberShip2ActuatorParams:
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
    def replace(self, **kwargs) -> CyberShip2ActuatorParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def lift_forward(self) -> typing.Any:
        """
        L_delta+ of the rudder lift (published)
        """
    @lift_forward.setter
    def lift_forward(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_forward_quadratic(self) -> typing.Any:
        """
        L_deltadelta+ (published)
        """
    @lift_forward_quadratic.setter
    def lift_forward_quadratic(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_reverse(self) -> typing.Any:
        """
        L_delta-, inflow from behind (published)
        """
    @lift_reverse.setter
    def lift_reverse(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_reverse_quadratic(self) -> typing.Any:
        """
        L_deltadelta- (published)
        """
    @lift_reverse_quadratic.setter
    def lift_reverse_quadratic(self, arg1: typing.Any) -> None:
        ...
    @property
    def propeller_acceleration_max(self) -> typing.Any:
        """
        [rev/s^2] (chosen)
        """
    @propeller_acceleration_max.setter
    def propeller_acceleration_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def propeller_speed_max(self) -> typing.Any:
        """
        [rev/s] (derived: highest towing-test speed)
        """
    @propeller_speed_max.setter
    def propeller_speed_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def propeller_x(self) -> typing.Any:
        """
        propeller x position [m] (published, SPEC §12)
        """
    @propeller_x.setter
    def propeller_x(self, arg1: typing.Any) -> None:
        ...
    @property
    def propeller_y(self) -> typing.Any:
        """
        propellers and rudders at y = -/+ this [m] (published)
        """
    @propeller_y.setter
    def propeller_y(self, arg1: typing.Any) -> None:
        ...
    @property
    def rudder_angle_max(self) -> typing.Any:
        """
        [rad] (a choice of one public model)
        """
    @rudder_angle_max.setter
    def rudder_angle_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def rudder_rate_max(self) -> typing.Any:
        """
        [rad/s] (chosen)
        """
    @rudder_rate_max.setter
    def rudder_rate_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def rudder_x(self) -> typing.Any:
        """
        rudder x position [m] (published)
        """
    @rudder_x.setter
    def rudder_x(self, arg1: typing.Any) -> None:
        ...
    @property
    def thrust_forward(self) -> typing.Any:
        """
        T+ [N/(rev/s)^2], n >= 0 (published)
        """
    @thrust_forward.setter
    def thrust_forward(self, arg1: typing.Any) -> None:
        ...
    @property
    def thrust_reverse(self) -> typing.Any:
        """
        T- [N/(rev/s)^2], n < 0 (published)
        """
    @thrust_reverse.setter
    def thrust_reverse(self, arg1: typing.Any) -> None:
        ...
    @property
    def tunnel_acceleration_max(self) -> typing.Any:
        """
        [rev/s^2] (chosen)
        """
    @tunnel_acceleration_max.setter
    def tunnel_acceleration_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def tunnel_coefficient(self) -> typing.Any:
        """
        tunnel thrust coefficient [N/(rev/s)^2] (published)
        """
    @tunnel_coefficient.setter
    def tunnel_coefficient(self, arg1: typing.Any) -> None:
        ...
    @property
    def tunnel_speed_max(self) -> typing.Any:
        """
        [rev/s] (chosen)
        """
    @tunnel_speed_max.setter
    def tunnel_speed_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def tunnel_x(self) -> typing.Any:
        """
        tunnel thruster x position [m] (published)
        """
    @tunnel_x.setter
    def tunnel_x(self, arg1: typing.Any) -> None:
        ...
    @property
    def wash_coefficient(self) -> typing.Any:
        """
        rudder inflow from the propeller wash [(m/s)^2/N] (chosen)
        """
    @wash_coefficient.setter
    def wash_coefficient(self, arg1: typing.Any) -> None:
        ...
class ActuatorSystemParams:
    """
    The actuator loop: actuator parameters and allocation weights (SPEC §12).
    """
    CHOICES: typing.ClassVar[dict] = {'allocator': ('box_qp', 'pseudo_inverse')}
    FIELDS: typing.ClassVar[tuple] = ('actuators', 'effort_weight', 'error_weight', 'allocator')
    FLAT_FIELDS: typing.ClassVar[dict] = {'effort_weight': ('effort_weight'), 'error_weight': ('error_weight'), 'allocator': ('allocator'), 'propeller_x': ('actuators', 'propeller_x'), 'propeller_y': ('actuators', 'propeller_y'), 'rudder_x': ('actuators', 'rudder_x'), 'tunnel_x': ('actuators', 'tunnel_x'), 'thrust_forward': ('actuators', 'thrust_forward'), 'thrust_reverse': ('actuators', 'thrust_reverse'), 'tunnel_coefficient': ('actuators', 'tunnel_coefficient'), 'lift_forward': ('actuators', 'lift_forward'), 'lift_forward_quadratic': ('actuators', 'lift_forward_quadratic'), 'lift_reverse': ('actuators', 'lift_reverse'), 'lift_reverse_quadratic': ('actuators', 'lift_reverse_quadratic'), 'propeller_speed_max': ('actuators', 'propeller_speed_max'), 'tunnel_speed_max': ('actuators', 'tunnel_speed_max'), 'rudder_angle_max': ('actuators', 'rudder_angle_max'), 'propeller_acceleration_max': ('actuators', 'propeller_acceleration_max'), 'tunnel_acceleration_max': ('actuators', 'tunnel_acceleration_max'), 'rudder_rate_max': ('actuators', 'rudder_rate_max'), 'wash_coefficient': ('actuators', 'wash_coefficient')}
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> ActuatorSystemParams:
        ...
    def __deepcopy__(self, memo: typing.Any) -> ActuatorSystemParams:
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
    def replace(self, **kwargs) -> ActuatorSystemParams:
        """
        A copy with the given fields (or flat names) changed.
        """
    @property
    def actuators(self) -> CyberShip2ActuatorParams:
        """
        CyberShip II's actuator parameters
        """
    @actuators.setter
    def actuators(self, arg1: typing.Any) -> None:
        ...
    @property
    def allocator(self) -> typing.Any:
        """
        a registered allocator (ALLOCATORS): 'box_qp' (default) or 'pseudo_inverse'
        """
    @allocator.setter
    def allocator(self, arg1: typing.Any) -> None:
        ...
    @property
    def effort_weight(self) -> typing.Any:
        """
        W of the allocation, per generalised force (5)
        """
    @effort_weight.setter
    def effort_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def error_weight(self) -> typing.Any:
        """
        Q of the allocation, per axis of tau
        """
    @error_weight.setter
    def error_weight(self, arg1: typing.Any) -> None:
        ...
class SimulationConfig:
    """
    How a closed loop is simulated (SPEC §8).
    """
    CHOICES: typing.ClassVar[dict] = {'integrator': ('rk4', 'euler'), 'noise_generator': ('standard', 'ziggurat')}
    FIELDS: typing.ClassVar[tuple] = ('dt', 'substeps', 'integrator', 'duration', 'noise_eta_std', 'noise_nu_std', 'seed', 'noise_generator', 'decimation', 'wrap_measured_heading', 'stop_on_error', 'divergence_bound', 'drive_through_actuators', 'environment', 'sensing', 'actuators')
    FLAT_FIELDS: typing.ClassVar[dict] = {'dt': ('dt'), 'substeps': ('substeps'), 'integrator': ('integrator'), 'duration': ('duration'), 'noise_eta_std': ('noise_eta_std'), 'noise_nu_std': ('noise_nu_std'), 'seed': ('seed'), 'noise_generator': ('noise_generator'), 'decimation': ('decimation'), 'wrap_measured_heading': ('wrap_measured_heading'), 'stop_on_error': ('stop_on_error'), 'divergence_bound': ('divergence_bound'), 'drive_through_actuators': ('drive_through_actuators'), 'velocity_through_water': ('environment', 'velocity_through_water'), 'speed': ('environment', 'current', 'speed'), 'direction': ('environment', 'current', 'direction'), 'speed_amplitude': ('environment', 'current', 'speed_amplitude'), 'direction_amplitude': ('environment', 'current', 'direction_amplitude'), 'period': ('environment', 'current', 'period'), 'spectrum': ('environment', 'wave', 'spectrum'), 'significant_height': ('environment', 'wave', 'significant_height'), 'peak_frequency': ('environment', 'wave', 'peak_frequency'), 'scale': ('environment', 'wave', 'scale'), 'relative_damping': ('environment', 'wave', 'relative_damping'), 'jonswap_gamma': ('environment', 'wave', 'jonswap_gamma'), 'rao': ('environment', 'wave', 'rao'), 'wave_seed': ('environment', 'wave', 'seed'), 'mean': ('environment', 'wave_drift', 'mean'), 'std': ('environment', 'wave_drift', 'std'), 'time_constant': ('environment', 'wave_drift', 'time_constant'), 'environment_wave_drift_duration': ('environment', 'wave_drift', 'duration'), 'grid_dt': ('environment', 'wave_drift', 'grid_dt'), 'wave_drift_seed': ('environment', 'wave_drift', 'seed'), 'enabled': ('sensing', 'enabled'), 'wrap_heading': ('sensing', 'sensor', 'wrap_heading'), 'sensing_sensor_seed': ('sensing', 'sensor', 'seed'), 'pose_enabled': ('sensing', 'sensor', 'pose', 'enabled'), 'pose_rate': ('sensing', 'sensor', 'pose', 'rate'), 'pose_noise_std': ('sensing', 'sensor', 'pose', 'noise_std'), 'pose_bias': ('sensing', 'sensor', 'pose', 'bias'), 'pose_delay': ('sensing', 'sensor', 'pose', 'delay'), 'pose_dropout_period': ('sensing', 'sensor', 'pose', 'dropout', 'period'), 'pose_dropout_start': ('sensing', 'sensor', 'pose', 'dropout', 'start'), 'pose_dropout_duration': ('sensing', 'sensor', 'pose', 'dropout', 'duration'), 'pose_dropout_rate': ('sensing', 'sensor', 'pose', 'dropout', 'rate'), 'velocity_enabled': ('sensing', 'sensor', 'velocity', 'enabled'), 'velocity_rate': ('sensing', 'sensor', 'velocity', 'rate'), 'velocity_noise_std': ('sensing', 'sensor', 'velocity', 'noise_std'), 'velocity_bias': ('sensing', 'sensor', 'velocity', 'bias'), 'velocity_delay': ('sensing', 'sensor', 'velocity', 'delay'), 'velocity_dropout_period': ('sensing', 'sensor', 'velocity', 'dropout', 'period'), 'velocity_dropout_start': ('sensing', 'sensor', 'velocity', 'dropout', 'start'), 'velocity_dropout_duration': ('sensing', 'sensor', 'velocity', 'dropout', 'duration'), 'velocity_dropout_rate': ('sensing', 'sensor', 'velocity', 'dropout', 'rate'), 'kind': ('sensing', 'estimator', 'kind'), 'q_eta': ('sensing', 'estimator', 'ekf', 'q_eta'), 'q_nu': ('sensing', 'estimator', 'ekf', 'q_nu'), 'q_b': ('sensing', 'estimator', 'ekf', 'q_b'), 'r_eta': ('sensing', 'estimator', 'ekf', 'r_eta'), 'r_nu': ('sensing', 'estimator', 'ekf', 'r_nu'), 'p0_eta': ('sensing', 'estimator', 'ekf', 'p0_eta'), 'p0_nu': ('sensing', 'estimator', 'ekf', 'p0_nu'), 'p0_b': ('sensing', 'estimator', 'ekf', 'p0_b'), 'disturbance_rate': ('sensing', 'estimator', 'ekf', 'disturbance_rate'), 'nis_bound': ('sensing', 'estimator', 'ekf', 'nis_bound'), 'ekf_wave_filter': ('sensing', 'estimator', 'ekf', 'wave_filter'), 'ekf_wave_frequency': ('sensing', 'estimator', 'ekf', 'wave_frequency'), 'ekf_wave_damping': ('sensing', 'estimator', 'ekf', 'wave_damping'), 'wave_std': ('sensing', 'estimator', 'ekf', 'wave_std'), 'bandwidth': ('sensing', 'estimator', 'observer', 'bandwidth'), 'bias_time_constant': ('sensing', 'estimator', 'observer', 'bias_time_constant'), 'observer_wave_filter': ('sensing', 'estimator', 'observer', 'wave_filter'), 'observer_wave_frequency': ('sensing', 'estimator', 'observer', 'wave_frequency'), 'observer_wave_damping': ('sensing', 'estimator', 'observer', 'wave_damping'), 'notch_damping': ('sensing', 'estimator', 'observer', 'notch_damping'), 'cutoff_ratio': ('sensing', 'estimator', 'observer', 'cutoff_ratio'), 'low_frequency_bandwidth': ('sensing', 'estimator', 'observer', 'low_frequency_bandwidth'), 'effort_weight': ('actuators', 'effort_weight'), 'error_weight': ('actuators', 'error_weight'), 'allocator': ('actuators', 'allocator'), 'propeller_x': ('actuators', 'actuators', 'propeller_x'), 'propeller_y': ('actuators', 'actuators', 'propeller_y'), 'rudder_x': ('actuators', 'actuators', 'rudder_x'), 'tunnel_x': ('actuators', 'actuators', 'tunnel_x'), 'thrust_forward': ('actuators', 'actuators', 'thrust_forward'), 'thrust_reverse': ('actuators', 'actuators', 'thrust_reverse'), 'tunnel_coefficient': ('actuators', 'actuators', 'tunnel_coefficient'), 'lift_forward': ('actuators', 'actuators', 'lift_forward'), 'lift_forward_quadratic': ('actuators', 'actuators', 'lift_forward_quadratic'), 'lift_reverse': ('actuators', 'actuators', 'lift_reverse'), 'lift_reverse_quadratic': ('actuators', 'actuators', 'lift_reverse_quadratic'), 'propeller_speed_max': ('actuators', 'actuators', 'propeller_speed_max'), 'tunnel_speed_max': ('actuators', 'actuators', 'tunnel_speed_max'), 'rudder_angle_max': ('actuators', 'actuators', 'rudder_angle_max'), 'propeller_acceleration_max': ('actuators', 'actuators', 'propeller_acceleration_max'), 'tunnel_acceleration_max': ('actuators', 'actuators', 'tunnel_acceleration_max'), 'rudder_rate_max': ('actuators', 'actuators', 'rudder_rate_max'), 'wash_coefficient': ('actuators', 'actuators', 'wash_coefficient')}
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
    def actuators(self) -> ActuatorSystemParams:
        """
        CyberShip II's actuators and allocation weights, with drive_through_actuators
        """
    @actuators.setter
    def actuators(self, arg1: typing.Any) -> None:
        ...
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
    def environment(self) -> Environment:
        """
        current, wave motion, wave drift and velocity log of the sea (SPEC §13); calm by default
        """
    @environment.setter
    def environment(self, arg1: typing.Any) -> None:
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
        'ziggurat' (default) or 'standard' (std::normal_distribution)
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
    def sensing(self) -> SensingConfig:
        """
        sensor + state estimator in front of the controller (docs/sensing.md); off by default
        """
    @sensing.setter
    def sensing(self, arg1: typing.Any) -> None:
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
    def __init__(self, h: typing.SupportsFloat | typing.SupportsIndex, params: typing.Any = None, **kwargs) -> None:
        """
        params: a ReferenceModelParams (default: its C++ defaults), changed by keyword (omega=...).
        """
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
    def __init__(self, waypoints: typing.Any, **kwargs) -> None:
        """
        waypoints: (N, 3) rows [x, y, speed of the leg that starts there]; the other fields of
        WaypointTrajectoryParams (turn_distance, ramp_time) by keyword, default its C++ defaults.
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
    def __init__(self, waypoints: typing.Any, method: typing.Any = None, **kwargs) -> None:
        """
        waypoints: (N, 3) rows [x, y, speed]; method 'los', 'ilos' or 'alos' (None: the default);
        the other fields of LosGuidanceParams (lookahead, kappa, gamma, acceptance_radius,
        along_track_switching) by keyword, default its C++ defaults.
        """
    def reset(self) -> None:
        ...
    def step(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex, h: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        One sample at the measured position; a dict of the command.
        """
    @property
    def integral_state(self) -> float:
        ...
    @property
    def params(self) -> LosGuidanceParams:
        """
        The LosGuidanceParams it runs.
        """
class FeedbackReference:
    """
    A reference that needs the measured pose each sample.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __copy__(self) -> FeedbackReference:
        ...
    def __deepcopy__(self, memo: dict) -> FeedbackReference:
        ...
    def copy(self) -> FeedbackReference:
        """
        A copy: configuration and state (what each run follows).
        """
    @property
    def period(self) -> float:
        """
        The sample period h it was built for [s].
        """
class PathFollowingReference(FeedbackReference):
    """
    LOS guidance through the reference model: a heading-and-speed reference.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, guidance: LosGuidance, h: typing.SupportsFloat | typing.SupportsIndex, model: typing.Any = None, position: str = 'measured', **kwargs) -> None:
        """
        Axis 0 of the reference model (a ReferenceModelParams, changed by keyword: omega=...) filters the
        speed, axis 2 the heading (axis 1 unused). position: 'measured' (eta_d's position is the measured
        one) or 'virtual_target' (a target sailing eta_d' from the initial position, docs/missions.md).
        """
    def replace(self, **kwargs) -> PathFollowingReference:
        """
        A new PathFollowingReference with the same route, reference model, h and position and the
        guidance's fields changed by keyword (method, lookahead, kappa, gamma, acceptance_radius,
        along_track_switching), in its initial state. What a sweep of a guidance field runs.
        """
    def reset(self, eta0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    def update(self, t: typing.SupportsFloat | typing.SupportsIndex, eta_measured: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], nu_measured: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> tuple:
        ...
    @property
    def command(self) -> dict:
        ...
    @property
    def guidance_fields(self) -> dict:
        """
        The guidance's fields replace() takes, as a dict (method as its name).
        """
    @property
    def position(self) -> str:
        ...
class SetpointReference(FeedbackReference):
    """
    Set-points from given times on, through the reference model.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, times: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], setpoints: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], h: typing.SupportsFloat | typing.SupportsIndex, model: typing.Any = None, **kwargs) -> None:
        """
        model: a ReferenceModelParams, changed by keyword (omega=...).
        """
class WaveMotion:
    """
    First-order wave motion on the measured pose (SPEC §13).
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, h: typing.SupportsFloat | typing.SupportsIndex, params: typing.Any = None, **kwargs) -> None:
        """
        params: a WaveMotionParams (default: calm), changed by keyword (significant_height=...).
        """
    def reset(self) -> None:
        ...
    def sample(self, n: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        The next n samples, shape (n, 3).
        """
    @property
    def active(self) -> bool:
        """
        False in calm water (H_s = 0): no samples drawn
        """
class OceanCurrent:
    """
    An ocean current in the plant (SPEC §13): for integrate(current=...) and
    the velocity a speed log measures through the water.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, params: typing.Any = None, **kwargs) -> None:
        """
        params: an OceanCurrentParams (default: none), changed by keyword (speed=...).
        """
    def body_velocity(self, t: typing.SupportsFloat | typing.SupportsIndex, psi: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        nu_c = R(psi)' [V_cx, V_cy, 0] at t (SPEC §13).
        """
    @property
    def active(self) -> bool:
        ...
class WaveDriftDisturbance(Disturbance):
    """
    Slowly varying wave-drift loads (SPEC §13), seeded.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    @typing.overload
    def __init__(self, params: WaveDriftParams) -> None:
        ...
    @typing.overload
    def __init__(self, mean: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., std: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., time_constant: typing.SupportsFloat | typing.SupportsIndex = 60.0, duration: typing.SupportsFloat | typing.SupportsIndex = 600.0, grid_dt: typing.SupportsFloat | typing.SupportsIndex = 0.5, seed: typing.SupportsInt | typing.SupportsIndex = 18446744073709551615) -> None:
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
    def sample_channels(self, k: typing.SupportsInt | typing.SupportsIndex, eta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], nu: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> tuple[dict, int]:
        """
        sample() with every registered channel: ({channel: its sample or None}, status).
        """
    @property
    def pose_period(self) -> int:
        """
        Control samples between two samples of the pose channel.
        """
    @property
    def velocity_period(self) -> int:
        """
        Control samples between two samples of the velocity channel.
        """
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
        """
        The covariance of state (9 x 9 or 15 x 15).
        """
    @property
    def disturbance_noise(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The q_b in use: q_b, or sized by (S-17) from disturbance_rate and the shortest pose interval seen.
        """
    @property
    def last_nis(self) -> float:
        """
        Normalized innovation squared of the last pose correction (S-16).
        """
    @property
    def state(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [eta, nu, b] (9), with the wave filter [eta, nu, b, xi] (15; xi = [xi1_x, xi2_x, xi1_y, ...]).
        """
class PassiveObserver(StateEstimator):
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    @property
    def gains(self) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        ...
    @property
    def wave_gains(self) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        K1 of (S-18): the gains of y~ onto xi1_hat and xi2_hat per axis (zero without the wave filter).
        """
    @property
    def wave_state(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [xi1_x, xi2_x, xi1_y, xi2_y, xi1_psi, xi2_psi] (zero without the wave filter).
        """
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
    def __init__(self, params: typing.Any = None, **kwargs) -> None:
        """
        params: a CyberShip2ActuatorParams (default: its C++ defaults), changed by keyword.
        """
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
        """
        The actuator parameters as a dict {field: value} (CyberShip2ActuatorParams.FIELDS).
        """
    @property
    def rudder_angle_effective_max(self) -> float:
        ...
class ThrustAllocator:
    """
    The registered allocator 'box_qp' (actuation/allocators.hpp, docs/actuators.md): allocate(tau, lower, upper)
    gives f within lower <= f <= upper; status Ok when B f = tau, else Unattainable.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, B: typing.Any, effort_weight: typing.Any = 1.0, error_weight: typing.Any = 1.0, tie_break: typing.SupportsFloat | typing.SupportsIndex = 1e-06) -> None:
        ...
    def allocate(self, tau: typing.Any, lower: typing.Any, upper: typing.Any) -> dict:
        """
        f within lower <= f <= upper: dict f, tau (= B f), iterations, status, working_set.
        """
    def pseudo_inverse(self, tau: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        f = W^-1 B' (B W^-1 B')^-1 tau (no limits).
        """
    @property
    def B(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def name(self) -> str:
        """
        Its name in ALLOCATORS.
        """
    @property
    def null_space(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class PseudoInverseAllocator:
    """
    The registered allocator 'pseudo_inverse' (actuation/allocators.hpp, docs/actuators.md): allocate(tau, lower, upper)
    gives f within lower <= f <= upper; status Ok when B f = tau, else Unattainable.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, B: typing.Any, effort_weight: typing.Any = 1.0, error_weight: typing.Any = 1.0, tie_break: typing.SupportsFloat | typing.SupportsIndex = 1e-06) -> None:
        ...
    def allocate(self, tau: typing.Any, lower: typing.Any, upper: typing.Any) -> dict:
        """
        f within lower <= f <= upper: dict f, tau (= B f), iterations, status, working_set.
        """
    def pseudo_inverse(self, tau: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        f = W^-1 B' (B W^-1 B')^-1 tau (no limits).
        """
    @property
    def B(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def name(self) -> str:
        """
        Its name in ALLOCATORS.
        """
class ActuatorSystem:
    """
    The actuator loop: allocate tau within one period's reach, command the actuators,
    deliver their tau. Pass to run_closed_loop(actuators=...) to drive the plant.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, params: typing.Any = None, **kwargs) -> None:
        """
        params: an ActuatorSystemParams (default: its C++ defaults), changed by keyword: effort_weight,
        error_weight and the actuator fields by name (tunnel_speed_max=...).
        """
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
class SimulatedPlant:
    """
    The simulated plant of run_closed_loop (SPEC §8, §13): the vessel model, the disturbance plus the
    environment's wave drift, the current, the wave motion on the measured pose, the sensor (sensing
    enabled) or the full state with the seeded noise, and the integrator. Per sample: measure() once,
    then advance(tau). Starts at rest at the origin; reset(eta0, nu0) to start elsewhere.
    """
    @staticmethod
    def __new__(*args, **kwargs) -> typing.Any:
        ...
    def __init__(self, model: VesselModel, disturbance: Disturbance, config: typing.Any = None, *, sensing: SensingConfig | None = None, **kwargs) -> None:
        """
        config: a SimulationConfig (default: its defaults), then keyword changes of its fields
        (dt=, substeps=, environment=, seed=, ...) and sensing= as in run_closed_loop; ValueError naming
        a bad field. The plant reads dt, substeps, integrator, the noise, sensing.sensor, environment and
        seed; component seeds left at DERIVED_SEED are derived from seed as the simulator derives them.
        """
    def advance(self, tau: numpy.typing.ArrayLike) -> Status:
        """
        The plant over one dt with tau held (current and wave drift in it), on to the next sample.
        Returns the status: an error (non-finite tau or result) changes neither the state nor the time.
        """
    def disturbance_at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        What the plant feels at t: the disturbance plus the wave drift.
        """
    def measure(self) -> tuple[typing.Any, typing.Any, Status]:
        """
        The measurement of the current sample (call once per sample, before advance):
        (eta or None, nu or None, status); PoseDropout when a pose sample was due but lost.
        """
    def measure_channels(self) -> tuple[dict, Status]:
        """
        measure() with every registered sensor channel (SENSOR_CHANNELS): ({channel: its sample or None},
        status), in place of measure() for the sample (each draws the sample's noise and waves).
        """
    def reset(self, eta0: numpy.typing.ArrayLike, nu0: numpy.typing.ArrayLike = (0.0, 0.0, 0.0)) -> None:
        """
        The true state to (eta0, nu0) at t = 0; noise, waves and sensor reseeded.
        """
    @property
    def dt(self) -> float:
        ...
    @property
    def eta(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        True pose.
        """
    @property
    def k(self) -> int:
        """
        Index of the current sample.
        """
    @property
    def nu(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        True velocity.
        """
    @property
    def t(self) -> float:
        """
        Time of the current sample, k dt [s].
        """
def _struct_from_fields(arg0: typing.Any, arg1: dict) -> typing.Any:
    """
    Unpickling helper: type(**fields).
    """
def check_sensing(config: SensingConfig, dt: typing.SupportsFloat | typing.SupportsIndex, model: VesselModel) -> None:
    """
    ValueError naming the field if the sensor does not fit the control period dt (rates must divide
    1/dt) or the estimator's parameters are invalid for the model.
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
    The C++ defaults of each estimator's parameters: {kind: {name: array}} (their field lists).
    """
def integrate(model: VesselModel, disturbance: Disturbance, t: typing.SupportsFloat | typing.SupportsIndex, eta: numpy.typing.ArrayLike, nu: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike, h: typing.SupportsFloat | typing.SupportsIndex, substeps: typing.SupportsIndex = 1, integrator: str = 'rk4', current: typing.Any = None) -> tuple:
    """
    Plant (1) over h with tau held, d at the stage times; returns (eta, nu). current: an
    OceanCurrent in the plant (SPEC §13), as in simulate(environment=...).
    """
def interrupt_runs() -> None:
    """
    Stop every simulate / run_batch run now in progress, in any thread, with KeyboardInterrupt
    at its next poll (within 50 ms); runs started later are not affected. For a thread pool's
    runs, which cannot see Ctrl-C (Python handles signals in the main thread only).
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
def resolve_seed(component_seed: typing.SupportsInt | typing.SupportsIndex, run_seed: typing.SupportsInt | typing.SupportsIndex, stream: str) -> int:
    """
    component_seed, unless it is DERIVED_SEED: then stream_seed(run_seed, stream).
    """
def robust_gains(*, sigma_position: typing.SupportsFloat | typing.SupportsIndex = 0.001, sigma_heading: typing.SupportsFloat | typing.SupportsIndex = 0.001, sigma_velocity: typing.SupportsFloat | typing.SupportsIndex = 0.001, sigma_yaw_rate: typing.SupportsFloat | typing.SupportsIndex = 0.001, h: typing.SupportsFloat | typing.SupportsIndex = 0.001, alpha_ddot_bound: typing.SupportsFloat | typing.SupportsIndex = 8.0, disturbance_rate_bound: typing.SupportsFloat | typing.SupportsIndex = 5.454545454545454) -> ControllerParams:
    """
    The 'robust' ControllerParams of the nonsingular law (C++ robust_gains, docs/noise.md).
    Raises ValueError naming a bad input.
    """
def rotation(psi: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    R(psi) of (1), body -> earth.
    """
def run_batch(runs: list, *, after: typing.SupportsFloat | typing.SupportsIndex = 20.0, thresholds: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [0.01, 0.001], threads: typing.SupportsInt | typing.SupportsIndex = 0) -> list:
    """
    Many closed loops on `threads` C++ worker threads (0: one per core) with the GIL released.
    runs: (controller, plant, reference, disturbance, eta0, nu0, config, fields[, guidance]) tuples;
    config a SimulationConfig, fields None (scores only) or the logged (N, 3)
    fields (t and status always), guidance None or a FeedbackReference: each run runs a copy of
    its own (the same one may serve many runs; it is left as it was). Returns per run (arrays or None, summary, scores), scores
    computed on the logged rows with shipbs.metrics' definitions. A controller may appear in one run only.
    Ctrl-C stops every run (KeyboardInterrupt).
    """
def run_closed_loop(controller: Controller, plant: VesselModel, reference: Reference, disturbance: Disturbance, eta0: numpy.typing.ArrayLike, nu0: numpy.typing.ArrayLike, config: typing.Any = None, *, fields: collections.abc.Sequence[str] | None = None, sensing: SensingConfig | None = None, guidance: FeedbackReference = None, **kwargs) -> tuple:
    """
    Run the closed loop in C++ with the GIL released. config: a SimulationConfig (default: its
    C++ defaults), changed by keyword (dt=..., duration=...). Returns (arrays, summary): arrays is a
    dict of full-length buffers (t, status and the (N, 3) logs of LOG_FIELDS named in `fields`, all
    when None; only the first summary['rows'] rows are written). Ctrl-C stops it (KeyboardInterrupt);
    a second user of the same controller meanwhile is refused (RuntimeError). sensing: a
    SensingConfig (sensor and state estimator, docs/sensing.md); its logs (SENSING_LOG_FIELDS) are
    kept by default only with it. guidance: a FeedbackReference (PathFollowingReference,
    SetpointReference) run on the pose the controller is given; it replaces `reference`. The run
    follows a copy of it: the object is left as it was.
    """
def score_log(t: numpy.typing.ArrayLike, eta: numpy.typing.ArrayLike, eta_d: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike, d: numpy.typing.ArrayLike, d_hat: numpy.typing.ArrayLike, status: numpy.typing.ArrayLike, *, after: typing.SupportsFloat | typing.SupportsIndex = 20.0, thresholds: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [0.01, 0.001]) -> dict:
    """
    The scores of logged rows (t (N,), (N, 3) eta, eta_d, tau, d, d_hat, status (N,)) by the C++
    RunMetrics: the dict run_batch returns per run (shipbs.metrics.from_scores names them).
    """
def sized_disturbance_noise(model: VesselModel, rate_bound: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], r_eta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], pose_period: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
    """
    The EKF's q_b of (S-17) for a disturbance rate bound [N/s, N/s, N m/s] and pose samples of
    variance r_eta every pose_period seconds (what disturbance_rate asks the filter to use).
    """
def ssa(angle: typing.Any) -> float:
    """
    Smallest signed angle, wrapped to [-pi, pi).
    """
def status_message(status: typing.SupportsInt | typing.SupportsIndex) -> str:
    """
    Human-readable text of a status code.
    """
def stream_seed(run_seed: typing.SupportsInt | typing.SupportsIndex, stream: str) -> int:
    """
    The seed of one random stream of a run (core/seeds.hpp): the run's seed itself for
    'measurement_noise', splitmix64(run_seed + k * 0x9E3779B97F4A7C15) for stream k >= 1.
    """
def wave_model_scale(params: typing.Any = None, **kwargs) -> dict:
    """
    Model-scale H_s, w0, lambda and sigma of a WaveMotionParams.
    """
def wave_motion_std(sigma: typing.SupportsFloat | typing.SupportsIndex, relative_damping: typing.SupportsFloat | typing.SupportsIndex, peak_frequency: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Stationary std of the simulator's wave motion per unit response (S-15): sqrt(pi lambda w0) sigma,
    model-scale numbers (wave_model_scale()); the EKF's wave_std is rao times this.
    """
def wave_spectrum(omega: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], params: typing.Any = None, **kwargs) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    S(omega) [m^2 s] of the spectrum of a WaveMotionParams (changed by keyword: spectrum=...,
    significant_height=..., peak_frequency=...), full scale (no Froude scaling).
    """
ACTUATOR_LOG_FIELDS: tuple = (('propeller_speed', 'rev/s, rev/s', 'main propeller speed commands [n1, n2] (after the actuator limits)', 2), ('rudder_angle', 'rad, rad', 'rudder angle commands [delta1, delta2] (after the limits)', 2), ('tunnel_thruster', 'rev/s', 'bow tunnel thruster speed command [n3] (after the limits)', 1))
ALLOCATORS: tuple = ('box_qp', 'pseudo_inverse')
ALLOCATOR_CLASSES: dict = {'box_qp': ThrustAllocator, 'pseudo_inverse': PseudoInverseAllocator}
CONTROLLERS: tuple = ('traditional', 'singular', 'nonsingular', 'paper_literal')
DERIVATIVES: tuple = ('sliding', 'integral')
DERIVED_SEED: int = 18446744073709551615
DISCRETIZATIONS: tuple = ('implicit', 'explicit')
ESTIMATORS: tuple = ('ekf', 'passive_observer')
ESTIMATOR_FIELDS: dict = {'ekf': 'ekf', 'passive_observer': 'observer'}
FILTER_KINDS: tuple = ('levant', 'second_order', 'filtering', 'linear')
INTEGRATORS: tuple = ('rk4', 'euler')
LOG_FIELDS: tuple = (('eta', 'm, m, rad', 'plant pose [x, y, psi] at t (true, before noise)'), ('nu', 'm/s, m/s, rad/s', 'plant body velocity [u, v, r] at t'), ('eta_d', 'm, m, rad', 'reference pose eta_d(t)'), ('tau', 'N, N, N m', 'command applied from t to t + dt (after limits)'), ('tau_demand', 'N, N, N m', "the law's command before limits (may be non-finite)"), ('d', 'N, N, N m', 'true disturbance d(t)'), ('d_hat', 'N, N, N m', 'FTDO estimate of d'), ('z1', 'm, m, rad', 'position tracking error eta - eta_d (heading wrapped)'), ('z2', 'm/s, m/s, rad/s', 'velocity error nu - beta'), ('alpha', 'm/s, m/s, rad/s', 'virtual control alpha'), ('beta', 'm/s, m/s, rad/s', 'command-filter output beta (= alpha without a filter)'), ('beta_dot', 'm/s2, m/s2, rad/s2', "command-filter derivative beta'"), ('xi1', 'm, m, rad', 'filter-error compensator state xi1'), ('xi2', 'm/s, m/s, rad/s', 'filter-error compensator state xi2'), ('omega1', 'm, m, rad', 'compensated error z1 - xi1'), ('omega2', 'm/s, m/s, rad/s', 'compensated error z2 - xi2'), ('tau_applied', 'N, N, N m', 'what the plant received: tau, or what the actuators delivered (SPEC §12)'))
LOS_METHODS: tuple = ('los', 'ilos', 'alos')
NOISE_GENERATORS: tuple = ('standard', 'ziggurat')
OUTPUT_FIELDS: dict = {'SimulationSummary': ('samples', 'rows', 'ok', 'saturated', 'non_finite_input', 'non_finite_output', 'invalid_time_step', 'pose_dropout', 'estimator_error', 'estimator_inconsistent', 'stopped_early', 'plant_diverged', 'interrupted'), 'GuidanceCommand': ('heading', 'speed', 'cross_track', 'along_track', 'path_angle', 'leg', 'finished'), 'RunScores': ('rows', 't_first', 't_last', 'rms_pos', 'max_pos', 'rms_pos_after', 'max_pos_after', 'settle_pos', 'rms_psi', 'max_psi', 'rms_psi_after', 'max_psi_after', 'settle_psi', 'peak_tau', 'tv_tau_per_s', 'energy', 'rms_d_err_after', 'status_rows', 'other_status_rows'), 'AllocationResult': ('f', 'tau', 'iterations', 'status', 'working_set'), 'EstimatorOutput': ('eta_hat', 'nu_hat', 'd_hat', 'corrected', 'status'), 'WaveModelScale': ('significant_height', 'peak_frequency', 'lambda', 'sigma')}
PATH_POSITIONS: tuple = ('measured', 'virtual_target')
RANDOM_STREAMS: tuple = ('measurement_noise', 'sensor_noise', 'sensor_dropouts', 'waves', 'wave_drift')
SENSING_LOG_FIELDS: tuple = (('eta_hat', 'm, m, rad', 'pose the controller used: the estimate, or the measurement'), ('nu_hat', 'm/s, m/s, rad/s', 'velocity the controller used: the estimate, or the measurement'), ('d_est', 'N, N, N m', "the state estimator's own disturbance estimate (0 without one)"), ('eta_measured', 'm, m, rad', 'the pose sample that arrived (NaN when none)'), ('nu_measured', 'm/s, m/s, rad/s', 'the velocity sample that arrived (NaN when none)'))
SENSOR_CHANNELS: dict = {'pose': True, 'velocity': False}
WAVE_SPECTRA: tuple = ('pierson_moskowitz', 'jonswap')
__version__: str = '0.1.0'
