"""Guidance (path following, set-points) in every entry point that runs many loops: a batch of
guided runs equals the same runs alone bit for bit, each run follows a copy of its own, and the
guidance's fields can be swept."""

import numpy as np
import pytest
import shipbs
from shipbs.sweep.fields import apply_fields

DT = 0.01
ROUTE = np.array([[0, 0, 0.15], [6, 0, 0.15], [6, 6, 0.15]])
POSE = {"pose": {"rate": 50, "noise_std": 1e-3}}


def _path(**changes):
    return shipbs.PathFollowingReference(shipbs.LosGuidance(ROUTE, "alos", gamma=0.05, **changes), DT)


def _scenario(reference, y0=-0.4):
    return shipbs.Scenario(
        eta0=np.array([0.0, y0, 0.0]), nu0=np.zeros(3), disturbance="paper_tenth", duration=6.0, reference=reference
    )


def _same(a, b):
    for field in ("eta", "eta_d", "tau", "nu"):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field), err_msg=field)


def test_simulate_many_of_guided_runs_equals_each_simulate_bit_for_bit():
    path = _path()
    setpoints = shipbs.SetpointReference([0.0, 2.0], [[0.5, 0.5, 0.0], [1.0, 0.0, 0.5]], DT)
    runs = [
        (_scenario(path), {"seed": 0}),
        (_scenario(path, y0=-0.8), {"seed": 1}),
        (_scenario(path), {"seed": 2, "sensor": POSE, "estimator": "ekf"}),
        (_scenario(setpoints), {"seed": 3}),
    ]
    for threads in (1, 2):
        batch = shipbs.simulate_many(runs, traces=True, threads=threads, after=3.0, dt=DT)
        for run, (sc, kw) in zip(batch, runs):
            alone = shipbs.simulate(sc, dt=DT, **kw)
            _same(run.trace, alone)
            assert run.metrics == shipbs.simulate_many([(sc, kw)], after=3.0, dt=DT)[0].metrics
    # the runs differ: not one run copied
    assert not np.array_equal(batch[0].trace.eta, batch[1].trace.eta)


def test_a_guided_batch_follows_the_guidance_not_the_paper_reference():
    [guided] = shipbs.simulate_many([_scenario(_path())], traces=True, dt=DT)
    [plain] = shipbs.simulate_many([_scenario("paper")], traces=True, dt=DT)
    np.testing.assert_array_equal(guided.trace.eta_d[:, :2], guided.trace.eta[:, :2])  # the measured position
    assert not np.array_equal(guided.trace.eta_d, plain.trace.eta_d)


def test_runs_share_no_guidance_state_and_the_object_is_left_as_it_was():
    path = _path()
    # Put the object in a state of its own first: no run may start from it.
    for k in range(40):
        path.update(k * DT, np.array([0.1 * k, -0.5, 0.3]))
    before = dict(path.command)
    alone = [shipbs.simulate(_scenario(_path(), y0=y), dt=DT) for y in (-0.4, -0.9)]
    batch = shipbs.simulate_many([_scenario(path, y0=y) for y in (-0.4, -0.9)], traces=True, threads=2, dt=DT)
    for run, single in zip(batch, alone):
        _same(run.trace, single)
    assert dict(path.command) == before
    # simulate too runs a copy: the same object twice gives the same run, and stays as it was
    _same(shipbs.simulate(_scenario(path), dt=DT), shipbs.simulate(_scenario(path), dt=DT))
    assert dict(path.command) == before


def test_a_guidance_copy_continues_bit_for_bit():
    a = _path()
    for k in range(30):
        a.update(k * DT, np.array([0.05 * k, -0.4, 0.1]))
    b = a.copy()
    assert type(b) is shipbs.PathFollowingReference
    for k in range(30, 60):
        ya = a.update(k * DT, np.array([0.05 * k, -0.4, 0.1]))
        yb = b.update(k * DT, np.array([0.05 * k, -0.4, 0.1]))
        for u, v in zip(ya, yb):
            np.testing.assert_array_equal(u, v)


def test_replace_changes_the_guidance_fields_and_keeps_the_rest():
    path = shipbs.PathFollowingReference(shipbs.LosGuidance(ROUTE, "ilos", kappa=0.3), DT, position="virtual_target")
    other = path.replace(lookahead=2.5, method="alos", gamma=0.01)
    assert other.guidance_fields == {**path.guidance_fields, "lookahead": 2.5, "method": "alos", "gamma": 0.01}
    assert other.position == "virtual_target"
    with pytest.raises(TypeError, match="no field 'speed'"):
        path.replace(speed=1.0)
    with pytest.raises(ValueError, match="lookahead"):
        path.replace(lookahead=0.0)


def test_a_sweep_of_the_lookahead_equals_simulate_with_that_guidance():
    base = _scenario(_path())
    rows = [apply_fields(base, {"los_lookahead": d, "los_method": "ilos"}) for d in (0.5, 2.0)]
    results = [shipbs.simulate(sc, dt=DT, **kw) for sc, kw in rows]
    for d, r in zip((0.5, 2.0), results):
        _same(r, shipbs.simulate(_scenario(_path(lookahead=d).replace(method="ilos")), dt=DT))
    assert not np.array_equal(results[0].eta, results[1].eta)
    assert base.reference.guidance_fields["lookahead"] == 1.0  # the base scenario's is untouched


def test_the_sweep_runner_runs_guided_rows():
    base = _scenario(_path())
    table = shipbs.sweep(base, grid={"los_lookahead": [0.5, 2.0], "dt": [DT]}, after=3.0, keep="all", progress=False)
    assert list(table["outcome"]) == ["ok", "ok"]
    for i, d in enumerate((0.5, 2.0)):
        _same(table.traces[i], shipbs.simulate(_scenario(_path(lookahead=d)), dt=DT))


def test_a_guidance_field_without_a_path_following_reference_is_refused_naming_both():
    with pytest.raises(ValueError, match="los_lookahead.*scenario.reference"):
        apply_fields(_scenario("paper"), {"los_lookahead": 2.0})


def test_every_guidance_field_is_accepted_by_a_guided_run():
    from shipbs.sweep.fields import FIELDS, GUIDANCE_FIELDS

    values = {
        "los_method": "ilos",
        "los_lookahead": 1.5,
        "los_kappa": 0.2,
        "los_gamma": 0.01,
        "los_acceptance_radius": 0.4,
        "los_along_track_switching": False,
    }
    assert set(values) == set(GUIDANCE_FIELDS) and set(GUIDANCE_FIELDS) <= set(FIELDS)
    table = shipbs.sweep(_scenario(_path()), base={**values, "dt": DT, "duration": 0.5}, progress=False)
    assert table["outcome"][0] == "ok", table["error"][0]


def test_a_guidance_built_for_another_period_is_refused_naming_both():
    """It ran before, its reference model advancing h per sample of dt: 10x too fast here."""
    fast = shipbs.PathFollowingReference(shipbs.LosGuidance(ROUTE, "alos"), 10 * DT)
    assert fast.period == 10 * DT
    with pytest.raises(ValueError, match=r"scenario.reference .*h = 0.1 s.*dt = 0.01 s"):
        shipbs.simulate(_scenario(fast), dt=DT)
    with pytest.raises(ValueError, match=r"runs\[1\]: scenario.reference .*dt"):
        shipbs.simulate_many([_scenario(_path()), _scenario(fast)], dt=DT)
    table = shipbs.sweep(_scenario(_path()), grid={"dt": [DT, DT / 2]}, progress=False)
    assert list(table["outcome"]) == ["ok", "error"] and "dt" in table["error"][1]
