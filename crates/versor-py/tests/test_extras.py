"""versor's own API beyond scipy (``versor.lie``, ``versor.interpolate``, ``versor.euler``,
``versor.swing_twist``) against independent references: scipy's ``Rotation`` and
``RigidTransform`` (exp/log, adjoints), ``scipy.linalg.expm`` (hat), central finite
differences through scipy's ``Rotation`` (Jacobians, angular velocity and acceleration), scipy's
``Slerp`` (two-key curves), closed forms (a numpy cubic B-spline of angles about one axis,
Sola et al.'s formulas, swing-twist of a known product), and bad input raising ``ValueError`` /
``TypeError`` (never a Rust panic, which pyo3 raises as a ``BaseException``)."""

import warnings

import mpmath
import numpy as np
import pytest
import scipy.linalg
import scipy.spatial.transform as sst

import versor
import versor.transform as vt

RNG = np.random.default_rng(20261221)


def close(a, b, tol):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape, (a.shape, b.shape)
    if a.size:
        err = np.max(np.abs(a - b))
        assert err <= tol, f"max difference {err:.3g} > {tol:.1g}"


def same_rotation(a, b, tol):
    """Two versor Rotations (or quaternion arrays) equal up to the quaternion sign."""
    qa = a.as_quat() if isinstance(a, vt.Rotation) else np.asarray(a)
    qb = b.as_quat() if isinstance(b, vt.Rotation) else np.asarray(b)
    s = np.sign(np.sum(qa * qb, axis=-1, keepdims=True))
    close(qa, s * qb, tol)


def rotvecs(n):
    """Random rotation vectors with lengths spread over [0, pi), plus edge lengths."""
    axes = RNG.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = RNG.uniform(0, np.pi - 1e-3, size=n)
    edges = np.array([0.0, 1e-300, 1e-12, 1e-8, 1e-4, 0.999, 1.0, 1.001, 3.0, np.pi - 1e-7])
    return np.concatenate([axes * angles[:, None], axes[: len(edges)] * edges[:, None]])


def sp(q):
    """A scipy Rotation of the same quaternions."""
    return sst.Rotation.from_quat(q.as_quat() if isinstance(q, vt.Rotation) else q)


# ---- SO(3) ------------------------------------------------------------------------------


def test_so3_exp_log_match_scipy():
    theta = rotvecs(200)
    r = versor.so3_exp(theta)
    assert isinstance(r, vt.Rotation) and len(r) == len(theta)
    ref = sst.Rotation.from_rotvec(theta)
    same_rotation(r.as_quat(), ref.as_quat(), 4e-16)
    close(versor.so3_log(r), ref.as_rotvec(), 2e-15)
    # single in, single out
    one = versor.so3_exp(theta[0])
    assert one.single
    assert versor.so3_log(one).shape == (3,)
    # N-D stacks keep their shape
    assert versor.so3_log(versor.so3_exp(theta[:6].reshape(2, 3, 3))).shape == (2, 3, 3)


def test_so3_log_near_half_turn():
    """|theta| <= pi, and the half turn's sign that of the canonical quaternion."""
    r = vt.Rotation.from_rotvec([[0.0, 0.0, np.pi], [np.pi - 1e-9, 0, 0]])
    lg = versor.so3_log(r)
    close(np.linalg.norm(lg, axis=1), [np.pi, np.pi - 1e-9], 1e-15)
    same_rotation(versor.so3_exp(lg), r, 1e-16)


def test_hat_vee_closed_form():
    v = RNG.normal(size=(50, 3))
    u = RNG.normal(size=(50, 3))
    h = versor.so3_hat(v)
    close(np.einsum("nij,nj->ni", h, u), np.cross(v, u), 1e-14)
    close(h, -np.swapaxes(h, 1, 2), 0.0)
    close(versor.so3_vee(h), v, 0.0)
    # vee takes the skew part of a general matrix
    m = RNG.normal(size=(50, 3, 3))
    close(versor.so3_vee(m), versor.so3_vee((m - np.swapaxes(m, 1, 2)) / 2), 1e-16)


def test_so3_adjoint_is_the_matrix():
    r = vt.Rotation.from_rotvec(rotvecs(50))
    ad = versor.so3_adjoint(r)
    close(ad, sp(r).as_matrix(), 1e-15)
    # R Exp(theta) = Exp(R theta) R
    theta = RNG.normal(size=(len(r), 3))
    lhs = r * versor.so3_exp(theta)
    rhs = versor.so3_exp(np.einsum("nij,nj->ni", ad, theta)) * r
    same_rotation(lhs, rhs, 2e-15)


def _fd(f, theta, h=1e-6):
    """Central differences of a vector function of a 3-vector, columns d f / d theta_i."""
    cols = []
    for i in range(3):
        e = np.zeros(3)
        e[i] = h
        cols.append((f(theta + e) - f(theta - e)) / (2 * h))
    return np.stack(cols, axis=-1)


def _sola(theta):
    """Sola et al. eqs. 143-146 evaluated in 40-digit mpmath arithmetic, rounded once."""
    with mpmath.workdps(40):
        v = [mpmath.mpf(float(x)) for x in theta]
        t = mpmath.sqrt(sum(x * x for x in v))
        k = mpmath.matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
        k2 = k * k
        b, c = (1 - mpmath.cos(t)) / t**2, (t - mpmath.sin(t)) / t**3
        d = 1 / t**2 - (1 + mpmath.cos(t)) / (2 * t * mpmath.sin(t))
        eye = mpmath.eye(3)
        out = {"right": eye - b * k + c * k2, "left": eye + b * k + c * k2,
               "right_inverse": eye + k / 2 + d * k2, "left_inverse": eye - k / 2 + d * k2}
        return {w: np.array(m.tolist(), dtype=float) for w, m in out.items()}


@pytest.mark.parametrize("theta", [[0.3, -0.2, 1.1], [2.0, 1.0, -1.5], [0.0, 0.0, 3.1],
                                   [1e-3, 2e-3, -5e-4], [0.5, 0.5, 0.5]])
def test_so3_jacobians_against_finite_differences(theta):
    theta = np.asarray(theta)
    R = sst.Rotation.from_rotvec(theta)
    # Jr: Exp(theta + d) = Exp(theta) Exp(Jr d)
    jr = _fd(lambda t: (R.inv() * sst.Rotation.from_rotvec(t)).as_rotvec(), theta)
    # Jl: Exp(theta + d) = Exp(Jl d) Exp(theta)
    jl = _fd(lambda t: (sst.Rotation.from_rotvec(t) * R.inv()).as_rotvec(), theta)
    # Jr^-1: Log(R Exp(d)) = Log(R) + Jr^-1 d ; Jl^-1: Log(Exp(d) R) = Log(R) + Jl^-1 d
    jri = _fd(lambda d: (R * sst.Rotation.from_rotvec(d - theta)).as_rotvec(), theta)
    jli = _fd(lambda d: (sst.Rotation.from_rotvec(d - theta) * R).as_rotvec(), theta)
    close(versor.so3_right_jacobian(theta), jr, 1e-8)
    close(versor.so3_left_jacobian(theta), jl, 1e-8)
    close(versor.so3_right_jacobian_inverse(theta), jri, 1e-8)
    close(versor.so3_left_jacobian_inverse(theta), jli, 1e-8)


def test_so3_jacobians_closed_forms():
    theta = rotvecs(100)
    theta = theta[np.linalg.norm(theta, axis=1) > 1e-200]  # mpmath's t^3 would underflow
    for which, f in [("right", versor.so3_right_jacobian), ("left", versor.so3_left_jacobian),
                     ("right_inverse", versor.so3_right_jacobian_inverse),
                     ("left_inverse", versor.so3_left_jacobian_inverse)]:
        got = f(theta)
        ref = np.stack([_sola(t)[which] for t in theta])
        close(got, ref, 4e-15 if which in ("right", "left") else 1e-14)
    # inverses and transposes
    jr, jri = versor.so3_right_jacobian(theta), versor.so3_right_jacobian_inverse(theta)
    close(jr @ jri, np.broadcast_to(np.eye(3), jr.shape), 1e-14)
    close(versor.so3_left_jacobian(theta), np.swapaxes(jr, 1, 2), 1e-15)
    close(versor.so3_left_jacobian(-theta), jr, 1e-15)


def test_so3_jacobians_at_and_near_zero():
    """Exactly I at 0; the series branches (below 1 radian, and below eps^(1/4) for the
    first coefficient) against mpmath at tiny angles."""
    for f in [versor.so3_right_jacobian, versor.so3_left_jacobian,
              versor.so3_right_jacobian_inverse, versor.so3_left_jacobian_inverse]:
        close(f(np.zeros(3)), np.eye(3), 0.0)
    for theta in [[1e-5, -2e-5, 3e-5], [1e-9, 0.0, 0.0], [3e-4, 1e-4, 0.0], [0.0, 0.5, 0.1]]:
        ref = _sola(theta)
        close(versor.so3_right_jacobian(theta), ref["right"], 2e-16)
        close(versor.so3_left_jacobian(theta), ref["left"], 2e-16)
        close(versor.so3_right_jacobian_inverse(theta), ref["right_inverse"], 2e-16)
        close(versor.so3_left_jacobian_inverse(theta), ref["left_inverse"], 2e-16)


def test_jacobian_inverse_blows_up_at_two_pi():
    """Documented: no inverse at |theta| = 2 pi (sin(2 pi) rounds to 2.4e-16, not 0)."""
    j = versor.so3_right_jacobian_inverse([0.0, 0.0, 2 * np.pi])
    assert not np.all(np.abs(j[np.isfinite(j)]) < 1e12)


# ---- SE(3) ------------------------------------------------------------------------------


def twists(n):
    rho = RNG.normal(size=(n, 3)) * 3
    return np.concatenate([rho, rotvecs(n)[:n]], axis=1)


def test_se3_exp_log_match_scipy():
    tau = twists(100)
    x = versor.se3_exp(tau)
    assert isinstance(x, vt.RigidTransform) and len(x) == 100
    # scipy's exp coords are [theta, rho]
    ref = sst.RigidTransform.from_exp_coords(np.concatenate([tau[:, 3:], tau[:, :3]], axis=1))
    close(x.as_matrix(), ref.as_matrix(), 2e-14)
    back = versor.se3_log(vt.RigidTransform.from_matrix(ref.as_matrix()))
    close(back, tau, 5e-14)
    single = versor.se3_exp(tau[0])
    assert single.single and versor.se3_log(single).shape == (6,)


def test_se3_exp_is_expm_of_hat():
    tau = twists(20)
    hat = versor.se3_hat(tau)
    close(hat[:, 3, :], np.zeros((20, 4)), 0.0)
    close(hat[:, :3, 3], tau[:, :3], 0.0)
    close(hat[:, :3, :3], versor.so3_hat(tau[:, 3:]), 0.0)
    ref = np.stack([scipy.linalg.expm(h) for h in hat])
    close(versor.se3_exp(tau).as_matrix(), ref, 2e-14)
    close(versor.se3_vee(hat), tau, 0.0)


def test_se3_adjoint():
    x = versor.se3_exp(twists(30))
    ad = versor.se3_adjoint(x)
    assert ad.shape == (30, 6, 6)
    m = x.as_matrix()
    tau = twists(30)
    # X hat(tau) X^-1 = hat(Ad_X tau), the defining identity (linear, no exp needed)
    lhs = m @ versor.se3_hat(tau) @ np.linalg.inv(m)
    rhs = versor.se3_hat(np.einsum("nij,nj->ni", ad, tau))
    close(lhs, rhs, 5e-14)
    # block structure [R, [t]x R; 0, R]
    r, t = m[:, :3, :3], m[:, :3, 3]
    close(ad[:, :3, :3], r, 1e-15)
    close(ad[:, 3:, 3:], r, 1e-15)
    close(ad[:, 3:, :3], np.zeros((30, 3, 3)), 0.0)
    close(ad[:, :3, 3:], versor.so3_hat(t) @ r, 1e-14)


# ---- interpolation ----------------------------------------------------------------------

CURVES = [versor.Squad, versor.BezierSpline, versor.CatmullRom, versor.CumulativeBSpline]


def keys(n=6, seed=1):
    rng = np.random.default_rng(seed)
    times = np.cumsum(rng.uniform(0.5, 1.5, size=n))
    return times, vt.Rotation.from_rotvec(rng.normal(size=(n, 3)))


@pytest.mark.parametrize("cls", CURVES[:3])
def test_interpolating_curves_hit_keys(cls):
    times, rots = keys()
    c = cls(times, rots)
    same_rotation(c(times), rots, 2e-15)


def test_bspline_hits_ends_only():
    times, rots = keys()
    c = versor.CumulativeBSpline(times, rots)
    same_rotation(c(times[[0, -1]]), rots[[0, -1]], 2e-15)
    assert not c(times[2]).approx_equal(rots[2], atol=1e-3)


@pytest.mark.parametrize("cls", CURVES)
@pytest.mark.parametrize("frame", ["world", "body"])
def test_rates_against_finite_differences(cls, frame):
    """omega from central differences of the curve's rotations through scipy's Log, and
    alpha from central differences of omega."""
    times, rots = keys()
    c = cls(times, rots)
    # inside segments, away from the keys where the rates may jump
    t = (times[:-1] + times[1:]) / 2 + 0.1
    h = 1e-5
    ra, rb = sp(c(t - h)), sp(c(t + h))
    if frame == "world":
        fd = (rb * ra.inv()).as_rotvec() / (2 * h)
    else:
        fd = (ra.inv() * rb).as_rotvec() / (2 * h)
    w = c(t, 1, frame)
    assert w.shape == (len(t), 3) and w.dtype == np.float64
    close(w, fd, 2e-6 * max(1.0, np.max(np.abs(fd))))
    h = 1e-4
    fd_a = (c(t + h, 1, frame) - c(t - h, 1, frame)) / (2 * h)
    a = c(t, 2, frame)
    close(a, fd_a, 1e-4 * max(1.0, np.max(np.abs(fd_a))))
    # body = R^T world
    if frame == "body":
        close(sp(c(t)).apply(w), c(t, 1, "world"), 1e-12)


@pytest.mark.parametrize("cls", [versor.Squad, versor.CatmullRom, versor.BezierSpline])
def test_two_keys_are_slerp(cls):
    rots = vt.Rotation.from_rotvec([[0.1, -0.4, 0.2], [1.0, 0.5, -0.3]])
    c = cls([1.0, 3.0], rots)
    t = np.linspace(1.0, 3.0, 9)
    ref = sst.Slerp([1.0, 3.0], sp(rots))(t)
    same_rotation(c(t).as_quat(), ref.as_quat(), 1e-14)
    w = (sp(rots[0]).inv() * sp(rots[1])).as_rotvec() / 2.0
    close(c(t, 1, "body"), np.broadcast_to(w, (9, 3)), 1e-8)


def test_bspline_about_one_axis_is_the_scalar_b_spline():
    """Keys about z commute, so the cumulative B-spline is the uniform cubic B-spline of the
    angles (phantom points reflected), written here in the standard basis."""
    angles = np.array([0.0, 1.0, 0.5, 2.0, 1.0])
    times = np.arange(5.0) * 2.0  # dt = 2
    c = versor.CumulativeBSpline(times, vt.Rotation.from_euler("z", angles[:, None]))
    p = np.concatenate([[2 * angles[0] - angles[1]], angles, [2 * angles[-1] - angles[-2]]])
    t = np.linspace(0.0, 8.0, 33)
    i = np.minimum((t // 2).astype(int), 3)
    u = t / 2 - i
    basis = np.stack([(1 - u) ** 3, 3 * u**3 - 6 * u**2 + 4,
                      -3 * u**3 + 3 * u**2 + 3 * u + 1, u**3]) / 6
    d1 = np.stack([-3 * (1 - u) ** 2, 9 * u**2 - 12 * u, -9 * u**2 + 6 * u + 3, 3 * u**2]) / 6
    d2 = np.stack([6 * (1 - u), 18 * u - 12, -18 * u + 6, 6 * u]) / 6
    ctrl = np.stack([p[i + k] for k in range(4)])
    angle = np.sum(basis * ctrl, axis=0)
    same_rotation(c(t), vt.Rotation.from_euler("z", angle[:, None]), 2e-15)
    z = np.array([0.0, 0.0, 1.0])
    close(c(t, 1), np.sum(d1 * ctrl, axis=0)[:, None] / 2 * z, 1e-14)
    close(c(t, 2), np.sum(d2 * ctrl, axis=0)[:, None] / 4 * z, 1e-14)


def test_catmull_rom_tension_one_stops_at_keys():
    times, rots = keys()
    c = versor.CatmullRom(times, rots, tension=1.0)
    close(c(times[1:-1] + 1e-12, 1), np.zeros((len(times) - 2, 3)), 1e-6)
    # the default is Catmull-Rom, not at rest at interior keys
    assert np.min(np.linalg.norm(versor.CatmullRom(times, rots)(times[1:-1], 1), axis=1)) > 1e-3


def test_curve_shapes_and_single_key():
    times, rots = keys()
    c = versor.Squad(times, rots)
    assert c(times[0]).single
    assert c(np.full((2, 3), times[1]), 1).shape == (2, 3, 3)
    assert len(c(np.array([]))) == 0 and c(np.array([]), 2).shape == (0, 3)
    one = versor.CumulativeBSpline([2.0], rots[:1])
    same_rotation(one(2.0), rots[0], 1e-16)
    close(one(2.0, 1), np.zeros(3), 0.0)
    close(c.times, times, 0.0)


@pytest.mark.parametrize("cls", CURVES)
def test_curve_bad_input(cls):
    times, rots = keys()
    c = cls(times, rots)
    for t in [times[0] - 1.0, times[-1] + 1e-9, np.nan, np.inf]:
        with pytest.raises(ValueError, match="Cannot evaluate"):
            c([times[1], t])
    with pytest.raises(ValueError, match="order"):
        c(times[1], 3)
    with pytest.raises(ValueError, match="frame"):
        c(times[1], 1, "local")
    with pytest.raises(ValueError, match="increasing|Invalid keyframes"):
        cls(times[::-1], rots)
    with pytest.raises(ValueError, match="Invalid keyframes"):
        cls(np.r_[times[:-1], times[-2]], rots)
    with pytest.raises(ValueError, match="Invalid keyframes"):
        cls(np.r_[times[:-1], np.nan], rots)
    with pytest.raises(ValueError, match="as many"):
        cls(times[:-1], rots)
    with pytest.raises(ValueError):
        cls(np.array([]), rots[:0])
    with pytest.raises(TypeError):
        cls(times, rots.as_quat())
    with pytest.raises(ValueError):
        cls(times, rots[0])
    with pytest.raises(TypeError):
        c("a")


def test_kochanek_bartels_parameters_must_be_finite():
    times, rots = keys()
    with pytest.raises(ValueError, match="finite"):
        versor.CatmullRom(times, rots, bias=np.nan)
    # Finite, but the tangents' products overflow.
    with pytest.raises(ValueError, match="finite"):
        versor.CatmullRom(times, rots, tension=1e300, continuity=1e300, bias=1e300)


# ---- Euler angles -----------------------------------------------------------------------

SEQS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
SEQS = SEQS + [s.upper() for s in SEQS]


def _scipy_warns(r, seq):
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        sp(r).as_euler(seq)
    return any("Gimbal lock" in str(x.message) for x in w)


@pytest.mark.parametrize("seq", SEQS)
def test_gimbal_lock_per_convention(seq):
    proper = seq[0].lower() == seq[2].lower()
    locks = [0.0, np.pi] if proper else [-np.pi / 2, np.pi / 2]
    for lock in locks:
        for off, exact in [(0.0, True), (1e-9, False), (1e-5, False), (0.3, False)]:
            b = lock + off if lock < 1 else lock - off
            r = vt.Rotation.from_euler(seq, [0.4, b, -0.7])
            assert bool(versor.is_gimbal_locked(r, seq)) == exact, (lock, off)
            # scipy's warning (within 1e-7) is tol=1e-7
            assert bool(versor.is_gimbal_locked(r, seq, tol=1e-7)) == _scipy_warns(r, seq)
            close(versor.distance_to_gimbal_lock(r, seq), off, 1e-15 if off < 1e-3 else 1e-14)
    # vectorised: one call for a stack, of the stack's shape
    r = vt.Rotation.from_euler(seq, [[0.4, locks[0], 0.0], [0.4, 0.7, 0.1]])
    np.testing.assert_array_equal(versor.is_gimbal_locked(r, seq), [True, False])


def test_distance_to_gimbal_lock_closed_form():
    b = RNG.uniform(-np.pi / 2, np.pi / 2, 100)
    r = vt.Rotation.from_euler("ZYX", np.stack([RNG.uniform(-3, 3, 100), b,
                                                RNG.uniform(-3, 3, 100)], axis=1))
    close(versor.distance_to_gimbal_lock(r, "ZYX"), np.pi / 2 - np.abs(b), 1e-14)
    close(versor.distance_to_gimbal_lock(r[0], "ZYX", degrees=True),
          np.degrees(np.pi / 2 - abs(b[0])), 1e-12)


@pytest.mark.parametrize("seq", SEQS)
def test_make_compatible_unwraps_a_path(seq):
    """A smooth path through scipy's canonical angles (which jump by 2 pi, and between the
    two equivalent forms) becomes continuous, and every row stays the same rotation."""
    t = np.linspace(0, 1, 400)
    path = sst.Rotation.from_rotvec(np.stack([6 * t, 3 * np.sin(5 * t), 1 + t], axis=1))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        canon = path.as_euler(seq)
    out = versor.make_compatible(canon, seq)
    assert out.shape == canon.shape and out.dtype == np.float64
    close(out[0], canon[0], 0.0)
    same_rotation(sst.Rotation.from_euler(seq, out).as_quat(), path.as_quat(), 1e-14)
    # continuous wherever the angles are well conditioned (away from gimbal lock, where the
    # outer angles legitimately turn fast)
    far = versor.distance_to_gimbal_lock(vt.Rotation.from_quat(path.as_quat()), seq) > 0.1
    far = far[1:] & far[:-1]
    assert np.max(np.abs(np.diff(out, axis=0))[far]) < 0.2
    if seq[0].lower() != seq[2].lower():
        assert np.max(np.abs(np.diff(canon, axis=0))[far]) > 3.0  # scipy's do wrap


def test_make_compatible_alternative_form_and_degrees():
    # (170, 100, 190) is the same rotation as (-10, 80, 10), which is nearer (0, 80, 0)
    out = versor.make_compatible([[0, 80, 0], [170, 100, 190]], "ZYX", degrees=True)
    close(out, [[0, 80, 0], [-10, 80, 10]], 1e-12)
    same_rotation(vt.Rotation.from_euler("ZYX", out[1], degrees=True),
                  vt.Rotation.from_euler("ZYX", [170, 100, 190], degrees=True), 1e-15)
    assert versor.make_compatible(np.zeros((0, 3)), "xyz").shape == (0, 3)


def test_euler_bad_input():
    r = vt.Rotation.from_rotvec([0.1, 0.2, 0.3])
    for seq in ["xy", "xxy", "xYz", "abc", "xyzx"]:
        with pytest.raises(ValueError, match="Invalid Euler sequence"):
            versor.is_gimbal_locked(r, seq)
        with pytest.raises(ValueError, match="Invalid Euler sequence"):
            versor.make_compatible([[0.0, 0.0, 0.0]], seq)
    with pytest.raises(TypeError):
        versor.is_gimbal_locked(r, 3)
    with pytest.raises(TypeError):
        versor.is_gimbal_locked(r.as_quat(), "xyz")
    with pytest.raises(ValueError, match="tol"):
        versor.is_gimbal_locked(r, "xyz", tol=-1.0)
    with pytest.raises(ValueError, match="tol"):
        versor.is_gimbal_locked(r, "xyz", tol=np.nan)
    with pytest.raises(ValueError, match="non-finite"):
        versor.make_compatible([[0.0, np.nan, 0.0]], "xyz")
    with pytest.raises(ValueError, match="shape"):
        versor.make_compatible([0.0, 0.0, 0.0], "xyz")


# ---- swing-twist ------------------------------------------------------------------------


def test_swing_twist_of_a_known_product():
    swing = sst.Rotation.from_rotvec([0.3, -0.2, 0.0])  # axis perpendicular to z
    twist = sst.Rotation.from_rotvec([0.0, 0.0, -2.5])
    r = vt.Rotation.from_quat((swing * twist).as_quat())
    s, t = versor.swing_twist(r, [0.0, 0.0, 5.0])  # the axis need not be unit
    same_rotation(s.as_quat(), swing.as_quat(), 1e-15)
    same_rotation(t.as_quat(), twist.as_quat(), 1e-15)
    close(versor.twist_angle(r, [0, 0, 1]), -2.5, 1e-15)
    close(versor.twist_angle(r, [0, 0, -1]), 2.5, 1e-15)
    assert isinstance(versor.twist_angle(r, [0, 0, 1]), np.floating)


def test_swing_twist_properties_and_broadcasting():
    r = vt.Rotation.from_rotvec(rotvecs(100))
    axes = RNG.normal(size=(len(r), 3))
    n = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    s, t = versor.swing_twist(r, axes)
    same_rotation(s * t, r, 2e-15)
    close(np.cross(sp(t).as_rotvec(), n), np.zeros((len(r), 3)), 1e-14)
    close(np.sum(sp(s).as_rotvec() * n, axis=1), np.zeros(len(r)), 1e-14)
    # the swing's angle is the angle between n and R n
    rn = sp(r).apply(n)
    close(sp(s).magnitude(), np.arccos(np.clip(np.sum(n * rn, axis=1), -1, 1)), 2e-7)
    # signed angle: the twist about n
    ang = versor.twist_angle(r, axes)
    same_rotation(vt.Rotation.from_rotvec(n * ang[:, None]), t, 1e-15)
    # one axis for many rotations, many axes for one rotation, N-D
    s1, _ = versor.swing_twist(r, [0.0, 0.0, 1.0])
    assert len(s1) == len(r)
    assert versor.twist_angle(r[0], axes).shape == (len(r),)
    assert versor.twist_angle(vt.Rotation.from_quat(r[:6].as_quat().reshape(2, 3, 4)), axes[:3]).shape == (2, 3)
    with pytest.raises(ValueError):
        versor.twist_angle(r[:4], axes[:3])


def test_swing_twist_singular_and_bad_axis():
    r = vt.Rotation.from_rotvec([np.pi, 0.0, 0.0])
    s, t = versor.swing_twist(r, [0.0, 0.0, 1.0])
    close(t.magnitude(), 0.0, 0.0)
    same_rotation(s, r, 1e-16)
    for axis in [[0.0, 0.0, 0.0], [np.nan, 0.0, 1.0], [np.inf, 0.0, 0.0]]:
        with pytest.raises(ValueError, match="axis"):
            versor.swing_twist(r, axis)
        with pytest.raises(ValueError, match="axis"):
            versor.twist_angle(r, axis)


# ---- bad input and batches --------------------------------------------------------------

ARRAY_FUNCS = [
    (versor.so3_exp, 3), (versor.so3_hat, 3), (versor.so3_right_jacobian, 3),
    (versor.so3_left_jacobian, 3), (versor.so3_right_jacobian_inverse, 3),
    (versor.so3_left_jacobian_inverse, 3), (versor.se3_exp, 6), (versor.se3_hat, 6),
]
MATRIX_FUNCS = [(versor.so3_vee, 3), (versor.se3_vee, 4)]
ROTATION_FUNCS = [versor.so3_log, versor.so3_adjoint]
TRANSFORM_FUNCS = [versor.se3_log, versor.se3_adjoint]


def _awkward(good):
    ro = np.array(good)
    ro.setflags(write=False)
    big = np.zeros(good.shape[:-1] + (2 * good.shape[-1],))
    big[..., ::2] = good
    return [ro, big[..., ::2], np.asfortranarray(good), good.astype(np.float32), good.tolist()]


@pytest.mark.parametrize("f,k", ARRAY_FUNCS)
def test_array_functions_bad_input(f, k):
    good = RNG.normal(size=(4, k))
    ref = f(good)
    for a in _awkward(good):
        got = f(a)
        ref_cmp = f(np.asarray(a, dtype=np.float64))
        got_a = got.as_matrix() if hasattr(got, "as_matrix") else got
        ref_a = ref_cmp.as_matrix() if hasattr(ref_cmp, "as_matrix") else ref_cmp
        close(got_a, ref_a, 0.0)
    assert len(f(np.zeros((0, k)))) == 0
    for bad in [np.r_[good[0, :-1], np.nan], np.r_[good[0, :-1], np.inf]]:
        with pytest.raises(ValueError, match="non-finite"):
            f(bad)
    for bad in [np.ones(k + 1), 1.0, np.ones((2, k, 1))]:
        with pytest.raises(ValueError, match="shape"):
            f(bad)
    with pytest.raises(ValueError):
        f(good.astype(object))
    for bad in [np.full(k, "a"), good.astype(complex), None]:
        with pytest.raises(TypeError):
            f(bad)
    del ref


@pytest.mark.parametrize("f,n", MATRIX_FUNCS)
def test_matrix_functions_bad_input(f, n):
    good = RNG.normal(size=(3, n, n))
    for a in _awkward(good):
        close(f(a), f(np.asarray(a, dtype=np.float64)), 0.0)
    bad = good.copy()
    bad[1, 0, 1] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        f(bad)
    with pytest.raises(ValueError, match="shape"):
        f(np.ones((n, n + 1)))
    with pytest.raises(TypeError):
        f(None)


@pytest.mark.parametrize("f", ROTATION_FUNCS + TRANSFORM_FUNCS)
def test_group_functions_need_versor_objects(f):
    for bad in [np.eye(3), np.array([0.0, 0.0, 0.0, 1.0]), sst.Rotation.identity(), None]:
        with pytest.raises(TypeError, match="versor.transform"):
            f(bad)
    if f in ROTATION_FUNCS:
        assert len(f(vt.Rotation.from_quat(np.zeros((0, 4))))) == 0


@pytest.mark.parametrize("n", [5000, 40000])
def test_long_batches_match_short_ones(n):
    """Batches long enough to release the GIL and to split over threads give the results of
    one-row calls."""
    theta = RNG.normal(size=(n, 3))
    idx = [0, 1, n // 2, n - 1]
    close(versor.so3_right_jacobian(theta)[idx],
          np.stack([versor.so3_right_jacobian(theta[i]) for i in idx]), 0.0)
    r = versor.so3_exp(theta)
    close(versor.so3_log(r)[idx], np.stack([versor.so3_log(r[i]) for i in idx]), 0.0)
    times, rots = keys()
    c = versor.CumulativeBSpline(times, rots)
    t = np.linspace(times[0], times[-1], n)
    close(c(t, 1)[idx], np.stack([c(t[i], 1) for i in idx]), 0.0)
    ang = versor.make_compatible(sp(r).as_euler("xyz"), "xyz")
    assert ang.shape == (n, 3)
