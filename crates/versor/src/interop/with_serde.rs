//! Serialization with [serde](https://docs.rs/serde) (feature `serde`): human-readable forms,
//! validated on the way in.
//!
//! | type | form (JSON shown) | checked on deserialize |
//! | --- | --- | --- |
//! | `Vec3<T>` | `{"x": 1.0, "y": 2.0, "z": 3.0}` | - |
//! | `Vec4<T>` | `{"x": .., "y": .., "z": .., "w": ..}` | - |
//! | `Quat<T>` | `{"x": .., "y": .., "z": .., "w": ..}` (named, so the order cannot be misread) | finite and non-zero |
//! | `Mat3<T>` / `Mat4<T>` | rows, as printed: `[[m00, m01, m02], [m10, ..], [..]]` | - |
//! | `RotationMatrix<T>` | rows, as `Mat3` | a rotation ([`RotationMatrix::from_mat3`]) |
//! | `Affine3<T>` | `{"linear": rows, "translation": {x, y, z}}` | - |
//! | `Shear<T>` | `{"xy": .., "xz": .., "yx": .., "yz": .., "zx": .., "zy": ..}` | - |
//! | `AxisAngle<T>` | `{"axis": {x, y, z}, "angle": ..}` | as [`AxisAngle::new`] |
//! | `RotationVector<T>` | `{"x": .., "y": .., "z": ..}` | finite |
//! | `EulerConvention` | scipy's name: `"ZYX"`, `"xyz"` | a valid sequence |
//! | `EulerAngles<T>` | `{"convention": "ZYX", "angles": [a, b, c]}` | a valid sequence |
//!
//! In `f32`, a number beyond `f32::MAX` becomes infinity on the way in (serde's conversion
//! from `f64`); the checked types reject it ([`Error::NonFinite`]), the unchecked ones keep it,
//! and serde_json writes it back as `null`.
//!
//! A rejected value fails deserialization with the [`Error`] message, e.g. "input has zero
//! norm" for the zero quaternion.

use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::{
    Affine3, AxisAngle, Error, EulerAngles, EulerConvention, Mat3, Mat4, Quat, Real,
    RotationMatrix, RotationVector, Shear, Vec3, Vec4,
};

#[derive(Serialize, Deserialize)]
struct V3<T> {
    x: T,
    y: T,
    z: T,
}

#[derive(Serialize, Deserialize)]
struct V4<T> {
    x: T,
    y: T,
    z: T,
    w: T,
}

impl<T: Real + Serialize> Serialize for Vec3<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        V3 {
            x: self.x,
            y: self.y,
            z: self.z,
        }
        .serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Vec3<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = V3::deserialize(d)?;
        Ok(Vec3::new(v.x, v.y, v.z))
    }
}

impl<T: Real + Serialize> Serialize for Vec4<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        V4 {
            x: self.x,
            y: self.y,
            z: self.z,
            w: self.w,
        }
        .serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Vec4<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = V4::deserialize(d)?;
        Ok(Vec4::new(v.x, v.y, v.z, v.w))
    }
}

impl<T: Real + Serialize> Serialize for Quat<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        V4 {
            x: self.x,
            y: self.y,
            z: self.z,
            w: self.w,
        }
        .serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Quat<T> {
    /// Rejects non-finite and zero quaternions; does not normalise.
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = V4::deserialize(d)?;
        let q = Quat::new(v.x, v.y, v.z, v.w);
        q.try_normalize().map_err(D::Error::custom)?;
        Ok(q)
    }
}

impl<T: Real + Serialize> Serialize for Mat3<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.to_rows_array().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Mat3<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(Mat3::from_rows_array(<[[T; 3]; 3]>::deserialize(d)?))
    }
}

impl<T: Real + Serialize> Serialize for Mat4<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.to_rows_array().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Mat4<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(Mat4::from_rows_array(<[[T; 4]; 4]>::deserialize(d)?))
    }
}

impl<T: Real + Serialize> Serialize for RotationMatrix<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.as_mat3().serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for RotationMatrix<T> {
    /// Checked as [`RotationMatrix::from_mat3`]: non-finite, not orthonormal and reflections
    /// are rejected.
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        RotationMatrix::from_mat3(Mat3::deserialize(d)?).map_err(D::Error::custom)
    }
}

#[derive(Serialize, Deserialize)]
struct Aff<M, V> {
    linear: M,
    translation: V,
}

impl<T: Real + Serialize> Serialize for Affine3<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        Aff {
            linear: self.linear,
            translation: self.translation,
        }
        .serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Affine3<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let a = Aff::<Mat3<T>, Vec3<T>>::deserialize(d)?;
        Ok(Affine3::new(a.linear, a.translation))
    }
}

#[derive(Serialize, Deserialize)]
struct Sh<T> {
    xy: T,
    xz: T,
    yx: T,
    yz: T,
    zx: T,
    zy: T,
}

impl<T: Real + Serialize> Serialize for Shear<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let h = self;
        Sh {
            xy: h.xy,
            xz: h.xz,
            yx: h.yx,
            yz: h.yz,
            zx: h.zx,
            zy: h.zy,
        }
        .serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Shear<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let h = Sh::deserialize(d)?;
        Ok(Shear {
            xy: h.xy,
            xz: h.xz,
            yx: h.yx,
            yz: h.yz,
            zx: h.zx,
            zy: h.zy,
        })
    }
}

#[derive(Serialize, Deserialize)]
struct Aa<V, T> {
    axis: V,
    angle: T,
}

impl<T: Real + Serialize> Serialize for AxisAngle<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        Aa {
            axis: self.axis(),
            angle: self.angle(),
        }
        .serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for AxisAngle<T> {
    /// Through [`AxisAngle::new`]: a zero axis with a non-zero angle is rejected; the axis is
    /// normalised and the angle brought into [0, pi].
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let a = Aa::<Vec3<T>, T>::deserialize(d)?;
        AxisAngle::new(a.axis, a.angle).map_err(D::Error::custom)
    }
}

impl<T: Real + Serialize> Serialize for RotationVector<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.r.serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for RotationVector<T> {
    /// Rejects non-finite vectors.
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let r = Vec3::deserialize(d)?;
        if !r.is_finite() {
            return Err(D::Error::custom(Error::NonFinite));
        }
        Ok(RotationVector::new(r))
    }
}

impl Serialize for EulerConvention {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for EulerConvention {
    /// Parses scipy's name ([`EulerConvention`]'s `FromStr`).
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = <&str>::deserialize(d)?;
        s.parse().map_err(D::Error::custom)
    }
}

#[derive(Serialize, Deserialize)]
struct Ea<T> {
    convention: EulerConvention,
    angles: [T; 3],
}

impl<T: Real + Serialize> Serialize for EulerAngles<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        Ea {
            convention: self.convention,
            angles: self.angles,
        }
        .serialize(s)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for EulerAngles<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let e = Ea::deserialize(d)?;
        Ok(EulerAngles::new(e.convention, e.angles))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::string::ToString;

    fn round_trip<T: Serialize + for<'de> Deserialize<'de> + PartialEq + core::fmt::Debug>(
        v: T,
    ) -> std::string::String {
        let s = serde_json::to_string(&v).unwrap();
        let back: T = serde_json::from_str(&s).unwrap();
        assert_eq!(back, v, "{s}");
        s
    }

    #[test]
    fn human_readable_round_trips() {
        assert_eq!(
            round_trip(Vec3::new(1.0, 2.0, 3.0f64)),
            r#"{"x":1.0,"y":2.0,"z":3.0}"#
        );
        assert_eq!(
            round_trip(Quat::new(0.0, 0.0, 0.6, 0.8f64)),
            r#"{"x":0.0,"y":0.0,"z":0.6,"w":0.8}"#
        );
        let m = Mat3::from_rows_array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0f32]]);
        assert_eq!(round_trip(m), "[[1.0,2.0,3.0],[4.0,5.0,6.0],[7.0,8.0,9.0]]");
        round_trip(Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0f64)));
        round_trip(Vec4::new(1.0, 2.0, 3.0, 4.0f64));
        round_trip(RotationMatrix::rotation_z(0.5f64));
        round_trip(Affine3::from_scale(Vec3::new(1.0, 2.0, 3.0f64)));
        round_trip(Shear::upper(0.1, 0.2, 0.3f64));
        round_trip(AxisAngle::new(Vec3::Z, 1.0f64).unwrap());
        round_trip(RotationVector::new(Vec3::new(0.1, 0.2, 0.3f64)));
        assert_eq!(round_trip(EulerConvention::INTRINSIC_ZYX), r#""ZYX""#);
        let e = EulerAngles::new(EulerConvention::EXTRINSIC_XYZ, [0.1, 0.2, 0.3f64]);
        assert_eq!(
            round_trip(e),
            r#"{"convention":"xyz","angles":[0.1,0.2,0.3]}"#
        );
    }

    #[test]
    fn invalid_data_is_rejected() {
        let e = serde_json::from_str::<Quat<f64>>(r#"{"x":0,"y":0,"z":0,"w":0}"#).unwrap_err();
        assert!(e.to_string().contains("zero norm"), "{e}");
        let e =
            serde_json::from_str::<RotationMatrix<f64>>("[[1,0,0],[0,1,0],[0,0,-1]]").unwrap_err();
        assert!(e.to_string().contains("reflection"), "{e}");
        let e =
            serde_json::from_str::<RotationMatrix<f64>>("[[2,0,0],[0,1,0],[0,0,1]]").unwrap_err();
        assert!(e.to_string().contains("not orthonormal"), "{e}");
        let e = serde_json::from_str::<AxisAngle<f64>>(r#"{"axis":{"x":0,"y":0,"z":0},"angle":1}"#)
            .unwrap_err();
        assert!(e.to_string().contains("axis is zero"), "{e}");
        let e = serde_json::from_str::<EulerConvention>(r#""xYz""#).unwrap_err();
        assert!(e.to_string().contains("invalid Euler sequence"), "{e}");
        assert!(serde_json::from_str::<Quat<f64>>(r#"{"x":0,"y":0,"z":0}"#).is_err());
    }
}
