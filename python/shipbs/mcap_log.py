"""MCAP recordings of a run (ros2 bag's format, opened by Foxglove and ``ros2 bag``; no ROS needed).

A file holds two views of the same run, every message stamped with simulation time (the MCAP
log and publish times and the headers' stamps, in ns):

- standard ROS 2 messages for the field's tools (``TYPED_TOPICS``: the vessel's, the
  reference's and the estimate's odometry, the wrenches, the status, the actuator commands),
  at most ``rate`` Hz;
- every logged row, exactly: ``/shipbs/log``, std_msgs/Float64MultiArray blocks of
  ``BLOCK_ROWS`` rows x the columns (named in the ``shipbs`` metadata record), from which
  ``read_mcap`` gives the arrays back bit for bit.

The pose is shipbs's (x north, y east, psi about down: Fossen's NED), written as it is (no
conversion to ENU): ``psi`` is the yaw of the quaternion about z; the velocities are body-fixed,
in the child frame, as nav_msgs/Odometry asks.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping, Optional, Union

import numpy as np

from . import cdr
from .files import atomic_open

if TYPE_CHECKING:
    from .results import SimulationResult

PathLike = Union[str, Path]
LOG_TOPIC = "/shipbs/log"
BLOCK_ROWS = 1000
METADATA = "shipbs"
WORLD_FRAME, BODY_FRAME = "world_ned", "base_link"
# topic -> (message type, the logged arrays it carries (pose, velocity) or (wrench,), what it is)
TYPED_TOPICS: dict[str, tuple[str, tuple[str, ...], str]] = {
    "/shipbs/odom": ("nav_msgs/Odometry", ("eta", "nu"), "the vessel: pose and body velocity"),
    "/shipbs/reference": ("nav_msgs/Odometry", ("eta_d",), "the reference pose eta_d"),
    "/shipbs/estimate": ("nav_msgs/Odometry", ("eta_hat", "nu_hat"), "what the controller used (estimate)"),
    "/shipbs/wrench": ("geometry_msgs/WrenchStamped", ("tau",), "the command after limits"),
    "/shipbs/wrench_demand": ("geometry_msgs/WrenchStamped", ("tau_demand",), "the law's command before limits"),
    "/shipbs/wrench_applied": (
        "geometry_msgs/WrenchStamped",
        ("tau_applied",),
        "what the plant received (the actuators' delivered wrench)",
    ),
    "/shipbs/disturbance": ("geometry_msgs/WrenchStamped", ("d",), "the true disturbance"),
    "/shipbs/disturbance_estimate": ("geometry_msgs/WrenchStamped", ("d_hat",), "the FTDO's estimate"),
    "/shipbs/estimate/disturbance": ("geometry_msgs/WrenchStamped", ("d_est",), "the state estimator's estimate"),
    "/shipbs/status": ("std_msgs/Int32", ("status",), "the Status code of the sample"),
    # The actuator commands (runs through the actuators): one std_msgs/Float64MultiArray of the
    # field's columns a message, in the log's units (rev/s, rad), its dimension labelled with the
    # field's name. Not sensor_msgs/JointState: that would split rudders (position, rad) from
    # propellers (velocity, rad/s, so rev/s x 2 pi: no longer the logged numbers).
    "/shipbs/actuators/propeller_speed": (
        "std_msgs/Float64MultiArray",
        ("propeller_speed",),
        "main propeller speed commands [n1, n2], rev/s",
    ),
    "/shipbs/actuators/rudder_angle": (
        "std_msgs/Float64MultiArray",
        ("rudder_angle",),
        "rudder angle commands [delta1, delta2], rad",
    ),
    "/shipbs/actuators/tunnel_thruster": (
        "std_msgs/Float64MultiArray",
        ("tunnel_thruster",),
        "bow tunnel thruster speed command [n3], rev/s",
    ),
}


def stamp_ns(t: np.ndarray) -> np.ndarray:
    """Simulation times [s] as int64 ns (rounded)."""
    return np.round(np.asarray(t, dtype=np.float64) * 1e9).astype(np.int64)


def _header(ns: np.ndarray, prefix: str = "header.") -> dict[str, np.ndarray]:
    return {prefix + "stamp.sec": ns // 1_000_000_000, prefix + "stamp.nanosec": ns % 1_000_000_000}


def odometry_values(ns: np.ndarray, eta: np.ndarray, nu: Optional[np.ndarray]) -> dict[str, np.ndarray]:
    """nav_msgs/Odometry fields of poses eta (N, 3) and body velocities nu (N, 3) or None."""
    v = _header(ns)
    v["pose.pose.position.x"], v["pose.pose.position.y"] = eta[:, 0], eta[:, 1]
    v["pose.pose.orientation.z"], v["pose.pose.orientation.w"] = np.sin(eta[:, 2] / 2), np.cos(eta[:, 2] / 2)
    if nu is not None:
        v["twist.twist.linear.x"], v["twist.twist.linear.y"], v["twist.twist.angular.z"] = nu[:, 0], nu[:, 1], nu[:, 2]
    return v


def wrench_values(ns: np.ndarray, tau: np.ndarray) -> dict[str, np.ndarray]:
    """geometry_msgs/WrenchStamped fields of (N, 3) wrenches [X, Y, N]."""
    v = _header(ns)
    v["wrench.force.x"], v["wrench.force.y"], v["wrench.torque.z"] = tau[:, 0], tau[:, 1], tau[:, 2]
    return v


def yaw(qz: np.ndarray, qw: np.ndarray) -> np.ndarray:
    """The heading of a quaternion that turns about z only."""
    return 2.0 * np.arctan2(qz, qw)


_STRINGS = {
    "nav_msgs/Odometry": {"header.frame_id": WORLD_FRAME, "child_frame_id": BODY_FRAME},
    "geometry_msgs/WrenchStamped": {"header.frame_id": BODY_FRAME},
}


def _columns(arrays: Mapping[str, Any]) -> tuple[int, list[tuple[str, int, str]]]:
    """The rows and the (name, width (0: an (N,) array), dtype) of each logged array: t first,
    then every (N,) or (N, k) array of numbers."""
    t = np.asarray(arrays["t"])
    n = len(t)
    cols = [("t", 0, "float64")]
    for name, a in arrays.items():
        if name == "t" or not isinstance(a, np.ndarray) or a.ndim not in (1, 2) or len(a) != n:
            continue
        if not (np.issubdtype(a.dtype, np.floating) or np.issubdtype(a.dtype, np.integer)):
            continue
        if np.issubdtype(a.dtype, np.integer) and np.any(np.abs(a) > 2**53):
            raise ValueError(f"{name} holds integers beyond 2**53, which float64 cannot hold exactly")
        cols.append((name, 0 if a.ndim == 1 else a.shape[1], a.dtype.str))
    return n, cols


def write_mcap(
    path: PathLike,
    arrays: Mapping[str, Any],
    metadata: Optional[Mapping[str, Any]] = None,
    rate: Optional[float] = 50.0,
) -> Path:
    """Write the logged arrays (``t`` and any (N,) / (N, k) arrays) to an MCAP file, whole or
    not at all. ``metadata`` (JSON-able) is kept in the ``shipbs`` record; ``rate`` [Hz] bounds
    the typed topics (None: every row). Returns the path."""
    from mcap.writer import CompressionType, Writer  # imported on use: shipbs imports fast without it

    if rate is not None and not (isinstance(rate, (int, float)) and math.isfinite(rate) and rate > 0):
        raise ValueError(f"rate must be a number > 0 (Hz) or None, got {rate!r}")
    if "t" not in arrays:
        raise ValueError("arrays needs a 't' array (the simulation times)")
    n, cols = _columns(arrays)
    t = np.asarray(arrays["t"], dtype=np.float64)
    if n and not (np.all(np.isfinite(t)) and t[0] >= 0 and np.all(np.diff(t) >= 0)):
        raise ValueError("t must be finite, >= 0 and non-decreasing (it stamps the messages)")
    table = np.column_stack([np.asarray(arrays[c], dtype=np.float64).reshape(n, -1) for c, _, _ in cols])
    ns = stamp_ns(t)
    meta = {
        "columns": json.dumps(cols),
        "metadata": json.dumps(dict(metadata or {}), default=_jsonable),
    }
    path = Path(path)
    with atomic_open(path, "wb") as f:
        writer = Writer(f, compression=CompressionType.ZSTD)
        writer.start(profile="ros2", library="shipbs")
        schemas: dict[str, int] = {}

        def channel(topic: str, type_name: str) -> int:
            if type_name not in schemas:
                schemas[type_name] = writer.register_schema(type_name, "ros2msg", cdr.schema_text(type_name).encode())
            return writer.register_channel(topic, "cdr", schemas[type_name])

        writer.add_metadata(METADATA, meta)
        log = channel(LOG_TOPIC, "std_msgs/Float64MultiArray")
        for start in range(0, n, BLOCK_ROWS):
            block = table[start : start + BLOCK_ROWS]
            layout = cdr.float64_multiarray(["sample", "column"], block.shape)
            data = layout.encode(1, {"data": block.reshape(1, -1)}).tobytes()
            writer.add_message(log, int(ns[start]), data, int(ns[start]), sequence=start // BLOCK_ROWS)
        rows = _typed_rows(t, rate)
        for topic, (type_name, names, _) in TYPED_TOPICS.items():
            if not all(k in arrays for k in names) or not len(rows):
                continue
            ch = channel(topic, type_name)
            for i, data in zip(rows, _encode_typed(type_name, names, arrays, rows, ns[rows])):
                writer.add_message(ch, int(ns[i]), data, int(ns[i]), sequence=int(i))
        writer.finish()
    return path


def _typed_rows(t: np.ndarray, rate: Optional[float]) -> np.ndarray:
    """The rows of the typed topics: every row, or the first row of each 1/rate period."""
    if rate is None or len(t) == 0:
        return np.arange(len(t))
    bins = np.floor((t - t[0]) * rate + 1e-9).astype(np.int64)
    return np.flatnonzero(np.r_[True, np.diff(bins) > 0])


def _encode_typed(
    type_name: str, names: tuple[str, ...], arrays: Mapping[str, Any], rows: np.ndarray, ns: np.ndarray
) -> list[bytes]:
    a = [np.asarray(arrays[k])[rows] for k in names]
    if type_name == "std_msgs/Float64MultiArray":  # one row of an (N, width) log a message
        block = a[0].astype(float).reshape(len(rows), -1)
        layout = cdr.float64_multiarray([names[0]], block.shape[1:])
        buf = layout.encode(len(rows), {"data": block}).tobytes()
        size = layout.dtype.itemsize
        return [buf[i * size : (i + 1) * size] for i in range(len(rows))]
    layout = cdr.Layout(type_name, _STRINGS.get(type_name))
    if type_name == "nav_msgs/Odometry":
        values = odometry_values(ns, a[0].astype(float), a[1].astype(float) if len(a) > 1 else None)
    elif type_name == "geometry_msgs/WrenchStamped":
        values = wrench_values(ns, a[0].astype(float))
    else:
        values = {"data": a[0]}
    buf = layout.encode(len(rows), values).tobytes()
    size = layout.dtype.itemsize
    return [buf[i * size : (i + 1) * size] for i in range(len(rows))]


def read_mcap_arrays(path: PathLike) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """(arrays, metadata) of a file written by write_mcap: each array exactly as written
    (``status`` as int32), from the ``/shipbs/log`` blocks."""
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        reader = make_reader(f)
        meta = next((m.metadata for m in reader.iter_metadata() if m.name == METADATA), None)
        if meta is None:
            raise ValueError(f"{path} has no '{METADATA}' metadata record: it was not written by shipbs.write_mcap")
        cols = [(str(c), int(w), str(d)) for c, w, d in json.loads(meta["columns"])]
        blocks = []
        for _, _, message in reader.iter_messages(topics=[LOG_TOPIC]):
            _, sizes, data = cdr.decode_float64_multiarray(message.data)
            blocks.append(data.reshape(sizes))
    width = sum(max(w, 1) for _, w, _ in cols)
    table = np.concatenate(blocks) if blocks else np.zeros((0, width))
    if table.shape[1] != width:
        raise ValueError(f"{path}: the log has {table.shape[1]} columns, its metadata names {width}")
    arrays, at = {}, 0
    for name, w, dtype in cols:
        block = table[:, at : at + max(w, 1)]
        at += max(w, 1)
        arrays[name] = (block[:, 0] if w == 0 else block).astype(np.dtype(dtype))
    return arrays, json.loads(meta["metadata"])


def to_mcap(result: "SimulationResult", path: PathLike, rate: Optional[float] = 50.0) -> Path:
    """A SimulationResult as an MCAP file (see the module's text)."""
    meta = {
        "kind": "SimulationResult",
        "controller": result.controller,
        "dt": result.dt,
        "config": result.config,
        "summary": dict(result.summary),
    }
    return write_mcap(path, {k: getattr(result, k) for k in result.fields}, meta, rate)


def _jsonable(x: Any) -> Any:
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    return str(x)
