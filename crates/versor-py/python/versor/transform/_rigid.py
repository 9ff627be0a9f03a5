"""``RigidTransform`` with scipy 1.17's API over versor's kernels.

The state is scipy's: ``_matrix``, float64 of shape ``(..., 4, 4)``, a single transform stored
as ``(1, 4, 4)`` and flagged ``_single``. Products, application, inverses, exponential
coordinates and normalisation are single calls into ``versor._native`` on flat rows of 16.
"""

from __future__ import annotations

import numpy as np

from .. import _native
from ._common import broadcastable, mean_axes, promote, rows
from ._rotation import Rotation


def _normalize(matrix: np.ndarray) -> np.ndarray:
    shape = matrix.shape
    out, bad_row, bad_det = _native.rigid_normalize(rows(matrix, 16))
    if bad_row >= 0:
        lead = shape[:-2]
        idx = np.unravel_index(bad_row, lead) if lead else ()
        idx = tuple(int(i) for i in idx)
        vals = matrix.reshape(-1, 4, 4)[bad_row, 3]
        raise ValueError("Expected last row of transformation matrix "
                         f"{idx} to be exactly [0, 0, 0, 1], got {vals}")
    if bad_det >= 0:
        flat = matrix.reshape(-1, 4, 4)[:, :3, :3]
        raise ValueError(
            "Non-positive determinant (left-handed or null coordinate frame) in rotation "
            f"matrix {bad_det}: {flat[bad_det]}.")
    return out.reshape(shape)


def _broadcast_pair(a: np.ndarray, b: np.ndarray, ka: int, kb: int, tail_a, tail_b):
    """Leading shapes of ``a`` and ``b`` broadcast; copies only when neither is one row."""
    la, lb = a.shape[: a.ndim - len(tail_a)], b.shape[: b.ndim - len(tail_b)]
    shape = np.broadcast_shapes(la, lb)
    na, nb = a.size // ka, b.size // kb
    if la != lb and na != 1 and nb != 1:
        a = np.broadcast_to(a, shape + tail_a)
        b = np.broadcast_to(b, shape + tail_b)
    return rows(a, ka), rows(b, kb), shape


class RigidTransform:
    """Rigid transformation in 3 dimensions: scipy's ``RigidTransform``, computed by
    versor."""

    def __init__(self, matrix, normalize: bool = True, copy: bool = True):
        matrix = promote(matrix)
        if matrix.ndim < 2 or matrix.shape[-2:] != (4, 4):
            raise ValueError(
                f"Expected `matrix` to have shape (..., 4, 4), got {matrix.shape}.")
        self._single = matrix.ndim == 2
        if self._single:
            matrix = matrix[None]
        if normalize:
            matrix = _normalize(matrix)
        else:
            last_ok = np.all(matrix[..., 3, :] == np.array([0, 0, 0, 1.0]), axis=-1)
            if not np.all(last_ok):
                idx = tuple(int(i[0]) for i in np.nonzero(~last_ok))
                raise ValueError("Expected last row of transformation matrix "
                                 f"{idx} to be exactly [0, 0, 0, 1], got "
                                 f"{matrix[idx + (3, Ellipsis)]}")
            if copy:
                matrix = np.array(matrix, copy=True)
        self._matrix = matrix

    @classmethod
    def _from_raw_matrix(cls, matrix: np.ndarray) -> "RigidTransform":
        tf = cls.__new__(cls)
        tf._single = matrix.ndim == 2
        tf._matrix = matrix[None] if tf._single else matrix
        return tf

    def __repr__(self):
        m = f"{self.as_matrix()!r}".splitlines()
        m[1:] = [" " * 27 + m[i] for i in range(1, len(m))]
        return "RigidTransform.from_matrix(" + "\n".join(m) + ")"

    # ---- constructors -------------------------------------------------------------------
    @staticmethod
    def from_matrix(matrix) -> "RigidTransform":
        return RigidTransform(matrix, normalize=True, copy=True)

    @staticmethod
    def from_rotation(rotation: Rotation) -> "RigidTransform":
        if not isinstance(rotation, Rotation):
            raise TypeError(
                f"Expected `rotation` to be a `Rotation` instance, got {type(rotation)}.")
        rotmat = rotation.as_matrix()
        matrix = np.zeros(rotmat.shape[:-2] + (4, 4))
        matrix[..., :3, :3] = rotmat
        matrix[..., 3, 3] = 1.0
        return RigidTransform._from_raw_matrix(matrix)

    @staticmethod
    def from_translation(translation) -> "RigidTransform":
        translation = promote(translation)
        if translation.ndim == 0 or translation.shape[-1] != 3:
            raise ValueError(
                f"Expected `translation` to have shape (..., 3), got {translation.shape}.")
        matrix = np.zeros(translation.shape[:-1] + (4, 4))
        matrix[...] = np.eye(4)
        matrix[..., :3, 3] = translation
        return RigidTransform._from_raw_matrix(matrix)

    @staticmethod
    def from_components(translation, rotation: Rotation) -> "RigidTransform":
        rotation_tf = RigidTransform.from_rotation(rotation)
        return RigidTransform.from_translation(translation) * rotation_tf

    @staticmethod
    def from_exp_coords(exp_coords) -> "RigidTransform":
        exp_coords = promote(exp_coords)
        if exp_coords.ndim == 0 or exp_coords.shape[-1] != 6:
            raise ValueError(
                f"Expected `exp_coords` to have shape (..., 6), got {exp_coords.shape}.")
        m = _native.rigid_exp(rows(exp_coords, 6))
        return RigidTransform._from_raw_matrix(m.reshape(exp_coords.shape[:-1] + (4, 4)))

    @staticmethod
    def from_dual_quat(dual_quat, *, scalar_first: bool = False) -> "RigidTransform":
        dual_quat = promote(dual_quat)
        if dual_quat.ndim == 0 or dual_quat.shape[-1] != 8:
            raise ValueError(
                f"Expected `dual_quat` to have shape (..., 8), got {dual_quat.shape}.")
        lead = dual_quat.shape[:-1]
        real, dual = dual_quat[..., :4], dual_quat[..., 4:]
        if scalar_first:
            real = np.roll(real, -1, axis=-1)
            dual = np.roll(dual, -1, axis=-1)
        real, dual = _normalize_dual(real, dual)
        rq = rows(real, 4)
        conj = rq * np.array([-1.0, -1.0, -1.0, 1.0])
        t = 2.0 * _native.quat_mul_raw(rows(dual, 4), np.ascontiguousarray(conj))[:, :3]
        rot = _native.quat_to_matrix(rq)
        matrix = np.zeros((rq.shape[0], 4, 4))
        matrix[:, :3, :3] = rot
        matrix[:, :3, 3] = t
        matrix[:, 3, 3] = 1.0
        return RigidTransform._from_raw_matrix(matrix.reshape(lead + (4, 4)))

    @staticmethod
    def identity(num=None, *, shape=None) -> "RigidTransform":
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` and `shape` can be specified.")
        if num is None and shape is None:
            shape = ()
        elif num is not None:
            shape = (num,)
        elif isinstance(shape, int):
            shape = (shape,)
        elif not isinstance(shape, tuple):
            raise ValueError("`shape` must be an int or a tuple of ints or None.")
        return RigidTransform._from_raw_matrix(np.tile(np.eye(4), shape + (1, 1)))

    @staticmethod
    def concatenate(transforms) -> "RigidTransform":
        if isinstance(transforms, RigidTransform):
            return RigidTransform._from_raw_matrix(transforms.as_matrix())
        transforms = list(transforms)
        if not all(isinstance(x, RigidTransform) for x in transforms):
            raise TypeError("input must contain RigidTransform objects only")
        matrix = np.concatenate([np.array(x.as_matrix(), ndmin=3) for x in transforms])
        return RigidTransform._from_raw_matrix(matrix)

    # ---- conversions --------------------------------------------------------------------
    def _out(self, a):
        return a[0] if self._single else a

    def as_matrix(self) -> np.ndarray:
        return self._out(np.array(self._matrix, copy=True))

    def as_components(self):
        return self.translation, self.rotation

    def as_exp_coords(self) -> np.ndarray:
        c = _native.rigid_log(rows(self._matrix, 16))
        return self._out(c.reshape(self._matrix.shape[:-2] + (6,)))

    def as_dual_quat(self, *, scalar_first: bool = False) -> np.ndarray:
        m = rows(self._matrix, 16)
        real = _native.rigid_quat(m)
        pure = np.zeros_like(real)
        pure[:, :3] = m[:, [3, 7, 11]]
        dual = 0.5 * _native.quat_mul_raw(pure, real)
        if scalar_first:
            real = np.roll(real, 1, axis=-1)
            dual = np.roll(dual, 1, axis=-1)
        dq = np.concatenate([real, dual], axis=-1).reshape(self._matrix.shape[:-2] + (8,))
        return self._out(dq)

    # ---- algebra ------------------------------------------------------------------------
    def mean(self, weights=None, axis=None) -> "RigidTransform":
        matrix = self._matrix
        if matrix.shape[0] == 0:
            raise ValueError("Mean of an empty rotation set is undefined.")
        nd = matrix.ndim - 2
        axis = mean_axes(axis, nd, matrix.shape[:-2], "transform")
        quats = _native.rigid_quat(rows(matrix, 16)).reshape(matrix.shape[:-2] + (4,))
        rot = Rotation._from_raw_quat(quats)
        t = matrix[..., :3, 3]
        if weights is None:
            r_mean = rot.mean(axis=axis)
            t_mean = np.mean(t, axis=axis)
        else:
            weights = promote(weights)
            if np.any(weights < 0):
                raise ValueError("`weights` must be non-negative.")
            if weights.shape != matrix.shape[:-2]:
                raise ValueError(
                    "Expected `weights` to match transform shape, got shape "
                    f"{weights.shape} for {matrix.shape[:-2]} transformations.")
            r_mean = rot.mean(weights=weights, axis=axis)
            t_mean = np.sum(t * weights[..., None], axis=axis) / np.sum(
                weights[..., None], axis=axis)
        rm = np.asarray(r_mean.as_matrix()).reshape(t_mean.shape[:-1] + (3, 3))
        out = np.zeros(t_mean.shape[:-1] + (4, 4))
        out[..., :3, :3] = rm
        out[..., :3, 3] = t_mean
        out[..., 3, 3] = 1.0
        if self._single and out.ndim == 3:
            out = out[0]
        return RigidTransform._from_raw_matrix(out)

    def __mul__(self, other):
        if not isinstance(other, RigidTransform):
            return NotImplemented
        a, b = self._matrix, other._matrix
        if not broadcastable(a.shape, b.shape):
            raise ValueError(
                f"Cannot broadcast {a.shape[:-2]} transforms in first to {b.shape[:-2]} "
                "transforms in second object.")
        ra, rb, shape = _broadcast_pair(a, b, 16, 16, (4, 4), (4, 4))
        m = _native.rigid_compose(ra, rb).reshape(shape + (4, 4))
        if self._single and other._single:
            m = m[0]
        return RigidTransform(m, normalize=True, copy=False)

    def __pow__(self, n) -> "RigidTransform":
        if isinstance(n, np.ndarray) or (hasattr(n, "__array__") and not np.isscalar(n)):
            n = np.asarray(n)
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
        n = float(n)
        m = self._matrix
        if n == 0:
            out = np.tile(np.eye(4), m.shape[:-2] + (1, 1))
        elif n == -1:
            out = _native.rigid_inv(rows(m, 16)).reshape(m.shape)
        elif n == 1:
            out = m
        else:
            c = _native.rigid_log(rows(m, 16)) * n
            out = _native.rigid_exp(np.ascontiguousarray(c)).reshape(m.shape)
        return RigidTransform._from_raw_matrix(out[0] if self._single else out)

    def inv(self) -> "RigidTransform":
        m = _native.rigid_inv(rows(self._matrix, 16)).reshape(self._matrix.shape)
        return RigidTransform._from_raw_matrix(m[0] if self._single else m)

    def apply(self, vector, inverse: bool = False) -> np.ndarray:
        vector = promote(vector)
        if vector.ndim == 0 or vector.shape[-1] != 3:
            raise ValueError(f"Expected vector to have shape (..., 3), got {vector.shape}.")
        m = self._matrix
        if not broadcastable(m.shape[:-2], vector.shape[:-1]):
            raise ValueError("operands could not be broadcast together")
        rm, rv, shape = _broadcast_pair(m, vector, 16, 3, (4, 4), (3,))
        out = _native.rigid_apply(rm, rv, bool(inverse)).reshape(shape + (3,))
        if self._single and vector.ndim == 1:
            out = out[0]
        return out

    # ---- components and containers ------------------------------------------------------
    @property
    def rotation(self) -> Rotation:
        if self._single:
            return Rotation.from_matrix(self._matrix[0, :3, :3])
        return Rotation.from_matrix(self._matrix[..., :3, :3])

    @property
    def translation(self) -> np.ndarray:
        if self._single:
            return np.array(self._matrix[0, :3, 3], copy=True)
        return np.array(self._matrix[..., :3, 3], copy=True)

    @property
    def single(self) -> bool:
        return self._single or self._matrix.ndim == 2

    @property
    def shape(self) -> tuple:
        if self._single or self._matrix.ndim == 2:
            return ()
        return self._matrix.shape[:-2]

    def __len__(self) -> int:
        if self.single:
            raise TypeError("Single transform has no len")
        return self._matrix.shape[0]

    def __getitem__(self, indexer) -> "RigidTransform":
        if self.single:
            raise TypeError("Single transform is not subscriptable.")
        if isinstance(indexer, np.ndarray) and indexer.dtype == bool:
            return RigidTransform(self._matrix[indexer], normalize=False)
        if isinstance(indexer, np.ndarray) and indexer.dtype.kind in "iu":
            if self._matrix.shape[0] == 0:
                raise IndexError("cannot take from an empty array")
            return RigidTransform(np.take(self._matrix, indexer, axis=0), normalize=False)
        return RigidTransform(self._matrix[indexer, ...], normalize=False)

    def __setitem__(self, indexer, value: "RigidTransform"):
        if self.single:
            raise TypeError("Single transform is not subscriptable.")
        if not isinstance(value, RigidTransform):
            raise TypeError("value must be a RigidTransform object")
        m = self._matrix.copy()
        if indexer is Ellipsis or (isinstance(indexer, np.ndarray) and indexer.dtype == bool):
            m[indexer] = value.as_matrix()
        else:
            m[indexer, ...] = value.as_matrix()
        self._matrix = m

    def __reduce__(self):
        matrix = self._matrix[0] if self._single else self._matrix
        return (self.__class__.from_matrix, (matrix,))

    def __iter__(self):
        if self._single or self._matrix.ndim == 2:
            raise TypeError("Single transform is not iterable.")
        for i in range(self._matrix.shape[0]):
            yield RigidTransform._from_raw_matrix(self._matrix[i, ...])


def _normalize_dual(real: np.ndarray, dual: np.ndarray):
    """scipy's dual-quaternion normalisation: unit real part (zero becomes the identity),
    dual part scaled alike and made orthogonal to it."""
    norm = np.sqrt(np.sum(real * real, axis=-1, keepdims=True))
    zero = norm == 0.0
    real = np.where(zero, np.array([0.0, 0.0, 0.0, 1.0]), real)
    norm = np.where(zero, 1.0, norm)
    real = real / norm
    dual = dual / norm
    dual = dual - np.sum(real * dual, axis=-1, keepdims=True) * real
    return real, dual
