"""The layer gate (scripts/check_layers.py): the tree's areas include only the areas below them."""

import importlib.util
import pathlib
import subprocess
import sys

SCRIPT = pathlib.Path(__file__).resolve().parent.parent / "scripts" / "check_layers.py"
spec = importlib.util.spec_from_file_location("check_layers", SCRIPT)
assert spec is not None and spec.loader is not None
check_layers = importlib.util.module_from_spec(spec)
spec.loader.exec_module(check_layers)


def test_the_tree_passes_the_gate():
    done = subprocess.run([sys.executable, str(SCRIPT)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "no cycle, none upward" in done.stdout


def test_every_library_file_is_in_a_declared_area():
    graph, loose = check_layers.area_graph()
    assert loose == []
    folders = {p.name for p in (SCRIPT.parent.parent / "cpp/include/shipbs").iterdir() if p.is_dir()}
    assert folders <= set(check_layers.LAYERS)


def test_an_upward_include_is_reported():
    graph = {area: set() for area in check_layers.LAYERS}
    graph["control"] = {"sim"}
    assert check_layers.violations(graph) == ["control includes sim: not below it in scripts/check_layers.py LAYERS"]


def test_a_cycle_is_found():
    assert check_layers.cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert check_layers.cycle({"a": {"b"}, "b": set()}) is None


def test_the_drawing_leaves_out_implied_arrows():
    drawing = check_layers.mermaid(check_layers.area_graph()[0])
    assert "sim --> core" not in drawing  # implied through every area below sim
    assert "detail --> core" in drawing


# -- the Python package's module layers (PY_LAYERS) -------------------------------------------


def _package(tmp_path, files):
    """A throwaway package named shipbs with the given {relative path: source}."""
    root = tmp_path / "shipbs"
    for rel, source in {"__init__.py": "", **files}.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(source)
    return root


def test_the_package_modules_are_each_in_a_layer():
    graph = check_layers.module_graph()
    assert "shipbs.simulation" in graph and "shipbs.sweep.fields" in graph
    assert [m for m in graph if check_layers.layer_of(m) is None] == []


def test_an_upward_import_is_reported_even_inside_a_function(tmp_path):
    root = _package(
        tmp_path,
        {
            "scenario.py": "def robust():\n    from .simulation import noise_per_signal\n",
            "simulation.py": "",
        },
    )
    graph = check_layers.module_graph(root)
    assert graph["shipbs.scenario"] == {"shipbs.simulation": 2}
    assert check_layers.module_violations(graph) == [
        "shipbs.scenario (layer descriptions) imports shipbs.simulation (layer simulation) at line 2: "
        "an import up a layer"
    ]


def test_a_python_import_cycle_is_found(tmp_path):
    # scenario -> noise (down) and noise -> metrics (same layer) -> noise: a cycle within a layer.
    root = _package(
        tmp_path,
        {
            "scenario.py": "from . import noise\n",
            "noise.py": "from .metrics import x\n",
            "metrics.py": "def f():\n    from shipbs.noise import y\n",
        },
    )
    graph = check_layers.module_graph(root)
    assert check_layers.module_violations(graph) == []
    assert check_layers.cycle({m: set(t) for m, t in graph.items()}) == [
        "shipbs.metrics",
        "shipbs.noise",
        "shipbs.metrics",
    ]


def test_type_checking_imports_and_other_packages_are_not_read(tmp_path):
    source = "from typing import TYPE_CHECKING\nimport numpy\nif TYPE_CHECKING:\n    from .results import R\n"
    root = _package(tmp_path, {"mcap_log.py": source, "results.py": "from . import mcap_log\n"})
    graph = check_layers.module_graph(root)
    assert graph["shipbs.mcap_log"] == {}
    assert graph["shipbs.results"] == {"shipbs.mcap_log": 1}


def test_the_gate_fails_on_the_old_import_cycle(tmp_path):
    """The cycle the package had (scenario -> simulation -> actuators -> scenario, closed by a
    deferred import) is reported as an upward import and as a cycle."""
    root = _package(
        tmp_path,
        {
            "scenario.py": "def robust():\n    from .simulation import noise_per_signal\n",
            "actuators.py": "from .scenario import Gains\n",
            "simulation.py": "from .actuators import LAB\n",
        },
    )
    graph = check_layers.module_graph(root)
    assert any(
        "shipbs.scenario (layer descriptions) imports shipbs.simulation" in v
        for v in check_layers.module_violations(graph)
    )
    assert check_layers.cycle({m: set(t) for m, t in graph.items()}) == [
        "shipbs.actuators",
        "shipbs.scenario",
        "shipbs.simulation",
        "shipbs.actuators",
    ]


def test_the_python_drawing_names_every_layer():
    drawing = check_layers.layer_mermaid(check_layers.module_graph())
    for layer in check_layers.PY_LAYERS:
        assert f"    {layer}[" in drawing
    assert "simulation --> results" in drawing


def test_the_python_drawing_in_the_docs_is_the_packages():
    docs = (SCRIPT.parent.parent / "docs" / "architecture.md").read_text()
    assert check_layers.layer_mermaid(check_layers.module_graph()) in docs
