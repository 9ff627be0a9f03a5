"""Differential test: versor.transform against scipy.spatial.transform on generated input.

hypothesis generates arrays (shapes including empty and N-D stacks; values including huge,
tiny, subnormal, signed zeros, NaN and infinities), Euler and Davenport sequences (valid and
not), wrong dtypes and wrong shapes, and each test calls the same constructor or method of
``Rotation``, ``Slerp``, ``RotationSpline`` and ``RigidTransform`` in both packages. They must
agree: both raise an exception of the same type, or both return results that match (rotations
and transforms compared as matrices, within ``TOL`` elementwise; arrays within ``TOL`` relative
to their size, with NaN where scipy has NaN).

The differences the project keeps on purpose are the ones ``test_bad_input.py`` lists, and
are checked here the same way: non-numeric input (complex, strings, object arrays), which scipy
casts (dropping imaginary parts, parsing strings) or fails on in some internal step, versor
refuses up front with ``TypeError`` or ``ValueError``; a matrix with an infinite element is
not given to scipy at all (its SVD does not return), versor raises ``ValueError``. An
exception of a subclass of scipy's type counts as the same type. Beyond those, this test found
where scipy itself is inconsistent or loses the result, and versor is checked for the better
answer there (``scipy_lost``):

- finite input whose result scipy returns as NaN because an intermediate overflowed (a
  rotation vector of 1e308): versor returns a finite rotation;
- NaN quaternions in a stack of three or more dimensions, which scipy's N-D path lets through
  as NaN rotations while its 2-D path refuses them: versor refuses them in every shape
  (``ValueError``);
- a matrix so ill-conditioned (condition number above 1e8) that its nearest rotation is not
  determined by the rounded input: versor returns a rotation, not necessarily scipy's;
- Davenport axes that are zero or not finite, for which scipy returns NaN angles: versor
  refuses the axes (``ValueError``), as ``test_bad_input.py`` checks;
- NaN or infinite input for which scipy returns NaN: versor may refuse it (``ValueError``), as
  its library refuses non-finite input with ``Error::NonFinite``;
- finite input on which scipy's SVD or eigensolver does not converge (``LinAlgError``, vectors
  of 1e308): versor's answer must be a rotation;
- empty keyframes or vector sets, where scipy fails in an internal step (``IndexError``):
  versor raises ``ValueError``;
- NaN or infinite times at which a ``Slerp`` or ``RotationSpline`` is evaluated, for which
  scipy returns NaN rates or fails on a zero quaternion: versor raises ``ValueError``;
- key times for a ``RotationSpline`` with a gap whose cube overflows or is subnormal (1e308,
  5e-324): versor refuses them (``ValueError``), scipy fits a spline whose values are not
  finite;
- Davenport axes whose squared norm overflows (1e167): scipy normalises them to zero and
  passes its perpendicularity test, versor decides on the exactly normalised axes;
- a set of rotations whose chordal mean is not unique (the largest eigenvalue of
  ``sum w q q^T`` not simple): versor's mean must attain the maximum, not equal scipy's.

A known issue this test found and that is left open (``test_from_quat_with_overflowing_norm``,
a strict xfail): a quaternion with components above about 1e154, whose squared norm overflows,
becomes the zero quaternion (or NaN) in both packages' ``from_quat`` (scipy's formula
``q / |q|``, which versor reproduces), and versor's ``Slerp`` then accepts that "rotation"
where scipy's refuses it. The generated quaternions skip such rows, and the keyframe
strategies stay below that size (``KEY``).

Derandomised with a fixed example budget per test (``@settings(derandomize=True, ...)``), so a
run is reproducible and the whole file stays under a minute.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import scipy.spatial.transform as sst
from hypothesis import HealthCheck, Phase, given, note, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import versor.transform as vt

# Generating the wrong dtypes (float32 from 1e308, complex to float) warns; that is the point.
pytestmark = pytest.mark.filterwarnings("ignore::RuntimeWarning", "ignore::numpy.exceptions.ComplexWarning")

TOL = 1e-12
SETTINGS = settings(
    derandomize=True,
    max_examples=150,
    deadline=None,
    database=None,
    # No shrinking: a failure is reported as found, so a failing run stays as short as a
    # passing one.
    phases=(Phase.explicit, Phase.generate),
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)

# Values: the ordinary range, plus the edges where algorithms overflow, underflow or divide.
SPECIAL = [0.0, -0.0, 1.0, -1.0, 0.5, 1e308, -1e308, 1e-308, 5e-324, -5e-324, 1e-170, 1e170,
           np.pi, -np.pi, np.pi / 2, np.nan, np.inf, -np.inf]
ORDINARY = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False, width=64)
ANY = st.one_of(ORDINARY, st.sampled_from(SPECIAL), st.floats(width=64))
FINITE = st.one_of(ORDINARY, st.sampled_from([x for x in SPECIAL if np.isfinite(x)]))
# Keyframe quaternions: no component so large that the squared norm overflows, where both
# packages' from_quat return the zero quaternion (reported; see the module docs).
KEY = st.one_of(ORDINARY, st.sampled_from([0.0, -0.0, 1e-308, 5e-324, 1e-170, 1e150, -1e150]))

EULER = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
EULER = EULER + [s.upper() for s in EULER]
BAD_SEQ = ["", "x", "xy", "xyzx", "xxy", "xYz", "abc", "XyZ", "yy", "zzz", "x y"]


def stack_shapes(min_dims=0, max_dims=2):
    """Leading (stack) shapes: scalar, empty, one and two dimensions."""
    return hnp.array_shapes(min_dims=min_dims, max_dims=max_dims, min_side=0, max_side=3)


def arrays(tail: tuple, elements=ANY, min_dims=0):
    return stack_shapes(min_dims=min_dims).flatmap(
        lambda s: hnp.arrays(np.float64, s + tail, elements=elements))


def maybe_wrong(a):
    """The array, or the same data as a wrong dtype / wrong shape / a list."""
    return st.sampled_from(["as is", "as is", "as is", "int", "float32", "complex", "str",
                            "object", "list", "drop", "extra"]).map(lambda how: wrong(a, how))


def wrong(a, how):
    if how == "int":
        return np.nan_to_num(a, nan=0, posinf=7, neginf=-7).clip(-1e9, 1e9).astype(np.int64)
    if how == "float32":
        return a.astype(np.float32)
    if how == "complex":
        return a.astype(np.complex128)
    if how == "str":
        return a.astype(str)
    if how == "object":
        return a.astype(object)
    if how == "list":
        return a.tolist()
    if how == "drop":
        return a[..., :-1]
    if how == "extra":
        return np.concatenate([a, np.ones(a.shape[:-1] + (1,))], axis=-1) if a.ndim else a
    return a


def outcome(module, call):
    """``call(module)``'s result, or the exception it raised."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with np.errstate(all="ignore"):
            try:
                return call(module)
            except Exception as e:  # noqa: BLE001 - the type is what is compared
                return e


def as_array(x):
    if isinstance(x, (vt.Rotation, sst.Rotation, vt.RigidTransform, sst.RigidTransform)):
        return np.asarray(x.as_matrix())
    return np.asarray(x)


def loose(x) -> bool:
    """Non-numeric input, which versor refuses and scipy casts (see the module docs)."""
    return not isinstance(x, (int, float)) and np.asarray(x).dtype.kind in "cUSO"


def assert_same(got, want, what="", scale=1.0):
    """Both exceptions of one type (or a subclass), or matching results: within ``TOL`` of the
    largest of the result's magnitude and ``scale`` (the inputs' magnitude, where the result
    is a difference of them and can cancel to rounding noise)."""
    if isinstance(want, Exception) or isinstance(got, Exception):
        assert isinstance(got, type(want)) or isinstance(want, type(got)), (
            f"{what}: versor {type(got).__name__}({got}) vs scipy {type(want).__name__}({want})")
        return
    if isinstance(want, tuple):
        assert isinstance(got, tuple) and len(got) == len(want), (what, got, want)
        for g, w in zip(got, want):
            assert_same(g, w, what, scale)
        return
    if isinstance(want, (sst.Slerp, sst.RotationSpline)):
        assert type(got).__name__ == type(want).__name__, (what, got, want)
        return
    g, w = as_array(got), as_array(want)
    assert g.shape == w.shape, f"{what}: shape {g.shape} vs scipy {w.shape}"
    if w.dtype.kind == "b" or g.dtype.kind == "b":
        assert np.array_equal(g, w), f"{what}: {g} vs scipy {w}"
        return
    nan = np.isnan(w)
    # Where scipy has NaN versor has NaN; versor may make the whole row (last axis) NaN where
    # scipy leaves some of its elements finite (versor's all-NaN poison for a non-finite input).
    row_nan = np.broadcast_to(nan.any(axis=-1, keepdims=True), nan.shape) if w.ndim else nan
    assert np.all(np.isnan(g)[nan]) and not np.any(np.isnan(g) & ~row_nan), (
        f"{what}: NaN at other places:\n{g}\nscipy:\n{w}")
    fin = ~np.isnan(g)
    if fin.any():
        scale = max(1.0, scale, float(np.max(np.abs(w[fin][np.isfinite(w[fin])]), initial=0.0)))
        diff = np.abs(np.where(np.isinf(w[fin]) & (g[fin] == w[fin]), 0.0, g[fin] - w[fin]))
        assert np.all(diff <= TOL * scale), (
            f"{what}: max difference {np.max(diff):.3g}\nversor:\n{g}\nscipy:\n{w}")


def is_rotation(x) -> bool:
    """A finite rotation (or stack of them) of either package."""
    if not isinstance(x, (vt.Rotation, sst.Rotation)):
        return False
    m = np.asarray(x.as_matrix()).reshape(-1, 3, 3)
    if not np.all(np.isfinite(m)):
        return False
    err = np.abs(np.einsum("nji,njk->nik", m, m) - np.eye(3))
    return bool(np.all(err < 1e-12) and np.all(np.abs(np.linalg.det(m) - 1) < 1e-12))


def finite_input(inputs) -> bool:
    try:
        return all(np.all(np.isfinite(np.asarray(x, dtype=float))) for x in inputs)
    except (TypeError, ValueError):
        return False


def scipy_lost(got, want, inputs) -> bool:
    """Whether this is one of the cases of the module docs where scipy loses the result and
    versor gives the better answer; asserts versor's answer then, and compares the rest."""
    if isinstance(want, sst.Rotation) and isinstance(got, vt.Rotation) and len(inputs) == 1 \
            and not loose(inputs[0]):
        x = np.asarray(inputs[0], dtype=float)
        wm, gm = np.asarray(want.as_matrix()), np.asarray(got.as_matrix())
        lead = wm.shape[:-2]
        if gm.shape != wm.shape or x.shape[:len(lead)] != lead:
            return False
        tail = tuple(range(len(lead), x.ndim))
        lost = np.isnan(wm).any(axis=(-2, -1)) & np.isfinite(x).all(axis=tail)
        if not lost.any():
            return False
        # Rows of finite input that scipy returns as NaN: versor's must be finite rotations.
        assert np.all(np.isfinite(gm[lost])), f"versor: NaN for finite input {x[lost]}"
        assert_same(gm[~lost], wm[~lost], "the other rows")
        return True
    if isinstance(want, IndexError):
        assert isinstance(got, ValueError), f"scipy {want!r}, versor {got!r}"
        return True
    if isinstance(want, np.linalg.LinAlgError) and finite_input(inputs):
        # scipy's SVD or eigensolver gave up on finite input (1e308): versor's answer must
        # be a rotation, or a ValueError.
        r = got[0] if isinstance(got, tuple) else got
        assert isinstance(got, ValueError) or is_rotation(r), repr(got)
        return True
    if isinstance(got, ValueError) and inputs and not any(loose(x) for x in inputs) \
            and not finite_input(inputs) and has_nan(want):
        return True  # NaN or inf input: scipy returns NaN, versor refuses it
    return False


def has_nan(x) -> bool:
    if isinstance(x, tuple):
        return any(has_nan(y) for y in x)
    if isinstance(x, Exception):
        return False
    try:
        return bool(np.isnan(as_array(x)).any())
    except TypeError:
        return False


def both(call, what="", *inputs):
    """Runs ``call`` in both packages and compares; with non-numeric ``inputs`` versor must
    refuse them (``TypeError`` or ``ValueError``) and scipy is not asked."""
    for x in inputs:
        note(f"{what} input: {np.asarray(x).dtype} {np.asarray(x).shape} {x!r}")
    if any(loose(x) for x in inputs):
        got = outcome(vt, call)
        assert isinstance(got, (TypeError, ValueError)), f"{what}: versor accepted {got!r}"
        return got, got
    got, want = outcome(vt, call), outcome(sst, call)
    if not scipy_lost(got, want, inputs):
        assert_same(got, want, what)
    return got, want


def rotation_pair(call, *inputs):
    """Builds a rotation in both packages; None if either raised (after checking types)."""
    got, want = both(call, "constructor", *inputs)
    if isinstance(want, Exception) or isinstance(got, Exception):
        return None
    return got, want


def ill_conditioned(m) -> bool:
    """A finite matrix whose nearest rotation the rounded input does not determine (its two
    smallest singular values nearly equal relative to the largest, or one of them lost)."""
    a = np.asarray(m, dtype=float)
    if a.shape[-2:] != (3, 3) or not np.all(np.isfinite(a)) or a.size == 0:
        return False
    with np.errstate(all="ignore"):
        big = np.max(np.abs(a), axis=(-2, -1), keepdims=True)
        big = np.where(big > 0, big, 1.0)
        c = np.linalg.cond(a / big)
    return bool(np.any(~np.isfinite(c) | (c > 1e8)))


def infinite_matrix(m) -> bool:
    """A matrix input scipy's from_matrix cannot take (its SVD does not return on inf):
    versor must refuse it with ValueError."""
    if loose(m):
        return False
    a = np.asarray(m, dtype=float)
    if np.isinf(a).any():
        got = outcome(vt, lambda mod: mod.Rotation.from_matrix(a) if a.shape[-1] == 3
                      else mod.RigidTransform.from_matrix(a))
        assert isinstance(got, ValueError), f"versor accepted an infinite matrix: {got!r}"
        return True
    return False


def finite_unit_quats(min_dims=0):
    return arrays((4,), FINITE, min_dims).filter(
        lambda q: np.all(np.linalg.norm(q, axis=-1) > 1e-100)
        and np.all(np.isfinite(np.linalg.norm(q, axis=-1))))


def overflowing_norm(q) -> bool:
    """Finite quaternion rows whose squared norm overflows (components above about 1e154)."""
    a = np.asarray(q, dtype=float)
    if a.ndim == 0 or a.shape[-1] != 4:
        return False
    with np.errstate(all="ignore"):
        return bool(np.any(np.isfinite(a).all(axis=-1) & ~np.isfinite(np.sum(a * a, axis=-1))))


# --- Rotation constructors and conversions ---------------------------------------------------


@pytest.mark.xfail(strict=True, reason="found by this test, not fixed: a quaternion whose "
                   "squared norm overflows becomes the zero quaternion (scipy: the same)")
def test_from_quat_with_overflowing_norm():
    q = vt.Rotation.from_quat([1e308, 0.0, 0.0, 1e308]).as_quat()
    np.testing.assert_allclose(q, [np.sqrt(0.5), 0.0, 0.0, np.sqrt(0.5)], atol=1e-15)


@SETTINGS
@given(q=arrays((4,)).flatmap(maybe_wrong), scalar_first=st.booleans())
def test_from_quat_and_every_output(q, scalar_first):
    if not loose(q) and overflowing_norm(q):
        return  # a known issue of both packages: test_from_quat_with_overflowing_norm
    if not loose(q) and np.ndim(q) >= 3 and np.isnan(np.asarray(q, dtype=float)).any():
        # scipy's N-D path lets NaN quaternions through (see the module docs).
        got = outcome(vt, lambda m: m.Rotation.from_quat(q, scalar_first=scalar_first))
        assert isinstance(got, ValueError), f"versor accepted NaN quaternions: {got!r}"
        return
    pair = rotation_pair(lambda m: m.Rotation.from_quat(q, scalar_first=scalar_first), q)
    if pair is None:
        return
    r, s = pair
    assert_same(r.as_quat(), s.as_quat(), "as_quat")
    assert_same(r.as_quat(canonical=True), s.as_quat(canonical=True), "as_quat canonical")
    assert_same(r.as_rotvec(), s.as_rotvec(), "as_rotvec")
    assert_same(r.as_mrp(), s.as_mrp(), "as_mrp")
    assert_same(r.magnitude(), s.magnitude(), "magnitude")
    assert_same(r.inv(), s.inv(), "inv")


@SETTINGS
@given(m=arrays((3, 3)).flatmap(maybe_wrong))
def test_from_matrix(m):
    if infinite_matrix(m):
        return
    if not loose(m) and ill_conditioned(m):
        got = outcome(vt, lambda mod: mod.Rotation.from_matrix(m))
        assert is_rotation(got) or isinstance(got, ValueError), repr(got)
        return
    pair = rotation_pair(lambda mod: mod.Rotation.from_matrix(m), m)
    if pair is not None:
        assert_same(pair[0].as_quat(canonical=True), pair[1].as_quat(canonical=True), "quat")


@SETTINGS
@given(v=arrays((3,)).flatmap(maybe_wrong), degrees=st.booleans())
def test_from_rotvec_and_mrp(v, degrees):
    both(lambda m: m.Rotation.from_rotvec(v, degrees=degrees), "from_rotvec", v)
    both(lambda m: m.Rotation.from_mrp(v), "from_mrp", v)


@SETTINGS
@given(seq=st.sampled_from(EULER + BAD_SEQ), angles=arrays((3,)).flatmap(maybe_wrong),
       degrees=st.booleans())
def test_from_euler(seq, angles, degrees):
    both(lambda m: m.Rotation.from_euler(seq, angles, degrees=degrees), f"from_euler {seq}",
         angles)


@SETTINGS
@given(seq=st.sampled_from(EULER + BAD_SEQ), q=finite_unit_quats(), degrees=st.booleans())
def test_as_euler(seq, q, degrees):
    """Euler angles compared through the rotation they make (at gimbal lock two triples are
    the same rotation), and exactly in shape and finiteness."""
    got = outcome(vt, lambda m: m.Rotation.from_quat(q).as_euler(seq, degrees=degrees))
    want = outcome(sst, lambda m: m.Rotation.from_quat(q).as_euler(seq, degrees=degrees))
    if isinstance(want, Exception) or isinstance(got, Exception):
        assert_same(got, want, f"as_euler {seq}")
        return
    assert got.shape == want.shape
    assert np.array_equal(np.isfinite(got), np.isfinite(want)), (got, want)
    back = sst.Rotation.from_euler(seq, got, degrees=degrees).as_matrix()
    assert_same(back, sst.Rotation.from_quat(q).as_matrix(), f"as_euler {seq} as a rotation")


@st.composite
def davenport_axes(draw):
    """Perpendicular axes (a random frame's columns in a valid order), or arbitrary ones."""
    kind = draw(st.sampled_from(["frame", "frame", "any", "bad shape"]))
    if kind == "frame":
        r = sst.Rotation.from_quat(draw(finite_unit_quats(min_dims=0).filter(lambda q: q.ndim == 1)))
        e = r.as_matrix().T
        i, j = draw(st.sampled_from([(0, 1), (1, 2), (0, 2), (1, 0)]))
        k = draw(st.sampled_from([i, 3 - i - j]))
        return np.array([e[i], e[j], e[k]])
    if kind == "any":
        return draw(hnp.arrays(np.float64, (3, 3), elements=ANY))
    return draw(hnp.arrays(np.float64, draw(st.sampled_from([(2, 3), (3, 2), (3,), (4, 3)])),
                           elements=FINITE))


@SETTINGS
@given(axes=davenport_axes(), order=st.sampled_from(["e", "i", "extrinsic", "intrinsic", "x"]),
       angles=arrays((3,), FINITE), degrees=st.booleans())
def test_davenport(axes, order, angles, degrees):
    a = np.asarray(axes)
    with np.errstate(all="ignore"):
        huge = a.ndim == 2 and np.all(np.isfinite(a)) and not np.all(np.isfinite(np.sum(a * a, axis=-1)))
    if huge:
        # Axes whose squared norm overflows: scipy normalises them to zero vectors and so
        # passes its perpendicularity check; versor normalises them exactly and decides.
        got = outcome(vt, lambda m: m.Rotation.from_davenport(axes, order, angles, degrees=degrees))
        assert isinstance(got, ValueError) or is_rotation(got), repr(got)
        return
    if a.shape == (3, 3) and (not np.all(np.isfinite(a)) or np.any(np.linalg.norm(a, axis=1) == 0)):
        got = outcome(vt, lambda m: m.Rotation.from_davenport(axes, order, angles, degrees=degrees))
        assert isinstance(got, ValueError), repr(got)
        return
    pair = rotation_pair(lambda m: m.Rotation.from_davenport(axes, order, angles, degrees=degrees),
                         angles)
    if pair is None:
        return
    got = outcome(vt, lambda m: pair[0].as_davenport(axes, order, degrees=degrees))
    want = outcome(sst, lambda m: pair[1].as_davenport(axes, order, degrees=degrees))
    if isinstance(want, Exception) or isinstance(got, Exception):
        assert_same(got, want, "as_davenport")
        return
    # Compared through the rotation they make; where scipy loses the angles to NaN (a
    # rotation built from angles of 1e308), versor's must still make the rotation.
    assert got.shape == want.shape
    back = sst.Rotation.from_davenport(axes, order, got, degrees=degrees).as_matrix()
    assert_same(back, pair[0].as_matrix(), "as_davenport as a rotation")


@SETTINGS
@given(q1=finite_unit_quats(), q2=finite_unit_quats(), v=arrays((3,)).flatmap(maybe_wrong),
       inverse=st.booleans())
def test_compose_and_apply(q1, q2, v, inverse):
    both(lambda m: m.Rotation.from_quat(q1) * m.Rotation.from_quat(q2), "compose")
    both(lambda m: m.Rotation.from_quat(q1).apply(v, inverse=inverse), "apply", v)


@SETTINGS
@given(q=finite_unit_quats(min_dims=1), w=st.one_of(st.none(), arrays((), ANY, min_dims=1)))
def test_mean(q, w):
    got, want = outcome(vt, lambda m: m.Rotation.from_quat(q).mean(weights=w)), \
        outcome(sst, lambda m: m.Rotation.from_quat(q).mean(weights=w))
    if isinstance(want, sst.Rotation) and isinstance(got, vt.Rotation):
        # Where the largest eigenvalue of M = sum w q q^T is not simple the mean is not
        # unique: versor's must then attain it (maximise q^T M q) like scipy's.
        u = np.asarray(q, dtype=float).reshape(-1, 4)
        u = u / np.linalg.norm(u, axis=1, keepdims=True)
        ww = np.ones(len(u)) if w is None else np.broadcast_to(w, np.shape(q)[:-1]).reshape(-1)
        m = (u * ww[:, None]).T @ u
        lam = np.linalg.eigvalsh(m)
        if np.all(np.isfinite(lam)) and lam[-1] - lam[-2] <= 1e-8 * abs(lam[-1]):
            g = got.as_quat()
            assert g @ m @ g >= lam[-1] - 1e-12 * abs(lam[-1]), (g @ m @ g, lam)
            return
    assert_same(got, want, "mean")


@SETTINGS
@given(a=arrays((3,), ANY, min_dims=0), b=arrays((3,), ANY, min_dims=0),
       w=st.one_of(st.none(), hnp.arrays(np.float64, st.integers(0, 4), elements=ANY)))
def test_align_vectors(a, b, w):
    got, want = outcome(vt, lambda m: m.Rotation.align_vectors(a, b, weights=w)), \
        outcome(sst, lambda m: m.Rotation.align_vectors(a, b, weights=w))
    if isinstance(want, Exception) or isinstance(got, Exception):
        if not scipy_lost(got, want, (a, b) if w is None else (a, b, w)):
            assert_same(got, want, "align_vectors")
        return
    # The rotation is unique only for well-posed data: compare the residual. Where scipy's
    # overflows to inf on finite vectors (1e308), versor's must be finite.
    if not np.isfinite(want[1]) and finite_input((a, b)):
        assert np.isfinite(got[1]), got
        return
    # The residual is a difference of the vectors: its rounding scales with their size.
    size = max(1.0, float(np.max(np.abs(np.r_[np.ravel(a), np.ravel(b)]), initial=0.0)))
    assert abs(got[1] - want[1]) <= TOL * size, (got[1], want[1])


# --- Slerp and RotationSpline ----------------------------------------------------------------


def key_times():
    """Key times: sorted, unsorted, duplicated, NaN, huge spans, too few."""
    return st.one_of(
        hnp.arrays(np.float64, st.integers(0, 5), elements=FINITE, unique=True).map(np.sort),
        hnp.arrays(np.float64, st.integers(0, 5), elements=ANY),
        st.sampled_from([np.array([0.0, 1.0, 1.0]), np.array([1.0, 0.0]),
                         np.array([-1e308, 0.0, 1e308]), np.array([0.0, 5e-324, 1e-323]),
                         np.array([[0.0, 1.0]]), np.array([0.0, np.nan])]),
    )


def extreme_gaps(times) -> bool:
    """Finite, strictly increasing times with a gap whose cube is not a normal number."""
    t = np.asarray(times, dtype=float)
    if t.ndim != 1 or len(t) < 2 or not np.all(np.isfinite(t)):
        return False
    with np.errstate(all="ignore"):
        h = np.diff(t)
        h3 = h * h * h
    return bool(np.all(h > 0) and np.any(~np.isfinite(h3) | (h3 < np.finfo(float).tiny)))


def eval_times():
    return st.one_of(arrays((), ANY), st.sampled_from([0.5, 0.0, -1.0, np.nan, np.inf]))


@SETTINGS
@given(times=key_times(), data=st.data())
def test_slerp(times, data):
    n = times.shape[0] if times.ndim else 0
    q = data.draw(hnp.arrays(np.float64, (data.draw(st.sampled_from([n, n, n + 1])), 4),
                             elements=KEY).filter(lambda a: np.all(np.linalg.norm(a, axis=-1) > 1e-100)))
    t = data.draw(eval_times())
    pair = rotation_pair(lambda m: m.Slerp(times, m.Rotation.from_quat(q)))
    if pair is not None:
        got, want = outcome(vt, lambda m: pair[0](t)), outcome(sst, lambda m: pair[1](t))
        if not np.all(np.isfinite(t)):
            assert isinstance(got, ValueError), f"versor evaluated at {t}: {got!r}"
            return
        assert_same(got, want, "Slerp()")


@SETTINGS
@given(times=key_times(), data=st.data(), order=st.sampled_from([0, 1, 2, 3]))
def test_rotation_spline(times, data, order):
    n = times.shape[0] if times.ndim else 0
    q = data.draw(hnp.arrays(np.float64, (data.draw(st.sampled_from([n, n, n + 1])), 4),
                             elements=st.floats(-1, 1, width=64)).filter(
                                 lambda a: np.all(np.linalg.norm(a, axis=-1) > 0.1)))
    t = data.draw(eval_times())
    if extreme_gaps(times) and len(q) == len(times):
        # Key-time gaps whose cube overflows or is subnormal: versor's RotationSpline::new
        # refuses them (its cubic would not be finite); scipy fits a spline it cannot evaluate.
        got = outcome(vt, lambda m: m.RotationSpline(times, m.Rotation.from_quat(q)))
        assert isinstance(got, ValueError), repr(got)
        return
    pair = rotation_pair(lambda m: m.RotationSpline(times, m.Rotation.from_quat(q)))
    if pair is not None:
        got = outcome(vt, lambda m: pair[0](t, order))
        want = outcome(sst, lambda m: pair[1](t, order))
        if not np.all(np.isfinite(t)):
            assert isinstance(got, ValueError), f"versor evaluated at {t}: {got!r}"
            return
        assert_same(got, want, f"RotationSpline(t, {order})")


# --- RigidTransform --------------------------------------------------------------------------


@SETTINGS
@given(m=arrays((4, 4)).flatmap(maybe_wrong))
def test_rigid_from_matrix(m):
    if infinite_matrix(m):
        return
    pair = rotation_pair(lambda mod: mod.RigidTransform.from_matrix(m), m)
    if pair is None:
        return
    r, s = pair
    assert_same(r.translation, s.translation, "translation")
    assert_same(r.inv(), s.inv(), "inv")


@SETTINGS
@given(t=arrays((3,)).flatmap(maybe_wrong), q=finite_unit_quats(), v=arrays((3,), FINITE))
def test_rigid_from_components_and_apply(t, q, v):
    pair = rotation_pair(lambda m: m.RigidTransform.from_components(t, m.Rotation.from_quat(q)),
                         t)
    if pair is None:
        return
    assert_same(outcome(vt, lambda m: pair[0].apply(v)), outcome(sst, lambda m: pair[1].apply(v)),
                "apply")
    # The composition's translation is R t + t, which cancels to rounding noise of |t| at a
    # half turn (t = (0, 0, 6e16): scipy 8, versor the exact 0).
    t_scale = float(np.max(np.abs(np.asarray(t, dtype=float)), initial=0.0)) \
        if np.asarray(t).dtype.kind in "fiu" else 1.0
    assert_same(outcome(vt, lambda m: pair[0] * pair[0]), outcome(sst, lambda m: pair[1] * pair[1]),
                "compose", t_scale if np.isfinite(t_scale) else 1.0)
