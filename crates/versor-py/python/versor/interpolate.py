"""Rotation interpolators scipy does not have: Shoemake's squad, spherical Bezier curves,
Catmull-Rom / Kochanek-Bartels splines and the cumulative cubic B-spline, each with its angular
velocity and acceleration, built and evaluated by versor's Rust library.

Every curve is built from key times (strictly increasing) and a stack of
``versor.transform.Rotation`` keys, and called like scipy's ``RotationSpline``:
``curve(times)`` gives rotations, ``curve(times, 1)`` angular velocities and
``curve(times, 2)`` angular accelerations (radians per unit of time, and per unit of time
squared), in the world (fixed) frame by default or, with ``frame="body"``, in the body
(moving) frame, ``omega_body = R^T omega`` (scipy's ``RotationSpline`` reports body rates).
Times outside the keys' range raise ``ValueError`` (no extrapolation). At a key time the rates
are those of the segment that starts there.

The Bezier and squad rates are numerical (central differences with Richardson extrapolation
in versor, about 1e-10 relative); the B-spline's are analytic.
"""

from __future__ import annotations

import numpy as np

from . import _args, _native
from .transform._common import promote

__all__ = ["Squad", "BezierSpline", "CatmullRom", "CumulativeBSpline"]


class _Curve:
    """The shared construction and evaluation; subclasses name versor's curve."""

    _kind = ""

    def __init__(self, times, rotations, *, tension=0.0, continuity=0.0, bias=0.0):
        t = promote(times)
        if t.ndim != 1:
            raise ValueError(f"Expected `times` to be 1-dimensional, got shape {t.shape}.")
        q, lead = _args.quats(rotations, "rotations")
        if len(lead) != 1:
            raise ValueError(
                f"Expected `rotations` to be a 1-D stack of rotations, got shape {lead}.")
        if len(t) != len(q):
            raise ValueError(
                f"Expected as many rotations as times, got {len(q)} rotations and "
                f"{len(t)} times.")
        params = [float(x) for x in (tension, continuity, bias)]
        self._times = np.array(t, dtype=np.float64)
        self._curve = _native.Curve(self._kind, np.ascontiguousarray(t), q, *params)

    @property
    def times(self) -> np.ndarray:
        """The key times, a copy (shape ``(n,)``)."""
        return self._times.copy()

    def __call__(self, times, order: int = 0, frame: str = "world"):
        """The curve at ``times``.

        Parameters
        ----------
        times : float or array_like
            Times within the keys' range (any shape).
        order : {0, 1, 2}, optional
            0 for rotations, 1 for angular velocities, 2 for angular accelerations.
        frame : {"world", "body"}, optional
            The frame of the rates (``order`` 1 and 2): the fixed (world) frame, or the body
            frame (``omega_body = R^T omega``, what a gyroscope on the body measures).

        Returns
        -------
        versor.transform.Rotation or ndarray
            Rotations of the shape of ``times`` for ``order=0``; else float64 rates of shape
            ``times.shape + (3,)``.

        Raises
        ------
        ValueError
            For a time outside the keys' range or non-finite, another ``order`` or ``frame``.
        """
        t = promote(times)
        shape = t.shape
        t = np.ascontiguousarray(t.reshape(-1))
        if order not in (0, 1, 2) or isinstance(order, bool):
            raise ValueError(f"`order` must be 0, 1 or 2, got {order!r}.")
        if frame not in ("world", "body"):
            raise ValueError(f"`frame` must be 'world' or 'body', got {frame!r}.")
        if order == 0:
            return _args.rotation(self._curve.rotations(t), shape)
        return self._curve.rates(t, order, frame == "body").reshape(shape + (3,))


class Squad(_Curve):
    """Spherical quadrangle interpolation (Shoemake 1987): a C1 curve through every key.

    On segment ``i`` with local parameter ``u`` in [0, 1]::

        squad(u) = slerp(slerp(q_i, q_i+1, u), slerp(s_i, s_i+1, u), 2u(1 - u))
        s_i = q_i exp(-(log(q_i^-1 q_i+1) + log(q_i^-1 q_i-1)) / 4)

    with ``s = q`` at the two ends (versor's ``Squad``). Squad ignores the spacing of the key
    times (each segment is traversed as if of unit length), so with uneven times the angular
    speed jumps at keys. One key gives the constant curve, two keys give slerp.

    Parameters
    ----------
    times : array_like, shape (n,)
        Strictly increasing, finite key times.
    rotations : versor.transform.Rotation, shape (n,)
        The keys (their quaternion signs do not matter).

    Raises
    ------
    ValueError
        For no keys, unequal lengths, unsorted, repeated or non-finite times.
    TypeError
        If ``rotations`` is not a ``versor.transform.Rotation``.

    See Also
    --------
    BezierSpline, CatmullRom, CumulativeBSpline

    Examples
    --------
    >>> import numpy as np
    >>> from versor import Squad
    >>> from versor.transform import Rotation
    >>> keys = Rotation.from_rotvec([[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> curve = Squad([0.0, 1.0, 2.0], keys)
    >>> bool(curve(1.0).approx_equal(keys[1], atol=1e-15))
    True
    >>> curve([0.5, 1.5], order=1).shape
    (2, 3)
    """

    _kind = "squad"

    def __init__(self, times, rotations):
        super().__init__(times, rotations)


class BezierSpline(_Curve):
    """Cubic spherical Bezier curves through every key with Shoemake's 1985 control points
    (versor's ``BezierSpline::shoemake``): a C1 curve.

    Each segment is evaluated by de Casteljau's construction with slerp in place of linear
    interpolation (Shoemake 1985, "Animating rotation with quaternion curves"); the control
    points are ``a_n = Bisect(Double(q_n-1, q_n), q_n+1)`` taken a third of the way from
    ``q_n`` and its mirror image through ``q_n``. Uniform in the parameter: the key times only
    choose the segment.

    Parameters
    ----------
    times : array_like, shape (n,)
        Strictly increasing, finite key times.
    rotations : versor.transform.Rotation, shape (n,)

    Raises
    ------
    ValueError
        For no keys, unequal lengths, unsorted, repeated or non-finite times.

    See Also
    --------
    CatmullRom : Bezier segments with time-aware Catmull-Rom tangents.

    Examples
    --------
    >>> from versor import BezierSpline
    >>> from versor.transform import Rotation
    >>> keys = Rotation.from_euler("z", [[0], [30], [90]], degrees=True)
    >>> curve = BezierSpline([0.0, 1.0, 2.0], keys)
    >>> bool(curve(2.0).approx_equal(keys[2], atol=1e-15))
    True
    """

    _kind = "bezier"

    def __init__(self, times, rotations):
        super().__init__(times, rotations)


class CatmullRom(_Curve):
    """Catmull-Rom and Kochanek-Bartels rotation splines: cubic spherical Bezier segments whose
    control points come from tangents in the keys' tangent spaces (versor's
    ``BezierSpline::kochanek_bartels``; Catmull-Rom when all three parameters are zero).

    With ``d_in = log(q_i-1^-1 q_i)`` and ``d_out = log(q_i^-1 q_i+1)`` (rotation vectors), the
    outgoing and incoming tangents at key ``i`` are (Kochanek & Bartels 1984)::

        T_out = (1-t)(1+c)(1+b)/2 d_in + (1-t)(1-c)(1-b)/2 d_out
        T_in  = (1-t)(1-c)(1+b)/2 d_in + (1-t)(1+c)(1-b)/2 d_out

    scaled by ``2 dt_out / (dt_in + dt_out)`` and ``2 dt_in / (dt_in + dt_out)`` for uneven
    spacing; the control points are ``q_i exp(T_out / 3)`` and ``q_i+1 exp(-T_in / 3)``.
    At the ends ``T = d_out`` (first key) and ``T = d_in`` (last), times ``1 - t``.

    Parameters
    ----------
    times : array_like, shape (n,)
        Strictly increasing, finite key times.
    rotations : versor.transform.Rotation, shape (n,)
    tension, continuity, bias : float, optional
        Kochanek-Bartels parameters, usually in [-1, 1]; all 0 (the default) is Catmull-Rom.

    Raises
    ------
    ValueError
        For no keys, unequal lengths, unsorted, repeated or non-finite times, or a non-finite
        parameter.

    Examples
    --------
    >>> import numpy as np
    >>> from versor import CatmullRom
    >>> from versor.transform import Rotation
    >>> keys = Rotation.from_rotvec([[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> curve = CatmullRom([0.0, 1.0, 3.0], keys)
    >>> bool(curve(1.0).approx_equal(keys[1], atol=1e-15))
    True
    >>> taut = CatmullRom([0.0, 1.0, 3.0], keys, tension=1.0)  # zero tangents: eases at keys
    >>> bool(np.allclose(taut(1.0, order=1), 0.0, atol=1e-8))
    True
    """

    _kind = "kochanek_bartels"

    def __init__(self, times, rotations, *, tension: float = 0.0, continuity: float = 0.0,
                 bias: float = 0.0):
        super().__init__(times, rotations, tension=tension, continuity=continuity, bias=bias)


class CumulativeBSpline(_Curve):
    """The cumulative cubic B-spline on SO(3) (Kim, Kim & Shin 1995), with analytic angular
    velocity and acceleration (Sommer et al. 2020): a C2 curve (continuous angular
    acceleration) that uses the keys as control points.

    On segment ``i`` (local ``u`` in [0, 1])::

        q(u) = q_i-1 exp(B1(u) w_i) exp(B2(u) w_i+1) exp(B3(u) w_i+2),  w_k = log(q_k-1^-1 q_k)
        B1 = (5 + 3u - 3u^2 + u^3) / 6,  B2 = (1 + 3u + 3u^2 - 2u^3) / 6,  B3 = u^3 / 6

    with phantom control points reflected beyond both ends, so the curve starts at the first
    key and ends at the last; it does not pass through the interior keys. The basis assumes
    uniform spacing: with uneven times the rates jump at keys in proportion to the change of
    spacing.

    Parameters
    ----------
    times : array_like, shape (n,)
        Strictly increasing, finite key times.
    rotations : versor.transform.Rotation, shape (n,)

    Raises
    ------
    ValueError
        For no keys, unequal lengths, unsorted, repeated or non-finite times.

    Examples
    --------
    >>> from versor import CumulativeBSpline
    >>> from versor.transform import Rotation
    >>> keys = Rotation.from_rotvec([[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> curve = CumulativeBSpline([0.0, 1.0, 2.0], keys)
    >>> bool(curve(0.0).approx_equal(keys[0], atol=1e-15))
    True
    >>> bool(curve(1.0).approx_equal(keys[1], atol=1e-3))  # a control point, not passed
    False
    """

    _kind = "bspline"

    def __init__(self, times, rotations):
        super().__init__(times, rotations)
