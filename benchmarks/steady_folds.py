"""Critical Ca (fold) of a drop in extensional flow by ``steady_branch`` against the
reference branches (tests/data/drop_extensional_steady.npz); writes a JSON.

Usage: PYTHONPATH=. python benchmarks/steady_folds.py OUT.json [--n 12 16] [--lam 0.1 5 10]

The reference fold: the vertex of the parabola Ca(D) through the reference's last five
distinct points (inside the data for lambda = 10, an extrapolation past its last point for
0.1 and 5, whose branches stop just before the fold); ``ref_spread`` is the change of that
vertex with seven points instead of five.  The branch starts at 0.8 x the largest reference Ca.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from ehdframe.blas import limit_blas_threads

limit_blas_threads()  # before numpy loads (as the command line does)
import numpy as np  # noqa: E402

from ehdframe.config import resolve, validate_config  # noqa: E402
from ehdframe.simulation import Simulation  # noqa: E402
from ehdframe.steady_branch import steady_branch  # noqa: E402

REFDATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "drop_extensional_steady.npz"


def reference_fold(lam_key: str, points: int = 5) -> float:
    """Vertex of the parabola Ca(D) through the last ``points`` distinct reference points."""
    data = np.load(REFDATA)
    ca, d = data[f"ca_{lam_key}"], data[f"d_{lam_key}"]
    keep = np.concatenate([np.diff(ca) != 0, [True]])
    ca, d = ca[keep][-points:], d[keep][-points:]
    c2, c1, c0 = np.polyfit(d, ca, 2)
    return float(c0 - c1 * c1 / (4 * c2))


def drop_sim(lam: float, n: int, ca: float) -> Simulation:
    cfg = validate_config({"scene": "drop", "geometry": {"n": n},
                           "fluid": {"viscosity_ratio": lam}, "field": {"model": "none"},
                           "flow": {"imposed": "extensional", "ca": ca},
                           "numerics": {"filter": False}})
    return Simulation(cfg, resolve(cfg)[0])


def measure(lam_key: str, n: int) -> dict:
    ref = reference_fold(lam_key)
    start = 0.8 * float(np.load(REFDATA)[f"ca_{lam_key}"].max())
    wall = time.perf_counter()
    branch = steady_branch(drop_sim(float(lam_key), n, start), "flow.ca", start, 1.5 * start,
                           max_points=8)
    wall = time.perf_counter() - wall
    fold = branch.folds[0].p if branch.folds else None
    return {"lambda": float(lam_key), "n": n, "ref_fold": ref,
            "ref_spread": abs(reference_fold(lam_key, 7) - ref), "fold": fold,
            "fold_iteration_change": branch.folds[0].p_error if branch.folds else None,
            "relative_error": None if fold is None else fold / ref - 1, "wall_s": wall,
            "rhs_evaluations": branch.evaluations, "points": len(branch.parameter)}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--n", type=int, nargs="+", default=[12, 16])
    parser.add_argument("--lam", nargs="+", default=["0.1", "5", "10"])
    args = parser.parse_args()
    rows = []
    for lam_key in args.lam:
        for n in args.n:
            rows.append(measure(lam_key, n))
            print(json.dumps(rows[-1]), flush=True)
            Path(args.out).write_text(json.dumps({"folds": rows}, indent=2) + "\n")


if __name__ == "__main__":
    main()
