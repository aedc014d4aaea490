"""Boundary-integral operators on the current shape, as matrices acting on nodal values.

One :class:`BoundaryOperators` is built per shape (per right-hand-side evaluation).  The
geometry at the quadrature points and the elliptic integrals of every (target, quadrature
point) pair are computed once and shared by the Laplace single and double layers and the
Stokeslet; each operator is assembled only when a model asks for it.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

from ehdframe.numerics.dense import block_2x2
from ehdframe.numerics.geometry import Geometry
from ehdframe.numerics.quadrature import TargetQuadrature, mirrored_assembly, mirrored_values
from ehdframe.numerics.ring_kernels import RingPairs
from ehdframe.numerics.taylor import taylor_differences, taylor_rows
from ehdframe.numerics.paper_quadrature import ring_stresslet_closed


#: pairs with 1 - m = d^2 / P^2 at least this take the closed-form ring stresslet of the
#: cosine moments I_5l (paper_quadrature.ring_stresslet_closed), the others the closed form of
#: the sin^2(phi/2) moments (stresslet.ring_stresslet_moments); both share the single layer's
#: elliptic integrals.  The first form's cancellation grows like eps / (1 - m), the second's
#: like eps (s / B)^3 as m -> 0 (B = 2 r r0); at 1 - m = 0.01 both lose less than ~10 eps.
#: About 37 % of the pairs (tanh-sinh points clustered at the target) are below it.
STRESSLET_CLOSED_FORM = 0.01


def _point_geometry(quadrature, y, r, y_a, r_a):
    """(y, r, n_y, n_r, weights x metric) at the quadrature points."""
    metric = np.sqrt(y_a * y_a + r_a * r_a)  # O(1) values: no need for hypot's scaling
    return y, r, r_a / metric, -y_a / metric, quadrature.weights * metric


class SingleAndDoubleLayers:
    """The Laplace single and double layers and the Stokeslet as matrices, given the ring
    pairs (``pairs``), the source normals (``_quad_geometry``, items 2-3) and the assembly
    ``_assemble(kernels, parity)`` (named kernels -> matrices, in order) of the class that mixes this in (one shape's operators,
    or one surface's layers at another surface's nodes)."""

    #: set by :meth:`expect_stokes`: the Laplace layers and the Stokeslet are assembled together
    _bundled_layers = False

    def expect_stokes(self) -> None:
        """Declare that the Stokeslet will be asked for on this shape as well as the Laplace
        layers: the first of them then assembles both, the even-parity kernels (Laplace single
        and double, Stokeslet yy and ry) in one batched product, so the interpolation tensor
        is read once for the four (at N = 32 its stored half is 1.1 MB per parity).  No
        effect once either was assembled."""
        if "_laplace" not in self.__dict__ and "stokes_single" not in self.__dict__:
            self._bundled_layers = True

    def _layer_matrices(self, laplace: bool, stokes: bool) -> dict[str, np.ndarray]:
        """The matrices of the Laplace layers ("single", "double") and/or of the Stokeslet
        ("yy", "ry", "yr", "rr"), the even-parity ones in one batched product."""
        p = self.pairs
        even, odd = {}, {}
        if laplace:
            _, _, n_y, n_r, _ = self._quad_geometry
            even.update(single=p.laplace_single, double=p.laplace_double(n_y, n_r))
        if stokes:
            m_yy, m_yr, m_ry, m_rr = p.stokeslet
            even.update(yy=m_yy, ry=m_ry)
            odd.update(yr=m_yr, rr=m_rr)
        out = dict(zip(even, self._assemble(even, "even")))
        if odd:
            out.update(zip(odd, self._assemble(odd, "odd")))
        return out

    @staticmethod
    def _stokes_block(m: dict[str, np.ndarray]) -> np.ndarray:
        return block_2x2(m["yy"], m["yr"], m["ry"], m["rr"])

    @cached_property
    def _both_layers(self) -> tuple[list[np.ndarray], np.ndarray]:
        """(Laplace layers, Stokeslet block) assembled together."""
        m = self._layer_matrices(laplace=True, stokes=True)
        return [m["single"], m["double"]], self._stokes_block(m)

    @cached_property
    def _laplace(self) -> list[np.ndarray]:
        """Both Laplace layers, assembled together (every field model uses both)."""
        if self._bundled_layers:
            return self._both_layers[0]
        m = self._layer_matrices(laplace=True, stokes=False)
        return [m["single"], m["double"]]

    @property
    def laplace_single(self) -> np.ndarray:
        """S[sigma](x_i) = Int sigma(x) / (4 pi |x - x_i|) dS(x)."""
        return self._laplace[0]

    @property
    def laplace_double(self) -> np.ndarray:
        """D[mu](x_i) = PV Int mu(x) n(x) . grad_x (1/(4 pi |x - x_i|)) dS(x) (-1/2 for mu = 1)."""
        return self._laplace[1]

    @cached_property
    def stokes_single(self) -> np.ndarray:
        """Block matrix [[Syy, Syr], [Sry, Srr]] with u = S @ [f_y, f_r] / (8 pi):
        u(x_i) = (1/(8 pi)) Int G(x_i, x) f(x) dS(x), G = I/|x| + x x/|x|^3."""
        if self._bundled_layers:
            return self._both_layers[1]
        return self._stokes_block(self._layer_matrices(laplace=False, stokes=True))

    def transmission(self, a_in: float, a_out: float = 1.0):
        """The electrostatic transmission solver of a shape's operators for this flux ratio
        (cached: its LU factorisation is shared by every solve on the shape, e.g. Jacobian
        columns)."""
        from ehdframe.numerics.laplace import TransmissionSolver

        cache = self.__dict__.setdefault("_transmission", {})
        key = (float(a_in), float(a_out))
        if key not in cache:
            cache[key] = TransmissionSolver(self, a_in, a_out)
        return cache[key]


class BoundaryOperators(SingleAndDoubleLayers):
    """Laplace and Stokes ring-kernel operators for a :class:`Geometry`."""

    def __init__(self, geometry: Geometry, quadrature: TargetQuadrature):
        self.geometry = geometry
        self.quadrature = quadrature

    @cached_property
    def _quad_geometry(self):
        g, q = self.geometry, self.quadrature
        if q.mirrored:
            y, r_a = mirrored_values(q, "even", [g.y, g.r_a])
            r, y_a = mirrored_values(q, "odd", [g.r, g.y_a])
            return _point_geometry(q, y, r, y_a, r_a)
        shape = q.points.shape
        even_t, odd_t = q.interp_flat_t("even"), q.interp_flat_t("odd")
        if even_t is not None and odd_t is not None:
            y, r_a = np.stack([g.y, g.r_a]) @ even_t
            r, y_a = np.stack([g.r, g.y_a]) @ odd_t
        else:
            y, r_a = (q.interp_even.reshape(-1, g.n + 1) @ np.stack([g.y, g.r_a], 1)).T
            r, y_a = (q.interp_odd.reshape(-1, g.n + 1) @ np.stack([g.r, g.y_a], 1)).T
        return _point_geometry(q, *(a.reshape(shape) for a in (y, r, y_a, r_a)))

    @cached_property
    def pairs(self) -> RingPairs:
        g, q = self.geometry, self.quadrature
        y, r, *_ = self._quad_geometry
        # contiguous copies, not broadcast views: the kernels' near/far masks gather from them
        y0, r0 = np.empty_like(y), np.empty_like(y)
        y0[...], r0[...] = g.y[:, None], g.r[:, None]
        yh, dr = y - y0, r - r0
        rows = taylor_rows(q, g.spectral, "even")
        yh[rows[0], rows[1]] = taylor_differences(rows, g.y)
        rows = taylor_rows(q, g.spectral, "odd")
        dr[rows[0], rows[1]] = taylor_differences(rows, g.r)
        return RingPairs(y0, r0, y0 + yh, r0 + dr, yh=yh, dr=dr)

    def _assemble(self, kernels: dict[str, np.ndarray], parity: str) -> list[np.ndarray]:
        """Matrices A_k[i, j] = sum_q w_iq k(i, q) L_j(alpha_iq) for several kernels k at once
        (one batched matrix product per target: (kernels x Q) @ (Q x N+1); for a mirrored
        rule per pair of mirror targets,
        :func:`~ehdframe.numerics.quadrature.mirrored_assembly`)."""
        weights = self._quad_geometry[4]
        if self.quadrature.mirrored:
            return mirrored_assembly(self.quadrature.half(parity), list(kernels.values()),
                                     weights)
        interp = self.quadrature.interp_even if parity == "even" else self.quadrature.interp_odd
        stacked = np.empty((weights.shape[0], len(kernels), weights.shape[1]))
        for row, kernel in enumerate(kernels.values()):
            np.multiply(kernel, weights, out=stacked[:, row, :])
        return list(np.matmul(stacked, interp).transpose(1, 0, 2))

    @cached_property
    def stokes_double(self) -> np.ndarray:
        """Block matrix K with K @ [u_y, u_r] = (1/(4 pi)) PV Int u . T . n dS,
        T_ijk = -6 X_i X_j X_k / |X|^5, X = x - x_target, n outward (the kernel is only
        log-singular on the surface after the azimuthal integration, so the PV integral is the
        plain integral).  Assembled only on request (viscosity ratio != 1)."""
        p = self.pairs
        _, _, n_y, n_r, _ = self._quad_geometry
        near = p.d2 < STRESSLET_CLOSED_FORM * p.p2
        with np.errstate(divide="ignore", invalid="ignore"):
            # near pairs have m -> 1, so they are all off the axis
            q_yy, q_yr, q_ry, q_rr = ring_stresslet_closed(p, n_y, n_r, near=near)
        a_yy, a_ry = self._assemble({"yy": q_yy, "ry": q_ry}, "even")
        a_yr, a_rr = self._assemble({"yr": q_yr, "rr": q_rr}, "odd")
        return block_2x2(a_yy, a_yr, a_ry, a_rr) / (4 * np.pi)
