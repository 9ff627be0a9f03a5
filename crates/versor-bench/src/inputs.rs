//! The input sets, in `f64` (and exact double-double rotations where an input is a rounding).
//!
//! - **random**: [`RANDOM_COUNT`] uniformly distributed rotations ([`SplitMix64::rotation`]),
//!   in each input form derived from the same quaternions;
//! - **special**: the angles [`SPECIAL_ANGLES`] about the axes of [`special_axes`], in each
//!   input form, plus the exact half turns about the coordinate axes;
//! - **lock** (Euler conversions only, per convention): the middle angle at, and `1e-12` and
//!   `1e-6` either side of, each gimbal-lock value, with random and with multiple-of-`pi/2`
//!   outer angles ([`lock_set`]).

use core::f64::consts::{FRAC_PI_2, PI};

use versor::EulerConvention;

use crate::dd::Dd;
use crate::reference::{self, DdMat, DdQuat};
use crate::rng::SplitMix64;

/// The size of the random set.
pub const RANDOM_COUNT: usize = 10_000;

/// The seed of every random choice.
pub const SEED: u64 = 20_240_917;

/// The special rotation angles (radians; `pi - 1e-7` and `pi - 1e-10` rounded to `f64`).
pub const SPECIAL_ANGLES: [f64; 7] = [0.0, 1e-15, 1e-8, 1e-4, PI - 1e-7, PI - 1e-10, PI];

/// The offsets of the middle angle from the gimbal-lock values in the lock set.
pub const LOCK_OFFSETS: [f64; 5] = [0.0, 1e-12, -1e-12, 1e-6, -1e-6];

/// The number of random outer-angle pairs per lock value and offset.
pub const LOCK_RANDOM_PAIRS: usize = 100;

/// One set of rotations in every input form.
///
/// Quaternions, rotation vectors and axis-angle pairs are given as the `f64` values passed to
/// the libraries; matrices as the exact rotation, which is rounded to make the input.
#[derive(Clone, Debug, Default)]
pub struct Rotations {
    /// Unit quaternions `[x, y, z, w]`, rounded to `f64`.
    pub quats: Vec<[f64; 4]>,
    /// Exact rotation matrices.
    pub mats: Vec<DdMat>,
    /// Rotation vectors.
    pub rotvecs: Vec<[f64; 3]>,
    /// Unit axes (normalised in `f64`) and angles.
    pub axis_angles: Vec<([f64; 3], f64)>,
}

/// The random set: [`RANDOM_COUNT`] uniform rotations. Matrices are the exact matrices of the
/// (rounded) quaternions; rotation vectors and axis-angle pairs are computed from them in `f64`
/// (`angle = 2 atan2(|v|, w)` with `w >= 0`, `axis = v / |v|`).
pub fn random_rotations(rng: &mut SplitMix64) -> Rotations {
    let mut set = Rotations::default();
    for _ in 0..RANDOM_COUNT {
        let q = rng.rotation();
        set.mats
            .push(reference::mat_from_quat(&reference::quat_from_f64(q)));
        let c = if q[3] < 0.0 { q.map(|x| -x) } else { q };
        let s = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        let angle = 2.0 * s.atan2(c[3]);
        let axis = [c[0] / s, c[1] / s, c[2] / s];
        set.rotvecs.push(axis.map(|x| x * angle));
        set.axis_angles.push((axis, angle));
        set.quats.push(q);
    }
    set
}

/// The axes of the special set: the coordinate axes and their negatives, `+-(1, 1, 1)/sqrt(3)`
/// and four random directions, each a unit vector rounded to `f64`.
pub fn special_axes(rng: &mut SplitMix64) -> Vec<[f64; 3]> {
    let d = 1.0 / 3f64.sqrt();
    let mut axes = vec![
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
        [d, d, d],
        [-d, -d, -d],
    ];
    for _ in 0..4 {
        axes.push(rng.direction());
    }
    axes
}

/// The special set: every angle of [`SPECIAL_ANGLES`] about every axis of [`special_axes`].
///
/// Quaternions are `(n sin(t/2), cos(t/2))` computed in double-double and rounded, each also
/// negated (`-q`, the same rotation with `w <= 0`), plus the exact half turns `+-(1, 0, 0, 0)`,
/// ...; matrices are the exact rotations (the exact half-turn matrices among them); rotation
/// vectors are `axis * angle` in `f64`.
pub fn special_rotations(rng: &mut SplitMix64) -> Rotations {
    let mut set = Rotations::default();
    for axis in special_axes(rng) {
        for angle in SPECIAL_ANGLES {
            let q = reference::quat_from_axis_angle(axis.map(Dd::new), Dd::new(angle));
            push_quat(&mut set, &q);
            set.rotvecs.push(axis.map(|x| x * angle));
            set.axis_angles.push((axis, angle));
        }
    }
    for i in 0..3 {
        let mut q = [Dd::ZERO; 4];
        q[i] = Dd::ONE;
        push_quat(&mut set, &q);
    }
    set
}

fn push_quat(set: &mut Rotations, q: &DdQuat) {
    let r = reference::quat_to_f64(q);
    set.quats.push(r);
    set.quats.push(r.map(|x| -x));
    set.mats.push(reference::mat_from_quat(q));
}

/// Random Euler angles for `convention`: outer angles uniform in `[-pi, pi)`, the middle one
/// uniform in its canonical range (`[-pi/2, pi/2)` or `[0, pi)`).
pub fn random_euler_angles(convention: EulerConvention, rng: &mut SplitMix64) -> Vec<[f64; 3]> {
    let (lo, hi) = if convention.is_proper() {
        (0.0, PI)
    } else {
        (-FRAC_PI_2, FRAC_PI_2)
    };
    (0..RANDOM_COUNT)
        .map(|_| {
            [
                rng.uniform(-PI, PI),
                rng.uniform(lo, hi),
                rng.uniform(-PI, PI),
            ]
        })
        .collect()
}

/// Every triple of angles from [`SPECIAL_ANGLES`], `pi/2`, and their negatives (15 values,
/// 3375 triples); the same for every convention.
pub fn special_euler_angles() -> Vec<[f64; 3]> {
    let mut values = SPECIAL_ANGLES.to_vec();
    values.push(FRAC_PI_2);
    let negatives: Vec<f64> = values.iter().filter(|&&a| a != 0.0).map(|a| -a).collect();
    values.extend(negatives);
    let mut out = Vec::new();
    for &a in &values {
        for &b in &values {
            for &c in &values {
                out.push([a, b, c]);
            }
        }
    }
    out
}

/// The gimbal-lock set of one convention, in the three input forms.
#[derive(Clone, Debug, Default)]
pub struct LockSet {
    /// Euler angles rounded to `f64`: the middle one is `lock + offset` in `f64`
    /// (`lock` = `FRAC_PI_2`, `-FRAC_PI_2`, `0` or `PI` rounded to `f64`).
    pub angles: Vec<[f64; 3]>,
    /// The quaternions of the exact angles (middle angle `lock + offset` with the exact `lock`),
    /// computed in double-double and rounded.
    pub quats: Vec<[f64; 4]>,
    /// The exact rotation matrices of the same exact angles.
    pub mats: Vec<DdMat>,
}

/// Zero for `|x| < 1e-30`: the residue of `pi/2` in double-double (`cos(pi/2)` comes out as
/// `1.5e-33`) would otherwise survive rounding to `f64` and make the exact lock cases inexact.
/// No genuine value of the lock set is that small but non-zero.
pub fn flush(x: Dd) -> Dd {
    if x.abs().hi < 1e-30 {
        Dd::ZERO
    } else {
        x
    }
}

/// The gimbal-lock set of `convention`: middle angle at each lock value
/// ([`EulerConvention::lock_angles`]) plus each of [`LOCK_OFFSETS`]; outer angles
/// [`LOCK_RANDOM_PAIRS`] random pairs uniform in `[-pi, pi)` and the 16 pairs from
/// `{0, pi/2, -pi/2, pi}`.
pub fn lock_set(convention: EulerConvention, rng: &mut SplitMix64) -> LockSet {
    let locks: [Dd; 2] = if convention.is_proper() {
        [Dd::ZERO, Dd::PI]
    } else {
        [-Dd::FRAC_PI_2, Dd::FRAC_PI_2]
    };
    let nice = [Dd::ZERO, Dd::FRAC_PI_2, -Dd::FRAC_PI_2, Dd::PI];
    let mut outer: Vec<[Dd; 2]> = (0..LOCK_RANDOM_PAIRS)
        .map(|_| [rng.uniform(-PI, PI), rng.uniform(-PI, PI)].map(Dd::new))
        .collect();
    for a in nice {
        for c in nice {
            outer.push([a, c]);
        }
    }
    let mut set = LockSet::default();
    for lock in locks {
        for offset in LOCK_OFFSETS {
            for &[a, c] in &outer {
                set.angles
                    .push([a.to_f64(), lock.to_f64() + offset, c.to_f64()]);
                let exact = [a, lock + Dd::new(offset), c];
                let q = reference::quat_from_euler(convention, exact).map(flush);
                set.quats.push(reference::quat_to_f64(&q));
                let m = reference::mat_from_euler(convention, exact);
                set.mats.push(m.map(|row| row.map(flush)));
            }
        }
    }
    set
}
