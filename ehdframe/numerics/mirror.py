"""The mirror of a state vector: the reflection of an axisymmetric interface in its equatorial
plane, as a permutation and signs of the state's entries plus the shift of the axial
coordinates.

A right-hand side F that commutes with the reflection, F(M x) = P F(x) with P the linear part
of M (the scenes, laws and fields of a uniform applied field do, the field reversed with the
interface), has at a mirror-symmetric state x = M x a Jacobian with P J = J P.  Its columns
then come in mirror pairs, J e_perm(k) = sign[k] P J e_k, so half of them give the rest
(:func:`ehdframe.jacobian.frozen_flow_jacobian`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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
