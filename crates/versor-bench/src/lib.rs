//! Accuracy and speed comparisons of versor against other Rust math crates.
