//! Uniformly distributed random rotations (feature `rand`): [`Quat::random`] and
//! [`Quat::random_within`].

use rand::Rng;

use crate::{Error, Quat, Real, RotationMatrix, Vec3};

/// A uniform number in [0, 1): the top 53 bits of a `u64` as an f64, then rounded to `T` (for
/// f32 this can round up to exactly 1, a measure-zero event the callers tolerate).
#[inline]
fn unit<T: Real, R: Rng + ?Sized>(rng: &mut R) -> T {
    T::from_f64((rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64))
}

/// A uniformly distributed unit vector: `z` uniform in [-1, 1] and the azimuth uniform in
/// [0, 2 pi) (Archimedes' hat-box theorem).
#[inline]
fn unit_vector<T: Real, R: Rng + ?Sized>(rng: &mut R) -> Vec3<T> {
    let z = T::TWO * unit::<T, R>(rng) - T::ONE;
    let phi = T::TAU * unit::<T, R>(rng);
    let r = (T::ONE - z * z).max(T::ZERO).sqrt();
    let (s, c) = phi.sin_cos();
    Vec3::new(r * c, r * s, z)
}

impl<T: Real> Quat<T> {
    /// A rotation drawn uniformly from SO(3) (the Haar measure), with Shoemake's subgroup
    /// algorithm (Shoemake 1992, "Uniform random rotations", Graphics Gems III, pp. 124-132):
    /// with `u1, u2, u3` uniform in [0, 1), `r1 = sqrt(1 - u1)`, `r2 = sqrt(u1)`,
    /// `t1 = 2 pi u2`, `t2 = 2 pi u3`,
    ///
    /// ```text
    /// q = (r1 sin t1, r1 cos t1, r2 sin t2, r2 cos t2)
    /// ```
    ///
    /// which is uniform on the unit 3-sphere, so the rotation angle has density
    /// `(1 - cos theta) / pi` on [0, pi] and the axis is uniform on the sphere. Three
    /// `next_u64` calls per rotation; the result is unit to an ulp and canonical (`w >= 0`).
    /// Unlike sampling Euler angles or a rotation vector uniformly, this is not biased towards
    /// any axis or angle.
    ///
    /// Requires the `rand` feature.
    ///
    /// ```
    /// use rand::SeedableRng;
    /// use versor::Quat;
    /// let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(7);
    /// let q: Quat<f64> = Quat::random(&mut rng);
    /// assert!((q.length() - 1.0).abs() < 1e-15 && q.w >= 0.0);
    /// ```
    pub fn random<R: Rng + ?Sized>(rng: &mut R) -> Self {
        let u1 = unit::<T, R>(rng);
        let t1 = T::TAU * unit::<T, R>(rng);
        let t2 = T::TAU * unit::<T, R>(rng);
        let r1 = (T::ONE - u1).sqrt();
        let r2 = u1.sqrt();
        let (s1, c1) = t1.sin_cos();
        let (s2, c2) = t2.sin_cos();
        Self::new(r1 * s1, r1 * c1, r2 * s2, r2 * c2)
            .normalize()
            .canonical()
    }

    /// A rotation drawn uniformly (under the Haar measure) from the rotations within
    /// `max_angle` radians of `center`: the geodesic ball `{R : angle(center^-1 R) <= max_angle}`.
    ///
    /// The offset `center^-1 R = Exp(theta n)` has its axis `n` uniform on the sphere and its
    /// angle `theta` distributed on [0, max_angle] with density proportional to
    /// `1 - cos theta` (the Haar measure in axis-angle coordinates). `theta` is drawn by
    /// rejection: propose `theta = max_angle max(u1, u2, u3)` for three uniform `u_i` (the
    /// maximum of three uniforms has density `3 u^2`, so `theta` has density proportional to
    /// `theta^2`) and
    /// accept with probability `(1 - cos theta) / (theta^2 / 2) = (sin(theta/2) / (theta/2))^2`,
    /// which is at least `4 / pi^2 = 0.405`, so on average at most 2.5 proposals (the ratio
    /// `sin(x) / x` has no cancellation and is evaluated directly, with its limit 1 at 0). After 200
    /// rejections (probability below `1e-45`) the last proposal is used. The result is
    /// `center (+) theta n` ([`Quat::plus`]), canonical.
    ///
    /// `max_angle <= 0` returns `center` (normalised, canonical); `max_angle >= pi` (including
    /// infinity) is [`Quat::random`]. Requires the `rand` feature.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN angle or a non-finite `center`; [`Error::ZeroNorm`] for a
    /// zero `center`.
    ///
    /// ```
    /// use rand::SeedableRng;
    /// use versor::Quat;
    /// let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(1);
    /// let c = Quat::from_rotation_x(1.0f64);
    /// let q = Quat::random_within(c, 0.1, &mut rng).unwrap();
    /// assert!(q.angle_to(c) <= 0.1);
    /// ```
    pub fn random_within<R: Rng + ?Sized>(
        center: Self,
        max_angle: T,
        rng: &mut R,
    ) -> Result<Self, Error> {
        if max_angle.is_nan() {
            return Err(Error::NonFinite);
        }
        let center = center.try_normalize()?;
        if max_angle <= T::ZERO {
            return Ok(center.canonical());
        }
        if max_angle >= T::PI {
            return Ok(Self::random(rng));
        }
        let mut theta = T::ZERO;
        for _ in 0..200 {
            let u = unit::<T, R>(rng)
                .max(unit::<T, R>(rng))
                .max(unit::<T, R>(rng));
            theta = max_angle * u;
            let half = theta * T::HALF;
            let accept = if half == T::ZERO {
                T::ONE
            } else {
                let s = half.sin() / half;
                s * s
            };
            if unit::<T, R>(rng) < accept {
                break;
            }
        }
        let n = unit_vector::<T, R>(rng);
        Ok(center.plus(n * theta).canonical())
    }
}

impl<T: Real> RotationMatrix<T> {
    /// A rotation matrix drawn uniformly from SO(3): [`Quat::random`] converted. Requires the
    /// `rand` feature.
    pub fn random<R: Rng + ?Sized>(rng: &mut R) -> Self {
        Quat::random(rng).to_rotation_matrix()
    }
}
