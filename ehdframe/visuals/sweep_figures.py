"""Figures of a sweep against its swept key (``ehdframe plot SWEEP_DIR --kind dd|times|cycle``).

The seed paper's sweep figures: Fig. 2 (steady DD against Ca), Fig. 5 (transition and
extremum times against Ca) and Fig. 18 (largest and steady DD against Ca, breakup marked);
``cycle``: the cycle-averaged and the largest DD over the last period of an AC field
(``dd_cycle_mean``, ``dd_cycle_max``) against the swept key, typically the frequency.
The x axis is the varied parameter with the most values (or ``key``); each value of the other varied
parameters draws its own curves, except parameters that vary together with the x axis (one
value per x value, e.g. a ``list`` sweep that scales ``dynamics.t_end`` with the frequency).
The x axis is logarithmic for a key named ``...frequency`` (or as ``xscale`` says).  Runs that
ended ``breakup`` are marked with a cross, runs that ended ``failed`` (a guard such as the
volume guard: the shape was no longer resolved, which is not a breakup) with an open square, at
their largest |DD| (the oblate extremum DD_min when it is the larger; kind times: at the time of
it).  Kind dd draws the final DD of ``steady`` and ``completed`` runs only (Fig. 18's steady DD);
an extremum reached at t = 0 is the initial shape, not one of the dynamics, and is not drawn
(the DD_min of a capsule that only stretches, the DD_max of one that broke up while oblate).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

SWEEP_KINDS = ("dd", "times", "cycle")
#: columns drawn per kind: (column, legend label)
CURVES = {"dd": (("dd_max", "largest DD"), ("dd_min", "smallest DD"), ("dd_final", "final DD")),
          "times": (("t_dd_max", "time of the largest DD"),
                    ("t_dd_min", "time of the smallest DD")),
          "cycle": (("dd_cycle_mean", "cycle-averaged DD"),
                    ("dd_cycle_max", "largest DD over the last period"))}
ENDED = ("breakup", "failed")
#: marker and legend label of an ended run, by status
END_MARKERS = {"breakup": ("kx", "breakup"),
               "failed": ("ks", "failed (guard, e.g. volume: not a breakup)")}


def end_marks(results, rows, kind: str, key: str) -> list[tuple[str, float, float]]:
    """(status, x, y) of the ended runs among ``rows``: at the larger |DD| of dd_max / dd_min,
    or (kind times) at the time of it."""
    status = np.asarray(results["status"]).astype(str)
    x = np.asarray(results[key], dtype=float)
    hi, lo = (np.asarray(results[c], dtype=float) for c in ("dd_max", "dd_min"))
    t_hi, t_lo = (np.asarray(results[c], dtype=float) for c in ("t_dd_max", "t_dd_min"))
    marks = []
    for i in np.nonzero(rows & np.isin(status, ENDED))[0]:
        use_lo = abs(lo[i]) > abs(hi[i])
        y = (t_lo[i] if use_lo else t_hi[i]) if kind == "times" else (lo[i] if use_lo else hi[i])
        marks.append((str(status[i]), float(x[i]), float(y)))
    return marks


#: the time column of each extremum column
EXTREMUM_TIME = {"dd_max": "t_dd_max", "dd_min": "t_dd_min", "t_dd_max": "t_dd_max",
                 "t_dd_min": "t_dd_min"}


def curve_values(results, rows, column: str) -> np.ndarray:
    """The values of ``column`` drawn for ``rows``: NaN (not drawn) for an extremum reached at
    t = 0 and for the final DD of a run that ended (breakup, failed)."""
    y = np.asarray(results[column], dtype=float)[rows]
    if column == "dd_final":
        y = np.where(np.isin(np.asarray(results["status"]).astype(str)[rows], ENDED), np.nan, y)
    time = EXTREMUM_TIME.get(column)
    if time in results:
        y = np.where(np.asarray(results[time], dtype=float)[rows] > 0.0, y, np.nan)
    return y


def varied_keys(results) -> list[str]:
    """The swept parameters: the results columns between ``run_dir`` and ``status``."""
    names = list(results)
    return names[names.index("run_dir") + 1:names.index("status")]


def follows(results, key: str, other: str) -> bool:
    """True when ``other`` takes one value per value of ``key`` (it varies along with it)."""
    pairs = {}
    for x, y in zip(results[key].tolist(), results[other].tolist()):
        if pairs.setdefault(x, y) != y:
            return False
    return True


def plan_sweep_plot(results, kind: str, key: str | None = None, xscale: str | None = None):
    """``(key, xscale, others)``: the x axis, its scale and the keys that split curves;
    ValueError naming the option for a bad kind, key, scale or a missing column."""
    if kind not in SWEEP_KINDS:
        raise ValueError(f"--kind: {kind!r} is not one of {', '.join(SWEEP_KINDS)} for a sweep")
    keys = varied_keys(results)
    key = key or max(keys, key=lambda k: len(set(results[k].tolist())))
    if key not in keys:
        raise ValueError(f"--key: {key!r} is not a swept key; allowed: {', '.join(keys)}")
    missing = [c for c, _ in CURVES[kind] if c not in results]
    if missing:
        raise ValueError(f"--kind {kind}: the sweep's results have no {', '.join(missing)} "
                         "column" + (" (written by runs with an ac waveform at least one "
                                     "period long)" if kind == "cycle" else ""))
    if xscale not in (None, "linear", "log"):
        raise ValueError(f"--xscale: {xscale!r} is not one of linear, log")
    xscale = xscale or ("log" if key.rsplit(".", 1)[-1] == "frequency" else "linear")
    return key, xscale, [k for k in keys if k != key and not follows(results, key, k)]


def write_sweep_plot(sweep_dir: str | Path, kind: str, output: str | Path | None = None,
                     key: str | None = None, xscale: str | None = None) -> Path:
    """Draw ``kind`` of the sweep in ``sweep_dir`` against ``key``; returns the PNG path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ehdframe.sweep import load_results

    results = load_results(sweep_dir)
    key, xscale, others = plan_sweep_plot(results, kind, key, xscale)
    groups = sorted({tuple(results[k][i] for k in others) for i in range(results.n_points)},
                    key=str)
    status = np.asarray(results["status"]).astype(str)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for group in groups:
        rows = np.array([all(results[k][i] == v for k, v in zip(others, group))
                         for i in range(results.n_points)])
        x = np.asarray(results[key], dtype=float)[rows]
        order = np.argsort(x)
        tag = ", ".join(f"{k} = {v}" for k, v in zip(others, group))
        for column, label in CURVES[kind]:
            y = curve_values(results, rows, column)
            if np.all(np.isnan(y)):
                continue
            ax.plot(x[order], y[order], "o-", ms=3, label=f"{label}{' (' + tag + ')' if tag else ''}")
        for state, xm, ym in end_marks(results, rows, kind, key):
            ax.plot([xm], [ym], END_MARKERS[state][0], ms=8, mfc="none")
    for state in sorted(set(status) & set(ENDED)):
        ax.plot([], [], END_MARKERS[state][0], mfc="none", label=END_MARKERS[state][1])
    if kind == "cycle":
        ax.axhline(0.0, color="0.6", lw=0.8)
    if xscale == "log":
        ax.set_xscale("log")
    ax.set_xlabel(key)
    ax.set_ylabel("t / t_e" if kind == "times" else "DD = (L − B)/(L + B)")
    ax.legend(fontsize=7)
    path = Path(output) if output else Path(sweep_dir) / f"sweep_{kind}_vs_{key}.png"
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return path
