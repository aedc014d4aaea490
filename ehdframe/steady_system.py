"""The constrained steady-state system of a Simulation, as arrays: G(x, p) = 0.

Rows of G (as ``ehdframe.steady.solve_steady`` solves them): the node velocity in the
frame of the interface (``frame_rate``; with a filter that freezes modes, only its free-mode
part), the centroid y_c = 0, the volume V / V_0 - 1 = 0 and, with frozen modes,
P_frozen (x - x_0) = 0.  G has more rows than unknowns (the rate's volume flux and centroid
velocity vanish identically) but at a regular point its Jacobian has full column rank, so
Gauss-Newton steps and the tangent of a branch (the null vector of [G_x, G_p]) are defined.

Stability (``growth_rates``): the eigenvalues of the linearised dynamics dx/dt = A dx, A the
Jacobian of the frame rate, restricted to the constrained space T = {dx : dV = 0, dy_c = 0,
P_frozen dx = 0}, without a filter also orthogonal to the highest (grid-scale, Nyquist) mode of
y and of r, which the unfiltered discretisation lets grow at a rate of order Ca (measured:
0.18 Ca at viscosity ratio 1, N = 12) and the filter damps: with Q an orthonormal basis of T (the null space of the constraint rows'
Jacobian), the eigenvalues of Q^T A Q.  The two null directions of A (the volume, which the
rate conserves, and the axial translation, neutral in the frame of the drop) and the frozen
modes (or grid-scale modes) are thereby removed; a point is stable when every remaining real part is negative.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import null_space

from ehdframe.numerics.mirror import jacobian_columns, symmetric_point
from ehdframe.steady import frame_rate

#: continuation parameters: dotted config key -> (component holding it, its Params field)
PARAMETERS = {"flow.ca": ("imposed", "ca"), "field.ca": ("electrostatics", "ca")}
#: relative finite-difference step of the Jacobian columns
FD_STEP = 1e-7


def set_parameter(sim, key: str, value: float) -> None:
    """Set the continuation parameter ``key`` (one of PARAMETERS) of ``sim`` to ``value``."""
    component, field = PARAMETERS[key]
    model = getattr(sim.components, component)
    model.params = model.params.model_copy(update={field: float(value)})


def get_parameter(sim, key: str) -> float:
    component, field = PARAMETERS[key]
    return float(getattr(getattr(sim.components, component).params, field))


class SteadySystem:
    """G(x) of ``sim`` with the frozen modes pinned at ``start`` (see the module doc)."""

    def __init__(self, sim, start: np.ndarray):
        self.sim, self.start = sim, np.array(start, dtype=float)
        self.volume0 = sim.initial.volume
        disc = sim.discretisation
        self.shape, self.electric = disc.shape_slice, disc.electric_slice
        self.projectors = disc.frozen_modes()
        self.evaluations = 0

    def rate(self, state: np.ndarray, filtered: bool = False) -> np.ndarray:
        """The node velocity in the frame of the interface."""
        self.evaluations += 1
        raw = self.sim.evaluate(state, filtered=filtered).rate
        return frame_rate(self.sim, state, raw)[0]

    def constraints(self, state: np.ndarray) -> np.ndarray:
        geometry, _ = self.sim.unpack(state)
        extra = np.array([geometry.centroid_y, geometry.volume / self.volume0 - 1.0])
        if self.projectors is not None:
            frozen = self.projectors[0]
            extra = np.concatenate([extra, frozen @ (state[self.shape] - self.start[self.shape])])
        return extra

    def residual_from_rate(self, state: np.ndarray, rate: np.ndarray) -> np.ndarray:
        if self.projectors is not None:
            rate = np.concatenate([self.projectors[1] @ rate[self.shape], rate[self.electric]])
        return np.append(rate, self.constraints(state))

    def residual(self, state: np.ndarray) -> np.ndarray:
        """G(x): free-mode frame rate, then the constraints."""
        return self.residual_from_rate(state, self.rate(state))

    def jacobian(self, state: np.ndarray, residual: bool = True,
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """Forward-difference Jacobians at ``state``: (G_x, A, G) with A = d(frame rate)/dx
        (one right-hand side per unknown; at a mirror-symmetric state one per mirror pair at
        the state made exactly symmetric, ehdframe.numerics.mirror) and G at ``state``
        (None with ``residual=False``: a caller that has it saves the mirrored Jacobian a
        right-hand side)."""
        point, mirror = symmetric_point(self.sim.state_mirror, state)
        rate_at_point = self.rate(point)
        g0 = None
        if residual:
            rate0 = rate_at_point if mirror is None else self.rate(state)
            g0 = self.residual_from_rate(state, rate0)

        def column(j: int) -> np.ndarray:
            h = FD_STEP * max(1.0, abs(point[j]))
            moved = point.copy()
            moved[j] += h
            return (self.rate(moved) - rate_at_point) / h

        a = jacobian_columns(column, point, rate_at_point, mirror)
        rows = a if self.projectors is None else np.vstack(
            [self.projectors[1] @ a[self.shape], a[self.electric]])
        return np.vstack([rows, self.constraint_jacobian(state)]), a, g0

    def constraint_jacobian(self, state: np.ndarray) -> np.ndarray:
        """Forward differences of the constraint rows (geometry only: no right-hand side)."""
        c0 = self.constraints(state)
        rows = np.empty((c0.size, state.size))
        for j in range(state.size):
            h = FD_STEP * max(1.0, abs(state[j]))
            moved = state.copy()
            moved[j] += h
            rows[:, j] = (self.constraints(moved) - c0) / h
        return rows

    def constrained_basis(self, state: np.ndarray) -> np.ndarray:
        """Orthonormal basis Q of T (null space of the constraint rows' Jacobian)."""
        rows = self.constraint_jacobian(state)
        if self.projectors is None:  # no filter: remove the grid-scale (Nyquist) modes
            rows = np.vstack([rows, self.grid_modes(state.size)])
        return null_space(rows, rcond=1e-9)

    def grid_modes(self, size: int) -> np.ndarray:
        """The highest cosine mode of y, (-1)^j, and the highest sine mode of the interior r,
        sin(j (N - 1) pi / N), as rows over the state (unknowns [y; interior r; ...])."""
        n = self.sim.spectral.n
        j = np.arange(n + 1)
        rows = np.zeros((2, size))
        rows[0, :n + 1] = (-1.0) ** j
        rows[1, n + 1:2 * n] = np.sin(j[1:-1] * (n - 1) * np.pi / n)
        return rows / np.linalg.norm(rows, axis=1, keepdims=True)

    def growth_rates(self, state: np.ndarray, rate_jacobian: np.ndarray) -> np.ndarray:
        """Eigenvalues of Q^T A Q, sorted by decreasing real part."""
        q = self.constrained_basis(state)
        eig = np.linalg.eigvals(q.T @ rate_jacobian @ q)
        return eig[np.argsort(-eig.real)]
