"""Adaptive explicit time stepping with local error control.

Bogacki–Shampine 3(2) pair (Bogacki & Shampine, Appl. Math. Lett. 2, 1989), first same as last:
three right-hand-side evaluations per accepted step; the step size follows the embedded error
estimate, dt_new = dt * clip(0.9 err^(-1/3), 0.2, 5), err the RMS of
e_i / (atol + rtol |y_i|).  Explicit steps remain bounded by the stiffness of elasticity and
surface tension (dt ~ h t_H); the controller finds that bound by itself.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

Rhs = Callable[[float, np.ndarray], np.ndarray]


@dataclass
class StepResult:
    y: np.ndarray
    rate: np.ndarray  # f(t + dt, y_new) (first same as last)
    error: float


class BogackiShampine:
    """One embedded RK3(2) step at a time; the caller decides acceptance and output times."""

    order = 3

    def __init__(self, rhs: Rhs, rtol: float, atol: float):
        self.rhs, self.rtol, self.atol = rhs, rtol, atol
        self.evaluations = 0

    def _f(self, t, y):
        self.evaluations += 1
        return self.rhs(t, y)

    def step(self, t: float, y: np.ndarray, k1: np.ndarray, dt: float) -> StepResult:
        k2 = self._f(t + 0.5 * dt, y + 0.5 * dt * k1)
        k3 = self._f(t + 0.75 * dt, y + 0.75 * dt * k2)
        y_new = y + dt * (2.0 * k1 + 3.0 * k2 + 4.0 * k3) / 9.0
        k4 = self._f(t + dt, y_new)
        err = dt * (-5.0 * k1 / 72.0 + k2 / 12.0 + k3 / 9.0 - k4 / 8.0)
        scale = self.atol + self.rtol * np.maximum(np.abs(y), np.abs(y_new))
        with np.errstate(invalid="ignore", over="ignore"):
            norm = float(np.sqrt(np.mean((err / scale) ** 2))) if err.size else 0.0
        if not np.isfinite(norm):
            norm = np.inf
        return StepResult(y_new, k4, norm)

    def next_dt(self, dt: float, error: float) -> float:
        if error == 0.0:
            return 5.0 * dt
        if not np.isfinite(error):
            return 0.2 * dt
        return dt * min(5.0, max(0.2, 0.9 * error ** (-1.0 / self.order)))
