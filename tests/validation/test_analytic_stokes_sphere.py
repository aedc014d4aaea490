"""Independent checks of ehdframe.analytic.stokes_sphere.

* lam = 1: direct 3-D quadrature of the Stokeslet single layer u = (1/8pi) Int G f dS on the
  unit sphere (target rotated to the pole of the quadrature's spherical coordinates, Gauss-
  Legendre in the polar angle times trapezoid in the azimuth; the 1/r singularity is cancelled
  by the sin(alpha) Jacobian) -- written here, independent of the module.
* general lam: the Stokes equations, continuity and the interfacial stress balance checked by
  finite differences of the full Lamb field in Cartesian coordinates; reciprocity, positivity,
  rigid limit.
"""

import numpy as np
import pytest

from ehdframe.analytic import stokes_sphere as ss

RNG = np.random.default_rng(7)


# --------------------------------------------------------------------------------------------
# helpers: axisymmetric (axis y) spherical <-> Cartesian (x, y, z)
# --------------------------------------------------------------------------------------------
def _sph(p):
    r = np.linalg.norm(p, axis=-1)
    th = np.arccos(np.clip(p[..., 1] / r, -1, 1))
    ph = np.arctan2(p[..., 2], p[..., 0])
    return r, th, ph


def _basis(th, ph):
    er = np.stack([np.sin(th) * np.cos(ph), np.cos(th), np.sin(th) * np.sin(ph)], -1)
    et = np.stack([np.cos(th) * np.cos(ph), -np.sin(th), np.cos(th) * np.sin(ph)], -1)
    return er, et


def _traction_cart(p, fn_fun, ft_fun):
    _, th, ph = _sph(p)
    er, et = _basis(th, ph)
    return fn_fun(th)[..., None] * er + ft_fun(th)[..., None] * et


def _stokeslet_single_layer(x0, fn_fun, ft_fun, n_alpha=48, n_beta=48):
    """u(x0) = (1/(8 pi)) Int_{|x|=1} (I/r + r r/r^3) f(x) dS(x), x0 on the unit sphere."""
    x0 = np.asarray(x0, float)
    a = np.array([1.0, 0.0, 0.0]) if abs(x0[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
    e1 = a - x0 * (a @ x0)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(x0, e1)
    xg, wg = np.polynomial.legendre.leggauss(n_alpha)
    al = 0.5 * np.pi * (xg + 1)
    wa = 0.5 * np.pi * wg
    be = 2 * np.pi * np.arange(n_beta) / n_beta
    wb = 2 * np.pi / n_beta
    A, Bt = np.meshgrid(al, be, indexing="ij")
    dirb = np.cos(Bt)[..., None] * e1 + np.sin(Bt)[..., None] * e2
    x = np.cos(A)[..., None] * x0 + np.sin(A)[..., None] * dirb
    rhat = -np.sin(A / 2)[..., None] * x0 + np.cos(A / 2)[..., None] * dirb
    f = _traction_cart(x, fn_fun, ft_fun)
    # G f sin(alpha) = (f + rhat (rhat.f)) sin(alpha)/r, sin(alpha)/r = cos(alpha/2)
    integrand = (f + rhat * np.sum(rhat * f, -1)[..., None]) * np.cos(A / 2)[..., None]
    return np.einsum("ijk,i->k", integrand, wa) * wb / (8 * np.pi)


def _quad_surface_velocity(thetas, fn_fun, ft_fun, **kw):
    un, ut = [], []
    for th in thetas:
        ph = 0.37  # any azimuth (axisymmetry)
        er, et = _basis(np.array(th), np.array(ph))
        u = _stokeslet_single_layer(er, fn_fun, ft_fun, **kw)
        un.append(u @ er)
        ut.append(u @ et)
    return np.array(un), np.array(ut)


# --------------------------------------------------------------------------------------------
def test_quadrature_sanity_uniform_traction_and_stokes_law():
    # uniform traction f e_y: f_n = cos, f_t = -sin -> rigid translation U = 2f/3 (Stokes)
    th = np.array([0.0, 0.4, 1.3, np.pi / 2, 2.9, np.pi])
    un, ut = _quad_surface_velocity(th, np.cos, lambda t: -np.sin(t))
    U = ss.stokes_drag_velocity(1.0)
    np.testing.assert_allclose(un, U * np.cos(th), atol=1e-13)
    np.testing.assert_allclose(ut, -U * np.sin(th), atol=1e-13)
    assert abs(U - 2 / 3) < 1e-15
    assert ss.drop_translation_uniform_traction(1.0, 0.0) == ss.drop_translation_uniform_traction(1.0, 50.0)


@pytest.mark.parametrize("lam", [0.0, 0.5, 1.0, 10.0, 1e6])
def test_uniform_traction_any_lambda_is_rigid_translation(lam):
    M = ss.lamb_mobility(1, lam)
    Un, Ut = M @ np.array([1.0, 1.0])
    np.testing.assert_allclose([Un, Ut], [2 / 3, 2 / 3], rtol=1e-13)


def test_hadamard_rybczynski_from_lamb_and_limits():
    F = 4 * np.pi / 3  # f_n = (3F/(4 pi)) cos = cos, i.e. F_n = 1
    for lam in (0.0, 0.3, 1.0, 5.0):
        Un = (ss.lamb_mobility(1, lam) @ np.array([1.0, 0.0]))[0]
        assert abs(Un - ss.hadamard_rybczynski_velocity(F, lam)) < 1e-14
    assert abs(ss.hadamard_rybczynski_velocity(1.0, 1e12) - 1 / (6 * np.pi)) < 1e-12
    assert abs(ss.hadamard_rybczynski_velocity(1.0, 0.0) - 1 / (4 * np.pi)) < 1e-15
    # lam = 1 against the Stokeslet quadrature (normal traction cos only)
    th = np.array([0.2, 1.0, 2.2])
    un, ut = _quad_surface_velocity(th, np.cos, lambda t: 0 * t)
    u_n, u_t = ss.lamb_mode_surface_velocity(th, 1, 1.0, 1.0, 0.0)
    np.testing.assert_allclose(un, u_n, atol=1e-13)
    np.testing.assert_allclose(ut, u_t, atol=1e-13)


def test_lambda1_p2_modes_against_stokeslet_quadrature():
    th = np.array([0.0, 0.15, 0.7, 1.2, np.pi / 2, 2.0, 2.8, np.pi])
    P2 = lambda t: 0.5 * (3 * np.cos(t) ** 2 - 1)
    zero = lambda t: 0 * t
    # (i) f_n = P2
    un, ut = _quad_surface_velocity(th, P2, zero)
    a_n, a_t = ss.lamb_surface_velocity(th, 1.0, fn_p2=1.0)
    np.testing.assert_allclose(un, a_n, atol=1e-13)
    np.testing.assert_allclose(ut, a_t, atol=1e-13)
    np.testing.assert_allclose(a_n, 4 / 35 * P2(th), atol=1e-15)
    # (ii) f_t = sin(2 theta) along t
    un, ut = _quad_surface_velocity(th, zero, lambda t: np.sin(2 * t))
    a_n, a_t = ss.lamb_surface_velocity(th, 1.0, ft_sin2=1.0)
    np.testing.assert_allclose(un, a_n, atol=1e-13)
    np.testing.assert_allclose(ut, a_t, atol=1e-13)
    np.testing.assert_allclose(a_t, np.sin(2 * th) / 7, atol=1e-15)


def test_lambda1_higher_mode_against_quadrature():
    th = np.array([0.3, 1.1, 1.9])
    l, Fn, Ft = 3, 0.7, -1.3
    un, ut = _quad_surface_velocity(th, lambda t: Fn * ss.legendre_p(l, t),
                                    lambda t: Ft * ss.legendre_dp_dtheta(l, t))
    a_n, a_t = ss.lamb_mode_surface_velocity(th, l, 1.0, Fn, Ft)
    np.testing.assert_allclose(un, a_n, atol=1e-13)
    np.testing.assert_allclose(ut, a_t, atol=1e-13)


def test_incompressibility_of_quadrature_velocity():
    # Int u_n dS = 0 for the P2 tangential mode (velocity from the independent quadrature)
    x, w = np.polynomial.legendre.leggauss(12)
    un, _ = _quad_surface_velocity(np.arccos(x), lambda t: 0 * t, lambda t: np.sin(2 * t),
                                   n_alpha=32, n_beta=32)
    assert abs(2 * np.pi * np.sum(w * un)) < 1e-13
    assert abs(np.sum(w * un * 0.5 * (3 * x**2 - 1))) > 1e-2  # nonzero P2 part


@pytest.mark.parametrize("l", [1, 2, 3, 4])
def test_mobility_reciprocity_positivity_and_rigid_limit(l):
    for lam in (0.0, 0.2, 1.0, 9.0):
        W = np.diag([1.0, l * (l + 1)]) @ ss.lamb_mobility(l, lam)
        np.testing.assert_allclose(W, W.T, rtol=1e-13)
        assert np.all(np.linalg.eigvalsh(0.5 * (W + W.T)) > 0)
    for lam in (1e6, 1e9):
        M = ss.lamb_mobility(l, lam)
        if l == 1:  # rigid sphere: translation U = F/(6 pi), F = (4 pi/3)(F_n + 2 F_t)
            np.testing.assert_allclose(M, [[2 / 9, 4 / 9], [2 / 9, 4 / 9]], atol=2.0 / lam)
        else:  # rigid sphere: no surface motion
            assert np.max(np.abs(M)) < 2.0 / lam
    # lam -> 0 (bubble) finite
    assert np.all(np.isfinite(ss.lamb_mobility(l, 0.0)))


def test_mobility_equals_full_field_surface_values():
    th = np.linspace(0.1, 3.0, 7)
    for l in (1, 2, 3, 5):
        for lam in (0.0, 0.4, 3.0):
            Fn, Ft = RNG.normal(size=2)
            un, ut = ss.lamb_mode_surface_velocity(th, l, lam, Fn, Ft)
            for side in ("in", "out"):
                ur, uth, _ = ss.lamb_flow_field(1.0, th, l, lam, Fn, Ft, side=side)
                np.testing.assert_allclose(ur, un, atol=1e-13)
                np.testing.assert_allclose(uth, ut, atol=1e-13)


def _cart_field(p, l, lam, Fn, Ft, side):
    r, th, ph = _sph(p)
    ur, ut, pr = ss.lamb_flow_field(r, th, l, lam, Fn, Ft, side=side)
    er, et = _basis(th, ph)
    return ur[..., None] * er + ut[..., None] * et, pr


def _grad(fun, p, h):
    """Central-difference Jacobian J[i, j] = d fun_i / d x_j (fun returns vector)."""
    cols = []
    for e in np.eye(3):
        cols.append((fun(p + h * e) - fun(p - h * e)) / (2 * h))
    return np.stack(cols, -1)


@pytest.mark.parametrize("l,lam", [(1, 0.0), (2, 1.0), (2, 0.25), (2, 7.0), (3, 2.0)])
def test_lamb_field_solves_stokes_and_interface_conditions(l, lam):
    Fn, Ft = RNG.normal(size=2)
    h = 1e-4
    for side, rr in (("in", 0.6), ("out", 1.7)):
        visc = lam if side == "in" else 1.0
        for _ in range(3):
            d = RNG.normal(size=3)
            p = rr * d / np.linalg.norm(d)
            u = lambda q: _cart_field(q, l, lam, Fn, Ft, side)[0]
            pres = lambda q: np.array([_cart_field(q, l, lam, Fn, Ft, side)[1]])
            div = np.trace(_grad(u, p, h))
            assert abs(div) < 1e-7
            hh = 2e-3
            lap = sum(u(p + hh * e) + u(p - hh * e) - 2 * u(p) for e in np.eye(3)) / hh**2
            gp = _grad(pres, p, h)[0]
            scale = 1.0 + np.abs(gp).max()
            assert np.max(np.abs(visc * lap - gp)) < 1e-5 * scale
    # interface: continuity and stress balance (sigma_out - sigma_in).n + f = 0
    for _ in range(4):
        th, ph = RNG.uniform(0.05, np.pi - 0.05), RNG.uniform(0, 2 * np.pi)
        er, et = _basis(np.array(th), np.array(ph))
        p = er
        ui, pi = _cart_field(p, l, lam, Fn, Ft, "in")
        uo, po = _cart_field(p, l, lam, Fn, Ft, "out")
        np.testing.assert_allclose(ui, uo, atol=1e-13)
        Ji = _grad(lambda q: _cart_field(q, l, lam, Fn, Ft, "in")[0], p, h)
        Jo = _grad(lambda q: _cart_field(q, l, lam, Fn, Ft, "out")[0], p, h)
        Si = -pi * np.eye(3) + lam * (Ji + Ji.T)
        So = -po * np.eye(3) + (Jo + Jo.T)
        f = (Fn * ss.legendre_p(l, th)) * er + (Ft * ss.legendre_dp_dtheta(l, th)) * et
        np.testing.assert_allclose((So - Si) @ er + f, 0.0, atol=1e-7)


def test_legendre_dp_dtheta():
    th = np.linspace(0, np.pi, 11)
    np.testing.assert_allclose(ss.legendre_dp_dtheta(1, th), -np.sin(th), atol=1e-14)
    np.testing.assert_allclose(ss.legendre_dp_dtheta(2, th), -1.5 * np.sin(2 * th), atol=1e-14)
    h = 1e-6
    for l in (3, 4, 6):
        t = np.linspace(0.1, 3.0, 9)
        fd = (ss.legendre_p(l, t + h) - ss.legendre_p(l, t - h)) / (2 * h)
        np.testing.assert_allclose(ss.legendre_dp_dtheta(l, t), fd, atol=1e-8)


@pytest.mark.parametrize("lam", [0.0, 1.0, 4.0])
def test_drop_deformation_rate(lam):
    # relaxation (pure surface tension): classical 40(1+lam)/((3+2lam)(16+19lam))
    k = ss.drop_p2_relaxation_rate(lam)
    assert abs(ss.drop_p2_deformation_rate(1.0, lam) + k) < 1e-15
    # rate = u_n of Lamb with total normal traction fn2 - 4 eps (capillary P2 part)
    eps, fn2, ft2 = 0.03, 0.4, -0.2
    un, _ = ss.lamb_surface_velocity(0.0, lam, fn_p2=fn2 - 4 * eps, ft_sin2=ft2)
    assert abs(ss.drop_p2_deformation_rate(eps, lam, fn2, ft2) - un) < 1e-15
    es = ss.drop_p2_steady_amplitude(lam, fn2, ft2)
    assert abs(ss.drop_p2_deformation_rate(es, lam, fn2, ft2)) < 1e-15
    # exact solution satisfies the ODE
    t, h = 1.3, 1e-4
    d = (ss.drop_p2_amplitude(t + h, lam, fn2, ft2, 0.1) - ss.drop_p2_amplitude(t - h, lam, fn2, ft2, 0.1)) / (2 * h)
    e = ss.drop_p2_amplitude(t, lam, fn2, ft2, 0.1)
    assert abs(d - ss.drop_p2_deformation_rate(e, lam, fn2, ft2)) < 1e-8
    assert ss.drop_p2_amplitude(0.0, lam, fn2, ft2, 0.1) == pytest.approx(0.1, abs=1e-15)


def test_capillary_p2_curvature_coefficient():
    """K_s + K_phi of r = 1 + eps P2 is 2 + 4 eps P2 + O(eps^2) (used by the drop rate)."""
    eps = 1e-7
    th = np.linspace(0.2, 2.9, 9)
    c, sn = np.cos(th), np.sin(th)
    r = 1 + eps * 0.5 * (3 * c**2 - 1)
    rp = -3 * eps * sn * c
    rpp = -3 * eps * np.cos(2 * th)
    ks = (r**2 + 2 * rp**2 - r * rpp) / (r**2 + rp**2) ** 1.5
    # azimuthal: n_r / rho with rho = r sin, n_r = (r sin + ... ) -> use exact formula
    rho = r * np.sin(th)
    drho = rp * np.sin(th) + r * np.cos(th)
    dy = rp * np.cos(th) - r * np.sin(th)
    kphi = -dy / np.hypot(drho, dy) / rho
    P2 = 0.5 * (3 * np.cos(th) ** 2 - 1)
    np.testing.assert_allclose((ks + kphi - 2) / eps, 4 * P2, atol=1e-5)
