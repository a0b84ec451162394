"""A mission's checks before it runs (every key's type and value, its log's size, its output
directory), the command line's one-line errors, the cross-track metric's cost, and a save that
leaves a complete result or none."""

from __future__ import annotations

import json
import os
import signal
import tracemalloc

import numpy as np
import pytest
import shipbs
from shipbs import cli, files, mission, simulation
from shipbs.mission import runner
from shipbs.mission.config import from_dict

SMALL = {
    "mission": {"name": "small", "mode": "setpoints", "dt": 0.02, "duration": 1.0},
    "setpoints": {"times": [0.5], "values": [[1.0, 0.0, 0.0]]},
    "output": {"figure": False},
}
SMALL_TOML = """
[mission]
name = "small"
mode = "setpoints"
dt = 0.02
duration = 1.0

[setpoints]
times = [0.5]
values = [[1.0, 0.0, 0.0]]

[output]
figure = false
"""


def with_(section: str, **values) -> dict:
    raw = json.loads(json.dumps(SMALL))
    if section.startswith("environment."):
        raw.setdefault("environment", {}).setdefault(section.split(".")[1], {}).update(values)
    else:
        raw.setdefault(section, {}).update(values)
    return raw


# ---- the cross-track metric: the leg known at each sample, O(samples) -------------------------


def survey(n_waypoints: int) -> np.ndarray:
    """A lawnmower survey: legs of 20 m north, 2 m steps east."""
    rows = []
    for k in range(n_waypoints):
        x = 20.0 * (((k + 1) // 2) % 2)
        rows.append([x, 2.0 * (k // 2), 0.2])
    return np.array(rows)


def along_route(w: np.ndarray, n: int, offset: float, rng):
    """n positions sailed along the route at even spacing, `offset` m to starboard plus noise:
    (positions, offsets, leg of each, whether it is 0.5 m or more from both ends of its leg),
    straight from the construction (independent of shipbs)."""
    a, b = w[:-1, :2], w[1:, :2]
    length = np.linalg.norm(b - a, axis=1)
    s = np.linspace(0.0, length.sum() * (1 - 1e-9), n)
    leg = np.searchsorted(np.cumsum(length), s, side="right")
    t = (b - a)[leg] / length[leg, None]
    starboard = np.stack([-t[:, 1], t[:, 0]], axis=1)  # x north, y east: right of the tangent
    e = offset + rng.normal(0.0, 0.01, n)
    on_leg = s - np.concatenate([[0.0], np.cumsum(length)])[leg]
    base = a[leg] + on_leg[:, None] * t
    away = (on_leg > 0.5) & (on_leg < length[leg] - 0.5)
    return np.column_stack([base + e[:, None] * starboard, np.zeros(n)]), e, leg, away


def test_cross_track_on_a_2000_waypoint_route_needs_memory_of_the_samples_only():
    """30 min at 50 Hz is 90 000 samples; the leg of each sample is followed, not searched
    among all 1999 legs (which needed 1.3-2.9 GB): peak well under 100 bytes a sample per leg."""
    rng = np.random.default_rng(1)
    w = survey(2000)
    eta, e, leg, away = along_route(w, 20_000, 0.3, rng)
    tracemalloc.start()
    try:
        xte = mission.cross_track_error(eta, w)
        steady = runner.steady_cross_track({"eta": eta, "cross_track": xte}, w, "trajectory")
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 40 * 1024**2, peak  # the old broadcast: 20 000 x 1999 x 2 doubles = 640 MB a temporary
    assert np.array_equal(runner.follow_legs(eta, w)[away], leg[away])
    assert np.allclose(xte[away], e[away], rtol=0, atol=1e-9)
    assert len(steady) == 1999 and np.nanmax(np.abs(np.array(steady) - 0.3)) < 0.05


def test_cross_track_equals_a_separate_nearest_leg_computation_on_a_small_route():
    """Against a slow reference written here: for each sample, the signed distance to the line
    of the nearest leg segment (a loop over samples and legs). They agree away from the
    corners; near a corner the nearest leg may flip back and forth, the followed leg only
    moves on (monotone), and both are one of the two legs that meet there."""
    w = np.array([[0, 0, 0.2], [10, 0, 0.2], [10, 6, 0.2], [3, 6, 0.2], [3, 14, 0.2]], dtype=float)
    rng = np.random.default_rng(4)
    eta, _, _, away = along_route(w, 600, 0.4, rng)
    eta[:, :2] += rng.normal(0, 0.05, (600, 2))

    def slow(p):
        best = None
        for k, (a, b) in enumerate(zip(w[:-1, :2], w[1:, :2])):
            d = b - a
            L = np.hypot(*d)
            t = d / L
            r = p - a
            along = min(max(r @ t, 0.0), L)
            dist = np.hypot(*(r - along * t))
            signed = t[0] * r[1] - t[1] * r[0]
            if best is None or dist < best[0]:
                best = (dist, signed, k)
        return best[1:]

    expected, nearest = map(np.array, zip(*(slow(p) for p in eta[:, :2])))
    followed = runner.follow_legs(eta, w)
    assert np.allclose(mission.cross_track_error(eta, w)[away], expected[away], rtol=0, atol=1e-12)
    assert np.array_equal(followed[away], nearest[away]) and np.all(np.diff(followed) >= 0)
    corner = np.min(np.hypot(*(eta[:, None, :2] - w[None, 1:-1, :2]).transpose(2, 0, 1)), axis=1)
    assert np.all(corner[followed != nearest] < 1.0) and np.all(np.abs(followed - nearest) <= 1)
    legs = np.clip(np.arange(600) * 4 // 600, 0, 3)
    t = np.diff(w[:, :2], axis=0)
    t /= np.linalg.norm(t, axis=1)[:, None]
    r = eta[:, :2] - w[legs, :2]
    assert np.allclose(
        mission.cross_track_error(eta, w, legs), t[legs, 0] * r[:, 1] - t[legs, 1] * r[:, 0], rtol=0, atol=1e-12
    )


# ---- the log's size before the run --------------------------------------------------------------


@pytest.mark.parametrize("key, value, words", [("duration", 1e9, "mission.duration"), ("dt", 1e-7, "mission.dt")])
def test_a_mission_whose_log_would_not_fit_is_refused_before_it_runs(key, value, words):
    raw = with_("mission", **{key: value})
    with pytest.raises(ValueError, match=rf"{words}.*bytes of log, more than MAX_LOG_BYTES"):
        mission.run(from_dict(raw))


def test_the_mission_log_bound_is_the_real_size(monkeypatch):
    r = mission.run(from_dict(SMALL))
    used = sum(getattr(r.result, k).nbytes for k in r.result.fields)  # the run's log, its largest part
    monkeypatch.setattr(simulation, "MAX_LOG_BYTES", used)
    assert len(mission.run(from_dict(SMALL)).arrays["t"]) == 51  # exactly at the limit: runs
    with pytest.raises(ValueError, match="bytes of log"):
        mission.run(from_dict(with_("mission", duration=1.02)))


# ---- every key checked, naming it ----------------------------------------------------------------

BAD_KEYS = [
    (with_("sensors", velocity_through_water="no"), TypeError, "sensors.velocity_through_water must be true or false"),
    (with_("output", figure="no"), TypeError, "output.figure must be true or false"),
    (with_("mission", dt=True), TypeError, "mission.dt must be a number, got bool"),
    (with_("mission", substeps=2.7), TypeError, "mission.substeps must be an integer, got float 2.7"),
    (with_("mission", substeps=0), ValueError, "mission.substeps must be an integer >= 1, got 0"),
    (with_("environment.current", direction=1.0, direction_deg=30.0), ValueError, "direction and direction_deg"),
    (with_("environment.current", direction_deg="north"), TypeError, "environment.current.direction_deg must be"),
    (with_("sensors", seed=-1), ValueError, "sensors.seed must be an integer in [0, "),
    (with_("environment.waves", seed=1.5), TypeError, "environment.waves.seed must be an integer"),
    (with_("environment.wave_drift", seed=-3), ValueError, "environment.wave_drift.seed must be an integer in [0, "),
    (with_("guidance", along_track_switching="yes"), TypeError, "guidance.along_track_switching must be true"),
    (with_("reference_model", shortest_turn=1), TypeError, "reference_model.shortest_turn must be true or false"),
    (with_("mission", eta0=[True, 0, 0]), TypeError, "mission.eta0 must be a number or 3 numbers"),
    (with_("mission", name=3), TypeError, "mission.name must be a string"),
    (with_("mission", duration=float("inf")), ValueError, "mission.duration must be > 0 and finite"),
    (with_("environment.current", speed=-1.0), ValueError, "environment.current.speed"),
    (with_("environment.current", speed="fast"), TypeError, "environment.current.speed must be a number"),
    (with_("sensors", noise_eta_std=-0.1), ValueError, "sensors.noise_eta_std"),
    (with_("controller", gains={"k9": 1.0}), ValueError, "controller.gains"),
    (
        with_("controller", gains="strong"),
        ValueError,
        "controller.gains must be a table of gain values, 'paper', 'robust' or 'lab'",
    ),
    (with_("controller", limits={"magnitude": "x"}), TypeError, "controller.limits"),
    (with_("environment.waves", significant_height=1e200), ValueError, "environment.waves.significant_height"),
]


@pytest.mark.parametrize("raw, exc, words", BAD_KEYS, ids=[w for _, _, w in BAD_KEYS])
def test_every_mission_key_is_checked_naming_it(raw, exc, words):
    with pytest.raises(exc) as e:
        mission.runner.prepare(from_dict(raw))
    assert words in str(e.value)


def test_sensor_wrap_heading_takes_only_a_bool():
    with pytest.raises(TypeError, match="sensor.wrap_heading must be True or False, got 'no'"):
        shipbs.simulate(duration=0.01, sensor={"pose": {}, "wrap_heading": "no"})


def test_gains_robust_in_a_mission_is_the_preset_for_its_noise_and_dt():
    raw = with_("controller", gains="robust")
    raw["sensors"] = {"noise_eta_std": 1e-3, "noise_nu_std": 1e-3}
    r = mission.run(from_dict(raw))
    assert r.metrics["samples"] == 51
    expected = shipbs.Gains.robust(1e-3, 0.02).as_dict()
    got = runner.prepare(from_dict(raw)).controller.params
    assert np.allclose(got.k1, expected["k1"]) and np.allclose(got.linear_zone1, expected["linear_zone1"])


# ---- the command line: one line, exit 2, before anything runs ---------------------------------------


def cli_mistakes(tmp_path):
    good = tmp_path / "good.toml"
    good.write_text(SMALL_TOML)
    binary = tmp_path / "binary.toml"
    binary.write_bytes(bytes(range(256)) * 4)
    d = tmp_path / "adir.toml"
    d.mkdir()

    def variant(name: str, old: str, new: str):
        p = tmp_path / f"{name}.toml"
        p.write_text(SMALL_TOML.replace(old, new))
        return p

    return [
        ([str(variant("unknown_key", "dt = 0.02", "dt = 0.02\nspeed = 3"))], ["unknown key", "speed"]),
        ([str(variant("unknown_section", "[output]", "[outputs]"))], ["unknown section", "outputs"]),
        ([str(variant("bad_type", "dt = 0.02", 'dt = "fast"'))], ["mission.dt"]),
        ([str(variant("missing_section", 'mode = "setpoints"', 'mode = "trajectory"'))], ["route.waypoints"]),
        ([str(tmp_path / "missing.toml")], ["missing.toml", "no such file"]),
        ([str(d)], ["adir.toml", "is a directory"]),
        ([str(binary)], ["binary.toml", "not UTF-8"]),
        ([str(variant("bad_toml", "[output]", "[output"))], ["bad_toml.toml", "not valid TOML"]),
        ([str(variant("seed", "[output]", "[sensors]\nseed = -1\n[output]"))], ["sensors.seed"]),
        (
            [str(variant("north", "[output]", '[environment.current]\ndirection_deg = "north"\n[output]'))],
            ["direction_deg"],
        ),
        (
            [str(variant("ctrl", 'mode = "setpoints"', 'mode = "setpoints"\ncontroller = "pid"'))],
            ["mission.controller"],
        ),
        (
            [str(variant("gains", "[output]", "[controller]\ngains = { k1 = -1 }\n[output]"))],
            ["controller.gains", "k1"],
        ),
        ([str(good), "--dt", "0.01"], ["--dt", "mission"]),
        ([str(good), "--out", str(binary)], ["--out", "binary.toml", "not a directory"]),
    ]


def test_every_mission_file_mistake_is_one_line_and_exit_2(tmp_path, capsys, monkeypatch):
    ran = []
    monkeypatch.setattr(runner, "_run_prepared", lambda *a, **k: ran.append(a))  # nothing may run
    for argv, words in cli_mistakes(tmp_path):
        assert cli.main(["run", *argv]) == 2, argv
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1, (argv, err)
        assert err.startswith("shipbs run: error:"), err
        for w in words:
            assert w in err, (argv, w, err)
    assert ran == []


def test_run_controller_and_duration_options_apply_to_a_mission(tmp_path, capsys):
    good = tmp_path / "good.toml"
    good.write_text(SMALL_TOML)
    out = tmp_path / "out"
    assert cli.main(["run", str(good), "--controller", "singular", "--duration", "0.5", "--out", str(out)]) == 0
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["controller"] == "singular" and metrics["samples"] == 26  # 0.5 s at 0.02 s, both ends


def test_run_checks_its_output_directory_before_the_mission_runs(tmp_path, capsys, monkeypatch):
    good = tmp_path / "good.toml"
    good.write_text(SMALL_TOML)
    blocker = tmp_path / "blocker"
    blocker.write_text("a file")
    ran = []
    monkeypatch.setattr(runner, "_run_prepared", lambda *a, **k: ran.append(a))
    assert cli.main(["run", str(good), "--out", str(blocker / "sub")]) == 2
    assert ran == [] and "--out" in capsys.readouterr().err


# ---- a save leaves a complete result or none --------------------------------------------------------


def test_an_interrupted_save_leaves_no_temporary_and_no_partial_result(tmp_path, monkeypatch):
    r = mission.run(from_dict(with_("output", figure=True)))
    out = tmp_path / "out"

    def interrupted_figure(result, path):
        with open(path, "wb") as f:
            f.write(b"\x89PNG half")
        raise KeyboardInterrupt

    monkeypatch.setattr("shipbs.mission.plot.mission_figure", interrupted_figure)
    with pytest.raises(KeyboardInterrupt):
        r.save(out)
    assert sorted(p.name for p in out.iterdir()) == []  # neither temporaries nor half a result
    monkeypatch.undo()
    r.save(out)
    assert sorted(p.name for p in out.iterdir()) == ["metrics.json", "mission.png", "result.npz"]


def test_ctrl_c_while_the_files_are_renamed_is_held_until_they_all_are(tmp_path):
    raised = []
    try:
        with files.deferred_interrupt():
            os.kill(os.getpid(), signal.SIGINT)
            raised.append("inside")  # not interrupted here
    except KeyboardInterrupt:
        raised.append("after")
    assert raised == ["inside", "after"]
