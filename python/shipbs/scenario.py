"""Gains and scenarios: plain dataclasses that describe a run (SPEC §7, §9)."""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any, Callable, Union

import numpy as np

from . import _core

GainValue = Union[float, "np.typing.ArrayLike"]


@dataclass
class Gains:
    """Controller, observer and filter gains; each a scalar or a length-3 per-axis value.

    Defaults are the paper's (SPEC §7); s1 and s2 are not given there, 1 is our default.
    Values are validated when a controller is built (ValueError naming the gain).
    """

    k1: GainValue = 0.05
    k2: GainValue = 120.0
    s1: GainValue = 1.0
    s2: GainValue = 1.0
    gamma: float = 0.6
    rho1: GainValue = 10.0
    rho2: GainValue = 10.0
    kappa1: GainValue = 20.0
    kappa2: GainValue = 6.0
    l1: GainValue = 200.0
    l2: GainValue = 4000.0

    def as_dict(self) -> dict[str, Any]:
        """The gains as keyword arguments of make_controller."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}

    def replace(self, **changes: Any) -> "Gains":
        return dataclasses.replace(self, **changes)


ReferenceSpec = Union[str, Callable[[float], Any], _core.Reference, dict]
DisturbanceSpec = Union[str, None, "np.typing.ArrayLike", Callable[[float], Any], _core.Disturbance, dict]


@dataclass(eq=False)
class Scenario:
    """What is simulated: the vessel, its initial state, the reference, the disturbance, the gains.

    reference:   "paper" (49), a callable t -> (eta_d, eta_d_dot, eta_d_ddot), a
                 shipbs.Reference (e.g. SampledReference), or a dict of uniform samples
                 {"t": (N,), "eta": (N, 3), "eta_dot": (N, 3), "eta_ddot": (N, 3)}.
    disturbance: "paper" (50), "paper_tenth" (the literature form, (50) / 10), "zero" or None,
                 a constant length-3 vector, a callable t -> d, a shipbs.Disturbance, or a dict
                 {"t": (N,), "d": (N, 3)} of uniform samples.
    Callables are evaluated in Python before the run (see shipbs.simulate).
    limits, saturation_aware, actuators: the defaults of the simulate() arguments of the same
    names (actuator limits, the saturation-aware law, driving the plant through CyberShip II's
    actuators); shipbs.actuators.lab_scenario() sets all three.
    """

    vessel: _core.VesselModel = field(default_factory=_core.cybership2)
    eta0: Any = field(default_factory=lambda: np.array([-0.5, 0.6, math.pi / 4]))
    nu0: Any = field(default_factory=lambda: np.zeros(3))
    reference: ReferenceSpec = "paper"
    disturbance: DisturbanceSpec = "paper"
    gains: Gains = field(default_factory=Gains)
    duration: float = 300.0
    limits: Any = None
    saturation_aware: Any = False
    actuators: Any = False

    def replace(self, **changes: Any) -> "Scenario":
        """A copy with the given fields changed (dataclasses.replace)."""
        return dataclasses.replace(self, **changes)


def paper_scenario() -> Scenario:
    """The paper's scenario (SPEC §9): CyberShip II, eta(0) = [-0.5, 0.6, pi/4], nu(0) = 0,
    reference (49), disturbance (50), the paper's gains with s1 = s2 = 1, 300 s."""
    return Scenario()
