"""Electrostatic transmission problem on an axisymmetric interface (docs/theory.md §2).

Green's identities for each fluid (the paper's formulation; only weakly singular kernels),
    (1/2) phi_i = S[psi_i] - D[phi_i],     (1/2) phi_e = phi_inf - S[psi_e] + D[phi_e],
with psi = dphi/dn = -E_n, phi_inf = -E y (E = E(t)/E_0, the waveform's amplitude), and the two interface conditions
    phi_i - phi_e = phi_m,                 a_i psi_i = a_e psi_e + h,
where (a_i, a_e, h) = (eps_r, 1, q) prescribes the free charge q = E_n,e - eps_r E_n,i and
(sigma_r, 1, 0) the continuity of the conduction current.  Eliminating phi_i and psi_i leaves
a 2(N+1) system for (phi_e, psi_e), factorised once per shape and flux ratio.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np

from ehdframe.numerics.dense import block_2x2, lu_factor, lu_solve
from ehdframe.numerics.operators import BoundaryOperators


@dataclass
class SurfaceField:
    """Potentials and fields on both sides of the interface (nodal arrays)."""

    phi_in: np.ndarray
    phi_out: np.ndarray
    e_n_in: np.ndarray
    e_n_out: np.ndarray
    e_t_in: np.ndarray
    e_t_out: np.ndarray

    @property
    def free_charge(self) -> np.ndarray:
        return self.e_n_out - self.e_n_in  # times eps ratio applied by callers


class TransmissionSolver:
    """Solves the transmission problem for a given flux ratio a_e / a_i at fixed shape."""

    def __init__(self, operators: BoundaryOperators, a_in: float, a_out: float = 1.0):
        # the operators cache this solver: hold them weakly (no reference cycle)
        self.geometry, self._operators = operators.geometry, weakref.ref(operators)
        self.a_in, self.a_out = float(a_in), float(a_out)
        S, D = operators.laplace_single, operators.laplace_double
        eye = np.eye(S.shape[0])
        self._half_plus_d = 0.5 * eye + D
        self._s = S
        matrix = block_2x2(self._half_plus_d, -(self.a_out / self.a_in) * S, 0.5 * eye - D, S)
        self._lu = lu_factor(matrix)

    @property
    def operators(self) -> BoundaryOperators | None:
        """The operators this solver was built from (None once they are freed)."""
        return self._operators()

    def _rhs(self, phi_m, flux_jump, forcing: float):
        n1 = self._s.shape[0]
        top = np.zeros(n1)
        if phi_m is not None:
            top -= self._half_plus_d @ phi_m
        if flux_jump is not None:
            top += (self._s @ flux_jump) / self.a_in
        bottom = -float(forcing) * self.geometry.y
        return np.concatenate([top, bottom])

    def solve_exterior(self, phi_m=None, flux_jump=None, forcing: float = 1.0):
        """(phi_e, psi_e) for the given jumps in the applied potential -forcing * y
        (``forcing``: E/E_0; False or 0: the response to the jumps alone, linear in them)."""
        sol = lu_solve(self._lu, self._rhs(phi_m, flux_jump, forcing))
        n1 = self._s.shape[0]
        return sol[:n1], sol[n1:]

    def response_matrix(self, which: str) -> np.ndarray:
        """d psi_e / d(phi_m) (``which="phi_m"``) or d psi_e / d(flux jump) as a matrix
        (cached)."""
        cache = self.__dict__.setdefault("_responses", {})
        if which not in cache:
            cache[which] = self._response(which)
        return cache[which]

    def _response(self, which: str) -> np.ndarray:
        n1 = self._s.shape[0]
        rhs_top = -self._half_plus_d if which == "phi_m" else self._s / self.a_in
        rhs = np.vstack([rhs_top, np.zeros((n1, n1))])
        return lu_solve(self._lu, rhs)[n1:]

    def fields(self, phi_m=None, flux_jump=None, amplitude: float = 1.0) -> SurfaceField:
        """Surface potentials and normal/tangential fields on both sides in the applied
        potential -amplitude * y."""
        g = self.geometry
        phi_e, psi_e = self.solve_exterior(phi_m, flux_jump, amplitude)
        phi_i = phi_e + (phi_m if phi_m is not None else 0.0)
        jump = flux_jump if flux_jump is not None else 0.0
        psi_i = (self.a_out * psi_e + jump) / self.a_in
        return SurfaceField(phi_in=phi_i, phi_out=phi_e, e_n_in=-psi_i, e_n_out=-psi_e,
                            e_t_in=-g.d_ds(phi_i, "even"), e_t_out=-g.d_ds(phi_e, "even"))


def maxwell_traction(field: SurfaceField, ca: float, eps_r: float):
    """tau_n = (Ca/2)[(E_n,e^2 - E_t,e^2) - eps_r (E_n,i^2 - E_t,i^2)],
    tau_t = Ca (E_n,e E_t,e - eps_r E_n,i E_t,i) (force per area on the fluids)."""
    tau_n = 0.5 * ca * ((field.e_n_out**2 - field.e_t_out**2)
                        - eps_r * (field.e_n_in**2 - field.e_t_in**2))
    tau_t = ca * (field.e_n_out * field.e_t_out - eps_r * field.e_n_in * field.e_t_in)
    return tau_n, tau_t
