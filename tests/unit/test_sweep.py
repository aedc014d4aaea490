"""Parameter sweeps: SWEEP.yaml expansion and validation, results.csv, resume, the local
executor and a dask LocalCluster on which one worker is killed mid-sweep."""

import csv
import json
import os
import threading

import pytest
import yaml

from ehdframe.commands import sweep as sweep_cmd
from ehdframe.errors import ConfigError
from ehdframe.sweep import executors as sweep_executors
from ehdframe.sweep import runner as sweep_runner
from ehdframe.sweep.spec import build_sweep, format_value, load_sweep, parse_spec, run_name

TINY = {"scene": "drop", "geometry": {"n": 8},
        "field": {"model": "leaky_dielectric", "ca": 0.1, "sigma_r": 3.0},
        "dynamics": {"t_end": 0.2}, "output": {"every": 0.1}}
STATUSES = ("completed", "steady", "breakup", "failed", "interrupted")


def write_sweep(tmp_path, body, base=TINY, name="scan.yaml"):
    (tmp_path / "tiny.yaml").write_text(yaml.safe_dump(base))
    path = tmp_path / name
    path.write_text(yaml.safe_dump({"base": "tiny.yaml", **body}, sort_keys=False))
    return path


def read_results(outdir):
    with open(outdir / "results.csv", newline="") as f:
        return list(csv.DictReader(f))


def cmd(*argv):
    return sweep_cmd.main(sweep_cmd.build_parser().parse_args([str(a) for a in argv]))


# -- expansion -------------------------------------------------------------------------------------
def test_grid_expands_in_key_order_last_fastest(tmp_path):
    path = write_sweep(tmp_path, {"grid": {"field.ca": [0.05, 0.1], "field.sigma_r": [0.5, 3.0],
                                           "geometry.n": [8]}})
    sweep = load_sweep(path)
    assert sweep.outdir == (tmp_path / "scan").resolve()
    assert [p.params for p in sweep.points] == [
        {"field.ca": 0.05, "field.sigma_r": 0.5, "geometry.n": 8},
        {"field.ca": 0.05, "field.sigma_r": 3.0, "geometry.n": 8},
        {"field.ca": 0.1, "field.sigma_r": 0.5, "geometry.n": 8},
        {"field.ca": 0.1, "field.sigma_r": 3.0, "geometry.n": 8}]
    assert [p.name for p in sweep.points][:2] == ["0000_ca=0.05_sigma_r=0.5_n=8",
                                                  "0001_ca=0.05_sigma_r=3.0_n=8"]
    p = sweep.points[3]
    assert p.run_dir == sweep.outdir / "runs" / p.name
    assert p.config["field"]["sigma_r"] == 3.0 and p.config["output"]["dir"] == str(p.run_dir)
    assert p.resolved["field"]["ca"] == 0.1 and p.resolved["output"]["every"] == 0.1
    # deterministic: the same file gives the same names
    assert [q.name for q in load_sweep(path).points] == [q.name for q in sweep.points]


def test_list_points_inline_base_and_labels(tmp_path):
    data = {"base": dict(TINY), "list": [{"field.ca": 0.2}, {"field.params.charge_relaxation":
                                                             True, "fluid.t_h": 2.0}, {}]}
    sweep = build_sweep(data, tmp_path / "out")
    assert sweep.parameters == ["field.ca", "field.params.charge_relaxation", "fluid.t_h"]
    assert [p.name for p in sweep.points] == ["0000_ca=0.2", "0001_charge_relaxation=true_t_h=2.0",
                                              "0002"]
    # columns show the effective value (base or default) where a point does not set it
    second = sweep.points[1]
    assert sweep.value(second, "field.ca") == 0.1 and sweep.value(second, "fluid.t_h") == 2.0
    assert sweep.value(sweep.points[0], "field.params.charge_relaxation") is False


def test_names_are_safe_unique_and_bounded(tmp_path):
    keys = {"a.x": "a.x", "b.x": "b.x"}
    assert run_name(3, {"a.x": 1, "b.x": 2}, keys, 12) == "0003_a.x=1_b.x=2"
    assert run_name(3, {}, {}, 123456) == "000003"
    assert format_value("a/b c") == "a_b_c" and format_value(1e-05) == "1e-05"
    assert format_value(None) == "null" and format_value([1, 2]) == "_1_2_"
    long = run_name(1, {"a.x": "v" * 300}, keys, 2)
    assert len(long) <= 120 and "~" in long
    assert long != run_name(1, {"a.x": "v" * 299}, keys, 2)
    # ambiguous last parts get full paths
    base = dict(TINY, flow={"imposed": "extensional"})  # flow.ca is read with a flow only
    sweep = build_sweep({"base": base, "grid": {"field.ca": [0.1], "flow.ca": [0.0]}},
                        tmp_path / "o")
    assert sweep.points[0].name == "0000_field.ca=0.1_flow.ca=0.0"


# -- validation errors -----------------------------------------------------------------------------
@pytest.mark.parametrize("body, message", [
    ({}, "exactly one of grid"),
    ({"grid": {"field.ca": [0.1]}, "list": [{}]}, "exactly one of grid"),
    ({"grid": {}}, "grid: empty"),
    ({"list": []}, "list: empty"),
    ({"grid": {"field.ca": 0.1}}, "grid.field.ca: 0.1 — wrong type"),
    ({"grid": {"field.ca": []}}, "grid.field.ca: empty list"),
    ({"grid": {"field.ca": [0.1, 0.1]}}, "grid.field.ca: duplicate value 0.1"),
    ({"grid": {"field..ca": [0.1]}}, "malformed dot path"),
    ({"grid": {"output.dir": ["x"]}}, "grid.output.dir: set by the sweep"),
    ({"list": [{"output": {"dir": "x"}}]}, "list[0].output: set by the sweep"),
    ({"grid": {"field": [{}], "field.ca": [0.1]}}, "grid.field.ca: overlaps grid.field"),
    ({"grid": {"field.ca": [0.1]}, "runs": 3}, "runs: unknown key; allowed keys: base, grid, list"),
    ({"list": [[1]]}, "list.0: [1] — wrong type"),
])
def test_spec_errors(tmp_path, body, message):
    with pytest.raises(ConfigError, match="(?s).*" + message.replace("[", r"\[")
                       .replace("]", r"\]").replace(".", r"\.")):
        load_sweep(write_sweep(tmp_path, body))


def test_spec_error_types(tmp_path):
    with pytest.raises(ConfigError, match="top level must be a mapping"):
        parse_spec([1, 2])
    with pytest.raises(ConfigError, match="base: .*required key missing"):
        parse_spec({"grid": {"a": [1]}})
    with pytest.raises(ConfigError, match="base: .*nope.yaml: cannot read config file"):
        build_sweep({"base": "nope.yaml", "grid": {"field.ca": [0.1]}}, tmp_path / "o",
                    base_dir=tmp_path)


def test_bad_point_fails_the_whole_sweep_naming_it(tmp_path):
    path = write_sweep(tmp_path, {"grid": {"field.ca": [0.1, -1.0], "geometry.n": [8, 2.5]}})
    with pytest.raises(ConfigError) as info:
        load_sweep(path)
    text = str(info.value)
    assert "point 1 (runs/0001_ca=0.1_n=2.5): geometry.n: 2.5 — wrong type" in text
    assert "point 2 (runs/0002_ca=-1.0_n=8): field.ca: -1.0 — out of range" in text
    assert "point 0 " not in text and "3 of 4 sweep points are invalid" in text
    # the CLI: exit 2, error lines, nothing created
    assert cmd(path) == 2 and not (tmp_path / "scan").exists()
    bad_plugin = write_sweep(tmp_path, {"list": [{"field.model": "nope"}]}, name="p.yaml")
    with pytest.raises(ConfigError, match=r"point 0 \(runs/0000_model=nope\): field.model: "
                                          r"'nope' is not a registered"):
        load_sweep(bad_plugin)
    through_scalar = write_sweep(tmp_path, {"list": [{"geometry.n.x": 1}]}, name="s.yaml")
    with pytest.raises(ConfigError, match="geometry.n.x: cannot set it, geometry.n is 8"):
        load_sweep(through_scalar)


def test_cli_errors_exit_2(tmp_path, capsys):
    assert cmd(tmp_path / "missing.yaml") == 2
    (tmp_path / "broken.yaml").write_text("base: [\n")
    assert cmd(tmp_path / "broken.yaml") == 2
    err = capsys.readouterr().err
    assert "cannot read config file" in err and "YAML syntax error" in err
    assert all(line.startswith("error: ") for line in err.splitlines())
    path = write_sweep(tmp_path, {"grid": {"field.ca": [0.1]}})
    assert cmd(path, "--executor", "local", "--scheduler", "tcp://127.0.0.1:1") == 2
    assert "--scheduler needs --executor dask" in capsys.readouterr().err
    assert cmd(path, "--set", "geometry.n=2") == 2
    assert "geometry.n: 2 — out of range" in capsys.readouterr().err
    assert cmd(path, "--set=--") == 2
    assert "--set: malformed override" in capsys.readouterr().err


def test_dask_missing_falls_back_to_local(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(sweep_executors, "dask_available", lambda: False)
    assert sweep_runner.choose_executor(None, None)[0] == "local"
    with pytest.raises(ConfigError, match="not installed"):
        sweep_runner.choose_executor("dask", None)
    with pytest.raises(ConfigError, match="not installed"):
        sweep_runner.choose_executor(None, "tcp://127.0.0.1:8786")
    path = write_sweep(tmp_path, {"list": [{}]})
    assert cmd(path, "--quiet") == 0
    assert "warning: dask.distributed is not installed" in capsys.readouterr().err
    assert read_results(tmp_path / "scan")[0]["status"] == "completed"


# -- local executor: results and resume ------------------------------------------------------------
def test_local_sweep_results_and_resume(tmp_path, capsys):
    path = write_sweep(tmp_path, {"grid": {"field.ca": [0.1, 0.3], "field.sigma_r": [0.5, 3.0]}})
    out = tmp_path / "out"
    assert cmd(path, "-o", out, "--executor", "local") == 0
    rows = read_results(out)
    assert [r["index"] for r in rows] == ["0", "1", "2", "3"]
    header = list(rows[0])
    assert header[:6] == ["index", "run_dir", "field.ca", "field.sigma_r", "status", "message"]
    for key in ("t_final", "steps", "wall_s", "dd_final", "dd_max", "volume_drift"):
        assert key in header
    assert all(r["status"] == "completed" and float(r["t_final"]) == 0.2 for r in rows)
    assert float(rows[1]["dd_final"]) > 0 > float(rows[0]["dd_final"])  # sigma_r 3 prolate
    for r in rows:
        summary = json.loads((out / r["run_dir"] / "summary.json").read_text())
        assert summary["dd_final"] == float(r["dd_final"])
    assert "sweep: 4 runs (4 run, 0 reused)" in capsys.readouterr().out

    def mtimes():
        return {p.name: (p / "summary.json").stat().st_mtime_ns for p in (out / "runs").iterdir()}

    before = mtimes()
    sweep = load_sweep(path, out)
    outcome = sweep_runner.run_sweep(sweep, executor="local")
    assert outcome.ran == [] and outcome.skipped == [0, 1, 2, 3] and outcome.ok
    assert mtimes() == before and len(read_results(out)) == 4
    # unfinished, interrupted or changed points run again; finished ones do not
    run1, run2, run3 = (sweep.points[i].run_dir for i in (1, 2, 3))
    (run1 / "summary.json").unlink()
    summary = json.loads((run2 / "summary.json").read_text())
    (run2 / "summary.json").write_text(json.dumps(dict(summary, status="interrupted")))
    config = yaml.safe_load((run3 / "config.yaml").read_text())
    config["dynamics"]["t_end"] = 0.1
    (run3 / "config.yaml").write_text(yaml.safe_dump(config))
    outcome = sweep_runner.run_sweep(load_sweep(path, out), executor="local")
    assert sorted(outcome.ran) == [1, 2, 3] and outcome.skipped == [0]
    # a failed point is final unless --retry-failed
    (run1 / "summary.json").write_text(json.dumps(dict(summary, status="failed")))
    assert sweep_runner.run_sweep(load_sweep(path, out), executor="local").ran == []
    assert read_results(out)[1]["status"] == "failed"
    assert cmd(path, "-o", out, "--executor", "local", "--retry-failed", "--quiet") == 0
    assert read_results(out)[1]["status"] == "completed"
    assert cmd(path, "-o", out, "--dry-run") == 0
    assert "4 runs, 0 to run" in capsys.readouterr().out


def test_parquet_matches_csv(tmp_path):
    pq = pytest.importorskip("pyarrow.parquet")
    sweep = build_sweep({"base": dict(TINY), "list": [{"field.ca": 0.1}, {"fluid.t_h": 2.0}]},
                        tmp_path / "out")
    sweep_runner.run_sweep(sweep, executor="local")
    table = pq.read_table(tmp_path / "out" / "results.parquet").to_pydict()
    assert table["field.ca"] == [0.1, 0.1] and table["fluid.t_h"] == [1.0, 2.0]
    assert table["status"] == ["completed", "completed"] and table["steps"][0] > 0


def test_run_point_failures_are_run_results(tmp_path, monkeypatch):
    import ehdframe.simulation

    sweep = build_sweep({"base": dict(TINY), "list": [{}]}, tmp_path / "out")
    point = sweep.points[0]

    def boom(*args, **kwargs):
        raise RuntimeError("library bug")

    monkeypatch.setattr(ehdframe.simulation, "run_simulation", boom)
    task = {"index": 0, "run_dir": str(point.run_dir), "config": point.config}
    summary = sweep_runner.run_point(task)
    assert summary == {"status": "failed", "message": "error: RuntimeError: library bug"}
    assert json.loads((point.run_dir / "summary.json").read_text())["status"] == "failed"
    assert "RuntimeError: library bug" in (point.run_dir / "error.log").read_text()


def test_run_point_off_the_main_thread(tmp_path):
    """dask runs tasks in worker threads: Runner.run must not need the main thread."""
    sweep = build_sweep({"base": dict(TINY), "list": [{}]}, tmp_path / "out")
    point = sweep.points[0]
    task = {"index": 0, "run_dir": str(point.run_dir), "config": point.config}
    result = {}
    thread = threading.Thread(target=lambda: result.update(sweep_runner.run_point(task)))
    thread.start()
    thread.join(60)
    assert result["status"] == "completed", result.get("message")


def test_unfinished_runs_continue_from_their_checkpoint(tmp_path, monkeypatch):
    import signal

    import ehdframe.simulation

    base = dict(TINY, dynamics={"t_end": 1.0}, output={"every": 0.25})
    data = {"base": base, "list": [{"field.ca": 0.2}]}
    reference = build_sweep(data, tmp_path / "ref")
    sweep_runner.run_sweep(reference, executor="local")
    expected = json.loads((reference.points[0].run_dir / "summary.json").read_text())
    # interrupt the run part-way (as Ctrl-C does): it stops with a checkpoint
    rhs, calls = ehdframe.simulation.Simulation.rhs, []

    def interrupting_rhs(self, t, state):
        calls.append(t)
        if len(calls) == 12:
            signal.raise_signal(signal.SIGINT)
        return rhs(self, t, state)

    monkeypatch.setattr(ehdframe.simulation.Simulation, "rhs", interrupting_rhs)
    sweep = build_sweep(data, tmp_path / "out")
    with pytest.raises(KeyboardInterrupt):
        sweep_runner.run_sweep(sweep, executor="local")
    point = sweep.points[0]
    first = json.loads((point.run_dir / "summary.json").read_text())
    assert first["status"] == "interrupted" and first["t_final"] < 1.0
    assert read_results(tmp_path / "out")[0]["status"] == "interrupted"
    assert sweep_runner.resumable(point)
    monkeypatch.setattr(ehdframe.simulation.Simulation, "rhs", rhs)
    outcome = sweep_runner.run_sweep(build_sweep(data, tmp_path / "out"), executor="local")
    assert outcome.ran == [0] and outcome.ok
    final = json.loads((point.run_dir / "summary.json").read_text())
    assert final["steps"] == expected["steps"]
    assert final["dd_final"] == pytest.approx(expected["dd_final"], rel=1e-9, abs=1e-14)
    assert not sweep_runner.resumable(point)  # finished


def test_unusable_checkpoint_starts_over(tmp_path, monkeypatch):
    import ehdframe.simulation

    sweep = build_sweep({"base": dict(TINY), "list": [{}]}, tmp_path / "out")
    point = sweep.points[0]
    point.run_dir.mkdir(parents=True)
    (point.run_dir / "config.yaml").write_text(yaml.safe_dump(point.resolved))
    (point.run_dir / "checkpoint.npz").write_bytes(b"not an archive")
    assert sweep_runner.resumable(point)
    calls = []
    run = ehdframe.simulation.run_simulation
    monkeypatch.setattr(ehdframe.simulation, "run_simulation",
                        lambda *a, **k: calls.append(k.get("resume")) or run(*a, **k))
    outcome = sweep_runner.run_sweep(sweep, executor="local")
    assert calls == [True, None] and outcome.ok
    assert "started over" in (point.run_dir / "resume.log").read_text()


# -- dask: a worker killed mid-sweep ---------------------------------------------------------------
def test_dask_sweep_survives_a_killed_worker_and_resumes(tmp_path, monkeypatch):
    pytest.importorskip("distributed")
    path = write_sweep(tmp_path, {"grid": {"field.ca": [0.05, 0.1, 0.2, 0.3],
                                           "field.sigma_r": [0.5, 3.0]}})
    out = tmp_path / "out"
    # TEST-ONLY hook: the worker that picks up run 3 calls os._exit (inherited by the workers)
    monkeypatch.setenv(sweep_runner.TEST_CRASH_ENV, "3")
    sweep = load_sweep(path, out)
    outcome = sweep_runner.run_sweep(sweep, executor="dask", workers=2)
    assert outcome.executor == "dask" and sorted(outcome.ran) == list(range(8))
    rows = read_results(out)
    report = [(r["index"], r["status"], r["message"]) for r in rows]
    assert [r["index"] for r in rows] == [str(i) for i in range(8)]
    assert all(r["status"] in STATUSES for r in rows), report
    assert rows[3]["status"] == "failed" and rows[3]["message"].startswith("worker died"), report
    assert [r["status"] for i, r in enumerate(rows) if i != 3] == ["completed"] * 7, report
    assert not (sweep.points[3].run_dir / "summary.json").exists()
    # resume: only the point whose worker died runs again
    monkeypatch.delenv(sweep_runner.TEST_CRASH_ENV)
    outcome = sweep_runner.run_sweep(load_sweep(path, out), executor="dask", workers=2)
    assert outcome.ran == [3] and sorted(outcome.skipped) == [0, 1, 2, 4, 5, 6, 7]
    rows = read_results(out)
    assert outcome.ok and [r["status"] for r in rows] == ["completed"] * 8, \
        [(r["index"], r["status"], r["message"]) for r in rows]


def test_unreachable_scheduler_is_a_user_error(tmp_path):
    pytest.importorskip("distributed")
    sweep = build_sweep({"base": dict(TINY), "list": [{}]}, tmp_path / "out")
    with pytest.raises(ConfigError, match="--scheduler tcp://127.0.0.1:9: cannot connect"):
        list(sweep_runner.run_dask([{"index": 0, "run_dir": str(sweep.points[0].run_dir),
                                     "config": sweep.points[0].config}],
                                   scheduler="tcp://127.0.0.1:9", connect_timeout=1.0))
    assert os.path.exists(tmp_path / "out") is False
