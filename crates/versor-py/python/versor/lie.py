"""The Lie groups SO(3) and SE(3): exponential and logarithm maps, hat and vee, adjoints, and
the left and right Jacobians of SO(3) with their inverses, each computed by versor's Rust
library over whole stacks at once.

Conventions are those of Sola, Deray & Atchuthan 2018, "A micro Lie theory for state
estimation in robotics" (arXiv:1812.01537v4), as in versor and manif:

- an SO(3) tangent vector ``theta`` is a rotation vector (axis times angle, radians);
- an SE(3) tangent vector (a twist) is ``[rho, theta]``, **linear part first** (scipy's
  ``RigidTransform.from_exp_coords`` puts the rotation vector first);
- Jacobians are right Jacobians with local perturbations, ``R (+) d = R Exp(d)``.

Every array argument has shape ``(..., k)`` (``(..., n, n)`` for matrices); the results keep
the leading shape. Non-finite input raises ``ValueError``.
"""

from __future__ import annotations

import numpy as np

from . import _args, _native

__all__ = [
    "so3_exp", "so3_log", "so3_hat", "so3_vee", "so3_adjoint",
    "so3_right_jacobian", "so3_left_jacobian",
    "so3_right_jacobian_inverse", "so3_left_jacobian_inverse",
    "se3_exp", "se3_log", "se3_hat", "se3_vee", "se3_adjoint",
]


def so3_exp(rotvec):
    """The exponential map of SO(3): the rotation by ``|theta|`` about ``theta / |theta|``.

    Sola et al. eqs. 23 and 132: ``Exp(theta) = (sin(|theta|/2) theta / |theta|,
    cos(|theta|/2))`` as a quaternion, with a small-angle series near 0 (versor's
    ``Quat::exp``); about an ulp per coefficient.

    Parameters
    ----------
    rotvec : array_like, shape (..., 3)
        Rotation vectors, radians. Any finite length is valid (beyond pi the rotation wraps).

    Returns
    -------
    versor.transform.Rotation
        A single rotation for input of shape ``(3,)``, else a stack of shape ``(...)``.

    Raises
    ------
    ValueError
        If ``rotvec`` has the wrong shape or a NaN or infinite element.
    TypeError
        For non-numeric input.

    See Also
    --------
    so3_log : the inverse map.

    Examples
    --------
    >>> import numpy as np
    >>> from versor import so3_exp
    >>> r = so3_exp([0.0, 0.0, np.pi / 2])
    >>> np.round(r.apply([1.0, 0.0, 0.0]), 12) + 0.0
    array([0., 1., 0.])
    """
    v, lead = _args.vectors(rotvec, 3, "rotvec")
    return _args.rotation(_native.so3_exp(v), lead)


def so3_log(rotation):
    """The logarithm map of SO(3): the rotation vector ``theta`` with ``|theta| <= pi`` and
    ``Exp(theta) = rotation``.

    Sola et al. eqs. 24 and 133, computed as ``2 atan2(|v|, w) v / |v|`` from the canonical
    quaternion (``w >= 0``; versor's ``Quat::log``), accurate to an ulp near 0 and near a half
    turn. At exactly a half turn both ``theta`` and ``-theta`` are logarithms; the one of the
    canonical quaternion is returned.

    Parameters
    ----------
    rotation : versor.transform.Rotation
        Single or stacked rotations.

    Returns
    -------
    ndarray, shape (..., 3)
        Rotation vectors, radians.

    Raises
    ------
    TypeError
        If ``rotation`` is not a ``versor.transform.Rotation``.

    See Also
    --------
    so3_exp : the inverse map.

    Examples
    --------
    >>> from versor import so3_log
    >>> from versor.transform import Rotation
    >>> so3_log(Rotation.from_euler("z", 90, degrees=True)).round(12) + 0.0
    array([0.        , 0.        , 1.57079633])
    """
    q, lead = _args.quats(rotation)
    return _native.so3_log(q).reshape(lead + (3,))


def so3_hat(vector):
    """The hat operator of so(3) (Sola et al. eq. 10): the skew matrix ``[v]x`` with
    ``[v]x u = v x u`` (exact).

    Parameters
    ----------
    vector : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``vector`` has the wrong shape or a NaN or infinite element.

    See Also
    --------
    so3_vee : the inverse operator.

    Examples
    --------
    >>> from versor import so3_hat
    >>> so3_hat([1.0, 2.0, 3.0])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    v, lead = _args.vectors(vector, 3, "vector")
    return _native.so3_hat(v).reshape(lead + (3, 3))


def so3_vee(matrix):
    """The vee operator of so(3), the inverse of :func:`so3_hat`: the vector of the skew part
    ``(m - m^T) / 2`` of each matrix, ``((m21 - m12) / 2, (m02 - m20) / 2, (m10 - m01) / 2)``.

    Parameters
    ----------
    matrix : array_like, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If ``matrix`` has the wrong shape or a NaN or infinite element.

    Examples
    --------
    >>> from versor import so3_hat, so3_vee
    >>> so3_vee(so3_hat([1.0, 2.0, 3.0]))
    array([1., 2., 3.])
    """
    m, lead = _args.matrices(matrix, 3, "matrix")
    return _native.so3_vee(m).reshape(lead + (3,))


def so3_adjoint(rotation):
    """The adjoint matrix of SO(3) (Sola et al. eq. 139): ``Ad_R = R``, so that
    ``R Exp(theta) = Exp(R theta) R``.

    Parameters
    ----------
    rotation : versor.transform.Rotation

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The rotation matrices (each element within a few ulps).

    Raises
    ------
    TypeError
        If ``rotation`` is not a ``versor.transform.Rotation``.

    Examples
    --------
    >>> import numpy as np
    >>> from versor import so3_adjoint
    >>> from versor.transform import Rotation
    >>> r = Rotation.from_rotvec([0.1, 0.2, 0.3])
    >>> bool(np.allclose(so3_adjoint(r), r.as_matrix(), rtol=0, atol=1e-15))
    True
    """
    q, lead = _args.quats(rotation)
    return _native.so3_adjoint(q).reshape(lead + (3, 3))


def _jacobian(rotvec, which: str):
    v, lead = _args.vectors(rotvec, 3, "rotvec")
    return _native.so3_jacobian(v, which).reshape(lead + (3, 3))


def so3_right_jacobian(rotvec):
    """The right Jacobian of SO(3) (Sola et al. eq. 143)::

        Jr(theta) = I - (1 - cos t) / t^2 [theta]x + (t - sin t) / t^3 [theta]x^2,  t = |theta|

    the derivative of ``Exp`` with a right (local) perturbation,
    ``Exp(theta + d) = Exp(theta) Exp(Jr(theta) d + O(|d|^2))``. ``Jr(0) = I``; Taylor series
    below 1 radian make every element accurate to a few ulps for every angle.
    ``Jr(-theta) = Jl(theta) = Jr(theta)^T``.

    Parameters
    ----------
    rotvec : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``rotvec`` has the wrong shape or a NaN or infinite element.

    See Also
    --------
    so3_left_jacobian, so3_right_jacobian_inverse

    Examples
    --------
    >>> import numpy as np
    >>> from versor import so3_exp, so3_right_jacobian
    >>> theta, d = np.array([0.3, -0.2, 1.1]), np.array([1e-7, 2e-7, -1e-7])
    >>> lhs = so3_exp(theta + d)
    >>> rhs = so3_exp(theta) * so3_exp(so3_right_jacobian(theta) @ d)
    >>> bool(lhs.approx_equal(rhs, atol=1e-13))
    True
    """
    return _jacobian(rotvec, "right")


def so3_left_jacobian(rotvec):
    """The left Jacobian of SO(3) (Sola et al. eq. 145)::

        Jl(theta) = I + (1 - cos t) / t^2 [theta]x + (t - sin t) / t^3 [theta]x^2

    the derivative of ``Exp`` with a left (global) perturbation,
    ``Exp(theta + d) = Exp(Jl(theta) d) Exp(theta)`` to first order; also the ``V`` matrix of
    the SE(3) exponential. Precision as :func:`so3_right_jacobian`.

    Parameters
    ----------
    rotvec : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``rotvec`` has the wrong shape or a NaN or infinite element.

    Examples
    --------
    >>> import numpy as np
    >>> from versor import so3_left_jacobian, so3_right_jacobian
    >>> theta = np.array([0.3, -0.2, 1.1])
    >>> bool(np.allclose(so3_left_jacobian(theta), so3_right_jacobian(theta).T, atol=1e-15))
    True
    """
    return _jacobian(rotvec, "left")


def so3_right_jacobian_inverse(rotvec):
    """The inverse of the right Jacobian of SO(3) (Sola et al. eq. 144)::

        Jr^-1(theta) = I + [theta]x / 2 + (1/t^2 - (1 + cos t) / (2 t sin t)) [theta]x^2

    the derivative of ``Log`` with a right perturbation, ``Log(R Exp(d)) = Log(R) + Jr^-1 d``
    to first order. Accurate to a few ulps on the ball ``|theta| <= pi`` (series below 1
    radian). The inverse does not exist at ``|theta| = 2 pi k`` (``k >= 1``): near there the
    elements grow like ``1 / (t - 2 pi k)``, huge but finite at the floating-point neighbours
    of ``2 pi k`` (no nonzero float is a multiple of pi), as the Rust function documents.

    Parameters
    ----------
    rotvec : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``rotvec`` has the wrong shape or a NaN or infinite element.

    Examples
    --------
    >>> import numpy as np
    >>> from versor import so3_right_jacobian, so3_right_jacobian_inverse
    >>> theta = np.array([0.3, -0.2, 1.1])
    >>> eye = so3_right_jacobian(theta) @ so3_right_jacobian_inverse(theta)
    >>> bool(np.allclose(eye, np.eye(3), rtol=0, atol=1e-15))
    True
    """
    return _jacobian(rotvec, "right_inverse")


def so3_left_jacobian_inverse(rotvec):
    """The inverse of the left Jacobian of SO(3) (Sola et al. eq. 146)::

        Jl^-1(theta) = I - [theta]x / 2 + (1/t^2 - (1 + cos t) / (2 t sin t)) [theta]x^2

    the derivative of ``Log`` with a left perturbation, ``Log(Exp(d) R) = Log(R) + Jl^-1 d``
    to first order. Singular at ``|theta| = 2 pi k`` (``k >= 1``) as
    :func:`so3_right_jacobian_inverse`.

    Parameters
    ----------
    rotvec : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If ``rotvec`` has the wrong shape or a NaN or infinite element.

    Examples
    --------
    >>> import numpy as np
    >>> from versor import so3_left_jacobian, so3_left_jacobian_inverse
    >>> theta = np.array([[0.3, -0.2, 1.1], [0.0, 0.0, 3.0]])
    >>> eye = so3_left_jacobian(theta) @ so3_left_jacobian_inverse(theta)
    >>> bool(np.allclose(eye, np.eye(3), rtol=0, atol=1e-14))
    True
    """
    return _jacobian(rotvec, "left_inverse")


def se3_exp(twist):
    """The exponential map of SE(3) (Sola et al. eqs. 172-174)::

        Exp(rho, theta) = [ Exp(theta)   Jl(theta) rho ]
                          [ 0            1             ]

    with ``Jl`` the left Jacobian of SO(3) (:func:`so3_left_jacobian`); accurate to a few ulps
    for every ``theta``, including 0, where ``Exp(rho, 0)`` is the translation ``rho``.

    Parameters
    ----------
    twist : array_like, shape (..., 6)
        ``[rho, theta]``: the linear part first, then the rotation vector (the reverse of
        scipy's ``exp_coords``).

    Returns
    -------
    versor.transform.RigidTransform

    Raises
    ------
    ValueError
        If ``twist`` has the wrong shape or a NaN or infinite element.

    See Also
    --------
    se3_log : the inverse map.

    Examples
    --------
    Half a turn about z while moving 1 along z, a screw:

    >>> import numpy as np
    >>> from versor import se3_exp
    >>> x = se3_exp([0.0, 0.0, 1.0, 0.0, 0.0, np.pi])
    >>> x.translation.round(12) + 0.0
    array([0., 0., 1.])
    """
    t, lead = _args.vectors(twist, 6, "twist")
    return _args.transform(_native.se3_exp(t), lead)


def se3_log(transform):
    """The logarithm map of SE(3) (Sola et al. eq. 173): ``theta = Log(R)`` (``|theta| <=
    pi``, see :func:`so3_log`) and ``rho = Jl^-1(theta) t``.

    Accurate to a few ulps (relative to ``|t|``) on the whole ball ``|theta| <= pi``. At
    exactly a half turn the rotation has two logarithms; the one of :func:`so3_log` is used.

    Parameters
    ----------
    transform : versor.transform.RigidTransform

    Returns
    -------
    ndarray, shape (..., 6)
        Twists ``[rho, theta]`` (linear part first).

    Raises
    ------
    TypeError
        If ``transform`` is not a ``versor.transform.RigidTransform``.

    Examples
    --------
    >>> import numpy as np
    >>> from versor import se3_exp, se3_log
    >>> tau = np.array([0.1, -0.4, 2.0, 0.3, 0.2, -0.5])
    >>> bool(np.allclose(se3_log(se3_exp(tau)), tau, rtol=0, atol=1e-15))
    True
    """
    x, lead = _args.transforms(transform)
    return _native.se3_log(x).reshape(lead + (6,))


def se3_hat(twist):
    """The hat operator of se(3) (Sola et al. eq. 169): the 4x4 matrix
    ``[[theta]x rho; 0 0]`` of each twist ``[rho, theta]`` (exact).

    Parameters
    ----------
    twist : array_like, shape (..., 6)

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Raises
    ------
    ValueError
        If ``twist`` has the wrong shape or a NaN or infinite element.

    Examples
    --------
    >>> from versor import se3_hat
    >>> se3_hat([1.0, 2.0, 3.0, 0.0, 0.0, 0.5])
    array([[ 0. , -0.5,  0. ,  1. ],
           [ 0.5,  0. , -0. ,  2. ],
           [-0. ,  0. ,  0. ,  3. ],
           [ 0. ,  0. ,  0. ,  0. ]])
    """
    t, lead = _args.vectors(twist, 6, "twist")
    return _native.se3_hat(t).reshape(lead + (4, 4))


def se3_vee(matrix):
    """The vee operator of se(3), the inverse of :func:`se3_hat`: ``rho`` from the last
    column, ``theta`` from the skew part of the top-left block; the bottom row is ignored.

    Parameters
    ----------
    matrix : array_like, shape (..., 4, 4)

    Returns
    -------
    ndarray, shape (..., 6)
        Twists ``[rho, theta]``.

    Raises
    ------
    ValueError
        If ``matrix`` has the wrong shape or a NaN or infinite element.

    Examples
    --------
    >>> from versor import se3_hat, se3_vee
    >>> se3_vee(se3_hat([1.0, 2.0, 3.0, 0.0, 0.0, 0.5]))
    array([1. , 2. , 3. , 0. , 0. , 0.5])
    """
    m, lead = _args.matrices(matrix, 4, "matrix")
    return _native.se3_vee(m).reshape(lead + (6,))


def se3_adjoint(transform):
    """The adjoint matrix of SE(3) (Sola et al. eq. 175), acting on twists ``[rho, theta]``::

        Ad = [ R   [t]x R ]
             [ 0   R      ]

    so that ``X Exp(tau) = Exp(Ad_X tau) X``.

    Parameters
    ----------
    transform : versor.transform.RigidTransform

    Returns
    -------
    ndarray, shape (..., 6, 6)

    Raises
    ------
    TypeError
        If ``transform`` is not a ``versor.transform.RigidTransform``.

    Examples
    --------
    >>> import numpy as np
    >>> from versor import se3_adjoint, se3_exp
    >>> x = se3_exp([1.0, 0.5, -0.2, 0.3, 0.1, 0.9])
    >>> tau = np.array([0.2, -0.1, 0.4, 0.05, 0.3, -0.2])
    >>> lhs = (x * se3_exp(tau)).as_matrix()
    >>> rhs = (se3_exp(se3_adjoint(x) @ tau) * x).as_matrix()
    >>> bool(np.allclose(lhs, rhs, rtol=0, atol=1e-14))
    True
    """
    x, lead = _args.transforms(transform)
    return _native.se3_adjoint(x).reshape(lead + (6, 6))
