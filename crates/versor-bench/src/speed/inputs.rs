//! The random inputs of the speed cases, in `f64` arrays; each library converts them to its own
//! types before timing starts. Seeded ([`SEED`]), so every run times the same numbers.

use core::f64::consts::{FRAC_PI_2, PI};

use crate::rng::SplitMix64;

/// The seed of the speed inputs.
pub const SEED: u64 = 0x05EE_D0F5_BEED;

/// `n` random inputs of each kind.
#[derive(Clone, Debug)]
pub struct Inputs {
    /// Uniform random unit quaternions `[x, y, z, w]`.
    pub quats: Vec<[f64; 4]>,
    /// A second, independent set.
    pub quats2: Vec<[f64; 4]>,
    /// Vectors with coordinates uniform in `[-1, 1)`.
    pub vec3s: Vec<[f64; 3]>,
    /// 4-vectors with coordinates uniform in `[-1, 1)`.
    pub vec4s: Vec<[f64; 4]>,
    /// General 3x3 matrices, row-major, elements uniform in `[-1, 1)`.
    pub mat3s: Vec<[[f64; 3]; 3]>,
    /// A second, independent set.
    pub mat3s2: Vec<[[f64; 3]; 3]>,
    /// General 4x4 matrices, row-major, elements uniform in `[-1, 1)`.
    pub mat4s: Vec<[[f64; 4]; 4]>,
    /// A second, independent set.
    pub mat4s2: Vec<[[f64; 4]; 4]>,
    /// The rotation matrices of [`quats`](Self::quats), row-major, computed in `f64`.
    pub rot3s: Vec<[[f64; 3]; 3]>,
    /// Tait-Bryan angle triples: outer angles uniform in `[-pi, pi)`, middle in
    /// `[-pi/2, pi/2)`.
    pub eulers: Vec<[f64; 3]>,
    /// Interpolation parameters uniform in `[0, 1)`.
    pub ts: Vec<f64>,
}

impl Inputs {
    /// `n` inputs of each kind.
    pub fn new(n: usize) -> Self {
        let mut rng = SplitMix64::new(SEED);
        let quats: Vec<_> = (0..n).map(|_| rng.rotation()).collect();
        let quats2 = (0..n).map(|_| rng.rotation()).collect();
        let vec3s = (0..n)
            .map(|_| [(); 3].map(|_| rng.uniform(-1.0, 1.0)))
            .collect();
        let vec4s = (0..n)
            .map(|_| [(); 4].map(|_| rng.uniform(-1.0, 1.0)))
            .collect();
        let mut mat3 = || [(); 3].map(|_| [(); 3].map(|_| rng.uniform(-1.0, 1.0)));
        let mat3s = (0..n).map(|_| mat3()).collect();
        let mat3s2 = (0..n).map(|_| mat3()).collect();
        let mut mat4 = || [(); 4].map(|_| [(); 4].map(|_| rng.uniform(-1.0, 1.0)));
        let mat4s = (0..n).map(|_| mat4()).collect();
        let mat4s2 = (0..n).map(|_| mat4()).collect();
        let rot3s = quats.iter().map(rotation_matrix).collect();
        let eulers = (0..n)
            .map(|_| {
                [
                    rng.uniform(-PI, PI),
                    rng.uniform(-FRAC_PI_2, FRAC_PI_2),
                    rng.uniform(-PI, PI),
                ]
            })
            .collect();
        let ts = (0..n).map(|_| rng.unit()).collect();
        Self {
            quats,
            quats2,
            vec3s,
            vec4s,
            mat3s,
            mat3s2,
            mat4s,
            mat4s2,
            rot3s,
            eulers,
            ts,
        }
    }
}

/// The rotation matrix (row-major) of a unit quaternion `[x, y, z, w]`.
pub fn rotation_matrix(q: &[f64; 4]) -> [[f64; 3]; 3] {
    let [x, y, z, w] = *q;
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}
