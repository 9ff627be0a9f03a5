//! Writes `ACCURACY.md` at the repository root (and prints it): the worst conversion errors of
//! versor, glam and nalgebra against double-double references.
//!
//! `cargo run --release -p versor-bench --bin accuracy`; with `-- --details`, it also prints
//! to stderr the worst input of every cell (`!` marks those above the target).

use std::path::PathBuf;

use versor_bench::accuracy::{measure, InputSets};
use versor_bench::cargo_lock;
use versor_bench::document::{self, Results};
use versor_bench::libraries::{Glam, Library, Nalgebra, Versor};
use versor_bench::precision::Precision;

fn main() -> std::io::Result<()> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let lock = std::fs::read_to_string(root.join("Cargo.lock"))?;
    let packages = cargo_lock::parse(&lock);
    let versions = ["versor", "glam", "nalgebra"]
        .into_iter()
        .map(|name| {
            let v = cargo_lock::dependency_version(&packages, "versor-bench", name)
                .unwrap_or_else(|| "unknown".to_string());
            (name.to_string(), v)
        })
        .collect();

    let sets = InputSets::generate();
    let f64_libs: [&dyn Library<f64>; 3] = [&Versor, &Glam, &Nalgebra];
    let f32_libs: [&dyn Library<f32>; 3] = [&Versor, &Glam, &Nalgebra];
    let results = Results {
        versions,
        f64_tables: measure(&sets, &f64_libs),
        f32_tables: measure(&sets, &f32_libs),
    };
    if std::env::args().any(|a| a == "--details") {
        print_details(&results);
    }
    let text = document::markdown(&results);
    std::fs::write(root.join("ACCURACY.md"), &text)?;
    print!("{text}");
    Ok(())
}

/// Prints the worst input of every cell to stderr, one line per cell, `!` marking the cells
/// above the target.
fn print_details(results: &Results) {
    for (tables, target) in [
        (&results.f64_tables, f64::TARGET),
        (&results.f32_tables, f32::TARGET),
    ] {
        for t in tables.iter() {
            for row in &t.rows {
                for (s, set) in t.sets.iter().enumerate() {
                    for (l, lib) in t.libraries.iter().enumerate() {
                        if let Some(w) = t.cell(row, s, l) {
                            let mark = if w.error > target { "!" } else { " " };
                            eprintln!(
                                "{mark} {} | {} | {lib} | {set} | {:.2e} | {}",
                                t.title, row.label, w.error, w.input
                            );
                        }
                    }
                }
            }
        }
    }
}
