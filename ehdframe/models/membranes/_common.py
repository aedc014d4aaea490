"""Shared helpers of the built-in membrane laws.

All built-in laws are isotropic: the strain energy is symmetric, W(ls, lp) = W(lp, ls), and the
two principal tensions come from one function of the ordered pair of stretches,

    T_s = t(ls, lp),   T_phi = t(lp, ls),   t(li, lj) = (1/lj) dW/dli,

so a law only implements :meth:`IsotropicMembraneLaw.principal_tension` and
:meth:`~ehdframe.interfaces.MembraneLaw.energy`.  Stretches are converted to float arrays and
broadcast against each other; results have the broadcast shape (0-d for scalar input).
"""

from __future__ import annotations

from abc import abstractmethod

import numpy as np

from ehdframe.interfaces import MembraneLaw

__all__ = ["IsotropicMembraneLaw", "MOONEY_RIVLIN_SHEAR_MODULUS", "as_stretches",
           "skalak_shear_modulus"]


def as_stretches(ls, lp) -> tuple[np.ndarray, np.ndarray]:
    """Float arrays of the meridional and azimuthal stretches, broadcast to a common shape."""
    ls, lp = np.broadcast_arrays(np.asarray(ls, dtype=float), np.asarray(lp, dtype=float))
    return ls, lp


def skalak_shear_modulus(area_parameter: float) -> float:
    """G_SK / E_s = (1 + C) / (2 (1 + 2 C)) (small-strain link, Barthes-Biesel et al. 2002)."""
    c = float(area_parameter)
    return (1.0 + c) / (2.0 * (1.0 + 2.0 * c))


#: G_MR / E_s for the Mooney-Rivlin family (E_s = 3 G_MR, any alpha).
MOONEY_RIVLIN_SHEAR_MODULUS = 1.0 / 3.0


class IsotropicMembraneLaw(MembraneLaw):
    """Isotropic hyperelastic membrane law: tensions from one ordered-pair function."""

    @abstractmethod
    def principal_tension(self, li: np.ndarray, lj: np.ndarray) -> np.ndarray:
        """Cauchy tension in principal direction i, (1/lj) dW/dli, scaled by E_s."""

    def tensions(self, ls, lp) -> tuple[np.ndarray, np.ndarray]:
        """(T_s, T_phi) = (t(ls, lp), t(lp, ls)), scaled by E_s."""
        ls, lp = as_stretches(ls, lp)
        return self.principal_tension(ls, lp), self.principal_tension(lp, ls)
