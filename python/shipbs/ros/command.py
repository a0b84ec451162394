"""`shipbs ros autopilot|plant|demo`: the nodes and a closed loop of both (docs/onboard.md).

    shipbs ros autopilot [--params-file FILE.yaml] [-p NAME:=VALUE ...] [--ros-args ...]
    shipbs ros plant     [--params-file FILE.yaml] [-p NAME:=VALUE ...] [--ros-args ...]
    shipbs ros demo      [--duration S] [--out DIR] [--params-file FILE.yaml] [-p NAME:=VALUE ...]

The parameters are checked before a node starts: a bad one is one line on stderr naming it,
exit status 2. Everything after ``--ros-args`` goes to ROS (remappings, logging, ...).
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from ..arguments import positive_float, usage_error


def add_arguments(p: argparse.ArgumentParser) -> None:
    sub = p.add_subparsers(dest="ros_command", metavar="NODE", required=True)
    for name, text in (
        ("autopilot", "the autopilot node: odometry in, wrench out (estimator + controller)"),
        ("plant", "the plant node: the simulated vessel, sea and sensor, on the wall clock"),
        ("demo", "both nodes as two processes for --duration s; writes the result and an MCAP file"),
    ):
        q = sub.add_parser(name, help=text, description=text, formatter_class=argparse.ArgumentDefaultsHelpFormatter)
        q.add_argument("--params-file", default=None, metavar="FILE.yaml", help="a ros__parameters YAML file")
        q.add_argument(
            "-p",
            dest="overrides",
            action="append",
            default=[],
            metavar="NAME:=VALUE",
            help="set one parameter (VALUE read as YAML: 0.1, [1, 2, 3], ekf); repeatable",
        )
        q.add_argument(
            "--realtime",
            type=int,
            default=80 if name == "demo" else 0,
            metavar="PRIORITY",
            help="run SCHED_FIFO at PRIORITY with mlockall where permitted (0: no)",
        )
        if name == "demo":
            q.add_argument("--duration", type=positive_float, default=60.0, help="simulated time [s]")
            q.add_argument("--out", default="ros-demo", metavar="DIR", help="output directory")
            q.add_argument("--trigger", default="odometry", choices=["timer", "odometry"], help="autopilot trigger")
            q.add_argument(
                "--mission",
                default=None,
                metavar="MISSION.toml",
                help="a trajectory-mode mission: its route, controller, gains, dt and initial state (default: the paper's ellipse)",
            )
        q.add_argument("--ros-args", dest="ros_args", nargs=argparse.REMAINDER, default=[], help="passed to ROS")
    p.set_defaults(func=main)


def parse_overrides(items: list[str]) -> dict[str, Any]:
    """{name: value} of -p NAME:=VALUE options (VALUE as a YAML scalar or list)."""
    import yaml

    out = {}
    for item in items:
        name, sep, text = item.partition(":=")
        if not sep or not name:
            raise ValueError(f"-p {item!r} must be NAME:=VALUE")
        try:
            out[name] = yaml.safe_load(text)
        except yaml.YAMLError:
            raise ValueError(f"-p {item!r}: the value is not YAML") from None
    return out


def main(args: argparse.Namespace) -> int:
    from . import parameters

    command = f"ros {args.ros_command}"
    try:
        overrides = parse_overrides(args.overrides)
        if args.ros_command == "demo":
            from .demo import check_demo

            if not 0 <= args.realtime <= 99:
                raise ValueError(f"--realtime must be in [0, 99], got {args.realtime}")
            setup = check_demo(
                args.params_file, overrides, args.trigger, args.duration, args.out, args.realtime, args.mission
            )
        else:
            if not 0 <= args.realtime <= 99:
                raise ValueError(f"--realtime must be in [0, 99], got {args.realtime}")
            values = parameters.configure(args.ros_command, overrides, args.params_file)
    except ValueError as e:
        return usage_error(command, str(e))
    try:
        import rclpy  # noqa: F401  (the wheels of the ros extra)
    except ModuleNotFoundError:
        return usage_error(command, "needs the ROS 2 wheels: pip install 'shipbs[ros]'")
    if args.ros_command == "demo":
        from .demo import run_demo

        try:
            return run_demo(setup)
        except RuntimeError as e:  # a node did not come up or exited: said in one line
            print(f"shipbs {command}: error: {e}", file=sys.stderr)
            return 1
    from .nodes import AutopilotNode, PlantNode, spin

    node = AutopilotNode if args.ros_command == "autopilot" else PlantNode
    return spin(lambda: node(values), args.ros_args, args.realtime)
