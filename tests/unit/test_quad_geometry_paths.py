"""Regression check: the quadrature points' geometry from the cached transposed interpolation
matrix equals the plain interpolation it replaces, and the cache respects its size bound."""

import numpy as np

from ehdframe.numerics import quadrature
from ehdframe.numerics.geometry import Geometry
from ehdframe.numerics.operators import BoundaryOperators
from ehdframe.numerics.quadrature import TargetQuadrature
from ehdframe.numerics.spectral import SpectralMeridian


def _shape(n):
    sp = SpectralMeridian(n)
    a = sp.alpha
    return sp, Geometry(sp, 0.8 * np.cos(a) + 0.05 * np.cos(3 * a),
                        1.1 * np.sin(a) + 0.04 * np.sin(2 * a))


def test_the_transposed_interpolation_gives_the_plain_interpolation():
    for n in (12, 24):
        sp, g = _shape(n)
        quad = TargetQuadrature(sp)
        assert quad.interp_flat_t("even") is not None
        plain_y = np.einsum("iqj,j->iq", quad.interp_even, g.y)
        plain_ya = np.einsum("iqj,j->iq", quad.interp_odd, g.y_a)
        y, r, n_y, n_r, weights = BoundaryOperators(g, quad)._quad_geometry
        assert np.abs(y - plain_y).max() < 1e-14
        metric = np.hypot(plain_ya, np.einsum("iqj,j->iq", quad.interp_even, g.r_a))
        assert np.abs(weights - quad.weights * metric).max() < 1e-14 * np.abs(weights).max()
        assert np.abs(n_y * n_y + n_r * n_r - 1.0).max() < 1e-14


def test_above_the_bound_the_plain_product_is_used(monkeypatch):
    sp, g = _shape(16)
    fast = BoundaryOperators(g, TargetQuadrature(sp))._quad_geometry
    monkeypatch.setattr(quadrature, "FLAT_TRANSPOSED_MAX", 10)
    quad = TargetQuadrature(sp)
    assert quad.interp_flat_t("even") is None and quad.interp_flat_t("odd") is None
    slow = BoundaryOperators(g, quad)._quad_geometry
    for a, b in zip(fast, slow):
        assert np.abs(a - b).max() < 1e-14 * max(1.0, np.abs(b).max())
