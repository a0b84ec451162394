"""The logged fields of a run, read from the one C++ table (shipbs/sim/log_fields.hpp)."""

from __future__ import annotations

from . import _core

# The (N, 3) logs: name -> (unit, description), from the one C++ table (shipbs/log_fields.hpp).
LOG_FIELDS: dict[str, tuple[str, str]] = {name: (unit, text) for name, unit, text in _core.LOG_FIELDS}
VECTOR_FIELDS: tuple[str, ...] = tuple(LOG_FIELDS)
# (N, 3) logs of a run with a sensor and a state estimator (simulate(sensor=..., estimator=...)):
# what the controller used (eta_hat, nu_hat) and the estimator's own disturbance estimate.
SENSING_LOG_FIELDS: dict[str, tuple[str, str]] = {name: (unit, text) for name, unit, text in _core.SENSING_LOG_FIELDS}
SENSING_FIELDS: tuple[str, ...] = tuple(SENSING_LOG_FIELDS)
# (N, width) logs of a run through the actuators (drive_through_actuators): the autopilot's
# actuator commands [n1, n2], [delta1, delta2], [n3] (SPEC §12).
ACTUATOR_LOG_FIELDS: dict[str, tuple[str, str]] = {
    name: (unit, text) for name, unit, text, _ in _core.ACTUATOR_LOG_FIELDS
}
ACTUATOR_FIELDS: tuple[str, ...] = tuple(ACTUATOR_LOG_FIELDS)
# The columns of each log: 3, but the actuator logs' own widths.
LOG_WIDTHS: dict[str, int] = {
    **{k: 3 for k in VECTOR_FIELDS + SENSING_FIELDS},
    **{name: int(width) for name, _, _, width in _core.ACTUATOR_LOG_FIELDS},
}

__all__ = [
    "ACTUATOR_FIELDS",
    "ACTUATOR_LOG_FIELDS",
    "LOG_FIELDS",
    "LOG_WIDTHS",
    "SENSING_FIELDS",
    "SENSING_LOG_FIELDS",
    "VECTOR_FIELDS",
]
