//! Layer 3, rotations: every representation of a rotation and the conversions between them
//! (quaternion, rotation matrix, Euler angles, rotation vector, axis-angle, swing-twist, and
//! uniform random rotations). Built on the linear layer.

pub(crate) mod axis_angle;
pub(crate) mod euler;
pub(crate) mod matrix;
pub(crate) mod mrp;
pub(crate) mod quat;
#[cfg(feature = "rand")]
pub(crate) mod random;
pub(crate) mod rotvec;
pub(crate) mod swing_twist;

pub use axis_angle::AxisAngle;
pub use euler::{Axis, EulerAngles, EulerConvention, Frame};
pub use matrix::RotationMatrix;
pub use mrp::Mrp;
pub use quat::Quat;
pub use rotvec::RotationVector;
