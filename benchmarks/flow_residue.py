"""The flow figure's residue measure U T / L (ehdframe.visuals.flow.residue_measure) along the
canonical paper case run to t = 3000; writes benchmarks/results/flow_residue.json (the numbers
quoted in docs/visualisation.md).

    python benchmarks/flow_residue.py [--run DIR]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # this checkout's ehdframe, not an installed one
RESULT = ROOT / "benchmarks" / "results" / "flow_residue.json"
CONFIG = ROOT / "configs" / "paper" / "canonical_skalak_sr0.1.yaml"


def main() -> None:
    import numpy as np

    from ehdframe.io.reader import read_snapshots
    from ehdframe.visuals.flow import RESIDUE, residue_measure

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, help="existing canonical run directory")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        run = args.run or Path(tmp) / "run"
        if not args.run:
            subprocess.run([sys.executable, "-c", "import sys; from ehdframe.cli import main; "
                            "sys.exit(main(sys.argv[1:]))", "run", str(CONFIG), "-o", str(run),
                            "--set", "geometry.n=32", "--quiet"], check=True, cwd=ROOT)
        snaps = read_snapshots(run)
    rows = []
    for k in range(len(snaps["t"])):
        speed = float(np.max(np.hypot(snaps["u_n"][k], snaps["u_t"][k])))
        rows.append({"t": float(snaps["t"][k]), "max_speed": speed,
                     "residue_measure": residue_measure(snaps, k),
                     "residue": residue_measure(snaps, k) < RESIDUE})
    result = {"run": "canonical_skalak_sr0.1 (t_end 3000)", "threshold": RESIDUE,
              "snapshots": rows}
    RESULT.parent.mkdir(parents=True, exist_ok=True)
    RESULT.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    first = next((r for r in rows if r["residue"]), None)
    print(f"last: {rows[-1]}\nfirst flagged: {first}\nwrote {RESULT}")


if __name__ == "__main__":
    main()
