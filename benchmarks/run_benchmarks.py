"""Section (a) of docs/performance.md: static-sphere electrostatics, measured; writes its table.

    python benchmarks/run_benchmarks.py

Error of the surface field of a dielectric sphere in a uniform field (closed form) against N,
for the spectral quadrature and the paper discretisation (spline meridian, 16-point Gauss per
element, log subtracted), with the assembly + solve time (benchmarks/results/
static_sphere_dielectric.json).  The canonical case's run time against error is measured by
benchmarks/time_vs_error.py (both methods over one window) and benchmarks/perf_canonical.py
(this code beside a baseline checkout), each writing its own generated block.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package
from ehdframe.blas import limit_blas_threads  # noqa: E402

limit_blas_threads()  # before numpy loads
import json  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results"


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
        quad.half("even"), quad.half("odd")  # built once per N, not per step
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


def main():
    sphere_rows = sphere_electrostatics()
    for row in sphere_rows:
        print(row, flush=True)
    rewrite_section_a(sphere_rows)


if __name__ == "__main__":
    main()
