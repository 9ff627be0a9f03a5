//! [`F64x2`]: two `f64` lanes as an array, the portable form of `kernels/sse2/f64x2.rs` (the
//! same functions, the same values lane by lane).

/// Two `f64` lanes, `[low, high]`.
#[derive(Clone, Copy)]
pub(crate) struct F64x2([f64; 2]);

/// All ones for `true`, zero for `false`, as an `f64` bit pattern.
#[inline(always)]
fn mask(b: bool) -> f64 {
    f64::from_bits((b as u64).wrapping_neg())
}

impl F64x2 {
    /// Whether [`min_or_second`](Self::min_or_second) is one instruction: not here, where it
    /// is a comparison and a select.
    pub(crate) const MIN_IS_ONE_INSTRUCTION: bool = false;

    /// `[a, b]`.
    #[inline(always)]
    pub(crate) fn new(a: f64, b: f64) -> Self {
        F64x2([a, b])
    }
    /// Both lanes `c`.
    #[inline(always)]
    pub(crate) fn splat(c: f64) -> Self {
        F64x2([c, c])
    }
    /// The pair `p`.
    #[inline(always)]
    pub(crate) fn load(p: &[f64; 2]) -> Self {
        F64x2(*p)
    }
    /// The two lanes, low first.
    #[inline(always)]
    pub(crate) fn to_array(self) -> [f64; 2] {
        self.0
    }
    /// `f` lane by lane.
    #[inline(always)]
    fn map2(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        F64x2([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
    }
    /// `self + o`.
    #[inline(always)]
    pub(crate) fn add(self, o: Self) -> Self {
        self.map2(o, |a, b| a + b)
    }
    /// `self - o`.
    #[inline(always)]
    pub(crate) fn sub(self, o: Self) -> Self {
        self.map2(o, |a, b| a - b)
    }
    /// `self * o`.
    #[inline(always)]
    pub(crate) fn mul(self, o: Self) -> Self {
        self.map2(o, |a, b| a * b)
    }
    /// `self / o`.
    #[inline(always)]
    pub(crate) fn div(self, o: Self) -> Self {
        self.map2(o, |a, b| a / b)
    }
    /// `|self|`.
    #[inline(always)]
    pub(crate) fn abs(self) -> Self {
        self.map2(self, |a, _| a.abs())
    }
    /// `self` with the sign bits of `sign`.
    #[inline(always)]
    pub(crate) fn copysign(self, sign: Self) -> Self {
        self.map2(sign, f64::copysign)
    }
    /// All ones where `self > c`, zero elsewhere (zero for NaN).
    #[inline(always)]
    pub(crate) fn gt_mask(self, c: f64) -> Self {
        self.map2(self, |a, _| mask(a > c))
    }
    /// All ones where `self < o`, zero elsewhere (zero for NaN).
    #[inline(always)]
    pub(crate) fn lt_mask(self, o: Self) -> Self {
        self.map2(o, |a, b| mask(a < b))
    }
    /// All ones where `self <= o` fails (`self > o` or either is NaN), zero elsewhere.
    #[inline(always)]
    pub(crate) fn nle_mask(self, o: Self) -> Self {
        self.map2(o, |a, b| mask(a > b || a.is_nan() || b.is_nan()))
    }
    /// `a` where `mask` is all ones, `b` where it is zero.
    #[inline(always)]
    pub(crate) fn select(mask: Self, a: Self, b: Self) -> Self {
        let sel = |m: f64, a: f64, b: f64| {
            let m = m.to_bits();
            f64::from_bits((a.to_bits() & m) | (b.to_bits() & !m))
        };
        F64x2([
            sel(mask.0[0], a.0[0], b.0[0]),
            sel(mask.0[1], a.0[1], b.0[1]),
        ])
    }
    /// `if self < o { self } else { o }` (`o` for a NaN).
    #[inline(always)]
    pub(crate) fn min_or_second(self, o: Self) -> Self {
        self.map2(o, |a, b| if a < b { a } else { b })
    }
    /// `if self > o { self } else { o }` (`o` for a NaN).
    #[inline(always)]
    pub(crate) fn max_or_second(self, o: Self) -> Self {
        self.map2(o, |a, b| if a > b { a } else { b })
    }
    /// Bitwise or.
    #[inline(always)]
    pub(crate) fn or(self, o: Self) -> Self {
        self.map2(o, |a, b| f64::from_bits(a.to_bits() | b.to_bits()))
    }
    /// Bitwise and.
    #[inline(always)]
    pub(crate) fn and(self, o: Self) -> Self {
        self.map2(o, |a, b| f64::from_bits(a.to_bits() & b.to_bits()))
    }
    /// Bitwise exclusive or.
    #[inline(always)]
    pub(crate) fn xor(self, o: Self) -> Self {
        self.map2(o, |a, b| f64::from_bits(a.to_bits() ^ b.to_bits()))
    }
    /// The sign bits: bit `l` set where lane `l`'s sign bit is set.
    #[inline(always)]
    pub(crate) fn sign_bits(self) -> u32 {
        (self.0[0].is_sign_negative() as u32) | ((self.0[1].is_sign_negative() as u32) << 1)
    }
    /// `[a[0], b[0]]`.
    #[inline(always)]
    pub(crate) fn low_lanes(a: Self, b: Self) -> Self {
        F64x2([a.0[0], b.0[0]])
    }
    /// `[a[1], b[1]]`.
    #[inline(always)]
    pub(crate) fn high_lanes(a: Self, b: Self) -> Self {
        F64x2([a.0[1], b.0[1]])
    }
    /// Per lane `i + 4 swap + 8 xneg`, the quadrant-table index of the two-lane `atan2`,
    /// from the masks `m` of its three interval thresholds, the mask `swap` and the sign of
    /// `x`.
    #[inline(always)]
    pub(crate) fn atan2_table_index(m: [Self; 3], swap: Self, x: Self) -> [usize; 2] {
        let lane = |l: usize| {
            let set = |v: Self| (v.0[l].to_bits() != 0) as usize;
            set(m[0])
                + set(m[1])
                + set(m[2])
                + 4 * set(swap)
                + 8 * x.0[l].is_sign_negative() as usize
        };
        [lane(0), lane(1)]
    }
}

/// The reduction interval of a first-octant `atan2` from the squares `n2 <= d2` and the
/// squared thresholds `t2`, coded as `m0 + 2 m1 + m2` with `m_k = n2 > t2[k] d2` (nested, so
/// the codes are `0, 1, 3, 4` for intervals `0` to `3`), taken `& 7`.
#[inline(always)]
pub(crate) fn first_octant_interval_code(n2: f64, d2: f64, t2: [f64; 3]) -> usize {
    ((n2 > t2[0] * d2) as usize + 2 * (n2 > t2[1] * d2) as usize + (n2 > t2[2] * d2) as usize) & 7
}
