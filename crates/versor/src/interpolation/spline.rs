//! [`RotationSpline`]: a C2 cubic spline in rotation-vector coordinates, equivalent to scipy's
//! `RotationSpline`.

use alloc::vec::Vec;

use crate::kernels::trig::poly::horner;
use crate::{Error, KeyframeTrack, Mat3, Motion, Quat, Real, RotationVector, Vec3};

/// Below this rotation angle the coefficients of the acceleration's quadratic term use their
/// Taylor series (to `x^6`, truncation below `1e-15` relative); above it, the closed forms,
/// whose cancellation error is at most `eps / x^4` (2e-12 relative at the threshold, in terms
/// that are themselves `O(x^2)`-small there).
const SERIES_BELOW: f64 = 0.1;

/// Largest number of fixed-point iterations for the angular rates at the knots, and their
/// relative tolerance. scipy stops after `MAX_ITER = 10` passes at `TOL = 1e-9`; on keyframes
/// with large turns that is before convergence, and its angular acceleration then jumps at the
/// knots (by 0.046 rad/s^2 on a track in our tests). We iterate on to a tighter tolerance, so
/// the result is C2 to rounding, and equal to scipy's wherever scipy's iteration converged.
const MAX_ITER: usize = 200;
const TOL: f64 = 1e-13;

/// An interpolating C2 spline through keyframes: continuous angular velocity *and* angular
/// acceleration, built exactly as scipy's `RotationSpline` (scipy 1.17,
/// `scipy/spatial/transform/_rotation_spline.py`, after Kozlov's note "Smooth attitude
/// interpolation" referenced there).
///
/// On segment `i` the rotation is `q_i exp(theta(s))` with `s = t - t_i` and `theta` a cubic
/// polynomial in rotation-vector coordinates, `theta(0) = 0`, `theta(dt_i) = log(q_i^-1 q_i+1)`.
/// Its end slopes come from the angular rates `w_k` at the knots: `theta'(0) = w_i`,
/// `theta'(dt_i) = J_r^-1(theta_i) w_i+1` (`J_r` the right Jacobian of SO(3)). The interior
/// rates solve the block-tridiagonal system that makes the angular acceleration continuous,
///
/// ```text
/// 2 J_r(th_k-1) w_k-1 / dt_k-1 + 4 (1/dt_k-1 + 1/dt_k) w_k + 2 J_r^-1(th_k) w_k+1 / dt_k
///     = 6 th_k-1 / dt_k-1^2 + 6 th_k / dt_k^2 - N(th_k-1, theta'_end,k-1)
/// ```
///
/// (`N` the quadratic term of the angular acceleration), by scipy's fixed-point iteration
/// (the matrix, the same for every pass, factored once by block Thomas elimination; each pass
/// then costs two substitutions), run to convergence: up to 200 passes to a relative change of
/// 1e-13, where scipy stops after 10 passes at 1e-9 and, on keyframes with large turns, leaves
/// the acceleration discontinuous at the knots.
/// [`converged`](Self::converged) reports whether the iteration converged. The end rates
/// are fixed to the average rates of the first and last segments, as scipy does. Two keys give
/// slerp.
///
/// Angular rates are in the body frame (`R^T dR/dt`), which is what scipy's
/// `RotationSpline(t, 1)` returns; [`Motion`] also gives them in the world frame.
///
/// ```
/// use versor::{KeyframeTrack, Quat, RotationSpline};
/// let keys = vec![Quat::IDENTITY, Quat::from_rotation_x(1.0), Quat::from_rotation_y(1.0)];
/// let s = RotationSpline::new(KeyframeTrack::new(vec![0.0, 1.0, 3.0], keys).unwrap()).unwrap();
/// assert!(s.eval(1.0).unwrap().eq_rotation(Quat::from_rotation_x(1.0), 1e-15));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RotationSpline<T> {
    track: KeyframeTrack<T>,
    /// Per segment: `theta(s) = c[0] s^3 + c[1] s^2 + c[2] s`.
    coeffs: Vec<[Vec3<T>; 3]>,
    /// Fixed-point passes used, and whether they converged.
    iterations: usize,
    converged: bool,
}

/// `x^2`-series or closed form, by the threshold.
fn small<T: Real>(x: T) -> bool {
    x < T::from_f64(SERIES_BELOW)
}

/// `c[0] + c[1] x2 + c[2] x2^2 + c[3] x2^3` by Horner's rule ([`horner`]), the coefficients
/// rounded to `T`.
fn poly<T: Real>(x2: T, c: [f64; 4]) -> T {
    horner(x2, c.map(T::from_f64))
}

/// `J_r(v)`: rotation-vector rate to body angular rate ([`RotationVector::right_jacobian`]).
fn right_jacobian<T: Real>(v: Vec3<T>) -> Mat3<T> {
    RotationVector::new(v).right_jacobian()
}

/// `J_r^-1(v)`: body angular rate to rotation-vector rate
/// ([`RotationVector::right_jacobian_inverse`]).
fn right_jacobian_inv<T: Real>(v: Vec3<T>) -> Mat3<T> {
    RotationVector::new(v).right_jacobian_inverse()
}

/// The relative rotation `a^-1 b = a* b` of unit quaternions, with its vector part grouped as
/// `(a_w b_v - b_w a_v) - a_v x b_v`: each bracket is a difference of identical products when
/// `a = b`, so equal keys give a vector part of exactly zero (and a segment at rest, with rates
/// exactly zero), where the Hamilton product's left-to-right sum leaves about `eps`.
fn relative<T: Real>(a: Quat<T>, b: Quat<T>) -> Quat<T> {
    let (av, bv) = (a.vector(), b.vector());
    let v = (bv * a.w - av * b.w) - av.cross(bv);
    Quat::from_parts(v, a.w * b.w + av.dot(bv))
}

/// The quadratic term of the body angular acceleration of `exp(theta)`:
/// `alpha = J_r(theta) theta'' + N(theta, theta')` with
/// `N = (th . th') (n1 (th x th') + n2 (th x (th x th'))) + k2 (th' x (th x th'))`,
/// `n1 = (2 - 2 cos x - x sin x) / x^4`, `n2 = (3 sin x - x cos x - 2x) / x^5`.
fn accel_term<T: Real>(th: Vec3<T>, dth: Vec3<T>) -> Vec3<T> {
    AccelCoefficients::new(th).term(th, dth)
}

/// Above this turn `|theta|` (radians) the motion of a segment's cubic is evaluated by
/// [`LargeTurn`]: `|theta|^4` and `|theta|^5` in [`accel_term`]'s coefficients overflow from
/// about `1e9` in `f32` (`1e61` in `f64`), and `|theta|^2` in the Jacobian from `2e19` (`1e154`).
const LARGE_TURN: f64 = 1048576.0; // 2^20

/// `J_r(theta) w` and [`accel_term`] for a turn `theta` beyond [`LARGE_TURN`] (an ill-scaled
/// track's long segment, or far extrapolation), on the unit axis `n = theta / x`, `x =
/// |theta|`: the same formulas with the powers of `x` folded into bounded coefficients,
///
/// ```text
/// J_r w = w - ((1 - cos x) / x) (n x w) + ((x - sin x) / x) n x (n x w)
/// N     = (n . w) ((x^2 n1) (n x w) + (x^3 n2) n x (n x w)) + (x k2) w x (n x w)
/// x^2 n1 = (2 - 2 cos x - x sin x) / x^2,  x^3 n2 = (3 sin x - x cos x - 2x) / x^2,
/// x k2 = (x - sin x) / x^2
/// ```
///
/// so that nothing overflows before the rates themselves do.
struct LargeTurn<T> {
    n: Vec3<T>,
    /// `(1 - cos x) / x` and `(x - sin x) / x` of the Jacobian.
    jb: T,
    jc: T,
    /// `x^2 n1`, `x^3 n2`, `x k2` of the acceleration's quadratic term.
    a1: T,
    a2: T,
    a3: T,
}

impl<T: Real> LargeTurn<T> {
    fn new(th: Vec3<T>) -> Self {
        let x = th.length();
        let (s, c) = x.sin_cos();
        let two = T::TWO;
        Self {
            n: th / x,
            jb: (T::ONE - c) / x,
            jc: (x - s) / x,
            a1: (two - two * c - x * s) / (x * x),
            a2: (T::from_f64(3.0) * s - x * c - two * x) / (x * x),
            a3: (x - s) / (x * x),
        }
    }

    fn right_jacobian_times(&self, w: Vec3<T>) -> Vec3<T> {
        let nw = self.n.cross(w);
        w - nw * self.jb + self.n.cross(nw) * self.jc
    }

    fn accel_term(&self, w: Vec3<T>) -> Vec3<T> {
        let nw = self.n.cross(w);
        (nw * self.a1 + self.n.cross(nw) * self.a2) * self.n.dot(w) + w.cross(nw) * self.a3
    }
}

/// The coefficients `n1`, `n2`, `k2` of [`accel_term`] for one `theta`, which the fit's
/// fixed-point iteration reuses for every pass (its `theta_k` do not change).
#[derive(Clone, Copy, Debug)]
struct AccelCoefficients<T> {
    n1: T,
    n2: T,
    k2: T,
}

impl<T: Real> AccelCoefficients<T> {
    fn new(th: Vec3<T>) -> Self {
        let x = th.length();
        let x2 = x * x;
        let (n1, n2, k2) = if small(x) {
            (
                poly(
                    x2,
                    [1.0 / 12.0, -1.0 / 180.0, 1.0 / 6720.0, -1.0 / 453600.0],
                ),
                poly(
                    x2,
                    [-1.0 / 60.0, 1.0 / 1260.0, -1.0 / 60480.0, 1.0 / 4989600.0],
                ),
                poly(x2, [1.0 / 6.0, -1.0 / 120.0, 1.0 / 5040.0, -1.0 / 362880.0]),
            )
        } else {
            let (s, c) = x.sin_cos();
            (
                (T::TWO - T::TWO * c - x * s) / (x2 * x2),
                (T::from_f64(3.0) * s - x * c - T::TWO * x) / (x2 * x2 * x),
                (x - s) / (x2 * x),
            )
        };
        Self { n1, n2, k2 }
    }

    /// `N(th, dth)` for the `th` these coefficients were made from.
    fn term(&self, th: Vec3<T>, dth: Vec3<T>) -> Vec3<T> {
        let dp = th.dot(dth);
        let cp = th.cross(dth);
        (cp * self.n1 + th.cross(cp) * self.n2) * dp + dth.cross(cp) * self.k2
    }
}

impl<T: Real> RotationSpline<T> {
    /// Fits the spline to the keyframes.
    ///
    /// # Errors
    /// [`Error::Singular`] if the linear system for the knot rates is singular (it is not for
    /// any keyframes we know of; the check guards against overflow on absurd time spacing), or
    /// if a gap `h` between consecutive key times has a cube `h^3` (the denominator of the
    /// segment's cubic) that overflows or is subnormal: in `f64` gaps beyond about `5e102` or
    /// below about `3e-103`, where the cubic's coefficients or its powers of the local time
    /// would not be finite; and if the fixed-point iteration for the rates diverges to a
    /// non-finite rate or the cubics' coefficients overflow (a half turn across a gap many
    /// orders of magnitude shorter than its neighbour's: times `-1, 6e-99, 2e-182, 0.5` about
    /// a half turn in the short gap).
    pub fn new(track: KeyframeTrack<T>) -> Result<Self, Error> {
        let q = track.rotations();
        let times = track.times();
        let n = q.len();
        if n == 1 {
            return Ok(Self {
                track,
                coeffs: Vec::new(),
                iterations: 0,
                converged: true,
            });
        }
        let m = n - 1;
        let dt: Vec<T> = (0..m).map(|k| times[k + 1] - times[k]).collect();
        if dt
            .iter()
            .any(|&h| !((h * h * h).is_finite() && h * h * h >= T::MIN_POSITIVE))
        {
            return Err(Error::Singular);
        }
        let th: Vec<Vec3<T>> = (0..m)
            .map(|k| RotationVector::from_quat(relative(q[k], q[k + 1])).r)
            .collect();
        // rates[k]: the angular rate at the *end* of segment k (knot k + 1); the first knot's
        // rate is fixed separately.
        let mut rates: Vec<Vec3<T>> = (0..m).map(|k| th[k] / dt[k]).collect();
        let first = rates[0];
        let jinv: Vec<Mat3<T>> = th.iter().map(|&v| right_jacobian_inv(v)).collect();
        let mut iterations = 0;
        let mut converged = true;
        if n > 2 {
            converged = false;
            let jr: Vec<Mat3<T>> = th.iter().map(|&v| right_jacobian(v)).collect();
            let unknowns = n - 2;
            let six = T::from_f64(6.0);
            let four = T::from_f64(4.0);
            let mut b0: Vec<Vec3<T>> = (0..unknowns)
                .map(|j| {
                    th[j] * (six / (dt[j] * dt[j])) + th[j + 1] * (six / (dt[j + 1] * dt[j + 1]))
                })
                .collect();
            b0[0] -= (jr[0] * first) * (T::TWO / dt[0]);
            let last = rates[m - 1];
            b0[unknowns - 1] -= (jinv[m - 1] * last) * (T::TWO / dt[m - 1]);
            let diag: Vec<T> = (0..unknowns)
                .map(|j| four * (T::ONE / dt[j] + T::ONE / dt[j + 1]))
                .collect();
            // Row j: sub-diagonal 2 J_r(th_j) / dt_j (j >= 1), super-diagonal
            // 2 J_r^-1(th_j+1) / dt_j+1 (j + 1 < unknowns). The matrix is the same for every
            // pass, so it is factored once.
            let sub: Vec<Mat3<T>> = (0..unknowns).map(|j| jr[j] * (T::TWO / dt[j])).collect();
            let sup: Vec<Mat3<T>> = (0..unknowns)
                .map(|j| jinv[j + 1] * (T::TWO / dt[j + 1]))
                .collect();
            let system = BlockTridiagonal::factor(sub, &diag, &sup)?;
            let accel: Vec<AccelCoefficients<T>> = th[..unknowns]
                .iter()
                .map(|&v| AccelCoefficients::new(v))
                .collect();
            // The relative tolerance cannot be finer than the precision.
            let rel = T::from_f64(TOL).max(T::EPSILON * T::from_f64(64.0));
            let mut x: Vec<Vec3<T>> = alloc::vec![Vec3::ZERO; unknowns];
            for _ in 0..MAX_ITER {
                iterations += 1;
                for j in 0..unknowns {
                    x[j] = b0[j] - accel[j].term(th[j], jinv[j] * rates[j]);
                }
                system.solve(&mut x);
                if !x.iter().all(|v| v.is_finite()) {
                    // The iteration diverged (a half turn across a gap many orders of magnitude
                    // shorter than its neighbour's, where the quadratic term outgrows the
                    // linear ones). Its finite passes are no answer either: their rates are so
                    // large that the cubics lose the keys to rounding.
                    return Err(Error::Singular);
                }
                let mut done = true;
                for j in 0..unknowns {
                    let d = (x[j] - rates[j]).abs();
                    let lim = (x[j].abs() + Vec3::splat(T::ONE)) * rel;
                    if !(d.x <= lim.x && d.y <= lim.y && d.z <= lim.z) {
                        done = false;
                    }
                    rates[j] = x[j];
                }
                if done {
                    converged = true;
                    break;
                }
            }
        }
        let coeffs = (0..m)
            .map(|k| {
                let start = if k == 0 { first } else { rates[k - 1] };
                let end_dot = jinv[k] * rates[k];
                let h = dt[k];
                let three = T::from_f64(3.0);
                let c0 = (th[k] * -T::TWO + start * h + end_dot * h) / (h * h * h);
                let c1 = (th[k] * three - start * (T::TWO * h) - end_dot * h) / (h * h);
                [c0, c1, start]
            })
            .collect::<Vec<[Vec3<T>; 3]>>();
        if !coeffs.iter().flatten().all(|c| c.is_finite()) {
            return Err(Error::Singular);
        }
        Ok(Self {
            track,
            coeffs,
            iterations,
            converged,
        })
    }

    /// Whether the fixed-point iteration for the knot rates converged (within 200 passes); if
    /// not, the angular acceleration may jump slightly at the knots (an iteration that diverges
    /// is refused by [`new`](Self::new)). Always true for two keys.
    #[inline]
    pub fn converged(&self) -> bool {
        self.converged
    }

    /// How many fixed-point passes the fit took (0 for one or two keys).
    #[inline]
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// The keyframes.
    #[inline]
    pub fn track(&self) -> &KeyframeTrack<T> {
        &self.track
    }

    /// The rotation at time `t` (exactly the keyframe at a key time, up to rounding).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] outside the keys' times, [`Error::NonFinite`] for a non-finite `t`.
    pub fn eval(&self, t: T) -> Result<Quat<T>, Error> {
        Ok(self.motion(t)?.rotation)
    }

    /// The rotation with its angular velocity and acceleration at time `t` (analytic:
    /// `omega_body = J_r(theta) theta'`, `alpha_body = J_r(theta) theta'' + N(theta, theta')`).
    ///
    /// The spline is C2, so a fast turn in a short gap sets fast rates at its knots, and they
    /// carry into the neighbouring segments: the overflow of the rates that [`Motion`]
    /// documents for keys closer than about `1 / sqrt(T::MAX)` can show there too. A long
    /// neighbour's cubic then turns by about `(long / short)` radians (evaluated on its unit
    /// axis beyond `2^20` radians, so nothing else overflows), and reproduces its end key
    /// only to about `eps` times that turn.
    ///
    /// # Errors
    /// As [`eval`](Self::eval).
    pub fn motion(&self, t: T) -> Result<Motion<T>, Error> {
        self.track
            .on_segments(t, Motion::at_rest, |i, _| self.motion_on_segment(i, t))
    }

    /// The rotation at time `t` with the given [`Extrapolation`] outside the keys' times
    /// ([`Extrapolation::Error`] is [`eval`](Self::eval)).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `t`; [`Error::OutOfRange`] outside the keys with
    /// [`Extrapolation::Error`], and with [`Extrapolation::Continue`] so far outside that the
    /// continued cubic or its rates overflow (a coefficient times the cube of the time past
    /// the segment's start beyond the type's range: an `f32` spline over seconds at `8e17`).
    pub fn eval_with(&self, t: T, mode: Extrapolation) -> Result<Quat<T>, Error> {
        Ok(self.motion_with(t, mode)?.rotation)
    }

    /// The rotation, angular velocity and acceleration at time `t` with the given
    /// [`Extrapolation`] outside the keys' times. With [`Extrapolation::Continue`] the first
    /// and last segments' cubic polynomials `theta(s)` are continued beyond their ends, as
    /// scipy's `RotationSpline` does (its `PPoly` extrapolates): before the first key
    /// `q_0 exp(theta_0(t - t_0))` with `t - t_0 < 0`, after the last `q_n-2 exp(theta_n-2(t -
    /// t_n-2))`. A one-key spline stays at rest.
    ///
    /// The body-frame rates [`Motion::angular_velocity_body`] and
    /// [`Motion::angular_acceleration_body`] are scipy's `spline(t, 1)` and `spline(t, 2)`
    /// (its rotation is `r_k exp(r(t))`, so its rates are in the body frame); the world-frame
    /// ones, which the command line prints, are [`Motion::angular_velocity`] and
    /// [`Motion::angular_acceleration`].
    ///
    /// # Errors
    /// As [`eval_with`](Self::eval_with).
    ///
    /// ```
    /// use versor::{Extrapolation, KeyframeTrack, Quat, RotationSpline};
    /// let keys = vec![Quat::IDENTITY, Quat::from_rotation_z(0.5), Quat::from_rotation_z(1.0)];
    /// let s = RotationSpline::new(KeyframeTrack::new(vec![0.0, 1.0, 2.0], keys).unwrap()).unwrap();
    /// assert!(s.eval(3.0).is_err()); // the default
    /// // Constant rate 0.5 about z, continued.
    /// let q = s.eval_with(3.0, Extrapolation::Continue).unwrap();
    /// assert!(q.eq_rotation(Quat::from_rotation_z(1.5), 1e-14));
    /// ```
    pub fn motion_with(&self, t: T, mode: Extrapolation) -> Result<Motion<T>, Error> {
        match (mode, self.track.segment(t)) {
            (_, Ok((i, _))) => Ok(self.motion_on_segment(i, t)),
            (Extrapolation::Continue, Err(Error::OutOfRange { .. })) => {
                let last = self.track.len().saturating_sub(2);
                let i = if t < self.track.start() { 0 } else { last };
                let m = self.motion_on_segment(i, t);
                // Far enough out, the continued cubic overflows (`s^3` beyond the type's
                // range): refused as out of range rather than a NaN rotation.
                let finite = m.rotation.is_finite()
                    && m.angular_velocity.is_finite()
                    && m.angular_velocity_body.is_finite()
                    && m.angular_acceleration.is_finite()
                    && m.angular_acceleration_body.is_finite();
                if finite {
                    Ok(m)
                } else {
                    Err(Error::OutOfRange {
                        t: t.to_f64(),
                        start: self.track.start().to_f64(),
                        end: self.track.end().to_f64(),
                    })
                }
            }
            (_, Err(e)) => Err(e),
        }
    }

    /// The motion on segment `i`'s polynomial at time `t` (also outside the segment).
    fn motion_on_segment(&self, i: usize, t: T) -> Motion<T> {
        if self.track.len() == 1 {
            return Motion::at_rest(self.track.rotations()[0]);
        }
        let s = t - self.track.times()[i];
        let [c0, c1, c2] = self.coeffs[i];
        let three = T::from_f64(3.0);
        let th = ((c0 * s + c1) * s + c2) * s;
        let dth = (c0 * (three * s) + c1 * T::TWO) * s + c2;
        let ddth = c0 * (T::from_f64(6.0) * s) + c1 * T::TWO;
        let q = self.track.rotations()[i] * RotationVector::new(th).to_quat();
        let (wb, ab) = if th.length() > T::from_f64(LARGE_TURN) {
            let turn = LargeTurn::new(th);
            (
                turn.right_jacobian_times(dth),
                turn.right_jacobian_times(ddth) + turn.accel_term(dth),
            )
        } else {
            let jr = right_jacobian(th);
            (jr * dth, jr * ddth + accel_term(th, dth))
        };
        Motion::from_body_per_u(q, wb, ab, T::ONE)
    }
}

/// What [`RotationSpline::motion_with`] does at a time outside the keyframes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Extrapolation {
    /// [`Error::OutOfRange`] (the default, and what [`RotationSpline::eval`] does; scipy's
    /// `Slerp` also raises outside its times).
    #[default]
    Error,
    /// Continue the end segments' polynomials, as scipy's `RotationSpline`.
    Continue,
}

/// The block-tridiagonal system `sub_j x_j-1 + diag_j x_j + sup_j x_j+1 = b_j` (3x3 blocks,
/// scalar diagonal blocks), factored by block Gaussian elimination without pivoting (the block
/// Thomas algorithm, Golub & Van Loan, Matrix Computations, 4th ed., section 4.5.3), so that
/// each right-hand side costs only the substitutions.
struct BlockTridiagonal<T> {
    /// `sub_j` (`sub[0]` is ignored).
    sub: Vec<Mat3<T>>,
    /// `P_j^-1` for the pivots `P_j = diag_j I - sub_j C_j-1`.
    inv: Vec<Mat3<T>>,
    /// `C_j = P_j^-1 sup_j` (`C_last = 0`).
    c: Vec<Mat3<T>>,
}

impl<T: Real> BlockTridiagonal<T> {
    /// Factors the system; `sup[last]` is ignored.
    ///
    /// # Errors
    /// [`Error::Singular`] for a singular pivot.
    fn factor(sub: Vec<Mat3<T>>, diag: &[T], sup: &[Mat3<T>]) -> Result<Self, Error> {
        let n = diag.len();
        let mut inv: Vec<Mat3<T>> = Vec::with_capacity(n);
        let mut c: Vec<Mat3<T>> = Vec::with_capacity(n);
        for j in 0..n {
            let mut pivot = Mat3::from_diagonal(Vec3::splat(diag[j]));
            if j > 0 {
                pivot = pivot - sub[j] * c[j - 1];
            }
            let p = pivot.inverse()?;
            c.push(if j + 1 < n { p * sup[j] } else { Mat3::ZERO });
            inv.push(p);
        }
        Ok(Self { sub, inv, c })
    }

    /// Replaces `b` by the solution `x`: forward `d_j = P_j^-1 (b_j - sub_j d_j-1)`, then
    /// back `x_j = d_j - C_j x_j+1`.
    fn solve(&self, b: &mut [Vec3<T>]) {
        let n = b.len();
        for j in 0..n {
            let rhs = if j > 0 {
                b[j] - self.sub[j] * b[j - 1]
            } else {
                b[j]
            };
            b[j] = self.inv[j] * rhs;
        }
        for j in (0..n.saturating_sub(1)).rev() {
            let next = b[j + 1];
            b[j] -= self.c[j] * next;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Found by the `interpolation` fuzzer: a half turn about y in a gap of 6e-99 between gaps
    /// of 1 and 0.5. The fixed-point iteration for the rates diverged (its quadratic term grows
    /// with the rates, about 5e98 here) to NaN after 200 passes, and the spline evaluated to
    /// NaN everywhere; it is now refused.
    #[test]
    fn regression_fuzz_rate_iteration_that_diverges_is_refused() {
        let times = alloc::vec![
            -1.0000000000000129f64,
            -6.244603682175426e-99,
            2.2127983802707615e-182,
            0.5,
            3.141592653589825
        ];
        let id = Quat::IDENTITY;
        let rotations = alloc::vec![
            id,
            id,
            Quat::new(-1.5e-171, 1.0, -9.5e-295, -0.0),
            id,
            Quat::new(1.0, 0.0, 0.0, 0.0)
        ];
        let track = KeyframeTrack::new(times, rotations).unwrap();
        assert_eq!(RotationSpline::new(track).unwrap_err(), Error::Singular);
    }

    /// Found by the `interpolation` fuzzer: an `f32` spline continued to `t = 8e17` returned
    /// a NaN rotation (now finite, by [`LargeTurn`]); where the cubic's `s^3` overflows
    /// (`1e30`) it is out of range.
    #[test]
    fn regression_fuzz_extrapolation_that_overflows_is_out_of_range() {
        let keys = alloc::vec![
            Quat::IDENTITY,
            Quat::from_rotation_z(0.5f32),
            Quat::from_rotation_z(1.5)
        ];
        let s = RotationSpline::new(KeyframeTrack::new(alloc::vec![0.0, 1.0, 2.0], keys).unwrap())
            .unwrap();
        let near = s.eval_with(1e6, Extrapolation::Continue).unwrap();
        assert!((near.length() - 1.0).abs() < 1e-6);
        assert!(matches!(
            s.eval_with(1e30, Extrapolation::Continue),
            Err(Error::OutOfRange { .. })
        ));
        assert!(matches!(
            s.motion_with(-1e30, Extrapolation::Continue),
            Err(Error::OutOfRange { .. })
        ));
    }

    /// [`LargeTurn`] is the plain formulas rescaled: at a turn of 2^20 radians both agree.
    #[test]
    fn large_turn_matches_the_plain_formulas() {
        let th = Vec3::new(3.0f64, -4.0, 12.0).normalize() * 1048576.0;
        let (w, a) = (Vec3::new(0.3, -1.2, 0.7), Vec3::new(-2.0, 0.4, 1.1));
        let turn = LargeTurn::new(th);
        let plain = right_jacobian(th) * w;
        assert!((turn.right_jacobian_times(w) - plain).length() < 1e-9 * plain.length());
        let plain = accel_term(th, a);
        assert!((turn.accel_term(a) - plain).length() < 1e-9 * plain.length().max(1.0));
    }

    /// Found by the `interpolation` fuzzer: a 120-degree turn in `6e-99` s beside gaps of 1 s
    /// set rates near `1e98`; the next segments' cubics turn by `1e98` radians, where
    /// `|theta|^4` overflowed and the rates were NaN. In `f32` the same at a half turn in
    /// `3e-10` s beside `2e12` s.
    #[test]
    fn regression_fuzz_rates_of_a_segment_that_turns_1e98_radians() {
        let times = alloc::vec![
            -6.244603682175426e-99f64,
            2.2250738585072014e-308,
            0.9999999999999865,
            3.141592653589825
        ];
        let k = -0.5773502691896257;
        let rotations = alloc::vec![
            Quat::new(0.0, 0.0, 0.0, -1.0),
            Quat::new(5.3e-39, k, k, k),
            Quat::new(-0.0, k, k, k),
            Quat::new(0.0, -1.0, 0.0, 0.0),
        ];
        let s = RotationSpline::new(KeyframeTrack::new(times, rotations).unwrap()).unwrap();
        let m = s.motion(1.5707963267949125).unwrap();
        assert!(
            m.angular_velocity.is_finite() && m.angular_acceleration.is_finite(),
            "{m:?}"
        );
        assert!((m.rotation.length() - 1.0).abs() < 1e-15);

        let times = alloc::vec![
            -2199157500000.0f32,
            -143740320000.0,
            0.0,
            3.1650793e-10,
            6.2831855
        ];
        let rotations = alloc::vec![
            Quat::IDENTITY,
            Quat::new(0.0, -9.232305e-39, -9.232347e-39, 1.0),
            Quat::new(9.232347e-39, -1.0, 9.232305e-39, 9.232305e-39),
            Quat::new(-0.5, -0.5, -0.5, -0.5),
            Quat::new(-0.0, -0.0, -0.0, -1.0),
        ];
        let s = RotationSpline::new(KeyframeTrack::new(times, rotations).unwrap()).unwrap();
        let m = s.motion(-1171448900000.0).unwrap();
        assert!(
            m.angular_velocity.is_finite() && m.angular_acceleration.is_finite(),
            "{m:?}"
        );
    }

    /// The same keys with gaps of ordinary sizes converge.
    #[test]
    fn the_same_half_turn_over_ordinary_gaps_converges() {
        let times = alloc::vec![-1.0f64, -0.3, 0.2, 0.5, 3.0];
        let id = Quat::IDENTITY;
        let rotations = alloc::vec![
            id,
            id,
            Quat::new(0.0, 1.0, 0.0, 0.0),
            id,
            Quat::new(1.0, 0.0, 0.0, 0.0)
        ];
        let s = RotationSpline::new(KeyframeTrack::new(times.clone(), rotations.clone()).unwrap())
            .unwrap();
        assert!(s.converged());
        for (t, q) in times.iter().zip(&rotations) {
            assert!(s.eval(*t).unwrap().angle_to(*q) < 1e-13);
        }
    }
}
