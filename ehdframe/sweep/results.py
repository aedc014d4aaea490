"""A sweep's ``results.csv`` as typed columns: ``load_results(DIR)``, numpy only.

    from ehdframe.sweep import load_results
    res = load_results("sweeps/ca_scan")       # the sweep directory, or its results.csv
    res["field.ca"], res["dd_final"]           # numpy arrays, one entry per point
    df = res.to_pandas()                       # needs pandas (pip install 'ehdframe[dataframe]')

Column types are inferred from the text (the format is docs/sweeps.md, "results.csv"):
``true``/``false`` -> bool, integers -> int64, numbers -> float64, anything else -> str
(object array). An empty cell is a null: NaN in a float column (an integer column with a
null becomes float64), ``None`` in a bool or text column (then an object array).

:class:`Results` writes the file as a sweep's runs finish (and ``results.parquet`` when
pyarrow is importable), atomically.
"""

from __future__ import annotations

import csv
import importlib.util
import io
import json
import logging
import math
import re
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ehdframe.io.writer import SUMMARY_KEYS, atomic_write, plain

if TYPE_CHECKING:
    from ehdframe.sweep.spec import Sweep

log = logging.getLogger("ehdframe.sweep")

RESULTS_CSV, RESULTS_PARQUET = "results.csv", "results.parquet"
#: status of a point without a result yet (results.csv only)
PENDING = "pending"
#: results columns before the varied parameters / after them (then the other summary keys)
LEAD_COLUMNS = ("index", "run_dir")
STATUS_COLUMNS = ("status", "message")
_INT = re.compile(r"[+-]?\d+")
_BOOLS = {"true": True, "false": False}


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def typed_column(cells: list[str]) -> np.ndarray:
    """One column of CSV text as an array of the narrowest type (module docstring)."""
    present = [c for c in cells if c != ""]
    missing = len(present) < len(cells)
    if present and all(c in _BOOLS for c in present):
        values = [_BOOLS.get(c) for c in cells]
        return np.array(values, dtype=object if missing else bool)
    if present and all(_INT.fullmatch(c) for c in present) and not missing:
        return np.array([int(c) for c in cells], dtype=np.int64)
    if present and all(_is_float(c) for c in present):
        return np.array([float(c) if c else np.nan for c in cells], dtype=float)
    if not present:
        return np.full(len(cells), np.nan)
    return np.array([c if c else None for c in cells], dtype=object)


class SweepResults(Mapping):
    """Mapping column name -> numpy array (one entry per sweep point, in index order)."""

    def __init__(self, columns: dict[str, np.ndarray], path: Path):
        self._columns = columns
        self.path = path

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError(f"{name!r} is not a column of {self.path}; columns: "
                           f"{', '.join(self._columns)}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    @property
    def n_points(self) -> int:
        """Number of rows (sweep points)."""
        return len(next(iter(self._columns.values()))) if self._columns else 0

    def to_pandas(self) -> Any:
        """The table as a ``pandas.DataFrame`` (columns in file order); ImportError naming
        the optional extra when pandas is not installed."""
        try:
            import pandas as pd
        except ImportError as exc:
            raise ImportError("to_pandas() needs pandas: pip install 'ehdframe[dataframe]' "
                              "(or pip install pandas)") from exc
        return pd.DataFrame({name: values for name, values in self._columns.items()})

    as_dataframe = to_pandas

    def __repr__(self) -> str:
        return (f"SweepResults({str(self.path)!r}: {self.n_points} points, "
                f"columns {list(self._columns)})")


def load_results(path: str | Path) -> SweepResults:
    """Read a sweep's ``results.csv`` (``path``: the sweep directory or the file itself).

    Raises FileNotFoundError naming the path when there is no such file."""
    path = Path(path)
    file = path / RESULTS_CSV if path.is_dir() else path
    if not file.is_file():
        raise FileNotFoundError(f"{str(file)!r}: no such results file (a sweep directory "
                                f"written by `ehdframe sweep` holds {RESULTS_CSV})")
    with open(file, newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    if not rows:
        return SweepResults({}, file)
    header, body = rows[0], rows[1:]
    columns = {name: typed_column([row[i] if i < len(row) else "" for row in body])
               for i, name in enumerate(header)}
    return SweepResults(columns, file)


# -- writing -------------------------------------------------------------------------------------
class Results:
    """One row per point; ``write()`` rewrites results.csv (+ .parquet) atomically."""

    def __init__(self, sweep: Sweep):
        self.sweep = sweep
        self.summaries: dict[int, dict | None] = {p.index: None for p in sweep.points}

    def set(self, index: int, summary: dict) -> None:
        self.summaries[index] = plain(summary)

    def statuses(self) -> dict[int, str]:
        return {i: (s or {}).get("status") or PENDING for i, s in self.summaries.items()}

    def columns(self) -> list[str]:
        extra = sorted({k for s in self.summaries.values() if s for k in s}
                       - set(SUMMARY_KEYS) - set(STATUS_COLUMNS))
        metrics = [k for k in SUMMARY_KEYS if k not in STATUS_COLUMNS] + extra
        return [*LEAD_COLUMNS, *self.sweep.parameters, *STATUS_COLUMNS, *metrics]

    def rows(self) -> list[dict]:
        rows = []
        for point in self.sweep.points:
            summary = self.summaries[point.index] or {"status": PENDING}
            row = {"index": point.index, "run_dir": f"runs/{point.name}"}
            row |= {p: self.sweep.value(point, p) for p in self.sweep.parameters}
            row |= {k: summary.get(k) for k in (*STATUS_COLUMNS, *SUMMARY_KEYS)}
            row |= {k: v for k, v in summary.items() if k not in row}
            rows.append(row)
        return rows

    def write(self) -> None:
        self.sweep.outdir.mkdir(parents=True, exist_ok=True)
        columns, rows = self.columns(), self.rows()
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow(columns)
        for row in rows:
            writer.writerow([_cell(row.get(c)) for c in columns])
        data = buffer.getvalue().encode("utf-8")
        atomic_write(self.sweep.outdir / RESULTS_CSV, lambda f: f.write(data))
        self._write_parquet(columns, rows)

    def _write_parquet(self, columns: list[str], rows: list[dict]) -> None:
        if importlib.util.find_spec("pyarrow") is None:
            return
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq

            table = pa.table({c: _arrow_column(pa, [r.get(c) for r in rows]) for c in columns})
            atomic_write(self.sweep.outdir / RESULTS_PARQUET, lambda f: pq.write_table(table, f))
        except Exception as exc:  # noqa: BLE001 - the CSV is the primary output
            log.warning("%s not written: %s: %s", RESULTS_PARQUET, type(exc).__name__, exc)


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ""
    if isinstance(value, (dict, list, tuple)):
        return json.dumps(value, sort_keys=True, separators=(",", ":"))
    return str(value)


def _arrow_column(pa, values: list) -> Any:
    """A typed pyarrow array: bool, int64, float64 or string (mixed columns as text)."""
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, bool) for v in present):
        return pa.array(values, type=pa.bool_())
    if present and all(isinstance(v, int) and not isinstance(v, bool) for v in present):
        return pa.array(values, type=pa.int64())
    if present and all(isinstance(v, (int, float)) and not isinstance(v, bool)
                       for v in present):
        return pa.array([None if v is None else float(v) for v in values], type=pa.float64())
    return pa.array([None if v is None else (v if isinstance(v, str) else _cell(v))
                     for v in values], type=pa.string())
