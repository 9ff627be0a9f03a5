//! Times versor, glam, nalgebra, cgmath and ultraviolet side by side, interleaved, and writes
//! `BENCHMARKS.md` at the repository root (and prints it).
//!
//! `cargo run --release -p versor-bench --bin bench-report -- --quick` (about two minutes) or
//! `-- --full` (about a quarter of an hour); `--filter TEXT` keeps the cases whose id
//! (`single/slerp/f32`) contains `TEXT`, and `--library NAME` only that library's kernels, and
//! either prints a short summary instead of writing the file; `--rounds N` and `--sample-ms MS`
//! override the mode's settings (for profiling: `valgrind --tool=callgrind
//! target/release/bench-report --filter single/slerp/f32 --library versor --rounds 1
//! --sample-ms 1`).

use std::io::Write as _;
use std::path::PathBuf;
use std::time::{Instant, SystemTime, UNIX_EPOCH};

use versor_bench::cargo_lock;
use versor_bench::speed::harness::{self, Settings};
use versor_bench::speed::markdown::{self, Context};
use versor_bench::speed::{batch, single};

/// Command-line options (`--help` prints them).
#[derive(clap::Parser)]
#[command(
    about = "Times versor beside glam, nalgebra, cgmath and ultraviolet; writes BENCHMARKS.md"
)]
struct Args {
    /// Quick mode (the default): a second or two per operation, for checking.
    #[arg(long, conflicts_with = "full")]
    quick: bool,
    /// Full mode: the report (about a quarter of an hour).
    #[arg(long)]
    full: bool,
    /// Only the cases whose id (`single/slerp/f32`) contains this text; prints a summary
    /// instead of writing BENCHMARKS.md.
    #[arg(long)]
    filter: Option<String>,
    /// Only this library's kernels (`versor`, `glam`, ...); prints instead of writing.
    #[arg(long)]
    library: Option<String>,
    /// Rounds (overrides the mode's).
    #[arg(long)]
    rounds: Option<usize>,
    /// Sample length in milliseconds (overrides the mode's).
    #[arg(long)]
    sample_ms: Option<u64>,
}

fn main() -> std::io::Result<()> {
    let args = <Args as clap::Parser>::parse();
    let (full, filter) = (args.full, args.filter);
    let mut settings = if full {
        Settings::FULL
    } else {
        Settings::QUICK
    };
    if let Some(r) = args.rounds {
        settings.rounds = r;
    }
    if let Some(ms) = args.sample_ms {
        settings.sample = std::time::Duration::from_millis(ms);
    }
    let library = args.library;
    let mut cases = single::cases();
    if !filter.as_deref().is_some_and(|f| f.starts_with("single")) {
        cases.extend(batch::cases());
    }
    if let Some(f) = &filter {
        cases.retain(|c| c.id().contains(f.as_str()));
    }
    if let Some(l) = &library {
        for c in &mut cases {
            c.kernels.retain(|k| k.library == l.as_str());
        }
        cases.retain(|c| !c.kernels.is_empty());
    }
    eprintln!(
        "{} cases, {} rounds of {} ms samples",
        cases.len(),
        settings.rounds,
        settings.sample.as_millis()
    );
    let start = Instant::now();
    let results = harness::run(&mut cases, settings, |r, n| {
        eprint!("\rround {r}/{n}");
        let _ = std::io::stderr().flush();
    });
    eprintln!();
    if filter.is_some() || library.is_some() {
        for r in &results {
            print!("{:<40} {}", r.name, r.precision);
            for t in &r.timings {
                print!(
                    "  {} {}±{:.0}%",
                    t.library,
                    markdown::ns(t.ns),
                    t.spread * 50.0
                );
            }
            if library.is_some() {
                let n: u64 = r.timings.iter().map(|t| t.executed).sum();
                print!("  ({n} operations run)");
            }
            if let Some((x, lib)) = markdown::ratio_to_fastest(r) {
                print!("  => {x:.2} ({lib})");
            }
            println!();
        }
        return Ok(());
    }

    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let lock = std::fs::read_to_string(root.join("Cargo.lock"))?;
    let packages = cargo_lock::parse(&lock);
    let mut ctx = Context {
        seconds: start.elapsed().as_secs_f64(),
        cpu: cpu_model(),
        cores: std::thread::available_parallelism().map_or(1, |n| n.get()),
        date: markdown::date(
            SystemTime::now()
                .duration_since(UNIX_EPOCH)
                .map_or(0, |d| d.as_secs()),
        ),
        rustc: std::process::Command::new("rustc")
            .arg("--version")
            .output()
            .ok()
            .and_then(|o| String::from_utf8(o.stdout).ok())
            .map_or_else(
                || "rustc (unknown version)".to_string(),
                |s| s.trim().to_string(),
            ),
        versions: ["versor", "glam", "nalgebra", "cgmath", "ultraviolet"]
            .into_iter()
            .map(|name| {
                let v = cargo_lock::dependency_version(&packages, "versor-bench", name)
                    .unwrap_or_else(|| "unknown".to_string());
                (name.to_string(), v)
            })
            .collect(),
        target_features: target_features(),
        ..Context::default()
    };
    ctx.settings(if full { "full" } else { "quick" }, settings);
    let text = markdown::report(&ctx, &results);
    std::fs::write(root.join("BENCHMARKS.md"), &text)?;
    print!("{text}");
    Ok(())
}

/// The CPU model, as `lscpu` prints it ("Model name"), from `/proc/cpuinfo`.
fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".to_string())
}

/// The SIMD target features this binary was compiled with.
fn target_features() -> String {
    let mut f = Vec::new();
    if cfg!(target_feature = "sse2") {
        f.push("sse2");
    }
    if cfg!(target_feature = "sse4.1") {
        f.push("sse4.1");
    }
    if cfg!(target_feature = "avx") {
        f.push("avx");
    }
    if cfg!(target_feature = "avx2") {
        f.push("avx2");
    }
    if cfg!(target_feature = "fma") {
        f.push("fma");
    }
    let compiled = if f.is_empty() {
        "none".to_string()
    } else {
        f.join(", ")
    };
    // What the CPU has, which decides the clone versor's batch loops dispatch to.
    let mut cpu = Vec::new();
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            cpu.push("avx2 + fma");
        }
        if std::is_x86_feature_detected!("avx512f") {
            cpu.push("avx512f");
        }
    }
    let detected = if cpu.is_empty() {
        "none of avx2, fma, avx512f".to_string()
    } else {
        cpu.join(", ")
    };
    format!("{compiled}; the CPU has {detected}")
}
