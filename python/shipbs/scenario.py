"""Gains and scenarios: what describes a run (SPEC §7, §9).

The gains are the numeric fields of the C++ ``ControllerParams`` (with those of its nested
observer and filter structs, by their flat names: kappa1, l1, ...), read from its field list:
a gain added in C++ appears here, in sweeps and in the TOML schema with no other edit, and
its default is the C++ one.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any, Callable, Optional, Union

import numpy as np

from . import _core
from .noise import noise_per_signal

GainValue = Union[float, "np.typing.ArrayLike"]


def flat_values(params: Any) -> dict[str, Any]:
    """{flat name: value} of a bound C++ struct (ControllerParams.FLAT_FIELDS order)."""
    out = {}
    for name, path in type(params).FLAT_FIELDS.items():
        value = params
        for part in path:
            value = getattr(value, part)
        out[name] = value
    return out


def _plain_gain(value: Any) -> Any:
    """A C++ default as the user would write it: a float when the three axes agree."""
    if isinstance(value, np.ndarray) and value.shape == (3,):
        return float(value[0]) if value[0] == value[1] == value[2] else value.tolist()
    return value


def _gain_defaults() -> dict[str, Any]:
    """The numeric fields of ControllerParams and its named filter options (filter_kind,
    derivative), limits, saturation and discretizations aside (simulate(limits=..., saturation_aware=...,
    discretization=...) set those)."""
    paths = _core.ControllerParams.FLAT_FIELDS
    return {
        name: _plain_gain(v)
        for name, v in flat_values(_core.ControllerParams()).items()
        if paths[name][0] not in ("limits", "saturation")
        and not name.endswith("discretization")
        and isinstance(v, (float, np.ndarray, str))
    }


GAIN_DEFAULTS = _gain_defaults()


class Gains:
    """Controller, observer and filter gains; each a scalar or a length-3 per-axis value.

    The fields (GAIN_DEFAULTS) and their defaults come from the C++ ControllerParams: the
    paper's (SPEC §7), with s1 = s2 = 1 (not given there). Values are checked by the C++
    check() when a controller is built (ValueError naming the gain).
    """

    def __init__(self, **values: GainValue) -> None:
        unknown = sorted(set(values) - set(GAIN_DEFAULTS))
        if unknown:
            raise TypeError(f"unknown gain(s) {', '.join(unknown)}; known: {', '.join(GAIN_DEFAULTS)}")
        self._values = {**GAIN_DEFAULTS, **values}

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_") or name not in GAIN_DEFAULTS:
            raise AttributeError(name)
        return self._values[name]

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "_values":
            object.__setattr__(self, name, value)
        elif name in GAIN_DEFAULTS:
            self._values[name] = value
        else:
            raise AttributeError(f"Gains has no gain {name!r}; known: {', '.join(GAIN_DEFAULTS)}")

    def as_dict(self) -> dict[str, Any]:
        """The gains as keyword arguments of make_controller (flat ControllerParams names)."""
        return dict(self._values)

    def replace(self, **changes: Any) -> "Gains":
        return Gains(**{**self._values, **changes})

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Gains):
            return NotImplemented
        return all(np.array_equal(np.asarray(self._values[k]), np.asarray(other._values[k])) for k in GAIN_DEFAULTS)

    __hash__ = None  # type: ignore[assignment]  # mutable

    def __repr__(self) -> str:
        return "Gains(" + ", ".join(f"{k}={v!r}" for k, v in self._values.items()) + ")"

    def __reduce__(self) -> tuple:
        return (_gains_from_values, (self._values,))

    @classmethod
    def robust(
        cls,
        noise_std: Any = 1e-3,
        dt: float = 1e-3,
        *,
        alpha_ddot_bound: Optional[float] = None,
        disturbance_rate_bound: float = 6.0 / 1.1,
    ) -> "Gains":
        """The "robust" preset of the nonsingular law for measurement noise ``noise_std`` (what
        shipbs.simulate takes: a float, {"eta": ..., "nu": ...} or {"position", "heading",
        "velocity", "yaw_rate"}) at sample period ``dt``: the C++ robust_gains (docs/noise.md).
        alpha_ddot_bound is the command filter's Lipschitz bound L (default: the C++ default, 8),
        disturbance_rate_bound a bound of |d'| (the FTDO's). The paper's gains with a noise-proof
        filter and observer."""
        sigma = noise_per_signal(noise_std)
        params = _core.robust_gains(
            sigma_position=max(sigma["position"]),
            sigma_heading=sigma["heading"],
            sigma_velocity=max(sigma["velocity"]),
            sigma_yaw_rate=sigma["yaw_rate"],
            h=dt,
            disturbance_rate_bound=disturbance_rate_bound,
            **({} if alpha_ddot_bound is None else {"alpha_ddot_bound": alpha_ddot_bound}),
        )
        values = flat_values(params)
        return cls(**{k: _plain_gain(values[k]) for k in GAIN_DEFAULTS})


def _gains_from_values(values: dict[str, Any]) -> Gains:
    return Gains(**values)


ReferenceSpec = Union[str, Callable[[float], Any], _core.Reference, _core.FeedbackReference, dict]
DisturbanceSpec = Union[str, None, "np.typing.ArrayLike", Callable[[float], Any], _core.Disturbance, dict]


@dataclass(eq=False)
class Scenario:
    """What is simulated: the vessel, its initial state, the reference, the disturbance, the gains.

    reference:   "paper" (49), a callable t -> (eta_d, eta_d_dot, eta_d_ddot), a
                 shipbs.Reference (e.g. SampledReference), or a dict of uniform samples
                 {"t": (N,), "eta": (N, 3), "eta_dot": (N, 3), "eta_ddot": (N, 3)}, or a
                 guidance (shipbs.PathFollowingReference: LOS/ILOS/ALOS path following;
                 shipbs.SetpointReference), run on the pose the controller is given.
    disturbance: "paper" (50), "paper_tenth" (the literature form, (50) / 10), "zero" or None,
                 a constant length-3 vector, a callable t -> d, a shipbs.Disturbance, or a dict
                 {"t": (N,), "d": (N, 3)} of uniform samples.
    duration:    default the C++ SimulationConfig's (300 s, the paper's).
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
    duration: float = field(default_factory=lambda: _core.SimulationConfig().duration)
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
