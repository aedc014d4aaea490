"""What BLAS threads cost here: one right-hand side and one Jacobian of the canonical capsule
with the BLAS thread count left to the library (OpenBLAS: one thread per core) and with one
thread; writes benchmarks/results/blas_threads.json.

    python benchmarks/blas_threads.py [--repeat K]

Each setting runs in its own process (the thread count is fixed when numpy loads its BLAS),
``OPENBLAS_NUM_THREADS``, ``OMP_NUM_THREADS`` and ``MKL_NUM_THREADS`` either unset or 1.  A
figure is the median wall time over ``repeat`` evaluations on a deformed state, N = 16 and 32.
The ``ehdframe`` commands run with one thread (ehdframe.blas); a script or notebook that
imports numpy first gets the library's default.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]
OUT = HERE / "benchmarks/results/blas_threads.json"
VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
SIZES = (16, 32)


def worker(repeat: int) -> dict:
    import time

    import numpy as np

    from ehdframe.config import load_config, resolve
    from ehdframe.simulation import Simulation

    out = {}
    for n in SIZES:
        cfg = load_config(HERE / "configs/paper/canonical_skalak_sr0.1.yaml", [f"geometry.n={n}"])
        sim = Simulation(cfg, resolve(cfg)[0])
        state = sim.initial_state()
        for _ in range(3):  # a deformed, charged state
            state = state + 0.5 * sim.rhs(0.0, state)
        timings = {}
        for name, call, count in (("rhs_ms", lambda x: sim.rhs(0.0, x), repeat),
                                  ("jacobian_ms", lambda x: sim.jacobian(0.0, x),
                                   max(3, repeat // 20))):
            times = []
            for k in range(count):
                moved = state * (1.0 + 1e-12 * (k + 1))  # a new shape each time
                start = time.perf_counter()
                call(moved)
                times.append(time.perf_counter() - start)
            timings[name] = 1e3 * float(np.median(times))
        out[str(n)] = timings
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=200)
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        print(json.dumps(worker(args.repeat)))
        return 0
    result = {"cpus": os.cpu_count(), "load_average_at_start": os.getloadavg()[0],
              "repeat": args.repeat, "settings": {}}
    base = {k: v for k, v in os.environ.items() if k not in VARIABLES}
    for label, extra in (("default", {}), ("one_thread", {v: "1" for v in VARIABLES})):
        done = subprocess.run([sys.executable, __file__, "--worker", "--repeat",
                               str(args.repeat)], env={**base, **extra, "PYTHONPATH": str(HERE)},
                              cwd=HERE, capture_output=True, text=True, check=True)
        result["settings"][label] = json.loads(done.stdout.strip().splitlines()[-1])
        print(label, result["settings"][label], flush=True)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(result, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
