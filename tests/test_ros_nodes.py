"""shipbs.ros without DDS: the parameters from the C++ field lists and their YAML files, the
message mapping (checked against rclpy's own serializer and an independent yaw), and the
control step of the nodes against the in-process simulation, bit for bit."""

import math

import numpy as np
import pytest
import shipbs
from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from rclpy.serialization import serialize_message
from shipbs import _core, cdr, mcap_log, sensing
from shipbs.actuators import LAB_DISTURBANCE_SCALE
from shipbs.cli import main
from shipbs.ros import messages, parameters
from shipbs.ros.step import AutopilotStep
from shipbs.ros.vessel import SimulatedVessel


def test_every_cpp_field_is_a_parameter_with_its_cpp_default():
    defaults = parameters.autopilot_defaults()
    p = _core.ControllerParams()

    # walk the struct by its FIELDS (not FLAT_FIELDS, which the table is built from)
    def leaves(struct, prefix):
        for name in type(struct).FIELDS:
            value = getattr(struct, name)
            if hasattr(type(value), "FIELDS"):
                yield from leaves(value, f"{prefix}.{name}")
            else:
                yield f"{prefix}.{name}", value

    expected = (
        dict(leaves(p, "controller"))
        | dict(leaves(_core.EstimatorConfig(), "estimator"))
        | dict(leaves(_core.ActuatorSystemParams(), "allocation"))
    )
    for name, value in expected.items():
        got = defaults[name]
        assert (list(value) if isinstance(value, np.ndarray) else value) == got, name
    own = set(parameters.AUTOPILOT)
    assert set(defaults) == set(expected) | own
    plant = parameters.plant_defaults()
    sensor = dict(leaves(_core.SensorParams(), "sensor"))
    environment = dict(leaves(_core.Environment(), "environment"))
    assert set(plant) == set(sensor) | set(environment) | set(parameters.PLANT)
    for name, value in environment.items():
        if isinstance(value, np.ndarray):
            value = list(value)
        elif name.endswith(".seed") and value == _core.DERIVED_SEED:
            value = parameters.ROS_DERIVED_SEED
        assert plant[name] == value, name
    assert plant["sensor.pose.rate"] == 50.0 and plant["sensor.pose.enabled"] is True


def test_a_derived_seed_is_an_int64_parameter_and_comes_back_derived():
    plant = parameters.plant_defaults()
    ints = {k: v for k, v in plant.items() if isinstance(v, int) and not isinstance(v, bool)}
    assert all(-(2**63) <= v < 2**63 for v in ints.values()), ints  # what a ROS integer holds
    assert plant["sensor.seed"] == parameters.ROS_DERIVED_SEED
    sensor = _core.SensorParams()
    parameters._set_struct(sensor, "sensor", plant)
    assert sensor.seed == _core.DERIVED_SEED
    parameters._set_struct(sensor, "sensor", {**plant, "sensor.seed": 7})
    assert sensor.seed == 7


def write(tmp_path, text, name="p.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_yaml_file_nested_and_dotted(tmp_path):
    path = write(
        tmp_path,
        """
/**:
  ros__parameters:
    rate: 100
shipbs_autopilot:
  ros__parameters:
    controller:
      k1: 0.2
      observer:
        kappa1: [10.0, 20.0, 30.0]
    estimator.kind: passive_observer
    topics:
      odometry: /vessel/odom
other_node:
  ros__parameters:
    controller.k1: 99.0
""",
    )
    values = parameters.configure("autopilot", parameter_file=path)
    assert values["rate"] == 100.0 and values["controller.k1"] == [0.2] * 3
    assert values["controller.observer.kappa1"] == [10.0, 20.0, 30.0]
    assert values["topics.odometry"] == "/vessel/odom" and values["estimator.kind"] == "passive_observer"
    step = parameters.build_autopilot(values)
    assert list(step.controller.params.k1) == [0.2] * 3
    assert list(step.controller.params.observer.kappa1) == [10.0, 20.0, 30.0]
    assert step.estimator.kind == "passive_observer"
    # the file's values, then -p's
    assert parameters.configure("autopilot", {"rate": 25.0}, path)["rate"] == 25.0


@pytest.mark.parametrize(
    "values, message",
    [
        ({"controller.k9": 1.0}, "unknown parameter 'controller.k9' (did you mean"),
        ({"controller.k1": "fast"}, "parameter 'controller.k1' must be a double array, got 'fast'"),
        ({"controller.k1": -1.0}, "parameter 'controller.k1': k1[0] must be > 0"),
        ({"controller.observer.kappa2": [1.0, 2.0]}, "parameter 'controller.observer.kappa2' must have 3 values"),
        ({"estimator.ekf.r_eta": -1.0}, "parameter 'estimator.ekf.r_eta'"),
        ({"controller.kind": "pid"}, "parameter 'controller.kind' must be one of"),
        ({"rate": 0}, "parameter 'rate' must be a finite number > 0"),
        ({"trigger": "sometimes"}, "parameter 'trigger' must be one of ['timer', 'odometry']"),
    ],
)
def test_a_bad_autopilot_parameter_is_named(values, message):
    with pytest.raises(ValueError) as e:
        parameters.configure("autopilot", values)
    assert message in str(e.value) and "\n" not in str(e.value)


def test_a_bad_plant_parameter_is_named():
    with pytest.raises(ValueError, match=r"parameter 'sensor.pose.rate': pose.rate must divide"):
        parameters.configure("plant", {"sensor.pose.rate": 33.0})
    with pytest.raises(ValueError, match=r"parameter 'disturbance' must be one of"):
        parameters.configure("plant", {"disturbance": "storm"})


def test_cli_bad_parameter_file_is_one_line_exit_2(tmp_path, capsys):
    path = write(tmp_path, "shipbs_autopilot:\n  ros__parameters:\n    controller:\n      gamma: 2.0\n")
    assert main(["ros", "autopilot", "--params-file", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "controller.gamma" in err
    assert main(["ros", "plant", "-p", "sensor.pose.rate:=7.0"]) == 2
    assert "sensor.pose.rate" in capsys.readouterr().err
    assert main(["ros", "autopilot", "--params-file", str(tmp_path / "none.yaml")]) == 2
    assert "none.yaml" in capsys.readouterr().err
    assert main(["ros", "autopilot", "-p", "rate"]) == 2
    assert "NAME:=VALUE" in capsys.readouterr().err


def test_odometry_mapping_round_trip_and_yaw():
    eta, nu = np.array([1.5, -2.25, 2.9]), np.array([0.3, -0.1, 0.05])
    m = messages.odometry(12.345678901, eta, nu)
    assert (m.header.stamp.sec, m.header.stamp.nanosec) == (12, 345678901)
    q = m.pose.pose.orientation
    # yaw from the quaternion's rotation matrix, R10 and R00
    r10, r00 = 2 * (q.x * q.y + q.w * q.z), 1 - 2 * (q.y**2 + q.z**2)
    assert math.atan2(r10, r00) == pytest.approx(2.9, abs=1e-15)
    t, eta2, nu2 = messages.pose_of(m)
    assert t == pytest.approx(12.345678901, abs=1e-9)
    assert eta2[:2].tolist() == eta[:2].tolist() and eta2[2] == pytest.approx(eta[2], abs=1e-15)
    assert nu2.tolist() == nu.tolist()
    _, _, none = messages.pose_of(messages.odometry(0.0, eta, None))
    assert none is None
    # a pose from another stack: a rotation about z by -3 rad, as a unit quaternion
    m.pose.pose.orientation.z, m.pose.pose.orientation.w = math.sin(-1.5), math.cos(-1.5)
    assert messages.pose_of(m)[1][2] == pytest.approx(-3.0, abs=1e-15)


def test_wrench_mapping_is_exact():
    tau = np.array([12.5, -3.25, 0.125])
    t, back = messages.tau_of(messages.wrench(3.0, tau))
    assert t == 3.0 and back.tolist() == tau.tolist()


def same_fields(layout, serialized, ours):
    """Every field of the layout equal (the padding bytes between them are unspecified in CDR)."""
    theirs = layout.decode(serialized)
    assert len(serialized) == layout.dtype.itemsize
    for name in layout.dtype.names:
        assert np.array_equal(theirs[name], ours[name]), name


def test_live_messages_serialize_as_the_mcap_layout():
    # rclpy's serializer (the typesupport of the ROS wheels) and shipbs.cdr lay the fields out
    # alike, so the MCAP files and the topics carry one encoding
    eta, nu = np.array([[1.0, 2.0, 0.5]]), np.array([[0.1, 0.2, 0.3]])
    ns = np.array([2_500_000_000])
    layout = cdr.Layout("nav_msgs/Odometry", {"header.frame_id": "world_ned", "child_frame_id": "base_link"})
    ours = layout.encode(1, mcap_log.odometry_values(ns, eta, nu))
    odom = messages.odometry(2.5, eta[0], nu[0])
    assert isinstance(odom, Odometry)
    same_fields(layout, serialize_message(odom), ours)
    layout = cdr.Layout("geometry_msgs/WrenchStamped", {"header.frame_id": "base_link"})
    ours = layout.encode(1, mcap_log.wrench_values(ns, np.array([[4.0, 5.0, 6.0]])))
    w = messages.wrench(2.5, np.array([4.0, 5.0, 6.0]))
    assert isinstance(w, WrenchStamped)
    same_fields(layout, serialize_message(w), ours)


def test_the_nodes_step_is_the_simulators_step():
    # the plant node's vessel and the autopilot node's step in one loop = shipbs.simulate
    dt, sensor = 0.02, {"pose": {"rate": 50, "noise_std": 1e-3}, "seed": 3}
    sc = shipbs.paper_scenario()
    r = shipbs.simulate(sc, dt=dt, duration=8.0, sensor=sensor, estimator="ekf")
    cfg = sensing.sensing_config(sensor, "ekf", dt, sc.vessel)
    step = AutopilotStep(
        shipbs.make_controller("nonsingular"), _core.PaperReference(), _core.make_estimator(cfg, sc.vessel)
    )
    step.reset()
    vessel = SimulatedVessel(sc.vessel, _core.PaperDisturbance(), cfg, dt, sc.eta0, sc.nu0)
    eta, tau, eta_hat = [], [], []
    for _ in range(len(r.t)):
        eta.append(vessel.eta)
        pose, velocity, _ = vessel.sample()
        out = step.step(vessel.t, dt, pose, velocity)
        tau.append(out.tau)
        eta_hat.append(out.eta_hat)
        vessel.advance(out.tau)
    assert np.array_equal(np.array(eta), r.eta) and np.array_equal(np.array(tau), r.tau)
    assert np.array_equal(np.array(eta_hat), r.eta_hat)


def test_the_step_holds_tau_without_a_pose():
    step = parameters.build_autopilot(parameters.configure("autopilot", {"estimator.enabled": False}))
    step.reset()
    first = step.step(0.0, 0.02, np.array([-0.5, 0.6, 0.7]), np.zeros(3))
    held = step.step(0.02, 0.02, None, None)
    assert held.status == int(shipbs.Status.NonFiniteInput) and held.tau.tolist() == first.tau.tolist()


def test_latency_path_bytes_are_what_rclpy_reads_and_writes():
    # rclpy's own (de)serializer is the reference for the struct-packed messages of the fast path
    from rclpy.serialization import deserialize_message

    w = deserialize_message(messages.wrench_bytes(2.5, np.array([1.0, -2.0, 3.5])), WrenchStamped)
    assert (w.header.stamp.sec, w.header.stamp.nanosec, w.header.frame_id) == (2, 500_000_000, "base_link")
    f = w.wrench
    assert [f.force.x, f.force.y, f.force.z, f.torque.x, f.torque.y, f.torque.z] == [1.0, -2.0, 0.0, 0.0, 0.0, 3.5]
    for frames in (("world_ned", "base_link"), ("odom", "b"), ("", "a_long_child_frame")):
        for nu in (np.array([0.1, 0.2, 0.3]), None):
            m = messages.odometry(7.125, np.array([1.0, -2.0, 0.4]), nu)
            m.header.frame_id, m.child_frame_id = frames
            t, eta, got = messages.pose_of_bytes(serialize_message(m))
            ref = messages.pose_of(m)
            assert t == ref[0] and eta.tolist() == ref[1].tolist()
            assert (got is None and nu is None) or got.tolist() == nu.tolist()
    with pytest.raises(ValueError, match="CDR"):
        messages.pose_of_bytes(b"\x00\x00\x00\x00" + bytes(100))


def test_the_timer_callback_receives_rclpy_timer_info():
    # rclpy's executor passes the TimerInfo to the parameter annotated with the class itself
    import inspect

    from rclpy.timer import TimerInfo
    from shipbs.ros.nodes import with_timer_info

    got = []
    cb = with_timer_info(got.append)
    (param,) = inspect.signature(cb).parameters.values()
    assert param.annotation is TimerInfo
    info = TimerInfo(expected_call_time=5, actual_call_time=7)
    cb(info)
    assert got == [info]


def test_the_step_with_actuators_is_the_simulators_step():
    # allocation onto CyberShip II's actuators in the step, the plant driven by what they deliver
    dt, sensor = 0.02, {"pose": {"rate": 50}}
    sc = shipbs.lab_scenario()  # the lab's gains, limits, saturation-aware law and disturbance
    r = shipbs.simulate(sc, dt=dt, duration=4.0, sensor=sensor, estimator="ekf")
    values = parameters.configure("autopilot", {"allocation.enabled": True})
    cfg = sensing.sensing_config(sensor, "ekf", dt, sc.vessel)
    ctrl = shipbs.make_controller(
        "nonsingular", sc.vessel, gains=sc.gains, limits=sc.limits, saturation_aware=sc.saturation_aware
    )
    step = AutopilotStep(
        ctrl, _core.PaperReference(), _core.make_estimator(cfg, sc.vessel), parameters.build_autopilot(values).actuators
    )
    step.reset()
    disturbance = _core.PaperDisturbance(LAB_DISTURBANCE_SCALE)
    vessel = SimulatedVessel(sc.vessel, disturbance, cfg, dt, sc.eta0, sc.nu0)
    eta, delivered = [], []
    for _ in range(len(r.t)):
        eta.append(vessel.eta)
        pose, velocity, _ = vessel.sample()
        out = step.step(vessel.t, dt, pose, velocity)
        assert out.command is not None and out.command.shape == (5,)
        delivered.append(out.tau_delivered)
        vessel.advance(out.tau_delivered)
    assert np.array_equal(np.array(delivered), r.tau_applied) and np.array_equal(np.array(eta), r.eta)
    m = messages.actuator_commands(out.command)
    assert list(m.data) == out.command.tolist() and m.layout.dim[0].label == "n1 n2 delta1 delta2 n3"


def test_a_trajectory_mission_sets_both_nodes(tmp_path):
    import tomllib
    from pathlib import Path

    path = Path(__file__).parents[1] / "examples" / "missions" / "trajectory_waypoints.toml"
    raw = tomllib.loads(path.read_text())
    ap, plant = parameters.mission_parameters(str(path))
    step = parameters.build_autopilot(parameters.configure("autopilot", ap))
    vessel = parameters.build_plant(parameters.configure("plant", plant))
    route = raw["route"]
    expected = _core.WaypointTrajectory(
        np.array(route["waypoints"], dtype=float), turn_distance=route["turn_distance"], ramp_time=route["ramp_time"]
    )
    for t in (0.0, 7.5, 33.0, 200.0):
        assert all(np.array_equal(a, b) for a, b in zip(step.reference.at(t), expected.at(t))), t
    assert list(step.controller.params.s1) == [raw["controller"]["gains"]["s1"]] * 3
    assert list(step.controller.params.limits.magnitude) == raw["controller"]["limits"]["magnitude"]
    assert vessel.eta.tolist() == raw["mission"]["eta0"] and vessel.dt == raw["mission"]["dt"]
    other = Path(__file__).parents[1] / "examples" / "missions" / "path_following_ilos.toml"
    with pytest.raises(ValueError, match=r"parameter 'reference.mission': .* is a 'path_following' mission"):
        parameters.mission_parameters(str(other))
    with pytest.raises(ValueError, match=r"parameter 'reference.mission': .*nothing.toml"):
        parameters.configure(
            "autopilot", {"reference.kind": "mission", "reference.mission": str(tmp_path / "nothing.toml")}
        )


def test_a_reference_from_a_topic(tmp_path):
    values = parameters.configure("autopilot", {"reference.kind": "topic", "reference.setpoint": [1.0, 2.0, 0.5]})
    ref = parameters.build_autopilot(values).reference
    assert [a.tolist() for a in ref.at(3.0)] == [[1.0, 2.0, 0.5], [0.0] * 3, [0.0] * 3]
    # an odometry message: pose at psi = pi/2 moving forward at 0.5 m/s: north-east velocity (0, 0.5)
    t, eta, nu = messages.pose_of(messages.odometry(10.0, np.array([4.0, 5.0, math.pi / 2]), np.array([0.5, 0.0, 0.1])))
    ref.set(t, eta, messages.world_velocity(eta, nu))
    eta_d, eta_d_dot, eta_d_ddot = ref.at(12.0)
    assert eta_d_dot == pytest.approx([0.0, 0.5, 0.1], abs=1e-15)
    assert eta_d == pytest.approx([4.0, 6.0, math.pi / 2 + 0.2], abs=1e-14) and not eta_d_ddot.any()
    with pytest.raises(ValueError, match="reference.kind"):
        from shipbs.ros.demo import check_demo

        check_demo(None, {"reference.kind": "topic"}, "odometry", 1.0, str(tmp_path / "out"))
    assert not (tmp_path / "out").exists()  # nothing made for a run refused


def test_the_example_parameter_file_loads():
    from pathlib import Path

    path = Path(__file__).parents[1] / "examples" / "ros" / "autopilot.yaml"
    values = parameters.configure("autopilot", parameter_file=path)
    assert values["topics.odometry"] == "/cybership/odom" and values["trigger"] == "odometry"
    step = parameters.build_autopilot(values)
    assert step.reference.at(100.0)[0].tolist() == [2.0, 1.0, 0.0]
    assert list(step.controller.params.limits.magnitude) == [8.0, 2.5, 2.0]


def test_without_the_ros_wheels_one_line_says_what_to_install():
    import subprocess
    import sys

    code = "import sys; sys.modules['rclpy'] = None; from shipbs.cli import main; sys.exit(main(['ros', 'plant']))"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1 and "shipbs[ros]" in proc.stderr


def _plant_run(env, seed, sensor, dt=0.02, duration=4.0):
    sc = shipbs.paper_scenario()
    r = shipbs.simulate(sc, dt=dt, duration=duration, sensor=sensor, estimator="ekf", environment=env, seed=seed)
    return sc, r


def _replay(vessel, tau):
    # the plant node's vessel fed the run's applied wrench, sample by sample
    eta, pose, velocity = [], [], []
    nan = np.full(3, np.nan)
    for k in range(len(tau)):
        eta.append(vessel.eta)
        p, v, _ = vessel.sample()
        pose.append(nan if p is None else p)
        velocity.append(nan if v is None else v)
        vessel.advance(tau[k])
    return np.array(eta), np.array(pose), np.array(velocity)


def test_the_plant_vessel_in_a_current_and_waves_is_the_simulators_plant():
    # A current in the plant, wave motion on the measured pose, the speed log through the water:
    # the same poses and samples as shipbs.simulate with the same environment and seed.
    env = shipbs.Environment(
        current_speed=0.05, current_direction=2.0, wave_significant_height=2.0, velocity_through_water=True
    )
    sensor = {"pose": {"rate": 25, "noise_std": 1e-3}, "velocity": {"rate": 50, "noise_std": 1e-3}}
    dt, seed = 0.02, 11
    sc, r = _plant_run(env, seed, sensor, dt)
    cfg = sensing.sensing_config(sensor, "ekf", dt, sc.vessel, env.wave)
    vessel = SimulatedVessel(sc.vessel, _core.PaperDisturbance(), cfg, dt, sc.eta0, sc.nu0, environment=env, seed=seed)
    eta, pose, velocity = _replay(vessel, r.tau_applied)
    # bit for bit: the same C++ current, waves, sensor and integrator on the same inputs
    assert eta.tobytes() == r.eta.tobytes()
    assert pose.tobytes() == r.eta_measured.tobytes() and velocity.tobytes() == r.nu_measured.tobytes()
    # and the sea is in it: without it the poses and samples differ
    calm = SimulatedVessel(sc.vessel, _core.PaperDisturbance(), cfg, dt, sc.eta0, sc.nu0, seed=seed)
    calm_eta, calm_pose, _ = _replay(calm, r.tau_applied)
    assert np.abs(calm_eta - eta).max() > 1e-3
    arrived = ~np.isnan(pose[:, 0])
    wave_std, noise_std = np.std((pose - eta)[arrived, :2]), np.std((calm_pose - calm_eta)[arrived, :2])
    assert wave_std > 3 * noise_std  # the wave motion on x, y beside the sensor's 1 mm noise


def test_the_plant_nodes_environment_parameters_come_from_the_field_list():
    defaults = parameters.plant_defaults()
    env = _core.Environment()
    for path in _core.Environment.FLAT_FIELDS.values():
        assert "environment." + ".".join(path) in defaults, path
    assert defaults["environment.wave.seed"] == parameters.ROS_DERIVED_SEED
    values = {
        "rate": 50.0,
        "environment.current.speed": 0.05,
        "environment.current.direction": 2.0,
        "environment.wave.significant_height": 2.0,
        "environment.velocity_through_water": True,
        "sensor.velocity.enabled": True,
        "sensor.velocity.rate": 50.0,
        "seed": 11,
    }
    vessel = parameters.build_plant(parameters.configure("plant", values))
    env = shipbs.Environment(
        current_speed=0.05, current_direction=2.0, wave_significant_height=2.0, velocity_through_water=True
    )
    sensor = {"pose": {"rate": 50}, "velocity": {"rate": 50}}
    sc, r = _plant_run(env, 11, sensor, 0.02, 2.0)
    eta, pose, velocity = _replay(vessel, r.tau_applied)
    assert eta.tobytes() == r.eta.tobytes() and pose.tobytes() == r.eta_measured.tobytes()
    assert velocity.tobytes() == r.nu_measured.tobytes()
    with pytest.raises(ValueError, match="environment.current.speed"):
        parameters.configure("plant", {"environment.current.speed": -1.0})
    with pytest.raises(ValueError, match="'seed'"):
        parameters.configure("plant", {"seed": -2})


def test_a_missions_current_and_waves_reach_the_plant_node(tmp_path):
    from pathlib import Path

    from shipbs.mission.config import load
    from shipbs.mission.runner import environment

    base = (Path(__file__).parents[1] / "examples" / "missions" / "trajectory_waypoints.toml").read_text()
    path = tmp_path / "sea.toml"
    path.write_text(
        base + "\n[environment.current]\nspeed = 0.05\ndirection = 2.0\n"
        "\n[environment.waves]\nsignificant_height = 2.0\nseed = 4\n"
    )
    _, plant = parameters.mission_parameters(str(path))
    vessel = parameters.build_plant(parameters.configure("plant", plant))
    expected = environment(load(str(path)))
    assert vessel.environment == expected
    assert expected.current.speed == 0.05 and expected.wave.significant_height == 2.0 and expected.wave.seed == 4


def test_a_mission_with_a_gains_preset_sets_the_autopilot():
    # "lab" gains (a preset name, not a table) were a TypeError before
    from pathlib import Path

    from shipbs.actuators import lab_gains

    path = Path(__file__).parents[1] / "examples" / "missions" / "lab_day_route_trajectory.toml"
    ap, plant = parameters.mission_parameters(str(path))
    step = parameters.build_autopilot(parameters.configure("autopilot", ap))
    vessel = parameters.build_plant(parameters.configure("plant", plant))
    expected = lab_gains(shipbs.cybership2(), dt=vessel.dt).as_dict()
    for name in ("k1", "k2", "s1", "gamma", "l1", "l2"):
        got = step.controller.params
        for part in _core.ControllerParams.FLAT_FIELDS[name]:
            got = getattr(got, part)
        assert np.array_equal(got, np.broadcast_to(expected[name], np.shape(got))), name
    assert vessel.environment.current.speed > 0 and vessel.environment.wave.significant_height > 0
