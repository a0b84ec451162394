"""`shipbs paper`: the reproduction of the paper's simulation study (SPEC §9).

reproduce  the command: runs every case, writes figures, tables, summary.md, index.html
runs       the run specifications and the reduction of each run to a Trace
claims     the paper's claims, each with a verdict computed from the metrics
figures    the paper's Fig. 3-9 and the extra studies' figures (needs matplotlib)
html       index.html: the reports and figures in one self-contained page
"""

from __future__ import annotations

from .reproduce import FIGURES, REPORTS, TABLES, add_arguments, main, run

__all__ = ["FIGURES", "REPORTS", "TABLES", "add_arguments", "main", "run"]
