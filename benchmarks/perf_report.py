"""Write the "Cost of the physics, memory and run time" section of docs/performance.md from
the result files of perf_rhs.py, perf_vesicle.py, perf_memory.py and perf_canonical.py.

    python benchmarks/perf_report.py

The section sits between two marker comments and is replaced in place (appended the first
time); the rest of the page is left as it is.
"""

from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]
RESULTS = HERE / "benchmarks/results"
DOC = HERE / "docs/performance.md"
START, END = "<!-- perf-results:start -->", "<!-- perf-results:end -->"


def _load(name: str) -> dict | None:
    path = RESULTS / name
    return json.loads(path.read_text()) if path.exists() else None


def rhs_section(data: dict) -> list[str]:
    lines = ["### One right-hand side: viscosity ratio 1 and 2, and what each optional piece "
             "costs (N = 32, median CPU ms)", "",
             "| case | this code | before | ratio before / this |", "|---|---|---|---|"]
    this, base = data["this"]["seconds_per_rhs"], data.get("baseline", {}).get("seconds_per_rhs", {})
    for name, seconds in this.items():
        b = base.get(name)
        lines.append(f"| {name} | {1e3 * seconds:.2f} | {1e3 * b:.2f} | {b / seconds:.1f} |"
                     if b else f"| {name} | {1e3 * seconds:.2f} | | |")
    for key, label in (("this", "this code"), ("baseline", "before")):
        if key in data:
            ratio = data[key]["lambda2_over_lambda1"]
            lines.append(f"\nlambda = 2 over lambda = 1, {label}: capsule {ratio['capsule']:.2f}, "
                         f"drop {ratio['drop']:.2f}.")
    for case, what in (("capsule_lambda1", "canonical (lambda = 1)"),
                       ("capsule_lambda2", "lambda = 2")):
        for key, label in (("baseline", "before"), ("this", "this code")):
            if "profile_" + case in data.get(key, {}):
                lines += ["", f"Where a {what} right-hand side's time goes ({label}, cProfile, "
                          "CPU ms per right-hand side, by internal time; columns: internal, "
                          "cumulative):", "", "```"]
                lines += [f"{row['tottime_ms']:8.2f} {row['cumtime_ms']:8.2f}  {row['function']}"
                          for row in data[key]["profile_" + case]]
                lines.append("```")
    return lines


def vesicle_section(data: dict) -> list[str]:
    sizes = list(data["this"]["seconds_per_rhs"])
    lines = ["### Vesicle right-hand side against N (median CPU ms)", "",
             "| code | " + " | ".join(f"N = {n}" for n in sizes) + " | fitted exponent |",
             "|---|" + "---|" * (len(sizes) + 1)]
    for key, label in (("this", "this code"), ("baseline", "before")):
        if key in data:
            cost = data[key]["seconds_per_rhs"]
            lines.append(f"| {label} | " + " | ".join(f"{1e3 * cost[n]:.1f}" for n in sizes)
                         + f" | {data[key]['exponent']:.2f} |")
    return lines


def memory_section(data: dict) -> list[str]:
    sizes = [str(n) for n in data["sizes"]]
    lines = ["### Peak memory (VmHWM, MB) against N: setup, 3 right-hand sides, one Jacobian "
             "up to N = 64", "",
             "| code | import | " + " | ".join(f"N = {n}" for n in sizes) + " | canonical run |",
             "|---|---|" + "---|" * (len(sizes) + 1)]
    for key, label in (("this", "this code"), ("baseline", "before")):
        if key in data:
            by_n = data[key]["by_n"]
            run = data[key].get("canonical_run", {}).get("peak_mb")
            lines.append(f"| {label} | {by_n[sizes[0]]['import_mb']:.0f} | "
                         + " | ".join(f"{by_n[n]['peak_mb']:.0f}" for n in sizes)
                         + (f" | {run:.0f} |" if run else " | |"))
    return lines


def _runs(data: dict, group: str) -> list[str]:
    """Names of the cases of a group (runs written before groups existed: ``canonical``)."""
    return [name for name, run in data["this"].items() if run.get("group", "canonical") == group]


def _row(name: str, label: str, run: dict) -> str:
    return (f"| {name} | {label} | {run['error']:.2e} | {run['wall_s']:.1f} | "
            f"{run['cpu_s']:.1f} | {run.get('steps', '')} | {run.get('rhs_evaluations', '')} | "
            f"{run.get('jacobians', '')} |")


def _speedups(data: dict, name: str) -> str:
    this, base = data["this"][name], data.get("baseline", {}).get(name)
    if not base:
        return ""
    return (f"{base['cpu_s'] / this['cpu_s']:.2f} CPU, {base['wall_s'] / this['wall_s']:.2f} "
            "wall")


HEADER = ["| case | code | error | wall (s) | CPU (s) | steps | RHS | Jacobians |",
          "|---|---|---|---|---|---|---|---|"]


def canonical_section(data: dict) -> list[str]:
    lines = []
    groups = (("canonical", "### Canonical case to t = 3000: run time against error",
               f"Error against a proxy reference ({', '.join(data.get('reference_overrides', []))}; "
               "the reference preset's N = 64 run was not repeated), max over the snapshots."),
              ("window", "### The points of the t = 0..30 run-time-against-error table, "
                         "both codes",
               "The cases of the run-time-against-error table as it was over t = 0..30 "
               "(`benchmarks/time_vs_error.py` then); error as that table measured it, max "
               "over t = 0, 1, ..., 30 of |DD - DD_ref| against its reference (the reference "
               "preset at N = 48, run in the same benchmark with this code).  Speed-up = "
               "before / this code."),
              ("neo_hookean", "### Neo-Hookean capsule, sigma_r = 10, Ca = 1, to t = 600",
               "Error: max over the snapshots (every 50) of |DD - DD_before|, the difference "
               "from the baseline checkout's run of the same case."))
    for group, title, note in groups:
        names = _runs(data, group)
        if not names:
            continue
        lines += [title, "", note, "", *HEADER]
        for name in names:
            for key, label in (("this", "this code"), ("baseline", "before")):
                if name in data.get(key, {}):
                    lines.append(_row(name, label, data[key][name]))
        if "baseline" in data:
            lines += ["", "Speed-up (before / this code): " + "; ".join(
                f"{name} {_speedups(data, name)}" for name in names) + "."]
        lines.append("")
    return lines[:-1]


#: errors that agree to 1 % are equal (the floor that N = 48 runs of both codes share)
MATCH = 1.01


def equal_error_speedups(data: dict) -> dict[str, float | None]:
    """Per point of the baseline in group ``table``, at its error e: the CPU time of the
    baseline's cheapest run with error at most e (the point itself or a cheaper one: the
    baseline at its best) over that of this code's cheapest run with error at most e, to MATCH
    (None when no run of this code is that accurate).  No interpolation: all are measured
    runs."""
    names = _runs(data, "table")
    ours = [data["this"][n] for n in names if n in data.get("this", {})]
    theirs = [data["baseline"][n] for n in names if n in data.get("baseline", {})]
    out = {}
    for name in names:
        base = data.get("baseline", {}).get(name)
        if base is None:
            continue
        best_base = min(r["cpu_s"] for r in theirs if r["error"] <= base["error"])
        good = [r["cpu_s"] for r in ours if r["error"] <= MATCH * base["error"]]
        out[name] = best_base / min(good) if good else None
    return out


def _repeats(data: dict, names: list[str]) -> str:
    """'one run per case and code' or 'K runs per case and code, the least CPU time kept'."""
    counts = {len(data["this"][n].get("cpu_s_runs", [0])) for n in names if n in data["this"]}
    k = min(counts)
    return ("one run per case and code" if k == 1 else
            f"{k} runs per case and code (interleaved), the one of least CPU time kept")


def table_section(data: dict) -> list[str]:
    names = _runs(data, "table")
    if not names:
        return []
    lines = ["### The default-method points of the run-time-against-error table, both codes", "",
             "The `default_*` cases of `benchmarks/time_vs_error.py` (canonical case, t = 0..3000; "
             "`radau_*`: the default preset with Radau), "
             f"each code in its own process, {_repeats(data, names)}, the cases interleaved; "
             "error as that table measures "
             f"it ({data['table']['error']}, reference `{data['table']['reference']}`).  "
             "Speed-up at equal error, per point of the baseline: the CPU time of the baseline's "
             "cheapest run at least as accurate as the point over that of the cheapest run of "
             "this code at least as accurate (within 1 %; n/a: no run of this code is that "
             "accurate).",
             "", *HEADER]
    for name in names:
        for key, label in (("this", "this code"), ("baseline", "before")):
            if name in data.get(key, {}):
                lines.append(_row(name, label, data[key][name]))
    speedups = equal_error_speedups(data)
    lines += ["", "Speed-up at equal error (CPU): " + "; ".join(
        f"{name} {'n/a' if v is None else f'{v:.2f}'}" for name, v in speedups.items()) + "."]
    return lines


def targets_section(rhs, vesicle, memory, canonical, table=None) -> list[str]:
    """One line per target of the performance issue: this code beside the baseline."""
    lines = ["### Targets: this code (in parentheses: the baseline)", ""]

    def both(data, get, fmt):
        values = [get(data[key]) if key in data else None for key in ("this", "baseline")]
        return " (".join(fmt.format(v) for v in values if v is not None) + \
            (")" if all(v is not None for v in values) else "")

    if rhs:
        for scene in ("capsule", "drop"):
            lines.append(f"- lambda = 2 over lambda = 1 per right-hand side, {scene}, target <= 2: "
                         + both(rhs, lambda d: d["lambda2_over_lambda1"][scene], "{:.2f}"))
    if vesicle:
        lines.append("- vesicle right-hand side, fitted exponent of N (16..64): "
                     + both(vesicle, lambda d: d["exponent"], "{:.2f}"))
    if memory:
        lines.append("- peak RSS of the canonical run (MB), target <= 150: "
                     + both(memory, lambda d: d["canonical_run"]["peak_mb"], "{:.0f}"))
    if canonical and "default" in canonical["this"]:
        lines.append("- canonical default run, wall / CPU / error, target <= 3 s wall at <= 1e-5 "
                     f"({_repeats(canonical, ['default'])}; the machine's speed drifts; the time "
                     "loop only, imports excluded): "
                     + both(canonical, lambda d: (d["default"]["wall_s"], d["default"]["cpu_s"],
                                                  d["default"]["error"]),
                            "{0[0]:.1f} s / {0[1]:.1f} s / {0[2]:.1e}"))
    neo = "neo_hookean_sr10_ca1"
    if canonical and neo in canonical["this"]:
        lines.append("- neo-Hookean, sigma_r = 10, Ca = 1 to t = 600, wall / CPU / steps / "
                     "Jacobians, target < 10 s: "
                     + both(canonical, lambda d: (d[neo]["wall_s"], d[neo]["cpu_s"],
                                                  d[neo].get("steps"), d[neo].get("jacobians")),
                            "{0[0]:.1f} s / {0[1]:.1f} s / {0[2]} / {0[3]}")
                     + f"; DD differs from the baseline's by at most {canonical['this'][neo]['error']:.1e}")
    if canonical and "baseline" in canonical and _runs(canonical, "window"):
        ratios = [canonical["baseline"][n]["cpu_s"] / canonical["this"][n]["cpu_s"]
                  for n in _runs(canonical, "window") if n in canonical["baseline"]]
        lines.append("- the points of the t = 0..30 run-time-against-error table, CPU speed-up "
                     "before / this code at the same settings (not at equal error; target >= 2 "
                     f"at every point): {min(ratios):.2f} to {max(ratios):.2f}")
    if table and "baseline" in table and _runs(table, "table"):
        speedups = equal_error_speedups(table)
        for prefix, what in (("default_", "default method, BDF"), ("radau_", "Radau")):
            points = {k: v for k, v in speedups.items() if k.startswith(prefix)}
            values = [v for v in points.values() if v is not None]
            if values:
                lines.append(
                    "- the points of the baseline's t = 0..3000 run-time-against-error table "
                    f"({what}), CPU speed-up of the cheapest run of this code at least as "
                    f"accurate, target >= 2 at every point: {min(values):.2f} to "
                    f"{max(values):.2f} ({sum(v >= 2 for v in values)} of {len(points)} points "
                    f"at 2 or above, {len(values)} matched)")
    return lines


def blas_section(data: dict) -> list[str]:
    """One line per N: a right-hand side and a Jacobian with the BLAS default and one thread."""
    settings = data["settings"]
    lines = ["### BLAS threads (benchmarks/blas_threads.py, median wall ms; "
             f"{data['cpus']} CPUs, load {data['load_average_at_start']:.2f} at the start)", "",
             "| N | rhs, BLAS default | rhs, one thread | Jacobian, BLAS default | "
             "Jacobian, one thread |", "|---|---|---|---|---|"]
    for n in settings["one_thread"]:
        many, one = settings["default"][n], settings["one_thread"][n]
        lines.append(f"| {n} | {many['rhs_ms']:.2f} | {one['rhs_ms']:.2f} | "
                     f"{many['jacobian_ms']:.1f} | {one['jacobian_ms']:.1f} |")
    return lines


def rendered(text: str) -> str:
    """``text`` (docs/performance.md) with the section between the markers generated from the
    result files (appended when the markers are missing)."""
    parts = [START, "## Cost of the physics, memory and run time (generated)", "",
             "Generated by `python benchmarks/perf_report.py` from `benchmarks/results/perf_*.json`"
             " (written by `benchmarks/perf_rhs.py`, `perf_vesicle.py`, `perf_memory.py`, "
             "`perf_canonical.py`, each measuring this code and a baseline checkout (before: the code before the performance work; its commit is in each result file) in one run on "
             "the shared 2-core machine; read the ratios).", ""]
    parts += targets_section(*(_load(f"perf_{n}.json") for n in
                               ("rhs", "vesicle", "memory", "canonical", "table"))) + [""]
    for name, section in (("perf_rhs.json", rhs_section), ("perf_vesicle.json", vesicle_section),
                          ("perf_memory.json", memory_section),
                          ("perf_canonical.json", canonical_section),
                          ("perf_table.json", table_section),
                          ("blas_threads.json", blas_section)):
        data = _load(name)
        if data is not None:
            parts += section(data) + [""]
    parts.append(END)
    block = "\n".join(parts)
    if START in text and END in text:
        return text[:text.index(START)] + block + text[text.index(END) + len(END):]
    return text.rstrip("\n") + "\n\n" + block + "\n"


def main() -> int:
    DOC.write_text(rendered(DOC.read_text()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
