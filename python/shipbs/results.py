"""SimulationResult: the logged arrays of one closed-loop run, with save/load and CSV."""

from __future__ import annotations

import functools
import json
import math
from pathlib import Path
from typing import Any, Callable, Optional, Sequence, Union

import numpy as np

from . import mcap_log, metrics
from .files import atomic_open
from .log_fields import ACTUATOR_FIELDS, SENSING_FIELDS, VECTOR_FIELDS
from .log_fields import ACTUATOR_LOG_FIELDS as ACTUATOR_LOG_FIELDS
from .log_fields import LOG_FIELDS as LOG_FIELDS  # the log tables, kept importable from here
from .log_fields import SENSING_LOG_FIELDS as SENSING_LOG_FIELDS

ARRAY_FIELDS = ("t",) + VECTOR_FIELDS + ("status",)
_ALL_FIELDS = ("t",) + VECTOR_FIELDS + SENSING_FIELDS + ACTUATOR_FIELDS + ("status",)
# What metrics() and plot() read.
SCORED_FIELDS = ("eta", "eta_d", "tau", "d", "d_hat")
PLOTTED_FIELDS = ("eta", "eta_d", "tau", "d", "d_hat")

PathLike = Union[str, Path]


class RunSummary(dict):
    """Counts of the statuses of a run and whether it stopped early or the plant diverged.

    A dict (``summary["plant_diverged"]``); calling it, ``summary()``, gives a text report.
    """

    def __init__(self, counts: dict, text: Union[str, Callable[[], str]] = "") -> None:
        super().__init__(counts)
        self._text = text  # a callable is evaluated on first use: most runs never print it

    def __call__(self) -> str:
        if callable(self._text):
            self._text = self._text()
        return self._text


class SimulationResult:
    """Arrays t (N,), eta ... omega2 (N, 3) and status (N,) int32 of one run.

    Rows are the controller samples t = k dt (every ``decimation``-th); the state is the
    plant's at t before the sample is applied, tau the command held from t to t + dt.
    The arrays are read-only (a result is a record of a run; ``.copy()`` one to change it).
    """

    # t (N,), status (N,) int32 and each logged field of VECTOR_FIELDS (N, 3) are attributes.

    def __init__(
        self, arrays: dict[str, np.ndarray], controller: str, dt: float, config: dict[str, Any], counts: dict[str, Any]
    ) -> None:
        missing = [k for k in ("t", "status") if k not in arrays]
        if missing:
            raise ValueError(f"arrays is missing {missing}")
        # The fields this run logged (simulate(fields=...) may keep fewer).
        self.fields = tuple(k for k in _ALL_FIELDS if k in arrays)
        for k in self.fields:
            # A read-only view: the caller's array keeps its own flags.
            a = np.asarray(arrays[k], dtype=np.int32 if k == "status" else np.float64).view()
            a.flags.writeable = False
            setattr(self, k, a)
        self.controller = str(controller)
        self.dt = float(dt)
        self.config = dict(config)
        # The text is built on first use from the arrays, never from self: a bound method here
        # would make a reference cycle that keeps every discarded 115 MB result alive until
        # the cyclic garbage collector runs (and each new run pay for fresh memory).
        logged = {k: getattr(self, k) for k in self.fields}
        self.summary = RunSummary(counts, functools.partial(_summary_text, self.controller, self.dt, logged, counts))

    def __getattr__(self, name: str) -> Any:  # only reached for attributes not set
        if name in _ALL_FIELDS:
            raise AttributeError(
                f"{name} was not logged in this run: simulate(..., fields=[...]) "
                f"kept {', '.join(self.__dict__.get('fields', ()))}"
            )
        raise AttributeError(name)

    # -- metrics used by the summary and the CLI
    def metrics(self, after: float = 20.0) -> dict[str, float]:
        """Scores over t >= after (position error in m, heading in rad, forces in N);
        peak |tau| is taken over t >= 5 s. ValueError if no sample has t >= after, or if
        the run did not log the arrays the scores need."""
        self._require(SCORED_FIELDS, "metrics()")
        end = float(self.t[-1]) if len(self.t) else math.nan
        if not end >= after:
            raise ValueError(
                f"metrics(after={after!r}): the run ends at t = {end:g} s, so no sample has "
                f"t >= {after!r}; give after <= {end:g}"
            )
        return metrics.headline({k: getattr(self, k) for k in self.fields}, after)

    def _require(self, names: Sequence[str], what: str) -> None:
        missing = [k for k in names if k not in self.fields]
        if missing:
            raise ValueError(
                f"{what} needs {', '.join(missing)}, which this run did not log "
                f"(simulate(..., fields=[...]) kept {', '.join(self.fields)})"
            )

    # -- a quick look
    def plot(self, path: Optional[PathLike] = None):
        """A figure of the run: the path in the plane with the reference, the position and
        heading errors, tau, and d with d_hat. Returns the matplotlib Figure (written to
        ``path`` too when given); needs matplotlib."""
        self._require(PLOTTED_FIELDS, "plot()")
        from .quicklook import plot_result  # matplotlib is optional: imported on use

        return plot_result(self, path)

    def to_pandas(self):
        """The logged arrays as a pandas DataFrame indexed by t, with the columns of to_csv
        (eta_0, eta_1, eta_2, nu_0, ..., status); ImportError saying how to install pandas."""
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError("SimulationResult.to_pandas needs pandas (pip install pandas)") from e
        names, columns = csv_columns(self)
        frame = pd.DataFrame(dict(zip(names[1:], columns[1:])), index=pd.Index(self.t, name="t"))
        return frame

    def __repr__(self) -> str:
        s = self.summary
        end = self.t[-1] if len(self.t) else 0.0
        flag = " diverged" if s.get("plant_diverged") else ""
        return (
            f"<SimulationResult {self.controller} rows={len(self.t)} t_end={end:g} dt={self.dt:g} "
            f"errors={self.error_count()}"
            f"{flag}>"
        )

    def error_count(self) -> int:
        """Samples with an error status (every negative Status of the bound enum)."""
        return sum(int(self.summary.get(name, 0)) for code, name in metrics.STATUS_NAMES.items() if code < 0)

    def __str__(self) -> str:
        return self.summary()

    def __len__(self) -> int:
        return len(self.t)

    # -- persistence
    def save(self, path: PathLike) -> Path:
        """Write all arrays and the metadata to a compressed .npz file; returns the path."""
        path = npz_path(path)
        meta = {"controller": self.controller, "dt": self.dt, "config": self.config, "summary": dict(self.summary)}
        with atomic_open(path, "wb") as f:
            np.savez_compressed(
                f, **{k: getattr(self, k) for k in self.fields}, _meta=np.array(json.dumps(meta, default=jsonable))
            )
        return path

    @classmethod
    def load(cls, path: PathLike) -> "SimulationResult":
        """Read a file written by save(); ValueError for any other .npz file."""
        with np.load(Path(path), allow_pickle=False) as f:
            if "_meta" not in f.files or not {"t", "status"} <= set(f.files):
                raise ValueError(
                    f"{path} was not written by SimulationResult.save (it holds "
                    f"{', '.join(f.files) or 'nothing'}; expected _meta, t, status, ...)"
                )
            meta = json.loads(str(f["_meta"]))
            arrays = {k: f[k] for k in _ALL_FIELDS if k in f.files}
        return cls(arrays, meta["controller"], meta["dt"], meta["config"], meta["summary"])

    def to_mcap(self, path: PathLike, rate: Optional[float] = 50.0) -> Path:
        """Write the run as an MCAP file (ROS 2 messages stamped with simulation time, opened by
        Foxglove and ros2 bag; docs/onboard.md): the typed topics at most ``rate`` Hz (None:
        every row), and every row exactly, so that shipbs.read_mcap gives this result back bit
        for bit. Needs the ``mcap`` package. Returns the path."""
        return mcap_log.to_mcap(self, path, rate)

    def to_csv(self, path: PathLike) -> Path:
        """One row per sample: t, eta_x, eta_y, eta_psi, nu_u, ... , status (header line first)."""
        path = Path(path)
        header, columns = csv_columns(self)
        table = np.column_stack(columns)
        fmt = ["%.17g"] * (table.shape[1] - 1) + ["%d"]
        with atomic_open(path, "w") as f:
            np.savetxt(f, table, delimiter=",", header=",".join(header), comments="", fmt=fmt)
        return path


def csv_columns(r: SimulationResult) -> tuple[list[str], list[np.ndarray]]:
    """Column names and 1-D columns of a result: t, eta_0 .. eta_2, nu_0 .., status (an
    actuator log has its own width: propeller_speed_0, propeller_speed_1, ...)."""
    names, columns = ["t"], [r.t]
    for k in VECTOR_FIELDS + SENSING_FIELDS + ACTUATOR_FIELDS:
        if k in r.fields:
            a = getattr(r, k)
            names += [f"{k}_{i}" for i in range(a.shape[1])]
            columns += [a[:, i] for i in range(a.shape[1])]
    return names + ["status"], columns + [r.status]


def npz_path(path: PathLike) -> Path:
    """The file numpy.savez writes for ``path``: ``.npz`` is appended when missing."""
    path = Path(path)
    return path if path.suffix == ".npz" else path.with_name(path.name + ".npz")


def _summary_text(controller: str, dt: float, a: dict[str, np.ndarray], s: dict[str, Any]) -> str:
    t = a["t"]
    lines = [f"{controller}: {len(t)} rows, t = 0 .. {t[-1] if len(t) else 0:g} s, dt = {dt:g} s"]
    # the status counts, named as the bound Status enum
    lines.append("status: " + ", ".join(f"{k} {s[k]}" for k in metrics.STATUS_NAMES.values() if k in s))
    if s.get("plant_diverged"):
        lines.append("PLANT DIVERGED")
    elif s.get("stopped_early"):
        lines.append("stopped early")
    if len(t) and t[-1] > 20.0 and {"eta", "eta_d", "d", "d_hat", "tau"} <= set(a):
        m = metrics.headline(a, 20.0)
        lines.append(
            f"after 20 s: max position error {m['max_position_error']:.3g} m, "
            f"max heading error {m['max_heading_error']:.3g} rad, "
            f"max RMS(d - d_hat) {m['rms_d_error']:.3g}"
        )
        lines.append(f"peak |tau| after 5 s: {m['peak_abs_tau_after_5s']:.4g}")
    return "\n".join(lines)


def jsonable(x: Any) -> Any:
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    return str(x)


def read_mcap(path: PathLike) -> SimulationResult:
    """The SimulationResult of a file written by SimulationResult.to_mcap, bit for bit."""
    arrays, meta = mcap_log.read_mcap_arrays(path)
    if meta.get("kind") != "SimulationResult":
        raise ValueError(f"{path} holds no SimulationResult (use shipbs.mcap_log.read_mcap_arrays for its arrays)")
    return SimulationResult(arrays, meta["controller"], meta["dt"], meta["config"], meta["summary"])
