"""Markdown tables (GitHub-flavoured), as the reports, studies and benchmarks write them: one
definition, so a cell with a ``|`` in it cannot end its cell early anywhere."""

from __future__ import annotations

from typing import Iterable, Sequence


def cell(value: object) -> str:
    """A table cell: a literal | would end the cell, a newline the row."""
    return str(value).replace("|", "\\|").replace("\n", " ")


def table(header: Sequence[object], rows: Iterable[Sequence[object]]) -> str:
    """The header, the rule and one line per row (no trailing newline); each value is str()-ed."""
    lines = ["| " + " | ".join(map(cell, header)) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(map(cell, r)) + " |" for r in rows]
    return "\n".join(lines)
