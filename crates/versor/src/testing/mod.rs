//! Test-only support shared by the unit tests of every layer: a seeded generator and
//! double-double arithmetic for reference values. Compiled only under `cfg(test)`.

pub(crate) mod dd;
pub(crate) mod dd_rotation;
pub(crate) mod rng;
