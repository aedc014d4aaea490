"""Run outputs: config.yaml, timeseries.csv, snapshots.npz, summary.json."""

from ehdframe.io.writer import (SNAPSHOT_FIELDS, STATUSES, SUMMARY_KEYS, TIMESERIES_COLUMNS,
                                RunWriter, read_snapshots, read_timeseries)

__all__ = ["SNAPSHOT_FIELDS", "STATUSES", "SUMMARY_KEYS", "TIMESERIES_COLUMNS", "RunWriter",
           "read_snapshots", "read_timeseries"]
