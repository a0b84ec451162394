"""The one Markdown table writer (shipbs.markdown) that the reports and studies share."""

from shipbs import markdown


def test_a_table_has_a_header_a_rule_and_one_line_per_row() -> None:
    text = markdown.table(("a", "b"), [(1, 2.5), ("x", "y")])
    assert text.split("\n") == ["| a | b |", "|---|---|", "| 1 | 2.5 |", "| x | y |"]


def test_a_pipe_or_a_newline_in_a_cell_cannot_end_it() -> None:
    lines = markdown.table(("abs|x|",), [("one\ntwo",)]).split("\n")
    assert lines[0] == "| abs\\|x\\| |"
    assert lines[2] == "| one two |"
    # every line has the header's number of unescaped separators
    assert {line.replace("\\|", "").count("|") for line in lines} == {2}


def test_an_empty_body_is_the_header_and_the_rule() -> None:
    assert markdown.table(("only",), []) == "| only |\n|---|"
