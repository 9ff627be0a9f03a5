//! Layer 6, interpolation: slerp, squad, Bezier, cumulative B-splines and the C2 rotation
//! spline, with keyframe tracks and angular velocity ([`Motion`](crate::Motion)). Built on the
//! Lie layer.

#[cfg(feature = "alloc")]
pub(crate) mod bezier;
#[cfg(feature = "alloc")]
pub(crate) mod bspline;
pub(crate) mod motion;
#[cfg(feature = "alloc")]
pub(crate) mod numdiff;
pub(crate) mod slerp;
#[cfg(feature = "alloc")]
pub(crate) mod spline;
#[cfg(feature = "alloc")]
pub(crate) mod squad;
#[cfg(feature = "alloc")]
pub(crate) mod track;

#[cfg(feature = "alloc")]
pub use bezier::BezierSpline;
#[cfg(feature = "alloc")]
pub use bspline::CumulativeBSpline;
pub use motion::Motion;
pub use slerp::SlerpArc;
#[cfg(feature = "alloc")]
pub use spline::{Extrapolation, RotationSpline};
#[cfg(feature = "alloc")]
pub use squad::Squad;
#[cfg(feature = "alloc")]
pub use track::KeyframeTrack;
