"""scipy 1.17's ``scipy.spatial.transform`` API over versor: ``Rotation``, ``Slerp``,
``RotationSpline`` and ``RigidTransform``.

Every method of scipy's classes is implemented, including MRP, Davenport angles,
``create_group``, ``reduce``, ``align_vectors`` with a primary vector or the sensitivity
matrix, and spline extrapolation.
"""

from ._rotation import Rotation, Slerp
from ._spline import RotationSpline
from ._rigid import RigidTransform

__all__ = ["Rotation", "Slerp", "RotationSpline", "RigidTransform"]
