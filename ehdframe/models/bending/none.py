"""No bending resistance: the scene skips bending entirely."""

from __future__ import annotations

import numpy as np

from ehdframe import hookimpl
from ehdframe.interfaces import BendingModel


class NoBending(BendingModel):
    """kappa_b = 0: no bending traction, no fourth derivatives computed."""

    name = "none"
    description = "No bending resistance."
    active = False

    def traction(self, geometry):
        zero = np.zeros(geometry.n + 1)
        return zero, zero


@hookimpl
def ehdframe_register_bending_models():
    return [NoBending]
