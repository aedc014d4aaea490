"""Taylor–Melcher leaky dielectric interface (Melcher & Taylor 1969; Saville 1997).

Free charge q = E_n,e - eps_r E_n,i; charge conservation dq/dt = sigma_r E_n,i - E_n,e (time
in units of t_e = eps_e eps0 / sigma_e).  With ``charge_relaxation: false`` the charge is
quasi-static, sigma_r E_n,i = E_n,e.  With relaxation on a moving interface the charge is
also convected and diluted by the flow (surface conservation law, e.g. Stone 1990; Lanauze,
Walker & Khair, J. Fluid Mech. 774, 2015); at nodes moving with tangential velocity v_t:
    dq/dt = sigma_r E_n,i - E_n,e - (1/r) d(r q u_t)/ds - q (K_s + K_phi) u_n + v_t dq/ds.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ehdframe import hookimpl
from ehdframe.interfaces import ElectrostaticsModel, Params
from ehdframe.models.electrostatics._common import (ConductivityRatio, ElectricCapillary,
                                                    PermittivityRatio, pack_result,
                                                    surface_charge_transport)


class LeakyDielectricParams(Params):
    ca: ElectricCapillary
    sigma_r: ConductivityRatio
    eps_r: PermittivityRatio
    charge_relaxation: bool = Field(
        False, description="Integrate dq/dt = sigma_r E_n,i - E_n,e from an uncharged interface "
                           "(true) or use the quasi-static limit sigma_r E_n,i = E_n,e (false).")
    charge_convection: bool = Field(
        True, description="With charge_relaxation: convect and dilute the surface charge with "
                          "the interfacial flow (false: the charge stays on the nodes).")


class LeakyDielectric(ElectrostaticsModel):
    """Leaky dielectric fluids; steady small-Ca drop deformation: Taylor (1966)."""

    name = "leaky_dielectric"
    description = "Taylor–Melcher leaky dielectric (quasi-static charge or charge relaxation)."
    Params = LeakyDielectricParams
    snapshot_fields = {"charge": "interfacial free charge q = E_n,out - eps_r E_n,in, "
                                 "eps_e eps0 E_0"}

    mirror_signs = {"charge": -1}

    @property
    def state_names(self) -> tuple[str, ...]:
        return ("charge",) if self.params.charge_relaxation else ()

    def initial_state(self, geometry) -> np.ndarray:
        return np.zeros((len(self.state_names), geometry.n + 1))

    def evaluate(self, geometry, operators, state):
        p = self.params
        if not p.charge_relaxation:
            field = operators.transmission(p.sigma_r).fields(amplitude=self.field_amplitude)
            charge = field.e_n_out - p.eps_r * field.e_n_in
            return pack_result(field, p.ca, p.eps_r, None, np.zeros((0, geometry.n + 1)),
                               charge=charge)
        charge = state[0]
        field = operators.transmission(p.eps_r).fields(flux_jump=charge,
                                                        amplitude=self.field_amplitude)
        rate = p.sigma_r * field.e_n_in - field.e_n_out
        return pack_result(field, p.ca, p.eps_r, None, rate[None, :], charge=charge)


    def transport(self, geometry, state, u_n, u_t, v_t):
        p = self.params
        if not (p.charge_relaxation and p.charge_convection):
            return None
        return surface_charge_transport(geometry, state[0], u_n, u_t, v_t)[None, :]


@hookimpl
def ehdframe_register_electrostatics():
    return [LeakyDielectric]
