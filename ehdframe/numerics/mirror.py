"""The mirror of a state vector: the reflection of an axisymmetric interface in its equatorial
plane, as a permutation and signs of the state's entries plus the shift of the axial
coordinates.

A right-hand side F that commutes with the reflection, F(M x) = P F(x) with P the linear part
of M (the scenes, laws and fields of a uniform applied field do, the field reversed with the
interface), has at a mirror-symmetric state x = M x a Jacobian with P J = J P.  Its columns
then come in mirror pairs, J e_perm(k) = sign[k] P J e_k, so half of them give the rest
(:func:`jacobian_columns`; used by :func:`ehdframe.jacobian.frozen_flow_jacobian` and the
steady solver's ``SteadySystem.jacobian``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

#: largest asymmetry (:meth:`StateMirror.asymmetry`) of a state whose Jacobian is mirrored
#: (a symmetric scene's run keeps it near 1e-9: the integrator's rounding)
MIRROR_STATE_TOL = 1e-7
#: largest asymmetry of the right-hand side at the symmetrized state, relative to the
#: Jacobian's row-sum norm times max(1, max |x|) (rounding gives ~1e-16 there)
MIRROR_RATE_TOL = 1e-10


@dataclass(frozen=True)
class StateMirror:
    """(M x)[a] = sign[a] x[perm[a]] + 2 c(x) axial[a], c(x) the mean of the axial
    coordinates (the plane of the reflection, y = c); ``perm`` is an involution and
    ``sign[perm[a]] = sign[a]``."""

    perm: np.ndarray
    sign: np.ndarray
    #: 1.0 at the axial coordinates (y of the nodes), 0.0 elsewhere
    axial: np.ndarray

    def __post_init__(self):
        perm, sign = np.asarray(self.perm), np.asarray(self.sign)
        if not (np.array_equal(perm[perm], np.arange(perm.size))
                and np.array_equal(sign[perm], sign)):
            raise ValueError("StateMirror: perm must be an involution and sign symmetric under it")

    def centre(self, state: np.ndarray) -> float:
        return float(state[self.axial > 0].mean()) if self.axial.any() else 0.0

    def apply(self, state: np.ndarray) -> np.ndarray:
        """M x: the mirrored state."""
        return self.sign * state[self.perm] + 2.0 * self.centre(state) * self.axial

    def rate_asymmetry(self, rate: np.ndarray) -> float:
        """max |P v - v| of a rate (or any vector that transforms linearly)."""
        return float(np.abs(self.sign * rate[self.perm] - rate).max(initial=0.0))

    def asymmetry(self, state: np.ndarray) -> float:
        """max over entries of |M x - x| / max(1, |x|, |x[perm]|): the state's asymmetry,
        relative to each entry's size (a state's blocks differ in scale)."""
        size = np.maximum(1.0, np.maximum(np.abs(state), np.abs(state[self.perm])))
        return float((np.abs(self.apply(state) - state) / size).max(initial=0.0))

    def symmetrize(self, state: np.ndarray) -> np.ndarray:
        """(x + M x) / 2, a mirror-symmetric state (M keeps the mean of the axial
        coordinates, so M of the result is the result)."""
        return 0.5 * (state + self.apply(state))

    @property
    def independent(self) -> np.ndarray:
        """The indices k <= perm[k]: one of each mirror pair and the entries mirrored onto
        themselves; their Jacobian columns give the others (:meth:`fill`)."""
        return np.flatnonzero(np.arange(self.perm.size) <= self.perm)

    def fill(self, jac: np.ndarray) -> None:
        """Complete ``jac`` in place from its :attr:`independent` columns, by
        J[:, perm[k]] = sign[k] P J[:, k] ((P v)[a] = sign[a] v[perm[a]])."""
        k = np.flatnonzero(np.arange(self.perm.size) < self.perm)
        jac[:, self.perm[k]] = self.sign[k] * (self.sign[:, None] * jac[self.perm][:, k])


def symmetric_point(mirror: StateMirror | None, state: np.ndarray,
                    ) -> tuple[np.ndarray, StateMirror | None]:
    """(the state made exactly symmetric, the mirror) when a mirror is given and the state is
    symmetric to MIRROR_STATE_TOL; else (the state, None)."""
    if mirror is None or mirror.asymmetry(state) > MIRROR_STATE_TOL:
        return state, None
    return mirror.symmetrize(state), mirror


def jacobian_columns(column: Callable[[int], np.ndarray], state: np.ndarray,
                     base: np.ndarray, mirror: StateMirror | None) -> np.ndarray:
    """The square Jacobian with columns ``column(j)`` at ``state`` (whose rate is ``base``):
    every column without a mirror; with one (``state`` symmetric, see
    :func:`symmetric_point`) the independent columns, and the others by
    :meth:`StateMirror.fill` if ``base`` is symmetric to MIRROR_RATE_TOL of the Jacobian's
    scale, else computed as well (the right-hand side breaks the symmetry)."""
    jac = np.zeros((base.size, state.size))
    done = np.arange(state.size) if mirror is None else mirror.independent
    for j in done:
        jac[:, j] = column(j)
    if mirror is None:
        return jac
    scale = 2.0 * np.abs(jac).sum(axis=1).max() * max(1.0, np.abs(state).max())
    if mirror.rate_asymmetry(base) <= MIRROR_RATE_TOL * scale:
        mirror.fill(jac)
    else:
        for j in np.setdiff1d(np.arange(state.size), done):
            jac[:, j] = column(j)
    return jac
