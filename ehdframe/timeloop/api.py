"""The Python API: ``ehdframe.run(config, output_dir=None, overrides=None)``.

>>> result = ehdframe.run({"scene": "drop", "field": {"model": "leaky_dielectric"}},
...                       overrides={"field.ca": 0.2, "dynamics.t_end": 2.0})
>>> result.summary["status"], result.timeseries["dd"][-1], result.snapshots["r"].shape

The time series and snapshots are collected in memory while the run proceeds (never read back
from files); with ``output_dir`` the run directory is written as by ``ehdframe run`` (a
directory holding another run is refused unless ``overwrite=True``).
"""

from __future__ import annotations

import copy
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from ehdframe.errors import ConfigError


@dataclass
class RunResult:
    """``summary``: the summary.json mapping; ``timeseries``: column -> (rows,) array;
    ``snapshots``: field -> (T, N + 1) array, ``t`` -> (T,); ``output_dir`` or None."""

    summary: dict
    timeseries: dict = field(default_factory=dict)
    snapshots: dict = field(default_factory=dict)
    output_dir: str | None = None

    @property
    def status(self) -> str:
        return self.summary.get("status")


def _config(config: Any, overrides: Any):
    from ehdframe.config.loading import (apply_overrides, read_config_file, set_nested,
                                         validate_config)

    if isinstance(config, (str, os.PathLike)):
        data = read_config_file(config)
    elif isinstance(config, Mapping):
        data = copy.deepcopy(dict(config))
    else:
        raise ConfigError(f"config: a path or a mapping, not {type(config).__name__}")
    if isinstance(overrides, Mapping):
        for key, value in overrides.items():
            if not isinstance(key, str) or not key:
                raise ConfigError(f"overrides: key {key!r} is not a dotted config path")
            set_nested(data, key.split("."), copy.deepcopy(value), f"overrides[{key!r}]: ")
    elif isinstance(overrides, Iterable) and not isinstance(overrides, (str, bytes)):
        apply_overrides(data, list(overrides))
    elif overrides is not None:
        raise ConfigError("overrides: a mapping or a list of 'key.path=value' strings")
    return validate_config(data)


def run(config: Any, output_dir: str | os.PathLike | None = None, overrides: Any = None,
        overwrite: bool = False, quiet: bool = True) -> RunResult:
    """Run ``config`` (a YAML path or a mapping) with ``overrides`` (a mapping of dotted keys
    to values, or a list of ``key.path=value`` strings as for ``--set``); ``output_dir``:
    also write a run directory there (None: nothing is written)."""
    from ehdframe.blas import warn_threads_once
    from ehdframe.config import resolve
    from ehdframe.runner import run_simulation
    from ehdframe.timeloop.observers import Recorder

    warn_threads_once()
    cfg = _config(config, overrides)
    if output_dir is not None:
        cfg = cfg.model_copy(update={"output": cfg.output.model_copy(
            update={"dir": os.fspath(output_dir)})})
    components, resolved = resolve(cfg)
    recorder = Recorder()
    summary = run_simulation(cfg, components, resolved, output_dir, quiet=quiet,
                             overwrite=overwrite, observers=[recorder])
    return RunResult(summary=summary, timeseries=recorder.timeseries(),
                     snapshots=recorder.snapshot_arrays(),
                     output_dir=None if output_dir is None else os.fspath(output_dir))
