"""Every file shipbs writes is replaced whole or left as it was: a full disk midway through
a write (simulated) leaves the old file intact and no temporary file behind."""

import errno
import os

import numpy as np
import pytest
import shipbs
from shipbs import files
from shipbs.sweep import SweepResult, sweep


class FullDisk:
    """A writable file that takes ``room`` bytes (or characters), then fails like a full disk."""

    def __init__(self, real, room):
        self.real, self.room = real, room

    def write(self, b):
        if len(b) > self.room:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        self.room -= len(b)
        return self.real.write(b)

    def __getattr__(self, name):  # tell, seek, flush, fileno, close ...
        return getattr(self.real, name)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.real.close()


@pytest.fixture
def full_disk(monkeypatch):
    """After this, files written through shipbs.files fail after 100 bytes."""
    real_fdopen = os.fdopen

    def fdopen(fd, mode="r", **kwargs):
        return FullDisk(real_fdopen(fd, mode, **kwargs), room=100)

    monkeypatch.setattr(files.os, "fdopen", fdopen)


def assert_untouched(path, before):
    assert path.read_bytes() == before
    leftovers = [p.name for p in path.parent.iterdir() if p.name.endswith(".tmp")]
    assert leftovers == []


@pytest.fixture(scope="module")
def result():
    return shipbs.simulate(shipbs.paper_scenario(), duration=0.5)


@pytest.fixture(scope="module")
def sweep_result():
    return sweep(base={"duration": 0.2}, grid={"k2": [100.0, 120.0]}, after=0.1, progress=False)


WRITERS = {
    "SimulationResult.save": (lambda r, s, p: r.save(p), "run.npz"),
    "SimulationResult.to_csv": (lambda r, s, p: r.to_csv(p), "run.csv"),
    "SweepResult.save": (lambda r, s, p: s.save(p), "table.npz"),
    "SweepResult.to_csv": (lambda r, s, p: s.to_csv(p), "table.csv"),
    "files.write_text": (lambda r, s, p: files.write_text(p, "x" * 1000), "summary.md"),
}


@pytest.mark.parametrize("name", WRITERS)
def test_a_full_disk_leaves_the_old_file_as_it_was(tmp_path, result, sweep_result, full_disk, name):
    write, filename = WRITERS[name]
    path = tmp_path / filename
    path.write_bytes(b"the old content, which must survive")
    before = path.read_bytes()
    with pytest.raises(OSError) as e:
        write(result, sweep_result, path)
    assert e.value.errno == errno.ENOSPC
    assert_untouched(path, before)


@pytest.mark.parametrize("name", WRITERS)
def test_writers_replace_the_file_whole(tmp_path, result, sweep_result, name):
    write, filename = WRITERS[name]
    path = tmp_path / filename
    path.write_bytes(b"old")
    write(result, sweep_result, path)
    assert path.read_bytes() != b"old" and len(path.read_bytes()) > 100
    assert [p.name for p in tmp_path.iterdir()] == [filename]
    # the mode a plain open() would give (mkstemp's is 0600)
    umask = os.umask(0)
    os.umask(umask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask


def test_the_saved_files_read_back(tmp_path, result, sweep_result):
    back = shipbs.SimulationResult.load(result.save(tmp_path / "r.npz"))
    np.testing.assert_array_equal(back.tau, result.tau)
    table = SweepResult.load(sweep_result.save(tmp_path / "t")).table
    assert (tmp_path / "t.npz").exists() and table.tobytes() == sweep_result.table.tobytes()


def test_an_exception_in_the_block_leaves_no_file(tmp_path):
    path = tmp_path / "x.txt"
    with pytest.raises(KeyboardInterrupt):
        with files.atomic_open(path, "w") as f:
            f.write("half")
            raise KeyboardInterrupt
    assert list(tmp_path.iterdir()) == []


def test_figures_are_written_whole(tmp_path, full_disk):
    from matplotlib.figure import Figure
    from shipbs.paper import figures

    path = tmp_path / "fig.png"
    path.write_bytes(b"old figure")
    fig = Figure()
    fig.subplots().plot([0, 1], [1, 0])
    with pytest.raises(OSError):
        figures._save(fig, str(path))
    assert_untouched(path, b"old figure")


def test_writable_checks_name_the_option(tmp_path):
    f = tmp_path / "file"
    f.write_text("")
    with pytest.raises(ValueError, match=r"--out '.*file' is a file, not a directory"):
        files.check_writable_dir(f, "--out")
    with pytest.raises(
        ValueError,
        match=r"--save '/nonexistent/dir/x.npz': directory '/nonexistent/dir' "
        r"does not exist",
    ):
        files.check_writable_file("/nonexistent/dir/x.npz", "--save")
    if os.geteuid() != 0:  # root writes anywhere
        ro = tmp_path / "ro"
        ro.mkdir(mode=0o500)
        with pytest.raises(ValueError, match="not a writable directory"):
            files.check_writable_dir(ro, "--out")
