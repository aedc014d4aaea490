"""Stability stress cases (slow; `pytest -m slow`): every run converges or ends with a clean
status and a message, never a silent NaN; results written before the end are kept.
The full map is tools/stress_map.py -> docs/stability.md."""

import math

import numpy as np
import pytest

from ehdframe.config import load_config, resolve
from ehdframe.io.writer import read_snapshots, read_timeseries
from ehdframe.simulation import run_simulation

CANON = "configs/paper/canonical_skalak_sr0.1.yaml"
CLEAN = {"completed", "steady", "breakup", "failed"}


def run(tmp_path, *overrides):
    cfg = load_config(CANON, ["output.every=25.0", "geometry.n=32", *overrides])
    components, resolved = resolve(cfg)
    summary = run_simulation(cfg, components, resolved, tmp_path / "run", quiet=True)
    assert summary["status"] in CLEAN, summary
    assert summary["message"]
    if summary["status"] in ("completed", "steady"):
        assert all(math.isfinite(summary[k]) for k in ("dd_final", "volume_drift"))
        assert abs(summary["volume_drift"]) < 1e-4
    snaps = read_snapshots(tmp_path / "run")
    assert snaps["t"].size >= 1 and np.all(np.isfinite(snaps["r"]))
    ts = read_timeseries(tmp_path / "run")
    assert np.all(np.isfinite(ts["dd"]))
    return summary


@pytest.mark.slow
@pytest.mark.parametrize("law,ca", [("skalak", 2.0), ("neo_hookean", 1.0)])
def test_large_ca_breaks_up_cleanly(tmp_path, law, ca):
    params = "membrane.params={C: 1.0}" if law == "skalak" else "membrane.params={}"
    summary = run(tmp_path, f"membrane.law={law}", params, f"field.ca={ca}",
                  "dynamics.t_end=400.0")
    # measured: both end before t = 40, either as breakup (runaway velocity) or, when the
    # volume guard fires first, as failed with the under-resolution message
    assert summary["status"] in ("breakup", "completed") or (
        summary["status"] == "failed" and "no longer resolved" in summary["message"])
    assert summary["t_final"] < 400.0


@pytest.mark.slow
@pytest.mark.parametrize("overrides", [["bending.kappa_b=0.1"], ["bending.model=none"],
                                       ["fluid.t_h=10.0"], ["geometry.n=96"],
                                       ["field.sigma_r=10.0", "field.ca=10.0"]])
def test_parameter_extremes_run_clean(tmp_path, overrides):
    run(tmp_path, *overrides, "dynamics.t_end=150.0")
