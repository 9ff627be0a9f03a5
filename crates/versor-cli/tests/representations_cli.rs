//! End-to-end tests of the representations of issue 16 (`quat-wxyz`, `mrp`, `gibbs`, `6d`,
//! `6d-rows`, `davenport:FRAME:AX1:AX2:AX3`): every new REP to and from every REP over the
//! fixtures (identity, tiny angles, near and at a half turn, gimbal lock), the canonical forms,
//! `show` (table and JSON), `compose`, `inverse`, `apply`, and the one-line errors.
//!
//! The reference matrices are computed here from the printed numbers (`support` for the older
//! representations), not by the library.

mod support;

use support::*;

/// The fixtures as quaternions `x y z w` (the binary normalises them).
const FIXTURES: &[(&str, &str)] = &[
    ("identity", "0 0 0 1"),
    ("90 deg about z", "0 0 1 1"),
    ("random-looking", "0.2 -0.5 0.3 0.7"),
    ("random-looking, w < 0", "-0.1 0.2 -0.3 -0.9"),
    ("120 deg about (1, 1, 1)", "1 1 1 1"),
    ("near 180 deg (pi - 1.1e-7)", "1 2 3 1e-7"),
    ("ZYX gimbal lock (pitch 90 deg)", "-0.5 1 0.5 1"),
    ("ZXZ gimbal lock (middle 0)", "0 0 0.3 1"),
    ("tiny 1e-9 about x", "5e-10 0 0 1"),
    (
        "tiny 1e-9 about (2, -3, 6)/7",
        "1.4285714285714286e-10 -2.142857142857143e-10 4.285714285714286e-10 1",
    ),
];

/// Exact half turns: every REP but `gibbs` represents them.
const HALF_TURNS: &[(&str, &str)] = &[
    ("180 deg about x", "1 0 0 0"),
    ("180 deg about -y", "0 -1 0 0"),
    ("180 deg about (0, 0.6, -0.8)", "0 0.6 -0.8 0"),
];

/// The representations of issue 16.
fn new_reps() -> Vec<String> {
    [
        "quat-wxyz",
        "mrp",
        "gibbs",
        "6d",
        "6d-rows",
        // ZXZ intrinsic as Davenport axes, a tilted third axis, a skewed first axis.
        "davenport:intrinsic:0,0,1:1,0,0:0,0,1",
        "davenport:extrinsic:1,0,0:0,1,0:1,0,1",
        "davenport:intrinsic:0.6,0,-0.8:0,1,0:0,0,1",
        "davenport:extrinsic:0,-1,0:1,0,0:0,0.28,0.96",
    ]
    .map(String::from)
    .to_vec()
}

/// The frame (`true` extrinsic) and unit axes of `davenport:FRAME:AX1:AX2:AX3`.
fn davenport_axes(rep: &str) -> Option<(bool, [[f64; 3]; 3])> {
    let spec = rep.strip_prefix("davenport:")?;
    let parts: Vec<&str> = spec.split(':').collect();
    let mut axes = [[0.0; 3]; 3];
    for (a, text) in axes.iter_mut().zip(&parts[1..]) {
        let v: Vec<f64> = text.split(',').map(|t| t.parse().unwrap()).collect();
        let n = norm(&v);
        *a = [v[0] / n, v[1] / n, v[2] / n];
    }
    Some((parts[0] == "extrinsic", axes))
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|c| c * c).sum::<f64>().sqrt()
}

/// Gram-Schmidt of two 3-vectors: the columns `b1, b2, b3`.
fn gram_schmidt(a1: [f64; 3], a2: [f64; 3]) -> [[f64; 3]; 3] {
    let n1 = norm(&a1);
    let b1 = a1.map(|c| c / n1);
    let d = b1[0] * a2[0] + b1[1] * a2[1] + b1[2] * a2[2];
    let u = [a2[0] - d * b1[0], a2[1] - d * b1[1], a2[2] - d * b1[2]];
    let n2 = norm(&u);
    let b2 = u.map(|c| c / n2);
    let b3 = [
        b1[1] * b2[2] - b1[2] * b2[1],
        b1[2] * b2[0] - b1[0] * b2[2],
        b1[0] * b2[1] - b1[1] * b2[0],
    ];
    [b1, b2, b3]
}

/// The rotation matrix of `v` in any REP, old or new.
fn any_rep_mat(rep: &str, v: &[f64], degrees: bool) -> Result<M3, String> {
    if let Some((extrinsic, e)) = davenport_axes(rep) {
        if v.len() != 3 {
            return Err(format!("{rep}: expected 3 numbers, got {v:?}"));
        }
        let ang = |a: f64| if degrees { a.to_radians() } else { a };
        let r: Vec<M3> = (0..3).map(|i| axis_angle_mat(e[i], ang(v[i]))).collect();
        return Ok(if extrinsic {
            mul(&mul(&r[2], &r[1]), &r[0])
        } else {
            mul(&mul(&r[0], &r[1]), &r[2])
        });
    }
    let want = match rep {
        "quat-wxyz" => 4,
        "mrp" | "gibbs" => 3,
        "6d" | "6d-rows" => 6,
        _ => return rep_mat(rep, v, degrees),
    };
    if v.len() != want {
        return Err(format!("{rep}: expected {want} numbers, got {v:?}"));
    }
    Ok(match rep {
        "quat-wxyz" => quat_mat([v[1], v[2], v[3], v[0]]),
        // q = (2 p, 1 - |p|^2) / (1 + |p|^2), normalised by quat_mat.
        "mrp" => {
            let s = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            quat_mat([2.0 * v[0], 2.0 * v[1], 2.0 * v[2], 1.0 - s])
        }
        "gibbs" => quat_mat([v[0], v[1], v[2], 1.0]),
        "6d" => transpose(&gram_schmidt([v[0], v[1], v[2]], [v[3], v[4], v[5]])),
        _ => gram_schmidt([v[0], v[1], v[2]], [v[3], v[4], v[5]]),
    })
}

/// The canonical-form checks of the new REPs (the old ones: `support::check_canonical`).
fn any_check_canonical(rep: &str, v: &[f64], degrees: bool) -> Result<(), String> {
    let bad = |why: &str| Err(format!("{rep} {v:?} not canonical: {why}"));
    match rep {
        "quat-wxyz" => {
            if v[0] < 0.0 || (norm(v) - 1.0).abs() > 1e-15 {
                return bad("w < 0 or not unit");
            }
        }
        "mrp" => {
            if norm(v) > 1.0 + 4.0 * f64::EPSILON {
                return bad("|p| > 1");
            }
            if (norm(v) - 1.0).abs() <= f64::EPSILON {
                let lead = v.iter().find(|c| **c != 0.0).copied().unwrap_or(1.0);
                if lead < 0.0 {
                    return bad("half turn with the first non-zero component negative");
                }
            }
        }
        "gibbs" => {}
        _ if rep.starts_with("davenport:") => {
            if v.iter().any(|a| a.abs() > std::f64::consts::PI) {
                return bad("an angle outside [-pi, pi]");
            }
        }
        "6d" | "6d-rows" => {
            let (a, b) = (&v[..3], &v[3..]);
            let d: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
            if (norm(a) - 1.0).abs() > 1e-15 || (norm(b) - 1.0).abs() > 1e-15 || d.abs() > 1e-15 {
                return bad("the two vectors are not orthonormal");
            }
        }
        _ => return check_canonical(rep, v, degrees),
    }
    Ok(())
}

fn fixture_mats(fixtures: &[(&str, &str)]) -> Vec<M3> {
    fixtures
        .iter()
        .map(|(_, q)| {
            let v: Vec<f64> = q.split(' ').map(|t| t.parse().unwrap()).collect();
            quat_mat([v[0], v[1], v[2], v[3]])
        })
        .collect()
}

fn input_of(fixtures: &[(&str, &str)]) -> String {
    fixtures.iter().map(|(_, q)| format!("{q}\n")).collect()
}

/// Checks one streaming conversion's output (to `to`) against `fixtures`: success, one line
/// each, canonical, the same rotation within 1e-12.
fn check_stream(label: &str, to: &str, r: &Run, fixtures: &[(&str, &str)]) -> Vec<String> {
    if r.code != Some(0) || !r.stderr.is_empty() {
        return vec![format!("{label}: exit {:?}, stderr {:?}", r.code, r.stderr)];
    }
    let lines: Vec<&str> = r.stdout.lines().collect();
    if lines.len() != fixtures.len() {
        return vec![format!("{label}: {} lines: {:?}", lines.len(), r.stdout)];
    }
    let mut fails = Vec::new();
    for ((line, (name, _)), want) in lines.iter().zip(fixtures).zip(fixture_mats(fixtures)) {
        let v = parse_line(line);
        match any_rep_mat(to, &v, false) {
            Ok(m) => {
                let d = max_diff(&m, &want);
                if d > 1e-12 {
                    fails.push(format!("{label} [{name}]: {line} is off by {d:e}"));
                }
            }
            Err(e) => fails.push(format!("{label} [{name}]: {e}")),
        }
        if let Err(e) = any_check_canonical(to, &v, false) {
            fails.push(format!("{label} [{name}]: {e}"));
        }
    }
    fails
}

/// quat -> A -> B for every pair with A or B new, over the fixtures (and the exact half turns
/// when neither is `gibbs`).
#[test]
fn every_new_rep_to_and_from_every_rep() {
    let mut reps = all_reps();
    let new = new_reps();
    reps.extend(new.iter().cloned());
    let mut fails = Vec::new();
    for fixtures in [FIXTURES, HALF_TURNS] {
        let input = input_of(fixtures);
        let usable: Vec<&String> = reps
            .iter()
            .filter(|r| fixtures == FIXTURES || r.as_str() != "gibbs")
            .collect();
        let stage1 = parallel_map(&usable, |from| {
            run(&["convert", "--from", "quat", "--to", from], &input)
        });
        for (from, r) in usable.iter().zip(&stage1) {
            fails.extend(check_stream(&format!("quat -> {from}"), from, r, fixtures));
        }
        let pairs: Vec<(usize, usize)> = (0..usable.len())
            .flat_map(|f| (0..usable.len()).map(move |t| (f, t)))
            .filter(|&(f, t)| new.contains(usable[f]) || new.contains(usable[t]))
            .collect();
        let stage2 = parallel_map(&pairs, |&(f, t)| {
            run(
                &["convert", "--from", usable[f], "--to", usable[t]],
                &stage1[f].stdout,
            )
        });
        for (&(f, t), r) in pairs.iter().zip(&stage2) {
            let label = format!("quat -> {} -> {}", usable[f], usable[t]);
            fails.extend(check_stream(&label, usable[t], r, fixtures));
        }
    }
    assert!(
        fails.is_empty(),
        "{} failures:\n{}",
        fails.len(),
        fails
            .iter()
            .take(40)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn exact_outputs() {
    let one = |args: &[&str]| ok(args, "").trim_end().to_string();
    // 90 deg about z.
    let rz = "0 0 0.7071067811865476 0.7071067811865476";
    let c = |to: &str| {
        let mut a = vec!["convert", "--from", "quat", "--to", to];
        a.extend(rz.split(' '));
        one(&a)
    };
    assert_eq!(
        c("quat-wxyz"),
        "0.7071067811865476 0.0 0.0 0.7071067811865476"
    );
    assert_eq!(c("gibbs"), "0.0 0.0 1.0");
    // tan(pi/8) = 0.414213562373095048..., from the rounded quaternion.
    assert_eq!(c("mrp"), "0.0 0.0 0.4142135623730951");
    assert_eq!(c("6d"), "0.0 1.0 0.0 -1.0 0.0 0.0");
    assert_eq!(c("6d-rows"), "0.0 -1.0 0.0 1.0 0.0 0.0");
    // Scalar first in, normalised, w >= 0 out.
    assert_eq!(
        one(&[
            "convert",
            "--from",
            "quat-wxyz",
            "--to",
            "quat",
            "-2",
            "0",
            "0",
            "0"
        ]),
        "0.0 0.0 0.0 1.0"
    );
    assert_eq!(
        one(&[
            "convert",
            "--from",
            "quat-wxyz",
            "--to",
            "quat-wxyz",
            "-1",
            "0",
            "0",
            "-1"
        ]),
        "0.7071067811865476 0.0 0.0 0.7071067811865476"
    );
    // A shadow MRP in, the canonical one out; the half-turn tie rule.
    assert_eq!(
        one(&["convert", "--from", "mrp", "--to", "mrp", "0", "0", "2"]),
        "0.0 0.0 -0.5"
    );
    assert_eq!(
        one(&["convert", "--from", "quat", "--to", "mrp", "0", "-1", "0", "0"]),
        "0.0 1.0 0.0"
    );
    assert_eq!(
        one(&["convert", "--from", "mrp", "--to", "mrp", "0", "-1", "0"]),
        "0.0 1.0 0.0"
    );
    // Gibbs accepts any finite vector, and a long one is nearly a half turn.
    let q = parse_line(&one(&[
        "convert", "--from", "gibbs", "--to", "quat", "1e300", "0", "0",
    ]));
    assert_close(&q, &[1.0, 0.0, 0.0, 0.0], 1e-300, "gibbs 1e300");
    // 6D: lengths and the in-plane part of a2 do not matter.
    assert_eq!(
        one(&["convert", "--from", "6d", "--to", "quat", "2", "0", "0", "5", "3", "0"]),
        "0.0 0.0 0.0 1.0"
    );
    assert_eq!(
        one(&["convert", "--from", "6d-rows", "--to", "6d", "0", "-1", "0", "1", "0", "0"]),
        "0.0 1.0 0.0 -1.0 0.0 0.0"
    );
}

#[test]
fn one_line_errors() {
    let check = |args: &[&str], stdin: &str, prefix: &str, says: &str, stdout: &str| {
        let r = run(args, stdin);
        assert_eq!(r.code, Some(1), "{args:?}: {r:?}");
        assert_eq!(r.stderr.lines().count(), 1, "{args:?}: {r:?}");
        assert!(r.stderr.starts_with(prefix), "{args:?}: {:?}", r.stderr);
        assert!(r.stderr.contains(says), "{args:?}: {:?}", r.stderr);
        assert_eq!(r.stdout, stdout, "{args:?}");
    };
    // The Gibbs vector of a half turn: arguments, and a stream keeps the lines before.
    check(
        &[
            "convert", "--from", "quat", "--to", "gibbs", "1", "0", "0", "0",
        ],
        "",
        "error: arguments: ",
        "half turn",
        "",
    );
    check(
        &["convert", "--from", "quat", "--to", "gibbs"],
        "0 0 0 1\n\n0 1 0 0\n0 0 0 1\n",
        "error: line 3: ",
        "half turn",
        "0.0 0.0 0.0\n\n",
    );
    check(
        &[
            "inverse",
            "--from",
            "quat-wxyz",
            "--to",
            "gibbs",
            "0",
            "0",
            "0",
            "1",
        ],
        "",
        "error: arguments: ",
        "Gibbs vector is infinite",
        "",
    );
    // 180 degrees as an angle rounds pi to below the half turn: a long but finite vector.
    let g = ok(
        &[
            "convert",
            "--degrees",
            "--from",
            "axis-angle",
            "--to",
            "gibbs",
            "0",
            "0",
            "1",
            "180",
        ],
        "",
    );
    assert_eq!(g, "0.0 0.0 1.633123935319537e16\n");
    check(
        &[
            "compose", "--from", "quat", "--to", "gibbs", "1 0 0 0", "0 0 0 1",
        ],
        "",
        "error: arguments: ",
        "half turn",
        "",
    );
    // 6D: parallel, zero.
    for bad in [
        "1 0 0 2 0 0",
        "0 0 0 0 1 0",
        "1 2 3 0 0 0",
        "1 0 0 1 1e-9 0",
    ] {
        let mut a = vec!["convert", "--from", "6d", "--to", "quat"];
        a.extend(bad.split(' '));
        check(&a, "", "error: arguments: ", "parallel", "");
    }
    check(
        &["convert", "--from", "6d-rows", "--to", "quat"],
        "1 0 0 0 1 0\n1 0 0 -3 0 0\n",
        "error: line 2: ",
        "parallel",
        "0.0 0.0 0.0 1.0\n",
    );
    // Arity, with the layout.
    check(
        &[
            "convert", "--from", "6d", "--to", "quat", "1", "0", "0", "0", "1",
        ],
        "",
        "error: arguments: ",
        "expected 6 numbers for 6d (c0x c0y c0z c1x c1y c1z: two columns), got 5",
        "",
    );
    check(
        &[
            "convert",
            "--from",
            "quat-wxyz",
            "--to",
            "quat",
            "0",
            "0",
            "0",
            "0",
        ],
        "",
        "error: arguments: ",
        "zero quaternion",
        "",
    );
    check(
        &["convert", "--from", "mrp", "--to", "quat", "1", "0"],
        "",
        "error: arguments: ",
        "expected 3 numbers for mrp (x y z)",
        "",
    );
}

#[test]
fn show_table_and_json_have_the_new_forms() {
    for (values, half_turn) in [("0.2 -0.5 0.3 0.7", false), ("0 0.6 -0.8 0", true)] {
        let mut args = vec!["show", "quat"];
        args.extend(values.split(' '));
        let text = ok(&args, "");
        let row = |label: &str| -> String {
            let line = text
                .lines()
                .find(|l| l.starts_with(label))
                .unwrap_or_else(|| panic!("no {label} row: {text}"));
            line[29..].to_string()
        };
        let conv = |to: &str| {
            let mut a = vec!["convert", "--from", "quat", "--to", to];
            a.extend(values.split(' '));
            ok(&a, "").trim_end().to_string()
        };
        for (label, rep) in [
            ("quat-wxyz     w x y z", "quat-wxyz"),
            ("mrp           x y z", "mrp"),
            ("6d            columns 0, 1", "6d"),
            ("6d-rows       rows 0, 1", "6d-rows"),
        ] {
            assert_eq!(row(label), conv(rep), "{label}");
        }
        if half_turn {
            assert_eq!(row("gibbs         x y z"), "undefined (half turn)");
        } else {
            assert_eq!(row("gibbs         x y z"), conv("gibbs"));
        }
        args.push("--json");
        let j: serde_json::Value = serde_json::from_str(&ok(&args, "")).unwrap();
        let nums = |v: &serde_json::Value| -> Vec<f64> {
            let mut out = Vec::new();
            let mut stack = vec![v.clone()];
            while let Some(x) = stack.pop() {
                match x {
                    serde_json::Value::Array(a) => stack.extend(a.into_iter().rev()),
                    serde_json::Value::Number(n) => out.push(n.as_f64().unwrap()),
                    other => panic!("not a number: {other}"),
                }
            }
            out
        };
        for (key, rep) in [
            ("quat_wxyz", "quat-wxyz"),
            ("mrp", "mrp"),
            ("6d", "6d"),
            ("6d_rows", "6d-rows"),
        ] {
            assert_close(&nums(&j[key]), &parse_line(&conv(rep)), 1e-15, key);
        }
        if half_turn {
            assert!(j["gibbs"].is_null(), "{}", j["gibbs"]);
        } else {
            assert_close(
                &nums(&j["gibbs"]),
                &parse_line(&conv("gibbs")),
                1e-15,
                "gibbs",
            );
        }
    }
}

#[test]
fn compose_inverse_apply_with_the_new_reps() {
    // R_x(90) R_z(90) as MRPs, composed: the quaternion product.
    let rx = "0.41421356237309503 0 0";
    let rz = "0 0 0.41421356237309503";
    let p = parse_line(ok(&["compose", "--from", "mrp", "--to", "quat", rx, rz], "").trim_end());
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let want = quat_mul([h, 0.0, 0.0, h], [0.0, 0.0, h, h]);
    assert_close(&p, &want, 1e-15, "compose mrp");
    // The same with Gibbs vectors and 6D in, 6D out.
    let g = ok(
        &["compose", "--from", "gibbs", "--to", "6d", "1 0 0", "0 0 1"],
        "",
    );
    let m = any_rep_mat("6d", &parse_line(g.trim_end()), false).unwrap();
    assert!(max_diff(&m, &quat_mat(want)) < 1e-15, "{g}");
    // Inverse of a Gibbs vector is -g; of 6D the transpose's columns, i.e. the rows.
    assert_eq!(
        ok(&["inverse", "--from", "gibbs", "0.5", "-1", "2"], "").trim_end(),
        "-0.5 1.0 -2.0"
    );
    let six = "0 1 0 -1 0 0";
    let inv = ok(
        &["inverse", "--from", "6d", "0", "1", "0", "-1", "0", "0"],
        "",
    );
    let rows = ok(
        &[
            "convert", "--from", "6d", "--to", "6d-rows", "0", "1", "0", "-1", "0", "0",
        ],
        "",
    );
    assert_eq!(inv, rows, "{six}");
    // apply: rotate x by R_z(90) given as quat-wxyz and as 6d-rows.
    for (from, v) in [
        ("quat-wxyz", "0.7071067811865476 0 0 0.7071067811865476"),
        ("6d-rows", "0 -1 0 1 0 0"),
        ("mrp", "0 0 0.41421356237309503"),
    ] {
        let mut a = vec!["apply", "--from", from];
        a.extend(v.split(' '));
        let out = parse_line(ok(&a, "1 0 0\n").trim_end());
        assert_close(&out, &[0.0, 1.0, 0.0], 1e-15, from);
    }
}

#[test]
fn davenport_axes_in_show_and_errors() {
    // show --davenport: a first axis with a negative component is not a flag; the row
    // is the convert output, and gimbal lock is marked (ZXZ intrinsic, middle angle 0).
    let spec = "intrinsic:-0,0,1:1,0,0:0,0,1";
    let text = ok(
        &["show", "quat", "0", "0", "0.3", "1", "--davenport", spec],
        "",
    );
    let row = text.lines().last().unwrap();
    assert!(
        row.starts_with("davenport     intrinsic:0.0,0.0,1.0:1.0,0.0,0.0:0.0,0.0,1.0   "),
        "{row}"
    );
    assert!(row.ends_with("gimbal lock: third angle set to 0"), "{row}");
    let text = ok(
        &[
            "show",
            "quat",
            "0.2",
            "-0.5",
            "0.3",
            "0.7",
            "--davenport",
            "extrinsic:-1,0,0:0,1,0:0,0,1",
        ],
        "",
    );
    let row = text.lines().last().unwrap();
    let conv = ok(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "davenport:extrinsic:-1,0,0:0,1,0:0,0,1",
            "0.2",
            "-0.5",
            "0.3",
            "0.7",
        ],
        "",
    );
    assert!(row.ends_with(conv.trim_end()), "{row} vs {conv}");
    assert!(!row.contains("gimbal"), "{row}");
    // Without --davenport, no Davenport row; with --json, an object.
    assert!(!ok(&["show", "quat", "0", "0", "0", "1"], "").contains("davenport"));
    let j: serde_json::Value = serde_json::from_str(&ok(
        &[
            "show",
            "quat",
            "0",
            "0",
            "0.3",
            "1",
            "--json",
            "--davenport",
            spec,
        ],
        "",
    ))
    .unwrap();
    assert_eq!(j["davenport"]["frame"], "intrinsic");
    assert_eq!(j["davenport"]["gimbal_lock"], true);
    assert_eq!(j["davenport"]["angles"][2], 0.0);
    // Degrees.
    let d = parse_line(
        ok(
            &[
                "convert",
                "--degrees",
                "--from",
                "euler:ZXZ",
                "--to",
                "davenport:intrinsic:0,0,1:1,0,0:0,0,1",
                "10",
                "20",
                "30",
            ],
            "",
        )
        .trim_end(),
    );
    assert_close(&d, &[10.0, 20.0, 30.0], 1e-12, "degrees");
    // Errors: one line, at the REP (arguments) or at --davenport.
    for (args, prefix, says) in [
        (
            vec!["convert", "--from", "quat", "--to", "davenport:extrinsic:1,0,0:-0.6,0.8,0:0,0,1", "0", "0", "0", "1"],
            "error: arguments: ",
            "not perpendicular (|e_i . e_i+1| = 6.000e-1 > 1e-7)",
        ),
        (
            vec!["convert", "--from", "davenport:extrinsic:0,0,0:0,1,0:0,0,1", "--to", "quat", "1", "2", "3"],
            "error: arguments: ",
            "zero Davenport axis",
        ),
        (
            vec!["convert", "--from", "davenport:extrinsic:1,0:0,1,0:0,0,1", "--to", "quat", "1", "2", "3"],
            "error: arguments: ",
            "expected FRAME:AX1:AX2:AX3",
        ),
        (
            vec!["convert", "--from", "davenport:sideways:1,0,0:0,1,0:0,0,1", "--to", "quat", "1", "2", "3"],
            "error: arguments: ",
            "FRAME intrinsic or extrinsic",
        ),
        (
            vec!["convert", "--from", "davenport:extrinsic:1,0,0:0,1,0:0,0,1", "--to", "quat", "1", "2"],
            "error: arguments: ",
            "expected 3 numbers for davenport:extrinsic:1.0,0.0,0.0:0.0,1.0,0.0:0.0,0.0,1.0 (three angles), got 2",
        ),
        (
            vec!["show", "quat", "0", "0", "0", "1", "--davenport", "extrinsic:1,0,0:1,1,0:0,0,1"],
            "error: --davenport: ",
            "not perpendicular",
        ),
        (
            vec!["convert", "--from", "davenport:extrinsic:1,0,0:0,1,0:0,0,inf", "--to", "quat", "1", "2", "3"],
            "error: arguments: ",
            "NaN or infinity",
        ),
    ] {
        let r = run(&args, "");
        assert_eq!(r.code, Some(1), "{args:?}: {r:?}");
        assert_eq!(r.stderr.lines().count(), 1, "{args:?}: {r:?}");
        assert!(r.stderr.starts_with(prefix) && r.stderr.contains(says), "{args:?}: {:?}", r.stderr);
    }
}

#[test]
fn align_primary_end_to_end() {
    // Primary x -> y exactly; secondaries disagree slightly about the roll.
    let input = "0 1 0.1 1 0 0\n0.02 0 1 0 0 1\n-0.5 0 1 0 0 1 3\n";
    let v = parse_line(ok(&["align", "--primary"], input).trim_end());
    assert_eq!(v.len(), 5);
    let m = quat_mat([v[0], v[1], v[2], v[3]]);
    let n = 1.01f64.sqrt();
    assert_close(
        &[m[0][0], m[1][0], m[2][0]],
        &[0.0, 1.0 / n, 0.1 / n],
        1e-15,
        "x -> a1",
    );
    // Without --primary the first pair is only fitted.
    let w = parse_line(ok(&["align"], input).trim_end());
    assert!(!close(&v[..4], &w[..4], 1e-9), "{v:?} {w:?}");
    let r = run(&["align", "--primary"], "0 0 0 1 0 0\n");
    assert_eq!(r.code, Some(1));
    assert_eq!(
        r.stderr,
        "error: arguments: the primary pair (first line) has a zero vector\n"
    );
    // The parser refuses inf as a weight (use --primary instead).
    let r = run(&["align"], "1 0 0 1 0 0 inf\n");
    assert_eq!(r.code, Some(1));
    assert!(
        r.stderr.contains("NaN or infinity is not allowed"),
        "{}",
        r.stderr
    );
}
