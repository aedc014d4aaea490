"""No applied field: no field solve, no Maxwell traction."""

from __future__ import annotations

import numpy as np

from ehdframe import hookimpl
from ehdframe.interfaces import ElectricResult, ElectrostaticsModel


class NoField(ElectrostaticsModel):
    """No electric field (E0 = 0)."""

    name = "none"
    description = "No applied electric field: nothing is solved."
    needs_field_solve = False

    def initial_state(self, geometry) -> np.ndarray:
        return np.zeros((0, geometry.n + 1))

    def evaluate(self, geometry, operators, state) -> ElectricResult:
        zero = np.zeros(geometry.n + 1)
        return ElectricResult(zero, zero, zero, zero, zero, zero, zero,
                              np.zeros((0, geometry.n + 1)))


@hookimpl
def ehdframe_register_electrostatics():
    return [NoField]
