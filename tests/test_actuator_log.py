"""The actuator commands in the simulator's log (propeller_speed, rudder_angle, tunnel_thruster):
equal to an independent replay of the ActuatorSystem on the logged tau and velocity, logged only
in runs through the actuators, and kept by save/load, to_pandas, to_csv and the MCAP file."""

import numpy as np
import pytest
import shipbs
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from shipbs import mcap_log
from shipbs.actuators import lab_scenario
from shipbs.log_fields import ACTUATOR_FIELDS, ACTUATOR_LOG_FIELDS, LOG_WIDTHS

WIDTHS = {"propeller_speed": 2, "rudder_angle": 2, "tunnel_thruster": 1}


@pytest.fixture(scope="module")
def lab_run():
    return shipbs.simulate(lab_scenario(), duration=2.0)


def test_the_table_names_the_three_commands_with_units():
    assert ACTUATOR_FIELDS == ("propeller_speed", "rudder_angle", "tunnel_thruster")
    assert {k: LOG_WIDTHS[k] for k in ACTUATOR_FIELDS} == WIDTHS
    assert [ACTUATOR_LOG_FIELDS[k][0] for k in ACTUATOR_FIELDS] == ["rev/s, rev/s", "rad, rad", "rev/s"]
    assert all(ACTUATOR_LOG_FIELDS[k][1] for k in ACTUATOR_FIELDS)


def test_logged_commands_equal_a_replay_of_the_actuator_system(lab_run):
    r = lab_run
    assert set(ACTUATOR_FIELDS) <= set(r.fields)
    for k, w in WIDTHS.items():
        assert getattr(r, k).shape == (len(r.t), w), k
    # The autopilot steps its ActuatorSystem on the law's tau (after limits) and the velocity
    # it used (nu: full-state measurement here), once per sample.
    system = shipbs.ActuatorSystem()
    replay = np.array([system.step(r.tau[k], r.nu[k], r.dt)["command"] for k in range(len(r.t))])
    logged = np.hstack([r.propeller_speed, r.rudder_angle, r.tunnel_thruster])
    assert logged.tobytes() == replay.tobytes()  # bit for bit: the same C++ code on the same inputs
    assert np.abs(r.rudder_angle).max() > 1e-3 and np.abs(r.tunnel_thruster).max() > 1e-3  # not all zero


def test_the_commands_follow_the_sensor_estimate_with_sensing():
    r = shipbs.simulate(lab_scenario(), duration=1.0, sensor={"pose": {"rate": 50, "noise_std": 1e-3}}, estimator="ekf")
    system = shipbs.ActuatorSystem()
    replay = np.array([system.step(r.tau[k], r.nu_hat[k], r.dt)["command"] for k in range(len(r.t))])
    assert np.hstack([r.propeller_speed, r.rudder_angle, r.tunnel_thruster]).tobytes() == replay.tobytes()


def test_only_runs_through_the_actuators_log_them():
    r = shipbs.simulate(shipbs.paper_scenario(), duration=0.2)
    assert not set(ACTUATOR_FIELDS) & set(r.fields)
    with pytest.raises(AttributeError, match="not logged"):
        r.propeller_speed
    # named in fields, a run without actuators logs zeros (the autopilot's command)
    named = shipbs.simulate(shipbs.paper_scenario(), duration=0.2, fields=["rudder_angle"])
    assert named.fields == ("t", "rudder_angle", "status") and not named.rudder_angle.any()
    # and a run through them can drop them
    lean = shipbs.simulate(lab_scenario(), duration=0.2, fields=["tau"])
    assert lean.fields == ("t", "tau", "status")


def test_save_load_pandas_and_csv_keep_the_commands(tmp_path, lab_run):
    r = lab_run
    back = shipbs.SimulationResult.load(r.save(tmp_path / "run"))
    for k in ACTUATOR_FIELDS:
        assert getattr(back, k).tobytes() == getattr(r, k).tobytes(), k
    frame = r.to_pandas()
    assert list(frame.columns[-6:]) == [
        "propeller_speed_0",
        "propeller_speed_1",
        "rudder_angle_0",
        "rudder_angle_1",
        "tunnel_thruster_0",
        "status",
    ]
    assert frame["rudder_angle_1"].to_numpy().tobytes() == r.rudder_angle[:, 1].tobytes()
    header = r.to_csv(tmp_path / "run.csv").read_text().splitlines()[0]
    assert header.strip().endswith(
        "propeller_speed_0,propeller_speed_1,rudder_angle_0,rudder_angle_1,tunnel_thruster_0,status"
    )


def test_mcap_keeps_the_commands_bit_for_bit_and_as_messages(tmp_path, lab_run):
    r = lab_run
    path = r.to_mcap(tmp_path / "run.mcap", rate=None)
    back = shipbs.read_mcap(path)
    assert back.fields == r.fields
    for k in ACTUATOR_FIELDS:
        assert getattr(back, k).tobytes() == getattr(r, k).tobytes(), k
    # the typed topics, as mcap_ros2 decodes them from the file's schema: one row a message
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for k, w in WIDTHS.items():
            msgs = [(m.log_time, d) for _, _, m, d in reader.iter_decoded_messages(topics=[f"/shipbs/actuators/{k}"])]
            assert len(msgs) == len(r.t), k
            assert [t for t, _ in msgs] == list(mcap_log.stamp_ns(r.t)), k
            assert msgs[0][1].layout.dim[0].label == k and msgs[0][1].layout.dim[0].size == w
            got = np.array([d.data for _, d in msgs])
            assert got.tobytes() == getattr(r, k).tobytes(), k


def test_the_docs_table_is_the_cpp_table():
    import re
    from pathlib import Path

    text = (Path(__file__).parents[1] / "docs" / "python.md").read_text()
    rows = re.findall(r"^\| `(\w+)` \| (\d) \| ([^|]*) \| ([^|]*) \|$", text, re.M)
    assert [(n, int(w), u.strip(), d.strip()) for n, w, u, d in rows] == [
        (n, LOG_WIDTHS[n], *ACTUATOR_LOG_FIELDS[n]) for n in ACTUATOR_FIELDS
    ]
