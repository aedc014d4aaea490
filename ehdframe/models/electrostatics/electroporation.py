r"""Electroporating membrane: the capacitor model (BEM-CM) with the asymptotic pore model of
DeBruin & Krassowska (1999, Biophys. J. 77: 1213) at every node.

Pore density N (per membrane area), in SI,
    dN/dt = alpha exp((V_m/V_ep)^2) (1 - (N/N_0) exp(-q (V_m/V_ep)^2)),   N(0) = N_0,
so N stays at its equilibrium N_0 without a transmembrane potential V_m and rises steeply above
about 1 V.  The membrane conductance grows with the pores,
    G_m(N) = G_0 + N g_p,   g_p = sigma_p pi r_p^2 / (h + pi r_p / 2)
(a cylindrical pore of radius r_p through a membrane of thickness h with its access
resistance; Hille's formula as used by Neu & Krassowska 1999 and Krassowska & Filev 2007).
alpha, V_ep, N_0, q, r_p and h are DeBruin & Krassowska's; the linear pore conductance (they use
a nonlinear pore current) and sigma_p are choices of this model (documented in the Params).
Parameter sources (checked against the published set as reproduced in open electroporation
codes; docs/waveforms.md has the table): alpha = 1e9 m^-2 s^-1, V_ep = 0.258 V,
N_0 = 1.5e9 m^-2, q = (r_m / r*)^2 = (0.8 nm / 0.51 nm)^2 = 2.46, r_p = 0.76 nm (the pore
radius of their pore current) and h = 5 nm are DeBruin & Krassowska's (1999); sigma_p = 1.3 S/m
is not from that paper as far as could be checked (their pore current has its own form) and is
a choice of this model.
Nondimensionalisation: V_m = phi_m E_0 a, t = t / t_e, G_m = G~ a / sigma_e; the state stores
n = N / N_0.  With a ``units`` block the three scales (E_0 a, t_e, sigma_e / a) are taken from
it; without one from the Params (SI defaults: a = 10 um, E_0 = 1e5 V/m, sigma_e = 0.1 S/m,
eps_e = 80).
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import Field

from ehdframe import hookimpl
from ehdframe.models.electrostatics._common import relabel_rate
from ehdframe.models.electrostatics.capacitor import Capacitor, CapacitorParams

#: the largest exponent (V_m/V_ep)^2 evaluated (V_m ~ 7 V): beyond it the rate is capped
MAX_EXPONENT = 700.0


class ElectroporationParams(CapacitorParams):
    alpha: float = Field(1e9, gt=0.0, le=1e20, description=(
        "Pore creation rate density alpha, m^-2 s^-1 (DeBruin & Krassowska 1999: 1e9)."))
    v_ep: float = Field(0.258, gt=0.0, le=10.0, description=(
        "Characteristic voltage of electroporation V_ep, V (DeBruin & Krassowska: 0.258)."))
    n0: float = Field(1.5e9, gt=0.0, le=1e20, description=(
        "Equilibrium pore density at V_m = 0, N_0, m^-2 (DeBruin & Krassowska: 1.5e9)."))
    q: float = Field(2.46, gt=0.0, le=100.0, description=(
        "q = (r_m / r*)^2, r_m = 0.8 nm, r* = 0.51 nm (DeBruin & Krassowska: 2.46); "
        "dimensionless."))
    pore_radius: float = Field(0.76e-9, gt=0.0, le=1e-6, description=(
        "Pore radius r_p, m (DeBruin & Krassowska: 0.76 nm, the radius in their pore "
        "current)."))
    pore_conductivity: float = Field(1.3, gt=0.0, le=1e3, description=(
        "Conductivity of the solution in a pore sigma_p, S/m (a choice of this model: 1.3; "
        "not found in DeBruin & Krassowska 1999)."))
    membrane_thickness: float = Field(5e-9, gt=0.0, le=1e-6, description=(
        "Membrane thickness h, m (DeBruin & Krassowska: 5 nm)."))
    voltage_scale: float = Field(1.0, gt=0.0, le=1e6, description=(
        "E_0 a in V, the unit of phi_m (without a units block; default 1e5 V/m x 10 um)."))
    time_scale: float = Field(80 * 8.8541878128e-12 / 0.1, gt=0.0, le=1e3, description=(
        "t_e = eps_e eps0 / sigma_e in s (without a units block; default eps_e = 80, "
        "sigma_e = 0.1 S/m: 7.08e-9 s)."))
    conductance_scale: float = Field(0.1 / 1e-5, gt=0.0, le=1e12, description=(
        "sigma_e / a in S/m^2, the unit of G_m (without a units block; default 1e4)."))


class Electroporation(Capacitor):
    """Capacitor membrane whose conductance rises with the pore density (DeBruin &
    Krassowska 1999)."""

    name = "electroporation"
    description = ("Capacitor membrane with the asymptotic pore model of DeBruin & Krassowska "
                   "(1999): pore density per node, conductance rising with it.")
    Params = ElectroporationParams
    state_names = ("phi_m", "charge", "pore_density")
    #: the pores open with phi_m^2: their density is even in the field
    mirror_signs = {"phi_m": -1, "charge": -1, "pore_density": 1}
    snapshot_fields = {**Capacitor.snapshot_fields,
                       "pore_density": "pore density N / N_0 (N_0 = field.params.n0, m^-2)"}

    def __init__(self, params=None):
        super().__init__(params)
        self.scales = (self.params.voltage_scale, self.params.time_scale,
                       self.params.conductance_scale)

    def bind_units(self, units) -> None:
        """Take E_0 a, t_e and sigma_e / a from the ``units`` block."""
        from ehdframe.config.units import charge_relaxation_time

        self.scales = (units.field_strength * units.radius, charge_relaxation_time(units),
                       units.conductivity_out / units.radius)

    def pore_conductance(self) -> float:
        """Conductance of N_0 pores per area, g_p N_0, in units of sigma_e / a."""
        p = self.params
        g_p = p.pore_conductivity * math.pi * p.pore_radius**2 / (
            p.membrane_thickness + 0.5 * math.pi * p.pore_radius)
        return g_p * p.n0 / self.scales[2]

    def pore_rate(self, phi_m, density):
        """d(N/N_0)/dt per t_e."""
        p = self.params
        v2 = np.minimum((phi_m * self.scales[0] / p.v_ep) ** 2, MAX_EXPONENT)
        return (p.alpha * self.scales[1] / p.n0) * (np.exp(v2) - density
                                                     * np.exp((1.0 - p.q) * v2))

    def initial_state(self, geometry):
        state = np.zeros((3, geometry.n + 1))
        state[2] = 1.0
        return state

    def conductance(self, state):
        return self.params.g_m + self.pore_conductance() * state[2]

    def evaluate(self, geometry, operators, state):
        result = super().evaluate(geometry, operators, state)
        rate = self.pore_rate(state[0], state[2])
        result.dstate_dt = np.vstack([result.dstate_dt, rate[None, :]])
        result.extra["pore_density"] = state[2]
        return result

    def transport(self, geometry, state, u_n, u_t, v_t):
        rate = np.empty_like(state)
        rate[:2] = super().transport(geometry, state[:2], u_n, u_t, v_t)
        rate[2] = relabel_rate(geometry, state[2], u_t, v_t)
        return rate


@hookimpl
def ehdframe_register_electrostatics():
    return [Electroporation]
