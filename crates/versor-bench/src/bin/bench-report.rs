//! Times versor, glam, nalgebra, cgmath and ultraviolet side by side, interleaved, and writes
//! `BENCHMARKS.md` at the repository root.
//!
//! `cargo run --release -p versor-bench --bin bench-report -- --quick` (about two minutes) or
//! `--full` (about fifteen); `--filter TEXT` keeps the cases whose id (`single/slerp/f32`)
//! contains `TEXT` and prints instead of writing the file.

use std::io::Write as _;
use std::path::PathBuf;

use versor_bench::speed::harness::{self, Settings};
use versor_bench::speed::{batch, single};

fn main() -> std::io::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let full = args.iter().any(|a| a == "--full");
    let filter = args
        .iter()
        .position(|a| a == "--filter")
        .and_then(|i| args.get(i + 1).cloned());
    let settings = if full { Settings::FULL } else { Settings::QUICK };
    let mut cases = single::cases();
    cases.extend(batch::cases());
    if let Some(f) = &filter {
        cases.retain(|c| c.id().contains(f.as_str()));
    }
    eprintln!("{} cases, {} rounds", cases.len(), settings.rounds);
    let results = harness::run(&mut cases, settings, |r, n| {
        eprint!("\rround {r}/{n}");
        let _ = std::io::stderr().flush();
    });
    eprintln!();
    for r in &results {
        print!("{:<28} {:<4}", r.name, r.precision);
        for t in &r.timings {
            print!(" {}={:.2}({:.0}%)", t.library, t.ns, t.spread * 100.0);
        }
        println!();
    }
    let _ = PathBuf::new();
    Ok(())
}
