"""The Jacobian that the implicit integrators use for their Newton iterations
(``numerics.jacobian: frozen``).

Columns by finite differences.  An electric column keeps the shape, so the current shape's
Stokes operators and electric factorisation serve it exactly.  A shape column re-solves the
electric problem on its perturbed shape (its own Laplace operators): the Maxwell traction and
the charging rate depend on the shape as strongly as the elastic traction does at Ca ~ 1, and
without them Newton stalls at the large steps of the nearly steady phase
(benchmarks/perf_canonical.py: neo-Hookean sigma_r = 10, Ca = 1 took ~5x the steps and ~40x the
Jacobians with the Maxwell traction held fixed).  With those operators built, the shape column
also moves the flow onto its perturbed shape (``resolve_flow``: the Stokeslet shares the
Laplace layers' ring pairs, ~30 % more per column), which removes the frozen-operator error
from the Newton iterations; at tight tolerances (rtol 1e-9) that error made Newton fail and the
integrator refresh the Jacobian ~3x as often.  The re-solves cost one assembly per shape column,
O(N^3) per Jacobian, so above ``numerics.jacobian_resolve_max_n`` Simulation.jacobian holds the
current shape's electric solution and Stokes operators instead (``resolve_electric=False``,
``resolve_flow=False``: the frozen-flow Jacobian, O(N^2) traction evaluations); it holds the
Stokes operators also where the flow on a new shape needs a solve (a vesicle's tension
system, the double layer at viscosity ratio != 1).  The rows of the electric unknowns carry
the electrostatics model's transport term (the membrane's motion relative to the nodes).
At a state symmetric about the interface's equatorial plane (``mirror``, a
:class:`~ehdframe.numerics.mirror.StateMirror`) only one column of each mirror pair is computed
and the other is its reflection, half the cost.  The state is first made exactly symmetric (it
is to ~1e-9 in a run of a symmetric scene), and the mirror is used only if the right-hand side
is symmetric there too, which a field, flow or reference shape that breaks the symmetry would
not be.  Implicit integrators use the Jacobian only to converge their Newton iterations; the
accuracy of the solution does not depend on it.
"""

from __future__ import annotations

import numpy as np

from ehdframe.numerics.mirror import jacobian_columns, symmetric_point


def frozen_flow_jacobian(sim, t: float, state: np.ndarray, resolve_electric: bool = True,
                         resolve_flow: bool = False, mirror=None) -> np.ndarray:
    """d(rate)/d(state) of ``sim`` (a :class:`ehdframe.simulation.Simulation`) at ``state``, by
    forward differences (relative step 1e-7): each shape column re-solves the electric problem
    on its perturbed shape (with ``resolve_electric=False`` it keeps the current shape's
    electric solution and traction) and takes the flow with the current shape's Stokes
    operators (with ``resolve_flow=True`` with its perturbed shape's), each electric column on
    the current shape; both include the electrostatics model's transport term.  With a
    ``mirror`` and a symmetric state, at the symmetrized state from half the columns."""
    c = sim.components
    state, mirror = symmetric_point(None if sim.frozen else mirror, state)
    sim._set_field(t)
    geometry, electric = sim.unpack(state)
    operators = sim._operators(geometry)
    es = c.electrostatics.evaluate(geometry, operators, electric)
    n_shape = sim.discretisation.shape_size
    if sim.frozen:  # only the electric relaxation moves
        jac = np.zeros((state.size, state.size))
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

    def column(j: int) -> np.ndarray:
        step = 1e-7 * max(1.0, abs(state[j]))
        trial = state.copy()
        trial[j] += step
        if j < n_shape:
            g_j, _ = sim.unpack(trial)
            if resolve_electric and resolve_flow:  # both layers: assembled together
                own = sim._operators(g_j)
            elif resolve_electric or resolve_flow:
                own = sim.discretisation.operators(g_j)
            else:
                own = None
            es_j = c.electrostatics.evaluate(g_j, own, electric) if resolve_electric else es
            rate = sim._frozen_flow_rate(g_j, own if resolve_flow else operators, electric,
                                         es_j)
            if resolve_flow:
                c.flow.forget(g_j, own)
        else:
            e_j = trial[n_shape:].reshape(electric.shape)
            es_j = c.electrostatics.evaluate(geometry, operators, e_j)
            rate = sim._frozen_flow_rate(geometry, operators, e_j, es_j, traction)
        return (rate - base) / step

    return jacobian_columns(column, state, base, mirror)
