//! Property tests of the lecture's laws for quaternions and the rotation representations, over
//! random inputs, in f32 and f64.

mod common;

use common::{t, tol};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use versor::{
    AxisAngle, EulerAngles, EulerConvention, Mat3, Quat, Real, RotationMatrix, RotationVector, Vec3,
};

/// A random quaternion to be normalised: four coordinates in [-1, 1] (covers the whole
/// 3-sphere; not exactly uniform, which the laws do not need), rejecting tiny norms.
fn unit_quat() -> impl Strategy<Value = [f64; 4]> {
    prop::array::uniform4(-1.0f64..1.0).prop_filter("norm", |q| {
        let n: f64 = q.iter().map(|x| x * x).sum();
        n > 0.01
    })
}

fn vec3() -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-10.0f64..10.0)
}

fn q<T: Real>(a: [f64; 4]) -> Quat<T> {
    Quat::new(t(a[0]), t(a[1]), t(a[2]), t(a[3])).normalize()
}

fn v<T: Real>(a: [f64; 3]) -> Vec3<T> {
    Vec3::new(t(a[0]), t(a[1]), t(a[2]))
}

fn check(ok: bool, msg: impl FnOnce() -> String) -> Result<(), TestCaseError> {
    if ok {
        Ok(())
    } else {
        Err(TestCaseError::fail(msg()))
    }
}

/// Hamilton product laws: associative, |pq| = |p||q|, (pq)* = q* p*, q q* = |q|^2, and not
/// commutative.
fn product_laws<T: Real>(a: [f64; 4], b: [f64; 4], c: [f64; 4]) -> Result<(), TestCaseError> {
    let (p, q_, r) = (q::<T>(a), q::<T>(b), q::<T>(c));
    let e = tol::<T>(8.0);
    check(
        ((p * q_) * r).max_abs_diff(p * (q_ * r)).to_f64() <= e,
        || format!("associativity {p:?} {q_:?} {r:?}"),
    )?;
    check(((p * q_).length() - T::ONE).abs().to_f64() <= e, || {
        "norm".into()
    })?;
    check(
        (p * q_)
            .conjugate()
            .max_abs_diff(q_.conjugate() * p.conjugate())
            .to_f64()
            <= e,
        || "conjugate of product".into(),
    )?;
    let pp = p * p.conjugate();
    check(
        pp.max_abs_diff(Quat::new(T::ZERO, T::ZERO, T::ZERO, p.length_squared()))
            .to_f64()
            <= e,
        || format!("q q* = |q|^2: {pp:?}"),
    )?;
    // Non-commutative: pq - qp = 2 (z_p x z_q, 0).
    let comm = p * q_ - q_ * p;
    let expected = Quat::from_vector(p.vector().cross(q_.vector()) * T::TWO);
    check(comm.max_abs_diff(expected).to_f64() <= e, || {
        format!("commutator {comm:?} vs {expected:?}")
    })
}

/// x' = r x r* (the sandwich), the cheap rotate, and the matrix agree; lengths are kept.
fn rotation_laws<T: Real>(a: [f64; 4], x: [f64; 3]) -> Result<(), TestCaseError> {
    let r = q::<T>(a);
    let x = v::<T>(x);
    let scale = x.length().to_f64().max(1.0);
    let e = tol::<T>(12.0) * scale;
    let s = r.rotate_sandwich(x);
    let c = r.rotate(x);
    let m = r.to_rotation_matrix() * x;
    check(s.max_abs_diff(c).to_f64() <= e, || {
        format!("sandwich {s:?} vs {c:?}")
    })?;
    check(m.max_abs_diff(c).to_f64() <= e, || {
        format!("matrix {m:?} vs {c:?}")
    })?;
    check((c.length() - x.length()).abs().to_f64() <= e, || {
        "length".into()
    })?;
    // The Rodrigues formula on the rotation vector gives the same.
    let rr = RotationVector::from_quat(r).rotate_rodrigues(x);
    check(rr.max_abs_diff(c).to_f64() <= e, || {
        format!("rodrigues {rr:?} vs {c:?}")
    })?;
    // The double cover: -r rotates the same way.
    let n = (-r).rotate(x);
    check(n.max_abs_diff(c).to_f64() <= e, || "double cover".into())
}

/// r = r1 r2 is "first r2, then r1", for vectors and for matrices.
fn composition_laws<T: Real>(a: [f64; 4], b: [f64; 4], x: [f64; 3]) -> Result<(), TestCaseError> {
    let (r1, r2) = (q::<T>(a), q::<T>(b));
    let x = v::<T>(x);
    let e = tol::<T>(16.0) * x.length().to_f64().max(1.0);
    let composed = (r1 * r2).rotate(x);
    let stepwise = r1.rotate(r2.rotate(x));
    check(composed.max_abs_diff(stepwise).to_f64() <= e, || {
        format!("{composed:?} vs {stepwise:?}")
    })?;
    let m = (r1 * r2).to_rotation_matrix();
    let mm = r1.to_rotation_matrix() * r2.to_rotation_matrix();
    check(m.max_abs_diff(&mm).to_f64() <= tol::<T>(16.0), || {
        "R(r1 r2) = R(r1) R(r2)".into()
    })
}

/// Every representation round-trips to the same rotation.
fn conversion_laws<T: Real>(a: [f64; 4]) -> Result<(), TestCaseError> {
    let r = q::<T>(a);
    let m = r.to_rotation_matrix();
    let e = tol::<T>(18.0);
    let close = |other: &RotationMatrix<T>| other.max_abs_diff(&m).to_f64() <= e;
    check(close(&m.to_quat().to_rotation_matrix()), || "matrix".into())?;
    check(
        close(&RotationVector::from_quat(r).to_rotation_matrix()),
        || "rotvec".into(),
    )?;
    check(close(&r.to_axis_angle().to_rotation_matrix()), || {
        "axis-angle".into()
    })?;
    for conv in EulerConvention::ALL {
        let ang = r.to_euler(conv);
        check(close(&ang.to_rotation_matrix()), || {
            format!("{conv} {ang:?}")
        })?;
        // The dual convention gives the same rotation with the angles reversed.
        let dual = r.to_euler(conv.dual());
        check(close(&dual.to_rotation_matrix()), || format!("dual {conv}"))?;
    }
    // Canonical form: w >= 0, and the same rotation.
    let c = r.canonical();
    check(c.w >= T::ZERO && c.eq_rotation(r, T::ZERO), || {
        "canonical".into()
    })
}

/// The geodesic angle is symmetric, sign-blind and equals the angle of r1* r2.
fn angle_laws<T: Real>(a: [f64; 4], b: [f64; 4]) -> Result<(), TestCaseError> {
    let (r1, r2) = (q::<T>(a), q::<T>(b));
    let d = r1.angle_to(r2);
    let e = tol::<T>(16.0);
    check((d - r2.angle_to(r1)).abs().to_f64() <= e, || {
        "symmetric".into()
    })?;
    check((d - r1.angle_to(-r2)).abs().to_f64() <= e, || "sign".into())?;
    let rel = (r1.conjugate() * r2).angle();
    check((d - rel).abs().to_f64() <= e, || format!("{d} vs {rel}"))?;
    check(d >= T::ZERO && d <= T::PI, || "range".into())
}

/// The shortest arc maps `a` onto `b`'s direction, including nearly antiparallel pairs.
fn arc_laws<T: Real>(a: [f64; 3], b: [f64; 3], flip: bool) -> Result<(), TestCaseError> {
    let a = v::<T>(a);
    let mut b = v::<T>(b);
    if a.length().to_f64() < 1e-3 || b.length().to_f64() < 1e-3 {
        return Ok(());
    }
    if flip {
        // Nearly antiparallel: -a plus a small perturbation.
        b = -a + b * t::<T>(1e-6);
    }
    let q = Quat::from_rotation_arc(a, b).map_err(|e| TestCaseError::fail(format!("{e}")))?;
    let got = q.rotate(a.normalize());
    let want = b.normalize();
    check(got.max_abs_diff(want).to_f64() <= tol::<T>(16.0), || {
        format!("{got:?} vs {want:?}")
    })?;
    // Minimal: the rotation axis is perpendicular to both (unless antiparallel).
    let axis = q.vector();
    check(
        axis.dot(a.normalize()).abs().to_f64() <= tol::<T>(16.0),
        || "axis perpendicular to a".into(),
    )
}

/// The nearest rotation to a scaled, noisy rotation is that rotation; it is idempotent.
fn nearest_laws<T: Real>(a: [f64; 4], scale: f64, noise: [f64; 3]) -> Result<(), TestCaseError> {
    let r = q::<T>(a).to_rotation_matrix();
    let m = *r.as_mat3() * t::<T>(scale);
    let near = RotationMatrix::from_mat3_nearest(m).unwrap();
    check(near.max_abs_diff(&r).to_f64() <= tol::<T>(16.0), || {
        format!("scaled: {near:?} vs {r:?}")
    })?;
    // A small perturbation moves the answer by about as much, no more.
    let eps = 1e-3;
    let noisy = *r.as_mat3() + Mat3::outer(v::<T>(noise), Vec3::X) * t::<T>(eps);
    let near2 = RotationMatrix::from_mat3_nearest(noisy).unwrap();
    check(
        near2.as_mat3().orthonormality_error().to_f64() <= tol::<T>(8.0),
        || "orthonormal".into(),
    )?;
    check(near2.max_abs_diff(&r).to_f64() <= 20.0 * eps, || {
        "near".into()
    })?;
    let again = RotationMatrix::from_mat3_nearest(*near2.as_mat3()).unwrap();
    check(
        again.max_abs_diff(&near2).to_f64() <= tol::<T>(16.0),
        || "idempotent".into(),
    )
}

/// Blender-style compatibility picks the same rotation, nearest the previous angles.
fn compatible_laws<T: Real>(a: [f64; 4], jitter: [f64; 3]) -> Result<(), TestCaseError> {
    let r = q::<T>(a);
    for conv in [
        EulerConvention::INTRINSIC_ZYX,
        EulerConvention::EXTRINSIC_XYZ,
        EulerConvention::INTRINSIC_ZXZ,
        EulerConvention::EXTRINSIC_YZY,
    ] {
        let e = r.to_euler(conv);
        // A previous triple: an equivalent one shifted by turns, plus a little jitter.
        let [a0, a1, a2] = e.angles;
        let prev = EulerAngles::new(
            conv,
            [
                a0 + T::TAU + t(jitter[0] * 0.01),
                a1 + t(jitter[1] * 0.01),
                a2 - T::TAU * T::TWO + t(jitter[2] * 0.01),
            ],
        );
        let c = e.make_compatible(&prev);
        let m = c.to_rotation_matrix();
        check(
            m.max_abs_diff(&r.to_rotation_matrix()).to_f64() <= tol::<T>(64.0),
            || format!("{conv}: {c:?} not the same rotation"),
        )?;
        for i in 0..3 {
            check((c.angles[i] - prev.angles[i]).abs().to_f64() <= 0.2, || {
                format!("{conv}: {c:?} not near {prev:?}")
            })?;
        }
    }
    Ok(())
}

/// Rotation vectors: the canonical form stays in the pi-ball, and continuity picks the
/// equivalent vector nearest the previous one.
fn rotvec_laws<T: Real>(r: [f64; 3], turns: i32) -> Result<(), TestCaseError> {
    let r = RotationVector::new(v::<T>(r));
    let m = r.to_rotation_matrix();
    let c = r.canonical();
    let e = tol::<T>(8.0) * r.angle().to_f64().max(1.0);
    check(c.angle() <= T::PI * (T::ONE + T::EPSILON * t(4.0)), || {
        "ball".into()
    })?;
    check(
        c.to_rotation_matrix().max_abs_diff(&m).to_f64() <= e,
        || "same rotation".into(),
    )?;
    if let Ok(n) = c.r.try_normalize() {
        let far = RotationVector::new(c.r + n * (T::TAU * t(turns as f64)));
        let back = c.closest_to(&far);
        check(back.r.max_abs_diff(far.r).to_f64() <= e * 4.0, || {
            format!("{back:?} vs {far:?}")
        })?;
    }
    Ok(())
}

/// Axis-angle: angle in [0, pi], unit axis, same rotation as the quaternion.
fn axis_angle_laws<T: Real>(axis: [f64; 3], angle: f64) -> Result<(), TestCaseError> {
    let axis = v::<T>(axis);
    let Ok(aa) = AxisAngle::new(axis, t(angle)) else {
        return check(axis.length() == T::ZERO, || "only a zero axis fails".into());
    };
    check(aa.angle() >= T::ZERO && aa.angle() <= T::PI, || {
        "range".into()
    })?;
    check(
        (aa.axis().length() - T::ONE).abs().to_f64() <= tol::<T>(2.0),
        || "unit".into(),
    )?;
    let direct = Quat::from_parts(
        axis.normalize() * (t::<T>(angle) * T::HALF).sin(),
        (t::<T>(angle) * T::HALF).cos(),
    );
    check(
        aa.to_quat().rotation_diff(direct).to_f64() <= tol::<T>(8.0) * angle.abs().max(1.0),
        || format!("{aa:?} vs {direct:?}"),
    )
}

macro_rules! for_both {
    ($($name:ident => $check:ident($($arg:ident in $strat:expr),*);)*) => {
        proptest! {
            $(
                #[test]
                fn $name($($arg in $strat),*) {
                    $check::<f32>($($arg.clone()),*)?;
                    $check::<f64>($($arg),*)?;
                }
            )*
        }
    };
}

for_both! {
    hamilton_product_laws => product_laws(a in unit_quat(), b in unit_quat(), c in unit_quat());
    rotating_vectors => rotation_laws(a in unit_quat(), x in vec3());
    composition_is_r2_first => composition_laws(a in unit_quat(), b in unit_quat(), x in vec3());
    conversions_round_trip => conversion_laws(a in unit_quat());
    geodesic_angle => angle_laws(a in unit_quat(), b in unit_quat());
    shortest_arc => arc_laws(a in vec3(), b in vec3(), flip in any::<bool>());
    nearest_rotation => nearest_laws(a in unit_quat(), scale in 1e-3f64..1e3, noise in prop::array::uniform3(-1.0f64..1.0));
    euler_compatibility => compatible_laws(a in unit_quat(), jitter in prop::array::uniform3(-1.0f64..1.0));
    rotation_vector_ball_and_continuity => rotvec_laws(r in prop::array::uniform3(-20.0f64..20.0), turns in -3i32..4);
    axis_angle_canonical => axis_angle_laws(axis in vec3(), angle in -20.0f64..20.0);
}

#[test]
fn non_commuting_counterexample() {
    // Quarter turns about x then y, versus y then x: different rotations.
    let h = core::f64::consts::FRAC_PI_2;
    let xy = Quat::from_rotation_x(h) * Quat::from_rotation_y(h);
    let yx = Quat::from_rotation_y(h) * Quat::from_rotation_x(h);
    assert!(xy.angle_to(yx) > 1.0, "{xy:?} {yx:?}");
    assert!((xy * Vec3::Z).max_abs_diff(Vec3::new(1.0, 0.0, 0.0)) < 1e-15);
    assert!((yx * Vec3::Z).max_abs_diff(Vec3::new(0.0, -1.0, 0.0)) < 1e-15);
}
