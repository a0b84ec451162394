"""Output structs (a run's summary, a guidance command, a run's scores, an allocation, an
estimate, the wave model's scale) reach Python as dicts built from their C++ field lists
(shipbs/sim/output_fields.hpp), and the guidance and trajectory parameters are structs with
their defaults in C++ only. tests/cpp/test_field_lists.cpp checks that every C++ member is in
its list; here, that each dict has exactly the listed keys."""

import numpy as np
import pytest
import shipbs
from shipbs import _core
from shipbs.mission.config import SECTIONS

ROUTE = np.array([[0.0, 0.0, 0.2], [5.0, 0.0, 0.2], [5.0, 5.0, 0.2]])
OUT = _core.OUTPUT_FIELDS


def test_los_defaults_live_in_the_cpp_struct_only():
    p = shipbs.LosGuidanceParams()
    # docs/missions.md's goal route, typed here independently: Delta = 1 m, kappa = gamma = 0.075
    assert (p.method, p.lookahead, p.kappa, p.gamma) == ("alos", 1.0, 0.075, 0.075)
    assert (p.acceptance_radius, p.along_track_switching) == (0.5, True)
    g = shipbs.LosGuidance(ROUTE)
    assert g.params == p.replace(waypoints=ROUTE)
    # the mission file's [guidance] defaults are the struct's
    mission = {k: v for k, v in SECTIONS["guidance"].items() if k != "position"}
    assert mission == {k: getattr(p, k) for k in p.FIELDS if k != "waypoints"}
    assert shipbs.LosGuidance(ROUTE, "ilos", kappa=0.5).params.replace(waypoints=[]) == p.replace(
        method="ilos", kappa=0.5
    )


def test_trajectory_defaults_live_in_the_cpp_struct_only():
    p = shipbs.WaypointTrajectoryParams(waypoints=ROUTE)
    assert (p.turn_distance, p.ramp_time) == (1.0, 10.0)
    np.testing.assert_array_equal(p.waypoints, ROUTE)
    assert (
        _core.WaypointTrajectory(ROUTE).duration
        == _core.WaypointTrajectory(ROUTE, turn_distance=1.0, ramp_time=10.0).duration
    )
    assert _core.WaypointTrajectory(ROUTE, ramp_time=4.0).duration < _core.WaypointTrajectory(ROUTE).duration
    # a mission's [route] defaults are the struct's (they were 1.0 in the mission, 0.5 in C++)
    from shipbs.mission.config import SECTIONS

    assert SECTIONS["route"] == {"waypoints": None, "turn_distance": p.turn_distance, "ramp_time": p.ramp_time}


def test_a_bad_route_or_field_is_refused_by_name():
    with pytest.raises(ValueError, match="waypoints must have shape"):
        shipbs.LosGuidance(np.zeros((2, 2)))
    with pytest.raises(TypeError, match="has no field 'kapa'"):
        shipbs.LosGuidance(ROUTE, kapa=1.0)
    with pytest.raises(ValueError, match="method"):
        shipbs.LosGuidance(ROUTE, "zigzag")
    with pytest.raises(ValueError, match="gamma"):
        shipbs.LosGuidance(ROUTE, gamma=-1.0)


def test_guidance_command_dict_has_the_listed_fields():
    g = shipbs.LosGuidance(ROUTE)
    c = g.step(1.0, 0.5, 0.1)
    assert tuple(c) == (*OUT["GuidanceCommand"], "status")
    assert c["cross_track"] == 0.5 and c["leg"] == 0 and c["speed"] == 0.2
    r = shipbs.PathFollowingReference(g, 0.1)
    assert tuple(r.command) == OUT["GuidanceCommand"]


def test_summary_and_scores_dicts_have_the_listed_fields():
    ctrl = shipbs.make_controller("nonsingular")
    vm, ref, dist = shipbs.cybership2(), _core.PaperReference(), _core.PaperDisturbance()
    _, summary = _core.run_closed_loop(ctrl, vm, ref, dist, [0, 0, 0], [0, 0, 0], dt=1e-3, duration=0.05)
    # `interrupted` is raised as KeyboardInterrupt instead
    assert tuple(summary) == tuple(k for k in OUT["SimulationSummary"] if k != "interrupted")
    assert summary["samples"] == summary["rows"] == 51 and summary["ok"] + summary["saturated"] == 51
    config = shipbs.SimulationConfig(dt=1e-3, duration=0.05)
    [(_, _, scores)] = _core.run_batch(
        [(shipbs.make_controller("nonsingular"), vm, ref, dist, [0, 0, 0], [0, 0, 0], config, None)],
        thresholds=[1e-2, 1e-3, 1e-4],
    )
    assert tuple(scores) == OUT["RunScores"]
    assert len(scores["settle_pos"]) == 3 and scores["rows"] == 51
    assert sum(scores["status_rows"].values()) == 51 and scores["other_status_rows"] == 0


def test_allocation_estimate_and_wave_scale_dicts_have_the_listed_fields():
    a = shipbs.ThrustAllocator(shipbs.CyberShip2Actuators().B)
    r = a.allocate([1.0, 0.0, 0.0], np.full(5, -10.0), np.full(5, 10.0))
    assert tuple(r) == OUT["AllocationResult"]
    np.testing.assert_allclose(r["tau"], [1.0, 0.0, 0.0], atol=1e-12)
    vm = shipbs.cybership2()
    cfg = shipbs.sensing.sensing_config({"pose": {}}, {"kind": "ekf"}, 1e-3, vm)
    e = _core.make_estimator(cfg, vm).step(np.zeros(3), None, np.zeros(3), 1e-3)
    assert tuple(e) == OUT["EstimatorOutput"]
    assert tuple(_core.wave_model_scale()) == OUT["WaveModelScale"]
