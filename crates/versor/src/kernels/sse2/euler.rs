//! The lane code of `Quat::to_euler` (`rotation/euler.rs`): the two outer angles in the two
//! lanes of one SSE2 register. Bit for bit the values of `kernels/portable/euler.rs`.

use core::f64::consts::{PI, TAU};
use safe_arch::{
    add_m128d, bitand_m128d, bitor_m128d, bitxor_m128d, cmp_gt_mask_m128d, cmp_lt_mask_m128d,
    set_m128d, set_splat_m128d, sub_m128d,
};

/// `[wrap(hs + hd), wrap(s (hs - hd))]`, with `s` the sign bit of `sign` (`+0.0` or `-0.0`)
/// and `wrap(x) = x -+ 2 pi` where `x > pi` or `x < -pi` (for `|x| <= 2 pi`; NaN stays NaN):
/// the first and third Euler angles from their half sum and half difference.
#[inline(always)]
pub(crate) fn outer_angles(hs: f64, hd: f64, sign: f64) -> [f64; 2] {
    // Lane 0 (low): hs + hd; lane 1: hs - hd (as hs + (-hd)) with the sign bit of `sign`.
    let sum = add_m128d(set_splat_m128d(hs), set_m128d(-hd, hd));
    let v = bitxor_m128d(sum, set_m128d(sign, 0.0));
    let up = cmp_gt_mask_m128d(v, set_splat_m128d(PI));
    let down = cmp_lt_mask_m128d(v, set_splat_m128d(-PI));
    let shift = bitor_m128d(
        bitand_m128d(up, set_splat_m128d(TAU)),
        bitand_m128d(down, set_splat_m128d(-TAU)),
    );
    sub_m128d(v, shift).to_array()
}
