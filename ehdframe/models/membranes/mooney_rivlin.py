"""Mooney-Rivlin law for a thin incompressible sheet (strain softening).

Green & Adkins (1960), Large Elastic Deformations; membrane form as in Barthes-Biesel, Diaz &
Dhenin (2002), J. Fluid Mech. 460, 211.  The 3-D incompressible Mooney-Rivlin solid with the
thickness stretch 1/(ls lp) eliminated gives, per unit reference area,

    W   = (G_MR/2) [ alpha (ls^2 + lp^2 + 1/(ls lp)^2 - 3)
                   + (1 - alpha) (1/ls^2 + 1/lp^2 + (ls lp)^2 - 3) ],
    T_s = (1/lp) dW/dls = (G_MR/(ls lp)) (ls^2 - 1/(ls lp)^2) [alpha + lp^2 (1 - alpha)],
    T_phi: swap ls and lp.

(Check: dW/dls = G_MR [alpha (ls - 1/(ls^3 lp^2)) + (1 - alpha)(ls lp^2 - 1/ls^3)]
 = G_MR (ls - 1/(ls^3 lp^2)) [alpha + (1 - alpha) lp^2].)  alpha = 1 is the neo-Hookean law.
Linearised, for every alpha: T_s = G_MR (4 e_s + 2 e_phi), hence E_s = 3 G_MR and nu_s = 1/2.
Scaled by E_s: G_MR/E_s = 1/3.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np
from pydantic import Field

from ehdframe import hookimpl
from ehdframe.interfaces import Params
from ehdframe.models.membranes._common import (MOONEY_RIVLIN_SHEAR_MODULUS,
                                               IsotropicMembraneLaw, as_stretches)


class MooneyRivlinParams(Params):
    """Parameters of the Mooney-Rivlin law."""

    alpha: float = Field(
        1.0, ge=0.0, le=1.0,
        description="Nonlinearity parameter alpha (dimensionless, in [0, 1]): weight of the "
                    "first invariant; alpha = 1 is neo-Hookean, alpha = 0 the second-invariant "
                    "(strain-hardening in biaxial stretch) limit. Small-strain nu_s = 1/2 for "
                    "all alpha.")


def mooney_rivlin_energy(ls, lp, alpha: float) -> np.ndarray:
    """W / E_s of the Mooney-Rivlin membrane (G_MR = E_s/3)."""
    ls, lp = as_stretches(ls, lp)
    j2 = (ls * lp) ** 2
    first = ls**2 + lp**2 + 1.0 / j2 - 3.0
    second = 1.0 / ls**2 + 1.0 / lp**2 + j2 - 3.0
    return 0.5 * MOONEY_RIVLIN_SHEAR_MODULUS * (alpha * first + (1.0 - alpha) * second)


def mooney_rivlin_tension(li, lj, alpha: float) -> np.ndarray:
    """T_i / E_s = (G_MR/(li lj)) (li^2 - 1/(li lj)^2) [alpha + lj^2 (1 - alpha)]."""
    j = li * lj
    return (MOONEY_RIVLIN_SHEAR_MODULUS / j * (li**2 - 1.0 / j**2)
            * (alpha + lj**2 * (1.0 - alpha)))


class MooneyRivlin(IsotropicMembraneLaw):
    """Mooney-Rivlin membrane (Green & Adkins 1960), tensions scaled by E_s = 3 G_MR."""

    name: ClassVar[str] = "mooney_rivlin"
    description: ClassVar[str] = (
        "Mooney-Rivlin membrane (Green & Adkins 1960), strain softening for alpha = 1; "
        "T_s = (G_MR/(ls lp))(ls^2 - 1/(ls lp)^2)[alpha + lp^2 (1-alpha)], E_s = 3 G_MR, "
        "nu_s = 1/2.")
    Params: ClassVar[type[Params]] = MooneyRivlinParams

    def energy(self, ls, lp) -> np.ndarray:
        return mooney_rivlin_energy(ls, lp, self.params.alpha)

    def principal_tension(self, li, lj) -> np.ndarray:
        return mooney_rivlin_tension(li, lj, self.params.alpha)


@hookimpl
def ehdframe_register_membrane_laws():
    return [MooneyRivlin]
