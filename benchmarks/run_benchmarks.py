"""Run time against error, side by side in one run; writes docs/performance.md.

    python benchmarks/run_benchmarks.py [--quick] [--reuse-reference] [--section-a]

(--section-a measures section (a) alone and rewrites only its table.)

(--reuse-reference reads the reference runs back from benchmarks/results/ when they were made
with the same settings: the `reference` preset takes ~20 min to t = 3000.)

(a) static-sphere electrostatics: error of the surface field of a dielectric sphere in a
    uniform field (closed form) against N, for the spectral quadrature and the paper
    discretisation (spline meridian, 16-point Gauss per element, log subtracted), with the
    assembly + solve time;
(b) the canonical paper case (Skalak, Ca = 0.25, sigma_r = 0.1, C_m = 50, kappa_b = 0.001,
    t_H = 1, capacitor model) to t = 3000: error max_t |DD(t) - DD_ref(t)| at the snapshot
    times against the `reference` preset, wall time and peak memory, for the `default` preset
    and variants (the `paper` preset is compared over one window by
    benchmarks/time_vs_error.py; nothing is extrapolated here).
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package
from ehdframe.blas import limit_blas_threads  # noqa: E402

limit_blas_threads()  # before numpy loads
import json  # noqa: E402
import subprocess  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results"
CANON = ROOT / "configs" / "paper" / "canonical_skalak_sr0.1.yaml"
#: sections (c) and (d) are measured side by side with the main branch by perf_rhs.py
POINTER = ("{what}, this code beside the main branch in one run, is in \"Cost of the physics, "
           "memory and run time\" below (`benchmarks/perf_rhs.py`, "
           "`benchmarks/results/perf_rhs.json`).")
HAND_WRITTEN = "## Reading these numbers (written by hand; sections (a)-(d) are generated)"


SECTION_A = OUT / "static_sphere_dielectric.json"
SECTION_A_HEAD = ("## (a) Static sphere in a uniform field (perfect dielectric, "
                  "eps_r = 0.2, 3, 10)")


def sphere_electrostatics():
    """Max nodal error of E_n,in of a dielectric sphere (closed form 3 cos(theta)/(eps_r + 2))
    for the spectral default (tanh-sinh) and the paper discretisation (spline meridian,
    PaperOperators), with the assembly + solve time per eps_r (per-N tables built first)."""
    from ehdframe.numerics.geometry import initial_shape
    from ehdframe.numerics.operators import BoundaryOperators
    from ehdframe.numerics.paper_operators import PaperOperators
    from ehdframe.numerics.paper_quadrature import PaperQuadrature
    from ehdframe.numerics.quadrature import TargetQuadrature
    from ehdframe.numerics.spectral import SpectralMeridian
    from ehdframe.numerics.spline import SplineMeridian

    def spectral(n):
        sp = SpectralMeridian(n)
        quad = TargetQuadrature(sp)
        quad.interp_even, quad.interp_odd  # built once per N, not per step
        geometry = initial_shape(sp)
        return sp, lambda: BoundaryOperators(geometry, quad)

    def paper(n):
        sp = SplineMeridian(n)
        PaperQuadrature.of(sp)  # built once per N, not per step
        geometry = initial_shape(sp)
        return sp, lambda: PaperOperators(geometry)

    rows = []
    for label, build, ns in (("spectral (tanh-sinh)", spectral, (8, 16, 32, 48, 64)),
                             ("paper discretisation (spline, 16-pt Gauss, log subtracted)",
                              paper, (16, 32, 60, 120))):
        for n in ns:
            sp, operators = build(n)
            t0 = time.perf_counter()
            ops = operators()
            errors = []
            for eps_r in (0.2, 3.0, 10.0):
                field = ops.transmission(eps_r).fields()
                exact = 3.0 / (eps_r + 2.0) * np.cos(sp.alpha)
                errors.append(np.abs(field.e_n_in - exact).max())
            wall = (time.perf_counter() - t0) / 3
            rows.append((label, n, float(max(errors)), wall))
    return rows


def section_a_lines(sphere_rows) -> list[str]:
    lines = [SECTION_A_HEAD, "", "| quadrature | N | max error of E_n,in | assembly + solve (s) |",
             "|---|---|---|---|"]
    return lines + [f"| {q} | {n} | {e:.2e} | {w:.4f} |" for q, n, e, w in sphere_rows]


def rewrite_section_a(sphere_rows) -> None:
    """Measure section (a) alone: its rows to SECTION_A and its table in docs/performance.md
    (the text from its heading to the next section), the other sections untouched."""
    SECTION_A.write_text(json.dumps({"rows": sphere_rows}, indent=1) + "\n")
    doc = ROOT / "docs" / "performance.md"
    text = doc.read_text(encoding="utf-8")
    start = text.index(SECTION_A_HEAD)
    end = text.index("\n## ", start + 1)
    doc.write_text(text[:start] + "\n".join(section_a_lines(sphere_rows)) + "\n"
                   + text[end:], encoding="utf-8")


def run_case(name, overrides, t_end=None, reuse=False):
    """Run one case in a fresh process; with ``reuse``, a stored result of the same case
    (same overrides) is read back instead (the report marks it)."""
    out = OUT / name
    args = [sys.executable, str(ROOT / "benchmarks" / "_one_run.py"), str(CANON), str(out),
            "geometry.n=32", *overrides]
    if t_end is not None:
        args.append(f"dynamics.t_end={t_end}")
    stored = out / "benchmark.json"
    if reuse and stored.exists():
        result = json.loads(stored.read_text())
        if result.get("args") == args[2:]:
            result["reused"] = True
            return result
    proc = subprocess.run(args, capture_output=True, text=True, check=True,
                          env={"EHDFRAME_NO_ENTRYPOINTS": "1", "PATH": "/usr/bin:/bin"})
    result = json.loads(proc.stdout.strip().splitlines()[-1]) | {"args": args[2:]}
    stored.write_text(json.dumps(result))
    return result


def dd_at_snapshots(run_dir):
    from ehdframe.io.writer import read_snapshots
    from ehdframe.numerics.geometry import Geometry
    from ehdframe.numerics.spectral import SpectralMeridian

    snaps = read_snapshots(run_dir)
    sp = SpectralMeridian(snaps["r"].shape[1] - 1)
    dd = [Geometry(sp, y, r).deformation for y, r in zip(snaps["y"], snaps["r"])]
    return snaps["t"], np.array(dd)


def canonical(quick: bool, reuse: bool = False):
    every = ["output.every=25.0"]
    cases = {
        # the canonical config states n = 32, rtol and atol, so the presets' values are given
        # explicitly (a key set in the config wins over its preset)
        "reference": ["numerics.preset=reference", "geometry.n=64", "dynamics.rtol=1e-9",
                      "dynamics.atol=1e-10"],
        "reference_n48_rtol1e-8": ["numerics.preset=reference", "geometry.n=48",
                                   "dynamics.rtol=1e-8", "dynamics.atol=1e-9"],
        "default": [],
        "default_atol1e-9": ["dynamics.atol=1e-9"],
        "default_n24": ["geometry.n=24"],
        "default_rtol1e-5": ["dynamics.rtol=1e-5", "dynamics.atol=1e-6"],
    }
    if quick:
        cases = {k: cases[k] for k in ("reference", "default")}
    results = {}
    for name, over in cases.items():
        results[name] = run_case(name, over + every, reuse=reuse and name == "reference")
        print(name, results[name]["wall_s"], flush=True)
    # the paper method is compared over one window at measured points by
    # benchmarks/time_vs_error.py (no extrapolated run time here)
    t_ref, dd_ref = dd_at_snapshots(OUT / "reference")
    rows = []
    for name, summary in results.items():
        t_s, dd_s = dd_at_snapshots(OUT / name)
        err = float(np.abs(dd_s - np.interp(t_s, t_ref, dd_ref)).max())
        rows.append((name, err, summary["wall_s"], summary,
                     "reused from an earlier run" if summary.get("reused") else ""))
    return rows, None


def write_report(sphere_rows, canon_rows, command):
    lines = ["# Performance: run time against error", "",
             f"Reproduce with `{command}` (results in `benchmarks/results/`). Numbers below "
             "were measured in one run on this 2-core machine; other processes may have "
             "shared it, so read ratios, not absolute times.", "",
             ] + section_a_lines(sphere_rows)
    lines += ["", "## (b) Canonical paper case to t = 3000", "",
              "Error: max over the snapshot times (every 25) of |DD - DD_reference|.", "",
              "| configuration | error | wall (s) | steps | RHS evals | peak RSS (MB) | note |",
              "|---|---|---|---|---|---|---|"]
    for name, err, wall, s, note in canon_rows:
        lines.append(f"| {name} | {err:.2e} | {wall:.1f} | {s['steps']} | "
                     f"{s.get('rhs_evaluations', '')} | {s['peak_rss_mb']:.0f} | {note} |")
    lines += ["", "The paper method is compared over one window at measured points in \"Run "
              "time against error over one window\" (benchmarks/time_vs_error.py)."]
    lines += ["", "## (c) What each optional piece costs (one right-hand side, N = 32)", "",
              POINTER.format(what="The cost of each optional piece (field, bending, viscosity "
                                  "ratio, frozen shape)")]
    lines += ["", "## (d) Where the time of a canonical right-hand side goes", "",
              POINTER.format(what="The profile of a right-hand side at viscosity ratio 1 and 2")]
    doc = ROOT / "docs" / "performance.md"
    previous = doc.read_text() if doc.exists() else ""
    marker = previous.find(HAND_WRITTEN)  # the hand-written reading is kept, to be revised
    tail = previous[marker:] if marker >= 0 else HAND_WRITTEN + "\n"
    doc.write_text("\n".join(lines) + "\n\n" + tail)


def main():
    quick = "--quick" in sys.argv
    OUT.mkdir(parents=True, exist_ok=True)
    sphere_rows = sphere_electrostatics()
    for row in sphere_rows:
        print(row, flush=True)
    if "--section-a" in sys.argv:
        rewrite_section_a(sphere_rows)
        return
    reuse = "--reuse-reference" in sys.argv
    canon_rows, _ = canonical(quick, reuse)
    write_report(sphere_rows, canon_rows, "python benchmarks/run_benchmarks.py" +
                 (" --quick" if quick else ""))
    print((ROOT / "docs" / "performance.md").read_text())


if __name__ == "__main__":
    main()
