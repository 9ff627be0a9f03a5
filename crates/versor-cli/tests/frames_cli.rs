//! `--from-frame` / `--to-frame` on convert, compose, inverse, apply and show, and
//! `versor frames`, end to end; expected values worked out by hand from the axis codes.

mod support;

use support::{assert_close, fail, ok, ok_numbers, parse_line};

const BODY_ALIASES: [&str; 10] = [
    "ros",
    "frd",
    "opencv",
    "ros-optical",
    "opengl",
    "threejs",
    "unity",
    "directx",
    "unreal",
    "gltf",
];

#[test]
fn the_issue_example_exactly() {
    let out = ok(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "--from-frame",
            "unity",
            "--to-frame",
            "ros",
            "0",
            "0.7071067811865476",
            "0",
            "0.7071067811865476",
        ],
        "",
    );
    assert_eq!(out, "0.0 0.0 -0.7071067811865476 0.7071067811865476\n");
}

#[test]
fn aliases_round_trip_bit_for_bit() {
    // Quaternions with one code for world and body convert by a signed permutation, so the
    // printed numbers come back exactly.
    let input = "0.1 -0.7 0.3 0.6\n-0.2 0.5 -0.3 0.7\n0.9 0.1 0.2 -0.3\n";
    let canonical = ok(&["convert", "--from", "quat", "--to", "quat"], input);
    for a in BODY_ALIASES {
        for b in BODY_ALIASES {
            let there = ok(
                &[
                    "convert",
                    "--from",
                    "quat",
                    "--to",
                    "quat",
                    "--from-frame",
                    a,
                    "--to-frame",
                    b,
                ],
                &canonical,
            );
            let back = ok(
                &[
                    "convert",
                    "--from",
                    "quat",
                    "--to",
                    "quat",
                    "--from-frame",
                    b,
                    "--to-frame",
                    a,
                ],
                &there,
            );
            assert_eq!(back, canonical, "{a} -> {b} -> {a}");
        }
    }
    for (a, b) in [("enu", "ned"), ("ned", "nwu"), ("ENU", "wsu")] {
        let there = ok(
            &[
                "convert",
                "--from",
                "quat",
                "--to",
                "quat",
                "--from-frame",
                a,
                "--to-frame",
                b,
            ],
            &canonical,
        );
        let back = ok(
            &[
                "convert",
                "--from",
                "quat",
                "--to",
                "quat",
                "--from-frame",
                b,
                "--to-frame",
                a,
            ],
            &there,
        );
        assert_eq!(back, canonical, "{a} -> {b} -> {a}");
    }
}

#[test]
fn enu_flu_to_ned_frd_does_what_mavros_does() {
    // yaw_ned = 90 - yaw_enu, pitch changes sign, roll is kept (intrinsic ZYX, degrees).
    let v = ok_numbers(
        &[
            "convert",
            "--from",
            "euler:ZYX",
            "--to",
            "euler:ZYX",
            "--degrees",
            "--from-frame",
            "enu/flu",
            "--to-frame",
            "ned/frd",
            "30",
            "10",
            "5",
        ],
        "",
    );
    assert_close(&v, &[60.0, -10.0, 5.0], 1e-12, "ENU/FLU -> NED/FRD");
    // Facing east, level: heading 90 degrees in NED.
    let q = ok_numbers(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "--from-frame",
            "enu/flu",
            "--to-frame",
            "ned/frd",
            "0",
            "0",
            "0",
            "1",
        ],
        "",
    );
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert_close(&q, &[0.0, 0.0, h, h], 2e-16, "east");
}

#[test]
fn inverse_compose_and_show_in_the_output_conventions() {
    let q = "0.1 -0.7 0.3 0.6";
    let frames = ["--from-frame", "unity", "--to-frame", "ros"];
    let conv = ok_numbers(
        &[
            &["convert", "--from", "quat", "--to", "quat"][..],
            &frames,
            &[q],
        ]
        .concat(),
        "",
    );
    let inv = ok_numbers(
        &[&["inverse", "--from", "quat"][..], &frames, &[q]].concat(),
        "",
    );
    // The inverse in ROS axes is the conjugate of the rotation in ROS axes (canonical).
    let mut conj = [-conv[0], -conv[1], -conv[2], conv[3]];
    if conj[3] < 0.0 {
        conj = conj.map(|x| -x);
    }
    assert_eq!(inv, conj);
    // A product in Unity axes, converted, is the product of the converted factors.
    let p = "0.5 0.5 -0.5 0.5";
    let composed = ok_numbers(
        &[&["compose", "--from", "quat"][..], &frames, &[q, p]].concat(),
        "",
    );
    let cp = ok_numbers(
        &[
            &["convert", "--from", "quat", "--to", "quat"][..],
            &frames,
            &[p],
        ]
        .concat(),
        "",
    );
    let product = support::quat_mul(
        [conv[0], conv[1], conv[2], conv[3]],
        [cp[0], cp[1], cp[2], cp[3]],
    );
    let product = if product[3] < 0.0 {
        product.map(|x| -x)
    } else {
        product
    };
    assert_close(&composed, &product, 1e-15, "compose");
    // show prints the converted rotation.
    let shown = ok(
        &[
            &["show", "quat"][..],
            &frames,
            &["0", "0.7071067811865476", "0", "0.7071067811865476"],
        ]
        .concat(),
        "",
    );
    assert!(
        shown.contains("0.0 0.0 -0.7071067811865476 0.7071067811865476"),
        "{shown}"
    );
}

#[test]
fn apply_reads_body_points_and_writes_world_points() {
    // No rotation: a Unity point (right 1, up 2, forward 3) is ROS (forward 3, left -1, up 2).
    let out = ok(
        &[
            "apply",
            "--from",
            "quat",
            "--from-frame",
            "unity",
            "--to-frame",
            "ros",
            "0",
            "0",
            "0",
            "1",
        ],
        "1 2 3\n",
    );
    assert_eq!(out, "3.0 -1.0 2.0\n");
    // A camera in an ENU world looking north (OpenCV body axes: optical z is north, x east,
    // y down), the world written as NED: a point 2 m ahead is 2 m north.
    let out = ok(
        &[
            "apply",
            "--from",
            "matrix",
            "--from-frame",
            "enu/opencv",
            "--to-frame",
            "ned/opencv",
            "1",
            "0",
            "0",
            "0",
            "0",
            "1",
            "0",
            "-1",
            "0",
        ],
        "0 0 2\n0 1 0\n",
    );
    let lines: Vec<Vec<f64>> = out.lines().map(parse_line).collect();
    assert_eq!(lines[0], [2.0, 0.0, 0.0]);
    assert_eq!(lines[1], [0.0, 0.0, 1.0]);
}

#[test]
fn frames_lists_and_draws() {
    let list = ok(&["frames"], "");
    for alias in BODY_ALIASES.iter().chain(&["enu", "ned"]) {
        assert!(list.contains(alias), "{alias}");
    }
    assert!(list.contains("unity        RUF  left-handed"), "{list}");
    assert!(list.contains("gltf         LUF  right-handed"), "{list}");
    for code in [
        "FLU", "FRD", "RDF", "RUB", "RUF", "FRU", "LUF", "ENU", "NED", "NWU",
    ] {
        assert!(list.contains(code), "{code}");
    }
    let picture = ok(&["frames", "OpenGL"], "");
    assert!(
        picture.starts_with("RUB: x right, y up, z back, right-handed (alias opengl, threejs)\n"),
        "{picture}"
    );
    for label in ["x (R)", "y (U)", "z (B)", "+"] {
        assert!(picture.contains(label), "{picture}");
    }
    let picture = ok(&["frames", "ned"], "");
    assert!(picture.contains("north goes into the page"), "{picture}");
}

#[test]
fn bad_frames_are_one_line_errors() {
    let (_, e) = fail(&["frames", "FFU"], "");
    assert!(
        e.starts_with("error: arguments: \"FFU\": invalid axis code"),
        "{e}"
    );
    let (_, e) = fail(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "--from-frame",
            "enu",
            "--to-frame",
            "flu",
            "0",
            "0",
            "0",
            "1",
        ],
        "",
    );
    assert!(e.contains("needs a heading"), "{e}");
    let (_, e) = fail(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "--from-frame",
            "enu/flu",
            "--to-frame",
            "enu/unity",
            "0",
            "0",
            "0",
            "1",
        ],
        "",
    );
    assert!(e.contains("reflection"), "{e}");
    let (_, e) = fail(
        &["show", "quat", "--to-frame", "nope", "0", "0", "0", "1"],
        "",
    );
    assert!(e.contains("--to-frame \"nope\""), "{e}");
}
