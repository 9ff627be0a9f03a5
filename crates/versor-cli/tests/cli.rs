//! End-to-end tests of the `versor` binary (issue 4): every representation to every other on
//! fixtures (through the streaming mode), the output format and canonical forms, `--degrees`,
//! every bad input, streaming, `show` (table and JSON), `compose`, `inverse`, `apply`,
//! `interpolate`, `--help` and `--version`.
//!
//! Results are checked against an independent reference (`support`: rotation matrices computed
//! here from the printed numbers), not against the library.

mod support;

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use support::*;

/// The fixture rotations, as quaternions `x y z w` (not necessarily unit: the binary
/// normalizes them, the reference too).
const FIXTURES: &[(&str, &str)] = &[
    ("identity", "0 0 0 1"),
    ("90 deg about z", "0 0 1 1"),
    ("180 deg about x", "1 0 0 0"),
    ("random-looking", "0.2 -0.5 0.3 0.7"),
    ("random-looking, w < 0", "-0.1 0.2 -0.3 -0.9"),
    ("120 deg about (1, 1, 1)", "1 1 1 1"),
    ("near 180 deg (pi - 1.1e-7)", "1 2 3 1e-7"),
    // R_z(2 atan(1/2)) R_y(90 deg): pitch exactly 90 deg for ZYX (and xyz).
    ("ZYX gimbal lock (pitch 90 deg)", "-0.5 1 0.5 1"),
    ("tiny 1e-9 about x", "5e-10 0 0 1"),
    (
        "tiny 1e-9 about (2, -3, 6)/7",
        "1.4285714285714286e-10 -2.142857142857143e-10 4.285714285714286e-10 1",
    ),
];

/// The fixtures' reference rotation matrices.
fn fixture_mats() -> Vec<M3> {
    FIXTURES
        .iter()
        .map(|(_, q)| {
            let v: Vec<f64> = q.split(' ').map(|t| t.parse().unwrap()).collect();
            quat_mat([v[0], v[1], v[2], v[3]])
        })
        .collect()
}

/// The fixtures as one stdin text, one quaternion per line.
fn fixture_input() -> String {
    FIXTURES.iter().map(|(_, q)| format!("{q}\n")).collect()
}

/// Tolerance of the every-to-every test: largest element of the rotation-matrix difference.
const TOL: f64 = 1e-12;

/// Checks the output of a stream conversion to `to` of all fixtures: success, one line per
/// fixture, the format, canonical values, the same rotation as the fixture. Returns failures.
fn check_fixture_stream(label: &str, to: &str, r: &Run, degrees: bool) -> Vec<String> {
    let mut fails = Vec::new();
    if r.code != Some(0) || !r.stderr.is_empty() {
        fails.push(format!("{label}: exit {:?}, stderr {:?}", r.code, r.stderr));
        return fails;
    }
    let lines: Vec<&str> = r.stdout.lines().collect();
    if lines.len() != FIXTURES.len() || !r.stdout.ends_with('\n') {
        fails.push(format!(
            "{label}: {} output lines for {} inputs: {:?}",
            lines.len(),
            FIXTURES.len(),
            r.stdout
        ));
        return fails;
    }
    for ((line, (name, _)), want) in lines.iter().zip(FIXTURES).zip(fixture_mats()) {
        let v = match try_parse_line(line) {
            Ok(v) => v,
            Err(e) => {
                fails.push(format!("{label} [{name}]: {e}"));
                continue;
            }
        };
        match rep_mat(to, &v, degrees) {
            Ok(m) => {
                let d = max_diff(&m, &want);
                if d.is_nan() || d > TOL {
                    fails.push(format!(
                        "{label} [{name}]: {line:?} is off the fixture by {d:e}"
                    ));
                }
            }
            Err(e) => fails.push(format!("{label} [{name}]: {e}")),
        }
        if let Err(e) = check_canonical(to, &v, degrees) {
            fails.push(format!("{label} [{name}]: {e}"));
        }
    }
    fails
}

/// Stage 1 extra: where a fixture is exactly at a sequence's gimbal lock, the middle angle is
/// exactly the lock value and the third angle exactly 0.
fn check_exact_locks(to: &str, r: &Run, degrees: bool) -> Vec<String> {
    let Some(seq) = euler_seq(to) else {
        return Vec::new();
    };
    let (full, half) = if degrees {
        (180.0, 90.0)
    } else {
        (PI, FRAC_PI_2)
    };
    let mut fails = Vec::new();
    for ((line, (name, _)), m) in r.stdout.lines().zip(FIXTURES).zip(fixture_mats()) {
        if seq.lock_measure(&m) > 1e-12 {
            continue;
        }
        let Ok(v) = try_parse_line(line) else {
            continue;
        };
        let at_lock = if seq.is_proper() {
            v[1] == 0.0 || v[1] == full
        } else {
            v[1].abs() == half
        };
        if !at_lock || v[2] != 0.0 {
            fails.push(format!(
                "quat -> {to} [{name}] is at gimbal lock: expected the middle angle exactly at \
                 lock and the third exactly 0, got {line:?}"
            ));
        }
    }
    fails
}

/// Every REP to every REP: for each fixture, quat -> FROM (checked), then FROM -> TO (checked
/// against the fixture's rotation), for all 28 x 28 pairs, each pair one streaming run over all
/// fixtures.
#[test]
fn every_rep_to_every_rep() {
    let reps = all_reps();
    assert_eq!(reps.len(), 28);
    let input = fixture_input();
    let stage1 = parallel_map(&reps, |from| {
        run(&["convert", "--from", "quat", "--to", from], &input)
    });
    let mut fails = Vec::new();
    for (from, r) in reps.iter().zip(&stage1) {
        fails.extend(check_fixture_stream(
            &format!("quat -> {from}"),
            from,
            r,
            false,
        ));
        fails.extend(check_exact_locks(from, r, false));
    }
    assert!(
        fails.is_empty(),
        "{} failures:\n{}",
        fails.len(),
        fails.join("\n")
    );

    let pairs: Vec<(usize, usize)> = (0..reps.len())
        .flat_map(|f| (0..reps.len()).map(move |t| (f, t)))
        .collect();
    let stage2 = parallel_map(&pairs, |&(f, t)| {
        run(
            &["convert", "--from", &reps[f], "--to", &reps[t]],
            &stage1[f].stdout,
        )
    });
    for (&(f, t), r) in pairs.iter().zip(&stage2) {
        let label = format!("quat -> {} -> {}", reps[f], reps[t]);
        fails.extend(check_fixture_stream(&label, &reps[t], r, false));
    }
    assert!(
        fails.is_empty(),
        "{} failures (of {} pairs):\n{}",
        fails.len(),
        pairs.len(),
        fails
            .iter()
            .take(40)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}

/// The same round trip with `--degrees`: quat -> REP (angles in degrees, checked) -> quat.
#[test]
fn every_rep_round_trip_in_degrees() {
    let reps = all_reps();
    let input = fixture_input();
    let results = parallel_map(&reps, |rep| {
        let there = run(
            &["convert", "--degrees", "--from", "quat", "--to", rep],
            &input,
        );
        let back = run(
            &["convert", "--degrees", "--from", rep, "--to", "quat"],
            &there.stdout,
        );
        (there, back)
    });
    let mut fails = Vec::new();
    for (rep, (there, back)) in reps.iter().zip(&results) {
        fails.extend(check_fixture_stream(
            &format!("quat -> {rep} (degrees)"),
            rep,
            there,
            true,
        ));
        fails.extend(check_exact_locks(rep, there, true));
        fails.extend(check_fixture_stream(
            &format!("{rep} (degrees) -> quat"),
            "quat",
            back,
            true,
        ));
    }
    assert!(
        fails.is_empty(),
        "{} failures:\n{}",
        fails.len(),
        fails.join("\n")
    );
}

// ---------------------------------------------------------------------------------------------
// Output format and canonical forms
// ---------------------------------------------------------------------------------------------

#[test]
fn format_helper_matches_known_shortest_forms() {
    // The reference layout itself (the rules of ryu / the "shortest form").
    for (v, s) in [
        (0.0, "0.0"),
        (-0.0, "0.0"),
        (1.0, "1.0"),
        (-2.5, "-2.5"),
        (0.1, "0.1"),
        (1.0 / 3.0, "0.3333333333333333"),
        (PI, "3.141592653589793"),
        (1e-5, "0.00001"),
        (1.5e-7, "1.5e-7"),
        (1e-7, "1e-7"),
        (123456.0, "123456.0"),
        (1e15, "1000000000000000.0"),
        (1e16, "1e16"),
        (1.25e20, "1.25e20"),
        (6.123233995736766e-17, "6.123233995736766e-17"),
    ] {
        assert_eq!(shortest(v), s, "{v:e}");
        assert_eq!(s.parse::<f64>().unwrap(), v);
    }
    assert!(try_parse_line("1.0  2.0").is_err());
    assert!(try_parse_line("1.0 2.0 ").is_err());
    assert!(try_parse_line("1.00 2.0").is_err());
    assert!(try_parse_line("1 2.0").is_err());
    assert!(try_parse_line("-0.0").is_err());
    assert!(try_parse_line("NaN").is_err());
}

#[test]
fn exact_output_strings() {
    assert_eq!(
        ok(&words("convert --from quat --to quat 0 0 0 2"), ""),
        "0.0 0.0 0.0 1.0\n"
    );
    // No -0.0 (the conjugate of the identity has -0 components).
    assert_eq!(
        ok(&words("inverse --from quat 0 0 0 1"), ""),
        "0.0 0.0 0.0 1.0\n"
    );
    assert_eq!(
        ok(&words("convert --from quat --to matrix 1 0 0 0"), ""),
        "1.0 0.0 0.0 0.0 -1.0 0.0 0.0 0.0 -1.0\n"
    );
    assert_eq!(
        ok(&words("convert --from quat --to rotvec 1 0 0 0"), ""),
        "3.141592653589793 0.0 0.0\n"
    );
    assert_eq!(
        ok(&words("convert --from quat --to axis-angle 1 0 0 0"), ""),
        "1.0 0.0 0.0 3.141592653589793\n"
    );
    assert_eq!(
        ok(&words("convert --from quat --to euler:ZYX 0 0 0 1"), ""),
        "0.0 0.0 0.0\n"
    );
    // Exact gimbal lock of ZYX: pitch exactly pi/2, third angle exactly 0.
    let lock = ["0", "0", "1", "0", "1", "0", "-1", "0", "0"];
    let mut args = vec!["convert", "--from", "matrix", "--to", "euler:ZYX"];
    args.extend(lock);
    assert_eq!(ok(&args, ""), "0.0 1.5707963267948966 0.0\n");
    args[4] = "euler:xyz";
    assert_eq!(ok(&args, ""), "0.0 1.5707963267948966 0.0\n");
    // Large, small and integral numbers (an affine translation copies them exactly).
    assert_eq!(
        ok(
            &words("apply --from affine 1 0 0 1e20 0 1 0 1.5e-7 0 0 1 0.001"),
            "0 0 0\n"
        ),
        "1e20 1.5e-7 0.001\n"
    );
    assert_eq!(
        ok(
            &words("apply --from affine 1 0 0 0 0 1 0 0 0 0 1 0"),
            "123456 1e16 0.00001\n-1e-300 1e15 0.1\n"
        ),
        "123456.0 1e16 0.00001\n-1e-300 1000000000000000.0 0.1\n"
    );
}

#[test]
fn canonical_outputs() {
    // Quaternion: w >= 0, unit.
    let q = ok_numbers(&words("convert --from quat --to quat 0.1 0.2 0.3 -0.9"), "");
    let n = (0.01f64 + 0.04 + 0.09 + 0.81).sqrt();
    assert_close(
        &q,
        &[-0.1 / n, -0.2 / n, -0.3 / n, 0.9 / n],
        4e-16,
        "w >= 0",
    );
    check_canonical("quat", &q, false).unwrap();
    // Rotation vector: |r| <= pi (4 rad about z is 2 pi - 4 about -z).
    let r = ok_numbers(&words("convert --from rotvec --to rotvec 0 0 4"), "");
    assert_close(&r, &[0.0, 0.0, 4.0 - 2.0 * PI], 1e-15, "rotvec wrapped");
    // Axis-angle: unit axis, angle in [0, pi].
    let a = ok_numbers(
        &words("convert --from axis-angle --to axis-angle 0 0 2 4"),
        "",
    );
    assert_close(
        &a,
        &[0.0, 0.0, -1.0, 2.0 * PI - 4.0],
        1e-15,
        "axis-angle > pi",
    );
    let a = ok_numbers(
        &words("convert --from axis-angle --to axis-angle 0 3 4 -1"),
        "",
    );
    assert_close(
        &a,
        &[0.0, -0.6, -0.8, 1.0],
        1e-15,
        "axis-angle negative angle",
    );
    // Euler angles given out of range come back in range, same rotation.
    for seq in all_sequences() {
        let rep = format!("euler:{seq}");
        let v = ok_numbers(
            &["convert", "--from", &rep, "--to", &rep, "4", "2.5", "-4"],
            "",
        );
        check_canonical(&rep, &v, false).unwrap();
        let want = rep_mat(&rep, &[4.0, 2.5, -4.0], false).unwrap();
        let got = rep_mat(&rep, &v, false).unwrap();
        assert!(max_diff(&got, &want) < 1e-14, "{rep}: {v:?}");
    }
    // Exact gimbal lock given as Euler angles: third angle 0, whole turn in the first.
    let v = ok_numbers(
        &words("convert --degrees --from euler:ZYX --to euler:ZYX 30 90 10"),
        "",
    );
    assert_eq!(v[1], 90.0);
    assert_eq!(v[2], 0.0);
    assert!((v[0] - 20.0).abs() < 1e-12, "{v:?}");
}

#[test]
fn degrees_for_angle_inputs_and_outputs() {
    let e = ok_numbers(
        &words("convert --degrees --from euler:ZYX --to euler:ZYX 30 20 10"),
        "",
    );
    assert_close(&e, &[30.0, 20.0, 10.0], 1e-12, "euler degrees round trip");
    let e = ok_numbers(
        &words("convert --degrees --from euler:ZYX --to euler:xyz 30 20 10"),
        "",
    );
    assert_close(&e, &[10.0, 20.0, 30.0], 1e-12, "ZYX = reversed xyz");
    // Degrees in, radians out, and back.
    let e = ok_numbers(&words("convert --from quat --to euler:ZYX 0 0 1 1"), "");
    assert_close(&e, &[FRAC_PI_2, 0.0, 0.0], 1e-15, "radians by default");
    let q = ok_numbers(
        &words("convert --degrees --from euler:zxz --to quat 90 0 0"),
        "",
    );
    let s = FRAC_PI_4.sin();
    assert_close(&q, &[0.0, 0.0, s, s], 1e-15, "euler input in degrees");
    // Axis-angle: the angle only.
    let a = ok_numbers(
        &words("convert --degrees --from quat --to axis-angle 0 0 1 1"),
        "",
    );
    assert_close(
        &a,
        &[0.0, 0.0, 1.0, 90.0],
        1e-12,
        "axis-angle output degrees",
    );
    let q = ok_numbers(
        &words("convert --degrees --from axis-angle --to quat 0 0 5 90"),
        "",
    );
    assert_close(&q, &[0.0, 0.0, s, s], 1e-15, "axis-angle input degrees");
    // Rotation vector: its length.
    let r = ok_numbers(
        &words("convert --degrees --from quat --to rotvec 0 0 1 1"),
        "",
    );
    assert_close(&r, &[0.0, 0.0, 90.0], 1e-12, "rotvec output degrees");
    let q = ok_numbers(
        &words("convert --degrees --from rotvec --to quat 0 0 90"),
        "",
    );
    assert_close(&q, &[0.0, 0.0, s, s], 1e-15, "rotvec input degrees");
    // Quaternions and matrices are unaffected.
    let with = ok(
        &words("convert --degrees --from quat --to matrix 0.2 -0.5 0.3 0.7"),
        "",
    );
    let without = ok(
        &words("convert --from quat --to matrix 0.2 -0.5 0.3 0.7"),
        "",
    );
    assert_eq!(with, without);
    // An Euler output in degrees stays in [-180, 180] / [-90, 90].
    let e = ok_numbers(
        &words("convert --degrees --from quat --to euler:XYZ -0.1 0.9 0.3 0.2"),
        "",
    );
    check_canonical("euler:XYZ", &e, true).unwrap();
}

#[test]
fn separators_commas_and_spaces() {
    let want = "0.0 0.0 0.7071067811865476 0.7071067811865476\n";
    for args in [
        vec!["0,0,1,1"],
        vec!["0,", "0", ",1", "1"],
        vec!["0, 0", "1 ,1"],
        vec!["0", "0", "1", "1"],
    ] {
        let mut a = vec!["convert", "--from", "quat", "--to", "quat"];
        a.extend(&args);
        assert_eq!(ok(&a, ""), want, "{args:?}");
    }
    let out = ok(
        &["convert", "--from", "quat", "--to", "quat"],
        "0,0,1,1\n0, 0, 1, 1\n 0\t0 ,1,  1 \n0 0 1 1\n",
    );
    assert_eq!(out, want.repeat(4));
}

#[test]
fn non_unit_quaternions_are_normalized() {
    let q = ok_numbers(&words("convert --from quat --to quat 0 0 3 4"), "");
    assert_close(&q, &[0.0, 0.0, 0.6, 0.8], 2e-16, "3-4-5");
    let q = ok_numbers(
        &words("convert --from quat --to quat 1e-200 0 0 1e-200"),
        "",
    );
    let s = FRAC_PI_4.sin();
    assert_close(&q, &[s, 0.0, 0.0, s], 2e-16, "tiny");
    let q = ok_numbers(&words("convert --from quat --to quat 0 3e200 0 4e200"), "");
    assert_close(&q, &[0.0, 0.6, 0.0, 0.8], 2e-16, "huge");
    let m = ok_numbers(&words("convert --from quat --to matrix 0 0 10 10"), "");
    assert!(
        max_diff(
            &rep_mat("matrix", &m, false).unwrap(),
            &axis_rot(2, FRAC_PI_2)
        ) < 1e-15
    );
}

#[test]
fn matrix_input_tolerance_and_nearest() {
    let conv = |extra: &[&str], m: &str| {
        let mut a = vec!["convert", "--from", "matrix", "--to", "quat"];
        a.extend(extra);
        a.extend(m.split(' '));
        run(&a, "")
    };
    // |R^T R - I| = 1.0000004^2 - 1 = 8e-7 <= 1e-6: accepted.
    let r = conv(&[], "1 0 0 0 1 0 0 0 1.0000004");
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert_close(
        &parse_line(r.stdout.trim_end()),
        &[0.0, 0.0, 0.0, 1.0],
        1e-6,
        "near I",
    );
    // A rotation perturbed by 3e-7 in one element: accepted, close to the rotation.
    let r = conv(&[], "0 -1 0 1.0000003 0 0 0 0 1");
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let q = parse_line(r.stdout.trim_end());
    assert!(max_diff(&quat_mat([q[0], q[1], q[2], q[3]]), &axis_rot(2, FRAC_PI_2)) < 1e-6);
    // 4e-6 and 0.21 off: refused, --nearest takes the nearest rotation.
    for m in [
        "1 0 0 0 1 0 0 0 1.000002",
        "1 0 0 0 1 0 0 0 1.1",
        "2 0 0 0 2 0 0 0 2",
    ] {
        let (_, err) = fail(
            &["convert", "--from", "matrix", "--to", "quat"]
                .into_iter()
                .chain(m.split(' '))
                .collect::<Vec<_>>(),
            "",
        );
        assert!(err.starts_with("error: arguments: "), "{err}");
        assert!(err.contains("not orthonormal"), "{err}");
        let r = conv(&["--nearest"], m);
        assert_eq!(r.stdout, "0.0 0.0 0.0 1.0\n", "--nearest {m}: {}", r.stderr);
    }
    // --nearest of a scaled, perturbed rotation about z by 90 deg.
    let r = conv(&["--nearest"], "0.01 -1.5 0 1.5 0.02 0 0 0 1.4");
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let q = parse_line(r.stdout.trim_end());
    assert!(max_diff(&quat_mat([q[0], q[1], q[2], q[3]]), &axis_rot(2, FRAC_PI_2)) < 1e-2);
    check_canonical("quat", &q, false).unwrap();
    // Streaming too.
    let r = run(
        &words("convert --nearest --from matrix --to rotvec"),
        "2 0 0 0 2 0 0 0 2\n0 -3 0 3 0 0 0 0 3\n",
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let lines: Vec<_> = r.stdout.lines().map(parse_line).collect();
    assert_close(&lines[0], &[0.0, 0.0, 0.0], 0.0, "2 I");
    assert_close(&lines[1], &[0.0, 0.0, FRAC_PI_2], 1e-15, "3 R_z(90)");
}

// ---------------------------------------------------------------------------------------------
// Bad input
// ---------------------------------------------------------------------------------------------

/// The words of a command line with no quoted arguments.
fn words(s: &str) -> Vec<&str> {
    s.split(' ').collect()
}

const QQ: &[&str] = &["convert", "--from", "quat", "--to", "quat"];
const ONE: &str = "0.0 0.0 0.0 1.0\n";

/// One bad input: `versor ARGS <<< stdin` fails with one line `error: LOCATION: ...` that says
/// each of `says` (case-insensitive), after writing exactly `stdout`. `location` is `line N`,
/// `arguments` or an option name such as `--at`.
#[track_caller]
fn check_bad(args: &[&str], stdin: &str, location: &str, says: &[&str], stdout: &str) {
    let (out, err) = fail(args, stdin);
    let prefix = format!("error: {location}: ");
    assert!(
        err.starts_with(&prefix),
        "versor {args:?} <<< {stdin:?}: expected {prefix:?}..., got {err:?}"
    );
    let lower = err.to_lowercase();
    for s in says {
        assert!(
            lower.contains(&s.to_lowercase()),
            "versor {args:?} <<< {stdin:?}: message should say {s:?}: {err:?}"
        );
    }
    assert_eq!(out, stdout, "versor {args:?} <<< {stdin:?}: stdout");
}

#[test]
fn bad_numbers_on_stdin_and_in_arguments() {
    // (from, bad values, what the message says)
    let cases: &[(&str, &str, &[&str])] = &[
        ("quat", "0 0 1", &["expected 4 numbers", "got 3"]),
        ("quat", "0 0 0 1 1", &["expected 4 numbers", "got 5"]),
        (
            "matrix",
            "1 0 0 0 1 0 0 0",
            &["expected 9 numbers", "got 8"],
        ),
        ("rotvec", "1 2", &["expected 3 numbers", "got 2"]),
        ("axis-angle", "1 2 3", &["expected 4 numbers", "got 3"]),
        ("euler:ZYX", "1 2 3 4", &["expected 3 numbers", "got 4"]),
        ("quat", "0 0 x 1", &["\"x\" is not a number"]),
        ("quat", "0 0 1.2.3 1", &["\"1.2.3\" is not a number"]),
        ("rotvec", "0x10 0 0", &["\"0x10\" is not a number"]),
        ("quat", "0 0 0 NaN", &["NaN or infinity"]),
        ("euler:xyz", "nan 0 0", &["NaN or infinity"]),
        ("quat", "inf 0 0 1", &["NaN or infinity"]),
        ("rotvec", "0 infinity 0", &["NaN or infinity"]),
        ("axis-angle", "1 0 0 1e999", &["NaN or infinity"]),
        ("quat", "0 0 0 0", &["zero quaternion"]),
        ("quat", "0,0,0,0", &["zero quaternion"]),
        ("axis-angle", "0 0 0 1", &["zero axis"]),
        ("matrix", "1 0 0 0 1 0 0 0 -1", &["reflection"]),
        ("matrix", "-1 0 0 0 -1 0 0 0 -1", &["reflection"]),
        ("matrix", "0 1 0 1 0 0 0 0 1", &["reflection"]),
        ("matrix", "1 0 0 0 1 0 0 0 1.1", &["not orthonormal"]),
        ("matrix", "1 0.1 0 0 1 0 0 0 1", &["not orthonormal"]),
        ("matrix", "0 0 0 0 0 0 0 0 0", &["not orthonormal"]),
    ];
    for &(from, bad, says) in cases {
        let args = ["convert", "--from", from, "--to", "quat"];
        // On stdin, after a good line and a blank one (which counts as a line).
        let first = good_line(from);
        check_bad(
            &args,
            &format!("{first}\n\n{bad}\n{first}\n"),
            "line 3",
            says,
            &format!("{ONE}\n"),
        );
        // On the command line.
        let mut with_values = args.to_vec();
        with_values.extend(bad.split(' '));
        check_bad(&with_values, "", "arguments", says, "");
    }
    // Negative infinity on stdin (on the command line, see
    // `negative_infinity_argument_is_reported_as_such`).
    check_bad(QQ, "-inf 0 0 1\n", "line 1", &["NaN or infinity"], "");
}

/// A valid input line for `from` that is the identity.
fn good_line(from: &str) -> &'static str {
    match from {
        "quat" => "0 0 0 1",
        "matrix" => "1 0 0 0 1 0 0 0 1",
        "axis-angle" => "1 0 0 0",
        _ => "0 0 0",
    }
}

#[test]
fn unknown_representations_and_invalid_sequences() {
    for rep in [
        "quaternion",
        "Quat",
        "euler",
        "matrix3",
        "axis_angle",
        "euler-ZYX",
        "",
    ] {
        for args in [
            ["convert", "--from", rep, "--to", "quat", "0", "0", "0", "1"],
            ["convert", "--from", "quat", "--to", rep, "0", "0", "0", "1"],
        ] {
            let (_, err) = fail(&args, "");
            assert!(err.starts_with("error: arguments: "), "{args:?}: {err}");
            assert!(err.contains("unknown representation"), "{args:?}: {err}");
        }
    }
    for seq in [
        "euler:xYz",
        "euler:XyZ",
        "euler:abc",
        "euler:xyw",
        "euler:xxy",
        "euler:XXY",
        "euler:xyy",
        "euler:ZZX",
        "euler:xy",
        "euler:xyzx",
        "euler:",
        "euler:x y",
    ] {
        for args in [
            vec!["convert", "--from", seq, "--to", "quat", "0", "0", "0"],
            vec!["convert", "--from", "quat", "--to", seq, "0", "0", "0", "1"],
            vec!["show", seq, "0", "0", "0"],
        ] {
            let (_, err) = fail(&args, "");
            assert!(err.starts_with("error: arguments: "), "{args:?}: {err}");
            assert!(err.contains("invalid Euler sequence"), "{args:?}: {err}");
        }
    }
    // Also when reading standard input (nothing is read, nothing written).
    let (out, err) = fail(
        &["convert", "--from", "euler:xxy", "--to", "quat"],
        "0 0 0\n",
    );
    assert_eq!(out, "");
    assert!(
        err.starts_with("error: arguments: invalid Euler sequence"),
        "{err}"
    );
}

#[test]
fn streaming_errors_name_the_line_and_keep_earlier_output() {
    // Line numbers count blank lines; the lines before the bad one are on stdout.
    check_bad(
        QQ,
        "0 0 0 1\n\n\n0 0 0 0\n0 0 0 1\n",
        "line 4",
        &["zero quaternion"],
        "0.0 0.0 0.0 1.0\n\n\n",
    );
    // Many good lines, then a bad one: all of them written first.
    let good: String = "0 0 0 1\n".repeat(5000);
    let (out, err) = fail(QQ, &format!("{good}0 0 0 x\n0 0 0 1\n"));
    assert_eq!(err, "error: line 5001: \"x\" is not a number");
    assert_eq!(out, ONE.repeat(5000));
    // The other streaming commands.
    check_bad(
        &["inverse", "--from", "quat"],
        "0 0 0 1\n1 2 3\n",
        "line 2",
        &["expected 4 numbers"],
        ONE,
    );
    check_bad(
        &["inverse", "--from", "matrix"],
        "1 0 0 0 1 0 0 0 1\n1 0 0 0 1 0 0 0 -1\n",
        "line 2",
        &["reflection"],
        "1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0\n",
    );
    check_bad(
        &["compose", "--from", "quat"],
        "0 0 0 1\n0 0 0 0\n",
        "line 2",
        &["zero quaternion"],
        "",
    );
    check_bad(
        &["compose", "--from", "axis-angle"],
        "0 0 1 1\n\n0 0 0 1\n",
        "line 3",
        &["zero axis"],
        "",
    );
}

#[test]
fn argument_errors_of_each_command() {
    let cases: &[(&[&str], &[&str])] = &[
        (&["show", "quat", "0", "0", "0"], &["expected 4 numbers"]),
        (&words("show quat 0 0 0 0"), &["zero quaternion"]),
        (&words("show matrix 1 0 0 0 1 0 0 0 -1"), &["reflection"]),
        (&words("show axis-angle 0 0 0 2"), &["zero axis"]),
        (&["show", "rotvec", "0", "nan", "0"], &["NaN or infinity"]),
        (
            &["show", "nope", "0", "0", "0"],
            &["unknown representation"],
        ),
        (&words("inverse --from quat 0 0 0 0"), &["zero quaternion"]),
        (
            &words("inverse --from quat --to bad 0 0 0 1"),
            &["unknown representation"],
        ),
        (
            &["compose", "--from", "quat", "0 0 0 1", "0 0 1"],
            &["rotation 2", "expected 4 numbers"],
        ),
        (
            &["compose", "--from", "quat", "0 0 0 x"],
            &["rotation 1", "not a number"],
        ),
        (&["compose", "--from", "quat"], &["no rotations"]),
        (
            &words("apply --from affine 1 2 3"),
            &["expected 12 numbers"],
        ),
        (
            &words("apply --from matrix4 1 0 0 0 1"),
            &["expected 16 numbers"],
        ),
        (&words("apply --from quat 0 0 0 0"), &["zero quaternion"]),
        (
            &["apply", "--from", "bogus", "1"],
            &["unknown representation"],
        ),
        (
            &words("apply --from matrix 1 0 0 0 1 0 0 0 2"),
            &["not orthonormal"],
        ),
    ];
    for &(args, says) in cases {
        let (out, err) = fail(args, "");
        assert_eq!(out, "", "{args:?}");
        assert!(err.starts_with("error: arguments: "), "{args:?}: {err}");
        for s in says {
            assert!(err.contains(s), "{args:?}: should say {s:?}: {err}");
        }
    }
    // Clap-level errors are also one line and a non-zero exit.
    for args in [
        &["convert", "--from", "quat"][..],
        &["bogus"],
        &["show", "quat"],
        &["interpolate"],
        &["interpolate", "--method", "nope", "--at", "0"],
        &words("convert --from quat --to quat --frobnicate"),
    ] {
        let (_, err) = fail(args, "");
        assert!(err.starts_with("error:"), "{args:?}: {err}");
    }
}

// ---------------------------------------------------------------------------------------------
// Streaming
// ---------------------------------------------------------------------------------------------

#[test]
fn streaming_keeps_order_and_blank_lines() {
    // 1000 rotations about z by i/100 rad in axis-angle, with blank lines every 7th line.
    let mut input = String::new();
    let mut expect: Vec<Option<f64>> = Vec::new();
    for i in 0..1000 {
        if i % 7 == 3 {
            input.push_str(if i % 2 == 0 { "\n" } else { "  \t \n" });
            expect.push(None);
        } else {
            let t = i as f64 / 100.0;
            input.push_str(&format!("0 0 1 {t}\n"));
            expect.push(Some(t));
        }
    }
    let out = ok(
        &["convert", "--from", "axis-angle", "--to", "matrix"],
        &input,
    );
    assert!(out.ends_with('\n'));
    let lines: Vec<&str> = out.split_terminator('\n').collect();
    assert_eq!(lines.len(), expect.len());
    for (i, (line, t)) in lines.iter().zip(&expect).enumerate() {
        match t {
            None => assert_eq!(*line, "", "line {}", i + 1),
            Some(t) => {
                let m = rep_mat("matrix", &parse_line(line), false).unwrap();
                assert!(
                    max_diff(&m, &axis_rot(2, *t)) < 1e-14,
                    "line {}: {line}",
                    i + 1
                );
            }
        }
    }
    // CRLF line ends and a last line without a newline.
    let out = ok(QQ, "0 0 0 2\r\n\r\n0 0 1 1");
    assert_eq!(
        out,
        "0.0 0.0 0.0 1.0\n\n0.0 0.0 0.7071067811865476 0.7071067811865476\n"
    );
    // Empty input: empty output, success.
    assert_eq!(ok(QQ, ""), "");
    // inverse streams too.
    let out = ok(&["inverse", "--from", "rotvec"], "0 0 1\n\n1 0 0\n");
    let lines: Vec<&str> = out.split_terminator('\n').collect();
    assert_eq!(lines.len(), 3);
    assert_close(&parse_line(lines[0]), &[0.0, 0.0, -1.0], 1e-15, "inverse 1");
    assert_eq!(lines[1], "");
    assert_close(&parse_line(lines[2]), &[-1.0, 0.0, 0.0], 1e-15, "inverse 3");
}

#[test]
fn streaming_a_large_input() {
    const N: usize = 200_000;
    let mut input = String::with_capacity(N * 24);
    for i in 0..N {
        input.push_str(&format!("0 0 1 {}\n", i as f64 * 1e-5));
    }
    let out = ok(&["convert", "--from", "axis-angle", "--to", "quat"], &input);
    let lines: Vec<&str> = out.split_terminator('\n').collect();
    assert_eq!(lines.len(), N);
    assert_eq!(lines[0], "0.0 0.0 0.0 1.0");
    for (i, line) in lines.iter().enumerate() {
        let q = parse_line(line);
        let h = i as f64 * 1e-5 / 2.0;
        assert!(
            close(&q, &[0.0, 0.0, h.sin(), h.cos()], 1e-15),
            "line {}: {line}",
            i + 1
        );
    }
}

// ---------------------------------------------------------------------------------------------
// show
// ---------------------------------------------------------------------------------------------

/// `show`'s table, parsed.
#[derive(Debug)]
struct Table {
    quat: Vec<f64>,
    matrix: Vec<f64>,
    rotvec: Vec<f64>,
    axis_angle: Vec<f64>,
    /// (sequence, frame, angles, gimbal lock marked)
    euler: Vec<(String, String, Vec<f64>, bool)>,
}

fn after<'a>(line: &'a str, labels: &[&str]) -> &'a str {
    let mut rest = line;
    for l in labels {
        rest = rest
            .trim_start()
            .strip_prefix(l)
            .unwrap_or_else(|| panic!("expected {l:?} in {line:?}"));
    }
    rest.trim_start()
}

fn parse_table(text: &str) -> Table {
    let lines: Vec<&str> = text.lines().collect();
    // input, quat, matrix (3), rotvec, axis-angle, the five rows of issue 16 (quat-wxyz, mrp,
    // gibbs, 6d, 6d-rows: checked in tests/representations_cli.rs), 24 Euler rows.
    assert_eq!(lines.len(), 1 + 1 + 3 + 1 + 1 + 5 + 24, "{text}");
    assert!(lines[0].starts_with("input"), "{text}");
    let quat = parse_line(after(lines[1], &["quat", "x y z w"]));
    let mut matrix = parse_line(after(lines[2], &["matrix", "row-major"]));
    matrix.extend(parse_line(lines[3].trim_start()));
    matrix.extend(parse_line(lines[4].trim_start()));
    let rotvec = parse_line(after(lines[5], &["rotvec", "x y z"]));
    let axis_angle = parse_line(after(lines[6], &["axis-angle", "x y z angle"]));
    let mut euler = Vec::new();
    for (i, line) in lines[12..].iter().enumerate() {
        let rest = if i == 0 {
            after(line, &["euler"])
        } else {
            line.trim_start()
        };
        let (seq, rest) = rest.split_once(' ').expect("sequence");
        let rest = rest.trim_start();
        let (frame, rest) = rest.split_once(' ').expect("frame");
        let rest = rest.trim_start();
        let (nums, lock) = match rest.find("gimbal lock") {
            Some(k) => (rest[..k].trim_end(), true),
            None => (rest, false),
        };
        euler.push((seq.to_string(), frame.to_string(), parse_line(nums), lock));
    }
    Table {
        quat,
        matrix,
        rotvec,
        axis_angle,
        euler,
    }
}

/// Checks a table against the rotation `want` (angles in degrees if `degrees`): every row
/// represents it, is canonical, and gimbal lock is marked exactly on the rows at lock.
fn check_table(t: &Table, want: &M3, degrees: bool) {
    let tol = 1e-12;
    for (rep, v) in [
        ("quat", &t.quat),
        ("matrix", &t.matrix),
        ("rotvec", &t.rotvec),
        ("axis-angle", &t.axis_angle),
    ] {
        let d = max_diff(&rep_mat(rep, v, degrees).unwrap(), want);
        assert!(d < tol, "{rep} row {v:?} off by {d:e}");
        check_canonical(rep, v, degrees).unwrap();
    }
    let names: Vec<&str> = t.euler.iter().map(|e| e.0.as_str()).collect();
    let mut sorted = names.clone();
    sorted.sort_unstable();
    let mut all = all_sequences();
    all.sort_unstable();
    assert_eq!(sorted, all, "all 24 sequences, once each");
    for (seq, frame, angles, lock) in &t.euler {
        let rep = format!("euler:{seq}");
        let s = Seq::parse(seq);
        assert_eq!(
            frame,
            if s.extrinsic {
                "extrinsic"
            } else {
                "intrinsic"
            },
            "{seq}"
        );
        let d = max_diff(&rep_mat(&rep, angles, degrees).unwrap(), want);
        assert!(d < tol, "{seq} row {angles:?} off by {d:e}");
        check_canonical(&rep, angles, degrees).unwrap();
        let at_lock = s.lock_measure(want) < 1e-12;
        assert_eq!(*lock, at_lock, "{seq} row {angles:?}: gimbal lock mark");
        if at_lock {
            assert_eq!(angles[2], 0.0, "{seq}: third angle at lock");
        }
    }
}

fn show_args<'a>(rep: &'a str, values: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec!["show", rep];
    a.extend(extra);
    a.extend(values.split(' '));
    a
}

#[test]
fn show_table_has_every_representation() {
    let d = |x: f64| x.to_radians();
    let want = mul(
        &mul(&axis_rot(2, d(30.0)), &axis_rot(1, d(20.0))),
        &axis_rot(0, d(10.0)),
    );
    let text = ok(&show_args("euler:ZYX", "30 20 10", &["--degrees"]), "");
    assert!(text.lines().next().unwrap().contains("euler:ZYX"), "{text}");
    assert!(text.contains("degrees"), "{text}");
    let t = parse_table(&text);
    check_table(&t, &want, true);
    let row = |s: &str| t.euler.iter().find(|e| e.0 == s).unwrap().2.clone();
    assert_close(&row("ZYX"), &[30.0, 20.0, 10.0], 1e-12, "ZYX row");
    assert_close(&row("xyz"), &[10.0, 20.0, 30.0], 1e-12, "xyz row");
    // No row at lock here.
    assert!(t.euler.iter().all(|e| !e.3), "{text}");
    // The table's numbers are exactly what convert prints.
    for (rep, v) in [
        ("quat", &t.quat),
        ("matrix", &t.matrix),
        ("rotvec", &t.rotvec),
        ("axis-angle", &t.axis_angle),
    ] {
        let c = ok_numbers(
            &[
                "convert",
                "--degrees",
                "--from",
                "euler:ZYX",
                "--to",
                rep,
                "30",
                "20",
                "10",
            ],
            "",
        );
        assert_eq!(&c, v, "{rep}");
    }
    for seq in ["ZXZ", "yxz", "XYZ"] {
        let c = ok_numbers(
            &[
                "convert",
                "--degrees",
                "--from",
                "euler:ZYX",
                "--to",
                &format!("euler:{seq}"),
                "30",
                "20",
                "10",
            ],
            "",
        );
        assert_eq!(c, row(seq), "{seq}");
    }
    // Radians.
    let t = parse_table(&ok(&show_args("quat", "0.2 -0.5 0.3 0.7", &[]), ""));
    check_table(&t, &quat_mat([0.2, -0.5, 0.3, 0.7]), false);
}

#[test]
fn show_marks_gimbal_lock_exactly_where_it_occurs() {
    // Pitch 90 deg for ZYX: only ZYX and xyz are at lock.
    let d = |x: f64| x.to_radians();
    let want = mul(
        &mul(&axis_rot(2, d(30.0)), &axis_rot(1, d(90.0))),
        &axis_rot(0, d(10.0)),
    );
    let t = parse_table(&ok(&show_args("euler:ZYX", "30 90 10", &["--degrees"]), ""));
    check_table(&t, &want, true);
    let locked: Vec<&str> = t
        .euler
        .iter()
        .filter(|e| e.3)
        .map(|e| e.0.as_str())
        .collect();
    assert_eq!(locked, ["ZYX", "xyz"]);
    let zyx = &t.euler.iter().find(|e| e.0 == "ZYX").unwrap().2;
    assert_close(zyx, &[20.0, 90.0, 0.0], 1e-12, "ZYX at lock");
    assert_eq!(zyx[1], 90.0);
    assert_eq!(zyx[2], 0.0);
    // R_y(90 deg) as an exact matrix: every sequence with y in the middle, or y outside for
    // proper angles, is at lock.
    let t = parse_table(&ok(&show_args("matrix", "0 0 1 0 1 0 -1 0 0", &[]), ""));
    check_table(&t, &axis_rot(1, FRAC_PI_2), false);
    let mut locked: Vec<&str> = t
        .euler
        .iter()
        .filter(|e| e.3)
        .map(|e| e.0.as_str())
        .collect();
    locked.sort_unstable();
    assert_eq!(
        locked,
        ["XYZ", "YXY", "YZY", "ZYX", "xyz", "yxy", "yzy", "zyx"]
    );
    // The identity: all 12 proper sequences are at lock, no Tait-Bryan one.
    let t = parse_table(&ok(&show_args("quat", "0 0 0 1", &[]), ""));
    check_table(&t, &I3, false);
    for (seq, _, _, lock) in &t.euler {
        assert_eq!(*lock, Seq::parse(seq).is_proper(), "{seq}");
    }
}

/// The number literals of a JSON text, in order, as written (outside strings).
fn json_number_literals(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_string = false;
    let mut escaped = false;
    let mut current = String::new();
    for c in text.chars() {
        if in_string {
            match (escaped, c) {
                (true, _) => escaped = false,
                (false, '\\') => escaped = true,
                (false, '"') => in_string = false,
                _ => {}
            }
            continue;
        }
        if c.is_ascii_digit() || (!current.is_empty() && "+-.eE".contains(c)) || c == '-' {
            current.push(c);
            continue;
        }
        if !current.is_empty() {
            out.push(std::mem::take(&mut current));
        }
        if c == '"' {
            in_string = true;
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

#[test]
fn show_json_has_the_table_numbers() {
    for (rep, values, extra) in [
        ("euler:ZYX", "30 90 10", &["--degrees"][..]),
        ("quat", "0.2 -0.5 0.3 0.7", &[]),
        ("matrix", "0 0 1 0 1 0 -1 0 0", &[]),
        ("axis-angle", "1 1 1 120", &["--degrees"]),
        ("quat", "0 0 0 1", &[]),
    ] {
        let table_text = ok(&show_args(rep, values, extra), "");
        let table = parse_table(&table_text);
        let mut args = show_args(rep, values, extra);
        args.push("--json");
        let text = ok(&args, "");
        let j: serde_json::Value = serde_json::from_str(&text).expect("show --json is JSON");
        // Structure, names and flags.
        let len = |v: &serde_json::Value| v.as_array().map(Vec::len);
        assert_eq!(j["input"]["rep"], rep);
        let degrees = !extra.is_empty();
        assert_eq!(j["angle_unit"], if degrees { "degrees" } else { "radians" });
        assert_eq!(len(&j["input"]["values"]), Some(values.split(' ').count()));
        assert_eq!(len(&j["quat"]), Some(4));
        assert_eq!(len(&j["matrix"]), Some(3));
        for row in j["matrix"].as_array().unwrap() {
            assert_eq!(len(row), Some(3));
        }
        assert_eq!(len(&j["rotvec"]), Some(3));
        assert_eq!(len(&j["axis_angle"]["axis"]), Some(3));
        assert!(j["axis_angle"]["angle"].is_number());
        let euler = j["euler"].as_array().expect("euler list");
        assert_eq!(euler.len(), 24);
        for (e, (seq, frame, _, lock)) in euler.iter().zip(&table.euler) {
            assert_eq!(e["sequence"], seq.as_str());
            assert_eq!(e["frame"], frame.as_str());
            assert_eq!(len(&e["angles"]), Some(3));
            assert_eq!(e["gimbal_lock"], *lock, "{rep} {seq}");
        }
        // The numbers, exactly as printed (serde_json's own float parsing may be one ulp off,
        // so compare the literals): input, quat, matrix, rotvec, axis-angle, the 24 Euler rows.
        let mut want: Vec<String> = values
            .split(' ')
            .map(|x| shortest(x.parse().unwrap()))
            .collect();
        for v in [&table.quat, &table.matrix, &table.rotvec, &table.axis_angle] {
            want.extend(v.iter().map(|x| shortest(*x)));
        }
        for (_, _, angles, _) in &table.euler {
            want.extend(angles.iter().map(|x| shortest(*x)));
        }
        // (-0.0 and 0.0 are the same number: see `show_json_writes_zero_as_the_table_does`.)
        let literals: Vec<String> = json_number_literals(&text)
            .into_iter()
            .map(|x| if x == "-0.0" { "0.0".into() } else { x })
            .collect();
        // The forms of issue 16 follow the Euler rows (tests/representations_cli.rs).
        assert_eq!(
            &literals[..want.len()],
            &want[..],
            "{rep} {values}: JSON vs table"
        );
        // And as numbers, within serde_json's parsing.
        for (x, w) in j["quat"].as_array().unwrap().iter().zip(&table.quat) {
            let x = x.as_f64().unwrap();
            assert!((x - w).abs() <= 2.0 * f64::EPSILON * w.abs(), "{x} vs {w}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// compose, inverse, apply, interpolate
// ---------------------------------------------------------------------------------------------

const RX90: &str = "0.7071067811865476 0 0 0.7071067811865476";
const RZ90: &str = "0 0 0.7071067811865476 0.7071067811865476";

fn qv(s: &str) -> [f64; 4] {
    let v: Vec<f64> = s.split([' ', ',']).map(|t| t.parse().unwrap()).collect();
    [v[0], v[1], v[2], v[3]]
}

#[test]
fn compose_is_the_product_in_the_stated_order() {
    // A B: B applied first. R_x(90) R_z(90) takes e_x to e_z; R_z(90) R_x(90) takes it to e_y.
    let ab = rep_mat(
        "matrix",
        &ok_numbers(
            &["compose", "--from", "quat", "--to", "matrix", RX90, RZ90],
            "",
        ),
        false,
    )
    .unwrap();
    let ba = rep_mat(
        "matrix",
        &ok_numbers(
            &["compose", "--from", "quat", "--to", "matrix", RZ90, RX90],
            "",
        ),
        false,
    )
    .unwrap();
    let ex = [1.0, 0.0, 0.0];
    assert_close(&apply(&ab, ex), &[0.0, 0.0, 1.0], 1e-15, "A B e_x");
    assert_close(&apply(&ba, ex), &[0.0, 1.0, 0.0], 1e-15, "B A e_x");
    assert!(max_diff(&ab, &ba) > 0.5, "A B != B A");
    let want = mul(&axis_rot(0, FRAC_PI_2), &axis_rot(2, FRAC_PI_2));
    assert!(max_diff(&ab, &want) < 1e-15);
    // As quaternions (default output = the input representation), canonical.
    let q = ok_numbers(&["compose", "--from", "quat", RX90, RZ90], "");
    let p = quat_mul(qv(RX90), qv(RZ90));
    assert_close(&q, &p, 1e-15, "quat product");
    check_canonical("quat", &q, false).unwrap();
    let q = ok_numbers(&["compose", "--from", "quat", RZ90, RX90], "");
    assert_close(&q, &quat_mul(qv(RZ90), qv(RX90)), 1e-15, "B A");
    // Three rotations, in axis-angle degrees with commas; one rotation composes to itself.
    let v = ok_numbers(
        &[
            "compose",
            "--degrees",
            "--from",
            "axis-angle",
            "--to",
            "matrix",
            "1,0,0,90",
            "0,0,1,90",
            "0 1 0 30",
        ],
        "",
    );
    let want = mul(&want, &axis_rot(1, 30f64.to_radians()));
    assert!(max_diff(&rep_mat("matrix", &v, false).unwrap(), &want) < 1e-15);
    let v = ok_numbers(&["compose", "--from", "euler:ZYX", "0.3 0.2 0.1"], "");
    assert_close(&v, &[0.3, 0.2, 0.1], 1e-15, "one rotation");
    // From standard input, in line order, blank lines ignored.
    let q = ok_numbers(
        &["compose", "--from", "quat"],
        &format!("{RX90}\n\n{RZ90}\n"),
    );
    assert_close(&q, &p, 1e-15, "stdin product");
    // A rotation times its inverse is the identity.
    let inv = ok(&words("inverse --from quat 0.2 -0.5 0.3 0.7"), "");
    // (The inverse starts with a negative number: given on standard input, see
    // `compose_accepts_a_rotation_argument_starting_with_a_negative_number`.)
    let q = ok_numbers(
        &["compose", "--from", "quat"],
        &format!("0.2 -0.5 0.3 0.7\n{inv}"),
    );
    assert_close(&q, &[0.0, 0.0, 0.0, 1.0], 1e-15, "q q^-1");
}

#[test]
fn inverse_undoes_the_rotation() {
    let q = ok_numbers(&words("inverse --from quat 0.2 -0.5 0.3 0.7"), "");
    let n = (0.04f64 + 0.25 + 0.09 + 0.49).sqrt();
    assert_close(
        &q,
        &[-0.2 / n, 0.5 / n, -0.3 / n, 0.7 / n],
        4e-16,
        "conjugate",
    );
    let prod = quat_mul(
        [0.2 / n, -0.5 / n, 0.3 / n, 0.7 / n],
        [q[0], q[1], q[2], q[3]],
    );
    assert_close(&prod, &[0.0, 0.0, 0.0, 1.0], 1e-15, "q * inverse");
    // Matrix in, matrix out: the transpose.
    let m = "0.36 0.48 -0.8 -0.8 0.6 0 0.48 0.64 0.6";
    let v = ok_numbers(
        &["inverse", "--from", "matrix"]
            .into_iter()
            .chain(m.split(' '))
            .collect::<Vec<_>>(),
        "",
    );
    let given = rep_mat(
        "matrix",
        &m.split(' ').map(|x| x.parse().unwrap()).collect::<Vec<_>>(),
        false,
    )
    .unwrap();
    assert!(max_diff(&rep_mat("matrix", &v, false).unwrap(), &transpose(&given)) < 1e-15);
    // Euler in, another representation out.
    let v = ok_numbers(
        &words("inverse --degrees --from euler:ZYX --to euler:xyz 30 20 10"),
        "",
    );
    // (R_z R_y R_x)^-1 = R_x(-10) R_y(-20) R_z(-30) = extrinsic zyx (-30, -20, -10).
    let want = rep_mat("euler:zyx", &[-30.0, -20.0, -10.0], true).unwrap();
    assert!(max_diff(&rep_mat("euler:xyz", &v, true).unwrap(), &want) < 1e-14);
    let given = rep_mat("euler:ZYX", &[30.0, 20.0, 10.0], true).unwrap();
    assert!(max_diff(&mul(&given, &rep_mat("euler:xyz", &v, true).unwrap()), &I3) < 1e-14);
}

#[test]
fn apply_rotates_and_transforms_points() {
    // 90 deg about z, degrees, axis-angle; blank lines stay blank.
    let out = ok(
        &words("apply --degrees --from axis-angle 0 0 1 90"),
        "1 0 0\n0 1 0\n\n1, 2, 3\n",
    );
    let lines: Vec<&str> = out.split_terminator('\n').collect();
    assert_eq!(lines.len(), 4);
    assert_close(&parse_line(lines[0]), &[0.0, 1.0, 0.0], 1e-15, "e_x");
    assert_close(&parse_line(lines[1]), &[-1.0, 0.0, 0.0], 1e-15, "e_y");
    assert_eq!(lines[2], "");
    assert_close(&parse_line(lines[3]), &[-2.0, 1.0, 3.0], 1e-15, "(1,2,3)");
    // Any rotation representation: compare with the reference matrix.
    let p = [0.3, -1.2, 2.5];
    for (rep, v) in [
        ("quat", "0.2 -0.5 0.3 0.7"),
        ("matrix", "0.36 0.48 -0.8 -0.8 0.6 0 0.48 0.64 0.6"),
        ("rotvec", "0.1 0.2 -2"),
        ("euler:zxz", "1 2 3"),
        ("euler:XYZ", "-1 0.5 3"),
    ] {
        let mut args = vec!["apply", "--from", rep];
        args.extend(v.split(' '));
        let got = ok_numbers(&args, "0.3 -1.2 2.5\n");
        let vals: Vec<f64> = v.split(' ').map(|x| x.parse().unwrap()).collect();
        let want = apply(&rep_mat(rep, &vals, false).unwrap(), p);
        assert_close(&got, &want, 1e-14, rep);
    }
    // affine: rows of [A | t], p' = A p + t.
    let out = ok(
        &words("apply --from affine 0 -1 0 1 1 0 0 2 0 0 1 3"),
        "1 2 3\n0 0 0\n",
    );
    assert_eq!(out, "-1.0 3.0 6.0\n1.0 2.0 3.0\n");
    // matrix4: homogeneous divide.
    let m4 = [
        "2", "0", "0", "0", "0", "2", "0", "0", "0", "0", "2", "0", "0", "0", "1", "1",
    ];
    let mut args = vec!["apply", "--from", "matrix4"];
    args.extend(m4);
    // (1,2,3) -> (2,4,6,4) -> (0.5,1,1.5); (2,2,2) -> (4,4,4,3).
    let out = ok(&args, "1 2 3\n2 2 2\n");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "0.5 1.0 1.5");
    assert_close(&parse_line(lines[1]), &[4.0 / 3.0; 3], 1e-15, "divide by 3");
    // w = 0: an error naming the line, earlier points written.
    check_bad(
        &args.clone(),
        "1 2 3\n\n0 0 -1\n1 2 3\n",
        "line 3",
        &["infinity", "w = 0"],
        "0.5 1.0 1.5\n\n",
    );
    // An affine matrix4 (last row 0 0 0 1) is a plain transform.
    let out = ok(
        &words("apply --from matrix4 1 0 0 5 0 1 0 6 0 0 1 7 0 0 0 1"),
        "1 1 1\n",
    );
    assert_eq!(out, "6.0 7.0 8.0\n");
    // Bad points.
    check_bad(
        &words("apply --from quat 0 0 0 1"),
        "1 2 3\n1 2\n",
        "line 2",
        &["expected 3 numbers", "got 2"],
        "1.0 2.0 3.0\n",
    );
    check_bad(
        &words("apply --from quat 0 0 0 1"),
        "1 2 nan\n",
        "line 1",
        &["NaN or infinity"],
        "",
    );
}

/// Reference slerp of unit quaternions (shortest way).
fn slerp(a: [f64; 4], b: [f64; 4], t: f64) -> [f64; 4] {
    let na = a.iter().map(|c| c * c).sum::<f64>().sqrt();
    let nb = b.iter().map(|c| c * c).sum::<f64>().sqrt();
    let a = a.map(|c| c / na);
    let mut b = b.map(|c| c / nb);
    let mut dot: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
    if dot < 0.0 {
        b = b.map(|c| -c);
        dot = -dot;
    }
    let th = dot.min(1.0).acos();
    let (sa, sb) = (((1.0 - t) * th).sin() / th.sin(), (t * th).sin() / th.sin());
    let q = [0, 1, 2, 3].map(|i| sa * a[i] + sb * b[i]);
    if q[3] < 0.0 {
        q.map(|c| -c)
    } else {
        q
    }
}

#[test]
fn interpolate_slerp() {
    let keys = "0 0 0 0 1\n1 0 0 0.7071067811865476 0.7071067811865476\n3 1 0 0 0\n";
    let out = ok(
        &["interpolate", "--method", "slerp", "--at", "0,0.5,1,2,3"],
        keys,
    );
    let lines: Vec<Vec<f64>> = out.lines().map(parse_line).collect();
    assert_eq!(lines.len(), 5);
    // Keyframes hit exactly.
    assert_eq!(out.lines().next().unwrap(), "0.0 0.0 0.0 0.0 1.0");
    assert_eq!(
        out.lines().nth(2).unwrap(),
        "1.0 0.0 0.0 0.7071067811865476 0.7071067811865476"
    );
    assert_eq!(out.lines().nth(4).unwrap(), "3.0 1.0 0.0 0.0 0.0");
    // Midpoint of identity and 90 deg about z: 45 deg about z.
    let h = FRAC_PI_4 / 2.0;
    assert_close(
        &lines[1],
        &[0.5, 0.0, 0.0, h.sin(), h.cos()],
        1e-15,
        "45 deg",
    );
    // Halfway through the second (longer) segment.
    let q = slerp(qv(RZ90), [1.0, 0.0, 0.0, 0.0], 0.5);
    assert_close(&lines[3][1..], &q, 1e-15, "t = 2");
    assert_eq!(lines[3][0], 2.0);
    // Default method, spaces in --at, non-unit and negated keyframes, blank lines skipped.
    let out = ok(
        &["interpolate", "--at", "0.25 0.75"],
        "0 0 0 0 -2\n\n1 0 0 -3 -3\n",
    );
    let lines: Vec<Vec<f64>> = out.lines().map(parse_line).collect();
    for (line, t) in lines.iter().zip([0.25, 0.75]) {
        let a = t * FRAC_PI_2 / 2.0;
        assert_close(
            line,
            &[t, 0.0, 0.0, a.sin(), a.cos()],
            1e-15,
            "canonical slerp",
        );
        check_canonical("quat", &line[1..], false).unwrap();
    }
    // Times outside the range: an error at --at.
    for at in ["3.5", "-0.5", "0,1,4"] {
        let (_, err) = fail(&["interpolate", "--method", "slerp", "--at", at], keys);
        assert!(err.starts_with("error: --at: "), "{at}: {err}");
        assert!(err.contains("outside"), "{at}: {err}");
    }
    let (_, err) = fail(&["interpolate", "--at", "0,x"], keys);
    assert!(
        err.starts_with("error: --at: ") && err.contains("not a number"),
        "{err}"
    );
    // Keyframe errors name the line.
    check_bad(
        &["interpolate", "--at", "0.5"],
        "0 0 0 0 1\n1 0 0 1 1\n0.5 1 0 0 0\n",
        "line 3",
        &["not after"],
        "",
    );
    check_bad(
        &["interpolate", "--at", "0.5"],
        "0 0 0 0 1\n\n0 0 0 1 1\n",
        "line 3",
        &["not after"],
        "",
    );
    check_bad(
        &["interpolate", "--at", "0.5"],
        "0 0 0 0 1\n1 0 0 1\n",
        "line 2",
        &["expected 5 numbers", "got 4"],
        "",
    );
    check_bad(
        &["interpolate", "--at", "0.5"],
        "0 0 0 0 1\n1 0 0 0 0\n",
        "line 2",
        &["zero quaternion"],
        "",
    );
    check_bad(
        &["interpolate", "--at", "0.5"],
        "0 0 0 0 1\n1 0 inf 0 1\n",
        "line 2",
        &["NaN or infinity"],
        "",
    );
    let (_, err) = fail(&["interpolate", "--at", "0"], "");
    assert!(err.contains("no keyframes"), "{err}");
}

// ---------------------------------------------------------------------------------------------
// --help, --version
// ---------------------------------------------------------------------------------------------

#[test]
fn help_and_version_exit_zero() {
    for args in [
        &["--help"][..],
        &["-h"],
        &["help"],
        &["convert", "--help"],
        &["show", "--help"],
        &["interpolate", "--help"],
    ] {
        let out = ok(args, "");
        assert!(out.contains("Usage"), "{args:?}: {out}");
    }
    let top = ok(&["--help"], "");
    for cmd in [
        "show",
        "convert",
        "compose",
        "inverse",
        "apply",
        "interpolate",
    ] {
        assert!(top.contains(cmd), "--help lists {cmd}");
    }
    for flag in ["--version", "-V"] {
        assert_eq!(
            ok(&[flag], ""),
            format!("versor {}\n", env!("CARGO_PKG_VERSION"))
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Regressions: bugs these tests found (all fixed)
// ---------------------------------------------------------------------------------------------

/// The binary prints negative numbers such as `-5e-8`, but refuses them back as arguments:
/// clap takes `-5e-8` for an option (its negative-number check has no exponent sign).
#[test]
fn negative_numbers_with_an_exponent_are_accepted_as_arguments() {
    let printed = ok(
        &words("convert --from axis-angle --to quat 0 0 -1 1e-7"),
        "",
    );
    assert_eq!(
        printed,
        "0.0 0.0 -4.999999999999998e-8 0.9999999999999988\n"
    );
    let mut args = vec!["convert", "--from", "quat", "--to", "quat"];
    args.extend(printed.split_whitespace());
    let r = run(&args, "");
    assert_eq!(r.code, Some(0), "versor {args:?}: {}", r.stderr);
    assert_close(
        &parse_line(r.stdout.trim_end()),
        &parse_line(printed.trim_end()),
        2e-16,
        "round trip of printed output through the arguments",
    );
    // The input is normalised: |(-1.5e-7, 0, 0, 1)| = sqrt(1 + 2.25e-14).
    let q = ok_numbers(&words("convert --from quat --to quat -1.5e-7 0 0 1"), "");
    let n = (1.0f64 + 2.25e-14).sqrt();
    assert_close(&q, &[-1.5e-7 / n, 0.0, 0.0, 1.0 / n], 1e-16, "-1.5e-7");
}

/// `compose`'s help says: "Each argument is one rotation (quote it or separate its numbers
/// with commas)"; a rotation whose first number is negative is refused (clap takes
/// `"-0.5 0 0 1"` or `-0.5,0,0,1` for an option).
#[test]
fn compose_accepts_a_rotation_argument_starting_with_a_negative_number() {
    let want = ok_numbers(
        &["compose", "--from", "quat"],
        "0.2 -0.5 0.3 0.7\n-0.2 0.5 -0.3 0.7\n",
    );
    assert_close(&want, &[0.0, 0.0, 0.0, 1.0], 1e-15, "q q^-1 from stdin");
    for second in ["-0.2 0.5 -0.3 0.7", "-0.2,0.5,-0.3,0.7"] {
        let r = run(
            &["compose", "--from", "quat", "0.2 -0.5 0.3 0.7", second],
            "",
        );
        assert_eq!(r.code, Some(0), "compose ... {second:?}: {}", r.stderr);
        assert_close(
            &parse_line(r.stdout.trim_end()),
            &[0.0, 0.0, 0.0, 1.0],
            1e-15,
            second,
        );
    }
}

/// The JSON writes the gimbal-lock third angle of ZYX as `-0.0`; the table and `convert` write
/// `0.0` (the CLI's rule: "-0 written as 0.0"). Minor, but scripts comparing text see it.
#[test]
fn show_json_writes_zero_as_the_table_does() {
    let text = ok(&words("show --json --degrees euler:ZYX 30 90 10"), "");
    let negative_zeros = json_number_literals(&text)
        .iter()
        .filter(|x| {
            x.parse::<f64>()
                .is_ok_and(|v| v == 0.0 && x.starts_with('-'))
        })
        .count();
    assert_eq!(negative_zeros, 0, "{text}");
}

/// `versor` with no arguments prints only the first line of the help (the description) on
/// standard error: neither an error naming the problem nor the usage.
#[test]
fn no_arguments_says_what_is_missing() {
    let r = run(&[], "");
    assert_ne!(r.code, Some(0));
    let all = format!("{}{}", r.stdout, r.stderr);
    assert!(
        r.stderr.starts_with("error:") || all.contains("Usage"),
        "stdout {:?}, stderr {:?}",
        r.stdout,
        r.stderr
    );
}

/// `-inf` on the command line should be reported as infinity at the arguments.
#[test]
fn negative_infinity_argument_is_reported_as_such() {
    let (_, err) = fail(&words("convert --from quat --to quat -inf 0 0 1"), "");
    assert!(
        err.starts_with("error: arguments: ") && err.contains("NaN or infinity"),
        "{err}"
    );
}

/// A quaternion with subnormal or huge components is finite and non-zero: it must be
/// normalized, not printed as `NaN NaN NaN NaN` with exit 0.
#[test]
fn extreme_magnitude_quaternions_are_normalized() {
    for (input, want) in [
        ("0 0 1e-320 0", "0.0 0.0 1.0 0.0\n"),
        ("1e308 1e308 1e308 1e308", "0.5 0.5 0.5 0.5\n"),
    ] {
        let mut args = vec!["convert", "--from", "quat", "--to", "quat"];
        args.extend(input.split(' '));
        let r = run(&args, "");
        assert_eq!(
            (r.code, r.stdout.as_str()),
            (Some(0), want),
            "versor {args:?} (stderr {:?})",
            r.stderr
        );
        let r = run(QQ, &format!("{input}\n"));
        assert_eq!(
            (r.code, r.stdout.as_str()),
            (Some(0), want),
            "stdin {input}"
        );
    }
}

/// `--nearest` of a (subnormally) scaled identity is the identity, not 180 deg about x.
#[test]
fn nearest_rotation_of_a_tiny_scaled_identity_is_the_identity() {
    let r = run(
        &words("convert --nearest --from matrix --to quat 1e-310 0 0 0 1e-310 0 0 0 1e-310"),
        "",
    );
    assert_eq!(r.stdout, "0.0 0.0 0.0 1.0\n", "stderr {:?}", r.stderr);
}
