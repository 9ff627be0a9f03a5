//! # A guided tour of 3D transforms, following the lecture
//!
//! This page walks through the topics of the lecture versor implements (homogeneous
//! transforms and shears, axis-aligned rotations, Euler angles and gimbal lock, exponential
//! maps, quaternions, interpolation), each with code that runs as a test. It contains no items;
//! it is documentation only.
//!
//! ## 1. Homogeneous transforms: points and directions
//!
//! A 4x4 matrix acts on `(x, y, z, w)`. Points have `w = 1` and are moved by the translation in
//! the last column; directions have `w = 0` and are not. Products compose right to left.
//!
//! ```
//! use versor::{Mat4, Vec3, Vec4};
//! let t = Mat4::from_translation(Vec3::new(10.0, 0.0, 0.0));
//! let s = Mat4::from_scale(Vec3::new(2.0, 2.0, 2.0));
//! let p = Vec3::new(1.0, 1.0, 1.0);
//! assert_eq!((t * s).transform_point(p), Vec3::new(12.0, 2.0, 2.0)); // scale, then move
//! assert_eq!((s * t).transform_point(p), Vec3::new(22.0, 2.0, 2.0)); // move, then scale
//! assert_eq!((t * s).transform_vector(p), Vec3::new(2.0, 2.0, 2.0)); // directions ignore t
//! // The homogeneous divide brings (x, y, z, w) back to a point.
//! assert_eq!(Vec4::new(2.0, 4.0, 6.0, 2.0).to_point(), Ok(Vec3::new(1.0, 2.0, 3.0)));
//! ```
//!
//! ## 2. Shears
//!
//! The lecture's shear matrix has six factors; `h_xy` sits in row x, column y and adds `h_xy y`
//! to x: it "shears y into x".
//!
//! ```
//! use versor::{Mat3, Shear, Vec3};
//! let h = Mat3::from_shear(Shear { xy: 1.0, zx: 0.5, ..Shear::IDENTITY });
//! assert_eq!(h * Vec3::new(0.0, 2.0, 0.0), Vec3::new(2.0, 2.0, 0.0)); // y into x
//! assert_eq!(h * Vec3::new(2.0, 0.0, 0.0), Vec3::new(2.0, 0.0, 1.0)); // x into z
//! ```
//!
//! Any invertible affine matrix splits into translation, rotation, scale and an
//! upper-triangular shear ([`Affine3::decompose`](crate::Affine3::decompose)), and composes
//! back exactly.
//!
//! ## 3. Rotations: orthonormal, det +1, and they do not commute
//!
//! ```
//! use versor::{Mat3, Vec3};
//! use core::f64::consts::FRAC_PI_2;
//! let (rx, rz) = (Mat3::rotation_x(FRAC_PI_2), Mat3::rotation_z(FRAC_PI_2));
//! // Right-hand rule: R_z(90) takes x to y.
//! assert!((rz * Vec3::X).max_abs_diff(Vec3::Y) < 1e-15);
//! // Orthonormal with determinant +1, so lengths are kept.
//! assert!(rx.orthonormality_error() < 1e-15 && (rx.determinant() - 1.0).abs() < 1e-15);
//! // Order matters.
//! assert!((rx * rz).max_abs_diff(&(rz * rx)) > 0.5);
//! ```
//!
//! ## 4. Euler angles and gimbal lock
//!
//! `R = R_z R_y R_x` is one of 24 conventions: intrinsic ZYX (yaw, pitch, roll), also written
//! extrinsic xyz with the angles reversed. At pitch = 90 degrees, yaw and roll turn about the
//! same axis: only their difference matters, a degree of freedom is lost.
//!
//! ```
//! use versor::{EulerAngles, EulerConvention, Quat};
//! let zyx = EulerConvention::INTRINSIC_ZYX;
//! let half_pi = core::f64::consts::FRAC_PI_2;
//! let a = EulerAngles::new(zyx, [0.7, half_pi, 0.2]).to_quat();
//! let b = EulerAngles::new(zyx, [0.9, half_pi, 0.4]).to_quat(); // both +0.2: same rotation
//! assert!(a.eq_rotation(b, 1e-15));
//! // Extraction reports the lock and puts the whole turn into the first angle.
//! let e = a.to_euler(zyx);
//! assert!(e.is_gimbal_locked());
//! assert_eq!(e.angles[2], 0.0);
//! assert!((e.angles[0] - 0.5).abs() < 1e-15);
//! ```
//!
//! ## 5. Exponential maps: a vector whose length is the angle
//!
//! The rotation vector `r = theta * axis`; Rodrigues' formula builds its matrix
//! `r̂ r̂^T + sin(theta) [r̂]x - cos(theta) [r̂]x^2`. Rotations fill the ball `|r| <= pi`.
//!
//! ```
//! use versor::{RotationVector, Vec3};
//! let r = RotationVector::new(Vec3::new(0.0, 0.0, 1.0)); // 1 radian about z
//! let m = r.to_matrix_rodrigues();
//! assert!(m.max_abs_diff(r.to_rotation_matrix().as_mat3()) < 1e-15);
//! // Outside the pi-ball, vectors repeat rotations: canonical() moves them back in.
//! let far = RotationVector::new(Vec3::new(0.0, 0.0, 1.0 + core::f64::consts::TAU));
//! assert!(far.canonical().r.max_abs_diff(r.r) < 1e-15);
//! ```
//!
//! ### The same matrix from five axis rotations
//!
//! Before Rodrigues' formula, the lecture builds the matrix of `r = theta u` from rotations
//! about the coordinate axes: rotate about x by `alpha` to bring `u` into the x-y plane,
//! rotate about z by `beta` to lay it on the x axis, rotate by `theta` about x, undo the
//! second rotation, undo the first:
//! `R = R_x(-alpha) R_z(-beta) R_x(theta) R_z(beta) R_x(alpha)`.
//! [`RotationVector::to_rotation_matrix_by_axis_rotations`](crate::RotationVector::to_rotation_matrix_by_axis_rotations)
//! returns the five factors and their product. The construction is singular where `u` is
//! already on the x axis (step 1 has no angle: `alpha = 0` is taken) and at `r = 0` (no axis:
//! every factor is the identity); the product equals Rodrigues' matrix within 4e-15.
//!
//! ```
//! use versor::{RotationVector, Vec3};
//! let r = RotationVector::new(Vec3::new(1.0f64, 2.0, 2.0) * (0.5 / 3.0)); // 0.5 rad about (1,2,2)/3
//! let steps = r.to_rotation_matrix_by_axis_rotations();
//! let u = Vec3::new(1.0, 2.0, 2.0) * (1.0 / 3.0);
//! let in_xy = steps.factors[0] * u; // step 1: z = 0
//! assert!(in_xy.z.abs() < 1e-16);
//! let on_x = steps.factors[1] * in_xy; // step 2: along x
//! assert!(on_x.max_abs_diff(Vec3::X) < 1e-15);
//! assert!(steps.product.as_mat3().max_abs_diff(&r.to_matrix_rodrigues()) < 4e-15);
//! ```
//!
//! ## 6. Quaternions
//!
//! A rotation by `theta` about `r̂` is `(r̂ sin(theta/2), cos(theta/2))`; it rotates `x` by
//! `x' = r x r*`; `r1 r2` is "first `r2`, then `r1`"; `q` and `-q` are the same rotation.
//!
//! ```
//! use versor::{Quat, Vec3};
//! use core::f64::consts::FRAC_PI_2;
//! let r1 = Quat::from_rotation_x(FRAC_PI_2);
//! let r2 = Quat::from_rotation_z(FRAC_PI_2);
//! let x = Vec3::X;
//! assert!(((r1 * r2) * x).max_abs_diff(r1 * (r2 * x)) < 1e-15);
//! assert!((r1.rotate_sandwich(x)).max_abs_diff(r1 * x) < 1e-15); // r x r*
//! assert!((-r1).eq_rotation(r1, 0.0)); // the double cover
//! ```
//!
//! ## 7. Interpolation
//!
//! Slerp moves at constant angular speed along the shortest arc; curves through several
//! keyframes trade smoothness against locality.
//!
//! ```
//! use versor::{KeyframeTrack, Quat, RotationSpline};
//! let a = Quat::IDENTITY;
//! let b = Quat::from_rotation_z(1.0);
//! assert!(a.slerp(b, 0.25).eq_rotation(Quat::from_rotation_z(0.25), 1e-15));
//! let track = KeyframeTrack::new(
//!     vec![0.0, 1.0, 2.0],
//!     vec![a, b, Quat::from_rotation_x(1.0)],
//! )
//! .unwrap();
//! let spline = RotationSpline::new(track).unwrap(); // C2: smooth angular acceleration
//! assert!(spline.eval(1.0).unwrap().eq_rotation(b, 1e-15));
//! ```
