//! Fixtures at the singular points: rotation angles 0, 1e-15, 1e-8, 1e-4, pi - 1e-7,
//! pi - 1e-10 and pi; every Euler convention's gimbal lock exactly and within 1e-12 and 1e-6;
//! both sides of every series threshold. f64 against the 4e-15 target (max element of the
//! rotation matrix difference); f32 at its own epsilon.

mod common;

use common::{t, tol, RotDiff};
use versor::{
    AxisAngle, EulerAngles, EulerConvention, Mat3, Quat, Real, RotationMatrix, RotationVector, Vec3,
};

const ANGLES: [f64; 7] = [
    0.0,
    1e-15,
    1e-8,
    1e-4,
    core::f64::consts::PI - 1e-7,
    core::f64::consts::PI - 1e-10,
    core::f64::consts::PI,
];

fn axes<T: Real>() -> Vec<Vec3<T>> {
    let r = |x: f64, y: f64, z: f64| Vec3::new(t::<T>(x), t(y), t(z)).normalize();
    vec![
        Vec3::X,
        Vec3::Y,
        Vec3::Z,
        -Vec3::X,
        r(1.0, 1.0, 1.0),
        r(0.3, -0.8, 0.52),
        r(-0.01, 0.2, -0.97),
    ]
}

/// The accuracy target for precision `T`: 4e-15 in f64 (18 ulps), the same in ulps for f32.
fn target<T: Real>() -> f64 {
    tol::<T>(18.0)
}

/// Every conversion out of and back into the quaternion, judged by the rotation matrix.
fn round_trips_at_special_angles<T: Real>() {
    for axis in axes::<T>() {
        for &angle in &ANGLES {
            let q = AxisAngle::new(axis, t::<T>(angle)).unwrap().to_quat();
            let m = q.to_rotation_matrix();
            // The matrix of the quaternion is exactly orthonormal to rounding.
            assert!(m.as_mat3().orthonormality_error().to_f64() <= tol::<T>(6.0));
            // The unit fast path gives the same matrix to a few ulps.
            assert_close!(
                q.to_rotation_matrix_unit(),
                m,
                tol::<T>(6.0),
                "{axis:?} {angle}"
            );
            // quat -> matrix -> quat
            let q2 = m.to_quat();
            assert_close!(
                RotDiff(q2),
                RotDiff(q),
                target::<T>() / 2.0,
                "{axis:?} {angle}"
            );
            assert_close!(
                q2.to_rotation_matrix(),
                m,
                target::<T>(),
                "{axis:?} {angle}"
            );
            // quat -> rotation vector -> quat
            let r = RotationVector::from_quat(q);
            assert!(r.angle().to_f64() <= core::f64::consts::PI * (1.0 + tol::<T>(2.0)));
            assert_close!(r.to_rotation_matrix(), m, target::<T>(), "{axis:?} {angle}");
            assert_close!(
                r.to_matrix_rodrigues(),
                *m.as_mat3(),
                target::<T>(),
                "{axis:?} {angle}"
            );
            // matrix -> rotation vector
            let rm = RotationVector::from_rotation_matrix(&m);
            assert_close!(
                rm.to_rotation_matrix(),
                m,
                target::<T>(),
                "{axis:?} {angle}"
            );
            // The angle survives (a small-angle rotation vector keeps its size, not just
            // its matrix): relative accuracy at tiny angles.
            if angle > 0.0 && angle < 1.0 {
                let rel = ((r.angle().to_f64() - angle) / angle).abs();
                assert!(rel <= tol::<T>(4.0), "{axis:?} {angle}: {rel:e}");
            }
            // quat -> axis-angle -> quat
            let aa = q.to_axis_angle();
            assert_close!(
                aa.to_rotation_matrix(),
                m,
                target::<T>(),
                "{axis:?} {angle}"
            );
            if angle == 0.0 {
                assert_eq!(aa.axis(), Vec3::X, "documented axis at angle 0");
                assert_eq!(aa.angle(), T::ZERO);
            }
            // quat -> Euler -> quat, every convention
            for conv in EulerConvention::ALL {
                let e = q.to_euler(conv);
                assert_close!(
                    e.to_rotation_matrix(),
                    m,
                    target::<T>(),
                    "{conv} {axis:?} {angle} {e:?}"
                );
                let em = m.to_euler(conv);
                assert_close!(
                    em.to_rotation_matrix(),
                    m,
                    target::<T>(),
                    "{conv} {axis:?} {angle}"
                );
            }
        }
    }
}

/// Rotation matrices at the exact lock: R_i(a) R_j(lock) R_k(c) with the middle factor an exact
/// integer matrix, so the product is exactly singular in floating point.
fn exact_axis_matrix<T: Real>(axis: usize, angle_quarter_turns: i32) -> Mat3<T> {
    let (s, c) = match angle_quarter_turns.rem_euclid(4) {
        0 => (0.0, 1.0),
        1 => (1.0, 0.0),
        2 => (0.0, -1.0),
        _ => (-1.0, 0.0),
    };
    let (s, c) = (t::<T>(s), t::<T>(c));
    match axis {
        0 => Mat3::from_rows_array([
            [T::ONE, T::ZERO, T::ZERO],
            [T::ZERO, c, -s],
            [T::ZERO, s, c],
        ]),
        1 => Mat3::from_rows_array([
            [c, T::ZERO, s],
            [T::ZERO, T::ONE, T::ZERO],
            [-s, T::ZERO, c],
        ]),
        _ => Mat3::from_rows_array([
            [c, -s, T::ZERO],
            [s, c, T::ZERO],
            [T::ZERO, T::ZERO, T::ONE],
        ]),
    }
}

fn axis_matrix<T: Real>(axis: usize, angle: T) -> Mat3<T> {
    match axis {
        0 => Mat3::rotation_x(angle),
        1 => Mat3::rotation_y(angle),
        _ => Mat3::rotation_z(angle),
    }
}

fn gimbal_lock_exact<T: Real>() {
    let outer = [0.0, 0.3, -1.2, 2.9, -core::f64::consts::PI];
    for conv in EulerConvention::ALL {
        let [a0, a1, a2] = conv.axes().map(|a| a.index());
        let locks: [i32; 2] = if conv.is_proper() { [0, 2] } else { [-1, 1] };
        for lock in locks {
            for &first in &outer {
                for &third in &outer {
                    let mid = exact_axis_matrix::<T>(a1, lock);
                    // Intrinsic: R = R_a0(first) R_a1(mid) R_a2(third);
                    // extrinsic: R = R_a2(third) R_a1(mid) R_a0(first).
                    let m = match conv.frame() {
                        versor::Frame::Intrinsic => {
                            axis_matrix(a0, t::<T>(first)) * mid * axis_matrix(a2, t::<T>(third))
                        }
                        versor::Frame::Extrinsic => {
                            axis_matrix(a2, t::<T>(third)) * mid * axis_matrix(a0, t::<T>(first))
                        }
                    };
                    let r = RotationMatrix::from_mat3(m).unwrap();
                    let e = r.to_euler(conv);
                    assert!(
                        e.is_gimbal_locked(),
                        "{conv} lock {lock} {first} {third}: {e:?}"
                    );
                    assert_eq!(e.angles[2], T::ZERO, "{conv}: third angle at exact lock");
                    assert!(!e.angles[2].is_sign_negative(), "{conv}: +0, not -0");
                    let expected_mid = t::<T>(lock as f64) * T::FRAC_PI_2;
                    assert_eq!(e.angles[1], expected_mid, "{conv}");
                    assert!(e.angles[0].abs() <= T::PI);
                    assert_close!(
                        e.to_rotation_matrix(),
                        r,
                        target::<T>(),
                        "{conv} lock {lock} {first} {third}: {e:?}"
                    );
                }
            }
        }
    }
}

fn gimbal_lock_nearby<T: Real>() {
    let outer = [0.0, 0.3, -1.2, 2.9];
    for conv in EulerConvention::ALL {
        for lock in conv.lock_angles::<f64>() {
            // Offsets that stay inside the range: towards the middle of it.
            let inward = if lock > 0.0 { -1.0 } else { 1.0 };
            let inward = if conv.is_proper() && lock == 0.0 {
                1.0
            } else {
                inward
            };
            for offset in [1e-12, 1e-6] {
                for &a in &outer {
                    for &c in &outer {
                        let b = lock + inward * offset;
                        let e = EulerAngles::new(conv, [t::<T>(a), t::<T>(b), t::<T>(c)]);
                        let q = e.to_quat();
                        let back = q.to_euler(conv);
                        assert_close!(
                            back.to_rotation_matrix(),
                            q.to_rotation_matrix(),
                            target::<T>(),
                            "{conv} b = lock + {offset:e}: {e:?} -> {back:?}"
                        );
                        // The middle angle is recovered to the conditioning of the problem;
                        // at 1e-6 from lock in f64 it is not snapped to the lock.
                        if T::EPSILON.to_f64() < 1e-10 && offset == 1e-6 {
                            assert!(!back.is_gimbal_locked(), "{conv} {back:?}");
                            assert!((back.angles[1].to_f64() - b).abs() < 1e-12, "{back:?}");
                        }
                    }
                }
            }
        }
    }
}

/// Both sides of the rotation-vector series threshold, and the tiny-vector limit.
fn rotvec_series_threshold<T: Real>() {
    let th = RotationVector::<T>::series_threshold().to_f64();
    for theta in [th * 0.5, th * 0.999, th * 1.001, th * 2.0, 1e-30] {
        for axis in axes::<T>() {
            let r = RotationVector::new(axis * t::<T>(theta));
            let q = r.to_quat();
            let exact = AxisAngle::new(axis, t::<T>(theta)).unwrap().to_quat();
            assert_close!(q, exact, tol::<T>(2.0), "theta {theta:e}");
            let back = RotationVector::from_quat(q);
            let rel = back.r.max_abs_diff(r.r).to_f64() / theta;
            assert!(rel <= tol::<T>(4.0), "theta {theta:e}: relative {rel:e}");
        }
    }
}

/// Exact half turns and angle 0 through every constructor.
fn half_turns_exact<T: Real>() {
    for axis in axes::<T>() {
        let q = Quat::from_axis_angle(axis, T::PI).unwrap();
        assert!(q.w.abs().to_f64() <= tol::<T>(1.0));
        let aa = q.to_axis_angle();
        assert_close!(aa.angle().to_f64(), T::PI.to_f64(), tol::<T>(4.0));
        let back = RotationVector::from_quat(q).to_quat();
        assert_close!(RotDiff(back), RotDiff(q), tol::<T>(4.0));
    }
    assert_eq!(
        Quat::<T>::from_axis_angle(Vec3::Z, T::ZERO).unwrap(),
        Quat::IDENTITY
    );
    assert_eq!(RotationVector::<T>::IDENTITY.to_quat(), Quat::IDENTITY);
    assert_eq!(RotationVector::from_quat(Quat::<T>::IDENTITY).r, Vec3::ZERO);
}

both_precisions!(
    round_trips_at_special_angles,
    gimbal_lock_exact,
    gimbal_lock_nearby,
    rotvec_series_threshold,
    half_turns_exact,
);
