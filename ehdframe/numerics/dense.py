"""LU factorisation and solves of small dense systems without scipy.linalg's per-call checks.

scipy.linalg.lu_factor / lu_solve call LAPACK's getrf / getrs after array-API dispatch and
argument checks that cost ~0.08 ms a call, more than the solve itself at N = 32 (66 unknowns);
the frozen-operator Jacobian makes ~130 solves.  These call the same LAPACK routines through
scipy.linalg.lapack, so results are those of lu_factor / lu_solve bit for bit.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import lapack


def lu_factor(matrix: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lu, piv) of a square matrix (a copy is factorised); ValueError if it is singular."""
    lu, piv, info = lapack.dgetrf(np.asarray(matrix, dtype=float))
    if info < 0:
        raise ValueError(f"lu_factor: illegal argument {-info} to getrf")
    if info > 0:
        raise ValueError(f"lu_factor: matrix is singular (U[{info - 1}, {info - 1}] = 0)")
    return lu, piv


def lu_solve(factors: tuple[np.ndarray, np.ndarray], rhs: np.ndarray) -> np.ndarray:
    """Solution of A x = rhs (a vector or the columns of a matrix) from lu_factor(A)."""
    lu, piv = factors
    x, info = lapack.dgetrs(lu, piv, np.asarray(rhs, dtype=float))
    if info != 0:
        raise ValueError(f"lu_solve: illegal argument {-info} to getrs")
    return x


def block_2x2(top_left: np.ndarray, top_right: np.ndarray, bottom_left: np.ndarray,
              bottom_right: np.ndarray) -> np.ndarray:
    """[[top_left, top_right], [bottom_left, bottom_right]] for equal-shape blocks
    (np.block's result, without its recursive Python checks)."""
    rows, cols = top_left.shape
    out = np.empty((2 * rows, 2 * cols))
    out[:rows, :cols], out[:rows, cols:] = top_left, top_right
    out[rows:, :cols], out[rows:, cols:] = bottom_left, bottom_right
    return out
