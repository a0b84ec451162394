"""Today's results against the reference traces saved before the refactor that made the C++
structs the API (tests/reference_traces.py made them).

They were equal bit for bit until the second core speed-up (docs/benchmarks.md, "Controller
step and closed-loop sample: the second speed-up"): sig^gamma by FixedPower (within 4 ulp of
std::pow) and the RK4 stages sharing their trigonometry (angle identities) move results by
round-off. Measured when that change was made, as max |today - saved| / max |saved| per field:
traditional 1.5e-14, nonsingular and paper_literal 1.8e-12 (beta_dot; every other field <= 4e-15
but tau 7e-13), the noisy explicit case 5e-14; the sweep's floats 4.2e-8 relative (the singular
law's tau variation). The singular law amplifies round-off by design where a z1_i crosses 0
(|z1|^(gamma-1) z1' in alpha'; its NumPy twin agrees to 2e-7 m, docs/benchmarks.md): its
position moved by 5.2e-8 m, its beta_dot by 3.7 % of its peak (the singular spikes), tau by 0.34 %.
The tolerances below are those measurements with a margin of 5-10x; statuses, times and the
references eta_d must still be equal exactly.
"""

import csv

import numpy as np
import pytest
import reference_traces as ref
import shipbs

# relative to the field's largest |value| in the saved trace
RELATIVE = {
    "traditional": 1e-13,
    "nonsingular": 2e-11,
    "paper_literal": 2e-11,
    "nonsingular_noise_limits_explicit": 5e-13,
    "singular": 0.2,
}
SINGULAR_POSITION_M = 5e-7  # the singular law's eta and z1, absolute (moved 5.2e-8 m)
EXACT = {"t", "status", "eta_d"}


@pytest.mark.parametrize("name", list(ref.CASES))
def test_every_law_reproduces_its_reference_trace_to_round_off(name):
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
        if field in EXACT:
            assert got.tobytes() == expected.tobytes(), f"{name}: {field} differs from the reference"
            continue
        assert np.all(np.isfinite(got) == np.isfinite(expected)), field
        tol = RELATIVE[name] * np.max(np.abs(expected))
        if name == "singular" and field in ("eta", "z1", "omega1"):
            tol = SINGULAR_POSITION_M
        np.testing.assert_allclose(got, expected, rtol=0, atol=tol, err_msg=f"{name}: {field}")


def test_the_sweep_reproduces_its_reference_table_to_round_off():
    with open(ref.SWEEP_TABLE, newline="") as f:
        expected = list(csv.reader(f))
    got = ref.sweep_rows()
    # Columns added since the reference was saved may only be counts of statuses that did not
    # occur (a new Status adds an n_<status> column); every saved column is compared.
    added = [i for i, name in enumerate(got[0]) if name not in expected[0]]
    assert all(got[0][i].startswith("n_") and all(row[i] == "0" for row in got[1:]) for i in added), added
    keep = [got[0].index(name) for name in expected[0]]
    got = [[row[i] for i in keep] for row in got]
    assert got[0] == expected[0] and len(got) == len(expected)
    for want_row, got_row in zip(expected[1:], got[1:]):
        for name, want, value in zip(expected[0], want_row, got_row):
            try:
                w = float(want)
            except ValueError:  # text columns (controller, outcome) stay equal
                assert value == want, name
                continue
            # the floats to 1e-6 relative: measured 4.2e-8 (the singular law's tau variation)
            assert float(value) == pytest.approx(w, rel=1e-6, abs=1e-300), (name, want, value)
