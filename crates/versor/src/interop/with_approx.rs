//! [approx](https://docs.rs/approx) comparisons (feature `approx`): `AbsDiffEq`,
//! `RelativeEq` and `UlpsEq`, so `assert_relative_eq!(a, b)` works on versor types.
//!
//! Vectors and matrices compare element by element. **Quaternions compare as rotations, up to
//! sign**: `q` and `-q` are the same rotation, so `abs_diff_eq!(q, -q)` holds; for a
//! sign-sensitive comparison use [`Quat::max_abs_diff`]. `RotationMatrix` compares its
//! elements (a rotation matrix is unique).

use approx::{AbsDiffEq, RelativeEq, UlpsEq};

use crate::{Mat3, Mat4, Quat, Real, RotationMatrix, Vec3, Vec4};

/// Implements the three traits for a type by comparing `elements()` pairwise; `$flip`
/// names an alternative representative of the same value to accept as well.
macro_rules! approx_impl {
    ($ty:ident, $elements:expr, $flip:expr) => {
        impl<T> AbsDiffEq for $ty<T>
        where
            T: Real + AbsDiffEq<Epsilon = T>,
        {
            type Epsilon = T;
            fn default_epsilon() -> T {
                T::default_epsilon()
            }
            fn abs_diff_eq(&self, other: &Self, epsilon: T) -> bool {
                let a = $elements(self);
                let close = |o: &Self| {
                    $elements(o)
                        .iter()
                        .zip(a.iter())
                        .all(|(x, y)| x.abs_diff_eq(y, epsilon))
                };
                close(other) || $flip(other).is_some_and(|f| close(&f))
            }
        }
        impl<T> RelativeEq for $ty<T>
        where
            T: Real + RelativeEq<Epsilon = T>,
        {
            fn default_max_relative() -> T {
                T::default_max_relative()
            }
            fn relative_eq(&self, other: &Self, epsilon: T, max_relative: T) -> bool {
                let a = $elements(self);
                let close = |o: &Self| {
                    $elements(o)
                        .iter()
                        .zip(a.iter())
                        .all(|(x, y)| x.relative_eq(y, epsilon, max_relative))
                };
                close(other) || $flip(other).is_some_and(|f| close(&f))
            }
        }
        impl<T> UlpsEq for $ty<T>
        where
            T: Real + UlpsEq<Epsilon = T>,
        {
            fn default_max_ulps() -> u32 {
                T::default_max_ulps()
            }
            fn ulps_eq(&self, other: &Self, epsilon: T, max_ulps: u32) -> bool {
                let a = $elements(self);
                let close = |o: &Self| {
                    $elements(o)
                        .iter()
                        .zip(a.iter())
                        .all(|(x, y)| x.ulps_eq(y, epsilon, max_ulps))
                };
                close(other) || $flip(other).is_some_and(|f| close(&f))
            }
        }
    };
}

fn no_flip<U>(_: &U) -> Option<U> {
    None
}

fn vec3<T: Real>(v: &Vec3<T>) -> [T; 3] {
    v.to_array()
}
fn vec4<T: Real>(v: &Vec4<T>) -> [T; 4] {
    v.to_array()
}
fn quat<T: Real>(q: &Quat<T>) -> [T; 4] {
    q.to_array()
}
fn mat3<T: Real>(m: &Mat3<T>) -> [T; 9] {
    let [a, b, c] = m.cols;
    [a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]
}
fn mat4<T: Real>(m: &Mat4<T>) -> [T; 16] {
    let mut out = [T::ZERO; 16];
    for j in 0..4 {
        out[4 * j..4 * j + 4].copy_from_slice(&m.cols[j].to_array());
    }
    out
}
fn rot<T: Real>(r: &RotationMatrix<T>) -> [T; 9] {
    mat3(r.as_mat3())
}
fn negated<T: Real>(q: &Quat<T>) -> Option<Quat<T>> {
    Some(-*q)
}

approx_impl!(Vec3, vec3, no_flip);
approx_impl!(Vec4, vec4, no_flip);
approx_impl!(Quat, quat, negated);
approx_impl!(Mat3, mat3, no_flip);
approx_impl!(Mat4, mat4, no_flip);
approx_impl!(RotationMatrix, rot, no_flip);

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{abs_diff_eq, assert_relative_eq, assert_ulps_eq, relative_eq};

    #[test]
    fn elementwise_and_up_to_sign() {
        let a = Vec3::new(1.0, 2.0, 3.0f64);
        assert_relative_eq!(a, Vec3::new(1.0, 2.0, 3.0 + 4e-16)); // one ulp of 3
        assert!(!relative_eq!(a, Vec3::new(1.0, 2.0, 3.001)));
        let q = Quat::from_rotation_x(0.3f64);
        assert!(abs_diff_eq!(q, -q)); // same rotation
        assert!(!abs_diff_eq!(q, Quat::from_rotation_x(0.31)));
        assert_ulps_eq!(q.to_rotation_matrix(), (-q).to_rotation_matrix());
        let m = Mat4::<f32>::IDENTITY;
        assert_relative_eq!(m, Mat4::from_scale(Vec3::splat(1.0 + 1e-8)));
        assert!(!abs_diff_eq!(Mat3::<f32>::IDENTITY, Mat3::ZERO));
        assert!(abs_diff_eq!(
            Vec4::new(1.0f32, 2.0, 3.0, 4.0),
            Vec4::new(1.0, 2.0, 3.0, 4.0)
        ));
    }
}
