"""Regression checks of the Jacobian's and the capacitor model's shortcuts against the plain
computations they replace (same maths, so agreement to rounding): the electric columns of the
frozen-operator Jacobian reuse the shape's elastic traction, and the capacitor model reuses one
LU factorisation of C_m I + A per shape."""

import numpy as np
from scipy.integrate import solve_ivp

from ehdframe.config import load_config, resolve, validate_config
from ehdframe.simulation import Simulation

CANONICAL = "configs/paper/canonical_skalak_sr0.1.yaml"


def _deformed(overrides=()):
    cfg = load_config(CANONICAL, ["geometry.n=16", *overrides])
    sim = Simulation(cfg, resolve(cfg)[0])
    state = sim.initial_state()
    rng = np.random.default_rng(0)
    # a charged, deformed state: a few explicit steps plus a smooth charge
    for _ in range(3):
        state = state + 2.0 * sim.rhs(0.0, state)
    n_shape = sim.discretisation.shape_size
    state[n_shape:] += 0.1 * rng.standard_normal(state.size - n_shape)
    return sim, state


def _plain_jacobian(sim, state, electric=True, flow=True):
    """The Jacobian written out: the scene's traction recomputed for every column; a shape
    column on freshly built operators of its perturbed shape, for the electric problem
    (``electric``; else the current shape's electric solution) and for the flow (``flow``;
    else the current shape's Stokes operators, the frozen-flow Jacobian)."""
    c = sim.components
    geometry, state_electric = sim.unpack(state)
    operators = sim._operators(geometry)
    es = c.electrostatics.evaluate(geometry, operators, state_electric)
    n_shape = sim.discretisation.shape_size
    jac = np.zeros((state.size, state.size))
    base = sim._frozen_flow_rate(geometry, operators, state_electric, es)
    for j in range(state.size):
        step = 1e-7 * max(1.0, abs(state[j]))
        trial = state.copy()
        trial[j] += step
        g_j, e_j = sim.unpack(trial)
        if j >= n_shape:
            es_j = c.electrostatics.evaluate(geometry, operators, e_j)
            rate = sim._frozen_flow_rate(geometry, operators, e_j, es_j)
        else:
            own = sim.discretisation.build_operators(g_j)
            if electric and flow:  # both layers on the new shape: assembled together, as
                own.expect_stokes()  # the simulation has them (the same sums, bit for bit)
            es_j = c.electrostatics.evaluate(g_j, own, e_j) if electric else es
            rate = sim._frozen_flow_rate(g_j, own if flow else operators, e_j, es_j)
        jac[:, j] = (rate - base) / step
    return jac


def test_jacobian_equals_the_plain_jacobian():
    sim, state = _deformed()
    before = set(sim.components.flow.__dict__.get("_prepared_flows", {}))
    jac = sim.jacobian(0.0, state)
    # of the shapes' prepared flows only the current shape's is kept (a shape column's would
    # hold its operators alive)
    assert len(set(sim.components.flow.__dict__["_prepared_flows"]) - before) <= 1
    plain = _plain_jacobian(sim, state)
    assert np.abs(plain).max() > 1.0
    assert np.abs(jac - plain).max() <= 1e-12 * np.abs(plain).max()


def test_capacitor_rate_equals_a_dense_solve():
    """d phi_m / dt from the cached LU equals np.linalg.solve of (C_m I + A) on the same
    source (the model's equation, written out here)."""
    sim, state = _deformed()
    c = sim.components
    geometry, electric = sim.unpack(state)
    operators = sim._operators(geometry)
    es = c.electrostatics.evaluate(geometry, operators, electric)
    p = c.electrostatics.params
    solver = operators.transmission(p.eps_r)
    field = solver.fields(phi_m=electric[0], flux_jump=electric[1])
    dq = p.sigma_r * field.e_n_in - field.e_n_out
    lhs = p.c_m * np.eye(geometry.n + 1) + solver.response_matrix("phi_m")
    source = field.e_n_out - solver.response_matrix("flux") @ dq - p.g_m * electric[0]
    dphi = np.linalg.solve(lhs, source)
    assert np.abs(dphi).max() > 1e-4
    assert np.abs(es.dstate_dt[0] - dphi).max() <= 1e-13 * np.abs(dphi).max()
    assert np.array_equal(es.dstate_dt[1], dq)


def _rhs_jacobian(sim, state):
    """The plain forward-difference Jacobian of the whole right-hand side."""
    base = sim.rhs(0.0, state)
    jac = np.zeros((state.size, state.size))
    for j in range(state.size):
        step = 1e-7 * max(1.0, abs(state[j]))
        trial = state.copy()
        trial[j] += step
        jac[:, j] = (sim.rhs(0.0, trial) - base) / step
    return jac


def test_jacobian_carries_the_transport_of_the_electric_state():
    """Sliding nodes (a vesicle) relabel the electric state as the membrane moves past them (the
    model's ``transport`` term of the right-hand side).  The Jacobian's rows of the electric
    unknowns must carry it.  With the shape columns' own Stokes operators
    (jacobian_shape_flow: resolve) the Jacobian is the plain difference Jacobian of the whole
    right-hand side; with the frozen ones (hold, what auto takes for a vesicle) the rows agree
    to 2e-2 of their largest entry (measured 6e-3: the frozen operators' share).  Without the term they are off by 0.99 of it,
    and an integration at rtol 1e-9 (the SEM vesicle at sigma_r = 0.1, N = 16) took 2854
    Jacobians and 6393 steps instead of 44 and 361."""
    for flow, tolerance in (("resolve", 1e-12), ("hold", 2e-2)):
        data = {"scene": "vesicle", "geometry": {"n": 12, "initial": "spheroid",
                                                 "reduced_volume": 0.99},
                "field": {"model": "sem", "ca": 1.0, "sigma_r": 0.1, "c_m": 1.0},
                # every column computed (the mirror evaluates at the state symmetrized, which
                # moves the columns by the state's asymmetry, test_jacobian_mirror.py)
                "numerics": {"jacobian_shape_flow": flow, "jacobian_mirror": False},
                "output": {"every": 1.0}}
        cfg = validate_config(data)
        sim = Simulation(cfg, resolve(cfg)[0])
        # charge the membrane, move it along the nodes
        state = solve_ivp(sim.rhs, (0.0, 10.0), sim.initial_state(), method="BDF",
                          jac=sim.jacobian, rtol=1e-6, atol=1e-9).y[:, -1]
        n_shape = sim.discretisation.shape_size
        jac, plain = sim.jacobian(0.0, state), _rhs_jacobian(sim, state)
        rows = slice(n_shape, None)
        assert np.abs(plain[rows, :n_shape]).max() > 1.0  # the transport's shape dependence
        assert np.abs(jac[rows] - plain[rows]).max() < tolerance * np.abs(plain[rows]).max()


def test_jacobian_choice_of_the_shape_columns_electric_solve_and_flow():
    """auto re-solves the electric problem and moves the flow onto the perturbed shape in the
    shape columns up to numerics.jacobian_resolve_max_n and holds both above; hold and resolve
    are what they say, for each of the two."""
    sim, state = _deformed()
    variants = {(e, f): _plain_jacobian(sim, state, e, f) for e in (True, False)
                for f in (True, False)}
    scale = np.abs(variants[True, True]).max()
    # each part's shape sensitivity matters
    assert np.abs(variants[True, True] - variants[False, True]).max() > 1e-3 * scale
    assert np.abs(variants[True, True] - variants[True, False]).max() > 1e-3 * scale
    for overrides, expected in (
            (["numerics.jacobian_shape_electric=hold"], (False, True)),
            (["numerics.jacobian_shape_electric=resolve"], (True, True)),
            (["numerics.jacobian_shape_flow=hold"], (True, False)),
            (["numerics.jacobian_resolve_max_n=15"], (False, False)),
            (["numerics.jacobian_resolve_max_n=15", "numerics.jacobian_shape_flow=resolve"],
             (False, True)),
            (["numerics.jacobian_resolve_max_n=16"], (True, True))):
        sim_o, state_o = _deformed(overrides)
        error = np.abs(sim_o.jacobian(0.0, state_o) - variants[expected]).max()
        assert error <= 1e-12 * scale, overrides


def test_jacobian_auto_holds_the_flow_where_a_new_shape_costs_a_solve():
    """At viscosity ratio != 1 (the double layer's system on every perturbed shape) auto keeps
    the current shape's Stokes operators in the shape columns; resolve still moves them."""
    for overrides, flow in ((["fluid.viscosity_ratio=2.0"], False),
                            (["fluid.viscosity_ratio=2.0", "numerics.jacobian_shape_flow=resolve"],
                             True)):
        sim, state = _deformed(overrides)
        expected = _plain_jacobian(sim, state, electric=True, flow=flow)
        other = _plain_jacobian(sim, state, electric=True, flow=not flow)
        scale = np.abs(expected).max()
        assert np.abs(expected - other).max() > 1e-3 * scale
        assert np.abs(sim.jacobian(0.0, state) - expected).max() <= 1e-12 * scale, overrides


def test_jacobian_auto_holds_the_flow_of_a_constrained_scene():
    """A vesicle's flow on a new shape is a tension solve: auto keeps the current shape's
    Stokes operators in the shape columns (equal to hold, different from resolve)."""
    jacobians = {}
    for flow in ("auto", "hold", "resolve"):
        cfg = validate_config({"scene": "vesicle", "geometry": {"n": 12, "initial": "spheroid",
                                                                "reduced_volume": 0.95},
                               "numerics": {"jacobian_shape_flow": flow},
                               "output": {"every": 1.0}})
        sim = Simulation(cfg, resolve(cfg)[0])
        jacobians[flow] = sim.jacobian(0.0, sim.initial_state())
    scale = np.abs(jacobians["hold"]).max()
    assert np.abs(jacobians["auto"] - jacobians["hold"]).max() <= 1e-12 * scale
    assert np.abs(jacobians["resolve"] - jacobians["hold"]).max() > 1e-3 * scale
