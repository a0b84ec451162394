"""The `shipbs` command line.

Every command checks its options before it starts: a mistake is one line on stderr naming
the option and the value, with exit status 2.
"""

from __future__ import annotations

import argparse
import functools
import importlib
import sys
import time
from pathlib import Path
from typing import Callable, NoReturn, Optional, Sequence

from .arguments import nonnegative_float, positive_float, positive_int, usage_error

DESCRIPTION = """\
Finite-time trajectory tracking of a marine surface vessel (CyberShip II): simulate the
paper's scenario, reproduce the paper's figures and claims, or run parameter sweeps."""

EPILOG = """\
examples:
  shipbs run                                   # 300 s of the paper scenario, nonsingular law
  shipbs run --controller singular --s 10 --duration 60 --save run.npz
  shipbs paper --out paper-output              # every figure, table and verdict (~1 min)
  shipbs sweep examples/sweep_gains.toml --out sweep-out --workers 2

'shipbs COMMAND --help' lists the options of a command with their defaults."""

# Subcommands implemented in other modules, imported only when used (keeps --help fast):
# name -> (module with add_arguments(parser) and main(args) -> exit code, one-line help).
LAZY_COMMANDS = {
    "paper": ("shipbs.paper", "reproduce the paper's figures, tables and claims (SPEC §9)"),
    "sweep": ("shipbs.sweep", "run a parameter sweep described in a TOML file"),
    "ros": ("shipbs.ros.command", "ROS 2 nodes: the autopilot, the plant, a demo of both (needs shipbs[ros])"),
}
SAVE_SUFFIXES = (".npz", ".csv")


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line (no usage dump), exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")


def _add_run(sub: argparse._SubParsersAction) -> None:
    from . import _core
    from .simulation import CONTROLLERS

    p = sub.add_parser(
        "run",
        help="simulate the paper scenario once and print a metrics summary",
        description="Simulate the paper scenario (SPEC §9) with one controller and print a short "
        "metrics summary; exit status 1 if the plant diverged.",
        epilog="example: shipbs run --controller singular --s 10 --duration 60 --save run.npz",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    option = functools.partial(p.add_argument, action=_Given)  # records which options were given
    option("--controller", default="nonsingular", choices=CONTROLLERS, help="the control law")
    option("--duration", type=positive_float, default=300.0, help="simulated time [s]")
    option("--dt", type=positive_float, default=1e-3, help="controller sample period h [s]")
    option("--substeps", type=positive_int, default=1, help="plant RK4 steps per sample")
    option(
        "--discretization",
        default="implicit",
        choices=_core.DISCRETIZATIONS,
        help="of the observer, command filter and compensator",
    )
    option("--s", type=positive_float, default=1.0, metavar="S", help="the gains s1 = s2 = S")
    option(
        "--noise",
        type=nonnegative_float,
        default=0.0,
        metavar="STD",
        help="measurement noise std on eta and nu (0: none)",
    )
    option(
        "--disturbance",
        default="paper",
        choices=["paper", "paper_tenth", "zero"],
        help="the disturbance: (50), (50)/10 or none",
    )
    option(
        "--save",
        default=None,
        metavar="PATH",
        help="save the result: PATH ending in .npz (all arrays, SimulationResult.load) or .csv",
    )
    option(
        "--mcap",
        default=None,
        metavar="PATH",
        help="also write the run as an MCAP file (ROS 2 messages; shipbs.read_mcap reads it back)",
    )
    p.add_argument(
        "mission",
        nargs="?",
        default=None,
        metavar="MISSION.toml",
        help="run a mission file instead (shipbs.mission; of the options, only --controller, --duration, --out and --mcap apply)",
    )
    option("--out", default=None, metavar="DIR", help="mission output directory (default: next to the file)")
    p.set_defaults(func=_run)


def _check_save(path: Optional[str]) -> None:
    """Refuse a --save the run could not write, before the run."""
    if path is None:
        return
    from .files import check_writable_file

    if Path(path).suffix not in SAVE_SUFFIXES:
        raise ValueError(f"--save {path!r} must end in .npz or .csv (the format is chosen by the suffix)")
    check_writable_file(path, "--save")


def _check_mcap(path: Optional[str]) -> None:
    if path is None:
        return
    from .files import check_writable_file

    if Path(path).suffix != ".mcap":
        raise ValueError(f"--mcap {path!r} must end in .mcap")
    check_writable_file(path, "--mcap")


# The options of `shipbs run` that apply to a mission file too (the file's value is overridden).
MISSION_OPTIONS = ("controller", "duration", "out", "mcap")


class _Given(argparse.Action):
    """Stores the value and records that the option was given (for a mission file: an option
    given that does not apply is an error, not silently ignored)."""

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, values)
        namespace.given = {*getattr(namespace, "given", ()), self.dest}


def _run(args: argparse.Namespace) -> int:
    given = set(getattr(args, "given", ()))
    try:
        _check_mcap(args.mcap)
    except ValueError as e:
        return usage_error("run", str(e))
    if args.mission:
        from shipbs.mission.runner import main

        ignored = sorted(given - set(MISSION_OPTIONS))
        if ignored:
            names = ", ".join("--" + n for n in ignored)
            return usage_error(
                "run",
                f"{names}: not an option of a mission file (set it in {args.mission}; only "
                "--controller, --duration, --out and --mcap apply to a mission)",
            )
        return main(
            args.mission,
            args.out,
            controller=args.controller if "controller" in given else None,
            duration=args.duration if "duration" in given else None,
            mcap=args.mcap,
        )
    if "out" in given:
        return usage_error("run", "--out is the output directory of a mission file; for this run use --save PATH")
    try:
        _check_save(args.save)
    except ValueError as e:
        return usage_error("run", str(e))
    import shipbs

    sc = shipbs.paper_scenario().replace(disturbance=args.disturbance)
    sc = sc.replace(gains=sc.gains.replace(s1=args.s, s2=args.s))
    start = time.perf_counter()
    r = shipbs.simulate(
        sc,
        args.controller,
        dt=args.dt,
        substeps=args.substeps,
        duration=args.duration,
        discretization=args.discretization,
        noise_std=args.noise or None,
    )
    wall = time.perf_counter() - start
    print(r.summary())
    print(f"wall time {wall:.2f} s")
    if args.save:
        path = r.to_csv(args.save) if args.save.endswith(".csv") else r.save(args.save)
        print(f"saved {path}")
    if args.mcap:
        print(f"wrote {r.to_mcap(args.mcap)}")
    return 1 if r.summary["plant_diverged"] else 0


def _lazy(module: str) -> Callable[[argparse.Namespace], int]:
    def run(args: argparse.Namespace) -> int:
        return int(importlib.import_module(module).main(args) or 0)

    return run


def build_parser(argv: Sequence[str] = ()) -> argparse.ArgumentParser:
    parser = Parser(
        prog="shipbs", description=DESCRIPTION, epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    from . import __version__

    parser.add_argument("--version", action="version", version=f"shipbs {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    _add_run(sub)
    for name, (module, help_text) in LAZY_COMMANDS.items():
        p = sub.add_parser(
            name, help=help_text, description=help_text, formatter_class=argparse.ArgumentDefaultsHelpFormatter
        )
        if name == _command(argv):
            try:
                importlib.import_module(module).add_arguments(p)
            except ModuleNotFoundError as e:
                if e.name != module:
                    raise
                p.set_defaults(func=lambda a, m=module: _missing(m))
                continue
        p.set_defaults(func=_lazy(module))
    return parser


def _command(argv: Sequence[str]) -> Optional[str]:
    """The subcommand named in argv: its first token that is not an option."""
    return next((a for a in argv if not a.startswith("-")), None)


def _missing(module: str) -> int:
    print(f"shipbs: {module} is not available in this installation", file=sys.stderr)
    return 2


def main(argv: Optional[Sequence[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(argv)
    args = parser.parse_args(argv)
    if getattr(args, "func", None) is None:
        parser.print_help()
        return 0
    return int(args.func(args))


if __name__ == "__main__":
    sys.exit(main())
