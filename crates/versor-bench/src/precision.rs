//! [`Precision`]: the two floating-point types measured, `f32` and `f64`.

use core::fmt::Debug;

/// A floating-point type the libraries are measured in, with its reporting threshold.
///
/// Implemented for `f32` and `f64`. Values pass between precisions only through
/// [`round_from_f64`](Self::round_from_f64) and [`widen`](Self::widen) (exact).
pub trait Precision: versor::Real + nalgebra::RealField + Copy + Debug {
    /// `"f32"` or `"f64"`.
    const NAME: &'static str;
    /// Errors above this are printed in bold: the project target `4e-15` for `f64`, `2e-6` for
    /// `f32`.
    const TARGET: f64;
    /// `x` rounded to nearest.
    fn round_from_f64(x: f64) -> Self;
    /// The exact value as `f64`.
    fn widen(self) -> f64;
}

impl Precision for f64 {
    const NAME: &'static str = "f64";
    const TARGET: f64 = 4e-15;
    #[inline]
    fn round_from_f64(x: f64) -> Self {
        x
    }
    #[inline]
    fn widen(self) -> f64 {
        self
    }
}

impl Precision for f32 {
    const NAME: &'static str = "f32";
    const TARGET: f64 = 2e-6;
    #[inline]
    fn round_from_f64(x: f64) -> Self {
        x as f32
    }
    #[inline]
    fn widen(self) -> f64 {
        f64::from(self)
    }
}
