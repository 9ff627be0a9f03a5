//! The interleaved timing loop of the report.
//!
//! Each kernel is first calibrated: the number of batches that takes one
//! [`sample`](Settings::sample) time. Then, for [`rounds`](Settings::rounds) rounds, every case
//! in turn times one sample of every one of its kernels, in an order rotated from round to round.
//! So all libraries of a case (and all cases) are measured in the same stretch of time, and a
//! burst of load from other processes, or a change of clock frequency, hits them alike instead
//! of falling on one library's measurement. The result of a kernel is the median over its
//! rounds of the time per operation, with the interquartile range as its spread.

use std::hint::black_box;
use std::time::{Duration, Instant};

use super::Case;

/// How long to measure.
#[derive(Clone, Copy, Debug)]
pub struct Settings {
    /// Rounds; every kernel gets one sample per round.
    pub rounds: usize,
    /// The target duration of one sample.
    pub sample: Duration,
}

impl Settings {
    /// Quick mode: 30 rounds of 10 ms, about 1.5 s per five-library case.
    pub const QUICK: Self = Self {
        rounds: 30,
        sample: Duration::from_millis(10),
    };
    /// Full mode: 120 rounds of 25 ms, about 15 s per five-library case.
    pub const FULL: Self = Self {
        rounds: 120,
        sample: Duration::from_millis(25),
    };
}

/// The timing of one kernel.
#[derive(Clone, Debug)]
pub struct Timing {
    /// The library.
    pub library: &'static str,
    /// The function timed.
    pub function: &'static str,
    /// Median time per operation, nanoseconds.
    pub ns: f64,
    /// Interquartile range of the per-round times, relative to the median.
    pub spread: f64,
    /// Operations per batch (for throughput).
    pub ops: u64,
    /// Operations run in all, calibration included (to turn a profiler's instruction count
    /// into instructions per operation).
    pub executed: u64,
}

/// The timings of one case.
#[derive(Clone, Debug)]
pub struct CaseResult {
    /// The section.
    pub group: &'static str,
    /// The operation.
    pub name: &'static str,
    /// `f32` or `f64`.
    pub precision: &'static str,
    /// The note.
    pub note: &'static str,
    /// One timing per kernel, in the order of the case's kernels.
    pub timings: Vec<Timing>,
}

impl CaseResult {
    /// The timing of `library`, if the case has it.
    pub fn get(&self, library: &str) -> Option<&Timing> {
        self.timings.iter().find(|t| t.library == library)
    }
}

/// Times one sample of `reps` batches, in nanoseconds.
fn time(run: &mut dyn FnMut(u64), reps: u64) -> f64 {
    let start = Instant::now();
    run(reps);
    black_box(());
    start.elapsed().as_nanos() as f64
}

/// The number of batches that take about `target`, and the number of batches run to find it.
fn calibrate(run: &mut dyn FnMut(u64), target: Duration) -> (u64, u64) {
    // Warm up (page in the inputs, train the predictors), then grow until measurable.
    time(run, 1);
    let mut reps = 1u64;
    let mut spent = 1u64;
    loop {
        let ns = time(run, reps);
        spent += reps;
        if ns >= 2e6 || reps >= 1 << 40 {
            let per = ns / reps as f64;
            return (
                ((target.as_nanos() as f64 / per).round() as u64).max(1),
                spent,
            );
        }
        reps *= 4;
    }
}

/// The median and the relative interquartile range of `v`.
pub fn median_spread(v: &mut [f64]) -> (f64, f64) {
    v.sort_by(|a, b| a.total_cmp(b));
    let q = |p: f64| {
        let x = p * (v.len() - 1) as f64;
        let (i, f) = (x.floor() as usize, x - x.floor());
        if i + 1 < v.len() {
            v[i] * (1.0 - f) + v[i + 1] * f
        } else {
            v[i]
        }
    };
    let m = q(0.5);
    (m, (q(0.75) - q(0.25)) / m)
}

/// Runs every case, interleaved, calling `progress(round, rounds)` after each round.
pub fn run(
    cases: &mut [Case],
    settings: Settings,
    mut progress: impl FnMut(usize, usize),
) -> Vec<CaseResult> {
    let calibration: Vec<Vec<(u64, u64)>> = cases
        .iter_mut()
        .map(|c| {
            c.kernels
                .iter_mut()
                .map(|k| calibrate(&mut k.run, settings.sample))
                .collect()
        })
        .collect();
    let reps: Vec<Vec<u64>> = calibration
        .iter()
        .map(|c| c.iter().map(|r| r.0).collect())
        .collect();
    let mut samples: Vec<Vec<Vec<f64>>> = cases
        .iter()
        .map(|c| vec![Vec::with_capacity(settings.rounds); c.kernels.len()])
        .collect();
    for round in 0..settings.rounds {
        for (ci, case) in cases.iter_mut().enumerate() {
            let n = case.kernels.len();
            for j in 0..n {
                let ki = (j + round) % n;
                let k = &mut case.kernels[ki];
                let r = reps[ci][ki];
                let ns = time(&mut k.run, r);
                samples[ci][ki].push(ns / (r * k.ops) as f64);
            }
        }
        progress(round + 1, settings.rounds);
    }
    cases
        .iter()
        .zip(samples)
        .zip(calibration)
        .map(|((case, s), cal)| CaseResult {
            group: case.group,
            name: case.name,
            precision: case.precision,
            note: case.note,
            timings: case
                .kernels
                .iter()
                .zip(s)
                .zip(cal)
                .map(|((k, mut v), (reps, spent))| {
                    let (ns, spread) = median_spread(&mut v);
                    Timing {
                        library: k.library,
                        function: k.function,
                        ns,
                        spread,
                        ops: k.ops,
                        executed: (spent + reps * settings.rounds as u64) * k.ops,
                    }
                })
                .collect(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_and_spread() {
        let (m, s) = median_spread(&mut [3.0, 1.0, 2.0, 4.0, 5.0]);
        assert_eq!(m, 3.0);
        assert!((s - 2.0 / 3.0).abs() < 1e-12);
    }
}
