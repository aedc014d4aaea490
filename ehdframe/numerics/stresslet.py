"""Axisymmetric ring stresslet (Stokes double layer) by sinh-transformed azimuthal quadrature.

For a ring point (y, r) with normal (n_y, n_r) and field point (y0, r0), with
X = x - x0 = (yh, r cos phi - r0, r sin phi) and R^2 = d^2 + 4 r r0 sin^2(phi/2),
    Q_ab = Int_0^2pi r dphi (-6) X_a X_b (X . n) / R^5,
a the component at the field point (y or its radial direction e_x), b the velocity component at
the ring point (y or e_r(phi)).  The integrand peaks at phi = 0 with width mu = d / sqrt(r r0);
the substitution phi = mu sinh(w) (Johnston & Elliott, Math. Comp. 74, 2005) makes it smooth
for every d, so a fixed Gauss–Legendre rule in w is accurate to ~1e-13 for d -> 0 as well.
Every difference is formed from the accurate yh, dr = r - r0 and sin^2(phi/2): X . n has no
cancellation beyond the curvature term n_y yh + n_r dr ~ d^2, whose rounding is integrable.
"""

from __future__ import annotations

import numpy as np

#: Gauss–Legendre points of the transformed azimuthal rule
AZIMUTH_POINTS = 40


def ring_stresslet(yh, dr, r, r0, n_y, n_r, points: int = AZIMUTH_POINTS):
    """(Q_yy, Q_yr, Q_ry, Q_rr) for arrays of pairs (same shape)."""
    yh, dr, r, r0 = (np.asarray(v, dtype=float) for v in (yh, dr, r, r0))
    d = np.sqrt(yh**2 + dr**2)
    rr = np.maximum(r * r0, 1e-300)
    mu = d / np.sqrt(rr)
    w_end = np.arcsinh(np.pi / np.maximum(mu, 1e-300))
    x, wts = np.polynomial.legendre.leggauss(points)
    w = 0.5 * w_end[..., None] * (x + 1.0)
    phi = np.minimum(mu[..., None] * np.sinh(w), np.pi)
    jac = 0.5 * w_end[..., None] * wts * mu[..., None] * np.cosh(w)
    s2 = np.sin(0.5 * phi) ** 2
    cos = np.cos(phi)
    yh_, dr_, r_, r0_ = (v[..., None] for v in (yh, dr, r, r0))
    ny_, nr_ = np.asarray(n_y)[..., None], np.asarray(n_r)[..., None]
    big_r2 = yh_**2 + dr_**2 + 4.0 * r_ * r0_ * s2
    x_target_r = dr_ - 2.0 * r_ * s2           # r cos phi - r0  (e_x at the field point)
    x_ring_r = dr_ + 2.0 * r0_ * s2            # r - r0 cos phi  (e_r(phi) at the ring point)
    x_dot_n = ny_ * yh_ + nr_ * dr_ + 2.0 * nr_ * r0_ * s2
    common = -6.0 * x_dot_n / big_r2**2.5 * jac * 2.0 * r_  # 2: phi in [0, pi] of [0, 2 pi]
    q_yy = np.sum(common * yh_ * yh_, axis=-1)
    q_yr = np.sum(common * yh_ * x_ring_r, axis=-1)
    q_ry = np.sum(common * x_target_r * yh_, axis=-1)
    q_rr = np.sum(common * x_target_r * x_ring_r, axis=-1)
    del cos
    return q_yy, q_yr, q_ry, q_rr
