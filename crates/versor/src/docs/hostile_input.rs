//! The hostile-input table: every fallible entry point, the bad inputs tried, and what each
//! returns. Documentation only; `tests/hostile_input.rs` asserts every row.
#![doc = include_str!("hostile_input.md")]
