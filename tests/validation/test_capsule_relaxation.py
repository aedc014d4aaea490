"""Relaxation of a pre-stretched capsule back to its spherical reference (no field).

The capsule scene takes the *initial* shape as the membrane's reference (``Simulation``:
``reference = initial_shape(...)``, bound to the scene), and a run always starts from its
reference; there is no config key for a separate reference and no restart.  So these tests
work at the function level: the Simulation of a spherical capsule (reference = unit sphere)
is integrated with scipy's solve_ivp (BDF with the simulation's own Jacobian) from the state
of a volume-preserving spheroid of aspect 1.3 (or 1.01/1.02) at the same material labels
(node alpha_j of the sphere sits at (b cos alpha_j, a sin alpha_j) on the spheroid).

Reference (``ehdframe.analytic.capsule_small_deformation``): to first order the displacement
w = x - X of the spheroid is a_n P2 n + a_t dP2/dtheta t with a_n = 2 d/3, a_t = d/3,
d = b - a (semi-axes along / across the axis), and it relaxes by the linear ODE
d(a_n, a_t)/dt = L (a_n, a_t), L = Mob E / t_H (``capsule_p2_system``), eigenvalues
``capsule_relaxation_rates`` (nu = 1/2: -0.7363, -0.08279; nu = 0: -0.5104, -0.08956).  a_n,
a_t are measured as Legendre projections of w on the reference sphere,
a_n = (5/2) Int w_n P2 sin, a_t = (5/12) Int w_t dP2/dtheta sin.  Higher modes relax more
slowly (the slow rate of mode l is 0.066, 0.053, ... for l = 3, 4, ...), so DD itself does not
decay at the P2 rate at late times (its P4 content, O(d^2), takes over), but the P2 projection
does: the nonlinear forcing of P2 decays at >= 2 x 0.053.

Measured (N = 16, BDF rtol 1e-10, atol 1e-13, no filter change):
* aspect 1.3 (d = 0.275; the spheroid's w_n is exactly (2/3) d P2 + const): log-slope over
  t in [100, 130] vs the slow rate, relative (a_n, a_t): hookean 2.5e-5, 2.5e-5; skalak
  1.6e-5, 1.6e-5; neo_hookean 4.4e-5, 4.6e-5 (bound 1e-4; over [20, 40] still ~2% off: the
  nonlinear transient).  DD(130) = 2.6e-6 - 3.4e-6 from 0.130; the material points return to
  the reference, max |x - X| = 0.95e-6 - 1.7e-6 at t = 150 (bound 1e-5); volume drift <= 6.2e-8
  (bound 1e-6).
* aspect 1.005 and 1.01 (d = 0.00498, 0.00997): max_t |a/d - a_lin/d| / max|a_lin/d| over
  [0, 60] is 1.5e-3 / 3.1e-3 (a_n) -- O(d) -- and the two-point extrapolation in d removes it:
  a_n 1.5e-5, a_t 6.9e-6, DD 1.4e-5 (nu = 1/2); nu = 0: 4.9e-6, 2.4e-6, 4.9e-6 (bound 5e-5);
  with the pair (1.01, 1.02) these are 4x larger (5.8e-5): the remainder is O(d^2).
* linearised right-hand side at the rest state (central differences, h = 1e-6, N = 24): its
  eigenvalues nearest the l = 2, 3, 4 rates of the general-l Hookean matrix (derived here with
  sympy, see ``hookean_mode_matrix``; l = 2 is ``capsule_relaxation_rates``) match them to
  <= 1.6e-8 (hookean 1/2, 0, skalak; bound 1e-7).  At N = 16 the l = 4 rates are off by
  2e-7 (resolution), the P2 rates by <= 2.3e-9.
Run time: ~1 s per integration, 0.3 s per linearisation (single-threaded BLAS).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from _runs import build_simulation, capsule_config
from ehdframe.analytic.capsule_small_deformation import (capsule_p2_system,
                                                         capsule_relaxation_rates)
from ehdframe.analytic.stokes_sphere import lamb_mobility
from ehdframe.numerics.geometry import initial_shape

N = 16
LAWS = {"hookean": ("hookean", {"poisson_ratio": 0.5}, 0.5),
        "hookean_nu0": ("hookean", {"poisson_ratio": 0.0}, 0.0),
        "skalak": ("skalak", {"C": 1.0}, 0.5),
        "neo_hookean": ("neo_hookean", {}, 0.5)}


def simulation(law_key, n=N):
    law, params, _ = LAWS[law_key]
    return build_simulation(capsule_config(None, n=n, law=law, params=params))


def p2_modes(sim, state):
    """(a_n, a_t, DD, volume, max |x - X|) of a state against the spherical reference."""
    g, _ = sim.unpack(state)
    ref = sim.reference
    a = sim.spectral.alpha
    c, s = np.cos(a), np.sin(a)
    wy, wr = g.y - ref.y, g.r - ref.r
    w_n, w_t = wy * c + wr * s, -wy * s + wr * c
    p2, dp2 = 0.5 * (3 * c**2 - 1), -3 * s * c
    a_n = 2.5 * ref.integrate(w_n * p2) / (2 * np.pi)  # Int P2^2 sin = 2/5
    a_t = ref.integrate(w_t * dp2) / (2 * np.pi) / 2.4  # Int (dP2)^2 sin = 12/5
    return a_n, a_t, g.deformation, g.volume, max(np.abs(wy).max(), np.abs(wr).max())


def relax(law_key, aspect, t_end, n=N):
    sim = simulation(law_key, n)
    spheroid = initial_shape(sim.spectral, "spheroid", aspect)
    state0 = sim.pack(spheroid.y, spheroid.r, np.zeros((sim.n_states, n + 1)))
    t = np.arange(0.0, t_end + 0.5)
    sol = solve_ivp(sim.rhs, (0.0, t_end), state0, method="BDF", jac=sim.jacobian,
                    rtol=1e-10, atol=1e-13, t_eval=t)
    assert sol.status == 0, sol.message
    modes = np.array([p2_modes(sim, s) for s in sol.y.T])
    d = spheroid.y[0] - spheroid.r[n // 2]  # semi-axis along y minus the equatorial one
    return sim, sol.t, modes, d


def linear_p2(t, d, nu):
    lin, _, _ = capsule_p2_system(nu)
    a0 = np.array([2.0, 1.0]) * d / 3.0
    return np.array([expm(lin * tk) @ a0 for tk in t])


@pytest.mark.parametrize("law_key", ["hookean", "skalak", "neo_hookean"])
def test_prestretched_capsule_returns_to_sphere_at_the_p2_rate(law_key):
    sim, t, modes, d = relax(law_key, 1.3, 150.0)
    a_n, a_t, dd, volume, dist = modes.T
    nu = LAWS[law_key][2]
    slow = capsule_relaxation_rates(nu)[1]
    # initial state: the P2 projection of the spheroid is (2/3, 1/3) d (+ O(d^3))
    assert a_n[0] == pytest.approx(2 * d / 3, rel=1e-12)
    assert a_t[0] == pytest.approx(d / 3, rel=1e-12)
    assert dd[0] == pytest.approx((1.3 - 1) / (1.3 + 1), rel=1e-10)
    # DD -> 0 monotonically, and the material points go back to their reference positions
    assert np.all(np.diff(dd) < 0)
    assert dd[130] < 1e-5 and dist[-1] < 1e-5, (dd[130], dist[-1])
    # late-time decay of the P2 projection at the slow P2 rate of the linear theory
    i, j = 100, 130
    for amp in (a_n, a_t):
        slope = np.log(amp[j] / amp[i]) / (t[j] - t[i])
        assert abs(slope / slow - 1) < 1e-4, (law_key, slope, slow)
    # the other candidate rates (nu = 0 theory; P3 slow mode) are clearly excluded
    assert abs(capsule_relaxation_rates(0.5 - nu)[1] / slow - 1) > 5e-2
    assert abs(np.log(a_n[j] / a_n[i]) / (t[j] - t[i]) - slow) < 1e-2 * abs(0.066 - slow)
    # volume conserved
    assert np.abs(volume / volume[0] - 1).max() < 1e-6


@pytest.mark.parametrize("law_key", ["hookean", "hookean_nu0"])
def test_small_prestretch_follows_the_linear_relaxation(law_key):
    nu = LAWS[law_key][2]
    runs = [relax(law_key, aspect, 60.0) for aspect in (1.005, 1.01)]
    (_, t, m1, d1), (_, t2, m2, d2) = runs
    np.testing.assert_allclose(t, t2)
    lin = linear_p2(t, 1.0, nu)  # per unit d
    ref = {"a_n": lin[:, 0], "a_t": lin[:, 1], "dd": 0.75 * lin[:, 0]}
    cols = {"a_n": 0, "a_t": 1, "dd": 2}
    for key, col in cols.items():
        r1, r2 = m1[:, col] / d1, m2[:, col] / d2
        scale = np.abs(ref[key]).max()
        e1 = np.abs(r1 - ref[key]).max() / scale
        e2 = np.abs(r2 - ref[key]).max() / scale
        extrapolated = (d2 * r1 - d1 * r2) / (d2 - d1)
        ex = np.abs(extrapolated - ref[key]).max() / scale
        assert e1 < 5e-3 and e2 < 1e-2 and 1.8 < e2 / e1 < 2.2, (key, e1, e2)  # O(d)
        assert ex < 5e-5, (law_key, key, e1, e2, ex)


def hookean_mode_matrix(l, nu):
    """Elastic matrix of mode l (f_n = F_n P_l, f_t = F_t dP_l/dtheta) of the linear Hookean
    membrane on the unit sphere, w = a_n P_l n + a_t dP_l/dtheta t.  With L = l (l + 1):
        F_n = -(2 a_n - L a_t)/(1 - nu),   F_t = a_n/(1 - nu) - (L - 1 + nu) a_t/(1 - nu^2).
    Derivation: e_s = a_t P'' + a_n P, e_phi = a_t cot P' + a_n P, P'' + cot P' = -L P, the
    Hookean law and tau_n = -(T_s + T_phi), tau_t = dT_s/dtheta + cot (T_s - T_phi) (sympy);
    l = 2 gives ``hookean_p2_elastic_matrix``."""
    big = l * (l + 1)
    return np.array([[-2.0 / (1 - nu), big / (1 - nu)],
                     [1.0 / (1 - nu), -(big - 1 + nu) / (1 - nu**2)]])


def test_general_l_matrix_reduces_to_the_p2_one():
    from ehdframe.analytic.capsule_small_deformation import hookean_p2_elastic_matrix
    for nu in (0.0, 0.3, 0.5):
        np.testing.assert_allclose(hookean_mode_matrix(2, nu), hookean_p2_elastic_matrix(nu),
                                   rtol=1e-14)


@pytest.mark.parametrize("law_key", ["hookean", "hookean_nu0", "skalak"])
def test_linearised_rest_state_has_the_lamb_membrane_rates(law_key):
    """Central-difference Jacobian of the right-hand side at the reference sphere."""
    nu = LAWS[law_key][2]
    sim = simulation(law_key, n=24)
    s0 = sim.initial_state()
    h = 1e-6
    jac = np.empty((s0.size, s0.size))
    for j in range(s0.size):
        e = np.zeros(s0.size)
        e[j] = h
        jac[:, j] = (sim.rhs(0.0, s0 + e) - sim.rhs(0.0, s0 - e)) / (2 * h)
    eig = np.linalg.eigvals(jac)
    assert np.abs(sim.rhs(0.0, s0)).max() < 1e-13  # the reference is at rest
    np.testing.assert_allclose(capsule_relaxation_rates(nu),
                               np.sort(np.linalg.eigvals(lamb_mobility(2, 1.0)
                                                         @ hookean_mode_matrix(2, nu)).real))
    for l in (2, 3, 4):
        for rate in np.linalg.eigvals(lamb_mobility(l, 1.0) @ hookean_mode_matrix(l, nu)).real:
            nearest = eig[np.argmin(np.abs(eig - rate))]
            assert abs(nearest / rate - 1) < 1e-7, (law_key, l, rate, nearest)
