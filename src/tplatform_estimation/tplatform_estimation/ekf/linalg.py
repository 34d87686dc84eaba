"""Small dense linear algebra for the compiled filter step (no allocation).

The EKF works with n <= 6 states and m <= 2 outputs, so hand-written loops are
faster than LAPACK calls and allocate nothing. Every routine writes into arrays
the caller owns. Gains are obtained by Cholesky solves, never by inversion.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def cholesky_lower(a: np.ndarray, k: int, out: np.ndarray) -> bool:
    """Lower Cholesky factor of the leading k x k block of symmetric ``a`` into ``out``.

    Returns False (and leaves ``out`` partly written) when the block is not
    positive definite or not finite; nothing is raised in compiled code.
    """
    for j in range(k):
        s = a[j, j]
        for i in range(j):
            s -= out[j, i] * out[j, i]
        if not (s > 0.0) or not math.isfinite(s):
            return False
        d = math.sqrt(s)
        out[j, j] = d
        for i in range(j + 1, k):
            t = a[i, j]
            for q in range(j):
                t -= out[i, q] * out[j, q]
            out[i, j] = t / d
        for i in range(j):
            out[i, j] = 0.0
    return True


@njit(cache=True)
def cholesky_solve_inplace(lower: np.ndarray, k: int, b: np.ndarray) -> None:
    """Solve (L L^T) y = b for the leading k entries of ``b``, overwriting ``b``."""
    for i in range(k):  # forward: L v = b
        s = b[i]
        for q in range(i):
            s -= lower[i, q] * b[q]
        b[i] = s / lower[i, i]
    for i in range(k - 1, -1, -1):  # backward: L^T y = v
        s = b[i]
        for q in range(i + 1, k):
            s -= lower[q, i] * b[q]
        b[i] = s / lower[i, i]


@njit(cache=True)
def all_finite(a: np.ndarray) -> bool:
    """True when no entry of the 1-D array is NaN or infinite."""
    acc = 0.0
    for i in range(a.shape[0]):
        acc += a[i] - a[i]  # 0 for finite entries, NaN otherwise
    return acc == 0.0


@njit(cache=True)
def all_finite_2d(a: np.ndarray) -> bool:
    """True when no entry of the 2-D array is NaN or infinite."""
    acc = 0.0
    for i in range(a.shape[0]):
        for j in range(a.shape[1]):
            acc += a[i, j] - a[i, j]
    return acc == 0.0
