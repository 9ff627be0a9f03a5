//! Double-double arithmetic: [`Dd`], an unevaluated sum `hi + lo` of two `f64`s with about 106
//! significant bits, enough to compute reference rotations whose own error (around `1e-31`) is
//! far below the `1e-16` errors being measured.
//!
//! The algorithms are the classic error-free transformations (Knuth's two-sum, the FMA
//! two-product) and the double-double operations of Hida, Li and Bailey's QD library. `sin` and
//! `cos` are computed here from their Taylor series after an argument reduction by a
//! three-double `pi/2`, so the reference does not depend on any platform math library.

use core::ops::{Add, Div, Mul, Neg, Sub};

/// A double-double number `hi + lo` with `|lo| <= ulp(hi) / 2`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dd {
    /// The leading part, the value rounded to `f64`.
    pub hi: f64,
    /// The trailing part.
    pub lo: f64,
}

/// `pi / 2` as three doubles (the first 159 bits); the first is `FRAC_PI_2`.
const PIO2: [f64; 3] = [
    core::f64::consts::FRAC_PI_2,
    6.123_233_995_736_766e-17,
    -1.497_384_904_859_169_8e-33,
];

/// Number of Taylor terms: the first neglected term is below `(pi/4)^31 / 31! < 1e-37`.
const TAYLOR_TERMS: u32 = 15;

/// `a + b = s + e` exactly.
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// `a + b = s + e` exactly, for `|a| >= |b|`.
#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// `a * b = p + e` exactly (with a fused multiply-add).
#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

impl Dd {
    /// Zero.
    pub const ZERO: Self = Self { hi: 0.0, lo: 0.0 };
    /// One.
    pub const ONE: Self = Self { hi: 1.0, lo: 0.0 };
    /// `pi` to double-double precision.
    pub const PI: Self = Self {
        hi: 2.0 * PIO2[0],
        lo: 2.0 * PIO2[1],
    };
    /// `pi / 2` to double-double precision.
    pub const FRAC_PI_2: Self = Self {
        hi: PIO2[0],
        lo: PIO2[1],
    };

    /// The exact value of an `f64`.
    #[inline]
    pub const fn new(x: f64) -> Self {
        Self { hi: x, lo: 0.0 }
    }

    /// The value rounded to `f64`.
    #[inline]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// The absolute value.
    #[inline]
    pub fn abs(self) -> Self {
        if self.hi < 0.0 {
            -self
        } else {
            self
        }
    }

    /// The square of `self`.
    #[inline]
    pub fn sqr(self) -> Self {
        self * self
    }

    /// The square root (one Newton step in double-double from the `f64` root); zero for zero.
    pub fn sqrt(self) -> Self {
        if self.hi <= 0.0 {
            return Self::ZERO;
        }
        let s = Self::new(self.hi.sqrt());
        s + (self - s.sqr()) / (s + s)
    }

    /// `(sin self, cos self)`, accurate to about `1e-32` absolute for `|self| < 1e3`.
    ///
    /// Reduction `r = self - k pi/2` with `k = round(self / (pi/2))` and `pi/2` in three parts,
    /// then Taylor series for `|r| <= pi/4` evaluated by Horner's rule in `r^2`, then the
    /// quadrant identities.
    pub fn sin_cos(self) -> (Self, Self) {
        assert!(
            self.hi.abs() < 1e3,
            "Dd::sin_cos argument out of range: {self:?}"
        );
        let k = (self.hi / PIO2[0]).round();
        let r = self
            - Self {
                hi: PIO2[0],
                lo: PIO2[1],
            } * k
            - Self::new(PIO2[2] * k);
        let r2 = r.sqr();
        let (mut s, mut c) = (Self::ONE, Self::ONE);
        for n in (1..=TAYLOR_TERMS).rev() {
            let n = f64::from(n);
            s = Self::ONE - s * r2 / ((2.0 * n) * (2.0 * n + 1.0));
            c = Self::ONE - c * r2 / ((2.0 * n - 1.0) * (2.0 * n));
        }
        let s = s * r;
        match (k as i64).rem_euclid(4) {
            0 => (s, c),
            1 => (c, -s),
            2 => (-s, -c),
            _ => (-c, s),
        }
    }
}

impl From<f64> for Dd {
    #[inline]
    fn from(x: f64) -> Self {
        Self::new(x)
    }
}

impl Neg for Dd {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Add for Dd {
    type Output = Self;
    /// QD's accurate (IEEE-style) double-double addition.
    #[inline]
    fn add(self, o: Self) -> Self {
        let (s, e) = two_sum(self.hi, o.hi);
        let (t, f) = two_sum(self.lo, o.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        Self { hi, lo }
    }
}

impl Sub for Dd {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        self + -o
    }
}

impl Mul for Dd {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        let (p, e) = two_prod(self.hi, o.hi);
        let e = e + (self.hi * o.lo + self.lo * o.hi);
        let (hi, lo) = quick_two_sum(p, e);
        Self { hi, lo }
    }
}

impl Mul<f64> for Dd {
    type Output = Self;
    #[inline]
    fn mul(self, o: f64) -> Self {
        let (p, e) = two_prod(self.hi, o);
        let (hi, lo) = quick_two_sum(p, e + self.lo * o);
        Self { hi, lo }
    }
}

impl Div for Dd {
    type Output = Self;
    /// Long division with three quotient digits (QD's accurate division).
    #[inline]
    fn div(self, o: Self) -> Self {
        let q1 = self.hi / o.hi;
        let r = self - o * q1;
        let q2 = r.hi / o.hi;
        let r = r - o * q2;
        let q3 = r.hi / o.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        Self { hi, lo } + Self::new(q3)
    }
}

impl Div<f64> for Dd {
    type Output = Self;
    #[inline]
    fn div(self, o: f64) -> Self {
        self / Self::new(o)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sin_of_f64_pi() {
        // sin(fl(pi)) = pi - fl(pi) = 1.2246467991473531772260659322750011792e-16.
        let (s, c) = Dd::new(core::f64::consts::PI).sin_cos();
        assert_eq!(s.hi, 1.224_646_799_147_353_2e-16);
        assert!((s.lo / s.hi).abs() < 1e-16);
        assert!((c + Dd::ONE).abs().hi < 1e-31);
    }

    #[test]
    fn pythagoras_and_agreement_with_libm() {
        let mut x = -7.0;
        while x < 7.0 {
            let (s, c) = Dd::new(x).sin_cos();
            let one = s.sqr() + c.sqr() - Dd::ONE;
            assert!(one.abs().hi < 1e-30, "{x} {one:?}");
            assert!((s.to_f64() - x.sin()).abs() <= 2.3e-16, "{x}");
            assert!((c.to_f64() - x.cos()).abs() <= 2.3e-16, "{x}");
            x += 0.0137;
        }
    }

    #[test]
    fn sqrt_and_division() {
        let two = Dd::new(2.0);
        let r = two.sqrt();
        assert!((r.sqr() - two).abs().hi < 1e-31);
        let third = Dd::ONE / 3.0;
        assert!((third * 3.0 - Dd::ONE).abs().hi < 1e-31);
    }
}
