//! [`Nalgebra`]: nalgebra's `UnitQuaternion` and `Rotation3`.

use nalgebra::{Matrix3, Quaternion, RealField, Rotation3, Unit, UnitQuaternion, Vector3};
use versor::{EulerConvention, Frame};

use super::{Library, Mat33, Quat4, Vec3a};

/// nalgebra.
///
/// Euler angles: `from_euler_angles(roll, pitch, yaw)` and `euler_angles()` (on
/// `Rotation3` and `UnitQuaternion`) are `R_z(yaw) R_y(pitch) R_x(roll)`: extrinsic `xyz` with
/// angles `(roll, pitch, yaw)` and intrinsic `ZYX` with `(yaw, pitch, roll)`; they are used for
/// those two conventions. `Rotation3::euler_angles_ordered(axes, extrinsic)` (Shuster and
/// Markley's general method) converts a matrix in the 12 Tait-Bryan conventions and is the
/// matrix-to-Euler entry (it asserts that the first and third axes are orthogonal, so it panics
/// for the 12 proper ones, which are therefore "-"); `euler_angles()` is reported in the separate "alt" row. There is no general
/// Euler-to-rotation constructor. `axis_angle()` returns `None` for the identity, counted here
/// as the identity.
#[derive(Clone, Copy, Debug, Default)]
pub struct Nalgebra;

/// Which of nalgebra's roll-pitch-yaw forms `c` is, if any.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Rpy {
    /// Extrinsic xyz: angles `(roll, pitch, yaw)`.
    Xyz,
    /// Intrinsic ZYX: angles `(yaw, pitch, roll)`.
    Zyx,
}

fn rpy(c: EulerConvention) -> Option<Rpy> {
    match c.name() {
        "xyz" => Some(Rpy::Xyz),
        "ZYX" => Some(Rpy::Zyx),
        _ => None,
    }
}

/// `(roll, pitch, yaw)` from angles in the convention's order.
fn to_rpy<T: Copy>(form: Rpy, a: Vec3a<T>) -> (T, T, T) {
    match form {
        Rpy::Xyz => (a[0], a[1], a[2]),
        Rpy::Zyx => (a[2], a[1], a[0]),
    }
}

/// Angles in the convention's order from `(roll, pitch, yaw)`.
fn from_rpy<T: Copy>(form: Rpy, (r, p, y): (T, T, T)) -> Vec3a<T> {
    match form {
        Rpy::Xyz => [r, p, y],
        Rpy::Zyx => [y, p, r],
    }
}

fn unit_quat<T: RealField + Copy>(q: Quat4<T>) -> UnitQuaternion<T> {
    UnitQuaternion::new_unchecked(Quaternion::new(q[3], q[0], q[1], q[2]))
}

fn quat_array<T: RealField + Copy>(q: UnitQuaternion<T>) -> Quat4<T> {
    let c = q.into_inner().coords;
    [c[0], c[1], c[2], c[3]]
}

fn rotation<T: RealField + Copy>(m: Mat33<T>) -> Rotation3<T> {
    Rotation3::from_matrix_unchecked(Matrix3::new(
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    ))
}

fn rows<T: RealField + Copy>(r: Rotation3<T>) -> Mat33<T> {
    let m = r.matrix();
    [
        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
        [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
    ]
}

fn vector<T: RealField + Copy>(v: Vec3a<T>) -> Vector3<T> {
    Vector3::new(v[0], v[1], v[2])
}

fn array<T: RealField + Copy>(v: Vector3<T>) -> Vec3a<T> {
    [v[0], v[1], v[2]]
}

fn axis_angle<T: RealField + Copy>(a: Option<(Unit<Vector3<T>>, T)>) -> (Vec3a<T>, T) {
    match a {
        Some((axis, angle)) => (array(axis.into_inner()), angle),
        None => ([T::one(), T::zero(), T::zero()], T::zero()),
    }
}

impl<T: RealField + Copy> Library<T> for Nalgebra {
    fn name(&self) -> &'static str {
        "nalgebra"
    }
    fn quat_to_matrix(&self, q: Quat4<T>) -> Option<Mat33<T>> {
        Some(rows(unit_quat(q).to_rotation_matrix()))
    }
    fn matrix_to_quat(&self, m: Mat33<T>) -> Option<Quat4<T>> {
        Some(quat_array(UnitQuaternion::from_rotation_matrix(&rotation(
            m,
        ))))
    }
    fn euler_to_quat(&self, c: EulerConvention, a: Vec3a<T>) -> Option<Quat4<T>> {
        let (r, p, y) = to_rpy(rpy(c)?, a);
        Some(quat_array(UnitQuaternion::from_euler_angles(r, p, y)))
    }
    fn euler_to_matrix(&self, c: EulerConvention, a: Vec3a<T>) -> Option<Mat33<T>> {
        let (r, p, y) = to_rpy(rpy(c)?, a);
        Some(rows(Rotation3::from_euler_angles(r, p, y)))
    }
    fn quat_to_euler(&self, c: EulerConvention, q: Quat4<T>) -> Option<Vec3a<T>> {
        Some(from_rpy(rpy(c)?, unit_quat(q).euler_angles()))
    }
    fn matrix_to_euler(&self, c: EulerConvention, m: Mat33<T>) -> Option<Vec3a<T>> {
        // `euler_angles_ordered` asserts that the first and third axes are orthogonal, so it
        // panics for proper Euler sequences: not offered there.
        if c.is_proper() {
            return None;
        }
        let axes = c.axes().map(|a| {
            let mut v = Vector3::zeros();
            v[a.index()] = T::one();
            Unit::new_unchecked(v)
        });
        let extrinsic = c.frame() == Frame::Extrinsic;
        Some(rotation(m).euler_angles_ordered(axes, extrinsic).0)
    }
    fn matrix_to_euler_alt(&self, c: EulerConvention, m: Mat33<T>) -> Option<Vec3a<T>> {
        Some(from_rpy(rpy(c)?, rotation(m).euler_angles()))
    }
    fn rotvec_to_quat(&self, r: Vec3a<T>) -> Option<Quat4<T>> {
        Some(quat_array(UnitQuaternion::from_scaled_axis(vector(r))))
    }
    fn quat_to_rotvec(&self, q: Quat4<T>) -> Option<Vec3a<T>> {
        Some(array(unit_quat(q).scaled_axis()))
    }
    fn rotvec_to_matrix(&self, r: Vec3a<T>) -> Option<Mat33<T>> {
        Some(rows(Rotation3::from_scaled_axis(vector(r))))
    }
    fn matrix_to_rotvec(&self, m: Mat33<T>) -> Option<Vec3a<T>> {
        Some(array(rotation(m).scaled_axis()))
    }
    fn axis_angle_to_quat(&self, axis: Vec3a<T>, angle: T) -> Option<Quat4<T>> {
        let axis = Unit::new_unchecked(vector(axis));
        Some(quat_array(UnitQuaternion::from_axis_angle(&axis, angle)))
    }
    fn quat_to_axis_angle(&self, q: Quat4<T>) -> Option<(Vec3a<T>, T)> {
        Some(axis_angle(unit_quat(q).axis_angle()))
    }
    fn axis_angle_to_matrix(&self, axis: Vec3a<T>, angle: T) -> Option<Mat33<T>> {
        let axis = Unit::new_unchecked(vector(axis));
        Some(rows(Rotation3::from_axis_angle(&axis, angle)))
    }
    fn matrix_to_axis_angle(&self, m: Mat33<T>) -> Option<(Vec3a<T>, T)> {
        Some(axis_angle(rotation(m).axis_angle()))
    }
}
