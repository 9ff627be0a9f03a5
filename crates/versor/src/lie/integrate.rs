//! Advancing an orientation by an angular velocity over a time step, exactly.

use crate::{Quat, Real, RotationVector, Vec3};

impl<T: Real> Quat<T> {
    /// The orientation after turning at the constant *world-frame* angular velocity `omega`
    /// for `dt`: `q' = exp(omega dt) q`, the exact solution of `dq/dt = (omega, 0) q / 2`.
    ///
    /// The exponential map (not a first-order `q + dt dq/dt` step) keeps the result a unit
    /// quaternion and exact for any step size. Precision: that of
    /// [`RotationVector::to_quat`] and one product. The result is normalised.
    ///
    /// ```
    /// use versor::{Quat, Vec3};
    /// let q = Quat::IDENTITY.integrate(Vec3::new(0.0, 0.0, 1.0), core::f64::consts::FRAC_PI_2);
    /// assert!(q.eq_rotation(Quat::from_rotation_z(core::f64::consts::FRAC_PI_2), 1e-15));
    /// ```
    #[inline]
    pub fn integrate(self, omega: Vec3<T>, dt: T) -> Self {
        (RotationVector::new(omega * dt).to_quat() * self).normalize()
    }

    /// The orientation after turning at the constant *body-frame* angular velocity
    /// `omega_body` (what a strapped-down gyroscope reads) for `dt`: `q' = q exp(omega_body dt)`.
    /// The result is normalised.
    #[inline]
    pub fn integrate_body(self, omega_body: Vec3<T>, dt: T) -> Self {
        (self * RotationVector::new(omega_body * dt).to_quat()).normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn world_and_body_frames_differ_as_they_should() {
        let q = Quat::from_rotation_x(core::f64::consts::FRAC_PI_2); // body z points along -y
        let w = Vec3::new(0.0, 0.0, 1.0);
        let world = q.integrate(w, 0.3);
        let body = q.integrate_body(w, 0.3);
        assert!(world.eq_rotation(Quat::from_rotation_z(0.3) * q, 1e-15));
        assert!(body.eq_rotation(q * Quat::from_rotation_z(0.3), 1e-15));
        // The same motion expressed in the body frame gives the same result.
        let wb = q.conjugate().rotate(w);
        assert!(q.integrate_body(wb, 0.3).eq_rotation(world, 1e-15));
        // Many small steps equal one big step (constant omega).
        let mut s = q;
        for _ in 0..1000 {
            s = s.integrate(w, 0.3e-3);
        }
        assert!(s.eq_rotation(world, 1e-13), "{s:?} {world:?}");
    }
}
