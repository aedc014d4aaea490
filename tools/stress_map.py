"""Stability stress map: each case must converge or end with a clean status (never a silent
NaN or a hang).  Usage: python tools/stress_map.py OUT_DIR [--quick]; writes
OUT_DIR/stress.json and prints a markdown table for docs/stability.md.

Cases: Ca swept to breakup for Skalak and neo-Hookean at sigma_r = 0.1 and 10; kappa_b from 0
to 0.1; t_H = 10; N up to 256; a long run.  Each run has a wall-clock budget (subprocess
timeout) so that a hang is detected and reported as such.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CANON = ROOT / "configs" / "paper" / "canonical_skalak_sr0.1.yaml"


def cases(quick: bool):
    out = []
    for law in ("skalak", "neo_hookean"):
        params = "membrane.params={C: 1.0}" if law == "skalak" else "membrane.params={}"
        for sr in (0.1, 10.0):
            cas = (0.25, 0.5, 1.0, 2.0) if sr == 0.1 else (1.0, 5.0, 30.0)
            for ca in (cas[::2] if quick else cas):
                out.append((f"{law}_sr{sr:g}_ca{ca:g}", [f"membrane.law={law}", params,
                            f"field.sigma_r={sr}", f"field.ca={ca}", "dynamics.t_end=600.0"]))
    for kb in (0.0, 0.01, 0.1):
        out.append((f"kappa{kb:g}", ["dynamics.t_end=600.0"] +
                    (["bending.model=none"] if kb == 0 else [f"bending.kappa_b={kb}"])))
    out.append(("t_h10", ["fluid.t_h=10.0", "dynamics.t_end=3000.0"]))
    for n in ((64,) if quick else (64, 128, 256)):
        out.append((f"n{n}", [f"geometry.n={n}", "dynamics.t_end=300.0"]))
    out.append(("long_t3e4", ["dynamics.t_end=30000.0", "output.every=500.0"]))
    return out


def run(name, overrides, out: Path, budget: float):
    t0 = time.perf_counter()
    cmd = [sys.executable, str(ROOT / "benchmarks" / "_one_run.py"), str(CANON),
           str(out / name), "output.every=50.0", "geometry.n=32", *overrides]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=budget,
                              env={"EHDFRAME_NO_ENTRYPOINTS": "1", "PATH": "/usr/bin:/bin"})
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "message": f"no result within {budget:.0f} s",
                "wall_s": time.perf_counter() - t0}
    if proc.returncode != 0:
        return {"status": "crash", "message": proc.stderr.strip().splitlines()[-1:],
                "wall_s": time.perf_counter() - t0}
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main(out, quick=False):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    results = {}
    for name, over in cases(quick):
        results[name] = run(name, over, out, budget=1800.0)
        r = results[name]
        print(f"{name}: {r['status']} {r.get('message', '')} wall={r['wall_s']:.0f}s", flush=True)
        (out / "stress.json").write_text(json.dumps(results, indent=1, default=float))
    print("\n| case | status | t_final | DD final | DD min | volume drift | wall (s) | "
          "peak RSS (MB) | message |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, r in results.items():
        def f(k, fmt="{:.3g}"):
            v = r.get(k)
            return fmt.format(v) if isinstance(v, (int, float)) and math.isfinite(v) else "-"
        print(f"| {name} | {r['status']} | {f('t_final')} | {f('dd_final')} | {f('dd_min')} | "
              f"{f('volume_drift', '{:.1e}')} | {f('wall_s', '{:.0f}')} | "
              f"{f('peak_rss_mb', '{:.0f}')} | {r.get('message', '')} |")


if __name__ == "__main__":
    main(sys.argv[1], quick="--quick" in sys.argv)
