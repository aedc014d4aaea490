"""The mirrored Jacobian (ehdframe.numerics.mirror, ehdframe.jacobian).

Validation: every built-in electrostatics model's declared mirror signs make its right-hand
side mirror-symmetric at a symmetric state (the reflection with the field reversed is a
symmetry of the equations), and the wrong signs do not.  Regression: the mirrored Jacobian
equals the one of every column to the finite differences' accuracy, at half the columns; an
asymmetric state or a right-hand side that breaks the symmetry gets every column.
"""

import numpy as np
import pytest

from ehdframe.config import resolve, validate_config
from ehdframe.numerics.mirror import StateMirror
from ehdframe.simulation import Simulation

CAPSULE = {"scene": "capsule", "geometry": {"n": 16, "initial": "spheroid", "aspect": 1.2},
           "field": {"model": "capacitor", "ca": 0.3, "sigma_r": 0.5, "eps_r": 2.0,
                     "c_m": 20.0, "g_m": 0.1},
           "bending": {"model": "helfrich", "kappa_b": 0.01}}

MODELS = {
    "capacitor": CAPSULE,
    "sem": {**CAPSULE, "field": {"model": "sem", "ca": 0.3, "sigma_r": 2.0, "c_m": 30.0,
                                 "g_m": 0.05}},
    "electroporation": {**CAPSULE, "field": {
        "model": "electroporation", "ca": 0.3, "sigma_r": 1.0, "eps_r": 1.0, "c_m": 50.0,
        "g_m": 0.0, "params": {"voltage_scale": 1.2}}},
    "leaky_dielectric": {"scene": "drop",
                         "geometry": {"n": 16, "initial": "spheroid", "aspect": 1.2},
                         "fluid": {"viscosity_ratio": 1.0},
                         "field": {"model": "leaky_dielectric", "ca": 0.3, "sigma_r": 0.3,
                                   "eps_r": 2.0, "params": {"charge_relaxation": True}}},
}


def _simulation(data, **numerics):
    cfg = validate_config({**data, "numerics": numerics})
    return Simulation(cfg, resolve(cfg)[0])


def _symmetric_state(sim, steps=3, dt=0.5):
    """A deformed, charged state symmetric about the equator: explicit steps from a spheroid
    (the right-hand side of a symmetric state is symmetric), then made exact."""
    state = sim.initial_state()
    for _ in range(steps):
        state = state + dt * sim.rhs(0.0, state)
    return sim.state_mirror.symmetrize(state)


def _count_columns(sim):
    calls = []
    original = sim._frozen_flow_rate

    def counting(*args, **kwargs):
        calls.append(1)
        return original(*args, **kwargs)

    sim._frozen_flow_rate = counting
    return calls


def test_state_mirror_rules():
    with pytest.raises(ValueError, match="involution"):
        StateMirror(np.array([1, 2, 0]), np.ones(3), np.zeros(3))
    with pytest.raises(ValueError, match="sign"):
        StateMirror(np.array([1, 0]), np.array([1.0, -1.0]), np.zeros(2))
    perm = np.array([3, 2, 1, 0, 4])
    sign = np.array([-1.0, -1.0, -1.0, -1.0, 1.0])
    axial = np.array([1.0, 1.0, 1.0, 1.0, 0.0])
    mirror = StateMirror(perm, sign, axial)
    x = np.array([2.0, 1.5, 0.1, -0.7, 3.0])
    s = mirror.symmetrize(x)
    assert mirror.asymmetry(s) < 1e-15 and mirror.asymmetry(x) > 0.05
    # relative to each entry's own size: a large entry elsewhere does not hide the asymmetry
    big = x.copy()
    big[4] = 1e6
    assert mirror.asymmetry(big) == mirror.asymmetry(x)
    assert np.allclose(mirror.apply(mirror.apply(x)), x)
    # a matrix that commutes with P is recovered from its independent columns
    p = sign[:, None] * np.eye(5)[perm]
    a = np.random.default_rng(1).standard_normal((5, 5))
    jac = a + p @ a @ p
    half = np.zeros_like(jac)
    half[:, mirror.independent] = jac[:, mirror.independent]
    mirror.fill(half)
    assert np.abs(half - jac).max() < 1e-14


@pytest.mark.parametrize("model", sorted(MODELS))
def test_declared_signs_make_the_rate_symmetric(model):
    sim = _simulation(MODELS[model])
    mirror = sim.state_mirror
    assert mirror is not None, f"{model}: no mirror (mirror_signs incomplete)"
    state = _symmetric_state(sim)
    n_shape = sim.discretisation.shape_size
    assert np.abs(state[n_shape:]).max() > 1e-3  # the electric state is not trivially zero
    rate = sim.rhs(0.0, state)
    assert mirror.rate_asymmetry(rate) < 1e-10 * np.abs(rate).max()
    # the wrong sign on the electric fields: their rates are no longer symmetric
    wrong = StateMirror(mirror.perm, np.where(np.arange(state.size) < n_shape, mirror.sign,
                                              -mirror.sign), mirror.axial)
    assert wrong.rate_asymmetry(rate) > 1e-4 * np.abs(rate).max()


def test_mirrored_jacobian_equals_every_column():
    sim = _simulation(CAPSULE)
    state = _symmetric_state(sim)
    calls = _count_columns(sim)
    mirrored = sim.jacobian(0.0, state)
    assert len(calls) == 1 + sim.state_mirror.independent.size < 0.6 * state.size
    full = _simulation(CAPSULE, jacobian_mirror=False).jacobian(0.0, state)
    scale = np.abs(full).max()
    assert scale > 1.0
    # the finite differences' own error (step 1e-7) bounds the difference
    assert np.abs(mirrored - full).max() < 1e-5 * scale


def test_asymmetric_state_gets_every_column():
    sim = _simulation(CAPSULE)
    state = _symmetric_state(sim)
    state[sim.discretisation.shape_size + 2] += 1e-3  # one node's potential
    calls = _count_columns(sim)
    jac = sim.jacobian(0.0, state)
    assert len(calls) == 1 + state.size
    full = _simulation(CAPSULE, jacobian_mirror=False).jacobian(0.0, state)
    assert np.array_equal(jac, full)


def test_symmetry_breaking_rate_gets_every_column():
    """A uniform stream along the axis translates the capsule: its rate is not mirror
    symmetric at a symmetric state, so the Jacobian computes the second half too."""
    data = {**CAPSULE, "flow": {"imposed": "uniform", "ca": 0.1}}
    sim = _simulation(data)
    state = _symmetric_state(_simulation(CAPSULE))
    calls = _count_columns(sim)
    jac = sim.jacobian(0.0, state)
    assert len(calls) == 1 + state.size
    full = _simulation(data, jacobian_mirror=False).jacobian(0.0, state)
    # the same columns, at the state symmetrized to rounding: differences of eps / step
    assert np.abs(jac - full).max() <= 1e-7 * np.abs(full).max()


def test_no_mirror_without_signs_or_when_off():
    assert _simulation(CAPSULE, jacobian_mirror=False).state_mirror is None
    sim = _simulation(CAPSULE)
    sim.components.electrostatics.mirror_signs = {"phi_m": -1}  # "charge" left out
    assert sim.state_mirror is None


def test_steady_system_jacobian_mirrored():
    """The steady solver's Jacobians (a drop at lambda = 5 in extensional flow, at its steady
    state): mirrored equal every column's to the finite differences' accuracy, with fewer
    right-hand sides; the residual is the one at the state given."""
    from ehdframe.steady import solve_steady
    from ehdframe.steady_system import SteadySystem

    def system(mirror):
        data = {"scene": "drop", "geometry": {"n": 12}, "fluid": {"viscosity_ratio": 5.0},
                "field": {"model": "none"}, "flow": {"imposed": "extensional", "ca": 0.08},
                "numerics": {"filter": False, "jacobian_mirror": mirror}}
        sim = _simulation({k: v for k, v in data.items() if k != "numerics"},
                          **data["numerics"])
        return sim, SteadySystem(sim, sim.initial_state())

    sim, mirrored = system(True)
    state = solve_steady(sim).state
    assert sim.state_mirror.asymmetry(state) < 1e-10
    g_x, a, g = mirrored.jacobian(state)
    evaluations = mirrored.evaluations
    _, full = system(False)
    g_x_full, a_full, g_full = full.jacobian(state)
    assert evaluations < 0.7 * full.evaluations
    assert np.array_equal(g, g_full)
    assert np.abs(a - a_full).max() < 1e-5 * np.abs(a_full).max()
    assert np.abs(g_x - g_x_full).max() < 1e-5 * np.abs(g_x_full).max()
