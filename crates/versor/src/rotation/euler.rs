//! Euler angles: [`EulerConvention`] (24 of them) and [`EulerAngles`].

use core::fmt;
use core::str::FromStr;

use crate::kernels::backend::euler::outer_angles;
use crate::kernels::trig::{self, Precision};
use crate::{Error, Quat, Real, RotationMatrix};

/// How close (in machine epsilons, radians) the middle angle must come to a lock value for
/// [`Quat::to_euler`] to treat the rotation as locked. Four ulps is the rounding level of a
/// quaternion's components; it is far below the 1e-7 that scipy snaps at.
const LOCK_SNAP_ULPS: f64 = 4.0;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// 0, 1 or 2.
    #[inline]
    pub const fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    const fn from_index(i: usize) -> Self {
        match i {
            0 => Axis::X,
            1 => Axis::Y,
            _ => Axis::Z,
        }
    }
}

/// Whether the three elementary rotations are about the moving or the fixed axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Frame {
    /// About the moving (body) axes: each rotation is about an axis already turned by the
    /// previous ones. Written in upper case: `"ZYX"`.
    Intrinsic,
    /// About the fixed (world) axes, in the order written. Written in lower case: `"xyz"`.
    Extrinsic,
}

/// One of the 24 Euler angle conventions: three axes (no axis twice in a row) and a [`Frame`].
///
/// With angles `(a, b, c)` and axes `(i, j, k)`:
///
/// - **intrinsic** `IJK`: `R = R_i(a) R_j(b) R_k(c)`, rotate by `a` about `i`, then by `b` about
///   the new `j`, then by `c` about the newest `k`;
/// - **extrinsic** `ijk`: `R = R_k(c) R_j(b) R_i(a)`, rotate by `a` about the fixed `i`, then
///   by `b` about the fixed `j`, then by `c` about the fixed `k`.
///
/// So the lecture's `R = R_z R_y R_x` is [`INTRINSIC_ZYX`](Self::INTRINSIC_ZYX) with angles
/// `(z, y, x)` ("yaw, pitch, roll"), and equally [`EXTRINSIC_XYZ`](Self::EXTRINSIC_XYZ) with
/// angles `(x, y, z)`. Sequences with the first and third axes equal (`ZXZ`, ...) are *proper*
/// Euler angles; the others (all three axes distinct) are Tait-Bryan angles.
///
/// Names parse as in scipy: lower case extrinsic, upper case intrinsic.
///
/// ```
/// use versor::{EulerAngles, EulerConvention, Mat3, Quat};
/// let (yaw, pitch, roll) = (0.3, -0.2, 1.1);
/// let lecture = Mat3::rotation_z(yaw) * Mat3::rotation_y(pitch) * Mat3::rotation_x(roll);
/// let zyx = EulerAngles::new(EulerConvention::INTRINSIC_ZYX, [yaw, pitch, roll]);
/// let xyz = EulerAngles::new("xyz".parse().unwrap(), [roll, pitch, yaw]);
/// assert!(zyx.to_rotation_matrix().as_mat3().max_abs_diff(&lecture) < 1e-15);
/// assert!(xyz.to_rotation_matrix().as_mat3().max_abs_diff(&lecture) < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerConvention {
    axes: [Axis; 3],
    frame: Frame,
}

macro_rules! conventions {
    ($($name:ident = $frame:ident $a:ident $b:ident $c:ident;)*) => {
        impl EulerConvention {
            $(
                #[doc = concat!("The ", stringify!($frame), " sequence ",
                    stringify!($a), "-", stringify!($b), "-", stringify!($c), ".")]
                pub const $name: Self = Self {
                    axes: [Axis::$a, Axis::$b, Axis::$c],
                    frame: Frame::$frame,
                };
            )*
            /// All 24 conventions: the 12 intrinsic ones, then the 12 extrinsic ones.
            pub const ALL: [Self; 24] = [$(Self::$name),*];
        }
    };
}

conventions! {
    INTRINSIC_XYZ = Intrinsic X Y Z;
    INTRINSIC_XZY = Intrinsic X Z Y;
    INTRINSIC_YXZ = Intrinsic Y X Z;
    INTRINSIC_YZX = Intrinsic Y Z X;
    INTRINSIC_ZXY = Intrinsic Z X Y;
    INTRINSIC_ZYX = Intrinsic Z Y X;
    INTRINSIC_XYX = Intrinsic X Y X;
    INTRINSIC_XZX = Intrinsic X Z X;
    INTRINSIC_YXY = Intrinsic Y X Y;
    INTRINSIC_YZY = Intrinsic Y Z Y;
    INTRINSIC_ZXZ = Intrinsic Z X Z;
    INTRINSIC_ZYZ = Intrinsic Z Y Z;
    EXTRINSIC_XYZ = Extrinsic X Y Z;
    EXTRINSIC_XZY = Extrinsic X Z Y;
    EXTRINSIC_YXZ = Extrinsic Y X Z;
    EXTRINSIC_YZX = Extrinsic Y Z X;
    EXTRINSIC_ZXY = Extrinsic Z X Y;
    EXTRINSIC_ZYX = Extrinsic Z Y X;
    EXTRINSIC_XYX = Extrinsic X Y X;
    EXTRINSIC_XZX = Extrinsic X Z X;
    EXTRINSIC_YXY = Extrinsic Y X Y;
    EXTRINSIC_YZY = Extrinsic Y Z Y;
    EXTRINSIC_ZXZ = Extrinsic Z X Z;
    EXTRINSIC_ZYZ = Extrinsic Z Y Z;
}

impl EulerConvention {
    /// A convention from its frame and three axes.
    ///
    /// # Errors
    /// [`Error::InvalidEulerSequence`] if two consecutive axes are equal.
    pub const fn new(frame: Frame, a: Axis, b: Axis, c: Axis) -> Result<Self, Error> {
        if a.index() == b.index() || b.index() == c.index() {
            return Err(Error::InvalidEulerSequence);
        }
        Ok(Self {
            axes: [a, b, c],
            frame,
        })
    }

    /// The three axes in the order written.
    #[inline]
    pub const fn axes(&self) -> [Axis; 3] {
        self.axes
    }

    /// Intrinsic or extrinsic.
    #[inline]
    pub const fn frame(&self) -> Frame {
        self.frame
    }

    /// Whether the first and third axes are equal (proper Euler angles, middle angle in
    /// [0, pi]); otherwise Tait-Bryan (middle angle in [-pi/2, pi/2]).
    #[inline]
    pub const fn is_proper(&self) -> bool {
        self.axes[0].index() == self.axes[2].index()
    }

    /// The middle-angle values where the convention is in gimbal lock: `[-pi/2, pi/2]` for
    /// Tait-Bryan, `[0, pi]` for proper Euler angles (the ends of its range).
    #[inline]
    pub fn lock_angles<T: Real>(&self) -> [T; 2] {
        if self.is_proper() {
            [T::ZERO, T::PI]
        } else {
            [-T::FRAC_PI_2, T::FRAC_PI_2]
        }
    }

    /// The scipy-style name: `"ZYX"` (intrinsic) or `"xyz"` (extrinsic).
    pub const fn name(&self) -> &'static str {
        let i = self.axes[0].index() * 9 + self.axes[1].index() * 3 + self.axes[2].index();
        let intrinsic = matches!(self.frame, Frame::Intrinsic);
        const UPPER: [&str; 27] = [
            "XXX", "XXY", "XXZ", "XYX", "XYY", "XYZ", "XZX", "XZY", "XZZ", "YXX", "YXY", "YXZ",
            "YYX", "YYY", "YYZ", "YZX", "YZY", "YZZ", "ZXX", "ZXY", "ZXZ", "ZYX", "ZYY", "ZYZ",
            "ZZX", "ZZY", "ZZZ",
        ];
        const LOWER: [&str; 27] = [
            "xxx", "xxy", "xxz", "xyx", "xyy", "xyz", "xzx", "xzy", "xzz", "yxx", "yxy", "yxz",
            "yyx", "yyy", "yyz", "yzx", "yzy", "yzz", "zxx", "zxy", "zxz", "zyx", "zyy", "zyz",
            "zzx", "zzy", "zzz",
        ];
        if intrinsic {
            UPPER[i]
        } else {
            LOWER[i]
        }
    }

    /// The same rotation written the other way: intrinsic `IJK` with angles `(a, b, c)` equals
    /// extrinsic `kji` with angles `(c, b, a)`. Returns that convention (use
    /// [`EulerAngles::to_dual`] to convert angles too).
    #[inline]
    pub const fn dual(&self) -> Self {
        Self {
            axes: [self.axes[2], self.axes[1], self.axes[0]],
            frame: match self.frame {
                Frame::Intrinsic => Frame::Extrinsic,
                Frame::Extrinsic => Frame::Intrinsic,
            },
        }
    }
}

impl fmt::Display for EulerConvention {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for EulerConvention {
    type Err = Error;
    /// Parses a scipy-style sequence: three letters from `xyz`, all lower case (extrinsic) or
    /// all upper case (intrinsic), no letter twice in a row.
    ///
    /// # Errors
    /// [`Error::InvalidEulerSequence`] for anything else (mixed case, other letters, wrong
    /// length, repeated consecutive axes).
    fn from_str(s: &str) -> Result<Self, Error> {
        let b = s.as_bytes();
        if b.len() != 3 {
            return Err(Error::InvalidEulerSequence);
        }
        let upper = b.iter().all(|c| matches!(c, b'X' | b'Y' | b'Z'));
        let lower = b.iter().all(|c| matches!(c, b'x' | b'y' | b'z'));
        if !upper && !lower {
            return Err(Error::InvalidEulerSequence);
        }
        let axis = |c: u8| Axis::from_index((c.to_ascii_lowercase() - b'x') as usize);
        let frame = if upper {
            Frame::Intrinsic
        } else {
            Frame::Extrinsic
        };
        Self::new(frame, axis(b[0]), axis(b[1]), axis(b[2]))
    }
}

/// Three Euler angles (radians) in a stated [`EulerConvention`].
///
/// Any three finite angles are a valid rotation. Angles produced by
/// [`Quat::to_euler`] are in the canonical ranges: first and third in [-pi, pi], the middle
/// one in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler).
///
/// ```
/// use versor::{EulerAngles, EulerConvention, Quat};
/// let e = EulerAngles::new(EulerConvention::INTRINSIC_ZYX, [0.5, 0.25, -1.0]);
/// let back = e.to_quat().to_euler(EulerConvention::INTRINSIC_ZYX);
/// assert!((back.angles[0] - 0.5f64).abs() < 1e-15 && (back.angles[2] + 1.0f64).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles<T> {
    /// The convention the angles are in.
    pub convention: EulerConvention,
    /// The three angles in the order of the convention's axes, radians.
    pub angles: [T; 3],
}

impl<T: Real> EulerAngles<T> {
    /// Angles in a convention.
    #[inline]
    pub const fn new(convention: EulerConvention, angles: [T; 3]) -> Self {
        Self { convention, angles }
    }

    /// The quaternion `q_i(a) q_j(b) q_k(c)` (intrinsic) or `q_k(c) q_j(b) q_i(a)`
    /// (extrinsic), the product of three axis quaternions (`(sin(t/2) e, cos(t/2))`).
    ///
    /// The product is written out: an extrinsic sequence is taken as its intrinsic dual
    /// (`ijk` with `(a, b, c)` is `KJI` with `(c, b, a)`), and then, with half-angle sines and
    /// cosines `s_a, c_a, ...`, the permutation sign `e` of the axes (+1 for `xyz`, `yzx`,
    /// `zxy`) and `k` the third axis, Tait-Bryan (`i, j, k` distinct) is
    ///
    /// ```text
    /// q_i = (s_a c_b) c_c + e (c_a s_b) s_c      q_j = (c_a s_b) c_c - e (s_a c_b) s_c
    /// q_k = (c_a c_b) s_c + e (s_a s_b) c_c      w   = (c_a c_b) c_c - e (s_a s_b) s_c
    /// ```
    ///
    /// and proper Euler (`i, j, i`) is
    ///
    /// ```text
    /// q_i = (c_a c_b) s_c + (s_a c_b) c_c        q_j = (c_a s_b) c_c + (s_a s_b) s_c
    /// q_k = e ((s_a s_b) c_c - (c_a s_b) s_c)    w   = (c_a c_b) c_c - (s_a c_b) s_c
    /// ```
    ///
    /// the same products and sums, in the same order, as the two Hamilton products (whose
    /// other terms are exact zeros), so the result is the product's (only the sign of an
    /// exactly zero component may differ). Unit to within a few ulps; not made canonical.
    #[inline]
    pub fn to_quat(&self) -> Quat<T> {
        let [a0, a1, a2] = self.convention.axes;
        let [t0, t1, t2] = self.angles;
        // The intrinsic form (i, j, k) with angles (ta, tb, tc).
        let ((i, j, k_given), (ta, tb, tc)) = match self.convention.frame {
            Frame::Intrinsic => ((a0.index(), a1.index(), a2.index()), (t0, t1, t2)),
            Frame::Extrinsic => ((a2.index(), a1.index(), a0.index()), (t2, t1, t0)),
        };
        let half = T::HALF;
        // Only the order of evaluation is chosen here (the same operations, the same values):
        // the products of the first two pairs are written before the third `sin_cos`, so that
        // fewer values are live across that library call (which clobbers every vector
        // register).
        let (sb, cb) = (tb * half).sin_cos();
        let (sa, ca) = (ta * half).sin_cos();
        let (sacb, casb, cacb, sasb) = (sa * cb, ca * sb, ca * cb, sa * sb);
        let (sc, cc) = (tc * half).sin_cos();
        let positive = (j + 3 - i) % 3 == 1;
        let mut v = [T::ZERO; 3];
        let w;
        if i == k_given {
            let k = 3 - i - j;
            v[i] = cacb * sc + sacb * cc;
            v[j] = casb * cc + sasb * sc;
            v[k] = if positive {
                sasb * cc - casb * sc
            } else {
                casb * sc - sasb * cc
            };
            w = cacb * cc - sacb * sc;
        } else {
            let k = k_given;
            if positive {
                v[i] = sacb * cc + casb * sc;
                v[j] = casb * cc - sacb * sc;
                v[k] = cacb * sc + sasb * cc;
                w = cacb * cc - sasb * sc;
            } else {
                v[i] = sacb * cc - casb * sc;
                v[j] = casb * cc + sacb * sc;
                v[k] = cacb * sc - sasb * cc;
                w = cacb * cc + sasb * sc;
            }
        }
        Quat::new(v[0], v[1], v[2], w)
    }

    /// The rotation matrix, through [`to_quat`](Self::to_quat).
    #[inline]
    pub fn to_rotation_matrix(&self) -> RotationMatrix<T> {
        self.to_quat().to_rotation_matrix()
    }

    /// The same rotation in the dual convention (see [`EulerConvention::dual`]): the angles
    /// reversed.
    #[inline]
    pub fn to_dual(&self) -> Self {
        let [a, b, c] = self.angles;
        Self::new(self.convention.dual(), [c, b, a])
    }

    /// Whether the middle angle is exactly (in floating point) at a gimbal-lock value
    /// ([`EulerConvention::lock_angles`]): then only the sum or difference of the first and
    /// third angles is determined by the rotation.
    ///
    /// [`Quat::to_euler`] returns such angles with the third angle zero.
    #[inline]
    pub fn is_gimbal_locked(&self) -> bool {
        let [lo, hi] = self.convention.lock_angles::<T>();
        self.angles[1] == lo || self.angles[1] == hi
    }

    /// How far the middle angle is from the nearest gimbal-lock value, radians. Near zero the
    /// first and third angles are individually ill-conditioned (their split is decided by
    /// rounding), though the rotation they represent stays exact.
    #[inline]
    pub fn distance_to_lock(&self) -> T {
        let [lo, hi] = self.convention.lock_angles::<T>();
        (self.angles[1] - lo).abs().min((self.angles[1] - hi).abs())
    }

    /// Among the angle triples equal to `self` as rotations, the one nearest `prev` (same
    /// convention), for continuous animation curves (Blender's `compatible_eul`).
    ///
    /// Candidates are `self` and its alternative form `(a + pi, pi - b, c + pi)` (Tait-Bryan)
    /// or `(a + pi, -b, c + pi)` (proper), each angle then shifted by the multiple of `2 pi`
    /// nearest `prev`; the candidate with the smallest sum of absolute differences wins. The
    /// result may leave the canonical ranges; that is the point. Near gimbal lock the one-
    /// parameter family of equivalent triples is not searched.
    pub fn make_compatible(&self, prev: &Self) -> Self {
        let [a, b, c] = self.angles;
        let alt_b = if self.convention.is_proper() {
            -b
        } else {
            T::PI - b
        };
        let candidates = [[a, b, c], [a + T::PI, alt_b, c + T::PI]];
        let mut best = self.angles;
        let mut best_d = T::MAX;
        for cand in candidates {
            let mut x = cand;
            let mut d = T::ZERO;
            for i in 0..3 {
                x[i] += T::TAU * ((prev.angles[i] - x[i]) / T::TAU).round();
                d += (x[i] - prev.angles[i]).abs();
            }
            if d < best_d {
                best_d = d;
                best = x;
            }
        }
        Self::new(self.convention, best)
    }

    /// Naive linear interpolation of the three angles (after
    /// [`make_compatible`](Self::make_compatible) brings `other` near `self`), the way many
    /// animation tools interpolate Euler curves.
    ///
    /// It is shown to let users see why it misbehaves: the path is not the shortest, the
    /// angular speed is not constant, and near gimbal lock a small change of orientation can
    /// need a large change of angles. Exact at `t = 0` and `t = 1` as rotations. `other` must
    /// be in the same convention (if not, it is converted through its quaternion first).
    pub fn lerp(&self, other: &Self, t: T) -> Self {
        let other = if other.convention == self.convention {
            *other
        } else {
            other.to_quat().to_euler(self.convention)
        };
        let b = other.make_compatible(self);
        let mut angles = self.angles;
        for i in 0..3 {
            angles[i] += (b.angles[i] - angles[i]) * t;
        }
        Self::new(self.convention, angles)
    }

    /// The angles converted to degrees.
    #[inline]
    pub fn to_degrees(&self) -> [T; 3] {
        self.angles.map(|a| a.to_degrees())
    }
}

impl<T: Real> Quat<T> {
    /// The rotation from Euler angles; see [`EulerAngles::to_quat`].
    #[inline]
    pub fn from_euler(convention: EulerConvention, angles: [T; 3]) -> Self {
        EulerAngles::new(convention, angles).to_quat()
    }

    /// The Euler angles of the unit quaternion `q / |q|` in any of the 24 conventions.
    ///
    /// Method: Bernardes & Viollet 2022, "Quaternion to Euler angles conversion: a direct,
    /// general and computationally efficient method" (PLoS ONE 17(11), e0276302). For an
    /// intrinsic sequence `(i, j, k)` (an extrinsic one is reversed into its intrinsic dual)
    /// with permutation sign `e`, the quaternion is rotated so that the middle angle and the
    /// half sum and half difference of the outer angles come from two 2-vectors:
    ///
    /// - proper (`k` = the third axis): `C = (w, q_i)`, `S = (q_j, e q_k)`;
    /// - Tait-Bryan: `C = (w - q_j, q_i - e q_k)`, `S = (w + q_j, q_i + e q_k)`;
    ///
    /// then `b = 2 atan2(|S|, |C|)` (minus `pi/2` for Tait-Bryan), and the outer angles are
    /// `h+ +- h-` with `h+`, `h-` the polar angles of `C` and `S`. There is no threshold: near
    /// gimbal lock the outer angles stay exact *as a rotation* (what is lost is only the
    /// individually meaningless split between them), unlike methods that snap to lock within
    /// 1e-7 (scipy). The rotation of the returned angles matches `q` to a few ulps everywhere.
    ///
    /// The three `atan2` are versor's polynomial kernel (`kernels/trig`: about an ulp in
    /// `f64`, worst measured 1.34 ulp; in `f32` evaluated in `f64` and rounded once), with the
    /// library function for zero by zero and non-finite operands. `q` is not normalised first
    /// (the angles are polar angles of pairs of its components, which scaling does not change)
    /// unless `|q|^2` is outside [1e-30, 1e30], where the squares could underflow or overflow.
    /// The polar angles of `C` and `S` are evaluated together (two lanes of one kernel); near
    /// gimbal lock and for a zero or non-finite `q` the angles come from
    /// `euler_angles_at_lock`, out of line, which snaps onto the lock and falls back to the
    /// library `atan2` for the operands the polynomial does not take.
    ///
    /// Ranges: first and third angles in [-pi, pi]; middle in [-pi/2, pi/2] (Tait-Bryan) or
    /// [0, pi] (proper).
    ///
    /// Gimbal lock: when the middle angle comes out within 4 eps of a lock value (the rounding
    /// level of the quaternion's components, so that exactly singular inputs are recognised
    /// although their quaternion is rounded), it is set exactly to the lock value, the third
    /// angle is set to zero and the whole rotation about the locked axis goes to the first
    /// angle; [`EulerAngles::is_gimbal_locked`] then reports it. This moves the represented
    /// rotation by at most 4 eps. Rotations farther from lock (1e-15 and beyond) are not
    /// snapped: their angles reproduce the rotation exactly. A zero or non-finite quaternion
    /// gives NaN angles.
    pub fn to_euler(self, convention: EulerConvention) -> EulerAngles<T> {
        let precision = Precision::for_epsilon(T::EPSILON.to_f64());
        let snap = LOCK_SNAP_ULPS * T::EPSILON.to_f64();
        let plan = plan(convention);
        let q = [self.x, self.y, self.z, self.w].map(T::to_f64);
        let q = if (1e-30..=1e30).contains(&Quat::from_array(q).length_squared()) {
            q
        } else {
            normalized(q)
        };
        let [cx, cy, sx, sy] = half_angle_vectors(q, plan);
        // |C|^2 + |S|^2 is |q|^2 (proper) or 2 |q|^2 (Tait-Bryan), with |q|^2 in [1e-30,
        // 1e30] (or NaN), so the plain norms cannot overflow, and where one underflows it is
        // below 1e-150 (1e-15 in f32) and only its tiny angle is affected.
        let (c2, s2) = (cx * cx + cy * cy, sx * sx + sy * sy);
        let (c_len, s_len) = (c2.sqrt(), s2.sqrt());
        // The lengths are within the in-range kernel's domain (or NaN, which the lock path
        // below takes over).
        let middle =
            2.0 * trig::atan2_of_roots_in_range(s_len, c_len, s2, c2, precision) - plan.offset;
        // The polar angles of C and S, or None for operands the polynomial does not take (a
        // zero, tiny or NaN C or S: at lock, or a degenerate q).
        let polar = trig::atan2_pair([cy, sy], [cx, sx], precision);
        let distance_to_lock = {
            let (d_lo, d_hi) = (
                (middle - plan.locks[0]).abs(),
                (middle - plan.locks[1]).abs(),
            );
            if d_lo < d_hi {
                d_lo
            } else {
                d_hi
            }
        };
        let angles = match polar {
            Some([h_c, h_s]) if distance_to_lock > snap => {
                // Half sum and half difference of the outer angles (intrinsic order);
                // Tait-Bryan: q_k entered multiplied by e, so the third angle carries the sign e.
                let (half_sum, half_diff) = if plan.flags & PROPER != 0 {
                    (h_c, h_s)
                } else {
                    (h_s, h_c)
                };
                let [first, third] = outer_angles(half_sum, half_diff, plan.third_sign);
                if plan.flags & EXTRINSIC != 0 {
                    [third, middle, first]
                } else {
                    [first, middle, third]
                }
            }
            _ => euler_angles_at_lock(q, plan, snap, precision),
        };
        EulerAngles::new(convention, angles.map(T::from_f64))
    }
}

/// `q / |q|`, out of line (`to_euler`'s rescaling of tiny and huge quaternions; a zero or
/// non-finite `q` becomes NaN).
#[cold]
#[inline(never)]
fn normalized(q: [f64; 4]) -> [f64; 4] {
    Quat::from_array(q).normalize().to_array()
}

/// The two 2-vectors of Bernardes and Viollet for `q = [x, y, z, w]` in the convention of
/// `plan`: `[C_x, C_y, S_x, S_y]` with `C = (w - q_j, q_i - e q_k)`, `S = (w + q_j, q_i + e
/// q_k)` (Tait-Bryan) or `C = (w, q_i)`, `S = (q_j, e q_k)` (proper).
#[inline(always)]
fn half_angle_vectors(q: [f64; 4], plan: &Plan) -> [f64; 4] {
    let [i, j, k] = plan.axes.map(|a| a as usize & 3);
    let (w, qi, qj, qk) = (q[3], q[i], q[j], q[k] * plan.sign);
    if plan.flags & PROPER != 0 {
        [w, qi, qj, qk]
    } else {
        [w - qj, qi - qk, w + qj, qi + qk]
    }
}

/// `x` wrapped into [-pi, pi] for `|x| <= 2 pi` (a sum or difference of two angles in [-pi,
/// pi], or twice one): `x -+ TAU`, the same value as [`Real::wrap_angle`] gives there, without
/// its `round` (a library call on plain SSE2). NaN stays NaN.
#[inline(always)]
fn wrap_sum(x: f64) -> f64 {
    use core::f64::consts::{PI, TAU};
    // Branch-free: subtract TAU, -TAU or +0 (x - +0 is x, also for -0 and NaN).
    let up = ((x > PI) as u64).wrapping_neg();
    let down = ((x < -PI) as u64).wrapping_neg();
    x - f64::from_bits((TAU.to_bits() & up) | ((-TAU).to_bits() & down))
}

/// [`Quat::to_euler`]'s angles of `q` (`|q|^2` in [1e-30, 1e30], or NaN) where the middle
/// angle is within `snap` of a lock value, or where `C` or `S` is zero, tiny or NaN (the
/// operands the two-lane `atan2` does not take): the middle angle snapped onto the lock,
/// the third angle set to zero and the whole rotation about the locked axis given to the
/// first; elsewhere (a NaN `q`, or `snap` exceeded after all) the angles of the formula, with
/// the library `atan2` for special operands. Out of line: rare for the inputs of
/// animation and sensors.
#[cold]
#[inline(never)]
fn euler_angles_at_lock(q: [f64; 4], plan: &Plan, snap: f64, precision: Precision) -> [f64; 3] {
    let proper = plan.flags & PROPER != 0;
    let extrinsic = plan.flags & EXTRINSIC != 0;
    let [cx, cy, sx, sy] = half_angle_vectors(q, plan);
    let (c2, s2) = (cx * cx + cy * cy, sx * sx + sy * sy);
    let (c_len, s_len) = (c2.sqrt(), s2.sqrt());
    let mut middle = 2.0 * trig::atan2_of_roots(s_len, c_len, s2, c2, precision) - plan.offset;
    let h_c = trig::atan2(cy, cx, precision);
    let h_s = trig::atan2(sy, sx, precision);
    // Half sum and half difference of the outer angles (intrinsic order).
    let (half_sum, half_diff) = if proper { (h_c, h_s) } else { (h_s, h_c) };
    // Recognise the lock at the rounding level of the quaternion itself (an exactly
    // singular matrix such as R_y(pi/2) reaches here with |S| ~ 1e-16, not 0), and snap
    // the middle angle onto it: that moves the rotation by at most LOCK_SNAP.
    let [lo, hi] = plan.locks;
    if (middle - lo).abs() <= snap {
        middle = lo;
    } else if (middle - hi).abs() <= snap {
        middle = hi;
    }
    let locked = middle == lo || middle == hi;
    let (first, third) = if locked {
        // Only one half-angle is defined: the polar angle of the longer of C and S. The
        // intrinsic angles are (hs + hd, hs - hd); setting the user's third angle to zero
        // means the intrinsic third for intrinsic conventions and the intrinsic first for
        // extrinsic ones (which were reversed).
        let h = if c_len >= s_len { h_c } else { h_s };
        let defined_is_sum = if proper {
            c_len >= s_len
        } else {
            s_len >= c_len
        };
        match (extrinsic, defined_is_sum) {
            (false, _) => (2.0 * h, 0.0),
            (true, true) => (0.0, 2.0 * h),
            (true, false) => (0.0, -2.0 * h),
        }
    } else {
        (half_sum + half_diff, half_sum - half_diff)
    };
    let third = if locked && !extrinsic {
        // The user's third angle at lock: exactly +0, not the -0 the sign could make.
        0.0
    } else if proper {
        third
    } else {
        // Tait-Bryan: q_k entered multiplied by e, so the third angle carries the sign e.
        third * plan.sign
    };
    let (first, third) = (wrap_sum(first), wrap_sum(third));
    if extrinsic {
        [third, middle, first]
    } else {
        [first, middle, third]
    }
}

/// What [`Quat::to_euler`] needs to know of a convention, precomputed for all of them
/// ([`PLANS`]) so that the dispatch on the convention is one table load: the intrinsic axes
/// `(i, j, k)` (for an extrinsic sequence those of its reversed, intrinsic dual; for a proper
/// one `k` is the third axis, not `i`), the lock values, and the signs as bit masks.
#[derive(Clone, Copy)]
struct Plan {
    /// [`EulerConvention::lock_angles`].
    locks: [f64; 2],
    /// What is subtracted from `2 atan2(|S|, |C|)`: `pi/2` (Tait-Bryan) or `+0` (proper,
    /// where `x - 0 = x` for every `x`).
    offset: f64,
    /// The sign `e` of the permutation `(i, j, k)`: `1.0` for the cyclic orders `xyz`, `yzx`,
    /// `zxy`, else `-1.0`.
    sign: f64,
    /// The sign bit (`-0.0`) where the third angle's `hs - hd` is negated (Tait-Bryan with
    /// `e = -1`), else `+0.0`.
    third_sign: f64,
    /// `i`, `j`, `k`, each `& 3`.
    axes: [u8; 3],
    /// [`PROPER`], [`EXTRINSIC`].
    flags: u8,
}

/// [`Plan`] flag: first and third axes equal.
const PROPER: u8 = 1;
/// [`Plan`] flag: an extrinsic convention.
const EXTRINSIC: u8 = 4;

/// The [`Plan`] of each convention at index `9 a + 3 b + c + 27 extrinsic` (`a, b, c` the
/// axes as written); entries with two equal consecutive axes, and those beyond 53, are
/// unused (64 entries, so that the index is taken `& 63` without a bounds check).
const PLANS: [Plan; 64] = {
    let mut t = [Plan {
        locks: [0.0; 2],
        offset: 0.0,
        sign: 1.0,
        third_sign: 0.0,
        axes: [0; 3],
        flags: 0,
    }; 64];
    let mut n = 0;
    while n < 54 {
        let (a, b, c, ext) = (n % 27 / 9, n % 9 / 3, n % 3, n >= 27);
        let (i, j, k_given) = if ext { (c, b, a) } else { (a, b, c) };
        let proper = i == k_given;
        let k = if proper { (3 + 3 - i - j) % 3 } else { k_given };
        let cyclic = (j + 3 - i) % 3 == 1;
        let (locks, offset) = if proper {
            ([0.0, core::f64::consts::PI], 0.0)
        } else {
            (
                [-core::f64::consts::FRAC_PI_2, core::f64::consts::FRAC_PI_2],
                core::f64::consts::FRAC_PI_2,
            )
        };
        t[n] = Plan {
            locks,
            offset,
            sign: if cyclic { 1.0 } else { -1.0 },
            third_sign: if proper || cyclic { 0.0 } else { -0.0 },
            axes: [i as u8, j as u8, k as u8],
            flags: (proper as u8) * PROPER + (ext as u8) * EXTRINSIC,
        };
        n += 1;
    }
    t
};

/// The [`Plan`] of `convention`.
#[inline(always)]
fn plan(convention: EulerConvention) -> &'static Plan {
    let [a, b, c] = convention.axes.map(Axis::index);
    let ext = matches!(convention.frame, Frame::Extrinsic) as usize;
    &PLANS[(9 * a + 3 * b + c + 27 * ext) & 63]
}

impl<T: Real> RotationMatrix<T> {
    /// The Euler angles of this rotation (through Shepperd's quaternion and
    /// [`Quat::to_euler`]).
    #[inline]
    pub fn to_euler(&self, convention: EulerConvention) -> EulerAngles<T> {
        self.to_quat().to_euler(convention)
    }

    /// The rotation matrix from Euler angles.
    #[inline]
    pub fn from_euler(convention: EulerConvention, angles: [T; 3]) -> Self {
        EulerAngles::new(convention, angles).to_rotation_matrix()
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::vec::Vec;

    use crate::testing::rng::Lcg;

    #[test]
    fn round_trip_every_convention() {
        let mut s = Lcg(7);
        for conv in EulerConvention::ALL {
            for _ in 0..200 {
                let q = Quat::new(
                    s.unit() - 0.5,
                    s.unit() - 0.5,
                    s.unit() - 0.5,
                    s.unit() - 0.5,
                )
                .normalize();
                let e = q.to_euler(conv);
                let back = e.to_quat();
                assert!(back.eq_rotation(q, 1e-15), "{conv} {q:?} {e:?} {back:?}");
                // The middle angle ranges between the two lock values.
                let [lo, hi] = conv.lock_angles::<f64>();
                assert!(e.angles[1] >= lo && e.angles[1] <= hi, "{conv} {e:?}");
                assert!(e.angles[0].abs() <= f64::PI && e.angles[2].abs() <= f64::PI);
            }
        }
    }

    #[test]
    fn degenerate_quaternions_give_nan_and_scale_does_not_matter() {
        let conv = EulerConvention::INTRINSIC_ZYX;
        for q in [
            Quat::new(0.0, 0.0, 0.0, 0.0f64),
            Quat::new(f64::INFINITY, 0.0, 0.0, 1.0),
            Quat::new(f64::NAN, 0.0, 0.0, 1.0),
        ] {
            assert!(q.to_euler(conv).angles.iter().all(|a| a.is_nan()), "{q:?}");
        }
        let q32 = Quat::new(0.0, 0.0, 0.0, 0.0f32);
        assert!(q32.to_euler(conv).angles.iter().all(|a| a.is_nan()));
        // Unnormalised, tiny and huge quaternions give the angles of q / |q|.
        let q = Quat::new(0.1, -0.2, 0.3, 0.9f64);
        let want = q.normalize().to_euler(conv).angles;
        for scale in [1.0, 3.0, 1e-200, 1e200] {
            let got = (q * scale).to_euler(conv).angles;
            for k in 0..3 {
                assert!(
                    (got[k] - want[k]).abs() <= 4e-16,
                    "{scale} {got:?} {want:?}"
                );
            }
        }
        // f32 locks at the f32 lock values.
        let e = EulerAngles::new(conv, [0.3f32, core::f32::consts::FRAC_PI_2, 0.0]);
        let back = e.to_quat().to_euler(conv);
        assert!(back.is_gimbal_locked(), "{back:?}");
    }

    #[test]
    fn exact_lock_sets_third_angle_zero() {
        for conv in EulerConvention::ALL {
            for lock in conv.lock_angles::<f64>() {
                for first in [0.0, 0.7, -2.5, 3.0] {
                    let q = EulerAngles::new(conv, [first, lock, 0.4]).to_quat();
                    // The quaternion of (first, lock, 0.4) is within rounding of the lock;
                    // extraction either reports the lock (third angle 0) or returns exact
                    // outer angles; both must reproduce the rotation.
                    let e = q.to_euler(conv);
                    assert!(e.to_quat().eq_rotation(q, 2e-15), "{conv} {e:?}");
                    if e.is_gimbal_locked() {
                        assert_eq!(e.angles[2], 0.0, "{conv} {e:?}");
                    }
                }
            }
        }
        // An exactly singular rotation: R_y(pi/2) as an exact matrix, ZYX and xyz.
        let m = crate::Mat3::from_rows_array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]);
        let r = RotationMatrix::from_mat3(m).unwrap();
        for conv in [
            EulerConvention::INTRINSIC_ZYX,
            EulerConvention::EXTRINSIC_XYZ,
        ] {
            let e = r.to_euler(conv);
            assert!(e.is_gimbal_locked(), "{conv} {e:?}");
            assert_eq!(e.angles[2], 0.0);
            assert!(
                e.to_rotation_matrix().max_abs_diff(&r) < 1e-15,
                "{conv} {e:?}"
            );
        }
    }

    /// `to_euler` by the lock path alone (which takes every quaternion: away from lock it
    /// computes the plain formula, with the scalar `atan2` kernel).
    fn reference_euler<T: Real>(q: Quat<T>, conv: EulerConvention) -> [T; 3] {
        let precision = Precision::for_epsilon(T::EPSILON.to_f64());
        let snap = LOCK_SNAP_ULPS * T::EPSILON.to_f64();
        let q = [q.x, q.y, q.z, q.w].map(T::to_f64);
        let q = if (1e-30..=1e30).contains(&Quat::from_array(q).length_squared()) {
            q
        } else {
            normalized(q)
        };
        euler_angles_at_lock(q, plan(conv), snap, precision).map(T::from_f64)
    }

    /// Quaternions for the comparison: random ones (unit and not), ones at and near every
    /// lock of every convention (built from angles, also perturbed by a few ulps of the
    /// snap), axis rotations with signed zeros, and degenerate ones.
    fn comparison_quats(conv: EulerConvention) -> Vec<Quat<f64>> {
        let mut s = Lcg(99);
        let mut v = Vec::new();
        for _ in 0..300 {
            let q = Quat::new(
                s.unit() - 0.5,
                s.unit() - 0.5,
                s.unit() - 0.5,
                s.unit() - 0.5,
            );
            v.push(q);
            v.push(q.normalize());
        }
        for lock in conv.lock_angles::<f64>() {
            for d in [
                0.0, 1e-16, -1e-16, 4e-16, -9e-16, 1e-15, 1e-7, -1e-7, 3.5e-7, -5e-7,
            ] {
                for first in [0.0, 0.7, -2.5, 3.0, core::f64::consts::PI] {
                    for third in [0.0, 0.4, -1.3] {
                        v.push(EulerAngles::new(conv, [first, lock + d, third]).to_quat());
                    }
                }
            }
        }
        let z = [0.0, -0.0, 1.0, -1.0, core::f64::consts::FRAC_1_SQRT_2];
        for x in z {
            for y in z {
                for w in z {
                    v.push(Quat::new(x, y, -0.0, w));
                    v.push(Quat::new(y, -0.0, x, w));
                    v.push(Quat::new(-0.0, x, y, w));
                }
            }
        }
        v.extend([
            Quat::new(0.0, 0.0, 0.0, 0.0),
            Quat::new(f64::INFINITY, 0.0, 0.0, 1.0),
            Quat::new(f64::NAN, 0.0, 0.0, 1.0),
            Quat::new(0.0, 0.0, f64::NAN, 1.0),
        ]);
        v
    }

    #[test]
    fn same_bits_as_the_reference() {
        // to_euler (the two-lane polar angles away from lock) against the lock path's scalar
        // formula, bit for bit, in both precisions, at every scale (|q|^2 outside [1e-30,
        // 1e30], and near its ends, are normalised first).
        let same = |a: [f64; 3], b: [f64; 3]| {
            (0..3).all(|k| a[k].to_bits() == b[k].to_bits() || (a[k].is_nan() && b[k].is_nan()))
        };
        let same32 = |a: [f32; 3], b: [f32; 3]| {
            (0..3).all(|k| a[k].to_bits() == b[k].to_bits() || (a[k].is_nan() && b[k].is_nan()))
        };
        let mut fast = 0usize;
        for conv in EulerConvention::ALL {
            for q in comparison_quats(conv) {
                for scale in [
                    1.0, 1e-200, 1e-20, 0.9e-15, 1.1e-15, 0.9e15, 1.1e15, 1e20, 1e200,
                ] {
                    let q = q * scale;
                    let e = q.to_euler(conv);
                    fast += (!e.is_gimbal_locked() && e.angles[0].is_finite()) as usize;
                    let (got, want) = (e.angles, reference_euler(q, conv));
                    assert!(same(got, want), "{conv} {q:?} {got:?} {want:?}");
                    let q32 = Quat::new(q.x as f32, q.y as f32, q.z as f32, q.w as f32);
                    let (got, want) = (q32.to_euler(conv).angles, reference_euler(q32, conv));
                    assert!(same32(got, want), "{conv} {q32:?} {got:?} {want:?}");
                }
            }
        }
        // Most of the cases are away from lock.
        assert!(fast > 24 * 600, "{fast}");
    }
}
