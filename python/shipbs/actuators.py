"""CyberShip II's actuators, thrust allocation and saturation-aware control (SPEC §12).

The C++ pieces are ``CyberShip2Actuators``, ``ThrustAllocator`` and ``ActuatorSystem``
(from ``shipbs._core``); this module adds the saturation-aware defaults and the lab
scenario preset (docs/actuators.md).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from . import _core
from .scenario import Scenario

CyberShip2Actuators = _core.CyberShip2Actuators
ThrustAllocator = _core.ThrustAllocator
ActuatorSystem = _core.ActuatorSystem

# Chosen: |beta| limits of the saturation-aware command filter [m/s, m/s, rad/s] (a lab
# model ship's working speeds; the paper reference needs at most 0.08 m/s and 0.02 rad/s).
BETA_MAX = (0.5, 0.25, 0.5)
# Chosen: the filter's acceleration limit is this multiple of tau_max / M_ii (a sweep in
# docs/actuators.md: 0.5 and 1 slow the lab transient to 27-62 s; 3 keeps it at 13 s,
# what is not delivered is taken up by the deficit in the compensator).
ACCELERATION_FACTOR = 3.0

# The lab preset's tau limits [N, N, N m]: CyberShip II's derived envelope (SPEC §12).
LAB_LIMITS = {"magnitude": [8.0, 3.0, 2.0]}
# The lab preset's disturbance scale: (50) / 30 peaks at 1.6 / 1.5 / 1.7, within the
# envelope with margin for the feedback (the one-tenth form exceeds the yaw authority
# 67 % of the time).
LAB_DISTURBANCE_SCALE = 1.0 / 30.0


def saturation_defaults(limits: Mapping[str, Any], vessel: _core.VesselModel) -> dict[str, np.ndarray]:
    """beta_max = BETA_MAX; beta_rate_max = ACCELERATION_FACTOR * magnitude / diag(M)
    (infinite without a magnitude limit)."""
    magnitude = np.broadcast_to(np.asarray(limits.get("magnitude", math.inf), dtype=float), 3)
    return {
        "beta_max": np.array(BETA_MAX),
        "beta_rate_max": ACCELERATION_FACTOR * magnitude / np.diag(np.asarray(vessel.M)),
    }


def saturation_options(
    spec: bool | Mapping[str, Any] | None, limits: Mapping[str, Any], vessel: _core.VesselModel
) -> dict[str, Any]:
    """Keyword arguments of _core.make_controller for ``saturation_aware``."""
    if spec is None or spec is False:
        return {}
    if spec is True:
        return {"saturation_aware": True, **saturation_defaults(limits, vessel)}
    if isinstance(spec, Mapping):
        unknown = sorted(set(spec) - {"beta_max", "beta_rate_max"})
        if unknown:
            raise ValueError(f"saturation_aware has unknown key(s) {unknown}; known: ['beta_max', 'beta_rate_max']")
        return {"saturation_aware": True, **saturation_defaults(limits, vessel), **dict(spec)}
    raise TypeError(f"saturation_aware must be a bool or a dict, got {type(spec).__name__}")


def lab_scenario(**changes: Any) -> Scenario:
    """CyberShip II in the lab: the paper's vessel, initial state and reference (49), the
    disturbance "paper_lab" ((50) x LAB_DISTURBANCE_SCALE), tau limits LAB_LIMITS, the
    saturation-aware law, 300 s. ``lab_scenario(actuators=True)`` also drives the plant
    through the actuator model. ``shipbs.simulate(lab_scenario())`` runs it."""
    base = Scenario(disturbance="paper_lab", limits=dict(LAB_LIMITS), saturation_aware=True, actuators=False)
    return base.replace(**changes)
