"""The `shipbs` command: `run` (one simulation, a short metrics summary), and `paper`
and `sweep`, which are loaded only when used (modules shipbs.paper and shipbs.sweep,
each with add_arguments(parser) and main(args) -> int)."""
from __future__ import annotations

import argparse
import importlib
import sys
import time
from typing import Optional, Sequence

# Subcommands implemented in other modules: name -> (module, one-line help).
LAZY_COMMANDS = {
    "paper": ("shipbs.paper", "reproduce the paper's figures and claims"),
    "sweep": ("shipbs.sweep", "parameter sweeps over gains, sample periods and noise"),
}


def _add_run(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="simulate the paper scenario and print a metrics summary",
                       description="Simulate the paper scenario (SPEC §9) and print a short metrics summary.")
    p.add_argument("--controller", default="nonsingular",
                   choices=["traditional", "singular", "nonsingular", "paper_literal"])
    p.add_argument("--duration", type=float, default=300.0, help="simulated time [s] (default 300)")
    p.add_argument("--dt", type=float, default=1e-3, help="controller sample period [s] (default 1e-3)")
    p.add_argument("--substeps", type=int, default=1, help="plant RK4 steps per sample (default 1)")
    p.add_argument("--discretization", default="implicit", choices=["implicit", "explicit"])
    p.add_argument("--s", type=float, default=None, metavar="S", help="set s1 = s2 = S (default 1)")
    p.add_argument("--noise", type=float, default=None, metavar="STD", help="measurement noise std on eta and nu")
    p.add_argument("--disturbance", default="paper", choices=["paper", "paper_tenth", "zero"])
    p.add_argument("--save", default=None, metavar="PATH", help="save the result (.npz, or .csv)")
    p.add_argument("mission", nargs="?", default=None, metavar="MISSION.toml",
                   help="run a mission file instead (shipbs.mission; the options above do not apply)")
    p.add_argument("--out", default=None, metavar="DIR", help="mission output directory (default: next to the file)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    if args.mission:
        from shipbs.mission.runner import main
        return main(args.mission, args.out)
    import shipbs

    sc = shipbs.paper_scenario().replace(disturbance=args.disturbance)
    if args.s is not None:
        sc = sc.replace(gains=sc.gains.replace(s1=args.s, s2=args.s))
    start = time.perf_counter()
    r = shipbs.simulate(sc, args.controller, dt=args.dt, substeps=args.substeps, duration=args.duration,
                        discretization=args.discretization, noise_std=args.noise)
    wall = time.perf_counter() - start
    print(r.summary())
    print(f"wall time {wall:.2f} s")
    if args.save:
        path = r.to_csv(args.save) if args.save.endswith(".csv") else r.save(args.save)
        print(f"saved {path}")
    return 1 if r.summary["plant_diverged"] else 0


def _lazy(module: str):
    def run(args: argparse.Namespace) -> int:
        return int(importlib.import_module(module).main(args) or 0)
    return run


def build_parser(argv: Sequence[str] = ()) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="shipbs", description=__doc__.split("\n\n")[0].replace("\n", " "))
    from . import __version__
    parser.add_argument("--version", action="version", version=f"shipbs {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    _add_run(sub)
    for name, (module, help_text) in LAZY_COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        # Import the module only when its subcommand is the one given (keeps --help fast).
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
