"""shipbs paper --beyond: every study of shipbs.studies is run and collected into beyond.md
(the studies themselves are tested in their own files, each in its quick form)."""

import importlib
import types

import pytest
from shipbs.paper import beyond


def test_every_listed_study_exists_with_a_run_function():
    for area in beyond.STUDIES:
        module = importlib.import_module(f"shipbs.studies.{area}")
        assert callable(module.run), area


def test_beyond_collects_each_study_with_its_figure_links_made_relative(tmp_path, monkeypatch):
    calls = []

    def fake(area):
        def run(out_dir, quick=False):
            calls.append((area, out_dir, quick))
            (out_dir / "f.png").write_bytes(b"png")
            return f"table of {area}\n\n![a figure](f.png) and ![web](https://x/y.png)"

        return types.SimpleNamespace(run=run)

    monkeypatch.setattr(beyond.importlib, "import_module", lambda name: fake(name.rsplit(".", 1)[1]))
    path = beyond.run(str(tmp_path), True, lambda msg: None)
    with open(path) as f:
        text = f.read()
    assert [c[0] for c in calls] == list(beyond.STUDIES) and all(c[2] for c in calls)
    for area, title in beyond.STUDIES.items():
        assert f"## {title}" in text and f"table of {area}" in text
        assert f"](beyond/{area}/f.png)" in text and (tmp_path / "beyond" / area / "f.png").exists()
    assert "](https://x/y.png)" in text  # absolute links untouched


def test_the_cli_offers_beyond():
    from shipbs.cli import build_parser

    args = build_parser(["paper"]).parse_args(["paper", "--beyond", "quick"])
    assert args.beyond == "quick"
    with pytest.raises(SystemExit):
        build_parser(["paper"]).parse_args(["paper", "--beyond", "all"])
