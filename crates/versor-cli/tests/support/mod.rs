//! Helpers for the end-to-end tests: running the binary, checking its number format, and an
//! independent reference implementation of every representation's rotation matrix (so the
//! tests do not trust the library to check itself).
//!
//! Several test crates include this module and each uses part of it.
#![allow(dead_code)]

use std::f64::consts::{FRAC_PI_2, PI};
use std::io::Write;
use std::process::{Command, Stdio};

/// The binary under test.
pub const BIN: &str = env!("CARGO_BIN_EXE_versor");

/// What one run of the binary produced.
#[derive(Debug)]
pub struct Run {
    /// The exit code (`None` if killed by a signal).
    pub code: Option<i32>,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
}

/// Runs `versor ARGS` with `stdin` as its standard input.
pub fn run(args: &[&str], stdin: &str) -> Run {
    let mut child = Command::new(BIN)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn versor");
    let mut input = child.stdin.take().expect("stdin");
    let data = stdin.as_bytes().to_vec();
    // Write from another thread: a large input and a large output would otherwise deadlock.
    let writer = std::thread::spawn(move || {
        // The binary may stop reading early (on a bad line): a broken pipe is fine then.
        let _ = input.write_all(&data);
    });
    let out = child.wait_with_output().expect("wait for versor");
    writer.join().expect("stdin writer");
    Run {
        code: out.status.code(),
        stdout: String::from_utf8(out.stdout).expect("stdout is UTF-8"),
        stderr: String::from_utf8(out.stderr).expect("stderr is UTF-8"),
    }
}

/// Runs the binary, asserts success and an empty standard error, and returns standard output.
pub fn ok(args: &[&str], stdin: &str) -> String {
    let r = run(args, stdin);
    assert!(
        r.code == Some(0) && r.stderr.is_empty(),
        "versor {args:?} failed: exit {:?}\nstderr: {}\nstdout: {}",
        r.code,
        r.stderr,
        r.stdout
    );
    r.stdout
}

/// Runs the binary, asserts a non-zero exit with exactly one line on standard error (and no
/// panic), and returns (standard output, the error line without its newline).
pub fn fail(args: &[&str], stdin: &str) -> (String, String) {
    let r = run(args, stdin);
    assert!(
        matches!(r.code, Some(c) if c != 0),
        "versor {args:?} should fail, got exit {:?}\nstdout: {}\nstderr: {}",
        r.code,
        r.stdout,
        r.stderr
    );
    assert!(
        r.stderr.ends_with('\n') && r.stderr.matches('\n').count() == 1,
        "versor {args:?}: expected exactly one line on stderr, got {:?}",
        r.stderr
    );
    assert!(
        !r.stderr.contains("panicked"),
        "versor {args:?} panicked: {}",
        r.stderr
    );
    let line = r.stderr.trim_end_matches('\n').to_string();
    (r.stdout, line)
}

/// The single output line of a one-rotation command, parsed (format-checked).
pub fn ok_numbers(args: &[&str], stdin: &str) -> Vec<f64> {
    let out = ok(args, stdin);
    assert!(
        out.ends_with('\n') && out.matches('\n').count() == 1,
        "versor {args:?}: expected one line, got {out:?}"
    );
    parse_line(out.trim_end_matches('\n'))
}

// ---------------------------------------------------------------------------------------------
// Number format
// ---------------------------------------------------------------------------------------------

/// The shortest round-trip form of `v` laid out as the `ryu` crate (and the issue) does,
/// derived independently from Rust's shortest `{:e}` digits: decimal notation with `.0` for
/// integers when the decimal exponent is in (-5, 16], scientific (`1e-7`, `1.5e20`) otherwise;
/// zero (of either sign) as `0.0`.
pub fn shortest(v: f64) -> String {
    if v == 0.0 {
        return "0.0".into();
    }
    let sci = format!("{v:e}");
    let (mant, exp) = sci.split_once('e').expect("scientific form");
    let exp: i32 = exp.parse().expect("exponent");
    let sign = if mant.starts_with('-') { "-" } else { "" };
    let digits: String = mant.trim_start_matches('-').replace('.', "");
    let len = digits.len() as i32;
    let kk = exp + 1; // 10^(kk-1) <= |v| < 10^kk
    let k = kk - len; // |v| = digits * 10^k
    let body = if 0 <= k && kk <= 16 {
        format!("{digits}{}.0", "0".repeat(k as usize))
    } else if 0 < kk && kk <= 16 {
        let (a, b) = digits.split_at(kk as usize);
        format!("{a}.{b}")
    } else if -5 < kk && kk <= 0 {
        format!("0.{}{digits}", "0".repeat((-kk) as usize))
    } else if len == 1 {
        format!("{digits}e{}", kk - 1)
    } else {
        let (a, b) = digits.split_at(1);
        format!("{a}.{b}e{}", kk - 1)
    };
    format!("{sign}{body}")
}

/// Checks the output format of one line of numbers: separated by exactly one space, no leading
/// or trailing space, each number finite and printed in its shortest round-trip form (never
/// `-0.0`). Returns the numbers, or what is wrong.
pub fn try_parse_line(line: &str) -> Result<Vec<f64>, String> {
    if line.is_empty() {
        return Err("empty line".into());
    }
    if line.starts_with(' ') || line.ends_with(' ') || line.contains("  ") {
        return Err(format!("not single-space separated: {line:?}"));
    }
    let mut out = Vec::new();
    for token in line.split(' ') {
        let v: f64 = token
            .parse()
            .map_err(|_| format!("{token:?} is not a number in {line:?}"))?;
        if !v.is_finite() {
            return Err(format!("non-finite {token:?} in {line:?}"));
        }
        let expected = shortest(v);
        if token != expected {
            return Err(format!(
                "{token:?} is not the shortest round-trip form {expected:?} (line {line:?})"
            ));
        }
        out.push(v);
    }
    Ok(out)
}

/// [`try_parse_line`], panicking on a format error.
pub fn parse_line(line: &str) -> Vec<f64> {
    try_parse_line(line).unwrap_or_else(|e| panic!("{e}"))
}

/// Whether `a` and `b` agree elementwise within `tol`.
pub fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// Asserts [`close`], with a readable message.
#[track_caller]
pub fn assert_close(actual: &[f64], expected: &[f64], tol: f64, what: &str) {
    assert!(
        close(actual, expected, tol),
        "{what}: got {actual:?}, expected {expected:?} (tol {tol:e})"
    );
}

// ---------------------------------------------------------------------------------------------
// Reference math (independent of the library)
// ---------------------------------------------------------------------------------------------

/// A 3x3 matrix, rows.
pub type M3 = [[f64; 3]; 3];

/// The identity.
pub const I3: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// `a b`.
pub fn mul(a: &M3, b: &M3) -> M3 {
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

/// `a^T`.
pub fn transpose(a: &M3) -> M3 {
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = a[j][i];
        }
    }
    m
}

/// The largest elementwise difference.
pub fn max_diff(a: &M3, b: &M3) -> f64 {
    let mut d: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let e = (a[i][j] - b[i][j]).abs();
            if e.is_nan() || e > d {
                d = e; // NaN propagates
            }
        }
    }
    d
}

/// The determinant.
pub fn det(a: &M3) -> f64 {
    a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
}

/// `M v`.
pub fn apply(m: &M3, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

/// The active rotation matrix of the Hamilton quaternion `x y z w` (normalized here).
pub fn quat_mat(q: [f64; 4]) -> M3 {
    let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    let [x, y, z, w] = q.map(|c| c / n);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
        ],
        [
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
        ],
        [
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// The Hamilton product `a b` of quaternions `x y z w`.
pub fn quat_mul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw * bx + bw * ax + (ay * bz - az * by),
        aw * by + bw * ay + (az * bx - ax * bz),
        aw * bz + bw * az + (ax * by - ay * bx),
        aw * bw - (ax * bx + ay * by + az * bz),
    ]
}

/// The rotation by `t` radians about coordinate axis `axis` (0 = x, 1 = y, 2 = z).
pub fn axis_rot(axis: usize, t: f64) -> M3 {
    let (s, c) = t.sin_cos();
    match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// Rodrigues: the rotation by `t` radians about `axis` (normalized here; zero axis: identity).
pub fn axis_angle_mat(axis: [f64; 3], t: f64) -> M3 {
    let n = axis.iter().map(|c| c * c).sum::<f64>().sqrt();
    if n == 0.0 {
        return I3;
    }
    let [x, y, z] = axis.map(|c| c / n);
    let k: M3 = [[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]];
    let k2 = mul(&k, &k);
    let (s, c) = t.sin_cos();
    let mut m = I3;
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] += s * k[i][j] + (1.0 - c) * k2[i][j];
        }
    }
    m
}

/// An Euler sequence as the issue defines it: three letters, lower case extrinsic, upper case
/// intrinsic.
#[derive(Clone, Copy, Debug)]
pub struct Seq {
    /// The axes in the order written (0 = x, 1 = y, 2 = z).
    pub axes: [usize; 3],
    /// Extrinsic (fixed axes) rather than intrinsic (moving axes).
    pub extrinsic: bool,
}

impl Seq {
    /// Parses `xyz`, `ZYX`, ...
    pub fn parse(s: &str) -> Seq {
        let extrinsic = s.chars().all(|c| c.is_ascii_lowercase());
        let axes: Vec<usize> = s
            .to_ascii_lowercase()
            .chars()
            .map(|c| match c {
                'x' => 0,
                'y' => 1,
                'z' => 2,
                _ => panic!("bad axis {c}"),
            })
            .collect();
        Seq {
            axes: [axes[0], axes[1], axes[2]],
            extrinsic,
        }
    }

    /// First and third axes equal (`zxz`): the middle angle is in [0, pi].
    pub fn is_proper(&self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The rotation matrix of the angles (radians): intrinsic `R_a(a) R_b(b) R_c(c)`,
    /// extrinsic `R_c(c) R_b(b) R_a(a)`.
    pub fn matrix(&self, a: [f64; 3]) -> M3 {
        let r = [0, 1, 2].map(|i| axis_rot(self.axes[i], a[i]));
        if self.extrinsic {
            mul(&mul(&r[2], &r[1]), &r[0])
        } else {
            mul(&mul(&r[0], &r[1]), &r[2])
        }
    }

    /// Whether the rotation `m` is at this sequence's gimbal lock (within `tol`), computed from
    /// the matrix: for the intrinsic form `i j k` (an extrinsic sequence reversed), row `i` of
    /// `R_i(a) R_j(b) R_k(c)` holds `sin b` in column `k` and `cos b` spread over columns `i`
    /// and `j` (Tait-Bryan); for proper `i j i`, `cos b` in column `i` and `sin b` over the
    /// other two.
    pub fn lock_measure(&self, m: &M3) -> f64 {
        let [i, j, _] = if self.extrinsic {
            [self.axes[2], self.axes[1], self.axes[0]]
        } else {
            self.axes
        };
        let other = 3 - i - j;
        if self.is_proper() {
            m[i][j].hypot(m[i][other])
        } else {
            m[i][i].hypot(m[i][j])
        }
    }
}

/// Maps `f` over `items` on a few threads (each item typically runs the binary), keeping order.
pub fn parallel_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Mutex;
    let threads = std::thread::available_parallelism()
        .map_or(4, |n| n.get())
        .clamp(2, 8);
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<R>>> = Mutex::new((0..items.len()).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= items.len() {
                    break;
                }
                let r = f(&items[i]);
                results.lock().expect("results")[i] = Some(r);
            });
        }
    });
    results
        .into_inner()
        .expect("results")
        .into_iter()
        .map(|r| r.expect("every item mapped"))
        .collect()
}

/// The name of a representation's Euler sequence, if it is `euler:SEQ`.
pub fn euler_seq(rep: &str) -> Option<Seq> {
    rep.strip_prefix("euler:").map(Seq::parse)
}

/// The rotation matrix of `values` in representation `rep` (angles in degrees if `degrees`),
/// computed independently of the library.
pub fn rep_mat(rep: &str, v: &[f64], degrees: bool) -> Result<M3, String> {
    let ang = |a: f64| if degrees { a.to_radians() } else { a };
    let arity = match rep {
        "quat" | "axis-angle" => 4,
        "matrix" => 9,
        _ => 3,
    };
    if v.len() != arity {
        return Err(format!(
            "{rep}: expected {arity} numbers, got {}: {v:?}",
            v.len()
        ));
    }
    Ok(match rep {
        "quat" => quat_mat([v[0], v[1], v[2], v[3]]),
        "matrix" => [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]],
        "rotvec" => {
            let r = [ang(v[0]), ang(v[1]), ang(v[2])];
            let t = r.iter().map(|c| c * c).sum::<f64>().sqrt();
            axis_angle_mat(r, t)
        }
        "axis-angle" => axis_angle_mat([v[0], v[1], v[2]], ang(v[3])),
        _ => euler_seq(rep)
            .ok_or_else(|| format!("unknown rep {rep}"))?
            .matrix([ang(v[0]), ang(v[1]), ang(v[2])]),
    })
}

/// Checks that the output `values` in `rep` are canonical: quaternion `w >= 0` and unit;
/// matrix orthonormal with det +1; rotation vector `|r| <= pi`; axis-angle unit axis and angle
/// in [0, pi]; Euler first and third in [-pi, pi], middle in [-pi/2, pi/2] (Tait-Bryan) or
/// [0, pi] (proper), and the third angle exactly 0 whenever the middle one is exactly at lock.
pub fn check_canonical(rep: &str, v: &[f64], degrees: bool) -> Result<(), String> {
    let (full, half) = if degrees {
        (180.0, 90.0)
    } else {
        (PI, FRAC_PI_2)
    };
    let norm = |s: &[f64]| s.iter().map(|c| c * c).sum::<f64>().sqrt();
    let bad = |why: &str| Err(format!("{rep} {v:?} not canonical: {why}"));
    match rep {
        "quat" => {
            if v[3] < 0.0 {
                return bad("w < 0");
            }
            if (norm(v) - 1.0).abs() > 1e-15 {
                return bad("not unit");
            }
        }
        "matrix" => {
            let m = rep_mat(rep, v, degrees)?;
            if max_diff(&mul(&transpose(&m), &m), &I3) > 1e-14 || (det(&m) - 1.0).abs() > 1e-14 {
                return bad("not a rotation matrix");
            }
        }
        "rotvec" => {
            if norm(v) > full * (1.0 + 2.0 * f64::EPSILON) {
                return bad("|r| > pi");
            }
        }
        "axis-angle" => {
            if (norm(&v[..3]) - 1.0).abs() > 1e-15 {
                return bad("axis not unit");
            }
            if !(0.0..=full).contains(&v[3]) {
                return bad("angle outside [0, pi]");
            }
        }
        _ => {
            let seq = euler_seq(rep).expect("euler rep");
            if v[0].abs() > full || v[2].abs() > full {
                return bad("first or third angle outside [-pi, pi]");
            }
            let (lo, hi) = if seq.is_proper() {
                (0.0, full)
            } else {
                (-half, half)
            };
            if !(lo..=hi).contains(&v[1]) {
                return bad("middle angle out of range");
            }
            if (v[1] == lo || v[1] == hi) && v[2] != 0.0 {
                return bad("at gimbal lock but third angle not 0");
            }
        }
    }
    Ok(())
}

/// The 28 representations: quat, matrix, rotvec, axis-angle and `euler:SEQ` for the 12
/// intrinsic (upper case) and 12 extrinsic (lower case) sequences.
pub fn all_reps() -> Vec<String> {
    let mut reps: Vec<String> = ["quat", "matrix", "rotvec", "axis-angle"]
        .map(String::from)
        .to_vec();
    for seq in all_sequences() {
        reps.push(format!("euler:{seq}"));
    }
    reps
}

/// The 24 Euler sequences: the 12 intrinsic ones, then the 12 extrinsic ones.
pub fn all_sequences() -> Vec<String> {
    let base = [
        "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    ];
    let mut out: Vec<String> = base.iter().map(|s| s.to_string()).collect();
    out.extend(base.iter().map(|s| s.to_ascii_lowercase()));
    out
}
