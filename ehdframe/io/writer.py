"""Run outputs (the contract is documented in ``docs/outputs.md``).

A run directory holds ``config.yaml`` (resolved config), ``timeseries.csv`` (one row per
accepted step or sample), ``snapshots.npz`` (nodal fields at snapshot times) and
``summary.json``.  Files other than the CSV are replaced atomically (tmp file + os.replace).
"""

from __future__ import annotations

import csv
import json
import math
import os
import time
import uuid
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

import numpy as np
import yaml

from ehdframe.io.safenpz import read_npz

STATUSES = ("completed", "steady", "breakup", "failed", "interrupted", "contact")
SUMMARY_KEYS = ("status", "message", "t_final", "steps", "wall_s", "dd_final", "dd_max",
                "t_dd_max", "dd_min", "t_dd_min", "volume_drift")
SNAPSHOT_FIELDS = ("r", "y", "phi_m", "e_n_in", "e_n_out", "e_t_in", "e_t_out", "tau_n",
                   "tau_t", "u_n", "u_t")
TIMESERIES_COLUMNS = ("t", "dd", "volume", "area")
#: default bound on the snapshots.npz / timeseries.csv a resumed run reads back
MAX_RESUME_BYTES = 8 << 30
#: snapshots.npz is rewritten once the time since its last write exceeds this multiple of that
#: write's duration: rewriting every snapshot costs O(T^2) over a run, this at most ~1/25 of
#: the run time, and a hard kill loses at most that interval (recomputed from the checkpoint,
#: which is written only when the file is complete)
WRITE_SPACING = 25.0


def plain(value: Any) -> Any:
    """JSON/YAML-safe copy: numpy -> Python, tuples -> lists, non-finite floats -> None."""
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [plain(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def atomic_write(path: Path, write: Callable[[IO[bytes]], None]) -> None:
    """Write through a temporary file in the same directory, then os.replace it onto path."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.{uuid.uuid4().hex[:8]}.tmp")
    try:
        with open(tmp, "xb") as f:
            write(f)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


class RunWriter:
    """Writes the output files of one run into ``outdir`` (created if needed)."""

    def __init__(self, outdir: str | Path, resume_at: float | None = None,
                 max_resume_bytes: int = MAX_RESUME_BYTES):
        self.outdir = Path(outdir)
        self.outdir.mkdir(parents=True, exist_ok=True)
        self._csv: IO[str] | None = None
        self._columns: tuple[str, ...] = ()
        self._snapshots: list[dict[str, np.ndarray]] = []
        self._written, self._last_write, self._write_cost = 0, -np.inf, 0.0
        if resume_at is not None:
            self._truncate(resume_at, max_resume_bytes)

    def _truncate(self, t: float, max_bytes: int) -> None:
        """Resume: keep the rows and snapshots up to time t (written before the checkpoint).
        Both files are read and checked before either is rewritten (ValueError if one is
        unreadable: then nothing has changed)."""
        snaps, series = self.outdir / "snapshots.npz", self.outdir / "timeseries.csv"
        arrays = text = None
        if snaps.exists():
            data = read_npz(snaps, max_bytes)
            times = data.get("t")
            if times is None or times.ndim != 1 or any(
                    a.ndim < 1 or a.shape[0] != times.shape[0] for a in data.values()):
                raise ValueError(f"{str(snaps)!r}: not a snapshots archive (no 't' or "
                                 "arrays of different lengths)")
            keep = times <= t
            arrays = {k: v[keep] for k, v in data.items()}
        if series.exists():
            if series.stat().st_size > max_bytes:
                raise ValueError(f"{str(series)!r} is too large to resume")
            lines = series.read_text(encoding="utf-8").splitlines()
            if not lines or not lines[0].startswith("t,"):
                raise ValueError(f"{str(series)!r}: no header line starting with 't,'")
            header = lines[0]
            rows = [r for r in lines[1:] if _row_time(r, len(header.split(","))) <= t]
            text = "\n".join([header, *rows]) + "\n"
        if arrays is not None:
            self._snapshots = [{k: arrays[k][i] for k in arrays}
                               for i in range(len(arrays["t"]))]
            self._written = len(self._snapshots)
            atomic_write(snaps, lambda f: np.savez(f, **arrays))
        if text is not None:
            atomic_write(series, lambda f: f.write(text.encode()))
            self._columns = tuple(header.split(","))
            self._csv = open(series, "a", newline="", encoding="utf-8")

    def write_config(self, resolved: dict) -> None:
        """``config.yaml``: the resolved configuration (loadable again by ``ehdframe run``;
        ``written_by``, set by the resolution, names the code)."""
        text = yaml.safe_dump(plain(resolved), sort_keys=False)
        atomic_write(self.outdir / "config.yaml", lambda f: f.write(text.encode()))

    def append_row(self, row: dict) -> None:
        """Append one line to ``timeseries.csv``; the first row's keys are the header."""
        if self._csv is None:
            self._columns = tuple(row)
            self._csv = open(self.outdir / "timeseries.csv", "w", newline="", encoding="utf-8")
            self._csv.write(",".join(self._columns) + "\n")
        if tuple(row) != self._columns and set(row) != set(self._columns):
            raise ValueError(f"timeseries row keys {sorted(row)} differ from the header "
                             f"{list(self._columns)}")
        csv.writer(self._csv, lineterminator="\n").writerow(
            [_cell(row[k]) for k in self._columns])
        self._csv.flush()

    def add_snapshot(self, fields: dict[str, Any]) -> None:
        """Add a snapshot (``t`` plus nodal (N+1,) arrays) and rewrite ``snapshots.npz``."""
        if "t" not in fields:
            raise ValueError("snapshot needs a time 't'")
        snap = {k: np.array(v, dtype=float) for k, v in fields.items()}
        if self._snapshots:
            first = self._snapshots[0]
            if set(snap) != set(first):
                raise ValueError(f"snapshot keys {sorted(snap)} differ from the first "
                                 f"snapshot's {sorted(first)}")
            bad = [k for k in snap if snap[k].shape != first[k].shape]
            if bad:
                raise ValueError(f"snapshot fields {bad} changed shape")
        self._snapshots.append(snap)
        # rewrites are spaced by WRITE_SPACING times their own duration; close() and flush()
        # always write, so a run that ends (or is interrupted) loses nothing
        if time.perf_counter() - self._last_write >= WRITE_SPACING * self._write_cost:
            self._write_snapshots()

    @property
    def up_to_date(self) -> bool:
        """True when snapshots.npz holds every snapshot added so far."""
        return self._written == len(self._snapshots)

    def _write_snapshots(self) -> None:
        if not self._snapshots or self._written == len(self._snapshots):
            return
        start = time.perf_counter()
        arrays = {k: np.stack([s[k] for s in self._snapshots]) for k in self._snapshots[0]}
        atomic_write(self.outdir / "snapshots.npz", lambda f: np.savez(f, **arrays))
        self._written = len(self._snapshots)
        self._last_write = time.perf_counter()
        self._write_cost = self._last_write - start

    def write_summary(self, summary: dict) -> None:
        """``summary.json``: contract keys (missing ones null), extra keys kept, NaN -> null."""
        status = summary.get("status")
        if status not in STATUSES:
            raise ValueError(f"summary status {status!r} is not one of {', '.join(STATUSES)}")
        data = {k: summary.get(k) for k in SUMMARY_KEYS} | dict(summary)
        text = json.dumps(plain(data), indent=2, allow_nan=False) + "\n"
        atomic_write(self.outdir / "summary.json", lambda f: f.write(text.encode()))

    def flush(self) -> None:
        """Write everything held back (snapshots) and flush the time series."""
        self._write_snapshots()
        if self._csv is not None:
            self._csv.flush()

    def close(self) -> None:
        self._write_snapshots()
        if self._csv is not None:
            self._csv.close()
            self._csv = None

    def __enter__(self) -> RunWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _row_time(row: str, columns: int) -> float:
    """Time of a timeseries line; +inf for a line cut short (e.g. by kill -9)."""
    cells = row.split(",")
    try:
        return float(cells[0]) if len(cells) == columns else np.inf
    except ValueError:
        return np.inf


def _cell(value: Any) -> Any:
    if isinstance(value, np.generic):
        value = value.item()
    return repr(value) if isinstance(value, float) else value


def read_timeseries(path: str | Path) -> dict[str, np.ndarray]:
    """Columns of a ``timeseries.csv`` (a run directory or the file) as float arrays."""
    path = Path(path)
    path = path / "timeseries.csv" if path.is_dir() else path
    data = np.genfromtxt(path, delimiter=",", names=True, dtype=float, ndmin=1)
    return {name: np.atleast_1d(data[name]) for name in data.dtype.names}


def read_snapshots(path: str | Path) -> dict[str, np.ndarray]:
    """Arrays of a ``snapshots.npz`` (a run directory or the file)."""
    path = Path(path)
    path = path / "snapshots.npz" if path.is_dir() else path
    with np.load(path, allow_pickle=False) as npz:
        return {k: npz[k] for k in npz.files}
