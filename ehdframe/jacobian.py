"""The frozen-flow-operator Jacobian that the implicit integrators use for their Newton iterations.

Columns by finite differences, with the Stokes operators of the current shape held fixed: the
stiff parts (elasticity, bending, surface tension acting through the Stokes operator, and the
linear electric relaxation) are captured at the cost of traction evaluations instead of 4N
Stokes re-assemblies.  A shape column re-solves the electric problem on its perturbed shape
(its own Laplace operators): the Maxwell traction and the charging rate depend on the shape as
strongly as the elastic traction does at Ca ~ 1, and without them Newton stalls at the large
steps of the nearly steady phase (benchmarks/perf_canonical.py: neo-Hookean sigma_r = 10,
Ca = 1 took ~5x the steps and ~40x the Jacobians with the Maxwell traction held fixed).  Those
re-solves cost one Laplace assembly per shape column, O(N^3) per Jacobian, so the caller may
hold the current electric solution instead (``resolve_electric=False``; Simulation.jacobian
does so above ``numerics.jacobian_resolve_max_n``).  The rows of the electric unknowns carry the electrostatics model's transport term (the membrane's
motion relative to the nodes).  Implicit integrators use the Jacobian only to converge their
Newton iterations; the accuracy of the solution does not depend on it.
"""

from __future__ import annotations

import numpy as np


def frozen_flow_jacobian(sim, t: float, state: np.ndarray,
                         resolve_electric: bool = True) -> np.ndarray:
    """d(rate)/d(state) of ``sim`` (a :class:`ehdframe.simulation.Simulation`) at ``state``, by
    forward differences (relative step 1e-7) with the Stokes operators of the current shape:
    each shape column re-solves the electric problem on its perturbed shape (with
    ``resolve_electric=False`` it keeps the current shape's electric solution and traction),
    each electric column on the current shape; both include the electrostatics model's
    transport term."""
    c = sim.components
    sim._set_field(t)
    geometry, electric = sim.unpack(state)
    operators = sim._operators(geometry)
    es = c.electrostatics.evaluate(geometry, operators, electric)
    n_shape = sim.discretisation.shape_size
    jac = np.zeros((state.size, state.size))
    if sim.frozen:  # only the electric relaxation moves
        base = es.dstate_dt.ravel()
        for j in range(n_shape, state.size):
            step = 1e-7 * max(1.0, abs(state[j]))
            trial = electric.ravel().copy()
            trial[j - n_shape] += step
            es_j = c.electrostatics.evaluate(geometry, operators,
                                             trial.reshape(electric.shape))
            jac[n_shape:, j] = (es_j.dstate_dt.ravel() - base) / step
        return jac
    # the electric columns keep the shape: its traction is computed once
    traction = c.scene.interface_traction(geometry)[:2]
    base = sim._frozen_flow_rate(geometry, operators, electric, es, traction)
    for j in range(state.size):
        step = 1e-7 * max(1.0, abs(state[j]))
        trial = state.copy()
        trial[j] += step
        if j < n_shape:
            g_j, _ = sim.unpack(trial)
            es_j = (c.electrostatics.evaluate(g_j, sim.discretisation.operators(g_j), electric)
                    if resolve_electric else es)
            rate = sim._frozen_flow_rate(g_j, operators, electric, es_j)
        else:
            e_j = trial[n_shape:].reshape(electric.shape)
            es_j = c.electrostatics.evaluate(geometry, operators, e_j)
            rate = sim._frozen_flow_rate(geometry, operators, e_j, es_j, traction)
        jac[:, j] = (rate - base) / step
    return jac
