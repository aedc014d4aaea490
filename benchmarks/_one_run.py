"""Run one config in this process and print a JSON line with the summary and peak memory.

Usage: python benchmarks/_one_run.py CONFIG OUTDIR [key.path=value ...]
"""

import json
import resource
import sys

from ehdframe.blas import limit_blas_threads

limit_blas_threads()  # before numpy loads (as the command line does)
from ehdframe.config import load_config, resolve  # noqa: E402
from ehdframe.simulation import run_simulation  # noqa: E402



def peak_rss_mb() -> float:
    """Peak resident memory of this process (VmHWM).  Not ru_maxrss: Linux keeps that across
    exec, so a child of the benchmark driver reported the driver's own peak (395 MB against
    250 MB measured by /usr/bin/time for the same run)."""
    try:
        with open("/proc/self/status") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


config, outdir, *overrides = sys.argv[1:]
cfg = load_config(config, overrides)
components, resolved = resolve(cfg)
summary = run_simulation(cfg, components, resolved, outdir, quiet=True)
summary["peak_rss_mb"] = peak_rss_mb()
print(json.dumps(summary, default=float))
