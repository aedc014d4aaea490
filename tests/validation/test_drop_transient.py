"""Leaky-dielectric drop with charge relaxation (and convection) against the transient
small-deformation theory (Esmaeeli & Sharifi 2011 type; ehdframe.analytic.taylor)."""

import numpy as np
import pytest

from ehdframe.analytic.taylor import drop_dd_transient
from ehdframe.config import resolve, validate_config
from ehdframe.io.writer import read_timeseries
from ehdframe.simulation import run_simulation


def run_drop(tmp_path, ca, sigma_r, eps_r, convection=True, t_h=1.0, t_end=12.0, n=20):
    cfg = validate_config({
        "scene": "drop", "geometry": {"n": n}, "fluid": {"t_h": t_h},
        "field": {"model": "leaky_dielectric", "ca": ca, "sigma_r": sigma_r, "eps_r": eps_r,
                  "params": {"charge_relaxation": True, "charge_convection": convection}},
        "dynamics": {"t_end": t_end, "rtol": 1e-9, "atol": 1e-12},
        "output": {"every": t_end}})
    components, resolved = resolve(cfg)
    summary = run_simulation(cfg, components, resolved, tmp_path / "run", quiet=True)
    return summary, read_timeseries(tmp_path / "run")


@pytest.mark.parametrize("sigma_r,eps_r", [(3.0, 1.0), (0.5, 2.0)])
def test_transient_dd_matches_small_deformation_theory(tmp_path, sigma_r, eps_r):
    ca = 2e-3
    summary, ts = run_drop(tmp_path, ca, sigma_r, eps_r)
    assert summary["status"] == "completed"
    theory = drop_dd_transient(ts["t"], ca, sigma_r, eps_r, lam=1.0, t_H=1.0)
    err = np.abs(ts["dd"] - theory).max() / np.abs(theory).max()
    # measured: 8.0e-4 (3, 1) and 4.4e-4 (0.5, 2) at n = 20: the O(Ca) nonlinear correction
    assert err < 3e-3
    assert abs(summary["volume_drift"]) < 1e-8


def test_charge_convection_is_a_higher_order_effect(tmp_path):
    """Convection changes DD only at O(Ca^2): relative effect shrinks linearly with Ca."""
    effects = []
    for ca in (0.02, 0.04):
        dd = [run_drop(tmp_path / f"{ca}_{c}", ca, 3.0, 1.0, convection=c, t_end=8.0)[0]["dd_final"]
              for c in (True, False)]
        effects.append(abs(dd[0] - dd[1]) / abs(dd[1]))
    assert effects[0] > 0
    # measured: 6.4e-4 at Ca = 0.02 and 1.29e-3 at Ca = 0.04 (ratio 2.01)
    assert 1.8 < effects[1] / effects[0] < 2.2
