"""Axis labels for figures: every logged array, sweep field and metric column as a human
label with its unit, in matplotlib mathtext (no literal underscores).

``label(name)`` covers the log fields (``tau``, ``d_hat``, ``eta`` ...), their components
(``tau_0``), sweep fields (``k2``, ``plant_M_scale``, ``eta0_psi``) and metric columns
(``max_pos_after20s_m``); an unknown name comes back unchanged.
"""

from __future__ import annotations

import re

from .log_fields import LOG_FIELDS as LOG_TABLE
from .struct_fields import STRUCT_FIELDS

# Log fields: the mathtext symbol (without $) and its subscript; the units per component come
# from the one log-field table (shipbs.log_fields.LOG_FIELDS, from the C++ shipbs/log_fields.hpp).
SYMBOLS = {
    "eta": (r"\eta", ""),
    "nu": (r"\nu", ""),
    "eta_d": (r"\eta", "d"),
    "tau": (r"\tau", ""),
    "tau_demand": (r"\tau", r"\rm demand"),
    "tau_applied": (r"\tau", r"\rm applied"),
    "d": ("d", ""),
    "d_hat": (r"\hat d", ""),
    "z1": ("z", "1"),
    "z2": ("z", "2"),
    "alpha": (r"\alpha", ""),
    "beta": (r"\beta", ""),
    "beta_dot": (r"\dot\beta", ""),
    "xi1": (r"\xi", "1"),
    "xi2": (r"\xi", "2"),
    "omega1": (r"\omega", "1"),
    "omega2": (r"\omega", "2"),
    "eta_hat": (r"\hat\eta", ""),
    "nu_hat": (r"\hat\nu", ""),
    "d_est": (r"\hat d", r"\rm est"),
}
# Not in the table: the time and status columns.
_OTHER = {"t": ("t", "", ("s",) * 3), "status": (r"\rm status", "", ("code",) * 3)}


def _pretty(unit: str) -> str:
    return unit.replace("N m", "N·m").replace("/s2", "/s²")


def _log_field(name: str) -> tuple[str, str, tuple[str, ...]]:
    """(symbol, subscript, unit of each component) of a log field."""
    if name in _OTHER:
        return _OTHER[name]
    symbol, sub = SYMBOLS.get(name, (r"\rm " + name.replace("_", r"\_"), ""))
    units = tuple(_pretty(u.strip()) for u in LOG_TABLE[name][0].split(","))
    return symbol, sub, units


LOG_FIELDS = tuple(LOG_TABLE) + tuple(_OTHER)
# Component names in the subscript: x, y, psi for positions, u, v, r for velocities, else 1-3.
COMPONENTS = {
    "eta": ("x", "y", r"\psi"),
    "eta_d": ("x", "y", r"\psi"),
    "nu": ("u", "v", "r"),
    "eta_hat": ("x", "y", r"\psi"),
    "nu_hat": ("u", "v", "r"),
}


def _tex(symbol: str, sub: str) -> str:
    return f"${symbol}_{{{sub}}}$" if sub else f"${symbol}$"


# Sweep fields (shipbs.sweep.FIELDS) that are not log fields.
FIELDS = {
    "k1": r"gain $k_1$",
    "k2": r"gain $k_2$",
    "s1": r"gain $s_1$",
    "s2": r"gain $s_2$",
    "gamma": r"exponent $\gamma$",
    "rho1": r"gain $\rho_1$",
    "rho2": r"gain $\rho_2$",
    "kappa1": r"FTDO gain $\kappa_1$",
    "kappa2": r"FTDO gain $\kappa_2$",
    "l1": r"filter gain $l_1$",
    "l2": r"filter gain $l_2$",
    "dt": r"sample period $h$ [s]",
    "substeps": "plant substeps per sample",
    "duration": "duration [s]",
    "noise_std": "measurement noise std",
    "seed": "noise seed",
    "noise_generator": "noise generator",
    "decimation": "log decimation",
    "disturbance_scale": "disturbance scale factor",
    "plant_M_scale": r"plant $M$ scale factor",
    "plant_D_scale": r"plant damping scale factor",
    "magnitude_limit": "actuator limit [N, N·m]",
    "rate_limit": "actuator rate limit [N/s, N·m/s]",
    "bandwidth": r"command-filter bandwidth $\omega$ [rad/s]",
    "saturation_aware": "saturation-aware law",
    "beta_max": r"command-filter limit $|\beta|$",
    "beta_rate_max": r"command-filter limit $|\dot\beta|$",
    "actuators": "through CyberShip II's actuators",
    "allocator": "thrust allocator",
    "los_method": "guidance law (LOS, ILOS, ALOS)",
    "los_lookahead": r"lookahead $\Delta$ [m]",
    "los_kappa": r"ILOS gain $\kappa$",
    "los_gamma": r"ALOS gain $\gamma$",
    "los_acceptance_radius": "circle of acceptance [m]",
    "los_along_track_switching": "switch legs along track",
    "wall_s": "wall time per run [s]",
    "eta0_x": r"initial $x$ [m]",
    "eta0_y": r"initial $y$ [m]",
    "eta0_psi": r"initial $\psi$ [rad]",
    "nu0_u": r"initial $u$ [m/s]",
    "nu0_v": r"initial $v$ [m/s]",
    "nu0_r": r"initial $r$ [rad/s]",
    "estimator": "state estimator",
    "pose_rate": "pose sensor rate [Hz]",
    "pose_noise_std": "pose noise std [m, rad]",
    "pose_delay": "pose delay [samples]",
    "pose_dropout_period": "dropout period [s]",
    "pose_dropout_duration": "dropout length [s]",
    "pose_dropout_start": "first dropout [s]",
    "ekf_q_b": r"EKF $q_b$ [N²/s]",
    "observer_bandwidth": r"observer bandwidth $\omega$ [rad/s]",
    # the noise options (docs/noise.md)
    "filter_kind": "command filter",
    "derivative": r"filter output for $\dot\beta$",
    "linear_zone1": r"linear zone of sig$^\gamma(\omega_1)$",
    "linear_zone2": r"linear zone of sig$^\gamma(\omega_2)$",
    "adaptive_zone_gain": "zone / measured noise",
    "adaptive_zone_max_sigma": "declared noise std (zone cap)",
    "noise_time_constant": "noise estimate time constant [s]",
    "adaptive_zone_filter_gain": "filter zone / alpha noise",
    "schedule_time": "filter gain schedule time [s]",
    "max_period": "largest accepted sample period [s]",
    "l1_initial": r"initial filter gain $l_1$",
    "l2_initial": r"initial filter gain $l_2$",
    "lipschitz": r"filter Lipschitz bound $L$",
    "omega": r"linear filter $\omega$ [rad/s]",
    "zeta": r"linear filter $\zeta$",
    "noise_position": "position noise std [m]",
    "noise_heading": "heading noise std [rad]",
    "noise_velocity": "velocity noise std [m/s]",
    "noise_yaw_rate": "yaw-rate noise std [rad/s]",
}
_VECTOR_FIELDS = {
    "eta0": ("initial", ("x [m]", "y [m]", r"$\psi$ [rad]")),
    "nu0": ("initial", ("u [m/s]", "v [m/s]", "r [rad/s]")),
}

# Metric columns of shipbs.metrics.summarize; {a} is the after-time.
_METRICS = [
    (r"(rms|max)_pos_after(.+)s_m", lambda m: f"{_stat(m[1])} position error after {m[2]} s [m]"),
    (r"(rms|max)_psi_after(.+)s_rad", lambda m: f"{_stat(m[1])} heading error after {m[2]} s [rad]"),
    (r"(rms|max)_pos_m", lambda m: f"{_stat(m[1])} position error [m]"),
    (r"(rms|max)_psi_rad", lambda m: f"{_stat(m[1])} heading error [rad]"),
    (r"settle_pos_(.+)_s", lambda m: f"position error < {m[1]} m from [s]"),
    (r"settle_psi_(.+)_s", lambda m: f"heading error < {m[1]} rad from [s]"),
    (r"peak_tau(\d)", lambda m: rf"peak $|\tau_{m[1]}|$ [{_log_field('tau')[2][int(m[1]) - 1]}]"),
    (r"tv_tau(\d)_per_s", lambda m: rf"total variation of $\tau_{m[1]}$ [{_log_field('tau')[2][int(m[1]) - 1]}/s]"),
    (r"energy_N2s", lambda m: r"control energy $\int|\tau|^2 dt$ [N²s]"),
    (r"rms_d_err(\d)_after(.+)s", lambda m: rf"RMS $d_{m[1]} - \hat d_{m[1]}$ after {m[2]} s"),
    (r"n_(.+)", lambda m: m[1].replace("_", " ").replace("non finite", "non-finite") + " samples"),
]


def _struct_field_label(name: str) -> str:
    """A sweep field read from a C++ field list (shipbs.struct_fields.STRUCT_FIELDS): its path in
    words and the unit of its documentation ("current speed [m/s]")."""
    if name not in STRUCT_FIELDS:
        return ""
    struct, path = STRUCT_FIELDS[name]
    unit = re.search(r"\[[^\]]*\]", getattr(struct, path[-1]).__doc__ or "")
    words = name.replace("_", " ").replace("p0 ", "initial P ").replace("ekf ", "EKF ")
    return f"{words} {unit[0]}" if unit else words


def _stat(s: str) -> str:
    return "RMS" if s == "rms" else "max"


def label(name: str) -> str:
    """A human label with unit for a log field, a component, a sweep field or a metric."""
    if name in LOG_FIELDS:
        symbol, sub, units = _log_field(name)
        return f"{_tex(symbol, sub)} [{', '.join(dict.fromkeys(units))}]"
    m = re.fullmatch(r"(.+)_([012])", name)
    if m and m[1] in LOG_FIELDS:
        symbol, sub, units = _log_field(m[1])
        i = int(m[2])
        part = COMPONENTS.get(m[1], ("1", "2", "3"))[i]
        return f"{_tex(symbol, f'{sub},{part}' if sub else part)} [{units[i]}]"
    if m and m[1] in _VECTOR_FIELDS:
        what, parts = _VECTOR_FIELDS[m[1]]
        return f"{what} {parts[int(m[2])]}"
    if name in FIELDS:
        return FIELDS[name]
    struct_label = _struct_field_label(name)
    if struct_label:
        return struct_label
    for pattern, text in _METRICS:
        mm = re.fullmatch(pattern, name)
        if mm:
            return text(mm)
    return name
