//! The bodies of the command line's fuzz targets (`fuzz/fuzz_targets/`), here so that the
//! stable-toolchain replay test (`tests/fuzz_replay.rs`) runs the same code on the committed
//! corpus. Each body takes libFuzzer's bytes and panics when an invariant breaks: no panic on
//! any input, every `Ok` value finite, every answer of `versor serve` 200 or 4xx with a JSON
//! error. Not part of the command line's interface.

use serde_json::Value;
use versor::Quat;

use crate::frames::FrameFlags;
use crate::rep::{Options, Rep};
use crate::serve::api;

/// The largest element of the difference of the rotation matrices of two unit quaternions
/// (the accuracy measure of `ACCURACY.md`; `q` and `-q` are the same rotation).
fn matrix_distance(a: Quat<f64>, b: Quat<f64>) -> f64 {
    let (ma, mb) = (
        a.to_rotation_matrix().as_mat3().to_rows_array(),
        b.to_rotation_matrix().as_mat3().to_rows_array(),
    );
    let mut d: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            d = d.max((ma[i][j] - mb[i][j]).abs());
        }
    }
    d
}

fn assert_unit(q: Quat<f64>, what: &str) {
    let a = q.to_array();
    assert!(a.iter().all(|x| x.is_finite()), "{what}: non-finite {a:?}");
    let n = a.iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!((n - 1.0).abs() < 1e-12, "{what}: norm {n} of {a:?}");
}

/// The representations every read rotation is written in and read back from.
fn output_reps() -> Vec<Rep> {
    let mut reps = vec![
        Rep::Quat,
        Rep::QuatWxyz,
        Rep::Matrix,
        Rep::Rotvec,
        Rep::AxisAngle,
        Rep::Mrp,
        Rep::Gibbs,
        Rep::SixD,
        Rep::SixDRows,
    ];
    for seq in ["xyz", "zyx", "ZXZ", "yxy"] {
        reps.push(format!("euler:{seq}").parse().expect("a valid sequence"));
    }
    reps
}

/// A read rotation, written in every representation and read back: finite numbers, and the
/// same rotation within `1e-12` (matrix distance; degrees add the rounding of the unit change).
fn check_round_trips(q: Quat<f64>, opts: Options, extra: Option<Rep>) {
    let mut out = Vec::new();
    for rep in output_reps().into_iter().chain(extra) {
        match rep.write(q, opts, &mut out) {
            Ok(()) => {
                assert!(
                    out.iter().all(|x| x.is_finite()),
                    "{rep}: non-finite output {out:?}"
                );
                let back = rep
                    .read(&out, opts)
                    .unwrap_or_else(|e| panic!("{rep}: written {out:?} does not read: {e}"));
                let d = matrix_distance(q, back);
                assert!(d < 1e-12, "{rep}: round trip of {q:?} off by {d:e}");
            }
            Err(_) => assert!(
                rep == Rep::Gibbs,
                "{rep}: only a Gibbs vector may fail to be written"
            ),
        }
    }
}

/// `cli_parse`: the first byte picks the entry point, the rest is text (lossy UTF-8).
///
/// - 0: the number parser: `Ok` numbers are finite.
/// - 1: a `REP` string (first line) and its numbers (second line), with `--degrees` and
///   `--nearest` from the selector's high bits: a read rotation is a unit quaternion, and
///   its round trips through every representation hold.
/// - 2: `--from-frame` / `--to-frame` codes (first and second line): a change maps a unit
///   quaternion to a unit quaternion and a finite point to a finite point.
/// - 3: `versor frames CODE`.
/// - 4: `versor show --json REP NUMBERS` (lines as in 1) and `versor convert` of the numbers
///   from the lines after the first, from `REP` to quat.
pub fn fuzz_cli_parse(data: &[u8]) {
    let Some((&sel, rest)) = data.split_first() else {
        return;
    };
    let text = String::from_utf8_lossy(rest);
    let mut lines = text.splitn(2, '\n');
    let first = lines.next().unwrap_or("");
    let second = lines.next().unwrap_or("");
    let opts = Options {
        degrees: sel & 0x10 != 0,
        nearest: sel & 0x20 != 0,
    };
    match sel % 5 {
        0 => {
            let mut v = Vec::new();
            if crate::numbers::parse_numbers(&text, &mut v).is_ok() {
                assert!(v.iter().all(|x| x.is_finite()), "non-finite number {v:?}");
            }
        }
        1 => {
            let Ok(rep) = first.parse::<Rep>() else {
                return;
            };
            let again: Rep = rep
                .to_string()
                .parse()
                .unwrap_or_else(|e| panic!("{rep} does not parse back: {e}"));
            if !matches!(rep, Rep::Davenport(_)) {
                assert_eq!(again, rep, "{rep} parses back to {again}");
            }
            let mut v = Vec::new();
            if crate::numbers::parse_numbers(second, &mut v).is_err() {
                return;
            }
            if let Ok(q) = rep.read(&v, opts) {
                assert_unit(q, &format!("{rep} {v:?}"));
                check_round_trips(q, opts, Some(rep));
            }
        }
        2 => {
            let nonempty = |s: &str| (!s.is_empty()).then(|| s.to_string());
            let flags = FrameFlags {
                from_frame: nonempty(first),
                to_frame: nonempty(second.lines().next().unwrap_or("")),
            };
            let _ = flags.output();
            if let Ok(change) = flags.change() {
                let q = Quat::new(0.1, -0.7, 0.3, 0.5).normalize();
                assert_unit(change.rotation(q), "frame change");
                let p = change.world_point(versor::Vec3::new(1.0, -2.0, 3.0));
                assert!(p.to_array().iter().all(|x| x.is_finite()));
            }
        }
        3 => {
            let mut out = Vec::new();
            let _ = crate::frames::draw(first, &mut out);
        }
        _ => {
            let Ok(rep) = first.parse::<Rep>() else {
                return;
            };
            let mut v = Vec::new();
            if crate::numbers::parse_numbers(second.lines().next().unwrap_or(""), &mut v).is_ok() {
                if let Ok(doc) = crate::show::show_json(rep, &v, opts) {
                    assert_finite_json(&doc, "show");
                }
            }
            let mut out = Vec::new();
            let _ = crate::convert::convert_stream(
                second.as_bytes(),
                rep,
                Rep::Quat,
                opts,
                crate::convert::Transform::Identity,
                crate::frames::FrameChange::NONE,
                &mut out,
            );
        }
    }
}

/// No number in a JSON document is non-finite (serde_json cannot hold one; a NaN would have
/// become `null`, which only `gibbs` at a half turn and absent options may be).
fn assert_finite_json(v: &Value, path: &str) {
    match v {
        Value::Number(n) => assert!(n.as_f64().is_some_and(f64::is_finite), "{path}: number {n}"),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| assert_finite_json(x, &format!("{path}[{i}]"))),
        Value::Object(m) => m
            .iter()
            .for_each(|(k, x)| assert_finite_json(x, &format!("{path}.{k}"))),
        _ => {}
    }
}

/// `serve_api`: the first byte picks the handler of `versor serve` (`/api/show`, `/api/meta`,
/// `/api/euler`, `/api/expmap`, `/api/interpolate`), the rest is its query string (lossy
/// UTF-8) or body. Every answer is 200 with finite numbers, or 4xx with `{"error": STRING}`;
/// never 500 and never a panic.
pub fn fuzz_serve_api(data: &[u8]) {
    let Some((&sel, rest)) = data.split_first() else {
        return;
    };
    let text = String::from_utf8_lossy(rest);
    let (status, body) = match sel % 5 {
        0 => api::show(Some(&text)),
        1 => api::meta(),
        2 => api::euler(Some(&text)),
        3 => api::expmap(Some(&text)),
        _ => api::interpolate(rest),
    };
    match status {
        200 => assert_finite_json(&body, "answer"),
        400..=499 => assert!(
            body.get("error").is_some_and(Value::is_string),
            "status {status} without an error string: {body}"
        ),
        _ => panic!("status {status}: {body}"),
    }
}
