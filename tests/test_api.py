"""The Python API contract of shipbs.simulate and SimulationResult."""
import numpy as np
import pytest

import shipbs
from shipbs.results import ARRAY_FIELDS, VECTOR_FIELDS


@pytest.fixture(scope="module")
def short_run():
    return shipbs.simulate(shipbs.paper_scenario(), duration=2.0)


def test_result_shapes_and_dtypes(short_run):
    r = short_run
    n = int(round(2.0 / 1e-3)) + 1
    assert r.t.shape == (n,) and r.t.dtype == np.float64
    np.testing.assert_allclose(r.t, np.arange(n) * 1e-3, rtol=0, atol=1e-12)
    for k in VECTOR_FIELDS:
        a = getattr(r, k)
        assert a.shape == (n, 3), k
        assert a.dtype == np.float64, k
    assert r.status.shape == (n,) and r.status.dtype == np.int32
    assert r.controller == "nonsingular" and r.dt == 1e-3


def test_initial_row_is_the_scenario_state(short_run):
    sc = shipbs.paper_scenario()
    np.testing.assert_array_equal(short_run.eta[0], sc.eta0)
    np.testing.assert_array_equal(short_run.nu[0], sc.nu0)
    # (49) at t = 0 and (50) at t = 0, computed by hand
    np.testing.assert_allclose(short_run.eta_d[0], [0.0, 0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(short_run.d[0], [13.0, -9.0 + 20 * np.sin(-np.pi / 6), -10 * np.sin(np.pi / 3)])


def test_save_load_round_trip(short_run, tmp_path):
    path = short_run.save(tmp_path / "run.npz")
    back = shipbs.SimulationResult.load(path)
    for k in ARRAY_FIELDS:
        np.testing.assert_array_equal(getattr(back, k), getattr(short_run, k))
        assert getattr(back, k).dtype == getattr(short_run, k).dtype
    assert back.controller == short_run.controller and back.dt == short_run.dt
    assert dict(back.summary) == dict(short_run.summary)
