"""Cost of one right-hand side, per scene and viscosity ratio; writes a JSON result file.

    python benchmarks/rhs_cost.py [--out FILE] [--repeat K]

Times ``Simulation.rhs`` on the initial state of: the canonical capsule (configs/paper/
canonical_skalak_sr0.1.yaml, N = 32) at viscosity ratio 1 and 2, a leaky-dielectric drop at
viscosity ratio 1 and 2, and a vesicle (v = 0.95), N = 32.  Each figure is the minimum CPU
time (process_time: less disturbed than wall time by other load; BLAS is single-threaded) over
``repeat`` evaluations.  Run it from two checkouts in one session to compare them.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's ehdframe

from ehdframe.blas import limit_blas_threads  # noqa: E402

limit_blas_threads()  # before numpy loads
import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CASES = {
    "capsule_lambda1": ("configs/paper/canonical_skalak_sr0.1.yaml", {}),
    "capsule_lambda2": ("configs/paper/canonical_skalak_sr0.1.yaml",
                        {"fluid": {"viscosity_ratio": 2.0}}),
    "drop_lambda1": ({"scene": "drop", "geometry": {"n": 32},
                      "field": {"model": "leaky_dielectric", "ca": 0.2, "sigma_r": 0.5}}, {}),
    "drop_lambda2": ({"scene": "drop", "geometry": {"n": 32},
                      "field": {"model": "leaky_dielectric", "ca": 0.2, "sigma_r": 0.5}},
                     {"fluid": {"viscosity_ratio": 2.0}}),
    "vesicle": ({"scene": "vesicle", "geometry": {"n": 32, "initial": "spheroid",
                                                   "reduced_volume": 0.95},
                 "field": {"model": "leaky_dielectric", "ca": 1.0, "sigma_r": 0.5}}, {}),
}


def _config(source, extra):
    import yaml

    from ehdframe.config import validate_config

    data = (yaml.safe_load((ROOT / source).read_text()) if isinstance(source, str)
            else dict(source))
    data["geometry"] = {**data.get("geometry", {}), "n": 32}  # every case at N = 32
    for key, block in extra.items():
        data[key] = {**data.get(key, {}), **block}
    return validate_config(data)


def time_rhs(cfg, repeat: int) -> float:
    from ehdframe.config import resolve
    from ehdframe.simulation import Simulation

    sim = Simulation(cfg, resolve(cfg)[0])
    state = sim.initial_state()
    sim.rhs(0.0, state)  # warm caches
    best = float("inf")
    for _ in range(repeat):
        t0 = time.process_time()
        sim.rhs(0.0, state)
        best = min(best, time.process_time() - t0)
    return best


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks/results/rhs_cost.json")
    parser.add_argument("--repeat", type=int, default=30)
    args = parser.parse_args(argv)
    result = {name: time_rhs(_config(*case), args.repeat) for name, case in CASES.items()}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"seconds_per_rhs": result, "repeat": args.repeat},
                                   indent=2) + "\n")
    for name, seconds in result.items():
        print(f"{name:18s} {1e3 * seconds:8.2f} ms")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
