"""Direct steady-state solver: the t = infinity shape as a root of the right-hand side.

F(state) = d(state)/dt = 0 (zero interface velocity and a stationary electric state) is solved
by a trust-region Gauss–Newton method (scipy.optimize.least_squares, finite-difference
Jacobian) with two constraints for the two null directions of F: the volume (the integral of
u . n vanishes identically, so any uniformly dilated stationary shape is stationary too) is
held at the initial volume, and the centroid is pinned (translations along the axis).  The
spectral filter of the node velocity freezes the highest shape modes (sigma_k ~ 0): the time
integration keeps them at their initial values, and so does the residual term
(1 - sigma)(x - x_0), without which those modes would be a null space of F.
``continuation`` walks the electric capillary number up in steps, each solve starting from
the previous shape (natural-parameter continuation; a fold, where no nearby root exists, stops
it and is reported).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from ehdframe.simulation import Simulation


@dataclass
class SteadyResult:
    state: np.ndarray
    residual: float  # max |d state / dt| at the solution
    success: bool
    evaluations: int
    deformation: float


def solve_steady(sim: Simulation, state0: np.ndarray | None = None,
                 tol: float = 1e-11, max_evaluations: int = 5000) -> SteadyResult:
    """Root of sim.rhs from ``state0`` (default: the initial state); at most
    ``max_evaluations`` residual evaluations (Jacobian columns excluded), so a fold cannot
    make it run for hundreds of seconds."""
    state0 = sim.initial_state() if state0 is None else state0
    count = [0]
    volume0 = sim.initial.volume
    n1 = sim.spectral.n + 1
    if sim.filtered:
        frozen_even = np.eye(n1) - sim.filter_even
        frozen_odd = (np.eye(n1) - sim.filter_odd)[1:-1, 1:-1]
    start = state0.copy()

    def residual(state):
        count[0] += 1
        rate = sim.rhs(0.0, state)
        geometry, _ = sim.unpack(state)
        extra = [geometry.centroid_y, geometry.volume / volume0 - 1.0]
        if sim.filtered:
            dy, dr = state[:n1] - start[:n1], state[n1:2 * n1 - 2] - start[n1:2 * n1 - 2]
            extra = np.concatenate([extra, frozen_even @ dy, frozen_odd @ dr])
        return np.append(rate, extra)

    sol = least_squares(residual, state0, xtol=tol, ftol=tol, gtol=tol, method="trf",
                        x_scale="jac",
                        max_nfev=max_evaluations)
    rate = sim.rhs(0.0, sol.x)
    geometry, _ = sim.unpack(sol.x)
    res = float(np.abs(rate).max())
    return SteadyResult(sol.x, res, bool(sol.success and res < 1e3 * np.sqrt(tol)),
                        count[0], geometry.deformation)


def set_capillary_number(sim: Simulation, ca: float, component: str = "electrostatics") -> None:
    """Change the capillary number ``ca`` of a component's parameters: the electric Ca
    (``electrostatics``) or the imposed flow's (``flow``)."""
    model = getattr(sim.components, component)
    model.params = model.params.model_copy(update={"ca": float(ca)})


def continuation(sim: Simulation, ca_values, tol: float = 1e-11,
                 component: str = "electrostatics") -> list[tuple[float, SteadyResult]]:
    """Steady states along increasing Ca (of ``component``, see set_capillary_number), each
    from the previous one; stops at the first failure (a fold or breakup of the branch), which
    is returned as the last entry."""
    out, state = [], None
    for ca in ca_values:
        set_capillary_number(sim, ca, component)
        result = solve_steady(sim, state, tol)
        out.append((float(ca), result))
        if not result.success:
            break
        state = result.state
    return out
