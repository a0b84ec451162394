"""The committed stubs python/shipbs/_core.pyi are what pybind11-stubgen makes of the
built extension now. Regenerate with:  pybind11-stubgen shipbs._core -o python"""

import subprocess
import sys
from pathlib import Path

COMMITTED = Path(__file__).resolve().parents[1] / "python" / "shipbs" / "_core.pyi"


def test_stubs_are_current(tmp_path):
    subprocess.run(
        [sys.executable, "-m", "pybind11_stubgen", "shipbs._core", "-o", str(tmp_path)],
        check=True,
        capture_output=True,
        text=True,
    )
    generated = (tmp_path / "shipbs" / "_core.pyi").read_text()
    assert COMMITTED.read_text() == generated, (
        "python/shipbs/_core.pyi is stale: run  pybind11-stubgen shipbs._core -o python"
    )


def test_stubs_ship_with_the_package():
    import shipbs

    pkg = Path(shipbs.__file__).parent
    assert (pkg / "py.typed").exists()
    assert (pkg / "_core.pyi").exists()
