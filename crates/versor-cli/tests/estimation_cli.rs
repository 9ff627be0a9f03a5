//! End-to-end tests of `versor mean` and `versor align`: the binary against scipy 1.17's
//! `Rotation.mean` and `Rotation.align_vectors` (the reference vectors of the library's tests,
//! `crates/versor/tests/data/estimation_*.txt`), the output format, the antiparallel half turn,
//! and every kind of bad input (one line `error: line N: ...` on standard error, non-zero exit).

mod support;

use support::run;

/// Runs, asserts success with an empty stderr and one output line of `n` numbers in the
/// shortest round-trip format, and returns the numbers.
fn ok_numbers(args: &[&str], stdin: &str, n: usize) -> Vec<f64> {
    let r = run(args, stdin);
    assert!(
        r.code == Some(0) && r.stderr.is_empty(),
        "versor {args:?}: exit {:?}, stderr {}",
        r.code,
        r.stderr
    );
    assert!(
        r.stdout.ends_with('\n') && r.stdout.lines().count() == 1,
        "{:?}",
        r.stdout
    );
    let tokens: Vec<&str> = r.stdout.trim_end().split(' ').collect();
    assert_eq!(tokens.len(), n, "{:?}", r.stdout);
    tokens
        .iter()
        .map(|t| {
            let v: f64 = t.parse().unwrap_or_else(|_| panic!("bad number {t:?}"));
            // Shortest round trip: ryu's form of the value is the token itself.
            let again = ryu::Buffer::new().format(v).to_string();
            assert_eq!(&again, t, "not the shortest form");
            v
        })
        .collect()
}

/// Asserts a failure: exit status 1, nothing on stdout, one line `error: line N: ...` (or
/// `error: arguments: ...`) containing `what`.
fn fails(args: &[&str], stdin: &str, prefix: &str, what: &str) {
    let r = run(args, stdin);
    assert_eq!(
        r.code,
        Some(1),
        "versor {args:?} with {stdin:?}: {}",
        r.stderr
    );
    assert!(r.stdout.is_empty(), "{:?}", r.stdout);
    assert_eq!(r.stderr.lines().count(), 1, "{:?}", r.stderr);
    assert!(
        r.stderr.starts_with(prefix) && r.stderr.contains(what),
        "{:?} should start with {prefix:?} and contain {what:?}",
        r.stderr
    );
}

/// The rows of one block of a reference file (format: crates/versor/tests/data/README.md).
fn reference(file: &str, block: &str) -> Vec<Vec<f64>> {
    let path = format!("{}/../versor/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut rows = Vec::new();
    let mut inside = false;
    for line in text.lines() {
        if let Some(c) = line.strip_prefix('#') {
            let head = c.trim().split(':').next().unwrap_or("").trim();
            if !head.contains(' ') && !head.is_empty() {
                inside = head == block;
            }
            continue;
        }
        if inside {
            rows.push(line.split(' ').map(|t| t.parse().unwrap()).collect());
        }
    }
    assert!(!rows.is_empty(), "{file}: no rows in {block}");
    rows
}

/// The quaternion distance up to sign.
fn quat_diff(a: &[f64], b: &[f64]) -> f64 {
    let d = |s: f64| (0..4).map(|i| (a[i] - s * b[i]).abs()).fold(0.0, f64::max);
    d(1.0).min(d(-1.0))
}

fn fmt(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(" ")
}

#[test]
fn mean_matches_scipy() {
    for (block, weighted) in [("mean", false), ("weighted_mean", true)] {
        for row in reference("estimation_mean.txt", block) {
            let n = row[0] as usize;
            let mut input = String::new();
            for i in 0..n {
                let q = &row[1 + 4 * i..5 + 4 * i];
                if weighted {
                    input += &format!("{} {:?}\n", fmt(q), row[1 + 4 * n + i]);
                } else {
                    input += &format!("{}\n", fmt(q));
                }
            }
            let args: &[&str] = if weighted {
                &["mean", "--weighted"]
            } else {
                &["mean"]
            };
            let m = ok_numbers(args, &input, 4);
            let expected = &row[1 + 5 * n..];
            assert!(m[3] >= 0.0, "canonical: {m:?}");
            assert!(
                quat_diff(&m, expected) < 1e-13,
                "{block} n = {n}: {m:?} vs {expected:?}"
            );
        }
    }
}

#[test]
fn align_matches_scipy() {
    for row in reference("estimation_align.txt", "align") {
        let n = row[0] as usize;
        let mut input = String::new();
        let (mut total, mut scale2) = (0.0, 0.0);
        for i in 0..n {
            let a = &row[1 + 3 * i..4 + 3 * i];
            let b = &row[1 + 3 * n + 3 * i..4 + 3 * n + 3 * i];
            let w = row[1 + 6 * n + i];
            total += w;
            scale2 += w * (a.iter().chain(b).map(|x| x * x).sum::<f64>());
            input += &format!("{} {} {w:?}\n", fmt(a), fmt(b));
        }
        let out = ok_numbers(&["align"], &input, 5);
        let q = &row[1 + 7 * n..5 + 7 * n];
        assert!(out[3] >= 0.0);
        assert!(quat_diff(&out, q) < 1e-12, "n = {n}: {out:?} vs {q:?}");
        // scipy's rssd is sqrt(sum w (|a|^2 + |b|^2) - 2 sum s): its square is off by about
        // eps sum w (|a|^2 + |b|^2), so compare the squares.
        let rssd = row[5 + 7 * n];
        let ssd = out[4] * out[4] * total;
        assert!(
            (ssd - rssd * rssd).abs() < 64.0 * f64::EPSILON * scale2,
            "rms {} vs scipy's rssd {rssd}",
            out[4]
        );
    }
}

#[test]
fn align_single_antiparallel_pair_is_an_exact_half_turn() {
    for line in ["0 0 1 0 0 -1", "1 2 3 -2 -4 -6", "-1 0 0 3 0 0 2.5"] {
        let v: Vec<f64> = line.split(' ').map(|t| t.parse().unwrap()).collect();
        let out = ok_numbers(&["align"], &format!("{line}\n"), 5);
        assert_eq!(out[3], 0.0, "{line}: {out:?}");
        // R b is parallel to a: for a half turn about u (unit, perpendicular to b),
        // R b = 2 (u . b) u - b = -b.
        let u = [out[0], out[1], out[2]];
        let (a, b) = ([v[0], v[1], v[2]], [v[3], v[4], v[5]]);
        let ub: f64 = (0..3).map(|i| u[i] * b[i]).sum();
        assert!(ub.abs() < 1e-15, "axis not perpendicular: {out:?}");
        let na = a.iter().map(|x| x * x).sum::<f64>().sqrt();
        let nb = b.iter().map(|x| x * x).sum::<f64>().sqrt();
        for i in 0..3 {
            let rb = 2.0 * ub * u[i] - b[i];
            assert!((rb / nb - a[i] / na).abs() < 1e-15, "{line}: {out:?}");
        }
        // The residual of one pair is the difference of the lengths.
        assert!((out[4] - (na - nb).abs()).abs() < 1e-14, "{out:?}");
    }
}

#[test]
fn known_answers_and_blank_lines() {
    // Symmetric rotations about z (signs mixed): the mean is the middle one.
    let (s1, c1) = (0.05f64.sin(), 0.05f64.cos());
    let (s3, c3) = (0.15f64.sin(), 0.15f64.cos());
    let input = format!("0 0 {s1:?} {c1:?}\n\n0 0 {:?} {:?}\n", -s3, -c3);
    let m = ok_numbers(&["mean"], &input, 4);
    let (s2, c2) = (0.1f64.sin(), 0.1f64.cos());
    assert!(quat_diff(&m, &[0.0, 0.0, s2, c2]) < 1e-15, "{m:?}");
    // A zero weight ignores its rotation.
    let m = ok_numbers(&["mean", "--weighted"], "0 0 0 1 1\n1 0 0 0 0\n", 4);
    assert_eq!(m, [0.0, 0.0, 0.0, 1.0]);
    // Noise-free alignment: x -> y, y -> -x is the quarter turn about z; rms 0.
    let out = ok_numbers(&["align"], "0 1 0 1 0 0\n-1 0 0 0 1 0\n", 5);
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!(quat_diff(&out, &[0.0, 0.0, h, h]) < 1e-15, "{out:?}");
    assert!(out[4] < 1e-15);
}

#[test]
fn bad_input_is_one_error_line() {
    let line = "error: line ";
    let args = "error: arguments: ";
    fails(&["mean"], "0 0 0 1\n1 2 3\n", line, "2: expected 4 numbers");
    fails(&["mean"], "0 0 0 1 1\n", line, "1: expected 4 numbers");
    fails(
        &["mean", "--weighted"],
        "0 0 0 1\n",
        line,
        "1: expected 5 numbers",
    );
    fails(&["mean"], "0 0 x 1\n", line, "1: \"x\" is not a number");
    fails(&["mean"], "0 0 0 1\n0 NaN 0 1\n", line, "2: ");
    fails(&["mean"], "0 0 0 1\n0 0 0 0\n", line, "2: zero quaternion");
    fails(
        &["mean", "--weighted"],
        "0 0 0 1 2\n0 0 0 1 -1\n",
        line,
        "2: weight -1 is negative",
    );
    fails(
        &["mean", "--weighted"],
        "0 0 0 1 0\n1 0 0 0 0\n",
        args,
        "all weights are zero",
    );
    fails(&["mean"], "", args, "no rotations");
    fails(&["mean"], "\n\n", args, "no rotations");
    fails(
        &["align"],
        "1 0 0 1 0\n",
        line,
        "1: expected 6 or 7 numbers",
    );
    fails(
        &["align"],
        "1 0 0 0 1 0\n1 0 0 0 1 0 1 1\n",
        line,
        "2: expected 6 or 7 numbers",
    );
    fails(
        &["align"],
        "1 0 0 0 1 0 -0.5\n",
        line,
        "1: weight -0.5 is negative",
    );
    fails(&["align"], "1 0 0 0 1 inf\n", line, "1: ");
    fails(&["align"], "1 0 0 0 1 0 0\n", args, "all weights are zero");
    fails(&["align"], "", args, "no vector pairs");
}

#[test]
fn help_lists_the_commands() {
    let r = run(&["--help"], "");
    assert_eq!(r.code, Some(0));
    assert!(
        r.stdout.contains("mean") && r.stdout.contains("align"),
        "{}",
        r.stdout
    );
    let r = run(&["align", "--help"], "");
    assert!(r.stdout.contains("half turn"), "{}", r.stdout);
}
