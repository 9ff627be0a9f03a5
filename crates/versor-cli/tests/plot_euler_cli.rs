//! `versor plot euler`: the step-by-step picture and the gimbal rings, its lock text, its
//! errors, and anti-aliased PNGs (for both plots).

mod support;

use std::path::PathBuf;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("versor-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// How many distinct colours a PNG has: a few for jagged lines, many once edges are smoothed.
fn colours(path: &std::path::Path) -> usize {
    let p = resvg::tiny_skia::Pixmap::load_png(path).expect("a PNG");
    let mut seen: Vec<u32> = p
        .pixels()
        .iter()
        .map(|c| u32::from_le_bytes([c.red(), c.green(), c.blue(), c.alpha()]))
        .collect();
    seen.sort_unstable();
    seen.dedup();
    seen.len()
}

#[test]
fn svg_says_how_far_lock_is() {
    let d = dir("plot-euler");
    let svg = d.join("e.svg");
    let r = support::run(
        &[
            "plot",
            "euler",
            "ZYX",
            "--degrees",
            "30",
            "80",
            "10",
            "-o",
            svg.to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("distance to lock 10.0°"), "lock text");
    assert!(!text.contains("NEAR LOCK"));
    for step in [
        "step 1: turn 30.0° about z",
        "step 2: turn 80.0° about the new y",
        "step 3: turn 10.0° about the new x",
    ] {
        assert!(text.contains(step), "{step}");
    }
    let r = support::run(
        &[
            "plot",
            "euler",
            "zxz",
            "0.1",
            "-0.05",
            "0.2",
            "-o",
            svg.to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("distance to lock 0.050 rad: NEAR LOCK"),
        "proper lock at 0"
    );
    assert!(text.contains("about the fixed world axis"));
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn png_plots_are_anti_aliased() {
    let d = dir("plot-png");
    let png = d.join("e.png");
    let r = support::run(
        &[
            "plot",
            "euler",
            "XYZ",
            "--degrees",
            "20",
            "89",
            "-40",
            "-o",
            png.to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(colours(&png) > 200, "{} colours", colours(&png));
    let keys = "0 0 0 0 1\n1 0 0 0.7071067811865476 0.7071067811865476\n2 0.5 0.5 0.5 0.5\n";
    let paths = d.join("p.png");
    let r = support::run(
        &["plot", "interpolate", "-o", paths.to_str().unwrap()],
        keys,
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(colours(&paths) > 200, "{} colours", colours(&paths));
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn bad_arguments_are_one_line() {
    for (args, want) in [
        (
            vec!["plot", "euler", "ZZX", "1", "2", "3", "-o", "x.svg"],
            "invalid Euler sequence \"ZZX\"",
        ),
        (
            vec!["plot", "euler", "ZYX", "1", "2", "-o", "x.svg"],
            "expected 3 numbers for euler:ZYX",
        ),
        (
            vec!["plot", "euler", "ZYX", "1", "2", "x", "-o", "x.svg"],
            "\"x\" is not a number",
        ),
        (
            vec!["plot", "euler", "ZYX", "1", "2", "3", "-o", "x.jpg"],
            "must end in .svg or .png",
        ),
    ] {
        let r = support::run(&args, "");
        assert_eq!(r.code, Some(1), "{args:?}");
        assert!(r.stderr.contains(want), "{args:?}: {}", r.stderr);
        assert_eq!(r.stderr.trim().lines().count(), 1);
    }
}
