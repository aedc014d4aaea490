"""Parameter sweeps: ``SWEEP.yaml`` (spec.py) executed on dask.distributed or locally
(runner.py; the task and the executors in executors.py); the command line is
``ehdframe sweep`` (ehdframe/commands/sweep.py) and the format is documented in
docs/sweeps.md; ``load_results(DIR)`` reads a sweep's results (results.py, which also
writes them)."""

from ehdframe.sweep.executors import run_point
from ehdframe.sweep.results import Results, SweepResults, load_results
from ehdframe.sweep.runner import FINAL_STATUSES, SweepOutcome, previous_result, run_sweep
from ehdframe.sweep.spec import RunPoint, Sweep, SweepSpec, build_sweep, expand, load_sweep

__all__ = ["FINAL_STATUSES", "Results", "RunPoint", "Sweep", "SweepOutcome", "SweepSpec",
           "build_sweep", "expand", "load_sweep", "previous_result", "run_point", "run_sweep",
           "SweepResults", "load_results"]
