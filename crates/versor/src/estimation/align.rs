//! Aligning vector sets: Wahba's problem ([`Quat::align_vectors`], Davenport's q-method) and its
//! rigid variant with a translation ([`RigidTransform::align_points`], Kabsch).

use crate::estimation::mean::{check_weights, weight};
use crate::linear::eigen::{quat_k_matrix, sym_eigen4};
use crate::{Error, Mat3, Quat, Real, RigidTransform, Vec3};

/// The result of [`Quat::align_vectors`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment<T> {
    /// The rotation `R` minimising `sum_i w_i |a_i - R b_i|^2` (unit, canonical: `w >= 0`).
    pub rotation: Quat<T>,
    /// The weighted root-mean-square residual `sqrt(sum_i w_i |a_i - R b_i|^2 / sum_i w_i)`.
    pub rms: T,
    /// The root of the weighted sum of squared residuals `sqrt(sum_i w_i |a_i - R b_i|^2)`,
    /// scipy's `rssd` (with the weights as given, not scaled).
    pub rssd: T,
}

/// The result of [`RigidTransform::align_points`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidAlignment<T> {
    /// The transform `X = (R, t)` minimising `sum_i w_i |a_i - (R b_i + t)|^2`.
    pub transform: RigidTransform<T>,
    /// The weighted root-mean-square residual `sqrt(sum_i w_i |a_i - X b_i|^2 / sum_i w_i)`.
    pub rms: T,
    /// `sqrt(sum_i w_i |a_i - X b_i|^2)`.
    pub rssd: T,
}

/// The rotation maximising `tr(B^T R)` for `B = sum_i w_i a_i b_i^T`, where `pair(i)` gives
/// `(w_i, a_i, b_i)` for `i < n` (weights scaled into [0, 1], vectors finite). A closure rather
/// than slices so the rigid variant can centre its points without allocating.
fn wahba<T: Real>(n: usize, pair: impl Fn(usize) -> (T, Vec3<T>, Vec3<T>)) -> Quat<T> {
    // Scale the vectors so that B cannot overflow; a positive scale of B does not change R.
    let (mut sa, mut sb) = (T::ZERO, T::ZERO);
    for i in 0..n {
        let (_, a, b) = pair(i);
        sa = sa.max(a.max_abs_element());
        sb = sb.max(b.max_abs_element());
    }
    if sa == T::ZERO || sb == T::ZERO {
        return Quat::IDENTITY;
    }
    let (ia, ib) = (T::ONE / sa, T::ONE / sb);
    let mut m = Mat3::ZERO;
    let mut effective = 0usize;
    let mut last = 0usize;
    for i in 0..n {
        let (w, a, b) = pair(i);
        let (a, b) = (a * ia, b * ib);
        if w != T::ZERO && a != Vec3::ZERO && b != Vec3::ZERO {
            effective += 1;
            last = i;
        }
        m = m + Mat3::outer(a * w, b);
    }
    if effective == 0 || m == Mat3::ZERO {
        return Quat::IDENTITY;
    }
    if effective == 1 {
        // One pair: the rotation about a is free; take the shortest arc (scipy's choice), an
        // exact half turn for antiparallel vectors.
        let (_, a, b) = pair(last);
        return Quat::from_rotation_arc(b, a).unwrap_or(Quat::IDENTITY);
    }
    // Davenport's K: q^T K q = tr(B^T R(q)).
    let k = quat_k_matrix(&m);
    let (values, vectors) = sym_eigen4(k);
    let mut order = [0usize, 1, 2, 3];
    order.sort_unstable_by(|&i, &j| {
        values[j]
            .partial_cmp(&values[i])
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    let l = order.map(|i| values[i]);
    let q = Quat::from_array(vectors[order[0]])
        .try_normalize()
        .unwrap_or(Quat::IDENTITY);
    // With singular values s1 >= s2 >= s3 of B, the eigenvalues are s1 + s2 + s3', s1 - s2 - s3',
    // -s1 + s2 - s3', -s1 - s2 + s3' (s3' = s3 sign(det B)), so l1 - l4 = 2 (s1 + s2) and
    // l1 - l2 = 2 (s2 + s3'): the eigenvector's error is about eps kappa for kappa = (l1 - l4) /
    // (l1 - l2) = (s1 + s2) / (s2 + s3'). Below 8 it is a few ulps and final.
    if l[0] - l[3] <= T::from_f64(8.0) * (l[0] - l[1]) {
        return q;
    }
    let scaled = |i| {
        let (w, a, b) = pair(i);
        (w, a * ia, b * ib)
    };
    if let Some(p) = dominant_pair(n, scaled) {
        // Deflation: pair p outweighs all others together by more than 1 / eps, so the optimum
        // aligns it to within rounding and the problem is the constrained one.
        let (_, a, b) = scaled(p);
        if let Ok(fit) = align_constrained(a, b, n, |i| i != p, scaled) {
            return fit.rotation;
        }
    }
    // (l1 - l2) + (l3 - l4) = 4 s2: B may be of rank one.
    if (l[0] - l[1]) + (l[2] - l[3]) <= T::from_f64(128.0) * T::EPSILON * (l[0] - l[3]) {
        // B = s1 u v^T when all a_i lie along u, or all b_i along v: every rotation taking v
        // to u is optimal; take the shortest arc.
        let (mut cu, mut rv) = (m.col(0), m.row(0));
        for j in 1..3 {
            if m.col(j).length_squared() > cu.length_squared() {
                cu = m.col(j);
            }
            if m.row(j).length_squared() > rv.length_squared() {
                rv = m.row(j);
            }
        }
        let v = if cu.dot(m * rv) < T::ZERO { -rv } else { rv };
        let along = |x: Vec3<T>, d: Vec3<T>| {
            x.cross_precise(d).length() <= T::from_f64(64.0) * T::EPSILON * x.length() * d.length()
        };
        let all_along = |side: usize, d: Vec3<T>| {
            (0..n).all(|i| {
                let (w, a, b) = scaled(i);
                w == T::ZERO || along([a, b][side], d)
            })
        };
        let collinear = all_along(0, cu) || all_along(1, v);
        if collinear {
            if let Ok(q) = Quat::from_rotation_arc(v, cu) {
                return q;
            }
        }
    }
    refine(q, n, scaled)
}

/// The index `p` of a pair with `w_p |a_p| |b_p| * eps > sum_{i != p} w_i |a_i| |b_i|`, if any.
/// The optimum then misaligns that pair by at most about the ratio of the two sides, below
/// rounding (the other pairs' torque over the pair's stiffness).
fn dominant_pair<T: Real>(
    n: usize,
    pair: impl Fn(usize) -> (T, Vec3<T>, Vec3<T>),
) -> Option<usize> {
    let size = |i| {
        let (w, a, b) = pair(i);
        w * a.length() * b.length()
    };
    let (mut p, mut top) = (0, T::ZERO);
    for i in 0..n {
        let s = size(i);
        if s > top {
            (p, top) = (i, s);
        }
    }
    let mut rest = T::ZERO;
    for i in (0..n).filter(|&i| i != p) {
        rest += size(i);
    }
    (top * T::EPSILON > rest).then_some(p)
}

/// Largest number of Newton steps in [`refine`]. One or two suffice when the q-method's answer
/// is already accurate; the contraction factor of the refinement is about
/// `eps s1 / (s2 + s3')`, so weight ratios near `1 / eps` need a few tens.
const MAX_REFINEMENTS: usize = 40;

/// Newton's method on SO(3) for `max f(R) = sum_i w_i a_i . (R b_i)` started at `q`, run as
/// fixed-precision iterative refinement (Higham 2002, "Accuracy and Stability of Numerical
/// Algorithms", 2nd ed., section 12.2): the residual, here the gradient, is computed from the
/// pairs themselves and accurately, while the correction may be solved less accurately.
///
/// With `c_i = R b_i` and `R <- exp([theta]x) R`, `f = f0 + theta . g - theta^T H theta / 2 +
/// O(theta^3)` for the torque `g = sum_i w_i c_i x a_i` and `H = sum_i w_i ((a_i . c_i) I -
/// (a_i c_i^T + c_i a_i^T) / 2)`, so each step is `theta = H^-1 g`. The q-method's eigenvector
/// is only as accurate as `K` is conditioned (its error is `eps s1 / (s2 + s3')`, which a
/// dominant weight makes large); the torque is not: each `c_i x a_i` is computed within
/// ulps of its exact value ([`Vec3::cross_precise`]), so a heavy pair that is already aligned
/// contributes its own tiny torque, and none about its own axis, instead of `w_i eps`. The
/// error of `H` (`eps w_max`) only slows the convergence. The loop stops when a step no longer
/// shrinks (the rounding level is reached), when `H` is not positive definite (no unique
/// optimum: the q-method's answer is kept), or after [`MAX_REFINEMENTS`] steps.
fn refine<T: Real>(
    mut q: Quat<T>,
    n: usize,
    pair: impl Fn(usize) -> (T, Vec3<T>, Vec3<T>),
) -> Quat<T> {
    let mut last = T::MAX;
    for _ in 0..MAX_REFINEMENTS {
        let (mut g, mut h) = (Vec3::ZERO, [[T::ZERO; 3]; 3]);
        for i in 0..n {
            let (w, a, b) = pair(i);
            let c = q.rotate(b);
            g += c.cross_precise(a) * w;
            let (a, c) = (a.to_array(), c.to_array());
            for k in 0..3 {
                // (a . c) - a_k c_k, summed without the cancelling a_k c_k terms.
                let (k1, k2) = ((k + 1) % 3, (k + 2) % 3);
                h[k][k] += w * (a[k1] * c[k1] + a[k2] * c[k2]);
                for l in (k + 1)..3 {
                    h[k][l] -= w * T::HALF * (a[k] * c[l] + a[l] * c[k]);
                }
            }
        }
        let Some(theta) = solve_spd3(h, g) else { break };
        let size = theta.max_abs_element();
        if size.is_nan() || size >= last {
            break;
        }
        q = (Quat::from_rotation_vector(theta) * q).normalize();
        last = size;
        if size <= T::from_f64(4.0) * T::EPSILON {
            break;
        }
    }
    q
}

/// The solution of `H x = g` for a symmetric 3x3 `H` (upper triangle read) by Cholesky
/// factorisation `H = L L^T` (Golub & Van Loan, Matrix Computations, 4th ed., Algorithm
/// 4.2.1); `None` unless `H` is positive definite and the solution finite.
fn solve_spd3<T: Real>(h: [[T; 3]; 3], g: Vec3<T>) -> Option<Vec3<T>> {
    let mut l = [[T::ZERO; 3]; 3];
    for j in 0..3 {
        let mut d = h[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if d.is_nan() || d <= T::ZERO {
            return None;
        }
        l[j][j] = d.sqrt();
        for i in (j + 1)..3 {
            let mut s = h[j][i];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = s / l[j][j];
        }
    }
    // L y = g, then L^T x = y.
    let g = g.to_array();
    let mut y = [T::ZERO; 3];
    for i in 0..3 {
        let mut s = g[i];
        for k in 0..i {
            s -= l[i][k] * y[k];
        }
        y[i] = s / l[i][i];
    }
    let mut x = [T::ZERO; 3];
    for i in (0..3).rev() {
        let mut s = y[i];
        for k in (i + 1)..3 {
            s -= l[k][i] * x[k];
        }
        x[i] = s / l[i][i];
    }
    let x = Vec3::new(x[0], x[1], x[2]);
    x.is_finite().then_some(x)
}

/// Validates the inputs of an alignment; returns `1 / max weight`.
fn check_inputs<T: Real>(a: &[Vec3<T>], b: &[Vec3<T>], weights: Option<&[T]>) -> Result<T, Error> {
    if a.len() != b.len() {
        return Err(Error::LengthMismatch);
    }
    if a.is_empty() {
        return Err(Error::EmptyInput);
    }
    let max = check_weights(a.len(), weights)?;
    if a.iter().chain(b).any(|v| !v.is_finite()) {
        return Err(Error::NonFinite);
    }
    Ok(T::ONE / max)
}

/// `(sqrt(sum w r^2), sqrt(sum w r^2 / sum w))` for the residuals `r_i = a_i - f(b_i)` and the
/// weights as given (`inv_max` is one over the largest), in one pass with a running scale, so
/// that no square overflows or underflows: the sum is kept as `scale^2 ssq` with `scale` the
/// largest residual coordinate so far, and rescaled when it grows (Hammarling's scaled sum of
/// squares, LAPACK's `dlassq`; Anderson 2017, "Algorithm 978: Safe scaling in the Level 1
/// BLAS", ACM TOMS 44(1)).
fn residuals<T: Real>(
    a: &[Vec3<T>],
    b: &[Vec3<T>],
    weights: Option<&[T]>,
    inv_max: T,
    f: impl Fn(Vec3<T>) -> Vec3<T>,
) -> (T, T) {
    let (mut scale, mut inv, mut ssq, mut total) = (T::ZERO, T::ZERO, T::ZERO, T::ZERO);
    for i in 0..a.len() {
        let w = weight(weights, i, inv_max);
        let r = a[i] - f(b[i]);
        let m = r.max_abs_element();
        if m > scale {
            // (scale / m)^2, 0 on the first non-zero residual.
            let ratio = scale / m;
            ssq *= ratio * ratio;
            (scale, inv) = (m, T::ONE / m);
        }
        ssq += w * (r * inv).length_squared();
        total += w;
    }
    if scale == T::ZERO || !scale.is_finite() {
        return (scale, scale);
    }
    let rssd = scale * ssq.sqrt() / inv_max.sqrt();
    (rssd, scale * (ssq / total).sqrt())
}

impl<T: Real> Quat<T> {
    /// The rotation that best maps the vectors `b_i` onto the `a_i`: Wahba's problem,
    /// `R = argmin sum_i w_i |a_i - R b_i|^2`, so `a ~ R b` (scipy's `align_vectors(a, b)`).
    ///
    /// Method: Davenport's q-method (Markley 1988, "Attitude determination using vector
    /// observations and the singular value decomposition", J. Astronaut. Sci. 36(3), sets the
    /// problem up with `B = sum_i w_i a_i b_i^T`; Davenport's `K` matrix has `q^T K q =
    /// tr(B^T R(q))`, so the optimal quaternion is the eigenvector of its largest eigenvalue,
    /// found by a cyclic Jacobi iteration). This is equivalent to the Kabsch (1976) SVD
    /// solution with its determinant correction. The vectors' lengths act as weights, as in
    /// scipy; the vectors are scaled internally so that huge or tiny inputs do not overflow.
    ///
    /// Precision: a few ulps for any weight scaling up to about `1 / eps` between the
    /// weights, and beyond. The eigenvector alone has the error `eps kappa`, `kappa = (s1 +
    /// s2) / (s2 + s3 sign(det B))` for singular values `s1 >= s2 >= s3` of `B`, which one
    /// dominant weight makes large (`2.5e-6` for weights `[1e10, 1]`). When `kappa > 8` it is
    /// refined by Newton's method on SO(3) as iterative refinement (Higham 2002, section
    /// 12.2): the gradient, the torque `sum_i w_i (R b_i) x a_i`, is computed from the pairs
    /// with error-free cross products, so a heavy aligned pair adds no rounding about its own
    /// axis, and each step `H^-1 g` contracts the error by about `eps kappa`. A pair whose
    /// `w |a| |b|` exceeds `1 / eps` times the sum over all others is aligned to within
    /// rounding by the optimum, and the problem is solved as the constrained one instead (as
    /// [`align_vectors_primary`](Self::align_vectors_primary)). Tested against a 400-digit
    /// mpmath SVD at weight ratios `1e10`, `1e15` and `1e300` (within `16 eps`). Not covered:
    /// several heavy pairs, none dominant alone, with `kappa` above `1 / eps` (heavy vectors
    /// within `eps` of one line): the refinement does not contract and the error stays about
    /// `eps kappa`.
    ///
    /// Degenerate inputs have documented answers instead of arbitrary ones:
    ///
    /// - one pair (more exactly, one pair with non-zero weight and non-zero vectors): the
    ///   rotation about `a` is free, and the shortest arc from `b` to `a` is returned
    ///   ([`Quat::from_rotation_arc`], as scipy does); antiparallel vectors give an exact half
    ///   turn, never the identity (scipy issue #20660);
    /// - `B = s1 u v^T` of rank one (every `a_i`, or every `b_i`, within `64 eps` of one
    ///   direction): every rotation taking `v` to `u` is optimal, and the shortest arc is
    ///   returned;
    /// - `B = 0` (all vectors or weights zero, or contributions that cancel): every rotation is
    ///   equally good and the identity is returned;
    /// - `s2 + s3 sign(det B) = 0` otherwise (mirror-symmetric data): the minimiser is not
    ///   unique and one of them is returned.
    ///
    /// The residuals are computed directly (not from the eigenvalue, which would cancel). For
    /// a single pair the residual is `| |a| - |b| |`, where scipy reports 0.
    ///
    /// One infinite weight (scipy's convention) makes that pair the primary one, aligned
    /// exactly: see [`align_vectors_primary`](Self::align_vectors_primary).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if `a`, `b` (and `weights`) differ in length;
    /// [`Error::EmptyInput`] without pairs; [`Error::NonFinite`] for a NaN or infinite number
    /// (other than one `+inf` weight); [`Error::MultipleInfiniteWeights`];
    /// [`Error::NegativeWeight`] or [`Error::ZeroWeights`] for bad weights.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let r = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.8).unwrap();
    /// let b = [Vec3::X, Vec3::Y, Vec3::new(0.0, 1.0, 1.0)];
    /// let a = b.map(|v| r * v);
    /// let fit = Quat::align_vectors(&a, &b, None).unwrap();
    /// assert!(fit.rotation.eq_rotation(r, 1e-15) && fit.rms < 1e-15);
    /// // One antiparallel pair: an exact half turn.
    /// let h = Quat::align_vectors(&[-Vec3::Z], &[Vec3::Z], None).unwrap();
    /// assert_eq!(h.rotation.w, 0.0);
    /// assert!((h.rotation * Vec3::<f64>::Z).max_abs_diff(-Vec3::Z) < 1e-16);
    /// ```
    pub fn align_vectors(
        a: &[Vec3<T>],
        b: &[Vec3<T>],
        weights: Option<&[T]>,
    ) -> Result<Alignment<T>, Error> {
        if let Some(p) = primary_index(a, b, weights)? {
            return align_with_primary_at(a, b, weights.unwrap_or(&[]), p);
        }
        let inv_max = check_inputs(a, b, weights)?;
        let rotation = wahba(a.len(), |i| (weight(weights, i, inv_max), a[i], b[i])).canonical();
        let matrix = *rotation.to_rotation_matrix().as_mat3();
        let (rssd, rms) = residuals(a, b, weights, inv_max, |v| matrix * v);
        Ok(Alignment {
            rotation,
            rms,
            rssd,
        })
    }
}

impl<T: Real> RigidTransform<T> {
    /// The rigid transform that best maps the points `b_i` onto the `a_i`:
    /// `X = (R, t) = argmin sum_i w_i |a_i - (R b_i + t)|^2` (Kabsch 1976, "A solution for the
    /// best rotation to relate two sets of vectors", Acta Cryst. A32, with weights).
    ///
    /// The weighted centroids `a0 = sum w_i a_i / sum w_i` and `b0` are removed, the rotation
    /// aligns the centred points ([`Quat::align_vectors`], with its documented degenerate
    /// cases), and `t = a0 - R b0`. One point pair gives the identity rotation and the
    /// translation `a - b`; two pairs (or collinear points) give the shortest-arc rotation
    /// between the lines.
    ///
    /// # Errors
    /// As [`Quat::align_vectors`].
    ///
    /// ```
    /// use versor::{Quat, RigidTransform, Vec3};
    /// let x = RigidTransform::new(Quat::from_rotation_y(0.5), Vec3::new(1.0, -2.0, 0.5));
    /// let b = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
    /// let a = b.map(|p| x * p);
    /// let fit = RigidTransform::align_points(&a, &b, None).unwrap();
    /// assert!(fit.transform.max_abs_diff(&x) < 1e-15 && fit.rms < 1e-15);
    /// ```
    pub fn align_points(
        a: &[Vec3<T>],
        b: &[Vec3<T>],
        weights: Option<&[T]>,
    ) -> Result<RigidAlignment<T>, Error> {
        let inv_max = check_inputs(a, b, weights)?;
        let (mut ca, mut cb, mut total) = (Vec3::ZERO, Vec3::ZERO, T::ZERO);
        for i in 0..a.len() {
            let w = weight(weights, i, inv_max);
            ca += a[i] * w;
            cb += b[i] * w;
            total += w;
        }
        let (ca, cb) = (ca / total, cb / total);
        let centred = |i| (weight(weights, i, inv_max), a[i] - ca, b[i] - cb);
        let rotation = wahba(a.len(), centred).canonical();
        let transform = RigidTransform::new(rotation, ca - rotation.rotate(cb));
        let (rssd, rms) = residuals(a, b, weights, inv_max, |p| transform.transform_point(p));
        Ok(RigidAlignment {
            transform,
            rms,
            rssd,
        })
    }
}

/// The index of the one `+inf` weight, if there is one.
///
/// # Errors
/// [`Error::MultipleInfiniteWeights`] for two or more; [`Error::LengthMismatch`] as
/// [`Quat::align_vectors`].
fn primary_index<T: Real>(
    a: &[Vec3<T>],
    b: &[Vec3<T>],
    weights: Option<&[T]>,
) -> Result<Option<usize>, Error> {
    let Some(w) = weights else { return Ok(None) };
    if w.len() != a.len() || a.len() != b.len() {
        return Err(Error::LengthMismatch);
    }
    let mut infinite = w
        .iter()
        .enumerate()
        .filter(|(_, x)| !x.is_finite() && **x > T::ZERO);
    match (infinite.next(), infinite.next()) {
        (None, _) => Ok(None),
        (Some((i, _)), None) => Ok(Some(i)),
        (Some(_), Some(_)) => Err(Error::MultipleInfiniteWeights),
    }
}

/// [`Quat::align_vectors`] with an infinite weight at index `p`: pair `p` is the primary one
/// and the others, with their weights, the secondary ones.
fn align_with_primary_at<T: Real>(
    a: &[Vec3<T>],
    b: &[Vec3<T>],
    weights: &[T],
    p: usize,
) -> Result<Alignment<T>, Error> {
    let others = |i: usize| i != p;
    let w = |i: usize| weights.get(i).copied().unwrap_or(T::ONE);
    align_constrained(a[p], b[p], a.len(), others, |i| (w(i), a[i], b[i]))
}

/// The align-constrain method (scipy's `_align_vectors_fixed`; Markley & Crassidis 2014,
/// "Fundamentals of Spacecraft Attitude Determination and Control", chapter 5; scipy's
/// docstring calls it align-constrain): the
/// shortest arc `q1` taking `b_p` to `a_p`, then the rotation by `phi` about `a_p` that best
/// aligns the secondary pairs, `phi = atan2(sum w_i (q1 b_i x a_i) . a_p, sum w_i (q1 b_i .
/// a_i - (q1 b_i . a_p)(a_i . a_p)))`. `pair(i)` for the `i < n` with `use_pair(i)`.
fn align_constrained<T: Real>(
    a_primary: Vec3<T>,
    b_primary: Vec3<T>,
    n: usize,
    use_pair: impl Fn(usize) -> bool,
    pair: impl Fn(usize) -> (T, Vec3<T>, Vec3<T>),
) -> Result<Alignment<T>, Error> {
    if !(a_primary.is_finite() && b_primary.is_finite()) {
        return Err(Error::NonFinite);
    }
    let (ua, ub) = (a_primary.try_normalize()?, b_primary.try_normalize()?);
    // Check the secondary pairs and find the scales that keep the sums in range.
    let (mut sa, mut sb, mut sw) = (T::ZERO, T::ZERO, T::ZERO);
    for i in (0..n).filter(|&i| use_pair(i)) {
        let (w, a, b) = pair(i);
        if !(w.is_finite() && a.is_finite() && b.is_finite()) {
            return Err(Error::NonFinite);
        }
        if w < T::ZERO {
            return Err(Error::NegativeWeight { index: i });
        }
        sa = sa.max(a.max_abs_element());
        sb = sb.max(b.max_abs_element());
        sw = sw.max(w);
    }
    let q1 = Quat::from_rotation_arc(ub, ua)?;
    let (mut sin_sum, mut cos_sum, mut size) = (T::ZERO, T::ZERO, T::ZERO);
    if sa > T::ZERO && sb > T::ZERO && sw > T::ZERO {
        let (ia, ib, iw) = (T::ONE / sa, T::ONE / sb, T::ONE / sw);
        for i in (0..n).filter(|&i| use_pair(i)) {
            let (w, a, b) = pair(i);
            let (w, a, c) = (w * iw, a * ia, q1.rotate(b * ib));
            sin_sum += w * c.cross(a).dot(ua);
            cos_sum += w * (c.dot(a) - c.dot(ua) * a.dot(ua));
            size += w * a.length() * c.length();
        }
    }
    // Secondary pairs along the primary axis (or none) fix nothing: both sums are rounding
    // noise, below 16 eps of sum w |a| |c|, and the shortest arc alone is returned.
    let informative = sin_sum.hypot(cos_sum) > T::from_f64(16.0) * T::EPSILON * size;
    let phi = if informative {
        sin_sum.atan2(cos_sum)
    } else {
        T::ZERO
    };
    let (s, c) = (phi * T::HALF).sin_cos();
    let rotation = (Quat::from_parts(ua * s, c) * q1).canonical();
    // Residuals of the secondary pairs (the primary's is zero by construction, as scipy).
    let (mut scale, mut total) = (T::ZERO, T::ZERO);
    for i in (0..n).filter(|&i| use_pair(i)) {
        let (w, a, b) = pair(i);
        scale = scale.max((a - rotation.rotate(b)).max_abs_element());
        total += w;
    }
    let (mut rssd, mut rms) = (T::ZERO, T::ZERO);
    if scale > T::ZERO && total > T::ZERO {
        let (inv, iw) = (T::ONE / scale, T::ONE / sw);
        let mut ssd = T::ZERO;
        for i in (0..n).filter(|&i| use_pair(i)) {
            let (w, a, b) = pair(i);
            ssd += w * iw * ((a - rotation.rotate(b)) * inv).length_squared();
        }
        rssd = scale * (ssd * sw).sqrt();
        rms = scale * (ssd / (total * iw)).sqrt();
    }
    Ok(Alignment {
        rotation,
        rms,
        rssd,
    })
}

impl<T: Real> Quat<T> {
    /// The rotation that maps `b_primary` exactly onto the direction of `a_primary` and,
    /// among those, best maps the secondary `b_i` onto the `a_i` (weights `w_i`): scipy's
    /// `align_vectors` with an infinite weight on the primary pair, the align-constrain
    /// method (Markley & Crassidis 2014, chapter 5).
    ///
    /// `R = R(a_p, phi) R1`, where `R1` is the shortest arc from `b_p` to `a_p`
    /// ([`Quat::from_rotation_arc`]: an exact half turn for antiparallel vectors) and
    ///
    /// ```text
    /// phi = atan2(sum w_i (c_i x a_i) . a_p, sum w_i (c_i . a_i - (c_i . a_p)(a_i . a_p))),
    /// c_i = R1 b_i   (a_p, b_p normalised)
    /// ```
    ///
    /// minimises `sum w_i |a_i - R b_i|^2` over the rotations about `a_p`. Without secondary
    /// pairs, or when they fix nothing (all along the primary axis, or zero: both sums below
    /// `16 eps sum w_i |a_i| |c_i|`), the shortest arc is returned. The
    /// lengths of the primary vectors do not matter; `rms` and `rssd` are those of the
    /// secondary pairs (0 without them), the primary's residual being zero by construction
    /// (scipy forces it to zero too, whatever the lengths).
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for a zero primary vector (scipy: "Cannot align zero length primary
    /// vectors"); [`Error::NonFinite`], [`Error::LengthMismatch`], [`Error::NegativeWeight`]
    /// as [`Quat::align_vectors`]. Zero weights for all secondary pairs are allowed.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let r = Quat::from_axis_angle(Vec3::new(1.0, -1.0, 2.0), 0.9).unwrap();
    /// let b = [Vec3::Y, Vec3::Z];
    /// let a = b.map(|v| r * v + Vec3::new(0.0, 0.01, 0.0)); // noisy secondaries
    /// let fit = Quat::align_vectors_primary(r * Vec3::X, Vec3::X, &a, &b, None).unwrap();
    /// assert!((fit.rotation * Vec3::X).max_abs_diff(r * Vec3::X) < 1e-15); // exact
    /// ```
    pub fn align_vectors_primary(
        a_primary: Vec3<T>,
        b_primary: Vec3<T>,
        a: &[Vec3<T>],
        b: &[Vec3<T>],
        weights: Option<&[T]>,
    ) -> Result<Alignment<T>, Error> {
        if a.len() != b.len() || weights.is_some_and(|w| w.len() != a.len()) {
            return Err(Error::LengthMismatch);
        }
        let w = |i: usize| weights.map_or(T::ONE, |w| w[i]);
        align_constrained(
            a_primary,
            b_primary,
            a.len(),
            |_| true,
            |i| (w(i), a[i], b[i]),
        )
    }

    /// [`Quat::align_vectors`] and scipy 1.17's sensitivity matrix
    /// (`align_vectors(..., return_sensitivity=True)`):
    ///
    /// ```text
    /// S = mean(w) / zeta (kappa I + B B^T),   B = sum_i w_i a_i b_i^T,
    /// zeta = (s1 + s2)(s2 + s3)(s3 + s1),     kappa = s1 s2 + s2 s3 + s3 s1
    /// ```
    ///
    /// with the singular values `s1 >= s2 >= s3` of `B` (`s3` negated when `det B < 0`),
    /// read here from the eigenvalues `l1 >= ... >= l4` of Davenport's `K` matrix:
    /// `s1 + s2 = (l1 - l4)/2`, `s2 + s3 = (l1 - l2)/2`, `s3 + s1 = (l1 - l3)/2`. As scipy's
    /// docstring says, `S` is proportional to the covariance of the rotation error (a small
    /// rotation vector in frame A) but is not the covariance itself: multiply it by the
    /// harmonic mean of the observations' variances, with weights inversely proportional to
    /// those variances (for equal weights and a common standard deviation `sigma`, by
    /// `sigma^2`).
    ///
    /// # Errors
    /// As [`Quat::align_vectors`], and [`Error::NoSensitivity`] for one pair, an infinite
    /// weight, or `zeta <= 0` (a rotation that is not unique, such as collinear vectors).
    pub fn align_vectors_with_sensitivity(
        a: &[Vec3<T>],
        b: &[Vec3<T>],
        weights: Option<&[T]>,
    ) -> Result<(Alignment<T>, Mat3<T>), Error> {
        if primary_index(a, b, weights)?.is_some() || a.len() == 1 {
            return Err(Error::NoSensitivity);
        }
        let fit = Self::align_vectors(a, b, weights)?;
        let inv_max = check_inputs(a, b, weights)?;
        let (mut sa, mut sb) = (T::ZERO, T::ZERO);
        for i in 0..a.len() {
            sa = sa.max(a[i].max_abs_element());
            sb = sb.max(b[i].max_abs_element());
        }
        if sa == T::ZERO || sb == T::ZERO {
            return Err(Error::NoSensitivity);
        }
        // B with the weights scaled by 1 / max w and the vectors by 1 / sa, 1 / sb; the
        // sensitivity then scales by 1 / (sa sb).
        let (ia, ib) = (T::ONE / sa, T::ONE / sb);
        let (mut m, mut total) = (Mat3::ZERO, T::ZERO);
        for i in 0..a.len() {
            let w = weight(weights, i, inv_max);
            m = m + Mat3::outer(a[i] * (w * ia), b[i] * ib);
            total += w;
        }
        let (values, _) = sym_eigen4(quat_k_matrix(&m));
        let mut l = values;
        l.sort_unstable_by(|x, y| y.partial_cmp(x).unwrap_or(core::cmp::Ordering::Equal));
        let (s12, s23, s31) = (
            (l[0] - l[3]) * T::HALF,
            (l[0] - l[1]) * T::HALF,
            (l[0] - l[2]) * T::HALF,
        );
        let zeta = s12 * s23 * s31;
        if zeta.is_nan() || zeta <= T::ZERO {
            return Err(Error::NoSensitivity);
        }
        let sum = (s12 + s23 + s31) * T::HALF;
        let (s1, s2, s3) = (sum - s23, sum - s31, sum - s12);
        let kappa = s1 * s2 + s2 * s3 + s3 * s1;
        let mean = total / T::from_f64(a.len() as f64);
        let s = (Mat3::IDENTITY * kappa + m * m.transpose()) * (mean / zeta * ia * ib);
        if !s.is_finite() {
            return Err(Error::NoSensitivity);
        }
        Ok((fit, s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn antiparallel_single_pair_is_a_half_turn() {
        for (a, b) in [
            (Vec3::X, -Vec3::X),
            (Vec3::new(1.0, 2.0, 3.0f64), Vec3::new(-2.0, -4.0, -6.0)),
        ] {
            let fit = Quat::align_vectors(&[a], &[b], Some(&[2.5])).unwrap();
            assert_eq!(fit.rotation.w, 0.0, "{a:?}");
            let r = fit.rotation.rotate(b.normalize());
            assert!(r.max_abs_diff(a.normalize()) < 8.0 * f64::EPSILON, "{r:?}");
        }
    }

    #[test]
    fn named_errors() {
        let v = [Vec3::<f64>::X];
        assert_eq!(
            Quat::align_vectors(&v, &[], None).unwrap_err(),
            Error::LengthMismatch
        );
        assert_eq!(
            Quat::<f64>::align_vectors(&[], &[], None).unwrap_err(),
            Error::EmptyInput
        );
        assert_eq!(
            Quat::align_vectors(&[Vec3::new(f64::NAN, 0.0, 0.0)], &v, None).unwrap_err(),
            Error::NonFinite
        );
        assert_eq!(
            Quat::align_vectors(&v, &v, Some(&[0.0])).unwrap_err(),
            Error::ZeroWeights
        );
    }

    #[test]
    fn rank_one_with_parallel_a_only_is_the_shortest_arc() {
        // All a_i along (1, 1, 1), the b_i not parallel: B = u v^T with v = (1, 1, 1) / sqrt 3
        // as well, so the identity is optimal (scipy's answer too).
        let a = [Vec3::splat(1.0f64); 3];
        let fit = Quat::align_vectors(&a, &[Vec3::X, Vec3::Y, Vec3::Z], None).unwrap();
        assert!(
            fit.rotation.angle_to(Quat::IDENTITY) < 4.0 * f64::EPSILON,
            "{fit:?}"
        );
        let b = [Vec3::X, Vec3::Y];
        let fit = Quat::align_vectors(&[Vec3::Z, Vec3::Z * 2.0], &b, None).unwrap();
        let v = Vec3::new(1.0, 2.0, 0.0).normalize(); // B = Z (X + 2 Y)^T
        assert!(
            (fit.rotation * v).max_abs_diff(Vec3::Z) < 4.0 * f64::EPSILON,
            "{fit:?}"
        );
    }

    #[test]
    fn mirror_symmetric_data_gives_one_of_the_minimisers() {
        // B = diag(1, 1, -1): s2 + s3 sign(det B) = 0, max tr(B^T R) = 1 on a whole family
        // (the identity, half turns about axes in the xy-plane, ...), so rssd^2 = 6 - 2 = 4.
        // Also rotated, so that the flat direction is not a coordinate axis.
        let r = Quat::from_axis_angle(Vec3::new(0.3, -0.5, 0.8), 1.1).unwrap();
        for turn in [Quat::IDENTITY, r] {
            let b = [Vec3::X, Vec3::Y, -Vec3::Z];
            let a = [Vec3::X, Vec3::Y, Vec3::Z].map(|v| turn * v);
            let fit = Quat::align_vectors(&a, &b, None).unwrap();
            assert!((fit.rssd - 2.0f64).abs() < 1e-14, "{fit:?}");
        }
    }

    #[test]
    fn zero_data_gives_identity() {
        let z = [Vec3::<f64>::ZERO; 3];
        let fit = Quat::align_vectors(&z, &z, None).unwrap();
        assert_eq!(fit.rotation, Quat::IDENTITY);
        assert_eq!(fit.rms, 0.0);
        let one = RigidTransform::align_points(&[Vec3::X], &[Vec3::Y], None).unwrap();
        assert_eq!(one.transform.rotation, Quat::IDENTITY);
        assert_eq!(one.transform.translation, Vec3::new(1.0, -1.0, 0.0));
    }
}
