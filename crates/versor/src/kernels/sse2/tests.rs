//! Each SSE2 kernel against the portable kernel it replaces, bit for bit, at random inputs
//! and at edge inputs (zeros of both signs, singular, tiny, huge, infinite and NaN
//! elements).

use super::{f32 as sse2, mat3, mat4};
use crate::kernels::portable;

/// A small deterministic generator (xorshift64*), so the tests need no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [-1, 1), times a random power of two in [2^-e, 2^e].
    fn value(&mut self, e: i32) -> f32 {
        let u = (self.next() >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0;
        let k = (self.next() % (2 * e as u64 + 1)) as i32 - e;
        u * 2f32.powi(k)
    }
    /// An element: mostly ordinary values, sometimes an edge value.
    fn element(&mut self) -> f32 {
        const EDGE: [f32; 10] = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f32::MIN_POSITIVE,
            1e-30,
            3e38,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        if self.next().is_multiple_of(16) {
            EDGE[(self.next() % EDGE.len() as u64) as usize]
        } else {
            let e = if self.next().is_multiple_of(4) { 60 } else { 2 };
            self.value(e)
        }
    }
    fn vec(&mut self) -> [f32; 4] {
        [
            self.element(),
            self.element(),
            self.element(),
            self.element(),
        ]
    }
    fn mat(&mut self) -> [[f32; 4]; 4] {
        let mut m = [self.vec(), self.vec(), self.vec(), self.vec()];
        // Some singular matrices: a repeated column, or a zero row.
        match self.next() % 8 {
            0 => {
                let (i, j) = ((self.next() % 4) as usize, (self.next() % 4) as usize);
                m[i] = m[j];
            }
            1 => {
                let i = (self.next() % 4) as usize;
                m.iter_mut().for_each(|c| c[i] = 0.0);
            }
            _ => {}
        }
        m
    }
}

impl Rng {
    /// An `f64` element: an `f32` one widened, with a random extra power of two up to
    /// `2^±500` sometimes, or an `f64` edge value.
    fn element64(&mut self) -> f64 {
        const EDGE: [f64; 4] = [f64::MIN_POSITIVE, 1e-300, 1e300, f64::MAX];
        match self.next() % 32 {
            0 => EDGE[(self.next() % EDGE.len() as u64) as usize],
            1..=4 => {
                let k = (self.next() % 1001) as i32 - 500;
                f64::from(self.element()) * 2f64.powi(k)
            }
            _ => f64::from(self.element()) + f64::from(self.element()) * 1e-9,
        }
    }
    fn mat64(&mut self) -> [[f64; 4]; 4] {
        let m = self.mat(); // for its singular patterns
        let mut out = [[0.0; 4]; 4];
        for j in 0..4 {
            for i in 0..4 {
                out[j][i] = if m[j][i] == 0.0 {
                    0.0
                } else {
                    self.element64()
                };
            }
        }
        if self.next().is_multiple_of(8) {
            out[1] = out[0];
        }
        out
    }
}

/// Equal bit for bit, except that any NaN equals any NaN (payloads are not specified).
fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// Equal bit for bit, except that any NaN equals any NaN, for either precision.
trait SameBits: Copy + core::fmt::Debug {
    fn same_bits(self, o: Self) -> bool;
}
impl SameBits for f32 {
    fn same_bits(self, o: Self) -> bool {
        same(self, o)
    }
}
impl SameBits for f64 {
    fn same_bits(self, o: Self) -> bool {
        self.to_bits() == o.to_bits() || (self.is_nan() && o.is_nan())
    }
}

/// The outcomes of a quick inverse kernel against the exact one over many matrices: both
/// accept (`some`; then the results must be equal bit for bit), both refuse (`none`), or
/// the quick test refuses a finite result (`alarms`, settled by the slow path). A quick
/// test that accepts what the exact test refuses panics, as does any differing bit.
#[derive(Default, Debug)]
struct Tally {
    some: usize,
    none: usize,
    alarms: usize,
}

impl Tally {
    fn add<E: SameBits, const R: usize, const C: usize>(
        &mut self,
        m: &impl core::fmt::Debug,
        quick: Option<[[E; R]; C]>,
        exact: Option<[[E; R]; C]>,
    ) {
        match (quick, exact) {
            (Some(v), Some(w)) => {
                self.some += 1;
                let ok = v
                    .iter()
                    .flatten()
                    .zip(w.iter().flatten())
                    .all(|(x, y)| x.same_bits(*y));
                assert!(ok, "{m:?}: {v:?} != {w:?}");
            }
            (None, None) => self.none += 1,
            (None, Some(_)) => self.alarms += 1,
            (v, w) => panic!("{m:?}: {v:?} vs {w:?}"),
        }
    }

    /// Both outcomes more often than `n / some` and `n / none` times, false alarms fewer
    /// than `n / alarms` times.
    fn check(&self, n: usize, some: usize, none: usize, alarms: usize) {
        assert!(
            self.some > n / some && self.none > n / none && self.alarms < n / alarms,
            "{self:?}"
        );
    }
}

fn same4(a: [f32; 4], b: [f32; 4]) -> bool {
    a.iter().zip(&b).all(|(x, y)| same(*x, *y))
}

fn same16(a: [[f32; 4]; 4], b: [[f32; 4]; 4]) -> bool {
    a.iter().zip(&b).all(|(x, y)| same4(*x, *y))
}

const N: usize = 20_000;

#[test]
fn quat_mul_is_bit_identical() {
    let mut r = Rng(0x9E37_79B9_7F4A_7C15);
    for _ in 0..N {
        let (q, p) = (r.vec(), r.vec());
        let (v, w) = (sse2::quat_mul(q, p), portable::f32::quat_mul(q, p));
        assert!(same4(v, w), "{q:?} * {p:?}: {v:?} != {w:?}");
    }
}

#[test]
fn mat4_products_and_transpose_are_bit_identical() {
    let mut r = Rng(0xD1B5_4A32_D192_ED03);
    for _ in 0..N {
        let (a, b, v) = (r.mat(), r.mat(), r.vec());
        let (mut t, mut u) = ([[0.0; 4]; 4], [[0.0; 4]; 4]);
        sse2::mat4_transpose(&a, &mut t);
        portable::f32::mat4_transpose(&a, &mut u);
        assert!(same16(t, u));
        assert!(same4(
            sse2::mat4_mul_vec4(a, v),
            portable::f32::mat4_mul_vec4(a, v)
        ));
        sse2::mat4_mul(&a, &b, &mut t);
        portable::f32::mat4_mul(&a, &b, &mut u);
        assert!(same16(t, u));
    }
}

#[test]
fn mat3_mul_is_bit_identical() {
    let mut r = Rng(0x6A09_E667_F3BC_C908);
    let m3 = |m4: [[f32; 4]; 4]| [0, 1, 2].map(|j| [m4[j][0], m4[j][1], m4[j][2]]);
    for _ in 0..N {
        let (a, b) = (m3(r.mat()), m3(r.mat()));
        let (v, w) = (sse2::mat3_mul(a, b), portable::f32::mat3_mul(a, b));
        let ok = v
            .iter()
            .flatten()
            .zip(w.iter().flatten())
            .all(|(x, y)| same(*x, *y));
        assert!(ok, "{a:?} * {b:?}: {v:?} != {w:?}");
    }
}

#[test]
fn mat4_determinant_and_inverse_are_bit_identical() {
    let mut r = Rng(0x94D0_49BB_1331_11EB);
    let mut tally = Tally::default();
    for _ in 0..N {
        let m = r.mat();
        let (d, e) = (
            sse2::mat4_determinant(m),
            portable::f32::mat4_determinant(m),
        );
        assert!(same(d, e), "{m:?}: {d} != {e}");
        // The portable kernel's test is exact; the SSE2 kernel's quick test may refuse a
        // finite result (a false alarm, settled by the fallback with the portable kernel),
        // but never accepts a result the exact test refuses.
        tally.add(
            &m,
            mat4::mat4_inverse_direct(m),
            portable::mat4::mat4_inverse_direct(m),
        );
    }
    // Both outcomes were exercised often, and false alarms are rare.
    tally.check(N, 4, 10, 50);
}

#[test]
fn f64_inverse_is_bit_identical() {
    let mut r = Rng(0xBF58_476D_1CE4_E5B9);
    let mut tally = Tally::default();
    for _ in 0..N {
        let m = r.mat64();
        // As for f32: false alarms allowed (and rare), false acceptances not.
        tally.add(
            &m,
            mat4::mat4_inverse_direct_f64(m),
            portable::mat4::mat4_inverse_direct(m),
        );
    }
    tally.check(N, 4, 20, 50);
}

#[test]
fn mat3_f64_inverse_is_bit_identical() {
    let mut r = Rng(0x94D0_49BB_1331_11EB);
    let mut tally = Tally::default();
    for _ in 0..N {
        let m4 = r.mat64();
        let m = [0, 1, 2].map(|j| [m4[j][0], m4[j][1], m4[j][2]]);
        // Against the exact test: false alarms allowed (and rare), false acceptances not;
        // when both accept, bit for bit the portable kernel's result.
        let exact = portable::mat3::mat3_inverse_exact(m);
        tally.add(&m, mat3::mat3_inverse_direct_f64(m), exact);
    }
    tally.check(N, 2, 20, 50);
}

#[test]
fn mat3_inverse_is_bit_identical() {
    let mut r = Rng(0x2545_F491_4F6C_DD1D);
    let mut tally = Tally::default();
    for _ in 0..N {
        let m4 = r.mat();
        let m = [0, 1, 2].map(|j| [m4[j][0], m4[j][1], m4[j][2]]);
        // Against the exact test: false alarms of the quick tests allowed (and rare),
        // false acceptances not; the portable kernel's quick test alike.
        let exact = portable::mat3::mat3_inverse_exact(m);
        for quick in [
            mat3::mat3_inverse_direct(m),
            portable::mat3::mat3_inverse_direct(m),
        ] {
            tally.add(&m, quick, exact);
        }
    }
    tally.check(N, 2, 10, 25);
}
