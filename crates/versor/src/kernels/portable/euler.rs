//! The outer-angle kernel of `Quat::to_euler` (`rotation/euler.rs`) as scalar code: the
//! reference that `kernels/sse2/euler.rs` reproduces bit for bit.

use core::f64::consts::{PI, TAU};

/// `x` wrapped into `[-pi, pi]` for `|x| <= 2 pi`: `x - 2 pi` above `pi`, `x + 2 pi` below
/// `-pi` (as the subtraction of `-2 pi`), else `x - (+0)`, which is `x` (NaN stays NaN).
#[inline(always)]
fn wrap(x: f64) -> f64 {
    let up = ((x > PI) as u64).wrapping_neg();
    let down = ((x < -PI) as u64).wrapping_neg();
    x - f64::from_bits((TAU.to_bits() & up) | ((-TAU).to_bits() & down))
}

/// `[wrap(hs + hd), wrap(s (hs - hd))]`, with `s` the sign bit of `sign` (`+0.0` or `-0.0`)
/// and `wrap(x) = x -+ 2 pi` where `x > pi` or `x < -pi` (for `|x| <= 2 pi`; NaN stays NaN):
/// the first and third Euler angles from their half sum and half difference.
#[inline(always)]
pub(crate) fn outer_angles(hs: f64, hd: f64, sign: f64) -> [f64; 2] {
    let third = hs + -hd;
    let third = f64::from_bits(third.to_bits() ^ sign.to_bits());
    [wrap(hs + hd), wrap(third)]
}
