//! Shared test helpers: one tolerance check that prints the actual difference, per-precision
//! epsilons, a reader for the scipy reference vectors, and f32/f64 instantiation.
#![allow(dead_code)]

use versor::{Affine3, Mat3, Mat4, Quat, Real, RotationMatrix, Vec3, Vec4};

/// The largest element difference between two values, as f64.
pub trait MaxDiff {
    /// `max_i |a_i - b_i|` (quaternions: sign-sensitive; use [`RotDiff`] for up-to-sign).
    fn max_diff(&self, other: &Self) -> f64;
}

impl MaxDiff for f64 {
    fn max_diff(&self, o: &Self) -> f64 {
        if self == o {
            0.0
        } else {
            (self - o).abs()
        }
    }
}
impl MaxDiff for f32 {
    fn max_diff(&self, o: &Self) -> f64 {
        if self == o {
            0.0
        } else {
            (*self as f64 - *o as f64).abs()
        }
    }
}
impl<T: Real> MaxDiff for Vec3<T> {
    fn max_diff(&self, o: &Self) -> f64 {
        self.max_abs_diff(*o).to_f64()
    }
}
impl<T: Real> MaxDiff for Vec4<T> {
    fn max_diff(&self, o: &Self) -> f64 {
        self.max_abs_diff(*o).to_f64()
    }
}
impl<T: Real> MaxDiff for Mat3<T> {
    fn max_diff(&self, o: &Self) -> f64 {
        self.max_abs_diff(o).to_f64()
    }
}
impl<T: Real> MaxDiff for Mat4<T> {
    fn max_diff(&self, o: &Self) -> f64 {
        self.max_abs_diff(o).to_f64()
    }
}
impl<T: Real> MaxDiff for RotationMatrix<T> {
    fn max_diff(&self, o: &Self) -> f64 {
        self.max_abs_diff(o).to_f64()
    }
}
impl<T: Real> MaxDiff for Affine3<T> {
    fn max_diff(&self, o: &Self) -> f64 {
        self.max_abs_diff(o).to_f64()
    }
}
impl<T: Real> MaxDiff for Quat<T> {
    fn max_diff(&self, o: &Self) -> f64 {
        self.max_abs_diff(*o).to_f64()
    }
}
impl<T: Real> MaxDiff for [T; 3] {
    fn max_diff(&self, o: &Self) -> f64 {
        (0..3).fold(0.0, |m: f64, i| m.max((self[i] - o[i]).abs().to_f64()))
    }
}

/// Quaternions compared as rotations: `min(|a - b|, |a + b|)` elementwise max.
pub struct RotDiff<T>(pub Quat<T>);

impl<T: Real> core::fmt::Debug for RotDiff<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "{:?} (up to sign)", self.0)
    }
}

impl<T: Real> MaxDiff for RotDiff<T> {
    fn max_diff(&self, o: &Self) -> f64 {
        self.0.rotation_diff(o.0).to_f64()
    }
}

/// `ulps` machine epsilons of `T`, as f64: the per-precision tolerance unit.
pub fn tol<T: Real>(ulps: f64) -> f64 {
    ulps * T::EPSILON.to_f64()
}

/// Converts an f64 to `T`.
pub fn t<T: Real>(v: f64) -> T {
    T::from_f64(v)
}

/// Asserts `max_diff(a, b) <= tol`, printing the difference, the tolerance and both values.
#[macro_export]
macro_rules! assert_close {
    ($a:expr, $b:expr, $tol:expr $(, $($ctx:tt)+)?) => {
        // `match` keeps temporaries in `$a` and `$b` alive for the whole check.
        match (&$a, &$b) {
            (a, b) => {
                let d = $crate::common::MaxDiff::max_diff(a, b);
                let tol: f64 = $tol;
                if d > tol || d.is_nan() {
                    let ctx: String = <[String]>::concat(&[$(format!("\n   ctx: {}", format!($($ctx)+)))?]);
                    panic!(
                        "assert_close failed: max |{} - {}| = {:e} > {:e} ({:.1}x)\n  left: {:?}\n right: {:?}{}",
                        stringify!($a), stringify!($b), d, tol, d / tol, a, b, ctx
                    );
                }
            }
        }
    };
}

/// Runs generic test functions `fn name<T: Real>()` once for f32 and once for f64.
#[macro_export]
macro_rules! both_precisions {
    ($($name:ident),* $(,)?) => {
        mod f32_tests {
            $( #[test] fn $name() { super::$name::<f32>() } )*
        }
        mod f64_tests {
            $( #[test] fn $name() { super::$name::<f64>() } )*
        }
    };
}

/// One block of a reference file: its name (from the `# name` comment line that opens it) and
/// its rows of numbers.
pub struct Block {
    pub name: String,
    pub rows: Vec<Vec<f64>>,
}

/// The rows of the block called `name` in `blocks` (as read by [`read_reference`]).
///
/// # Panics
/// If there is no such block: the reference data and the test disagree.
pub fn block<'a>(blocks: &'a [Block], name: &str) -> &'a [Vec<f64>] {
    &blocks
        .iter()
        .find(|b| b.name == name)
        .unwrap_or_else(|| panic!("no block {name}"))
        .rows
}

/// Reads `tests/data/<file>`: `#` lines are comments; a comment that names a block opens it
/// (lines `# from_euler`, `# as_euler`, `# <name>: ...`); the first four header lines are
/// skipped. Rows before any block name go to a block named "".
pub fn read_reference(file: &str) -> Vec<Block> {
    let path = format!("{}/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut blocks = vec![Block {
        name: String::new(),
        rows: vec![],
    }];
    for line in text.lines() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        if let Some(c) = line.strip_prefix('#') {
            let c = c.trim();
            let head = c.split(':').next().unwrap_or("").trim();
            let header = ["generator", "scipy", "numpy", "columns", "sequence"];
            if !head.is_empty() && !head.contains(' ') && !header.contains(&head) {
                blocks.push(Block {
                    name: head.to_string(),
                    rows: vec![],
                });
            }
            continue;
        }
        let row: Vec<f64> = line
            .split_whitespace()
            .map(|v| {
                v.parse()
                    .unwrap_or_else(|_| panic!("{path}: bad number {v}"))
            })
            .collect();
        blocks.last_mut().unwrap().rows.push(row);
    }
    blocks.retain(|b| !b.rows.is_empty());
    blocks
}
