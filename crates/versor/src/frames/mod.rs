//! Layer 8, frames: axis conventions and handedness ([`AxisConvention`]: `FLU`, `RDF`, `RUF`,
//! `ENU`, `NED`, ...), exact changes of convention for vectors, rotations, quaternions, rigid
//! transforms and 4x4 matrices ([`AxisChange`], [`ConventionChange`]), look-at attitudes and
//! view matrices in any convention, and named frames in a tree ([`FrameGraph`], with `alloc`).
//! Built on the rotation and transform layers; below `batch` and `interop`.

pub(crate) mod axes;
#[cfg(feature = "alloc")]
pub(crate) mod graph;
pub(crate) mod look;
pub(crate) mod pose;

pub use axes::{AxisAlphabet, AxisChange, AxisConvention, Handedness};
#[cfg(feature = "alloc")]
pub use graph::FrameGraph;
pub use pose::{ConventionChange, PoseConvention};
