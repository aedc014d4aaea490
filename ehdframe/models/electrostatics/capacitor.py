"""Capacitor membrane model, BEM-CM (Das & Thaokar; DeBruin & Krassowska 1999).

State: transmembrane potential phi_m = phi_i - phi_e and free charge q = E_n,e - eps_r E_n,i.
Current continuity sigma_r E_n,i + eps_r dE_n,i/dt = E_n,e + dE_n,e/dt = C_m dphi_m/dt + G_m phi_m
gives, with the difference of its two sides, dq/dt = sigma_r E_n,i - E_n,e; and since at fixed
shape E_n,e = -(A phi_m + B q) + E(t) e_0 is linear in the state and the applied field E(t)/E_0
(e_0: E_n,e of the unit field with phi_m = q = 0),
    (C_m I + A) dphi_m/dt = E_n,e - B dq/dt - G_m phi_m + (dE/dt) e_0.
A jump of E (a pulse edge of zero rise, the switch-on at t = 0) leaves the state continuous.
d/dt is taken at the material points and the linear maps A, B at the current shape (the
shape's own rate of change is left out of dE_n/dt, as in the paper).  Initial condition:
uncharged membrane, phi_m = 0, q = 0 (with eps_r = 1, E_n,i = E_n,e = cos theta).
With ``charge_convection`` (default) the free charge q, carried by the material points, is
also diluted as the membrane stretches, dq/dt += -q div_s u, so the total charge stays zero
(without it an asymmetric capsule gains a net charge, measured -9e-4 by t = 1; the paper does
not state the term).  phi_m is a potential difference and has no such term.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ehdframe import hookimpl
from ehdframe.interfaces import ElectrostaticsModel
from ehdframe.numerics.dense import lu_factor, lu_solve
from ehdframe.models.electrostatics._common import (MembraneModelParams, pack_result,
                                                    relabel_rate, surface_charge_transport)


class CapacitorParams(MembraneModelParams):
    charge_convection: bool = Field(
        True, description="Dilute the membrane's free charge with the surface stretching "
                          "(-q div_s u at the material points); false: the paper's form.")


class Capacitor(ElectrostaticsModel):
    """Capacitive membrane with the fluids' displacement currents (BEM-CM)."""

    name = "capacitor"
    description = "Capacitor membrane model with fluid displacement currents (BEM-CM)."
    Params = CapacitorParams
    state_names = ("phi_m", "charge")
    mirror_signs = {"phi_m": -1, "charge": -1}
    snapshot_fields = {"charge": "interfacial free charge q = E_n,out - eps_r E_n,in, "
                                 "eps_e eps0 E_0"}

    def initial_state(self, geometry) -> np.ndarray:
        return np.zeros((2, geometry.n + 1))

    def evaluate(self, geometry, operators, state):
        p = self.params
        phi_m, charge = state[0], state[1]
        solver = operators.transmission(p.eps_r)
        field = solver.fields(phi_m=phi_m, flux_jump=charge,
                              amplitude=self.field_amplitude)
        dq = p.sigma_r * field.e_n_in - field.e_n_out
        b_mat = solver.response_matrix("flux")
        source = field.e_n_out - b_mat @ dq - self.conductance(state) * phi_m
        if self.field_rate != 0.0:  # displacement current of the applied field itself
            source = source + self.field_rate * solver.fields().e_n_out
        dphi = lu_solve(self._charging_lu(solver), source)
        return pack_result(field, p.ca, p.eps_r, phi_m, np.stack([dphi, dq]), charge=charge)

    def _charging_lu(self, solver):
        """LU factors of C_m I + A (A = d E_n,e / d phi_m), cached on the shape's transmission
        solver with the C_m they were built for (the factorisation np.linalg.solve, LAPACK's gesv,
        would compute on every call)."""
        cache = solver.__dict__.setdefault("_charging_lu", {})
        c_m = float(self.params.c_m)
        if c_m not in cache:
            a_mat = solver.response_matrix("phi_m")
            cache[c_m] = lu_factor(c_m * np.eye(a_mat.shape[0]) + a_mat)
        return cache[c_m]

    def conductance(self, state):
        """Membrane conductance G_m per node (constant here; electroporation: G_m(N))."""
        return self.params.g_m

    def transport(self, geometry, state, u_n, u_t, v_t):
        """phi_m and q belong to membrane material points: relabelled at sliding nodes
        (vesicles), and q diluted by stretching when charge_convection is on."""
        rate = np.empty_like(state)
        rate[0] = relabel_rate(geometry, state[0], u_t, v_t)
        if self.params.charge_convection:
            rate[1] = surface_charge_transport(geometry, state[1], u_n, u_t, v_t)
        else:
            rate[1] = relabel_rate(geometry, state[1], u_t, v_t)
        return rate


@hookimpl
def ehdframe_register_electrostatics():
    return [Capacitor]
