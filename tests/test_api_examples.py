"""The Python examples run and succeed (smoke tests, shortened durations)."""

import importlib.util
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def load(name):
    spec = importlib.util.spec_from_file_location(name.replace(".py", ""), EXAMPLES / name)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize(
    "name, args",
    [
        ("01_autopilot_loop.py", (100.0, 25.0)),
        ("02_paper_scenario.py", (["30"],)),
        ("03_custom_inputs.py", (40.0,)),
    ],
)
def test_example_runs(name, args, capsys):
    assert load(name).main(*args) == 0
    assert capsys.readouterr().out.strip()


def test_every_python_example_is_tested():
    tested = {"01_autopilot_loop.py", "02_paper_scenario.py", "03_custom_inputs.py"}
    assert {p.name for p in EXAMPLES.glob("*.py")} == tested
