//! # versor
//!
//! 3D transformations and orientation, for graphics, animation and robotics programmers,
//! scientists, and people learning the subject: homogeneous transforms with shears, every
//! rotation representation (quaternion in either component order, rotation matrix, 24 Euler
//! conventions, Davenport angles about any perpendicular axes, rotation vector, axis-angle,
//! modified Rodrigues parameters, the Gibbs vector, the 6D representation, swing-twist,
//! symmetry groups), conversions accurate to machine precision everywhere, also at gimbal lock
//! and at a half turn, interpolation with angular velocity, SO(3) and SE(3) tools, axis
//! conventions, and estimation from data, in `f32` and `f64`.
//!
//! versor follows a lecture on 3D transforms (`shared/seed/000_2b33c407ec2c540f.txt` in the
//! repository; "the lecture" in these docs): homogeneous 4x4 transforms, rotations, Euler
//! angles `R = R_z R_y R_x` and gimbal lock, exponential maps and Rodrigues' formula,
//! quaternions and interpolation.
//!
//! ```
//! use versor::{EulerConvention, Quat, RotationVector, Vec3};
//!
//! // Yaw 90 degrees, then nothing else: the lecture's R = R_z R_y R_x.
//! let q = Quat::from_euler(EulerConvention::INTRINSIC_ZYX, [90f64.to_radians(), 0.0, 0.0]);
//! assert!((q * Vec3::X).max_abs_diff(Vec3::Y) < 1e-15); // x turns into y
//!
//! // The same rotation as a rotation vector (axis times angle) and back.
//! let r = RotationVector::from_quat(q);
//! assert!((r.angle() - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
//! assert!(r.to_quat().angle_to(q) < 1e-15);
//! ```
//!
//! ## Where to start
//!
//! - [`guide`]: the lecture's topics in order, each with running code.
//! - [`coming_from`]: the names you know from glam, nalgebra and scipy, and versor's.
//! - [`axis_conventions`]: ROS, OpenCV, OpenGL, Unity, Unreal, glTF, ENU and NED axes, with
//!   a picture of each, and exact conversions between them.
//! - [`hostile_input`]: what every fallible entry point returns for NaN, infinities, zero,
//!   huge and subnormal numbers, reflections, gimbal lock, bad keyframe times and the like (a
//!   table the tests assert row by row).
//! - The types: [`Quat`], [`RotationMatrix`], [`EulerAngles`] with [`EulerConvention`],
//!   [`DavenportAngles`], [`RotationVector`], [`AxisAngle`], [`Mrp`], [`GibbsVector`] and
//!   [`SymmetryGroup`] for rotations; [`Vec3`], [`Mat3`], [`Mat4`], [`Affine3`],
//!   [`RigidTransform`], [`DualQuat`] for transforms; [`Quat::slerp`] ([`SlerpArc`]), [`Squad`],
//!   [`BezierSpline`], [`CumulativeBSpline`], [`RotationSpline`] and [`KeyframeTrack`] for
//!   interpolation; [`Twist`] and the `exp` / `log` methods for SO(3) and SE(3);
//!   [`KarcherMean`] and [`Alignment`] for estimation; [`AxisConvention`] and
//!   [`FrameGraph`] for axis conventions and frame trees.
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
//! - **Axis conventions** are not assumed: the numbers mean whatever axes you use. To move
//!   rotations and poses between conventions (ROS `FLU`, OpenCV `RDF`, OpenGL `RUB`, Unity
//!   `RUF`, `ENU`, `NED`, ...) use [`AxisConvention`] and [`ConventionChange`], exact signed
//!   permutations; see [`axis_conventions`].
//!
//! ## Layers
//!
//! Every type is generic over `T: `[`Real`], a small sealed trait implemented for `f32` and
//! `f64` only: each algorithm is written, documented and tested once, and the two precisions
//! cannot drift apart. The source is layered, each folder of `src/` one layer that uses only
//! the ones below it: `kernels` (array code, the only place that knows about SSE2),
//! `scalar`, `linear`, `rotation`, `transform`, `lie`, `interpolation`, `estimation`,
//! `frames`, and on top `batch`, `interop` and `docs`. `ARCHITECTURE.md` in the repository
//! describes them and where a new representation or method goes; a test enforces the
//! direction.
//!
//! ## Speed
//!
//! At or ahead of glam and nalgebra on the common operations, with the same results on every
//! platform: `BENCHMARKS.md` in the repository has the numbers, and `ARCHITECTURE.md` how the
//! platform kernels are arranged (and the two documented `unsafe` layout casts of [`Mat4`]).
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
//! - `std` (default): float functions from the standard library, and run-time CPU detection
//!   for the batch loops.
//! - `alloc` (default, implied by `std`): types that own heap memory ([`KeyframeTrack`],
//!   [`FrameGraph`]).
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
//!   (`Quat::par_rotate_slice`, ...), which spread long slices over rayon's thread pool.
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

mod batch;
mod docs;
mod error;
mod estimation;
mod frames;
#[cfg(feature = "fuzzing")]
#[doc(hidden)]
pub mod fuzzing;
mod interop;
mod interpolation;
mod kernels;
mod lie;
mod linear;
mod rotation;
mod scalar;
#[cfg(test)]
mod testing;
mod transform;

pub use docs::{axis_conventions, coming_from, guide, hostile_input};

#[cfg(feature = "rayon")]
pub use batch::PAR_CHUNK;
pub use error::Error;
pub use estimation::{Alignment, KarcherMean, KarcherOptions, RigidAlignment};
#[cfg(feature = "alloc")]
pub use frames::FrameGraph;
pub use frames::{
    AxisAlphabet, AxisChange, AxisConvention, ConventionChange, Handedness, PoseConvention,
};
#[cfg(feature = "alloc")]
pub use interpolation::{
    BezierSpline, CumulativeBSpline, Extrapolation, KeyframeTrack, RotationSpline, Squad,
};
pub use interpolation::{Motion, SlerpArc};
pub use lie::Twist;
pub use linear::{Mat3, Mat4, Shear, Vec3, Vec4};
pub use rotation::{
    Axis, AxisAngle, AxisRotationSteps, DavenportAngles, DavenportAxes, EulerAngles,
    EulerConvention, Frame, GibbsVector, Mrp, Quat, Reduction, RotationMatrix, RotationVector,
    SymmetryGroup,
};
pub use scalar::Real;
pub use transform::{Affine3, Decomposition, DualQuat, RigidTransform};

/// The README's code blocks, compiled and run as doctests so the README cannot drift.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
