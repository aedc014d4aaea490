"""RunWriter output formats and atomic replacement."""

import json
import math
import os

import numpy as np
import pytest
import yaml

from ehdframe.io import (SNAPSHOT_FIELDS, SUMMARY_KEYS, RunWriter, read_snapshots,
                         read_timeseries)
from ehdframe.io import writer as writer_mod


def test_creates_dir_and_config(tmp_path):
    out = tmp_path / "a" / "b"
    w = RunWriter(out)
    w.write_config({"scene": "drop", "geometry": {"n": 48}, "dynamics": {"dt_max": None}})
    assert yaml.safe_load((out / "config.yaml").read_text()) == {
        "scene": "drop", "geometry": {"n": 48}, "dynamics": {"dt_max": None}}
    assert list((out / "config.yaml").read_text().splitlines())[0] == "scene: drop"


def test_timeseries(tmp_path):
    with RunWriter(tmp_path) as w:
        w.append_row({"t": 0.0, "dd": 0.0, "volume": 4.18879, "area": 12.566})
        # flushed after each call: readable while the writer is still open
        assert (tmp_path / "timeseries.csv").read_text().splitlines() == [
            "t,dd,volume,area", "0.0,0.0,4.18879,12.566"]
        w.append_row({"dd": np.float64(0.1), "t": 0.1, "volume": 4.18879, "area": 1 / 3})
        with pytest.raises(ValueError, match="differ from the header"):
            w.append_row({"t": 0.2, "dd": 0.0})
    ts = read_timeseries(tmp_path)
    assert list(ts) == ["t", "dd", "volume", "area"]
    np.testing.assert_array_equal(ts["t"], [0.0, 0.1])
    assert ts["area"][1] == 1 / 3  # full precision (repr)


def test_single_row_timeseries(tmp_path):
    with RunWriter(tmp_path) as w:
        w.append_row({"t": 0.0, "dd": 0.5, "volume": 1.0, "area": 2.0})
    assert read_timeseries(tmp_path / "timeseries.csv")["dd"].shape == (1,)


def snapshot(t, n=8):
    s = np.linspace(0, np.pi, n + 1)
    return {"t": t, **{k: np.sin(s) * (i + 1) + t for i, k in enumerate(SNAPSHOT_FIELDS)}}


def test_snapshots(tmp_path):
    w = RunWriter(tmp_path)
    for t in (0.0, 1.0, 2.0):
        w.add_snapshot(snapshot(t))
        w.flush()
        data = read_snapshots(tmp_path)  # complete after every flush
        assert data["t"].shape == (int(t) + 1,)
        assert w.up_to_date
    assert set(data) == {"t", *SNAPSHOT_FIELDS}
    assert data["r"].shape == (3, 9)
    np.testing.assert_allclose(data["y"][2], snapshot(2.0)["y"])
    assert [p.name for p in tmp_path.iterdir()] == ["snapshots.npz"]  # no tmp files left
    with pytest.raises(ValueError, match="changed shape"):
        w.add_snapshot(snapshot(3.0, n=10))
    with pytest.raises(ValueError, match="differ"):
        w.add_snapshot({"t": 3.0, "r": np.zeros(9)})
    with pytest.raises(ValueError, match="'t'"):
        w.add_snapshot({"r": np.zeros(9)})


def test_snapshot_rewrites_are_throttled_but_close_writes_all(tmp_path):
    """Rewriting snapshots.npz on every snapshot is O(T^2): writes are spaced by WRITE_SPACING
    times their own cost, and close() writes whatever is held back."""
    w = RunWriter(tmp_path)
    w.add_snapshot(snapshot(0.0))            # the first one is written at once
    assert read_snapshots(tmp_path)["t"].shape == (1,)
    w._write_cost = 1e9                        # pretend writes are very expensive
    for t in (1.0, 2.0, 3.0):
        w.add_snapshot(snapshot(t))
    assert read_snapshots(tmp_path)["t"].shape == (1,) and not w.up_to_date
    w.close()
    assert read_snapshots(tmp_path)["t"].shape == (4,)


def test_summary(tmp_path):
    w = RunWriter(tmp_path)
    w.write_summary({"status": "completed", "t_final": 10.0, "dd_max": math.nan,
                     "steps": np.int64(12), "volume_drift": np.float64(-math.inf),
                     "extra": (1, 2)})
    text = (tmp_path / "summary.json").read_text()
    assert "NaN" not in text and "Infinity" not in text
    data = json.loads(text)
    assert list(data)[:len(SUMMARY_KEYS)] == list(SUMMARY_KEYS)
    assert data["dd_max"] is None and data["volume_drift"] is None
    assert data["steps"] == 12 and data["message"] is None and data["extra"] == [1, 2]
    with pytest.raises(ValueError, match="status"):
        w.write_summary({"status": "done"})


def test_atomic_replace_keeps_old_file_on_failure(tmp_path, monkeypatch):
    w = RunWriter(tmp_path)
    w.write_summary({"status": "completed", "message": "first"})

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(writer_mod.os, "replace", broken_replace)
    with pytest.raises(OSError):
        w.write_summary({"status": "failed", "message": "second"})
    monkeypatch.undo()
    assert json.loads((tmp_path / "summary.json").read_text())["message"] == "first"
    assert sorted(os.listdir(tmp_path)) == ["summary.json"]


def test_atomic_write_goes_through_tmp_in_same_dir(tmp_path, monkeypatch):
    calls = []
    real = os.replace

    def spy(src, dst):
        calls.append((os.path.dirname(src), os.fspath(dst)))
        real(src, dst)

    monkeypatch.setattr(writer_mod.os, "replace", spy)
    w = RunWriter(tmp_path)
    w.add_snapshot(snapshot(0.0))
    w.write_config({"scene": "drop"})
    assert [dst for _, dst in calls] == [str(tmp_path / "snapshots.npz"),
                                         str(tmp_path / "config.yaml")]
    assert all(src == str(tmp_path) for src, _ in calls)
