//! Double-double reference arithmetic for the unit tests: Knuth's two-sum and the FMA
//! two-product (the same algorithms as `versor-bench/src/dd.rs`), enough for references good
//! to about 1e-30. Not for the library's own code.

/// A double-double: `hi + lo`, with `|lo| <= ulp(hi) / 2`.
pub(crate) type Dd = (f64, f64);

/// `a + b` exactly, as a rounded sum and its error (Knuth's two-sum).
pub(crate) fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}
/// `a + b` exactly when `|a| >= |b|` (Dekker's fast two-sum).
pub(crate) fn quick(a: f64, b: f64) -> Dd {
    let s = a + b;
    (s, b - (s - a))
}
/// The sum of two double-doubles.
pub(crate) fn add(a: Dd, b: Dd) -> Dd {
    let (s, e) = two_sum(a.0, b.0);
    let (t, f) = two_sum(a.1, b.1);
    let (s, e) = quick(s, e + t);
    quick(s, e + f)
}
/// The negation.
pub(crate) fn neg(a: Dd) -> Dd {
    (-a.0, -a.1)
}
/// The product. The error of `a.0 b.0` is exact by Dekker's product (Dekker 1971, "A
/// floating-point technique for extending the available precision", `mul12`): each factor is
/// split into two 26-bit halves whose products are exact. Valid while the factors stay below
/// about `2^996` (no overflow in the split), which every test operand does.
pub(crate) fn mul(a: Dd, b: Dd) -> Dd {
    fn split(x: f64) -> (f64, f64) {
        let c = 134_217_729.0 * x; // 2^27 + 1
        let hi = c - (c - x);
        (hi, x - hi)
    }
    let p = a.0 * b.0;
    let ((ah, al), (bh, bl)) = (split(a.0), split(b.0));
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    quick(p, e + (a.0 * b.1 + a.1 * b.0))
}
/// The quotient, by three correction steps.
pub(crate) fn div(a: Dd, b: Dd) -> Dd {
    let q1 = a.0 / b.0;
    let r = add(a, neg(mul(b, (q1, 0.0))));
    let q2 = r.0 / b.0;
    let r = add(r, neg(mul(b, (q2, 0.0))));
    let q3 = r.0 / b.0;
    let (q1, q2) = quick(q1, q2);
    add((q1, q2), (q3, 0.0))
}

#[cfg(test)]
mod tests {
    extern crate std;

    /// Dekker's product against the fused multiply-add: the same exact error term.
    #[test]
    fn dekker_product_is_exact() {
        let mut g = super::super::rng::Lcg(7);
        for _ in 0..100_000 {
            let a = (g.unit() - 0.5) * 1e3;
            let b = (g.unit() - 0.5) * 1e-3;
            let p = a * b;
            let (hi, lo) = super::mul((a, 0.0), (b, 0.0));
            assert_eq!(
                (hi, lo),
                super::quick(p, std::primitive::f64::mul_add(a, b, -p))
            );
        }
    }
}
