"""SplineMeridian (numerics/spline.py) against closed forms of smooth even/odd test fields.

Unit tests: the spline's derivative, interpolation and integration weights converge at the
orders of the periodic cubic spline on a uniform grid (de Boor, "A Practical Guide to Splines",
ch. IV; symbol analysis in the module docstring): nodal f' and the twice-applied f'' O(h^4),
the spline's own nodal M O(h^2), values O(h^4), dS/dalpha between nodes O(h^3), integrals
O(h^4).  Measured fitted orders (N = 15..120): 4.0, 4.0, 2.0, 4.0, 3.0, 4.1 and 4.0 (antiderivative).
"""

from __future__ import annotations

import numpy as np
import pytest

from ehdframe.numerics.geometry import Geometry, initial_shape
from ehdframe.numerics.spline import SplineMeridian

NS = np.array([15, 30, 60, 120])


def _fields(a):
    y = np.cos(a) + 0.3 * np.cos(2 * a)
    r = np.sin(a) * (1 + 0.2 * np.cos(a))
    return y, r


def _order(errors):
    return -np.polyfit(np.log(NS), np.log(errors), 1)[0]


def _errors():
    out = {k: [] for k in ("d1", "d2", "m", "value", "slope", "integral", "antideriv")}
    x = np.linspace(0.0, np.pi, 1001)
    for n in NS:
        sp = SplineMeridian(int(n))
        a = sp.alpha
        y, r = _fields(a)
        y_x, r_x = _fields(x)
        out["d1"].append(np.abs(sp.d_even @ y + np.sin(a) + 0.6 * np.sin(2 * a)).max())
        out["d2"].append(np.abs(sp.d_odd @ (sp.d_even @ y) + np.cos(a) + 1.2 * np.cos(2 * a)).max())
        out["m"].append(np.abs(sp.second_derivative("even") @ y + np.cos(a) + 1.2 * np.cos(2 * a)).max())
        out["value"].append(max(np.abs(sp.interpolation(x, "even") @ y - y_x).max(),
                                np.abs(sp.interpolation(x, "odd") @ r - r_x).max()))
        out["slope"].append(np.abs(sp.derivative_interpolation(x, "even") @ y
                                   + np.sin(x) + 0.6 * np.sin(2 * x)).max())
        f = np.sin(a) * np.exp(np.cos(a))  # odd, Int_0^pi = e - 1/e
        out["integral"].append(abs(sp.odd_weights @ f - (np.e - 1 / np.e)))
        out["antideriv"].append(np.abs(sp.antiderivative_even @ (np.cos(a) + 0.5) - np.sin(a)).max())
    return {k: np.array(v) for k, v in out.items()}


@pytest.fixture(scope="module")
def errors():
    return _errors()


@pytest.mark.parametrize("name, low, high", [
    ("d1", 3.7, 4.3), ("d2", 3.7, 4.3), ("m", 1.8, 2.2), ("value", 3.7, 4.3),
    ("slope", 2.7, 3.3), ("integral", 3.7, 4.5), ("antideriv", 3.7, 4.3)])
def test_convergence_orders(errors, name, low, high):
    order = _order(errors[name])
    assert low < order < high, (name, order, errors[name])


def test_interpolation_reproduces_nodes_and_parity():
    sp = SplineMeridian(12)
    a = sp.alpha
    y, r = _fields(a)
    assert np.allclose(sp.interpolation(a, "even") @ y, y, atol=1e-14)
    assert np.allclose(sp.interpolation(a, "odd") @ r, r, atol=1e-14)
    # reflection at both poles: even(-x) = even(x), odd(2 pi - x) = -odd(x)
    x = np.array([0.1, 0.7, 1.9])
    assert np.allclose(sp.interpolation(-x, "even") @ y, sp.interpolation(x, "even") @ y, atol=1e-14)
    assert np.allclose(sp.interpolation(2 * np.pi - x, "odd") @ r,
                       -(sp.interpolation(x, "odd") @ r), atol=1e-14)
    # a periodic cubic spline is exact for constants; d_even of a constant is zero
    assert np.allclose(sp.interpolation(x, "even") @ np.ones(13), 1.0, atol=1e-14)
    assert np.abs(sp.d_even @ np.ones(13)).max() < 1e-13
    assert np.all(sp.d_even[[0, -1]] == 0.0)
    assert np.array_equal(sp.filter_matrix("even"), np.eye(13))
    assert np.all(sp.filter_factors("odd") == 1.0)


def test_geometry_on_spline_meridian_sphere():
    """Geometry(SplineMeridian(n), y, r) unchanged: unit sphere area 4 pi, volume 4 pi/3,
    H = 1 (measured at N = 60: 6.6e-7, 2.2e-7 (O(h^4)) and 1.2e-13)."""
    g = initial_shape(SplineMeridian(60))
    assert isinstance(g, Geometry)
    assert abs(g.area - 4 * np.pi) < 1e-6
    assert abs(g.volume - 4 * np.pi / 3) < 1e-6
    assert np.abs(g.mean_curvature - 1.0).max() < 1e-10
    assert abs(g.deformation) < 1e-8


def test_rejects_too_few_intervals():
    with pytest.raises(ValueError, match="n = 3"):
        SplineMeridian(3)


def _stretch_errors():
    """lambda_s of the material map alpha -> beta(alpha) onto a deformed meridian X(beta),
    reference the unit sphere: exact |dX/dalpha| (closed form by the chain rule)."""
    out = []
    for n in NS:
        sp = SplineMeridian(int(n))
        a = sp.alpha
        beta = a + 0.3 * np.sin(a) * (1 + 0.5 * np.cos(a))
        dbeta = 1 + 0.3 * (np.cos(a) + 0.5 * np.cos(2 * a))
        y, r = 1.2 * np.cos(beta), 0.9 * np.sin(beta) * (1 + 0.1 * np.cos(beta) ** 2)
        dy = -1.2 * np.sin(beta)
        dr = 0.9 * (np.cos(beta) * (1 + 0.1 * np.cos(beta) ** 2)
                    - 0.2 * np.sin(beta) ** 2 * np.cos(beta))
        exact = np.hypot(dy, dr) * dbeta
        ref = Geometry(sp, np.cos(a), np.sin(a))
        out.append(np.abs(sp.meridional_stretch(Geometry(sp, y, r), ref) - exact).max())
    return np.array(out)


def test_meridional_stretch_from_arc_length_is_fourth_order():
    """Element arc lengths (16-point Gauss) reconstructed at the nodes: O(h^4) at every node,
    poles included (measured 2.0e-3, 1.6e-4, 1.0e-5, 6.5e-7 at N = 16..128: order 3.9)."""
    errors = _stretch_errors()
    assert 3.7 < _order(errors) < 4.3, errors
    sp = SplineMeridian(30)
    g = initial_shape(sp)
    assert np.abs(sp.meridional_stretch(g, g) - 1.0).max() < 1e-14


def test_meridional_stretch_sees_an_odd_even_displacement_only_at_second_order():
    """An odd-even normal displacement eps (-1)^j of the unit sphere leaves the element
    lengths, hence lambda_s, unchanged to first order; the nodal derivative reads it as
    1 - 3 eps (the mode that grew at rest, tools/paper_rest_stability.py)."""
    sp = SplineMeridian(30)
    g0 = initial_shape(sp)
    eps = 1e-6
    alt = eps * (-1.0) ** np.arange(31)
    g = Geometry(sp, g0.y + alt * g0.n_y, g0.r + alt * g0.n_r)
    assert np.abs(sp.meridional_stretch(g, g0) - 1.0).max() < 1e-3 * eps
    nodal = g.metric / g0.metric - 1.0
    assert np.abs(nodal[15] / alt[15] + 3.0) < 0.1


def test_refined_maximum_is_the_spline_maximum_in_its_window():
    """Regression check of the closed-form maximum (roots of the cubic's derivative per
    element) against dense samples of the spline in the window start +- h (their own error
    is below 1e-13 at this spacing)."""
    rng = np.random.default_rng(1)
    for n in (16, 60):
        sp = SplineMeridian(n)
        a = sp.alpha
        for _ in range(20):
            c = rng.normal(size=6) / np.arange(1, 7) ** 2
            values = np.sin(a) + sum(c[k] * np.sin((k + 2) * a) for k in range(6))
            start, h = rng.uniform(0.0, np.pi), np.pi / (8 * n)  # maximum()'s window
            window = np.linspace(max(start - h, 0.0), min(start + h, np.pi), 40001)
            dense = (sp.interpolation(window, "odd") @ values).max()
            found = sp._refined_maximum(values, "odd", start, h)
            assert dense - 1e-14 <= found <= dense + 1e-12  # below: rounding (a few ulps)
