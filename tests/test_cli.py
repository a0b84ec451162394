"""The command line: every user mistake is one line naming the option and the value, exit
status 2, before any work starts; the help is written for users."""

import time

import pytest
from shipbs import cli


def call(argv, capsys):
    """(exit status, stdout, stderr) of `shipbs argv`, in this process."""
    try:
        code = cli.main(argv)
    except SystemExit as e:
        code = e.code
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def config(tmp_path):
    path = tmp_path / "sweep.toml"
    path.write_text("[base]\nduration = 0.2\n[grid]\nk2 = [100.0, 120.0]\n")
    return path


def mistakes(tmp_path, config):
    a_file = tmp_path / "a_file"
    a_file.write_text("")
    binary = tmp_path / "binary.toml"
    binary.write_bytes(bytes(range(256)))
    out = str(tmp_path / "out")
    (tmp_path / "sub.npz").mkdir()
    # (argv, words the one line must hold)
    return [
        (["run", "--dt", "0"], ["--dt", "'0'"]),
        (["run", "--dt", "-1"], ["--dt", "'-1'"]),
        (["run", "--dt", "nan"], ["--dt", "'nan'"]),
        (["run", "--dt", "fast"], ["--dt", "'fast'"]),
        (["run", "--duration", "inf"], ["--duration", "'inf'"]),
        (["run", "--substeps", "0"], ["--substeps", "'0'"]),
        (["run", "--substeps", str(2**31)], ["--substeps", str(2**31)]),
        (["run", "--noise", "-1"], ["--noise", "'-1'"]),
        (["run", "--s", "0"], ["--s", "'0'"]),
        (["run", "--controller", "nonsingualr"], ["--controller", "'nonsingualr'"]),
        (["run", "--save", "/nonexistent/dir/x.npz"], ["--save", "/nonexistent/dir/x.npz", "does not exist"]),
        (["run", "--save", str(tmp_path / "x.txt")], ["--save", "x.txt", ".npz or .csv"]),
        (["run", "--save", str(tmp_path / "sub.npz")], ["--save", "sub.npz", "directory"]),
        (["sweep", str(config), "--out", str(a_file)], ["--out", str(a_file), "not a directory"]),
        (["sweep", str(tmp_path), "--out", out], [str(tmp_path), "is a directory"]),
        (["sweep", str(binary), "--out", out], [str(binary), "not UTF-8"]),
        (["sweep", str(tmp_path / "missing.toml"), "--out", out], ["missing.toml", "no such file"]),
        (["sweep", str(config), "--out", out, "--workers", "0"], ["--workers", "'0'"]),
        (["sweep", str(config), "--out", out, "--max-runs", "-5"], ["--max-runs", "'-5'"]),
        (
            ["sweep", str(config), "--out", out, "--dask", "tcp://127.0.0.1:9", "--dask-timeout", "1"],
            ["--dask", "tcp://127.0.0.1:9"],
        ),
        (["sweep", str(config), "--out", out, "--resume", "--fresh"], ["--resume", "--fresh"]),
        (["paper", "--out", str(a_file)], ["--out", str(a_file), "not a directory"]),
        (["paper", "--duration", "0.001", "--out", out], ["--duration", "0.001"]),
        (["paper", "--duration", "abc", "--out", out], ["--duration", "'abc'"]),
        (["paper", "--jobs", "0", "--out", out], ["--jobs", "0"]),
    ]


def test_every_mistake_is_one_line_naming_option_and_value_exit_2_before_any_work(tmp_path, config, capsys):
    for argv, words in mistakes(tmp_path, config):
        start = time.perf_counter()
        code, out, err = call(argv, capsys)
        took = time.perf_counter() - start
        assert code == 2, (argv, code, err)
        lines = err.strip().splitlines()
        assert len(lines) == 1, (argv, err)
        assert lines[0].startswith("shipbs"), (argv, err)
        assert "Traceback" not in err and "usage:" not in err
        for w in words:
            assert w in lines[0], (argv, w, lines[0])
        assert out == "", (argv, out)  # nothing ran, nothing was printed
        assert took < 5, (argv, took)  # refused before the work (the dask case waits 1 s)
        # nothing was written (the sweep/paper output directory may only be created empty)
        assert not (tmp_path / "out").exists() or list((tmp_path / "out").iterdir()) == [], argv


def test_an_unwritable_out_directory_is_refused(tmp_path, config, capsys, monkeypatch):
    from shipbs import files

    def refuse(*args, **kwargs):  # what a read-only directory does (root would write anyway)
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(files.tempfile, "TemporaryFile", refuse)
    for argv in (
        ["sweep", str(config), "--out", str(tmp_path / "o")],
        ["paper", "--out", str(tmp_path / "o")],
        ["run", "--save", str(tmp_path / "r.npz")],
    ):
        code, out, err = call(argv, capsys)
        assert code == 2 and "writable" in err and "Permission denied" in err and out == "", argv


def test_help_is_written_for_users_with_an_example_per_command(capsys):
    code, out, _ = call(["--help"], capsys)
    assert code == 0
    assert "add_arguments" not in out and "main(args)" not in out
    for example in ("shipbs run", "shipbs paper --out", "shipbs sweep examples/"):
        assert example in out
    for command in ("run", "paper", "sweep"):
        code, out, _ = call([command, "--help"], capsys)
        assert code == 0 and "example:" in out, command


def test_run_help_shows_every_default(capsys):
    _, out, _ = call(["run", "--help"], capsys)
    text = " ".join(out.split())
    for default in (
        "(default: nonsingular)",
        "(default: 300.0)",
        "(default: 0.001)",
        "(default: 1)",
        "(default: implicit)",
        "(default: 1.0)",
        "(default: 0.0)",
        "(default: paper)",
        "(default: None)",
    ):
        assert default in text, default


def test_run_saves_npz_and_csv_under_the_name_given(tmp_path, capsys):
    for name in ("r.npz", "r.csv"):
        code, out, _ = call(["run", "--duration", "0.2", "--save", str(tmp_path / name)], capsys)
        assert code == 0 and f"saved {tmp_path / name}" in out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.csv", "r.npz"]
