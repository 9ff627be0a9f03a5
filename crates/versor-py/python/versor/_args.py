"""Argument handling of versor's own functions (``versor.lie``, ``versor.interpolate``,
``versor.euler``, ``versor.swing_twist``): the same float64 promotion and flat ``(N, k)`` rows
as the compatible classes, and the checks that an argument is a versor ``Rotation`` or
``RigidTransform``. Outputs keep the input's leading (stack) shape; ``()`` for a single one.
"""

from __future__ import annotations

import numpy as np

from .transform import RigidTransform, Rotation
from .transform._common import promote, rows


def vectors(x, k: int, name: str):
    """``x`` (shape ``(..., k)``) as float64 ``(N, k)`` rows and its leading shape."""
    a = promote(x)
    if a.ndim == 0 or a.shape[-1] != k:
        raise ValueError(f"Expected `{name}` to have shape (..., {k}), got {a.shape}.")
    return rows(a, k), a.shape[:-1]


def matrices(x, n: int, name: str):
    """``x`` (shape ``(..., n, n)``) as float64 ``(N, n * n)`` rows and its leading shape."""
    a = promote(x)
    if a.ndim < 2 or a.shape[-2:] != (n, n):
        raise ValueError(f"Expected `{name}` to have shape (..., {n}, {n}), got {a.shape}.")
    return rows(a, n * n), a.shape[:-2]


def quats(rotation, name: str = "rotation"):
    """The quaternions (``(N, 4)`` rows, scalar last) of a ``versor.transform.Rotation`` and
    its stack shape."""
    if not isinstance(rotation, Rotation):
        raise TypeError(
            f"Expected `{name}` to be a versor.transform.Rotation, got "
            f"{type(rotation).__name__}.")
    q = rotation.as_quat()
    return rows(q, 4), q.shape[:-1]


def transforms(transform, name: str = "transform"):
    """A ``versor.transform.RigidTransform`` as ``(N, 7)`` rows ``[q, t]`` (quaternion scalar
    last, then translation) and its stack shape."""
    if not isinstance(transform, RigidTransform):
        raise TypeError(
            f"Expected `{name}` to be a versor.transform.RigidTransform, got "
            f"{type(transform).__name__}.")
    t, r = transform.as_components()
    x = np.concatenate([r.as_quat(), t], axis=-1)
    return rows(x, 7), x.shape[:-1]


def rotation(q: np.ndarray, lead: tuple) -> Rotation:
    """A ``Rotation`` of ``(N, 4)`` unit quaternions (versor's results, unit to an ulp, so
    not normalised again) with the stack shape ``lead``."""
    return Rotation(q.reshape(lead + (4,)), normalize=False, copy=False)


def transform(m: np.ndarray, lead: tuple) -> RigidTransform:
    """A ``RigidTransform`` of ``(N, 4, 4)`` rigid matrices (versor's results, whose rotation
    blocks are orthonormal to a few ulps, so not normalised again) with the stack shape
    ``lead``."""
    return RigidTransform(m.reshape(lead + (4, 4)), normalize=False, copy=False)
