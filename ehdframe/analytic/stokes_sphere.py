r"""Stokes flow around and inside a spherical drop (radius a = 1) driven by an interfacial traction.

Conventions (ehdframe)
----------------------
* Axis y; polar angle theta from +y; ``n = e_r``; ``t = e_theta`` (increasing theta, north ->
  south).  Outer viscosity 1 (stress scale = velocity scale x mu_out / a), inner viscosity
  ``lam`` (lambda = mu_in/mu_out >= 0).
* ``f = f_n n + f_t t`` is the traction (force per area) the interface exerts *on the fluids*;
  the stress jump is ``(sigma_out - sigma_in) . n = -f``.  For lam = 1 the velocity is the
  single layer ``u(x0) = (1/(8 pi)) Int G(x0, x) f(x) dS``, ``G = I/r + r r/r^3``.

Lamb's solution (axisymmetric, degree l)
----------------------------------------
With the Stokes stream function ``psi = R(r) sin^2(theta) P_l'(cos theta)``, the velocity is::

    u_r = l(l+1) R(r) P_l(cos theta) / r^2,    u_theta = (R'(r)/r) dP_l/dtheta,

divergence-free for any R; it solves Stokes' equations for ``R = r^{l+1}, r^{l+3}`` (regular at
the centre) and ``R = r^{2-l}, r^{-l}`` (decaying).  The harmonic pressures (obtained from
``grad p = mu lap u``, sympy) are::

    inside : R = a1 r^{l+1} + a2 r^{l+3},  p = lam 2 (l+1)(2l+3) a2 r^l P_l,
    outside: R = b1 r^{2-l} + b2 r^{-l},   p =     2 l (2l-1)   b1 r^{-l-1} P_l.

With ``f_n = F_n P_l`` and ``f_t = F_t dP_l/dtheta`` the four conditions at r = 1 (continuity of
u_r, u_theta; jumps of sigma_rr and sigma_rtheta) are the linear system of
:func:`lamb_flow_coefficients`; eliminating gives the surface velocity
``u_n = U_n P_l``, ``u_t = U_t dP_l/dtheta`` with (sympy, general l)::

    D   = [2 (l^2 - 1) lam + 2 l^2 + 1] [(2 l^2 + 4 l + 3) lam + 2 l^2 + 4 l]
    U_n = l (l+1) [(2l+1)(1+lam) F_n + 3 (l (1+lam) + lam) F_t] / D
    U_t = [3 (l (1+lam) + lam) F_n + ((1+lam)(2 l^3 + 3 l^2 + 4 l) + 3 lam) F_t] / D

l = 2: ``U_n = 2 [5(1+lam) F_n + 3(2+3lam) F_t] / ((3+2lam)(16+19lam))``,
``U_t = [(2+3lam) F_n + (12+13lam) F_t] / ((3+2lam)(16+19lam))``; lam = 1:
``U_n = (4 F_n + 6 F_t)/35``, ``U_t = (F_n + 5 F_t)/35``.  The drop-relaxation rate
``40(1+lam)/((3+2lam)(16+19lam))`` (Rallison 1984) follows.  Note ``sin(2 theta) =
-(2/3) dP2/dtheta``.  The tests check the Stokes equations, the stress balance and the
continuity by finite differences, lam = 1 against a direct 3-D Stokeslet quadrature, the
reciprocity and positivity of the mobility, and the rigid limit lam -> inf.
"""

from __future__ import annotations

import numpy as np
from scipy.special import eval_legendre

__all__ = [
    "legendre_p",
    "legendre_dp_dtheta",
    "stokes_drag_velocity",
    "drop_translation_uniform_traction",
    "hadamard_rybczynski_velocity",
    "lamb_mobility",
    "lamb_mode_surface_velocity",
    "lamb_surface_velocity",
    "lamb_flow_coefficients",
    "lamb_flow_field",
    "drop_p2_relaxation_rate",
    "drop_p2_deformation_rate",
    "drop_p2_steady_amplitude",
    "drop_p2_amplitude",
]


def legendre_p(l, theta):
    """``P_l(cos theta)``."""
    return eval_legendre(l, np.cos(theta))


def legendre_dp_dtheta(l, theta):
    """``d P_l(cos theta) / d theta = -sin(theta) P_l'(cos theta)``.

    Uses ``(1 - x^2) P_l'(x) = l (P_{l-1}(x) - x P_l(x))``, i.e.
    ``dP_l/dtheta = -l (P_{l-1} - x P_l)/sin(theta)``, with the regular value 0 at the poles;
    l = 1: ``-sin``, l = 2: ``-3 sin cos = -(3/2) sin(2 theta)``.
    """
    theta = np.asarray(theta, float)
    x, s = np.cos(theta), np.sin(theta)
    if l == 0:
        return np.zeros_like(theta)
    with np.errstate(divide="ignore", invalid="ignore"):
        d = -l * (eval_legendre(l - 1, x) - x * eval_legendre(l, x)) / s
    return np.where(np.abs(s) < 1e-300, 0.0, d)


# --------------------------------------------------------------------------------------------
# translation
# --------------------------------------------------------------------------------------------
def stokes_drag_velocity(f, a=1.0, mu=1.0):
    """Velocity ``U = 2 a f/(3 mu)`` of a rigid sphere carrying a uniform traction ``f``.

    Stokes' law ``F = 6 pi mu a U`` with ``F = 4 pi a^2 f``.  (Conversely the traction on a
    translating rigid sphere is uniform, ``-3 mu U/(2a)``.)
    """
    return 2.0 * a * np.asarray(f, float) / (3.0 * mu)


def drop_translation_uniform_traction(f, lam, a=1.0, mu=1.0):
    """Velocity of a spherical drop of any viscosity ratio under a uniform vector traction f e_y.

    ``U = 2 a f/(3 mu)``, independent of lam: the outer Stokes-drag flow of a rigid sphere has a
    uniform surface traction and the inner fluid in rigid translation (uniform pressure) adds
    none, so this pair satisfies every interface condition; the drop surface moves rigidly.
    Lamb l = 1 check: f_n = f P1, f_t = f dP1/dtheta (i.e. -f sin), so ``F_n = F_t = f`` and
    ``U_n = U_t = 2f/3`` for every lam.
    """
    del lam  # documented independence
    return stokes_drag_velocity(f, a, mu)


def hadamard_rybczynski_velocity(F, lam, a=1.0, mu=1.0):
    """Hadamard-Rybczynski velocity ``U = F (1 + lam) / (2 pi mu a (2 + 3 lam))``.

    Drop driven by a net force F exerted as a *normal* traction
    ``f_n = (3 F/(4 pi a^2)) cos(theta)`` (equivalent to a uniform body force on the inner
    fluid, whose hydrostatic pressure becomes such a traction jump).  Lamb l = 1 with
    ``F_t = 0``: ``U_n = 2 F_n (1+lam)/(3 (2+3lam))``.  lam -> inf gives Stokes' law, lam = 0 the
    bubble ``F/(4 pi mu a)``.
    """
    return np.asarray(F, float) * (1.0 + lam) / (2.0 * np.pi * mu * a * (2.0 + 3.0 * lam))


# --------------------------------------------------------------------------------------------
# Lamb's solution
# --------------------------------------------------------------------------------------------
def lamb_mobility(l, lam):
    """Surface mobility matrix ``M`` of mode l: ``(U_n, U_t) = M (F_n, F_t)``.

    ``f_n = F_n P_l``, ``f_t = F_t dP_l/dtheta`` (force/area on the fluids),
    ``u_n = U_n P_l``, ``u_t = U_t dP_l/dtheta``; formula in the module docstring.  The matrix
    ``diag(1, l(l+1)) M`` is symmetric (Lorentz reciprocity) and positive definite
    (dissipation).  Rigid limit lam -> inf: ``M -> 0`` for l >= 2; for l = 1 the drop becomes a
    rigid sphere translating with ``U = F/(6 pi)``, ``M -> [[2/9, 4/9], [2/9, 4/9]]``.
    """
    if l < 1:
        raise ValueError("l >= 1")
    lam = float(lam)
    D = (2 * (l * l - 1) * lam + 2 * l * l + 1) * ((2 * l * l + 4 * l + 3) * lam + 2 * l * l + 4 * l)
    c = 3.0 * (l * (1 + lam) + lam)
    return np.array([[l * (l + 1) * (2 * l + 1) * (1 + lam), l * (l + 1) * c],
                     [c, (1 + lam) * (2 * l**3 + 3 * l**2 + 4 * l) + 3 * lam]]) / D


def lamb_mode_surface_velocity(theta, l, lam, Fn=0.0, Ft=0.0):
    """Surface velocity ``(u_n, u_t)`` of a drop under ``f_n = Fn P_l``, ``f_t = Ft dP_l/dtheta``.

    ``u_n = U_n P_l(cos theta)``, ``u_t = U_t dP_l/dtheta`` with ``(U_n, U_t) =
    lamb_mobility(l, lam) @ (Fn, Ft)``.
    """
    Un, Ut = lamb_mobility(l, lam) @ np.array([Fn, Ft], float)
    return Un * legendre_p(l, theta), Ut * legendre_dp_dtheta(l, theta)


def lamb_surface_velocity(theta, lam, fn_p2=0.0, ft_sin2=0.0):
    """Surface velocity of a drop under ``f_n = fn_p2 P2(cos)`` and ``f_t = ft_sin2 sin(2 theta)``.

    Brief's cases (i) ``f_n = P2`` and (ii) ``f_t = sin 2theta`` (t along increasing theta).
    With ``F_t = -(2/3) ft_sin2`` in the dP2/dtheta basis, ``dP2/dtheta = -(3/2) sin 2theta``::

        u_n = 2 [5 (1+lam) fn_p2 - 2 (2+3lam) ft_sin2] P2 / ((3+2lam)(16+19lam))
        u_t = [-(3/2)(2+3lam) fn_p2 + (12+13lam) ft_sin2] sin(2theta) / ((3+2lam)(16+19lam))

    lam = 1: (i) ``u_n = (4/35) P2``, ``u_t = -(3/70) sin 2theta``;
    (ii) ``u_n = -(4/35) P2``, ``u_t = (1/7) sin 2theta``.
    """
    return lamb_mode_surface_velocity(theta, 2, lam, fn_p2, -2.0 * ft_sin2 / 3.0)


def lamb_flow_coefficients(l, lam, Fn=0.0, Ft=0.0):
    """Coefficients ``(a1, a2, b1, b2)`` of Lamb's solution (module docstring).

    Linear system at r = 1 (rows: [u_r]/(P_l), [u_theta]/(dP_l), ([sigma_rr] + f_n)/P_l,
    ([sigma_rtheta] + f_t)/dP_l, jumps = out - in; derived with sympy for l = 1..7 and
    fitted/verified as polynomials in l)::

        [ l(l+1)              l(l+1)                  -l(l+1)             -l(l+1)        ] [a1]   [  0 ]
        [ l+1                 l+3                      l-2                  l             ] [a2] = [  0 ]
        [-2lam l(l-1)(l+1)   -2lam (l+1)(l^2-l-3)     -2l(l^2+3l-1)       -2l(l+1)(l+2)  ] [b1]   [-Fn ]
        [-2lam (l-1)(l+1)    -2lam l(l+2)              2(l-1)(l+1)          2l(l+2)       ] [b2]   [-Ft ]
    """
    M = np.array([
        [l * (l + 1), l * (l + 1), -l * (l + 1), -l * (l + 1)],
        [l + 1, l + 3, l - 2, l],
        [-2 * lam * l * (l - 1) * (l + 1), -2 * lam * (l + 1) * (l * l - l - 3),
         -2 * l * (l * l + 3 * l - 1), -2 * l * (l + 1) * (l + 2)],
        [-2 * lam * (l - 1) * (l + 1), -2 * lam * l * (l + 2), 2 * (l - 1) * (l + 1), 2 * l * (l + 2)],
    ], float)
    return tuple(np.linalg.solve(M, np.array([0.0, 0.0, -Fn, -Ft])))


def lamb_flow_field(r, theta, l, lam, Fn=0.0, Ft=0.0, side=None):
    """Velocity ``(u_r, u_theta)`` and pressure ``p`` of Lamb's solution at ``(r, theta)``.

    ``side="in"`` / ``"out"`` evaluates the inner / outer expression at every point (both extend
    analytically across r = 1, convenient for one-sided derivatives at the interface);
    ``side=None`` picks inner for r < 1 and outer for r >= 1.  Formulas in the module docstring.
    """
    r = np.asarray(r, float)
    theta = np.asarray(theta, float)
    a1, a2, b1, b2 = lamb_flow_coefficients(l, lam, Fn, Ft)
    P, dP = legendre_p(l, theta), legendre_dp_dtheta(l, theta)

    def inner():
        R = a1 * r ** (l + 1) + a2 * r ** (l + 3)
        Rp = (l + 1) * a1 * r**l + (l + 3) * a2 * r ** (l + 2)
        p = lam * 2 * (l + 1) * (2 * l + 3) * a2 * r**l * P
        return l * (l + 1) * R * P / r**2, Rp / r * dP, p

    def outer():
        R = b1 * r ** (2.0 - l) + b2 * r ** (-float(l))
        Rp = (2.0 - l) * b1 * r ** (1.0 - l) - l * b2 * r ** (-l - 1.0)
        p = 2 * l * (2 * l - 1) * b1 * r ** (-l - 1.0) * P
        return l * (l + 1) * R * P / r**2, Rp / r * dP, p

    if side == "in":
        return inner()
    if side == "out":
        return outer()
    ui, uo = inner(), outer()
    m = r < 1.0
    return tuple(np.where(m, a, b) for a, b in zip(ui, uo))


# --------------------------------------------------------------------------------------------
# small deformation of a drop (surface tension)
# --------------------------------------------------------------------------------------------
def drop_p2_relaxation_rate(lam):
    """Relaxation rate ``k = 40 (1 + lam)/((3 + 2 lam)(16 + 19 lam))`` of a P2 drop shape mode.

    Units: time mu_out a/gamma.  From :func:`drop_p2_deformation_rate` with no forcing.
    """
    return 40.0 * (1.0 + lam) / ((3.0 + 2.0 * lam) * (16.0 + 19.0 * lam))


def drop_p2_deformation_rate(eps, lam, fn2=0.0, ft2=0.0):
    """``d eps/dt`` for a nearly spherical drop ``r = 1 + eps(t) P2(cos theta)``.

    Units: stress gamma/a, velocity gamma/mu_out, time mu_out a/gamma (to apply an electric
    traction, pass ``fn2 = Ca tau_n2``, ``ft2 = Ca tau_t2`` with Ca = a eps_e eps0 E0^2/gamma).
    Imposed traction on the fluids ``f_n = fn2 P2``, ``f_t = ft2 sin(2 theta)``; surface tension
    adds ``-gamma (K_s + K_phi) n`` with ``K_s + K_phi = 2 + (l-1)(l+2) eps P_l = 2 + 4 eps P2``
    to first order (the constant part is balanced by the pressure jump).  Kinematics
    ``d eps/dt P2 = u_n`` and Lamb l = 2 give::

        d eps/dt = 2 [5 (1+lam)(fn2 - 4 eps) - 2 (2+3lam) ft2] / ((3+2lam)(16+19lam)).

    DD = (L - B)/(L + B) = 3 eps/4 to first order.
    """
    return 2.0 * (5.0 * (1.0 + lam) * (fn2 - 4.0 * eps) - 2.0 * (2.0 + 3.0 * lam) * ft2) / (
        (3.0 + 2.0 * lam) * (16.0 + 19.0 * lam))


def drop_p2_steady_amplitude(lam, fn2=0.0, ft2=0.0):
    """Steady P2 amplitude ``eps = [fn2 - 2 (2+3lam) ft2/(5 (1+lam))]/4`` (zero of the rate)."""
    return (fn2 - 2.0 * (2.0 + 3.0 * lam) * ft2 / (5.0 * (1.0 + lam))) / 4.0


def drop_p2_amplitude(t, lam, fn2=0.0, ft2=0.0, eps0=0.0):
    """Exact solution ``eps(t) = eps_s + (eps0 - eps_s) exp(-k t)`` for constant forcing."""
    es = drop_p2_steady_amplitude(lam, fn2, ft2)
    return es + (eps0 - es) * np.exp(-drop_p2_relaxation_rate(lam) * np.asarray(t, float))
