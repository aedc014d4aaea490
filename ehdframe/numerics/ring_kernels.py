"""Axisymmetric ring kernels: the 3-D Laplace and Stokes free-space kernels integrated over
the azimuth in closed form with complete elliptic integrals (docs/theory.md §9; Pozrikidis 1992,
"Boundary integral and singularity methods for linearized viscous flow", §2.4 and §7.2).

Field point (y0, r0), ring point (y, r), yh = y - y0, s = yh^2 + r^2 + r0^2,
P^2 = s + 2 r r0, d^2 = s - 2 r r0, m = 4 r r0 / P^2, and the azimuthal integrals
I_kl = Int_0^2pi cos^l(phi) dphi / (s - 2 r r0 cos phi)^(k/2).
Near the axis (b = 2 r r0 / s small) the closed forms cancel catastrophically; there the
binomial series I_kl = s^(-k/2) sum_j ((k/2)_j / j!) b^j Int cos^(j+l) is used instead.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.special import ellipe, ellipkm1

#: below this b = 2 r r0 / s the series is used (its terms fall like b^j; the closed forms
#: lose ~eps / b^2 relative there)
SERIES_SWITCH = 0.1
SERIES_TERMS = 26


def _cos_power_integrals(pmax: int) -> np.ndarray:
    """Int_0^2pi cos^p(phi) dphi for p = 0..pmax."""
    out = np.zeros(pmax + 1)
    out[0] = 2.0 * np.pi
    for p in range(2, pmax + 1, 2):
        out[p] = out[p - 2] * (p - 1) / p
    return out


_COSINT = _cos_power_integrals(SERIES_TERMS + 4)


def _series_coefficients(k: int, l: int) -> np.ndarray:
    j = np.arange(SERIES_TERMS)
    coeff = np.ones(SERIES_TERMS)
    coeff[1:] = np.cumprod((0.5 * k + j[:-1]) / (j[:-1] + 1.0))
    return coeff * _COSINT[j + l]


_COEFFS = {(k, l): _series_coefficients(k, l) for k in (1, 3, 5) for l in range(4)}


#: the I_kl used by the Laplace layers and the Stokeslet, and those of the stresslet
_STACKED = ((1, 0), (1, 1), (3, 0), (3, 1), (3, 2))
_STACKED_STRESSLET = ((5, 0), (5, 1), (5, 2), (5, 3))


_STACKED_COEFFS: dict[tuple, np.ndarray] = {}


def _stacked_coefficients(keys: tuple) -> np.ndarray:
    """The series coefficients of several I_kl as rows, in powers of b^2 (I_kl has only the
    terms b^j with j + l even; the odd-l rows carry one factor b outside), cached."""
    if keys not in _STACKED_COEFFS:
        _STACKED_COEFFS[keys] = np.array([_COEFFS[key][key[1] % 2::2] for key in keys])
    return _STACKED_COEFFS[keys]


def _series_stacked(keys, s: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The binomial series of several I_kl at once (rows in the order of ``keys``): the
    coefficients (keys x terms) times the powers (b^2)^m (terms x pairs), one matrix product.
    Every term is positive and b^2 < SERIES_SWITCH^2 = 0.01, so the plain sum of the powers is
    as accurate as Horner's rule (a few eps) at one vector product per term."""
    coeff = _stacked_coefficients(tuple(keys))
    powers = np.empty((coeff.shape[1], b.size))
    powers[0] = 1.0
    np.multiply(b, b, out=powers[1])
    for m in range(2, coeff.shape[1]):
        np.multiply(powers[m - 1], powers[1], out=powers[m])
    acc = coeff @ powers
    inv_sqrt = 1.0 / np.sqrt(s)
    scales = {1: inv_sqrt, 3: inv_sqrt * inv_sqrt * inv_sqrt}
    for row, (k, l) in enumerate(keys):
        scale = scales.get(k)
        if scale is None:
            scale = scales[k] = inv_sqrt ** k
        acc[row] *= scale * b if l % 2 else scale
    return acc


@dataclass
class RingPairs:
    """Everything the ring kernels need for arrays of (field point, ring point) pairs.

    Elliptic integrals are evaluated once here and shared by every kernel (Laplace single and
    double layer, Stokeslet).
    """

    y0: np.ndarray
    r0: np.ndarray
    y: np.ndarray
    r: np.ndarray
    #: optional y - y0 and r - r0 when known more accurately than the plain differences
    #: (quadrature points next to the field point, see :mod:`ehdframe.numerics.quadrature`)
    yh: np.ndarray | None = None
    dr: np.ndarray | None = None

    def __post_init__(self):
        if self.yh is None:
            self.yh = self.y - self.y0
        if self.dr is None:
            self.dr = self.r - self.r0
        two_rr = 2.0 * self.r * self.r0
        yh2 = self.yh * self.yh
        self.s = yh2 + self.r * self.r + self.r0 * self.r0
        self.p2 = self.s + two_rr
        self.d2 = yh2 + self.dr * self.dr
        self.b = two_rr / self.s
        self.near_axis = self.b < SERIES_SWITCH
        far = ~self.near_axis
        self._far = far
        pf = self.d2[far] / self.p2[far]  # 1 - m, computed without cancellation
        self.K = ellipkm1(pf)
        self.E = ellipe(1.0 - pf)

    def series(self, k: int, l: int) -> np.ndarray:
        """I_kl on the near-axis pairs (binomial series), cached; the first request of a
        Laplace/Stokeslet (or stresslet) I_kl evaluates all of that group in one matrix product
        (:func:`_series_stacked`)."""
        cache = self.__dict__.setdefault("_series", {})
        if (k, l) not in cache:
            group = next((g for g in (_STACKED, _STACKED_STRESSLET) if (k, l) in g), [(k, l)])
            keys = [key for key in group if key not in cache]
            if "_series_args" not in self.__dict__:
                self._series_args = (self.s[self.near_axis], self.b[self.near_axis])
            cache.update(zip(keys, _series_stacked(keys, *self._series_args)))
        return cache[(k, l)]

    def _assemble(self, near: np.ndarray, far: np.ndarray) -> np.ndarray:
        out = np.empty_like(self.s)
        out[self.near_axis] = near
        out[self._far] = far
        return out

    def _far_parts(self):
        """Far-from-axis values: yh, r, r0, P, d^2, K, E restricted to those pairs (cached)."""
        if "_far_cache" not in self.__dict__:
            f = self._far
            self._far_cache = (self.yh[f], self.r[f], self.r0[f], np.sqrt(self.p2[f]),
                               self.d2[f], self.K, self.E)
        return self._far_cache

    def _near_parts(self):
        if "_near_cache" not in self.__dict__:
            na = self.near_axis
            self._near_cache = (self.yh[na], self.r[na], self.r0[na])
        return self._near_cache

    # -- kernels -----------------------------------------------------------------------------
    # In the far branch the closed forms are rearranged so that no two terms of size 1/d^2
    # cancel as the ring point approaches the field point (d -> 0); the remaining quotients
    # such as yh (r - r0) / d^2 stay bounded.
    @cached_property
    def laplace_single(self) -> np.ndarray:
        """Int_0^2pi r dphi / (4 pi |x - x0|) = r I_10 / (4 pi) = r K / (pi P)."""
        yh, r, r0, p, d2, K, E = self._far_parts()
        _, rn, _ = self._near_parts()
        return self._assemble(rn * self.series(1, 0) / (4 * np.pi), r * K / (np.pi * p))

    def laplace_double(self, n_y: np.ndarray, n_r: np.ndarray) -> np.ndarray:
        """Int_0^2pi r dphi n . grad_x (1/(4 pi |x - x0|)), n outward at the ring point:
        -(r/4pi) [(n_y yh + n_r r) I_30 - n_r r0 I_31]
        = -(1/(2 pi P)) [n_r K + (2 r n_y yh + n_r (r^2 - r0^2 - yh^2)) E / d^2]."""
        if np.shape(n_y) != self.s.shape:
            n_y, n_r = np.broadcast_to(n_y, self.s.shape), np.broadcast_to(n_r, self.s.shape)
        yh, r, r0, p, d2, K, E = self._far_parts()
        f = self._far
        ny, nr, dr = n_y[f], n_r[f], self.dr[f]
        far = -(nr * K + (2 * r * ny * yh + nr * dr * (r + r0) - nr * yh**2) * E / d2) / (2 * np.pi * p)
        yhn, rn, r0n = self._near_parts()
        na = self.near_axis
        near = -(rn / (4 * np.pi)) * ((n_y[na] * yhn + n_r[na] * rn) * self.series(3, 0)
                                     - n_r[na] * r0n * self.series(3, 1))
        return self._assemble(near, far)

    @cached_property
    def stokeslet(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Ring Stokeslet (M_yy, M_yr, M_ry, M_rr): u_a(x0) = (1/(8 pi mu)) Int M_ab f_b dl,
        first index at the field point, second at the ring (G = I/|x| + x x/|x|^3):
        M_yy = r (I_10 + yh^2 I_30), M_yr = r yh (r I_30 - r0 I_31),
        M_ry = r yh (r I_31 - r0 I_30), M_rr = r (I_11 + (r^2 + r0^2) I_31 - r r0 (I_30 + I_32))."""
        yh, r, r0, p, d2, K, E = self._far_parts()
        dr = self.dr[self._far]
        e_d2 = E / d2
        yh2, dr_sum = yh * yh, dr * (r + r0)
        two_over_p = 2.0 / p
        two_over_r0p = two_over_p / r0
        f_yy = 2 * r * (K + yh2 * e_d2) * two_over_p
        f_yr = yh * (K - (yh2 - dr_sum) * e_d2) * two_over_p
        f_ry = r * yh * ((yh2 + dr_sum) * e_d2 - K) * two_over_r0p
        s_far = self.s[self._far]
        f_rr = ((yh2 + s_far) * K - (p * p + yh2 * s_far / d2) * E) * two_over_r0p
        yh, r, r0 = self._near_parts()
        i10, i11 = self.series(1, 0), self.series(1, 1)
        i30, i31, i32 = self.series(3, 0), self.series(3, 1), self.series(3, 2)
        n_yy = r * (i10 + yh**2 * i30)
        n_yr = r * yh * (r * i30 - r0 * i31)
        n_ry = r * yh * (r * i31 - r0 * i30)
        n_rr = r * (i11 + (r**2 + r0**2) * i31 - r * r0 * (i30 + i32))
        return (self._assemble(n_yy, f_yy), self._assemble(n_yr, f_yr),
                self._assemble(n_ry, f_ry), self._assemble(n_rr, f_rr))
