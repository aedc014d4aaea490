"""Shared helpers of the capsule validation tests (tests/validation/test_capsule_*.py).

``capsule_config`` builds a validated-config dict for the capsule scene, ``run_dir`` runs one
through the public path (validate_config -> resolve -> run_simulation) and reads the run
directory back, ``build_simulation`` gives the :class:`~ehdframe.simulation.Simulation` of a
config for function-level checks (e.g. integrating its right-hand side from a state that is
not the reference shape), ``sphere_theta`` the polar angle of the snapshot nodes.
"""

from __future__ import annotations

import time

import numpy as np

from ehdframe.config import resolve, validate_config
from ehdframe.io.writer import read_snapshots, read_timeseries
from ehdframe.simulation import Simulation, run_simulation


def capsule_config(field: dict | None = None, *, n: int = 16, law: str = "hookean",
                   params: dict | None = None, bending: dict | None = None,
                   dynamics: dict | None = None, every: float = 25.0,
                   geometry: dict | None = None) -> dict:
    """Config dict of a capsule (lambda = 1, t_H = 1); ``field`` is the full field block."""
    data = {"scene": "capsule",
            "geometry": {"n": n} | (geometry or {}),
            "fluid": {"viscosity_ratio": 1.0, "t_h": 1.0},
            "field": field or {"model": "none"},
            "membrane": {"law": law, "params": params or {}},
            "bending": bending or {"model": "none"},
            "dynamics": dynamics or {},
            "output": {"every": every}}
    return data


def run_dir(data: dict, outdir):
    """Run a config dict; returns (summary, timeseries, snapshots, wall seconds)."""
    cfg = validate_config(data)
    components, resolved = resolve(cfg)
    wall = time.perf_counter()
    summary = run_simulation(cfg, components, resolved, outdir, quiet=True)
    wall = time.perf_counter() - wall
    return summary, read_timeseries(outdir), read_snapshots(outdir), wall


def build_simulation(data: dict) -> Simulation:
    """The Simulation of a config dict (reference = the config's initial shape)."""
    cfg = validate_config(data)
    components, _ = resolve(cfg)
    return Simulation(cfg, components)


def sphere_theta(snapshots: dict, k: int = 0) -> np.ndarray:
    """Polar angle from +y of the nodes of snapshot k."""
    return np.arctan2(snapshots["r"][k], snapshots["y"][k])
