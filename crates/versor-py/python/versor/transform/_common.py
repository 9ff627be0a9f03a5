"""Argument handling shared by the compatible classes: float64 promotion, flat row views.

Every array handed to ``versor._native`` is float64 (:func:`promote`). The rotation kernels take
``(..., k)`` arrays of any strides and return the same leading shape (they copy strided or
broadcast views themselves); the others take flat rows from :func:`rows`, a C-contiguous
``(N, k)`` array (copying only when the input is not one already). So the Rust side never sees
an object array or a wrong dtype.
"""

from __future__ import annotations

import numpy as np

_FLOAT64 = np.dtype(np.float64)


def promote(x) -> np.ndarray:
    """``x`` as a float64 array, as scipy's ``_promote`` (integers, booleans and float32
    become float64). Refused: ``None``, complex, string and other non-numeric arrays
    (``TypeError``) and object arrays (``ValueError``, as scipy's Cython entry points)."""
    if type(x) is np.ndarray and x.dtype is _FLOAT64:
        return x  # the common case, without numpy calls
    if x is None:
        raise TypeError("expected an array of numbers, got None")
    a = np.asarray(x)
    if a.dtype == object:
        raise ValueError("object arrays are not supported: convert to a float64 array")
    if a.dtype.kind == "c":
        raise TypeError("complex input is not supported")
    if a.dtype.kind not in "fiub":
        raise TypeError(f"expected an array of numbers, got dtype {a.dtype}")
    return np.asarray(a, dtype=np.float64)


def rows(a: np.ndarray, k: int) -> np.ndarray:
    """``a`` (shape ``(..., k)``) as a C-contiguous float64 ``(N, k)`` array."""
    if type(a) is np.ndarray and a.dtype == np.float64 and a.flags.c_contiguous:
        return a.reshape(-1, k)  # the common case: a view, no copy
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


def mean_axes(axis, nd: int, shape: tuple, what: str) -> tuple:
    """The stack axes a `mean` reduces over, sorted and non-negative, from scipy's `axis`
    argument (None: all of them), with scipy's messages for a bad one (`what` names the
    object, "rotation" or "transform"; `shape` is its stack shape)."""
    if axis is None:
        axis = tuple(range(nd))
    elif isinstance(axis, (int, np.integer)):
        axis = (int(axis),)
    if not isinstance(axis, tuple):
        raise ValueError("`axis` must be None, int, or tuple of ints.")
    if axis != () and (min(axis) < -nd or max(axis) > nd - 1):
        raise ValueError(f"axis {axis} is out of bounds for {what} with shape {shape}.")
    return tuple(sorted(set(x % nd for x in axis)))
