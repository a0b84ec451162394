"""The layer gate: the C++ areas include only the areas below them, the Python package's
modules import only their own layer or the layers below, and nothing forms a cycle.

C++: reads every #include "shipbs/<area>/..." and "detail/..." in cpp/include and cpp/src, maps
each file to its area (its folder) and checks the area graph against LAYERS.
Python: reads every import of a shipbs module in python/shipbs (the deferred ones inside
functions too: they run, so they count), maps each module to its layer (PY_LAYERS) and checks
that no import goes up a layer and that the module graph has no cycle. Not read: imports of
other packages (deferring an optional one, matplotlib, pandas, mcap, rclpy, is what a deferred
import is for) and `if TYPE_CHECKING:` blocks (never run).
Run by scripts/test.sh and tests/test_layers.py; `--mermaid` prints the C++ drawing in
docs/architecture.md, `--mermaid-python` the Python one.
Usage: python3 scripts/check_layers.py [--mermaid | --mermaid-python]
"""

from __future__ import annotations

import ast
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent

# Each area with the areas it may include (besides itself), bottom layer first. "core" is the
# vocabulary (types, statuses, parameter checks); "detail" the numerical helpers that public
# headers need (cpp/include/shipbs/detail) or several areas share (cpp/src/detail); "model" the
# vessel model (1) and the reference and disturbance interfaces.
BASE = {"core", "detail", "model"}
LAYERS: dict[str, set[str]] = {
    "core": set(),
    "detail": {"core"},
    "model": {"core", "detail"},
    "sea": BASE,
    "plant": BASE | {"sea"},
    "control": BASE,
    "actuation": BASE,
    "guidance": BASE,
    "sensing": BASE | {"plant"},
    "autopilot": BASE | {"sea", "plant", "control", "actuation", "guidance", "sensing"},
    "sim": BASE | {"sea", "plant", "control", "actuation", "guidance", "sensing", "autopilot"},
}

# "shipbs/<area>/x.hpp" is a public header; "<area>/x.hpp" a header private to the library
# (cpp/src/<area>/x.hpp), which no public header may include (it is not installed). An area may
# have slot folders (control/laws/): their files belong to the area.
INCLUDE = re.compile(r'^\s*#\s*include\s+"(shipbs/)?([a-z_]+)/(?:[a-z0-9_]+/)*[a-z0-9_]+\.hpp"', re.M)


def area_of(path: pathlib.Path) -> str | None:
    """The area of a library file: the first folder under cpp/include/shipbs or cpp/src."""
    rel = path.relative_to(ROOT / "cpp")
    parts = rel.parts[2:] if rel.parts[0] == "include" else rel.parts[1:]
    return parts[0] if len(parts) >= 2 else None


def area_graph() -> tuple[dict[str, set[str]], list[str]]:
    """The areas' include arrows, and every file that is not in an area folder."""
    graph: dict[str, set[str]] = {area: set() for area in LAYERS}
    loose: list[str] = []
    for path in sorted((ROOT / "cpp").rglob("*.[ch]pp")):
        area = area_of(path)
        if area is None:
            if path.name != "shipbs.hpp" and path.parent.name != "shipbs":
                loose.append(str(path.relative_to(ROOT)))
            continue
        if area not in graph:
            loose.append(str(path.relative_to(ROOT)))
            continue
        for match in INCLUDE.finditer(path.read_text()):
            public, target = match.group(1), match.group(2)
            if not public and path.is_relative_to(ROOT / "cpp/include"):
                loose.append(f"{path.relative_to(ROOT)}: a public header includes the private {match.group(0)}")
            if target != area:
                graph[area].add(target)
    return graph, loose


def violations(graph: dict[str, set[str]]) -> list[str]:
    return [
        f"{area} includes {target}: not below it in scripts/check_layers.py LAYERS"
        for area, targets in graph.items()
        for target in sorted(targets - LAYERS.get(area, set()))
    ]


def cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of the graph, if it has one (depth-first search)."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt) :] + [nxt]
            if nxt not in state and (found := visit(nxt)):
                return found
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state and (found := visit(node)):
            return found
    return None


def mermaid(graph: dict[str, set[str]]) -> str:
    """The area graph without the arrows implied by others (a transitive reduction)."""

    def reach(node: str, seen: set[str]) -> set[str]:
        for nxt in graph[node]:
            if nxt not in seen:
                seen.add(nxt)
                reach(nxt, seen)
        return seen

    lines = ["flowchart BT"]
    for area in graph:
        for target in sorted(graph[area]):
            implied = any(target in reach(other, set()) for other in graph[area] if other != target)
            if not implied:
                lines.append(f"    {area} --> {target}")
    return "\n".join(lines)


# -- the Python package ---------------------------------------------------------------------

PACKAGE = ROOT / "python" / "shipbs"
# The layers of the Python package, bottom first: a module may import modules of its own layer
# and of the layers below it. A module belongs to the first layer with a prefix that names it
# or a package holding it ("shipbs.sweep" holds shipbs.sweep.fields).
PY_LAYERS: dict[str, tuple[str, ...]] = {
    # the extension and helpers that know nothing of a run
    "base": ("shipbs._core", "shipbs.files", "shipbs.cdr", "shipbs.arguments", "shipbs.markdown"),
    # vocabularies read from the C++ tables: noise, logs, struct fields, metrics, sensing, labels
    "tables": (
        "shipbs.noise",
        "shipbs.log_fields",
        "shipbs.struct_fields",
        "shipbs.metrics",
        "shipbs.sensing",
        "shipbs.labels",
    ),
    # what describes a run, and the views of a run's arrays (plots, MCAP)
    "descriptions": ("shipbs.scenario", "shipbs.actuators", "shipbs.quicklook", "shipbs.mcap_log"),
    "results": ("shipbs.results",),
    "simulation": ("shipbs.run_spec", "shipbs.simulation"),
    # what runs many simulations or talks to the outside
    "runners": ("shipbs.sweep", "shipbs.mission", "shipbs.studies", "shipbs.paper", "shipbs.ros"),
    # the package's face: the public names and the command line
    "entry": ("shipbs.__main__", "shipbs.cli", "shipbs"),
}


def module_of(path: pathlib.Path, package: pathlib.Path = PACKAGE) -> str:
    """The dotted name of a file of the package ("shipbs.sweep.fields")."""
    parts = list(path.relative_to(package.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def layer_of(module: str) -> str | None:
    for layer, prefixes in PY_LAYERS.items():
        if any(module == p or module.startswith(p + ".") for p in prefixes if p != "shipbs"):
            return layer
    return next((layer for layer, prefixes in PY_LAYERS.items() if module in prefixes), None)


def _is_type_checking(node: ast.If) -> bool:
    return "TYPE_CHECKING" in ast.unparse(node.test)


def imports_in(source: str, module: str, is_package: bool) -> list[tuple[str, int]]:
    """(imported name, line) of every shipbs import a module runs, the deferred ones inside
    functions included, `if TYPE_CHECKING:` blocks left out. A name is the module or, for
    `from m import x`, "m.x" (resolved to a module by the caller)."""
    package = module if is_package else module.rpartition(".")[0]
    found: list[tuple[str, int]] = []

    def visit(node: ast.AST) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _is_type_checking(child):
                for c in child.orelse:
                    visit_one(c)
                continue
            visit_one(child)

    def visit_one(node: ast.AST) -> None:
        if isinstance(node, ast.Import):
            found.extend((a.name, node.lineno) for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            found.extend((f"{target}.{a.name}", node.lineno) for a in node.names)
        else:
            visit(node)

    visit(ast.parse(source))
    return [(name, line) for name, line in found if name.split(".")[0] == "shipbs"]


def module_graph(package: pathlib.Path = PACKAGE) -> dict[str, dict[str, int]]:
    """{module: {imported module: first line}} of the package (shipbs._core included as a leaf)."""
    files = {module_of(p, package): p for p in sorted(package.rglob("*.py"))}
    known = set(files) | {"shipbs._core"}

    def resolve(name: str) -> str:
        while name and name not in known:
            name = name.rpartition(".")[0]
        return name

    graph: dict[str, dict[str, int]] = {m: {} for m in sorted(known)}
    for module, path in files.items():
        for name, line in imports_in(path.read_text(), module, path.name == "__init__.py"):
            target = resolve(name)
            if target and target != module:
                graph[module].setdefault(target, line)
    return graph


def module_violations(graph: dict[str, dict[str, int]]) -> list[str]:
    order = list(PY_LAYERS)
    problems = []
    for module, targets in graph.items():
        layer = layer_of(module)
        if layer is None:
            problems.append(f"{module}: in no layer of scripts/check_layers.py PY_LAYERS")
            continue
        for target, line in sorted(targets.items()):
            up = layer_of(target)
            if up is not None and order.index(up) > order.index(layer):
                problems.append(
                    f"{module} (layer {layer}) imports {target} (layer {up}) at line {line}: an import up a layer"
                )
    return problems


def layer_mermaid(graph: dict[str, dict[str, int]]) -> str:
    """The Python layers and which layer imports which (arrows implied by others left out)."""
    arrows = {layer: set() for layer in PY_LAYERS}
    for module, targets in graph.items():
        for target in targets:
            a, b = layer_of(module), layer_of(target)
            if a and b and a != b:
                arrows[a].add(b)
    lines = ["flowchart BT"]
    for layer, prefixes in PY_LAYERS.items():
        names = ", ".join(p.removeprefix("shipbs.") for p in prefixes)
        lines.append(f'    {layer}["{layer}: {names}"]')
    return "\n".join(lines + mermaid(arrows).splitlines()[1:])


def main() -> int:
    graph, loose = area_graph()
    modules = module_graph()
    if "--mermaid" in sys.argv[1:]:
        print(mermaid(graph))
        return 0
    if "--mermaid-python" in sys.argv[1:]:
        print(layer_mermaid(modules))
        return 0
    problems = violations(graph) + [f"{path}: not in an area folder" if " " not in path else path for path in loose]
    if found := cycle(graph):
        problems.append("cycle: " + " -> ".join(found))
    problems += module_violations(modules)
    if found := cycle({m: set(t) for m, t in modules.items()}):
        problems.append("import cycle: " + " -> ".join(found))
    for problem in problems:
        print(f"check_layers: {problem}", file=sys.stderr)
    if not problems:
        arrows = sum(len(targets) for targets in graph.values())
        imports = sum(len(targets) for targets in modules.values())
        print(f"check_layers: {len(graph)} areas, {arrows} include arrows between them, no cycle, none upward")
        print(
            f"check_layers: {len(modules)} Python modules in {len(PY_LAYERS)} layers, {imports} imports "
            "between them, no cycle, none upward"
        )
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
