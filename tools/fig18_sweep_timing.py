"""Runs the whole Fig. 18 of the seed paper (both membrane laws, sigma_r = 0.1 and 10, 20 Ca
values each: configs/paper/fig18_sweep_{skalak,neohookean}.yaml) through the command line's
embedded Dask cluster and records the wall and CPU time.

Usage: python tools/fig18_sweep_timing.py OUT_DIR [--workers 2] [--result tools/results/fig18_sweep_timing.json]
       python tools/fig18_sweep_timing.py --profile [--result tools/results/fig18_profile.json]

Each sweep runs as ``python -m ehdframe sweep FILE -o OUT_DIR/<law> --workers N`` in a child
process; wall time by time.perf_counter, CPU time (user + system of the command and its worker
processes) by resource.getrusage(RUSAGE_CHILDREN).  The result file also holds the load
average before and after (the machine is shared) and, per law, the statuses and the runs' own
wall times and end times read back from results.csv.

``--profile`` runs one point (Skalak, sigma_r = 0.1, Ca = 0.25, the costliest kind) under
cProfile in this process (single-threaded BLAS) and writes where its time goes: the whole run,
the integrator's right-hand sides and Jacobians, and inside them the boundary-operator assembly,
the electrostatic solves and the flow solves (cumulative seconds, overlapping).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LAWS = ("skalak", "neohookean")


def cpu_children() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


ENV = {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}


def dask_version() -> str | None:
    """distributed's version as the sweep command sees it (None: not installed, and the
    sweep would run sequentially in-process)."""
    proc = subprocess.run([sys.executable, "-c", "import distributed; "
                           "print(distributed.__version__)"], env=ENV, capture_output=True,
                          text=True)
    return proc.stdout.strip() or None


def run_sweep(law: str, out: Path, workers: int) -> dict:
    sweep = ROOT / "configs" / "paper" / f"fig18_sweep_{law}.yaml"
    env = ENV
    cpu0, wall0 = cpu_children(), time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "ehdframe", "sweep", str(sweep), "-o",
                           str(out / law), "--workers", str(workers), "--quiet"], env=env,
                          capture_output=True, text=True)
    wall, cpu = time.perf_counter() - wall0, cpu_children() - cpu0
    with open(out / law / "results.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    statuses: dict[str, int] = {}
    for row in rows:
        statuses[row["status"]] = statuses.get(row["status"], 0) + 1
    run_wall = [float(r["wall_s"]) for r in rows if r.get("wall_s")]
    return {"sweep": str(sweep.relative_to(ROOT)), "exit_code": proc.returncode,
            "wall_s": round(wall, 1), "cpu_s": round(cpu, 1), "runs": len(rows),
            "statuses": statuses, "sum_run_wall_s": round(sum(run_wall), 1),
            "longest_run_wall_s": round(max(run_wall, default=0.0), 1),
            "runs_detail": [{k: r.get(k) for k in ("field.sigma_r", "field.ca", "status",
                                                    "t_final", "steps", "wall_s", "dd_max",
                                                    "dd_min", "dd_final", "message")}
                            for r in rows]}


#: (label, file suffix, function name) of the profile's rows
PROFILE_ROWS = (("whole run", "runner.py", "_loop"), ("right-hand sides", "simulation.py", "rhs"),
                ("Jacobians (frozen operators, finite differences)", "simulation.py", "jacobian"),
                ("integrator linear algebra (BDF Newton)", "bdf.py", "solve_bdf_system"),
                ("electrostatics (capacitor model evaluations)", "capacitor.py", "evaluate"),
                ("Laplace operator assembly (once per shape)", "laplace.py", "__init__"),
                ("frozen-flow rate (tractions, Stokes velocity, transport)", "simulation.py", "_frozen_flow_rate"),
                ("Stokes operator preparation", "stokes.py", "__init__"))


def profile(result: Path) -> int:
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    import cProfile
    import pstats

    import yaml

    sys.path.insert(0, str(ROOT))
    from ehdframe.config import resolve, validate_config
    from ehdframe.simulation import run_simulation

    raw = yaml.safe_load((ROOT / "configs" / "paper" / "fig18_base_skalak.yaml").read_text())
    raw["output"] = {"every": 50.0}
    cfg = validate_config(raw)
    prof = cProfile.Profile()
    cpu = time.process_time()
    summary = prof.runcall(run_simulation, cfg, *resolve(cfg), None, quiet=True)
    cpu = time.process_time() - cpu
    stats = pstats.Stats(prof).stats
    rows = []
    for label, suffix, name in PROFILE_ROWS:
        hits = [(v[1], v[3]) for (f, _, fn), v in stats.items() if f.endswith(suffix) and fn == name]
        rows.append({"part": label, "calls": sum(h[0] for h in hits),
                     "cumulative_s": round(sum(h[1] for h in hits), 1)})
    out = {"case": "configs/paper/fig18_base_skalak.yaml (sigma_r = 0.1, Ca = 0.25)",
           "status": summary["status"], "t_final": summary["t_final"],
           "steps": summary["steps"], "rhs_evaluations": summary["rhs_evaluations"],
           "jacobians": summary["jacobians"], "cpu_s_profiled": round(cpu, 1),
           "load_average": [round(x, 2) for x in os.getloadavg()],
           "note": "cProfile overhead included; parts overlap (cumulative)", "parts": rows}
    result.parent.mkdir(parents=True, exist_ok=True)
    result.write_text(json.dumps(out, indent=1) + "\n")
    for row in rows:
        print(f"{row['part']}: {row['cumulative_s']} s in {row['calls']} calls")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path, nargs="?")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--result", type=Path, default=None)
    parser.add_argument("--profile", action="store_true")
    args = parser.parse_args(argv)
    if args.profile:
        return profile(args.result or ROOT / "tools" / "results" / "fig18_profile.json")
    if args.out is None:
        parser.error("OUT_DIR is needed (or --profile)")
    args.result = args.result or ROOT / "tools" / "results" / "fig18_sweep_timing.json"
    version = dask_version()
    if version is None:
        print("dask.distributed is not importable: pip install 'ehdframe[sweep]'", file=sys.stderr)
        return 2
    load0 = os.getloadavg()
    wall0, cpu0 = time.perf_counter(), cpu_children()
    sweeps = {law: run_sweep(law, args.out, args.workers) for law in LAWS}
    result = {"machine": f"{platform.machine()}, {os.cpu_count()} cores, shared with other "
                         "sessions", "workers": args.workers,
              "executor": f"embedded dask.distributed {version} LocalCluster",
              "load_average_before": [round(x, 2) for x in load0],
              "load_average_after": [round(x, 2) for x in os.getloadavg()],
              "wall_s": round(time.perf_counter() - wall0, 1),
              "cpu_s": round(cpu_children() - cpu0, 1),
              "limit_s": 300.0, "sweeps": sweeps}
    args.result.parent.mkdir(parents=True, exist_ok=True)
    args.result.write_text(json.dumps(result, indent=1) + "\n")
    print(f"Fig. 18: wall {result['wall_s']} s, CPU {result['cpu_s']} s, "
          f"load {load0[0]:.1f} -> {result['load_average_after'][0]:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
