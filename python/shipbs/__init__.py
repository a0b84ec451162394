"""shipbs: finite-time trajectory-tracking control of marine surface vessels.

The C++ core (shipbs._core) with a NumPy-first API: vessel models, the finite-time
disturbance observer, the Levant command filter, the filter-error compensator, the
traditional / singular / nonsingular backstepping controllers, and a closed-loop
simulator that runs without the GIL. Start with ``shipbs.simulate(shipbs.paper_scenario())``.
"""

from . import _core, metrics
from ._core import (
    ActuatorLimits,
    ActuatorSystem,
    ConstantDisturbance,
    Controller,
    ControllerOutput,
    ControllerParams,
    CyberShip2Actuators,
    DampingCoefficients,
    DampingEntry,
    Disturbance,
    DisturbanceObserverParams,
    Environment,
    FilterCompensatorParams,
    FilterErrorCompensator,
    FiniteTimeDisturbanceObserver,
    L1QuadraticSolver3,
    LevantDifferentiator,
    LevantDifferentiatorParams,
    PaperDisturbance,
    PaperReference,
    Reference,
    SampledDisturbance,
    SampledReference,
    SaturationAwareParams,
    SimulationConfig,
    SinusoidalDisturbance,
    ThrustAllocator,
    VesselModel,
    VesselParams,
    WaveDriftDisturbance,
    WaypointTrajectory,
    cybership2,
    cybership2_skjetne2004,
    integrate,
    rotation,
    ssa,
    status_message,
)
from .actuators import lab_scenario
from .results import LOG_FIELDS, RunSummary, SimulationResult
from .scenario import Gains, Scenario, paper_scenario
from .simulation import (
    CONTROLLERS,
    NOISE_GENERATORS,
    ScoredRun,
    controller_params,
    make_controller,
    simulate,
    simulate_many,
    stage_grid,
)

# The function shadows its subpackage as an attribute of the package (shipbs.sweep(...));
# `from shipbs.sweep import ...` still reaches the subpackage.
from .sweep import SweepResult, sweep

__version__ = _core.__version__

# The C++ status codes as an enum.IntEnum (Ok=0, Saturated=1, NonFiniteInput=-1,
# NonFiniteOutput=-2, InvalidTimeStep=-3): compares with the int32 status arrays.
Status = _core.Status

__all__ = [
    "ActuatorLimits",
    "DampingCoefficients",
    "DampingEntry",
    "VesselParams",
    "CONTROLLERS",
    "ConstantDisturbance",
    "Controller",
    "ControllerOutput",
    "ControllerParams",
    "Disturbance",
    "DisturbanceObserverParams",
    "Environment",
    "FilterCompensatorParams",
    "LOG_FIELDS",
    "LevantDifferentiatorParams",
    "SimulationConfig",
    "controller_params",
    "FilterErrorCompensator",
    "FiniteTimeDisturbanceObserver",
    "Gains",
    "L1QuadraticSolver3",
    "LevantDifferentiator",
    "PaperDisturbance",
    "PaperReference",
    "Reference",
    "RunSummary",
    "SampledDisturbance",
    "SampledReference",
    "Scenario",
    "SimulationResult",
    "SinusoidalDisturbance",
    "Status",
    "SweepResult",
    "metrics",
    "sweep",
    "VesselModel",
    "WaveDriftDisturbance",
    "WaypointTrajectory",
    "cybership2",
    "cybership2_skjetne2004",
    "integrate",
    "make_controller",
    "paper_scenario",
    "rotation",
    "simulate",
    "ssa",
    "stage_grid",
    "status_message",
    "NOISE_GENERATORS",
    "ScoredRun",
    "simulate_many",
    "ActuatorSystem",
    "CyberShip2Actuators",
    "ThrustAllocator",
    "lab_scenario",
    "SaturationAwareParams",
]
