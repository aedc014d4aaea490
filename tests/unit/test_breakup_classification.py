"""How tools/breakup_brackets.py classifies a run (regression of the tool's bookkeeping, no
physics reference): a sigma_r = 10 run that reaches t_max with no guard and no steady state
has its own outcome (UNSETTLED) and counts as surviving -- no breakup within the window -- in
the bracket, the result-file tables and the config headers; guard ends, integrator failures
and step-budget crawls still end a run.  Cost: one N = 12 run to t = 2 (under a second)."""

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _load(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


tool = _load("breakup_brackets", ROOT / "tools" / "breakup_brackets.py")
paper_table = _load("paper_table", ROOT / "tools" / "paper_table.py")
CASE = "neo_hookean_sr10"


def _run(ca, status, message, **extra):
    """A run record as the tool's journal stores it (older records carry their own verdict)."""
    rec = {"case": CASE, "n": 64, "ca": ca, "status": status, "message": message,
           "t_final": 1500.0 if message.startswith("no steady") else 120.0, "dd_max": 0.8,
           "t_dd_max": 100.0, "dd_min": 0.0, "t_dd_min": 0.0, "dd_final": 0.8,
           "volume_drift": 0.0, "guard": None, "guard_threshold": None, "steps": 500,
           "wall_s": 1.0, "cpu_s": 1.0}
    rec.update(extra)
    return rec


def _journal(tmp_path):
    """Steady at 1.5, t_max reached unsettled at 1.55 (recorded by the old rule as ended),
    the volume guard at 1.58, a step-budget crawl at 1.59 and a runaway velocity at 1.6."""
    runs = [
        _run(1.5, "steady", "steady state (estimated remaining change: ...) at t = 420",
             survived=True),
        _run(1.55, "failed", "no steady state before t_max = 1500", survived=False,
             end_state="no steady state before t_max = 1500"),
        _run(1.58, "failed", "volume drifted by 1 %: the shape is no longer resolved",
             guard="volume", guard_threshold=0.01, survived=False,
             end_state="volume guard (|V/V0 - 1| > 0.01): shape no longer resolved, not a "
                       "breakup"),
        _run(1.59, "failed", "max_steps = 6500 reached at t = 130", survived=False,
             end_state="time-step collapse (crawl)"),
        _run(1.6, "breakup", "runaway interface velocity", guard="speed",
             guard_threshold=1000.0, survived=False,
             end_state="runaway velocity (max speed t_H > 1000)"),
    ]
    cache = tmp_path / "cache"
    cache.mkdir()
    (cache / f"{CASE}.jsonl").write_text("".join(json.dumps(r) + "\n" for r in runs))
    return cache


def test_unsettled_run_survives_in_the_bracket(tmp_path, monkeypatch):
    monkeypatch.setattr(tool, "RESULTS", tmp_path / "absent.json")
    data = tool.load(_journal(tmp_path))
    (row,) = tool.brackets(data)
    assert (row["ca_survives"], row["ca_ends"]) == (1.55, 1.58)
    assert row["survives_outcome"].startswith(tool.UNSETTLED)
    assert row["unsettled_ca"] == [1.55]
    assert "volume guard" in row["end_state"] and row["consistent"]
    by_ca = {r["ca"]: r for r in data["runs"]}
    assert by_ca[1.55]["survived"] and "end_state" not in by_ca[1.55]
    assert not by_ca[1.59]["survived"] and not by_ca[1.6]["survived"]


def test_guard_and_integrator_ends_are_not_unsettled():
    ends = [_run(1.6, "failed", "no steady state before t_max = 1500", guard="volume"),
            _run(1.6, "breakup", "integrator failed at t = 119: Required step size is less"),
            _run(1.6, "failed", "max_steps = 6500 reached at t = 130"),
            _run(1.6, "interrupted", "interrupted at t = 3")]
    for rec in ends:
        assert tool.classify(rec) == (False, "ends"), rec["message"]
    assert tool.classify(_run(1.5, "failed", "no steady state before t_max = 1500")) == (
        True, f"{tool.UNSETTLED} = 1500")


def test_tables_and_headers_name_the_unsettled_outcome(tmp_path, monkeypatch):
    monkeypatch.setattr(tool, "RESULTS", tmp_path / "absent.json")
    data = tool.load(_journal(tmp_path))
    data["brackets"] = tool.brackets(data)
    table = paper_table.render_brackets(data)
    assert f"| 1.55 ({tool.UNSETTLED} = 1500) |" in table
    assert "Unsettled runs" in table and "N = 64: Ca = 1.55 (t_max = 1500)" in table
    text = "\n".join(tool.header(data, CASE))
    assert "Unsettled" in text and "1.55" in text
    assert paper_table.UNSETTLED == tool.UNSETTLED


def test_a_run_reaching_t_max_unsettled_survives(monkeypatch):
    """A real (tiny) run: N = 12, t_max = 2, far from any steady state and any guard."""
    monkeypatch.setitem(tool.T_MAX, 10.0, 2.0)
    rec = tool.one_run(CASE, 12, 0.5)
    assert rec["status"] == "failed" and rec["guard"] is None
    assert rec["survived"] and rec["outcome"] == f"{tool.UNSETTLED} = 2"
    assert "end_state" not in rec and rec["dd_trace"][-1][0] == 2.0


def test_step_budget_exceeds_twice_the_steps_of_surviving_runs():
    """MAX_STEPS is a crawl detector: it must not end a run that is still approaching a steady
    state (docs/breakup_brackets.json: the sigma_r = 10 runs that settled near the threshold)."""
    data = json.loads((ROOT / "docs" / "breakup_brackets.json").read_text())
    for sr, budget in tool.MAX_STEPS.items():
        cases = [c for c in tool.CASES if c.endswith(f"sr{sr:g}")]
        steps = [r["steps"] for r in data["runs"] if r["case"] in cases
                 and (tool.classify(r)[0] or r.get("guard"))]
        assert steps and budget > 2 * max(steps), (sr, budget, max(steps))
        assert tool.base_config(cases[0], 32, 1.0)["dynamics"]["max_steps"] == budget
