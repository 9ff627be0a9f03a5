//! # versor
//!
//! 3D transformations and orientation, for graphics, animation and robotics programmers and
//! for people learning the subject: homogeneous transforms with shears, every rotation
//! representation (quaternion, rotation matrix, 24 Euler conventions, rotation vector,
//! axis-angle), conversions accurate to machine precision everywhere, also at gimbal lock and at
//! half turns.
//!
//! ## Conventions
//!
//! Written once here and in the README, and tested (`tests/conventions.rs`):
//!
//! - **Column vectors**: a matrix acts as `v' = M v`; `A * B` means "first `B`, then `A`".
//! - **Storage**: matrices are stored column-major (`cols[j]` is column `j`) like glam,
//!   nalgebra and GPU APIs; constructors that read like printed matrices take rows
//!   ([`Mat3::from_rows_array`]); `m[(i, j)]` is row `i`, column `j`.
//! - **Right-handed frames**: `X x Y = Z`; a positive angle turns by the right-hand rule
//!   (`R_z(90°)` maps x to y, `R_x` maps y to z, `R_y` maps z to x).
//! - **Active rotations**: a rotation moves vectors; the frame stays put. A rotation used to
//!   change coordinates from a body frame to the world frame is then `world_from_body`:
//!   `v_world = world_from_body * v_body`.
//! - **Quaternions** are `(x, y, z, w)`, vector part first, as the lecture's `q = (z, s)`, and
//!   multiply with **Hamilton's** rule (`ij = k`); `r = r1 r2` means "first `r2`, then `r1`",
//!   as for matrices. The lecture prints the product's cross term as `z_p x z_q`, which is
//!   Hamilton's product in the other order; see [`Quat`] for why we use Hamilton's.
//! - **Euler angles**: scipy's names: upper case intrinsic (`"ZYX"`: `R = R_z(a) R_y(b)
//!   R_x(c)`), lower case extrinsic (`"xyz"`: `R = R_z(c) R_y(b) R_x(a)`). The lecture's
//!   `R = R_z R_y R_x` is [`EulerConvention::INTRINSIC_ZYX`].
//! - **Angles** are radians.
//!
//! ## The scalar layer
//!
//! Every type is generic over `T: `[`Real`], a small sealed trait implemented for `f32` and
//! `f64` only. One generic implementation means each algorithm is written, documented and
//! tested once, and the two precisions cannot drift apart; monomorphisation makes it as fast
//! as concrete code.
//!
//! ## Errors
//!
//! Checked constructors return `Result<_, `[`Error`]`>` naming what was wrong (non-finite,
//! zero norm, not orthonormal, reflection, singular, ...). Nothing panics on user input. The
//! few infallible functions that can meet a degenerate input (`normalize` of a zero vector)
//! document the NaN they return, and each has a `try_` form.
//!
//! ## Features
//!
//! - `std` (default): float functions from the standard library.
//! - `alloc` (default, implied by `std`): types that own heap memory ([`KeyframeTrack`]).
//! - `glam`, `nalgebra`, `mint`: lossless `From` conversions (both ways) with those crates'
//!   vectors, matrices, quaternions and transforms.
//! - `serde`: human-readable serialization, validated on deserialize (a zero quaternion, a
//!   reflection matrix or a bad Euler sequence are refused).
//! - `bytemuck`: `Pod` / `Zeroable` for the plain `#[repr(C)]` types (`Vec3`, `Vec4`, `Quat`,
//!   `Mat3`, `Mat4`, `Affine3`, `Shear`).
//! - `approx`: `AbsDiffEq`, `RelativeEq`, `UlpsEq` (quaternions compare up to sign).
//! - `libm`: float functions from the `libm` crate, for `#![no_std]` targets
//!   (`--no-default-features --features libm`).
//! - `rand` (optional): uniformly distributed random rotations from any `rand::Rng`
//!   (`Quat::random`, `Quat::random_within`, `RotationMatrix::random`).
//! - `rayon` (optional, implies `std`): the `par_` batch functions
//!   ([`Quat::par_rotate_slice`], ...), which spread long slices over rayon's thread pool.
//!
//! ## Where to start
//!
//! - [`guide`]: the lecture's topics in order, each with running code.
//! - [`coming_from`]: the names you know from glam, nalgebra and scipy, and versor's.
//!
//! ## A tour
//!
//! ```
//! use versor::{Affine3, EulerConvention, Mat4, Quat, RotationVector, Shear, Vec3};
//! use core::f64::consts::FRAC_PI_2;
//!
//! // Homogeneous transforms: points move with translation, directions do not.
//! let m = Mat4::from_translation(Vec3::new(1.0, 0.0, 0.0)) * Mat4::rotation_z(FRAC_PI_2);
//! assert!(m.transform_point(Vec3::X).max_abs_diff(Vec3::new(1.0, 1.0, 0.0)) < 1e-15);
//! assert!(m.transform_vector(Vec3::X).max_abs_diff(Vec3::Y) < 1e-15);
//!
//! // The lecture's shear: h_xy shears y into x.
//! let h = Affine3::from_shear(Shear { xy: 2.0, ..Shear::IDENTITY });
//! assert_eq!(h.transform_point(Vec3::new(0.0, 1.0, 0.0)), Vec3::new(2.0, 1.0, 0.0));
//!
//! // One rotation, several representations.
//! let q = Quat::from_euler(EulerConvention::INTRINSIC_ZYX, [0.3, 0.2, 0.1]);
//! let r = q.to_rotation_matrix();
//! let v = RotationVector::from_quat(q);
//! assert!(v.to_rotation_matrix().max_abs_diff(&r) < 1e-15);
//! let e = r.to_euler(EulerConvention::INTRINSIC_ZYX);
//! assert!((e.angles[0] - 0.3f64).abs() < 1e-15);
//! ```
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]

#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "alloc")]
extern crate alloc;

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("versor needs either the `std` feature (default) or the `libm` feature");

pub mod coming_from;
pub mod guide;

mod affine;
mod align;
mod axis_angle;
mod batch;
#[cfg(feature = "alloc")]
mod bezier;
#[cfg(feature = "alloc")]
mod bspline;
mod dual_quat;
mod eigen;
mod error;
mod euler;
mod integrate;
mod mat3;
mod mat4;
mod mean;
mod motion;
#[cfg(feature = "alloc")]
mod numdiff;
mod quat;
#[cfg(feature = "rand")]
mod random;
mod real;
mod rigid;
mod rotation;
mod rotvec;
mod se3;
mod shear;
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
mod simd;
mod slerp;
mod so3;
#[cfg(feature = "alloc")]
mod spline;
#[cfg(feature = "alloc")]
mod squad;
mod swing_twist;
#[cfg(feature = "alloc")]
mod track;
mod trig;
mod vec3;
mod vec4;
#[cfg(feature = "approx")]
mod with_approx;
#[cfg(feature = "bytemuck")]
mod with_bytemuck;
#[cfg(feature = "glam")]
mod with_glam;
#[cfg(feature = "mint")]
mod with_mint;
#[cfg(feature = "nalgebra")]
mod with_nalgebra;
#[cfg(feature = "serde")]
mod with_serde;

pub use affine::{Affine3, Decomposition};
pub use align::{Alignment, RigidAlignment};
pub use axis_angle::AxisAngle;
#[cfg(feature = "rayon")]
pub use batch::PAR_CHUNK;
#[cfg(feature = "alloc")]
pub use bezier::BezierSpline;
#[cfg(feature = "alloc")]
pub use bspline::CumulativeBSpline;
pub use dual_quat::DualQuat;
pub use error::Error;
pub use euler::{Axis, EulerAngles, EulerConvention, Frame};
pub use mat3::Mat3;
pub use mat4::Mat4;
pub use mean::{KarcherMean, KarcherOptions};
pub use motion::Motion;
pub use quat::Quat;
pub use real::Real;
pub use rigid::RigidTransform;
pub use rotation::RotationMatrix;
pub use rotvec::RotationVector;
pub use se3::Twist;
pub use shear::Shear;
#[cfg(feature = "alloc")]
pub use spline::RotationSpline;
#[cfg(feature = "alloc")]
pub use squad::Squad;
#[cfg(feature = "alloc")]
pub use track::KeyframeTrack;
pub use vec3::Vec3;
pub use vec4::Vec4;

/// The README's code blocks, compiled and run as doctests so the README cannot drift.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;
