//! Homogeneous transforms as the lecture defines them: axis rotations, shears, scales,
//! translations, the homogeneous divide, inverses, products, determinants and the
//! `T * R * S * H` decomposition. Every check runs in f32 and in f64.
//!
//! Error measure: the largest element of the difference (`assert_close!`). Tolerances are
//! multiples of the precision's epsilon (`tol::<T>`), times the magnitude that rounding errors
//! scale with where one exists (the size of the points, `|A| |B| |C|` for a product, the
//! condition number for an inverse or a decomposition). References are computed in f64 from the
//! inputs *as rounded to `T`*, so they measure the library's arithmetic, not the rounding of
//! the inputs.
//!
//! Proptest cases are drawn as f64 and converted with `common::t::<T>`; each generic check runs
//! once per precision (`prop_f32::*`, `prop_f64::*`; fixed examples in `f32_tests::*`,
//! `f64_tests::*`).

mod common;

use common::{t, tol};
use core::f64::consts::PI;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use versor::{
    Affine3, AxisAngle, Error, EulerConvention, Mat3, Mat4, Real, RotationMatrix, Shear, Vec3, Vec4,
};

type Check = Result<(), TestCaseError>;

// ---------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------

/// `x` rounded to `T`, back in f64: the value the library actually sees.
fn rnd<T: Real>(x: f64) -> f64 {
    t::<T>(x).to_f64()
}

fn v3<T: Real>(a: [f64; 3]) -> Vec3<T> {
    Vec3::new(t(a[0]), t(a[1]), t(a[2]))
}

fn m3<T: Real>(a: [f64; 9]) -> Mat3<T> {
    Mat3::from_rows_array([
        [t(a[0]), t(a[1]), t(a[2])],
        [t(a[3]), t(a[4]), t(a[5])],
        [t(a[6]), t(a[7]), t(a[8])],
    ])
}

fn m4<T: Real>(a: [f64; 16]) -> Mat4<T> {
    let mut r = [[T::ZERO; 4]; 4];
    for (k, v) in a.iter().enumerate() {
        r[k / 4][k % 4] = t(*v);
    }
    Mat4::from_rows_array(r)
}

/// The six factors `[xy, xz, yx, yz, zx, zy]`.
fn shear6<T: Real>(h: [f64; 6]) -> Shear<T> {
    Shear {
        xy: t(h[0]),
        xz: t(h[1]),
        yx: t(h[2]),
        yz: t(h[3]),
        zx: t(h[4]),
        zy: t(h[5]),
    }
}

fn rows3<T: Real>(m: &Mat3<T>) -> [[f64; 3]; 3] {
    m.to_rows_array().map(|r| r.map(|v| v.to_f64()))
}

fn rows4<T: Real>(m: &Mat4<T>) -> [[f64; 4]; 4] {
    m.to_rows_array().map(|r| r.map(|v| v.to_f64()))
}

/// `|a| |b|` (elementwise absolute values, then the matrix product), in f64.
fn abs_mul<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N]) -> [[f64; N]; N] {
    let mut r = [[0.0; N]; N];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e = (0..N).map(|k| a[i][k].abs() * b[k][j].abs()).sum();
        }
    }
    r
}

fn max_abs<const N: usize>(a: &[[f64; N]; N]) -> f64 {
    a.iter().flatten().fold(0.0, |m: f64, v| m.max(v.abs()))
}

/// The infinity norm (largest absolute row sum).
fn inf_norm<const N: usize>(a: &[[f64; N]; N]) -> f64 {
    a.iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The determinant by the Leibniz formula (expansion along the first row), in f64; with
/// `abs` the permanent of `|a|`, the magnitude the rounding error of a determinant scales with.
fn leibniz(a: &[Vec<f64>], abs: bool) -> f64 {
    if a.len() == 1 {
        return if abs { a[0][0].abs() } else { a[0][0] };
    }
    let mut s = 0.0;
    for j in 0..a.len() {
        let minor: Vec<Vec<f64>> = a[1..]
            .iter()
            .map(|r| {
                r.iter()
                    .enumerate()
                    .filter(|(k, _)| *k != j)
                    .map(|(_, v)| *v)
                    .collect()
            })
            .collect();
        let term = a[0][j] * leibniz(&minor, abs);
        s += if abs {
            term.abs()
        } else if j % 2 == 0 {
            term
        } else {
            -term
        };
    }
    s
}

fn det_ref<const N: usize>(a: &[[f64; N]; N]) -> f64 {
    leibniz(&a.iter().map(|r| r.to_vec()).collect::<Vec<_>>(), false)
}

fn perm_abs<const N: usize>(a: &[[f64; N]; N]) -> f64 {
    leibniz(&a.iter().map(|r| r.to_vec()).collect::<Vec<_>>(), true)
}

/// Replaces element `(i, j)` of a 4x4.
fn set4<T: Real>(m: &Mat4<T>, i: usize, j: usize, v: T) -> Mat4<T> {
    let mut r = m.to_rows_array();
    r[i][j] = v;
    Mat4::from_rows_array(r)
}

/// A rotation drawn either as intrinsic ZYX Euler angles (the lecture's `R_z R_y R_x`) or as
/// an axis and an angle.
#[derive(Clone, Copy, Debug)]
enum RotSpec {
    Euler([f64; 3]),
    AxisAngle([f64; 3], f64),
}

impl RotSpec {
    fn build<T: Real>(self) -> RotationMatrix<T> {
        match self {
            RotSpec::Euler(a) => {
                RotationMatrix::from_euler(EulerConvention::INTRINSIC_ZYX, a.map(t))
            }
            RotSpec::AxisAngle(axis, angle) => AxisAngle::new(v3(axis), t(angle))
                .expect("axis is non-zero")
                .to_rotation_matrix(),
        }
    }
}

fn rot_spec() -> impl Strategy<Value = RotSpec> {
    prop_oneof![
        prop::array::uniform3(-PI..PI).prop_map(RotSpec::Euler),
        (
            prop::array::uniform3(-1.0..1.0f64).prop_filter("axis too short", |a| a
                .iter()
                .map(|x| x * x)
                .sum::<f64>()
                > 0.01),
            -PI..PI
        )
            .prop_map(|(a, th)| RotSpec::AxisAngle(a, th)),
    ]
}

fn angle() -> impl Strategy<Value = f64> {
    -PI..PI
}

/// An angle with magnitude in [0.3, pi - 0.3], either sign: away from 0 and from pi.
fn angle_away() -> impl Strategy<Value = f64> {
    (0.3..PI - 0.3, any::<bool>()).prop_map(|(m, neg)| if neg { -m } else { m })
}

fn point(r: f64) -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-r..r)
}

fn non_finite() -> impl Strategy<Value = f64> {
    prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)]
}

/// A well-conditioned affine transform: `T * R * S * H_upper * H_lower` with scales in
/// [0.5, 2], all six shear factors in [-0.5, 0.5] (split into two unit-triangular shears so the
/// determinant cannot vanish) and translation in [-10, 10].
#[derive(Clone, Copy, Debug)]
struct AffSpec {
    rot: RotSpec,
    scale: [f64; 3],
    shear: [f64; 6],
    tr: [f64; 3],
}

impl AffSpec {
    fn build<T: Real>(&self) -> Affine3<T> {
        let h = shear6::<T>(self.shear);
        let upper = Shear::upper(h.xy, h.xz, h.yz);
        let lower = Shear {
            yx: h.yx,
            zx: h.zx,
            zy: h.zy,
            ..Shear::IDENTITY
        };
        Affine3::from_translation(v3(self.tr))
            * Affine3::from_rotation(self.rot.build())
            * Affine3::from_scale(v3(self.scale))
            * Affine3::from_shear(upper)
            * Affine3::from_shear(lower)
    }
}

fn aff_spec() -> impl Strategy<Value = AffSpec> {
    (
        rot_spec(),
        prop::array::uniform3(0.5..2.0f64),
        prop::array::uniform6(-0.5..0.5f64),
        point(10.0),
    )
        .prop_map(|(rot, scale, shear, tr)| AffSpec {
            rot,
            scale,
            shear,
            tr,
        })
}

/// A general affine transform with linear part and translation elements in [-r, r].
fn any_affine<T: Real>(lin: [f64; 9], tr: [f64; 3]) -> Affine3<T> {
    Affine3::new(m3(lin), v3(tr))
}

/// An OpenGL-style perspective projection (camera looks down -z; `w' = -z`).
fn perspective<T: Real>(fovy: f64, aspect: f64, near: f64, far: f64) -> Mat4<T> {
    let f = 1.0 / (fovy / 2.0).tan();
    m4([
        f / aspect,
        0.0,
        0.0,
        0.0,
        0.0,
        f,
        0.0,
        0.0,
        0.0,
        0.0,
        (far + near) / (near - far),
        2.0 * far * near / (near - far),
        0.0,
        0.0,
        -1.0,
        0.0,
    ])
}

/// Runs each generic check `fn check<T: Real>(args) -> Check` as a proptest, once in f32
/// (`prop_f32::name`) and once in f64 (`prop_f64::name`).
macro_rules! props {
    ($(fn $name:ident($($arg:ident in $strat:expr),+ $(,)?) => $check:ident;)*) => {
        mod prop_f32 {
            use super::*;
            proptest! {
                // Failing cases are printed, not written next to the sources.
                #![proptest_config(ProptestConfig {
                    failure_persistence: None,
                    ..ProptestConfig::default()
                })]
                $( #[test] fn $name($($arg in $strat),+) { $check::<f32>($($arg),+)?; } )*
            }
        }
        mod prop_f64 {
            use super::*;
            proptest! {
                #![proptest_config(ProptestConfig {
                    failure_persistence: None,
                    ..ProptestConfig::default()
                })]
                $( #[test] fn $name($($arg in $strat),+) { $check::<f64>($($arg),+)?; } )*
            }
        }
    };
}

// ---------------------------------------------------------------------------------------------
// Rotations
// ---------------------------------------------------------------------------------------------

/// Every form of R_x, R_y, R_z is the lecture's direction-cosine matrix, orthonormal with
/// determinant +1, and leaves its own axis fixed.
fn check_axis_rotations<T: Real>(theta: f64) -> Check {
    let th = t::<T>(theta);
    let (s, c) = th.to_f64().sin_cos();
    let lecture = [
        [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    ];
    let forms: [(&str, [Mat3<T>; 3]); 3] = [
        (
            "Mat3",
            [
                Mat3::rotation_x(th),
                Mat3::rotation_y(th),
                Mat3::rotation_z(th),
            ],
        ),
        (
            "RotationMatrix",
            [
                RotationMatrix::rotation_x(th).to_mat3(),
                RotationMatrix::rotation_y(th).to_mat3(),
                RotationMatrix::rotation_z(th).to_mat3(),
            ],
        ),
        (
            "Mat4",
            [
                Mat4::rotation_x(th).linear(),
                Mat4::rotation_y(th).linear(),
                Mat4::rotation_z(th).linear(),
            ],
        ),
    ];
    for (name, ms) in forms {
        for (axis, m) in ms.iter().enumerate() {
            let expected = Mat3::from_rows_array(lecture[axis]);
            assert_close!(
                m.cast::<f64>(),
                expected,
                tol::<T>(1.0),
                "{name} axis {axis} {theta}"
            );
            assert_close!(
                m.orthonormality_error().to_f64(),
                0.0,
                tol::<T>(4.0),
                "{name} axis {axis} {theta}"
            );
            assert_close!(
                m.determinant().to_f64(),
                1.0,
                tol::<T>(4.0),
                "{name} axis {axis} {theta}"
            );
            assert_eq!(
                *m * Vec3::unit(axis),
                Vec3::unit(axis),
                "{name} axis {axis}"
            );
        }
    }
    // The 4x4 forms are the 3x3 block and nothing else.
    let pairs = [
        (Mat4::rotation_x(th), Mat3::rotation_x(th)),
        (Mat4::rotation_y(th), Mat3::rotation_y(th)),
        (Mat4::rotation_z(th), Mat3::rotation_z(th)),
    ];
    for (m4, m3) in pairs {
        assert_eq!(m4, Mat4::from_mat3(m3));
        assert!(m4.is_affine());
        assert_eq!(m4.translation(), Vec3::ZERO);
    }
    Ok(())
}

/// The lecture's arbitrary rotation `R = R_z R_y R_x` is the intrinsic ZYX Euler rotation; it
/// too is orthonormal with determinant +1.
fn check_euler_product<T: Real>(a: [f64; 3]) -> Check {
    let [z, y, x] = a.map(t::<T>);
    let product = Mat3::rotation_z(z) * Mat3::rotation_y(y) * Mat3::rotation_x(x);
    let euler = RotationMatrix::from_euler(EulerConvention::INTRINSIC_ZYX, [z, y, x]);
    assert_close!(*euler.as_mat3(), product, tol::<T>(12.0), "{a:?}");
    assert_close!(
        product.orthonormality_error().to_f64(),
        0.0,
        tol::<T>(8.0),
        "{a:?}"
    );
    assert_close!(product.determinant().to_f64(), 1.0, tol::<T>(8.0), "{a:?}");
    let e = euler.as_mat3();
    assert_close!(
        e.orthonormality_error().to_f64(),
        0.0,
        tol::<T>(16.0),
        "{a:?}"
    );
    assert_close!(e.determinant().to_f64(), 1.0, tol::<T>(16.0), "{a:?}");
    Ok(())
}

/// Rotations preserve lengths (distance to the origin), distances between points and the
/// cross product (handedness); with a translation added, distances are still preserved.
fn check_rotations_preserve_distances<T: Real>(
    rot: RotSpec,
    theta: f64,
    p: [f64; 3],
    q: [f64; 3],
    tr: [f64; 3],
) -> Check {
    let th = t::<T>(theta);
    let general = rot.build::<T>();
    let mats = [
        Mat3::rotation_x(th),
        Mat3::rotation_y(th),
        Mat3::rotation_z(th),
        general.to_mat3(),
    ];
    let (p, q, tr) = (v3::<T>(p), v3::<T>(q), v3::<T>(tr));
    let size = p.length().max(q.length()).to_f64();
    for (k, m) in mats.iter().enumerate() {
        let (mp, mq) = (*m * p, *m * q);
        let ctx = format!("rotation {k} of {rot:?}, theta {theta}, p {p:?}, q {q:?}");
        assert_close!(
            mp.length().to_f64(),
            p.length().to_f64(),
            tol::<T>(8.0) * size,
            "{ctx}"
        );
        assert_close!(
            mp.distance(mq).to_f64(),
            p.distance(q).to_f64(),
            tol::<T>(16.0) * size,
            "{ctx}"
        );
        assert_close!(
            mp.cross(mq).cast::<f64>(),
            (*m * p.cross(q)).cast::<f64>(),
            tol::<T>(8.0) * size * size,
            "{ctx}"
        );
        // As a rigid 4x4 motion: rotate, then translate.
        let rigid = Mat4::from_translation(tr) * Mat4::from_mat3(*m);
        let (rp, rq) = (rigid.transform_point(p), rigid.transform_point(q));
        let big = size + tr.length().to_f64();
        assert_close!(
            rp.distance(rq).to_f64(),
            p.distance(q).to_f64(),
            tol::<T>(8.0) * big,
            "{ctx}"
        );
        assert_close!(
            rp.distance(tr).to_f64(),
            p.length().to_f64(),
            tol::<T>(8.0) * big,
            "{ctx}"
        );
    }
    assert_eq!(general.rotate(p), *general.as_mat3() * p);
    assert_eq!(general * p, *general.as_mat3() * p);
    Ok(())
}

/// R_a R_b != R_b R_a: for axis pairs (x, y), (y, z), (z, x) the commutator's element at
/// (a, b) is exactly `-sin(alpha) sin(beta)`, so for angles away from 0 and pi it is at least
/// sin(0.3)^2 = 0.087 in size.
fn check_rotations_do_not_commute<T: Real>(alpha: f64, beta: f64) -> Check {
    let (ta, tb) = (t::<T>(alpha), t::<T>(beta));
    let (sa, sb) = (ta.to_f64().sin(), tb.to_f64().sin());
    let mat3: [fn(T) -> Mat3<T>; 3] = [Mat3::rotation_x, Mat3::rotation_y, Mat3::rotation_z];
    let rotm: [fn(T) -> RotationMatrix<T>; 3] = [
        RotationMatrix::rotation_x,
        RotationMatrix::rotation_y,
        RotationMatrix::rotation_z,
    ];
    let mat4: [fn(T) -> Mat4<T>; 3] = [Mat4::rotation_x, Mat4::rotation_y, Mat4::rotation_z];
    let mat64: [fn(f64) -> Mat3<f64>; 3] = [Mat3::rotation_x, Mat3::rotation_y, Mat3::rotation_z];
    for i in 0..3 {
        let j = (i + 1) % 3;
        let (ra, rb) = (mat3[i](ta), mat3[j](tb));
        let comm = ra * rb - rb * ra;
        let (ra64, rb64) = (mat64[i](ta.to_f64()), mat64[j](tb.to_f64()));
        let comm64 = ra64 * rb64 - rb64 * ra64;
        let ctx = format!("axes {i},{j} alpha {alpha} beta {beta}");
        assert_close!(comm.cast::<f64>(), comm64, tol::<T>(4.0), "{ctx}");
        assert_close!(comm.get(i, j).to_f64(), -sa * sb, tol::<T>(2.0), "{ctx}");
        let margin = 0.08;
        prop_assert!(comm.max_abs_diff(&Mat3::ZERO).to_f64() > margin, "{ctx}");
        let (qa, qb) = (rotm[i](ta), rotm[j](tb));
        prop_assert!(
            (qa * qb).max_abs_diff(&(qb * qa)).to_f64() > margin,
            "{ctx}"
        );
        let (ma, mb) = (mat4[i](ta), mat4[j](tb));
        prop_assert!(
            (ma * mb).max_abs_diff(&(mb * ma)).to_f64() > margin,
            "{ctx}"
        );
    }
    Ok(())
}

/// Right-hand rule for any angle in (0, pi): turning axis `b` about axis `a` (cyclic order)
/// moves it towards `c`: `b x R b = sin(theta) a`.
fn check_right_hand_rule<T: Real>(theta: f64) -> Check {
    let th = t::<T>(theta);
    let s = th.to_f64().sin();
    let rots = [
        Mat3::rotation_x(th),
        Mat3::rotation_y(th),
        Mat3::rotation_z(th),
    ];
    for (a, r) in rots.iter().enumerate() {
        let (b, c) = (Vec3::<T>::unit((a + 1) % 3), Vec3::<T>::unit((a + 2) % 3));
        let rb = *r * b;
        prop_assert!(rb.dot(c) > T::ZERO, "axis {a} theta {theta}: {rb:?}");
        assert_close!(
            b.cross(rb).cast::<f64>(),
            Vec3::unit(a) * s,
            tol::<T>(1.0),
            "axis {a} theta {theta}"
        );
    }
    Ok(())
}

/// The fixed right-hand-rule examples: R_z(90) maps x to y, R_x(90) maps y to z, R_y(90)
/// maps z to x (and the next axis to minus the first), in all three forms.
fn right_hand_rule_quarter_turns<T: Real>() {
    let q = T::FRAC_PI_2;
    let (x, y, z) = (Vec3::<T>::X, Vec3::<T>::Y, Vec3::<T>::Z);
    // cos(pi/2) rounded is 6e-17 (f64) or -4.4e-8 (f32): within one epsilon.
    let e = tol::<T>(1.0);
    let cases = [
        (Mat3::rotation_z(q), x, y),
        (Mat3::rotation_z(q), y, -x),
        (Mat3::rotation_z(q), z, z),
        (Mat3::rotation_x(q), y, z),
        (Mat3::rotation_x(q), z, -y),
        (Mat3::rotation_x(q), x, x),
        (Mat3::rotation_y(q), z, x),
        (Mat3::rotation_y(q), x, -z),
        (Mat3::rotation_y(q), y, y),
    ];
    for (m, from, to) in cases {
        assert_close!(m * from, to, e, "{m:?} {from:?}");
        let r = RotationMatrix::from_mat3(m).unwrap();
        assert_close!(r.rotate(from), to, e);
        let m4 = Mat4::from_mat3(m);
        assert_close!(m4.transform_vector(from), to, e);
        assert_close!(m4.transform_point(from), to, e);
    }
    assert_close!(RotationMatrix::rotation_z(q) * x, y, e);
    assert_close!(RotationMatrix::rotation_x(q) * y, z, e);
    assert_close!(RotationMatrix::rotation_y(q) * z, x, e);
    assert_close!(Mat4::rotation_z(q).transform_vector(x), y, e);
    assert_close!(Mat4::rotation_x(q).transform_vector(y), z, e);
    assert_close!(Mat4::rotation_y(q).transform_vector(z), x, e);
}

/// Fixed counterexample to commutativity with exact numbers: R_x(90) R_y(90) maps x to y,
/// R_y(90) R_x(90) maps x to -z.
fn quarter_turns_do_not_commute<T: Real>() {
    let q = T::FRAC_PI_2;
    let (rx, ry) = (Mat3::<T>::rotation_x(q), Mat3::<T>::rotation_y(q));
    let i = |a: [[f64; 3]; 3]| Mat3::<T>::from_rows_array(a.map(|r| r.map(t)));
    let xy = i([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
    let yx = i([[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [-1.0, 0.0, 0.0]]);
    let e = tol::<T>(1.0);
    assert_close!(rx * ry, xy, e);
    assert_close!(ry * rx, yx, e);
    assert_close!((rx * ry) * Vec3::X, Vec3::Y, e);
    assert_close!((ry * rx) * Vec3::X, -Vec3::Z, e);
    assert!((rx * ry).max_abs_diff(&(ry * rx)).to_f64() > 1.0 - e);
    let (qx, qy) = (
        RotationMatrix::<T>::rotation_x(q),
        RotationMatrix::rotation_y(q),
    );
    assert_close!(*(qx * qy).as_mat3(), xy, e);
    assert_close!(*(qy * qx).as_mat3(), yx, e);
    let (mx, my) = (Mat4::<T>::rotation_x(q), Mat4::rotation_y(q));
    assert_close!(mx * my, Mat4::from_mat3(xy), e);
    assert_close!(my * mx, Mat4::from_mat3(yx), e);
}

// ---------------------------------------------------------------------------------------------
// Shear, scale, translation, homogeneous coordinates
// ---------------------------------------------------------------------------------------------

/// The shear matrix is the lecture's, and it acts as x' = x + h_xy y + h_xz z,
/// y' = h_yx x + y + h_yz z, z' = h_zx x + h_zy y + z in every form.
fn check_shear_action<T: Real>(h: [f64; 6], p: [f64; 3]) -> Check {
    let hs = shear6::<T>(h);
    let pt = v3::<T>(p);
    let o = T::ONE;
    let z = T::ZERO;
    let m3 = Mat3::from_shear(hs);
    assert_eq!(
        m3.to_rows_array(),
        [[o, hs.xy, hs.xz], [hs.yx, o, hs.yz], [hs.zx, hs.zy, o]]
    );
    let m4 = Mat4::from_shear(hs);
    assert_eq!(
        m4.to_rows_array(),
        [
            [o, hs.xy, hs.xz, z],
            [hs.yx, o, hs.yz, z],
            [hs.zx, hs.zy, o, z],
            [z, z, z, o]
        ]
    );
    let af = Affine3::from_shear(hs);
    assert_eq!(af.linear, m3);
    assert_eq!(af.translation, Vec3::ZERO);

    let [xy, xz, yx, yz, zx, zy] = h.map(rnd::<T>);
    let [x, y, zz] = p.map(rnd::<T>);
    let expected = Vec3::new(
        x + xy * y + xz * zz,
        yx * x + y + yz * zz,
        zx * x + zy * y + zz,
    );
    let size = [
        x.abs() + (xy * y).abs() + (xz * zz).abs(),
        (yx * x).abs() + y.abs() + (yz * zz).abs(),
        (zx * x).abs() + (zy * y).abs() + zz.abs(),
    ]
    .into_iter()
    .fold(0.0, f64::max);
    let e = tol::<T>(3.0) * size;
    let hp = m4.mul_vec4(Vec4::from_point(pt));
    assert_eq!(hp.w, T::ONE);
    let got = [
        ("Mat3 * p", m3 * pt),
        ("Mat4::transform_point", m4.transform_point(pt)),
        ("Mat4::transform_vector", m4.transform_vector(pt)),
        ("Mat4 * (p, 1)", hp.xyz()),
        ("Affine3::transform_point", af.transform_point(pt)),
    ];
    for (name, g) in got {
        assert_close!(g.cast::<f64>(), expected, e, "{name}: h {h:?} p {p:?}");
    }

    // Each factor alone changes only its own row's coordinate: h_ab adds h_ab * p_b to p_a.
    let names = ["xy", "xz", "yx", "yz", "zx", "zy"];
    let rc = [(0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)];
    for (k, &(a, b)) in rc.iter().enumerate() {
        let mut one = [0.0; 6];
        one[k] = h[k];
        let g = Mat3::from_shear(shear6::<T>(one)) * pt;
        let g4 = Mat4::from_shear(shear6::<T>(one)).transform_point(pt);
        let ga = Affine3::from_shear(shear6::<T>(one)).transform_point(pt);
        let hk = t::<T>(h[k]);
        for g in [g, g4, ga] {
            for i in 0..3 {
                if i == a {
                    let want = pt[a] + hk * pt[b];
                    let scale = pt[a].abs().to_f64() + (hk * pt[b]).abs().to_f64();
                    assert_close!(
                        g[i].to_f64(),
                        want.to_f64(),
                        tol::<T>(1.0) * scale,
                        "{} alone, p {p:?}",
                        names[k]
                    );
                } else {
                    assert_eq!(
                        g[i], pt[i],
                        "{} alone must not change coordinate {i}",
                        names[k]
                    );
                }
            }
        }
    }
    Ok(())
}

/// One way of applying a transform to a point.
type Apply<T> = Box<dyn Fn(Vec3<T>) -> Vec3<T>>;

/// The lecture's slide: `h_xy` "shears y into x" (x' = x + h_xy y); `h_yx` shears x into y.
fn shear_xy_shears_y_into_x<T: Real>() {
    let v = |x: f64, y: f64, z: f64| Vec3::<T>::new(t(x), t(y), t(z));
    let h = Shear {
        xy: t::<T>(2.0),
        ..Shear::IDENTITY
    };
    let forms: [(&str, Apply<T>); 4] = [
        ("Mat3", Box::new(move |p| Mat3::from_shear(h) * p)),
        (
            "Mat4",
            Box::new(move |p| Mat4::from_shear(h).transform_point(p)),
        ),
        (
            "Mat4 homogeneous",
            Box::new(move |p| {
                Mat4::from_shear(h)
                    .mul_vec4(Vec4::from_point(p))
                    .to_point()
                    .unwrap()
            }),
        ),
        (
            "Affine3",
            Box::new(move |p| Affine3::from_shear(h).transform_point(p)),
        ),
    ];
    for (name, f) in forms {
        assert_eq!(f(v(0.0, 1.0, 0.0)), v(2.0, 1.0, 0.0), "{name}");
        assert_eq!(f(v(1.0, 0.0, 0.0)), v(1.0, 0.0, 0.0), "{name}");
        assert_eq!(f(v(0.0, 0.0, 1.0)), v(0.0, 0.0, 1.0), "{name}");
        assert_eq!(f(v(1.0, 1.0, 0.0)), v(3.0, 1.0, 0.0), "{name}");
        assert_eq!(f(v(3.0, 5.0, 7.0)), v(13.0, 5.0, 7.0), "{name}");
        assert_eq!(f(v(3.0, -5.0, 7.0)), v(-7.0, -5.0, 7.0), "{name}");
    }
    let g = Mat3::from_shear(Shear {
        yx: t::<T>(2.0),
        ..Shear::IDENTITY
    });
    assert_eq!(g * v(0.0, 1.0, 0.0), v(0.0, 1.0, 0.0));
    assert_eq!(g * v(1.0, 0.0, 0.0), v(1.0, 2.0, 0.0));
    let u = Mat3::from_shear(Shear::upper(t::<T>(0.5), t(0.25), t(-1.0)));
    assert_eq!(u * v(4.0, 8.0, 2.0), v(4.0 + 4.0 + 0.5, 8.0 - 2.0, 2.0));
}

/// Scale and translation matrices are the textbook ones and act as they say; translation
/// moves points (w = 1) but not directions (w = 0).
fn check_scale_and_translation<T: Real>(s: [f64; 3], tr: [f64; 3], p: [f64; 3]) -> Check {
    let (s, tr, p) = (v3::<T>(s), v3::<T>(tr), v3::<T>(p));
    let (o, z) = (T::ONE, T::ZERO);
    assert_eq!(
        Mat3::from_scale(s).to_rows_array(),
        [[s.x, z, z], [z, s.y, z], [z, z, s.z]]
    );
    assert_eq!(
        Mat4::from_scale(s).to_rows_array(),
        [[s.x, z, z, z], [z, s.y, z, z], [z, z, s.z, z], [z, z, z, o]]
    );
    assert_eq!(
        Mat4::from_translation(tr).to_rows_array(),
        [
            [o, z, z, tr.x],
            [z, o, z, tr.y],
            [z, z, o, tr.z],
            [z, z, z, o]
        ]
    );
    let sp = s.mul_elementwise(p);
    assert_eq!(Mat3::from_scale(s) * p, sp);
    assert_eq!(Mat4::from_scale(s).transform_point(p), sp);
    assert_eq!(Mat4::from_scale(s).transform_vector(p), sp);
    assert_eq!(Affine3::from_scale(s).transform_point(p), sp);

    let mt = Mat4::from_translation(tr);
    let at = Affine3::from_translation(tr);
    assert_eq!(mt.transform_point(p), p + tr);
    assert_eq!(mt.transform_vector(p), p);
    assert_eq!(
        mt.mul_vec4(Vec4::from_point(p)),
        Vec4::new(p.x + tr.x, p.y + tr.y, p.z + tr.z, o)
    );
    assert_eq!(mt.mul_vec4(Vec4::from_vector(p)), Vec4::from_vector(p));
    assert_eq!(at.transform_point(p), p + tr);
    assert_eq!(at.transform_vector(p), p);

    // Scale first, then translate.
    let ts = Mat4::from_translation(tr) * Mat4::from_scale(s);
    assert_eq!(ts.transform_point(p), sp + tr);
    assert_eq!(ts.transform_vector(p), sp);
    assert_eq!((at * Affine3::from_scale(s)).transform_point(p), sp + tr);
    Ok(())
}

/// The homogeneous divide: `(w p, w)` stands for `p`.
fn check_homogeneous_divide<T: Real>(p: [f64; 3], w: f64) -> Check {
    let pt = v3::<T>(p);
    let tw = t::<T>(w);
    let h = Vec4::new(pt.x * tw, pt.y * tw, pt.z * tw, tw);
    let back = h.to_point().unwrap();
    // Two roundings per coordinate (the product and the quotient).
    let e = tol::<T>(3.0) * pt.max_abs_element().to_f64();
    assert_close!(back, pt, e, "p {p:?} w {w}");
    assert_close!(
        (Vec4::from_point(pt) * tw).to_point().unwrap(),
        pt,
        e,
        "p {p:?} w {w}"
    );
    assert_eq!(Vec4::from_point(pt).to_point(), Ok(pt));
    assert_eq!(
        Vec4::from_vector(pt).to_point(),
        Err(Error::PointAtInfinity)
    );
    let bad = [T::NAN, t(f64::INFINITY), t(f64::NEG_INFINITY)];
    for b in bad {
        assert_eq!(
            Vec4::new(b, pt.y, pt.z, tw).to_point(),
            Err(Error::NonFinite)
        );
        assert_eq!(
            Vec4::new(pt.x, pt.y, pt.z, b).to_point(),
            Err(Error::NonFinite)
        );
    }
    Ok(())
}

/// `project_point` applies the full matrix and divides by the new w: checked against the f64
/// product of the same (rounded) numbers, for a perspective matrix.
fn check_project_point<T: Real>(xy: [f64; 2], depth: f64, params: [f64; 4]) -> Check {
    let [fovy, aspect, near, far] = params;
    let m = perspective::<T>(fovy, aspect, near, far);
    let p = v3::<T>([xy[0], xy[1], -depth]);
    let got = m.project_point(p).unwrap();
    assert_eq!(Ok(got), m.mul_vec4(Vec4::from_point(p)).to_point());
    let mr = rows4(&m);
    let ph = [p.x.to_f64(), p.y.to_f64(), p.z.to_f64(), 1.0];
    let clip: Vec<f64> = (0..4)
        .map(|i| (0..4).map(|j| mr[i][j] * ph[j]).sum())
        .collect();
    let mag: Vec<f64> = (0..4)
        .map(|i| (0..4).map(|j| (mr[i][j] * ph[j]).abs()).sum())
        .collect();
    let w = clip[3];
    prop_assert!(w > 0.0);
    for i in 0..3 {
        let want = clip[i] / w;
        // Rounding in the numerator's sum, in w, and in the quotient.
        let e = tol::<T>(2.0) * (mag[i] / w + want.abs());
        assert_close!(
            got[i].to_f64(),
            want,
            e,
            "coordinate {i}, p {p:?}, {params:?}"
        );
    }
    Ok(())
}

/// The exact perspective example: near 1, far 3 gives `z_ndc = (-2 z - 3) / -z`.
fn perspective_fixed_example<T: Real>() {
    let p = m4::<T>([
        1.0, 0.0, 0.0, 0.0, //
        0.0, 1.0, 0.0, 0.0, //
        0.0, 0.0, -2.0, -3.0, //
        0.0, 0.0, -1.0, 0.0,
    ]);
    let v = |x: f64, y: f64, z: f64| Vec3::<T>::new(t(x), t(y), t(z));
    assert_eq!(p.project_point(v(0.0, 0.0, -1.0)), Ok(v(0.0, 0.0, -1.0))); // near plane
    assert_eq!(p.project_point(v(0.0, 0.0, -3.0)), Ok(v(0.0, 0.0, 1.0))); // far plane
    assert_eq!(p.project_point(v(1.0, 2.0, -2.0)), Ok(v(0.5, 1.0, 0.5)));
    assert_eq!(p.project_point(v(2.0, -4.0, -2.0)), Ok(v(1.0, -2.0, 0.5)));
    assert_eq!(
        p.project_point(v(1.0, 2.0, 0.0)),
        Err(Error::PointAtInfinity)
    );
    assert_eq!(
        p.mul_vec4(Vec4::from_point(v(1.0, 2.0, -2.0))),
        Vec4::new(t(1.0), t(2.0), t(1.0), t(2.0))
    );
    // transform_point ignores the bottom row: no divide.
    assert_eq!(p.transform_point(v(1.0, 2.0, -2.0)), v(1.0, 2.0, 1.0));
    assert!(!p.is_affine());
    assert_eq!(Affine3::from_mat4(&p), Err(Error::Projective));
}

// ---------------------------------------------------------------------------------------------
// Inverses
// ---------------------------------------------------------------------------------------------

/// Mat3::inverse undoes the matrix, to a tolerance scaled by `|M| |M^-1|`.
fn check_mat3_inverse<T: Real>(spec: AffSpec, p: [f64; 3]) -> Check {
    let m = spec.build::<T>().linear;
    let inv = m.inverse().unwrap();
    let cond = inf_norm(&rows3(&m)) * inf_norm(&rows3(&inv));
    let e = tol::<T>(4.0) * cond;
    assert_close!(m * inv, Mat3::IDENTITY, e, "{spec:?}");
    assert_close!(inv * m, Mat3::IDENTITY, e, "{spec:?}");
    let p = v3::<T>(p);
    assert_close!(
        inv * (m * p),
        p,
        e * p.max_abs_element().to_f64(),
        "{spec:?}"
    );
    Ok(())
}

/// Mat4::inverse (general) undoes affine and projective matrices and agrees with the affine
/// inverse.
fn check_mat4_inverse<T: Real>(spec: AffSpec, persp: [f64; 4]) -> Check {
    let a = spec.build::<T>();
    let m = a.to_mat4();
    let inv = m.inverse().unwrap();
    let (nm, ni) = (inf_norm(&rows4(&m)), inf_norm(&rows4(&inv)));
    let e = tol::<T>(2.0) * nm * ni;
    assert_close!(m * inv, Mat4::IDENTITY, e, "{spec:?}");
    assert_close!(inv * m, Mat4::IDENTITY, e, "{spec:?}");
    // The inverse of an affine matrix is affine, and is Affine3::inverse.
    let ai = a.inverse().unwrap().to_mat4();
    assert_close!(inv, ai, tol::<T>(0.5) * nm * ni * ni, "{spec:?}");
    for j in 0..3 {
        assert_close!(inv.get(3, j).to_f64(), 0.0, e * ni, "{spec:?}");
    }
    assert_close!(inv.get(3, 3).to_f64(), 1.0, e, "{spec:?}");

    // Projective: perspective times the affine transform.
    let [fovy, aspect, near, far] = persp;
    let pm = perspective::<T>(fovy, aspect, near, far) * m;
    let pinv = pm.inverse().unwrap();
    let e = tol::<T>(4.0) * inf_norm(&rows4(&pm)) * inf_norm(&rows4(&pinv));
    assert_close!(pm * pinv, Mat4::IDENTITY, e, "{spec:?} {persp:?}");
    assert_close!(pinv * pm, Mat4::IDENTITY, e, "{spec:?} {persp:?}");
    Ok(())
}

/// Inverses of badly scaled matrices: a well-conditioned `M` with column `j` scaled by
/// `2^k_j`, `k_j = common + spread_j`, far enough (`common` up to `+-60` in f32, `+-400` in
/// f64) that the determinant overflows or underflows while the inverse is representable.
/// `(M D)^-1 = D^-1 M^-1`: row `j` of the result times `2^k_j` (exact) must be `M^-1` to the
/// tolerance of an inverse, times `2^(max spread - min spread)`. (The spread stays small: the
/// direct kernel, taken whenever the determinant is usable, is accurate relative to the
/// largest element of the inverse, not row by row, so columns of wildly different sizes whose
/// determinant is fine can lose the small rows of the inverse; equilibration is only the
/// fallback.)
fn check_scaled_inverse<T: Real>(spec: AffSpec, common: i32, spread: [i32; 4]) -> Check {
    let reach = if T::EPSILON.to_f64() > 1e-10 {
        0.6
    } else {
        4.0
    };
    let common = (common as f64 * reach).round() as i32;
    let k = spread.map(|d| common + d);
    let p2 = |e: i32| t::<T>(2f64.powi(e));
    let a = spec.build::<T>();
    let m = a.linear;
    let inv = m.inverse().unwrap();
    let cond = inf_norm(&rows3(&m)) * inf_norm(&rows3(&inv));
    let mut scaled = m;
    for j in 0..3 {
        scaled.cols[j] *= p2(k[j]);
    }
    let si = scaled.inverse().unwrap();
    let mut back = si;
    for c in back.cols.iter_mut() {
        for j in 0..3 {
            c[j] *= p2(k[j]);
        }
    }
    let width = 2f64.powi(spread.iter().max().unwrap() - spread.iter().min().unwrap());
    assert_close!(back, inv, tol::<T>(8.0) * cond * width, "{spec:?} {k:?}");

    let m4 = a.to_mat4();
    let inv4 = m4.inverse().unwrap();
    let cond4 = inf_norm(&rows4(&m4)) * inf_norm(&rows4(&inv4));
    let mut scaled4 = m4;
    for j in 0..4 {
        scaled4.cols[j] = scaled4.cols[j] * p2(k[j]);
    }
    let si4 = scaled4.inverse().unwrap();
    let mut back4 = si4;
    for c in back4.cols.iter_mut() {
        for j in 0..4 {
            c[j] *= p2(k[j]);
        }
    }
    assert_close!(back4, inv4, tol::<T>(8.0) * cond4 * width, "{spec:?} {k:?}");
    Ok(())
}

/// Uniform scales whose determinant overflows or underflows (the cases where the direct
/// formula's `1 / det` was zero or infinite): the inverse is still the reciprocal scale.
fn scaled_identity_examples<T: Real>() {
    let (big, small) = if T::EPSILON.to_f64() > 1e-10 {
        (1e10, 1e-12)
    } else {
        (1e80, 1e-90)
    };
    for s in [big, small, -big] {
        let st = t::<T>(s);
        let r = (T::ONE / st).to_f64();
        let m3 = Mat3::from_diagonal(Vec3::splat(st));
        assert_close!(
            m3.inverse().unwrap(),
            Mat3::from_diagonal(Vec3::splat(t::<T>(r))),
            r.abs() * tol::<T>(1.0),
            "{s}"
        );
        let m4 = Mat4::from_cols(
            Vec4::new(st, T::ZERO, T::ZERO, T::ZERO),
            Vec4::new(T::ZERO, st, T::ZERO, T::ZERO),
            Vec4::new(T::ZERO, T::ZERO, st, T::ZERO),
            Vec4::new(T::ZERO, T::ZERO, T::ZERO, st),
        );
        let i4 = m4.inverse().unwrap();
        for j in 0..4 {
            for i in 0..4 {
                let want = if i == j { r } else { 0.0 };
                assert_close!(i4.get(i, j).to_f64(), want, r.abs() * tol::<T>(1.0), "{s}");
            }
        }
    }
    // Columns of very different sizes: diag(2^a, 2^b, 2^b) with a determinant that overflows.
    let (a, b) = if T::EPSILON.to_f64() > 1e-10 {
        (60, 40)
    } else {
        (600, 300)
    };
    let d = Mat3::from_diagonal(Vec3::new(
        t::<T>(2f64.powi(a)),
        t(2f64.powi(b)),
        t(2f64.powi(b)),
    ));
    let want = Mat3::from_diagonal(Vec3::new(
        t::<T>(2f64.powi(-a)),
        t(2f64.powi(-b)),
        t(2f64.powi(-b)),
    ));
    assert_eq!(d.inverse(), Ok(want));
    // Equilibration does not rescue a singular matrix or an inverse that overflows.
    let mut sing = Mat3::from_diagonal(Vec3::splat(t::<T>(big)));
    sing.cols[2] = sing.cols[0] + sing.cols[1];
    assert_eq!(sing.inverse(), Err(Error::Singular));
    let tiny = Mat3::from_diagonal(Vec3::new(T::ONE, T::ONE, T::MIN_POSITIVE * t(0.25)));
    assert_eq!(tiny.inverse(), Err(Error::Singular));
}

/// Affine3::inverse is `[A^-1, -A^-1 t]` and undoes the transform.
fn check_affine_inverse<T: Real>(spec: AffSpec, p: [f64; 3]) -> Check {
    let a = spec.build::<T>();
    let inv = a.inverse().unwrap();
    let cond = inf_norm(&rows4(&a.to_mat4())) * inf_norm(&rows4(&inv.to_mat4()));
    let e = tol::<T>(2.0) * cond;
    assert_close!(a * inv, Affine3::IDENTITY, e, "{spec:?}");
    assert_close!(inv * a, Affine3::IDENTITY, e, "{spec:?}");
    assert_eq!(inv.linear, a.linear.inverse().unwrap());
    assert_eq!(inv.translation, -(inv.linear * a.translation));
    let p = v3::<T>(p);
    let size = p.max_abs_element().to_f64() + a.translation.max_abs_element().to_f64();
    assert_close!(
        inv.transform_point(a.transform_point(p)),
        p,
        tol::<T>(1.0) * cond * size,
        "{spec:?}"
    );
    assert_close!(
        inv.transform_vector(a.transform_vector(p)),
        p,
        tol::<T>(1.0) * cond * size,
        "{spec:?}"
    );
    // A pure translation inverts exactly.
    let tr = Affine3::from_translation(a.translation);
    assert_eq!(tr.inverse(), Ok(Affine3::from_translation(-a.translation)));
    Ok(())
}

/// RotationMatrix::inverse is the transpose (exactly) and undoes the rotation.
fn check_rotation_inverse<T: Real>(rot: RotSpec, theta: f64, v: [f64; 3]) -> Check {
    let r = rot.build::<T>();
    let ri = r.inverse();
    assert_eq!(ri.to_mat3(), r.as_mat3().transpose());
    for i in 0..3 {
        for j in 0..3 {
            assert_eq!(ri.get(i, j), r.get(j, i));
        }
    }
    let e = tol::<T>(20.0);
    assert_close!(*(r * ri).as_mat3(), Mat3::IDENTITY, e, "{rot:?}");
    assert_close!(*(ri * r).as_mat3(), Mat3::IDENTITY, e, "{rot:?}");
    let v = v3::<T>(v);
    assert_close!(
        ri.rotate(r.rotate(v)),
        v,
        e * v.max_abs_element().to_f64(),
        "{rot:?}"
    );
    // The inverse of an axis rotation is the rotation by minus the angle.
    let th = t::<T>(theta);
    let pairs = [
        (
            RotationMatrix::rotation_x(th),
            RotationMatrix::rotation_x(-th),
        ),
        (
            RotationMatrix::rotation_y(th),
            RotationMatrix::rotation_y(-th),
        ),
        (
            RotationMatrix::rotation_z(th),
            RotationMatrix::rotation_z(-th),
        ),
    ];
    for (a, b) in pairs {
        assert_close!(a.inverse(), b, e, "theta {theta}");
    }
    Ok(())
}

/// Integer matrices with one column a combination of the others: the determinant is exactly
/// zero in either precision, so every inverse reports `Singular`.
fn check_singular_inverse<T: Real>(cols: [i32; 12], coef: [i32; 3], tr: [f64; 3]) -> Check {
    let c = |k: usize| {
        Vec3::<T>::new(
            t(cols[k] as f64),
            t(cols[k + 1] as f64),
            t(cols[k + 2] as f64),
        )
    };
    let [a, b, d] = coef.map(|x| t::<T>(x as f64));
    let (c0, c1, c2) = (c(0), c(3), c(6));
    let m = Mat3::from_cols(c0, c1, c0 * a + c1 * b);
    assert_eq!(m.determinant(), T::ZERO);
    assert_eq!(m.inverse(), Err(Error::Singular), "{m:?}");
    assert_eq!(Affine3::new(m, v3(tr)).inverse(), Err(Error::Singular));
    let h = |v: Vec3<T>, w: f64| Vec4::new(v.x, v.y, v.z, t(w));
    let (w0, w1, w2) = (cols[9] as f64, cols[10] as f64, cols[11] as f64);
    let col3 = h(c0, w0) * a + h(c1, w1) * b + h(c2, w2) * d;
    let m4 = Mat4::from_cols(h(c0, w0), h(c1, w1), h(c2, w2), col3);
    assert_eq!(m4.determinant(), T::ZERO);
    assert_eq!(m4.inverse(), Err(Error::Singular), "{m4:?}");
    Ok(())
}

/// A non-finite element anywhere gives `NonFinite` (also when the matrix is singular too).
fn check_non_finite_inverse<T: Real>(spec: AffSpec, idx: usize, bad: f64) -> Check {
    let a = spec.build::<T>();
    let bad = t::<T>(bad);
    let mut lin = a.linear;
    lin.cols[idx % 3][(idx / 3) % 3] = bad;
    assert_eq!(lin.inverse(), Err(Error::NonFinite));
    assert_eq!(
        Affine3::new(lin, a.translation).inverse(),
        Err(Error::NonFinite)
    );
    let mut trn = a.translation;
    trn[idx % 3] = bad;
    assert_eq!(Affine3::new(a.linear, trn).inverse(), Err(Error::NonFinite));
    let m = set4(&a.to_mat4(), idx / 4, idx % 4, bad);
    assert_eq!(m.inverse(), Err(Error::NonFinite));
    assert_eq!(Affine3::from_mat4(&m), Err(Error::NonFinite));
    assert_eq!(m.decompose(), Err(Error::NonFinite));
    assert_eq!(
        Affine3::new(lin, a.translation).decompose(),
        Err(Error::NonFinite)
    );
    let mut zero = Mat3::<T>::ZERO;
    zero.cols[idx % 3][0] = bad;
    assert_eq!(zero.inverse(), Err(Error::NonFinite));
    Ok(())
}

fn inverse_error_examples<T: Real>() {
    let s = m3::<T>([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    assert_eq!(s.inverse(), Err(Error::Singular));
    assert_eq!(Mat3::<T>::ZERO.inverse(), Err(Error::Singular));
    let rank1 = Mat3::outer(v3::<T>([1.0, -2.0, 3.0]), v3([2.0, 0.5, -1.0]));
    assert_eq!(rank1.inverse(), Err(Error::Singular));
    let flat = v3::<T>([1.0, 0.0, 2.0]);
    assert_eq!(Mat3::from_scale(flat).inverse(), Err(Error::Singular));
    assert_eq!(Mat4::from_scale(flat).inverse(), Err(Error::Singular));
    assert_eq!(Affine3::from_scale(flat).inverse(), Err(Error::Singular));
    // h_xy = h_yx = 1: the shear folds x and y together.
    let fold = Shear {
        xy: T::ONE,
        yx: T::ONE,
        ..Shear::IDENTITY
    };
    assert_eq!(Mat3::from_shear(fold).inverse(), Err(Error::Singular));
    assert_eq!(Mat4::from_shear(fold).inverse(), Err(Error::Singular));
    // A determinant that underflows to zero is neither turned into infinities nor refused
    // when the inverse is representable: the equilibrated path gives it (exactly here).
    let tiny = T::MIN_POSITIVE.sqrt();
    assert_eq!(
        Mat3::from_scale(Vec3::splat(tiny)).inverse(),
        Ok(Mat3::from_scale(Vec3::splat(T::ONE / tiny)))
    );
    assert_eq!(
        Mat4::from_scale(Vec3::splat(tiny)).inverse(),
        Ok(Mat4::from_scale(Vec3::splat(T::ONE / tiny)))
    );
    // An inverse beyond the range is refused (1 / (MIN_POSITIVE / 4) overflows).
    let tinier = T::MIN_POSITIVE * t(0.25);
    assert_eq!(
        Mat3::from_scale(Vec3::splat(tinier)).inverse(),
        Err(Error::Singular)
    );
    assert_eq!(
        Mat4::from_scale(Vec3::splat(tinier)).inverse(),
        Err(Error::Singular)
    );
    // Non-finite input.
    for bad in [T::NAN, t(f64::INFINITY), t(f64::NEG_INFINITY)] {
        let mut m = Mat3::<T>::IDENTITY;
        m.cols[2].x = bad;
        assert_eq!(m.inverse(), Err(Error::NonFinite));
        let m4 = set4(&Mat4::<T>::IDENTITY, 3, 3, bad);
        assert_eq!(m4.inverse(), Err(Error::NonFinite));
        let a = Affine3::from_translation(Vec3::new(T::ONE, bad, T::ZERO));
        assert_eq!(a.inverse(), Err(Error::NonFinite));
    }
    // A known inverse.
    let m = m3::<T>([2.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.5]);
    assert_eq!(
        m.inverse(),
        Ok(m3([0.5, 0.0, 0.0, 0.0, 0.25, 0.0, 0.0, 0.0, 2.0]))
    );
}

// ---------------------------------------------------------------------------------------------
// Products
// ---------------------------------------------------------------------------------------------

/// (AB)C = A(BC) to `|A| |B| |C|` times a few epsilon, for Mat3, Mat4 and Affine3.
fn check_products_associate<T: Real>(a: [f64; 16], b: [f64; 16], c: [f64; 16]) -> Check {
    let (a4, b4, c4) = (m4::<T>(a), m4::<T>(b), m4::<T>(c));
    let mag4 = max_abs(&abs_mul(&abs_mul(&rows4(&a4), &rows4(&b4)), &rows4(&c4)));
    assert_close!((a4 * b4) * c4, a4 * (b4 * c4), tol::<T>(6.0) * mag4);

    let (a3, b3, c3) = (a4.linear(), b4.linear(), c4.linear());
    let mag3 = max_abs(&abs_mul(&abs_mul(&rows3(&a3), &rows3(&b3)), &rows3(&c3)));
    assert_close!((a3 * b3) * c3, a3 * (b3 * c3), tol::<T>(6.0) * mag3);

    let aff = |m: &Mat4<T>| Affine3::new(m.linear(), m.translation());
    let (aa, ab, ac) = (aff(&a4), aff(&b4), aff(&c4));
    let magaff = max_abs(&abs_mul(
        &abs_mul(&rows4(&aa.to_mat4()), &rows4(&ab.to_mat4())),
        &rows4(&ac.to_mat4()),
    ));
    assert_close!((aa * ab) * ac, aa * (ab * ac), tol::<T>(6.0) * magaff);
    Ok(())
}

/// Affine3 composition is the Mat4 product of the `to_mat4()` forms, and Affine3 / Mat4 /
/// Mat3 agree on points and directions.
fn check_affine_matches_mat4<T: Real>(lin: [f64; 18], tr: [f64; 6], p: [f64; 3]) -> Check {
    let mut l0 = [0.0; 9];
    let mut l1 = [0.0; 9];
    l0.copy_from_slice(&lin[..9]);
    l1.copy_from_slice(&lin[9..]);
    let a = any_affine::<T>(l0, [tr[0], tr[1], tr[2]]);
    let b = any_affine::<T>(l1, [tr[3], tr[4], tr[5]]);
    let (ma, mb) = (a.to_mat4(), b.to_mat4());
    assert!(ma.is_affine() && mb.is_affine());
    assert_eq!(Affine3::from_mat4(&ma), Ok(a));
    let prod = ma * mb;
    let mag = max_abs(&abs_mul(&rows4(&ma), &rows4(&mb)));
    assert_close!((a * b).to_mat4(), prod, tol::<T>(1.0) * mag, "{a:?} {b:?}");
    assert_close!(
        Affine3::from_mat4(&prod).unwrap(),
        a * b,
        tol::<T>(1.0) * mag
    );
    assert_close!(a.linear * b.linear, (a * b).linear, tol::<T>(1.0) * mag);
    let p = v3::<T>(p);
    let size = (inf_norm(&rows4(&ma)) * (1.0 + p.max_abs_element().to_f64())).max(1.0);
    let e = tol::<T>(1.0) * size;
    assert_close!(a.transform_point(p), ma.transform_point(p), e);
    assert_close!(
        a.transform_point(p),
        ma.mul_vec4(Vec4::from_point(p)).xyz(),
        e
    );
    assert_close!(a.transform_point(p), ma.project_point(p).unwrap(), e);
    assert_close!(a.transform_vector(p), ma.transform_vector(p), e);
    assert_close!(
        a.transform_vector(p),
        ma.mul_vec4(Vec4::from_vector(p)).xyz(),
        e
    );
    assert_eq!(ma.mul_vec4(Vec4::from_point(p)).w, T::ONE);
    assert_eq!(ma.mul_vec4(Vec4::from_vector(p)).w, T::ZERO);
    assert_close!(a.transform_vector(p), a.linear * p, e);
    Ok(())
}

/// Affine3::from_mat4 accepts exactly the bottom row [0, 0, 0, 1]; any other is projective.
fn check_from_mat4_rejects_projective<T: Real>(
    lin: [f64; 9],
    tr: [f64; 3],
    j: usize,
    delta: f64,
) -> Check {
    let a = any_affine::<T>(lin, tr);
    let m = a.to_mat4();
    assert_eq!(Affine3::from_mat4(&m), Ok(a));
    let old = m.get(3, j).to_f64();
    let p = set4(&m, 3, j, t(old + delta));
    prop_assert!(!p.is_affine());
    assert_eq!(Affine3::from_mat4(&p), Err(Error::Projective), "{p:?}");
    assert_eq!(p.decompose(), Err(Error::Projective), "{p:?}");
    // The smallest possible perturbation counts too.
    let nudge = set4(&m, 3, j, t::<T>(old) + T::EPSILON);
    assert_eq!(Affine3::from_mat4(&nudge), Err(Error::Projective));
    assert_eq!(nudge.decompose(), Err(Error::Projective));
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Decomposition
// ---------------------------------------------------------------------------------------------

/// `T * R * S * H` with scales of magnitude in [0.1, 10] (log-uniform) and the upper shear
/// factors in [-2, 2].
#[derive(Clone, Copy, Debug)]
struct TrshSpec {
    tr: [f64; 3],
    rot: RotSpec,
    scale: [f64; 3],
    shear: [f64; 3],
}

fn trsh(signed: bool) -> impl Strategy<Value = TrshSpec> {
    (
        point(10.0),
        rot_spec(),
        prop::array::uniform3(-1.0..1.0f64),
        prop::array::uniform3(any::<bool>()),
        prop::array::uniform3(-2.0..2.0f64),
    )
        .prop_map(move |(tr, rot, e, neg, shear)| TrshSpec {
            tr,
            rot,
            scale: [0, 1, 2].map(|i| 10f64.powf(e[i]) * if signed && neg[i] { -1.0 } else { 1.0 }),
            shear,
        })
}

struct Built<T> {
    m: Affine3<T>,
    r: RotationMatrix<T>,
    s: Vec3<T>,
    h: Shear<T>,
}

impl TrshSpec {
    fn build<T: Real>(&self) -> Built<T> {
        let r = self.rot.build::<T>();
        let s = v3::<T>(self.scale);
        let [xy, xz, yz] = self.shear.map(t::<T>);
        let h = Shear::upper(xy, xz, yz);
        let m = Affine3::from_translation(v3(self.tr))
            * Affine3::from_rotation(r)
            * Affine3::from_scale(s)
            * Affine3::from_shear(h);
        Built { m, r, s, h }
    }
}

/// Decomposes `T R S H` and checks the round trip, the structure of the factors, and that they
/// are the generating ones.
///
/// With a negative scale the factors are not the generating ones, but they are predictable:
/// with `D = diag(sign(s))`, `R S H = (R D)(|S| H)` is the QR factorisation with a positive
/// diagonal, and a reflection (`det D = -1`) moves into `scale.x`. So the shear is still `H`,
/// `|scale| = |s|`, and the rotation is `R D F` with `F = diag(det D, 1, 1)`.
fn check_decompose<T: Real>(spec: TrshSpec) -> Check {
    let Built { m, r, s, h } = spec.build::<T>();
    let d = m.decompose().unwrap();
    let size = max_abs(&rows3(&m.linear)).max(m.translation.max_abs_element().to_f64());
    let ctx = format!("{spec:?}");

    // Round trip: a few epsilon of the largest element.
    assert_close!(d.to_affine(), m, tol::<T>(6.0) * size, "{ctx}");
    assert_eq!(d.translation, m.translation);
    assert_eq!(m.to_mat4().decompose(), Ok(d));

    // Structure: a proper rotation, y and z scales positive, the sign rule, upper shear.
    let rm = d.rotation.as_mat3();
    assert_close!(
        rm.orthonormality_error().to_f64(),
        0.0,
        tol::<T>(8.0),
        "{ctx}"
    );
    assert_close!(rm.determinant().to_f64(), 1.0, tol::<T>(8.0), "{ctx}");
    prop_assert!(
        d.scale.y > T::ZERO && d.scale.z > T::ZERO,
        "{:?} {ctx}",
        d.scale
    );
    let det = m.linear.determinant();
    prop_assert_eq!(
        d.scale.x < T::ZERO,
        det < T::ZERO,
        "det {:?} scale {:?} {}",
        det,
        d.scale,
        ctx
    );
    let sign_prod = spec.scale.iter().product::<f64>().signum();
    prop_assert_eq!(det.to_f64().signum(), sign_prod);
    prop_assert!(d.shear.yx == T::ZERO && d.shear.zx == T::ZERO && d.shear.zy == T::ZERO);

    // The factors: perturbation bounds of the QR factorisation scale with the condition
    // number of the linear part (computed in f64 from the same rounded matrix).
    let a64 = m.linear.cast::<f64>();
    let kappa = inf_norm(&rows3(&a64)) * inf_norm(&rows3(&a64.inverse().unwrap()));
    let signs = spec.scale.map(f64::signum);
    let flip = signs.iter().product::<f64>();
    let want_scale = Vec3::new(
        flip * s.x.abs().to_f64(),
        s.y.abs().to_f64(),
        s.z.abs().to_f64(),
    );
    let smax = want_scale.max_abs_element();
    assert_close!(
        d.scale.cast::<f64>(),
        want_scale,
        tol::<T>(2.0) * kappa * smax,
        "{ctx}"
    );
    let smin = want_scale
        .abs()
        .x
        .min(want_scale.abs().y)
        .min(want_scale.abs().z);
    let e_shear = tol::<T>(1.0) * kappa * size / smin;
    let got_h = [d.shear.xy, d.shear.xz, d.shear.yz].map(|v| v.to_f64());
    let want_h = [h.xy, h.xz, h.yz].map(|v| v.to_f64());
    assert_close!(got_h, want_h, e_shear, "{ctx}");
    let dm = Mat3::from_scale(Vec3::new(signs[0] * flip, signs[1], signs[2]));
    let want_r = r.as_mat3().cast::<f64>() * dm;
    assert_close!(rm.cast::<f64>(), want_r, tol::<T>(2.0) * kappa, "{ctx}");
    Ok(())
}

/// A zero scale on any axis makes the transform singular, and decompose says so.
fn check_decompose_singular<T: Real>(spec: TrshSpec, axis: usize) -> Check {
    let mut spec = spec;
    spec.scale[axis] = 0.0;
    let Built { m, .. } = spec.build::<T>();
    assert_eq!(m.decompose(), Err(Error::Singular), "{spec:?}: {m:?}");
    assert_eq!(m.to_mat4().decompose(), Err(Error::Singular), "{spec:?}");
    Ok(())
}

/// The minimal failing inputs proptest found for `decompose_zero_scale_is_singular`, one per
/// precision: a zero z scale, with column 1 of `A = R S H` nearly parallel to column 0
/// (`|c1| / |c1 - proj_c0 c1|` is 39 in the f32 case, 102 in the f64 one). Column 2 is in the span of columns 0 and 1 before
/// rounding; the rounding of column 1, magnified by that near-parallelism, leaves a residual of
/// 11 eps (f32) or 14 eps (f64) of `|c2|`, above the 8 eps threshold, so `decompose` returns a
/// z scale of 2e-7 (f32) or 4e-16 (f64) instead of `Err(Singular)`.
fn decompose_zero_z_scale_regressions<T: Real>() {
    let f32_case = TrshSpec {
        tr: [0.0; 3],
        rot: RotSpec::AxisAngle(
            [
                -0.8745048456485599,
                -0.45749721857727155,
                0.4590044094815669,
            ],
            -2.3951077564365613,
        ),
        scale: [5.150330631249497, 0.2275010446904439, 1.0],
        shear: [-1.7189832915781365, 0.0, 0.7509872585042747],
    };
    let f64_case = TrshSpec {
        tr: [0.0; 3],
        rot: RotSpec::Euler([-2.2879011942866367, 0.549283169225342, -0.6933153801471672]),
        scale: [-9.69498978858707, 0.11314218596659259, 1.0],
        shear: [-1.1870483879035105, 0.0, 1.053217657246518],
    };
    let own = if T::EPSILON.to_f64() > 1e-10 {
        f32_case
    } else {
        f64_case
    };
    check_decompose_singular::<T>(own, 2).unwrap();
}

fn decompose_examples<T: Real>() {
    let v = |x: f64, y: f64, z: f64| Vec3::<T>::new(t(x), t(y), t(z));
    // Exact factors: T(1, 2, 3) * R_z(90) * S(2, 3, 4) * H(0.5, 0.25, -1), all in binary.
    let m = Affine3::from_translation(v(1.0, 2.0, 3.0))
        * Affine3::from_mat3(m3([0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]))
        * Affine3::from_scale(v(2.0, 3.0, 4.0))
        * Affine3::from_shear(Shear::upper(t(0.5), t(0.25), t(-1.0)));
    let d = m.decompose().unwrap();
    assert_eq!(d.translation, v(1.0, 2.0, 3.0));
    assert_close!(d.scale, v(2.0, 3.0, 4.0), tol::<T>(1.0));
    assert_close!(
        [d.shear.xy, d.shear.xz, d.shear.yz],
        [t(0.5), t(0.25), t(-1.0)],
        tol::<T>(1.0)
    );
    assert_close!(
        *d.rotation.as_mat3(),
        Mat3::rotation_z(T::FRAC_PI_2),
        tol::<T>(1.0)
    );
    // A reflection: negative scale.x, proper rotation.
    let r = Affine3::from_scale(v(2.0, -3.0, 4.0)).decompose().unwrap();
    assert!(r.scale.x < T::ZERO);
    assert_eq!(r.scale, v(-2.0, 3.0, 4.0));
    assert_eq!(r.rotation.to_mat3(), Mat3::from_scale(v(-1.0, -1.0, 1.0)));
    // Singular, projective, non-finite.
    for axis in 0..3 {
        let mut s = [1.0; 3];
        s[axis] = 0.0;
        let flat = Affine3::<T>::from_scale(v(s[0], s[1], s[2]));
        assert_eq!(flat.decompose(), Err(Error::Singular));
    }
    let p = perspective::<T>(1.0, 1.5, 0.1, 100.0);
    assert_eq!(p.decompose(), Err(Error::Projective));
    let mut nan = Affine3::<T>::IDENTITY;
    nan.translation.y = T::NAN;
    assert_eq!(nan.decompose(), Err(Error::NonFinite));
}

// ---------------------------------------------------------------------------------------------
// Determinants
// ---------------------------------------------------------------------------------------------

/// det(AB) = det(A) det(B), and each determinant matches the Leibniz formula, for Mat3 and
/// Mat4; tolerances scale with the permanent of the absolute values.
fn check_det_product<T: Real>(a: [f64; 16], b: [f64; 16]) -> Check {
    let (a4, b4) = (m4::<T>(a), m4::<T>(b));
    let (ra, rb) = (rows4(&a4), rows4(&b4));
    let (pa, pb) = (perm_abs(&ra), perm_abs(&rb));
    let pab = perm_abs(&abs_mul(&ra, &rb));
    assert_close!(a4.determinant().to_f64(), det_ref(&ra), tol::<T>(4.0) * pa);
    let lhs = (a4 * b4).determinant().to_f64();
    let rhs = (a4.determinant() * b4.determinant()).to_f64();
    assert_close!(lhs, rhs, tol::<T>(1.0) * (pab + pa * pb), "{a:?} {b:?}");
    assert_close!(
        lhs,
        det_ref(&ra) * det_ref(&rb),
        tol::<T>(1.0) * (pab + pa * pb)
    );

    let (a3, b3) = (a4.linear(), b4.linear());
    let (ra, rb) = (rows3(&a3), rows3(&b3));
    let (pa, pb) = (perm_abs(&ra), perm_abs(&rb));
    let pab = perm_abs(&abs_mul(&ra, &rb));
    assert_close!(a3.determinant().to_f64(), det_ref(&ra), tol::<T>(4.0) * pa);
    let lhs = (a3 * b3).determinant().to_f64();
    let rhs = (a3.determinant() * b3.determinant()).to_f64();
    assert_close!(lhs, rhs, tol::<T>(2.0) * (pab + pa * pb), "{a:?} {b:?}");
    // The 4x4 of a 3x3 has the same determinant.
    assert_close!(
        Mat4::from_mat3(a3).determinant().to_f64(),
        a3.determinant().to_f64(),
        tol::<T>(8.0) * pa
    );
    Ok(())
}

/// det of a shear: exactly 1 for the upper and the lower triangular ones; for a general one
/// the 3x3 formula `1 + h_xy h_yz h_zx + h_xz h_yx h_zy - h_xz h_zx - h_yz h_zy - h_xy h_yx`.
fn check_det_shear<T: Real>(h: [f64; 6]) -> Check {
    let hs = shear6::<T>(h);
    let upper = Shear::upper(hs.xy, hs.xz, hs.yz);
    let lower = Shear {
        yx: hs.yx,
        zx: hs.zx,
        zy: hs.zy,
        ..Shear::IDENTITY
    };
    for sh in [upper, lower] {
        assert_close!(
            Mat3::from_shear(sh).determinant().to_f64(),
            1.0,
            tol::<T>(1.0),
            "{sh:?}"
        );
        assert_close!(
            Mat4::from_shear(sh).determinant().to_f64(),
            1.0,
            tol::<T>(1.0),
            "{sh:?}"
        );
    }
    let [xy, xz, yx, yz, zx, zy] = h.map(rnd::<T>);
    let terms = [xy * yz * zx, xz * yx * zy, -xz * zx, -yz * zy, -xy * yx];
    let expected = 1.0 + terms.iter().sum::<f64>();
    let mag = 1.0 + terms.iter().map(|v| v.abs()).sum::<f64>();
    let got = Mat3::from_shear(hs).determinant().to_f64();
    assert_close!(got, expected, tol::<T>(6.0) * mag, "{h:?}");
    let got4 = Mat4::from_shear(hs).determinant().to_f64();
    assert_close!(got4, expected, tol::<T>(6.0) * mag, "{h:?}");
    Ok(())
}

/// det of a scale is the product of the factors; with a rotation and a triangular shear the
/// determinant is still that product.
fn check_det_scale<T: Real>(s: [f64; 3], rot: RotSpec, h: [f64; 3]) -> Check {
    let sv = v3::<T>(s);
    let prod = s.map(rnd::<T>).iter().product::<f64>();
    let e = tol::<T>(4.0) * prod.abs();
    assert_close!(
        Mat3::from_scale(sv).determinant().to_f64(),
        prod,
        e,
        "{s:?}"
    );
    assert_close!(
        Mat4::from_scale(sv).determinant().to_f64(),
        prod,
        e,
        "{s:?}"
    );
    let [xy, xz, yz] = h.map(t::<T>);
    let m = *rot.build::<T>().as_mat3()
        * Mat3::from_scale(sv)
        * Mat3::from_shear(Shear::upper(xy, xz, yz));
    let mag = perm_abs(&rows3(&m));
    assert_close!(
        m.determinant().to_f64(),
        prod,
        tol::<T>(16.0) * mag,
        "{s:?} {rot:?} {h:?}"
    );
    Ok(())
}

fn determinant_examples<T: Real>() {
    let all_half = shear6::<T>([0.5; 6]);
    assert_eq!(Mat3::from_shear(all_half).determinant(), t(0.5));
    assert_eq!(Mat4::from_shear(all_half).determinant(), t(0.5));
    let xy_yx = Shear {
        xy: t::<T>(0.5),
        yx: t(0.5),
        ..Shear::IDENTITY
    };
    assert_eq!(Mat3::from_shear(xy_yx).determinant(), t(0.75));
    assert_eq!(
        Mat3::from_scale(Vec3::<T>::new(t(2.0), t(-3.0), t(0.5))).determinant(),
        t(-3.0)
    );
    assert_eq!(
        Mat4::from_translation(Vec3::<T>::new(t(5.0), t(-7.0), t(9.0))).determinant(),
        T::ONE
    );
    let m = m3::<T>([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0]);
    assert_eq!(m.determinant(), t(-3.0));
}

// ---------------------------------------------------------------------------------------------
// Test registration
// ---------------------------------------------------------------------------------------------

both_precisions!(
    right_hand_rule_quarter_turns,
    quarter_turns_do_not_commute,
    shear_xy_shears_y_into_x,
    perspective_fixed_example,
    inverse_error_examples,
    scaled_identity_examples,
    decompose_examples,
    decompose_zero_z_scale_regressions,
    determinant_examples,
);

fn persp_params() -> impl Strategy<Value = [f64; 4]> {
    (0.3..2.5f64, 0.5..2.0f64, 0.05..1.0f64, 10.0..200.0f64).prop_map(|(a, b, c, d)| [a, b, c, d])
}

props! {
    fn axis_rotations(theta in -2.0 * PI..2.0 * PI) => check_axis_rotations;
    fn euler_zyx_is_rz_ry_rx(a in prop::array::uniform3(-PI..PI)) => check_euler_product;
    fn rotations_do_not_commute(alpha in angle_away(), beta in angle_away())
        => check_rotations_do_not_commute;
    fn right_hand_rule(theta in 0.001..PI - 0.001) => check_right_hand_rule;
    fn shear_acts_as_lecture_matrix(h in prop::array::uniform6(-3.0..3.0f64), p in point(100.0))
        => check_shear_action;
    fn scale_and_translation(
        s in prop::array::uniform3(-10.0..10.0f64),
        tr in point(100.0),
        p in point(100.0)
    ) => check_scale_and_translation;
    fn homogeneous_divide(
        p in point(100.0),
        w in prop_oneof![0.01..100.0f64, -100.0..-0.01f64]
    ) => check_homogeneous_divide;
    fn project_point(
        xy in prop::array::uniform2(-20.0..20.0f64),
        depth in 0.1..150.0f64,
        params in persp_params()
    ) => check_project_point;
    fn mat3_inverse(spec in aff_spec(), p in point(10.0)) => check_mat3_inverse;
    fn mat4_inverse(spec in aff_spec(), persp in persp_params()) => check_mat4_inverse;
    fn scaled_inverse(
        spec in aff_spec(),
        common in -100i32..=100,
        spread in prop::array::uniform4(-6i32..=6)
    ) => check_scaled_inverse;
    fn affine_inverse(spec in aff_spec(), p in point(10.0)) => check_affine_inverse;
    fn rotation_inverse(rot in rot_spec(), theta in angle(), v in point(10.0))
        => check_rotation_inverse;
    fn singular_inverse(
        cols in prop::array::uniform12(-4i32..=4),
        coef in prop::array::uniform3(-3i32..=3),
        tr in point(10.0)
    ) => check_singular_inverse;
    fn non_finite_inverse(spec in aff_spec(), idx in 0usize..16, bad in non_finite())
        => check_non_finite_inverse;
    fn products_associate(
        a in prop::array::uniform16(-10.0..10.0f64),
        b in prop::array::uniform16(-10.0..10.0f64),
        c in prop::array::uniform16(-10.0..10.0f64)
    ) => check_products_associate;
    fn from_mat4_rejects_projective(
        lin in prop::array::uniform9(-10.0..10.0f64),
        tr in point(10.0),
        j in 0usize..4,
        delta in prop_oneof![1e-3..10.0f64, -10.0..-1e-3f64]
    ) => check_from_mat4_rejects_projective;
    fn decompose_positive_scales(spec in trsh(false)) => check_decompose;
    fn decompose_signed_scales(spec in trsh(true)) => check_decompose;
    fn decompose_zero_scale_is_singular(spec in trsh(true), axis in 0usize..3)
        => check_decompose_singular;
    fn det_of_product(
        a in prop::array::uniform16(-3.0..3.0f64),
        b in prop::array::uniform16(-3.0..3.0f64)
    ) => check_det_product;
    fn det_of_shear(h in prop::array::uniform6(-2.0..2.0f64)) => check_det_shear;
    fn rotations_preserve_distances(
        rot in rot_spec(),
        theta in angle(),
        p in point(100.0),
        q in point(100.0),
        tr in point(100.0)
    ) => check_rotations_preserve_distances;
    fn affine_composition_is_mat4_product(
        lin in prop::array::uniform18(-10.0..10.0f64),
        tr in prop::array::uniform6(-10.0..10.0f64),
        p in point(10.0)
    ) => check_affine_matches_mat4;
    fn det_of_scale(
        s in prop::array::uniform3(prop_oneof![0.1..10.0f64, -10.0..-0.1f64]),
        rot in rot_spec(),
        h in prop::array::uniform3(-2.0..2.0f64)
    ) => check_det_scale;
}
