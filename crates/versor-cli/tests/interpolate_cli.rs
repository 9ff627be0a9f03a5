//! `versor interpolate` against scipy's `RotationSpline` and `Slerp` (reference vectors in
//! `crates/versor/tests/data/`, made by `gen_interpolation.py`), every method's basic laws,
//! and `versor plot interpolate`.

mod support;

use std::f64::consts::FRAC_1_SQRT_2;

/// Runs `versor ARGS` (see `support::run`) as (exit code, stdout, stderr).
fn versor(args: &[&str], stdin: &str) -> (i32, String, String) {
    let r = support::run(args, stdin);
    (r.code.unwrap_or(-1), r.stdout, r.stderr)
}

/// (keyframe lines `t x y z w`, samples `t x y z w [wx wy wz ax ay az]`) per track.
fn tracks(file: &str) -> Vec<(String, Vec<Vec<f64>>)> {
    let path = format!("{}/../versor/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    let mut out: Vec<(String, Vec<Vec<f64>>)> = Vec::new();
    for line in text.lines() {
        if line.starts_with("# track") {
            out.push((String::new(), Vec::new()));
            continue;
        }
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect();
        let last = out.last_mut().unwrap();
        if v[0] == 0.0 {
            let fields: Vec<String> = v[1..].iter().map(|x| format!("{x:?}")).collect();
            last.0.push_str(&fields.join(" "));
            last.0.push('\n');
        } else {
            last.1.push(v[1..].to_vec());
        }
    }
    out
}

fn numbers(line: &str) -> Vec<f64> {
    line.split(' ').map(|x| x.parse().unwrap()).collect()
}

/// Rotates `v` by the unit quaternion `q = (x, y, z, w)`.
fn rotate(q: &[f64], v: [f64; 3]) -> [f64; 3] {
    let (u, w) = ([q[0], q[1], q[2]], q[3]);
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let t = cross(u, v).map(|x| 2.0 * x);
    let ut = cross(u, t);
    [0, 1, 2].map(|i| v[i] + w * t[i] + ut[i])
}

fn quat_diff(a: &[f64], b: &[f64]) -> f64 {
    let d = |s: f64| (0..4).map(|i| (a[i] - s * b[i]).abs()).fold(0.0, f64::max);
    d(1.0).min(d(-1.0))
}

#[test]
fn spline_matches_scipy_rotation_spline_with_world_velocity() {
    for (n, (keys, samples)) in tracks("interp_spline_converged.txt")
        .into_iter()
        .enumerate()
    {
        let at: Vec<String> = samples.iter().map(|s| format!("{:?}", s[0])).collect();
        let (code, out, err) = versor(
            &[
                "interpolate",
                "--method",
                "spline",
                "--velocity",
                "--at",
                &at.join(","),
            ],
            &keys,
        );
        assert_eq!(code, 0, "track {n}: {err}");
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines.len(), samples.len());
        for (line, s) in lines.iter().zip(&samples) {
            let v = numbers(line);
            assert_eq!(v.len(), 8, "{line}");
            assert_eq!(v[0], s[0]);
            assert!(v[4] >= 0.0, "canonical: {line}");
            assert!(
                quat_diff(&v[1..5], &s[1..5]) < 1e-12,
                "track {n} t {}: {line} vs {s:?}",
                s[0]
            );
            // scipy's rate is in the body frame; the command prints the world frame.
            let world = rotate(&s[1..5], [s[5], s[6], s[7]]);
            let scale = world.iter().map(|x| x.abs()).fold(1.0, f64::max);
            for i in 0..3 {
                assert!(
                    (v[5 + i] - world[i]).abs() < 1e-10 * scale,
                    "track {n}: {line} vs {world:?}"
                );
            }
        }
    }
}

#[test]
fn slerp_matches_scipy() {
    for (keys, samples) in tracks("interp_slerp.txt") {
        let at: Vec<String> = samples.iter().map(|s| format!("{:?}", s[0])).collect();
        let (code, out, err) = versor(
            &["interpolate", "--method", "slerp", "--at", &at.join(",")],
            &keys,
        );
        assert_eq!(code, 0, "{err}");
        for (line, s) in out.lines().zip(&samples) {
            let v = numbers(line);
            assert!(quat_diff(&v[1..5], &s[1..5]) < 1e-14, "{line} vs {s:?}");
        }
    }
}

const KEYS: &str =
    "0 0 0 0 1\n1 0 0 0.7071067811865476 0.7071067811865476\n2.5 0.5 0.5 0.5 0.5\n3 0 1 0 0\n";

#[test]
fn every_method_hits_its_keys_and_refuses_times_outside() {
    for method in ["slerp", "squad", "bezier", "catmull-rom", "spline"] {
        let (code, out, err) = versor(
            &["interpolate", "--method", method, "--at", "0,1,2.5,3"],
            KEYS,
        );
        assert_eq!(code, 0, "{method}: {err}");
        for (line, key) in out.lines().zip(KEYS.lines()) {
            let (v, k) = (numbers(line), numbers(key));
            assert!(
                quat_diff(&v[1..5], &k[1..5]) < 1e-14,
                "{method}: {line} vs {key}"
            );
        }
        let (code, _, err) = versor(&["interpolate", "--method", method, "--at", "3.5"], KEYS);
        assert_ne!(code, 0);
        assert!(
            err.contains("outside the keyframes' range"),
            "{method}: {err}"
        );
        assert_eq!(err.lines().count(), 1);
    }
    // The B-spline approximates: it ends on the end keys but not on the inner ones.
    let (_, out, _) = versor(
        &["interpolate", "--method", "bspline", "--at", "0,1,3"],
        KEYS,
    );
    let v: Vec<Vec<f64>> = out.lines().map(numbers).collect();
    assert!(quat_diff(&v[0][1..5], &[0.0, 0.0, 0.0, 1.0]) < 1e-15);
    assert!(quat_diff(&v[1][1..5], &[0.0, 0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2]) > 1e-3);
    assert!(quat_diff(&v[2][1..5], &[0.0, 1.0, 0.0, 0.0]) < 1e-15);
}

#[test]
fn velocity_of_slerp_is_the_segment_rate() {
    // First segment: a quarter turn about z in one unit of time.
    let (_, out, _) = versor(&["interpolate", "--at", "0.5", "--velocity"], KEYS);
    let v = numbers(out.trim_end());
    let want = [0.0, 0.0, std::f64::consts::FRAC_PI_2];
    for i in 0..3 {
        assert!((v[5 + i] - want[i]).abs() < 1e-15, "{out}");
    }
}

#[test]
fn plot_writes_svg_and_png() {
    let dir = std::env::temp_dir().join(format!("versor-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for ext in ["svg", "png"] {
        let path = dir.join(format!("paths.{ext}"));
        let (code, _, err) = versor(&["plot", "interpolate", "-o", path.to_str().unwrap()], KEYS);
        assert_eq!(code, 0, "{err}");
        let bytes = std::fs::read(&path).unwrap();
        assert!(bytes.len() > 10_000, "{ext}: {} bytes", bytes.len());
        if ext == "svg" {
            let text = String::from_utf8(bytes).unwrap();
            for label in [
                "slerp",
                "squad",
                "bezier",
                "catmull-rom",
                "bspline",
                "spline",
                "euler-lerp",
            ] {
                assert!(text.contains(label), "legend lacks {label}");
            }
            assert!(text.contains("angular speed"));
        } else {
            assert_eq!(&bytes[1..4], b"PNG");
        }
    }
    let (code, _, err) = versor(
        &[
            "plot",
            "interpolate",
            "-o",
            dir.join("x.jpg").to_str().unwrap(),
        ],
        KEYS,
    );
    assert_ne!(code, 0);
    assert!(err.contains(".svg or .png"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
