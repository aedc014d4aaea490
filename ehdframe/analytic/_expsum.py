"""Exact arithmetic on finite sums of exponentials ``f(t) = sum_k c_k exp(r_k t)``.

Internal helper of the analytic references: the electric states of a sphere are affine in
exponentials of t, the Maxwell tractions quadratic in them, and the small-deformation shape
equations linear ODEs with such forcing, whose exact solution is again an exponential sum
(:func:`solve_linear_ode`).  Coefficients may be arrays (trailing shape), rates may be complex.
"""

from __future__ import annotations

import numpy as np


class ExpSum:
    """``f(t) = sum_k coefs[k] * exp(rates[k] * t)``; ``coefs`` has shape ``(n, *shape)``."""

    __array_priority__ = 100  # numpy scalars defer to our reflected operators

    def __init__(self, rates, coefs, tol=1e-12):
        rates = np.atleast_1d(np.asarray(rates, complex))
        coefs = np.asarray(coefs, complex)
        if coefs.ndim == 0 or coefs.shape[0] != rates.shape[0]:
            coefs = coefs.reshape((rates.shape[0],) + coefs.shape[1:])
        # merge (nearly) equal rates
        ur, uc = [], []
        for r, c in zip(rates, coefs):
            for k, q in enumerate(ur):
                if abs(q - r) <= tol * max(1.0, abs(r)):
                    uc[k] = uc[k] + c
                    break
            else:
                ur.append(r)
                uc.append(np.array(c))
        self.rates = np.array(ur, complex)
        self.coefs = np.array(uc, complex)

    # construction ---------------------------------------------------------------------------
    @classmethod
    def const(cls, c):
        c = np.asarray(c, complex)
        return cls([0.0], c[None, ...])

    @property
    def shape(self):
        return self.coefs.shape[1:]

    def _lift(self, other):
        return other if isinstance(other, ExpSum) else ExpSum.const(other)

    # arithmetic -----------------------------------------------------------------------------
    def __add__(self, other):
        o = self._lift(other)
        shp = np.broadcast_shapes(self.shape, o.shape)
        a = np.broadcast_to(self.coefs, (len(self.rates),) + shp)
        b = np.broadcast_to(o.coefs, (len(o.rates),) + shp)
        return ExpSum(np.concatenate([self.rates, o.rates]), np.concatenate([a, b]))

    __radd__ = __add__

    def __neg__(self):
        return ExpSum(self.rates, -self.coefs)

    def __sub__(self, other):
        return self + (-self._lift(other))

    def __rsub__(self, other):
        return self._lift(other) - self

    def __mul__(self, other):
        if not isinstance(other, ExpSum):
            other = np.asarray(other, complex)
            return ExpSum(self.rates, self.coefs * other)
        rates = (self.rates[:, None] + other.rates[None, :]).ravel()
        ca = self.coefs[:, None]
        cb = other.coefs[None, :]
        prod = ca * cb
        return ExpSum(rates, prod.reshape((-1,) + prod.shape[2:]))

    __rmul__ = __mul__

    def __truediv__(self, other):
        if isinstance(other, ExpSum):
            raise TypeError("division by an ExpSum")
        return self * (1.0 / np.asarray(other, complex))

    def __pow__(self, n):
        if n != int(n) or n < 0:
            raise ValueError("non-negative integer powers only")
        out = ExpSum.const(np.ones(self.shape))
        for _ in range(int(n)):
            out = out * self
        return out

    def __getitem__(self, idx):
        return ExpSum(self.rates, self.coefs[(slice(None),) + np.index_exp[idx]])

    # evaluation -----------------------------------------------------------------------------
    def __call__(self, t):
        t = np.asarray(t, float)
        e = np.exp(np.multiply.outer(t, self.rates))  # (*t.shape, n)
        val = np.tensordot(e, self.coefs, axes=([-1], [0]))
        if np.all(np.abs(val.imag) <= 1e-9 * (1.0 + np.abs(val))):
            return val.real
        return val

    def derivative(self):
        return ExpSum(self.rates, self.coefs * self.rates.reshape((-1,) + (1,) * len(self.shape)))

    def cleaned(self, atol=1e-15):
        """Drop terms whose coefficients are all below ``atol``."""
        keep = np.array([np.max(np.abs(c)) > atol for c in self.coefs], bool)
        if not keep.any():
            keep[0] = True
        return ExpSum(self.rates[keep], self.coefs[keep])

    def __repr__(self):
        terms = ", ".join(f"{c!r}*exp({r:.6g} t)" for r, c in zip(self.rates, self.coefs))
        return f"ExpSum({terms})"


def stack(items):
    """Stack scalar ExpSums into a vector ExpSum of shape (len(items),)."""
    items = [i if isinstance(i, ExpSum) else ExpSum.const(i) for i in items]
    rates = np.concatenate([i.rates for i in items])
    coefs = []
    for j, i in enumerate(items):
        for c in i.coefs:
            v = np.zeros(len(items), complex)
            v[j] = c
            coefs.append(v)
    return ExpSum(rates, np.array(coefs))


def solve_linear_ode(L, forcing: ExpSum, y0):
    """Exact solution of ``y' = L y + forcing(t)``, ``y(0) = y0`` (L constant, n x n).

    Particular solution of each term ``g exp(m t)``: ``(m I - L)^-1 g exp(m t)`` (requires m not
    an eigenvalue of L); homogeneous part through the eigen-decomposition ``L = V diag(w) V^-1``
    (requires L diagonalisable).  Returns the solution as an :class:`ExpSum` of shape (n,).
    """
    L = np.asarray(L, float)
    n = L.shape[0]
    w, V = np.linalg.eig(L)
    if np.linalg.cond(V) > 1e10:
        raise ValueError("L is (nearly) defective")
    rates, coefs = [], []
    ypart0 = np.zeros(n, complex)
    for m, g in zip(forcing.rates, forcing.coefs):
        if np.min(np.abs(w - m)) < 1e-10 * max(1.0, abs(m)):
            raise ValueError("resonant forcing (rate equals an eigenvalue)")
        p = np.linalg.solve(m * np.eye(n) - L, g)
        rates.append(m)
        coefs.append(p)
        ypart0 += p
    c = np.linalg.solve(V, np.asarray(y0, complex) - ypart0)
    for j in range(n):
        rates.append(w[j])
        coefs.append(V[:, j] * c[j])
    return ExpSum(rates, np.array(coefs))
