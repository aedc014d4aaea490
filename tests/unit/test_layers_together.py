"""Regression check: the Laplace layers and the Stokeslet assembled together
(``expect_stokes``) equal the ones assembled apart, and a simulation asks for the joint
assembly only where it needs both on every shape."""

import numpy as np
import pytest

from ehdframe.config import resolve, validate_config
from ehdframe.numerics.geometry import Geometry
from ehdframe.numerics.operators import BoundaryOperators
from ehdframe.numerics.quadrature import TargetQuadrature
from ehdframe.numerics.spectral import SpectralMeridian
from ehdframe.simulation import Simulation


def _operators(n=16):
    sp = SpectralMeridian(n)
    a = sp.alpha
    g = Geometry(sp, 0.8 * np.cos(a) + 0.05 * np.cos(3 * a),
                 1.1 * np.sin(a) + 0.04 * np.sin(2 * a))
    return g, TargetQuadrature(sp)


def test_assembled_together_equals_assembled_apart():
    g, quad = _operators()
    apart = BoundaryOperators(g, quad)
    together = BoundaryOperators(g, quad)
    together.expect_stokes()
    for name in ("stokes_single", "laplace_single", "laplace_double"):  # Stokes first too
        a, b = getattr(apart, name), getattr(together, name)
        assert np.abs(a - b).max() <= 1e-14 * np.abs(a).max(), name
    assert "_both_layers" in together.__dict__ and "_both_layers" not in apart.__dict__


def test_expect_stokes_after_an_assembly_changes_nothing():
    g, quad = _operators()
    ops = BoundaryOperators(g, quad)
    single = ops.laplace_single
    ops.expect_stokes()
    ops.stokes_single
    assert "_both_layers" not in ops.__dict__ and ops.laplace_single is single


CAPSULE = {"scene": "capsule", "geometry": {"n": 12},
           "field": {"model": "capacitor", "ca": 0.25, "sigma_r": 0.1},
           "membrane": {"law": "skalak"}}


@pytest.mark.parametrize("extra, together", [
    ({}, True),
    ({"dynamics": {"frozen_shape": True}}, False),          # no flow
    ({"scene": "drop", "field": {"model": "none"}, "membrane": None}, False),  # no field
])
def test_a_simulation_joins_the_assembly_only_where_it_needs_both(extra, together):
    data = {**CAPSULE, **extra}
    data = {k: v for k, v in data.items() if v is not None}
    cfg = validate_config(data)
    sim = Simulation(cfg, resolve(cfg)[0])
    sim.rhs(0.0, sim.initial_state())
    geometry, _ = sim.unpack(sim.initial_state())
    ops = sim._operators(geometry)
    assert sim._layers_together is together
    assert ops._bundled_layers is together
