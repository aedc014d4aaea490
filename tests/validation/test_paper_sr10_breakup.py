"""Seed paper, sigma_r = 10: the strain-hardening Skalak capsule survives large Ca and fails
only at Ca ~ 30 (Das & Thaokar, Figs. 18-19).  N = 64: at N = 32 the conical tips that form in
t ~ 1-2 are under-resolved from Ca ~ 5 on (the volume guard ends those runs as `failed`).

Measured (N = 64, to t = 100): Ca = 10 completes with DD_max 0.821 at t = 1.31 and DD(100) =
0.634; Ca = 30 ends in breakup (nodes collapse at the tips) at t = 19.3 after DD_max 0.878.
Run time ~20 s per case.
"""

from pathlib import Path

import pytest

from ehdframe.config import load_config, resolve
from ehdframe.simulation import run_simulation

CONFIGS = Path(__file__).resolve().parents[2] / "configs" / "paper"


@pytest.mark.slow
def test_skalak_sr10_survives_ca10(tmp_path):
    cfg = load_config(CONFIGS / "large_ca_10_sr10_skalak_n64.yaml", ["dynamics.t_end=20"])
    summary = run_simulation(cfg, *resolve(cfg), tmp_path / "run", quiet=True)
    assert summary["status"] == "completed", summary["message"]
    assert summary["dd_max"] == pytest.approx(0.821, abs=5e-3)
    assert 1.0 < summary["t_dd_max"] < 1.6
    assert summary["dd_final"] < summary["dd_max"] - 0.02  # relaxing: measured DD(20) = 0.788
    assert abs(summary["volume_drift"]) < 5e-3


@pytest.mark.slow
def test_skalak_sr10_breaks_up_at_ca30(tmp_path):
    cfg = load_config(CONFIGS / "fig19_breakup_ca30_sr10_skalak.yaml", ["dynamics.t_end=100"])
    summary = run_simulation(cfg, *resolve(cfg), tmp_path / "run", quiet=True)
    assert summary["status"] == "breakup", summary["message"]
    assert 10.0 < summary["t_final"] < 30.0
    assert summary["dd_max"] > 0.85
