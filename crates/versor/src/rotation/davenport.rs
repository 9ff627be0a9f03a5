//! [`DavenportAxes`] and [`DavenportAngles`]: three rotations about arbitrary unit axes with
//! consecutive axes perpendicular, the generalisation of Euler angles.

use crate::{Axis, Error, EulerConvention, Frame, Mat3, Quat, Real, RotationMatrix, Vec3};

/// The axes of a Davenport angle sequence: three unit axes `e1, e2, e3` with `e1 _|_ e2` and
/// `e2 _|_ e3` (Davenport 1973, "Rotations about nonorthogonal axes", AIAA J. 11(6); Shuster &
/// Markley 2003, "Generalization of the Euler angles", J. Astronautical Sciences 51(2)), in
/// an intrinsic or extrinsic [`Frame`].
///
/// - **Extrinsic** (axes fixed in space, first rotation about `e1`):
///   `R = R_e3(c) R_e2(b) R_e1(a)`.
/// - **Intrinsic** (axes carried by the body): `R = R_e1(a) R_e2(b) R_e3(c)`.
///
/// Euler angles are the special case of coordinate axes: `e1, e2, e3 = x, y, z` extrinsic is
/// [`EulerConvention::EXTRINSIC_XYZ`] (scipy `"xyz"`), and so on
/// ([`from_euler_convention`](Self::from_euler_convention)). `e1` and `e3` may be equal, opposite
/// or at any angle `lambda` to each other (Shuster & Markley's `lambda`).
///
/// # Perpendicularity
///
/// Consecutive axes count as perpendicular when `|e1 . e2| <= 1e-7` and `|e2 . e3| <= 1e-7`
/// after normalisation: scipy's tolerance. scipy 1.17's `from_davenport` checks the absolute
/// value too, but its `as_davenport` tests the signed dot product (`dot >= 1e-7` is refused),
/// so it accepts axes at `e1 . e2 = -0.6` and returns angles that do not reproduce the
/// rotation; versor refuses them in both directions.
///
/// ```
/// use versor::{DavenportAxes, Error, Frame, Vec3};
/// let tilted = Vec3::new(1.0, 0.0, 1.0); // normalised on input
/// let axes = DavenportAxes::new(Frame::Extrinsic, [Vec3::X, Vec3::Y, tilted]).unwrap();
/// assert!((axes.axes()[2].length() - 1.0f64).abs() < 4e-16);
/// let bad = DavenportAxes::new(Frame::Extrinsic, [Vec3::X, Vec3::new(-0.6, 0.8, 0.0), Vec3::Z]);
/// assert!(matches!(bad, Err(Error::NotPerpendicular { .. })));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DavenportAxes<T> {
    axes: [Vec3<T>; 3],
    frame: Frame,
}

/// Three Davenport angles (radians) about the axes of a [`DavenportAxes`], in the order of
/// the axes, and whether [`Quat::to_davenport`] found them at gimbal lock.
///
/// Any three finite angles are a rotation ([`to_quat`](Self::to_quat)). Angles produced by
/// [`Quat::to_davenport`] lie in `[-pi, pi]`, the middle one in an interval of length `pi`
/// fixed by the axes (see there).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DavenportAngles<T> {
    /// The axes and frame.
    pub axes: DavenportAxes<T>,
    /// The angles about `e1, e2, e3`, radians.
    pub angles: [T; 3],
    /// Whether the extraction met gimbal lock (the middle angle at either end of its range,
    /// where only a sum or difference of the other two is determined); the third angle was
    /// then set to zero. Always `false` for angles made with [`new`](Self::new).
    pub gimbal_lock: bool,
}

impl<T: Real> DavenportAxes<T> {
    /// The largest `|e_i . e_(i+1)|` accepted, after normalisation: `1e-7` (scipy's).
    pub const TOLERANCE: f64 = 1e-7;

    /// Normalises the axes and checks that consecutive ones are perpendicular.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite component, [`Error::ZeroNorm`] for a zero
    /// axis, [`Error::NotPerpendicular`] (with the larger dot product) when `|e1 . e2|` or
    /// `|e2 . e3|` exceeds [`TOLERANCE`](Self::TOLERANCE).
    pub fn new(frame: Frame, axes: [Vec3<T>; 3]) -> Result<Self, Error> {
        let mut unit = [Vec3::ZERO; 3];
        for (u, a) in unit.iter_mut().zip(axes) {
            *u = a.try_normalize()?;
        }
        let dot = unit[0]
            .dot(unit[1])
            .abs()
            .max(unit[1].dot(unit[2]).abs())
            .to_f64();
        if dot > Self::TOLERANCE {
            return Err(Error::NotPerpendicular { dot });
        }
        Ok(Self { axes: unit, frame })
    }

    /// The coordinate axes of an Euler convention: `"xyz"` is `x, y, z` extrinsic, `"ZXZ"` is
    /// `z, x, z` intrinsic.
    pub fn from_euler_convention(convention: EulerConvention) -> Self {
        Self {
            axes: convention.axes().map(|a: Axis| Vec3::unit(a.index())),
            frame: convention.frame(),
        }
    }

    /// The unit axes `e1, e2, e3`.
    #[inline]
    pub fn axes(&self) -> [Vec3<T>; 3] {
        self.axes
    }

    /// Intrinsic or extrinsic.
    #[inline]
    pub fn frame(&self) -> Frame {
        self.frame
    }

    /// The Euler convention these axes are, if they are exactly `+x`, `+y` or `+z` each.
    fn euler_convention(&self) -> Option<EulerConvention> {
        let mut idx = [Axis::X; 3];
        for (i, a) in self.axes.iter().enumerate() {
            let (one, zero) = (T::ONE, T::ZERO);
            idx[i] = match a.to_array() {
                [x, y, z] if x == one && y == zero && z == zero => Axis::X,
                [x, y, z] if x == zero && y == one && z == zero => Axis::Y,
                [x, y, z] if x == zero && y == zero && z == one => Axis::Z,
                _ => return None,
            };
        }
        EulerConvention::new(self.frame, idx[0], idx[1], idx[2]).ok()
    }
}

impl<T: Real> DavenportAngles<T> {
    /// Angles about given axes (no range reduction).
    #[inline]
    pub const fn new(axes: DavenportAxes<T>, angles: [T; 3]) -> Self {
        Self {
            axes,
            angles,
            gimbal_lock: false,
        }
    }

    /// The unit quaternion `q_e3(c) q_e2(b) q_e1(a)` (extrinsic) or `q_e1(a) q_e2(b) q_e3(c)`
    /// (intrinsic), with `q_e(t) = (e sin(t/2), cos(t/2))`; a few ulps from the exact product.
    pub fn to_quat(&self) -> Quat<T> {
        let [e1, e2, e3] = self.axes.axes;
        let [a, b, c] = self.angles;
        let q = |e: Vec3<T>, t: T| {
            let (s, co) = (t * T::HALF).sin_cos();
            Quat::from_parts(e * s, co)
        };
        match self.axes.frame {
            Frame::Extrinsic => q(e3, c) * q(e2, b) * q(e1, a),
            Frame::Intrinsic => q(e1, a) * q(e2, b) * q(e3, c),
        }
    }

    /// The rotation matrix (through [`to_quat`](Self::to_quat)).
    #[inline]
    pub fn to_rotation_matrix(&self) -> RotationMatrix<T> {
        self.to_quat().to_rotation_matrix_unit()
    }
}

impl<T: Real> Quat<T> {
    /// The rotation from Davenport angles; see [`DavenportAngles::to_quat`].
    #[inline]
    pub fn from_davenport(axes: &DavenportAxes<T>, angles: [T; 3]) -> Self {
        DavenportAngles::new(*axes, angles).to_quat()
    }

    /// The Davenport angles of this unit quaternion about `axes`: the threshold-free method of
    /// Bernardes & Viollet (2022, "Quaternion to Euler angles conversion: a direct, general
    /// and computationally efficient method", PLoS ONE 17(11)), which covers
    /// Davenport axes, reduced to Euler angles about coordinate axes by a change of frame.
    ///
    /// # Method
    ///
    /// Take the extrinsic form `R = R_n3(t3) R_n2(t2) R_n1(t1)`: for extrinsic axes
    /// `n = (e1, e2, e3)` and angles `(a, b, c)`; an intrinsic sequence is the extrinsic one
    /// of the reversed axes `(e3, e2, e1)` with `(c, b, a)`. Let
    /// `lambda = atan2(n3 . (n1 x n2), n3 . n1)`, the angle from `n1` to `n3` about `n2`
    /// (B&V's `lambda`); if it is negative, `n2` and `lambda` change sign (and so does `t2` at
    /// the end), so `lambda` is in `[0, pi]`, as scipy does. In the frame
    /// `C = [n1 | n2 | n1 x n2]`, `n3` is `R_y(-lambda) x`, so
    ///
    /// ```text
    /// R_y(lambda) C^T R C = R_x(t3) R_y(t2 + lambda) R_x(t1)
    /// ```
    ///
    /// are proper Euler angles about coordinate axes: versor's own extraction
    /// ([`Quat::to_euler`], `xyx` extrinsic for an extrinsic sequence and `XYX` intrinsic for
    /// an intrinsic one, so that its third angle is the sequence's third) gives `t1, t3` and
    /// `beta = t2 + lambda` in `[0, pi]`, and `t2 = beta - lambda`. Axes that are exactly
    /// `+x, +y, +z` go to [`Quat::to_euler`] directly, so Euler angles and Davenport angles
    /// about coordinate axes are the same numbers.
    ///
    /// # Range and gimbal lock
    ///
    /// The first and third angles are in `[-pi, pi]`; the middle one in
    /// `[-lambda, pi - lambda]`, or `[lambda - pi, lambda]` when `n2` was flipped: for
    /// Tait-Bryan coordinate axes `[-pi/2, pi/2]`, for proper ones `[0, pi]`. At either end
    /// (`beta` within 4 eps of 0 or pi, the snapping of [`Quat::to_euler`]) the rotation
    /// fixes only the sum or difference of the other two angles: the third is set to zero,
    /// the first takes the whole rotation, and
    /// [`gimbal_lock`](DavenportAngles::gimbal_lock) is `true` (scipy sets the same angle to
    /// zero, but within `1e-7`).
    ///
    /// # Precision
    ///
    /// The change of frame adds two quaternion products to the Euler extraction, so the
    /// angles reproduce the rotation to a few ulps. Axes that are perpendicular only to within
    /// the `1e-7` tolerance give angles that reproduce the rotation to about that dot product.
    /// A zero or non-finite quaternion gives NaN angles.
    ///
    /// ```
    /// use versor::{DavenportAxes, Frame, Quat, Vec3};
    /// let axes = DavenportAxes::new(Frame::Extrinsic, [Vec3::X, Vec3::Y, Vec3::new(1.0, 0.0, 1.0)])
    ///     .unwrap();
    /// let q = Quat::from_davenport(&axes, [0.3, -0.2, 1.1]);
    /// let d = q.to_davenport(&axes);
    /// assert!(d.angles.iter().zip([0.3f64, -0.2, 1.1]).all(|(a, b)| (a - b).abs() < 1e-15));
    /// assert!(!d.gimbal_lock);
    /// ```
    pub fn to_davenport(self, axes: &DavenportAxes<T>) -> DavenportAngles<T> {
        if let Some(conv) = axes.euler_convention() {
            let e = self.to_euler(conv);
            return DavenportAngles {
                axes: *axes,
                angles: e.angles,
                gimbal_lock: e.is_gimbal_locked(),
            };
        }
        let [e1, e2, e3] = axes.axes;
        let (euler, n1, mut n2, n3) = match axes.frame {
            Frame::Extrinsic => (EulerConvention::EXTRINSIC_XYX, e1, e2, e3),
            Frame::Intrinsic => (EulerConvention::INTRINSIC_XYX, e3, e2, e1),
        };
        let mut n12 = n1.cross(n2);
        let mut lambda = n3.dot(n12).atan2(n3.dot(n1));
        let flipped = lambda < T::ZERO;
        if flipped {
            n2 = -n2;
            n12 = -n12;
            lambda = -lambda;
        }
        let frame = RotationMatrix::from_orthonormal_unchecked(Mat3::from_cols(n1, n2, n12));
        let q_frame = frame.to_quat();
        let q = Quat::from_rotation_y(lambda) * q_frame.conjugate() * self * q_frame;
        let e = q.to_euler(euler);
        let [t_first, beta, t_third] = e.angles;
        let middle = beta - lambda;
        DavenportAngles {
            axes: *axes,
            angles: [t_first, if flipped { -middle } else { middle }, t_third],
            gimbal_lock: e.is_gimbal_locked(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::dd::{add, mul, neg, Dd};
    use crate::testing::dd_rotation::{max_diff, quat_matrix};
    use crate::testing::rng::Lcg;
    use core::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

    fn random_quat(g: &mut Lcg) -> Quat<f64> {
        Quat::new(g.signed(), g.signed(), g.signed(), g.signed()).normalize()
    }

    fn rows(q: Quat<f64>) -> [[f64; 3]; 3] {
        q.to_rotation_matrix().as_mat3().to_rows_array()
    }

    /// The double-double Hamilton product.
    fn dd_mul(p: [Dd; 4], q: [Dd; 4]) -> [Dd; 4] {
        let s = |t: [Dd; 4]| add(add(t[0], t[1]), add(t[2], t[3]));
        let [px, py, pz, pw] = p;
        let [qx, qy, qz, qw] = q;
        [
            s([mul(pw, qx), mul(px, qw), mul(py, qz), neg(mul(pz, qy))]),
            s([mul(pw, qy), neg(mul(px, qz)), mul(py, qw), mul(pz, qx)]),
            s([mul(pw, qz), mul(px, qy), neg(mul(py, qx)), mul(pz, qw)]),
            s([
                mul(pw, qw),
                neg(mul(px, qx)),
                neg(mul(py, qy)),
                neg(mul(pz, qz)),
            ]),
        ]
    }

    /// The matrix of Davenport angles, in double-double from the f64 half-angle sines and
    /// cosines (whose rounding is below an ulp per factor).
    fn dd_matrix(axes: &DavenportAxes<f64>, angles: [f64; 3]) -> [[f64; 3]; 3] {
        let f = |e: Vec3<f64>, t: f64| -> [Dd; 4] {
            let (s, c) = (t / 2.0).sin_cos();
            let e = e.to_array().map(|x| mul((x, 0.0), (s, 0.0)));
            [e[0], e[1], e[2], (c, 0.0)]
        };
        let [e1, e2, e3] = axes.axes();
        let [a, b, c] = angles;
        let q = match axes.frame() {
            Frame::Extrinsic => dd_mul(dd_mul(f(e3, c), f(e2, b)), f(e1, a)),
            Frame::Intrinsic => dd_mul(dd_mul(f(e1, a), f(e2, b)), f(e3, c)),
        };
        quat_matrix(q)
    }

    fn axis_sets() -> [(Frame, [Vec3<f64>; 3]); 8] {
        let t = Vec3::new(FRAC_1_SQRT_2, 0.0, FRAC_1_SQRT_2);
        let skew = Vec3::new(0.6, 0.0, -0.8);
        let u = Vec3::new(0.0, 0.28, 0.96);
        [
            (Frame::Extrinsic, [Vec3::X, Vec3::Y, Vec3::Z]),
            (Frame::Intrinsic, [Vec3::Z, Vec3::X, Vec3::Z]),
            (Frame::Extrinsic, [Vec3::X, Vec3::Y, t]),
            (Frame::Intrinsic, [Vec3::X, Vec3::Y, t]),
            // A skewed first axis (in the x-z plane, perpendicular to y).
            (Frame::Extrinsic, [skew, Vec3::Y, Vec3::Z]),
            (Frame::Intrinsic, [skew, Vec3::Y, Vec3::Z]),
            // Signed and general axes.
            (Frame::Extrinsic, [-Vec3::Y, Vec3::X, u]),
            (Frame::Intrinsic, [u, Vec3::X, -Vec3::Z]),
        ]
    }

    #[test]
    fn round_trips_and_double_double_reference() {
        let mut g = Lcg(72);
        for (frame, e) in axis_sets() {
            let axes = DavenportAxes::new(frame, e).unwrap();
            let (mut worst_to, mut worst_from, mut worst32) = (0.0f64, 0.0f64, 0.0f64);
            for k in 0..4000 {
                let q = if k % 4 == 0 {
                    // Near gimbal lock: a middle angle within 1e-9 of an end of its range.
                    let delta = 1e-9 * g.signed();
                    let d = q_lock(&axes, &mut g, delta);
                    d.to_quat()
                } else {
                    random_quat(&mut g)
                };
                let d = q.to_davenport(&axes);
                assert!(d.angles.iter().all(|a| a.abs() <= PI), "{d:?}");
                worst_to = worst_to.max(max_diff(dd_matrix(&axes, d.angles), rows(q)));
                let angles = [g.signed() * PI, g.signed() * 1.5, g.signed() * PI];
                let from = Quat::from_davenport(&axes, angles);
                worst_from = worst_from.max(max_diff(rows(from), dd_matrix(&axes, angles)));
                let axes32 = DavenportAxes::new(frame, e.map(|v| v.cast::<f32>())).unwrap();
                let d32 = q.cast::<f32>().to_davenport(&axes32);
                let back = Quat::from_davenport(&axes, d32.angles.map(|a| a as f64));
                worst32 = worst32.max(max_diff(rows(back), rows(q)));
            }
            assert!(
                worst_to <= 4e-15,
                "{frame:?} {e:?}: to_davenport {worst_to}"
            );
            assert!(
                worst_from <= 4e-15,
                "{frame:?} {e:?}: from_davenport {worst_from}"
            );
            assert!(worst32 <= 2e-6, "{frame:?} {e:?}: f32 {worst32}");
        }
    }

    /// Davenport angles whose middle angle is `delta` from an end of its range.
    fn q_lock(axes: &DavenportAxes<f64>, g: &mut Lcg, delta: f64) -> DavenportAngles<f64> {
        let lo = lock_values(axes)[(g.unit() * 2.0) as usize % 2];
        DavenportAngles::new(*axes, [g.signed() * PI, lo + delta, g.signed() * PI])
    }

    /// The two ends of the middle angle's range.
    fn lock_values(axes: &DavenportAxes<f64>) -> [f64; 2] {
        let [e1, e2, e3] = axes.axes();
        let (n1, n2, n3) = match axes.frame() {
            Frame::Extrinsic => (e1, e2, e3),
            Frame::Intrinsic => (e3, e2, e1),
        };
        let l = n3.dot(n1.cross(n2)).atan2(n3.dot(n1));
        if l < 0.0 {
            // n2 flipped: lambda = -l, range [lambda - pi, lambda].
            [-l - PI, -l]
        } else {
            [-l, PI - l]
        }
    }

    #[test]
    fn exact_lock_is_reported_with_the_third_angle_zero() {
        let mut g = Lcg(73);
        for (frame, e) in axis_sets() {
            let axes = DavenportAxes::new(frame, e).unwrap();
            let [lo, hi] = lock_values(&axes);
            for middle in [lo, hi] {
                let src = DavenportAngles::new(axes, [g.signed() * 3.0, middle, g.signed() * 3.0]);
                let q = src.to_quat();
                let d = q.to_davenport(&axes);
                assert!(d.gimbal_lock, "{frame:?} {e:?} {middle}: {d:?}");
                assert_eq!(d.angles[2], 0.0);
                assert!((d.angles[1] - middle).abs() < 1e-15, "{d:?}");
                let m = max_diff(rows(d.to_quat()), rows(q));
                assert!(m < 4e-15, "{frame:?} {e:?}: {m}");
            }
            // Away from lock by 1e-6: not reported, and exact.
            let src = DavenportAngles::new(axes, [0.4, lo + 1e-6, -0.7]);
            let d = src.to_quat().to_davenport(&axes);
            assert!(!d.gimbal_lock);
            assert!(
                (d.angles[0] - 0.4).abs() < 1e-9 && (d.angles[2] + 0.7).abs() < 1e-9,
                "{d:?}"
            );
        }
    }

    #[test]
    fn coordinate_axes_agree_with_euler_angles() {
        let mut g = Lcg(74);
        for conv in EulerConvention::ALL {
            let axes = DavenportAxes::from_euler_convention(conv);
            for _ in 0..200 {
                let q = random_quat(&mut g);
                let e = q.to_euler(conv);
                let d = q.to_davenport(&axes);
                assert_eq!(d.angles, e.angles, "{conv}");
                let angles = [g.signed(), g.signed(), g.signed()];
                let a = Quat::from_davenport(&axes, angles);
                let b = Quat::from_euler(conv, angles);
                assert!(a.eq_rotation(b, 4e-16), "{conv}");
            }
        }
        // The general method on coordinate axes (a 180-degree frame change around the
        // sequence: e -> R e for a rotation R that is a signed permutation) agrees with the
        // Euler angles of the conjugated rotation.
        let r = Quat::from_rotation_z(FRAC_PI_2); // x -> y, y -> -x
        for conv in EulerConvention::ALL {
            let base = DavenportAxes::<f64>::from_euler_convention(conv);
            let moved = DavenportAxes::new(conv.frame(), base.axes().map(|e| r * e)).unwrap();
            for _ in 0..200 {
                let q = random_quat(&mut g);
                let e = q.to_euler(conv);
                let d = (r * q * r.conjugate()).to_davenport(&moved);
                for (a, b) in d.angles.iter().zip(e.angles) {
                    let diff = (a - b).abs();
                    assert!(
                        diff.min((diff - 2.0 * PI).abs()) < 1e-14,
                        "{conv}: {d:?} vs {e:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn bad_axes_are_named_errors() {
        let n = |e| DavenportAxes::<f64>::new(Frame::Extrinsic, e);
        assert_eq!(n([Vec3::ZERO, Vec3::Y, Vec3::Z]), Err(Error::ZeroNorm));
        assert_eq!(
            n([Vec3::new(f64::NAN, 0.0, 0.0), Vec3::Y, Vec3::Z]),
            Err(Error::NonFinite)
        );
        // scipy's as_davenport accepts this negative dot product; versor does not.
        match n([Vec3::X, Vec3::new(-0.6, 0.8, 0.0), Vec3::Z]) {
            Err(Error::NotPerpendicular { dot }) => assert!((dot - 0.6).abs() < 1e-15),
            other => panic!("{other:?}"),
        }
        assert!(n([Vec3::X, Vec3::Y, Vec3::new(0.0, 2e-7, 1.0)]).is_err());
        assert!(n([Vec3::X, Vec3::Y, Vec3::new(0.0, 5e-8, 1.0)]).is_ok());
        // e1 and e3 need not be perpendicular, nor different.
        assert!(n([Vec3::X, Vec3::Y, Vec3::new(1.0, 0.0, 1.0)]).is_ok());
        assert!(n([Vec3::X, Vec3::Z, -Vec3::X]).is_ok());
    }

    /// Found by the `constructors` fuzzer: an axis with one component exactly 1 was taken as
    /// that coordinate axis whatever its other components, so `(1e-9, 0, 1)` (unit: its norm
    /// rounds to 1) was read as `+z` and `to_davenport` lost the tilt (an error of 8e-5 in
    /// `f32` for the tilt 8.4e-5).
    #[test]
    fn regression_fuzz_davenport_axis_nearly_a_coordinate_axis() {
        let axes = [Vec3::Y, Vec3::new(1e-9f64, 0.0, 1.0), Vec3::Y];
        let d = DavenportAxes::new(Frame::Intrinsic, axes).unwrap();
        assert_eq!(d.axes()[1], Vec3::new(1e-9, 0.0, 1.0));
        assert_eq!(d.euler_convention(), None);
        let q = Quat::from_davenport(&d, [0.3, -1.2, 0.7]);
        let back = q.to_davenport(&d).to_quat();
        let err = q
            .to_rotation_matrix()
            .max_abs_diff(&back.to_rotation_matrix());
        assert!(err < 4e-15, "{err:e}");

        let axes = [Vec3::Y, Vec3::new(8.394616e-5f32, 0.0, 1.0), Vec3::Y];
        let d = DavenportAxes::new(Frame::Intrinsic, axes).unwrap();
        assert_eq!(d.euler_convention(), None);
        let q = Quat::from_davenport(&d, [2.7656583e-14, -1.5707923, 0.0]);
        let back = q.to_davenport(&d).to_quat();
        assert!(q.dot(back).abs() > 1.0 - 1e-6, "{q:?} {back:?}");
    }
}
