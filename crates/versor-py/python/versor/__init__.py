"""versor for Python: scipy.spatial.transform's classes computed by versor's Rust kernels.

``from versor.transform import Rotation`` is a drop-in replacement for
``from scipy.spatial.transform import Rotation`` (scipy 1.17 API); see ``versor.transform``.

Beyond scipy, this namespace has what versor offers that scipy lacks: the Lie-group maps of
SO(3) and SE(3) with Jacobians (``versor.lie``), squad, Bezier, Catmull-Rom and B-spline
interpolators with angular velocity and acceleration (``versor.interpolate``), gimbal-lock
tests and Euler continuity (``versor.euler``) and the swing-twist decomposition
(``versor.swing_twist``).
"""

from . import transform
from .euler import distance_to_gimbal_lock, is_gimbal_locked, make_compatible
from .interpolate import BezierSpline, CatmullRom, CumulativeBSpline, Squad
from .lie import (
    se3_adjoint,
    se3_exp,
    se3_hat,
    se3_log,
    se3_vee,
    so3_adjoint,
    so3_exp,
    so3_hat,
    so3_left_jacobian,
    so3_left_jacobian_inverse,
    so3_log,
    so3_right_jacobian,
    so3_right_jacobian_inverse,
    so3_vee,
)
from .swing_twist import swing_twist, twist_angle

__all__ = [
    "transform",
    "so3_exp", "so3_log", "so3_hat", "so3_vee", "so3_adjoint",
    "so3_right_jacobian", "so3_left_jacobian",
    "so3_right_jacobian_inverse", "so3_left_jacobian_inverse",
    "se3_exp", "se3_log", "se3_hat", "se3_vee", "se3_adjoint",
    "Squad", "BezierSpline", "CatmullRom", "CumulativeBSpline",
    "is_gimbal_locked", "distance_to_gimbal_lock", "make_compatible",
    "swing_twist", "twist_angle",
]
