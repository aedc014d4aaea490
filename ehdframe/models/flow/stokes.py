"""Stokes flow: interfacial velocity from the boundary-integral equation (NUMERICS.md §5).

u(x0) = (1/(4 pi (1 + lambda))) Int G(x0, x) . f(x) dS(x)
        + ((1 - lambda)/(1 + lambda)) (double layer),     G = I/r + x x/r^3,
with f the traction the interface exerts on the fluids (velocity in units of stress scale
times a / mu).  At lambda = 1 the double layer vanishes and is never assembled (Rallison &
Acrivos 1978; Pozrikidis 1992 ch. 5).
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ehdframe import hookimpl
from ehdframe.errors import ConfigError
from ehdframe.interfaces import FlowSolver, Params


class StokesParams(Params):
    viscosity_ratio: float = Field(
        1.0, ge=0.0, le=1e4, allow_inf_nan=False,
        description="Viscosity ratio lambda = mu_i / mu_e; dimensionless, 0 <= lambda <= 1e4.")


class StokesFlow(FlowSolver):
    """Single-layer (lambda = 1) boundary-integral Stokes solver."""

    name = "stokes"
    description = "Boundary-integral Stokes flow; double layer only when viscosity_ratio != 1."
    Params = StokesParams

    def __init__(self, params=None):
        super().__init__(params)
        if self.params.viscosity_ratio != 1.0:
            raise ConfigError("fluid.viscosity_ratio: "
                              f"{self.params.viscosity_ratio} is not supported yet; allowed: 1.0 "
                              "(the double layer for lambda != 1 is not implemented)")

    def velocity(self, geometry, operators, f_n, f_t):
        g = geometry
        f_y = f_n * g.n_y + f_t * g.t_y
        f_r = f_n * g.n_r + f_t * g.t_r
        lam = self.params.viscosity_ratio
        u = operators.stokes_single @ np.concatenate([f_y, f_r]) / (4.0 * np.pi * (1.0 + lam))
        n1 = g.n + 1
        u_y, u_r = u[:n1], u[n1:]
        u_r[[0, -1]] = 0.0
        return u_y, u_r


@hookimpl
def ehdframe_register_flow_solvers():
    return [StokesFlow]
