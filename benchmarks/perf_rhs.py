"""Cost of one right-hand side at viscosity ratio 1 and 2, and its profile, for one or two
checkouts measured in the same run; writes benchmarks/results/perf_rhs.json.

    python benchmarks/perf_rhs.py [--baseline ROOT] [--repeat K] [--rounds R] [--out FILE]

Each checkout is measured in its own subprocess that imports ``ehdframe`` from that checkout
(this one, and ``--baseline``, e.g. the main branch unpacked by ``git archive``).  A figure is
the median CPU time (process_time, single-threaded BLAS) over ``repeat`` evaluations of
``Simulation.rhs`` on the initial state (N = 32): the capsule and a drop at viscosity ratio 1
and 2, and the canonical capsule without the field, without bending and with a frozen shape
(what each optional piece costs); the profiles are cProfile's top entries by internal CPU time
over 10 evaluations of the canonical capsule at viscosity ratio 1 and 2.
"""

from __future__ import annotations

import argparse
import json
import os

import numpy as np
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]
CANONICAL = "configs/paper/canonical_skalak_sr0.1.yaml"
DROP = {"scene": "drop", "geometry": {"n": 32},
        "field": {"model": "leaky_dielectric", "ca": 0.2, "sigma_r": 0.5}}
CASES = {
    "capsule_lambda1": (CANONICAL, {}),
    "capsule_lambda2": (CANONICAL, {"fluid": {"viscosity_ratio": 2.0}}),
    "drop_lambda1": (DROP, {}),
    "drop_lambda2": (DROP, {"fluid": {"viscosity_ratio": 2.0}}),
    # what each optional piece of the canonical right-hand side costs
    "capsule_no_field": (CANONICAL, {"field": {"model": "none", "replace": True}}),
    "capsule_no_bending": (CANONICAL, {"bending": {"model": "none", "replace": True}}),
    "capsule_frozen_shape": (CANONICAL, {"dynamics": {"frozen_shape": True}}),
}
PROFILED = ("capsule_lambda1", "capsule_lambda2")


def load_config(root: Path, source, extra: dict, n: int = 32):
    """The validated config of a case (a file under ``root`` or a mapping) at N = ``n``, blocks
    updated."""
    import yaml

    from ehdframe.config import validate_config

    data = (yaml.safe_load((root / source).read_text()) if isinstance(source, str)
            else json.loads(json.dumps(source)))
    data["geometry"] = {**data.get("geometry", {}), "n": n}  # the cases here: N = 32
    for key, block in extra.items():  # "replace": the block replaces the file's
        block = dict(block)
        data[key] = block if block.pop("replace", False) else {**data.get(key, {}), **block}
    return validate_config(data)


def simulation(root: Path, source, extra: dict, n: int = 32):
    from ehdframe.config import resolve
    from ehdframe.simulation import Simulation

    cfg = load_config(root, source, extra, n)
    sim = Simulation(cfg, resolve(cfg)[0])
    return sim, sim.initial_state()


def median_cpu(function, repeat: int) -> float:
    import time

    import numpy as np

    function()  # warm caches
    times = []
    for _ in range(repeat):
        start = time.process_time()
        function()
        times.append(time.process_time() - start)
    return float(np.median(times))


def profile_top(function, calls: int = 10, top: int = 12) -> list[dict]:
    """cProfile's top entries by internal CPU time (ms per call of ``function``)."""
    import cProfile
    import pstats
    import time

    profiler = cProfile.Profile(time.process_time)
    profiler.enable()
    for _ in range(calls):
        function()
    profiler.disable()
    stats = pstats.Stats(profiler).sort_stats("tottime")
    rows = []
    for (path, line, name), (_, ncalls, tottime, cumtime, _) in stats.stats.items():
        short = path.split("ehdframe/", 1)[-1] if "ehdframe/" in path else Path(path).name
        rows.append({"function": f"{short}:{line}({name})", "ncalls": ncalls // calls,
                     "tottime_ms": 1e3 * tottime / calls, "cumtime_ms": 1e3 * cumtime / calls})
    return sorted(rows, key=lambda row: -row["tottime_ms"])[:top]


def worker(root: Path, repeat: int) -> dict:
    """Median CPU time per case, the cases evaluated in turn (one right-hand side of each per
    round) so that a change of the machine's load hits them alike; then the profiles."""
    import time

    import numpy as np

    sims = {name: simulation(root, source, extra) for name, (source, extra) in CASES.items()}
    for sim, state in sims.values():
        sim.rhs(0.0, state)  # warm caches
    times = {name: [] for name in sims}
    for _ in range(repeat):
        for name, (sim, state) in sims.items():
            start = time.process_time()
            sim.rhs(0.0, state)
            times[name].append(time.process_time() - start)
    out = {"seconds_per_rhs": {name: float(np.median(v)) for name, v in times.items()}}
    for name in PROFILED:
        sim, state = sims[name]
        out["profile_" + name] = profile_top(lambda: sim.rhs(0.0, state))
    return out


def run_in(root: Path, script: Path, extra_args: list[str]) -> dict:
    """Run ``script --worker ROOT ...`` with ``ehdframe`` imported from ``root``."""
    env = {**os.environ, "PYTHONPATH": str(root), "OPENBLAS_NUM_THREADS": "1",
           "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    done = subprocess.run([sys.executable, str(script), "--worker", str(root), *extra_args],
                          env=env, capture_output=True, text=True, check=True, cwd=root)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, help="checkout to compare with")
    parser.add_argument("--repeat", type=int, default=30)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--out", type=Path, default=HERE / "benchmarks/results/perf_rhs.json")
    parser.add_argument("--worker", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        sys.path.insert(0, str(args.worker))
        print(json.dumps(worker(args.worker, args.repeat)))
        return 0
    roots = {"this": HERE, **({"baseline": args.baseline.resolve()} if args.baseline else {})}
    commits = {key: subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"],
                                   capture_output=True, text=True).stdout.strip()
               for key, root in roots.items()}
    result = {"timing": "median process_time over repeats (cases in turn), then the median "
                        "over rounds (checkouts in turn), N = 32",
              "repeat": args.repeat, "rounds": args.rounds, "commits": commits}
    rounds = {key: [] for key in roots}
    for _ in range(args.rounds):
        for key, root in roots.items():
            rounds[key].append(run_in(root, Path(__file__), ["--repeat", str(args.repeat)]))
    for key, runs in rounds.items():
        result[key] = {**runs[-1], "seconds_per_rhs": {
            name: float(np.median([run["seconds_per_rhs"][name] for run in runs]))
            for name in runs[-1]["seconds_per_rhs"]},
            "rounds": [run["seconds_per_rhs"] for run in runs]}
    for key in [k for k in ("this", "baseline") if k in result]:
        cost = result[key]["seconds_per_rhs"]
        result[key]["lambda2_over_lambda1"] = {
            scene: cost[f"{scene}_lambda2"] / cost[f"{scene}_lambda1"]
            for scene in ("capsule", "drop")}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    for key in [k for k in ("this", "baseline") if k in result]:
        costs = ", ".join(f"{n} {1e3 * s:.2f} ms" for n, s in
                          result[key]["seconds_per_rhs"].items())
        print(f"{key}: {costs}; lambda2/lambda1 {result[key]['lambda2_over_lambda1']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
