"""Run time against error of the paper method and the default method over one time window.

Usage: python benchmarks/time_vs_error.py [--t-end 3000] [--cases NAME ...] [--collect]
       [--render-only]

The canonical capsule (configs/paper/canonical_skalak_sr0.1.yaml) runs to t_end with
* the paper method: the ``paper`` preset (paper discretisation, explicit Euler) at N = 60 and
  its step, and at other N and dt;
* the default method: spectral meridian, BDF (and Radau, ``radau_*``), several N and
  tolerances;
* the reference: the ``reference`` preset (N = 64, BDF rtol 1e-9, atol 1e-10).
Each case runs in its own process (one at a time: ``--cases`` picks some) and writes
benchmarks/results/time_vs_error_runs/NAME.json: status, steps, wall and CPU time, and DD at
the sample times t = 0, every, 2 every, ..., t_end (the run's snapshot times, every =
``SAMPLE_EVERY``).  Error: max over those sample times of |DD - DD_reference|.  The collected
table is benchmarks/results/time_vs_error.json; the block between the ``time-vs-error``
markers of docs/performance.md is generated from it (``--render-only`` rewrites it from the
file; tests/unit/test_performance_tables.py checks it is current).
"""

from __future__ import annotations

import argparse
import json
import platform
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from ehdframe.blas import limit_blas_threads  # noqa: E402

limit_blas_threads()  # before numpy loads: threads only slow these small matrices down
import numpy as np  # noqa: E402

sys.path.insert(0, str(ROOT / "tools"))
from paper_rest_stability import render_stability, zigzag_amplitude  # noqa: E402

CONFIG = ROOT / "configs" / "paper" / "canonical_skalak_sr0.1.yaml"
OUT = ROOT / "benchmarks" / "results" / "time_vs_error.json"
RUNS = ROOT / "benchmarks" / "results" / "time_vs_error_runs"
EULER_DT = ROOT / "benchmarks" / "results" / "paper_euler_dt.json"  # tools/paper_euler_dt.py
STABILITY = ROOT / "benchmarks" / "results" / "paper_rest_stability.json"  # tools/paper_rest_...
DOC = ROOT / "docs" / "performance.md"
BEGIN, END = "<!-- time-vs-error:begin -->", "<!-- time-vs-error:end -->"
SAMPLE_EVERY = 5.0

PAPER = ["numerics.preset=paper"]
#: name -> (method, overrides)
CASES = {
    "reference": ("reference", ["numerics.preset=reference"]),
    "paper_preset": ("paper", PAPER),  # N = 60, dt = PAPER_EULER_DT
    "paper_n60_dt0.17": ("paper", PAPER + ["geometry.n=60", "dynamics.dt=0.17"]),
    "paper_n40_dt0.17": ("paper", PAPER + ["geometry.n=40", "dynamics.dt=0.17"]),
    "paper_n30_dt0.34": ("paper", PAPER + ["geometry.n=30", "dynamics.dt=0.34"]),
    "paper_n30_dt0.17": ("paper", PAPER + ["geometry.n=30", "dynamics.dt=0.17"]),
    "default_n12_rtol1e-3": ("default", ["geometry.n=12", "dynamics.rtol=1e-3",
                                         "dynamics.atol=1e-4"]),
    "default_n12_rtol3e-4": ("default", ["geometry.n=12", "dynamics.rtol=3e-4",
                                         "dynamics.atol=3e-5"]),
    "default_n12_rtol1e-4": ("default", ["geometry.n=12", "dynamics.rtol=1e-4",
                                         "dynamics.atol=1e-5"]),
    "default_n16_rtol1e-4": ("default", ["geometry.n=16", "dynamics.rtol=1e-4",
                                         "dynamics.atol=1e-5"]),
    "default_n16_rtol3e-5": ("default", ["geometry.n=16", "dynamics.rtol=3e-5",
                                         "dynamics.atol=3e-6"]),
    "default_n16_rtol1e-5": ("default", ["geometry.n=16", "dynamics.rtol=1e-5",
                                         "dynamics.atol=1e-6"]),
    "default_n16_rtol1e-6": ("default", ["geometry.n=16"]),  # N = 16's spatial error
    "default_n18_rtol3e-6": ("default", ["geometry.n=18", "dynamics.rtol=3e-6",
                                         "dynamics.atol=3e-7"]),
    "default_n18_rtol1e-6": ("default", ["geometry.n=18"]),  # the shipped canonical config
    "default_n20_rtol3e-6": ("default", ["geometry.n=20", "dynamics.rtol=3e-6",
                                         "dynamics.atol=3e-7"]),
    "default_n20_rtol1e-6": ("default", ["geometry.n=20"]),
    # half-decade tolerances between the cases around them, so that an equal-error comparison
    # finds a run of either code close to each point's error
    "default_n20_rtol3e-7": ("default", ["geometry.n=20", "dynamics.rtol=3e-7",
                                         "dynamics.atol=3e-8"]),
    "default_n24_rtol1e-5": ("default", ["geometry.n=24", "dynamics.rtol=1e-5"]),
    "default_n24_rtol1e-6": ("default", ["geometry.n=24"]),
    "default_n24_rtol3e-7": ("default", ["geometry.n=24", "dynamics.rtol=3e-7",
                                         "dynamics.atol=3e-8"]),
    "default_n24_rtol1e-7": ("default", ["geometry.n=24", "dynamics.rtol=1e-7",
                                         "dynamics.atol=1e-8"]),
    "default_n24_rtol1e-8": ("default", ["geometry.n=24", "dynamics.rtol=1e-8",
                                         "dynamics.atol=1e-10"]),  # N = 24's spatial error
    "default_n24_rtol3e-8": ("default", ["geometry.n=24", "dynamics.rtol=3e-8",
                                         "dynamics.atol=3e-9"]),
    "default_n24_rtol1e-9": ("default", ["geometry.n=24", "dynamics.rtol=1e-9",
                                         "dynamics.atol=1e-10"]),
    "default_n32_rtol1e-5": ("default", ["geometry.n=32", "dynamics.rtol=1e-5"]),  # Fig. 18's
    "default_n32_rtol1e-6": ("default", ["geometry.n=32"]),
    "default_n32_rtol1e-7": ("default", ["geometry.n=32", "dynamics.rtol=1e-7",
                                         "dynamics.atol=1e-8"]),
    "default_n32_rtol1e-8": ("default", ["geometry.n=32", "dynamics.rtol=1e-8",
                                         "dynamics.atol=1e-9"]),
    "default_n32_rtol3e-9": ("default", ["geometry.n=32", "dynamics.rtol=3e-9",
                                         "dynamics.atol=3e-10"]),
    "default_n32_rtol1e-9": ("default", ["geometry.n=32", "dynamics.rtol=1e-9",
                                         "dynamics.atol=1e-10"]),
    "default_n40_rtol1e-6": ("default", ["geometry.n=40"]),
    "default_n40_rtol1e-9": ("default", ["geometry.n=40", "dynamics.rtol=1e-9",
                                         "dynamics.atol=1e-10"]),
    "default_n48_rtol1e-8": ("default", ["geometry.n=48", "dynamics.rtol=1e-8",
                                         "dynamics.atol=1e-9"]),
    # the default preset with Radau (its Jacobian kept across steps until Newton fails)
    "radau_n12_rtol1e-3": ("default", ["geometry.n=12", "dynamics.method=Radau",
                                       "dynamics.rtol=1e-3", "dynamics.atol=1e-4"]),
    "radau_n18_rtol1e-4": ("default", ["geometry.n=18", "dynamics.method=Radau",
                                       "dynamics.rtol=1e-4", "dynamics.atol=1e-5"]),
    "radau_n18_rtol3e-5": ("default", ["geometry.n=18", "dynamics.method=Radau",
                                       "dynamics.rtol=3e-5", "dynamics.atol=3e-6"]),
    "radau_n24_rtol1e-6": ("default", ["geometry.n=24", "dynamics.method=Radau"]),
    "radau_n32_rtol1e-6": ("default", ["geometry.n=32", "dynamics.method=Radau"]),
}


def run_case(name: str, t_end: float) -> dict:
    """Run one case in this process; its row with DD at the sample times."""
    from ehdframe.config import load_config, resolve
    from ehdframe.io.writer import read_timeseries
    from ehdframe.simulation import run_simulation

    method, overrides = CASES[name]
    cfg = load_config(CONFIG, overrides + [f"dynamics.t_end={t_end}",
                                           f"output.every={SAMPLE_EVERY}"])
    outdir = Path(tempfile.mkdtemp(prefix="time-vs-error-")) / "run"
    wall, cpu = time.perf_counter(), time.process_time()
    summary = run_simulation(cfg, *resolve(cfg), outdir, quiet=True)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    ts = read_timeseries(outdir)
    t, dd = np.asarray(ts["t"]), np.asarray(ts["dd"])
    grid = sample_times(min(t_end, float(summary["t_final"])))
    with np.load(outdir / "snapshots.npz") as snaps:
        zigzag = (zigzag_amplitude(snaps["stretch_s"]).tolist() if "stretch_s" in snaps
                  else None)
        snap_t = snaps["t"].tolist()
    shutil.rmtree(outdir.parent, ignore_errors=True)
    return {"name": name, "method": method, "overrides": overrides, "n": cfg.geometry.n,
            "dt": getattr(cfg.dynamics, "dt", None) if method == "paper" else None,
            "rtol": cfg.dynamics.rtol if method != "paper" else None,
            "status": summary["status"], "message": summary.get("message"),
            "t_final": summary["t_final"], "steps": summary.get("steps"),
            "wall_s": round(wall, 2), "cpu_s": round(cpu, 2),
            "peak_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024),
            "sample_t": grid.tolist(), "sample_dd": np.interp(grid, t, dd).tolist(),
            "snapshot_t": snap_t, "zigzag": zigzag}


def sample_times(t_end: float) -> np.ndarray:
    return np.arange(0.0, t_end + 1e-9, SAMPLE_EVERY)


def collect(t_end: float) -> dict:
    """The table from the per-case files: each case's error against the reference."""
    rows = [json.loads((RUNS / f"{name}.json").read_text()) for name in CASES]
    ref = next(row for row in rows if row["name"] == "reference")
    dd_ref = np.asarray(ref["sample_dd"])
    out = []
    for row in rows:
        dd = np.asarray(row["sample_dd"])
        row = {k: v for k, v in row.items()
               if not k.startswith(("sample_", "snapshot_")) and k != "zigzag"}
        row["error"] = float(np.abs(dd - dd_ref[:dd.size]).max())
        row["t_sampled"] = float((dd.size - 1) * SAMPLE_EVERY)
        out.append(row)
    return {"t_end": t_end, "sample_every": SAMPLE_EVERY,
            "config": str(CONFIG.relative_to(ROOT)),
            "machine": f"{platform.machine()}, 2 cores shared with other jobs; cases run one "
                       "or two at a time, each in its own process, BLAS single-threaded",
            "runs": out}


def speedups(result: dict) -> list[str]:
    """For each paper run: the cheapest default run at least as accurate, CPU time ratio."""
    runs = [r for r in result["runs"] if r["t_sampled"] >= result["t_end"]]
    default = [r for r in runs if r["method"] == "default"]
    lines = []
    for row in sorted((r for r in runs if r["method"] == "paper"), key=lambda r: r["error"]):
        better = [r for r in default if r["error"] <= row["error"]]
        if better:
            best = min(better, key=lambda r: r["cpu_s"])
            lines.append(f"- {row['name']} (error {row['error']:.2e}, CPU {row['cpu_s']:.0f} s): "
                         f"{best['name']} has error {best['error']:.2e} in CPU "
                         f"{best['cpu_s']:.1f} s, {row['cpu_s'] / best['cpu_s']:.0f}x less.")
    return lines


def render_euler_dt(steps: dict) -> list[str]:
    lines = [f"Explicit-Euler step of the paper method (N = {steps['n']}, "
             f"{steps['config']}, to t = {steps['runs'][0]['t_end']:g}; "
             "tools/paper_euler_dt.py, benchmarks/results/paper_euler_dt.json):", "",
             "| dt | status | t reached | volume drift |", "|---|---|---|---|"]
    for row in sorted(steps["runs"], key=lambda r: r["dt"]):
        lines.append(f"| {row['dt']:g} | {row['status']} | {row['t_final']:.4g} | "
                     f"{row['volume_drift']:.2e} |")
    from ehdframe.config.presets import PAPER_EULER_DT

    return lines + ["", f"Largest stable step listed: {steps['largest_stable_dt']}; the "
                    f"`paper` preset takes `PAPER_EULER_DT` = {PAPER_EULER_DT:g} "
                    "(ehdframe/config/presets.py), rounded down to 0.01.", ""]


def render_table(result: dict, steps: dict | None = None, stab: dict | None = None) -> str:
    lines = [BEGIN, "<!-- Generated by `python benchmarks/time_vs_error.py` from "
             "benchmarks/results/time_vs_error.json, paper_euler_dt.json and "
             "paper_rest_stability.json; do not edit. -->",
             ""] + (render_stability(stab) if stab else []) + (
                 render_euler_dt(steps) if steps else []) + [
             f"Canonical capsule, window t = 0 to {result['t_end']:g}; error = max over the "
             f"sample times t = 0, {result['sample_every']:g}, ... of |DD - DD_reference| "
             "(reference preset, N = 64).  CPU = process time of the run's own process.", "",
             "| method | run | N | dt or rtol | status (t reached) | steps | wall (s) | CPU (s) "
             "| CPU per step (ms) | error |", "|---|---|---|---|---|---|---|---|---|---|"]
    for row in sorted(result["runs"], key=lambda r: (r["method"], r["error"])):
        knob = f"dt {row['dt']:g}" if row["method"] == "paper" else f"rtol {row['rtol']:g}"
        if "dynamics.method=Radau" in row["overrides"]:
            knob = "Radau, " + knob
        lines.append(f"| {row['method']} | {row['name']} | {row['n']} | {knob} | "
                     f"{row['status']} ({row['t_final']:g}) | {row['steps']} | "
                     f"{row['wall_s']:.1f} | {row['cpu_s']:.1f} | "
                     f"{1e3 * row['cpu_s'] / row['steps']:.1f} | {row['error']:.2e} |")
    ratio = speedups(result)
    if ratio:
        lines += ["", "At equal or smaller error (read off the measured rows above, CPU time):",
                  ""] + ratio
    lines += ["", f"Machine: {result['machine']}.", END]
    return "\n".join(lines)


def load(path: Path) -> dict | None:
    return json.loads(path.read_text()) if path.exists() else None


def rendered_doc(text: str, result: dict) -> str:
    table = render_table(result, load(EULER_DT), load(STABILITY))
    if BEGIN not in text:
        return text.rstrip("\n") + "\n\n## Run time against error over one window\n\n" \
            + table + "\n"
    head, rest = text.split(BEGIN, 1)
    return head + table + rest.split(END, 1)[1]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--t-end", type=float, default=3000.0)
    parser.add_argument("--cases", nargs="+", choices=list(CASES),
                        help="run only these cases (each in a subprocess, one at a time)")
    parser.add_argument("--one", choices=list(CASES), help=argparse.SUPPRESS)
    parser.add_argument("--collect", action="store_true",
                        help="build the table from the per-case files without running")
    parser.add_argument("--render-only", action="store_true")
    args = parser.parse_args(argv)
    if args.one:
        RUNS.mkdir(parents=True, exist_ok=True)
        row = run_case(args.one, args.t_end)
        (RUNS / f"{args.one}.json").write_text(json.dumps(row) + "\n")
        print(f"{args.one}: {row['status']} t = {row['t_final']:g}, {row['steps']} steps, "
              f"wall {row['wall_s']} s, CPU {row['cpu_s']} s")
        return 0
    if not args.render_only:
        for name in [] if args.collect else args.cases or list(CASES):
            subprocess.run([sys.executable, __file__, "--one", name,
                            "--t-end", str(args.t_end)], check=True)
        if all((RUNS / f"{name}.json").exists() for name in CASES):
            OUT.write_text(json.dumps(collect(args.t_end), indent=1) + "\n")
        else:
            return 0
    result = json.loads(OUT.read_text())
    DOC.write_text(rendered_doc(DOC.read_text(encoding="utf-8"), result), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
