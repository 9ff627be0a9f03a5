"""scipy 1.17's ``scipy.spatial.transform`` API over versor: ``Rotation``, ``Slerp``,
``RotationSpline`` and ``RigidTransform``.

Features versor does not have yet (MRP, Davenport angles, ``create_group``, ``reduce``,
``align_vectors`` with a primary vector or the sensitivity matrix, spline extrapolation)
raise ``NotImplementedError`` mentioning versor issue 16.
"""

from ._rotation import Rotation, Slerp
from ._spline import RotationSpline
from ._rigid import RigidTransform

__all__ = ["Rotation", "Slerp", "RotationSpline", "RigidTransform"]
