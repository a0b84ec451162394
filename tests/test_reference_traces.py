"""Today's results equal, bit for bit, the reference traces saved before the refactor that
made the C++ structs the API (tests/reference_traces.py made them).

Re-saved once since, by the second core speed-up (docs/benchmarks.md): sig^gamma by FixedPower
(within 4 ulp of std::pow) and the RK4 stages sharing their trigonometry move results by
round-off, an intended change. Measured against the earlier traces, max |new - old| / max |old|
per field: traditional 2.9e-14; nonsingular and paper_literal 1.8e-12 (beta_dot; tau 7.3e-13,
eta 6.9e-17 m); the noisy explicit case 5.1e-14; singular 2.1e-2 in beta_dot and 5.7e-3 in tau,
its position 5.2e-8 m (|z1|^(gamma-1) amplifies round-off where a z1_i crosses 0, SPEC §7). The
sweep table: 1.3e-3 relative in the nonsingular tv_tau3_per_s, 6.2e-5 in tv_tau2_per_s, every
other float <= 1e-6 (positions <= 5.4e-12): on its sliding set the implicit Levant step sets
w+ = w + b/h, dividing a round-off difference of b by h, and the 3 s runs' tau variation
counts what follows (the split is at t = 2.3 s in the plant_M_scale = 0.81 run). The NumPy
reference (tests/test_against_numpy_reference.py) checks the new values independently.
"""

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
    assert set(fields) == {"t", "status", *shipbs.results.VECTOR_FIELDS}
    assert r.tau_applied.tobytes() == r.tau.tobytes()  # without actuators the law's tau is applied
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
