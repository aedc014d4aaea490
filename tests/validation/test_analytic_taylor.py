"""Checks of ehdframe.analytic.taylor: formula vs. derivation from Lamb + Maxwell, limits,
circulation vs. Lamb's solution, transient drop ODE vs. quadrature-projected tractions."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from ehdframe.analytic import sphere_electrostatics as se
from ehdframe.analytic import stokes_sphere as ss
from ehdframe.analytic import taylor as ty

CASES = [(0.1, 1.0, 1.0), (10.0, 1.0, 1.0), (2.0, 5.0, 0.0), (0.5, 0.3, 3.0), (3.0, 3.0, 0.7),
         (1.0, 1.0, 1.0), (20.0, 2.0, 100.0)]


@pytest.mark.parametrize("R,Q,lam", CASES)
def test_taylor_formula_equals_lamb_maxwell_derivation(R, Q, lam):
    for Ca in (0.01, 0.3):
        assert ty.taylor_dd(Ca, R, Q, lam) == pytest.approx(ty.taylor_dd_from_lamb(Ca, R, Q, lam),
                                                            rel=1e-13, abs=1e-16)
        assert ty.perfect_dielectric_dd(Ca, Q) == pytest.approx(
            ty.perfect_dielectric_dd_from_lamb(Ca, Q, lam), rel=1e-13, abs=1e-16)


def test_taylor_limits():
    # R = Q: no free charge, leaky drop behaves as a perfect dielectric
    for Q in (0.2, 1.0, 4.0):
        assert ty.taylor_dd(0.1, Q, Q, 0.3) == pytest.approx(ty.perfect_dielectric_dd(0.1, Q), rel=1e-13, abs=1e-16)
    assert ty.taylor_dd(1.0, 1.0, 1.0, 2.0) == 0.0
    # oblate for R < Q region (e.g. R = 0.1, Q = 1), prolate for R = 10, Q = 1
    assert ty.taylor_dd(0.1, 0.1, 1.0) < 0 < ty.taylor_dd(0.1, 10.0, 1.0)
    # lam -> inf
    R, Q = 2.0, 4.0
    lim = 9 * (R**2 + 1 - 2 * Q + 9 * (R - Q) / 5) / (16 * (2 + R) ** 2)
    assert ty.taylor_dd(1.0, R, Q, 1e12) == pytest.approx(lim, rel=1e-10)


@pytest.mark.parametrize("R,Q,lam", CASES)
def test_taylor_circulation_vs_lamb(R, Q, lam):
    th = np.linspace(0, np.pi, 19)
    Ca = 0.2
    f = se.leaky_dielectric_sphere(th, R, Q, Ca)
    tt2 = f.tau_t[4] / np.sin(2 * th[4])  # tangential Maxwell traction, sin(2 theta) mode
    # normal P2 traction (electric + capillary) of the steady drop = the one giving u_n = 0
    fn = 2 * (2 + 3 * lam) * tt2 / (5 * (1 + lam))
    un, ut = ss.lamb_surface_velocity(th, lam, fn_p2=fn, ft_sin2=tt2)
    np.testing.assert_allclose(un, 0.0, atol=1e-15)
    vn, vt = ty.taylor_surface_velocity(th, Ca, R, Q, lam)
    np.testing.assert_allclose(ut, vt, atol=1e-15)
    # and this normal traction is indeed Ca tau_n2 - 4 eps_steady
    eps = ty.taylor_dd(Ca, R, Q, lam) / 0.75
    _, tn2, _ = se.stress_modes(*se.leaky_dielectric_amplitudes(R), Q)
    assert Ca * tn2 - 4 * eps == pytest.approx(fn, abs=1e-14)
    # full flow field: surface values and decay
    ur, uth, _ = ty.taylor_flow_field(1.0, th, Ca, R, Q, lam, side="out")
    np.testing.assert_allclose(ur, 0.0, atol=1e-15)
    np.testing.assert_allclose(uth, vt, atol=1e-15)
    # far field: stresslet decay u ~ 1/r^2
    u50 = ty.taylor_flow_field(50.0, th, Ca, R, Q, lam)[0]
    u100 = ty.taylor_flow_field(100.0, th, Ca, R, Q, lam)[0]
    np.testing.assert_allclose(u100 * 100**2, u50 * 50**2, rtol=1e-3, atol=1e-14)


def test_taylor_circulation_direction():
    # R > Q: from the equator to the poles (u_t < 0 in the northern hemisphere)
    _, ut = ty.taylor_surface_velocity(np.pi / 4, 1.0, 10.0, 1.0)
    assert ut < 0
    _, ut = ty.taylor_surface_velocity(np.pi / 4, 1.0, 0.1, 1.0)
    assert ut > 0


@pytest.mark.parametrize("R,Q,lam,tH", [(0.1, 1.0, 1.0, 1.0), (10.0, 1.0, 0.5, 3.0), (2.0, 5.0, 2.0, 0.2)])
def test_drop_transient_ode(R, Q, lam, tH):
    Ca = 0.05
    x, w = np.polynomial.legendre.leggauss(16)
    th = np.arccos(x)
    P2 = 0.5 * (3 * x**2 - 1)

    def rhs(t, y):
        f = se.leaky_dielectric_sphere_transient(t, th, R, Q, Ca)
        fn2 = 2.5 * np.sum(w * f.tau_n * P2)
        # sin(2theta) mode by projection: <g, sin2> / <sin2, sin2>, <sin2,sin2> = 16/15 (dx)
        ft2 = np.sum(w * f.tau_t * np.sin(2 * th)) / (16 / 15)
        return [ss.drop_p2_deformation_rate(y[0], lam, fn2, ft2) / tH]

    ts = np.array([0.0, 0.3, 2.0, 10.0, 40.0])
    sol = solve_ivp(rhs, (0, ts[-1]), [0.0], t_eval=ts, rtol=1e-11, atol=1e-14, method="DOP853")
    dd = ty.drop_dd_transient(ts, Ca, R, Q, lam, tH)
    np.testing.assert_allclose(dd, 0.75 * sol.y[0], atol=1e-11)
    assert dd[0] == pytest.approx(0.0, abs=1e-15)
    assert ty.drop_dd_transient(1e4, Ca, R, Q, lam, tH) == pytest.approx(ty.taylor_dd(Ca, R, Q, lam), rel=1e-12)
    assert ty.drop_dd_transient(1e4, Ca, R, Q, lam, tH, model="perfect") == pytest.approx(
        ty.perfect_dielectric_dd(Ca, Q), rel=1e-12, abs=1e-16)
    # quasi-static charge: DD_s (1 - exp(-k t/t_H))
    k = ss.drop_p2_relaxation_rate(lam)
    np.testing.assert_allclose(ty.drop_dd_transient(ts, Ca, R, Q, lam, tH, model="leaky"),
                               ty.taylor_dd(Ca, R, Q, lam) * (1 - np.exp(-k * ts / tH)), atol=1e-15)
