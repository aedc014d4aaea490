"""Simplified electrostatic model, SEM (Das & Thaokar appendix; Schwan 1957; Grosse & Schwan
1992): the fluids' displacement currents are dropped,
    sigma_r E_n,i = E_n,e = C_m dphi_m/dt + G_m phi_m.
At fixed phi_m the field follows from the transmission problem with conduction-current
continuity; on a sphere phi_m = (3/2)(1 - exp(-t/t_cap)) cos theta, t_cap = C_m (1/2 + 1/sigma_r)
for G_m = 0.  Initial condition phi_m = 0.
"""

from __future__ import annotations

import numpy as np

from ehdframe import hookimpl
from ehdframe.interfaces import ElectrostaticsModel
from ehdframe.models.electrostatics._common import (MembraneModelParams, pack_result,
                                                    relabel_rate)


class Sem(ElectrostaticsModel):
    """Capacitive membrane without the fluids' displacement currents."""

    name = "sem"
    description = "Simplified electrostatic model: capacitor membrane, no fluid displacement currents."
    Params = MembraneModelParams
    state_names = ("phi_m",)
    mirror_signs = {"phi_m": -1}

    def initial_state(self, geometry) -> np.ndarray:
        return np.zeros((1, geometry.n + 1))

    def evaluate(self, geometry, operators, state):
        p = self.params
        phi_m = state[0]
        field = operators.transmission(p.sigma_r).fields(phi_m=phi_m,
                                                         amplitude=self.field_amplitude)
        dphi = (field.e_n_out - p.g_m * phi_m) / p.c_m
        return pack_result(field, p.ca, p.eps_r, phi_m, dphi[None, :])


    def transport(self, geometry, state, u_n, u_t, v_t):
        """phi_m belongs to membrane material points: relabelled at sliding nodes (vesicles)."""
        return relabel_rate(geometry, state[0], u_t, v_t)[None, :]


@hookimpl
def ehdframe_register_electrostatics():
    return [Sem]
