//! Layer 5, Lie groups: SO(3) and SE(3) exponential and logarithm maps, their Jacobians and
//! adjoints, and the integration of angular velocity. Built on the rotation and transform
//! layers.

pub(crate) mod integrate;
pub(crate) mod se3;
pub(crate) mod so3;

pub use se3::Twist;
