//! The top layer, interoperability: lossless conversions to and from glam, nalgebra and mint,
//! serde, bytemuck and approx, each behind its cargo feature. Every item here is a trait impl
//! on a type of the layers below.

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
