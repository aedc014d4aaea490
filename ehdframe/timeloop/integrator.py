"""The time integrator of a run and its output times.

``make_solver`` builds scipy.integrate's RK23/RK45/DOP853/BDF/Radau/LSODA,
:class:`KeptJacobianRadau` or :class:`ExplicitEuler` from ``dynamics``; ``output_times`` lists
the snapshot times, refusing before the run a config that asks for more than
:data:`MAX_OUTPUTS` of them.
"""

from __future__ import annotations

import numpy as np
from scipy import integrate

from ehdframe.errors import ConfigError

#: most snapshot times a run may ask for (t_end / every, or t_max / every for t_end: steady)
MAX_OUTPUTS = 1_000_000


def horizon(dynamics) -> float:
    """The end of the integration interval: t_end, or t_max for ``t_end: steady``."""
    return dynamics.t_max if dynamics.t_end == "steady" else dynamics.t_end


def output_times(dynamics, every: float) -> list[float]:
    """Snapshot times every, 2 every, ... < horizon, then the horizon (t = 0 is written
    separately); ConfigError naming the keys if there would be more than MAX_OUTPUTS."""
    t_end = horizon(dynamics)
    count = t_end / every
    if not np.isfinite(count) or count > MAX_OUTPUTS:
        end_key = "dynamics.t_max" if dynamics.t_end == "steady" else "dynamics.t_end"
        raise ConfigError(f"output.every: {end_key} / output.every = {t_end:g} / {every:g} "
                          f"asks for {count:.3g} snapshots; at most {MAX_OUTPUTS} are allowed "
                          "(raise output.every or lower " + end_key + ")")
    return [float(t) for t in np.arange(every, t_end, every)] + [float(t_end)]


class ExplicitEuler:
    """Fixed-step explicit Euler x(t + dt) = x(t) + dt f(x(t)) (the seed paper's scheme),
    with the step/dense_output interface of scipy's OdeSolver (linear dense output)."""

    def __init__(self, rhs, y0, t_bound, dt):
        self.rhs, self.y, self.t, self.t_bound, self.dt = rhs, np.asarray(y0, float), 0.0, t_bound, dt
        self.status, self.nfev = "running", 0
        self._prev = (self.t, self.y)

    def step(self):
        h = min(self.dt, self.t_bound - self.t)
        self._prev = (self.t, self.y)
        self.y = self.y + h * self.rhs(self.t, self.y)
        self.nfev += 1
        self.t = self.t_bound if self.t_bound - (self.t + h) < 1e-12 * self.dt else self.t + h
        if self.t >= self.t_bound:
            self.status = "finished"
        return None

    def dense_output(self):
        (t0, y0), t1, y1 = self._prev, self.t, self.y
        return lambda t: y0 + (t - t0) / max(t1 - t0, 1e-300) * (y1 - y0)


class KeptJacobianRadau(integrate.Radau):
    """scipy's Radau IIA (order 5) with the Jacobian kept across steps until Newton fails.

    scipy's Radau also recomputes the Jacobian after every accepted step whose simplified
    Newton iteration took more than two iterations at a contraction rate above 1e-3 (the
    policy of Hairer & Wanner's RADAU5 with its default theta = 0.001, meant for cheap
    Jacobians).  Here a Jacobian costs about 2N right-hand sides, so such a request is served
    with the Jacobian already held, marked not current: a later Newton failure then asks for a
    fresh one at the step's start before the step is shortened (the policy of scipy's BDF).
    Hairer & Wanner, "Solving Ordinary Differential Equations II", 2nd ed., IV.8.
    """

    def __init__(self, fun, t0, y0, t_bound, jac, **options):
        self._fresh_jacobian, self._last_jacobian, self._served_kept = jac, None, False
        super().__init__(fun, t0, y0, t_bound, jac=self._jacobian, **options)

    def _jacobian(self, t, y):
        """A fresh Jacobian at the current step's start (a Newton failure, or the first), the
        held one for scipy's request after an accepted step (t is then the new step's)."""
        if t != self.t and self._last_jacobian is not None:  # None only in the constructor
            self._served_kept = True
            return self._last_jacobian
        self._last_jacobian = np.asarray(self._fresh_jacobian(t, y), dtype=float)
        return self._last_jacobian

    def _step_impl(self):
        result = super()._step_impl()
        if self._served_kept:  # scipy took the held Jacobian for a current one
            self.current_jac, self._served_kept = False, False
        return result


def segment_end(t0: float, t_end: float, waveform=None) -> float:
    """End of the integration segment starting at t0: the waveform's first edge after t0
    (no step crosses an edge of the field), else t_end."""
    edges = waveform.edges() if waveform is not None else []
    later = [e for e in edges if t0 * (1 + 1e-12) + 1e-300 < e < t_end]
    return min(later) if later else t_end


def make_solver(cfg, t_h: float, rhs, jacobian, state, t0: float = 0.0, waveform=None):
    """The integrator of ``cfg.dynamics`` for dy/dt = rhs(t, y), y(t0) = state, up to the
    waveform's next edge (:func:`segment_end`), its step at most dynamics.dt_max and the
    waveform's largest step; ``jacobian`` is used by the implicit methods with
    ``numerics.jacobian: frozen``."""
    dyn = cfg.dynamics
    t_bound = segment_end(t0, horizon(dyn), waveform)
    limits = [x for x in (dyn.dt_max, waveform.max_step() if waveform else None) if x]
    if dyn.method == "Euler":
        solver = ExplicitEuler(rhs, state, t_bound, min([dyn.dt] + limits))
        solver.t, solver._prev = t0, (t0, solver.y)
        return solver
    method = getattr(integrate, dyn.method)
    frozen_jac = cfg.numerics.jacobian == "frozen"
    if (dyn.method == "Radau" and frozen_jac
            and cfg.numerics.jacobian_refresh == "newton_failure"):
        method = KeptJacobianRadau
    first = min(1e-2 * t_h, cfg.output.every, t_bound - t0, *limits)
    implicit = dyn.method in ("BDF", "Radau", "LSODA")
    extra = {"jac": jacobian} if implicit and frozen_jac else {}
    return method(rhs, t0, state, t_bound, rtol=dyn.rtol, atol=dyn.atol,
                  max_step=min(limits, default=np.inf), first_step=first, **extra)
