//! [`AxisConvention`]: which physical direction each coordinate axis points in (`FLU`, `RDF`,
//! `ENU`, ...), and [`AxisChange`]: the exact change of coordinates between two of them.

use core::fmt;
use core::str::FromStr;

use crate::{Error, Mat3, Real, RotationMatrix, Vec3};

/// The two letter sets an axis code can be written in.
///
/// Body codes use `R L U D F B` (right, left, up, down, forward, back): directions relative to
/// a vehicle, a camera or a game object. World codes use `E W N S U D` (east, west, north,
/// south, up, down): directions fixed to the Earth. A conversion stays inside one alphabet:
/// turning "north" into "forward" needs a heading, which a code does not carry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AxisAlphabet {
    /// `R L U D F B`; the reference basis (identity change) is `FLU`.
    Body,
    /// `E W N S U D`; the reference basis (identity change) is `ENU`.
    World,
}

/// Whether `x × y = z` (right-handed) or `x × y = -z` (left-handed) for a frame's axes, with
/// the cross product taken by the right-hand rule in physical space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Handedness {
    /// `x × y = z`: ROS, OpenCV, OpenGL, glTF, aerospace body and NED.
    Right,
    /// `x × y = -z`: Unity, DirectX, Unreal.
    Left,
}

impl Handedness {
    /// `"right-handed"` or `"left-handed"`.
    pub const fn name(self) -> &'static str {
        match self {
            Handedness::Right => "right-handed",
            Handedness::Left => "left-handed",
        }
    }
}

/// The letters of each alphabet: `LETTERS[alphabet][k][s]` is the direction of reference axis
/// `k` (0, 1, 2) on its positive (`s = 0`) or negative (`s = 1`) side. The reference bases
/// `FLU` and `ENU` are right-handed.
const LETTERS: [[[u8; 2]; 3]; 2] = [
    [[b'F', b'B'], [b'L', b'R'], [b'U', b'D']],
    [[b'E', b'W'], [b'N', b'S'], [b'U', b'D']],
];

/// An axis convention: the physical directions of a frame's `+x`, `+y` and `+z` axes, written
/// as a three-letter code.
///
/// `FLU` is x forward, y left, z up (ROS, REP 103); `RDF` is x right, y down, z forward
/// (OpenCV); `RUF` is x right, y up, z forward (Unity, left-handed). Any code with one letter
/// from each of the three direction pairs is valid: 48 body codes over `R L U D F B` and 48
/// world codes over `E W N S U D` ([`AxisAlphabet`]). The handedness follows from the code
/// ([`handedness`](Self::handedness)): half of each 48 are right-handed.
///
/// Parse a code or a named alias with [`parse`](Self::parse) (case-insensitive): `ros` = `FLU`,
/// `frd` = `FRD`, `opencv` = `ros-optical` = `RDF`, `opengl` = `threejs` = `RUB`, `unity` =
/// `directx` = `RUF`, `unreal` = `FRU`, `gltf` = `LUF`, and the world codes `enu`, `ned`,
/// `nwu`, ... ([`ALIASES`](Self::ALIASES)).
///
/// The matrix `C` of a convention ([`basis`](Self::basis)) has the physical directions of the
/// axes as its columns, in the alphabet's reference basis (`FLU` or `ENU`), so that a vector's
/// physical components are `C v`. It is a signed permutation matrix, so every change of
/// convention ([`change_to`](Self::change_to)) moves and negates numbers without rounding.
///
/// ```
/// use versor::{AxisConvention, Handedness, Vec3};
/// let unity = AxisConvention::parse("Unity")?;
/// assert_eq!(unity, AxisConvention::RUF);
/// assert_eq!(unity.handedness(), Handedness::Left);
/// // One metre forward and two up in Unity is x = 1, z = 2 in ROS.
/// let v = unity.change_to(AxisConvention::FLU)?.vector(Vec3::new(0.0, 2.0, 1.0));
/// assert_eq!(v, Vec3::new(1.0, 0.0, 2.0));
/// # Ok::<(), versor::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AxisConvention {
    alphabet: AxisAlphabet,
    /// `dirs[i] = 2 k + s`: axis `i` points along reference axis `k`, negated when `s = 1`.
    dirs: [u8; 3],
}

/// Parses three upper-case letters in one alphabet, each reference axis used once.
const fn from_letters(code: [u8; 3], alphabet: AxisAlphabet) -> Option<AxisConvention> {
    let letters = &LETTERS[alphabet as usize];
    let mut dirs = [0u8; 3];
    let mut used = [false; 3];
    let mut i = 0;
    while i < 3 {
        let mut found = false;
        let mut k = 0;
        while k < 3 {
            let mut s = 0;
            while s < 2 {
                if letters[k][s] == code[i] && !used[k] {
                    used[k] = true;
                    dirs[i] = (2 * k + s) as u8;
                    found = true;
                }
                s += 1;
            }
            k += 1;
        }
        if !found {
            return None;
        }
        i += 1;
    }
    Some(AxisConvention { alphabet, dirs })
}

/// A code known to be valid, for the constants.
const fn known(code: &[u8; 3], alphabet: AxisAlphabet) -> AxisConvention {
    match from_letters(*code, alphabet) {
        Some(c) => c,
        None => panic!("invalid axis code"),
    }
}

impl AxisConvention {
    /// `FLU`: x forward, y left, z up. ROS body frames (REP 103); right-handed.
    pub const FLU: Self = known(b"FLU", AxisAlphabet::Body);
    /// `FRD`: x forward, y right, z down. Aerospace body frames (PX4, ArduPilot); right-handed.
    pub const FRD: Self = known(b"FRD", AxisAlphabet::Body);
    /// `RDF`: x right, y down, z forward. OpenCV cameras and ROS optical frames; right-handed.
    pub const RDF: Self = known(b"RDF", AxisAlphabet::Body);
    /// `RUB`: x right, y up, z back (the camera looks along -z). OpenGL and three.js;
    /// right-handed.
    pub const RUB: Self = known(b"RUB", AxisAlphabet::Body);
    /// `RUF`: x right, y up, z forward. Unity and DirectX; left-handed.
    pub const RUF: Self = known(b"RUF", AxisAlphabet::Body);
    /// `FRU`: x forward, y right, z up. Unreal Engine; left-handed.
    pub const FRU: Self = known(b"FRU", AxisAlphabet::Body);
    /// `LUF`: x left, y up, z forward (the asset's front is +z, its right is -x). glTF;
    /// right-handed.
    pub const LUF: Self = known(b"LUF", AxisAlphabet::Body);
    /// `ENU`: x east, y north, z up. ROS world frames (REP 103); right-handed.
    pub const ENU: Self = known(b"ENU", AxisAlphabet::World);
    /// `NED`: x north, y east, z down. Aerospace world frames; right-handed.
    pub const NED: Self = known(b"NED", AxisAlphabet::World);
    /// `NWU`: x north, y west, z up; right-handed.
    pub const NWU: Self = known(b"NWU", AxisAlphabet::World);

    /// The named aliases [`parse`](Self::parse) accepts besides the codes: `(name, convention,
    /// where it is used)`. Names are matched case-insensitively.
    pub const ALIASES: [(&'static str, Self, &'static str); 12] = [
        ("ros", Self::FLU, "ROS body frames (REP 103)"),
        ("frd", Self::FRD, "aerospace body frames (PX4, ArduPilot)"),
        ("opencv", Self::RDF, "OpenCV cameras"),
        (
            "ros-optical",
            Self::RDF,
            "ROS camera optical frames (REP 103)",
        ),
        ("opengl", Self::RUB, "OpenGL cameras (looking along -z)"),
        ("threejs", Self::RUB, "three.js"),
        ("unity", Self::RUF, "Unity"),
        ("directx", Self::RUF, "DirectX"),
        ("unreal", Self::FRU, "Unreal Engine"),
        (
            "gltf",
            Self::LUF,
            "glTF assets (+z the front, -x the right)",
        ),
        ("enu", Self::ENU, "ROS world frames (REP 103)"),
        ("ned", Self::NED, "aerospace world frames"),
    ];

    /// Parses an axis code (`"FLU"`, `"ned"`) or an alias (`"unity"`, `"ROS-Optical"`),
    /// case-insensitively.
    ///
    /// # Errors
    /// [`Error::InvalidAxisCode`] when the text is neither an alias nor three letters of one
    /// alphabet with each direction pair used once (`"FLX"`, `"FFU"`, `"FNU"`, `"FL"`).
    pub fn parse(s: &str) -> Result<Self, Error> {
        let s = s.trim();
        if let Some((_, c, _)) = Self::ALIASES
            .iter()
            .find(|(name, _, _)| name.eq_ignore_ascii_case(s))
        {
            return Ok(*c);
        }
        let code: [u8; 3] = s
            .as_bytes()
            .try_into()
            .map_err(|_| Error::InvalidAxisCode)?;
        let code = code.map(|b| b.to_ascii_uppercase());
        from_letters(code, AxisAlphabet::Body)
            .or_else(|| from_letters(code, AxisAlphabet::World))
            .ok_or(Error::InvalidAxisCode)
    }

    /// All 48 codes of an alphabet, in a fixed order (by the x letter, then y, then z).
    pub fn all(alphabet: AxisAlphabet) -> [Self; 48] {
        let mut out = [Self::FLU; 48];
        let mut n = 0;
        for d0 in 0..6u8 {
            for d1 in 0..6u8 {
                for d2 in 0..6u8 {
                    let (k0, k1, k2) = (d0 / 2, d1 / 2, d2 / 2);
                    if k0 != k1 && k1 != k2 && k0 != k2 {
                        out[n] = Self {
                            alphabet,
                            dirs: [d0, d1, d2],
                        };
                        n += 1;
                    }
                }
            }
        }
        out
    }

    /// The alphabet the code is written in.
    pub const fn alphabet(self) -> AxisAlphabet {
        self.alphabet
    }

    /// The code's three upper-case letters (`*b"FLU"`).
    pub const fn code(self) -> [u8; 3] {
        let l = &LETTERS[self.alphabet as usize];
        let d = self.dirs;
        [
            l[(d[0] / 2) as usize][(d[0] % 2) as usize],
            l[(d[1] / 2) as usize][(d[1] % 2) as usize],
            l[(d[2] / 2) as usize][(d[2] % 2) as usize],
        ]
    }

    /// The letter of axis `i` (0 for x, 1 for y, 2 for z; taken modulo 3).
    pub const fn letter(self, i: usize) -> char {
        self.code()[i % 3] as char
    }

    /// The reference axis (0, 1, 2 of `FLU` or `ENU`) that axis `i` lies along, and whether it
    /// points to its negative side.
    pub(crate) const fn direction(self, i: usize) -> (usize, bool) {
        let d = self.dirs[i];
        ((d / 2) as usize, d % 2 == 1)
    }

    /// The determinant of the basis matrix `C`: `+1` right-handed, `-1` left-handed.
    const fn sign(self) -> i8 {
        let [a, b, c] = [self.dirs[0] / 2, self.dirs[1] / 2, self.dirs[2] / 2];
        // An even permutation of (0, 1, 2) is a rotation of it.
        let even = (a + 1) % 3 == b && (b + 1) % 3 == c;
        let flips = self.dirs[0] % 2 + self.dirs[1] % 2 + self.dirs[2] % 2;
        if even == flips.is_multiple_of(2) {
            1
        } else {
            -1
        }
    }

    /// Right- or left-handed: the sign of `det C`, the sign of the permutation of the reference
    /// axes times the number of negated axes' parity.
    ///
    /// ```
    /// use versor::{AxisConvention, Handedness};
    /// assert_eq!(AxisConvention::FLU.handedness(), Handedness::Right);
    /// assert_eq!(AxisConvention::RUF.handedness(), Handedness::Left);
    /// assert_eq!(AxisConvention::NED.handedness(), Handedness::Right);
    /// ```
    pub const fn handedness(self) -> Handedness {
        if self.sign() > 0 {
            Handedness::Right
        } else {
            Handedness::Left
        }
    }

    /// The basis matrix `C`: column `i` is the physical direction of axis `i` in the
    /// alphabet's reference basis (`FLU` or `ENU`). A signed permutation matrix, `det C` the
    /// handedness.
    pub fn basis<T: Real>(self) -> Mat3<T> {
        let col = |i: usize| {
            let (k, neg) = self.direction(i);
            let u = Vec3::<T>::unit(k);
            if neg {
                -u
            } else {
                u
            }
        };
        Mat3::from_cols(col(0), col(1), col(2))
    }

    /// The change of coordinates from this convention to `to`: `v_to = C_to^T C_self v_self`,
    /// the same physical vector in the other axes.
    ///
    /// # Errors
    /// [`Error::AlphabetMismatch`] when one code is a world code and the other a body code
    /// (relating them needs a heading).
    pub fn change_to(self, to: Self) -> Result<AxisChange, Error> {
        if self.alphabet != to.alphabet {
            return Err(Error::AlphabetMismatch);
        }
        // Row j of C_to^T picks reference axis k_j of C_self v, which is ± v_i for the axis i
        // of `self` along k_j.
        let mut src = [0u8; 3];
        let mut neg = [false; 3];
        for j in 0..3 {
            let (k, neg_to) = to.direction(j);
            let i = (0..3)
                .find(|&i| self.direction(i).0 == k)
                .unwrap_or_default();
            src[j] = i as u8;
            neg[j] = neg_to != self.direction(i).1;
        }
        Ok(AxisChange { src, neg })
    }
}

impl fmt::Display for AxisConvention {
    /// The three-letter code, `FLU`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let c = self.code();
        write!(f, "{}{}{}", c[0] as char, c[1] as char, c[2] as char)
    }
}

impl FromStr for AxisConvention {
    type Err = Error;
    /// As [`AxisConvention::parse`].
    fn from_str(s: &str) -> Result<Self, Error> {
        Self::parse(s)
    }
}

/// A change of axis convention: a signed permutation `M = C_to^T C_from` of coordinates,
/// `v_to[j] = ± v_from[src[j]]`.
///
/// Applying it moves and negates numbers and never rounds, so a conversion and its
/// [`inverse`](Self::inverse) give the input back bit for bit (signed zeros and NaNs
/// included). Made by [`AxisConvention::change_to`].
///
/// ```
/// use versor::{AxisConvention, Vec3};
/// // A point 2 m in front of an OpenCV camera and 1 m below its centre, in OpenGL axes.
/// let m = AxisConvention::RDF.change_to(AxisConvention::RUB)?;
/// assert_eq!(m.vector(Vec3::new(0.0, 1.0, 2.0)), Vec3::new(0.0, -1.0, -2.0));
/// assert!(m.preserves_handedness());
/// # Ok::<(), versor::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AxisChange {
    /// Output coordinate `j` is input coordinate `src[j]`, ...
    src: [u8; 3],
    /// ... negated when `neg[j]`.
    neg: [bool; 3],
}

impl AxisChange {
    /// No change.
    pub const IDENTITY: Self = Self {
        src: [0, 1, 2],
        neg: [false; 3],
    };

    /// Coordinate `j` of the output: `± x[src[j]]`, negated exactly.
    #[inline]
    fn pick<T: Real>(&self, j: usize, x: [T; 3]) -> T {
        let v = x[self.src[j] as usize];
        if self.neg[j] {
            -v
        } else {
            v
        }
    }

    /// The vector (or point: a change of axes keeps the origin) in the new axes, `M v`. Exact.
    #[inline]
    pub fn vector<T: Real>(&self, v: Vec3<T>) -> Vec3<T> {
        let a = v.to_array();
        Vec3::new(self.pick(0, a), self.pick(1, a), self.pick(2, a))
    }

    /// Where output coordinate `j` comes from: `(src[j], negated)`. The matrix conversions
    /// copy row `src[j]` (or column) of their input, negated or not.
    #[inline]
    pub(crate) fn row_source(&self, j: usize) -> (usize, bool) {
        (self.src[j] as usize, self.neg[j])
    }

    /// The matrix `M = C_to^T C_from` (a signed permutation matrix).
    pub fn matrix<T: Real>(&self) -> Mat3<T> {
        let row = |j: usize| {
            let u = Vec3::<T>::unit(self.src[j] as usize);
            if self.neg[j] {
                -u
            } else {
                u
            }
        };
        Mat3::from_rows(row(0), row(1), row(2))
    }

    /// `det M = ±1`: `+1` when the two conventions have the same handedness.
    pub fn determinant(&self) -> i8 {
        let [a, b, c] = self.src;
        let even = (a + 1) % 3 == b && (b + 1) % 3 == c;
        let flips = self.neg.iter().filter(|&&n| n).count();
        if even == flips.is_multiple_of(2) {
            1
        } else {
            -1
        }
    }

    /// Whether both conventions have the same handedness (`det M = +1`): then `M` is a
    /// rotation ([`to_rotation_matrix`](Self::to_rotation_matrix)).
    pub fn preserves_handedness(&self) -> bool {
        self.determinant() > 0
    }

    /// `M` as a rotation, for two conventions of the same handedness: `to_from_from`, the
    /// rotation part of the rigid transform between two frames at one point that differ only
    /// in how their axes are named (a ROS camera link and its optical frame).
    ///
    /// # Errors
    /// [`Error::HandednessMismatch`] when the handedness changes (`M` is a reflection).
    pub fn to_rotation_matrix<T: Real>(&self) -> Result<RotationMatrix<T>, Error> {
        if !self.preserves_handedness() {
            return Err(Error::HandednessMismatch);
        }
        Ok(RotationMatrix::from_orthonormal_unchecked(self.matrix()))
    }

    /// The change back, `M^T`.
    pub fn inverse(&self) -> Self {
        let mut out = Self::IDENTITY;
        for j in 0..3 {
            let i = self.src[j] as usize;
            out.src[i] = j as u8;
            out.neg[i] = self.neg[j];
        }
        out
    }

    /// The composition "first `other`, then `self`": `M_self M_other`.
    pub fn after(&self, other: &Self) -> Self {
        let mut out = Self::IDENTITY;
        for j in 0..3 {
            let (i, n) = self.row_source(j);
            let (k, m) = other.row_source(i);
            out.src[j] = k as u8;
            out.neg[j] = n != m;
        }
        out
    }

    /// Whether this is the identity.
    pub fn is_identity(&self) -> bool {
        *self == Self::IDENTITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_parse_and_print() {
        for alphabet in [AxisAlphabet::Body, AxisAlphabet::World] {
            let all = AxisConvention::all(alphabet);
            let right = all
                .iter()
                .filter(|c| c.handedness() == Handedness::Right)
                .count();
            assert_eq!(right, 24);
            for (n, c) in all.iter().enumerate() {
                let code = c.code();
                let text = core::str::from_utf8(&code).unwrap();
                let lower = code.map(|b| b.to_ascii_lowercase());
                assert_eq!(AxisConvention::parse(text), Ok(*c));
                assert_eq!(
                    AxisConvention::parse(core::str::from_utf8(&lower).unwrap()),
                    Ok(*c)
                );
                // The handedness is det C.
                assert_eq!(c.basis::<f64>().determinant(), f64::from(c.sign()));
                assert!(all[..n].iter().all(|d| d != c), "{text} twice");
            }
        }
        for bad in ["FLX", "FFU", "FBU", "FNU", "FL", "FLUR", "", "rosx", "UDF"] {
            assert_eq!(
                AxisConvention::parse(bad),
                Err(Error::InvalidAxisCode),
                "{bad}"
            );
        }
        assert_eq!(
            AxisConvention::parse("ROS-Optical"),
            Ok(AxisConvention::RDF)
        );
        assert_eq!(AxisConvention::parse("nwu"), Ok(AxisConvention::NWU));
        assert_eq!(AxisConvention::NWU.alphabet(), AxisAlphabet::World);
    }

    #[test]
    fn named_handedness() {
        use AxisConvention as A;
        for (c, h) in [
            (A::FLU, Handedness::Right),
            (A::FRD, Handedness::Right),
            (A::RDF, Handedness::Right),
            (A::RUB, Handedness::Right),
            (A::LUF, Handedness::Right),
            (A::ENU, Handedness::Right),
            (A::NED, Handedness::Right),
            (A::NWU, Handedness::Right),
            (A::RUF, Handedness::Left),
            (A::FRU, Handedness::Left),
        ] {
            assert_eq!(c.handedness(), h, "{c}");
        }
    }

    #[test]
    fn change_is_the_matrix_product() {
        for a in AxisConvention::all(AxisAlphabet::Body) {
            for b in AxisConvention::all(AxisAlphabet::Body) {
                let m = a.change_to(b).unwrap();
                let expected = b.basis::<f64>().transpose() * a.basis::<f64>();
                assert_eq!(m.matrix::<f64>(), expected, "{a} -> {b}");
                assert_eq!(m.inverse(), b.change_to(a).unwrap());
                assert_eq!(f64::from(m.determinant()), expected.determinant());
                assert!(m.after(&m.inverse()).is_identity());
                for c in [
                    AxisConvention::FLU,
                    AxisConvention::RUF,
                    AxisConvention::LUF,
                ] {
                    let two_steps = b.change_to(c).unwrap().after(&m);
                    assert_eq!(two_steps, a.change_to(c).unwrap(), "{a} -> {b} -> {c}");
                }
            }
        }
        assert_eq!(
            AxisConvention::ENU.change_to(AxisConvention::FLU),
            Err(Error::AlphabetMismatch)
        );
    }
}
