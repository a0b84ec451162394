"""index.html of `shipbs paper`: the whole reproduction in one self-contained page (figures
embedded as data URIs, the Markdown reports rendered), readable in a browser without the
other files.

The Markdown is the reports' own small subset (headings, paragraphs, GFM tables with ``\\|``
escapes, bullet lists, ``**bold**`` and ```code```), rendered here so that no Markdown
package is needed.
"""

from __future__ import annotations

import base64
import html
import os
import re
from typing import Dict, Iterable, List

from ..files import write_text

STYLE = """body{font-family:system-ui,sans-serif;max-width:72rem;margin:2rem auto;padding:0 1rem;line-height:1.45}
table{border-collapse:collapse;margin:1rem 0;font-size:.85rem}th,td{border:1px solid #bbb;padding:.2rem .4rem;
vertical-align:top}th{background:#eee}figure{margin:1.5rem 0}img{max-width:100%}figcaption{color:#444}"""


def _inline(text: str) -> str:
    out = html.escape(text, quote=False)
    out = re.sub(r"`([^`]+)`", r"<code>\1</code>", out)
    return re.sub(r"\*\*(.+?)\*\*", r"<strong>\1</strong>", out)


def split_row(line: str) -> List[str]:
    """The cells of a GFM table row; ``\\|`` is a literal bar inside a cell."""
    body = line.strip()
    body = body[1:] if body.startswith("|") else body
    body = body[:-1] if body.endswith("|") and not body.endswith("\\|") else body
    return [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", body)]


def _table(lines: List[str]) -> str:
    head, rows = split_row(lines[0]), [split_row(x) for x in lines[2:]]
    out = ["<table>", "<thead><tr>" + "".join(f"<th>{_inline(c)}</th>" for c in head) + "</tr></thead>", "<tbody>"]
    out += ["<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>" for r in rows]
    return "\n".join(out + ["</tbody>", "</table>"])


def markdown(text: str) -> str:
    """HTML of the reports' Markdown subset."""
    blocks: List[str] = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if not line.strip():
            i += 1
        elif line.startswith("#"):
            level = len(line) - len(line.lstrip("#"))
            blocks.append(f"<h{level + 1}>{_inline(line[level:].strip())}</h{level + 1}>")  # h1 is the page's
            i += 1
        elif line.startswith("|"):
            j = i
            while j < len(lines) and lines[j].startswith("|"):
                j += 1
            blocks.append(_table(lines[i:j]))
            i = j
        elif line.startswith("- "):
            items = []
            while i < len(lines) and lines[i].startswith("- "):
                items.append(f"<li>{_inline(lines[i][2:])}</li>")
                i += 1
            blocks.append("<ul>" + "".join(items) + "</ul>")
        else:
            j = i
            while j < len(lines) and lines[j].strip() and not lines[j].startswith(("#", "|", "- ")):
                j += 1
            blocks.append(f"<p>{_inline(' '.join(lines[i:j]))}</p>")
            i = j
    return "\n".join(blocks)


def _figure(path: str, caption: str) -> str:
    with open(path, "rb") as f:
        data = base64.b64encode(f.read()).decode("ascii")
    name = os.path.basename(path)
    return (
        f'<figure id="{html.escape(name)}"><img alt="{html.escape(caption)}" '
        f'src="data:image/png;base64,{data}"><figcaption>{html.escape(caption)} '
        f"(<code>{html.escape(name)}</code>)</figcaption></figure>"
    )


def write_index(out: str, figures: Dict[str, str], reports: Iterable[str], title: str) -> str:
    """Write ``out/index.html`` from the figures {file: caption} and the Markdown reports (file
    names in ``out``, the first one, the summary, on top); returns its path."""
    reports = list(reports)
    parts = [
        f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
        f"<style>{STYLE}</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
    ]
    with open(os.path.join(out, reports[0]), encoding="utf-8") as f:
        parts.append(f'<section id="{reports[0]}">{markdown(f.read())}</section>')
    parts.append('<section id="figures"><h2>Figures</h2>')
    parts += [_figure(os.path.join(out, name), caption) for name, caption in figures.items()]
    parts.append("</section>")
    for name in reports[1:]:
        with open(os.path.join(out, name), encoding="utf-8") as f:
            parts.append(f'<section id="{name}">{markdown(f.read())}</section>')
    parts.append("</body></html>\n")
    return str(write_text(os.path.join(out, "index.html"), "\n".join(parts)))
