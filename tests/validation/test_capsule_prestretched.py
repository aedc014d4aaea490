"""A pre-stretched capsule (initial spheroid, stress-free reference sphere: geometry.reference)
relaxes back to the sphere through the config path."""

import numpy as np

from ehdframe.config import resolve, validate_config
from ehdframe.io.writer import read_snapshots, read_timeseries
from ehdframe.simulation import run_simulation


def test_prestretched_capsule_relaxes_to_its_reference_sphere(tmp_path):
    cfg = validate_config({"scene": "capsule", "membrane": {"law": "skalak"},
                           "geometry": {"n": 16, "initial": "spheroid", "aspect": 1.3,
                                        "reference": "sphere"},
                           "dynamics": {"t_end": 60.0}, "output": {"every": 20.0}})
    components, resolved = resolve(cfg)
    summary = run_simulation(cfg, components, resolved, tmp_path / "run", quiet=True)
    assert summary["status"] == "completed"
    ts = read_timeseries(tmp_path / "run")
    assert np.all(np.diff(ts["dd"]) < 0)  # monotone relaxation
    # measured: DD 0.130 -> 5e-4 by t = 60 (slowest P2 rate ~0.09)
    assert ts["dd"][-1] < 1e-2 * ts["dd"][0]
    assert abs(summary["volume_drift"]) < 1e-6
    snaps = read_snapshots(tmp_path / "run")
    radius = np.hypot(snaps["r"][-1], snaps["y"][-1])
    assert np.abs(radius - 1.0).max() < 2e-3
    # the tensions vanish with the strain
    assert np.abs(snaps["tension_s"][-1]).max() < 1e-2 * np.abs(snaps["tension_s"][0]).max()
