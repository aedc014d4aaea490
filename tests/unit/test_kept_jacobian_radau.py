"""Radau with the Jacobian kept across steps (numerics.jacobian_refresh: newton_failure).

Validation against an independent integration: Robertson's stiff kinetics (Hairer & Wanner II,
IV.1) solved with scipy's own Radau at rtol 1e-11.  Mechanism: a fresh Jacobian is only ever
computed at a step's start (a Newton failure or the first), and a step that was served the held
Jacobian leaves it marked not current, so that a later Newton failure refreshes it before the
step is shortened.
"""

import numpy as np
import pytest
from scipy import integrate

from ehdframe.config import validate_config
from ehdframe.timeloop.integrator import KeptJacobianRadau, make_solver


def robertson(t, y):
    y1, y2, y3 = y
    return np.array([-0.04 * y1 + 1e4 * y2 * y3,
                     0.04 * y1 - 1e4 * y2 * y3 - 3e7 * y2 * y2,
                     3e7 * y2 * y2])


def robertson_jacobian(t, y):
    _, y2, y3 = y
    return np.array([[-0.04, 1e4 * y3, 1e4 * y2],
                     [0.04, -1e4 * y3 - 6e7 * y2, -1e4 * y2],
                     [0.0, 6e7 * y2, 0.0]])


Y0, T_END, RTOL, ATOL = np.array([1.0, 0.0, 0.0]), 400.0, 1e-6, 1e-10


class Counted:
    """The Jacobian, with the times it was evaluated at and the solver's time then."""

    def __init__(self):
        self.solver, self.calls = None, []

    def __call__(self, t, y):
        self.calls.append((t, None if self.solver is None else self.solver.t))
        return robertson_jacobian(t, y)


def integrate_to_end(solver_class):
    jac = Counted()
    solver = solver_class(robertson, 0.0, Y0, T_END, jac=jac, rtol=RTOL, atol=ATOL)
    jac.solver = solver
    while solver.status == "running":
        solver.step()
        assert solver.status != "failed"
    return solver, jac


def test_the_kept_jacobian_solution_matches_an_independent_integration():
    reference = integrate.solve_ivp(robertson, (0.0, T_END), Y0, method="Radau", rtol=1e-11,
                                    atol=1e-16, jac=robertson_jacobian).y[:, -1]
    kept, kept_jac = integrate_to_end(KeptJacobianRadau)
    plain, plain_jac = integrate_to_end(integrate.Radau)
    tolerance = 20 * (RTOL * np.abs(reference) + ATOL)
    assert np.all(np.abs(kept.y - reference) <= tolerance)
    assert np.all(np.abs(plain.y - reference) <= tolerance)
    # scipy's policy recomputes after slow steps; the kept one only on Newton failure
    assert len(kept_jac.calls) < len(plain_jac.calls) / 2, (len(kept_jac.calls),
                                                            len(plain_jac.calls))


def test_a_fresh_jacobian_is_only_evaluated_at_the_current_step_start():
    _, jac = integrate_to_end(KeptJacobianRadau)
    # the first at t0 in the constructor (no solver yet); every later one at the solver's t
    assert jac.calls[0][0] == 0.0
    assert all(t == solver_t for t, solver_t in jac.calls[1:])
    _, plain = integrate_to_end(integrate.Radau)
    assert any(t != solver_t for t, solver_t in plain.calls[1:])  # scipy's post-step requests


def test_a_step_served_the_held_jacobian_leaves_it_not_current():
    served_steps = []

    class Spy(KeptJacobianRadau):
        def _jacobian(self, t, y):
            out = super()._jacobian(t, y)
            if self._served_kept:
                served_steps.append(len(steps))
            return out

    jac = Counted()
    solver = Spy(robertson, 0.0, Y0, T_END, jac=jac, rtol=RTOL, atol=ATOL)
    steps = []
    while solver.status == "running":
        solver.step()
        steps.append(solver.current_jac)
    assert served_steps, "the held Jacobian was never requested: the test checks nothing"
    assert all(steps[i] is False for i in served_steps)


@pytest.mark.parametrize("refresh, jacobian, expected", [
    ("newton_failure", "frozen", KeptJacobianRadau),
    ("slow_convergence", "frozen", integrate.Radau),
    ("newton_failure", "finite_difference", integrate.Radau),
])
def test_make_solver_picks_the_radau_of_the_config(refresh, jacobian, expected):
    cfg = validate_config({"scene": "drop", "dynamics": {"method": "Radau", "t_end": 1.0},
                           "numerics": {"jacobian_refresh": refresh, "jacobian": jacobian}})
    solver = make_solver(cfg, 1.0, robertson, robertson_jacobian, Y0)
    assert type(solver) is expected
