"""Spectral representation of an axisymmetric meridian.

The meridian is parametrised by alpha in [0, pi] (north pole alpha = 0 on +y, south pole
alpha = pi) and sampled at the N + 1 equispaced nodes alpha_j = pi j / N, poles included.
Reflection through the axis (alpha -> -alpha) maps the surface onto itself, so every nodal
field is either *even* (y, scalars such as potentials, normal components, y-components) or
*odd* (r, tangential components, r-components) in alpha.  Extending by parity gives a
2 pi-periodic function sampled at 2N points, for which trigonometric interpolation is
spectrally accurate up to and including the poles (Trefethen, "Spectral Methods in MATLAB",
ch. 3; Veerapaneni et al., J. Comput. Phys. 228, 2009).
"""

from __future__ import annotations

from functools import cached_property

import numpy as np


#: points per block when building interpolation matrices (bounds the temporaries)
INTERPOLATION_BLOCK = 4096
#: Newton steps and the step (in alpha) that ends them in :meth:`SpectralMeridian.maximum`
MAXIMUM_ITERATIONS, MAXIMUM_TOLERANCE = 12, 1e-14


def periodic_cardinal(x: np.ndarray, n: int) -> np.ndarray:
    """Cardinal function of 2n-point trigonometric interpolation, S(x) = sin(n x) cot(x/2)/(2n).

    S(0) = 1 and S(pi k / n) = 0 for the other grid points.
    """
    x = np.asarray(x, dtype=float)
    half = np.tan(0.5 * x)
    small = np.abs(np.sin(0.5 * x)) < 1e-15
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.sin(n * x) / (2.0 * n * half)
    return np.where(small, 1.0, out)


class SpectralMeridian:
    """Differentiation, interpolation and integration of even/odd nodal fields, N intervals."""

    def __init__(self, n: int):
        if n < 4:
            raise ValueError("need at least 4 intervals")
        self.n = n
        self.alpha = np.pi * np.arange(n + 1) / n

    # -- parity extension to the 2n-point periodic grid -------------------------------------
    @cached_property
    def _extend_even(self) -> np.ndarray:
        n = self.n
        ext = np.zeros((2 * n, n + 1))
        ext[np.arange(n + 1), np.arange(n + 1)] = 1.0
        ext[np.arange(n + 1, 2 * n), 2 * n - np.arange(n + 1, 2 * n)] = 1.0
        return ext

    @cached_property
    def _extend_odd(self) -> np.ndarray:
        n = self.n
        ext = np.zeros((2 * n, n + 1))
        inner = np.arange(1, n)
        ext[inner, inner] = 1.0
        ext[np.arange(n + 1, 2 * n), 2 * n - np.arange(n + 1, 2 * n)] = -1.0
        return ext

    @cached_property
    def _periodic_derivative(self) -> np.ndarray:
        n = self.n
        k = np.arange(2 * n)
        diff = k[:, None] - k[None, :]
        with np.errstate(divide="ignore"):
            mat = 0.5 * (-1.0) ** diff / np.tan(diff * np.pi / (2 * n))
        mat[diff == 0] = 0.0
        return mat

    @cached_property
    def d_even(self) -> np.ndarray:
        """d/dalpha of an even field (result odd), (N+1, N+1)."""
        mat = (self._periodic_derivative @ self._extend_even)[: self.n + 1]
        mat[[0, -1]] = 0.0
        return mat

    @cached_property
    def d_odd(self) -> np.ndarray:
        """d/dalpha of an odd field (result even), (N+1, N+1)."""
        return (self._periodic_derivative @ self._extend_odd)[: self.n + 1]

    # -- interpolation ------------------------------------------------------------------------
    def interpolation(self, x: np.ndarray, parity: str) -> np.ndarray:
        """Matrix mapping nodal values of a field of the given parity to its values at x.

        Shape ``x.shape + (N+1,)``.
        """
        grid = np.pi * np.arange(2 * self.n) / self.n
        ext = self._extend_even if parity == "even" else self._extend_odd
        x = np.asarray(x, dtype=float)
        flat = x.reshape(-1)
        out = np.empty((flat.size, self.n + 1))
        # in blocks of INTERPOLATION_BLOCK points: the cardinal functions (points x 2N) and
        # their temporaries would otherwise be several times the result
        for start in range(0, flat.size, INTERPOLATION_BLOCK):
            block = flat[start:start + INTERPOLATION_BLOCK]
            out[start:start + block.size] = periodic_cardinal(block[:, None] - grid, self.n) @ ext
        return out.reshape(x.shape + (self.n + 1,))

    def fine_interpolation(self, points: int) -> tuple[np.ndarray, np.ndarray]:
        """(even, odd) interpolation matrices to ``points`` equispaced alpha in [0, pi],
        pole to pole (cached per size: shape diagnostics use them every step)."""
        cache = self.__dict__.setdefault("_fine", {})
        if points not in cache:
            fine = np.linspace(0.0, np.pi, points)
            cache[points] = (self.interpolation(fine, "even"), self.interpolation(fine, "odd"))
        return cache[points]

    def maximum(self, values: np.ndarray, parity: str) -> float:
        """Largest value over [0, pi] of the interpolant of a nodal field of the given parity.

        The largest of 8N + 1 equispaced samples (error O(spacing^2) where the maximum falls
        between samples), refined within one spacing of it by :meth:`_refined_maximum`; never
        below the sampled one.  A sampled maximum at a pole of an even field is kept: the pole
        is a stationary point by parity.
        """
        points = 8 * self.n + 1
        even, odd = self.fine_interpolation(points)
        samples = (even if parity == "even" else odd) @ values
        k = int(np.argmax(samples))
        if parity == "even" and k in (0, points - 1):
            return float(samples[k])
        h = np.pi / (points - 1)
        return max(float(samples[k]), self._refined_maximum(values, parity, k * h, h))

    def _refined_maximum(self, values: np.ndarray, parity: str, start: float,
                         h: float) -> float:
        """The interpolant's maximum near alpha = start: Newton's method on the derivative of
        its cosine (even) or sine (odd) series, kept within start +- h (to rounding)."""
        modes = self.mode_numbers(parity)
        coefficients = self.analysis(parity) @ values
        first, second = modes * coefficients, -(modes**2) * coefficients
        wave, other = (np.cos, np.sin) if parity == "even" else (np.sin, np.cos)
        sign = -1.0 if parity == "even" else 1.0  # d/da cos = -sin, d/da sin = cos
        alpha = start
        for _ in range(MAXIMUM_ITERATIONS):
            curvature = second @ wave(modes * alpha)
            if not curvature < 0.0:
                break
            step = sign * (first @ other(modes * alpha)) / curvature
            alpha = min(max(alpha - step, start - h, 0.0), start + h, np.pi)
            if abs(step) < MAXIMUM_TOLERANCE:
                break
        return float(coefficients @ wave(modes * alpha))

    def analysis(self, parity: str) -> np.ndarray:
        """Nodal values -> coefficients of the interpolant's cosine series (even, k = 0..N)
        or sine series (odd, k = 1..N-1, from the interior nodes); see mode_numbers."""
        cache = self.__dict__.setdefault("_analysis", {})
        if parity not in cache:
            n, j = self.n, np.arange(self.n + 1)
            k = self.mode_numbers(parity)
            if parity == "even":
                cache[parity] = np.linalg.inv(np.cos(np.outer(j, k) * np.pi / n))
            else:
                inner = np.linalg.inv(np.sin(np.outer(j[1:-1], k) * np.pi / n))
                cache[parity] = np.pad(inner, ((0, 0), (1, 1)))
        return cache[parity]

    # -- integration ----------------------------------------------------------------------------
    def meridional_stretch(self, geometry, reference) -> np.ndarray:
        """Meridional stretch lambda_s = |x'| / |x_ref'| at the nodes of a shape and its
        reference (:class:`~ehdframe.numerics.geometry.Geometry` on this meridian)."""
        return geometry.metric / reference.metric

    @cached_property
    def odd_weights(self) -> np.ndarray:
        """Weights w with Int_0^pi f dalpha = w @ f for an odd field f (exact for its sine series).

        Areas (r |x'|), volumes (r^2 y') and similar integrands are odd.
        """
        n = self.n
        j = np.arange(1, n)
        k = np.arange(1, n, 2)
        w = np.zeros(n + 1)
        w[1:n] = (2.0 / n) * (np.sin(np.outer(j, k) * np.pi / n) @ (2.0 / k))
        return w

    @cached_property
    def even_mean(self) -> np.ndarray:
        """Weights giving the mean over [0, pi] of an even field (trapezoid = exact for cosines)."""
        w = np.full(self.n + 1, 1.0 / self.n)
        w[[0, -1]] *= 0.5
        return w

    @cached_property
    def antiderivative_even(self) -> np.ndarray:
        """Matrix of f -> Int_0^alpha (f - mean f) for an even f (result odd, zero at the poles)."""
        n = self.n
        # cosine coefficients a_k (DCT-I) and Int_0^alpha cos(k a) = sin(k alpha)/k
        k = np.arange(1, n)
        j = np.arange(n + 1)
        weights = np.full(n + 1, 2.0 / n)
        weights[[0, -1]] = 1.0 / n
        coeff = np.cos(np.outer(k, j) * np.pi / n) * weights  # (n-1, n+1)
        sines = np.sin(np.outer(j, k) * np.pi / n) / k        # (n+1, n-1)
        return sines @ coeff

    def filter_matrix(self, parity: str, order: int = 16, strength: float = 36.0) -> np.ndarray:
        """Exponential spectral filter sigma_k = exp(-strength (k/N)^order) on the cosine (even)
        or sine (odd) coefficients (Hou & Li 2007; Gottlieb & Hesthaven 2001).  It damps the
        highest resolved modes, where aliasing feeds the sawtooth instability of material
        meridians under compression, and leaves the smooth part untouched (defaults:
        sigma = 1 - 8e-9 at k = N/4, 0.9995 at N/2, 0.70 at 3N/4, 0.014 at 7N/8)."""
        key = (parity, order, strength)
        cache = self.__dict__.setdefault("_filters", {})
        if key not in cache:
            cache[key] = self.modal_matrix(parity, self.filter_factors(parity, order, strength))
        return cache[key]

    def mode_numbers(self, parity: str) -> np.ndarray:
        """k of the cosine (even: 0..N) or sine (odd: 1..N-1) modes of a nodal field."""
        return np.arange(self.n + 1) if parity == "even" else np.arange(1, self.n)

    def filter_factors(self, parity: str, order: int = 16, strength: float = 36.0) -> np.ndarray:
        """sigma_k of :meth:`filter_matrix` per mode (see mode_numbers)."""
        return np.exp(-strength * (self.mode_numbers(parity) / self.n) ** order)

    def modal_matrix(self, parity: str, factors: np.ndarray) -> np.ndarray:
        """Nodal matrix multiplying the k-th cosine (even) / sine (odd) coefficient by
        factors[k]; for odd fields it acts on the interior nodes (r = 0 at the poles)."""
        n = self.n
        j, k = np.arange(n + 1), self.mode_numbers(parity)
        if parity == "even":
            basis = np.cos(np.outer(j, k) * np.pi / n)
        else:
            basis = np.sin(np.outer(j[1:-1], k) * np.pi / n)
        mat = basis @ np.diag(factors) @ np.linalg.inv(basis)
        if parity == "odd":
            full = np.zeros((n + 1, n + 1))
            full[1:-1, 1:-1] = mat
            mat = full
        return mat
