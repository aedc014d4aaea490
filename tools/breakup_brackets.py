"""Brackets the breakup / singularity capillary number of the seed paper's Figs. 18 and 19
(Skalak and neo-Hookean capsules, sigma_r = 0.1 and 10) at several resolutions N, and names
each end state by what happened.

Usage:
  python tools/breakup_brackets.py run [--n 32 48 64] [--cases ...] [--workers 2] [--width 0.01]
  python tools/breakup_brackets.py show
  python tools/breakup_brackets.py collect [--cache DIR]   # result file from an unfinished run
  python tools/breakup_brackets.py headers [--check]

``headers`` rewrites the leading comment block of each case's config (configs/paper/fig19_*)
from the result file: the paper's value beside ehdframe's brackets at every N and the outcome
at the config's own Ca (``--check``: exit 1 when a header is stale; tests/unit/test_paper_table.py).

``run`` bisects, for every case and N, between a Ca whose run survives and one whose run ends
(breakup or failed) until the bracket is at most ``--width`` wide (+-width/2 about its middle),
starting from the bracket of the next coarser N (coarse to fine) or the case's first guess, and
widening it when an end does not behave.  Every run is stored in the result file as it
finishes (docs/breakup_brackets.json), so an interrupted ``run`` continues where it stopped.
Cases run in parallel (``--workers`` processes, niced); the runs of one bisection in sequence.

A run *survives* when
* sigma_r = 0.1: the oblate phase is over, DD has crossed zero upwards after its minimum (the
  run is stopped there; the later prolate approach is the sigma_r = 10 steady state, below its
  own limit at these Ca) -- or it ends steady;
* sigma_r = 10: it ends steady (dynamics.steady_criterion remaining, Fig. 18 tolerances) or
  reaches t_max without a guard and without a steady state: that outcome is named UNSETTLED
  (no breakup within the window, but no steady state either) and is stored, tabulated and
  written into the headers as such, with the DD history and the steady criterion's last
  estimates of the run (``settling`` in its record).
Every stored run is classified again from its status, message and guard when the result file
or a journal is loaded (``classify``), so records written under an older rule follow this one.
A run *ends* with status breakup or failed otherwise (a run that needs more than
MAX_STEPS[sigma_r] steps is crawling towards a singularity with a collapsing step and counts as
ended); its end state is named from the guard that fired
(configs' dynamics.guards thresholds, ehdframe.timeloop.guards) or the integrator's message,
and the last shape is checked for a self-intersecting meridian.  The volume guard (failed: the
shape is no longer resolved) is not a breakup: for such an end the run is repeated with the
volume guard relaxed to VOLUME_PROBE to see what happens next, and both are recorded.

Setup: configs/paper/fig19_breakup_*.yaml (BEM-CM without charge dilation, C_m = 50, G_m = 0,
eps_r = 1, t_H = 1, kappa_b = 0.001, BDF rtol 1e-6, atol 1e-7, default preset).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # small dense matrices: BLAS threads only spin (ehdframe.blas)
RESULTS = ROOT / "docs" / "breakup_brackets.json"
PAPER = ROOT / "configs" / "paper"

#: name -> (config file, paper's Ca, what the paper reports, first guess (survives, ends))
CASES = {
    "skalak_sr0.1": ("fig19_breakup_ca0.46_sr0.1_skalak.yaml", 0.46,
                     "breakup at the intermediate (oblate) extremum", (0.45, 0.50)),
    "neo_hookean_sr0.1": ("fig19_breakup_ca0.3_sr0.1_neohookean.yaml", 0.30,
                          "breakup at the intermediate (oblate) extremum", (0.25, 0.30)),
    "skalak_sr10": ("fig19_breakup_ca30_sr10_skalak.yaml", 30.0,
                    "numerical failure only at Ca ~ 30 (strain hardening)", (10.0, 30.0)),
    "neo_hookean_sr10": ("fig19_breakup_ca0.5_sr10_neohookean.yaml", 0.50,
                         "numerical singularity at Ca = 0.5, likely an artifact", (0.40, 0.50)),
}
#: step budget of a run per sigma_r: a run still crawling with tiny steps after MAX_STEPS (more
#: than twice the steps of any run of that sigma_r that survived or reached a guard: the oblate
#: phase at 0.1 ends within 700 steps; a sigma_r = 10 approach to a steady state near the
#: threshold takes up to about 3100) counts as a time-step collapse
MAX_STEPS = {0.1: 1500, 10.0: 6500}
#: relaxed volume guard of the repeat of a volume-guard end
VOLUME_PROBE = 0.5
T_MAX = {0.1: 1500.0, 10.0: 1500.0}
#: the outcome of a run that reached t_max with neither a guard nor a steady state (survives)
UNSETTLED = "unsettled: no guard, no steady state by t_max"
#: interval of the DD history kept in the record of an unsettled run
TRACE_DT = 25.0
#: what each guard means (ehdframe.timeloop.guards)
GUARD_NAMES = {
    "axis": "self-intersection (meridian crossed the axis)",
    "metric": "node collapse (min |x'| / mean < {thr:g})",
    "neck": "pinch (neck radius < {thr:g})",
    "speed": "runaway velocity (max speed t_H > {thr:g})",
    "stall": "time-step collapse (stall guard: 500 steps advanced < {thr:g} t_H)",
    "volume": "volume guard (|V/V0 - 1| > {thr:g}): shape no longer resolved, not a breakup",
    "finite": "non-finite state",
}


def base_config(case: str, n: int, ca: float, volume_drift: float | None = None) -> dict:
    import yaml

    cfg = yaml.safe_load((PAPER / CASES[case][0]).read_text(encoding="utf-8"))
    cfg.pop("output", None)
    cfg["geometry"]["n"] = n
    cfg["field"]["ca"] = float(ca)
    sr = cfg["field"]["sigma_r"]
    cfg["dynamics"].update(t_end="steady", t_max=T_MAX[sr], steady_shape_tol=1e-4,
                           steady_electric_tol=1e-2, max_steps=MAX_STEPS[sr])
    if volume_drift is not None:
        cfg["dynamics"]["guards"] = {"volume_drift": volume_drift}
    cfg["output"] = {"every": 1.0}
    return cfg


def self_intersects(r, y) -> bool:
    """Whether the closed curve of the meridian and its mirror image (-r) crosses itself."""
    import numpy as np

    xs = np.concatenate([r, -r[::-1][1:]])
    ys = np.concatenate([y, y[::-1][1:]])
    p = np.stack([xs, ys], 1)
    seg = [(p[i], p[i + 1]) for i in range(len(p) - 1)]
    m = len(seg)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    for i in range(m):
        for j in range(i + 2, m):
            if i == 0 and j == m - 1:
                continue
            a, b = seg[i]
            c, d = seg[j]
            if (cross(a, b, c) * cross(a, b, d) < 0) and (cross(c, d, a) * cross(c, d, b) < 0):
                return True
    return False


def end_state(summary: dict, last_shape) -> str:
    guard = summary.get("guard")
    if guard:
        text = GUARD_NAMES.get(guard, guard).format(thr=summary.get("guard_threshold") or 0)
    elif "step size" in (summary.get("message") or ""):
        text = "time-step collapse (integrator step below the float spacing)"
    elif "max_steps" in (summary.get("message") or ""):
        steps = summary.get("steps") or MAX_STEPS[0.1]
        text = (f"time-step collapse (crawl: {steps} steps, over twice those of any run "
                "that survived or reached a guard)")
    else:
        text = summary.get("message") or summary["status"]
    if last_shape is not None and self_intersects(*last_shape):
        text += "; the last shape's meridian intersects itself"
    return text


def classify(record: dict) -> tuple[bool, str]:
    """(survived, outcome) of a run from its status, message and guard: ``steady``,
    ``completed``, ``oblate phase over`` (sigma_r = 0.1, stopped once DD is back through zero),
    UNSETTLED (t_max reached with no guard and no steady state: no breakup within the window)
    -- all survive -- or ``ends`` (breakup or any other failure)."""
    status, message = record["status"], record.get("message") or ""
    if status in ("steady", "completed"):
        return True, status
    if status == "interrupted" and record.get("t_transition") is not None:
        return True, "oblate phase over"
    if (status == "failed" and not record.get("guard")
            and message.startswith("no steady state before t_max")):
        return True, f"{UNSETTLED} = {record['t_final']:.4g}"
    return False, "ends"


def apply_classification(record: dict) -> dict:
    """The record with ``survived`` and ``outcome`` set by :func:`classify` (an end state is
    kept only for a run that ends)."""
    record["survived"], record["outcome"] = classify(record)
    if record["survived"]:
        record.pop("end_state", None)
    return record


def settling_diagnosis(runner) -> dict | None:
    """The steady criterion's view at the end of a run: sampling interval, the last sample
    changes per block, their ratios and the three terms of the remaining-change estimate
    (ehdframe.timeloop.settling)."""
    import numpy as np

    settling = getattr(runner, "settling", None)
    if settling is None or len(settling.detector.samples) < 4:
        return None
    det, rate = settling.detector, runner.rate
    out = {"dt": det.dt, "t_samples": det.times[-4:]}
    for name, (sl, tol) in det.blocks.items():
        y = [s[sl] for s in det.samples[-4:]]
        d = [float(np.abs(b - a).max(initial=0.0)) for a, b in zip(y[:-1], y[1:])]
        q = [d[1] / d[0] if d[0] else math.inf, d[2] / d[1] if d[1] else math.inf]
        peak_rate = float(np.abs(rate[sl]).max(initial=0.0))
        out[name] = {"tol": tol, "changes": d, "ratios": q, "peak_rate": peak_rate,
                     "remaining": det.report.get(name)}
    return out


def one_run(case: str, n: int, ca: float, volume_drift: float | None = None) -> dict:
    """Run one point; its record (survived or ended, what happened, timings)."""
    import numpy as np

    from ehdframe.config import resolve, validate_config
    from ehdframe.runner import Runner
    from ehdframe.simulation import Simulation
    from ehdframe.timeloop.observers import Observer

    cfg = validate_config(base_config(case, n, ca, volume_drift))
    sr = cfg.field.sigma_r

    class Decide(Observer):
        """Keeps the last shape; at sigma_r = 0.1 stops the run once DD has crossed zero
        upwards after its minimum (the oblate phase is over)."""

        def __init__(self):
            self.dd_min, self.t_min, self.t_cross, self.shape = math.inf, 0.0, None, None
            self.trace, self.next_trace = [], 0.0

        def step(self, loop):
            geometry, _ = loop.sim.unpack(loop.solver.y)
            self.shape = (np.array(geometry.r), np.array(geometry.y))
            dd = geometry.deformation
            if loop.t >= self.next_trace:
                self.trace.append([round(float(loop.t), 3), float(dd)])
                self.next_trace = loop.t + TRACE_DT
            if dd < self.dd_min:
                self.dd_min, self.t_min = dd, loop.t
            if sr < 1 and self.dd_min < 0 and dd >= 0 and self.t_cross is None:
                self.t_cross = loop.t
                loop.stop_requested = True

    decide = Decide()
    components, resolved = resolve(cfg)
    wall, cpu = time.perf_counter(), time.process_time()
    runner = Runner(lambda: Simulation(cfg, components), cfg, resolved, None, quiet=True,
                    observers=[decide])
    summary = runner.run()
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    if summary["status"] == "interrupted" and decide.t_cross is None:
        raise KeyboardInterrupt(f"{case} N={n} Ca={ca:g}: interrupted, not recorded")
    record = {"case": case, "n": n, "ca": float(ca), "status": summary["status"],
              "message": summary["message"],
              "t_final": summary["t_final"], "dd_max": summary["dd_max"],
              "t_dd_max": summary["t_dd_max"], "dd_min": summary["dd_min"],
              "t_dd_min": summary["t_dd_min"], "dd_final": summary["dd_final"],
              "volume_drift": summary["volume_drift"], "guard": summary.get("guard"),
              "guard_threshold": summary.get("guard_threshold"), "steps": summary["steps"],
              "wall_s": round(wall, 1), "cpu_s": round(cpu, 1)}
    if volume_drift is not None:
        record["volume_guard"] = volume_drift
    if decide.t_cross is not None:
        record["t_transition"] = decide.t_cross
    apply_classification(record)
    if not record["survived"]:
        record["end_state"] = end_state(summary, decide.shape)
    elif record["outcome"].startswith(UNSETTLED):
        record["dd_trace"] = decide.trace + [[round(float(summary["t_final"]), 3),
                                              summary["dd_final"]]]
        record["settling"] = settling_diagnosis(runner)
    return record


# -- bookkeeping -------------------------------------------------------------------------------
def load(cache: Path | None = None) -> dict:
    """The result file's runs, plus those journalled in ``cache`` by an unfinished ``run``."""
    data = json.loads(RESULTS.read_text()) if RESULTS.exists() else {"runs": [], "brackets": []}
    for rec in data["runs"]:
        apply_classification(rec)
    if cache is not None and cache.is_dir():
        seen = {(r["case"], r["n"], r.get("volume_guard"), r["ca"]) for r in data["runs"]}
        for journal in sorted(cache.glob("*.jsonl")):
            for line in journal.read_text().splitlines():
                rec = json.loads(line)
                key = (rec["case"], rec["n"], rec.get("volume_guard"), rec["ca"])
                if key not in seen:
                    seen.add(key)
                    data["runs"].append(apply_classification(rec))
    return data


def save(data: dict) -> None:
    data["runs"].sort(key=lambda r: (r["case"], r["n"], r.get("volume_guard") or 0, r["ca"]))
    tmp = RESULTS.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=1, default=float) + "\n")
    os.replace(tmp, RESULTS)


def bisect_case(case: str, ns: list[int], width: float, known: list[dict],
                cache: Path) -> list[dict]:
    """Coarse to fine over ns; returns the new run records (known ones are reused).  Each new
    record is also appended to cache/<case>.jsonl at once (an interrupted run keeps it)."""
    if os.nice(0) < 10:
        os.nice(10 - os.nice(0))
    runs = list(known)
    new: list[dict] = []
    cache.mkdir(parents=True, exist_ok=True)
    journal = cache / f"{case}.jsonl"

    def get(n, ca, volume_drift=None):
        for r in runs:
            if (r["case"], r["n"], r.get("volume_guard")) == (case, n, volume_drift) and \
                    abs(r["ca"] - ca) < 1e-12:
                return r
        rec = one_run(case, n, ca, volume_drift)
        what = f"survives ({rec['outcome']})" if rec["survived"] else rec["end_state"]
        print(f"{case} N={n} Ca={ca:g}: {what}"
              f" ({rec['status']}, t={rec['t_final']:.4g}, {rec['cpu_s']} s CPU)", flush=True)
        runs.append(rec)
        new.append(rec)
        with open(journal, "a") as fh:
            fh.write(json.dumps(rec, default=float) + "\n")
        return rec

    lo, hi = CASES[case][3]
    for n in ns:
        while not get(n, lo)["survived"]:  # widen downwards (Ca stays positive)
            step = 2 * (hi - lo)
            lo, hi = (round(lo - step, 6) if lo - step > 0 else round(lo / 2, 6)), lo
        while get(n, hi)["survived"]:  # widen upwards
            lo, hi = hi, round(hi + 2 * (hi - lo), 6)
        lo, hi = tightened(runs, case, n, lo, hi)
        while hi - lo > width * (1 + 1e-9):
            mid = round(0.5 * (lo + hi), 6)
            if get(n, mid)["survived"]:
                lo = mid
            else:
                hi = mid
        upper = get(n, hi)
        if upper.get("guard") == "volume":
            get(n, hi, VOLUME_PROBE)
        # the next N starts from a bracket around this one, wide enough to be tested
        lo, hi = round(lo - width, 6), round(hi + width, 6)
    return new


def tightened(runs: list[dict], case: str, n: int, lo: float, hi: float) -> tuple[float, float]:
    """The bracket (lo, hi] narrowed by the runs already stored at this N: the largest
    surviving Ca inside it, then the smallest ending Ca above that."""
    rs = [r for r in runs if (r["case"], r["n"], r.get("volume_guard")) == (case, n, None)]
    lo = max([r["ca"] for r in rs if classify(r)[0] and lo <= r["ca"] < hi], default=lo)
    hi = min([r["ca"] for r in rs if not classify(r)[0] and lo < r["ca"] <= hi], default=hi)
    return lo, hi


def brackets(data: dict) -> list[dict]:
    """The final bracket per case and N from the stored runs."""
    out = []
    for case in CASES:
        for n in sorted({r["n"] for r in data["runs"] if r["case"] == case}):
            rs = [r for r in data["runs"] if r["case"] == case and r["n"] == n
                  and r.get("volume_guard") is None]
            ok = [r["ca"] for r in rs if classify(r)[0]]
            bad = [r for r in rs if not classify(r)[0]]
            if not ok or not bad:
                continue
            lo = max(ok)
            above = [r for r in bad if r["ca"] > lo]
            if not above:
                continue
            hi_run = min(above, key=lambda r: r["ca"])
            probe = next((r for r in data["runs"] if r["case"] == case and r["n"] == n
                          and r.get("volume_guard") is not None
                          and abs(r["ca"] - hi_run["ca"]) < 1e-12), None)
            lo_run = next(r for r in rs if r["ca"] == lo and classify(r)[0])
            row = {"case": case, "n": n, "ca_survives": lo, "ca_ends": hi_run["ca"],
                   "width": round(hi_run["ca"] - lo, 6),
                   "survives_outcome": classify(lo_run)[1],
                   "unsettled_ca": sorted(r["ca"] for r in rs
                                          if classify(r)[1].startswith(UNSETTLED)),
                   "consistent": all(r["ca"] < hi_run["ca"] for r in rs if classify(r)[0]),
                   "end_state": hi_run["end_state"], "t_end": hi_run["t_final"],
                   "dd_min_end": hi_run["dd_min"], "dd_max_end": hi_run["dd_max"],
                   "paper_ca": CASES[case][1], "paper": CASES[case][2]}
            if probe is not None:
                row["probe"] = {"volume_guard": probe["volume_guard"],
                                "status": probe["status"], "t_final": probe["t_final"],
                                "end_state": probe.get("end_state", "survives")}
            out.append(row)
    return out


#: case -> (title line, why ehdframe and the paper differ: reasoning, no measured numbers)
HEADER_TEXT = {
    "skalak_sr0.1": "Skalak (C = 1) capsule, sigma_r = 0.1",
    "neo_hookean_sr0.1": "neo-Hookean capsule, sigma_r = 0.1",
    "skalak_sr10": "Skalak (C = 1) capsule, sigma_r = 10",
    "neo_hookean_sr10": "neo-Hookean capsule, sigma_r = 10",
}
WHY = {
    "skalak_sr0.1": (
        "Both end in the oblate state near the intermediate extremum with a collapsing time step",
        "(the paper's breakup criterion).  The paper's Ca is a point of its own Ca grid with 60",
        "nodes and explicit Euler; ehdframe's is bracketed with adaptive BDF and the stall guard",
        "(or the step budget) at each N: the two agree where the paper's value lies in the bracket."),
    "neo_hookean_sr0.1": (
        "What happens: the softer membrane lets the oblate capsule deform further than Skalak's;",
        "just above ehdframe's threshold the time step collapses in the oblate state, and at larger",
        "Ca (the paper's value among them) the meridian folds through itself (self-intersection):",
        "the 1 % volume guard fires first (a folded shape's volume means nothing), and with the",
        "guard relaxed the velocity runs away.  This is the event the paper calls breakup; it is no",
        "pinch-off, and a volume-guard end is not reported as a breakup."),
    "skalak_sr10": (
        "Above ehdframe's threshold the nodes collapse (the metric guard) at the tips of the",
        "elongated capsule.  The threshold shifts slightly from N = 32 to 48 (those brackets do",
        "not overlap) and no further than the bracket width from 48 to 64 (those overlap): it",
        "converges under refinement and is no limit of the node count.  It is an end of the",
        "material-node parametrisation, not a pinch: whether a steady shape exists beyond",
        "it these runs do not decide.  The paper, with 60 nodes and explicit Euler, reports",
        "failure only near its own Ca (strain hardening); ehdframe does not reach it.  The N = 64",
        "run of this config (node collapse at the tips): tests/regression/test_paper_sr10_numbers.py."),
    "neo_hookean_sr10": (
        "The paper suspects its singularity at this Ca to be an artifact; ehdframe's threshold",
        "lies far above it and agrees within the bracket width at N = 32, 48 and 64.  Above it",
        "the velocity runs away or the time step collapses with a self-intersecting meridian",
        "(at N = 64 the 1 % volume guard fires first).  Near and below the threshold the N = 48",
        "and 64 runs end unsettled at t_max; in those whose records keep the steady criterion's",
        "view (settling, dd_trace) DD is stationary, and late in the run one integrator step",
        "spans several samples of the criterion, whose changes then come from one step's",
        "interpolant and look like a linear drift (ehdframe.timeloop.settling).  They count as",
        "surviving: no breakup within the window."),
}


def outcome_at(data: dict, case: str, n: int, ca: float) -> str:
    """What ehdframe does at this Ca and N: a stored run, or where Ca lies in the bracket."""
    run = next((r for r in data["runs"] if r["case"] == case and r["n"] == n
                and r.get("volume_guard") is None and abs(r["ca"] - ca) < 1e-12), None)
    if run is not None:
        survived, outcome = classify(run)
        if survived:
            if outcome.startswith(UNSETTLED):
                return f"survives, {outcome} (no breakup within the window)"
            return ("ends steady (no singularity)" if run["status"] == "steady" else
                    "survives the oblate phase (DD back through zero)")
        text = (f"ends: {run['end_state']} at t = {run['t_final']:.3g} (status "
                f"{run['status']}, exit code 1)")
        probe = next((r for r in data["runs"] if r["case"] == case and r["n"] == n
                      and r.get("volume_guard") is not None and abs(r["ca"] - ca) < 1e-12),
                     None)
        if probe is not None:
            text += (f"; with the volume guard at {probe['volume_guard']:g}: "
                     f"{probe.get('end_state', 'survives')} at t = {probe['t_final']:.3g}")
        return text
    row = next((b for b in data["brackets"] if b["case"] == case and b["n"] == n), None)
    if row is None:
        return "not measured"
    if ca <= row["ca_survives"]:
        return "survives (below the bracket)"
    if ca >= row["ca_ends"]:
        return f"ends (above the bracket): {row['end_state']}"
    return "inside the bracket (undecided)"


def header(data: dict, case: str) -> list[str]:
    import yaml

    cfg = yaml.safe_load((PAPER / CASES[case][0]).read_text(encoding="utf-8"))
    ca, n_cfg = cfg["field"]["ca"], cfg["geometry"]["n"]
    lines = [f"# Das & Thaokar, Figs. 18 and 19 (deformation vs Ca, breakup): "
             f"{HEADER_TEXT[case]}, Ca = {ca:g},",
             "# C_m = 50, G_m = 0, eps_r = 1, t_H = 1, kappa_b = 0.001 (BEM-CM without charge "
             "dilation).",
             f"# Paper: {CASES[case][2]}, Ca = {CASES[case][1]:g}.",
             "# ehdframe (generated by tools/breakup_brackets.py headers from "
             "docs/breakup_brackets.json):"]
    rows = [b for b in data["brackets"] if b["case"] == case]
    paper = CASES[case][1]
    for b in rows:
        where = ("inside" if b["ca_survives"] < paper <= b["ca_ends"] else
                 "below" if paper <= b["ca_survives"] else "above")
        unsettled = b.get("survives_outcome", "").startswith(UNSETTLED)
        lines.append(f"#   N = {b['n']}: survives at Ca = {b['ca_survives']:g}"
                     + (f" ({b['survives_outcome']})" if unsettled else "")
                     + f", ends at {b['ca_ends']:g} ({b['end_state']} at t = {b['t_end']:.3g}); "
                     f"the paper's {paper:g} lies {where} this bracket.")
        if "probe" in b:
            pr = b["probe"]
            lines.append(f"#     With the volume guard at {pr['volume_guard']:g}: "
                         f"{pr['end_state']} at t = {pr['t_final']:.3g}.")
        if b.get("unsettled_ca"):
            lines.append("#     Unsettled (no guard, no steady state by t_max; counted as "
                         "surviving) at Ca = " + ", ".join(f"{c:g}" for c in b["unsettled_ca"])
                         + ".")
    if not rows:
        lines.append("#   not bracketed yet (docs/validation.md section 4).")
    lines.append(f"#   This config (N = {n_cfg}, Ca = {ca:g}): {outcome_at(data, case, n_cfg, ca)}.")
    for text in WHY.get(case, ()):
        lines.append(f"# {text}")
    lines.append("# For Fig. 18 sweep Ca with configs/paper/fig18_sweep_*.yaml.")
    import textwrap

    wrapped = []
    for line in lines:
        indent = "#" + " " * (len(line) - len(line.lstrip("# ")) - 1) + "  "
        wrapped += textwrap.wrap(line, 99, subsequent_indent=indent) or [line]
    return wrapped


def rewrite_headers(data: dict, check: bool) -> int:
    stale = []
    for case in CASES:
        path = PAPER / CASES[case][0]
        text = path.read_text(encoding="utf-8").splitlines()
        body = [line for i, line in enumerate(text)
                if not all(x.startswith("#") for x in text[:i + 1])]
        new = "\n".join(header(data, case) + body) + "\n"
        if new != path.read_text(encoding="utf-8"):
            stale.append(path)
            if not check:
                path.write_text(new, encoding="utf-8")
    if check and stale:
        print("stale headers: " + ", ".join(str(p) for p in stale), file=sys.stderr)
        return 1
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("command", choices=["run", "show", "headers", "collect"])
    parser.add_argument("--check", action="store_true")
    parser.add_argument("--n", type=int, nargs="+", default=[32, 48, 64])
    parser.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--width", type=float, default=0.01)
    parser.add_argument("--cache", type=Path, default=Path("breakup_runs"),
                        help="journal of the runs of an unfinished run command")
    args = parser.parse_args(argv)
    data = load(args.cache)
    if args.command == "headers":
        return rewrite_headers(json.loads(RESULTS.read_text()), args.check)
    if args.command == "collect":
        import platform

        data.setdefault("machine", f"{platform.machine()}, {os.cpu_count()} cores, shared")
        data.setdefault("width", args.width)
        data["brackets"] = brackets(data)
        save(data)
    if args.command == "run":
        import platform

        data["machine"] = f"{platform.machine()}, {os.cpu_count()} cores, shared"
        data["width"] = args.width
        with ProcessPoolExecutor(max_workers=args.workers) as pool:
            futures = {pool.submit(bisect_case, case, args.n, args.width,
                                   [r for r in data["runs"] if r["case"] == case],
                                   args.cache): case
                       for case in args.cases}
            for fut in as_completed(futures):
                try:
                    known = {(r["case"], r["n"], r.get("volume_guard"), r["ca"])
                             for r in data["runs"]}
                    data["runs"] += [r for r in fut.result() if (
                        r["case"], r["n"], r.get("volume_guard"), r["ca"]) not in known]
                except Exception as exc:  # noqa: BLE001 - keep the other cases' runs
                    print(f"{futures[fut]}: {type(exc).__name__}: {exc}", flush=True)
                data["brackets"] = brackets(data)
                save(data)
    for row in brackets(data):
        print(json.dumps(row))
    return 0


if __name__ == "__main__":
    sys.exit(main())
