//! A small deterministic generator for the unit tests (the integration tests use proptest):
//! a 64-bit linear congruential generator with Knuth's MMIX constants, whose top 53 bits make
//! a double. Not for statistics, only for reproducible sweeps.

/// The generator's state; [`unit`](Self::unit) and [`signed`](Self::signed) advance it.
pub(crate) struct Lcg(pub(crate) u64);

impl Lcg {
    /// The next number in [0, 1).
    pub(crate) fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }

    /// The next number in [-1, 1).
    pub(crate) fn signed(&mut self) -> f64 {
        self.unit() * 2.0 - 1.0
    }
}

/// A closure drawing numbers in [-1, 1) from [`Lcg`] seeded with `seed`.
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut g = Lcg(seed);
    move || g.signed()
}
