//! [`SymmetryGroup`]: the finite rotation groups (scipy's `Rotation.create_group`), and
//! [`Quat::reduce`]: the smallest rotation modulo left and right symmetries.

#[cfg(feature = "alloc")]
use alloc::vec::Vec;

use crate::{Axis, Error, Quat, Real};

/// A finite group of rotations: the rotational symmetries of the regular solids and of
/// n-gonal prisms, in scipy 1.17's orientation (`Rotation.create_group`).
///
/// | group | order | orientation |
/// | --- | --- | --- |
/// | `Tetrahedral` (T) | 12 | its three 2-fold axes on x, y, z; 3-fold axes along `(+-1, +-1, +-1)` |
/// | `Octahedral` (O) | 24 | its three 4-fold axes on x, y, z (the cube's face normals) |
/// | `Icosahedral` (I) | 60 | three of its 2-fold axes on x, y, z; contains T |
/// | `Cyclic { n, axis }` (C_n) | n | rotations by `2 pi k / n` about `axis` |
/// | `Dihedral { n, axis }` (D_n) | 2n | C_n, and n half turns about axes perpendicular to `axis` at angles `pi j / n` from the first one |
///
/// The first 2-fold axis of `D_n` is scipy's: `x` for `axis = z`, `y` for `axis = x`, `z` for
/// `axis = y` (the next axis in the cycle `x -> y -> z -> x`), and the others follow it by
/// the right-hand rule about `axis`.
///
/// The elements come in scipy's order (so that indices from [`Quat::reduce`] match scipy's):
/// T is the half turns about x, y, z, the identity, then `(+-1/2, +-1/2, +-1/2, +-1/2)` with
/// a positive `x`; O and I are T followed by their other elements as scipy lists them;
/// C_n is `k = 0, ..., n - 1`; D_n is C_n, then the half turns `j = 0, ..., n - 1`. Each is a
/// unit quaternion as exact as the precision allows: the components of T, O and I are
/// `0, 1/2, 1, sqrt(2)/2, phi/2, 1/(2 phi)` (`phi` the golden ratio), correctly rounded; the
/// half turns of D_n and C_2 have an exact zero scalar part (scipy's has `6e-17`).
///
/// Signs: the rotation by `2 pi k / n` is `(sin(pi k / n) axis, cos(pi k / n))`, so for
/// `k > n / 2` its scalar part is negative, in C_n and in the C_n part of D_n alike. scipy's
/// C_n has the same signs, but its D_n lists that part with `w >= 0` (the negated
/// quaternions, the same rotations); compare elements up to sign, as rotations.
///
/// ```
/// use versor::{Axis, SymmetryGroup};
/// let o = SymmetryGroup::Octahedral.elements::<f64>().unwrap();
/// assert_eq!(o.len(), 24);
/// let d3 = SymmetryGroup::Dihedral { n: 3, axis: Axis::Z }.elements::<f64>().unwrap();
/// assert_eq!(d3.len(), 6);
/// assert_eq!(d3[3].to_array(), [1.0, 0.0, 0.0, 0.0]); // the first 2-fold axis is x
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SymmetryGroup {
    /// The tetrahedral group T, order 12.
    Tetrahedral,
    /// The octahedral group O (the cube's rotations), order 24.
    Octahedral,
    /// The icosahedral group I, order 60.
    Icosahedral,
    /// The cyclic group C_n about `axis`, order n.
    Cyclic {
        /// The order `n >= 1`.
        n: u32,
        /// The n-fold axis.
        axis: Axis,
    },
    /// The dihedral group D_n about `axis`, order 2n.
    Dihedral {
        /// The order of the main rotation, `n >= 1`.
        n: u32,
        /// The n-fold axis.
        axis: Axis,
    },
}

/// The best element pair of [`Quat::reduce`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reduction<T> {
    /// `l * p * r`, canonical (`w >= 0`): the smallest rotation.
    pub rotation: Quat<T>,
    /// The index of `l` in the left slice.
    pub left: usize,
    /// The index of `r` in the right slice.
    pub right: usize,
}

/// `sqrt(2) / 2`, `phi / 2` and `1 / (2 phi)`, correctly rounded to f64.
#[cfg(feature = "alloc")]
const HALF_SQRT_2: f64 = core::f64::consts::FRAC_1_SQRT_2;
#[cfg(feature = "alloc")]
const HALF_PHI: f64 = 0.809_016_994_374_947_5;
#[cfg(feature = "alloc")]
const HALF_INV_PHI: f64 = 0.309_016_994_374_947_45;

/// scipy's T, as `[x, y, z, w]` (`_rotation_groups.tetrahedral`).
#[cfg(feature = "alloc")]
const TETRAHEDRAL: [[f64; 4]; 12] = {
    let c = 0.5;
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [c, -c, -c, c],
        [c, -c, c, c],
        [c, c, -c, c],
        [c, c, c, c],
        [c, -c, -c, -c],
        [c, -c, c, -c],
        [c, c, -c, -c],
        [c, c, c, -c],
    ]
};

/// The 12 elements O adds to T, in scipy's order.
#[cfg(feature = "alloc")]
const OCTAHEDRAL_EXTRA: [[f64; 4]; 12] = {
    let c = HALF_SQRT_2;
    [
        [c, 0.0, 0.0, c],
        [0.0, c, 0.0, c],
        [0.0, 0.0, c, c],
        [0.0, 0.0, -c, c],
        [0.0, -c, 0.0, c],
        [-c, 0.0, 0.0, c],
        [0.0, c, c, 0.0],
        [0.0, -c, c, 0.0],
        [c, 0.0, c, 0.0],
        [-c, 0.0, c, 0.0],
        [c, c, 0.0, 0.0],
        [-c, c, 0.0, 0.0],
    ]
};

/// The 48 elements I adds to T, in scipy's order (`_rotation_groups.icosahedral`): the even
/// permutations of `(+-1/2, +-1/(2 phi), +-phi/2, 0)` (Conway & Smith 2003, "On Quaternions
/// and Octonions", chapter 3).
#[cfg(feature = "alloc")]
const ICOSAHEDRAL_EXTRA: [[f64; 4]; 48] = {
    let (a, b, c) = (0.5, HALF_INV_PHI, HALF_PHI);
    [
        [a, b, c, 0.0],
        [a, b, -c, 0.0],
        [a, c, 0.0, b],
        [a, c, 0.0, -b],
        [a, -b, c, 0.0],
        [a, -b, -c, 0.0],
        [a, -c, 0.0, b],
        [a, -c, 0.0, -b],
        [a, 0.0, b, c],
        [a, 0.0, b, -c],
        [a, 0.0, -b, c],
        [a, 0.0, -b, -c],
        [b, a, 0.0, c],
        [b, a, 0.0, -c],
        [b, c, a, 0.0],
        [b, c, -a, 0.0],
        [b, -a, 0.0, c],
        [b, -a, 0.0, -c],
        [b, -c, a, 0.0],
        [b, -c, -a, 0.0],
        [b, 0.0, c, a],
        [b, 0.0, c, -a],
        [b, 0.0, -c, a],
        [b, 0.0, -c, -a],
        [c, a, b, 0.0],
        [c, a, -b, 0.0],
        [c, b, 0.0, a],
        [c, b, 0.0, -a],
        [c, -a, b, 0.0],
        [c, -a, -b, 0.0],
        [c, -b, 0.0, a],
        [c, -b, 0.0, -a],
        [c, 0.0, a, b],
        [c, 0.0, a, -b],
        [c, 0.0, -a, b],
        [c, 0.0, -a, -b],
        [0.0, a, c, b],
        [0.0, a, c, -b],
        [0.0, a, -c, b],
        [0.0, a, -c, -b],
        [0.0, b, a, c],
        [0.0, b, a, -c],
        [0.0, b, -a, c],
        [0.0, b, -a, -c],
        [0.0, c, b, a],
        [0.0, c, b, -a],
        [0.0, c, -b, a],
        [0.0, c, -b, -a],
    ]
};

impl SymmetryGroup {
    /// The number of elements: 12, 24, 60, `n` or `2 n`.
    pub fn order(&self) -> usize {
        match *self {
            SymmetryGroup::Tetrahedral => 12,
            SymmetryGroup::Octahedral => 24,
            SymmetryGroup::Icosahedral => 60,
            SymmetryGroup::Cyclic { n, .. } => n as usize,
            SymmetryGroup::Dihedral { n, .. } => 2 * n as usize,
        }
    }

    /// The elements as unit quaternions, in scipy's order (see the type docs).
    ///
    /// # Errors
    /// [`Error::EmptyInput`] for `n = 0` (a group has at least the identity).
    #[cfg(feature = "alloc")]
    pub fn elements<T: Real>(&self) -> Result<Vec<Quat<T>>, Error> {
        let q = |a: [f64; 4]| Quat::from_array(a.map(T::from_f64));
        let mut out = Vec::with_capacity(self.order());
        match *self {
            SymmetryGroup::Tetrahedral => out.extend(TETRAHEDRAL.map(q)),
            SymmetryGroup::Octahedral => {
                out.extend(TETRAHEDRAL.map(q));
                out.extend(OCTAHEDRAL_EXTRA.map(q));
            }
            SymmetryGroup::Icosahedral => {
                out.extend(TETRAHEDRAL.map(q));
                out.extend(ICOSAHEDRAL_EXTRA.map(q));
            }
            SymmetryGroup::Cyclic { n, axis } | SymmetryGroup::Dihedral { n, axis } => {
                if n == 0 {
                    return Err(Error::EmptyInput);
                }
                let i = axis.index();
                for k in 0..n {
                    // Half angle pi k / n; sin and cos of the reduced fraction, so that
                    // k / n = 1/2 gives the exact half turn.
                    let (s, c) = half_angle_sin_cos(k, n);
                    let mut a = [0.0; 4];
                    a[i] = s;
                    a[3] = c;
                    out.push(q(a));
                }
                if let SymmetryGroup::Dihedral { .. } = self {
                    // Half turns about (0, cos t, sin t) rolled by the axis index (scipy's
                    // np.roll), t = pi j / n: the first is the next axis after `axis`.
                    for j in 0..n {
                        let (s, c) = half_angle_sin_cos(j, n);
                        let mut a = [0.0; 4];
                        a[(1 + i) % 3] = c;
                        a[(2 + i) % 3] = s;
                        out.push(q(a));
                    }
                }
            }
        }
        Ok(out)
    }
}

/// `sin(pi k / n), cos(pi k / n)` for `0 <= k < n`, exact at `k / n` in `{0, 1/2}` and
/// symmetric about `1/2` (so `cos` is exactly the negated value at `n - k`).
#[cfg(feature = "alloc")]
fn half_angle_sin_cos(k: u32, n: u32) -> (f64, f64) {
    if k == 0 {
        return (0.0, 1.0);
    }
    if 2 * k == n {
        return (1.0, 0.0);
    }
    // Reduce to the first quadrant: pi k / n = pi/2 + pi (2k - n) / (2n).
    if 2 * k > n {
        let (s, c) = ((n - k) as f64 * core::f64::consts::PI / n as f64).sin_cos();
        (s, -c)
    } else {
        (k as f64 * core::f64::consts::PI / n as f64).sin_cos()
    }
}

impl<T: Real> Quat<T> {
    /// The rotation `q = l p r` of smallest angle with `l` from `left` and `r` from `right`
    /// (scipy's `Rotation.reduce(left, right, return_indices=True)`), for example the
    /// misorientation of two crystals modulo their symmetry groups
    /// ([`SymmetryGroup::elements`]).
    ///
    /// The angle of `l p r` is `2 acos |w|`, so the smallest one has the largest `|w|`,
    /// `w = l_w (p r)_w - l_v . (p r)_v`. Ties go to the first pair in the order of scipy:
    /// the left index outermost, then the right one. Ties are common with groups on both
    /// sides (the scalar part of `l p r` equals that of `p r l`, so all pairs with the same
    /// `r l` tie) and rounding splits them by an ulp or two, so values within `8 eps` of the
    /// largest count as tied: the first largest `|w|` in exact arithmetic. scipy 1.17 takes
    /// the first maximum of its rounded values, so on exact ties its indices can be a later
    /// tied pair (the rotation is as small; `tests/representations.rs` checks both).
    /// Pass `&[Quat::IDENTITY]` for no symmetry on one side. `self`, `left` and `right` are
    /// taken as unit quaternions; the result is returned canonical (`w >= 0`).
    ///
    /// # Errors
    /// [`Error::EmptyInput`] if `left` or `right` is empty.
    ///
    /// ```
    /// use versor::{Quat, SymmetryGroup};
    /// let cube = SymmetryGroup::Octahedral.elements::<f64>().unwrap();
    /// // 100 degrees about z is 10 degrees modulo the cube's quarter turns.
    /// let p = Quat::from_rotation_z(100f64.to_radians());
    /// let red = p.reduce(&cube, &[Quat::IDENTITY]).unwrap();
    /// assert!((red.rotation.angle() - 10f64.to_radians()).abs() < 1e-15);
    /// ```
    pub fn reduce(self, left: &[Quat<T>], right: &[Quat<T>]) -> Result<Reduction<T>, Error> {
        if left.is_empty() || right.is_empty() {
            return Err(Error::EmptyInput);
        }
        let abs_w = |l: &Quat<T>, pr: Quat<T>| (l.w * pr.w - l.vector().dot(pr.vector())).abs();
        let products = || right.iter().map(|r| self * *r);
        let mut max = T::ZERO;
        for l in left {
            for pr in products() {
                max = max.max(abs_w(l, pr));
            }
        }
        // Exact ties are common (the scalar part of l p r is that of p r l, so every pair
        // with the same r l ties), and rounding splits them by an ulp or two: the first pair
        // within 8 eps of the maximum wins, as the first exact maximum would.
        let floor = max - T::from_f64(8.0) * T::EPSILON;
        let (i, j) = left
            .iter()
            .enumerate()
            .find_map(|(i, l)| {
                products()
                    .position(|pr| abs_w(l, pr) >= floor)
                    .map(|j| (i, j))
            })
            .unwrap_or((0, 0));
        Ok(Reduction {
            rotation: (left[i] * (self * right[j])).canonical(),
            left: i,
            right: j,
        })
    }
}

#[cfg(all(test, feature = "alloc"))]
mod tests {
    use super::*;
    use crate::testing::rng::Lcg;
    use alloc::vec;

    fn groups() -> Vec<SymmetryGroup> {
        let mut g = vec![
            SymmetryGroup::Tetrahedral,
            SymmetryGroup::Octahedral,
            SymmetryGroup::Icosahedral,
        ];
        for n in [1, 2, 3, 4, 5, 6, 7, 12] {
            for axis in [Axis::X, Axis::Y, Axis::Z] {
                g.push(SymmetryGroup::Cyclic { n, axis });
                g.push(SymmetryGroup::Dihedral { n, axis });
            }
        }
        g
    }

    #[test]
    fn groups_are_closed_unit_and_distinct() {
        for group in groups() {
            let e = group.elements::<f64>().unwrap();
            assert_eq!(e.len(), group.order(), "{group:?}");
            for q in &e {
                assert!(
                    (q.length() - 1.0).abs() <= 2.0 * f64::EPSILON,
                    "{group:?} {q:?}"
                );
            }
            // Closed under the product, each product found once (up to sign): a group.
            for a in &e {
                for b in &e {
                    let ab = *a * *b;
                    let hits = e.iter().filter(|c| c.eq_rotation(ab, 4e-16)).count();
                    assert_eq!(hits, 1, "{group:?}: {a:?} {b:?}");
                }
            }
            assert!(
                e.iter().any(|q| q.eq_rotation(Quat::IDENTITY, 0.0)),
                "{group:?}"
            );
        }
        assert_eq!(
            SymmetryGroup::Cyclic {
                n: 0,
                axis: Axis::Z
            }
            .elements::<f64>(),
            Err(Error::EmptyInput)
        );
        // Exact half turns, and f32.
        let d4 = SymmetryGroup::Dihedral {
            n: 4,
            axis: Axis::Y,
        }
        .elements::<f32>()
        .unwrap();
        assert_eq!(d4[2].to_array(), [0.0, 1.0, 0.0, 0.0]);
        assert_eq!(d4[4].to_array(), [0.0, 0.0, 1.0, 0.0]);
        assert!(d4[4..].iter().all(|q| q.w == 0.0));
    }

    #[test]
    fn reduce_finds_the_smallest_and_breaks_ties_like_scipy() {
        let mut g = Lcg(91);
        let o = SymmetryGroup::Octahedral.elements::<f64>().unwrap();
        let t = SymmetryGroup::Tetrahedral.elements::<f64>().unwrap();
        for _ in 0..300 {
            let p = Quat::new(g.signed(), g.signed(), g.signed(), g.signed()).normalize();
            let r = p.reduce(&o, &t).unwrap();
            // Brute force over all pairs: nothing smaller.
            for l in &o {
                for rr in &t {
                    assert!((*l * p * *rr).angle() >= r.rotation.angle() - 1e-15);
                }
            }
            assert!(r.rotation.eq_rotation(o[r.left] * p * t[r.right], 1e-15));
            assert!(r.rotation.w >= 0.0);
        }
        // The identity modulo T on both sides: 12 pairs (l, l^-1) tie at |w| = 1; the first
        // in scipy's order is l = the x half turn (index 0), r = its inverse (index 0).
        let r = Quat::IDENTITY.reduce(&t, &t).unwrap();
        assert_eq!((r.left, r.right), (0, 0));
        assert_eq!(r.rotation, Quat::IDENTITY);
        assert_eq!(Quat::IDENTITY.reduce(&t, &[]), Err(Error::EmptyInput));
    }
}
