//! The bodies of the library's fuzz targets (`fuzz/fuzz_targets/`), here so that the
//! stable-toolchain replay test (`crates/versor-cli/tests/fuzz_replay.rs`) runs the same code
//! on the committed corpus. Behind the hidden `fuzzing` feature; not part of the API.
//!
//! Each body reads structured input from libFuzzer's bytes ([`arbitrary::Unstructured`]) and
//! panics when an invariant breaks. The invariants are the library's promises: no panic on
//! any input; a fallible function returns its documented [`Error`] or a finite value; an
//! infallible one given finite input returns a finite value; and where the input is valid,
//! round trips hold within the accuracy targets of `ACCURACY.md`, measured as the largest
//! element of the difference between the two rotation matrices (so `q` and `-q`, or two Euler
//! triples of one rotation, count as equal).
//!
//! Numbers come from `Gen`: raw bit patterns half of the time, and otherwise the values
//! where float code breaks (NaN with payloads, signed zeros, subnormals, infinities, `1e308`,
//! `1e-308`, values near 0 and near pi), each possibly moved by a few ulps.

use alloc::vec::Vec;

use arbitrary::Unstructured;

use crate::{
    AxisAngle, BezierSpline, CumulativeBSpline, DavenportAxes, DualQuat, Error, EulerAngles,
    EulerConvention, Extrapolation, Frame, GibbsVector, KeyframeTrack, Mat3, Mat4, Mrp, Quat, Real,
    RigidTransform, RotationMatrix, RotationSpline, RotationVector, Squad, Twist, Vec3,
};

/// A float type the fuzzer can make from bytes.
trait Fuzz: Real + core::fmt::Debug {
    /// The accuracy target of one conversion (`ACCURACY.md`: 4e-15 in `f64`, 2e-6 in `f32`).
    const TARGET: f64;
    /// Any bit pattern.
    fn from_bits_of(u: &mut Unstructured) -> Self;
    /// Moves `self` by `k` ulps (through the bit pattern; crosses zero into the negatives).
    fn step(self, k: i8) -> Self;
}

impl Fuzz for f64 {
    const TARGET: f64 = 4e-15;
    fn from_bits_of(u: &mut Unstructured) -> Self {
        f64::from_bits(u.arbitrary().unwrap_or(0))
    }
    fn step(self, k: i8) -> Self {
        f64::from_bits(self.to_bits().wrapping_add_signed(i64::from(k)))
    }
}

impl Fuzz for f32 {
    const TARGET: f64 = 2e-6;
    fn from_bits_of(u: &mut Unstructured) -> Self {
        f32::from_bits(u.arbitrary().unwrap_or(0))
    }
    fn step(self, k: i8) -> Self {
        f32::from_bits(self.to_bits().wrapping_add_signed(i32::from(k)))
    }
}

/// The values where float code breaks, as `f64` (rounded for `f32`; the NaNs with payloads
/// are added per type by their bits).
const SPECIAL: [f64; 30] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e308,
    -1e308,
    f64::MAX,
    1e-308,
    -1e-308,
    f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e-300,
    1e-15,
    1e-8,
    -1e-8,
    core::f64::consts::PI,
    -core::f64::consts::PI,
    core::f64::consts::FRAC_PI_2,
    -core::f64::consts::FRAC_PI_2,
    core::f64::consts::TAU,
    core::f64::consts::PI - 1e-7,
    1e38,
    3.4e38,
    1e-45,
];

/// Numbers from the fuzzer's bytes.
struct Gen<'a, 'b> {
    u: &'a mut Unstructured<'b>,
}

impl Gen<'_, '_> {
    fn byte(&mut self) -> u8 {
        self.u.arbitrary().unwrap_or(0)
    }

    fn real<T: Fuzz>(&mut self) -> T {
        let b = self.byte();
        let x = match b % 4 {
            0 | 1 => return T::from_bits_of(self.u),
            2 => T::from_f64(SPECIAL[usize::from(b / 4) % SPECIAL.len()]),
            // A NaN with a payload (quiet or signalling, either sign).
            _ => T::from_f64(f64::NAN).step(i8::from_ne_bytes([b / 4 + 1])),
        };
        if b & 0x80 != 0 {
            let k: i8 = self.u.arbitrary().unwrap_or(1);
            x.step(k)
        } else {
            x
        }
    }

    fn vec3<T: Fuzz>(&mut self) -> Vec3<T> {
        Vec3::new(self.real(), self.real(), self.real())
    }

    fn quat<T: Fuzz>(&mut self) -> Quat<T> {
        Quat::new(self.real(), self.real(), self.real(), self.real())
    }

    /// A unit quaternion: a fuzzed one normalised, or the identity when that fails.
    fn unit<T: Fuzz>(&mut self) -> Quat<T> {
        self.quat().try_normalize().unwrap_or(Quat::IDENTITY)
    }

    fn array<T: Fuzz, const N: usize>(&mut self) -> [T; N] {
        core::array::from_fn(|_| self.real())
    }
}

/// The accuracy measure of `ACCURACY.md`: the largest element of `R(a) - R(b)`.
fn distance<T: Real>(a: Quat<T>, b: Quat<T>) -> f64 {
    matrix_distance(&a.to_rotation_matrix(), &b.to_rotation_matrix())
}

fn matrix_distance<T: Real>(a: &RotationMatrix<T>, b: &RotationMatrix<T>) -> f64 {
    let (a, b) = (a.as_mat3().to_rows_array(), b.as_mat3().to_rows_array());
    let mut d: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            d = d.max((a[i][j].to_f64() - b[i][j].to_f64()).abs());
        }
    }
    d
}

fn finite_vec<T: Real>(v: Vec3<T>) -> bool {
    v.x.is_finite() && v.y.is_finite() && v.z.is_finite()
}

fn finite_quat<T: Real>(q: Quat<T>) -> bool {
    q.to_array().iter().all(|x| x.is_finite())
}

fn all_finite<T: Real>(v: &[T]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// A unit quaternion within a few ulps.
fn assert_unit<T: Fuzz>(q: Quat<T>, what: &str) {
    assert!(finite_quat(q), "{what}: non-finite {q:?}");
    let n = q
        .to_array()
        .iter()
        .map(|x| x.to_f64() * x.to_f64())
        .sum::<f64>();
    assert!(
        (n - 1.0).abs() < 4.0 * T::TARGET,
        "{what}: |q|^2 = {n} for {q:?}"
    );
}

/// A rotation matrix: finite, orthonormal within the accuracy target, determinant +1.
fn assert_rotation<T: Fuzz>(m: &RotationMatrix<T>, what: &str) {
    let r = m
        .as_mat3()
        .to_rows_array()
        .map(|row| row.map(|x| x.to_f64()));
    assert!(
        r.iter().flatten().all(|x| x.is_finite()),
        "{what}: non-finite {r:?}"
    );
    for i in 0..3 {
        for j in 0..3 {
            let dot: f64 = (0..3).map(|k| r[i][k] * r[j][k]).sum();
            let want = if i == j { 1.0 } else { 0.0 };
            assert!(
                (dot - want).abs() < 8.0 * T::TARGET,
                "{what}: not orthonormal {r:?}"
            );
        }
    }
}

/// Two rotations equal within `k` conversions' accuracy.
fn assert_close<T: Fuzz>(a: Quat<T>, b: Quat<T>, k: f64, what: &str) {
    let d = distance(a, b);
    assert!(
        d <= k * T::TARGET,
        "{what}: {a:?} and {b:?} differ by {d:e}"
    );
}

/// `constructors`: the first byte picks the precision (bit 7: `f32`) and the entry point; the
/// rest gives the numbers. See the module documentation for the invariants.
pub fn fuzz_constructors(data: &[u8]) {
    let mut u = Unstructured::new(data);
    let mut g = Gen { u: &mut u };
    let sel = g.byte();
    if sel & 0x80 != 0 {
        constructors::<f32>(sel & 0x7f, &mut g);
    } else {
        constructors::<f64>(sel, &mut g);
    }
}

fn constructors<T: Fuzz>(sel: u8, g: &mut Gen) {
    match sel % 13 {
        0 => quat_normalize::<T>(g),
        1 => matrix::<T>(g),
        2 => euler::<T>(g),
        3 => rotvec::<T>(g),
        4 => axis_angle::<T>(g),
        5 => mrp::<T>(g),
        6 => gibbs::<T>(g),
        7 => six_d::<T>(g),
        8 => davenport::<T>(g),
        9 => swing_twist::<T>(g),
        10 => rigid::<T>(g),
        11 => lie::<T>(g),
        _ => arc::<T>(g),
    }
}

/// `Quat::try_normalize`, `inverse`, and the matrix round trip.
fn quat_normalize<T: Fuzz>(g: &mut Gen) {
    let q = g.quat::<T>();
    let finite = finite_quat(q);
    match q.try_normalize() {
        Ok(n) => {
            assert!(finite, "{q:?} normalised");
            assert_unit(n, "try_normalize");
            let m = n.to_rotation_matrix();
            assert_rotation(&m, "to_rotation_matrix");
            assert_close(n, m.to_quat(), 2.0, "quat -> matrix -> quat");
            // ZeroNorm is documented for an inverse that overflows (a tiny q).
            match q.inverse() {
                Ok(i) => assert!(finite_quat(i), "inverse of {q:?}: {i:?}"),
                Err(Error::ZeroNorm) => {}
                Err(e) => panic!("inverse of {q:?}: undocumented {e:?}"),
            }
        }
        Err(Error::NonFinite) => assert!(!finite, "{q:?}: NonFinite"),
        Err(Error::ZeroNorm) => assert!(
            finite && q.to_array().iter().all(|x| *x == T::ZERO),
            "{q:?}: ZeroNorm but not zero"
        ),
        Err(e) => panic!("{q:?}: undocumented {e:?}"),
    }
}

/// `RotationMatrix::from_mat3`, `from_mat3_with_tolerance`, `from_mat3_nearest`: a fuzzed
/// matrix, or the matrix of a fuzzed rotation with fuzzed errors added to it.
fn matrix<T: Fuzz>(g: &mut Gen) {
    let mode = g.byte();
    let mut rows: [[T; 3]; 3] = if mode & 1 == 0 {
        core::array::from_fn(|_| g.array())
    } else {
        g.unit::<T>().to_rotation_matrix().as_mat3().to_rows_array()
    };
    if mode & 2 != 0 {
        let (i, j) = (usize::from(mode / 4) % 3, usize::from(mode / 16) % 3);
        rows[i][j] = g.real();
    }
    let m = Mat3::from_rows_array(rows);
    let finite = rows.iter().flatten().all(|x| x.is_finite());
    let tol: T = g.real();
    // `from_mat3*` store the matrix as given when it is within the tolerance (documented),
    // so only `from_mat3_nearest` has to be a rotation to the accuracy target.
    for (name, tol, r) in [
        (
            "from_mat3",
            RotationMatrix::<T>::default_tolerance(),
            RotationMatrix::from_mat3(m),
        ),
        (
            "from_mat3_with_tolerance",
            tol,
            RotationMatrix::from_mat3_with_tolerance(m, tol),
        ),
        (
            "from_mat3_nearest",
            T::ZERO,
            RotationMatrix::from_mat3_nearest(m),
        ),
    ] {
        match r {
            Ok(r) => {
                assert!(finite, "{name}: accepted {rows:?}");
                let q = r.to_quat();
                // From a tolerance of 1/3 on, the accepted matrix may be far from every
                // rotation and its quaternion undefined (documented).
                if tol.to_f64() < 1.0 / 3.0 {
                    assert_unit(q, "matrix to_quat");
                }
                if tol == T::ZERO {
                    assert_rotation(&r, name);
                    let d = matrix_distance(&r, &q.to_rotation_matrix());
                    assert!(
                        d <= 4.0 * T::TARGET,
                        "{name}: matrix -> quat -> matrix {d:e}"
                    );
                } else {
                    let dev = r.as_mat3().orthonormality_error();
                    assert!(dev <= tol, "{name}: deviation {dev:?} above {tol:?}");
                }
            }
            Err(Error::NonFinite) => assert!(!finite, "{name}: NonFinite for {rows:?}"),
            Err(
                Error::NotOrthonormal { .. }
                | Error::Reflection
                | Error::Singular
                | Error::ZeroNorm,
            ) => {}
            Err(e) => panic!("{name}: undocumented {e:?} for {rows:?}"),
        }
    }
}

/// Euler angles in all 24 conventions: angles to rotation, rotation to angles and back.
fn euler<T: Fuzz>(g: &mut Gen) {
    let c = EulerConvention::ALL[usize::from(g.byte()) % 24];
    let angles: [T; 3] = g.array();
    let e = EulerAngles::new(c, angles);
    let q = e.to_quat();
    let m = e.to_rotation_matrix();
    if all_finite(&angles) {
        assert_unit(q, "Euler to_quat");
        assert_rotation(&m, "Euler to_rotation_matrix");
        assert_close(q, m.to_quat(), 4.0, "Euler: quat and matrix");
        let back = q.to_euler(c);
        assert!(all_finite(&back.angles), "{c}: to_euler {back:?}");
        assert_close(q, back.to_quat(), 4.0, "Euler round trip");
        assert!(back.distance_to_lock().is_finite());
    }
    let q = g.unit::<T>();
    for c in [c, c.dual()] {
        let e = q.to_euler(c);
        assert!(all_finite(&e.angles), "{c}: to_euler of {q:?}: {e:?}");
        assert_close(q, e.to_quat(), 4.0, "quat -> Euler -> quat");
        let from_m = q.to_rotation_matrix().to_euler(c);
        assert_close(q, from_m.to_quat(), 4.0, "matrix -> Euler -> quat");
    }
}

/// Rotation vectors: exp and log, and the matrix.
fn rotvec<T: Fuzz>(g: &mut Gen) {
    let r = RotationVector::new(g.vec3::<T>());
    let q = r.to_quat();
    if finite_vec(r.r) {
        assert_unit(q, "rotvec to_quat");
        let m = r.to_rotation_matrix();
        assert_rotation(&m, "rotvec to_rotation_matrix");
        assert_close(q, m.to_quat(), 4.0, "rotvec: quat and matrix");
        let back = RotationVector::from_quat(q);
        assert!(finite_vec(back.r), "from_quat {q:?}: {back:?}");
        assert!(back.angle().to_f64() <= core::f64::consts::PI * (1.0 + T::TARGET));
        assert_close(q, back.to_quat(), 4.0, "rotvec round trip");
    }
    let q = g.unit::<T>();
    let r = RotationVector::from_quat(q);
    assert!(finite_vec(r.r), "from_quat {q:?}: {r:?}");
    assert_close(q, r.to_quat(), 4.0, "quat -> rotvec -> quat");
    let from_m = RotationVector::from_rotation_matrix(&q.to_rotation_matrix());
    assert_close(q, from_m.to_quat(), 4.0, "matrix -> rotvec -> quat");
}

/// `AxisAngle::new`, `Quat::from_axis_angle`, `RotationVector::from_axis_angle`.
fn axis_angle<T: Fuzz>(g: &mut Gen) {
    let (axis, angle) = (g.vec3::<T>(), g.real::<T>());
    let finite = finite_vec(axis) && angle.is_finite();
    match AxisAngle::new(axis, angle) {
        Ok(a) => {
            assert!(finite, "AxisAngle::new({axis:?}, {angle:?}) accepted");
            assert!(finite_vec(a.axis()) && a.angle().is_finite(), "{a:?}");
            let q = a.to_quat();
            assert_unit(q, "AxisAngle to_quat");
            assert_close(
                q,
                a.to_rotation_matrix().to_quat(),
                4.0,
                "axis-angle matrix",
            );
            let back = AxisAngle::from_quat(q);
            assert_close(q, back.to_quat(), 4.0, "axis-angle round trip");
        }
        Err(Error::NonFinite) => assert!(!finite, "{axis:?} {angle:?}: NonFinite"),
        Err(Error::ZeroAxis | Error::ZeroNorm) => {}
        Err(e) => panic!("AxisAngle::new: undocumented {e:?}"),
    }
    for (name, r) in [
        ("Quat::from_axis_angle", Quat::from_axis_angle(axis, angle)),
        (
            "RotationVector::from_axis_angle",
            RotationVector::from_axis_angle(axis, angle).map(|r| r.to_quat()),
        ),
    ] {
        match r {
            Ok(q) => {
                assert!(finite, "{name}({axis:?}, {angle:?}) accepted");
                assert_unit(q, name);
            }
            Err(Error::NonFinite) => assert!(!finite, "{name}: NonFinite"),
            Err(Error::ZeroAxis | Error::ZeroNorm) => {}
            Err(e) => panic!("{name}: undocumented {e:?}"),
        }
    }
}

/// Modified Rodrigues parameters.
fn mrp<T: Fuzz>(g: &mut Gen) {
    let p = Mrp::new(g.vec3::<T>());
    if finite_vec(p.p) {
        let q = p.to_quat();
        assert_unit(q, "Mrp to_quat");
        assert_close(
            q,
            p.to_rotation_matrix().to_quat(),
            4.0,
            "Mrp: quat and matrix",
        );
        let back = Mrp::from_quat(q);
        assert!(finite_vec(back.p), "Mrp::from_quat {q:?}: {back:?}");
        assert_close(q, back.to_quat(), 4.0, "Mrp round trip");
        match p.shadow() {
            Ok(s) => assert_close(q, s.to_quat(), 4.0, "Mrp shadow"),
            Err(Error::ZeroNorm | Error::NonFinite) => {}
            Err(e) => panic!("shadow: undocumented {e:?}"),
        }
        assert!(p.angle().is_finite(), "Mrp angle of {p:?}");
    }
    let q = g.unit::<T>();
    let p = Mrp::from_quat(q);
    assert!(finite_vec(p.p), "Mrp::from_quat {q:?}: {p:?}");
    assert_close(q, p.to_quat(), 4.0, "quat -> Mrp -> quat");
}

/// Gibbs vectors (undefined at a half turn).
fn gibbs<T: Fuzz>(g: &mut Gen) {
    let v = GibbsVector::new(g.vec3::<T>());
    match v.to_quat() {
        Ok(q) => {
            assert_unit(q, "Gibbs to_quat");
            if let Ok(back) = GibbsVector::from_quat(q) {
                assert_close(q, back.to_quat().expect("finite"), 4.0, "Gibbs round trip");
            }
        }
        Err(Error::NonFinite) => assert!(!finite_vec(v.g), "{v:?}: NonFinite"),
        Err(e) => panic!("Gibbs to_quat: undocumented {e:?}"),
    }
    let q = g.unit::<T>();
    match GibbsVector::from_quat(q) {
        Ok(v) => {
            assert!(finite_vec(v.g), "{v:?}");
            let back = v.to_quat().expect("a finite Gibbs vector");
            assert_close(q, back, 4.0, "quat -> Gibbs -> quat");
        }
        Err(Error::HalfTurn | Error::NonFinite) => {}
        Err(e) => panic!("Gibbs from_quat: undocumented {e:?}"),
    }
}

/// The 6D representations (columns and rows).
fn six_d<T: Fuzz>(g: &mut Gen) {
    let v: [T; 6] = g.array();
    // Gram-Schmidt's documented orthogonality error, `eps / sin(angle(a1, a2))`.
    let unit = |a: [T; 3]| {
        let a = a.map(|x| x.to_f64());
        let m = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let a = a.map(|x| x / m);
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        a.map(|x| x / n)
    };
    let (a1, a2) = (unit([v[0], v[1], v[2]]), unit([v[3], v[4], v[5]]));
    let c = [
        a1[1] * a2[2] - a1[2] * a2[1],
        a1[2] * a2[0] - a1[0] * a2[2],
        a1[0] * a2[1] - a1[1] * a2[0],
    ];
    let sin = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    let bound = 8.0 * T::EPSILON.to_f64() / sin + 8.0 * T::TARGET;
    for (name, r) in [
        ("from_6d", RotationMatrix::from_6d(v)),
        ("from_6d_rows", RotationMatrix::from_6d_rows(v)),
    ] {
        match r {
            Ok(m) => {
                assert!(all_finite(&v), "{name} accepted {v:?}");
                let dev = m.as_mat3().orthonormality_error().to_f64();
                assert!(
                    dev <= bound,
                    "{name}: deviation {dev:e} above {bound:e} for {v:?}"
                );
                assert!(m.as_mat3().determinant().to_f64() > 0.5, "{name}: {m:?}");
                if let Ok(again) = RotationMatrix::from_6d(m.to_6d()) {
                    let d = matrix_distance(&m, &again);
                    assert!(d <= bound, "{name}: 6D round trip {d:e} for {v:?}");
                }
            }
            Err(Error::NonFinite) => assert!(!all_finite(&v), "{name}: NonFinite"),
            Err(Error::ParallelVectors | Error::ZeroNorm) => {}
            Err(e) => panic!("{name}: undocumented {e:?}"),
        }
    }
}

/// Davenport axes and angles.
fn davenport<T: Fuzz>(g: &mut Gen) {
    let frame = if g.byte() & 1 == 0 {
        Frame::Intrinsic
    } else {
        Frame::Extrinsic
    };
    let axes = [g.vec3::<T>(), g.vec3(), g.vec3()];
    let angles: [T; 3] = g.array();
    match DavenportAxes::new(frame, axes) {
        Ok(d) => {
            assert!(axes.iter().all(|a| finite_vec(*a)), "accepted {axes:?}");
            if all_finite(&angles) {
                let q = Quat::from_davenport(&d, angles);
                assert_unit(q, "from_davenport");
                let back = q.to_davenport(&d);
                assert!(all_finite(&back.angles), "to_davenport {back:?}");
                // Axes perpendicular only within 1e-7 (accepted, documented) do not reach
                // every rotation exactly: the round trip is off by up to about the dot
                // products of consecutive axes.
                let [e1, e2, e3] = d.axes().map(|a| a.cast::<f64>());
                let dots = e1.dot(e2).abs().max(e2.dot(e3).abs());
                let err = distance(q, back.to_quat());
                let bound = 8.0 * T::TARGET + 8.0 * dots;
                assert!(
                    err <= bound,
                    "Davenport {d:?} {angles:?}: {err:e} above {bound:e}"
                );
            }
        }
        Err(Error::NonFinite) => assert!(!axes.iter().all(|a| finite_vec(*a))),
        Err(Error::ZeroNorm | Error::NotPerpendicular { .. }) => {}
        Err(e) => panic!("DavenportAxes::new: undocumented {e:?}"),
    }
}

/// Swing-twist decomposition: `q = swing twist`, the twist about the axis.
fn swing_twist<T: Fuzz>(g: &mut Gen) {
    let q = if g.byte() & 1 == 0 {
        g.unit::<T>()
    } else {
        g.quat::<T>()
    };
    let axis = g.vec3::<T>();
    match q.swing_twist(axis) {
        Ok((swing, twist)) => {
            assert!(
                finite_quat(q) && finite_vec(axis),
                "accepted {q:?} {axis:?}"
            );
            assert_unit(swing, "swing");
            assert_unit(twist, "twist");
            let n = q.try_normalize().expect("accepted");
            assert_close(n, swing * twist, 4.0, "swing * twist");
            let a = q.twist_angle(axis).expect("the same checks as swing_twist");
            assert!(a.is_finite(), "twist_angle {a:?}");
        }
        Err(Error::NonFinite) => assert!(!(finite_quat(q) && finite_vec(axis))),
        Err(Error::ZeroNorm | Error::ZeroAxis) => {}
        Err(e) => panic!("swing_twist: undocumented {e:?}"),
    }
}

/// Rigid transforms and dual quaternions: construction, matrix and dual-quaternion round
/// trips, the inverse.
fn rigid<T: Fuzz>(g: &mut Gen) {
    let (q, t) = (g.quat::<T>(), g.vec3::<T>());
    match RigidTransform::try_new(q, t) {
        Ok(x) => {
            assert!(
                finite_quat(q) && finite_vec(t),
                "try_new accepted {q:?} {t:?}"
            );
            assert_unit(x.rotation, "rigid rotation");
            let scale = 1.0
                + [t.x, t.y, t.z]
                    .iter()
                    .map(|c| c.to_f64().abs())
                    .fold(0.0, f64::max);
            let m = x.to_mat4();
            if let Ok(y) = RigidTransform::from_mat4(&m) {
                assert_close(x.rotation, y.rotation, 4.0, "rigid mat4 round trip");
                let dt = x.translation.max_abs_diff(y.translation).to_f64();
                assert!(dt <= 4.0 * T::TARGET * scale, "translation {dt:e}");
            }
            let d = DualQuat::from_rigid(&x);
            assert!(d.is_finite() || scale > 1e30, "dual quat of {x:?}: {d:?}");
            // Below MAX / 4 so that `t = 2 d q*` does not overflow on the way back.
            if d.is_finite() && scale < T::MAX.to_f64() / 4.0 {
                let y = d.to_rigid();
                assert_close(x.rotation, y.rotation, 4.0, "dual quat round trip");
                let dt = x.translation.max_abs_diff(y.translation).to_f64();
                assert!(
                    dt <= 8.0 * T::TARGET * scale,
                    "dual quat translation {dt:e}"
                );
                match d.try_normalize() {
                    Ok(n) => assert!(n.is_finite()),
                    Err(Error::ZeroNorm | Error::NonFinite) => {}
                    Err(e) => panic!("DualQuat::try_normalize: undocumented {e:?}"),
                }
            }
            let i = x.inverse();
            assert_unit(i.rotation, "rigid inverse");
        }
        Err(Error::NonFinite) => assert!(!(finite_quat(q) && finite_vec(t))),
        Err(Error::ZeroNorm) => {}
        Err(e) => panic!("RigidTransform::try_new: undocumented {e:?}"),
    }
    let rows: [[T; 4]; 4] = core::array::from_fn(|_| g.array());
    if let Ok(x) = RigidTransform::from_mat4(&Mat4::from_rows_array(rows)) {
        assert!(
            rows.iter().flatten().all(|x| x.is_finite()),
            "from_mat4 accepted"
        );
        assert_unit(x.rotation, "from_mat4 rotation");
        assert!(finite_vec(x.translation));
    }
}

/// SO(3) and SE(3) exp and log.
fn lie<T: Fuzz>(g: &mut Gen) {
    let theta = g.vec3::<T>();
    let q = Quat::exp(theta);
    let m = RotationMatrix::exp(theta);
    if finite_vec(theta) {
        assert_unit(q, "Quat::exp");
        assert_rotation(&m, "RotationMatrix::exp");
        assert_close(q, m.to_quat(), 4.0, "SO(3) exp: quat and matrix");
        let l = q.log();
        assert!(finite_vec(l), "log of {q:?}: {l:?}");
        assert_close(q, Quat::exp(l), 4.0, "Exp(Log(q))");
        let l = m.log();
        assert!(finite_vec(l), "matrix log: {l:?}");
    }
    let tau = Twist::new(g.vec3::<T>(), theta);
    let x = RigidTransform::exp(tau);
    if tau.is_finite() {
        assert_unit(x.rotation, "SE(3) exp");
        let big = [tau.linear.x, tau.linear.y, tau.linear.z]
            .iter()
            .any(|c| c.to_f64().abs() > 1e30 || c.to_f64().abs() < 1e-30 && *c != T::ZERO);
        if finite_vec(x.translation) && !big {
            let l = x.log();
            assert!(l.is_finite(), "SE(3) log of {x:?}: {l:?}");
            let y = RigidTransform::exp(l);
            assert_close(x.rotation, y.rotation, 4.0, "SE(3) Exp(Log)");
        }
    }
}

/// `Quat::from_rotation_arc`: the shortest rotation taking one direction to another.
fn arc<T: Fuzz>(g: &mut Gen) {
    let (a, b) = (g.vec3::<T>(), g.vec3::<T>());
    match Quat::from_rotation_arc(a, b) {
        Ok(q) => {
            assert!(finite_vec(a) && finite_vec(b), "accepted {a:?} {b:?}");
            assert_unit(q, "from_rotation_arc");
        }
        Err(Error::NonFinite) => assert!(!(finite_vec(a) && finite_vec(b))),
        Err(Error::ZeroNorm | Error::ZeroAxis) => {}
        Err(e) => panic!("from_rotation_arc: undocumented {e:?}"),
    }
}

/// `interpolation`: a keyframe track (its times fuzzed: duplicates, unsorted, NaN, huge
/// spans; its rotations fuzzed), every interpolator built on it, evaluated at fuzzed times.
/// `KeyframeTrack::new` returns its documented error or a track; an evaluation returns its
/// documented error or a unit quaternion and a finite motion. The first byte picks the
/// precision (bit 7: `f32`).
pub fn fuzz_interpolation(data: &[u8]) {
    let mut u = Unstructured::new(data);
    let mut g = Gen { u: &mut u };
    let sel = g.byte();
    if sel & 0x80 != 0 {
        interpolation::<f32>(sel, &mut g);
    } else {
        interpolation::<f64>(sel, &mut g);
    }
}

fn interpolation<T: Fuzz>(sel: u8, g: &mut Gen) {
    let n = usize::from(g.byte() % 9);
    let sorted = sel & 0x40 != 0;
    let mut times: Vec<T> = (0..n).map(|_| g.real()).collect();
    if sorted {
        // Mostly valid tracks, to reach the evaluation: the fuzzed times, sorted.
        times.sort_by(|a, b| a.partial_cmp(b).unwrap_or(core::cmp::Ordering::Equal));
    }
    let rotations: Vec<Quat<T>> = (0..n)
        .map(|_| if sel & 0x20 != 0 { g.quat() } else { g.unit() })
        .collect();
    let track = match KeyframeTrack::new(times.clone(), rotations) {
        Ok(t) => t,
        Err(
            Error::EmptyTrack
            | Error::LengthMismatch
            | Error::NonFinite
            | Error::ZeroNorm
            | Error::DuplicateTime { .. }
            | Error::UnsortedTimes { .. },
        ) => return,
        Err(e) => panic!("KeyframeTrack::new: undocumented {e:?}"),
    };
    let samples: Vec<T> = (0..4)
        .map(|i| match g.byte() % 3 {
            // A key time, a time between two keys, or any number.
            0 => times[i % n],
            1 => {
                let (a, b) = (times[i % n], times[(i + 1) % n]);
                a + (b - a) * T::HALF
            }
            _ => g.real(),
        })
        .collect();
    let check = |name: &str, r: Result<Quat<T>, Error>, t: T| match r {
        Ok(q) => assert_unit(q, &alloc::format!("{name}({t:?}) on {track:?}")),
        Err(Error::NonFinite) => assert!(!t.is_finite(), "{name}({t:?}): NonFinite"),
        Err(Error::OutOfRange { .. }) => {
            assert!(
                t < track.start() || t > track.end(),
                "{name}({t:?}): OutOfRange"
            )
        }
        Err(e) => panic!("{name}({t:?}): undocumented {e:?}"),
    };
    // Keys closer than `1 / sqrt(MAX)` (with a margin) may overflow the rates (documented on
    // `Motion`), in a RotationSpline also on the neighbouring segments (documented there).
    let short = track
        .times()
        .windows(2)
        .any(|w| (w[1] - w[0]).to_f64() < 1e3 / T::MAX.to_f64().sqrt());
    let check_motion = |name: &str, r: Result<crate::Motion<T>, Error>, t: T| match r {
        Ok(m) if short => assert_unit(m.rotation, &alloc::format!("{name} motion({t:?})")),
        Ok(m) => {
            assert_unit(m.rotation, &alloc::format!("{name} motion({t:?})"));
            assert!(
                finite_vec(m.angular_velocity),
                "{name} motion({t:?}): {m:?} on {track:?}"
            );
            // The acceleration holds the squared velocity (documented on `Motion`).
            let fast = m.angular_velocity.length().to_f64() > T::MAX.to_f64().sqrt() * 1e-3;
            assert!(
                fast || finite_vec(m.angular_acceleration),
                "{name} motion({t:?}): {m:?} on {track:?}"
            );
        }
        Err(Error::NonFinite | Error::OutOfRange { .. }) => {}
        Err(e) => panic!("{name} motion({t:?}): undocumented {e:?}"),
    };
    let which = sel & 0x1f;
    for &t in &samples {
        match which % 6 {
            0 => {
                check("slerp", track.slerp(t), t);
                check_motion("slerp", track.slerp_motion(t), t);
            }
            1 => {
                let s = Squad::new(track.clone());
                check("squad", s.eval(t), t);
                check_motion("squad", s.motion(t), t);
            }
            2 => {
                let s = BezierSpline::shoemake(track.clone());
                check("shoemake", s.eval(t), t);
                check_motion("shoemake", s.motion(t), t);
                let c = BezierSpline::catmull_rom(track.clone());
                check("catmull_rom", c.eval(t), t);
                check_motion("catmull_rom", c.motion(t), t);
            }
            3 => {
                let (a, b, c) = (g.real(), g.real(), g.real());
                match BezierSpline::kochanek_bartels(track.clone(), a, b, c) {
                    Ok(s) => {
                        let name = alloc::format!("kochanek_bartels{:?}", (a, b, c));
                        check(&name, s.eval(t), t);
                        check_motion(&name, s.motion(t), t);
                    }
                    // Documented: non-finite parameters, or tangents that overflow.
                    Err(Error::NonFinite) => {}
                    Err(e) => panic!("kochanek_bartels: undocumented {e:?}"),
                }
            }
            4 => {
                let s = CumulativeBSpline::new(track.clone());
                check("bspline", s.eval(t), t);
                check_motion("bspline", s.motion(t), t);
            }
            _ => match RotationSpline::new(track.clone()) {
                Ok(s) => {
                    check("RotationSpline", s.eval(t), t);
                    check_motion("RotationSpline", s.motion(t), t);
                    for mode in [Extrapolation::Error, Extrapolation::Continue] {
                        match s.eval_with(t, mode) {
                            Ok(q) => assert_unit(
                                q,
                                &alloc::format!("eval_with({t:?}, {mode:?}) on {track:?}"),
                            ),
                            Err(Error::NonFinite | Error::OutOfRange { .. }) => {}
                            Err(e) => panic!("eval_with: undocumented {e:?}"),
                        }
                    }
                }
                Err(Error::Singular) => {} // documented: gaps out of range, a diverging iteration
                Err(e) => panic!("RotationSpline::new: undocumented {e:?}"),
            },
        }
    }
    // Two-key slerp with fuzzed parameters.
    let (a, b, s) = (g.unit::<T>(), g.unit::<T>(), g.real::<T>());
    // Extrapolation beyond |t| ~ 1e15 is not determined (documented).
    let q = a.slerp(b, s);
    let in_range = s.is_finite() && s.to_f64().abs() < 1e12;
    if in_range {
        assert_unit(q, &alloc::format!("slerp({s:?})"));
    }
    match a.try_slerp(b, s) {
        Ok(q) if in_range => assert_unit(q, &alloc::format!("try_slerp({s:?})")),
        Ok(q) => assert!(finite_quat(q), "try_slerp({s:?}): {q:?}"),
        Err(Error::NonFinite | Error::ZeroNorm | Error::OutOfRange { .. }) => {}
        Err(e) => panic!("try_slerp: undocumented {e:?}"),
    }
}

/// `serde_json`: the first byte picks the type and precision, the rest is JSON. A decode
/// returns an error or a value valid per the type's checks (see `interop/with_serde.rs`),
/// which re-serialises and decodes to the same value.
pub fn fuzz_serde_json(data: &[u8]) {
    let Some((&sel, json)) = data.split_first() else {
        return;
    };
    if sel & 0x80 != 0 {
        serde::<f32>(sel & 0x7f, json);
    } else {
        serde::<f64>(sel, json);
    }
}

fn serde<T>(sel: u8, json: &[u8])
where
    T: Fuzz + serde::Serialize + for<'de> serde::Deserialize<'de>,
{
    // The unchecked types take any number; in `f32` a JSON number beyond `f32::MAX` becomes
    // infinity (serde's `f64 as f32`), which serde_json writes as `null` (documented in
    // `interop/with_serde.rs`): those may not round-trip. The checked types reject it.
    let open = true;
    match sel % 11 {
        0 => round_trip::<Vec3<T>>(json, open, |_| {}),
        1 => round_trip::<crate::Vec4<T>>(json, open, |_| {}),
        2 => round_trip::<Quat<T>>(json, false, |q| {
            assert!(finite_quat(*q), "{q:?}");
            q.try_normalize().expect("a decoded quaternion normalises");
        }),
        3 => round_trip::<Mat3<T>>(json, open, |_| {}),
        4 => round_trip::<Mat4<T>>(json, open, |_| {}),
        5 => round_trip::<RotationMatrix<T>>(json, false, |m| {
            let dev = m.as_mat3().orthonormality_error();
            assert!(dev <= RotationMatrix::<T>::default_tolerance(), "{m:?}");
        }),
        6 => round_trip::<crate::Affine3<T>>(json, open, |_| {}),
        7 => round_trip::<crate::Shear<T>>(json, open, |_| {}),
        8 => round_trip::<AxisAngle<T>>(json, false, |a| {
            assert!(finite_vec(a.axis()) && a.angle().is_finite(), "{a:?}");
            assert_unit(a.to_quat(), "decoded axis-angle");
        }),
        9 => round_trip::<RotationVector<T>>(json, false, |r| assert!(finite_vec(r.r), "{r:?}")),
        _ => {
            round_trip::<EulerConvention>(json, false, |_| {});
            round_trip::<EulerAngles<T>>(json, open, |_| {});
        }
    }
}

/// Decodes `json` as `V`; a success is checked by `valid`, serialised, and decoded again to
/// an equal value (its JSON text equal to the first re-serialisation). A non-finite number
/// (written `null`) is allowed only where `may_overflow`.
fn round_trip<V>(json: &[u8], may_overflow: bool, valid: impl Fn(&V))
where
    V: serde::Serialize + for<'de> serde::Deserialize<'de> + core::fmt::Debug,
{
    let Ok(v) = serde_json::from_slice::<V>(json) else {
        return;
    };
    valid(&v);
    let text = serde_json::to_string(&v).expect("a decoded value serialises");
    if text.contains("null") {
        assert!(
            may_overflow,
            "{v:?}: decoded with a non-finite number ({text})"
        );
        return;
    }
    let again: V = serde_json::from_str(&text)
        .unwrap_or_else(|e| panic!("{v:?} re-serialised as {text} does not decode: {e}"));
    let text2 = serde_json::to_string(&again).expect("serialises");
    assert_eq!(text, text2, "{v:?}: JSON round trip changed the value");
}
