"""Stokes flow at viscosity ratio lambda != 1: the double-layer path of ``models/flow/stokes.py``.

References (``ehdframe.analytic.stokes_sphere``):
* Lamb's solution for a spherical drop of any lambda: under f_n = F_n P_l, f_t = F_t dP_l/dtheta
  the surface velocity is u_n = U_n P_l, u_t = U_t dP_l/dtheta, (U_n, U_t) = M_l(lambda)
  (F_n, F_t) (``lamb_mobility``; l = 2 also through ``lamb_surface_velocity``).
* Hadamard–Rybczynski: a net force F applied as the normal traction (3F/(4 pi)) cos(theta)
  translates the drop at U = F (1 + lambda)/(2 pi (2 + 3 lambda))
  (``hadamard_rybczynski_velocity``).
* Drop relaxation (surface tension, no field): the P2 mode decays at
  k = 40 (1 + lambda)/((2 lambda + 3)(19 lambda + 16)) (``drop_p2_relaxation_rate``).
* Any lambda, any closed shape: the flow is volume conserving (Int u . n dS = 0) and the
  traction -> velocity map is symmetric (Lorentz reciprocity, Int f1 . u2 = Int f2 . u1) and
  non-negative (dissipation).

Measured (N = 32 unless said):
* Lamb, l = 1, 2, 3, normal and tangential unit modes, lambda in {0, 0.1, 0.5, 2, 10, 100}:
  max nodal error 1.8e-12 (largest at lambda = 0, l = 1 tangential; ~1e-13 for l = 3);
  lambda = 1 (no double layer) 6e-15.  Bound 1e-10 (brief: < 1e-8).  N = 16: 1.1e-12.
* Hadamard–Rybczynski: u_n = U cos(theta) to 7e-13, centroid velocity within 3e-13 relative.
* Spheroids of aspect 1.5 and 0.6, lambda in {0, 0.1, 5, 100}: |Int u.n| / Int |u.n| <= 1.9e-10
  (bound 1e-8); reciprocity matrix of 11 smooth tractions asymmetric by <= 2.2e-13 relative
  (bound 1e-10), smallest eigenvalue -1e-15 relative (the isotropic pressure mode is null);
  lambda = 1 +- 1e-7 against lambda = 1 (no double layer): 5.6e-8 relative (linear in
  lambda - 1, symmetric), bound 1e-6.
* Relaxation, full run (drop scene, field none, spheroid aspect 1.005, N = 12, BDF rtol 1e-8,
  t_end = 2.5/k): fitted rate / theory - 1 = -6.4e-4 (lambda = 0), -5.7e-4 (lambda = 5); the
  deviation is O(amplitude) (aspect 1.01: -1.3e-3 / -1.2e-3; 1.02: -2.6e-3 / -2.4e-3 at N = 16,
  the two-point extrapolation -1e-5 / -4e-5).  Bound 1.5e-3.  Volume drift <= 3.4e-10.
Breaking the code (in memory) was checked: flipping the sign of the double layer in
``StokesFlow.velocity`` fails 12 of the 20 operator tests (Lamb, HR, lambda = 0 spheroids) and
the lambda = 5 run (rate off by 14 %); the lambda = 0 run then crawls (the flipped system is
singular for translations), hence ``max_steps: 200`` (a good run takes 35 steps); dropping
lambda from the single-layer prefactor fails both runs (rates off by 50 % / 200 %).

Run time: ~3 s for the operator tests, ~9 s for the two runs (loaded 2-core machine).
"""

from __future__ import annotations

import numpy as np
import pytest

from ehdframe.analytic import stokes_sphere as ss
from ehdframe.config import resolve, validate_config
from ehdframe.io.writer import read_timeseries
from ehdframe.numerics.operators import BoundaryOperators
from ehdframe.numerics.quadrature import TargetQuadrature
from ehdframe.simulation import Simulation, run_simulation

LAMBDAS = [0.0, 0.1, 0.5, 2.0, 10.0, 100.0]


def flow_setup(lam: float, n: int = 32, aspect: float = 1.0):
    """(flow solver, geometry, operators) of a drop of viscosity ratio lam."""
    geometry = {"n": n} | ({"initial": "spheroid", "aspect": aspect} if aspect != 1.0 else {})
    cfg = validate_config({"scene": "drop", "geometry": geometry,
                           "fluid": {"viscosity_ratio": lam}, "field": {"model": "none"}})
    components, _ = resolve(cfg)
    sim = Simulation(cfg, components)
    g = sim.reference
    return components.flow, g, BoundaryOperators(g, TargetQuadrature(sim.spectral))


def normal_tangential(g, u_y, u_r):
    return u_y * g.n_y + u_r * g.n_r, u_y * g.t_y + u_r * g.t_r


@pytest.mark.parametrize("lam", LAMBDAS + [1.0])
def test_lamb_general_lambda_sphere(lam):
    flow, g, ops = flow_setup(lam)
    theta = g.spectral.alpha  # polar angle on the unit sphere
    worst = 0.0
    for l in (1, 2, 3):
        for fn_amp, ft_amp in ((1.0, 0.0), (0.0, 1.0), (0.7, -1.3)):
            f_n = fn_amp * ss.legendre_p(l, theta)
            f_t = ft_amp * ss.legendre_dp_dtheta(l, theta)
            u_n, u_t = normal_tangential(g, *flow.velocity(g, ops, f_n, f_t))
            ref_n, ref_t = ss.lamb_mode_surface_velocity(theta, l, lam, fn_amp, ft_amp)
            err = max(np.abs(u_n - ref_n).max(), np.abs(u_t - ref_t).max())
            worst = max(worst, err)
            assert err < 1e-10, (lam, l, fn_amp, ft_amp, err)
    # the brief's l = 2 cases in the P2 / sin(2 theta) basis
    for fn2, ft2 in ((1.0, 0.0), (0.0, 1.0)):
        u_n, u_t = normal_tangential(
            g, *flow.velocity(g, ops, fn2 * ss.legendre_p(2, theta), ft2 * np.sin(2 * theta)))
        ref_n, ref_t = ss.lamb_surface_velocity(theta, lam, fn2, ft2)
        assert np.abs(u_n - ref_n).max() < 1e-10 and np.abs(u_t - ref_t).max() < 1e-10


@pytest.mark.parametrize("lam", [0.0, 0.5, 3.0, 100.0])
def test_hadamard_rybczynski_translation(lam):
    """Net force F = 1 as the HR normal traction (3 F/(4 pi)) cos(theta): the drop translates
    at U_HR (u_n = U cos(theta); centroid rate Int y u_n dS / V = U)."""
    flow, g, ops = flow_setup(lam)
    theta = g.spectral.alpha
    force = 1.0
    f_n = 3.0 * force / (4.0 * np.pi) * np.cos(theta)
    assert g.integrate(f_n * g.n_y) == pytest.approx(force, rel=1e-13)
    u_n, u_t = normal_tangential(g, *flow.velocity(g, ops, f_n, np.zeros_like(f_n)))
    u_hr = float(ss.hadamard_rybczynski_velocity(force, lam))
    assert np.abs(u_n - u_hr * np.cos(theta)).max() < 1e-10 * u_hr
    centroid_rate = g.integrate(g.y * u_n) / g.volume
    assert centroid_rate == pytest.approx(u_hr, rel=1e-10)
    # the same as the l = 1 mobility
    assert u_hr == pytest.approx(ss.lamb_mobility(1, lam)[0, 0] * 3 * force / (4 * np.pi),
                                 rel=1e-13)


@pytest.mark.parametrize("aspect", [1.5, 0.6])
@pytest.mark.parametrize("lam", [0.0, 0.1, 5.0, 100.0])
def test_volume_conservation_reciprocity_spheroid(lam, aspect):
    flow, g, ops = flow_setup(lam, aspect=aspect)
    a = g.spectral.alpha
    # capillary traction plus an arbitrary smooth normal and tangential part
    f_n = -2.0 * g.mean_curvature + np.cos(3 * a)
    f_t = np.sin(a) * np.cos(a) * (1.0 + g.r)
    u_n, _ = normal_tangential(g, *flow.velocity(g, ops, f_n, f_t))
    assert abs(g.integrate(u_n)) < 1e-8 * g.integrate(np.abs(u_n)), g.integrate(u_n)
    # Lorentz reciprocity and dissipation on smooth tractions
    basis = ([(np.cos(k * a), 0 * a) for k in range(6)]
             + [(0 * a, np.sin(k * a)) for k in range(1, 6)])
    vel = [flow.velocity(g, ops, fn, ft) for fn, ft in basis]
    trac = [(fn * g.n_y + ft * g.t_y, fn * g.n_r + ft * g.t_r) for fn, ft in basis]
    gram = np.array([[g.integrate(f[0] * u[0] + f[1] * u[1]) for u in vel] for f in trac])
    assert np.abs(gram - gram.T).max() < 1e-10 * np.abs(gram).max()
    assert np.linalg.eigvalsh(0.5 * (gram + gram.T)).min() > -1e-12 * np.abs(gram).max()


def test_lambda_near_one_matches_single_layer_path():
    """lambda = 1 never assembles the double layer; lambda = 1 +- 1e-7 goes through it and must
    agree to O(1e-7) on a non-spherical shape."""
    a = None
    out = {}
    for lam in (1.0, 1.0 - 1e-7, 1.0 + 1e-7):
        flow, g, ops = flow_setup(lam, n=24, aspect=1.4)
        a = g.spectral.alpha
        f_n, f_t = -2.0 * g.mean_curvature + np.cos(2 * a), 0.3 * np.sin(2 * a)
        out[lam] = np.concatenate(flow.velocity(g, ops, f_n, f_t))
    scale = np.abs(out[1.0]).max()
    for lam in (1.0 - 1e-7, 1.0 + 1e-7):
        assert np.abs(out[lam] - out[1.0]).max() < 1e-6 * scale
    # ... and the lambda-derivative is not zero: the double layer is really there
    assert np.abs(out[1.0 + 1e-7] - out[1.0 - 1e-7]).max() > 1e-10 * scale


@pytest.mark.parametrize("lam", [0.0, 5.0])
def test_drop_relaxation_rate_full_run(lam, tmp_path):
    k = ss.drop_p2_relaxation_rate(lam)
    assert k == pytest.approx(40 * (1 + lam) / ((2 * lam + 3) * (19 * lam + 16)))
    t_end = 2.5 / k
    cfg = validate_config({
        "scene": "drop", "geometry": {"n": 12, "initial": "spheroid", "aspect": 1.005},
        "fluid": {"viscosity_ratio": lam}, "field": {"model": "none"},
        "dynamics": {"t_end": t_end, "rtol": 1e-8, "atol": 1e-11, "max_steps": 200},
        "output": {"every": t_end / 25}})
    components, resolved = resolve(cfg)
    summary = run_simulation(cfg, components, resolved, tmp_path / "run", quiet=True)
    assert summary["status"] == "completed"
    ts = read_timeseries(tmp_path / "run")
    t, dd = ts["t"], ts["dd"]
    sel = (t > 0.5 / k) & (t < 2.5 / k + 1e-9)
    k_fit = -np.polyfit(t[sel], np.log(dd[sel]), 1)[0]
    assert abs(k_fit / k - 1) < 1.5e-3, (lam, k_fit, k)
    assert abs(summary["volume_drift"]) < 1e-8
