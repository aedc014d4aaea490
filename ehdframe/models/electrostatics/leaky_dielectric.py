"""Taylor–Melcher leaky dielectric interface (Melcher & Taylor 1969; Saville 1997).

Free charge q = E_n,e - eps_r E_n,i; charge conservation dq/dt = sigma_r E_n,i - E_n,e (time
in units of t_e = eps_e eps0 / sigma_e).  With ``charge_relaxation: false`` the charge is
quasi-static, sigma_r E_n,i = E_n,e.  With relaxation the charge is carried by the nodes;
surface convection and dilation of the charge on a moving interface are not included yet.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ehdframe import hookimpl
from ehdframe.interfaces import ElectrostaticsModel, Params
from ehdframe.models.electrostatics._common import (ConductivityRatio, ElectricCapillary,
                                                    PermittivityRatio, pack_result)


class LeakyDielectricParams(Params):
    ca: ElectricCapillary
    sigma_r: ConductivityRatio
    eps_r: PermittivityRatio
    charge_relaxation: bool = Field(
        False, description="Integrate dq/dt = sigma_r E_n,i - E_n,e from an uncharged interface "
                           "(true) or use the quasi-static limit sigma_r E_n,i = E_n,e (false).")


class LeakyDielectric(ElectrostaticsModel):
    """Leaky dielectric fluids; steady small-Ca drop deformation: Taylor (1966)."""

    name = "leaky_dielectric"
    description = "Taylor–Melcher leaky dielectric (quasi-static charge or charge relaxation)."
    Params = LeakyDielectricParams

    @property
    def state_names(self) -> tuple[str, ...]:
        return ("charge",) if self.params.charge_relaxation else ()

    def initial_state(self, geometry) -> np.ndarray:
        return np.zeros((len(self.state_names), geometry.n + 1))

    def evaluate(self, geometry, operators, state):
        p = self.params
        if not p.charge_relaxation:
            field = operators.transmission(p.sigma_r).fields()
            charge = field.e_n_out - p.eps_r * field.e_n_in
            return pack_result(field, p.ca, p.eps_r, None, np.zeros((0, geometry.n + 1)),
                               charge=charge)
        charge = state[0]
        field = operators.transmission(p.eps_r).fields(flux_jump=charge)
        rate = p.sigma_r * field.e_n_in - field.e_n_out
        return pack_result(field, p.ca, p.eps_r, None, rate[None, :], charge=charge)


@hookimpl
def ehdframe_register_electrostatics():
    return [LeakyDielectric]
