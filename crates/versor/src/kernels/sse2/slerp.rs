//! The lane code of `Quat::slerp` (`interpolation/slerp.rs`): quaternions as `[x, y, z, w]`
//! arrays in `f64`, `(x, y)` and `(z, w)` in one SSE2 register each. Bit for bit the values
//! of `kernels/portable/slerp.rs`, which has the same functions as plain scalar code.

use safe_arch::{
    add_m128d, bitand_m128d, bitxor_m128d, cmp_lt_mask_m128d, convert_to_m128d_from_lower2_m128,
    copy_replace_low_f64_m128d, m128, m128d, max_m128d, min_m128d, move_high_low_m128, mul_m128d,
    set_reversed_m128d, set_splat_m128d, shuffle_abi_f64_all_m128d, sub_m128d, unpack_high_m128d,
    unpack_low_m128d,
};

/// `q` converted to `f64` (exact), as one vector: two `cvtps2pd` of its halves.
#[inline(always)]
pub(crate) fn widen(q: [f32; 4]) -> [f64; 4] {
    let v = m128::from_array(q);
    let [x, y] = convert_to_m128d_from_lower2_m128(v).to_array();
    let [z, w] = convert_to_m128d_from_lower2_m128(move_high_low_m128(v, v)).to_array();
    [x, y, z, w]
}

/// The squared chords `[|a - b|^2, |a + b|^2]`, each summed pairwise as
/// `(x^2 + y^2) + (z^2 + w^2)`; both squares end in one register.
#[inline(always)]
pub(crate) fn chord_squares(a: [f64; 4], b: [f64; 4]) -> [f64; 2] {
    let lo = |q: [f64; 4]| m128d::from_array([q[0], q[1]]);
    let hi = |q: [f64; 4]| m128d::from_array([q[2], q[3]]);
    let (dl, dh) = (sub_m128d(lo(a), lo(b)), sub_m128d(hi(a), hi(b)));
    let (sl, sh) = (add_m128d(lo(a), lo(b)), add_m128d(hi(a), hi(b)));
    let (dl, dh, sl, sh) = (
        mul_m128d(dl, dl),
        mul_m128d(dh, dh),
        mul_m128d(sl, sl),
        mul_m128d(sh, sh),
    );
    // [dx^2 + dy^2, sx^2 + sy^2] and [dz^2 + dw^2, sz^2 + sw^2].
    let l = add_m128d(unpack_low_m128d(dl, sl), unpack_high_m128d(dl, sl));
    let h = add_m128d(unpack_low_m128d(dh, sh), unpack_high_m128d(dh, sh));
    add_m128d(l, h).to_array()
}

/// `[if b < a { b } else { a }, if b < a { a } else { b }]`: the smaller and the larger of
/// `a`, `b`, a NaN kept in one of the two. One `minpd` and one `maxpd` of the pair against
/// itself swapped, so that the pair is not sorted through a flag in an integer register.
#[inline(always)]
pub(crate) fn sorted_pair(a: f64, b: f64) -> [f64; 2] {
    let v = set_reversed_m128d(a, b);
    let s = shuffle_abi_f64_all_m128d::<0b01>(v, v);
    // Lane 0: b < a ? b : a; lane 1: a > b ? a : b (minpd / maxpd return the second
    // operand when the comparison fails, NaN included).
    copy_replace_low_f64_m128d(max_m128d(s, v), min_m128d(s, v)).to_array()
}

/// `-b` if `m2 < d2`, else `b` (not for a NaN): slerp's choice of the end of the shorter
/// arc, by a lane mask on the sign bits.
#[inline(always)]
pub(crate) fn negate_if_less(b: [f64; 4], m2: f64, d2: f64) -> [f64; 4] {
    // [m2, d2] < [d2, m2], lane 0 spread.
    let lt = cmp_lt_mask_m128d(m128d::from_array([m2, d2]), m128d::from_array([d2, m2]));
    let mask = bitand_m128d(
        shuffle_abi_f64_all_m128d::<0b00>(lt, lt),
        set_splat_m128d(-0.0),
    );
    let [x, y] = bitxor_m128d(m128d::from_array([b[0], b[1]]), mask).to_array();
    let [z, w] = bitxor_m128d(m128d::from_array([b[2], b[3]]), mask).to_array();
    [x, y, z, w]
}

/// `(a inv_s) sa + (b inv_s) sb`, coefficient by coefficient: the slerp combination with
/// `1 / sin(phi)` applied to the quaternions first.
#[inline(always)]
pub(crate) fn combine(a: [f64; 4], b: [f64; 4], sa: f64, sb: f64, inv_s: f64) -> [f64; 4] {
    let (s, wa, wb) = (
        set_splat_m128d(inv_s),
        set_splat_m128d(sa),
        set_splat_m128d(sb),
    );
    let half = |x: [f64; 2], y: [f64; 2]| {
        let (x, y) = (m128d::from_array(x), m128d::from_array(y));
        add_m128d(
            mul_m128d(mul_m128d(x, s), wa),
            mul_m128d(mul_m128d(y, s), wb),
        )
        .to_array()
    };
    let [x, y] = half([a[0], a[1]], [b[0], b[1]]);
    let [z, w] = half([a[2], a[3]], [b[2], b[3]]);
    [x, y, z, w]
}

#[cfg(test)]
mod tests {
    use crate::kernels::portable::slerp as portable;
    use crate::testing::rng::uniform;

    fn bits(q: [f64; 4]) -> [u64; 4] {
        q.map(f64::to_bits)
    }

    /// Every function against the portable one, bit for bit: random quaternions over many
    /// scales, signed zeros, infinities and NaN.
    #[test]
    fn same_bits_as_the_portable_kernels() {
        let mut next = uniform(41);
        let specials = [0.0, -0.0, 1.0, -1.0, 1e-300, f64::INFINITY, f64::NAN];
        for k in 0..20_000 {
            let scale = 1e3f64.powf(3.0 * next());
            let mut q = || [next(), next(), next(), next()].map(|c| c * scale);
            let (mut a, mut b) = (q(), q());
            if k % 10 == 0 {
                a[k / 10 % 4] = specials[k / 40 % specials.len()];
                b[(k / 10 + 1) % 4] = specials[(k / 40 + 3) % specials.len()];
            }
            let a32 = a.map(|c| c as f32);
            assert_eq!(bits(super::widen(a32)), bits(portable::widen(a32)));
            let [d2, m2] = super::chord_squares(a, b);
            assert_eq!(
                [d2, m2].map(f64::to_bits),
                portable::chord_squares(a, b).map(f64::to_bits)
            );
            for (x, y) in [(d2, m2), (m2, d2), (a[0], b[1]), (d2, d2)] {
                assert_eq!(
                    super::sorted_pair(x, y).map(f64::to_bits),
                    portable::sorted_pair(x, y).map(f64::to_bits),
                    "{x} {y}"
                );
                assert_eq!(
                    bits(super::negate_if_less(b, x, y)),
                    bits(portable::negate_if_less(b, x, y))
                );
            }
            let (sa, sb, s) = (next(), next(), 1.0 / (next() + 2.0));
            assert_eq!(
                bits(super::combine(a, b, sa, sb, s)),
                bits(portable::combine(a, b, sa, sb, s))
            );
        }
        // The sorting of signed zeros and NaN, as the comparisons.
        let vals = [0.0, -0.0, 1.0, 2.0, -1.0, 1e-300, f64::INFINITY, f64::NAN];
        for a in vals {
            for b in vals {
                let want = [if b < a { b } else { a }, if b < a { a } else { b }];
                assert_eq!(
                    super::sorted_pair(a, b).map(f64::to_bits),
                    want.map(f64::to_bits),
                    "{a} {b}"
                );
            }
        }
    }
}
