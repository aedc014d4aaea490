"""Run time against error on the canonical case (Skalak capsule, Ca = 0.25, sigma_r = 0.1)
for one or two checkouts measured in the same run; writes benchmarks/results/perf_canonical.json.

    python benchmarks/perf_canonical.py [--baseline ROOT] [--reuse-reference]
                                        [--groups canonical,window,table,neo_hookean]
                                        [--repeat K]

Three groups of cases:
* ``canonical``, to t = 3000.  Error: max over the snapshot times (every 25) of |DD - DD_ref|,
  the reference being a proxy for the ``reference`` preset (N = 64, rtol 1e-9, ~20 min here):
  N = 48, rtol 1e-9, atol 1e-10, run with this checkout (``--reuse-reference`` reads it back
  from the result file).
* ``window``: the points of the run-time-against-error table of docs/performance.md as it was
  over t = 0..30 (benchmarks/time_vs_error.py's cases then: paper method at N = 60, 40 and
  dt = 0.16, 0.08; default method at N = 24 and 32), their error measured as that table
  measured it, max over t = 0, 1, ..., 30 of |DD - DD_ref| against the table's
  reference (the ``reference`` preset at N = 48, run with this checkout; the table's result
  file keeps no time series).
* ``table``: the default-method points of the run-time-against-error table over t = 0..3000
  (benchmarks/time_vs_error.py's ``default_*`` cases), their error measured as that table
  measures it, max over t = 0, 5, ..., 3000 of |DD - DD_ref| against the table's stored
  reference run (benchmarks/results/time_vs_error_runs/reference.json, the ``reference``
  preset), DD measured by this checkout on each run's snapshots (every 5); perf_report.py
  compares the two codes at equal error.
* ``neo_hookean``: neo-Hookean membrane, sigma_r = 10, Ca = 1, to t = 600 (the slow case of
  docs/stability.md); its "error" is the largest snapshot difference in DD from the baseline
  checkout's run of the same case (the two codes agree to it).
Wall and CPU time are those of ``run_simulation`` in a fresh subprocess (imports excluded),
``--repeat`` runs per case (default 1; the run of least CPU time is kept), the runs of both
checkouts interleaved so that the machine's load hits both alike.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]
CANONICAL = "configs/paper/canonical_skalak_sr0.1.yaml"
REFERENCE = ["geometry.n=48", "dynamics.rtol=1e-9", "dynamics.atol=1e-10"]
CASES = {
    "default": [],
    "n32": ["geometry.n=32"],
    "n32_rtol1e-5": ["geometry.n=32", "dynamics.rtol=1e-5"],
    "n24_rtol1e-5": ["geometry.n=24", "dynamics.rtol=1e-5"],
    "n24_rtol1e-5_atol1e-6": ["geometry.n=24", "dynamics.rtol=1e-5", "dynamics.atol=1e-6"],
}
#: the points of the t = 0..30 run-time-against-error table (time_vs_error.py's cases then)
WINDOW_END = 30.0
_PAPER = ["numerics.discretisation=paper", "numerics.filter=false", "dynamics.method=Euler"]
WINDOW = {
    "paper_n60_dt0.16": _PAPER + ["geometry.n=60", "dynamics.dt=0.16"],
    "paper_n60_dt0.08": _PAPER + ["geometry.n=60", "dynamics.dt=0.08"],
    "paper_n40_dt0.16": _PAPER + ["geometry.n=40", "dynamics.dt=0.16"],
    "default_n24_rtol1e-5": ["geometry.n=24", "dynamics.rtol=1e-5"],
    "default_n32_rtol1e-6": ["geometry.n=32"],
}
WINDOW_SETTINGS = [f"dynamics.t_end={WINDOW_END}", "output.every=5"]
#: the table's reference run (time_vs_error.py's ``reference`` case), run with this checkout
WINDOW_REFERENCE = ["numerics.preset=reference", "geometry.n=48"]
TABLE_SETTINGS = ["output.every=5"]
TABLE_REFERENCE = HERE / "benchmarks/results/time_vs_error_runs/reference.json"


def table_cases() -> dict[str, list[str]]:
    """The default-method cases of benchmarks/time_vs_error.py (name -> overrides)."""
    sys.path.insert(0, str(HERE / "benchmarks"))
    from time_vs_error import CASES as TABLE

    return {name: list(ov) for name, (method, ov) in TABLE.items() if method == "default"}


def table_error(run: dict, reference: dict) -> float:
    """time_vs_error.py's error: max over the reference's sample times (reached) of
    |DD - DD_ref|, the run's DD measured by this checkout on its snapshots (taken at those
    times), so that both checkouts' shapes are measured alike."""
    import numpy as np

    grid = np.asarray(reference["sample_t"])
    reached = grid[grid <= run["t_final"] + 1e-9]
    dd_ref = np.asarray(reference["sample_dd"])[:reached.size]
    return float(np.abs(np.interp(reached, run["t"], run["dd"]) - dd_ref).max())


NEO_HOOKEAN = {
    "neo_hookean_sr10_ca1": ["geometry.n=32", "membrane.law=neo_hookean", "membrane.params={}",
                             "field.sigma_r=10.0", "field.ca=1.0", "dynamics.t_end=600.0",
                             "output.every=50.0"],
}


def worker(root: Path, overrides: list[str]) -> dict:
    import time

    import numpy as np

    from ehdframe.config import load_config, resolve
    from ehdframe.io.writer import read_snapshots, read_timeseries
    from ehdframe.simulation import run_simulation

    cfg = load_config(str(root / CANONICAL), overrides)
    components, resolved = resolve(cfg)
    with tempfile.TemporaryDirectory() as outdir:
        wall, cpu = time.perf_counter(), time.process_time()
        summary = run_simulation(cfg, components, resolved, outdir, quiet=True)
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
        snaps = read_snapshots(outdir)
        series = read_timeseries(outdir)
    counts = {k: v for k, v in summary.items() if isinstance(v, (int, float)) and
              any(word in k for word in ("step", "eval", "jac", "lu"))}
    return {"wall_s": wall, "cpu_s": cpu, "status": summary.get("status"), **counts,
            "t_final": summary.get("t_final"), "dd_final": summary.get("dd_final"),
            "t": np.asarray(snaps["t"]).tolist(), "snapshot_y": np.asarray(snaps["y"]).tolist(),
            "snapshot_r": np.asarray(snaps["r"]).tolist(),
            "series_t": np.asarray(series["t"]).tolist(),
            "series_dd": np.asarray(series["dd"]).tolist()}


def measure(root: Path, overrides: list[str]) -> dict:
    env = {**os.environ, "PYTHONPATH": str(root), "OPENBLAS_NUM_THREADS": "1",
           "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    done = subprocess.run([sys.executable, __file__, "--worker", str(root), *overrides],
                          env=env, cwd=root, capture_output=True, text=True, check=True)
    return measured_dd(json.loads(done.stdout.strip().splitlines()[-1]))


def measured_dd(run: dict) -> dict:
    """The run with ``dd`` at its snapshots measured by this checkout's Geometry (the same
    measurement for both checkouts' shapes), the snapshot shapes dropped."""
    import numpy as np

    if str(HERE) not in sys.path:
        sys.path.insert(0, str(HERE))
    from ehdframe.numerics.geometry import Geometry
    from ehdframe.numerics.spectral import SpectralMeridian

    y, r = np.asarray(run.pop("snapshot_y")), np.asarray(run.pop("snapshot_r"))
    sp = SpectralMeridian(r.shape[1] - 1)
    run["dd"] = [Geometry(sp, yk, rk).deformation for yk, rk in zip(y, r)]
    return run


def error(run: dict, reference: dict) -> float:
    import numpy as np

    return float(np.abs(np.asarray(run["dd"]) - np.interp(run["t"], reference["t"],
                                                         reference["dd"])).max())


def window_error(run: dict, reference: dict, t_end: float = WINDOW_END) -> float:
    """time_vs_error.py's error: max over t = 0, 1, ..., t_end (reached) of |DD - DD_ref|,
    both interpolated linearly in their time series."""
    import numpy as np

    grid = np.arange(0.0, t_end + 0.5)
    reached = grid[grid <= run["t_final"] + 1e-9]
    dd_ref = np.interp(reached, reference["t"], reference["dd"])
    return float(np.abs(np.interp(reached, run["series_t"], run["series_dd"]) - dd_ref).max())


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path)
    parser.add_argument("--reuse-reference", action="store_true")
    parser.add_argument("--cases", default=",".join(CASES))
    parser.add_argument("--groups", default="canonical,window,table,neo_hookean")
    parser.add_argument("--out", type=Path,
                        default=HERE / "benchmarks/results/perf_canonical.json")
    parser.add_argument("--repeat", type=int, default=1,
                        help="runs per case and checkout, interleaved; the one of least CPU "
                             "time is kept (its list of CPU times in cpu_s_runs)")
    parser.add_argument("--worker", type=Path, help=argparse.SUPPRESS)
    args, rest = parser.parse_known_args(argv)
    if args.worker:
        sys.path.insert(0, str(args.worker))
        print(json.dumps(worker(args.worker, rest)))
        return 0
    old = json.loads(args.out.read_text()) if args.out.exists() else {}
    groups = args.groups.split(",")
    roots = {"this": HERE, **({"baseline": args.baseline.resolve()} if args.baseline else {})}
    result = {key: old.get(key, {}) for key in ("reference", "reference_overrides", "error")}
    result.update({key: {} for key in roots})
    result["commits"] = {key: subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"],
                                             capture_output=True, text=True).stdout.strip()
                         for key, root in roots.items()}

    def save():
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(result, indent=1) + "\n")

    def run_all(group, names, cases, extra, measure_error):
        for name in names:
            runs = {key: [] for key in roots}
            for _ in range(args.repeat):  # interleaved: A B A B ...
                for key, root in roots.items():
                    runs[key].append(measure(root, cases[name] + extra))
            for key, done in runs.items():
                best = min(done, key=lambda run: run["cpu_s"])
                best.update(overrides=cases[name] + extra, group=group,
                            cpu_s_runs=[run["cpu_s"] for run in done])
                result[key][name] = best
            for key in roots:
                run = result[key][name]
                run["error"] = measure_error(run, name)
                print(f"{key:8s} {name:24s} wall {run['wall_s']:6.2f} s  cpu {run['cpu_s']:6.2f} s"
                      f"  steps {run.get('steps')}  error {run['error']:.2e}", flush=True)

    if "canonical" in groups:
        reference = (old["reference"] if args.reuse_reference and "reference" in old
                     else measure(HERE, REFERENCE))
        result.update({"reference": reference, "reference_overrides": REFERENCE,
                       "error": "max over snapshots of |DD - DD_ref|, reference N=48 rtol 1e-9 "
                                "proxy"})
        run_all("canonical", args.cases.split(","), CASES, [],
                lambda run, name: error(run, reference))
    save()
    if "window" in groups:
        stored = old.get("window", {}).get("reference_run")
        table_ref = (stored if args.reuse_reference and stored
                     else measure(HERE, WINDOW_REFERENCE + WINDOW_SETTINGS))
        table_ref["t"], table_ref["dd"] = table_ref["series_t"], table_ref["series_dd"]
        result["window"] = {"t_end": WINDOW_END, "reference_overrides": WINDOW_REFERENCE,
                            "reference_run": table_ref,
                            "error": "max over t = 0, 1, ..., t_end of |DD - DD_ref|"}
        run_all("window", list(WINDOW), WINDOW, WINDOW_SETTINGS,
                lambda run, name: window_error(run, table_ref))
        save()
    if "table" in groups:
        table_ref = json.loads(TABLE_REFERENCE.read_text())
        result["table"] = {"reference": str(TABLE_REFERENCE.relative_to(HERE)),
                           "error": "max over t = 0, 5, ..., 3000 of |DD - DD_ref|"}
        cases = table_cases()
        run_all("table", list(cases), cases, TABLE_SETTINGS,
                lambda run, name: table_error(run, table_ref))
        save()
    if "neo_hookean" in groups:
        def against_baseline(run, name):
            base = result.get("baseline", {}).get(name)
            return error(run, base) if base else float("nan")
        run_all("neo_hookean", list(NEO_HOOKEAN), NEO_HOOKEAN, [], against_baseline)
    save()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
