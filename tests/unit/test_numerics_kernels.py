"""Ring kernels against direct azimuthal quadrature of the 3-D kernels (docs/theory.md §9).

Reference: the free-space kernels in 3-D, field point x0 = (y0, r0, 0), ring point
x(phi) = (y, r cos phi, r sin phi), outward normal n(phi) = (n_y, n_r cos phi, n_r sin phi),
integrated over phi in [0, 2 pi] by ``scipy.integrate.quad`` (epsrel 1e-13):

* Laplace single layer  Int r dphi / (4 pi R)
* Laplace double layer  Int r dphi n . grad_x (1/(4 pi R)) = -Int r n.(x - x0) / (4 pi R^3) dphi
* Stokeslet  M_ab = Int r dphi e_a(x0) . G(x - x0) . e_b(phi),  G = I/R + (x - x0)(x - x0)/R^3,
  a in {y, r at x0}, b in {y, e_r(phi)}.

The integrands are written in exact algebraic forms that avoid floating-point cancellation,
otherwise the *reference* loses digits (not the kernels under test):
R^2 = yh^2 + (r - r0)^2 + 4 r r0 sin^2(phi/2); near the axis (b = 2 r r0/s < 1/2) the
cos(phi)-weighted parts, whose integrals vanish like r r0, are integrated as
cos(phi) [g(R) - g(R_m)] with R_m^2 = s (Int_0^pi cos = 0), the difference formed from
R_m^2 - R^2 = 2 r r0 cos(phi); away from the axis the factored forms
r - r0 cos = dr + r0 (1 - cos), r cos - r0 = dr - r (1 - cos) are used.

Measured (this file's pairs): largest relative error 7e-14 over every kernel and every class of
pair (generic, near-axis r or r0 down to 1e-6, r0 = 0, near-singular d = 1e-3 and 1e-4,
near-singular next to the pole); tolerance 1e-12.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from ehdframe.numerics.ring_kernels import SERIES_SWITCH, RingPairs, _COEFFS, _series_stacked

RTOL = 1e-12
KERNELS = ("ls", "ld", "yy", "yr", "ry", "rr")


def direct_kernels(y0, r0, y, r, n_y, n_r) -> dict[str, float]:
    """All ring kernels of one pair by adaptive quadrature over the azimuth."""
    yh, dr = y - y0, r - r0
    s = yh**2 + r**2 + r0**2
    rm = np.sqrt(s)
    near_axis = 2.0 * r * r0 / s < 0.5

    def big_r(p):
        return np.sqrt(yh**2 + dr**2 + 4.0 * r * r0 * np.sin(0.5 * p) ** 2)

    def one_minus_cos(p):
        return 2.0 * np.sin(0.5 * p) ** 2

    def d1(p):  # 1/R - 1/R_m without cancellation
        rp = big_r(p)
        return 2.0 * r * r0 * np.cos(p) / (rp * rm * (rp + rm))

    def d3(p):  # 1/R^3 - 1/R_m^3
        rp = big_r(p)
        return d1(p) * (1.0 / rp**2 + 1.0 / (rp * rm) + 1.0 / rm**2)

    funcs = {
        "ls": lambda p: r / (4.0 * np.pi * big_r(p)),
        "ld": lambda p: -r * (n_y * yh + n_r * (dr + r0 * one_minus_cos(p)))
        / (4.0 * np.pi * big_r(p) ** 3),
        "yy": lambda p: r * (1.0 / big_r(p) + yh**2 / big_r(p) ** 3),
    }
    if near_axis:
        funcs |= {
            "yr": lambda p: r * yh * (r / big_r(p) ** 3 - r0 * np.cos(p) * d3(p)),
            "ry": lambda p: r * yh * (r * np.cos(p) * d3(p) - r0 / big_r(p) ** 3),
            "rr": lambda p: r * (np.cos(p) * d1(p) + (r**2 + r0**2) * np.cos(p) * d3(p)
                                 - r * r0 * (1.0 + np.cos(p) ** 2) / big_r(p) ** 3),
        }
    else:
        funcs |= {
            "yr": lambda p: r * yh * (dr + r0 * one_minus_cos(p)) / big_r(p) ** 3,
            "ry": lambda p: r * yh * (dr - r * one_minus_cos(p)) / big_r(p) ** 3,
            "rr": lambda p: r * (np.cos(p) / big_r(p) + (dr - r * one_minus_cos(p))
                                 * (dr + r0 * one_minus_cos(p)) / big_r(p) ** 3),
        }
    d = np.hypot(yh, dr)
    # break points at the width of the near-singular peak at phi = 0
    points = [x for x in (d / r) * np.array([1.0, 10.0, 100.0]) if 0.0 < x < np.pi] if r else []
    out = {}
    for name, f in funcs.items():
        value, _ = quad(f, 0.0, np.pi, epsabs=0.0, epsrel=1e-13, limit=1000,
                        points=points or None)
        out[name] = 2.0 * value  # integrands even in phi
    return out


def _pairs() -> dict[str, np.ndarray]:
    """Named classes of (y0, r0, y, r) pairs; random but reproducible."""
    rng = np.random.default_rng(20240601)
    u = rng.uniform
    classes: dict[str, list] = {"generic": [], "near_axis_target": [], "near_axis_ring": [],
                                "axis_target": [], "near_singular_1e-3": [],
                                "near_singular_1e-4": [], "near_singular_near_pole": [],
                                "on_sphere_near_singular": []}
    for _ in range(12):
        classes["generic"].append((u(-1, 1), u(0.05, 1.5), u(-1, 1), u(0.05, 1.5)))
    for _ in range(8):
        classes["near_axis_target"].append((u(-1, 1), 10 ** u(-6, -1.5), u(-1, 1), u(0.05, 1.5)))
        classes["near_axis_ring"].append((u(-1, 1), u(0.05, 1.5), u(-1, 1), 10 ** u(-6, -1.5)))
    for _ in range(4):
        classes["axis_target"].append((u(-1, 1), 0.0, u(-1, 1), u(0.05, 1.5)))
    for dist, key in ((1e-3, "near_singular_1e-3"), (1e-4, "near_singular_1e-4")):
        for _ in range(6):
            y0, r0, ang = u(-1, 1), u(0.05, 1.5), u(0, 2 * np.pi)
            classes[key].append((y0, r0, y0 + dist * np.cos(ang), r0 + dist * np.sin(ang)))
    for _ in range(4):  # both points within 2e-3 of the axis, 1e-4 apart
        y0, r0, ang = u(-1, 1), u(1e-3, 2e-3), u(0, 2 * np.pi)
        classes["near_singular_near_pole"].append(
            (y0, r0, y0 + 1e-4 * np.cos(ang), r0 + 1e-4 * np.sin(ang)))
    for _ in range(6):  # both points on the unit sphere (true normal: log-singular double layer)
        a0 = u(0.02, np.pi - 0.02)
        a = a0 + rng.choice([-1, 1]) * 10 ** u(-4, -2)
        classes["on_sphere_near_singular"].append((np.cos(a0), np.sin(a0), np.cos(a), np.sin(a)))
    return {k: np.array(v) for k, v in classes.items()}


PAIRS = _pairs()


def _normals(name, cases):
    if name == "on_sphere_near_singular":
        return cases[:, 2].copy(), cases[:, 3].copy()  # n = x on the unit sphere
    rng = np.random.default_rng(len(cases))
    ang = rng.uniform(0, 2 * np.pi, len(cases))
    return np.cos(ang), np.sin(ang)


@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")
@pytest.mark.parametrize("name", list(PAIRS))
def test_ring_kernels_match_azimuthal_quadrature(name):
    cases = PAIRS[name]
    n_y, n_r = _normals(name, cases)
    y0, r0, y, r = (cases[:, i].copy() for i in range(4))
    pairs = RingPairs(y0, r0, y, r)
    lib = dict(zip(KERNELS, (pairs.laplace_single, pairs.laplace_double(n_y, n_r),
                             *pairs.stokeslet)))
    worst = 0.0
    for i in range(len(cases)):
        ref = direct_kernels(y0[i], r0[i], y[i], r[i], n_y[i], n_r[i])
        # floor: components that vanish by symmetry (M_ry, M_rr at r0 = 0) are measured
        # against the size of the whole Stokeslet (resp. the single layer)
        stokes_scale = max(abs(ref[k]) for k in ("yy", "yr", "ry", "rr"))
        for k in KERNELS:
            scale = stokes_scale if k in ("yy", "yr", "ry", "rr") else ref["ls"]
            err = abs(lib[k][i] - ref[k]) / max(abs(ref[k]), 1e-14 * scale)
            worst = max(worst, err)
            assert err < RTOL, (name, i, k, lib[k][i], ref[k], err)
    assert worst < RTOL


def test_pair_classes_exercise_both_branches():
    """The near-axis classes must go through the series branch, the others the elliptic one."""
    for name, cases in PAIRS.items():
        pairs = RingPairs(*(cases[:, i].copy() for i in range(4)))
        if name in ("near_axis_target", "near_axis_ring", "axis_target"):
            assert pairs.near_axis.all(), name
        elif name in ("near_singular_1e-3", "near_singular_1e-4", "near_singular_near_pole",
                      "on_sphere_near_singular"):
            assert not pairs.near_axis.any(), name
    # the generic class straddles the switch too
    g = RingPairs(*(PAIRS["generic"][:, i].copy() for i in range(4)))
    assert g.b.min() < 0.5 and g.b.max() > SERIES_SWITCH


def test_branch_switch_is_continuous():
    """Either side of the series/elliptic switch b = SERIES_SWITCH the kernels agree to 1e-13
    relative (catches a wrong series coefficient or a branch mix-up)."""
    s_target = 1.0
    rr = 0.5 * SERIES_SWITCH * s_target
    # r r0 = rr, r^2 + r0^2 + yh^2 = s_target; choose r0 = 0.2
    r0 = 0.2
    r = rr / r0
    yh = np.sqrt(s_target - r**2 - r0**2)
    eps = 1e-9
    y0 = np.array([0.0, 0.0])
    rs = np.array([r * (1 - eps), r * (1 + eps)])
    pairs = RingPairs(y0, np.full(2, r0), np.full(2, yh), rs)
    assert pairs.near_axis.tolist() == [True, False]
    values = [pairs.laplace_single, pairs.laplace_double(np.full(2, 0.6), np.full(2, 0.8)),
              *pairs.stokeslet]
    for v in values:
        assert abs(v[1] - v[0]) / abs(v[1]) < 1e-8 + 1e-13  # the points differ by 2e-9 relative


# quad reports roundoff where the excess is ~1e-8 of the integral; the agreement to 6.6e-16
# shows the reference holds there
@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")
def test_stacked_series_against_azimuthal_quadrature():
    """Validation of the near-axis series: every I_kl (k = 1, 3, 5; l = 0..3) of
    ``_series_stacked`` against Int_0^2pi cos^l(phi) (s - 2 r r0 cos phi)^(-k/2) dphi by quad,
    from b = 1e-8 up to the switch b = SERIES_SWITCH.  The reference integrates
    cos^l(phi) [(1 - b cos phi)^(-k/2) - 1] (expm1/log1p: no cancellation) and adds the
    integral of cos^l exactly, so the odd-l integrals, O(b), keep their relative accuracy.
    Measured: largest relative error 6.6e-16; tolerance 2e-15 (the series cut after 7 of its 13
    terms in b^2 gives 1.7e-13 and fails)."""
    keys = list(_COEFFS)
    b = np.geomspace(1e-8, SERIES_SWITCH * (1 - 1e-12), 17)
    s = np.full_like(b, 1.7)
    series = _series_stacked(keys, s, b)
    exact_cos = {0: 2 * np.pi, 1: 0.0, 2: np.pi, 3: 0.0}
    for row, (k, l) in enumerate(keys):
        for i, b_i in enumerate(b):
            def excess(p, k=k, l=l, b_i=b_i):
                return np.cos(p) ** l * np.expm1(-0.5 * k * np.log1p(-b_i * np.cos(p)))
            rest = 2 * quad(excess, 0.0, np.pi, epsabs=0.0, epsrel=1e-13, limit=200)[0]
            ref = (exact_cos[l] + rest) * s[i] ** (-0.5 * k)
            err = abs(series[row, i] - ref) / abs(ref)
            assert err < 2e-15, ((k, l), b_i, series[row, i], ref, err)


def test_near_singular_logarithmic_behaviour():
    """docs/theory.md §9: r K/(pi P) ~ -(1/(2 pi)) ln d and M_yy, M_rr ~ -2 ln d as d -> 0, i.e.
    the kernels grow by (1/(2 pi)) ln 10 resp. 2 ln 10 per decade of d."""
    y0, r0 = 0.3, 0.7
    d = np.array([1e-6, 1e-7])
    pairs = RingPairs(np.full(2, y0), np.full(2, r0), y0 + d, np.full(2, r0))
    ls = pairs.laplace_single
    m_yy, _, _, m_rr = pairs.stokeslet
    assert abs((ls[1] - ls[0]) - np.log(10) / (2 * np.pi)) < 1e-6
    assert abs((m_yy[1] - m_yy[0]) - 2 * np.log(10)) < 1e-5
    assert abs((m_rr[1] - m_rr[0]) - 2 * np.log(10)) < 1e-5


def test_sphere_identities():
    """docs/theory.md §9 checks on the unit sphere: Int M_yy dl = 16 pi/3, Int M_ry dl = 0 for a
    target at mid-latitude (Gauss–Legendre on each side of the target's log singularity)."""
    a0 = 1.0
    x, w = np.polynomial.legendre.leggauss(400)
    total = {}
    for side in (-1.0, 1.0):
        # graded map clustering points at the target (an end of each piece); the offsets
        # delta = alpha - alpha0 are formed directly, so no point rounds onto the target
        t = 0.5 * (x + 1.0)
        length = a0 if side < 0 else np.pi - a0
        delta = side * length * t**4
        wa = length * 4 * t**3 * 0.5 * w
        a = a0 + delta
        yh = -2.0 * np.sin(a0 + 0.5 * delta) * np.sin(0.5 * delta)
        dr = 2.0 * np.cos(a0 + 0.5 * delta) * np.sin(0.5 * delta)
        pairs = RingPairs(np.full_like(a, np.cos(a0)), np.full_like(a, np.sin(a0)),
                          np.cos(a0) + yh, np.sin(a0) + dr, yh=yh, dr=dr)
        m_yy, _, m_ry, _ = pairs.stokeslet
        total["yy"] = total.get("yy", 0.0) + wa @ m_yy
        total["ry"] = total.get("ry", 0.0) + wa @ m_ry
    assert abs(total["yy"] - 16 * np.pi / 3) < 1e-8
    assert abs(total["ry"]) < 1e-8
