//! Layer 3, rotations: every representation of a rotation and the conversions between them
//! (quaternion, rotation matrix, Euler angles, rotation vector, axis-angle, swing-twist,
//! Davenport angles, modified Rodrigues parameters, the Gibbs vector, the 6D representation, the finite rotation groups, and uniform
//! random rotations). Built on the linear layer.

pub(crate) mod axis_angle;
pub(crate) mod axis_steps;
pub(crate) mod davenport;
pub(crate) mod euler;
pub(crate) mod gibbs;
pub(crate) mod group;
pub(crate) mod matrix;
pub(crate) mod mrp;
pub(crate) mod quat;
#[cfg(feature = "rand")]
pub(crate) mod random;
pub(crate) mod rotvec;
pub(crate) mod six_d;
pub(crate) mod swing_twist;

pub use axis_angle::AxisAngle;
pub use axis_steps::AxisRotationSteps;
pub use davenport::{DavenportAngles, DavenportAxes};
pub use euler::{Axis, EulerAngles, EulerConvention, Frame};
pub use gibbs::GibbsVector;
pub use group::{Reduction, SymmetryGroup};
pub use matrix::RotationMatrix;
pub use mrp::Mrp;
pub use quat::Quat;
pub use rotvec::RotationVector;
