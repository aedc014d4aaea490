"""Helfrich bending with zero spontaneous curvature (Helfrich 1973; Zhong-can & Helfrich 1989).

Energy (kappa_b/2) Int (2H)^2 dS; traction on the fluids (Das & Thaokar, with H > 0 on a sphere)
    f_b = kappa_b [2 Lap_s H + 4 H (H^2 - K_G)] n,   K_G = K_s K_phi,
    Lap_s H = (1/(r |x'|)) d/dalpha ((r/|x'|) dH/dalpha),
with spectral derivatives (fourth derivatives of position).  The sign is fixed by the checks
in tests/unit/test_bending.py: no force on a sphere, and a bump r = 1 + eps P_l is pushed
back by f_n = -kappa_b (l-1) l (l+1) (l+2) eps P_l (linearised; 24 eps P_2 for l = 2).
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ehdframe import hookimpl
from ehdframe.interfaces import BendingModel, Params


class HelfrichParams(Params):
    kappa_b: float = Field(0.001, ge=0.0, le=1e3, allow_inf_nan=False,
                           description="Bending modulus kappa_b / (a^2 E_s) for capsules "
                                       "(kappa_b / (a^2 gamma) for drops); dimensionless, "
                                       "0 <= kappa_b <= 1e3.")


def laplace_beltrami(geometry, f: np.ndarray) -> np.ndarray:
    """Surface Laplacian of an even nodal field (exact L'Hopital limit at the poles)."""
    g = geometry
    flux = g.r * (g.spectral.d_even @ f) / g.metric  # even
    return g.divide_by_r(g.spectral.d_even @ flux, parity="odd") / g.metric


class Helfrich(BendingModel):
    """Helfrich bending rigidity."""

    name = "helfrich"
    description = "Helfrich bending, zero spontaneous curvature (bending.kappa_b)."
    Params = HelfrichParams

    def traction(self, geometry):
        g = geometry
        h = g.mean_curvature
        gauss = g.curvature_s * g.curvature_phi
        f_n = self.params.kappa_b * (2.0 * laplace_beltrami(g, h) + 4.0 * h * (h**2 - gauss))
        return f_n, np.zeros_like(f_n)


@hookimpl
def ehdframe_register_bending_models():
    return [Helfrich]
