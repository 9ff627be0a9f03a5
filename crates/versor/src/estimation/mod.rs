//! Layer 7, estimation: rotation averages (the Karcher and chordal means) and the alignment of
//! vector sets (Wahba's problem, Kabsch / Umeyama). Built on the layers below.

pub(crate) mod align;
pub(crate) mod mean;

pub use align::{Alignment, RigidAlignment};
pub use mean::{KarcherMean, KarcherOptions};
