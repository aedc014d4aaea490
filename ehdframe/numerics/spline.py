"""Cubic-spline representation of an axisymmetric meridian (the seed paper's discretisation).

Same nodes and parity conventions as :mod:`ehdframe.numerics.spectral`: alpha_j = pi j / N,
j = 0..N, y and scalar fields even, r and radial components odd under alpha -> -alpha.  A field
is the periodic cubic spline of its parity extension to the 2N-point grid of period 2 pi, which
imposes the pole conditions (odd: f = f'' = 0; even: f' = f''' = 0) as in Pozrikidis'
axisymmetric boundary-element codes (Pozrikidis 1992, §7; "A Practical Guide to Boundary
Element Methods", 2002, ch. 6).  On the uniform periodic grid, spacing h, the nodal second
derivatives M and first derivatives f' of the spline solve (de Boor, "A Practical Guide to
Splines", ch. IV)
    M_{j-1} + 4 M_j + M_{j+1} = 6 (f_{j-1} - 2 f_j + f_{j+1}) / h^2,
    f'_{j-1} + 4 f'_j + f'_{j+1} = 3 (f_{j+1} - f_{j-1}) / h,
and on [alpha_j, alpha_j + h], t = (alpha - alpha_j)/h, s = 1 - t,
    S = f_j + t (f_{j+1} - f_j) - (h^2/6) t s [(1 + s) M_j + (1 + t) M_{j+1}].
Symbols (Fourier mode k, x = k h): f' is exact to -k x^4/180, so applying ``d_even``/``d_odd``
twice (what :class:`~ehdframe.numerics.geometry.Geometry` does) gives f'' to O(h^4), whereas the
spline's own nodal M is only O(h^2) (symbol -k^2 (1 + x^2/12)): Geometry's curvatures keep the
fourth-order derivative.  There is no filter (the paper has none): ``filter_matrix`` is the
identity.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

from ehdframe.numerics.spectral import SpectralMeridian

#: Gauss–Legendre points per element of the arc-length integrals (the paper rule's 16)
ARC_GAUSS = 16


def _quadratic_roots(a: float, b: float, c: float) -> list[float]:
    """Real roots of a t^2 + b t + c (the cancellation-free form q = -(b + sign(b) sqrt(D))/2,
    roots q/a and c/q); a linear or constant polynomial gives its root or none."""
    if a == 0.0:
        return [-c / b] if b != 0.0 else []
    disc = b * b - 4.0 * a * c
    if disc < 0.0:
        return []
    q = -0.5 * (b + np.copysign(np.sqrt(disc), b))
    return [q / a] + ([c / q] if q != 0.0 else [])


def _circulant(first_row_entries: dict[int, float], size: int) -> np.ndarray:
    mat = np.zeros((size, size))
    idx = np.arange(size)
    for shift, value in first_row_entries.items():
        mat[idx, (idx + shift) % size] += value
    return mat


class SplineMeridian(SpectralMeridian):
    """Periodic cubic spline of the parity extension; the public interface of
    :class:`~ehdframe.numerics.spectral.SpectralMeridian`.  Inherited: the parity extensions,
    ``d_even``/``d_odd`` (built on this class's periodic derivative), ``fine_interpolation``
    (built on its ``interpolation``) and the DCT/DST ``modal_matrix``/``mode_numbers`` (nodal
    transforms, not interpolants)."""

    def __init__(self, n: int):
        if n < 4:
            raise ValueError(f"SplineMeridian: n = {n}, need n >= 4 intervals")
        super().__init__(n)
        self.h = np.pi / n

    # -- periodic spline on the 2N grid -------------------------------------------------------
    @cached_property
    def _second(self) -> np.ndarray:
        """(2N, 2N): periodic values -> the spline's nodal second derivatives M."""
        size, h = 2 * self.n, self.h
        tri = _circulant({-1: 1.0, 0: 4.0, 1: 1.0}, size)
        lap = _circulant({-1: 1.0, 0: -2.0, 1: 1.0}, size) * (6.0 / h**2)
        return np.linalg.solve(tri, lap)

    @cached_property
    def _periodic_derivative(self) -> np.ndarray:
        size, h = 2 * self.n, self.h
        tri = _circulant({-1: 1.0, 0: 4.0, 1: 1.0}, size)
        cen = _circulant({-1: -1.0, 1: 1.0}, size) * (3.0 / h)
        return np.linalg.solve(tri, cen)

    def _ext(self, parity: str) -> np.ndarray:
        return self._extend_even if parity == "even" else self._extend_odd

    def local_rows(self, element: np.ndarray, t: np.ndarray, parity: str,
                   derivative: bool = False, s: np.ndarray | None = None) -> np.ndarray:
        """Rows mapping nodal values to S(alpha_j + t h) - f_j (``derivative``: to S'),
        j = ``element`` (any integers, taken modulo 2N), t in [0, 1]; shape t.shape + (N+1,).
        Given ``s`` = 1 - t (exactly), the rows give S - f_j+1 instead; either difference is
        formed without cancellation (t s factors), for points next to a node."""
        size, h = 2 * self.n, self.h
        j = np.asarray(element) % size
        jp = (j + 1) % size
        t = np.asarray(t, dtype=float)
        from_right = s is not None
        s = 1.0 - t if s is None else np.asarray(s, dtype=float)
        eye = np.eye(size)
        m_j, m_jp = self._second[j], self._second[jp]
        if derivative:
            rows = ((eye[jp] - eye[j]) / h
                    + (h / 6.0) * ((1.0 - 3.0 * s**2)[..., None] * m_j
                                   + (3.0 * t**2 - 1.0)[..., None] * m_jp))
        else:
            ts = (t * s)[..., None]
            lead = -s if from_right else t
            rows = (lead[..., None] * (eye[jp] - eye[j])
                    - (h**2 / 6.0) * ts * ((1.0 + s)[..., None] * m_j
                                           + (1.0 + t)[..., None] * m_jp))
        return rows @ self._ext(parity)

    def _locate(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        u = np.asarray(x, dtype=float) / self.h
        j = np.clip(np.floor(u), -2 * self.n, 2 * self.n - 1).astype(int)
        return j, u - j

    # -- public interface ---------------------------------------------------------------------
    def second_derivative(self, parity: str) -> np.ndarray:
        """The spline's own nodal second derivatives M (O(h^2); see the module docstring)."""
        return (self._second @ self._ext(parity))[: self.n + 1]

    def interpolation(self, x: np.ndarray, parity: str) -> np.ndarray:
        """Matrix mapping nodal values to the spline at x (shape x.shape + (N+1,))."""
        j, t = self._locate(x)
        base = self._ext(parity)[j % (2 * self.n)]
        return base + self.local_rows(j, t, parity)

    def derivative_interpolation(self, x: np.ndarray, parity: str) -> np.ndarray:
        """Matrix mapping nodal values to the spline's derivative dS/dalpha at x."""
        j, t = self._locate(x)
        return self.local_rows(j, t, parity, derivative=True)

    def _refined_maximum(self, values: np.ndarray, parity: str, start: float,
                         h: float) -> float:
        """The spline's maximum on [start - h, start + h] (within [0, pi]), in closed form: on
        each element it meets, S is a cubic in t and dS/dalpha = 0 is the quadratic
        3 (M_j+1 - M_j) t^2 + 6 M_j t - (2 M_j + M_j+1) + 6 (f_j+1 - f_j) / h_e^2 = 0
        (h_e the node spacing); S at its roots in the window and at the window's ends."""
        f = self._ext(parity) @ values
        second = self._second @ f
        size, spacing = 2 * self.n, self.h
        lo, hi = max(start - h, 0.0), min(start + h, np.pi)
        best = -np.inf
        first = min(int(np.floor(lo / spacing)), self.n - 1)
        last = min(int(np.floor(hi / spacing)), self.n - 1)
        for j in range(first, last + 1):
            f_j, f_jp = f[j], f[(j + 1) % size]
            m_j, m_jp = second[j], second[(j + 1) % size]
            t_lo = max((lo - j * spacing) / spacing, 0.0)
            t_hi = min((hi - j * spacing) / spacing, 1.0)
            a, b = 3.0 * (m_jp - m_j), 6.0 * m_j
            c = 6.0 * (f_jp - f_j) / spacing**2 - 2.0 * m_j - m_jp
            roots = np.array(_quadratic_roots(a, b, c))
            t = np.concatenate([[t_lo, t_hi], roots[(roots > t_lo) & (roots < t_hi)]])
            u = 1.0 - t
            spline = (f_j + t * (f_jp - f_j)
                      - (spacing**2 / 6.0) * t * u * ((1.0 + u) * m_j + (1.0 + t) * m_jp))
            best = max(best, float(spline.max()))
        return best

    @cached_property
    def _element_integrals(self) -> np.ndarray:
        """(N, 2N): periodic values -> Int over element j of the spline,
        h (f_j + f_j+1)/2 - h^3 (M_j + M_j+1)/24."""
        size, h, n = 2 * self.n, self.h, self.n
        eye = np.eye(size)
        j = np.arange(n)
        second = self._second
        return 0.5 * h * (eye[j] + eye[j + 1]) - h**3 / 24.0 * (second[j] + second[j + 1])

    @cached_property
    def odd_weights(self) -> np.ndarray:
        """w with Int_0^pi S dalpha = w @ f, S the spline of an odd field f."""
        return self._element_integrals.sum(axis=0) @ self._extend_odd

    @cached_property
    def even_mean(self) -> np.ndarray:
        """Mean over [0, pi] of an even field's spline (the M terms cancel: trapezoid)."""
        return self._element_integrals.sum(axis=0) @ self._extend_even / np.pi

    @cached_property
    def antiderivative_even(self) -> np.ndarray:
        """f -> Int_0^alpha_j (S - mean S) at the nodes, for an even f (zero at both poles)."""
        cumulative = np.vstack([np.zeros((1, self.n + 1)),
                                np.cumsum(self._element_integrals @ self._extend_even, axis=0)])
        return cumulative - np.outer(self.alpha, self.even_mean)

    # -- meridional stretch from the spline's arc length ---------------------------------------
    @cached_property
    def _element_slopes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(even, odd) derivative rows at ARC_GAUSS Gauss points per element, and weights."""
        u, w = np.polynomial.legendre.leggauss(ARC_GAUSS)
        points = (np.repeat(np.arange(self.n), ARC_GAUSS) + np.tile(0.5 * (u + 1), self.n)) * self.h
        return (self.derivative_interpolation(points, "even"),
                self.derivative_interpolation(points, "odd"), np.tile(0.5 * w * self.h, self.n))

    def element_lengths(self, y: np.ndarray, r: np.ndarray) -> np.ndarray:
        """Arc length of the spline meridian over each element [alpha_j, alpha_j+1] (N values;
        ARC_GAUSS-point Gauss–Legendre)."""
        even, odd, weights = self._element_slopes
        return (np.hypot(even @ y, odd @ r) * weights).reshape(self.n, ARC_GAUSS).sum(axis=1)

    def _node_density(self, lengths: np.ndarray) -> np.ndarray:
        """Fourth-order point values at the nodes of the arc-length density ds/dalpha from its
        element means L_j/h: (-L_j-2 + 7 L_j-1 + 7 L_j - L_j+1)/(12 h), the elements beyond a
        pole mirrored (the meridian's reflection symmetry)."""
        ext = np.concatenate([lengths[1::-1], lengths, lengths[:-3:-1]])
        return (-ext[:-3] + 7.0 * ext[1:-2] + 7.0 * ext[2:-1] - ext[3:]) / (12.0 * self.h)

    def meridional_stretch(self, geometry, reference) -> np.ndarray:
        """lambda_s = ds/ds_ref at the nodes from the spline's arc length: the element
        lengths of the shape and of its reference, each reconstructed at the nodes to
        fourth order (:meth:`_node_density`).  The nodal derivative |x'(alpha_j)| of the
        parent class is as accurate on smooth shapes, but an odd-even normal displacement
        delta_j = eps (-1)^j of a sphere makes it 1 - 3 eps while r/r_ref = 1 + eps: the
        membrane reads an outward zigzag as an area loss, pushes it further out, and the
        rest state grows that mode at a rate falling like 1/N
        (tools/paper_rest_stability.py).  The element lengths change only at second order
        under that displacement, so this stretch leaves no growing mode at rest."""
        return (self._node_density(self.element_lengths(geometry.y, geometry.r))
                / self._node_density(self.element_lengths(reference.y, reference.r)))

    def filter_factors(self, parity: str, order: int = 16, strength: float = 36.0) -> np.ndarray:
        """No filter: sigma_k = 1 for every mode."""
        return np.ones(self.mode_numbers(parity).size)

    def filter_matrix(self, parity: str, order: int = 16, strength: float = 36.0) -> np.ndarray:
        """The identity (the paper applies no filter)."""
        return np.eye(self.n + 1)
