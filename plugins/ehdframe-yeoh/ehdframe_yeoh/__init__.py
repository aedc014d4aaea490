"""ehdframe-yeoh: a Yeoh-type membrane law as an example ehdframe plugin.

Yeoh (1993), Rubber Chem. Technol. 66, 754, proposed for incompressible rubber the strain
energy W3 = C10 (I1 - 3) + C20 (I1 - 3)^2 + C30 (I1 - 3)^3.  For a thin sheet of reference
thickness h (Green & Adkins 1960) the thickness stretch is 1/(ls lp), so

    I1 - 3 = x = ls^2 + lp^2 + 1/(ls lp)^2 - 3   (x >= 0, x = 0 only at ls = lp = 1),

and per unit reference area W = h W3.  Its first term is the neo-Hookean membrane with
G = 2 h C10, whose small-strain surface Young modulus is E_s = 3 G = 6 h C10 (Poisson ratio
1/2); the higher terms are O(strain^4) and change neither.  Scaled by E_s, with c2 = C20/C10
and c3 = C30/C10,

    W / E_s = (1/6) [x + c2 x^2 + c3 x^3],
    T_s = (1/lp) dW/dls = (2 W'(x) / (ls lp)) (ls^2 - 1/(ls lp)^2),
    W'(x) = (1/6) (1 + 2 c2 x + 3 c3 x^2),       T_phi: swap ls and lp.

c2 = c3 = 0 is the neo-Hookean law (strain softening); c2, c3 > 0 harden the membrane at large
strains, like Skalak's law.  The law is physically admissible (W' > 0 for every x >= 0) when
c3 >= 0 and either c2 >= 0 or c2^2 < 3 c3; ``YeohParams`` enforces this.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np
from pydantic import Field, model_validator

from ehdframe import hookimpl
from ehdframe.interfaces import MembraneLaw, Params

__version__ = "0.1.0"


class YeohParams(Params):
    """Parameters of the Yeoh membrane law (both dimensionless)."""

    c2: float = Field(
        0.1, ge=-10.0, le=100.0,
        description="Quadratic coefficient c2 = C20/C10 (dimensionless, in [-10, 100]; "
                    "negative values need c2^2 < 3 c3): strain hardening of the membrane at "
                    "moderate strains; 0 with c3 = 0 gives the neo-Hookean law.")
    c3: float = Field(
        0.0, ge=0.0, le=100.0,
        description="Cubic coefficient c3 = C30/C10 (dimensionless, in [0, 100]): strain "
                    "hardening at large strains.")

    @model_validator(mode="after")
    def _admissible(self):
        if self.c2 < 0.0 and self.c2**2 >= 3.0 * self.c3:
            raise ValueError(f"c2 = {self.c2} < 0 requires c2^2 < 3 c3 (c3 = {self.c3}), "
                             "else dW/dI1 changes sign at large strain")
        return self


class Yeoh(MembraneLaw):
    """Yeoh-type membrane, W/E_s = (x + c2 x^2 + c3 x^3)/6 with x = I1 - 3."""

    name: ClassVar[str] = "yeoh"
    description: ClassVar[str] = (
        "Yeoh-type thin incompressible sheet (plugin ehdframe-yeoh): W = (E_s/6)(x + c2 x^2 + "
        "c3 x^3), x = ls^2 + lp^2 + 1/(ls lp)^2 - 3; neo-Hookean for c2 = c3 = 0; nu_s = 1/2.")
    Params: ClassVar[type[Params]] = YeohParams

    def _x(self, ls, lp):
        return ls**2 + lp**2 + 1.0 / (ls * lp) ** 2 - 3.0

    def _dw_dx(self, x):
        return (1.0 + 2.0 * self.params.c2 * x + 3.0 * self.params.c3 * x**2) / 6.0

    def energy(self, ls, lp) -> np.ndarray:
        ls, lp = np.broadcast_arrays(np.asarray(ls, float), np.asarray(lp, float))
        x = self._x(ls, lp)
        return (x + self.params.c2 * x**2 + self.params.c3 * x**3) / 6.0

    def tensions(self, ls, lp) -> tuple[np.ndarray, np.ndarray]:
        ls, lp = np.broadcast_arrays(np.asarray(ls, float), np.asarray(lp, float))
        j = ls * lp
        k = 2.0 * self._dw_dx(self._x(ls, lp)) / j
        return k * (ls**2 - 1.0 / j**2), k * (lp**2 - 1.0 / j**2)


@hookimpl
def ehdframe_register_membrane_laws():
    return [Yeoh]
