//! [`Glam`]: glam's `Quat`/`Mat3` (f32) and `DQuat`/`DMat3` (f64).

use glam::{DMat3, DQuat, DVec3, EulerRot, Mat3, Quat, Vec3};
use versor::EulerConvention;

use super::{transpose, Library, Mat33, Quat4, Vec3a};

/// glam. Its `EulerRot` has all 24 conventions with the same meaning as versor's (`XYZ` is
/// intrinsic `R_x(a) R_y(b) R_z(c)`, `XYZEx` extrinsic `R_z(c) R_y(b) R_x(a)`); it has no
/// matrix-to-axis-angle or rotation-vector-to-matrix function (`Mat3::from_axis_angle` is
/// measured as axis-angle to matrix).
#[derive(Clone, Copy, Debug, Default)]
pub struct Glam;

/// glam's name for a versor convention.
pub fn euler_rot(c: EulerConvention) -> EulerRot {
    use EulerRot::*;
    match c.name() {
        "XYZ" => XYZ,
        "XZY" => XZY,
        "YXZ" => YXZ,
        "YZX" => YZX,
        "ZXY" => ZXY,
        "ZYX" => ZYX,
        "XYX" => XYX,
        "XZX" => XZX,
        "YXY" => YXY,
        "YZY" => YZY,
        "ZXZ" => ZXZ,
        "ZYZ" => ZYZ,
        "xyz" => XYZEx,
        "xzy" => XZYEx,
        "yxz" => YXZEx,
        "yzx" => YZXEx,
        "zxy" => ZXYEx,
        "zyx" => ZYXEx,
        "xyx" => XYXEx,
        "xzx" => XZXEx,
        "yxy" => YXYEx,
        "yzy" => YZYEx,
        "zxz" => ZXZEx,
        "zyz" => ZYZEx,
        other => unreachable!("not an Euler convention: {other}"),
    }
}

macro_rules! glam_library {
    ($t:ty, $quat:ty, $mat3:ty, $vec3:ty) => {
        impl Library<$t> for Glam {
            fn name(&self) -> &'static str {
                "glam"
            }
            fn quat_to_matrix(&self, q: Quat4<$t>) -> Option<Mat33<$t>> {
                Some(transpose(
                    <$mat3>::from_quat(<$quat>::from_array(q)).to_cols_array_2d(),
                ))
            }
            fn matrix_to_quat(&self, m: Mat33<$t>) -> Option<Quat4<$t>> {
                let m = <$mat3>::from_cols_array_2d(&transpose(m));
                Some(<$quat>::from_mat3(&m).to_array())
            }
            fn euler_to_quat(&self, c: EulerConvention, a: Vec3a<$t>) -> Option<Quat4<$t>> {
                Some(<$quat>::from_euler(euler_rot(c), a[0], a[1], a[2]).to_array())
            }
            fn euler_to_matrix(&self, c: EulerConvention, a: Vec3a<$t>) -> Option<Mat33<$t>> {
                let m = <$mat3>::from_euler(euler_rot(c), a[0], a[1], a[2]);
                Some(transpose(m.to_cols_array_2d()))
            }
            fn quat_to_euler(&self, c: EulerConvention, q: Quat4<$t>) -> Option<Vec3a<$t>> {
                let (a, b, cc) = <$quat>::from_array(q).to_euler(euler_rot(c));
                Some([a, b, cc])
            }
            fn matrix_to_euler(&self, c: EulerConvention, m: Mat33<$t>) -> Option<Vec3a<$t>> {
                let m = <$mat3>::from_cols_array_2d(&transpose(m));
                let (a, b, cc) = m.to_euler(euler_rot(c));
                Some([a, b, cc])
            }
            fn rotvec_to_quat(&self, r: Vec3a<$t>) -> Option<Quat4<$t>> {
                Some(<$quat>::from_scaled_axis(<$vec3>::from_array(r)).to_array())
            }
            fn quat_to_rotvec(&self, q: Quat4<$t>) -> Option<Vec3a<$t>> {
                Some(<$quat>::from_array(q).to_scaled_axis().to_array())
            }
            fn axis_angle_to_quat(&self, axis: Vec3a<$t>, angle: $t) -> Option<Quat4<$t>> {
                Some(<$quat>::from_axis_angle(<$vec3>::from_array(axis), angle).to_array())
            }
            fn quat_to_axis_angle(&self, q: Quat4<$t>) -> Option<(Vec3a<$t>, $t)> {
                let (axis, angle) = <$quat>::from_array(q).to_axis_angle();
                Some((axis.to_array(), angle))
            }
            fn axis_angle_to_matrix(&self, axis: Vec3a<$t>, angle: $t) -> Option<Mat33<$t>> {
                let m = <$mat3>::from_axis_angle(<$vec3>::from_array(axis), angle);
                Some(transpose(m.to_cols_array_2d()))
            }
        }
    };
}

glam_library!(f32, Quat, Mat3, Vec3);
glam_library!(f64, DQuat, DMat3, DVec3);
