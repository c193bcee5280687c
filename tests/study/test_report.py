"""The report document (mdo_rotor.study.report), the side-by-side helpers (paired_cells,
nondecreasing, trend_agreement), the study command line (study_arguments) and the positive and
settings checks: layouts and messages fixed by their docstrings."""

from pathlib import Path

import pytest

from mdo_rotor.api import (
    Comparison,
    Figure,
    Section,
    Table,
    nondecreasing,
    paired_cells,
    positive,
    render_markdown,
    study_arguments,
    trend_agreement,
    with_overrides,
)


def test_report_renders_title_preamble_sections_and_blocks():
    text = render_markdown("A study", [
        Section("Tables", Table(("a", "b"), [(1, 2)], "Caption:"), "A paragraph."),
        Section("Summary", [Comparison("thrust (N)", 10.0, 9.5, "tip loss")]),
        Section("Figures", Figure("f.png", "Thrust against pitch")),
    ], preamble=("Run: quick.", "Files: x."))
    assert text.split("\n") == [
        "# A study", "", "Run: quick.", "", "Files: x.", "",
        "## Tables", "", "Caption:", "", "| a | b |", "|---|---|", "| 1 | 2 |", "", "A paragraph.", "",
        "## Summary", "", "| quantity | ours | paper | difference | reason for the difference |",
        "|---|---|---|---|---|",
        "| thrust (N) | 10.00 | 9.50 | +0.50 | tip loss |", "",
        "## Figures", "", "![Thrust against pitch](f.png)", "", "*Thrust against pitch*", ""]


def test_report_without_preamble_and_bad_blocks():
    assert render_markdown("T", []).split("\n") == ["# T", ""]
    with pytest.raises(TypeError, match="a report block is a paragraph .* got int"):
        render_markdown("T", [Section("S", 3)])
    with pytest.raises(ValueError, match="a table row has 1 cells for 2 columns"):
        render_markdown("T", [Section("S", Table(("a", "b"), [(1,)]))])


def test_paired_cells_interleave_ours_and_the_papers():
    cells = paired_cells({"x": 1.0, "y": -2.5}, {"x": 1.25, "y": None}, ("x", "y"))
    assert cells == ["+1.00", "+1.25", "-2.50", "-"]
    assert paired_cells({"x": float("nan")}, {}, ("x",), "{:.1f}") == ["-", "-"]


def test_trends():
    assert nondecreasing([1, 1, 2]) and not nondecreasing([1, 0.9]) and nondecreasing([])
    sentence = trend_agreement([(True, "A rises", "A does not rise"), (False, "B falls", "B does not fall")],
                               "Table 5")
    assert sentence == "as in Table 5: A rises; unlike Table 5: B does not fall"
    assert trend_agreement([(False, "a", "not a")]) == "as in the source: none of its trends; unlike the source: not a"


def test_study_arguments():
    args = study_arguments(["--quick", "--out", "here"], "a study", "study_out", "shorter")
    assert args.quick and args.out == Path("here")
    args = study_arguments([], "a study", "study_out", "shorter")
    assert not args.quick and args.out == Path("study_out")
    assert study_arguments([], "a study", None, "shorter").out is None
    with pytest.raises(SystemExit):
        study_arguments(["--fast"], "a study", None, "shorter")


@pytest.mark.parametrize("value", [0.0, -1.0, float("nan"), float("inf"), True, "2", None, 10**400])
def test_positive_refuses_with_the_label(value):
    with pytest.raises(ValueError, match="^bound: expected a positive coded half-width, got "):
        positive(value, "bound", "a positive coded half-width")


def test_positive_passes_floats():
    assert positive(2, "x") == 2.0 and isinstance(positive(2, "x"), float)


def test_with_overrides():
    assert with_overrides({"a": 1, "b": 2}, {"b": 3}, "search") == {"a": 1, "b": 3}
    assert with_overrides({"a": 1}, None, "search") == {"a": 1}
    with pytest.raises(ValueError, match=r"^search: unknown settings \['c'\]; the settings are \['a'\]"):
        with_overrides({"a": 1}, {"c": 0}, "search")


def test_methods_beside_published():
    from mdo_rotor.api import methods_beside_published

    ours = {("a", "x"): 1.234, ("b", "x"): 2.0, ("a", "y"): 0.5, ("b", "y"): None}
    columns, rows = methods_beside_published({"x": ("x (m)", 2), "y": ("y", 1)}, {"a": "A", "b": "B"},
                                             lambda method, key: ours[method, key],
                                             {"x": {"a": 1.2, "b": 2.1}, "y": {"a": 0.4}},
                                             ("bound", lambda key, digits: f"<= {3:.{digits}f}"), source="report")
    assert columns == ["quantity", "bound", "A, ours", "A, report", "B, ours", "B, report"]
    assert rows == [["x (m)", "<= 3.00", "1.23", "1.20", "2.00", "2.10"], ["y", "<= 3.0", "0.5", "0.4", "-", "-"]]
