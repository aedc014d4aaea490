"""Executing a sweep: one task per run point, on dask.distributed or sequentially in-process.

The task and the executors are in :mod:`ehdframe.sweep.executors` (the task is the top-level
function ``run_point``: it runs one config in the worker process and returns the run's
summary); ``results.csv`` (and ``results.parquet`` when pyarrow is importable) is rewritten
atomically as runs finish (:class:`ehdframe.sweep.results.Results`).

Resume: a point whose run directory holds a ``summary.json`` with a final status (completed,
steady, breakup, failed) and a ``config.yaml`` equal to the point's resolved config is not run
again; an unfinished one (interrupted, or no summary) with a checkpoint continues from it.
A worker that dies (crash, ``os._exit``, OOM kill) gives its run the status ``failed``
("worker died ...") in the results, never stops the sweep, and writes no summary.json, so
the next sweep run tries that point again.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ehdframe.config.loading import read_config_file
from ehdframe.errors import ConfigError
from ehdframe.io.writer import plain
from ehdframe.sweep.executors import (TEST_CRASH_ENV, WORKER_DIED, choose_executor,
                                      dask_available, run_dask, run_local, run_point)
from ehdframe.sweep.results import (LEAD_COLUMNS, PENDING, RESULTS_CSV, RESULTS_PARQUET,
                                    STATUS_COLUMNS, Results)
from ehdframe.sweep.spec import RunPoint, Sweep

log = logging.getLogger("ehdframe.sweep")

#: this module's own names and, for the code that imports them from here, the task, the
#: executors and the results table of the modules they live in
__all__ = ["CHECKPOINT", "FINAL_STATUSES", "SweepOutcome", "previous_result", "resumable",
           "run_sweep", "TEST_CRASH_ENV", "WORKER_DIED", "choose_executor", "dask_available",
           "run_dask", "run_local", "run_point", "LEAD_COLUMNS", "PENDING", "RESULTS_CSV",
           "RESULTS_PARQUET", "STATUS_COLUMNS", "Results"]

#: a summary.json with one of these is not run again on resume
FINAL_STATUSES = ("completed", "steady", "breakup", "failed")
#: the run's checkpoint (ehdframe.io.checkpoint.FILENAME)
CHECKPOINT = "checkpoint.npz"


# -- resume ----------------------------------------------------------------------------------------
def _read_json(path: Path) -> Any:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def _comparable(config: Any) -> Any:
    if isinstance(config, dict) and isinstance(config.get("output"), dict):
        config = dict(config, output={k: v for k, v in config["output"].items() if k != "dir"})
    if isinstance(config, dict):  # provenance, not physics
        config = {k: v for k, v in config.items() if k != "written_by"}
    return config


def previous_result(point: RunPoint, retry_failed: bool = False) -> tuple[dict | None, str]:
    """(the summary of a finished earlier run of this point, or None; why it is (not) reused).

    Reused when summary.json has a final status and config.yaml equals the point's resolved
    config (``output.dir`` aside); ``retry_failed`` also reruns ``failed`` points.
    """
    summary = _read_json(point.run_dir / "summary.json")
    if not isinstance(summary, dict):
        return None, "no summary"
    status = summary.get("status")
    if status not in FINAL_STATUSES or (retry_failed and status == "failed"):
        return None, f"previous status {status}"
    try:
        config = read_config_file(point.run_dir / "config.yaml")  # bounded, safe YAML
    except ConfigError:
        return None, "no readable config.yaml"
    if _comparable(plain(config)) != _comparable(point.resolved):
        return None, "config changed"
    return summary, f"done ({status})"


def resumable(point: RunPoint) -> bool:
    """Whether an unfinished earlier run of this point can continue from its checkpoint: a
    checkpoint, no summary or an ``interrupted`` one (e.g. Ctrl-C, a dead worker), and the
    same config."""
    if not (point.run_dir / CHECKPOINT).is_file():
        return False
    summary = _read_json(point.run_dir / "summary.json")
    if isinstance(summary, dict) and summary.get("status") != "interrupted":
        return False
    try:
        config = read_config_file(point.run_dir / "config.yaml")  # bounded, safe YAML
    except ConfigError:
        return False
    return _comparable(plain(config)) == _comparable(point.resolved)


# -- the sweep -------------------------------------------------------------------------------------
@dataclass
class SweepOutcome:
    """What a sweep did: per-point status, which points ran / were reused."""

    sweep: Sweep
    executor: str
    statuses: dict[int, str]
    ran: list[int] = field(default_factory=list)
    skipped: list[int] = field(default_factory=list)
    wall_s: float = 0.0
    interrupted: bool = False

    @property
    def counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for status in self.statuses.values():
            out[status] = out.get(status, 0) + 1
        return out

    @property
    def ok(self) -> bool:
        return all(s in ("completed", "steady") for s in self.statuses.values())


def run_sweep(sweep: Sweep, executor: str | None = None, workers: int | None = None,
              scheduler: str | None = None, retry_failed: bool = False, quiet: bool = True,
              write_interval: float | None = None,
              progress: Callable[[str], None] | None = None,
              warn: Callable[[str], None] | None = None) -> SweepOutcome:
    """Run every point of ``sweep`` not already finished; write results.csv as runs end.

    ``executor``: "local", "dask" or None (dask if installed, else local with a warning).
    A KeyboardInterrupt writes the results so far (unfinished points ``pending``) and
    propagates.  ``write_interval``: least seconds between two results rewrites (default 0,
    or 5 s for sweeps of more than 1000 points); the final write always happens.
    ``progress`` and ``warn`` receive progress lines and warnings (default: the
    ``ehdframe.sweep`` logger).
    """
    say = progress or (lambda text: None if quiet else log.info("%s", text))
    kind, warning = choose_executor(executor, scheduler)
    if warning:
        (warn or log.warning)(warning)
    wall0 = time.perf_counter()
    results = Results(sweep)
    outcome = SweepOutcome(sweep, kind, {})
    tasks = []
    for point in sweep.points:
        summary, why = previous_result(point, retry_failed)
        if summary is not None:
            results.set(point.index, summary)
            outcome.skipped.append(point.index)
        else:
            tasks.append({"index": point.index, "run_dir": str(point.run_dir),
                          "config": point.config, "resume": resumable(point)})
    total = len(sweep.points)
    resumed = sum(t["resume"] for t in tasks)
    say(f"sweep: {total} runs, {len(outcome.skipped)} already done, {len(tasks)} to run"
        + (f" ({resumed} from their checkpoints)" if resumed else "") + " "
        f"({kind}" + (f" on {scheduler}" if scheduler else "") + f") -> {sweep.outdir}")
    interval = write_interval if write_interval is not None else (5.0 if total > 1000 else 0.0)
    results.write()
    last_write = time.perf_counter()
    points = {p.index: p for p in sweep.points}
    stream: Iterable = (run_local(tasks) if kind == "local"
                        else run_dask(tasks, workers=workers, scheduler=scheduler))
    try:
        for done, (index, summary) in enumerate(stream, 1):
            results.set(index, summary)
            outcome.ran.append(index)
            now = time.perf_counter()
            if now - last_write >= interval:
                results.write()
                last_write = now
            message = f" ({summary['message']})" if summary.get("status") == "failed" else ""
            say(f"[{done}/{len(tasks)}] runs/{points[index].name}: {summary.get('status')}"
                + message)
    except KeyboardInterrupt:
        outcome.interrupted = True
        raise
    finally:
        if hasattr(stream, "close"):
            stream.close()
        results.write()
        outcome.statuses = results.statuses()
        outcome.wall_s = time.perf_counter() - wall0
    return outcome
