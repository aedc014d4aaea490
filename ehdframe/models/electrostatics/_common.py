"""Parameters shared by the electrostatics models, and the packing of their results."""

from __future__ import annotations

from typing import Annotated

import numpy as np
from pydantic import Field

from ehdframe.interfaces import ElectricResult, Params
from ehdframe.numerics.laplace import SurfaceField, maxwell_traction

ElectricCapillary = Annotated[float, Field(
    0.25, ge=0.0, le=1e4, allow_inf_nan=False,
    description="Electric capillary number Ca = a eps_e eps0 E0^2 / (restoring modulus: gamma "
                "for drops, E_s for capsules); dimensionless, 0 <= Ca <= 1e4.")]
ConductivityRatio = Annotated[float, Field(
    1.0, gt=0.0, le=1e6, allow_inf_nan=False,
    description="Conductivity ratio sigma_r = sigma_i / sigma_e (inner over outer); "
                "dimensionless, 0 < sigma_r <= 1e6.")]
PermittivityRatio = Annotated[float, Field(
    1.0, gt=0.0, le=1e6, allow_inf_nan=False,
    description="Permittivity ratio eps_r = eps_i / eps_e (inner over outer); "
                "dimensionless, 0 < eps_r <= 1e6.")]
MembraneCapacitance = Annotated[float, Field(
    50.0, gt=0.0, le=1e8, allow_inf_nan=False,
    description="Membrane capacitance C_m = a C_m~ / (eps_e eps0); dimensionless, "
                "0 < C_m <= 1e8.")]
MembraneConductance = Annotated[float, Field(
    0.0, ge=0.0, le=1e8, allow_inf_nan=False,
    description="Membrane conductance G_m = a G_m~ / sigma_e; dimensionless, 0 <= G_m <= 1e8.")]


class MembraneModelParams(Params):
    """Parameters of the capacitive-membrane models (capacitor, sem)."""

    ca: ElectricCapillary
    sigma_r: ConductivityRatio
    eps_r: PermittivityRatio
    c_m: MembraneCapacitance
    g_m: MembraneConductance


def surface_charge_transport(geometry, q, u_n, u_t, v_t):
    """Convection and dilation of a surface density q on the moving interface, at nodes moving
    tangentially with v_t (Stone 1990): -(1/r) d(r q u_t)/ds - q (K_s + K_phi) u_n + v_t dq/ds;
    at material nodes (v_t = u_t) this is -q div_s u."""
    g = geometry
    flux = g.divide_by_r(g.spectral.d_even @ (g.r * q * u_t)) / g.metric
    return -flux - q * 2.0 * g.mean_curvature * u_n + v_t * g.d_ds(q, "even")


def relabel_rate(geometry, f, u_t, v_t):
    """(v_t - u_t) df/ds: rate of a material field at nodes that slide along the membrane with
    v_t relative to its material velocity u_t (zero for capsules, whose nodes are material)."""
    return (v_t - u_t) * geometry.d_ds(f, "even")


def pack_result(field: SurfaceField, ca: float, eps_r: float, phi_m: np.ndarray | None,
                dstate_dt: np.ndarray, **extra) -> ElectricResult:
    """ElectricResult with the Maxwell traction of ``field``."""
    tau_n, tau_t = maxwell_traction(field, ca, eps_r)
    if phi_m is None:
        phi_m = np.zeros_like(field.phi_in)
    return ElectricResult(phi_m=phi_m, e_n_in=field.e_n_in, e_n_out=field.e_n_out,
                          e_t_in=field.e_t_in, e_t_out=field.e_t_out, tau_n=tau_n, tau_t=tau_t,
                          dstate_dt=dstate_dt, extra=extra)
