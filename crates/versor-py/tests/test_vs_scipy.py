"""versor.transform side by side with scipy.spatial.transform on random and edge inputs.

Outputs agree within 4e-15 (absolute, on values of order one) except where versor is the more
accurate one; those cases are tested against an mpmath reference in ``test_accuracy.py``.
Quaternion signs must agree exactly where scipy's are not canonical.
"""

import numpy as np
import pytest
import scipy.spatial.transform as sst

import versor.transform as vt

TOL = 4e-15
SEQS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
SEQS = SEQS + [s.upper() for s in SEQS]


def close(a, b, tol=TOL):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape, (a.shape, b.shape)
    assert a.dtype == b.dtype, (a.dtype, b.dtype)
    if a.size:
        err = np.max(np.abs(a - b))
        assert err <= tol, f"max difference {err:.3g} > {tol:.1g}"


def same_rotation_quat(a, b, tol=TOL):
    """Quaternions equal up to the overall sign (for results scipy leaves unspecified)."""
    a, b = np.atleast_2d(a), np.atleast_2d(b)
    s = np.sign(np.sum(a * b, axis=-1, keepdims=True))
    close(a, s * b, tol)


def quats(n, seed=0):
    return np.random.default_rng(seed).normal(size=(n, 4))


def edge_quats():
    """Near identity, near a half turn, exact half turns, axis-aligned and zero components."""
    rng = np.random.default_rng(1)
    axes = rng.normal(size=(8, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    out = []
    for ang in [0.0, 1e-300, 1e-12, 1e-8, 1e-4, 1e-3, 0.5, np.pi - 1e-9, np.pi - 1e-4, np.pi]:
        for ax in axes:
            out.append(np.r_[ax * np.sin(ang / 2), np.cos(ang / 2)])
    out += list(np.eye(4)) + list(-np.eye(4))
    out.append([0.5, 0.5, 0.5, 0.5])
    out.append([0.5, -0.5, 0.5, -0.5])
    return np.array(out)


CASES = {"random": quats(1000), "edge": edge_quats(), "empty": np.zeros((0, 4)),
         "single": quats(1)[0]}


@pytest.mark.parametrize("case", CASES)
def test_quat_matrix_rotvec(case):
    q = CASES[case]
    a, b = vt.Rotation.from_quat(q), sst.Rotation.from_quat(q)
    close(a.as_quat(), b.as_quat())
    close(a.as_quat(canonical=True), b.as_quat(canonical=True))
    close(a.as_quat(scalar_first=True), b.as_quat(scalar_first=True))
    close(a.as_matrix(), b.as_matrix())
    close(a.as_rotvec(), b.as_rotvec())
    close(a.as_rotvec(degrees=True), b.as_rotvec(degrees=True), 1e-12)
    close(a.magnitude(), b.magnitude())
    close(a.inv().as_quat(), b.inv().as_quat())
    m = b.as_matrix()
    close(vt.Rotation.from_matrix(m).as_quat(), sst.Rotation.from_matrix(m).as_quat())
    r = b.as_rotvec()
    close(vt.Rotation.from_rotvec(r).as_quat(), sst.Rotation.from_rotvec(r).as_quat())
    assert type(a.magnitude()) is type(b.magnitude())


@pytest.mark.parametrize("seq", SEQS)
def test_euler_round_trip(seq):
    rng = np.random.default_rng(2)
    angles = rng.uniform(-np.pi, np.pi, size=(500, 3))
    angles[:, 1] /= 2.0 if seq[0] != seq[2] else 1.0
    if seq[0] == seq[2]:
        angles[:, 1] = np.abs(angles[:, 1])
    a, b = vt.Rotation.from_euler(seq, angles), sst.Rotation.from_euler(seq, angles)
    close(a.as_quat(), b.as_quat())  # signs too: scipy keeps its formula's sign
    # The same input quaternions (near lock the angles amplify an ulp of difference).
    close(vt.Rotation.from_quat(b.as_quat()).as_euler(seq), b.as_euler(seq))
    for k in (1, 2):
        close(vt.Rotation.from_euler(seq[:k], angles[:, :k]).as_quat(),
              sst.Rotation.from_euler(seq[:k], angles[:, :k]).as_quat())


def test_euler_270_degrees_keeps_sign():
    a = vt.Rotation.from_euler("z", 270, degrees=True).as_quat()
    b = sst.Rotation.from_euler("z", 270, degrees=True).as_quat()
    assert a[3] < 0
    close(a, b)


@pytest.mark.parametrize("seq", ["xyz", "ZYX", "zxz", "XYX"])
def test_gimbal_lock_warns_where_scipy_does(seq):
    proper = seq[0] == seq[2]
    mids = [0.0, np.pi] if proper else [np.pi / 2, -np.pi / 2]
    for mid in mids:
        for off in [0.0, 1e-9, -1e-9]:
            m = mid + off if (not proper or mid == 0.0 and off >= 0 or mid == np.pi
                              and off <= 0) else mid
            ang = np.array([[0.3, m, -0.7]])
            q = sst.Rotation.from_euler(seq, ang).as_quat()
            with pytest.warns(UserWarning, match="Gimbal lock detected"):
                e = vt.Rotation.from_quat(q).as_euler(seq)
            # versor's angles reproduce the rotation (scipy's are off by up to ~1e-8 here).
            back = vt.Rotation.from_euler(seq, e)
            assert back.approx_equal(vt.Rotation.from_quat(q), atol=1e-15).all()
    with pytest.warns(UserWarning, match="Gimbal lock"):
        vt.Rotation.from_euler(seq, [[0.1, mids[0], 0.2]]).as_euler(seq)


def test_compose_apply_pow_broadcast():
    p, q = quats(100, 3), quats(100, 4)
    a1, a2 = vt.Rotation.from_quat(p), vt.Rotation.from_quat(q)
    b1, b2 = sst.Rotation.from_quat(p), sst.Rotation.from_quat(q)
    close((a1 * a2).as_quat(), (b1 * b2).as_quat())
    close((a1[0] * a2).as_quat(), (b1[0] * b2).as_quat())
    close((a1 * a2[3]).as_quat(), (b1 * b2[3]).as_quat())
    v = np.random.default_rng(5).normal(size=(100, 3))
    close(a1.apply(v), b1.apply(v), 1e-14)
    close(a1.apply(v, inverse=True), b1.apply(v, inverse=True), 1e-14)
    close(a1[0].apply(v), b1[0].apply(v), 1e-14)
    close(a1.apply(v[0]), b1.apply(v[0]), 1e-14)
    for n in [0, 1, -1, 2, 0.5, -2.5]:
        close((a1 ** n).as_quat(), (b1 ** n).as_quat(), 1e-14)
    assert np.array_equal(a1.approx_equal(a2, atol=1.0), b1.approx_equal(b2, atol=1.0))
    # N-D stacks
    qq = quats(24, 6).reshape(2, 3, 4, 4)
    close(vt.Rotation.from_quat(qq).as_matrix(), sst.Rotation.from_quat(qq).as_matrix())
    close((vt.Rotation.from_quat(qq) * vt.Rotation.from_quat(qq[0, 0])).as_quat(),
          (sst.Rotation.from_quat(qq) * sst.Rotation.from_quat(qq[0, 0])).as_quat())


def test_huge_stack():
    q = quats(300_000, 7)
    a, b = vt.Rotation.from_quat(q), sst.Rotation.from_quat(q)
    close(a.as_matrix(), b.as_matrix())
    close(a.as_rotvec(), b.as_rotvec())
    close((a * a).as_quat(), (b * b).as_quat())


def test_random_same_draws():
    for kw in [dict(rng=np.random.default_rng(9)), dict(rng=12), dict(random_state=3)]:
        k2 = {k: (np.random.default_rng(9) if k == "rng" and not isinstance(v, int) else v)
              for k, v in kw.items()}
        close(vt.Rotation.random(7, **kw).as_quat(), sst.Rotation.random(7, **k2).as_quat(), 0)
    close(vt.Rotation.random(rng=5, shape=(2, 3)).as_quat(),
          sst.Rotation.random(rng=5, shape=(2, 3)).as_quat(), 0)


def test_mean_align_slerp():
    q = quats(50, 8)
    w = np.random.default_rng(8).uniform(size=50)
    same_rotation_quat(vt.Rotation.from_quat(q).mean().as_quat(),
                       sst.Rotation.from_quat(q).mean().as_quat(), 1e-14)
    same_rotation_quat(vt.Rotation.from_quat(q).mean(weights=w).as_quat(),
                       sst.Rotation.from_quat(q).mean(weights=w).as_quat(), 1e-14)
    rng = np.random.default_rng(10)
    b = rng.normal(size=(20, 3))
    r = sst.Rotation.random(rng=rng)
    a = r.apply(b) + 1e-3 * rng.normal(size=(20, 3))
    va, vrssd = vt.Rotation.align_vectors(a, b)
    sa, srssd = sst.Rotation.align_vectors(a, b)
    close(va.as_quat(), sa.as_quat(), 1e-14)
    # scipy's rssd comes from sum(|a|^2 + |b|^2) - 2 sum(s), which cancels (error ~1e-12
    # here); versor's is the residual itself, as computed directly here.
    direct = np.sqrt(np.sum((a - va.apply(b)) ** 2))
    assert abs(vrssd - direct) < 1e-16 * 20 and abs(srssd - direct) < 1e-11
    keys = quats(10, 11)
    times = np.sort(rng.uniform(0, 10, size=10))
    t = np.linspace(times[0], times[-1], 1001)
    vs = vt.Slerp(times, vt.Rotation.from_quat(keys))(t).as_quat()
    ss = sst.Slerp(times, sst.Rotation.from_quat(keys))(t).as_quat()
    close(vs, ss, 1e-14)


def test_spline_matches_scipy_to_its_convergence():
    rng = np.random.default_rng(12)
    times = np.cumsum(rng.uniform(0.5, 2, size=8))
    rots = sst.Rotation.from_rotvec(rng.normal(size=(8, 3)))
    t = np.linspace(times[0], times[-1], 200)
    v = vt.RotationSpline(times, vt.Rotation.from_quat(rots.as_quat()))
    s = sst.RotationSpline(times, rots)
    # scipy stops after 10 fixed-point passes; versor solves to convergence.
    same_rotation_quat(v(t).as_quat(), s(t).as_quat(), 1e-6)
    close(v(t, 1), s(t, 1), 1e-5)
    close(v(t, 2), s(t, 2), 1e-4)
    close(v(times).as_quat(), s(times).as_quat(), 1e-14)


def test_rigid_transform():
    rng = np.random.default_rng(13)
    q, t = quats(100, 13), rng.normal(size=(100, 3))
    va = vt.RigidTransform.from_components(t, vt.Rotation.from_quat(q))
    sa = sst.RigidTransform.from_components(t, sst.Rotation.from_quat(q))
    close(va.as_matrix(), sa.as_matrix())
    close((va * va[::-1]).as_matrix(), (sa * sa[::-1]).as_matrix(), 1e-14)
    close(va.inv().as_matrix(), sa.inv().as_matrix(), 1e-14)
    v = rng.normal(size=(100, 3))
    close(va.apply(v), sa.apply(v), 1e-14)
    close(va.apply(v, inverse=True), sa.apply(v, inverse=True), 1e-14)
    close(va.as_exp_coords(), sa.as_exp_coords(), 1e-13)
    c = sa.as_exp_coords()
    close(vt.RigidTransform.from_exp_coords(c).as_matrix(),
          sst.RigidTransform.from_exp_coords(c).as_matrix(), 1e-14)
    close(va.as_dual_quat(), sa.as_dual_quat(), 1e-14)
    dq = sa.as_dual_quat()
    close(vt.RigidTransform.from_dual_quat(dq).as_matrix(),
          sst.RigidTransform.from_dual_quat(dq).as_matrix(), 1e-14)


# ---- the representations of versor issue 16 --------------------------------------------

GROUPS = ["I", "O", "T"] + [f"{k}{n}" for k in "CD" for n in (1, 2, 3, 4, 5, 6, 12)]


@pytest.mark.parametrize("axis", "XYZ")
@pytest.mark.parametrize("name", GROUPS)
def test_create_group_same_elements_and_order(name, axis):
    """scipy's elements in scipy's order and sign; versor's half turns have an exact zero
    scalar part where scipy's has 6e-17."""
    v = vt.Rotation.create_group(name, axis).as_quat()
    s = sst.Rotation.create_group(name, axis).as_quat()
    close(v, s)


def test_reduce_matches_scipy():
    rng = np.random.default_rng(5)
    p_q = rng.normal(size=(200, 4))
    for lname, rname in [("O", None), (None, "D6"), ("O", "T"), ("C3", "I")]:
        args_v, args_s = [], []
        for name in (lname, rname):
            args_v.append(None if name is None else vt.Rotation.create_group(name))
            args_s.append(None if name is None else sst.Rotation.create_group(name))
        rv, lv, riv = vt.Rotation.from_quat(p_q).reduce(*args_v, return_indices=True)
        rs, ls, ris = sst.Rotation.from_quat(p_q).reduce(*args_s, return_indices=True)
        close(rv.magnitude(), rs.magnitude(), 1e-15)
        if lname is None or rname is None:
            # One-sided: no ties, the same rotation with scipy's (non-canonical) sign.
            close(rv.as_quat(), rs.as_quat(), 1e-15)
            assert np.array_equal(lv if rname is None else riv, ls if rname is None else ris)
        else:
            # Two groups: pairs tie exactly (same r l), and rounding picks one: versor the
            # first in exact arithmetic, scipy the first of its rounded maxima (93 of 200
            # here differ). The rotation is l p r for the returned indices, as small.
            gl, gr = args_v
            check = gl[lv] * vt.Rotation.from_quat(p_q) * gr[riv]
            close(rv.as_quat(), check.as_quat(), 1e-15)
        for a, b in [(lv, ls), (riv, ris)]:
            assert (a is None) == (b is None)
            if a is not None:
                assert a.dtype == b.dtype and a.shape == b.shape
    # Single rotation, no groups: the rotation itself, indices None.
    r, li, ri = vt.Rotation.from_quat([0, 0, 0.6, -0.8]).reduce(return_indices=True)
    s = sst.Rotation.from_quat([0, 0, 0.6, -0.8]).reduce(return_indices=True)
    close(r.as_quat(), s[0].as_quat())
    assert li is None and ri is None


@pytest.mark.parametrize("case", CASES)
def test_mrp_matches_scipy(case):
    q = CASES[case]
    v, s = vt.Rotation.from_quat(q), sst.Rotation.from_quat(q)
    close(v.as_mrp(), s.as_mrp())
    # Half turns: scipy keeps the sign of the given quaternion, and so does versor-py.
    for h in ([0, 0, 1, 0], [0, 0, -1, 0], [0.6, -0.8, 0, 0]):
        close(vt.Rotation.from_quat(h).as_mrp(), sst.Rotation.from_quat(h).as_mrp(), 0)
    rng = np.random.default_rng(2)
    p = np.concatenate([rng.normal(size=(500, 3)), 1e-9 * rng.normal(size=(5, 3)),
                        1e3 * rng.normal(size=(5, 3)), np.zeros((1, 3))])
    close(vt.Rotation.from_mrp(p).as_quat(), sst.Rotation.from_mrp(p).as_quat())


def _davenport_axes(rng, lam):
    e1 = np.array([1.0, 0, 0])
    e2 = np.array([0.0, 1, 0])
    e3 = sst.Rotation.from_rotvec(lam * e2).apply(e1)
    frame = sst.Rotation.from_quat(rng.normal(size=4))
    return frame.apply(np.stack([e1, e2, e3]))


@pytest.mark.parametrize("order", ["extrinsic", "intrinsic"])
def test_davenport_matches_scipy(order):
    rng = np.random.default_rng(3)
    for lam in [0.3, np.pi / 2, 2.5, np.pi]:
        axes = _davenport_axes(rng, lam)
        angles = rng.uniform(-np.pi, np.pi, size=(300, 3))
        angles[:, 1] = rng.uniform(-lam, np.pi - lam, size=300)
        qv = vt.Rotation.from_davenport(axes, order, angles).as_quat()
        qs = sst.Rotation.from_davenport(axes, order, angles).as_quat()
        close(qv, qs)  # the product's sign, as scipy's
        q = quats(300, seed=4)
        dv = vt.Rotation.from_quat(q).as_davenport(axes, order)
        ds = sst.Rotation.from_quat(q).as_davenport(axes, order)
        close(dv, ds, 1e-13)
    # Coordinate axes are Euler angles, exactly.
    q = quats(50, seed=6)
    seq = "xyz" if order == "extrinsic" else "XYZ"
    close(vt.Rotation.from_quat(q).as_davenport(np.eye(3), order),
          vt.Rotation.from_quat(q).as_euler(seq), 0)
    # One and two axes, broadcasting over stacks of axes.
    ax = sst.Rotation.from_quat(rng.normal(size=(4, 1, 4))).as_matrix()
    ang = rng.normal(size=(1, 5, 2))
    close(vt.Rotation.from_davenport(ax[..., :2, :], order, ang).as_quat(),
          sst.Rotation.from_davenport(ax[..., :2, :], order, ang).as_quat())
    close(vt.Rotation.from_davenport([0, 0, 1], order, 0.7).as_quat(),
          sst.Rotation.from_davenport([0, 0, 1], order, 0.7).as_quat())


def test_align_vectors_primary_and_sensitivity():
    rng = np.random.default_rng(7)
    for _ in range(50):
        b = rng.normal(size=(6, 3))
        r = sst.Rotation.from_quat(rng.normal(size=4))
        a = r.apply(b) + 0.01 * rng.normal(size=(6, 3))
        w = rng.uniform(0.5, 2, size=6)
        w_inf = w.copy()
        w_inf[2] = np.inf
        rv, ev = vt.Rotation.align_vectors(a, b, w_inf)
        rs, es = sst.Rotation.align_vectors(a, b, w_inf)
        same_rotation_quat(rv.as_quat(), rs.as_quat(), 1e-14)
        close(rv.apply(b[2] / np.linalg.norm(b[2])), a[2] / np.linalg.norm(a[2]), 1e-15)
        rv, ev, sv = vt.Rotation.align_vectors(a, b, w, return_sensitivity=True)
        rs, es, ss = sst.Rotation.align_vectors(a, b, w, return_sensitivity=True)
        close(rv.as_quat(), rs.as_quat(), 1e-14)
        # versor's rssd is the residual computed directly: 4e-17 from an mpmath one where
        # scipy's is 6e-14 off (first draw), hence the tolerance.
        close(ev, es, 1e-12)
        close(sv, ss, 1e-13 * np.max(np.abs(ss)))
    # Antiparallel primary pair: an exact half turn.
    r, _ = vt.Rotation.align_vectors([[1, 0, 0], [0, 1, 0]], [[-1, 0, 0], [0, 1, 0]],
                                     weights=[np.inf, 1])
    close(r.magnitude(), np.float64(np.pi), 0)
    with pytest.raises(ValueError, match="sensitivity"):
        vt.Rotation.align_vectors([[1, 0, 0]], [[0, 1, 0]], return_sensitivity=True)


def test_spline_extrapolates_as_scipy():
    rng = np.random.default_rng(8)
    times = np.cumsum(rng.uniform(0.5, 1.5, size=8))
    q = rng.normal(size=(8, 4))
    sv = vt.RotationSpline(times, vt.Rotation.from_quat(q))
    ss = sst.RotationSpline(times, sst.Rotation.from_quat(q))
    t = np.concatenate([times[0] - np.array([1.0, 1e-8]), times[-1] + np.array([1e-8, 1.0])])
    # scipy's 10 fixed-point passes leave it short of the converged curve (test_accuracy):
    # inside the keys' range the two differ by 2.8e-7, 2.8e-6, 8.6e-6 (rotation, rate,
    # acceleration) on this track, and the continued end polynomials by 5.2e-7, 6.4e-6,
    # 4.6e-5 at up to 1 s outside.
    close(sv(t).as_quat(), ss(t).as_quat(), 2e-6)
    for order, tol in ((1, 2e-5), (2, 1e-4)):
        close(sv(t, order), ss(t, order), tol)
    # Continuity across the ends: 1e-8 outside is 1e-8 inside's neighbour.
    edge = np.array([times[0], times[-1]])
    close(sv(t[[1, 2]]).as_quat(), sv(edge).as_quat(), 1e-8)


def test_slerp_long_batches_sorted_and_not():
    """Sorted, reversed and shuffled times over many keys, longer than one of the native
    chunks (which remember their last segment), with every key time and the ends among them:
    the same as scipy and the same rows whatever their order."""
    rng = np.random.default_rng(12)
    n_keys = 300
    times = np.cumsum(rng.uniform(0.1, 2.0, size=n_keys))
    keys = rng.normal(size=(n_keys, 4))
    t = np.concatenate([rng.uniform(times[0], times[-1], size=70_000), times])
    t.sort()
    vs, ss = vt.Slerp(times, vt.Rotation.from_quat(keys)), sst.Slerp(times, sst.Rotation.from_quat(keys))
    got = vs(t).as_quat()
    close(got, ss(t).as_quat(), 1e-14)
    perm = rng.permutation(t.size)
    np.testing.assert_array_equal(vs(t[perm]).as_quat(), got[perm])
    np.testing.assert_array_equal(vs(t[::-1]).as_quat(), got[::-1])
