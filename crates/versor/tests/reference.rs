//! Conversions checked against independent reference vectors made with scipy 1.17
//! (`tests/data/gen_reference.py`, see `tests/data/README.md`).
//!
//! Error measure: the largest element of the difference of rotation matrices (the issue's
//! 4e-15 target in f64), or of quaternions up to sign where stated. Where scipy itself is less
//! exact (its `as_euler` snaps to gimbal lock within 1e-7), the output is judged by the rotation
//! it represents, not by scipy's angles.

mod common;

use common::{read_reference, RotDiff};
use versor::{EulerConvention, Mat3, Quat, Real, RotationMatrix, RotationVector, Vec3};

/// The f64 accuracy target: max element of the rotation matrix difference.
const TARGET: f64 = 4e-15;

fn quat(r: &[f64]) -> Quat<f64> {
    Quat::new(r[0], r[1], r[2], r[3])
}

fn mat(r: &[f64]) -> Mat3<f64> {
    Mat3::from_rows_array([[r[0], r[1], r[2]], [r[3], r[4], r[5]], [r[6], r[7], r[8]]])
}

#[test]
fn quat_to_matrix_matches_scipy() {
    let blocks = read_reference("quat_to_matrix.txt");
    let unit = common::block(&blocks, "unit");
    assert!(unit.len() > 250);
    for row in unit {
        let q = quat(&row[..4]);
        let m = mat(&row[4..]);
        assert_close!(*q.to_rotation_matrix().as_mat3(), m, TARGET, "{row:?}");
        // f32: the same rotation to f32 accuracy.
        let m32 = q.cast::<f32>().to_rotation_matrix().as_mat3().cast::<f64>();
        assert_close!(m32, m, common::tol::<f32>(8.0), "{row:?}");
        // The unit fast path, on the same (unit) quaternions, in both precisions.
        assert_close!(*q.to_rotation_matrix_unit().as_mat3(), m, TARGET, "{row:?}");
        let u32 = q
            .cast::<f32>()
            .to_rotation_matrix_unit()
            .as_mat3()
            .cast::<f64>();
        assert_close!(u32, m, common::tol::<f32>(8.0), "{row:?}");
    }
    let non_unit = common::block(&blocks, "non_unit");
    assert_eq!(non_unit.len(), 30);
    for row in non_unit {
        let q = quat(&row[..4]);
        assert_close!(
            *q.to_rotation_matrix().as_mat3(),
            mat(&row[4..]),
            TARGET,
            "{row:?}"
        );
        assert_close!(
            *q.try_normalize().unwrap().to_rotation_matrix().as_mat3(),
            mat(&row[4..]),
            TARGET
        );
        assert_close!(
            *q.try_normalize()
                .unwrap()
                .to_rotation_matrix_unit()
                .as_mat3(),
            mat(&row[4..]),
            TARGET
        );
    }
}

#[test]
fn matrix_to_quat_matches_scipy() {
    let blocks = read_reference("matrix_to_quat.txt");
    for row in common::block(&blocks, "matrix_to_quat") {
        let r = RotationMatrix::from_mat3(mat(&row[..9])).unwrap();
        let q = r.to_quat();
        assert!(q.w >= 0.0);
        assert_close!(
            RotDiff(q),
            RotDiff(quat(&row[9..])),
            TARGET / 2.0,
            "{row:?}"
        );
        assert_close!(q.to_rotation_matrix(), r, TARGET, "{row:?}");
        // f32 input gives the f32-accurate quaternion.
        let r32 = RotationMatrix::from_mat3(mat(&row[..9]).cast::<f32>()).unwrap();
        assert_close!(
            RotDiff(r32.to_quat().cast::<f64>()),
            RotDiff(quat(&row[9..])),
            common::tol::<f32>(4.0),
            "{row:?}"
        );
    }
}

#[test]
fn rotation_vectors_match_scipy() {
    let blocks = read_reference("rotvec.txt");
    for row in common::block(&blocks, "as_rotvec") {
        let r = Vec3::new(row[0], row[1], row[2]);
        let q = quat(&row[3..]);
        let ours = RotationVector::from_quat(q);
        assert!(ours.angle() <= f64::PI, "{row:?} {ours:?}");
        // Near pi, r and -r are the same rotation; compare as rotations there.
        if r.length() < f64::PI - 1e-6 {
            assert_close!(ours.r, r, 2.0 * TARGET, "{row:?}");
        }
        assert_close!(
            ours.to_rotation_matrix(),
            q.to_rotation_matrix(),
            TARGET,
            "{row:?}"
        );
        let back = RotationVector::new(r).to_quat();
        assert_close!(RotDiff(back), RotDiff(q), TARGET / 2.0, "{row:?}");
        assert_close!(
            RotationVector::new(r).to_matrix_rodrigues(),
            *q.to_rotation_matrix().as_mat3(),
            TARGET,
            "{row:?}"
        );
    }
    let wrapping = common::block(&blocks, "from_rotvec_wrapping");
    assert!(wrapping.len() > 80);
    for row in wrapping {
        let r = RotationVector::new(Vec3::new(row[0], row[1], row[2]));
        let q = quat(&row[3..]);
        // Far from the origin, the rounding of |r| itself limits the accuracy: the
        // quaternion's angle is off by about |r| eps.
        let tol = TARGET.max(2.0 * r.angle() * f64::EPSILON);
        assert_close!(RotDiff(r.to_quat()), RotDiff(q), tol, "{row:?}");
        let c = r.canonical();
        assert!(c.angle() <= f64::PI + 4.0 * f64::EPSILON, "{row:?} {c:?}");
        assert_close!(RotDiff(c.to_quat()), RotDiff(q), tol, "{row:?}");
    }
}

fn euler_file(conv: EulerConvention) -> String {
    match conv.frame() {
        versor::Frame::Intrinsic => format!("euler_intr_{}.txt", conv.name()),
        versor::Frame::Extrinsic => format!("euler_extr_{}.txt", conv.name()),
    }
}

/// Angles equal modulo 2 pi (scipy returns both -pi and pi).
fn angle_diff(a: f64, b: f64) -> f64 {
    (a - b).wrap_angle().abs()
}

#[test]
fn euler_to_quat_matches_scipy_for_all_24_conventions() {
    for conv in EulerConvention::ALL {
        let blocks = read_reference(&euler_file(conv));
        let rows = common::block(&blocks, "from_euler");
        assert_eq!(rows.len(), 130, "{conv}");
        for row in rows {
            let angles = [row[0], row[1], row[2]];
            let q = Quat::from_euler(conv, angles);
            let reference = quat(&row[3..]);
            assert_close!(
                RotDiff(q),
                RotDiff(reference),
                TARGET / 2.0,
                "{conv} {row:?}"
            );
            assert_close!(
                q.to_rotation_matrix(),
                reference.to_rotation_matrix(),
                TARGET,
                "{conv} {row:?}"
            );
            let q32 = Quat::from_euler(conv, angles.map(|a| a as f32));
            assert_close!(
                RotDiff(q32.cast::<f64>()),
                RotDiff(reference),
                common::tol::<f32>(6.0),
                "{conv} {row:?}"
            );
        }
    }
}

#[test]
fn quat_to_euler_matches_scipy_for_all_24_conventions() {
    for conv in EulerConvention::ALL {
        let blocks = read_reference(&euler_file(conv));
        let rows = common::block(&blocks, "as_euler");
        assert_eq!(rows.len(), 277, "{conv}");
        for row in rows {
            let q = quat(&row[3..]);
            let e = q.to_euler(conv);
            // Judged by the rotation the angles represent: always within the target.
            assert_close!(
                e.to_rotation_matrix(),
                q.to_rotation_matrix(),
                TARGET,
                "{conv} {row:?} -> {e:?}"
            );
            // Ranges.
            // The middle angle ranges between the two lock values.
            let [lo, hi] = conv.lock_angles::<f64>();
            assert!(e.angles[1] >= lo && e.angles[1] <= hi, "{conv} {e:?}");
            assert!(e.angles[0].abs() <= f64::PI && e.angles[2].abs() <= f64::PI);
            // Away from lock, the angles themselves agree with scipy's. (Within 1e-7 of lock
            // scipy snaps to the lock and its angles are off by up to 1e-7; near it the outer
            // angles are ill-conditioned, so compare them only well away from lock.)
            if e.distance_to_lock() > 1e-3 {
                for i in 0..3 {
                    let d = angle_diff(e.angles[i], row[i]);
                    assert!(d < 1e-12, "{conv} angle {i}: {e:?} vs {row:?} ({d:e})");
                }
            } else {
                assert!(
                    (e.angles[1] - row[1]).abs() < 1e-6,
                    "{conv} {e:?} vs {row:?}"
                );
            }
        }
    }
}

#[test]
fn scipy_snaps_near_lock_but_versor_does_not() {
    // The ZYZ file holds rotations about z by pi - 1e-10: scipy reports them as locked
    // (|b| <= 1e-7) and its angles reproduce the rotation only to ~1e-7 or worse in places.
    // versor's reproduce it to the target everywhere; count that scipy's do not.
    let mut scipy_worse = 0;
    for conv in EulerConvention::ALL.into_iter().filter(|c| c.is_proper()) {
        let blocks = read_reference(&euler_file(conv));
        for row in common::block(&blocks, "as_euler") {
            let q = quat(&row[3..]);
            let theirs = Quat::from_euler(conv, [row[0], row[1], row[2]]);
            let err = theirs
                .to_rotation_matrix()
                .max_abs_diff(&q.to_rotation_matrix());
            let ours = q.to_euler(conv).to_rotation_matrix();
            assert!(ours.max_abs_diff(&q.to_rotation_matrix()) <= TARGET);
            if err > 1e-12 {
                scipy_worse += 1;
            }
        }
    }
    assert!(
        scipy_worse > 0,
        "expected scipy's near-lock snapping to show"
    );
}

#[test]
fn slerp_matches_scipy() {
    let blocks = read_reference("slerp.txt");
    let rows = common::block(&blocks, "slerp");
    assert_eq!(rows.len(), 330);
    for row in rows {
        let (a, b, t) = (quat(&row[..4]), quat(&row[4..8]), row[8]);
        let q = a.slerp(b, t);
        assert_close!(
            RotDiff(q),
            RotDiff(quat(&row[9..])),
            TARGET / 2.0,
            "{row:?}"
        );
        assert!((q.length() - 1.0).abs() <= 4.0 * f64::EPSILON);
    }
}
