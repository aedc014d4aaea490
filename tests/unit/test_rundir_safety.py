"""A run directory you can trust (unit tests, adversarial): no pickle is ever written or
loaded, damaged / foreign / other-version checkpoints are refused with nothing changed, one run
per directory (refusal, --overwrite, the lock), a finished run is not resumed, and every run
that starts ends with a status (I/O errors, full disk, numerical exceptions, extreme values)."""

import json
import os
import pickle
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml

from ehdframe.cli import main
from ehdframe.config import resolve, validate_config
from ehdframe.io import checkpoint
from ehdframe.io.writer import read_snapshots
from ehdframe.runner import Runner, run_simulation
from ehdframe.simulation import Simulation

# dt_max: this drop stays spherical, so its steps grow as fast as the error control allows on
# rounding noise; the limit keeps several steps per snapshot (a stop after the third
# snapshot must come before t_end, whatever the noise)
DROP = {"scene": "drop", "geometry": {"n": 8}, "field": {"model": "leaky_dielectric",
                                                          "ca": 0.3},
        "dynamics": {"t_end": 2.0, "dt_max": 0.25}, "output": {"every": 0.5}}
ENV = {**os.environ, "EHDFRAME_NO_ENTRYPOINTS": "1"}
CKPT, LEGACY = "checkpoint.npz", "checkpoint.pkl"


class StopAfter(Runner):
    """Requests a stop (as SIGINT does) once ``after`` snapshots exist."""

    def __init__(self, *args, after, **kw):
        super().__init__(*args, **kw)
        self.after, self.count = after, 0

    def _record(self, t, state, snapshot):
        super()._record(t, state, snapshot)
        self.count += snapshot
        if self.count == self.after:
            self.stop_requested = True


def interrupted_run(outdir, data=DROP, after=3):
    cfg = validate_config(data)
    components, resolved = resolve(cfg)
    summary = StopAfter(Simulation(cfg, components), cfg, resolved, outdir, quiet=True,
                        after=after).run()
    assert summary["status"] == "interrupted"
    return outdir


def contents(outdir: Path) -> dict:
    return {p.name: p.read_bytes() for p in sorted(outdir.iterdir()) if p.is_file()}


def write_config(tmp_path, data=DROP, name="c.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return path


# -- checkpoints are data ---------------------------------------------------------------------
def test_no_file_in_a_run_directory_is_a_pickle(tmp_path):
    out = interrupted_run(tmp_path / "run")
    assert (out / CKPT).is_file()
    for name, data in contents(out).items():
        assert not data.startswith(b"\x80"), f"{name} is a pickle"
    with np.load(out / CKPT, allow_pickle=False) as npz:
        assert all(npz[k].dtype != object for k in npz.files)


class Marker:
    """Unpickling this creates a file: proof that a pickle was executed."""

    path = ""

    def __reduce__(self):
        return (Path.touch, (Path(self.path),))


@pytest.mark.parametrize("name", [LEGACY, CKPT])
def test_a_crafted_pickle_checkpoint_is_never_loaded(tmp_path, name):
    out = interrupted_run(tmp_path / "run")
    (out / CKPT).unlink()
    Marker.path = str(tmp_path / "executed")
    (out / name).write_bytes(pickle.dumps({"version": 1, "payload": Marker()}))
    before = contents(out)
    assert main(["run", "--resume", str(out), "--quiet"]) == 2
    assert not (tmp_path / "executed").exists()
    assert contents(out) == before


def test_an_npz_with_a_pickled_member_is_refused(tmp_path):
    out = interrupted_run(tmp_path / "run")
    Marker.path = str(tmp_path / "executed")
    with open(out / CKPT, "wb") as f:
        np.savez(f, meta=np.array([Marker()], dtype=object))
    before = contents(out)
    assert main(["run", "--resume", str(out), "--quiet"]) == 2
    assert not (tmp_path / "executed").exists() and contents(out) == before


def rewrite(path: Path, change) -> None:
    """Rewrite a checkpoint's members (a valid archive, so only our own checks can object)."""
    with np.load(path, allow_pickle=False) as npz:
        members = {k: npz[k].copy() for k in npz.files}
    change(members)
    with open(path, "wb") as f:
        np.savez(f, **members)


def test_a_flipped_bit_is_refused_and_nothing_changes(tmp_path, capsys):
    out = interrupted_run(tmp_path / "run")
    path = out / CKPT

    def flip(members):
        key = next(k for k in members if k != "meta" and members[k].size > 4)
        members[key].view(np.uint8)[3] ^= 0x10

    rewrite(path, flip)
    before = contents(out)
    assert main(["run", "--resume", str(out), "--quiet"]) == 2
    assert "checksum" in capsys.readouterr().err
    assert contents(out) == before
    raw = bytearray(before[CKPT])  # a flip in the raw file: refused too
    raw[len(raw) // 2] ^= 0x01
    path.write_bytes(bytes(raw))
    assert main(["run", "--resume", str(out), "--quiet"]) == 2


def test_another_format_version_is_refused(tmp_path, capsys):
    out = interrupted_run(tmp_path / "run")

    def bump(members):
        meta = json.loads(members["meta"].tobytes())
        meta["version"] = 99
        meta["sha256"] = checkpoint.digest(meta, {k: v for k, v in members.items()
                                                  if k != "meta"})
        members["meta"] = np.frombuffer(json.dumps(meta).encode(), dtype=np.uint8)

    rewrite(out / CKPT, bump)
    assert main(["run", "--resume", str(out), "--quiet"]) == 2
    assert "version 99" in capsys.readouterr().err


def test_a_huge_declared_array_is_refused_before_allocation(tmp_path):
    out = interrupted_run(tmp_path / "run")
    header = b"{'descr': '<f8', 'fortran_order': False, 'shape': (1000000000000,), }"
    header += b" " * (63 - len(header) % 64) + b"\n"
    member = b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header + b"\0" * 64
    with zipfile.ZipFile(out / CKPT, "w") as z:
        z.writestr("meta.npy", member)
    assert main(["run", "--resume", str(out), "--quiet"]) == 2


@pytest.mark.parametrize("change", ["physics", "resolution"])
def test_a_foreign_checkpoint_is_refused_and_nothing_changes(tmp_path, change):
    other = {**DROP, "field": {**DROP["field"], "ca": 0.1}} if change == "physics" else \
        {**DROP, "geometry": {"n": 12}}
    a = interrupted_run(tmp_path / "a")
    b = interrupted_run(tmp_path / "b", other)
    (b / CKPT).write_bytes((a / CKPT).read_bytes())
    before = contents(b)
    assert main(["run", "--resume", str(b), "--quiet"]) == 2
    assert contents(b) == before


def test_an_edited_config_is_not_resumed(tmp_path):
    out = interrupted_run(tmp_path / "run")
    config = yaml.safe_load((out / "config.yaml").read_text())
    config["field"]["ca"] = 0.1
    (out / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    before = contents(out)
    assert main(["run", "--resume", str(out), "--quiet"]) == 2
    assert contents(out) == before


def test_resuming_a_finished_run_is_a_no_op(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", str(write_config(tmp_path)), "-o", str(out), "--quiet"]) == 0
    before = contents(out)
    assert main(["run", "--resume", str(out)]) == 0
    assert "nothing to resume" in capsys.readouterr().err
    assert contents(out) == before
    assert read_snapshots(out)["t"].size == 5


@pytest.mark.parametrize("method", ["RK23", "DOP853", "Radau", "LSODA", "Euler"])
def test_every_integrator_resumes_bit_identically(tmp_path, method):
    data = {**DROP, "dynamics": {"t_end": 3.0, "method": method, "dt": 0.01, "dt_max": 0.2}}
    cfg = validate_config(data)
    full = run_simulation(cfg, *resolve(cfg), tmp_path / "full", quiet=True)
    interrupted_run(tmp_path / "cut", data, after=2)
    resumed = run_simulation(cfg, *resolve(cfg), tmp_path / "cut", quiet=True, resume=True)
    assert resumed["status"] == full["status"] == "completed"
    assert resumed["steps"] == full["steps"]
    a, b = read_snapshots(tmp_path / "full"), read_snapshots(tmp_path / "cut")
    assert set(a) == set(b) and all(np.array_equal(a[k], b[k]) for k in a)


# -- one run per directory ---------------------------------------------------------------------
def test_a_directory_holding_another_run_is_refused_unless_overwrite(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", str(write_config(tmp_path)), "-o", str(out), "--quiet"]) == 0
    before = contents(out)
    other = write_config(tmp_path, {**DROP, "field": {**DROP["field"], "ca": 0.1},
                                    "dynamics": {"t_end": 0.5}}, "b.yaml")
    assert main(["run", str(other), "-o", str(out), "--quiet"]) == 2
    assert "--overwrite" in capsys.readouterr().err
    assert contents(out) == before
    assert main(["run", str(other), "-o", str(out), "--quiet", "--overwrite"]) == 0
    assert yaml.safe_load((out / "config.yaml").read_text())["field"]["ca"] == 0.1
    summary = json.loads((out / "summary.json").read_text())
    assert summary["t_final"] == 0.5 and read_snapshots(out)["t"].max() == 0.5


def test_a_locked_directory_is_refused_and_a_stale_lock_taken_over(tmp_path, capsys):
    out = tmp_path / "run"
    out.mkdir()
    lock = out / "ehdframe.lock"
    import socket

    lock.write_text(json.dumps({"pid": os.getpid(), "host": socket.gethostname()}))
    config = write_config(tmp_path)
    assert main(["run", str(config), "-o", str(out), "--quiet"]) == 2
    assert "in use by another run" in capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == ["ehdframe.lock"]
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    lock.write_text(json.dumps({"pid": dead.pid, "host": socket.gethostname()}))
    assert main(["run", str(config), "-o", str(out), "--quiet"]) == 0
    assert not lock.exists()


def test_two_concurrent_runs_into_one_directory(tmp_path):
    """A real second process while the first one runs: refused with exit 2."""
    out = tmp_path / "run"
    # explicit RK45 on this stiff problem takes ~1e-3 steps: the first run is still going when
    # the second starts, however fast the machine (an implicit run to t = 1e5 took 1.5 s)
    long = write_config(tmp_path, {**DROP, "dynamics": {"t_end": 1e5, "method": "RK45"},
                                   "output": {"every": 100.0}}, "long.yaml")
    first = subprocess.Popen([sys.executable, "-m", "ehdframe.cli", "run", str(long), "-o",
                              str(out), "--quiet"], env=ENV)
    try:
        for _ in range(2400):
            if (out / "config.yaml").exists() or first.poll() is not None:
                break
            time.sleep(0.05)
        second = subprocess.run([sys.executable, "-m", "ehdframe.cli", "run", str(long), "-o",
                                 str(out), "--quiet", "--overwrite"], env=ENV,
                                capture_output=True, text=True, timeout=120)
        assert second.returncode == 2 and "in use" in second.stderr
    finally:
        first.terminate()
        first.wait(60)
    assert json.loads((out / "summary.json").read_text())["status"] == "interrupted"


# -- every run ends with a status --------------------------------------------------------------
def test_a_full_disk_ends_failed_with_a_summary(tmp_path):
    """RLIMIT_FSIZE in a subprocess: writing past the limit fails with EFBIG (as ENOSPC)."""
    out = tmp_path / "run"
    config = write_config(tmp_path, {**DROP, "dynamics": {"t_end": 40.0}})
    code = ("import resource, sys\n"
            "resource.setrlimit(resource.RLIMIT_FSIZE, (12000, 12000))\n"
            "from ehdframe.cli import main\n"
            f"sys.exit(main(['run', {str(config)!r}, '-o', {str(out)!r}, '--quiet']))\n")
    proc = subprocess.run([sys.executable, "-c", code], env=ENV, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "failed" and "I/O error" in summary["message"]


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="root ignores modes")
def test_a_read_only_directory_is_refused(tmp_path, capsys):
    out = tmp_path / "ro"
    out.mkdir()
    out.chmod(0o555)
    try:
        assert main(["run", str(write_config(tmp_path)), "-o", str(out), "--quiet"]) == 2
        assert "cannot write" in capsys.readouterr().err
    finally:
        out.chmod(0o755)


@pytest.mark.parametrize("error", [np.linalg.LinAlgError("singular"), FloatingPointError("x"),
                                   ValueError("array must not contain infs or NaNs"),
                                   MemoryError(), OSError(28, "No space left on device")])
def test_exceptions_in_the_loop_end_failed_with_a_summary(tmp_path, monkeypatch, error):
    cfg = validate_config(DROP)
    components, resolved = resolve(cfg)
    sim = Simulation(cfg, components)
    rhs = sim.rhs

    def failing(t, state):
        if t > 0.6:
            raise error
        return rhs(t, state)

    monkeypatch.setattr(sim, "rhs", failing)
    summary = Runner(sim, cfg, resolved, tmp_path / "run", quiet=True).run()
    assert summary["status"] == "failed" and type(error).__name__ in summary["message"]
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["status"] == "failed"


@pytest.mark.parametrize("overrides, key", [
    (["dynamics.t_end=1e308"], "dynamics.t_end"),
    (["output.every=1e-300"], "output.every"),
    (["dynamics.t_end=steady", "output.every=0.001"], "dynamics.t_max"),
    (['output.dir="a\\0b"'], "output.dir"),
    (["membrane.law=skalak", "membrane.params={C: 1e308}"], "membrane.params.C"),
])
def test_absurd_resources_are_refused_before_the_run(tmp_path, capsys, overrides, key):
    config = write_config(tmp_path)
    args = ["run", str(config), "--quiet"] + [a for o in overrides for a in ("--set", o)]
    if key != "output.dir":
        args += ["-o", str(tmp_path / "run")]
    assert main(args) == 2
    assert key in capsys.readouterr().err
    assert not (tmp_path / "run" / "config.yaml").exists()


@pytest.mark.parametrize("data", [
    {**DROP, "geometry": {"n": 8, "initial": "spheroid", "aspect": 1e308}},
])
def test_extreme_values_end_with_a_status(tmp_path, data):
    out = tmp_path / "run"
    code = main(["run", str(write_config(tmp_path, data)), "-o", str(out), "--quiet"])
    summary = json.loads((out / "summary.json").read_text())
    assert code == (0 if summary["status"] in ("completed", "steady") else 1)


def test_a_guard_that_fires_names_itself_and_its_threshold(tmp_path):
    data = {"scene": "capsule", "geometry": {"n": 8}, "membrane": {"law": "skalak"},
            "field": {"model": "capacitor", "ca": 0.3, "sigma_r": 0.1, "c_m": 5.0},
            "dynamics": {"t_end": 2.0, "guards": {"volume_drift": 1e-14}}}
    cfg = validate_config(data)
    summary = run_simulation(cfg, *resolve(cfg), tmp_path / "run", quiet=True)
    assert summary["status"] == "failed" and summary["guard"] == "volume"
    assert summary["guard_threshold"] == 1e-14 and "guard volume" in summary["message"]
    saved = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert saved["guard"] == "volume"


def test_an_unwritable_directory_is_refused_before_the_run(tmp_path, monkeypatch, capsys):
    """Read-only directory (simulated: tests may run as root, who ignores modes)."""
    from ehdframe.io import rundir

    def refuse(*args, **kwargs):
        raise PermissionError(13, "Permission denied")

    config = write_config(tmp_path)
    (tmp_path / "ro").mkdir()
    monkeypatch.setattr(rundir.os, "open", refuse)
    assert main(["run", str(config), "-o", str(tmp_path / "ro"), "--quiet"]) == 2
    monkeypatch.undo()
    assert "cannot write" in capsys.readouterr().err
    assert list((tmp_path / "ro").iterdir()) == []


def test_a_directory_turning_read_only_mid_run_still_ends_with_a_status(tmp_path, monkeypatch,
                                                                        caplog):
    from ehdframe.io import writer as writer_mod

    real, calls = writer_mod.os.replace, []

    def read_only_after_two(src, dst):
        calls.append(dst)
        if len(calls) > 2:
            raise OSError(30, "Read-only file system")
        real(src, dst)

    cfg = validate_config({**DROP, "dynamics": {"t_end": 6.0}})
    monkeypatch.setattr(writer_mod.os, "replace", read_only_after_two)
    with caplog.at_level("ERROR", logger="ehdframe"):
        summary = run_simulation(cfg, *resolve(cfg), tmp_path / "run", quiet=True)
    assert summary["status"] == "failed" and "Read-only file system" in summary["message"]
    assert "summary.json could not be written" in caplog.text


@pytest.mark.parametrize("damage", ["bomb", "truncated", "not utf-8"])
def test_damaged_outputs_stop_a_resume_before_anything_changes(tmp_path, damage, capsys):
    """A deflate bomb (64 MiB of zeros in a few kB), a truncated snapshots.npz or a
    non-UTF-8 timeseries.csv: refused with exit 2, every file as it was."""
    out = interrupted_run(tmp_path / "run")
    if damage == "bomb":
        header = b"{'descr': '<f8', 'fortran_order': False, 'shape': (8388608,), }"
        header += b" " * (63 - len(header) % 64) + b"\n"
        with zipfile.ZipFile(out / "snapshots.npz", "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("t.npy", b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little")
                       + header + bytes(8 * 8388608))
        assert (out / "snapshots.npz").stat().st_size < 1 << 20
    elif damage == "truncated":
        data = (out / "snapshots.npz").read_bytes()
        (out / "snapshots.npz").write_bytes(data[: len(data) // 2])
    else:
        (out / "timeseries.csv").write_bytes(b"t,dd\n\xff\xfe\n")
    before = contents(out)
    assert main(["run", "--resume", str(out), "--quiet"]) == 2
    assert "nothing changed" in capsys.readouterr().err
    assert contents(out) == before
