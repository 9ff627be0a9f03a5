"""versor for Python: scipy.spatial.transform's classes computed by versor's Rust kernels.

``from versor.transform import Rotation`` is a drop-in replacement for
``from scipy.spatial.transform import Rotation`` (scipy 1.17 API); see ``versor.transform``.
"""

from . import transform

__all__ = ["transform"]
