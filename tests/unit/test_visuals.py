"""Figures of a run directory (``ehdframe.visuals``), the ``ehdframe plot`` verb, and every
shipped config in ``configs/`` validating (so no config can rot)."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ehdframe.cli import main
from ehdframe.config import load_config, resolve
from ehdframe.io import RunWriter
from ehdframe.visuals import KINDS, PlotError, plot_compare, plot_run, run_parameters

REPO = Path(__file__).resolve().parents[2]
CONFIGS = sorted((REPO / "configs").rglob("*.yaml"))
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _config(sigma_r=0.1, law="skalak"):
    return {"scene": "capsule", "geometry": {"n": 16, "initial": "sphere", "aspect": 1.0},
            "fluid": {"viscosity_ratio": 1.0, "t_h": 1.0},
            "field": {"model": "capacitor", "ca": 0.25, "sigma_r": sigma_r, "eps_r": 1.0,
                      "c_m": 50.0, "g_m": 0.0, "params": {}},
            "membrane": {"law": law, "params": {"C": 1.0} if law == "skalak" else {}},
            "bending": {"model": "helfrich", "kappa_b": 0.001},
            "dynamics": {"t_end": 3.0, "method": "BDF", "frozen_shape": False},
            "output": {"dir": "x", "every": 1.0}}


def make_run(path, sigma_r=0.1, law="skalak", tensions=True, n=16, times=(0.0, 1.0, 2.0, 3.0)):
    """A fake run directory written with RunWriter (no simulation): a sphere going oblate."""
    alpha = np.linspace(0.0, np.pi, n + 1)
    with RunWriter(path) as w:
        w.write_config(_config(sigma_r, law))
        for t in np.linspace(times[0], times[-1], 20):
            w.append_row({"t": float(t), "dd": -0.05 * t, "volume": 4 * np.pi / 3,
                          "area": 4 * np.pi})
        for t in times:
            a, b = 1.0 + 0.05 * t, 1.0 - 0.05 * t
            snap = {"t": t, "r": a * np.sin(alpha), "y": b * np.cos(alpha),
                    "phi_m": 0.1 * t * np.cos(alpha), "tau_n": -0.1 * t * np.cos(alpha) ** 2,
                    "tau_t": 0.1 * t * np.sin(2 * alpha)}
            if tensions:
                snap |= {"tension_s": 0.01 * t * np.cos(alpha) ** 2,
                         "tension_phi": 0.01 * t * np.sin(alpha) ** 2, "theta0": alpha}
            w.add_snapshot(snap)
    return Path(path)


@pytest.fixture
def run_dir(tmp_path):
    return make_run(tmp_path / "run")


def _is_png(path):
    data = Path(path).read_bytes()
    return len(data) > 1000 and data.startswith(PNG_MAGIC)


@pytest.mark.parametrize("kind", KINDS)
def test_every_kind_writes_png(run_dir, kind):
    out = plot_run(run_dir, kind)
    assert out == run_dir / f"{kind}.png" and _is_png(out)


def test_explicit_output_and_pdf(run_dir, tmp_path):
    out = plot_run(run_dir, "shapes", tmp_path / "sub" / "s.pdf", times=[0.0, 3.0])
    assert out.read_bytes().startswith(b"%PDF")
    with pytest.raises(PlotError, match="extension"):
        plot_run(run_dir, "dd", tmp_path / "dd.jpg")


def test_errors(tmp_path, run_dir):
    with pytest.raises(PlotError, match="does not exist"):
        plot_run(tmp_path / "nope", "dd")
    with pytest.raises(PlotError, match="not one of"):
        plot_run(run_dir, "streamlines")
    (tmp_path / "empty").mkdir()
    with pytest.raises(PlotError, match="timeseries.csv"):
        plot_run(tmp_path / "empty", "dd")
    with pytest.raises(PlotError, match="snapshots.npz"):
        plot_run(tmp_path / "empty", "shapes")
    no_tension = make_run(tmp_path / "drop", tensions=False)
    with pytest.raises(PlotError, match="tension_s"):
        plot_run(no_tension, "tensions")
    assert _is_png(plot_run(no_tension, "fields"))


def test_compare_legend_names_differing_parameters(tmp_path):
    runs = [make_run(tmp_path / f"r{sr}", sigma_r=sr) for sr in (0.1, 1.0, 10.0)]
    runs.append(make_run(tmp_path / "nh", sigma_r=0.1, law="neo_hookean"))
    out = plot_compare(runs, tmp_path / "cmp.png")
    assert _is_png(out)
    params = [run_parameters(_config(sr)) for sr in (0.1, 10.0)]
    assert params[0]["σ_r"] == "0.1" and params[1]["σ_r"] == "10"
    assert params[0]["law"] == "skalak(C=1)" and params[0]["C_m"] == "50"
    with pytest.raises(PlotError):
        plot_compare([], tmp_path / "c.png")


def test_matplotlib_imported_lazily():
    code = ("import sys, ehdframe.visuals, ehdframe.cli; "
            "assert 'matplotlib' not in sys.modules, 'matplotlib imported eagerly'")
    subprocess.run([sys.executable, "-c", code], check=True)


@pytest.mark.parametrize("kind", KINDS)
def test_cli_plot(run_dir, kind, capsys):
    assert main(["plot", str(run_dir), "--kind", kind]) == 0
    assert _is_png(run_dir / f"{kind}.png")
    assert capsys.readouterr().out.strip() == str(run_dir / f"{kind}.png")


def test_cli_plot_default_kind_and_output(run_dir, tmp_path):
    assert main(["plot", str(run_dir)]) == 0 and _is_png(run_dir / "dd.png")
    assert main(["plot", str(run_dir), "-o", str(tmp_path / "f.png")]) == 0
    assert _is_png(tmp_path / "f.png")


@pytest.mark.parametrize("args, message", [
    (["{missing}"], "does not exist"),
    (["{empty}"], "timeseries.csv"),
    (["{empty}", "--kind", "fields"], "snapshots.npz"),
    (["{run}", "--kind", "bogus"], "--kind: 'bogus' is not one of dd, shapes, tensions"),
    (["{run}", "-o", "{run}/x.txt"], "extension"),
])
def test_cli_plot_errors(run_dir, tmp_path, capsys, args, message):
    (tmp_path / "empty").mkdir()
    paths = {"missing": tmp_path / "missing", "empty": tmp_path / "empty", "run": run_dir}
    argv = ["plot", *(a.format(**paths) for a in args)]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err and "Traceback" not in err


def test_cli_plot_usage_error():
    assert main(["plot"]) == 2


def test_configs_exist():
    names = {p.name for p in CONFIGS}
    assert "canonical_skalak_sr0.1.yaml" in names
    assert len([n for n in names if n.startswith("fig3_dd_")]) == 6


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: str(p.relative_to(REPO / "configs")))
def test_shipped_config_validates(path):
    cfg = load_config(path)
    _, resolved = resolve(cfg)
    assert resolved["scene"] == cfg.scene
    if path.parent.name == "paper":
        text = path.read_text(encoding="utf-8")
        assert text.startswith("#"), "paper configs start with a header comment"
        assert f"runs/{path.stem}" == cfg.output.dir or path.stem.startswith("canonical")
