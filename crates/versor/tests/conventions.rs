//! The conventions stated in the README and the crate docs, each tested once, plus the named
//! errors of every checked constructor.

mod common;

use core::f64::consts::{FRAC_PI_2, PI};
use versor::{
    Affine3, AxisAngle, Error, EulerAngles, EulerConvention, Frame, Mat3, Mat4, Quat,
    RotationMatrix, RotationVector, Vec3, Vec4,
};

#[test]
fn quaternion_storage_is_vector_part_first() {
    // The lecture's q = (z, s): (x, y, z) then w.
    let q = Quat::from_parts(Vec3::new(1.0, 2.0, 3.0), 4.0);
    assert_eq!(q.to_array(), [1.0, 2.0, 3.0, 4.0]);
    assert_eq!((q.x, q.y, q.z, q.w), (1.0, 2.0, 3.0, 4.0));
    // A rotation is (r sin(theta/2), cos(theta/2)).
    let r = Quat::from_axis_angle(Vec3::Z, 1.0).unwrap();
    assert_close!(r, Quat::new(0.0, 0.0, 0.5f64.sin(), 0.5f64.cos()), 1e-16);
}

#[test]
fn hamilton_product_and_the_lecture_formula() {
    // The lecture prints q.p = (z_q s_p + z_p s_q + z_p x z_q, s_p s_q - z_p . z_q).
    let lecture = |q: Quat<f64>, p: Quat<f64>| {
        let (zq, sq, zp, sp) = (q.vector(), q.w, p.vector(), p.w);
        Quat::from_parts(zq * sp + zp * sq + zp.cross(zq), sp * sq - zp.dot(zq))
    };
    let q = Quat::new(0.1, -0.7, 0.3, 0.6);
    let p = Quat::new(-0.4, 0.2, 0.9, -0.1);
    // Our product is Hamilton's: the cross term is z_q x z_p, so the printed formula is our
    // p * q, not q * p.
    assert_close!(lecture(q, p), p * q, 1e-16);
    assert!(lecture(q, p).max_abs_diff(q * p) > 0.1);
    // i j = k.
    let (i, j) = (Quat::new(1.0, 0.0, 0.0, 0.0), Quat::new(0.0, 1.0, 0.0, 0.0));
    assert_eq!(i * j, Quat::new(0.0, 0.0, 1.0, 0.0));
}

#[test]
fn composition_r1_r2_applies_r2_first() {
    let r1 = Quat::from_rotation_x(FRAC_PI_2); // y -> z
    let r2 = Quat::from_rotation_z(FRAC_PI_2); // x -> y
    let r = r1 * r2;
    // x -> (r2) y -> (r1) z.
    assert_close!(r * Vec3::X, Vec3::Z, 1e-15);
    // Matrices compose the same way: R(r1 r2) = R(r1) R(r2).
    assert_close!(
        *r.to_rotation_matrix().as_mat3(),
        Mat3::rotation_x(FRAC_PI_2) * Mat3::rotation_z(FRAC_PI_2),
        1e-15
    );
    // And x' = r x r* with our product is the same vector.
    assert_close!(r.rotate_sandwich(Vec3::X), Vec3::Z, 1e-15);
}

#[test]
fn right_hand_rule_and_active_rotations() {
    // R_z(90) x = y, R_x(90) y = z, R_y(90) z = x: the vector moves, the frame does not.
    assert_close!(Mat3::rotation_z(FRAC_PI_2) * Vec3::X, Vec3::Y, 1e-16);
    assert_close!(Mat3::rotation_x(FRAC_PI_2) * Vec3::Y, Vec3::Z, 1e-16);
    assert_close!(Mat3::rotation_y(FRAC_PI_2) * Vec3::Z, Vec3::X, 1e-16);
    assert_close!(Quat::from_rotation_z(FRAC_PI_2) * Vec3::X, Vec3::Y, 4e-16);
    assert_close!(Quat::from_rotation_x(FRAC_PI_2) * Vec3::Y, Vec3::Z, 4e-16);
    assert_close!(Quat::from_rotation_y(FRAC_PI_2) * Vec3::Z, Vec3::X, 4e-16);
    // Right-handed frame.
    assert_eq!(Vec3::<f64>::X.cross(Vec3::Y), Vec3::Z);
}

#[test]
fn matrices_are_column_major_and_act_on_columns() {
    let m = Mat3::from_rows_array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    // Storage: cols[j] is column j.
    assert_eq!(m.cols[0], Vec3::new(1.0, 4.0, 7.0));
    assert_eq!(m[(0, 2)], 3.0);
    // Column vectors: M e_x is the first column.
    assert_eq!(m * Vec3::X, m.cols[0]);
    // A * B is "first B, then A".
    let a = Mat4::from_translation(Vec3::new(1.0, 0.0, 0.0));
    let b = Mat4::from_scale(Vec3::splat(2.0));
    assert_eq!((a * b).transform_point(Vec3::X), Vec3::new(3.0, 0.0, 0.0));
    assert_eq!((b * a).transform_point(Vec3::X), Vec3::new(4.0, 0.0, 0.0));
    // Translation lives in the last column.
    assert_eq!(a.cols[3], Vec4::new(1.0, 0.0, 0.0, 1.0));
}

#[test]
fn euler_conventions_compose_as_documented() {
    let (a, b, c) = (0.4, -0.3, 1.3);
    let rx = Mat3::rotation_x;
    let ry = Mat3::rotation_y;
    let rz = Mat3::rotation_z;
    let check = |conv: EulerConvention, expected: Mat3<f64>| {
        let got = *EulerAngles::new(conv, [a, b, c])
            .to_rotation_matrix()
            .as_mat3();
        assert_close!(got, expected, 1e-15, "{conv}");
    };
    // Intrinsic "ZYX": R = R_z(a) R_y(b) R_x(c), the lecture's R = R_z R_y R_x.
    check(EulerConvention::INTRINSIC_ZYX, rz(a) * ry(b) * rx(c));
    // Extrinsic "xyz": R = R_z(c) R_y(b) R_x(a), the lecture's too, angles in x, y, z order.
    check(EulerConvention::EXTRINSIC_XYZ, rz(c) * ry(b) * rx(a));
    check(EulerConvention::INTRINSIC_XYZ, rx(a) * ry(b) * rz(c));
    check(EulerConvention::EXTRINSIC_ZYX, rx(c) * ry(b) * rz(a));
    check(EulerConvention::INTRINSIC_ZXZ, rz(a) * rx(b) * rz(c));
    check(EulerConvention::EXTRINSIC_ZXZ, rz(c) * rx(b) * rz(a));
    check(EulerConvention::INTRINSIC_YXZ, ry(a) * rx(b) * rz(c));
    // Names: scipy's letters.
    assert_eq!(EulerConvention::INTRINSIC_ZYX.name(), "ZYX");
    assert_eq!(EulerConvention::EXTRINSIC_XYZ.to_string(), "xyz");
    assert_eq!(
        "zxz".parse::<EulerConvention>(),
        Ok(EulerConvention::EXTRINSIC_ZXZ)
    );
    assert_eq!(
        "YZY".parse::<EulerConvention>(),
        Ok(EulerConvention::INTRINSIC_YZY)
    );
    // All 24, distinct, each parsing back from its name.
    for (k, conv) in EulerConvention::ALL.into_iter().enumerate() {
        assert_eq!(conv.name().parse::<EulerConvention>(), Ok(conv));
        assert_eq!(conv.frame() == Frame::Intrinsic, k < 12);
        for other in &EulerConvention::ALL[..k] {
            assert_ne!(*other, conv);
        }
    }
}

#[test]
fn euler_sequence_errors() {
    for bad in [
        "xyZ", "Xyz", "xxy", "XYY", "abc", "xy", "xyzx", "", "x y", "XXX",
    ] {
        assert_eq!(
            bad.parse::<EulerConvention>(),
            Err(Error::InvalidEulerSequence),
            "{bad:?}"
        );
    }
}

#[test]
fn checked_constructors_name_the_problem() {
    // Vectors and quaternions.
    assert_eq!(Vec3::<f64>::ZERO.try_normalize(), Err(Error::ZeroNorm));
    assert_eq!(
        Vec3::new(f64::NAN, 0.0, 0.0).try_normalize(),
        Err(Error::NonFinite)
    );
    assert_eq!(
        Quat::<f64>::new(0.0, 0.0, 0.0, 0.0).try_normalize(),
        Err(Error::ZeroNorm)
    );
    assert_eq!(
        Quat::new(0.0, f64::INFINITY, 0.0, 1.0).try_normalize(),
        Err(Error::NonFinite)
    );
    // Rotation matrices.
    let mut m = Mat3::<f64>::IDENTITY;
    m.cols[2].z = f64::NAN;
    assert_eq!(RotationMatrix::from_mat3(m), Err(Error::NonFinite));
    assert!(matches!(
        RotationMatrix::from_mat3(Mat3::from_scale(Vec3::splat(2.0))),
        Err(Error::NotOrthonormal { deviation }) if deviation == 3.0
    ));
    assert_eq!(
        RotationMatrix::from_mat3(
            Mat3::rotation_z(0.3) * Mat3::from_scale(Vec3::new(1.0, -1.0, 1.0))
        ),
        Err(Error::Reflection)
    );
    // A matrix just within the tolerance is accepted; just beyond is refused.
    let tol = RotationMatrix::<f64>::default_tolerance();
    let within = Mat3::from_scale(Vec3::new(1.0 + tol * 0.4, 1.0, 1.0));
    let beyond = Mat3::from_scale(Vec3::new(1.0 + tol * 0.6, 1.0, 1.0));
    assert!(RotationMatrix::from_mat3(within).is_ok());
    assert!(RotationMatrix::from_mat3(beyond).is_err());
    // Axis-angle.
    assert_eq!(AxisAngle::new(Vec3::ZERO, 1.0), Err(Error::ZeroAxis));
    assert_eq!(
        Quat::from_axis_angle(Vec3::ZERO, -2.0),
        Err(Error::ZeroAxis)
    );
    assert_eq!(
        RotationVector::from_axis_angle(Vec3::ZERO, 1.0),
        Err(Error::ZeroAxis)
    );
    assert_eq!(AxisAngle::new(Vec3::X, f64::NAN), Err(Error::NonFinite));
    // Between two vectors.
    assert_eq!(
        Quat::<f64>::from_rotation_arc(Vec3::ZERO, Vec3::X),
        Err(Error::ZeroNorm)
    );
    assert_eq!(
        Quat::from_rotation_arc(Vec3::X, Vec3::new(f64::NAN, 0.0, 0.0)),
        Err(Error::NonFinite)
    );
    // Affine.
    let mut p = Mat4::<f64>::IDENTITY;
    p.cols[3].w = 2.0;
    assert_eq!(Affine3::from_mat4(&p), Err(Error::Projective));
    assert_eq!(
        Affine3::from_scale(Vec3::new(0.0, 1.0, 1.0)).inverse(),
        Err(Error::Singular)
    );
    // Messages are readable.
    assert_eq!(
        Error::Reflection.to_string(),
        "matrix is a reflection (determinant -1)"
    );
    assert!(Error::NotOrthonormal { deviation: 0.5 }
        .to_string()
        .contains("5.000e-1"));
}

#[test]
fn documented_outputs_on_degenerate_input() {
    // normalize returns NaN (documented), never panics.
    assert!(Vec3::<f64>::ZERO.normalize().is_nan());
    assert!(Quat::<f32>::new(0.0, 0.0, 0.0, 0.0).normalize().is_nan());
    // The identity's axis-angle axis is x.
    assert_eq!(Quat::<f64>::IDENTITY.to_axis_angle().axis(), Vec3::X);
    // A half turn's axis is the canonical one.
    let h = Quat::new(0.0, 0.0, -1.0, 0.0).to_axis_angle();
    assert_eq!((h.axis(), h.angle()), (Vec3::Z, PI));
    // Non-unit quaternions are normalised by the conversions.
    let q = Quat::new(0.0, 0.0, 2.0, 2.0);
    assert_close!(
        *q.to_rotation_matrix().as_mat3(),
        Mat3::rotation_z(FRAC_PI_2),
        1e-15
    );
}
