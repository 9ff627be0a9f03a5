//! The Markdown of `BENCHMARKS.md`: the method, the machine, one table per section and
//! precision (nanoseconds per operation, and versor's ratio to the fastest other library), the
//! targets of the speed issue with whether each is met, and the hand-written analysis
//! (`analysis.md` beside this file, included as it is).

use core::fmt::Write;

use super::harness::{CaseResult, Settings};
use super::LIBRARIES;

/// The per-operation target: versor at most this many times the fastest other library.
pub const SINGLE_TARGET: f64 = 1.05;

/// The cache-resident batch target: glam's per-element loop at least this many times slower.
pub const SMALL_BATCH_TARGET: f64 = 3.0;

/// The memory-bound batch target: versor at most this many times the plain copy.
pub const LARGE_BATCH_TARGET: f64 = 1.2;

/// The hand-written analysis appended to the report.
pub const ANALYSIS: &str = include_str!("analysis.md");

/// What the report says about where and how it ran.
#[derive(Clone, Debug, Default)]
pub struct Context {
    /// `quick` or `full`.
    pub mode: String,
    /// The settings used.
    pub rounds: usize,
    /// Sample length, milliseconds.
    pub sample_ms: u128,
    /// Wall time of the measurement, seconds.
    pub seconds: f64,
    /// The CPU model (`lscpu`'s "Model name").
    pub cpu: String,
    /// Logical cores available.
    pub cores: usize,
    /// The date, `YYYY-MM-DD` (UTC).
    pub date: String,
    /// `rustc --version`.
    pub rustc: String,
    /// `(library, version)` from `Cargo.lock`.
    pub versions: Vec<(String, String)>,
    /// The target features the measured code was compiled with.
    pub target_features: String,
}

impl Context {
    /// The context for `settings`.
    pub fn settings(&mut self, mode: &str, settings: Settings) {
        self.mode = mode.to_string();
        self.rounds = settings.rounds;
        self.sample_ms = settings.sample.as_millis();
    }
}

/// A time in nanoseconds with three significant digits.
pub fn ns(v: f64) -> String {
    if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

/// versor's time over the fastest of the other four libraries, and that library.
pub fn ratio_to_fastest(r: &CaseResult) -> Option<(f64, &'static str)> {
    let v = r.get("versor")?;
    let best = r
        .timings
        .iter()
        .filter(|t| t.library != "versor" && LIBRARIES.contains(&t.library))
        .min_by(|a, b| a.ns.total_cmp(&b.ns))?;
    Some((v.ns / best.ns, best.library))
}

/// The libraries (columns) of a set of results, in order of first appearance.
fn columns(results: &[&CaseResult]) -> Vec<&'static str> {
    let mut cols: Vec<&'static str> = Vec::new();
    for r in results {
        for t in &r.timings {
            if !cols.contains(&t.library) {
                cols.push(t.library);
            }
        }
    }
    cols
}

/// One table: a row per case, ns per operation per library, and the ratio column.
fn table(s: &mut String, results: &[&CaseResult], single: bool) {
    let cols = columns(results);
    s.push_str("| operation |");
    for c in &cols {
        let _ = write!(s, " {c} |");
    }
    if single {
        s.push_str(" versor / fastest other |");
    }
    s.push_str("\n|---|");
    for _ in &cols {
        s.push_str("---:|");
    }
    if single {
        s.push_str("---:|");
    }
    s.push('\n');
    for r in results {
        let _ = write!(s, "| {} |", r.name);
        let fastest = r
            .timings
            .iter()
            .filter(|t| LIBRARIES.contains(&t.library))
            .map(|t| t.ns)
            .fold(f64::INFINITY, f64::min);
        for c in &cols {
            match r.get(c) {
                Some(t) if t.ns == fastest => {
                    let _ = write!(s, " **{}** ±{:.0}% |", ns(t.ns), t.spread * 50.0);
                }
                Some(t) => {
                    let _ = write!(s, " {} ±{:.0}% |", ns(t.ns), t.spread * 50.0);
                }
                None => s.push_str(" - |"),
            }
        }
        if single {
            match ratio_to_fastest(r) {
                Some((x, lib)) if x <= SINGLE_TARGET => {
                    let _ = write!(s, " {x:.2} ({lib}) |");
                }
                Some((x, lib)) => {
                    let _ = write!(s, " **{x:.2}** ({lib}) |");
                }
                None => s.push_str(" - |"),
            }
        }
        s.push('\n');
    }
}

/// The batch targets as `(case, text, met)`.
pub fn batch_targets(results: &[CaseResult]) -> Vec<(String, String, bool)> {
    let mut v = Vec::new();
    for r in results.iter().filter(|r| r.group == "batch") {
        if r.name.starts_with("rotate 4096 points, one rotation") && !r.name.ends_with("each") {
            if let (Some(a), Some(g)) = (r.get("versor"), r.get("glam")) {
                let x = g.ns / a.ns;
                v.push((
                    format!("{} ({})", r.name, r.precision),
                    format!("glam's loop / versor = {x:.2} (target at least {SMALL_BATCH_TARGET})"),
                    x >= SMALL_BATCH_TARGET,
                ));
            }
        }
        if r.name.starts_with("rotate 10M") {
            if let Some(c) = r.get("copy") {
                for lib in ["versor", "versor (in place)", "versor (rayon)"] {
                    if let Some(a) = r.get(lib) {
                        let x = a.ns / c.ns;
                        v.push((
                            format!("{} ({}), {lib}", r.name, r.precision),
                            format!(
                                "{lib} / copy = {x:.2} (target at most {LARGE_BATCH_TARGET}); \
                                 {:.1} GB/s moved by versor, {:.1} GB/s by the copy",
                                bytes_per_point(r.precision) / a.ns,
                                bytes_per_point(r.precision) / c.ns
                            ),
                            x <= LARGE_BATCH_TARGET,
                        ));
                    }
                }
            }
        }
    }
    v
}

/// Bytes read plus written per point.
fn bytes_per_point(precision: &str) -> f64 {
    if precision == "f32" {
        24.0
    } else {
        48.0
    }
}

/// The whole report.
pub fn report(ctx: &Context, results: &[CaseResult]) -> String {
    let mut s = String::new();
    s.push_str("# Speed of versor beside glam, nalgebra, cgmath and ultraviolet\n\n");
    let _ = writeln!(
        s,
        "Generated by `cargo run --release -p versor-bench --bin bench-report -- --{mode}` \
         on {date} ({mode} mode: {rounds} interleaved rounds of {ms} ms samples, {secs:.0} s \
         of measurement). Regenerate with the same command: `-- --quick` takes about two \
         minutes (a second or two per operation, for checking), `-- --full` about a quarter of \
         an hour (the report); `-- --filter TEXT` times only the cases whose id \
         (`single/slerp/f32`) contains `TEXT` and prints instead of writing. Do not edit the \
         tables by hand; the analysis at the end is `crates/versor-bench/src/speed/analysis.md`, \
         included as it is. The same kernels run under criterion with `cargo bench -p \
         versor-bench` (benches `single` and `batch`).\n",
        mode = ctx.mode,
        date = ctx.date,
        rounds = ctx.rounds,
        ms = ctx.sample_ms,
        secs = ctx.seconds,
    );
    let versions: Vec<String> = ctx
        .versions
        .iter()
        .map(|(n, v)| format!("{n} {v}"))
        .collect();
    let _ = writeln!(
        s,
        "**Machine**: {cpu}, {cores} logical cores (shared with other work while measuring); \
         {rustc}; compiled for the default target ({features}): no AVX or FMA in any \
         library's single-value code, as a crate built without `-C target-cpu` gets; versor's \
         batch loops (`rotate_slice`, `rotate_each`, `compose_slices`, ...) pick an AVX2 or \
         AVX-512 clone at run time when the CPU has it. **Libraries** (from `Cargo.lock`): {versions}.\n",
        cpu = ctx.cpu,
        cores = ctx.cores,
        rustc = ctx.rustc,
        features = ctx.target_features,
        versions = versions.join(", "),
    );
    s.push_str(
        "**Method.** Each case is one operation in one precision. Its kernel per library \
         runs a batch of independent calls over arrays of random inputs (256 for the \
         single-value operations, made once from a seeded generator and converted to each \
         library's types before timing), writing every result to an output array; the loop \
         index passes through `std::hint::black_box`, so the compiler can neither vectorise \
         across calls nor hoist work out of the loop: each row is the throughput of one call in \
         a loop, the way a program calls it. Each kernel is calibrated to the sample length, \
         then every round times one sample of every kernel of every case, in an order rotated \
         from round to round, so load from other processes and clock changes fall on all \
         libraries alike. A cell is the median over the rounds, in nanoseconds per operation, \
         with half the interquartile range as `±`; the fastest library of a row is in bold. \
         The ratio column is versor's time over the fastest of the other four libraries (bold \
         above the issue's target of 1.05). Results of ratios within the `±` of the cells are \
         ties.\n\n",
    );

    // Summary.
    s.push_str("## Summary\n\n");
    s.push_str(
        "versor's time over the fastest other library per single-value operation (below 1: \
         versor is the fastest; bold: above the 1.05 target).\n\n",
    );
    s.push_str("| operation | f32 | f64 |\n|---|---:|---:|\n");
    let singles: Vec<&CaseResult> = results.iter().filter(|r| r.group == "single").collect();
    let mut names: Vec<&str> = Vec::new();
    for r in &singles {
        if !names.contains(&r.name) {
            names.push(r.name);
        }
    }
    let mut met = 0;
    let mut total = 0;
    for n in &names {
        let _ = write!(s, "| {n} |");
        for p in ["f32", "f64"] {
            match singles
                .iter()
                .find(|r| r.name == *n && r.precision == p)
                .and_then(|r| ratio_to_fastest(r))
            {
                Some((x, lib)) => {
                    total += 1;
                    if x <= SINGLE_TARGET {
                        met += 1;
                        let _ = write!(s, " {x:.2} ({lib}) |");
                    } else {
                        let _ = write!(s, " **{x:.2}** ({lib}) |");
                    }
                }
                None => s.push_str(" - |"),
            }
        }
        s.push('\n');
    }
    let _ = writeln!(
        s,
        "\nSingle-value target (at most {SINGLE_TARGET}x the fastest other): met in {met} of \
         {total} rows.\n"
    );
    s.push_str("Batch targets:\n\n");
    for (case, text, ok) in batch_targets(results) {
        let _ = writeln!(
            s,
            "- {}: {case}: {text}.",
            if ok { "met" } else { "**not met**" }
        );
    }
    s.push('\n');

    for (group, title) in [("single", "Single-value operations"), ("batch", "Batches")] {
        let _ = writeln!(s, "## {title}\n");
        if group == "batch" {
            s.push_str(
                "Nanoseconds per element (point, pair or quaternion); a batch is the whole \
                 slice.\n\n",
            );
        }
        for p in ["f32", "f64"] {
            let rs: Vec<&CaseResult> = results
                .iter()
                .filter(|r| r.group == group && r.precision == p)
                .collect();
            if rs.is_empty() {
                continue;
            }
            let _ = writeln!(s, "### {title}, {p}\n");
            table(&mut s, &rs, group == "single");
            s.push('\n');
        }
        // Notes, once per case name.
        let mut seen: Vec<&str> = Vec::new();
        let mut notes = String::new();
        for r in results.iter().filter(|r| r.group == group) {
            if !r.note.is_empty() && !seen.contains(&r.name) {
                seen.push(r.name);
                let _ = writeln!(notes, "- **{}**: {}", r.name, r.note);
            }
        }
        if !notes.is_empty() {
            s.push_str("Notes:\n\n");
            s.push_str(&notes);
            s.push('\n');
        }
    }

    // Functions measured.
    s.push_str("## Functions measured\n\n");
    let all: Vec<&CaseResult> = results.iter().collect();
    let cols = columns(&all);
    s.push_str("| operation |");
    for c in &cols {
        let _ = write!(s, " {c} |");
    }
    s.push_str("\n|---|");
    for _ in &cols {
        s.push_str("---|");
    }
    s.push('\n');
    let mut seen: Vec<&str> = Vec::new();
    for r in &all {
        if seen.contains(&r.name) {
            continue;
        }
        seen.push(r.name);
        let _ = write!(s, "| {} |", r.name);
        for c in &cols {
            match r.get(c) {
                Some(t) => {
                    let _ = write!(s, " `{}` |", t.function);
                }
                None => s.push_str(" - |"),
            }
        }
        s.push('\n');
    }
    s.push('\n');
    s.push_str(ANALYSIS);
    s
}

/// The civil date (UTC) of a Unix time, `YYYY-MM-DD` (Howard Hinnant's `civil_from_days`).
pub fn date(unix_seconds: u64) -> String {
    let z = (unix_seconds / 86_400) as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("{y:04}-{m:02}-{d:02}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn civil_dates() {
        assert_eq!(date(0), "1970-01-01");
        assert_eq!(date(951_782_400), "2000-02-29");
        assert_eq!(date(1_767_225_600), "2026-01-01");
    }

    #[test]
    fn number_format() {
        assert_eq!(ns(123.4), "123");
        assert_eq!(ns(12.34), "12.3");
        assert_eq!(ns(1.234), "1.23");
    }
}
