"""The beyond-the-paper part of ``shipbs paper --beyond``: the studies of shipbs.studies
(measurement noise, position-only sensing, actuators, missions), each writing its figures and
tables into ``DIR/beyond/<area>/`` and returning a Markdown section; beyond.md collects them."""

from __future__ import annotations

import importlib
import os
from pathlib import Path
from typing import Callable

from ..files import atomic_open

# area -> title; each is the module shipbs.studies.<area> with run(out_dir, quick) -> Markdown.
STUDIES = {
    "noise": "Measurement noise (docs/noise.md)",
    "sensing": "Position-only sensing (docs/sensing.md)",
    "actuators": "Actuators and saturation (docs/actuators.md)",
    "missions": "Missions: guidance, reference models, environment (docs/missions.md)",
    "lab_day": "A day in the lab: every piece at once (docs/lab_day.md)",
}
REPORT = "beyond.md"


def run(out: str, quick: bool, say: Callable[[str], None]) -> str:
    """Run every study into ``out/beyond/<area>/`` and write ``out/beyond.md``; returns its path.
    A section's figure links are made relative to ``out``."""
    parts = [
        "# Beyond the paper\n",
        "Studies of what an autopilot on the water needs (docs/spec.md §11-13)"
        + (", in their quick (reduced) form." if quick else ".")
        + "\n",
    ]
    for area, title in STUDIES.items():
        say(f"shipbs paper: beyond the paper: {area}")
        folder = Path(out) / "beyond" / area
        folder.mkdir(parents=True, exist_ok=True)
        section = importlib.import_module(f"shipbs.studies.{area}").run(folder, quick=quick)
        parts.append(f"## {title}\n\n" + _relink(section, f"beyond/{area}/") + "\n")
    path = os.path.join(out, REPORT)
    with atomic_open(path, "w") as f:
        f.write("\n".join(parts))
    return path


def _relink(markdown: str, prefix: str) -> str:
    """Markdown image links relative to the study's folder, made relative to the paper's."""
    import re

    return re.sub(
        r"!\[([^\]]*)\]\((?!https?:|/)([^)]+)\)", lambda m: f"![{m.group(1)}]({prefix}{m.group(2)})", markdown
    )
