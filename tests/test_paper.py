"""`shipbs paper` end to end on a short run: every promised file, valid PNGs, and
summary verdicts that follow from the written metrics (re-derived here)."""

import argparse
import csv
import math
import re

import numpy as np
import pytest
from shipbs import paper
from shipbs.paper import claims, runs

DURATION = 2.0  # s; "after" becomes 1 s
SWEEP = 0.2  # s


def _args(out, **kw):
    parser = argparse.ArgumentParser()
    paper.add_arguments(parser)
    argv = ["--out", str(out), "--duration", str(DURATION), "--sweep-duration", str(SWEEP), "--quiet"]
    for k, v in kw.items():
        argv += [f"--{k.replace('_', '-')}", str(v)]
    return parser.parse_args(argv)


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    d = tmp_path_factory.mktemp("paper")
    assert paper.main(_args(d)) == 0
    return d


def _float(v):
    try:
        return float(v)
    except ValueError:
        return v


def _csv(path):
    with open(path, newline="") as f:
        return [{k: _float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def _summary_verdicts(path):
    """{(claim, s): verdict} from the markdown table of summary.md."""
    got = {}
    with open(path, encoding="utf-8") as f:
        lines = f.readlines()
    for line in lines:
        m = re.match(r"\| (.+?) \| (Fig\. [^|]+) \| (\d+) \| \*\*(.+?)\*\* \|", line)
        if m:
            got[(m.group(1), int(m.group(3)))] = m.group(4)
    return got


def test_every_promised_file_is_written(out):
    for name in list(paper.FIGURES) + list(paper.TABLES):
        assert (out / name).is_file(), name
        assert (out / name).stat().st_size > 100, name


def test_figures_are_valid_pngs(out):
    from matplotlib.image import imread

    for name in paper.FIGURES:
        data = (out / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n", name
        img = imread(out / name)
        assert img.ndim == 3 and img.shape[0] >= 300 and img.shape[1] >= 600, (name, img.shape)
        assert img.std() > 0.01, f"{name} looks blank"


def test_metrics_csv_has_one_row_per_run_with_the_run_length(out):
    rows = _csv(out / "metrics.csv")
    expected = {s.key for s in runs.build_specs(DURATION, SWEEP) if not s.sweep}
    assert {r["run"] for r in rows} == expected
    for r in rows:
        assert r["duration_s"] == DURATION
        assert r["peak_tau1"] >= 0 and r["energy_N2s"] >= 0
    md = (out / "metrics.md").read_text(encoding="utf-8")
    assert md.count("| nonsingular, s=1, implicit, h=1ms |") == 3  # one row in each table


def test_singularity_csv_covers_the_sweep(out):
    rows = _csv(out / "singularity.csv")
    assert len(rows) == 2 * 2 * len(runs.SWEEP_DTS)
    assert {r["controller"] for r in rows} == {"singular", "nonsingular"}
    assert min(r["h_s"] for r in rows) == pytest.approx(1e-4)
    assert max(r["h_s"] for r in rows) == pytest.approx(1e-2)
    assert all(r["duration_s"] == SWEEP for r in rows)


def _independent_compare(ns, other, keys, tol):
    """The rule of summary.md re-written: a metric counts if clearly lower (by 5 % and tol);
    any finite time is clearly lower than 'never' (inf)."""
    lower = [ns[k] < other[k] and (other[k] == math.inf or other[k] - ns[k] > max(0.05 * other[k], tol)) for k in keys]
    return "supported" if all(lower) else ("partly supported" if any(lower) else "not supported")


def test_summary_verdicts_follow_the_written_metrics(out):
    rows = {r["run"]: r for r in _csv(out / "metrics.csv")}
    sweep = _csv(out / "singularity.csv")
    got = _summary_verdicts(out / "summary.md")
    assert len(got) == 18
    a = f"{DURATION / 2:g}"
    acc = [f"rms_pos_after{a}s_m", f"max_pos_after{a}s_m", f"rms_psi_after{a}s_rad", f"max_psi_after{a}s_rad"]
    fast = ["settle_pos_0.01_s", "settle_pos_0.001_s", "settle_psi_0.01_s", "settle_psi_0.001_s"]
    for s in (1, 10):
        ns = rows[f"nonsingular_s{s}"]
        for other, name in ((rows["traditional"], "traditional"), (rows[f"singular_s{s}"], "singular")):
            assert got[(f"nonsingular tracks more accurately than {name}", s)] == _independent_compare(
                ns, other, acc, 0.0
            )
            assert got[(f"nonsingular tracks faster than {name}", s)] == _independent_compare(ns, other, fast, 2e-3)
        for law, claim in (
            ("singular", "the singular controller's input has spikes (no limit as h -> 0)"),
            ("nonsingular", "the nonsingular controller's input has no spikes (a limit as h -> 0)"),
        ):
            fine = sorted((r for r in sweep if r["controller"] == law and r["s"] == s), key=lambda r: r["h_s"])[:3]
            peaks = [r["peak_tau_norm_inf"] for r in fine]
            spread = max(peaks) / min(peaks)
            nf = sum(r["n_non_finite_output"] for r in sweep if r["controller"] == law and r["s"] == s)
            singular = spread > 1.25 or nf > 0
            expected = singular if law == "singular" else not singular
            assert got[(claim, s)] == ("supported" if expected else "not supported")


def _fake_metrics(value_ns, value_other):
    keys = ["rms_pos_after20s_m", "max_pos_after20s_m", "rms_psi_after20s_rad", "max_psi_after20s_rad"]
    ns = {k: value_ns for k in keys}
    other = {k: value_other for k in keys}
    return {"nonsingular_s1": ns, "traditional": other}


def test_verdicts_change_with_the_numbers():
    better = claims._accuracy(_fake_metrics(1e-8, 0.2), 1, "traditional", 20.0, "Fig. 8")
    worse = claims._accuracy(_fake_metrics(0.2, 1e-8), 1, "traditional", 20.0, "Fig. 8")
    tie = claims._accuracy(_fake_metrics(1.0, 1.01), 1, "traditional", 20.0, "Fig. 8")
    assert claims.verdict(better["checks"]) == claims.SUPPORTED
    assert claims.verdict(worse["checks"]) == claims.NOT_SUPPORTED
    assert claims.verdict(tie["checks"]) == claims.NOT_SUPPORTED and "4 equal" in tie["evidence"]
    assert claims.verdict([True, False]) == claims.PARTLY


def test_envelope_keeps_every_spike_and_the_time_order():
    t = np.arange(10_000) * 1e-3
    x = np.zeros((10_000, 3))
    x[1234, 0] = 7.0
    x[8765, 1] = -5.0
    x[:, 2] = np.sin(t)
    te, xe = runs.envelope(t, x, points=200)
    assert xe.shape[0] <= 210
    assert xe[:, 0].max() == 7.0 and te[np.argmax(xe[:, 0]), 0] == pytest.approx(1.234)
    assert xe[:, 1].min() == -5.0
    assert np.all(np.diff(te, axis=0) >= 0)
    assert xe[:, 2].max() == pytest.approx(np.sin(t).max())


def test_bad_arguments_name_the_option(tmp_path, capsys):
    assert paper.main(_args(tmp_path, duration=-1)) == 2
    assert "--duration" in capsys.readouterr().err
    assert paper.main(_args(tmp_path, jobs=0)) == 2
    assert "--jobs" in capsys.readouterr().err
    assert paper.main(_args(tmp_path, sweep_duration=math.nan)) == 2
    assert "--sweep-duration" in capsys.readouterr().err


def test_summary_reports_what_the_paper_does_not_say(out):
    text = (out / "summary.md").read_text(encoding="utf-8")
    for topic in (
        "Singularity, s = 1",
        "Singularity, s = 10",
        "Discretization, h = 1 ms",
        "Discretization, h = 10 ms",
        "paper_literal",
        "s1 = s2 = 10 vs 1",
    ):
        assert topic in text, topic


def test_the_cli_dispatches_to_the_paper_command(capsys):
    from shipbs import cli

    with pytest.raises(SystemExit) as e:
        cli.main(["paper", "--help"])
    assert e.value.code == 0
    help_text = capsys.readouterr().out
    assert "--out" in help_text and "--duration" in help_text and "--sweep-duration" in help_text


# -- the reports as a reader sees them ---------------------------------------------------------


def _gfm_tables(path):
    """Every table of a Markdown file as a GFM renderer sees it: [(header, rows)] of cell texts."""
    from markdown_it import MarkdownIt

    tokens = MarkdownIt("commonmark").enable("table").parse(path.read_text(encoding="utf-8"))
    tables, row, cells = [], None, None
    for tok in tokens:
        if tok.type == "table_open":
            tables.append([])
        elif tok.type == "tr_open":
            row = []
        elif tok.type in ("th_open", "td_open"):
            cells = row
        elif tok.type == "inline" and cells is not None:
            cells.append(tok.content.replace("\\|", "|"))
        elif tok.type in ("th_close", "td_close"):
            cells = None
        elif tok.type == "tr_close":
            tables[-1].append(row)
    return [(t[0], t[1:]) for t in tables]


def _source_cells(line):
    """Cells of a Markdown table line split at unescaped bars (what a renderer would count)."""
    return len(re.split(r"(?<!\\)\|", line.strip()[1:-1]))


def test_every_generated_table_renders_with_its_rows_and_columns(out):
    n_main = len([s for s in runs.build_specs(DURATION, SWEEP) if not s.sweep])
    n_sweep = 2 * 2 * len(runs.SWEEP_DTS)
    expected = {  # file: [(columns, rows) per table]
        "metrics.md": [(13, n_main), (8, n_main), (8, n_main)],
        "discretization.md": [(9, 9)],
        "singularity.md": [(4, 4), (10, n_sweep)],
        "summary.md": [(5, 18)],
    }
    for name, shapes in expected.items():
        tables = _gfm_tables(out / name)
        assert [(len(h), len(rows)) for h, rows in tables] == shapes, name
        for line in (out / name).read_text(encoding="utf-8").splitlines():
            if line.startswith("|") and not line.startswith("|---"):
                # a row with more cells than its header would lose the extra ones on a renderer
                assert _source_cells(line) in {c for c, _ in shapes}, (name, line)
    # the spike verdicts keep their numbers: "peak |tau|" survives inside the cell
    summary = _gfm_tables(out / "summary.md")[0][1]
    spikes = [r for r in summary if r[0].startswith("the singular controller's input has spikes")]
    assert len(spikes) == 2 and all("peak |tau| at h = " in r[4] and "non-finite outputs" in r[4] for r in spikes)
    sing_header = _gfm_tables(out / "singularity.md")[1][0]
    assert sing_header[3] == "peak |τ1| [N]" and sing_header[7] == "t of that peak [s]"


def test_singularity_table_times_belong_to_the_peak_beside_them(out):
    header, rows = _gfm_tables(out / "singularity.md")[1]
    csv_rows = _csv(out / "singularity.csv")
    for r, c in zip(rows, sorted(csv_rows, key=lambda r: (r["s"], r["controller"], -r["h_s"]))):
        assert float(r[6]) == pytest.approx(max(c["peak_tau1"], c["peak_tau2"], c["peak_tau3"]), rel=5e-3)
        assert float(r[7]) == pytest.approx(c["t_peak_s"], rel=5e-3, abs=1e-9)


def test_index_html_holds_every_figure_and_table(out):
    import base64
    from html.parser import HTMLParser

    class Collect(HTMLParser):
        def __init__(self):
            super().__init__()
            self.images, self.tables, self.sections, self.text = [], [], [], []

        def handle_starttag(self, tag, attrs):
            a = dict(attrs)
            if tag == "img":
                self.images.append(a["src"])
            elif tag == "figure":
                self.sections.append(a["id"])
            elif tag == "table":
                self.tables.append(0)
            elif tag == "tr":
                self.tables[-1] += 1

        def handle_data(self, data):
            self.text.append(data)

    page = Collect()
    page.feed((out / "index.html").read_text(encoding="utf-8"))
    assert page.sections == list(paper.FIGURES)
    assert len(page.images) == len(paper.FIGURES)
    for src, name in zip(page.images, paper.FIGURES):
        assert src.startswith("data:image/png;base64,"), name  # embedded: the page stands alone
        assert base64.b64decode(src.split(",", 1)[1]) == (out / name).read_bytes(), name
    expected_tables = [t for name in paper.REPORTS for t in _gfm_tables(out / name)]
    assert page.tables == [1 + len(rows) for _, rows in expected_tables]
    text = " ".join(page.text)
    for verdict in ("supported", "not supported", "the nonsingular controller's input does not chatter"):
        assert verdict in text
    assert 'src="http' not in (out / "index.html").read_text(encoding="utf-8")


class _FakeRun:
    """The arrays reduce() reads, for a run whose tau is given."""

    def __init__(self, t, tau):
        z = np.zeros((t.size, 3))
        self.t, self.tau, self.eta, self.eta_d, self.nu = t, tau, z, z, z
        self.d = np.column_stack([np.sin(0.02 * t) + 2] * 3)
        self.d_hat, self.beta_dot = self.d.copy(), z
        self.status = np.zeros(t.size, dtype=np.int32)


def test_chattering_verdict_tells_chattering_from_a_smooth_input():
    t = np.arange(0.0, 60.0, 1e-3)
    smooth = np.column_stack([20 * np.sin(0.02 * t), 10 * np.cos(0.1 * t), 5 + 0 * t])
    alternating = (-1.0) ** np.arange(t.size)
    chatter = smooth + np.column_stack([100 * alternating, 0 * t, 0 * t])  # +-100 N on tau1 only
    extra = {}
    for key, tau in (("nonsingular_s1", smooth), ("nonsingular_s10", chatter)):
        spec = runs.RunSpec(key, "nonsingular", 1.0, duration=60.0)
        extra[key] = runs.reduce(spec, _FakeRun(t, tau), 0.0, 20.0).extra
    calm = claims._no_chattering(extra, 1, 20.0)
    noisy = claims._no_chattering(extra, 10, 20.0)
    assert claims.verdict(calm["checks"]) == claims.SUPPORTED
    assert claims.verdict(noisy["checks"]) == claims.NOT_SUPPORTED
    # the fraction in the evidence: tau1's fast part is ~100 N against RMS(tau1) ~ sqrt(100^2 + rms(smooth)^2)
    frac = claims.chattering_fraction(extra, "nonsingular_s10")
    late = t >= 20.0
    expected = 100 / np.sqrt(np.mean(chatter[late, 0] ** 2))
    assert frac[0] == pytest.approx(expected, rel=0.01) and frac[1] < 0.01
