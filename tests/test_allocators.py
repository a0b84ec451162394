"""The registered thrust allocators from Python: the names and classes follow from the
registration list, "pseudo_inverse" against an independent NumPy computation, "box_qp" never
delivers less than it, and the allocator chosen by name in ActuatorSystemParams, simulate,
sweeps and mission files, with a ValueError naming the parameter and the value otherwise."""

import numpy as np
import pytest
import shipbs
from shipbs import _core
from shipbs.actuators import ALLOCATORS, allocator
from shipbs.mission import run as run_mission
from shipbs.mission.config import from_dict
from shipbs.sweep import sweep
from shipbs.sweep.fields import apply_fields, check_value

B = shipbs.CyberShip2Actuators().B


def pinv_clip_numpy(w, tau, lo, hi):
    """Fossen 2021 (11.38) written out: f = W^-1 B' (B W^-1 B')^-1 tau by a linear solve, then the clip."""
    w_inv = np.diag(1.0 / np.asarray(w))
    f = w_inv @ B.T @ np.linalg.solve(B @ w_inv @ B.T, tau)
    return f, np.clip(f, lo, hi)


def test_names_and_classes_follow_from_the_registration():
    assert ALLOCATORS == ("box_qp", "pseudo_inverse")
    assert _core.ActuatorSystemParams().allocator == "box_qp"  # the default
    assert _core.ActuatorSystemParams.CHOICES["allocator"] == ALLOCATORS
    assert set(_core.ALLOCATOR_CLASSES) == set(ALLOCATORS)
    assert _core.ALLOCATOR_CLASSES["box_qp"] is shipbs.ThrustAllocator
    assert _core.ALLOCATOR_CLASSES["pseudo_inverse"] is shipbs.PseudoInverseAllocator
    for name in ALLOCATORS:
        assert allocator(name, B).name == name


@pytest.mark.parametrize(
    "make",
    [
        lambda: _core.ActuatorSystemParams(allocator="qp_box"),
        lambda: _core.ActuatorSystemParams().replace(allocator="qp_box"),
        lambda: shipbs.ActuatorSystem(allocator="qp_box"),
        lambda: allocator("qp_box", B),
    ],
)
def test_an_unknown_allocator_is_a_value_error_naming_it(make):
    with pytest.raises(ValueError, match=r"allocator must be .*'box_qp'.*'pseudo_inverse'.*got 'qp_box'"):
        make()


def test_pseudo_inverse_matches_numpy_on_random_demands():
    rng = np.random.default_rng(22)
    seen = {"ok": 0, "short": 0}
    for _ in range(300):
        w = rng.uniform(0.2, 5.0, 5)
        hi = rng.uniform(0.3, 3.0, 5)
        lo = -rng.uniform(0.3, 3.0, 5)
        tau = rng.uniform([-5, -3, -2], [5, 3, 2])
        a = shipbs.PseudoInverseAllocator(B, effort_weight=w)
        r = a.allocate(tau, lo, hi)
        unclipped, f = pinv_clip_numpy(w, tau, lo, hi)
        np.testing.assert_allclose(a.pseudo_inverse(tau), unclipped, rtol=0, atol=1e-10)
        np.testing.assert_allclose(r["f"], f, rtol=0, atol=1e-10)
        np.testing.assert_allclose(r["tau"], B @ f, rtol=0, atol=1e-10)
        inside = bool(np.all((unclipped >= lo) & (unclipped <= hi)))
        assert r["status"] == (shipbs.Status.Ok if inside else shipbs.Status.Unattainable)
        seen["ok" if inside else "short"] += 1
    assert seen["ok"] > 30 and seen["short"] > 30


def test_box_qp_delivers_at_least_what_pseudo_inverse_does():
    """box_qp minimises |B f - tau| over the box, so it is never further off (to round-off)
    than the clipped pseudo-inverse, and strictly closer on many demands."""
    rng = np.random.default_rng(5)
    box, clip = shipbs.ThrustAllocator(B), shipbs.PseudoInverseAllocator(B)
    closer = 0
    for _ in range(300):
        hi = rng.uniform(0.3, 2.0, 5)
        lo = -hi
        tau = rng.uniform([-5, -3, -2], [5, 3, 2])
        e_box = np.linalg.norm(box.allocate(tau, lo, hi)["tau"] - tau)
        e_clip = np.linalg.norm(clip.allocate(tau, lo, hi)["tau"] - tau)
        assert e_box <= e_clip + 1e-6
        closer += e_box < e_clip - 1e-3
    assert closer > 50


def test_simulate_sweep_and_mission_choose_the_allocator():
    sc = shipbs.actuators.lab_scenario()
    base = shipbs.simulate(sc, "nonsingular", duration=1.0)
    box = shipbs.simulate(sc, "nonsingular", duration=1.0, actuators=_core.ActuatorSystemParams(allocator="box_qp"))
    clip = shipbs.simulate(
        sc, "nonsingular", duration=1.0, actuators=_core.ActuatorSystemParams(allocator="pseudo_inverse")
    )
    np.testing.assert_array_equal(base.tau_applied, box.tau_applied)  # box_qp is the default
    assert not np.array_equal(box.tau_applied, clip.tau_applied)

    _, kwargs = apply_fields(shipbs.paper_scenario(), {"allocator": "pseudo_inverse"})
    assert kwargs["actuators"].allocator == "pseudo_inverse"
    with pytest.raises(ValueError, match="allocator .* needs the actuators"):
        apply_fields(shipbs.paper_scenario(), {"allocator": "pseudo_inverse", "actuators": False})
    res = sweep(base={"duration": 0.2}, grid={"allocator": list(ALLOCATORS)}, progress=False)
    assert res["allocator"].tolist() == list(ALLOCATORS)
    bad = sweep(base={"duration": 0.2}, grid={"allocator": ["qp_box"]}, progress=False).table
    assert bad["outcome"].tolist() == ["error"]
    assert "allocator must be 'box_qp' or 'pseudo_inverse', got 'qp_box'" in bad["error"][0]
    with pytest.raises(ValueError, match=r"grid.allocator must be one of 'box_qp', 'pseudo_inverse', got 'qp_box'"):
        check_value("allocator", "qp_box", "grid.allocator")  # a TOML sweep, before it runs

    def mission_tau(name):
        raw = {
            "mission": {"mode": "trajectory", "duration": 2.0},
            "trajectory": {"reference": "paper"},
            "actuators": {"enabled": True, "allocator": name},
        }
        return np.asarray(run_mission(from_dict(raw)).result.tau_applied)

    # From rest both give the same corners of the rate-limited box; later they part.
    assert np.abs(mission_tau("box_qp") - mission_tau("pseudo_inverse")).max() > 0.1
    with pytest.raises(ValueError, match=r"actuators.allocator must be one of .*got 'qp_box'"):
        from_dict({"actuators": {"enabled": True, "allocator": "qp_box"}})
