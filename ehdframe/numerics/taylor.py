"""Differences y(alpha_i + delta) - y(alpha_i) of a spectral meridian field at the quadrature
points next to their target, from the Taylor series at the target.

Plain differences of interpolated values carry an absolute rounding error that the double
layer amplifies at the closest points; the series has none of that cancellation.  The rows of
the series depend only on N and the rule, so they are built once per quadrature.
"""

from __future__ import annotations

import numpy as np

#: quadrature points closer than TAYLOR_RADIUS / N (in alpha) to their target get y - y0,
#: r - r0 from a Taylor expansion at the target: plain differences of interpolated values
#: carry an absolute rounding error ~1e-16 that the double layer's n . (x - x0) / d^2
#: amplifies like 1/d.  With |delta| <= 1/N every resolved mode has k |delta| <= 1, so order 10
#: truncates at ~1/11! of its amplitude.  Measured, D[1] = -1/2 on a sphere, spheroids and a
#: bumpy shape at N = 64: max error 3e-14 - 3e-13 (was 3e-12 - 9e-12 with a fixed radius 1e-3
#: and order 5)
TAYLOR_RADIUS = 1.0
TAYLOR_ORDER = 10


#: the near pairs' whole Taylor sum is kept as one (pairs x N+1) matrix while it holds at most
#: this many numbers, 2 MB per parity (one matrix-vector product per field instead of
#: TAYLOR_ORDER, which matters where a right-hand side is cheap; 1e5 numbers at N = 32, 7e5 at
#: N = 64); above it the derivative stack is applied per field (the matrix would be 0.2 GB at
#: N = 256)
TAYLOR_MATRIX_MAX = 1 << 18


def taylor_rows(quadrature, spectral, parity: str):
    """(targets, points, powers, derivatives, matrix) for :func:`taylor_differences` at the
    quadrature's near pairs: powers[p, k - 1] = delta_p^k / k!, the derivative matrices D^k of
    the field's parity (k = 1..TAYLOR_ORDER), stacked, and ``matrix[p] = sum_k powers[p, k - 1]
    D^k[target_p]`` when it holds at most TAYLOR_MATRIX_MAX numbers (else None); they depend
    only on N, so they are built once per quadrature (cached on it)."""
    cache = quadrature.__dict__.setdefault("_taylor_rows", {})
    if parity not in cache:
        targets, points = np.nonzero(np.abs(quadrature.offsets) < TAYLOR_RADIUS / spectral.n)
        offsets = quadrature.offsets[targets, points]
        powers = np.empty((offsets.size, TAYLOR_ORDER))
        stack = np.empty((TAYLOR_ORDER, spectral.n + 1, spectral.n + 1))
        deriv, term, kind = np.eye(spectral.n + 1), np.ones_like(offsets), parity
        for k in range(1, TAYLOR_ORDER + 1):
            deriv = (spectral.d_even if kind == "even" else spectral.d_odd) @ deriv
            kind = "odd" if kind == "even" else "even"
            term = term * offsets / k
            powers[:, k - 1], stack[k - 1] = term, deriv
        matrix = None
        if offsets.size * (spectral.n + 1) <= TAYLOR_MATRIX_MAX:
            matrix = np.zeros((offsets.size, spectral.n + 1))
            for k in range(TAYLOR_ORDER):  # term by term: no (order x pairs x N+1) temporary
                matrix += powers[:, k:k + 1] * stack[k][targets]
        cache[parity] = (targets, points, powers, stack, matrix)
    return cache[parity]


def taylor_differences(rows, field: np.ndarray) -> np.ndarray:
    """f(alpha_i + delta) - f(alpha_i) at the near pairs of ``rows`` (:func:`taylor_rows`):
    sum_k (D^k f)(alpha_i) delta^k / k!."""
    targets, _, powers, stack, matrix = rows
    if matrix is not None:
        return matrix @ field
    return np.einsum("pk,pk->p", powers, (stack @ field).T[targets])
