"""Checkpoints: everything needed to continue a run exactly where it stopped.

The integrator's numerical state (step size, order, difference arrays, Jacobian and its LU
factors — every attribute that is not a function) is saved with the runner's bookkeeping; a
resumed run rebuilds a fresh integrator and restores those attributes, so the continuation
takes the same steps and reproduces the uninterrupted run to rounding.  Written atomically.
"""

from __future__ import annotations

import copy
import pickle
from pathlib import Path
from typing import Any

from ehdframe.io.writer import atomic_write

FILENAME = "checkpoint.pkl"
VERSION = 1


def solver_state(solver) -> dict[str, Any]:
    """Non-callable attributes of an integrator (scipy OdeSolver or ExplicitEuler)."""
    state = {}
    for key, value in vars(solver).items():
        if callable(value):
            continue
        try:
            pickle.dumps(value)
        except Exception:  # pragma: no cover - skipped, rebuilt by the solver
            continue
        state[key] = copy.deepcopy(value)
    return state


def restore_solver(solver, state: dict[str, Any]) -> None:
    for key, value in state.items():
        setattr(solver, key, value)


def save(outdir: Path, runner_state: dict[str, Any], solver) -> None:
    payload = {"version": VERSION, "runner": runner_state,
               "solver_class": type(solver).__name__, "solver": solver_state(solver)}
    data = pickle.dumps(payload, protocol=pickle.HIGHEST_PROTOCOL)
    atomic_write(Path(outdir) / FILENAME, lambda f: f.write(data))


def load(outdir: Path) -> dict[str, Any]:
    path = Path(outdir) / FILENAME
    with open(path, "rb") as f:
        payload = pickle.load(f)
    if payload.get("version") != VERSION:
        raise ValueError(f"{path}: checkpoint version {payload.get('version')} not supported")
    return payload
