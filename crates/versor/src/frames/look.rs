//! look_at / look_to: the attitude whose forward axis points along a direction, for a body in
//! any axis convention ([`PoseConvention::look_to`], [`PoseConvention::look_at`],
//! [`PoseConvention::view_matrix`]).

use crate::{
    Error, Handedness, Mat3, Mat4, PoseConvention, Real, RigidTransform, RotationMatrix, Vec3,
};

impl PoseConvention {
    /// The `world_from_body` attitude whose forward direction is `forward` and whose up
    /// direction is as close to `up` as possible (both in world coordinates, in any length).
    ///
    /// Which body axis is forward, left and up comes from the body code: `+x` for `FLU`, `+z`
    /// for `RDF` (OpenCV), `-z` for `RUB` (OpenGL). In world coordinates
    /// `f = forward / |forward|`, `l = (up × f) / |up × f|` (`f × up` in a left-handed world,
    /// where the coordinate cross product is minus the physical one) and `u = f × l` (`l × f`);
    /// column `i` of the result is `f`, `l`, `u` or their negation, as axis `i` of the body
    /// code says. For `RUB` in a right-handed world this is the inverse of glam's
    /// `look_to_rh` (the same construction). Rounding: the two normalisations, a few ulps.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite input; [`Error::ZeroNorm`] when `forward` or
    /// `up` is zero; [`Error::ParallelUp`] when they are parallel (`|up × f| <= ε |up|`);
    /// [`Error::HandednessMismatch`] when world and body have opposite handedness (the result
    /// would be a reflection).
    ///
    /// ```
    /// use versor::{AxisConvention, PoseConvention, Vec3};
    /// // A ROS body in an ENU world, facing north: its x axis is north, y west, z up.
    /// let p = PoseConvention::new(AxisConvention::ENU, AxisConvention::FLU);
    /// let r = p.look_to(Vec3::new(0.0, 3.0, 0.0), Vec3::Z)?;
    /// assert_eq!(r * Vec3::X, Vec3::new(0.0, 1.0, 0.0));
    /// assert_eq!(r * Vec3::Y, Vec3::new(-1.0, 0.0, 0.0));
    /// # Ok::<(), versor::Error>(())
    /// ```
    pub fn look_to<T: Real>(
        &self,
        forward: Vec3<T>,
        up: Vec3<T>,
    ) -> Result<RotationMatrix<T>, Error> {
        if self.world.handedness() != self.body.handedness() {
            return Err(Error::HandednessMismatch);
        }
        if !forward.is_finite() || !up.is_finite() {
            return Err(Error::NonFinite);
        }
        let f = forward.try_normalize()?;
        let up_len = up.length();
        if up_len == T::ZERO {
            return Err(Error::ZeroNorm);
        }
        let right_handed = self.world.handedness() == Handedness::Right;
        let left = if right_handed {
            up.cross(f)
        } else {
            f.cross(up)
        };
        let left_len = left.length();
        if left_len <= T::EPSILON * up_len {
            return Err(Error::ParallelUp);
        }
        let l = left / left_len;
        let u = if right_handed { f.cross(l) } else { l.cross(f) };
        // The physical directions F, L, U of the body reference basis, in world coordinates.
        let dirs = [f, l, u];
        let col = |i: usize| {
            let (k, neg) = self.body.direction(i);
            if neg {
                -dirs[k]
            } else {
                dirs[k]
            }
        };
        Ok(RotationMatrix::from_orthonormal_unchecked(Mat3::from_cols(
            col(0),
            col(1),
            col(2),
        )))
    }

    /// The `world_from_body` pose of a body at `eye` whose forward axis points at `target`:
    /// rotation [`look_to`](Self::look_to)`(target - eye, up)` (as a quaternion), translation
    /// `eye`.
    ///
    /// # Errors
    /// As [`look_to`](Self::look_to); [`Error::ZeroNorm`] when `eye == target`.
    ///
    /// ```
    /// use versor::{AxisConvention, PoseConvention, Vec3};
    /// // An OpenCV camera at (0, 0, 2) in an ENU world, looking down at the origin, image top
    /// // towards north.
    /// let cam = PoseConvention::new(AxisConvention::ENU, AxisConvention::RDF);
    /// let pose = cam.look_at(Vec3::new(0.0, 0.0, 2.0), Vec3::ZERO, Vec3::Y)?;
    /// let centre = pose.transform_point(Vec3::new(0.0, 0.0, 2.0)); // 2 m along the optical axis
    /// assert!(centre.max_abs_diff(Vec3::ZERO) < 1e-15);
    /// # Ok::<(), versor::Error>(())
    /// ```
    pub fn look_at<T: Real>(
        &self,
        eye: Vec3<T>,
        target: Vec3<T>,
        up: Vec3<T>,
    ) -> Result<RigidTransform<T>, Error> {
        let r = self.look_to(target - eye, up)?;
        Ok(RigidTransform::new(r.to_quat(), eye))
    }

    /// The view matrix `body_from_world = [R^T, -R^T eye; 0 1]`, the inverse of the
    /// [`look_at`](Self::look_at) pose (with `R` kept as a matrix): what glam's `look_at_rh`
    /// returns for a `RUB` (OpenGL) camera in a right-handed world, and `look_at_lh` for `RUF`
    /// in a left-handed one.
    ///
    /// # Errors
    /// As [`look_at`](Self::look_at).
    ///
    /// ```
    /// use versor::{AxisConvention, PoseConvention, Vec3};
    /// let gl = PoseConvention::same(AxisConvention::RUB);
    /// let view = gl.view_matrix(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y)?;
    /// // The origin is 5 in front of the camera, along its -z.
    /// assert_eq!(view.transform_point(Vec3::ZERO), Vec3::new(0.0, 0.0, -5.0));
    /// # Ok::<(), versor::Error>(())
    /// ```
    pub fn view_matrix<T: Real>(
        &self,
        eye: Vec3<T>,
        target: Vec3<T>,
        up: Vec3<T>,
    ) -> Result<Mat4<T>, Error> {
        let rt = self.look_to(target - eye, up)?.as_mat3().transpose();
        Ok(Mat4::from_mat3_translation(rt, -(rt * eye)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{AxisAlphabet, AxisConvention};

    #[test]
    fn every_body_code_puts_forward_and_up_where_it_says() {
        let f = Vec3::new(0.3, -0.4, 0.5);
        let up = Vec3::new(0.1, 0.2, 1.0);
        for world in [AxisConvention::ENU, AxisConvention::RUF] {
            for body in AxisConvention::all(AxisAlphabet::Body) {
                let p = PoseConvention::new(world, body);
                let r = match p.look_to(f, up) {
                    Ok(r) => r,
                    Err(e) => {
                        assert_eq!(e, Error::HandednessMismatch);
                        assert_ne!(world.handedness(), body.handedness());
                        continue;
                    }
                };
                assert!(r.as_mat3().orthonormality_error() < 1e-15);
                assert!((r.as_mat3().determinant() - 1.0).abs() < 1e-15);
                // The body axis whose letter is F maps to the forward direction; U has a
                // positive component along `up` and is orthogonal to forward.
                for i in 0..3 {
                    let axis = r * Vec3::unit(i);
                    match body.letter(i) {
                        'F' => assert!(axis.max_abs_diff(f.normalize()) < 1e-15),
                        'B' => assert!(axis.max_abs_diff(-f.normalize()) < 1e-15),
                        'U' => assert!(axis.dot(up) > 0.0 && axis.dot(f).abs() < 1e-15),
                        'D' => assert!(axis.dot(up) < 0.0 && axis.dot(f).abs() < 1e-15),
                        _ => assert!(axis.dot(f).abs() < 1e-15 && axis.dot(up).abs() < 1e-15),
                    }
                }
            }
        }
    }

    #[test]
    fn left_is_left_in_both_handednesses() {
        // Facing +x with z up in ENU, left is +y (north); in Unity (RUF), facing +z with y up,
        // left is -x.
        let ros = PoseConvention::same(AxisConvention::FLU);
        let r = ros.look_to(Vec3::<f64>::X, Vec3::Z).unwrap();
        assert_eq!(r * Vec3::Y, Vec3::Y);
        let unity = PoseConvention::same(AxisConvention::RUF);
        let r = unity.look_to(Vec3::<f64>::Z, Vec3::Y).unwrap();
        assert_eq!(r.to_mat3(), Mat3::IDENTITY);
        let r = unity.look_to(Vec3::X, Vec3::Y).unwrap();
        // Facing right: the body's right (+x) is world back (-z).
        assert_eq!(r * Vec3::X, Vec3::new(0.0, 0.0, -1.0));
    }

    #[test]
    fn view_matrix_matches_glam_look_at_rh() {
        // glam 0.32 `DMat4::look_at_rh(eye, center, up)`: f = normalize(center - eye),
        // s = normalize(f x up), u = s x f, rows (s, u, -f) with translation
        // (-s.eye, -u.eye, f.eye). The same operations, spelled out.
        let eye = Vec3::new(1.0, 2.0, 3.0);
        let target = Vec3::new(-0.5, 0.25, 0.1);
        let up = Vec3::new(0.0, 1.0, 0.2);
        let f = (target - eye).normalize();
        let s = f.cross(up).normalize();
        let u = s.cross(f);
        let expected = Mat4::from_rows_array([
            [s.x, s.y, s.z, -s.dot(eye)],
            [u.x, u.y, u.z, -u.dot(eye)],
            [-f.x, -f.y, -f.z, f.dot(eye)],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        let gl = PoseConvention::same(AxisConvention::RUB);
        let view = gl.view_matrix(eye, target, up).unwrap();
        assert!(view.max_abs_diff(&expected) < 1e-15, "{view:?}");
    }

    /// glam's own `look_at_rh` (an OpenGL camera, `RUB`, in a right-handed world) and
    /// `look_at_lh` (`RUF` in a left-handed world, as Unity and DirectX).
    #[cfg(feature = "glam")]
    #[test]
    fn view_matrix_is_glams() {
        use glam::{DMat4, DVec3};
        let (eye, target, up) = ([1.0, 2.0, 3.0], [-0.5, 0.25, 0.1], [0.0, 1.0, 0.2]);
        let g = |a: [f64; 3]| DVec3::from_array(a);
        for (code, theirs) in [
            (
                AxisConvention::RUB,
                DMat4::look_at_rh(g(eye), g(target), g(up).normalize()),
            ),
            (
                AxisConvention::RUF,
                DMat4::look_at_lh(g(eye), g(target), g(up).normalize()),
            ),
        ] {
            let ours = PoseConvention::same(code)
                .view_matrix(Vec3::from(eye), Vec3::from(target), Vec3::from(up))
                .unwrap();
            let rows = ours.to_rows_array();
            let cols = theirs.to_cols_array_2d();
            for i in 0..4 {
                for j in 0..4 {
                    assert!((rows[i][j] - cols[j][i]).abs() < 4e-16, "{code} ({i}, {j})");
                }
            }
        }
    }

    #[test]
    fn degenerate_inputs_are_named() {
        let p = PoseConvention::same(AxisConvention::FLU);
        let e = |f, u| p.look_to::<f64>(f, u).unwrap_err();
        assert_eq!(e(Vec3::ZERO, Vec3::Z), Error::ZeroNorm);
        assert_eq!(e(Vec3::X, Vec3::ZERO), Error::ZeroNorm);
        assert_eq!(e(Vec3::Z, Vec3::Z * 2.0), Error::ParallelUp);
        assert_eq!(e(Vec3::Z, -Vec3::Z), Error::ParallelUp);
        assert_eq!(e(Vec3::new(f64::NAN, 0.0, 0.0), Vec3::Z), Error::NonFinite);
        let eye = Vec3::new(1.0, 1.0, 1.0);
        assert_eq!(p.look_at(eye, eye, Vec3::Z).unwrap_err(), Error::ZeroNorm);
        let mixed = PoseConvention::new(AxisConvention::ENU, AxisConvention::RUF);
        assert_eq!(
            mixed.look_to(Vec3::<f64>::X, Vec3::Z).unwrap_err(),
            Error::HandednessMismatch
        );
    }
}
