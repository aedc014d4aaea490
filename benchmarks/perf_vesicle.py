"""Cost of one vesicle right-hand side against N (16..64), and its fitted exponent, for one or
two checkouts measured in the same run; writes benchmarks/results/perf_vesicle.json.

    python benchmarks/perf_vesicle.py [--baseline ROOT] [--repeat K] [--out FILE]

Vesicle (v = 0.95 spheroid, leaky dielectric, Ca_E = 1), median CPU time (process_time) of
``Simulation.rhs`` on the initial state over ``repeat`` evaluations; the exponent is the
least-squares slope of log(time) against log(N).  Each checkout runs in its own subprocess
importing ``ehdframe`` from that checkout (see perf_rhs.py).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from perf_rhs import HERE, median_cpu, run_in, simulation

SIZES = (16, 24, 32, 48, 64)


def vesicle(n: int) -> dict:
    return {"scene": "vesicle", "geometry": {"n": n, "initial": "spheroid",
                                             "reduced_volume": 0.95},
            "field": {"model": "leaky_dielectric", "ca": 1.0, "sigma_r": 0.5}}


def worker(root: Path, repeat: int) -> dict:
    import numpy as np

    seconds = {}
    for n in SIZES:
        sim, state = simulation(root, vesicle(n), {}, n)
        seconds[n] = median_cpu(lambda: sim.rhs(0.0, state), repeat)
    slope = np.polyfit(np.log(SIZES), np.log([seconds[n] for n in SIZES]), 1)[0]
    return {"seconds_per_rhs": {str(n): s for n, s in seconds.items()},
            "exponent": float(slope)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path)
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--out", type=Path, default=HERE / "benchmarks/results/perf_vesicle.json")
    parser.add_argument("--worker", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        sys.path.insert(0, str(args.worker))
        print(json.dumps(worker(args.worker, args.repeat)))
        return 0
    extra = ["--repeat", str(args.repeat)]
    result = {"timing": "median process_time over repeats", "repeat": args.repeat,
              "this": run_in(HERE, Path(__file__), extra)}
    if args.baseline:
        result["baseline"] = run_in(args.baseline.resolve(), Path(__file__), extra)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    for key in [k for k in ("this", "baseline") if k in result]:
        costs = ", ".join(f"N={n} {1e3 * s:.1f} ms"
                          for n, s in result[key]["seconds_per_rhs"].items())
        print(f"{key}: {costs}; exponent {result[key]['exponent']:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
