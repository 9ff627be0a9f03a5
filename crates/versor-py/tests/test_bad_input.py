"""Bad input to every entry point: versor raises what scipy raises (the same exception
class, or a subclass), succeeds where scipy succeeds, and never lets a Rust panic through
(pyo3's ``PanicException`` derives from ``BaseException``, so it is caught separately)."""

import numpy as np
import pytest
import scipy.spatial.transform as sst

import versor.transform as vt


def _readonly(a):
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def _noncontig(a):
    a = np.asarray(a, dtype=float)
    big = np.zeros(a.shape[:-1] + (2 * a.shape[-1],)) if a.ndim else np.zeros(2)
    big[..., ::2] = a
    return big[..., ::2]


def variants(good, k):
    """Bad and awkward versions of a good ``(n, k)`` input."""
    good = np.asarray(good, dtype=float)
    nan, inf = good.copy(), good.copy()
    nan.flat[0] = np.nan
    inf.flat[0] = np.inf
    return {
        "good": good,
        "nan": nan,
        "inf": inf,
        "wrong_last_dim": np.ones(good.shape[:-1] + (k + 1,)),
        "scalar": 1.0,
        "empty": np.zeros((0, k)),
        "empty_1d": np.zeros(0),
        "float32": good.astype(np.float32),
        "int": np.ones(good.shape, dtype=np.int64),
        "bool": np.ones(good.shape, dtype=bool),
        "complex": good.astype(complex),
        "strings": np.full(good.shape, "a"),
        "object_numbers": good.astype(object),
        "object_mixed": np.array([[1.0, "x"] + [0.0] * (k - 2)], dtype=object),
        "noncontiguous": _noncontig(good),
        "readonly": _readonly(good),
        "fortran": np.asfortranarray(good),
        "list": good.tolist(),
        "none": None,
    }


def _rotations(mod):
    return mod.Rotation.from_quat(np.random.default_rng(0).normal(size=(3, 4)))


def _transforms(mod):
    return mod.RigidTransform.from_components(
        np.arange(9.0).reshape(3, 3), _rotations(mod))


ENTRY_POINTS = {
    "from_quat": (4, lambda m, x: m.Rotation.from_quat(x).as_quat()),
    "from_quat_scalar_first":
        (4, lambda m, x: m.Rotation.from_quat(x, scalar_first=True).as_quat()),
    "Rotation": (4, lambda m, x: m.Rotation(x).as_quat()),
    "from_matrix": (9, lambda m, x: m.Rotation.from_matrix(
        np.reshape(x, (-1, 3, 3)) if np.size(x) % 9 == 0 and np.size(x) else x).as_quat()),
    "from_rotvec": (3, lambda m, x: m.Rotation.from_rotvec(x).as_quat()),
    "from_rotvec_degrees": (3, lambda m, x: m.Rotation.from_rotvec(x, degrees=True).as_quat()),
    "from_euler": (3, lambda m, x: m.Rotation.from_euler("xyz", x).as_quat()),
    "from_euler_seq": (3, lambda m, x: m.Rotation.from_euler("xxz", x).as_quat()),
    "apply": (3, lambda m, x: _rotations(m).apply(x)),
    "apply_inverse": (3, lambda m, x: _rotations(m)[0].apply(x, inverse=True)),
    "mean_weights": (3, lambda m, x: _rotations(m).mean(
        weights=np.ravel(x)[:3] if np.size(x) >= 3 else x).as_quat()),
    "align_vectors_a": (3, lambda m, x: m.Rotation.align_vectors(
        x, np.eye(3)[: (len(x) if np.ndim(x) == 2 else 1)])[0].as_quat()),
    "align_vectors_sensitivity": (3, lambda m, x: m.Rotation.align_vectors(
        x, np.eye(3)[: (len(x) if np.ndim(x) == 2 else 1)], return_sensitivity=True)[2]),
    "from_mrp": (3, lambda m, x: m.Rotation.from_mrp(x).as_quat()),
    "from_davenport": (3, lambda m, x: m.Rotation.from_davenport(np.eye(3), "e", x).as_quat()),
    # One set of axes (scipy's Cython backend refuses stacks of axes, which versor accepts).
    "as_davenport_axes": (9, lambda m, x: _rotations(m).as_davenport(
        np.reshape(x, (-1, 3, 3))[0] if np.size(x) % 9 == 0 and np.size(x) else x, "e")),
    "reduce": (4, lambda m, x: _rotations(m).reduce(m.Rotation.from_quat(x)).as_quat()),
    "spline_extrapolate": (3, lambda m, x: m.RotationSpline(
        [0, 1, 2], _rotations(m))(np.ravel(x) * 3 if np.ndim(x) else x).as_quat()),
    "slerp_times": (3, lambda m, x: m.Slerp(
        [0, 1, 2], _rotations(m))(np.ravel(x) if np.ndim(x) else x).as_quat()),
    "spline_times": (3, lambda m, x: m.RotationSpline(
        [0, 1, 2], _rotations(m))(np.clip(np.ravel(x), 0, 2) if np.ndim(x) else x).as_quat()),
    "rigid_from_translation": (3, lambda m, x: m.RigidTransform.from_translation(x).as_matrix()),
    "rigid_from_exp_coords": (6, lambda m, x: m.RigidTransform.from_exp_coords(x).as_matrix()),
    "rigid_from_dual_quat": (8, lambda m, x: m.RigidTransform.from_dual_quat(x).as_matrix()),
    "rigid_apply": (3, lambda m, x: _transforms(m).apply(x)),
    "rigid_from_matrix": (16, lambda m, x: m.RigidTransform.from_matrix(
        np.reshape(x, (-1, 4, 4)) if np.size(x) % 16 == 0 and np.size(x) else x).as_matrix()),
}

GOOD = {
    4: np.random.default_rng(1).normal(size=(3, 4)),
    3: np.random.default_rng(2).uniform(0.1, 1.9, size=(3, 3)),
    6: np.random.default_rng(3).normal(size=(3, 6)),
    8: np.c_[np.random.default_rng(4).normal(size=(3, 4)), np.zeros((3, 4))],
    9: np.tile(np.eye(3).ravel(), (3, 1)),
    16: np.tile(np.eye(4).ravel(), (3, 1)),
}


LOOSE = {"none", "scalar", "complex", "strings", "object_numbers", "object_mixed"}


def _run(fn, mod, x):
    try:
        return "ok", fn(mod, x)
    except Exception as e:  # noqa: BLE001 - any scipy-style exception is compared below
        return "raise", e
    except BaseException as e:  # pyo3 PanicException
        pytest.fail(f"{mod.__name__}: {type(e).__name__} escaped: {e}")


CASES = [(e, v) for e in ENTRY_POINTS for v in variants(GOOD[ENTRY_POINTS[e][0]],
                                                         ENTRY_POINTS[e][0])]


@pytest.mark.parametrize("entry,variant", CASES)
def test_bad_input_matches_scipy(entry, variant):
    k, fn = ENTRY_POINTS[entry]
    x = variants(GOOD[k], k)[variant]
    if variant == "inf" and entry in ("from_matrix", "rigid_from_matrix"):
        # scipy 1.17.1 never returns here: LAPACK's SVD of a matrix with an infinite
        # element does not terminate. versor gives NaN for that rotation.
        kind, val = _run(fn, vt, x)
        assert kind == "raise" and isinstance(val, ValueError), val
        return
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s_kind, s_val = _run(fn, sst, x)
        v_kind, v_val = _run(fn, vt, x)
    if s_kind == "raise" and variant == "readonly" and "read-only" in str(s_val):
        # A scipy bug (its Cython entry points want writable buffers): versor accepts
        # read-only arrays; compare with scipy on a writable copy.
        s_kind, s_val = _run(fn, sst, np.array(x))
    if variant in LOOSE:
        # Not numbers: scipy fails in whatever internal step meets them first
        # (AttributeError, IndexError, UFuncTypeError, Cython buffer ValueError) or silently
        # drops imaginary parts; versor refuses them up front with TypeError or ValueError.
        if v_kind == "raise":
            assert isinstance(v_val, (TypeError, ValueError)), repr(v_val)
            return
    if entry == "align_vectors_sensitivity" and v_kind == "raise" and s_kind == "ok" and \
            np.max(np.abs(s_val)) > 1e15:
        # Collinear vectors (all-ones input): the rotation is not unique and scipy's
        # sensitivity is 1.3e16 of rounding noise; versor raises ValueError instead.
        assert isinstance(v_val, ValueError), repr(v_val)
        return
    if entry == "align_vectors_a" and variant in ("int", "bool") and s_kind == "ok":
        # All a_i equal (ones): the optimal rotation is not unique (the shortest arc then any
        # turn about (1, 1, 1); scipy warns and returns one of them, versor the shortest arc).
        # Both must reach the same residual.
        b = np.eye(3)[: len(x)]

        def rssd(q):
            return np.sqrt(np.sum((b - sst.Rotation.from_quat(q).apply(x)) ** 2))

        assert v_kind == "ok", repr(v_val)
        assert abs(rssd(v_val) - rssd(s_val)) < 1e-12, (v_val, s_val)
        return
    if entry == "as_davenport_axes" and variant in ("nan", "inf"):
        # scipy returns NaN angles for non-finite axes; versor refuses the axes (ValueError),
        # as it refuses zero and non-perpendicular ones.
        assert v_kind == "raise" and isinstance(v_val, ValueError), repr(v_val)
        return
    if entry == "from_mrp" and variant == "inf":
        # scipy's formula gives [nan, 0, 0, nan] for an infinite component; versor a NaN row.
        assert v_kind == "ok" and np.all(np.isnan(v_val[0])) and np.all(np.isfinite(v_val[1:]))
        return
    if s_kind == "raise":
        assert v_kind == "raise", f"scipy raised {type(s_val).__name__}: {s_val}; versor did not"
        assert isinstance(v_val, type(s_val)) or type(s_val) in type(v_val).__mro__ or \
            isinstance(s_val, type(v_val)), \
            f"scipy raised {type(s_val).__name__} ({s_val}), versor {type(v_val).__name__} ({v_val})"
    else:
        assert v_kind == "ok", f"scipy succeeded, versor raised {type(v_val).__name__}: {v_val}"
        s_arr, v_arr = np.asarray(s_val), np.asarray(v_val)
        assert s_arr.shape == v_arr.shape and s_arr.dtype == v_arr.dtype
        assert v_arr.flags.c_contiguous or v_arr.ndim == 0
        fin = np.isfinite(s_arr)
        assert np.array_equal(fin, np.isfinite(v_arr)), "NaN/inf pattern differs from scipy's"
        if entry.startswith("mean"):
            # scipy's mean is LAPACK's eigenvector, of either sign; versor's is canonical.
            s_arr = s_arr * np.sign(np.sum(s_arr * v_arr))
        # scipy's spline stops after 10 fixed-point passes: its continued end polynomials
        # (up to 3.7 s past the last key here) are 1e-6 from versor's converged ones.
        tol = 1e-5 if entry == "spline_extrapolate" else 1e-12
        assert np.allclose(s_arr[fin], v_arr[fin], rtol=tol, atol=tol)
