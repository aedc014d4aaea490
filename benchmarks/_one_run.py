"""Run one config in this process and print a JSON line with the summary and peak memory.

Usage: python benchmarks/_one_run.py CONFIG OUTDIR [key.path=value ...]
"""

import json
import resource
import sys

from ehdframe.config import load_config, resolve
from ehdframe.simulation import run_simulation

config, outdir, *overrides = sys.argv[1:]
cfg = load_config(config, overrides)
components, resolved = resolve(cfg)
summary = run_simulation(cfg, components, resolved, outdir, quiet=True)
summary["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
print(json.dumps(summary, default=float))
