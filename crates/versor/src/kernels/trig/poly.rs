//! Polynomial evaluation, written once for the crate: [`horner`] for the short series of the
//! Lie-group and spline coefficients, [`estrin`] for the trigonometric kernels, on any value
//! with `+` and `*` (`f32`, `f64`, the scalar trait's types, two-lane vectors).

use core::ops::{Add, Mul};

/// `sum c[k] x^k` by Horner's rule, `(..(c[N-1] x + c[N-2]) x + ..) x + c[0]`: `N - 1`
/// multiplications and additions, each rounded once (Higham, "Accuracy and Stability of
/// Numerical Algorithms", 2nd ed. 2002, sec. 5.1). For `N >= 1`.
#[inline(always)]
pub(crate) fn horner<V: Copy + Add<Output = V> + Mul<Output = V>, const N: usize>(
    x: V,
    c: [V; N],
) -> V {
    let mut acc = c[N - 1];
    let mut k = N - 1;
    while k > 0 {
        k -= 1;
        acc = acc * x + c[k];
    }
    acc
}

/// `sum c(k) z^k` for `k < N` by Estrin's scheme (Knuth, TAOCP vol. 2, sec. 4.6.4): pairs
/// `c(k) + c(k+1) z`, then pairs of pairs with `z^2`, then with `z^4`: the same terms as
/// Horner's rule in about half the dependent steps, which is what bounds a kernel's latency.
/// The coefficients come from `c` (a constant splatted into lanes, or loaded per lane), each
/// where it is used. For `1 <= N <= 12`.
#[inline(always)]
pub(crate) fn estrin<V: Copy + Add<Output = V> + Mul<Output = V>, const N: usize>(
    z: V,
    c: impl Fn(usize) -> V,
) -> V {
    let z2 = z * z;
    let z4 = z2 * z2;
    let pair = |k: usize| {
        if k + 1 < N {
            c(k) + c(k + 1) * z
        } else {
            c(k)
        }
    };
    let quad = |k: usize| {
        if k + 2 < N {
            pair(k) + pair(k + 2) * z2
        } else {
            pair(k)
        }
    };
    if N > 8 {
        (quad(0) + quad(4) * z4) + quad(8) * (z4 * z4)
    } else if N > 4 {
        quad(0) + quad(4) * z4
    } else {
        quad(0)
    }
}
