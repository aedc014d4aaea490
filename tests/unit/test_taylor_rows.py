"""Regression check: the precomputed Taylor-difference data of the quadrature's near pairs
(y - y0, r - r0 without cancellation) equal the derivative recursion they replace."""

import numpy as np

from ehdframe.numerics.geometry import Geometry
from ehdframe.numerics.operators import BoundaryOperators
from ehdframe.numerics.quadrature import TargetQuadrature
from ehdframe.numerics.spectral import SpectralMeridian
from ehdframe.numerics.taylor import TAYLOR_ORDER, taylor_differences, taylor_rows


def taylor_difference(geometry, field, parity, targets, offsets):
    """The recursion the rows replace: f(alpha_i + delta) - f(alpha_i) = sum_k f^(k)(alpha_i)
    delta^k / k!, k <= TAYLOR_ORDER, for the (target index i, offset delta) pairs given."""
    sp = geometry.spectral
    out = np.zeros_like(offsets)
    deriv, term = field, np.ones_like(offsets)
    for k in range(1, TAYLOR_ORDER + 1):
        deriv = (sp.d_even if parity == "even" else sp.d_odd) @ deriv
        parity = "odd" if parity == "even" else "even"
        term = term * offsets / k
        out += deriv[targets] * term
    return out


def test_taylor_rows_equal_the_derivative_recursion():
    for n in (16, 32):
        sp = SpectralMeridian(n)
        a = sp.alpha
        g = Geometry(sp, 0.8 * np.cos(a) + 0.05 * np.cos(3 * a),
                     1.1 * np.sin(a) + 0.04 * np.sin(2 * a))
        quad = TargetQuadrature(sp)
        bumpy_even = sum(np.cos(k * a) / k for k in range(1, n // 2))
        bumpy_odd = sum(np.sin(k * a) / k for k in range(1, n // 2))
        for field, parity in ((g.y, "even"), (g.r, "odd"), (bumpy_even, "even"),
                              (bumpy_odd, "odd")):
            rows = taylor_rows(quad, sp, parity)
            targets, points = rows[:2]
            assert targets.size > 2 * (n + 1)
            plain = taylor_difference(g, field, parity, targets, quad.offsets[targets, points])
            scale = np.abs(quad.offsets[targets, points])
            fast = taylor_differences(rows, field)
            assert rows[4] is not None  # the whole Taylor sum as one matrix at this N
            stacked = taylor_differences(rows[:4] + (None,), field)  # the large-N path
            for path in (fast, stacked):
                assert np.abs(path - plain).max() <= 1e-15 * max(1.0, scale.max())
            # the differences are the small ones: of the size of the offsets times |f'|
            slope = np.abs((sp.d_even if parity == "even" else sp.d_odd) @ field).max()
            assert np.abs(plain).max() < 2.0 * scale.max() * slope
        if n == 32:  # resolved: D[1] = -1/2 to rounding (1.3e-14 measured, either path)
            ops = BoundaryOperators(g, quad)
            assert np.abs(ops.laplace_double @ np.ones(n + 1) + 0.5).max() < 1e-13
