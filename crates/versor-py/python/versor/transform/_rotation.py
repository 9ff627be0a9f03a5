"""``Rotation`` and ``Slerp`` with scipy 1.17's API over versor's Rust kernels.

The state is scipy's: ``_quat``, a float64 array of shape ``(..., 4)`` (scalar last), with a
single rotation stored as ``(1, 4)`` and flagged ``_single``. Every per-rotation computation is
one call into ``versor._native`` on the flattened ``(N, k)`` rows; this module only checks
arguments, reshapes, and raises scipy's exceptions and warnings.
"""

from __future__ import annotations

import re
import warnings
from collections.abc import Iterable

import numpy as np

from .. import _native
from ._common import (
    broadcastable,
    check_random_state,
    deg2rad,
    mean_axes,
    promote,
    rad2deg,
    rows,
)

_GIMBAL_MESSAGE = (
    "Gimbal lock detected: the middle angle is within 1e-7 of its lock value, where the "
    "first and third angles are not individually well determined. versor's angles still "
    "reproduce the rotation exactly; the third angle is set to zero only at lock itself."
)

_RAD2DEG = 180.0 / np.pi

_SEQ_AXES = "Expected axes from `seq` to be from ['x', 'y', 'z'] or ['X', 'Y', 'Z'], got {}"


# (seq, exact3) -> intrinsic, for the sequences that passed _check_seq.
_CHECKED_SEQS: dict = {}


def _check_seq(seq: str, exact3: bool) -> bool:
    """scipy's checks of an Euler sequence; returns whether it is intrinsic (remembered for
    the valid sequences, at most a few dozen)."""
    if type(seq) is str:
        intrinsic = _CHECKED_SEQS.get((seq, exact3))
        if intrinsic is not None:
            return intrinsic
    if not isinstance(seq, str):
        raise ValueError(f"Expected `seq` to be a string, got {type(seq)}")
    n = len(seq)
    if exact3 and n != 3:
        raise ValueError(f"Expected 3 axes, got {seq}.")
    if n < 1 or n > 3:
        raise ValueError(
            "Expected axis specification to be a non-empty string of up to 3 "
            f"characters, got {seq}"
        )
    intrinsic = re.match(r"^[XYZ]{1,3}$", seq) is not None
    extrinsic = re.match(r"^[xyz]{1,3}$", seq) is not None
    if not (intrinsic or extrinsic):
        raise ValueError(_SEQ_AXES.format(seq))
    if any(seq[i] == seq[i + 1] for i in range(n - 1)):
        raise ValueError(f"Expected consecutive axes to be different, got {seq}")
    if type(seq) is str:
        _CHECKED_SEQS[seq, exact3] = intrinsic
    return intrinsic


def _davenport_order(order) -> bool:
    """scipy's check of a Davenport ``order``; returns whether it is intrinsic."""
    if order in ("e", "extrinsic"):
        return False
    if order in ("i", "intrinsic"):
        return True
    raise ValueError(
        "order should be 'e'/'extrinsic' for extrinsic sequences or 'i'/'intrinsic' for "
        f"intrinsic sequences, got {order}")


def _compose(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Normalised Hamilton products with numpy broadcasting of the leading shapes."""
    shape = np.broadcast_shapes(p.shape, q.shape)
    pn, qn = p.size // 4, q.size // 4
    if not (pn == qn and p.shape == q.shape) and pn != 1 and qn != 1:
        p = np.broadcast_to(p, shape)
        q = np.broadcast_to(q, shape)
    return _native.quat_compose(p, q).reshape(shape)


def _shape_arg(num, shape):
    if num is not None and shape is not None:
        raise ValueError("Only one of `num` or `shape` can be specified.")
    if shape is None:
        return () if num is None else (int(num),)
    if isinstance(shape, (int, np.integer)):
        return (int(shape),)
    if isinstance(shape, tuple) and all(isinstance(s, (int, np.integer)) for s in shape):
        return tuple(int(s) for s in shape)
    raise ValueError("`shape` must be an int or a tuple of ints or None.")


class Rotation:
    """Rotation in 3 dimensions: scipy's ``scipy.spatial.transform.Rotation``, computed by
    versor. See scipy's documentation for every method; the differences are documented in
    the README (Euler angles near gimbal lock are exact here)."""

    def __init__(self, quat, normalize: bool = True, copy: bool = True,
                 scalar_first: bool = False):
        quat = promote(quat)
        if quat.ndim == 0 or quat.shape[-1] != 4:
            raise ValueError(f"Expected `quat` to have shape (..., 4), got {quat.shape}.")
        self._single = quat.ndim == 1
        if self._single:
            quat = quat[None, :]
        if scalar_first:
            quat = np.roll(quat, -1, axis=-1)
        if normalize:
            quat = _native.quat_normalize(quat)
        elif copy:
            quat = np.array(quat, dtype=np.float64, copy=True)
        self._quat = quat

    @classmethod
    def _from_raw_quat(cls, quat: np.ndarray) -> "Rotation":
        rot = cls.__new__(cls)
        rot._single = quat.ndim == 1
        rot._quat = quat[None, :] if rot._single else quat
        return rot

    @staticmethod
    def _wrap(quat: np.ndarray, single: bool) -> "Rotation":
        """A rotation holding ``quat`` (``(1, 4)`` when ``single``) as it is."""
        rot = object.__new__(Rotation)
        rot._quat = quat
        rot._single = single
        return rot

    # ---- constructors -------------------------------------------------------------------
    @staticmethod
    def from_quat(quat, *, scalar_first: bool = False) -> "Rotation":
        return Rotation(quat, normalize=True, scalar_first=scalar_first)

    @staticmethod
    def from_matrix(matrix, *, assume_valid: bool = False) -> "Rotation":
        matrix = promote(matrix)
        if matrix.ndim < 2 or matrix.shape[-2:] != (3, 3):
            raise ValueError(
                f"Expected `matrix` to have shape (..., 3, 3), got {matrix.shape}")
        lead = matrix.shape[:-2]
        quat, bad = _native.matrix_to_quat(matrix, bool(assume_valid))
        if bad >= 0:
            flat = matrix.reshape(-1, 3, 3)
            raise ValueError(
                "Non-positive determinant (left-handed or null coordinate frame) in "
                f"rotation matrix {bad}: {flat[bad]}.")
        return Rotation._from_raw_quat(quat)

    @staticmethod
    def from_rotvec(rotvec, degrees: bool = False) -> "Rotation":
        rotvec = promote(rotvec)
        if rotvec.ndim == 0 or rotvec.shape[-1] != 3:
            raise ValueError(
                f"Expected `rot_vec` to have shape (..., 3), got {rotvec.shape}")
        scale = np.pi / 180.0 if degrees else 1.0
        return Rotation._from_raw_quat(_native.rotvec_to_quat(rotvec, scale))

    @staticmethod
    def from_euler(seq: str, angles, degrees: bool = False) -> "Rotation":
        _check_seq(seq, exact3=False)
        angles = promote(angles)
        k = len(seq)
        if angles.ndim == 0:
            angles = angles[None]
        if angles.shape[-1] != k:
            raise ValueError(
                "Expected last dimension of `angles` to match number of sequence axes "
                f"specified, got {angles.shape[-1]}.")
        scale = np.pi / 180.0 if degrees else 1.0
        return Rotation._from_raw_quat(_native.euler_to_quat(seq, angles, scale))

    @staticmethod
    def from_mrp(mrp) -> "Rotation":
        mrp = promote(mrp)
        if mrp.ndim == 0 or mrp.shape[-1] != 3:
            raise ValueError(f"Expected `mrp` to have shape (..., 3), got {mrp.shape}")
        quat = _native.mrp_to_quat(rows(mrp, 3))
        return Rotation._from_raw_quat(quat.reshape(mrp.shape[:-1] + (4,)))

    @staticmethod
    def from_davenport(axes, order: str, angles, degrees: bool = False) -> "Rotation":
        intrinsic = _davenport_order(order)
        axes = promote(axes)
        if axes.ndim == 0 or axes.shape[-1] != 3:
            raise ValueError("Axes must be vectors of length 3.")
        axes = np.atleast_2d(axes)
        angles = np.atleast_1d(promote(angles))
        k = axes.shape[-2]
        if k < 1 or k > 3:
            raise ValueError(f"Expected up to 3 axes, got {k}")
        if not broadcastable(axes.shape[:-1], angles.shape) or angles.shape[-1] != k:
            raise ValueError(
                f"Expected `angles` to match number of axes, got {angles.shape} angles "
                f"and {axes.shape} axes.")
        if degrees:
            angles = deg2rad(angles)
        shape = np.broadcast_shapes(axes.shape[:-2], angles.shape[:-1])
        ax = axes.reshape(axes.shape[:-2] + (3 * k,))
        n_ax, n_an = ax.size // (3 * k), angles.size // k
        if ax.shape[:-1] != angles.shape[:-1] and n_ax != 1 and n_an != 1:
            ax = np.broadcast_to(ax, shape + (3 * k,))
            angles = np.broadcast_to(angles, shape + (k,))
        if n_an == 0:
            ax = ax.reshape(-1, 3 * k)[:1]
        quat = _native.davenport_to_quat(rows(ax, 3 * k), intrinsic, rows(angles, k))
        return Rotation._from_raw_quat(quat.reshape(shape + (4,)))

    # ---- conversions --------------------------------------------------------------------
    def _out(self, a):
        return a[0] if self._single else a

    def as_quat(self, canonical: bool = False, *, scalar_first: bool = False) -> np.ndarray:
        q = self._quat
        if canonical:
            mask = q[..., 3] < 0
            zw = q[..., 3] == 0
            mask |= zw & (q[..., 0] < 0)
            zwx = zw & (q[..., 0] == 0)
            mask |= zwx & (q[..., 1] < 0)
            mask |= zwx & (q[..., 1] == 0) & (q[..., 2] < 0)
            q = np.where(mask[..., None], -q, q)
        else:
            q = q.copy()
        if scalar_first:
            q = np.roll(q, 1, axis=-1)
        return self._out(q)

    def as_matrix(self) -> np.ndarray:
        m = _native.quat_to_matrix(self._quat)
        return m[0] if self._single else m

    def as_rotvec(self, degrees: bool = False) -> np.ndarray:
        r = _native.quat_to_rotvec(self._quat, _RAD2DEG if degrees else 1.0)
        return r[0] if self._single else r

    def as_euler(self, seq: str, degrees: bool = False, *,
                 suppress_warnings: bool = False) -> np.ndarray:
        _check_seq(seq, True)
        angles, locked = _native.quat_to_euler(self._quat, seq, _RAD2DEG if degrees else 1.0)
        if locked and not suppress_warnings:
            warnings.warn(_GIMBAL_MESSAGE, UserWarning, stacklevel=2)
        return angles[0] if self._single else angles

    def as_mrp(self) -> np.ndarray:
        p = _native.quat_to_mrp(rows(self._quat, 4))
        return self._out(p.reshape(self._quat.shape[:-1] + (3,)))

    def as_davenport(self, axes, order: str, degrees: bool = False, *,
                     suppress_warnings: bool = False) -> np.ndarray:
        intrinsic = _davenport_order(order)
        axes = promote(axes)
        if axes.ndim < 2 or axes.shape[-2] != 3:
            raise ValueError(f"Expected 3 axes, got {axes.shape}.")
        if axes.shape[-1] != 3:
            raise ValueError("Axes must be vectors of length 3.")
        q = self._quat if not self._single else self._quat[0]
        if not broadcastable(axes.shape[:-2], q.shape[:-1]):
            raise ValueError(
                f"Expected `axes` to match number of rotations, got {axes.shape} axes "
                f"and {q.shape} rotations.")
        shape = np.broadcast_shapes(axes.shape[:-2], q.shape[:-1])
        ax = axes.reshape(axes.shape[:-2] + (9,))
        n_ax, n_q = ax.size // 9, q.size // 4
        if ax.shape[:-1] != q.shape[:-1] and n_ax != 1 and n_q != 1:
            ax = np.broadcast_to(ax, shape + (9,))
            q = np.broadcast_to(q, shape + (4,))
        if n_q == 0:
            ax = ax.reshape(-1, 9)[:1]
        angles, locked = _native.quat_to_davenport(rows(q, 4), rows(ax, 9), intrinsic)
        if locked and not suppress_warnings:
            warnings.warn(_GIMBAL_MESSAGE, UserWarning, stacklevel=2)
        if degrees:
            angles = rad2deg(angles)
        return angles.reshape(shape + (3,))

    # ---- algebra ------------------------------------------------------------------------
    @staticmethod
    def concatenate(rotations) -> "Rotation":
        if isinstance(rotations, Rotation):
            return Rotation(rotations.as_quat(), normalize=False, copy=True)
        rotations = list(rotations)
        if not all(isinstance(x, Rotation) for x in rotations):
            raise TypeError("input must contain Rotation objects only")
        quats = np.concatenate([np.atleast_2d(x.as_quat()) for x in rotations])
        return Rotation._from_raw_quat(quats)

    def apply(self, vectors, inverse: bool = False) -> np.ndarray:
        vectors = promote(vectors)
        q = self._quat
        nd = vectors.ndim
        if q.ndim == 2 and (nd == 1 or nd == 2) and vectors.shape[-1] == 3:
            nq, nv = q.shape[0], vectors.shape[0] if nd == 2 else 1
            if nq == nv or nq == 1 or nv == 1:
                # (N, 3): the shape of the longer operand.
                out = _native.quat_apply(q, vectors, bool(inverse))
                return out[0] if self._single and nd == 1 else out
        single_vector = vectors.ndim == 1
        if vectors.ndim == 0 or vectors.shape[-1] != 3:
            raise ValueError(f"Expected input of shape (..., 3), got {vectors.shape}.")
        v = np.atleast_2d(vectors)
        q = self._quat
        qs, vs = q.shape[:-1], v.shape[:-1]
        if not broadcastable(qs, vs):
            raise ValueError(f"Cannot broadcast {qs} rotations to {vs} vectors.")
        shape = np.broadcast_shapes(qs, vs)
        nq, nv = q.size // 4, v.size // 3
        if not (qs == vs) and nq != 1 and nv != 1:
            q = np.broadcast_to(q, shape + (4,))
            v = np.broadcast_to(v, shape + (3,))
        out = _native.quat_apply(q, v, bool(inverse))
        out = out.reshape(shape + (3,))
        if self._single and single_vector:
            return out[0]
        return out

    def __mul__(self, other):
        if not isinstance(other, Rotation):
            return NotImplemented
        p, q = self._quat, other._quat
        if p.ndim == 2 and q.ndim == 2:
            pn, qn = p.shape[0], q.shape[0]
            if pn == qn or pn == 1 or qn == 1:
                # (N, 4): the shape of the longer operand.
                return Rotation._wrap(_native.quat_compose(p, q),
                                      self._single and other._single)
        if not broadcastable(self._quat.shape, other._quat.shape):
            raise ValueError(
                f"Cannot broadcast {self._quat.shape[:-1]} rotations in first to "
                f"{other._quat.shape[:-1]} rotations in second object.")
        return Rotation._wrap(_compose(self._quat, other._quat),
                              self._single and other._single)

    def __pow__(self, n, modulus=None) -> "Rotation":
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if isinstance(n, np.ndarray) or hasattr(n, "__array__") and not np.isscalar(n):
            n = np.asarray(n)
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
        n = float(n)
        q = self._quat
        if n == 0:
            quat = np.zeros_like(q)
            quat[..., 3] = 1.0
        elif n == -1:
            quat = _native.quat_inv(q)
        elif n == 1:
            quat = q.copy()
        else:
            quat = _native.quat_pow(rows(q, 4), n).reshape(q.shape)
        return Rotation._from_raw_quat(quat[0] if self._single else quat)

    def inv(self) -> "Rotation":
        return Rotation._wrap(_native.quat_inv(self._quat), self._single)

    def magnitude(self):
        m = _native.quat_magnitude(self._quat)
        return m[0] if self._single else m

    def approx_equal(self, other: "Rotation", atol=None, degrees: bool = False):
        if atol is None:
            if degrees:
                warnings.warn("atol must be set to use the degrees flag, defaulting to "
                              "1e-8 radians.", stacklevel=2)
            atol = 1e-8
        elif degrees:
            atol = deg2rad(atol)
        p, q = self._quat, other._quat
        if not broadcastable(p.shape, q.shape):
            raise ValueError(
                "Expected broadcastable shapes in both rotations, got "
                f"{p.shape[:-1]} rotations in first and {q.shape[:-1]} rotations in second "
                "object.")
        shape = np.broadcast_shapes(p.shape, q.shape)[:-1]
        pn, qn = p.size // 4, q.size // 4
        if p.shape != q.shape and pn != 1 and qn != 1:
            p = np.broadcast_to(p, shape + (4,))
            q = np.broadcast_to(q, shape + (4,))
        angles = _native.quat_angle_between(rows(p, 4), rows(q, 4)).reshape(shape)
        result = angles < atol
        if self._single and other._single:
            return result[0]
        return result

    def mean(self, weights=None, axis=None) -> "Rotation":
        q = self._quat
        if weights is None and axis is None and q.ndim == 2 and q.shape[0] > 0:
            return Rotation._wrap(_native.quat_mean(q, 1, None), True)
        if q.size == 0:
            # Any empty stack, (0,) or (2, 0): scipy refuses them all.
            raise ValueError("Mean of an empty rotation set is undefined.")
        nd = q.ndim - 1
        axis = mean_axes(axis, nd, q.shape[:-1], "rotation")
        all_axes = tuple(range(nd))
        w = None
        if weights is not None:
            w = promote(weights)
            if q.ndim == 2 and w.ndim != 1:
                raise ValueError(
                    f"Expected `weights` to be 1 dimensional, got {w.shape}.")
            if q.ndim == 2 and w.shape[0] != q.shape[0]:
                # scipy's 2-D path does not broadcast a single weight.
                raise ValueError(
                    "Expected `weights` to have number of values equal to number of "
                    f"rotations, got {w.shape[0]} values and {q.shape[0]} rotations.")
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
            if not broadcastable(q.shape[:-1], w.shape):
                raise ValueError(
                    "Expected `weights` to be broadcastable to rotation shape, got shape "
                    f"{w.shape} for {q.shape[:-1]} rotations.")
            w = np.broadcast_to(w, q.shape[:-1])
        keep = tuple(i for i in all_axes if i not in axis)
        order = keep + axis
        qm = np.moveaxis(q, order + (nd,), all_axes + (nd,))
        kshape = tuple(q.shape[i] for i in keep)
        groups = int(np.prod(kshape, dtype=np.int64))
        wr = None
        if w is not None:
            wr = np.ascontiguousarray(np.moveaxis(w, order, all_axes).reshape(-1))
        out = _native.quat_mean(rows(qm, 4), groups, wr).reshape(kshape + (4,))
        if self._single:
            out = out.reshape(4)
        return Rotation._from_raw_quat(out)

    def reduce(self, left=None, right=None, return_indices: bool = False):
        identity = np.array([[0.0, 0.0, 0.0, 1.0]])
        lq = identity if left is None else rows(left._quat, 4)
        rq = identity if right is None else rows(right._quat, 4)
        if lq.shape[0] == 0 or rq.shape[0] == 0:
            raise ValueError("`left` and `right` must not be empty.")
        q = self._quat
        if not (np.all(np.isfinite(lq)) and np.all(np.isfinite(rq))):
            # As scipy: a NaN group element makes every product's comparison NaN.
            lq = rq = np.full((1, 4), np.nan)
        reduced, li, ri = _native.quat_reduce(rows(q, 4), lq, rq)
        reduced = reduced.reshape(q.shape)
        li, ri = li.reshape(q.shape[:-1]), ri.reshape(q.shape[:-1])
        rot = Rotation._from_raw_quat(reduced[0] if self._single else reduced)
        if return_indices:
            return (rot, li if left is not None else None,
                    ri if right is not None else None)
        return rot

    @classmethod
    def create_group(cls, group: str, axis: str = "Z") -> "Rotation":
        if not isinstance(group, str):
            raise ValueError("`group` argument must be a string")
        if not isinstance(axis, str) or axis not in ("x", "y", "z", "X", "Y", "Z"):
            raise ValueError("`axis` must be one of x, y, z, X, Y, Z")
        names = "`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'"
        kind, rest = group[:1], group[1:]
        if kind in ("I", "O", "T") and rest == "":
            n = 1
        elif kind in ("C", "D") and rest.isascii() and rest.isdigit():
            n = int(rest)
            if n == 0:
                raise ValueError("Group order must be positive")
        else:
            raise ValueError(names)
        if n > 2**31:
            raise ValueError("Group order is too large.")
        quat = _native.group_elements(kind, n, "xyz".index(axis.lower()))
        return Rotation._from_raw_quat(quat)

    @staticmethod
    def align_vectors(a, b, weights=None, return_sensitivity: bool = False):
        a_o, b_o = promote(a), promote(b)
        a2, b2 = np.atleast_2d(a_o), np.atleast_2d(b_o)
        if a2.shape[-1] != 3:
            raise ValueError(
                f"Expected input `a` to have shape (3,) or (N, 3), got {a_o.shape}")
        if b2.shape[-1] != 3:
            raise ValueError(
                f"Expected input `b` to have shape (3,) or (N, 3), got {b_o.shape}")
        if a2.shape != b2.shape:
            raise ValueError(
                "Expected inputs `a` and `b` to have same shapes, got "
                f"{a_o.shape} and {b_o.shape} respectively.")
        if a2.ndim > 2:
            raise ValueError(
                "Expected inputs `a` and `b` to have shape (3,) or (N, 3), got "
                f"{a_o.shape} and {b_o.shape} respectively.")
        n = a2.shape[0]
        w = None
        if weights is not None:
            w = promote(weights)
            if w.ndim != 1:
                raise ValueError(
                    f"Expected `weights` to be 1 dimensional, got shape {w.shape}.")
            if n > 1 and w.shape[0] != n:
                raise ValueError(
                    "Expected `weights` to have number of values equal to number of "
                    f"input vectors, got {w.shape[0]} values and {n} vectors.")
            if np.any(w < 0):
                raise ValueError("`weights` may not contain negative values")
        n_inf = 1 if n == 1 else (0 if w is None else int(np.sum(w == np.inf)))
        if n_inf > 1:
            raise ValueError("Only one infinite weight is allowed")
        if n_inf == 1 and return_sensitivity:
            raise ValueError("Cannot return sensitivity matrix with an infinite weight "
                             "or one vector pair")
        if n_inf:
            p = 0 if n == 1 else int(np.argmax(w == np.inf))
            if np.linalg.norm(a2[p]) == 0 or np.linalg.norm(b2[p]) == 0:
                raise ValueError("Cannot align zero length primary vectors")
        non_finite = "Found non-finite values in `a`, `b` or `weights`."
        if w is not None and np.any(np.isnan(w)):
            raise ValueError(non_finite)
        if n == 0:
            if return_sensitivity:
                return Rotation.identity(), np.float64(0.0), np.full((3, 3), np.nan)
            return Rotation.identity(), np.float64(0.0)
        if w is not None:
            w = np.ascontiguousarray(np.broadcast_to(w, (n,)), dtype=np.float64)
        a2, b2 = rows(a2, 3), rows(b2, 3)
        if w is not None and not return_sensitivity and not np.any(w):
            # All weights zero, which scipy allows (the library refuses them): one pair is
            # still the shortest arc, more pairs give the identity; the residual is zero.
            if n == 1:
                q, _ = _native.align_vectors(a2, b2, None)
                return Rotation._from_raw_quat(q), np.float64(0.0)
            return Rotation.identity(), np.float64(0.0)
        try:
            # versor refuses non-finite a and b itself; scipy's message for them is made
            # here, only when it did (a pass over the data saved on good input).
            if return_sensitivity:
                q, rssd, sens = _native.align_vectors_sensitivity(a2, b2, w)
                return Rotation._from_raw_quat(q), np.float64(rssd), sens
            q, rssd = _native.align_vectors(a2, b2, w)
        except ValueError:
            if not (np.all(np.isfinite(a2)) and np.all(np.isfinite(b2))):
                raise ValueError(non_finite) from None
            raise
        return Rotation._from_raw_quat(q), np.float64(rssd)

    # ---- containers ---------------------------------------------------------------------
    def __getitem__(self, indexer) -> "Rotation":
        if self._single or self._quat.ndim == 1:
            raise TypeError("Single rotation is not subscriptable.")
        if isinstance(indexer, np.ndarray) and indexer.dtype.kind in "iu":
            if self._quat.shape[0] == 0:
                raise IndexError("cannot do a non-empty take from an empty axes.")
            return Rotation(np.take(self._quat, indexer, axis=0), normalize=False)
        if isinstance(indexer, tuple):
            q = self._quat[indexer + (Ellipsis,)] if Ellipsis not in indexer \
                else self._quat[indexer]
        else:
            q = self._quat[indexer, ...]
        return Rotation(q, normalize=False)

    def __setitem__(self, indexer, value: "Rotation"):
        if self._single or self._quat.ndim == 1:
            raise TypeError("Single rotation is not subscriptable.")
        if not isinstance(value, Rotation):
            raise TypeError("value must be a Rotation object")
        quat = self._quat.copy()
        quat[indexer, ...] = value.as_quat()
        self._quat = quat

    @staticmethod
    def identity(num=None, *, shape=None) -> "Rotation":
        shape = _shape_arg(num, shape)
        q = np.zeros(shape + (4,))
        q[..., 3] = 1.0
        return Rotation._from_raw_quat(q)

    @staticmethod
    def random(*args, **kwargs) -> "Rotation":
        if len(args) > 2:
            raise TypeError(
                f"random() takes from 0 to 2 positional arguments but {len(args)} were "
                "given")
        known = {"num", "rng", "random_state", "shape"}
        for k in kwargs:
            if k not in known:
                raise TypeError(f"random() got an unexpected keyword argument '{k}'")
        num = args[0] if args else kwargs.get("num")
        if "rng" in kwargs and "random_state" in kwargs:
            raise TypeError("random() got arguments for both `random_state` and `rng`")
        if "rng" in kwargs:
            gen = np.random.default_rng(kwargs["rng"])
        elif "random_state" in kwargs:
            gen = check_random_state(kwargs["random_state"])
        elif len(args) == 2:
            gen = check_random_state(args[1])
        else:
            gen = check_random_state(None)
        shape = _shape_arg(num, kwargs.get("shape"))
        sample = gen.normal(size=shape + (4,))
        return Rotation(sample, normalize=True, copy=False)

    def __getstate__(self):
        return self._quat, self._single

    def __setstate__(self, state):
        quat, single = state
        self._quat = np.array(quat, dtype=np.float64, copy=True)
        self._single = single

    @property
    def single(self) -> bool:
        return self._single or self._quat.ndim == 1

    @property
    def shape(self) -> tuple:
        return () if self._single else self._quat.shape[:-1]

    def __bool__(self) -> bool:
        return True

    def __len__(self) -> int:
        if self._single or self._quat.ndim == 1:
            raise TypeError("Single rotation has no len().")
        return self._quat.shape[0]

    def __iter__(self):
        if self._single or self._quat.ndim == 1:
            raise TypeError("Single rotation is not iterable.")
        for i in range(self._quat.shape[0]):
            yield Rotation(self._quat[i, ...], normalize=False, copy=False)

    def __repr__(self) -> str:
        m = f"{self.as_matrix()!r}".splitlines()
        m[1:] = [" " * 21 + m[i] for i in range(1, len(m))]
        return "Rotation.from_matrix(" + "\n".join(m) + ")"


class Slerp:
    """Spherical linear interpolation of rotations: scipy's ``Slerp``, evaluated by versor's
    ``Quat::slerp`` (shorter arc, scipy's sign)."""

    def __init__(self, times, rotations: Rotation):
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single or len(rotations) <= 1:
            raise ValueError("`rotations` must be a sequence of at least 2 rotations.")
        q = rotations.as_quat()
        if q.ndim > 2:
            raise ValueError(
                "Rotations with more than 1 leading dimension are not supported.")
        times = np.asarray(times, dtype=np.float64)
        if times.ndim != 1:
            raise ValueError("Expected times to be specified in a 1 dimensional array, got "
                             f"{times.ndim} dimensions.")
        if times.shape[0] != len(rotations):
            raise ValueError(
                "Expected number of rotations to be equal to number of timestamps given, "
                f"got {len(rotations)} rotations and {times.shape[0]} timestamps.")
        self.times = times
        self.timedelta = np.diff(times)
        if np.any(self.timedelta <= 0):
            raise ValueError("Times must be in strictly increasing order.")
        self.rotations = rotations[:-1]
        self.rotvecs = (self.rotations.inv() * rotations[1:]).as_rotvec()
        self._keys = np.ascontiguousarray(q)

    def __call__(self, times) -> Rotation:
        t = np.asarray(times, dtype=np.float64)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = t.ndim == 0
        t = np.ascontiguousarray(np.atleast_1d(t))
        lo, hi = self.times[0], self.times[-1]
        if not np.all((t >= lo) & (t <= hi)):
            raise ValueError(f"Interpolation times must be within the range [{lo}, {hi}], "
                             "both inclusive.")
        q = _native.slerp_eval(self._keys, np.ascontiguousarray(self.times), t)
        return Rotation._from_raw_quat(q[0] if single else q)
