"""Capsule nodes are the membrane's material points: the membrane potential and charge are
never relabelled along them.

Guards against relabelling meant for vesicles' sliding nodes being applied
(v_t - u_t) d/ds to capsules too; there v_t is the *filtered* node velocity and u_t the
unfiltered fluid velocity, so their difference advected phi_m spuriously.  The Skalak capsule
at sigma_r = 10, Ca = 2 (paper settings otherwise) then ended ``failed`` at t = 26 (DD 0.70,
1 % volume lost) instead of relaxing from its overshoot DD_max = 0.644 (t = 3.5) towards
DD = 0.280 at t = 200 (as before that commit, and again now).
"""

from pathlib import Path

import numpy as np
import pytest

from ehdframe.config import load_config, resolve
from ehdframe.io.writer import read_timeseries
from ehdframe.simulation import Simulation, run_simulation

CANON = Path(__file__).resolve().parents[2] / "configs" / "paper" / "canonical_skalak_sr0.1.yaml"


def test_no_relabelling_of_membrane_fields_on_capsules():
    cfg = load_config(CANON, ["geometry.n=32", "field.sigma_r=10", "field.ca=2"])
    sim = Simulation(cfg, resolve(cfg)[0])
    state = sim.initial_state()
    n1 = sim.spectral.n + 1
    alpha = sim.spectral.alpha
    state[:n1] *= 1.0 + 0.3 * np.cos(2 * alpha) + 0.05 * np.cos(13 * alpha)  # high modes too
    state[2 * n1 - 2:] = np.random.default_rng(1).normal(size=state.size - (2 * n1 - 2))
    evaluation = sim.evaluate(state)
    geometry, electric = sim.unpack(state)
    es = sim.components.electrostatics.evaluate(geometry, sim._operators(geometry), electric)
    # charge_convection is off (the paper's BEM-CM): the electric state changes by charging only
    np.testing.assert_array_equal(evaluation.rate[2 * geometry.n:], es.dstate_dt.ravel())


def test_prolate_overshoot_relaxes(tmp_path):
    cfg = load_config(CANON, ["geometry.n=32", "field.sigma_r=10", "field.ca=2", "dynamics.t_end=40",
                              "output.every=10"])
    summary = run_simulation(cfg, *resolve(cfg), tmp_path / "run", quiet=True)
    assert summary["status"] == "completed", summary["message"]
    # measured: DD_max 0.6443 at t = 3.52, DD(40) = 0.511, volume drift 7.5e-4
    assert summary["dd_max"] == pytest.approx(0.6443, abs=2e-3)
    assert 2.5 < summary["t_dd_max"] < 4.5
    ts = read_timeseries(tmp_path / "run")
    assert ts["dd"][-1] < summary["dd_max"] - 0.1
    assert abs(summary["volume_drift"]) < 2e-3
