//! The library behind the `versor` command: each subcommand as a function over readers and
//! writers, so the binary, the end-to-end tests and the benchmarks share one implementation.
//!
//! Formats (scripts depend on them): numbers separated by spaces and/or commas on input, one
//! space on output, printed in the shortest form that reads back to the same f64. A rotation
//! representation ([`rep::Rep`]) is `quat` (x y z w), `matrix` (9 numbers, row-major), `rotvec`
//! (3), `axis-angle` (x y z angle) or `euler:SEQ` (scipy's letters: lower case extrinsic, upper
//! case intrinsic). Bad input gives one line `error: line N: ...` (or `error: arguments: ...`)
//! on standard error and a non-zero exit.

pub mod align;
pub mod apply;
pub mod compose;
pub mod convert;
pub mod error;
pub mod frames;
#[doc(hidden)]
pub mod fuzzing;
pub mod gimbal;
pub mod interpolate;
pub mod lines;
pub mod mean;
pub mod numbers;
pub mod plot;
pub mod rep;
pub mod serve;
pub mod show;
