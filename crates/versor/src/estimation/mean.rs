//! Means of rotations: the chordal L2 mean ([`Quat::chordal_mean`], Markley et al. 2007) and the
//! geodesic (Karcher) mean ([`Quat::karcher_mean`]) with its convergence report
//! ([`KarcherMean`]).

use crate::linear::eigen::top_eigenvector4;
use crate::{Error, Quat, Real, Vec3};

/// Checks optional weights against `n` items and returns the largest weight (1 without
/// weights), used to scale them into [0, 1].
///
/// # Errors
/// [`Error::LengthMismatch`], [`Error::NonFinite`], [`Error::NegativeWeight`] (first negative
/// index) or [`Error::ZeroWeights`] (all zero).
pub(crate) fn check_weights<T: Real>(n: usize, weights: Option<&[T]>) -> Result<T, Error> {
    let Some(w) = weights else {
        return Ok(T::ONE);
    };
    if w.len() != n {
        return Err(Error::LengthMismatch);
    }
    let mut max = T::ZERO;
    for (index, &x) in w.iter().enumerate() {
        if !x.is_finite() {
            return Err(Error::NonFinite);
        }
        if x < T::ZERO {
            return Err(Error::NegativeWeight { index });
        }
        max = max.max(x);
    }
    if max == T::ZERO {
        return Err(Error::ZeroWeights);
    }
    Ok(max)
}

/// Weight `i`, scaled by `1 / max` (1 without weights).
#[inline]
pub(crate) fn weight<T: Real>(weights: Option<&[T]>, i: usize, inv_max: T) -> T {
    weights.map_or(T::ONE, |w| w[i] * inv_max)
}

/// Rotations per block of the chordal mean's sum `M = sum_i w_i q_i q_i^T`: each block is
/// summed in order and the block sums are added in order, so that the parallel version
/// (`Quat::par_chordal_mean`, feature `rayon`) gives the same bits. Blocked summation also
/// bounds the rounding error by about `(n / B + B) eps` instead of `n eps`.
pub(crate) const CHORDAL_BLOCK: usize = 1 << 14;

/// The checks of [`Quat::chordal_mean`] (empty input, the weights) and the scale `1 / max`
/// of the weights.
pub(crate) fn chordal_check<T: Real>(
    rotations: &[Quat<T>],
    weights: Option<&[T]>,
) -> Result<T, Error> {
    if rotations.is_empty() {
        return Err(Error::EmptyInput);
    }
    Ok(T::ONE / check_weights(rotations.len(), weights)?)
}

/// The upper triangle of `sum_i w_i a_i a_i^T` over block `block` (of [`CHORDAL_BLOCK`]
/// rotations) of `rotations`, the `a_i` normalised and the weights scaled by `inv_max`.
///
/// # Errors
/// [`Error::ZeroNorm`] or [`Error::NonFinite`] for the first bad rotation of the block.
pub(crate) fn chordal_block_sum<T: Real>(
    rotations: &[Quat<T>],
    weights: Option<&[T]>,
    inv_max: T,
    block: usize,
) -> Result<[[T; 4]; 4], Error> {
    let start = block * CHORDAL_BLOCK;
    let end = (start + CHORDAL_BLOCK).min(rotations.len());
    let mut m = [[T::ZERO; 4]; 4];
    for (i, q) in rotations.iter().enumerate().take(end).skip(start) {
        let a = q.try_normalize()?.to_array();
        let w = weight(weights, i, inv_max);
        for r in 0..4 {
            for c in r..4 {
                m[r][c] += w * a[r] * a[c];
            }
        }
    }
    Ok(m)
}

/// `m += b` for the upper triangles of two block sums.
pub(crate) fn chordal_add<T: Real>(m: &mut [[T; 4]; 4], b: &[[T; 4]; 4]) {
    for r in 0..4 {
        for c in r..4 {
            m[r][c] += b[r][c];
        }
    }
}

/// The chordal mean from the upper triangle of `M`: its top eigenvector, normalised and
/// canonical.
pub(crate) fn chordal_finish<T: Real>(mut m: [[T; 4]; 4]) -> Result<Quat<T>, Error> {
    for r in 0..4 {
        for c in 0..r {
            m[r][c] = m[c][r];
        }
    }
    let (v, _) = top_eigenvector4(m);
    Ok(Quat::from_array(v).try_normalize()?.canonical())
}

/// Options of [`Quat::karcher_mean`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KarcherOptions<T> {
    /// The largest number of iterations (default 100).
    pub max_iterations: usize,
    /// Stop when the update step is at most this many radians (default `1e-12` in f64,
    /// `100 eps = 1.2e-5` in f32).
    pub tolerance: T,
}

impl<T: Real> Default for KarcherOptions<T> {
    fn default() -> Self {
        Self {
            max_iterations: 100,
            tolerance: T::from_f64(1e-12).max(T::from_f64(100.0) * T::EPSILON),
        }
    }
}

/// The result of [`Quat::karcher_mean`]: the mean and how the iteration ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KarcherMean<T> {
    /// The mean rotation (unit, canonical: `w >= 0`).
    pub mean: Quat<T>,
    /// The number of update steps taken (0 if the start was already stationary).
    pub iterations: usize,
    /// Whether the last step was within the tolerance. When false, `mean` is the last iterate.
    pub converged: bool,
    /// The size (radians) of the last step computed at `mean`: at most the tolerance when
    /// `converged`, the step that was not taken when the iteration cap was hit.
    pub last_step: T,
}

impl<T: Real> Quat<T> {
    /// The weighted chordal L2 mean of rotations, as scipy's `Rotation.mean`: the rotation `R`
    /// minimising `sum_i w_i |R - R_i|_F^2` (Frobenius distance of the rotation matrices).
    ///
    /// Markley, Cheng, Crassidis & Oshman 2007, "Averaging quaternions" (J. Guidance, Control,
    /// and Dynamics 30(4), 1193-1197): the minimiser is the unit eigenvector of the largest
    /// eigenvalue of `M = sum_i w_i q_i q_i^T` (4x4), which does not depend on the signs of
    /// the `q_i`. The inputs are normalised; the weights are scaled by their maximum (so any
    /// finite scale works without overflow); `M` is summed in blocks of 16384 rotations (the
    /// block sums added in order); the eigenvector comes from a cyclic Jacobi
    /// iteration (accurate to a few ulps when the top eigenvalue is well separated). Without
    /// weights every rotation has weight 1.
    ///
    /// Edge cases: a single rotation returns itself (canonical). When the top eigenvalue is
    /// repeated the mean is not unique (for instance two rotations half a turn apart with equal
    /// weights); one of the minimisers is returned. The result is canonical (`w >= 0`).
    ///
    /// # Errors
    /// [`Error::EmptyInput`] without rotations; [`Error::LengthMismatch`] if `weights` has
    /// another length; [`Error::NonFinite`] for a NaN or infinite number;
    /// [`Error::ZeroNorm`] for a zero quaternion; [`Error::NegativeWeight`] for a negative
    /// weight; [`Error::ZeroWeights`] if every weight is zero.
    ///
    /// ```
    /// use versor::Quat;
    /// let q = [Quat::from_rotation_z(0.1f64), Quat::from_rotation_z(0.3)];
    /// let m = Quat::chordal_mean(&q, None).unwrap();
    /// assert!(m.eq_rotation(Quat::from_rotation_z(0.2), 1e-15));
    /// let w = Quat::chordal_mean(&q, Some(&[1.0, 0.0])).unwrap();
    /// assert!(w.eq_rotation(q[0], 1e-15));
    /// ```
    pub fn chordal_mean(rotations: &[Self], weights: Option<&[T]>) -> Result<Self, Error> {
        let inv_max = chordal_check(rotations, weights)?;
        let mut m = [[T::ZERO; 4]; 4];
        for block in 0..rotations.len().div_ceil(CHORDAL_BLOCK) {
            chordal_add(
                &mut m,
                &chordal_block_sum(rotations, weights, inv_max, block)?,
            );
        }
        chordal_finish(m)
    }

    /// The weighted geodesic (Karcher, or Riemannian L2) mean: the rotation `R` minimising
    /// `sum_i w_i |R_i (-) R|^2`, the sum of squared rotation angles from `R` to the `R_i`.
    ///
    /// Gradient descent on SO(3): the fixed-point iteration for the Riemannian centre of mass
    /// (Karcher 1977, Comm. Pure Appl. Math. 30; Manton 2004, "A globally convergent numerical
    /// algorithm for computing the centre of mass on compact Lie groups", ICARCV; surveyed in
    /// Hartley, Trumpf, Dai & Li 2013, "Rotation averaging", IJCV 103),
    /// written with the right plus and minus of Sola et al. 2018 (arXiv:1812.01537v4, eqs.
    /// 25-26): starting from the [`chordal_mean`](Self::chordal_mean),
    /// `R <- R (+) (sum_i w_i (R_i (-) R) / sum_i w_i)` until the step is at most
    /// `options.tolerance` radians or `options.max_iterations` steps were taken. The result
    /// says how it ended ([`KarcherMean`]); a run that hit the iteration cap is reported, not
    /// an error.
    ///
    /// The geodesic mean is unique and the iteration converges when the rotations lie within a
    /// geodesic ball of radius `pi / 2` (Hartley et al. 2013); for widely spread rotations it can
    /// stop at a local minimum or cycle (then `converged` is false). Each `R_i (-) R` is the
    /// logarithm with `|.| <= pi`; at exactly a half turn its sign is that of [`Quat::log`].
    ///
    /// # Errors
    /// As [`chordal_mean`](Self::chordal_mean), and [`Error::NonFinite`] for a NaN tolerance.
    ///
    /// ```
    /// use versor::{KarcherOptions, Quat};
    /// let q = [Quat::from_rotation_x(0.2f64), Quat::from_rotation_x(0.6), Quat::from_rotation_x(1.0)];
    /// let m = Quat::karcher_mean(&q, None, KarcherOptions::default()).unwrap();
    /// assert!(m.converged);
    /// assert!(m.mean.eq_rotation(Quat::from_rotation_x(0.6), 1e-15));
    /// ```
    pub fn karcher_mean(
        rotations: &[Self],
        weights: Option<&[T]>,
        options: KarcherOptions<T>,
    ) -> Result<KarcherMean<T>, Error> {
        if options.tolerance.is_nan() {
            return Err(Error::NonFinite);
        }
        let mut mean = Self::chordal_mean(rotations, weights)?;
        // chordal_mean has validated everything; the weights' maximum is positive.
        let inv_max = T::ONE / check_weights(rotations.len(), weights)?;
        let mut total = T::ZERO;
        for i in 0..rotations.len() {
            total += weight(weights, i, inv_max);
        }
        let mut report = KarcherMean {
            mean,
            iterations: 0,
            converged: false,
            last_step: T::ZERO,
        };
        for it in 0..=options.max_iterations {
            let mut g = Vec3::ZERO;
            for (i, q) in rotations.iter().enumerate() {
                let w = weight(weights, i, inv_max);
                if w != T::ZERO {
                    g += q.normalize().minus(mean) * w;
                }
            }
            let step = g / total;
            let size = step.length();
            report.last_step = size;
            report.iterations = it;
            if size <= options.tolerance {
                report.converged = true;
                break;
            }
            if it == options.max_iterations {
                break;
            }
            mean = mean.plus(step);
        }
        report.mean = mean.canonical();
        Ok(report)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn named_errors() {
        let q = [Quat::<f64>::IDENTITY, Quat::from_rotation_x(1.0)];
        assert_eq!(Quat::<f64>::chordal_mean(&[], None), Err(Error::EmptyInput));
        assert_eq!(
            Quat::chordal_mean(&q, Some(&[1.0])),
            Err(Error::LengthMismatch)
        );
        assert_eq!(
            Quat::chordal_mean(&q, Some(&[1.0, -1.0])),
            Err(Error::NegativeWeight { index: 1 })
        );
        assert_eq!(
            Quat::chordal_mean(&q, Some(&[0.0, 0.0])),
            Err(Error::ZeroWeights)
        );
        assert_eq!(
            Quat::chordal_mean(&q, Some(&[1.0, f64::NAN])),
            Err(Error::NonFinite)
        );
        assert_eq!(
            Quat::chordal_mean(&[Quat::new(0.0, 0.0, 0.0, 0.0)], None),
            Err(Error::ZeroNorm)
        );
    }

    #[test]
    fn karcher_reports_iteration_cap() {
        let q = [Quat::from_rotation_x(0.1f64), Quat::from_rotation_y(1.2)];
        let opts = KarcherOptions {
            max_iterations: 0,
            tolerance: 0.0,
        };
        let m = Quat::karcher_mean(&q, None, opts).unwrap();
        assert!(!m.converged);
        assert_eq!(m.iterations, 0);
        assert!(m.last_step > 0.0);
    }
}
