"""Files written whole or not at all: every file shipbs writes goes through here.

The data is written to a temporary name in the target's directory, flushed and fsynced,
then renamed over the target (``os.replace``, atomic on POSIX and Windows). A failure at
any point (a full disk, a serialiser that raises, Ctrl-C) removes the temporary file and
leaves an existing target exactly as it was.
"""

from __future__ import annotations

import contextlib
import os
import signal
import tempfile
import threading
import tomllib
from pathlib import Path
from typing import IO, Iterator, Union

PathLike = Union[str, "os.PathLike[str]"]

# Read once at import: os.umask() can only be read by setting it, which is not thread-safe.
_UMASK = os.umask(0o022)
os.umask(_UMASK)


@contextlib.contextmanager
def atomic_open(path: PathLike, mode: str = "w", **kwargs) -> Iterator[IO]:
    """``open(path, mode)`` for writing, replaced into place only when the block ends without
    an exception. ``mode`` is "w" (text; ``newline``/``encoding`` accepted) or "wb"."""
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_open mode must be 'w' or 'wb', got {mode!r}")
    target = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent or ".")
    try:
        with os.fdopen(fd, mode, **kwargs) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        # mkstemp makes the file 0600; give it the mode a plain open() would have.
        os.chmod(tmp, 0o666 & ~_UMASK)
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def deferred_interrupt() -> Iterator[None]:
    """Holds Ctrl-C (SIGINT) until the block ends, then raises KeyboardInterrupt: for the few
    renames that make a set of files appear together. Outside the main thread (where no
    handler can be set) the block runs as it is."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: caught.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
    if caught:
        raise KeyboardInterrupt


def write_text(path: PathLike, text: str) -> Path:
    with atomic_open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return Path(path)


def write_bytes(path: PathLike, data: bytes) -> Path:
    with atomic_open(path, "wb") as f:
        f.write(data)
    return Path(path)


def check_writable_dir(path: PathLike, option: str) -> Path:
    """Create directory ``path`` if needed and prove it takes a file; ValueError naming
    ``option`` and the path otherwise (before any work is done)."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ValueError(f"{option} {str(p)!r} is a file, not a directory")
    try:
        p.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=p):
            pass
    except OSError as e:
        raise ValueError(f"{option} {str(p)!r} is not a writable directory ({e.strerror or e})") from None
    return p


def check_writable_file(path: PathLike, option: str) -> Path:
    """The file ``path`` can be created or replaced (its directory exists and takes a file)."""
    p = Path(path)
    if p.is_dir():
        raise ValueError(f"{option} {str(p)!r} is a directory, not a file")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise ValueError(f"{option} {str(p)!r}: directory {str(parent)!r} does not exist")
    try:
        with tempfile.TemporaryFile(dir=parent):
            pass
    except OSError as e:
        raise ValueError(
            f"{option} {str(p)!r}: directory {str(parent)!r} is not writable ({e.strerror or e})"
        ) from None
    return p


def read_toml(path: PathLike, what: str, error: type[ValueError] = ValueError) -> dict:
    """A TOML file's table. Every way it can fail is one `error` naming the file: missing, a
    directory, unreadable, not UTF-8, not TOML. `what` names the kind of file ("mission file")."""
    p = Path(path)
    try:
        with p.open("rb") as f:
            return tomllib.load(f)
    except FileNotFoundError:
        raise error(f"{p}: no such file") from None
    except IsADirectoryError:
        raise error(f"{p} is a directory, not a {what}") from None
    except OSError as e:
        raise error(f"{p}: cannot be read ({e.strerror or e})") from None
    except UnicodeDecodeError as e:
        raise error(f"{p}: not UTF-8 text, not a {what} ({e.reason} at byte {e.start})") from None
    except tomllib.TOMLDecodeError as e:
        raise error(f"{p}: not valid TOML: {e}") from None
