"""Linear (Hookean) membrane with Poisson ratio nu_s, for small-deformation checks.

Classical 2-D linear elasticity (plane stress of a thin sheet; e.g. Green & Adkins 1960 for the
finite-strain setting, Barthes-Biesel, Diaz & Dhenin 2002 for its use as the small-strain limit
of capsule laws).  What is linear, exactly: with the engineering (Biot) strains e_i = l_i - 1,

    W   = (E_s / (2 (1 - nu^2))) (e_s^2 + e_phi^2 + 2 nu e_s e_phi),
    N_s = dW/dls = (E_s / (1 - nu^2)) (e_s + nu e_phi)      (nominal / first Piola-Kirchhoff
                                                             tension, per reference length),
    T_s = (1/lp) dW/dls = N_s / lp                           (Cauchy tension, per deformed length),
    T_phi: swap s and phi.

The nominal tensions N_i are exactly linear in e_i; the Cauchy tensions agree with the textbook
law T_s = (E_s/(1-nu^2))(e_s + nu e_phi) to first order in the strains.  (A Cauchy tension
exactly linear in e_i is not hyperelastic unless nu = 1/2, since
d(lp T_s)/dlp - d(ls T_phi)/dls = (1 - 2 nu)(ls - lp) / (1 - nu^2).)  Uniaxial tension gives
e_phi = -nu e_s exactly, E_s = 1 (scaled) and Poisson ratio nu at small strain.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np
from pydantic import Field

from ehdframe import hookimpl
from ehdframe.interfaces import Params
from ehdframe.models.membranes._common import IsotropicMembraneLaw, as_stretches


class HookeanParams(Params):
    """Parameters of the linear membrane law."""

    poisson_ratio: float = Field(
        0.5, gt=-1.0, lt=1.0,
        description="Surface Poisson ratio nu_s (dimensionless, in (-1, 1)); 1/2 matches the "
                    "small-strain limit of Skalak (C = 1) and neo-Hookean membranes, 0 gives "
                    "uncoupled principal directions.")


class Hookean(IsotropicMembraneLaw):
    """Linear membrane: nominal tensions linear in engineering strains, scaled by E_s."""

    name: ClassVar[str] = "hookean"
    description: ClassVar[str] = (
        "Linear (Hookean) membrane for small-deformation checks; W = (E_s/(2(1-nu^2)))"
        "(e_s^2 + e_phi^2 + 2 nu e_s e_phi) with e_i = l_i - 1, T_s = (E_s/(1-nu^2))"
        "(e_s + nu e_phi)/lp.")
    Params: ClassVar[type[Params]] = HookeanParams

    @property
    def plane_stress_modulus(self) -> float:
        """E_s / (1 - nu^2), scaled by E_s."""
        return 1.0 / (1.0 - self.params.poisson_ratio**2)

    def energy(self, ls, lp) -> np.ndarray:
        """W / E_s = (e_s^2 + e_phi^2 + 2 nu e_s e_phi) / (2 (1 - nu^2))."""
        ls, lp = as_stretches(ls, lp)
        es, ep = ls - 1.0, lp - 1.0
        nu = self.params.poisson_ratio
        return 0.5 * self.plane_stress_modulus * (es**2 + ep**2 + 2.0 * nu * es * ep)

    def principal_tension(self, li, lj) -> np.ndarray:
        """T_i / E_s = (e_i + nu e_j) / ((1 - nu^2) lj)."""
        nu = self.params.poisson_ratio
        return self.plane_stress_modulus * ((li - 1.0) + nu * (lj - 1.0)) / lj


@hookimpl
def ehdframe_register_membrane_laws():
    return [Hookean]
