"""Size and time of ``ehdframe export`` per format on a realistic run; writes
benchmarks/results/export_sizes.json (the numbers in docs/visualisation.md).

    python benchmarks/export_sizes.py [--run DIR]

Without --run it first runs the canonical paper case (configs/paper/canonical_skalak_sr0.1.yaml,
N = 32) to t = 300 with a snapshot every 2.5 (121 snapshots) into a temporary directory.
Each format is exported with the defaults (n_phi = 64); the XDMF time series is read back
with meshio's TimeSeriesReader and compared with the VTU files point for point.  XDMF is
measured with each heavy-data format available: Binary always, HDF5 when h5py is installed,
and inline XML text (for comparison only: what the export wrote before it used heavy data).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # this checkout's ehdframe, not an installed one
RESULT = ROOT / "benchmarks" / "results" / "export_sizes.json"
CONFIG = ROOT / "configs" / "paper" / "canonical_skalak_sr0.1.yaml"


def _version(package: str) -> str | None:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(package)
    except PackageNotFoundError:
        return None


def tree_bytes(path: Path) -> int:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file())


def make_run(run: Path) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import sys; from ehdframe.cli import main; "
                    "sys.exit(main(sys.argv[1:]))", "run", str(CONFIG), "-o", str(run),
                    "--set", "geometry.n=32", "--set", "dynamics.t_end=300", "--set", "output.every=2.5",
                    "--quiet"],
                   check=True, cwd=ROOT)
    return time.perf_counter() - start


def round_trip(xdmf: Path, vtu_dir: Path) -> bool:
    import meshio

    cwd = os.getcwd()
    os.chdir(xdmf.parent)  # meshio 5.3 opens Binary heavy data relative to the cwd
    try:
        with meshio.xdmf.TimeSeriesReader(xdmf.name) as reader:
            reader.read_points_cells()
            for k in range(reader.num_steps):
                _, point_data, _ = reader.read_data(k)
                ref = meshio.read(vtu_dir / f"surface_{k:04d}.vtu")
                if not (np.array_equal(point_data["position"], ref.points) and all(
                        np.array_equal(point_data[key], v) for key, v in ref.point_data.items())):
                    return False
        return True
    finally:
        os.chdir(cwd)


def main() -> None:
    from ehdframe.io import xdmf as xdmf_module
    from ehdframe.io.export import export_run
    from ehdframe.io.reader import read_snapshots

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", type=Path, help="existing run directory to export")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        run, run_s = (args.run, None) if args.run else (tmp / "run", make_run(tmp / "run"))
        snaps = read_snapshots(run)
        rows = []
        variants = [("vtu", None), ("vtk", None), ("xdmf", "Binary"), ("xdmf", "XML")]
        try:
            import h5py  # noqa: F401
            variants.insert(3, ("xdmf", "HDF"))
        except ImportError:
            pass
        original = xdmf_module.heavy_data_format
        for fmt, heavy in variants:
            out = tmp / f"{fmt}_{heavy}"
            if heavy:
                xdmf_module.heavy_data_format = lambda heavy=heavy: heavy
            start = time.perf_counter()
            paths = export_run(run, fmt=fmt, out_dir=out)
            seconds = time.perf_counter() - start
            xdmf_module.heavy_data_format = original
            row = {"format": fmt, "heavy_data": heavy, "bytes": tree_bytes(out),
                   "seconds": round(seconds, 2), "files": sum(1 for f in out.rglob("*")
                                                              if f.is_file())}
            if fmt == "xdmf":
                row["meshio_round_trip_exact"] = round_trip(paths[0], tmp / "vtu_None")
            rows.append(row)
            print(row, flush=True)
    result = {"run": "canonical_skalak_sr0.1, t_end 300, every 2.5" if not args.run
              else str(args.run), "snapshots": int(snaps["t"].size),
              "nodes": int(snaps["r"].shape[1]), "n_phi": 64, "run_seconds": run_s,
              "platform": platform.platform(), "python": platform.python_version(),
              "meshio": _version("meshio"), "h5py": _version("h5py"),
              "exports": rows}
    RESULT.parent.mkdir(parents=True, exist_ok=True)
    RESULT.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {RESULT}")


if __name__ == "__main__":
    main()
