"""Validation: the deformation parameter DD = (L - B)/(L + B) of a meridian whose extrema fall
between the nodes, against the extrema of the closed-form shape.

The shape is a trigonometric polynomial of degree 3, so the spectral interpolant through its
nodes is the shape itself; its axial extent is reached off the axis (a dimple at the poles)
and its largest radius off the equator (a waist there).  A maximum taken over samples of the
interpolant misses these by O(spacing^2).
"""

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from ehdframe.numerics.geometry import Geometry
from ehdframe.numerics.spectral import SpectralMeridian
from ehdframe.numerics.spline import SplineMeridian

DIMPLE, WAIST = 0.3, 0.15


def shape(alpha):
    return np.cos(alpha) - DIMPLE * np.cos(3 * alpha), np.sin(alpha) + WAIST * np.sin(3 * alpha)


def closed_form_dd() -> float:
    """Extrema of the closed-form y(alpha), r(alpha) by bounded Brent searches."""
    def largest(f):
        starts = np.linspace(0.0, np.pi, 41)
        best = max(starts, key=f)
        lo, hi = max(0.0, best - np.pi / 40), min(np.pi, best + np.pi / 40)
        res = minimize_scalar(lambda a: -f(a), bounds=(lo, hi), method="bounded",
                              options={"xatol": 1e-14})
        return max(-res.fun, f(best))

    y_max = largest(lambda a: shape(a)[0])
    y_min = -largest(lambda a: -shape(a)[0])
    breadth = 2.0 * largest(lambda a: shape(a)[1])
    length = y_max - y_min
    return (length - breadth) / (length + breadth)


def test_the_extrema_lie_between_the_nodes():
    """The case is the one it claims: no node or sample sits on an extremum."""
    a = np.linspace(0.0, np.pi, 8 * 24 + 1)
    y, r = shape(a)
    assert np.argmax(y) not in (0, a.size - 1)  # axial extent off the axis
    assert np.argmax(r) != a.size // 2          # largest radius off the equator


@pytest.mark.parametrize("n", [16, 24, 48])
def test_dd_of_a_dimpled_waisted_shape_matches_its_closed_form(n):
    sp = SpectralMeridian(n)
    y, r = shape(sp.alpha)
    assert Geometry(sp, y, r).deformation == pytest.approx(closed_form_dd(), abs=1e-13)


def test_dd_of_a_spheroid_is_exact():
    sp = SpectralMeridian(20)
    a, b = 1.3, 0.8
    g = Geometry(sp, a * np.cos(sp.alpha), b * np.sin(sp.alpha))
    assert g.deformation == pytest.approx((a - b) / (a + b), abs=1e-14)


def test_spline_maximum_is_that_of_the_spline():
    """The paper meridian's maximum is the largest value of its own spline (dense samples)."""
    sp = SplineMeridian(24)
    y, r = shape(sp.alpha)
    dense = np.linspace(0.0, np.pi, 400001)
    for values, parity in ((y, "even"), (r, "odd")):
        sampled = (sp.interpolation(dense, parity) @ values).max()
        assert sp.maximum(values, parity) == pytest.approx(sampled, abs=1e-10)
        assert sp.maximum(values, parity) >= sampled - 1e-15
