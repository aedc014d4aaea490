"""Neo-Hookean membrane: the alpha = 1 member of the Mooney-Rivlin family (strain softening).

Green & Adkins (1960); Barthes-Biesel, Diaz & Dhenin (2002), J. Fluid Mech. 460, 211.  For a
thin incompressible neo-Hookean sheet, per unit reference area,

    W   = (G_MR/2) (ls^2 + lp^2 + 1/(ls lp)^2 - 3),
    T_s = (1/lp) dW/dls = (G_MR/(ls lp)) (ls^2 - 1/(ls lp)^2),
    T_phi: swap ls and lp.

Linearised: T_s = G_MR (4 e_s + 2 e_phi), so E_s = 3 G_MR and nu_s = 1/2.  Scaled by E_s,
G_MR/E_s = 1/3.  No parameters: use ``mooney_rivlin`` for alpha < 1.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from ehdframe import hookimpl
from ehdframe.interfaces import Params
from ehdframe.models.membranes._common import IsotropicMembraneLaw
from ehdframe.models.membranes.mooney_rivlin import (mooney_rivlin_energy,
                                                     mooney_rivlin_tension)


class NeoHookeanParams(Params):
    """The neo-Hookean law has no parameters (stresses are scaled by E_s = 3 G_MR)."""


class NeoHookean(IsotropicMembraneLaw):
    """Neo-Hookean membrane (Mooney-Rivlin with alpha = 1), tensions scaled by E_s."""

    name: ClassVar[str] = "neo_hookean"
    description: ClassVar[str] = (
        "Neo-Hookean membrane (Mooney-Rivlin, alpha = 1; Green & Adkins 1960), strain "
        "softening; T_s = (G_MR/(ls lp))(ls^2 - 1/(ls lp)^2), E_s = 3 G_MR, nu_s = 1/2.")
    Params: ClassVar[type[Params]] = NeoHookeanParams

    def energy(self, ls, lp) -> np.ndarray:
        """W / E_s = (1/6) (ls^2 + lp^2 + 1/(ls lp)^2 - 3)."""
        return mooney_rivlin_energy(ls, lp, 1.0)

    def principal_tension(self, li, lj) -> np.ndarray:
        """T_i / E_s = (1/(3 li lj)) (li^2 - 1/(li lj)^2)."""
        return mooney_rivlin_tension(li, lj, 1.0)


@hookimpl
def ehdframe_register_membrane_laws():
    return [NeoHookean]
