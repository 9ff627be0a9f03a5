//! [`F64x2`]: two `f64` lanes in one SSE2 register, the lane type of the trigonometric
//! kernels (`kernels::trig`), which evaluate two independent arguments with one instruction
//! per operation. Every operation is the IEEE operation lane by lane, so a lane holds the
//! bits the scalar code gives for its argument; `kernels/portable/f64x2.rs` is the same type
//! as an array.

use safe_arch::{
    add_m128d, bitand_m128d, bitandnot_m128d, bitor_m128d, bitxor_m128d, cmp_gt_mask_m128d,
    cmp_lt_mask_m128d, cmp_lt_mask_m128d_s, cmp_nle_mask_m128d, div_m128d, load_unaligned_m128d,
    m128d, max_m128d, min_m128d, move_mask_m128d, mul_m128d, set_reversed_m128d, set_splat_m128d,
    sub_m128d, unpack_high_m128d, unpack_low_m128d,
};

/// Two `f64` lanes, `[low, high]`.
#[derive(Clone, Copy)]
pub(crate) struct F64x2(m128d);

impl F64x2 {
    /// Whether [`min_or_second`](Self::min_or_second) is one instruction (`minpd`), so that
    /// it is cheaper than a select after a comparison already made.
    pub(crate) const MIN_IS_ONE_INSTRUCTION: bool = true;

    /// `[a, b]` (`a` in the low lane).
    #[inline(always)]
    pub(crate) fn new(a: f64, b: f64) -> Self {
        F64x2(set_reversed_m128d(a, b))
    }
    /// Both lanes `c`.
    #[inline(always)]
    pub(crate) fn splat(c: f64) -> Self {
        F64x2(set_splat_m128d(c))
    }
    /// The pair `p` as one 16-byte load.
    #[inline(always)]
    pub(crate) fn load(p: &[f64; 2]) -> Self {
        F64x2(load_unaligned_m128d(p))
    }
    /// The two lanes, low first.
    #[inline(always)]
    pub(crate) fn to_array(self) -> [f64; 2] {
        self.0.to_array()
    }
    /// `self + o`.
    #[inline(always)]
    pub(crate) fn add(self, o: Self) -> Self {
        F64x2(add_m128d(self.0, o.0))
    }
    /// `self - o`.
    #[inline(always)]
    pub(crate) fn sub(self, o: Self) -> Self {
        F64x2(sub_m128d(self.0, o.0))
    }
    /// `self * o`.
    #[inline(always)]
    pub(crate) fn mul(self, o: Self) -> Self {
        F64x2(mul_m128d(self.0, o.0))
    }
    /// `self / o`.
    #[inline(always)]
    pub(crate) fn div(self, o: Self) -> Self {
        F64x2(div_m128d(self.0, o.0))
    }
    /// `|self|` (the sign bits cleared).
    #[inline(always)]
    pub(crate) fn abs(self) -> Self {
        F64x2(bitandnot_m128d(set_splat_m128d(-0.0), self.0))
    }
    /// `self` with the sign bits of `sign`.
    #[inline(always)]
    pub(crate) fn copysign(self, sign: Self) -> Self {
        let s = set_splat_m128d(-0.0);
        F64x2(bitor_m128d(
            bitandnot_m128d(s, self.0),
            bitand_m128d(s, sign.0),
        ))
    }
    /// All ones where `self > c`, zero elsewhere (zero for NaN).
    #[inline(always)]
    pub(crate) fn gt_mask(self, c: f64) -> Self {
        F64x2(cmp_gt_mask_m128d(self.0, set_splat_m128d(c)))
    }
    /// All ones where `self < o`, zero elsewhere (zero for NaN).
    #[inline(always)]
    pub(crate) fn lt_mask(self, o: Self) -> Self {
        F64x2(cmp_lt_mask_m128d(self.0, o.0))
    }
    /// All ones where `self <= o` fails (`self > o` or either is NaN), zero elsewhere.
    #[inline(always)]
    pub(crate) fn nle_mask(self, o: Self) -> Self {
        F64x2(cmp_nle_mask_m128d(self.0, o.0))
    }
    /// `a` where `mask` is all ones, `b` where it is zero.
    #[inline(always)]
    pub(crate) fn select(mask: Self, a: Self, b: Self) -> Self {
        F64x2(bitor_m128d(
            bitand_m128d(mask.0, a.0),
            bitandnot_m128d(mask.0, b.0),
        ))
    }
    /// `if self < o { self } else { o }` (`minpd`: `o` for a NaN).
    #[inline(always)]
    pub(crate) fn min_or_second(self, o: Self) -> Self {
        F64x2(min_m128d(self.0, o.0))
    }
    /// `if self > o { self } else { o }` (`maxpd`: `o` for a NaN).
    #[inline(always)]
    pub(crate) fn max_or_second(self, o: Self) -> Self {
        F64x2(max_m128d(self.0, o.0))
    }
    /// Bitwise or.
    #[inline(always)]
    pub(crate) fn or(self, o: Self) -> Self {
        F64x2(bitor_m128d(self.0, o.0))
    }
    /// Bitwise and.
    #[inline(always)]
    pub(crate) fn and(self, o: Self) -> Self {
        F64x2(bitand_m128d(self.0, o.0))
    }
    /// Bitwise exclusive or.
    #[inline(always)]
    pub(crate) fn xor(self, o: Self) -> Self {
        F64x2(bitxor_m128d(self.0, o.0))
    }
    /// The sign bits: bit `l` set where lane `l`'s sign bit is set (`movmskpd`).
    #[inline(always)]
    pub(crate) fn sign_bits(self) -> u32 {
        move_mask_m128d(self.0) as u32
    }
    /// `[a[0], b[0]]`: the low lanes of `a` and `b`.
    #[inline(always)]
    pub(crate) fn low_lanes(a: Self, b: Self) -> Self {
        F64x2(unpack_low_m128d(a.0, b.0))
    }
    /// `[a[1], b[1]]`: the high lanes of `a` and `b`.
    #[inline(always)]
    pub(crate) fn high_lanes(a: Self, b: Self) -> Self {
        F64x2(unpack_high_m128d(a.0, b.0))
    }
    /// Per lane `i + 4 swap + 8 xneg`, the quadrant-table index of the two-lane `atan2`,
    /// from the masks `m` of its three interval thresholds (all ones or zero, so their sum
    /// is `-i` as 64-bit integers), the mask `swap` and the sign bit of `x`; computed in the
    /// integer lanes and each moved to a general register.
    #[inline(always)]
    pub(crate) fn atan2_table_index(m: [Self; 3], swap: Self, x: Self) -> [usize; 2] {
        use safe_arch::{
            add_i64_m128i, bitand_m128i, cast_to_m128i_from_m128d as int, get_i64_from_m128i_s,
            set_splat_i64_m128i, shl_imm_u64_m128i, shr_imm_u64_m128i, sub_i64_m128i,
            unpack_high_i64_m128i,
        };
        let four = bitand_m128i(int(swap.0), set_splat_i64_m128i(4));
        let eight = shl_imm_u64_m128i::<3>(shr_imm_u64_m128i::<63>(int(x.0)));
        let k = sub_i64_m128i(add_i64_m128i(four, eight), int(m[0].0));
        let k = sub_i64_m128i(sub_i64_m128i(k, int(m[1].0)), int(m[2].0));
        let lo = get_i64_from_m128i_s(k) as usize;
        let hi = get_i64_from_m128i_s(unpack_high_i64_m128i(k, k)) as usize;
        [lo & 15, hi & 15]
    }
}

/// The reduction interval of a first-octant `atan2` from the squares `n2 <= d2` and the
/// squared thresholds `t2`, coded as `m0 + 2 m1 + m2` with `m_k = n2 > t2[k] d2` (nested, so
/// the codes are `0, 1, 3, 4` for intervals `0` to `3`), taken `& 7`: the first two
/// comparisons in one register, the third beside them, each read as a sign mask.
#[inline(always)]
pub(crate) fn first_octant_interval_code(n2: f64, d2: f64, t2: [f64; 3]) -> usize {
    let (n, d) = (set_splat_m128d(n2), set_splat_m128d(d2));
    let low = cmp_lt_mask_m128d(mul_m128d(d, m128d::from_array([t2[0], t2[1]])), n);
    // The upper lane is d2 * 0 = +0 (sign bit clear: no bit in the mask).
    let high = cmp_lt_mask_m128d_s(mul_m128d(d, m128d::from_array([t2[2], 0.0])), n);
    (move_mask_m128d(low) + move_mask_m128d(high)) as usize & 7
}

#[cfg(test)]
mod tests {
    use super::F64x2;
    use crate::kernels::portable::f64x2 as portable;
    use crate::testing::rng::uniform;

    /// Every lane operation against the portable array, bit for bit, over ordinary values,
    /// signed zeros, infinities and NaN in either lane.
    #[test]
    fn same_bits_as_the_portable_lanes() {
        let mut next = uniform(47);
        let specials = [
            0.0,
            -0.0,
            1.0,
            -2.5,
            1e-310,
            f64::INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        for k in 0..20_000 {
            let mut v = || {
                if k % 4 == 0 {
                    specials[(next().to_bits() % 8) as usize]
                } else {
                    next() * 10.0
                }
            };
            let (a, b, c, d) = (v(), v(), v(), v());
            let (x, y) = (F64x2::new(a, b), F64x2::new(c, d));
            let (px, py) = (portable::F64x2::new(a, b), portable::F64x2::new(c, d));
            let same = |s: F64x2, p: portable::F64x2| {
                assert_eq!(
                    s.to_array().map(f64::to_bits),
                    p.to_array().map(f64::to_bits),
                    "{a} {b} {c} {d}"
                )
            };
            same(x.add(y), px.add(py));
            same(x.sub(y), px.sub(py));
            same(x.mul(y), px.mul(py));
            same(x.div(y), px.div(py));
            same(x.abs(), px.abs());
            same(x.copysign(y), px.copysign(py));
            same(x.gt_mask(c), px.gt_mask(c));
            same(x.lt_mask(y), px.lt_mask(py));
            same(x.nle_mask(y), px.nle_mask(py));
            same(x.min_or_second(y), px.min_or_second(py));
            same(x.max_or_second(y), px.max_or_second(py));
            same(x.or(y), px.or(py));
            same(x.and(y), px.and(py));
            same(x.xor(y), px.xor(py));
            same(F64x2::low_lanes(x, y), portable::F64x2::low_lanes(px, py));
            same(F64x2::high_lanes(x, y), portable::F64x2::high_lanes(px, py));
            let m = x.lt_mask(y);
            same(
                F64x2::select(m, x, y),
                portable::F64x2::select(px.lt_mask(py), px, py),
            );
            assert_eq!(x.sign_bits(), px.sign_bits());
            // Nested threshold masks, as the two-lane atan2 makes them.
            let t = [0.2165, 0.4375, 0.75];
            let (n, dd) = (F64x2::new(a.abs(), c.abs()), F64x2::new(1.0, 1.0));
            let (pn, pd) = (
                portable::F64x2::new(a.abs(), c.abs()),
                portable::F64x2::new(1.0, 1.0),
            );
            let masks = t.map(|t| F64x2::splat(t).mul(dd).lt_mask(n));
            let pmasks = t.map(|t| portable::F64x2::splat(t).mul(pd).lt_mask(pn));
            assert_eq!(
                F64x2::atan2_table_index(masks, m, y),
                portable::F64x2::atan2_table_index(pmasks, px.lt_mask(py), py)
            );
            let (n2, d2) = (a * a, a * a + c * c);
            let t2 = t.map(|t| t * t);
            assert_eq!(
                super::first_octant_interval_code(n2, d2, t2),
                portable::first_octant_interval_code(n2, d2, t2)
            );
        }
    }
}
