"""Argument handling shared by the compatible classes: float64 promotion, flat row views.

Every array handed to ``versor._native`` goes through :func:`rows`, which makes it a
C-contiguous ``(N, k)`` float64 array (copying only when the input is not one already), so the
Rust side never sees a strided, read-only-by-accident or object array.
"""

from __future__ import annotations

import numpy as np

PENDING_16 = "(needs versor issue 16)"


def pending(what: str):
    """The exception for a feature the Rust library does not have yet."""
    return NotImplementedError(f"{what} is not implemented in versor yet {PENDING_16}")


def promote(x) -> np.ndarray:
    """``x`` as a floating array, as scipy's ``_promote``: integers and float32 become
    float64; object arrays are refused with scipy's ``TypeError``/``ValueError`` from numpy."""
    a = np.asarray(x)
    if a.dtype == object:
        # scipy's promotion fails on these too; converting gives numpy's error for
        # non-numbers and a float array for numbers.
        a = np.asarray(a.tolist(), dtype=np.float64)
    if a.dtype.kind == "c":
        raise TypeError("complex input is not supported")
    if a.dtype.kind not in "fiub":
        a = a.astype(np.float64)
    return np.asarray(a, dtype=np.float64)


def rows(a: np.ndarray, k: int) -> np.ndarray:
    """``a`` (shape ``(..., k)``) as a C-contiguous float64 ``(N, k)`` array."""
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64).reshape(-1, k))


def broadcastable(a: tuple, b: tuple) -> bool:
    try:
        np.broadcast_shapes(a, b)
    except ValueError:
        return False
    return True


def deg2rad(x):
    return x * (np.pi / 180.0)


def rad2deg(x):
    return x * (180.0 / np.pi)


def check_random_state(seed):
    """numpy's legacy seeding rules (scipy's ``check_random_state``)."""
    if seed is None or seed is np.random:
        return np.random.mtrand._rand
    if isinstance(seed, (int, np.integer)):
        return np.random.RandomState(seed)
    if isinstance(seed, (np.random.RandomState, np.random.Generator)):
        return seed
    raise ValueError(f"'{seed}' cannot be used to seed a numpy.random.RandomState instance")
