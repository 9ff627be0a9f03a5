//! [`Library`]: the conversions of one library, on plain arrays, and its three implementations.
//!
//! Arrays are the common language: quaternions `[x, y, z, w]`, matrices row-major
//! (`m[i][j]` is row `i`, column `j`), vectors `[x, y, z]`, Euler angles in the order of the
//! convention's axes. Moving a value between an array and a library type is exact. A method
//! returns `None` when the library has no such conversion (the default), and the same
//! `None` for every input.

mod glam;
mod nalgebra;
mod versor;

pub use self::glam::Glam;
pub use self::nalgebra::Nalgebra;
pub use self::versor::Versor;

use ::versor::EulerConvention;

/// A quaternion `[x, y, z, w]`.
pub type Quat4<T> = [T; 4];
/// A row-major 3x3 matrix.
pub type Mat33<T> = [[T; 3]; 3];
/// A 3-vector.
pub type Vec3a<T> = [T; 3];

/// The rotation conversions one library offers, in precision `T`.
#[allow(unused_variables)]
pub trait Library<T> {
    /// The name printed in the tables.
    fn name(&self) -> &'static str;
    /// Unit quaternion to rotation matrix.
    fn quat_to_matrix(&self, q: Quat4<T>) -> Option<Mat33<T>> {
        None
    }
    /// Rotation matrix to unit quaternion.
    fn matrix_to_quat(&self, m: Mat33<T>) -> Option<Quat4<T>> {
        None
    }
    /// Euler angles to unit quaternion.
    fn euler_to_quat(&self, c: EulerConvention, angles: Vec3a<T>) -> Option<Quat4<T>> {
        None
    }
    /// Euler angles to rotation matrix.
    fn euler_to_matrix(&self, c: EulerConvention, angles: Vec3a<T>) -> Option<Mat33<T>> {
        None
    }
    /// Unit quaternion to Euler angles.
    fn quat_to_euler(&self, c: EulerConvention, q: Quat4<T>) -> Option<Vec3a<T>> {
        None
    }
    /// Rotation matrix to Euler angles.
    fn matrix_to_euler(&self, c: EulerConvention, m: Mat33<T>) -> Option<Vec3a<T>> {
        None
    }
    /// A second matrix-to-Euler function of the library for some conventions, reported in
    /// its own row (nalgebra's roll-pitch-yaw `Rotation3::euler_angles`).
    fn matrix_to_euler_alt(&self, c: EulerConvention, m: Mat33<T>) -> Option<Vec3a<T>> {
        None
    }
    /// Rotation vector (axis times angle) to unit quaternion.
    fn rotvec_to_quat(&self, r: Vec3a<T>) -> Option<Quat4<T>> {
        None
    }
    /// Unit quaternion to rotation vector.
    fn quat_to_rotvec(&self, q: Quat4<T>) -> Option<Vec3a<T>> {
        None
    }
    /// Rotation vector to rotation matrix.
    fn rotvec_to_matrix(&self, r: Vec3a<T>) -> Option<Mat33<T>> {
        None
    }
    /// Rotation matrix to rotation vector.
    fn matrix_to_rotvec(&self, m: Mat33<T>) -> Option<Vec3a<T>> {
        None
    }
    /// Unit axis and angle to unit quaternion.
    fn axis_angle_to_quat(&self, axis: Vec3a<T>, angle: T) -> Option<Quat4<T>> {
        None
    }
    /// Unit quaternion to unit axis and angle.
    fn quat_to_axis_angle(&self, q: Quat4<T>) -> Option<(Vec3a<T>, T)> {
        None
    }
    /// Unit axis and angle to rotation matrix.
    fn axis_angle_to_matrix(&self, axis: Vec3a<T>, angle: T) -> Option<Mat33<T>> {
        None
    }
    /// Rotation matrix to unit axis and angle.
    fn matrix_to_axis_angle(&self, m: Mat33<T>) -> Option<(Vec3a<T>, T)> {
        None
    }
    /// Unit quaternion to canonical modified Rodrigues parameters.
    fn quat_to_mrp(&self, q: Quat4<T>) -> Option<Vec3a<T>> {
        None
    }
    /// Modified Rodrigues parameters to unit quaternion.
    fn mrp_to_quat(&self, p: Vec3a<T>) -> Option<Quat4<T>> {
        None
    }
    /// Unit quaternion to Gibbs vector.
    fn quat_to_gibbs(&self, q: Quat4<T>) -> Option<Vec3a<T>> {
        None
    }
    /// Gibbs vector to unit quaternion.
    fn gibbs_to_quat(&self, g: Vec3a<T>) -> Option<Quat4<T>> {
        None
    }
    /// The 6D representation (two columns) to rotation matrix, by Gram-Schmidt.
    fn six_d_to_matrix(&self, v: [T; 6]) -> Option<Mat33<T>> {
        None
    }
    /// Davenport angles about `axes` (extrinsic or intrinsic) to unit quaternion.
    fn davenport_to_quat(
        &self,
        axes: [Vec3a<T>; 3],
        extrinsic: bool,
        angles: Vec3a<T>,
    ) -> Option<Quat4<T>> {
        None
    }
    /// Unit quaternion to Davenport angles about `axes`.
    fn quat_to_davenport(
        &self,
        axes: [Vec3a<T>; 3],
        extrinsic: bool,
        q: Quat4<T>,
    ) -> Option<Vec3a<T>> {
        None
    }
}

/// The matrix transposed (row-major to column-major and back).
pub fn transpose<T: Copy>(m: Mat33<T>) -> Mat33<T> {
    [
        [m[0][0], m[1][0], m[2][0]],
        [m[0][1], m[1][1], m[2][1]],
        [m[0][2], m[1][2], m[2][2]],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accuracy::{from_euler, from_quat};
    use crate::dd::Dd;
    use crate::reference::{mat_from_euler, max_abs_diff};

    /// Every library's Euler conversions mean the same convention as the reference: a wrong
    /// mapping (say glam's `XYZ` for versor's `xyz`) would give an O(1) error.
    #[test]
    fn euler_conventions_agree_with_the_reference() {
        let libs: [&dyn Library<f64>; 3] = [&Versor, &Glam, &Nalgebra];
        let angles = [[0.3, -0.7, 1.9], [-2.8, 1.2, 0.4], [1.0, 2.5, -0.6]];
        for c in EulerConvention::ALL {
            for a in angles {
                let r = mat_from_euler(c, a.map(Dd::new));
                for lib in libs {
                    if let Some(q) = lib.euler_to_quat(c, a) {
                        assert!(
                            max_abs_diff(&from_quat(q), &r) < 1e-14,
                            "{} {c}",
                            lib.name()
                        );
                        if let Some(b) = lib.quat_to_euler(c, q) {
                            let e = max_abs_diff(&from_euler(c, b), &r);
                            assert!(e < 1e-14, "{} {c} {e}", lib.name());
                        }
                    }
                    let m = crate::reference::mat_to_f64(&r);
                    if let Some(b) = lib.matrix_to_euler(c, m) {
                        let e = max_abs_diff(&from_euler(c, b), &r);
                        assert!(e < 1e-14, "{} {c} {e}", lib.name());
                    }
                }
            }
        }
    }
}
