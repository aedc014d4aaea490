"""Membrane fields of a Skalak capsule under field: area dilatation and the tensions at the poles.

Run: Skalak (C = 1 and, for comparison, C = 10), Helfrich kappa_b = 1e-3, SEM, Ca = 0.2,
sigma_r = 1, C_m = 50, N = 24, BDF at default tolerances, t = 150 (prolate, DD = 0.098,
near its maximum), snapshots every 15.

* Area: at fixed volume any deformation of a sphere increases its area; the run's area
  (timeseries) rises from 4 pi while the capsule elongates (t <= 105: non-decreasing; measured
  A/A0 - 1 = 6.72e-3 at t = 150) and equals Int lambda_s lambda_phi dA_0 over the reference
  (stretch fields of the snapshots; measured to 1.8e-15).
* Local dilatation is what C controls: J = lambda_s lambda_phi at the poles reaches 1.0516
  (C = 1) vs 1.0136 (C = 10) for nearly the same DD.  At the poles the state is equibiaxial, so
  to first order J - 1 = 2 (1 - nu) T/E_s with nu = C/(1 + C): 0.0543 vs 0.0516 measured
  (C = 1, 5% at 5% strain) and 0.01385 vs 0.0136 (C = 10, 1.5%); bound 10% (Skalak's O(strain)
  nonlinearity).
* Poles: T_s = T_phi exactly (the stretches coincide there by construction; measured 0), and
  the difference vanishes like sin^2 alpha next to the poles: (T_s - T_phi)/sin^2 alpha at the
  first two nodes agree to 2.3% (bound 5%) -- a jump at the pole would make this ratio blow up.
"""

from __future__ import annotations

import numpy as np
import pytest

from _runs import capsule_config, run_dir
from ehdframe.numerics.geometry import Geometry, initial_shape
from ehdframe.numerics.spectral import SpectralMeridian

N = 24


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("skalak_area")
    out = {}
    for c in (1.0, 10.0):
        data = capsule_config({"model": "sem", "ca": 0.2, "sigma_r": 1.0, "eps_r": 1.0,
                               "c_m": 50.0, "g_m": 0.0},
                              n=N, law="skalak", params={"C": c},
                              bending={"model": "helfrich", "kappa_b": 1e-3},
                              dynamics={"t_end": 150.0}, every=15.0)
        out[c] = run_dir(data, base / f"C{c}")
    return out


def test_area_increases_under_field(runs):
    summary, ts, snaps, _ = runs[1.0]
    assert summary["status"] == "completed" and summary["dd_final"] > 0.05
    area0 = 4 * np.pi
    assert ts["area"][0] == pytest.approx(area0, rel=1e-14)
    assert np.all(ts["area"] > area0 * (1 - 1e-14))  # roundoff while DD^2 is still tiny
    assert np.all(ts["area"][ts["t"] >= 10.0] > area0 * (1 + 1e-5))
    growing = ts["t"] <= 105.0
    assert np.all(np.diff(ts["area"][growing]) >= -1e-12)
    assert ts["area"][-1] / area0 - 1 > 5e-3
    # the area is the integral of the local dilatation over the reference sphere
    sp = SpectralMeridian(N)
    ref = initial_shape(sp)
    for k in range(len(snaps["t"])):
        g = Geometry(sp, snaps["y"][k], snaps["r"][k])
        dilatation = snaps["stretch_s"][k] * snaps["stretch_phi"][k]
        assert ref.integrate(dilatation) == pytest.approx(g.area, rel=1e-12)
        row = np.argmin(np.abs(ts["t"] - snaps["t"][k]))
        assert ts["area"][row] == pytest.approx(g.area, rel=1e-12)


def test_dilatation_at_the_poles_follows_the_area_modulus(runs):
    j_pole = {}
    for c, (_, _, snaps, _) in runs.items():
        nu = c / (1 + c)
        ls, lp, t_s = snaps["stretch_s"][-1], snaps["stretch_phi"][-1], snaps["tension_s"][-1]
        for pole in (0, -1):
            j = ls[pole] * lp[pole]
            linear = 2 * (1 - nu) * t_s[pole]  # J - 1 to first order (E_s = 1)
            assert abs((j - 1) / linear - 1) < 0.1, (c, j - 1, linear)
        j_pole[c] = ls[0] * lp[0]
    assert j_pole[1.0] - 1 > 0.04 and j_pole[1.0] - 1 > 3 * (j_pole[10.0] - 1)


def test_tensions_equal_at_the_poles(runs):
    for c, (_, _, snaps, _) in runs.items():
        alpha = np.linspace(0.0, np.pi, N + 1)
        for k in range(1, len(snaps["t"])):
            t_s, t_phi = snaps["tension_s"][k], snaps["tension_phi"][k]
            scale = np.abs(t_s).max()
            assert scale > 1e-3
            for pole in (0, -1):
                assert abs(t_s[pole] - t_phi[pole]) <= 1e-12 * scale
                assert snaps["stretch_s"][k][pole] == snaps["stretch_phi"][k][pole]
            if k >= 3:  # once the anisotropy is well developed
                q = (t_s - t_phi)[[1, 2, -3, -2]] / np.sin(alpha[[1, 2, -3, -2]]) ** 2
                assert abs(q[1] / q[0] - 1) < 0.05 and abs(q[2] / q[3] - 1) < 0.05, (c, k, q)
