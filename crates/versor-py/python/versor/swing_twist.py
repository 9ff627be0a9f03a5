"""The swing-twist decomposition of rotations about an axis, computed by versor's Rust library
(``Quat::swing_twist``, ``Quat::twist_angle``)."""

from __future__ import annotations

import numpy as np

from . import _args, _native
from .transform._common import rows

__all__ = ["swing_twist", "twist_angle"]


def _broadcast(rotation, axis):
    """Quaternion and axis rows broadcast to a common stack shape (a single row is left for
    Rust to broadcast), and that shape."""
    q, qlead = _args.quats(rotation)
    a, alead = _args.vectors(axis, 3, "axis")
    shape = np.broadcast_shapes(qlead, alead)
    n = int(np.prod(shape))
    if len(q) not in (1, n):
        q = rows(np.broadcast_to(q.reshape(qlead + (4,)), shape + (4,)), 4)
    if len(a) not in (1, n):
        a = rows(np.broadcast_to(a.reshape(alead + (3,)), shape + (3,)), 3)
    return q, a, shape


def swing_twist(rotation, axis):
    """Splits each rotation into a twist about ``axis`` and a swing about an axis
    perpendicular to it: ``rotation = swing * twist`` (first the twist, then the swing).

    With ``q = (v, w)`` and the unit axis ``n``, the twist is the projection of ``q`` onto the
    rotations about ``n``, ``twist = (n (v . n), w) / |(n (v . n), w)|``, and
    ``swing = q twist*`` (Dobrowolski 2015, arXiv:1506.05481). The twist's angle is in
    [0, pi] about ``n`` or ``-n``; the swing's angle is the angle between ``n`` and ``R n``.
    ``axis`` need not be unit length.

    Singular case: a half turn about an axis perpendicular to ``n``, where every twist
    works; the identity twist is returned and the swing is the rotation itself (near it the
    twist is ill-conditioned, though ``swing * twist`` stays accurate).

    Parameters
    ----------
    rotation : versor.transform.Rotation
    axis : array_like, shape (..., 3)
        The twist axis, broadcast against the rotations' stack shape.

    Returns
    -------
    swing, twist : versor.transform.Rotation

    Raises
    ------
    ValueError
        For a zero or non-finite axis, or shapes that do not broadcast.
    TypeError
        If ``rotation`` is not a ``versor.transform.Rotation``.

    See Also
    --------
    twist_angle : the signed twist angle alone.

    Examples
    --------
    >>> import numpy as np
    >>> from versor import swing_twist
    >>> from versor.transform import Rotation
    >>> r = Rotation.from_rotvec([0.3, 0, 0]) * Rotation.from_rotvec([0, 0, 0.8])
    >>> swing, twist = swing_twist(r, [0, 0, 1])
    >>> twist.as_rotvec().round(12) + 0.0
    array([0. , 0. , 0.8])
    >>> swing.as_rotvec().round(12) + 0.0
    array([0.3, 0. , 0. ])
    >>> bool((swing * twist).approx_equal(r, atol=1e-15))
    True
    """
    q, a, shape = _broadcast(rotation, axis)
    st = _native.swing_twist(q, a)
    return _args.rotation(st[:, :4], shape), _args.rotation(st[:, 4:], shape)


def twist_angle(rotation, axis):
    """The signed angle, in (-pi, pi], of each rotation's twist about ``axis`` (the twist of
    :func:`swing_twist`), positive by the right-hand rule about ``axis``: ``2 atan2(v . n, w)``
    of the canonical quaternion, accurate to an ulp; 0 in the singular case (a half turn about
    a perpendicular axis).

    Parameters
    ----------
    rotation : versor.transform.Rotation
    axis : array_like, shape (..., 3)
        Broadcast against the rotations' stack shape; need not be unit length.

    Returns
    -------
    float or ndarray
        A numpy float for a single rotation and axis, else an array of the broadcast shape.

    Raises
    ------
    ValueError
        For a zero or non-finite axis, or shapes that do not broadcast.

    Examples
    --------
    >>> from versor import twist_angle
    >>> from versor.transform import Rotation
    >>> r = Rotation.from_euler("ZX", [-150, 40], degrees=True)
    >>> round(float(twist_angle(r, [0, 0, 1])), 12) == round(-150 * 3.141592653589793 / 180, 12)
    True
    """
    q, a, shape = _broadcast(rotation, axis)
    out = _native.twist_angle(q, a).reshape(shape)
    return out[()] if shape == () else out
