"""The quadrature points' geometry and the assembled operators by each path: the cached
transposed interpolation, the plain product, and a mirrored rule's half tensor (regression
checks of one computation done three ways), with the caches' size bound."""

import numpy as np

from ehdframe.numerics import quadrature
from ehdframe.numerics.geometry import Geometry
from ehdframe.numerics.operators import BoundaryOperators
from ehdframe.numerics.quadrature import TargetQuadrature
from ehdframe.numerics.spectral import SpectralMeridian


def _shape(n):
    sp = SpectralMeridian(n)
    a = sp.alpha
    return sp, Geometry(sp, 0.8 * np.cos(a) + 0.05 * np.cos(3 * a) + 0.03 * np.cos(2 * a),
                        1.1 * np.sin(a) + 0.04 * np.sin(2 * a))


def _unmirrored(sp):
    quad = TargetQuadrature(sp)
    quad.mirrored = False  # the full tensor's paths
    return quad


def test_the_transposed_interpolation_gives_the_plain_interpolation():
    for n in (12, 24):
        sp, g = _shape(n)
        quad = _unmirrored(sp)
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
    fast = BoundaryOperators(g, _unmirrored(sp))._quad_geometry
    fast_half = BoundaryOperators(g, TargetQuadrature(sp))._quad_geometry
    monkeypatch.setattr(quadrature, "FLAT_TRANSPOSED_MAX", 10)
    quad, half = _unmirrored(sp), TargetQuadrature(sp)
    assert quad.interp_flat_t("even") is None and quad.interp_flat_t("odd") is None
    assert half.half_flat_t("even") is None and half.half_flat_t("odd") is None
    slow, slow_half = (BoundaryOperators(g, q)._quad_geometry for q in (quad, half))
    for ref, other in ((fast, slow), (fast_half, slow_half)):
        for a, b in zip(ref, other):
            assert np.abs(a - b).max() < 1e-14 * max(1.0, np.abs(b).max())


def test_the_tanh_sinh_rule_is_mirrored():
    """Target N - i's points are pi minus target i's, in reverse order (the weights too, to
    rounding); so is the interpolation tensor (interp[N - i, q, j] = interp[i, Q - 1 - q, N - j])."""
    for n in (9, 12, 17, 24):
        quad = TargetQuadrature(SpectralMeridian(n))
        assert quad.mirrored
        assert np.abs(np.pi - quad.points[::-1, ::-1] - quad.points).max() < 1e-14
        assert np.abs(quad.weights[::-1, ::-1] - quad.weights).max() < 1e-15
        for parity in ("even", "odd"):
            full = quad.interp_even if parity == "even" else quad.interp_odd
            assert np.abs(full[::-1, ::-1, ::-1] - full).max() < 1e-13
            assert np.array_equal(quad.half(parity), full[:n // 2 + 1])


def test_the_half_tensor_gives_the_full_tensors_operators():
    """Geometry at the points and every operator from the half tensor equal those from the
    full one, for even and odd N.  The mirrored points equal the stored ones to rounding, so
    the geometry agrees to a few ulps; the double layers amplify that as the plain
    differences x - x0 do (by ~1/d^2 at the closest far pairs), hence their tolerance."""
    for n in (11, 12, 17, 24):
        sp, g = _shape(n)
        half, full = BoundaryOperators(g, TargetQuadrature(sp)), BoundaryOperators(
            g, _unmirrored(sp))
        for a, b in zip(half._quad_geometry, full._quad_geometry):
            assert np.abs(a - b).max() < 4e-14 * max(1.0, np.abs(b).max())
        for name, tol in (("laplace_single", 2e-14), ("stokes_single", 4e-14),
                          ("laplace_double", 2e-12), ("stokes_double", 2e-12)):
            a, b = getattr(half, name), getattr(full, name)
            assert np.abs(a - b).max() < tol * np.abs(b).max(), name


def test_operators_of_a_mirrored_rule_never_build_the_full_tensor():
    """The point of the mirror: half the interpolation tensor in memory."""
    sp, g = _shape(20)
    quad = TargetQuadrature(sp)
    ops = BoundaryOperators(g, quad)
    ops.expect_stokes()
    ops.laplace_single, ops.stokes_single, ops.stokes_double
    assert "interp_even" not in quad.__dict__ and "interp_odd" not in quad.__dict__


def test_the_double_layer_of_one_is_minus_a_half_with_the_half_tensor():
    """Validation (Gauss's identity D[1] = -1/2 on any closed surface) of the mirrored path."""
    for n in (18, 33, 64):
        sp, g = _shape(n)
        d = BoundaryOperators(g, TargetQuadrature(sp)).laplace_double
        assert np.abs(d.sum(axis=1) + 0.5).max() < 2e-13
