"""``RotationSpline`` with scipy 1.17's API over versor's ``RotationSpline``: the same
C2 cubic in rotation vectors, solved to convergence (scipy stops after 10 fixed-point passes),
with rates in the body frame as scipy's."""

from __future__ import annotations

import numpy as np

from .. import _native
from ._rotation import Rotation


class RotationSpline:
    """Interpolate rotations with continuous angular rate and acceleration (scipy's
    ``RotationSpline``)."""

    def __init__(self, times, rotations: Rotation):
        if rotations.single:
            raise ValueError("`rotations` must be a sequence of rotations.")
        if rotations.as_quat().ndim > 2:
            raise ValueError(
                "Rotations with more than 1 leading dimension are not supported.")
        if len(rotations) == 1:
            raise ValueError("`rotations` must contain at least 2 rotations.")
        times = np.asarray(times, dtype=float)
        if times.ndim != 1:
            raise ValueError("`times` must be 1-dimensional.")
        if len(times) != len(rotations):
            raise ValueError(
                "Expected number of rotations to be equal to number of timestamps given, "
                f"got {len(rotations)} rotations and {len(times)} timestamps.")
        if np.any(np.diff(times) <= 0):
            raise ValueError("Values in `times` must be in a strictly increasing order.")
        self.times = times
        self.rotations = rotations
        self._spline = _native.Spline(np.ascontiguousarray(times),
                                      np.ascontiguousarray(rotations.as_quat()))

    def __call__(self, times, order: int = 0):
        if order not in [0, 1, 2]:
            raise ValueError("`order` must be 0, 1 or 2.")
        times = np.asarray(times, dtype=float)
        if times.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = times.ndim == 0
        times = np.ascontiguousarray(np.atleast_1d(times))
        if np.any(np.isnan(times)):
            raise ValueError("`times` must not contain NaN.")
        if np.any(np.isinf(times)):
            # scipy's polynomials give NaN there and it raises on the zero-norm result.
            raise ValueError("`times` must be finite.")
        out = self._spline.eval(times, int(order))
        if order == 0:
            return Rotation._from_raw_quat(out[0] if single else out)
        out = np.ascontiguousarray(out[:, :3])
        return out[0] if single else out
