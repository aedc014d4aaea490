"""The seed paper's headline times measured by ehdframe, and the table of docs/validation.md
section 4 generated from them.

Usage:
  python tools/paper_table.py run [--out docs/paper_numbers.json]   # run the cases (minutes)
  python tools/paper_table.py render [--check]                      # rewrite / check the table

``run`` writes docs/paper_numbers.json (one row per case: the paper's value and tolerance, the
measured value, the run's status, end time and wall time); ``run --keys K ...`` runs only those
cases and keeps the other rows.  ``render`` replaces the text between the ``paper-numbers``
markers of docs/validation.md with the table generated from that file, and the text between the
``breakup-brackets`` markers with the table of docs/breakup_brackets.json
(tools/breakup_brackets.py);
``--check`` exits 1 when the committed table differs (tests/unit/test_paper_table.py).

Setup (Das & Thaokar): capsule, Skalak C = 1, Helfrich kappa_b = 0.001, BEM-CM without charge
dilation (the paper's form), Ca = 0.25, eps_r = 1, C_m = 50, G_m = 0, t_H = 1, default preset.
Each run stops once the asserted quantity is decided (after the extremum or the crossing),
and the timeseries is written every 1 time unit, which bounds the time resolution.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))
from breakup_brackets import UNSETTLED  # noqa: E402  (the outcome of a run unsettled at t_max)
RESULTS = ROOT / "docs" / "paper_numbers.json"
DOC = ROOT / "docs" / "validation.md"
BEGIN, END = "<!-- paper-numbers:begin -->", "<!-- paper-numbers:end -->"

BASE = {
    "scene": "capsule",
    "field": {"model": "capacitor", "ca": 0.25, "sigma_r": 0.1, "eps_r": 1.0, "c_m": 50.0,
              "g_m": 0.0, "params": {"charge_convection": False}},
    "membrane": {"law": "skalak", "params": {"C": 1.0}},
    "bending": {"model": "helfrich", "kappa_b": 0.001},
    "output": {"every": 1.0},
}

#: key -> (description, paper's value, relative tolerance, sigma_r, law, t_end, quantity, N)
CASES = {
    "t_dd_max_sr1_skalak": ("sigma_r = 1, Skalak: time of the maximum prolate DD",
                            132.0, 0.05, 1.0, "skalak", 250.0, "t_dd_max", 32),
    "t_transition_sr0.1_skalak": ("sigma_r = 0.1, Skalak: oblate-to-prolate transition time",
                                  243.0, 0.05, 0.1, "skalak", 300.0, "t_transition", 32),
}
for _n in (48, 64):  # the same times under refinement
    CASES[f"t_dd_max_sr1_skalak_n{_n}"] = (
        f"sigma_r = 1, Skalak: time of the maximum prolate DD (N = {_n})",
        132.0, 0.05, 1.0, "skalak", 250.0, "t_dd_max", _n)
    CASES[f"t_transition_sr0.1_skalak_n{_n}"] = (
        f"sigma_r = 0.1, Skalak: oblate-to-prolate transition time (N = {_n})",
        243.0, 0.05, 0.1, "skalak", 300.0, "t_transition", _n)

#: the breakup brackets (tools/breakup_brackets.py) and their block of docs/validation.md
BRACKETS = ROOT / "docs" / "breakup_brackets.json"
BEGIN_B, END_B = "<!-- breakup-brackets:begin -->", "<!-- breakup-brackets:end -->"
#: the Fig. 18 sweep (tools/fig18_sweep_timing.py) and its block
FIG18 = ROOT / "tools" / "results" / "fig18_sweep_timing.json"
BEGIN_F, END_F = "<!-- fig18-sweep:begin -->", "<!-- fig18-sweep:end -->"


def case_config(sigma_r: float, law: str, t_end: float, n: int = 32) -> dict:
    cfg = json.loads(json.dumps(BASE))
    cfg["field"]["sigma_r"] = sigma_r
    cfg["membrane"] = {"law": law, "params": {"C": 1.0} if law == "skalak" else {}}
    cfg["dynamics"] = {"t_end": t_end}
    if n != 32:  # N = 32 is the default preset's
        cfg["geometry"] = {"n": n}
    return cfg


def crossing_time(t: np.ndarray, dd: np.ndarray) -> float | None:
    """First time DD crosses zero upwards after its minimum (oblate -> prolate), linear
    interpolation between the samples."""
    k0 = int(np.argmin(dd))
    for k in range(k0, len(dd) - 1):
        if dd[k] < 0 <= dd[k + 1]:
            return float(t[k] - dd[k] * (t[k + 1] - t[k]) / (dd[k + 1] - dd[k]))
    return None


def measure(key: str, outdir: Path) -> dict:
    """Run one case and return its result row."""
    from ehdframe.config import resolve, validate_config
    from ehdframe.io.writer import read_timeseries
    from ehdframe.simulation import run_simulation

    label, paper, tol, sigma_r, law, t_end, quantity, n = CASES[key]
    cfg = validate_config(case_config(sigma_r, law, t_end, n))
    wall, cpu = time.perf_counter(), time.process_time()
    summary = run_simulation(cfg, *resolve(cfg), outdir / key, quiet=True)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    ts = read_timeseries(outdir / key)
    value = (summary["t_dd_max"] if quantity == "t_dd_max"
             else crossing_time(np.asarray(ts["t"]), np.asarray(ts["dd"])))
    return {"key": key, "label": label, "paper": paper, "rel_tol": tol, "quantity": quantity,
            "measured": value, "status": summary["status"], "t_final": summary["t_final"],
            "dd_max": summary["dd_max"], "dd_min": summary["dd_min"],
            "t_dd_min": summary["t_dd_min"], "wall_s": round(wall, 1),
            "cpu_s": round(cpu, 1),
            "config": case_config(sigma_r, law, t_end, n)}


def render_table(results: dict) -> str:
    lines = [BEGIN,
             "<!-- Generated by `python tools/paper_table.py render` from docs/paper_numbers.json;"
             " do not edit. -->",
             "",
             "| result | paper | ehdframe | within | run |",
             "|---|---|---|---|---|"]
    for row in results["rows"]:
        measured = row["measured"]
        ok = measured is not None and abs(measured / row["paper"] - 1) <= row["rel_tol"]
        shown = "none" if measured is None else f"{measured:.1f}"
        lines.append(f"| {row['label']} | ~{row['paper']:g} | {shown} | "
                     f"{'yes' if ok else 'no'} (+-{100 * row['rel_tol']:g} %) | "
                     f"to t = {row['t_final']:g}, {row['status']}, "
                     f"DD_max {row['dd_max']:.4f}, DD_min {row['dd_min']:.4f} |")
    by_base: dict[str, list[float]] = {}
    for row in results["rows"]:
        if row["measured"] is not None:
            by_base.setdefault(row["key"].split("_n")[0], []).append(row["measured"])
    spread = [f"{base}: {max(v) - min(v):.2g}" for base, v in by_base.items() if len(v) > 1]
    if spread:
        lines += ["", "Largest difference between N = 32, 48 and 64 (time units; the time of "
                  "the maximum is a sample time, spacing 1; the transition is interpolated "
                  "between samples): " + ", ".join(spread) + "."]
    lines += ["", f"Machine: {results['machine']}; wall times in the result file.", END]
    return "\n".join(lines)


CASE_NAMES = {"skalak_sr0.1": "Skalak, sigma_r = 0.1", "neo_hookean_sr0.1":
              "neo-Hookean, sigma_r = 0.1", "skalak_sr10": "Skalak, sigma_r = 10",
              "neo_hookean_sr10": "neo-Hookean, sigma_r = 10"}


def _cell(text: str) -> str:
    """Free text inside a markdown table cell (a | would end the cell)."""
    return text.replace("|", "\\|")


def render_brackets(data: dict) -> str:
    """The breakup-bracket table from docs/breakup_brackets.json."""
    lines = [BEGIN_B,
             "<!-- Generated by `python tools/paper_table.py render` from "
             "docs/breakup_brackets.json (written by tools/breakup_brackets.py); do not edit. -->",
             "",
             "| case | paper | N | survives at Ca | ends at Ca | end state at the upper Ca | "
             "DD extremes there |",
             "|---|---|---|---|---|---|---|"]
    rows_out = []  # (case index, N, table line)
    order = {c: i for i, c in enumerate(CASE_NAMES)}
    target = data.get("width", 0.01)
    for row in data.get("brackets", []):
        end = f"{_cell(row['end_state'])} at t = {row['t_end']:.4g}"
        if row["width"] > target * (1 + 1e-9):
            end += f" (bracket wider than {target:g}: the search was stopped)"
        if "probe" in row:
            p = row["probe"]
            end += (f"; with the volume guard at {p['volume_guard']:g}: {_cell(p['end_state'])} "
                    f"at t = {p['t_final']:.4g}")
        survives = f"{row['ca_survives']:g}"
        if row.get("survives_outcome", "").startswith(UNSETTLED):
            survives += f" ({_cell(row['survives_outcome'])})"
        rows_out.append((order.get(row["case"], 9), row["n"],
                         f"| {CASE_NAMES.get(row['case'], row['case'])} | {row['paper_ca']:g} "
                         f"({row['paper']}) | {row['n']} | {survives} | "
                         f"{row['ca_ends']:g} | {end} | DD_min {row['dd_min_end']:.3f}, "
                         f"DD_max {row['dd_max_end']:.3f} |"))
    done = {(r["case"], r["n"]) for r in data.get("brackets", [])}
    for case in CASE_NAMES:  # measured, but no bracket yet: one-sided results
        for n in (32, 48, 64):
            runs = [r for r in data.get("runs", []) if r["case"] == case and r["n"] == n
                    and r.get("volume_guard") is None]
            if (case, n) in done or not runs:
                continue
            ok = [r["ca"] for r in runs if r["survived"]]
            bad = [r for r in runs if not r["survived"]]
            low_bad = min(bad, key=lambda r: r["ca"]) if bad else None
            rows_out.append((order[case], n,
                f"| {CASE_NAMES[case]} | - | {n} | "
                + (f"{max(ok):g}" if ok else "none run") + " | "
                + (f"{low_bad['ca']:g}" if low_bad else "none run") + " | "
                + (f"{_cell(low_bad['end_state'])} at t = {low_bad['t_final']:.4g}" if low_bad else
                   "no run ended: not bracketed (the search was stopped)")
                + ("; not bracketed: a surviving run lies above it" if low_bad and ok
                   and max(ok) > low_bad["ca"] else "")
                + " | - |"))
            done.add((case, n))
    lines += [line for _, _, line in sorted(rows_out, key=lambda x: (x[0], x[1]))]
    unsettled = {}
    for r in data.get("runs", []):
        if r.get("volume_guard") is None and r.get("outcome", "").startswith(UNSETTLED):
            unsettled.setdefault((r["case"], r["n"]), []).append(r)
    if unsettled:
        lines += ["", "Unsettled runs (no guard fired and no steady state was reached by t_max; "
                  "counted as surviving, no breakup within the window): " + "; ".join(
                      f"{CASE_NAMES.get(c, c)}, N = {n}: Ca = "
                      + ", ".join(f"{r['ca']:g}" for r in sorted(rs, key=lambda r: r["ca"]))
                      + f" (t_max = {rs[0]['t_final']:g})"
                      for (c, n), rs in sorted(unsettled.items(), key=lambda kv: (
                          list(CASE_NAMES).index(kv[0][0]) if kv[0][0] in CASE_NAMES else 9,
                          kv[0][1]))) + "."]
    missing = sorted({(c, n) for c in CASE_NAMES for n in (32, 48, 64)} - done,
                     key=lambda x: (list(CASE_NAMES).index(x[0]), x[1]))
    if missing:
        lines += ["", "Not run (not in the time available): " + "; ".join(
            f"{CASE_NAMES[c]} at N = {n}" for c, n in missing) + "."]
    lines += ["", f"Machine: {data.get('machine', 'unknown')}; bracket width "
              f"{data.get('width', 0.01):g}; every run and its CPU time in the result file.",
              END_B]
    return "\n".join(lines)


def render_fig18(data: dict) -> str:
    """Per law and sigma_r: the statuses, the steady DD at three Ca, the largest |DD| and the
    first Ca whose run ended, from tools/results/fig18_sweep_timing.json; and the timing."""
    lines = [BEGIN_F,
             "<!-- Generated by `python tools/paper_table.py render` from "
             "tools/results/fig18_sweep_timing.json (tools/fig18_sweep_timing.py); do not "
             "edit. -->", "",
             "| law | sigma_r | runs | steady DD at Ca = 0.1 / 0.25 / 0.5 | largest intermediate "
             "DD (Ca) | first Ca that ends (status) | t_final of steady runs |",
             "|---|---|---|---|---|---|---|"]
    for law, sweep in data["sweeps"].items():
        for sr in sorted({float(r["field.sigma_r"]) for r in sweep["runs_detail"]}):
            runs = sorted((r for r in sweep["runs_detail"] if float(r["field.sigma_r"]) == sr),
                          key=lambda r: float(r["field.ca"]))
            counts = {}
            for r in runs:
                counts[r["status"]] = counts.get(r["status"], 0) + 1

            def steady_dd(ca):
                r = next((r for r in runs if abs(float(r["field.ca"]) - ca) < 1e-9), None)
                if r is None or r["status"] not in ("steady", "completed"):
                    return "-" if r is None else r["status"]
                return f"{float(r['dd_final']):.4f}"

            column = "dd_min" if sr < 1 else "dd_max"
            ok = [r for r in runs if r["status"] in ("steady", "completed")]
            big = max(ok, key=lambda r: abs(float(r[column])), default=None)
            ended = next((r for r in runs if r["status"] in ("breakup", "failed")), None)
            t_ok = [float(r["t_final"]) for r in ok]
            lines.append(
                f"| {law} | {sr:g} | {', '.join(f'{v} {k}' for k, v in sorted(counts.items()))} | "
                f"{' / '.join(steady_dd(c) for c in (0.1, 0.25, 0.5))} | "
                + (f"{float(big[column]):.3f} ({float(big['field.ca']):g})" if big else "-")
                + " | " + (f"{float(ended['field.ca']):g} ({ended['status']}"
                           + (": worker killed, the run stopped unfinished"
                              if "worker died" in (ended.get("message") or "") else "") + ")"
                           if ended else "none")
                + " | " + (f"{min(t_ok):.0f}-{max(t_ok):.0f}" if t_ok else "-") + " |")
    def finished(s):
        return sum(1 for r in s["runs_detail"] if r["status"] in ("steady", "completed",
                                                                  "breakup", "failed")
                   and "worker died" not in (r.get("message") or ""))

    # the sweep's exit code: 0 every run completed or steady, 1 some ended in breakup or failed
    # (expected here), anything else: the sweep itself stopped
    per = "; ".join(f"{law}: {finished(s)} of {s['runs']} runs finished"
                    + ("" if s["exit_code"] in (0, 1) else f" (sweep stopped, exit code "
                       f"{s['exit_code']})") + f", wall {s['wall_s']:g} s, CPU {s['cpu_s']:g} s"
                    for law, s in data["sweeps"].items())
    complete = all(s["exit_code"] in (0, 1) and finished(s) == s["runs"]
                   for s in data["sweeps"].values())
    what = "Whole Fig. 18" if complete else "Fig. 18, NOT complete"
    lines += ["", f"{what} (`ehdframe sweep FILE --workers {data['workers']}`, "
              f"{data['executor']}): wall {data['wall_s']:g} s, CPU {data['cpu_s']:g} s "
              f"(limit {data['limit_s']:g} s wall); {per}.  Machine: {data['machine']}; load "
              f"average {data['load_average_before'][0]:g} before, "
              f"{data['load_average_after'][0]:g} after."]
    profile_path = FIG18.parent / "fig18_profile.json"
    if profile_path.exists():
        prof = json.loads(profile_path.read_text())
        parts = "; ".join(f"{p['part']} {p['cumulative_s']:g} s ({p['calls']} calls)"
                          for p in prof["parts"])
        lines += ["", f"Where one run's time goes (`tools/fig18_sweep_timing.py --profile`, "
                  f"{prof['case']}: {prof['status']} at t = {prof['t_final']:.0f}, "
                  f"{prof['steps']} steps, {prof['rhs_evaluations']} right-hand sides, "
                  f"{prof['jacobians']} Jacobians; cumulative, overlapping, cProfile overhead "
                  f"included): {parts}."]
    lines.append(END_F)
    return "\n".join(lines)


def _replace_block(text: str, begin: str, end: str, block: str) -> str:
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    return head + block + tail


def rendered_doc(doc_text: str, results: dict, brackets: dict | None = None) -> str:
    text = _replace_block(doc_text, BEGIN, END, render_table(results))
    if BEGIN_B in text:
        if brackets is None:
            brackets = json.loads(BRACKETS.read_text()) if BRACKETS.exists() else {}
        text = _replace_block(text, BEGIN_B, END_B, render_brackets(brackets))
    if BEGIN_F in text and FIG18.exists():
        text = _replace_block(text, BEGIN_F, END_F, render_fig18(json.loads(FIG18.read_text())))
    return text


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("command", choices=["run", "render"])
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument("--runs", type=Path, default=Path("paper_table_runs"))
    parser.add_argument("--check", action="store_true")
    parser.add_argument("--keys", nargs="+", choices=list(CASES), help="run only these cases")
    args = parser.parse_args(argv)
    if args.command == "run":
        import platform
        keys = args.keys or list(CASES)
        old = ({r["key"]: r for r in json.loads(args.out.read_text())["rows"]}
               if args.out.exists() else {})
        for key in keys:
            old[key] = measure(key, args.runs)
            rows = [old[k] for k in CASES if k in old]
            args.out.write_text(json.dumps({"machine": f"{platform.machine()}, 2 cores, "
                                            "shared", "rows": rows}, indent=1) + "\n")
        return 0
    results = json.loads(RESULTS.read_text())
    text = rendered_doc(DOC.read_text(encoding="utf-8"), results)
    if args.check:
        if text != DOC.read_text(encoding="utf-8"):
            print(f"{DOC} is stale; run python tools/paper_table.py render", file=sys.stderr)
            return 1
        return 0
    DOC.write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
