"""Runs the seed paper's headline cases and extracts the numbers set beside the paper's in
docs/validation.md.  Usage: python tools/paper_numbers.py OUT_DIR [--quick]

Writes OUT_DIR/paper_numbers.json and one run directory per case.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from ehdframe.config import resolve, validate_config
from ehdframe.io.writer import read_timeseries
from ehdframe.simulation import run_simulation

BASE = {
    "scene": "capsule",
    # the paper's form of BEM-CM: no dilation of the membrane's free charge
    "field": {"model": "capacitor", "ca": 0.25, "sigma_r": 0.1, "eps_r": 1.0, "c_m": 50.0,
              "g_m": 0.0, "params": {"charge_convection": False}},
    "membrane": {"law": "skalak", "params": {"C": 1.0}},
    "bending": {"model": "helfrich", "kappa_b": 0.001},
    "dynamics": {"t_end": 3000.0},
    "output": {"every": 50.0},
}


def case(**changes):
    cfg = json.loads(json.dumps(BASE))
    for path, value in changes.items():
        node = cfg
        *head, last = path.split("__")
        for part in head:
            node = node.setdefault(part, {})
        node[last] = value
    return cfg


def run(name, cfg, out: Path):
    done = out / name / "summary.json"
    if done.exists():  # rerunning the script skips finished cases
        summary = json.loads(done.read_text())
        if summary.get("status") in ("completed", "steady", "breakup", "failed"):
            return summary, read_timeseries(out / name)
    config = validate_config(cfg)
    components, resolved = resolve(config)
    summary = run_simulation(config, components, resolved, out / name, quiet=True)
    ts = read_timeseries(out / name)
    print(f"{name}: {summary['status']} t={summary['t_final']:.4g} dd_final={summary['dd_final']:.4g} "
          f"wall={summary['wall_s']:.1f}s", flush=True)
    return summary, ts


def crossing_time(ts):
    """First time DD crosses zero from below after its minimum (oblate -> prolate)."""
    t, dd = ts["t"], ts["dd"]
    k0 = int(np.argmin(dd))
    for k in range(k0, len(dd) - 1):
        if dd[k] < 0 <= dd[k + 1]:
            return float(t[k] - dd[k] * (t[k + 1] - t[k]) / (dd[k + 1] - dd[k]))
    return None


def main(out, quick=False):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    results = {}
    s, ts = run("sr1_skalak", case(field__sigma_r=1.0), out)
    results["sr1_skalak"] = {**s, "t_dd_max": s["t_dd_max"]}
    s, ts = run("sr1_neo_hookean", case(field__sigma_r=1.0, membrane__law="neo_hookean",
                                        membrane__params={}), out)
    results["sr1_neo_hookean"] = s
    for law in ("skalak", "neo_hookean"):
        params = {"C": 1.0} if law == "skalak" else {}
        for sr in (0.1, 10.0):
            s, ts = run(f"sr{sr:g}_{law}", case(field__sigma_r=sr, membrane__law=law,
                                                membrane__params=params), out)
            results[f"sr{sr:g}_{law}"] = {**s, "t_transition": crossing_time(ts)}
    grids = {"skalak": [0.3, 0.4, 0.45, 0.5, 0.55, 0.6], "neo_hookean": [0.2, 0.25, 0.3, 0.35, 0.4]}
    for law, cas in grids.items():
        params = {"C": 1.0} if law == "skalak" else {}
        for ca in (cas[::2] if quick else cas):
            s, _ = run(f"breakup_{law}_ca{ca:g}", case(field__ca=ca, membrane__law=law,
                                                        membrane__params=params,
                                                        dynamics__t_end=1500.0), out)
            results[f"breakup_{law}_ca{ca:g}"] = s
    for ca in ((2.0, 10.0) if quick else (2.0, 10.0, 30.0)):
        s, _ = run(f"sr10_skalak_ca{ca:g}", case(field__ca=ca, field__sigma_r=10.0,
                                                 dynamics__t_end=200.0), out)
        results[f"sr10_skalak_ca{ca:g}"] = s
    (out / "paper_numbers.json").write_text(json.dumps(results, indent=1, default=float))


if __name__ == "__main__":
    main(sys.argv[1], quick="--quick" in sys.argv)
