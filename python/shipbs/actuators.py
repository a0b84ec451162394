"""CyberShip II's actuators, thrust allocation and saturation-aware control (SPEC §12).

The C++ pieces are ``CyberShip2Actuators``, the registered thrust allocators (``ALLOCATORS``:
"box_qp", ``ThrustAllocator``, the default; "pseudo_inverse", ``PseudoInverseAllocator``) and
``ActuatorSystem`` (from ``shipbs._core``); this module adds ``allocator(name, B)``, the
saturation-aware defaults and the lab scenario preset (docs/actuators.md).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from . import _core
from .scenario import Gains, Scenario

CyberShip2Actuators = _core.CyberShip2Actuators
ThrustAllocator = _core.ThrustAllocator
PseudoInverseAllocator = _core.PseudoInverseAllocator
# The registered allocators' names (actuation/allocators.hpp), the first the default.
ALLOCATORS: tuple[str, ...] = _core.ALLOCATORS
ActuatorSystem = _core.ActuatorSystem

# Chosen: the saturation-aware command filter never asks for a speed whose damping alone
# takes more than this share of the axis's tau limit: beta_max_i solves
# [D(nu) nu]_i = DAMPING_SHARE * magnitude_i for nu = beta_max_i e_i. The rest of the
# authority is left for the disturbance and for accelerating. A sweep on the lab preset
# (docs/actuators.md): beta_max 0.2-0.75 m/s in surge all track; the paper's 0.5 rad/s in
# yaw makes CS2 spin and lose the heading.
DAMPING_SHARE = 0.25
# Chosen: the filter's acceleration limit is this multiple of tau_max / M_ii (what is not
# delivered is taken up by the deficit in the compensator). 0.5 on the lab preset: below
# 1 cm at 21.5 s, tau_demand <= 1.54x the limit; 1: 22.8 s and 1.83x; 0.3: 18.6 s and 1.22x,
# but the paper's transient with feasible limits [8, 6, 6] then lasts beyond 20 s (z1
# 0.064 m at 20 s against 7.6e-9 m with 0.5). 3 (the earlier default): 22.0 s and 3.98x.
ACCELERATION_FACTOR = 0.5

# Chosen: the bandwidth [rad/s] of the lab preset's command filter (S-10), ten times the lab
# velocity loop's 1 rad/s. Without it the law's per-sample noise (0.1 N RMS even with the
# noise-proof filter and observer) reaches propellers whose thrust is quadratic in a
# rate-limited speed: at each zero crossing of a propeller they cannot follow, and the heading
# is lost (0.51 rad at sigma = 1e-3, docs/actuators.md). Measured (300 s, seeds 1-3): 5 rad/s
# holds the noise too but lags noise-free (1.6e-4 m after 40 s); 20 rad/s: heading 0.088 rad
# at sigma = 3e-3 (10 rad/s: 0.012); 50 rad/s: 0.039 rad at sigma = 1e-3.
LAB_COMMAND_BANDWIDTH = 10.0
# The lab preset's tau limits [N, N, N m]: CyberShip II's derived envelope (SPEC §12), and the
# command filter (S-10) between the law and the allocation.
LAB_LIMITS: dict[str, Any] = {"magnitude": [8.0, 3.0, 2.0], "bandwidth": LAB_COMMAND_BANDWIDTH}
# The measurement noise std the lab preset is sized for (chosen: motion capture, mm and mrad):
# the cap of its online noise zones (docs/noise.md (S-8), (S-9)); below it they follow the
# measured noise, noise-free they close.
LAB_NOISE_STD = 1e-3
# The lab preset's disturbance scale: (50) / 50 peaks at 0.96 / 0.86 / 0.99 (N, N, N m).
# What the modelled actuators deliver at rest (the bow tunnel thruster and the propellers
# give sway and yaw; the rudders need forward wash) decides it: (50) / 30 (1.6 / 1.4 /
# 1.7) is beyond it: the allocation falls short at 25 of 150 sampled instants, by up to
# 0.38 N; with (50) / 50 by at most 2 mN (docs/actuators.md).
LAB_DISTURBANCE_SCALE = 1.0 / 50.0


def allocator(name: str, B: Any, **weights: Any) -> Any:
    """The registered allocator ``name`` (one of ALLOCATORS) for configuration matrix ``B``;
    ``weights``: effort_weight, error_weight, tie_break."""
    if not isinstance(name, str) or name not in _core.ALLOCATOR_CLASSES:
        raise ValueError(f"allocator must be one of {', '.join(map(repr, ALLOCATORS))}, got {name!r}")
    return _core.ALLOCATOR_CLASSES[name](B, **weights)


def damping_limited_speed(vessel: _core.VesselModel, axis: int, force: float) -> float:
    """The speed s >= 0 along ``axis`` at which the vessel's own damping force
    [D(s e_axis) s e_axis]_axis equals ``force`` (monotone in s: bisection)."""
    if not math.isfinite(force):
        return math.inf  # without a magnitude limit there is nothing to size it from

    def damping(s: float) -> float:
        nu = np.zeros(3)
        nu[axis] = s
        return float(np.asarray(vessel.coriolis_damping_force(nu))[axis])

    lo, hi = 0.0, 1.0
    while damping(hi) < force:
        hi *= 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if damping(mid) < force else (lo, mid)
    return hi


def saturation_defaults(limits: Mapping[str, Any], vessel: _core.VesselModel) -> dict[str, np.ndarray]:
    """beta_max_i = damping_limited_speed(DAMPING_SHARE * magnitude_i); beta_rate_max =
    ACCELERATION_FACTOR * magnitude / diag(M) (both infinite without a magnitude limit)."""
    magnitude = np.broadcast_to(np.asarray(limits.get("magnitude", math.inf), dtype=float), 3)
    return {
        "beta_max": np.array([damping_limited_speed(vessel, i, DAMPING_SHARE * magnitude[i]) for i in range(3)]),
        "beta_rate_max": ACCELERATION_FACTOR * magnitude / np.diag(np.asarray(vessel.M)),
    }


# The command filter's L of the lab gains: the robust preset's earlier 4, with which the lab preset
# was sized and measured (docs/actuators.md); the preset itself now takes 8 (docs/noise.md).
LAB_ALPHA_DDOT_BOUND = 4.0
# The fields of the "robust" preset (docs/noise.md) that the lab gains take: the command
# filter (Levant, L = 4, w output), the FTDO (kappa1 = sqrt(kappa2)) and the online zones.
ROBUST_FIELDS = (
    "l1",
    "l2",
    "derivative",
    "kappa1",
    "kappa2",
    "adaptive_zone_gain",
    "adaptive_zone_filter_gain",
    "adaptive_zone_max_sigma",
)


def lab_gains(vessel: _core.VesselModel, noise_std: Any = LAB_NOISE_STD, dt: float = 1e-3) -> Gains:
    """Gains for a model ship whose actuators give a few newtons through thrusters that
    take about a second to spin up (chosen, docs/actuators.md): the velocity loop at
    1 rad/s (k2 = diag(M) / 1 s; the paper's k2 = 120 is 3.5-43 rad/s, beyond what the
    propellers' rate limits can follow, and the law then saturates for good), finite-time
    gains s1 = s2 = 0.1 and rho1 = rho2 = 0.5 (the paper's rho = 10 N is 5x the yaw limit).

    Noise-proof for measurement noise up to ``noise_std`` (any form simulate takes; default
    LAB_NOISE_STD) at sample period ``dt``: the command filter, observer and online zones of
    Gains.robust (docs/noise.md), with the chatter zone (h s1)^(1/(1 - gamma)) of these s1.
    ``noise_std=None``: the earlier lab gains, with the paper's observer and filter (the pose
    is lost through the actuators at sigma = 1e-4, docs/actuators.md)."""
    base = Gains(k2=np.diag(np.asarray(vessel.M)).tolist(), s1=[0.1] * 3, s2=[0.1] * 3, rho1=[0.5] * 3, rho2=[0.5] * 3)
    if noise_std is None:
        return base
    robust = Gains.robust(noise_std, dt, alpha_ddot_bound=LAB_ALPHA_DDOT_BOUND).as_dict()
    s1 = np.broadcast_to(np.asarray(base.s1, dtype=float), 3)
    chatter = (dt * s1) ** (1.0 / (1.0 - float(base.gamma)))  # docs/noise.md item 4, with the lab s1
    return base.replace(**{k: robust[k] for k in ROBUST_FIELDS}, linear_zone1=chatter.tolist())


def saturation_options(
    spec: bool | Mapping[str, Any] | None, limits: Mapping[str, Any], vessel: _core.VesselModel
) -> dict[str, Any]:
    """Keyword arguments of _core.make_controller for ``saturation_aware``."""
    if spec is None or spec is False:
        return {}
    if spec is True:
        return _finite_rate({"saturation_aware": True, **saturation_defaults(limits, vessel)}, limits)
    if isinstance(spec, Mapping):
        unknown = sorted(set(spec) - {"beta_max", "beta_rate_max"})
        if unknown:
            raise ValueError(f"saturation_aware has unknown key(s) {unknown}; known: ['beta_max', 'beta_rate_max']")
        return _finite_rate({"saturation_aware": True, **saturation_defaults(limits, vessel), **dict(spec)}, limits)
    raise TypeError(f"saturation_aware must be a bool or a dict, got {type(spec).__name__}")


def _finite_rate(options: dict[str, Any], limits: Mapping[str, Any]) -> dict[str, Any]:
    """The saturation-aware law starts beta at nu(0) and moves it at beta_rate_max: without a
    finite one (it is sized from limits["magnitude"]) beta jumps to alpha in one sample."""
    rate = np.broadcast_to(np.asarray(options["beta_rate_max"], dtype=float), 3)
    if not np.all(np.isfinite(rate)):
        raise ValueError(
            "saturation_aware=True needs a finite limits['magnitude'] on every axis (it sizes beta_rate_max) "
            f"or a finite saturation_aware['beta_rate_max'], got magnitude {limits.get('magnitude', math.inf)!r} "
            f"and beta_rate_max {rate.tolist()}"
        )
    return options


def lab_scenario(**changes: Any) -> Scenario:
    """CyberShip II in the lab: the paper's vessel, initial state and reference (49), the
    disturbance "paper_lab" ((50) x LAB_DISTURBANCE_SCALE), the plant driven through the
    modelled actuators (allocation, propeller/rudder/tunnel limits and rates) with tau
    limits and the command filter (S-10) of LAB_LIMITS, lab_gains() (noise-proof up to
    LAB_NOISE_STD) and the saturation-aware law, 300 s.
    ``lab_scenario(actuators=False)`` keeps only the tau box. ``shipbs.simulate(lab_scenario())``
    runs it. The earlier preset (no command filter, the paper's observer and filter):
    ``lab_scenario(gains=lab_gains(vessel, noise_std=None), limits={"magnitude": [8, 3, 2]})``."""
    base = Scenario(
        disturbance="paper_lab",
        gains=lab_gains(_core.cybership2()),
        limits=_lab_limits(),
        saturation_aware=True,
        actuators=True,
    )
    return base.replace(**changes)


def _lab_limits() -> dict[str, Any]:
    """A fresh copy of LAB_LIMITS (its lists are not shared with the scenario)."""
    return {k: (list(v) if isinstance(v, list) else v) for k, v in LAB_LIMITS.items()}
