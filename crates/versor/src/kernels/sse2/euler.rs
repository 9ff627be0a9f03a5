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

#[cfg(test)]
mod tests {
    use crate::kernels::portable::euler as portable;
    use crate::testing::rng::uniform;

    /// The lanes against the portable scalar code, bit for bit (NaN as NaN), with both
    /// signs, the wrap boundaries `+-pi` and NaN.
    #[test]
    fn same_bits_as_the_portable_kernel() {
        let mut next = uniform(43);
        let edges = [PI, -PI, 0.0, -0.0, PI / 2.0, f64::NAN];
        for k in 0..20_000 {
            let (hs, hd) = if k % 8 == 0 {
                (edges[k / 8 % 6], edges[k / 48 % 6])
            } else {
                (PI * next(), PI * next())
            };
            for sign in [0.0, -0.0] {
                // The same bits, or NaN in both (the sign of a NaN is not specified: the
                // compiler may turn `hs + (-hd)` into `hs - hd`).
                let (s, p) = (
                    super::outer_angles(hs, hd, sign),
                    portable::outer_angles(hs, hd, sign),
                );
                for l in 0..2 {
                    assert!(
                        s[l].to_bits() == p[l].to_bits() || (s[l].is_nan() && p[l].is_nan()),
                        "{hs} {hd} {sign}: {s:?} {p:?}"
                    );
                }
            }
        }
        let [a, b] = super::outer_angles(3.0, 1.0, -0.0);
        assert_eq!([a, b], [4.0 - TAU, -2.0]);
    }

    use core::f64::consts::{PI, TAU};
}
