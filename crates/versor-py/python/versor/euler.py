"""Euler angles beyond scipy: gimbal-lock tests per convention and continuity
(``make_compatible``) for animation curves, computed by versor's Rust library.

Sequences are scipy's three-letter notation: ``"xyz"`` (lower case) extrinsic, ``"XYZ"``
(upper case) intrinsic, no axis twice in a row; proper Euler sequences (``"zxz"``) have their
middle angle in [0, pi], Tait-Bryan ones (``"xyz"``) in [-pi/2, pi/2], and gimbal lock is at
the ends of that range.
"""

from __future__ import annotations

import numpy as np

from . import _args, _native
from .transform._common import promote

__all__ = ["is_gimbal_locked", "distance_to_gimbal_lock", "make_compatible"]


def _seq(seq) -> str:
    if not isinstance(seq, str):
        raise TypeError(f"Expected `seq` to be a string, got {type(seq).__name__}.")
    return seq


def distance_to_gimbal_lock(rotation, seq: str, degrees: bool = False):
    """How far each rotation's middle Euler angle in ``seq`` is from its nearest gimbal-lock
    value (``+-pi/2`` for Tait-Bryan, ``0`` and ``pi`` for proper sequences).

    The angles are versor's (``Quat::to_euler``, Bernardes & Viollet 2022), which reproduce
    the rotation to a few ulps however close to lock it is; the distance is exactly 0 only at
    lock itself (within 4 eps, where versor snaps the middle angle onto the lock value). Near
    0 the first and third angles are individually ill-conditioned, though the rotation they
    represent is exact.

    Parameters
    ----------
    rotation : versor.transform.Rotation
    seq : str
        Three axes, ``"xyz"`` extrinsic or ``"XYZ"`` intrinsic.
    degrees : bool, optional
        Return degrees instead of radians.

    Returns
    -------
    float or ndarray
        A numpy float for a single rotation, else an array of the stack's shape.

    Raises
    ------
    ValueError
        For an invalid sequence.
    TypeError
        If ``rotation`` is not a ``versor.transform.Rotation`` or ``seq`` not a string.

    Examples
    --------
    >>> from versor import distance_to_gimbal_lock
    >>> from versor.transform import Rotation
    >>> r = Rotation.from_euler("ZYX", [10, 80, 20], degrees=True)
    >>> round(float(distance_to_gimbal_lock(r, "ZYX", degrees=True)), 9)
    10.0
    """
    q, lead = _args.quats(rotation)
    d = _native.euler_distance_to_lock(q, _seq(seq)).reshape(lead)
    if degrees:
        d = np.rad2deg(d)
    return d[()] if lead == () else d


def is_gimbal_locked(rotation, seq: str, tol: float = 0.0):
    """Whether each rotation is in gimbal lock for the Euler sequence ``seq``: its middle
    angle within ``tol`` radians of a lock value (``+-pi/2`` Tait-Bryan, ``0`` or ``pi``
    proper), where only the sum or difference of the first and third angles is determined.

    With the default ``tol=0`` this is versor's exact test (``EulerAngles::is_gimbal_locked``:
    the middle angle equals the lock value, which ``to_euler`` snaps to within 4 eps; then
    ``as_euler`` returns a zero third angle). scipy warns within ``1e-7``
    (``tol=1e-7`` reproduces that test).

    Parameters
    ----------
    rotation : versor.transform.Rotation
    seq : str
        Three axes, ``"xyz"`` extrinsic or ``"XYZ"`` intrinsic.
    tol : float, optional
        Distance (radians, >= 0) from the lock value still counted as locked.

    Returns
    -------
    bool or ndarray of bool
        A numpy bool for a single rotation, else an array of the stack's shape.

    Raises
    ------
    ValueError
        For an invalid sequence or a negative or NaN ``tol``.
    TypeError
        If ``rotation`` is not a ``versor.transform.Rotation`` or ``seq`` not a string.

    See Also
    --------
    distance_to_gimbal_lock

    Examples
    --------
    >>> import numpy as np
    >>> from versor import is_gimbal_locked
    >>> from versor.transform import Rotation
    >>> r = Rotation.from_euler("ZYX", [[10, 90, 0], [10, 89.99999, 0]], degrees=True)
    >>> is_gimbal_locked(r, "ZYX")
    array([ True, False])
    >>> is_gimbal_locked(r, "ZYX", tol=1e-6)
    array([ True,  True])
    >>> bool(is_gimbal_locked(r[1], "XYZ"))  # another convention, far from its lock
    False
    """
    tol = float(tol)
    if not tol >= 0.0:
        raise ValueError(f"`tol` must be non-negative, got {tol}.")
    return distance_to_gimbal_lock(rotation, seq) <= tol


def make_compatible(angles, seq: str, degrees: bool = False) -> np.ndarray:
    """Unwraps a sequence of Euler triples for continuity: the first row as given, each later
    row replaced by the triple nearest the previous result that represents the same rotation
    (versor's ``EulerAngles::make_compatible``, as Blender's ``compatible_eul``).

    The candidates for a row ``(a, b, c)`` are itself and its alternative form
    ``(a + pi, pi - b, c + pi)`` (Tait-Bryan) or ``(a + pi, -b, c + pi)`` (proper), each angle
    shifted by the multiple of ``2 pi`` nearest the previous row; the candidate with the
    smallest sum of absolute differences wins. Results may leave the canonical ranges (that
    is the point). Near gimbal lock the one-parameter family of equivalent triples is not
    searched.

    Parameters
    ----------
    angles : array_like, shape (N, 3)
        Euler angles in the sequence's order, one row per time step.
    seq : str
        Three axes, ``"xyz"`` extrinsic or ``"XYZ"`` intrinsic.
    degrees : bool, optional
        Angles in degrees instead of radians (in and out).

    Returns
    -------
    ndarray, shape (N, 3)

    Raises
    ------
    ValueError
        For an invalid sequence, a wrong shape or a non-finite angle.

    Examples
    --------
    A yaw that crosses +-180 degrees comes back unwrapped:

    >>> from versor import make_compatible
    >>> make_compatible([[170, 0, 0], [-175, 0, 0], [-160, 0, 0]], "ZYX", degrees=True)
    array([[170.,   0.,   0.],
           [185.,   0.,   0.],
           [200.,   0.,   0.]])
    """
    a = promote(angles)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"Expected `angles` to have shape (N, 3), got {a.shape}.")
    scale = np.pi / 180.0 if degrees else 1.0
    return _native.euler_make_compatible(np.ascontiguousarray(a), _seq(seq), scale)
