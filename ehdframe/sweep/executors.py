"""Running sweep points: the task :func:`run_point` (one config in the worker process:
validate -> resolve -> ``run_simulation``, its summary returned) and the executors that run the
tasks, sequentially in this process (:func:`run_local`) or on dask.distributed
(:func:`run_dask`: an embedded ``LocalCluster`` or an existing scheduler, the same code path).

A worker that dies (crash, ``os._exit``, OOM kill) gives its run the status ``failed``
("worker died ...", :func:`_failure`); the sweep goes on.
"""

from __future__ import annotations

import copy
import importlib.util
import os
import traceback
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from ehdframe.errors import ConfigError, NumericalFailure
from ehdframe.io.writer import RunWriter, plain

WORKER_DIED = "worker died"

#: TEST-ONLY hook (never set it in production): when this environment variable holds a run
#: index, the worker process that picks up that run exits abruptly with ``os._exit`` before
#: running it -- a worker killed mid-sweep, as in tests/unit/test_sweep.py.
TEST_CRASH_ENV = "EHDFRAME_TEST_SWEEP_CRASH_INDEX"


# -- the task --------------------------------------------------------------------------------------
def run_point(task: dict) -> dict:
    """Run one sweep point in this process and return its summary (JSON-safe).

    ``task``: ``{"index": int, "run_dir": str, "config": mapping, "resume": bool}``
    (``config`` validated by the client; validated and resolved again here, in the worker's
    own plugin registry).  ``resume``: continue from the run directory's checkpoint (a fresh
    run if it is unusable).  An exception gives a ``failed`` summary (written to
    summary.json, traceback to error.log).
    """
    from ehdframe.config import resolve, validate_config

    run_dir = Path(task["run_dir"])
    run_dir.mkdir(parents=True, exist_ok=True)
    # a crash must not leave an old verdict behind
    for stale in ("summary.json", "error.log", "resume.log"):
        (run_dir / stale).unlink(missing_ok=True)
    _test_only_crash_hook(task["index"])
    try:
        cfg = validate_config(copy.deepcopy(task["config"]))
        from ehdframe.simulation import run_simulation  # lazy: heavy numerics

        summary = None
        if task.get("resume"):
            components, resolved = resolve(cfg)
            try:
                summary = run_simulation(cfg, components, resolved, run_dir, quiet=True,
                                         resume=True)
            except Exception:  # noqa: BLE001 - unusable checkpoint (or a failed resume)
                (run_dir / "resume.log").write_text(
                    "the checkpoint could not be resumed; the run started over\n"
                    + traceback.format_exc(), encoding="utf-8")
                summary = None
        if summary is None:
            components, resolved = resolve(cfg)
            summary = run_simulation(cfg, components, resolved, run_dir, quiet=True)
    except Exception as exc:  # noqa: BLE001 - any error is this run's failure, not the sweep's
        status = exc.status if isinstance(exc, NumericalFailure) else "failed"
        kind = "config error" if isinstance(exc, ConfigError) else "error"
        summary = {"status": status, "message": f"{kind}: {type(exc).__name__}: {exc}"}
        try:
            (run_dir / "error.log").write_text(traceback.format_exc(), encoding="utf-8")
            RunWriter(run_dir).write_summary(summary)
        except Exception:  # noqa: BLE001 - reporting must not mask the original failure
            pass
    return plain(summary)


def _test_only_crash_hook(index: int) -> None:
    """TEST ONLY: kill this process when ``EHDFRAME_TEST_SWEEP_CRASH_INDEX`` == index."""
    value = os.environ.get(TEST_CRASH_ENV)
    if value is not None and value.strip() == str(index):
        os._exit(86)


# -- failed tasks ----------------------------------------------------------------------------------
def _as_exception(result: Any) -> BaseException:
    """The exception of a failed future as yielded by ``as_completed(with_results=True,
    raise_errors=False)``: the exception itself, or (type, exception, traceback)."""
    if isinstance(result, BaseException):
        return result
    if isinstance(result, tuple) and len(result) == 3 and isinstance(result[1], BaseException):
        return result[1]
    return TypeError(f"the task returned {type(result).__name__}, not a summary")


def _failure(exc: BaseException) -> dict:
    """The summary of a task that did not return one."""
    name = type(exc).__name__
    if name == "KilledWorker":
        worker = getattr(getattr(exc, "last_worker", None), "address", None)
        message = (f"{WORKER_DIED}: the worker process crashed or was killed while running "
                   f"this point" + (f" (last worker {worker})" if worker else ""))
    elif name == "CancelledError":
        message = "not run: the task was cancelled (scheduler or client lost)"
    else:
        message = f"error: {name}: {exc}"
    return {"status": "failed", "message": " ".join(message.split())}


# -- executors -------------------------------------------------------------------------------------
def dask_available() -> bool:
    return all(importlib.util.find_spec(m) is not None for m in ("dask", "distributed"))


def choose_executor(executor: str | None, scheduler: str | None) -> tuple[str, str | None]:
    """("local" | "dask", warning or None) for the requested executor and scheduler."""
    if executor not in (None, "local", "dask"):
        raise ConfigError(f"--executor {executor!r}: allowed: local, dask")
    if executor == "local" and scheduler:
        raise ConfigError("--scheduler needs --executor dask (it names a dask scheduler)")
    if executor == "local":
        return "local", None
    if dask_available():
        return "dask", None
    hint = "pip install 'ehdframe[sweep]' (or 'dask[distributed]')"
    if executor == "dask" or scheduler:
        raise ConfigError(f"--executor dask / --scheduler: dask.distributed is not installed; "
                          f"{hint}")
    return "local", (f"dask.distributed is not installed ({hint}); running the sweep "
                     "sequentially in this process")


def run_local(tasks: list[dict]) -> Iterator[tuple[int, dict]]:
    """Run the tasks one after the other in this process (a Ctrl-C stops the sweep)."""
    for task in tasks:
        summary = run_point(task)
        yield task["index"], summary
        if summary.get("status") == "interrupted":
            raise KeyboardInterrupt


def run_dask(tasks: list[dict], workers: int | None = None, scheduler: str | None = None,
             connect_timeout: float = 30.0) -> Iterator[tuple[int, dict]]:
    """Submit one :func:`run_point` per task (retries=0) and yield results as they finish.

    At most as many tasks are in flight as the cluster has worker threads (refilled as tasks
    finish): each worker holds only the run it is executing, so a dying worker takes no other
    run with it, and a task is only sent after the previous one's result was collected.
    Embedded cluster unless ``scheduler``: ``LocalCluster(n_workers, threads_per_worker=1,
    processes=True)`` with ``allowed-failures: 0`` (a task whose worker dies is failed at once,
    not re-run on the next worker, which it would kill too) and ``worker-saturation: 1.0``.
    On an existing cluster the scheduler's own settings apply (default: a task is retried on
    up to 3 dying workers).
    """
    import dask
    from distributed import Client, LocalCluster, as_completed

    if not tasks:
        return
    cluster = client = None
    futures: dict = {}
    try:
        if scheduler:
            try:
                client = Client(scheduler, timeout=connect_timeout)
            except (OSError, TimeoutError, ValueError) as exc:
                raise ConfigError(f"--scheduler {scheduler}: cannot connect: "
                                  f"{type(exc).__name__}: {exc}") from None
        else:
            n = max(1, min(workers or os.cpu_count() or 1, len(tasks)))
            with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                                  "distributed.scheduler.worker-saturation": 1.0}):
                cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                       dashboard_address=":0")  # any free port
            client = Client(cluster)
        token = uuid.uuid4().hex[:8]
        todo = iter(tasks)
        done = as_completed(with_results=True, raise_errors=False)

        def refill() -> None:
            window = max(1, sum(client.nthreads().values()))
            while len(futures) < window:
                task = next(todo, None)
                if task is None:
                    return
                future = client.submit(run_point, task, pure=False, retries=0,
                                       key=f"ehdframe-run-{task['index']}-{token}")
                futures[future] = task
                done.add(future)

        refill()
        for future, result in done:
            task = futures.pop(future)
            future.release()
            refill()
            if not isinstance(result, dict):
                result = _failure(_as_exception(result))
            yield task["index"], result
    finally:
        if client is not None:
            if futures:
                try:
                    client.cancel(list(futures))
                except Exception:  # noqa: BLE001 - shutting down anyway
                    pass
            client.close()
        if cluster is not None:
            cluster.close()
