"""docs/validation.md section 4's generated table matches docs/paper_numbers.json (the file
tools/paper_table.py writes when it runs the cases)."""

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("paper_table", ROOT / "tools" / "paper_table.py")
paper_table = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(paper_table)


def test_table_is_generated_from_the_result_file():
    assert paper_table.main(["render", "--check"]) == 0, (
        "docs/validation.md is stale: run python tools/paper_table.py render")


def test_result_file_has_every_case_with_its_config():
    rows = json.loads(paper_table.RESULTS.read_text())["rows"]
    assert [row["key"] for row in rows] == list(paper_table.CASES)
    for row in rows:
        label, paper, tol, sigma_r, law, t_end, _, n = paper_table.CASES[row["key"]]
        assert (row["paper"], row["rel_tol"], row["label"]) == (paper, tol, label)
        assert row["config"] == paper_table.case_config(sigma_r, law, t_end, n)


def test_render_reflects_a_changed_result():
    results = json.loads(paper_table.RESULTS.read_text())
    results["rows"][0]["measured"] = 999.0
    text = paper_table.render_table(results)
    assert "| 999.0 |" in text and "| no (" in text


def test_bracket_table_is_generated_from_its_result_file():
    """The breakup-bracket block of docs/validation.md is the rendering of
    docs/breakup_brackets.json, and a changed bracket changes it."""
    data = json.loads(paper_table.BRACKETS.read_text())
    doc = paper_table.DOC.read_text(encoding="utf-8")
    assert paper_table.render_brackets(data) in doc
    assert data["brackets"], "no bracket in the result file"
    changed = json.loads(json.dumps(data))
    changed["brackets"][0]["ca_ends"] = 9.875
    assert "| 9.875 |" in paper_table.render_brackets(changed)


def test_brackets_are_recomputed_from_the_stored_runs():
    """The brackets stored in docs/breakup_brackets.json are those its runs imply: the largest
    surviving Ca below the smallest Ca that ends, the end state named, and no volume-guard end
    named a breakup."""
    spec = importlib.util.spec_from_file_location("breakup_brackets",
                                                  ROOT / "tools" / "breakup_brackets.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    data = json.loads(paper_table.BRACKETS.read_text())
    assert tool.brackets(data) == data["brackets"]
    for run in data["runs"]:  # every stored verdict is the tool's present classification
        assert (run["survived"], run["outcome"]) == tool.classify(run), run
        assert ("end_state" in run) == (not run["survived"]), run
    for row in data["brackets"]:
        assert row["ca_survives"] < row["ca_ends"] and row["consistent"]
        if "volume guard" in row["end_state"]:
            assert "not a breakup" in row["end_state"]


def test_self_intersection_check_of_the_bracket_tool():
    """The end-state check of tools/breakup_brackets.py: a sphere's meridian does not cross
    itself; an oblate meridian whose poles have passed each other (north pole below the south
    pole) does."""
    import numpy as np

    spec = importlib.util.spec_from_file_location("breakup_brackets",
                                                  ROOT / "tools" / "breakup_brackets.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    a = np.linspace(0.0, np.pi, 33)
    assert not tool.self_intersects(np.sin(a), np.cos(a))
    # a dimpled oblate shape, dimples deep enough that the poles cross (y_north < y_south)
    y = 0.4 * np.cos(a) - 0.6 * np.exp(-(a / 0.5) ** 2) + 0.6 * np.exp(-((np.pi - a) / 0.5) ** 2)
    assert y[0] < y[-1]
    assert tool.self_intersects(1.3 * np.sin(a), y)


def test_breakup_config_headers_are_generated_from_the_result_file():
    """configs/paper/fig19_breakup_*.yaml state what ehdframe predicts from
    docs/breakup_brackets.json (tools/breakup_brackets.py headers)."""
    spec = importlib.util.spec_from_file_location("breakup_brackets",
                                                  ROOT / "tools" / "breakup_brackets.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    assert tool.main(["headers", "--check"]) == 0, (
        "stale headers: run python tools/breakup_brackets.py headers")
