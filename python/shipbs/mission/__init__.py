"""Missions (SPEC §13): a route, guidance, an environment and a controller in one TOML file.

    result = shipbs.mission.run_file("examples/missions/path_following.toml")
    result.metrics, result.save(out_dir)

`shipbs run FILE.toml` runs a file and writes its result and mission figure.
"""

from __future__ import annotations

from .config import MissionConfig, load
from .runner import MissionResult, cross_track_error, run, run_file

__all__ = ["MissionConfig", "MissionResult", "cross_track_error", "load", "run", "run_file"]
