"""Reduced volume of an axisymmetric shape and the prolate spheroid of given reduced volume.

The reduced volume compares the volume with that of the sphere of the same area,
    v = 3 V / (4 pi R_A^3) = 6 sqrt(pi) V / A^(3/2),   R_A = sqrt(A / (4 pi))
(the area-equivalent radius), so v = 1 for a sphere and v < 1 otherwise (Seifert, Berndl &
Lipowsky, Phys. Rev. A 44, 1182, 1991).  Lengths are scaled, as in every scene, by the
volume-equivalent radius a = (3 V / (4 pi))^(1/3): the shape has V = 4 pi / 3 and
A = 4 pi v^(-2/3), i.e. the excess area is Delta = A - 4 pi = 4 pi (v^(-2/3) - 1).

The prolate spheroid of axis ratio c = a_y / a_r > 1 (polar semi-axis along the axis y over
the equatorial semi-axis) and unit volume radius has a_r = c^(-1/3), a_y = c^(2/3) and area
    A = 2 pi a_r^2 (1 + c arcsin(e) / e),   e = sqrt(1 - 1/c^2);
v(c) decreases monotonically from 1 (c = 1) to 0 (c -> infinity), and the aspect for a given
v is found by Brent's method.  Examples: v = 0.99 -> c = 1.21838, 0.95 -> 1.58172, 0.9 -> 1.96218,
0.7 -> 3.88653.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq


def shape_reduced_volume(volume: float, area: float) -> float:
    """v = 6 sqrt(pi) V / A^(3/2)."""
    return float(6.0 * np.sqrt(np.pi) * volume / area**1.5)


def spheroid_area(aspect: float) -> float:
    """Area of the spheroid of axis ratio ``aspect`` (along y over equatorial) and volume
    4 pi / 3 (prolate aspect > 1, oblate < 1)."""
    c = float(aspect)
    a_r = c ** (-1.0 / 3.0)
    if abs(c - 1.0) < 1e-12:
        return 4.0 * math.pi
    if c > 1.0:
        e = math.sqrt(1.0 - 1.0 / c**2)
        return 2.0 * math.pi * a_r**2 * (1.0 + c * math.asin(e) / e)
    e = math.sqrt(1.0 - c**2)  # oblate: equatorial semi-axis a_r, polar c a_r
    return 2.0 * math.pi * a_r**2 * (1.0 + (1.0 - e**2) * math.atanh(e) / e)


def spheroid_reduced_volume(aspect: float) -> float:
    """Reduced volume of the spheroid of axis ratio ``aspect``."""
    return shape_reduced_volume(4.0 * math.pi / 3.0, spheroid_area(aspect))


def prolate_aspect(reduced_volume: float) -> float:
    """Axis ratio c >= 1 of the prolate spheroid with the given reduced volume (0 < v <= 1)."""
    v = float(reduced_volume)
    if not 0.0 < v <= 1.0:
        raise ValueError(f"reduced volume must be in (0, 1], got {v}")
    if v == 1.0:
        return 1.0
    hi = 2.0
    while spheroid_reduced_volume(hi) > v:
        hi *= 2.0
    return brentq(lambda c: spheroid_reduced_volume(c) - v, 1.0, hi, xtol=1e-14, rtol=1e-15)
