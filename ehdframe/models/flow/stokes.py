"""Stokes flow: interfacial velocity from the boundary-integral equation (docs/theory.md §5).

u(x0) = (1/(4 pi (1 + lambda))) Int G(x0, x) . f(x) dS(x) + kappa K[u](x0),
kappa = (1 - lambda)/(1 + lambda),   K[u] = (1/(4 pi)) PV Int u . T . n dS,
plus 2 u_inf / (1 + lambda) for an imposed flow (``flow.imposed``, an ImposedFlow plugin bound
with ``bind_imposed``),
G = I/r + X X/r^3, T = -6 X X X/r^5, X = x - x0, with f the traction the interface exerts on
the fluids (velocity in units of stress scale times a / mu).  Signs fixed by checks: on a
sphere K[U] = -U for a translation and K[n] = n for the expansion mode, so rigid motions
become free as lambda -> inf and the volume mode as lambda -> 0; the latter is removed by
Wielandt deflation, adding kappa n <u . n>/A, which vanishes for the (volume-conserving)
solution (Rallison & Acrivos 1978; Pozrikidis 1992 ch. 5 and §6.3).  At lambda = 1 the double
layer vanishes and is never assembled.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ehdframe import hookimpl
from ehdframe.interfaces import FlowSolver, Params, PreparedFlow
from ehdframe.numerics.dense import lu_factor, lu_solve


class StokesParams(Params):
    viscosity_ratio: float = Field(
        1.0, ge=0.0, le=1e4, allow_inf_nan=False,
        description="Viscosity ratio lambda = mu_i / mu_e; dimensionless, 0 <= lambda <= 1e4.")


class PreparedStokes(PreparedFlow):
    """The Stokes solver on one shape: the single layer scaled once and, at lambda != 1, the
    LU factorisation of the second-kind system I - kappa K + kappa n <n . >/A."""

    def __init__(self, params: StokesParams, geometry, operators, imposed=None):
        super().__init__(geometry)
        g, lam = geometry, params.viscosity_ratio
        self.params, self.operators, self.imposed_flow = params, operators, imposed
        self.centre = imposed.centre(geometry) if imposed is not None else 0.0
        self.single = operators.stokes_single / (4.0 * np.pi * (1.0 + lam))
        self.system = None
        if lam != 1.0:
            kappa = (1.0 - lam) / (1.0 + lam)
            normal = np.concatenate([g.n_y, g.n_r])
            flux_row = 2 * np.pi * np.tile(g.spectral.odd_weights * g.r * g.metric, 2) * normal
            system = (np.eye(2 * (g.n + 1)) - kappa * operators.stokes_double
                      + kappa * np.outer(normal, flux_row) / g.area)
            self.system = lu_factor(system)

    def imposed(self, y, r) -> np.ndarray:
        """[u_y; u_r] of the imposed far-field flow at points (y, r) (1-D), centred as the
        imposed flow centres itself on this shape."""
        if self.imposed_flow is None:
            return np.zeros(2 * np.size(y))
        return np.concatenate(self.imposed_flow.velocity(y - self.centre, r))

    def velocity(self, f_n, f_t):
        g = self.geometry
        f_y = f_n * g.n_y + f_t * g.t_y
        f_r = f_n * g.n_r + f_t * g.t_r
        lam = self.params.viscosity_ratio
        u = self.single @ np.concatenate([f_y, f_r])
        if self.imposed_flow is not None:
            # the undisturbed flow enters the interfacial equation as 2 u_inf / (1 + lambda)
            u = u + (2.0 / (1.0 + lam)) * self.imposed(g.y, g.r)
        if self.system is not None:
            u = lu_solve(self.system, u)
        n1 = g.n + 1
        u_y, u_r = u[:n1], u[n1:]
        u_r[[0, -1]] = 0.0
        return u_y, u_r

    def velocity_matrix(self, f_n, f_t):
        """Columns [u_y; u_r] of the traction columns (f_n, f_t) without the imposed flow:
        one product with the scaled single layer and, at lambda != 1, one LU solve."""
        g = self.geometry
        f_n, f_t = np.asarray(f_n, dtype=float), np.asarray(f_t, dtype=float)
        traction = np.vstack([f_n * g.n_y[:, None] + f_t * g.t_y[:, None],
                              f_n * g.n_r[:, None] + f_t * g.t_r[:, None]])
        u = self.single @ traction
        if self.system is not None:
            u = lu_solve(self.system, u)
        u[[g.n + 1, 2 * g.n + 1]] = 0.0
        return u

    def field_velocity(self, y, r, f_n, f_t):
        """u(x) = u_inf(x) + the single layer of an equivalent density q reproducing the
        interface's disturbance velocity u - u_inf: inside and outside, the flow is fixed by
        its (continuous) interface velocity, so one single layer represents both for any
        viscosity ratio (Pozrikidis 1992, section 4.1); at lambda = 1, q = f."""
        from ehdframe.numerics.flowfield import FlowField

        g = self.geometry
        y, r = np.asarray(y, dtype=float), np.asarray(r, dtype=float)
        if self.system is None:  # lambda = 1: u = u_inf + (1/(8 pi)) Int G f dS
            field = FlowField(g, f_n, f_t)
        else:
            u_y, u_r = self.velocity(f_n, f_t)
            u_inf = self.imposed(g.y, g.r)
            d_y, d_r = u_y - u_inf[:g.n + 1], u_r - u_inf[g.n + 1:]
            field = FlowField.from_surface_velocity(g, d_y * g.n_y + d_r * g.n_r,
                                                    d_y * g.t_y + d_r * g.t_r)
        v_y, v_r = field.velocity(y, r)
        inf = self.imposed(y.ravel(), r.ravel())
        return v_y + inf[:y.size].reshape(y.shape), v_r + inf[y.size:].reshape(y.shape)


class StokesFlow(FlowSolver):
    """Boundary-integral Stokes solver (single layer; double layer at lambda != 1)."""

    name = "stokes"
    description = "Boundary-integral Stokes flow; double layer only when viscosity_ratio != 1."
    Params = StokesParams
    uses_single_layer = True

    @property
    def prepares_by_assembly(self) -> bool:
        """Viscosity ratio 1: the single layer only (else the double layer's system)."""
        return self.params.viscosity_ratio == 1.0

    def prepare(self, geometry, operators) -> PreparedStokes:
        return PreparedStokes(self.params, geometry, operators, self.imposed)


@hookimpl
def ehdframe_register_flow_solvers():
    return [StokesFlow]
