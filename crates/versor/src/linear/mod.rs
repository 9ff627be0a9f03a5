//! Layer 2, linear algebra: vectors, 3x3 and 4x4 matrices, shears and the symmetric
//! eigensolver. Built on the scalar layer only; knows nothing of rotations.

pub(crate) mod eigen;
pub(crate) mod mat3;
pub(crate) mod mat4;
pub(crate) mod shear;
pub(crate) mod vec3;
pub(crate) mod vec4;

pub use mat3::Mat3;
pub use mat4::Mat4;
pub use shear::Shear;
pub use vec3::Vec3;
pub use vec4::Vec4;
