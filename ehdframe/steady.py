"""Direct steady-state solver: the t = infinity shape as a root of the right-hand side.

F(state) = d(state)/dt = 0 (zero interface velocity and a stationary electric state) is solved
by a trust-region Gauss–Newton method (scipy.optimize.least_squares, with the
finite-difference Jacobian of ``ehdframe.steady_system.SteadySystem``) with two constraints
for the two null directions of F: the volume (the integral of
u . n vanishes identically, so any uniformly dilated stationary shape is stationary too) is
held at the initial volume, and the centroid is pinned (translations along the axis).  The
rate is taken in the frame of the interface, the node velocity less the centroid velocity
dy_c/dt = Int (y - y_c) u_n dS / V (``translation``): a drop carried by a uniform stream or
driven by a net force has a steady shape but never a zero lab-frame rate.  An imposed
straining flow is centred on the centroid (``ehdframe.models.imposed``), so the rate does not
depend on the axial position, the pin only fixes it, and the time integration settles on the
same shape; with ``centre: origin`` the pin puts the drop on the stagnation point.  The
spectral filter of the node velocity freezes the highest shape modes (sigma_k < FROZEN): the
time integration keeps them at their initial values, and so does the residual term
P_frozen (x - x_0), without which they would be a null space of F; every other mode must
have zero *unfiltered* node velocity.  (Two earlier forms failed: the filtered rate
sigma_k v_k leaves the modes with small sigma_k almost undetermined, DD off by 3e-5 at
N = 16; a pull (1 - sigma)(x - x_0) on every mode conflicts with the rate on the partly
damped ones, a least-squares residual of 1e-5 near a fold.)
``steady_state(config)`` solves a config's steady state; ``continuation`` walks the electric
capillary number up in steps, each solve starting from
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
    translation: float = 0.0  # centroid velocity dy_c/dt at the solution (time units)


#: least_squares runs after the first one, while the residual is above tolerance and falls
RESTARTS = 3
#: largest max |d state/dt| accepted as a steady state.  Measured: the oblate drop of
#: tests/validation/test_steady.py has 1e-14 (Ca = 0.2) to 1.9e-8 (0.725, next to its fold);
#: past the fold (0.8) least_squares stops on a small step at 2.6e-3, which the earlier
#: bound 1e3 sqrt(tol) ~ 3e-3 called a success
RESIDUAL_TOL = 1e-6


def centroid_velocity(sim: Simulation, state: np.ndarray, rate: np.ndarray) -> float:
    """dy_c/dt = Int (y - y_c) u_n dS / V of the shape ``state`` moving with ``rate``
    (u_n the normal node velocity; a volume-conserving motion)."""
    geometry, _ = sim.unpack(state)
    n1 = sim.spectral.n + 1
    v_r = np.zeros(n1)
    v_r[1:-1] = rate[n1:2 * n1 - 2]
    u_n = rate[:n1] * geometry.n_y + v_r * geometry.n_r
    return float(geometry.integrate((geometry.y - geometry.centroid_y) * u_n) / geometry.volume)


def frame_rate(sim: Simulation, state: np.ndarray, rate: np.ndarray) -> tuple[np.ndarray, float]:
    """(rate in the frame moving with the centroid, centroid velocity): the node y-velocities
    less dy_c/dt; the other components unchanged."""
    velocity = centroid_velocity(sim, state, rate)
    rate = rate.copy()
    rate[:sim.spectral.n + 1] -= velocity
    return rate, velocity


def solve_steady(sim: Simulation, state0: np.ndarray | None = None,
                 tol: float = 1e-11, max_evaluations: int = 5000,
                 residual_tol: float = RESIDUAL_TOL) -> SteadyResult:
    """Root of sim.rhs from ``state0`` (default: the initial state); about
    ``max_evaluations`` right-hand sides at most (Jacobian columns included), so a fold
    cannot make it run for minutes.  ``success`` means least_squares converged *and*
    max |rate| <= ``residual_tol`` at the solution, the rate in the interface's frame
    (see frame_rate; the centroid velocity is returned as ``translation``)."""
    from ehdframe.steady_system import SteadySystem

    state0 = sim.initial_state() if state0 is None else state0
    # the rows: the unfiltered frame rate's free modes, the centroid, the volume and the frozen
    # modes pinned at their start values (the filtered rate sigma_k v_k would leave the modes
    # with small sigma_k almost undetermined)
    system = SteadySystem(sim, state0)
    # an iteration costs one evaluation plus the Jacobian's (one per unknown, about half at a
    # mirror-symmetric state; SteadySystem.jacobian)
    per_iteration = state0.size + 1
    state, res, converged = state0, np.inf, False
    for _ in range(RESTARTS + 1):
        left = (max_evaluations - system.evaluations) // per_iteration
        if left < 1:
            break
        # a restart resets the trust region and the Jacobian scaling: on ill-conditioned
        # branches (pointed tips) the first run can stop on a small step short of the root
        sol = least_squares(system.residual, state, jac=lambda x: system.jacobian(x, residual=False)[0],
                            xtol=tol, ftol=tol, gtol=tol, method="trf", x_scale="jac",
                            max_nfev=left)
        new_res = float(np.abs(frame_rate(sim, sol.x, sim.rhs(0.0, sol.x))[0]).max())
        if new_res >= res:
            break
        state, res, converged = sol.x, new_res, sol.success
        if res <= residual_tol or not sol.success:
            break
    geometry, _ = sim.unpack(state)
    translation = centroid_velocity(sim, state, sim.rhs(0.0, state))
    return SteadyResult(state, res, bool(converged and res <= residual_tol), system.evaluations,
                        geometry.deformation, translation)


def set_capillary_number(sim: Simulation, ca: float, component: str = "electrostatics") -> None:
    """Change the capillary number ``ca`` of a component's parameters: the electric Ca
    (``electrostatics``) or the imposed flow's (``flow``, i.e. ``flow.ca``: the ``imposed``
    component, which the flow solver holds)."""
    model = getattr(sim.components, "imposed" if component == "flow" else component)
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


def steady_state(config, overrides=None):
    """The steady state of ``config`` (a YAML path or a mapping; ``overrides`` as for
    ``ehdframe.run``): (SteadyResult, {"y": ..., "r": ...} the shape's node arrays)."""
    from ehdframe.config import resolve
    from ehdframe.timeloop.api import _config

    cfg = _config(config, overrides)
    sim = Simulation(cfg, resolve(cfg)[0])
    result = solve_steady(sim)
    geometry, _ = sim.unpack(result.state)
    return result, {"y": np.array(geometry.y), "r": np.array(geometry.r)}
