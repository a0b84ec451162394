"""Today's results equal, bit for bit, the reference traces saved before the refactor that
made the C++ structs the API (tests/reference_traces.py made them)."""

import csv

import numpy as np
import pytest
import reference_traces as ref
import shipbs


@pytest.mark.parametrize("name", list(ref.CASES))
def test_every_law_reproduces_its_reference_trace_bit_for_bit(name):
    saved = np.load(ref.TRACES)
    r = ref.run_case(name)
    fields = [k.split("/", 1)[1] for k in saved.files if k.startswith(name + "/")]
    # tau_applied came later (the actuator loop): without actuators it is tau, checked below.
    assert set(fields) == {"t", "status", *shipbs.results.VECTOR_FIELDS} - {"tau_applied"}
    assert r.tau_applied.tobytes() == r.tau.tobytes()
    for field in fields:
        expected = saved[f"{name}/{field}"]
        got = getattr(r, field)
        assert got.dtype == expected.dtype and got.shape == expected.shape, field
        # array_equal on the bytes: bit-identical, NaN included, -0.0 distinguished from 0.0
        assert got.tobytes() == expected.tobytes(), f"{name}: {field} differs from the reference"


def test_the_sweep_reproduces_its_reference_table_bit_for_bit():
    with open(ref.SWEEP_TABLE, newline="") as f:
        expected = list(csv.reader(f))
    got = ref.sweep_rows()
    # Columns added since the reference was saved may only be counts of statuses that did not
    # occur (a new Status adds an n_<status> column); every saved column is compared exactly.
    added = [i for i, name in enumerate(got[0]) if name not in expected[0]]
    assert all(got[0][i].startswith("n_") and all(row[i] == "0" for row in got[1:]) for i in added), added
    keep = [got[0].index(name) for name in expected[0]]
    assert [[row[i] for i in keep] for row in got] == expected
