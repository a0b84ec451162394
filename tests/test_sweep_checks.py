"""A sweep's checks: the lab disturbance scale, error rows naming the sweep run, a bad
--resume journal, a sweep whose every run fails, an --out directory that holds results."""

import json
import textwrap

import numpy as np
import shipbs
from shipbs import cli
from shipbs.actuators import LAB_DISTURBANCE_SCALE, lab_scenario
from shipbs.sweep.fields import apply_fields


def test_lab_disturbance_under_wave_drift_fields_keeps_the_lab_scale():
    """A wave_drift_* field adds drift to the scenario's own disturbance: for the lab
    scenario that is (50) times LAB_DISTURBANCE_SCALE, the scale the preset uses; the plant
    feels both (its logged d)."""
    mean = [0.3, -0.1, 0.0]  # a constant drift
    scenario, kwargs = apply_fields(lab_scenario(), {"wave_drift_mean": mean, "duration": 0.5})
    r = shipbs.simulate(scenario, **kwargs)
    expected = shipbs.PaperDisturbance(LAB_DISTURBANCE_SCALE)
    d = np.array([expected.at(t) for t in r.t]) + mean
    np.testing.assert_allclose(r.d, d, rtol=1e-12, atol=1e-15)


def write(tmp_path, text, name="sweep.toml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


FAILING = """
[base]
duration = 0.05
k1 = -1.0
[grid]
k2 = [100.0, 120.0]
"""
SMALL = """
[sweep]
after = 0.0
[base]
duration = 0.05
[grid]
k2 = [100.0, 120.0]
"""


def test_error_rows_name_the_sweep_runs_field_not_a_batch_index(tmp_path):
    from shipbs.sweep import sweep

    res = sweep(base={"duration": 0.05, "k1": -1.0}, grid={"k2": [100.0, 120.0]}, progress=False)
    for message in res.table["error"]:
        assert "runs[" not in str(message)
        assert str(message) == "ValueError: k1[0] must be > 0 and finite, got -1"


def test_a_sweep_whose_every_run_fails_exits_1_saying_so(tmp_path, capsys):
    cfg = write(tmp_path, FAILING)
    assert cli.main(["sweep", str(cfg), "--out", str(tmp_path / "o"), "--no-plots"]) == 1
    err = capsys.readouterr().err
    assert "no run finished ok" in err and "k1[0] must be > 0" in err
    assert (tmp_path / "o" / "table.csv").exists()  # the table of errors is still written


def test_a_sweep_with_some_ok_runs_exits_0(tmp_path):
    cfg = write(tmp_path, SMALL)
    assert cli.main(["sweep", str(cfg), "--out", str(tmp_path / "o"), "--no-plots"]) == 0


def test_out_holding_a_finished_sweep_is_refused_unless_resume_or_overwrite(tmp_path, capsys):
    cfg = write(tmp_path, SMALL)
    out = tmp_path / "o"
    assert cli.main(["sweep", str(cfg), "--out", str(out), "--no-plots"]) == 0
    capsys.readouterr()
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    assert cli.main(["sweep", str(cfg), "--out", str(out), "--no-plots"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--out" in err and "not empty" in err and "--overwrite" in err
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before  # untouched
    # a file of the user's counts too
    other = tmp_path / "other"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    assert cli.main(["sweep", str(cfg), "--out", str(other), "--no-plots"]) == 2
    capsys.readouterr()
    # asked for: --resume (nothing left to run) or --overwrite
    assert cli.main(["sweep", str(cfg), "--out", str(out), "--no-plots", "--resume"]) == 0
    assert cli.main(["sweep", str(cfg), "--out", str(out), "--no-plots", "--overwrite"]) == 0


def test_resume_on_a_journal_line_with_an_impossible_run_index_is_one_line(tmp_path, capsys):
    cfg = write(tmp_path, SMALL)
    out = tmp_path / "o"
    assert cli.main(["sweep", str(cfg), "--out", str(out), "--no-plots"]) == 0
    capsys.readouterr()
    journal = out / "runs.jsonl"
    lines = journal.read_text().splitlines()
    entry = json.loads(lines[1])
    for bad in (10**9, -1, "x", 1.5):
        entry["run"] = bad
        journal.write_text("\n".join([lines[0], json.dumps(entry), *lines[2:]]) + "\n")
        assert cli.main(["sweep", str(cfg), "--out", str(out), "--no-plots", "--resume"]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and "runs.jsonl" in err and "line 2" in err and repr(bad) in err
