"""Command-line option types and the one-line usage error, shared by every shipbs command."""

from __future__ import annotations

import argparse
import math
import sys

# -- option types: argparse names the option in the error ("argument --dt: ...") -----------


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None


def positive_float(text: str) -> float:
    """A finite number > 0 (a time, a period, a gain)."""
    v = _number(text)
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, got {text!r}")
    return v


def nonnegative_float(text: str) -> float:
    v = _number(text)
    if not (math.isfinite(v) and v >= 0):
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0, got {text!r}")
    return v


def positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer >= 1, got {text!r}") from None
    if not 1 <= v <= 2**31 - 1:
        raise argparse.ArgumentTypeError(f"must be an integer in [1, {2**31 - 1}], got {text!r}")
    return v


def usage_error(command: str, message: str) -> int:
    """Print a command-line mistake as one line; the exit status of a usage error."""
    print(f"shipbs {command}: error: {message}", file=sys.stderr)
    return 2
