"""The generated run-time-against-error table of docs/performance.md matches its result file
(benchmarks/results/time_vs_error.json, written by benchmarks/time_vs_error.py)."""

import importlib.util
import json

import pytest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("time_vs_error",
                                               ROOT / "benchmarks" / "time_vs_error.py")
time_vs_error = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(time_vs_error)


def test_time_vs_error_table_is_current():
    result = json.loads(time_vs_error.OUT.read_text())
    text = time_vs_error.DOC.read_text(encoding="utf-8")
    assert time_vs_error.BEGIN in text
    assert time_vs_error.rendered_doc(text, result) == text, (
        "docs/performance.md is stale: run python benchmarks/time_vs_error.py --render-only")


def test_every_case_measured_with_its_error():
    result = json.loads(time_vs_error.OUT.read_text())
    assert [row["name"] for row in result["runs"]] == list(time_vs_error.CASES)
    reference = next(row for row in result["runs"] if row["name"] == "reference")
    assert reference["error"] == 0.0 and reference["t_final"] == result["t_end"]
    assert all(row["error"] >= 0 and row["wall_s"] > 0 for row in result["runs"])


def test_paper_preset_runs_the_whole_window():
    """The `paper` preset (N = 60, explicit Euler) reaches t = 3000 on the canonical capsule
    in the measured result, the same window as the default preset (it stopped at t = 757 with
    the nodal-derivative stretch, tools/paper_rest_stability.py)."""
    result = json.loads(time_vs_error.OUT.read_text())
    assert result["t_end"] == 3000.0
    rows = {row["name"]: row for row in result["runs"]}
    for name in ("paper_preset", "default_n32_rtol1e-6"):
        assert rows[name]["status"] == "completed" and rows[name]["t_final"] == 3000.0
        assert rows[name]["t_sampled"] == 3000.0


_spec2 = importlib.util.spec_from_file_location("paper_method_table",
                                                ROOT / "tools" / "paper_method_table.py")
paper_method_table = importlib.util.module_from_spec(_spec2)
_spec2.loader.exec_module(paper_method_table)


def test_static_sphere_table_is_current():
    assert paper_method_table.main(["--check"]) == 0, (
        "docs/performance.md is stale: run python tools/paper_method_table.py")


def test_benchmark_scripts_run_single_threaded_blas():
    """The timing scripts set one BLAS thread before numpy loads: with the default threads
    two paper runs side by side on 2 shared cores took seconds per N = 60 step (~20 ms CPU
    single-threaded), which is what the run-time table measured before."""
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items()
           if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")}
    for script in ("benchmarks/time_vs_error.py", "tools/paper_euler_dt.py",
                   "benchmarks/steady_folds.py"):
        code = ("import os, runpy, sys; runpy.run_path(sys.argv[1], run_name='imported'); "
                "print(os.environ.get('OPENBLAS_NUM_THREADS'), 'numpy' in sys.modules)")
        out = subprocess.run([sys.executable, "-c", code, str(ROOT / script)], env=env,
                             capture_output=True, text=True, check=True).stdout.split()
        assert out[0] == "1", (script, out)


def _tool(path: str):
    """The module of a script of the repository (loaded by path: scripts are no package)."""
    spec = importlib.util.spec_from_file_location(Path(path).stem, ROOT / path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_generated_performance_section_is_current():
    """The generated section of docs/performance.md matches benchmarks/results/perf_*.json and
    blas_threads.json."""
    report = _tool("benchmarks/perf_report.py")
    text = report.DOC.read_text(encoding="utf-8")
    assert report.START in text
    assert report.rendered(text) == text, (
        "docs/performance.md is stale: run python benchmarks/perf_report.py")


@pytest.mark.parametrize("script", ["docs/examples/run_times.py", "tools/stress_map.py"])
def test_generated_run_tables_are_current(script):
    """The run-times table of docs/performance.md and the stress map of docs/stability.md match
    their result files."""
    tool = _tool(script)
    result = json.loads(tool.RESULT.read_text())
    text = tool.DOC.read_text(encoding="utf-8")
    assert tool.BEGIN in text
    assert tool.rendered_doc(text, result) == text, (
        f"{tool.DOC.name} is stale: run python {script} --render-only")


def test_equal_error_speedup_compares_each_code_at_its_best():
    """perf_report's speed-up at a baseline point: the baseline's cheapest run at least as
    accurate over this code's cheapest run at least as accurate (1 % slack on this side)."""
    spec = importlib.util.spec_from_file_location("perf_report",
                                                  ROOT / "benchmarks" / "perf_report.py")
    perf_report = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(perf_report)

    def run(cpu, error):
        return {"cpu_s": cpu, "error": error, "group": "table"}

    data = {"table": {}, "this": {"a": run(1.0, 2e-5), "b": run(3.0, 1e-6), "c": run(9.0, 1e-9)},
            "baseline": {"a": run(4.0, 1e-5), "b": run(2.0, 1e-6), "c": run(8.0, 1e-10)}}
    speedups = perf_report.equal_error_speedups(data)
    # a: the baseline's b (2.0 s) is more accurate than its a and cheaper; this code needs b
    assert speedups["a"] == pytest.approx(2.0 / 3.0)
    assert speedups["b"] == pytest.approx(2.0 / 3.0)
    assert speedups["c"] is None  # no run of this code reaches 1e-10
    data["this"]["b"]["error"] = 1.005e-6  # within the 1 % slack
    assert perf_report.equal_error_speedups(data)["b"] == pytest.approx(2.0 / 3.0)
