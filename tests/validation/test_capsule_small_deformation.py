"""Capsule runs at small Ca against the small-deformation theory DD(t) (SEM forcing).

Reference: ``ehdframe.analytic.capsule_small_deformation.capsule_dd`` -- linear Hookean
membrane of Poisson ratio nu_s on the unit sphere, Lamb's lambda = 1 mobility, the SEM
(Schwan) traction of the undeformed sphere; DD = (3/4) a_n(t), exact sum of exponentials with
the relaxation rates of the P2 mode (nu = 1/2: -0.736, -0.0828; nu = 0: -(21 +- sqrt 217)/70)
and the charging rates 1/t_cap, 2/t_cap (t_cap = C_m (1/2 + 1/sigma_r) = 525, 75, 30 for
sigma_r = 0.1, 1, 10).  Skalak (C = 1) and neo-Hookean membranes linearise to nu = 1/2.

Runs: N = 16, lambda = 1, t_H = 1, C_m = 50, G_m = 0, eps_r = 1, no bending, BDF rtol 1e-8
atol 1e-11, t_end = 5 t_cap (2625, 375, 150), compared at the snapshot times (every t_cap/15).
Every case is run at Ca = 1e-3 and 5e-4; with r = DD/Ca and e = max_t |r - r_theory| /
max_t |r_theory| (over t in [0, 5 t_cap]):
  the theory holds to first order: e(Ca) is O(Ca) (e(Ca)/e(Ca/2) = 1.994-2.009 measured), and
  the Richardson combination 2 r(Ca/2) - r(Ca), which cancels the O(Ca) correction, matches the
  first-order theory to e_x ~ 1e-5.
Measured e(1e-3), e(5e-4), e_x:
  hookean nu = 1/2: sr 0.1: 3.93e-3, 1.97e-3, 1.31e-5; sr 1: 3.38e-3, 1.69e-3, 1.10e-5;
                    sr 10: 2.46e-3, 1.23e-3, 5.1e-6
  hookean nu = 0:   sr 0.1: 3.46e-3, 1.74e-3, 1.75e-5; sr 1: 3.22e-3, 1.62e-3, 1.26e-5;
                    sr 10: 2.28e-3, 1.14e-3, 7.4e-6
  skalak:           sr 0.1: 3.88e-3, 1.94e-3, 1.18e-5; sr 1: 3.40e-3, 1.70e-3, 1.11e-5;
                    sr 10: 2.45e-3, 1.23e-3, 4.4e-6
  neo_hookean:      sr 0.1: 4.10e-3, 2.05e-3, 1.60e-5; sr 1: 3.47e-3, 1.74e-3, 1.08e-5;
                    sr 10: 2.59e-3, 1.30e-3, 6.8e-6
  (N = 24, hookean 1/2, sr 1: identical to 3 digits, e_x 1.2e-5: spatially converged.)
  The extrapolated curve is 0.14-0.31 (relative) away from the theory with the other Poisson
  ratio (nu = 1/2 <-> 0): the comparison resolves the membrane's nu.
Bounds: e(Ca) < 6e-3 and e(Ca/2) < 3e-3 (the O(Ca) nonlinear correction, 1.5x the worst
measured), ratio e(Ca)/e(Ca/2) in [1.9, 2.1], e_x < 5e-5 (O(Ca^2) ~ (4 Ca)^2 plus the
integrator's rtol: 2.9x the worst measured), other-nu distance > 0.1.  Sensitivity: the
nu = 1/2 and nu = 0 theories differ by 10% at steady state (DD = (9/64)(5 + nu) Ca), a wrong
charging time or traction sign by O(1).  Volume drift < 1e-9 (measured <= 7e-11).
Run time (single-threaded BLAS): 3-4 s per case (two runs).  The sigma_r = 1 cases
and hookean nu = 1/2 at every sigma_r run in the default suite; the others are marked slow.
"""

from __future__ import annotations

import numpy as np
import pytest

from _runs import capsule_config, run_dir
from ehdframe.analytic.capsule_small_deformation import (capsule_dd, capsule_dd_steady_closed_form,
                                                         capsule_relaxation_rates)

CA = 1e-3
C_M = 50.0
LAWS = {"hookean_nu0.5": ("hookean", {"poisson_ratio": 0.5}, 0.5),
        "hookean_nu0": ("hookean", {"poisson_ratio": 0.0}, 0.0),
        "skalak": ("skalak", {"C": 1.0}, 0.5),
        "neo_hookean": ("neo_hookean", {}, 0.5)}
FAST = {("hookean_nu0.5", 0.1), ("hookean_nu0.5", 1.0), ("hookean_nu0.5", 10.0),
        ("hookean_nu0", 1.0), ("skalak", 1.0), ("neo_hookean", 1.0)}


def t_cap(sigma_r):
    return C_M * (0.5 + 1.0 / sigma_r)


def cases():
    for name in LAWS:
        for sr in (0.1, 1.0, 10.0):
            marks = () if (name, sr) in FAST else (pytest.mark.slow,)
            yield pytest.param(name, sr, marks=marks, id=f"{name}-sr{sr}")


def dd_at_snapshots(tmp_path, name, sigma_r, ca):
    law, params, _ = LAWS[name]
    t_end = 5.0 * t_cap(sigma_r)
    data = capsule_config({"model": "sem", "ca": ca, "sigma_r": sigma_r, "eps_r": 1.0,
                           "c_m": C_M, "g_m": 0.0},
                          n=16, law=law, params=params,
                          dynamics={"t_end": t_end, "rtol": 1e-8, "atol": 1e-11},
                          every=t_cap(sigma_r) / 15.0)
    summary, ts, snaps, _ = run_dir(data, tmp_path / f"{name}_{sigma_r}_{ca}")
    assert summary["status"] == "completed" and summary["t_final"] == pytest.approx(t_end)
    assert abs(summary["volume_drift"]) < 1e-9, summary["volume_drift"]
    # the time series has a row at every snapshot time
    rows = np.array([np.argmin(np.abs(ts["t"] - t)) for t in snaps["t"]])
    np.testing.assert_allclose(ts["t"][rows], snaps["t"], rtol=1e-12, atol=1e-12)
    return snaps["t"], ts["dd"][rows]


@pytest.mark.parametrize("name,sigma_r", list(cases()))
def test_dd_against_small_deformation_theory(tmp_path, name, sigma_r):
    nu = LAWS[name][2]
    (t, dd1), (t2, dd2) = (dd_at_snapshots(tmp_path, name, sigma_r, c) for c in (CA, CA / 2))
    np.testing.assert_allclose(t, t2)
    r_theory = capsule_dd(t, 1.0, nu_s=nu, sigma_r=sigma_r, C_m=C_M)
    scale = np.abs(r_theory).max()
    e1 = np.abs(dd1 / CA - r_theory).max() / scale
    e2 = np.abs(dd2 / (CA / 2) - r_theory).max() / scale
    ex = np.abs(2 * dd2 / (CA / 2) - dd1 / CA - r_theory).max() / scale
    assert e1 < 6e-3 and e2 < 3e-3, (e1, e2)
    assert 1.9 < e1 / e2 < 2.1, (e1, e2)
    assert ex < 5e-5, (e1, e2, ex)
    # the comparison discriminates the membrane: the other Poisson ratio is far off
    other = capsule_dd(t, 1.0, nu_s=0.5 - nu, sigma_r=sigma_r, C_m=C_M)
    assert np.abs(2 * dd2 / (CA / 2) - dd1 / CA - other).max() / scale > 0.1
    # sanity of the reference itself: DD(0) = 0 and the fully charged steady state
    assert r_theory[0] == pytest.approx(0.0, abs=1e-12)  # cancellation of O(1) terms
    assert capsule_dd(1e5, 1.0, nu_s=nu, sigma_r=sigma_r, C_m=C_M) == pytest.approx(
        capsule_dd_steady_closed_form(1.0, nu), rel=1e-10)
    # sigma_r < 1 starts oblate, sigma_r > 1 prolate (both end prolate)
    early = t <= t_cap(sigma_r) / 3
    assert np.all(np.sign(dd1[early][1:]) == np.sign(sigma_r - 1.0)) or sigma_r == 1.0
    assert dd1[-1] > 0


def test_relaxation_rates_of_the_reference():
    """The nu = 0 rates are the appendix's -(21 +- sqrt 217)/70; nu = 1/2 -(43 +- sqrt 1177)/105."""
    np.testing.assert_allclose(capsule_relaxation_rates(0.0),
                               np.sort(-(21 + np.array([1, -1]) * np.sqrt(217)) / 70), rtol=1e-12)
    np.testing.assert_allclose(capsule_relaxation_rates(0.5),
                               np.sort(-(43 + np.array([1, -1]) * np.sqrt(1177)) / 105),
                               rtol=1e-12)
