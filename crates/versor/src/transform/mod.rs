//! Layer 4, transforms: rotations combined with translation, scale and shear (affine
//! transforms and their decomposition, rigid transforms, unit dual quaternions). Built on the
//! rotation layer.

pub(crate) mod affine;
pub(crate) mod dual_quat;
pub(crate) mod rigid;

pub use affine::{Affine3, Decomposition};
pub use dual_quat::DualQuat;
pub use rigid::RigidTransform;
