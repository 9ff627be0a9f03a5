//! [`Shear`]: the six shear factors of the lecture's shear matrix.

use crate::Real;

/// The six factors of a 3D shear, named as in the lecture's matrix
///
/// ```text
///     [ 1     h_xy  h_xz ]
/// H = [ h_yx  1     h_yz ]        x' = x + h_xy y + h_xz z
///     [ h_zx  h_zy  1    ]        y' = h_yx x + y + h_yz z
///                                 z' = h_zx x + h_zy y + z
/// ```
///
/// `h_ab` sits in row `a`, column `b`: it adds a multiple of coordinate `b` to coordinate `a`,
/// "shears `b` into `a`". So `xy` shears y into x. Build the matrix with
/// [`Mat3::from_shear`](crate::Mat3::from_shear) or
/// [`Mat4::from_shear`](crate::Mat4::from_shear).
///
/// ```
/// use versor::{Mat3, Shear, Vec3};
/// let h = Shear { xy: 0.5, ..Shear::IDENTITY };
/// // y is sheared into x: x' = x + 0.5 y.
/// assert_eq!(Mat3::from_shear(h) * Vec3::new(1.0, 2.0, 3.0), Vec3::new(2.0, 2.0, 3.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct Shear<T> {
    /// `h_xy`: row x, column y (x' += h_xy y).
    pub xy: T,
    /// `h_xz`: row x, column z (x' += h_xz z).
    pub xz: T,
    /// `h_yx`: row y, column x (y' += h_yx x).
    pub yx: T,
    /// `h_yz`: row y, column z (y' += h_yz z).
    pub yz: T,
    /// `h_zx`: row z, column x (z' += h_zx x).
    pub zx: T,
    /// `h_zy`: row z, column y (z' += h_zy y).
    pub zy: T,
}

impl<T: Real> Shear<T> {
    /// No shear: all six factors zero.
    pub const IDENTITY: Self = Self {
        xy: T::ZERO,
        xz: T::ZERO,
        yx: T::ZERO,
        yz: T::ZERO,
        zx: T::ZERO,
        zy: T::ZERO,
    };

    /// An upper-triangular shear (`yx = zx = zy = 0`), the form
    /// [`Affine3::decompose`](crate::Affine3::decompose) produces.
    #[inline]
    pub const fn upper(xy: T, xz: T, yz: T) -> Self {
        Self {
            xy,
            xz,
            yx: T::ZERO,
            yz,
            zx: T::ZERO,
            zy: T::ZERO,
        }
    }

    /// Whether every factor is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        [self.xy, self.xz, self.yx, self.yz, self.zx, self.zy]
            .iter()
            .all(|v| v.is_finite())
    }
}
