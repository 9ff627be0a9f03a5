//! The JSON API of `versor serve`: every rotation the page shows is computed here, by versor.
//!
//! Each function takes the request's raw query string or body and returns a status and a JSON
//! document, so the handlers are tested without a socket. Errors are `{"error": LINE}` with
//! status 400, `LINE` the command line's one-line message (`error: arguments: ...`,
//! `error: line 3: ...`) or, for a malformed request, `error: request: ...`.

use clap::ValueEnum;
use serde::Deserialize;
use serde_json::{json, Value};
use versor::{EulerConvention, KeyframeTrack, Quat, RotationVector, Vec3};

use crate::error::{CliError, Failure, Location};
use crate::frames::FrameFlags;
use crate::gimbal::Gimbal;
use crate::interpolate::{Curve, Method};
use crate::lines::{for_each_line, line_error};
use crate::numbers::parse_numbers;
use crate::rep::{Options, Rep};
use crate::show::{show_json, show_json_in};

/// The largest request body, bytes.
pub const MAX_BODY: usize = 64 * 1024;
/// The longest query string, bytes.
pub const MAX_QUERY: usize = 8 * 1024;
/// The most keyframes `/api/interpolate` accepts.
pub const MAX_KEYFRAMES: usize = 256;
/// The most samples per method `/api/interpolate` computes.
pub const MAX_SAMPLES: usize = 2000;

/// An API answer: HTTP status and JSON body.
pub type Answer = (u16, Value);

fn error(status: u16, line: impl std::fmt::Display) -> Answer {
    (status, json!({ "error": line.to_string() }))
}

fn request_error(message: impl std::fmt::Display) -> Answer {
    error(400, format!("error: request: {message}"))
}

fn cli_error(e: CliError) -> Answer {
    error(400, e)
}

fn failure(e: Failure) -> Answer {
    match e {
        Failure::Input(e) => cli_error(e),
        Failure::Io(e) => request_error(e),
    }
}

/// `"1"`, `"true"`, `"on"` or `"yes"` (and empty: a bare `degrees`) are true; `"0"`,
/// `"false"`, `"off"`, `"no"` false.
fn flag(name: &str, v: Option<&str>) -> Result<bool, Answer> {
    match v {
        None => Ok(false),
        Some("" | "1" | "true" | "on" | "yes") => Ok(true),
        Some("0" | "false" | "off" | "no") => Ok(false),
        Some(other) => Err(request_error(format!(
            "{name}={other:?}: expected 1 or 0 (true or false)"
        ))),
    }
}

/// Query parameters, every one a string so that a bad value is reported in our words.
fn query<T: for<'de> Deserialize<'de>>(q: Option<&str>) -> Result<T, Answer> {
    let q = q.unwrap_or("");
    if q.len() > MAX_QUERY {
        return Err(request_error(format!(
            "query string of {} bytes is longer than the limit of {MAX_QUERY}",
            q.len()
        )));
    }
    serde_urlencoded::from_str(q).map_err(request_error)
}

fn rep(s: &str) -> Result<Rep, Answer> {
    s.parse::<Rep>()
        .map_err(|e| cli_error(e.at(Location::Args)))
}

fn numbers(s: &str) -> Result<Vec<f64>, Answer> {
    let mut v = Vec::new();
    parse_numbers(s, &mut v).map_err(cli_error)?;
    Ok(v)
}

/// The representations `/api/show` reports, the rep names that read each one, and the
/// interpolation methods: found from the `show` document itself, so a representation added to
/// the command line appears on the page unchanged.
pub fn meta() -> Answer {
    let doc = match show_json(Rep::Quat, &[0.0, 0.0, 0.0, 1.0], Options::default()) {
        Ok(d) => d,
        Err(e) => return cli_error(e),
    };
    let mut reps = Vec::new();
    if let Value::Object(map) = &doc {
        for (key, value) in map {
            if key == "input" || key == "angle_unit" {
                continue;
            }
            match value {
                // A list of named forms, such as the 24 Euler conventions: `key:NAME`.
                Value::Array(items) if items.iter().all(Value::is_object) => {
                    for (index, item) in items.iter().enumerate() {
                        let name = item
                            .as_object()
                            .and_then(|o| o.values().find_map(Value::as_str))
                            .unwrap_or("");
                        let r = format!("{key}:{name}");
                        if let Ok(parsed) = r.parse::<Rep>() {
                            reps.push(json!({
                                "rep": r, "key": key, "index": index,
                                "arity": parsed.arity(), "layout": parsed.layout(),
                            }));
                        }
                    }
                }
                _ => {
                    let r = key.replace('_', "-");
                    if let Ok(parsed) = r.parse::<Rep>() {
                        reps.push(json!({
                            "rep": r, "key": key,
                            "arity": parsed.arity(), "layout": parsed.layout(),
                        }));
                    }
                }
            }
        }
    }
    let methods: Vec<String> = Method::value_variants()
        .iter()
        .filter_map(|m| m.to_possible_value().map(|p| p.get_name().to_string()))
        .collect();
    (200, json!({ "reps": reps, "methods": methods }))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ShowQuery {
    rep: Option<String>,
    values: Option<String>,
    degrees: Option<String>,
    nearest: Option<String>,
    from_frame: Option<String>,
    to_frame: Option<String>,
}

/// The output conventions' axes for the page's labels: each code, its handedness and the words
/// of its letters (`"F"`, `"L"`, `"U"` for `ros`).
fn frames_json(flags: &FrameFlags) -> Value {
    let axes = |c: versor::AxisConvention| {
        json!({
            "code": c.to_string(),
            "letters": (0..3).map(|i| c.letter(i).to_string()).collect::<Vec<_>>(),
            "handedness": c.handedness().name(),
        })
    };
    match flags.output() {
        Some(p) => json!({
            "from": flags.from_frame.as_deref().or(flags.to_frame.as_deref()),
            "to": flags.to_frame.as_deref().or(flags.from_frame.as_deref()),
            "world": axes(p.world),
            "body": axes(p.body),
        }),
        None => Value::Null,
    }
}

/// `GET /api/show?rep=REP&values=N,N,...&degrees=1&nearest=0&from_frame=A&to_frame=B`: the
/// document `versor show --json [--from-frame A] [--to-frame B] REP VALUES` prints. With a
/// frame given (an empty one is none), `frames` is added: the output conventions' codes and
/// axis letters (see [`FrameFlags::output`]).
pub fn show(q: Option<&str>) -> Answer {
    let run = || -> Result<Value, Answer> {
        let p: ShowQuery = query(q)?;
        let r = rep(p
            .rep
            .as_deref()
            .ok_or_else(|| request_error("missing rep"))?)?;
        let values = numbers(
            p.values
                .as_deref()
                .ok_or_else(|| request_error("missing values"))?,
        )?;
        let opts = Options {
            degrees: flag("degrees", p.degrees.as_deref())?,
            nearest: flag("nearest", p.nearest.as_deref())?,
        };
        let nonempty = |s: Option<String>| s.filter(|s| !s.trim().is_empty());
        let flags = FrameFlags {
            from_frame: nonempty(p.from_frame),
            to_frame: nonempty(p.to_frame),
        };
        let change = flags.change().map_err(cli_error)?;
        let mut doc = show_json_in(r, &values, opts, change).map_err(cli_error)?;
        if flags != FrameFlags::default() {
            doc["frames"] = frames_json(&flags);
        }
        Ok(doc)
    };
    match run() {
        Ok(v) => (200, v),
        Err(a) => a,
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EulerQuery {
    seq: Option<String>,
    angles: Option<String>,
    degrees: Option<String>,
}

/// `GET /api/euler?seq=SEQ&angles=A,B,C&degrees=1`: the elementary rotations, the gimbal rings
/// and the distance to lock ([`Gimbal::to_json`]), with `rotation`, the `show` document of the
/// same rotation.
pub fn euler(q: Option<&str>) -> Answer {
    let run = || -> Result<Value, Answer> {
        let p: EulerQuery = query(q)?;
        let seq = p
            .seq
            .as_deref()
            .ok_or_else(|| request_error("missing seq"))?;
        let r = rep(&format!("euler:{seq}"))?;
        let Rep::Euler(conv) = r else {
            return Err(request_error("not an Euler sequence"));
        };
        let angles = numbers(
            p.angles
                .as_deref()
                .ok_or_else(|| request_error("missing angles"))?,
        )?;
        let degrees = flag("degrees", p.degrees.as_deref())?;
        let opts = Options {
            degrees,
            nearest: false,
        };
        let shown = show_json(r, &angles, opts).map_err(cli_error)?;
        let rad = |a: f64| if degrees { a.to_radians() } else { a };
        let g = Gimbal::new(conv, [rad(angles[0]), rad(angles[1]), rad(angles[2])]);
        let mut doc = g.to_json(degrees);
        doc["rotation"] = shown;
        Ok(doc)
    };
    match run() {
        Ok(v) => (200, v),
        Err(a) => a,
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ExpmapQuery {
    rotvec: Option<String>,
    degrees: Option<String>,
}

fn rows(m: &versor::RotationMatrix<f64>) -> [[f64; 3]; 3] {
    m.as_mat3().to_rows_array().map(|r| r.map(|x| x + 0.0))
}

/// `GET /api/expmap?rotvec=X,Y,Z&degrees=1`: the lecture's five-step construction of the
/// matrix of `r` ([`RotationVector::to_rotation_matrix_by_axis_rotations`]) beside Rodrigues'
/// formula. `alpha`, `beta`, `theta` in the request's unit; `steps`, five of `axis`, `angle`,
/// `matrix` (the factor) and `frame` (the product of the factors so far: the frame after the
/// step); `product`, `rodrigues`, their largest difference `difference`, and `singular`:
/// `null`, `"along_x"` (any `alpha` would do; versor takes 0, and `beta = -180°` for `-x`) or
/// `"zero"` (no axis; every factor is the identity).
pub fn expmap(q: Option<&str>) -> Answer {
    let run = || -> Result<Value, Answer> {
        let p: ExpmapQuery = query(q)?;
        let v = numbers(
            p.rotvec
                .as_deref()
                .ok_or_else(|| request_error("missing rotvec"))?,
        )?;
        let degrees = flag("degrees", p.degrees.as_deref())?;
        // The command line's checks and messages for a rotation vector.
        Rep::Rotvec
            .read(
                &v,
                Options {
                    degrees,
                    nearest: false,
                },
            )
            .map_err(cli_error)?;
        let rad = |a: f64| if degrees { a.to_radians() } else { a };
        let out = |a: f64| (if degrees { a.to_degrees() } else { a }) + 0.0;
        let r = RotationVector::new(Vec3::new(rad(v[0]), rad(v[1]), rad(v[2])));
        let s = r.to_rotation_matrix_by_axis_rotations();
        let angles = [s.alpha, s.beta, s.theta, -s.beta, -s.alpha];
        let mut frame = versor::RotationMatrix::<f64>::IDENTITY;
        let steps: Vec<Value> = s
            .factors
            .iter()
            .enumerate()
            .map(|(k, f)| {
                frame = *f * frame;
                json!({
                    "axis": if k % 2 == 0 { "x" } else { "z" },
                    "angle": out(angles[k]),
                    "matrix": rows(f),
                    "frame": rows(&frame),
                })
            })
            .collect();
        let rodrigues = r.to_matrix_rodrigues();
        let difference = s.product.as_mat3().max_abs_diff(&rodrigues);
        let singular = if r.r == Vec3::new(0.0, 0.0, 0.0) {
            json!("zero")
        } else if r.r.y == 0.0 && r.r.z == 0.0 {
            json!("along_x")
        } else {
            Value::Null
        };
        Ok(json!({
            "rotvec": r.r.to_array().map(out),
            "angle_unit": if degrees { "degrees" } else { "radians" },
            "alpha": out(s.alpha),
            "beta": out(s.beta),
            "theta": out(s.theta),
            "steps": steps,
            "product": rows(&s.product),
            "rodrigues": rodrigues.to_rows_array().map(|r| r.map(|x| x + 0.0)),
            "difference": difference,
            "singular": singular,
        }))
    };
    match run() {
        Ok(v) => (200, v),
        Err(a) => a,
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InterpolateRequest {
    /// One keyframe per line: `time` then the rotation's numbers in `rep`.
    keyframes: String,
    /// The keyframes' representation (default `quat`).
    #[serde(default)]
    rep: Option<String>,
    #[serde(default)]
    degrees: bool,
    /// Method names as `versor interpolate --method` takes them (default: all).
    #[serde(default)]
    methods: Vec<String>,
    /// `x`, `y` or `z` (default `x`).
    #[serde(default)]
    axis: Option<String>,
    /// Samples per method (default 200).
    #[serde(default)]
    samples: Option<usize>,
}

/// Reads keyframes `time V...` in `rep`, as `versor interpolate` reads `time x y z w`.
fn read_keyframes(text: &str, r: Rep, opts: Options) -> Result<KeyframeTrack<f64>, Failure> {
    let mut times: Vec<f64> = Vec::new();
    let mut quats = Vec::new();
    for_each_line(text.as_bytes(), |n, v| {
        if v.is_empty() {
            return Ok(());
        }
        if times.len() >= MAX_KEYFRAMES {
            return Err(line_error(
                n,
                format!("more than {MAX_KEYFRAMES} keyframes"),
            ));
        }
        if v.len() != r.arity() + 1 {
            return Err(line_error(
                n,
                match r {
                    // Word for word `versor interpolate`'s message.
                    Rep::Quat => format!("expected 5 numbers (time x y z w), got {}", v.len()),
                    _ => format!(
                        "expected {} numbers (time, then {r}: {}), got {}",
                        r.arity() + 1,
                        r.layout(),
                        v.len()
                    ),
                },
            ));
        }
        let q = r.read(&v[1..], opts).map_err(|e| e.at(Location::Line(n)))?;
        crate::interpolate::push_keyframe(&mut times, &mut quats, n, v[0], q)
    })?;
    if times.is_empty() {
        return Err(CliError::args("no keyframes").into());
    }
    KeyframeTrack::new(times, quats).map_err(|e| CliError::args(e.to_string()).into())
}

fn arr(v: Vec3<f64>) -> [f64; 3] {
    v.to_array().map(|x| x + 0.0)
}

fn sample_json(q: Quat<f64>, axis: Vec3<f64>) -> (Value, Value, Value, Value) {
    let m = q
        .to_rotation_matrix()
        .as_mat3()
        .to_rows_array()
        .map(|r| r.map(|x| x + 0.0));
    (
        json!(q.to_array().map(|x| x + 0.0)),
        json!(arr(q.rotate(axis))),
        json!(arr(RotationVector::from_quat(q).r)),
        json!(m),
    )
}

/// `POST /api/interpolate` with `{"keyframes": "t v v v ...\n...", "rep": "quat", "degrees":
/// false, "methods": [...], "axis": "x", "samples": 200}`: for each method, `t`, `quat` (as
/// the curve gives it, not made canonical, so the path on the 3-sphere is continuous), `axis`
/// (the body axis in world coordinates), `rotvec` (radians, |r| <= pi), `matrix` and `speed`
/// (|angular velocity|, radians per unit time); and the keyframes' own `keys`.
pub fn interpolate(body: &[u8]) -> Answer {
    let run = || -> Result<Value, Answer> {
        if body.len() > MAX_BODY {
            return Err(error(
                413,
                format!(
                    "error: request: body of {} bytes is larger than the limit of {MAX_BODY}",
                    body.len()
                ),
            ));
        }
        let req: InterpolateRequest = serde_json::from_slice(body).map_err(request_error)?;
        let r = rep(req.rep.as_deref().unwrap_or("quat"))?;
        let opts = Options {
            degrees: req.degrees,
            nearest: false,
        };
        let axis = match req.axis.as_deref().unwrap_or("x") {
            "x" => Vec3::unit(0),
            "y" => Vec3::unit(1),
            "z" => Vec3::unit(2),
            other => return Err(request_error(format!("axis {other:?}: expected x, y or z"))),
        };
        let n = req.samples.unwrap_or(200);
        if !(2..=MAX_SAMPLES).contains(&n) {
            return Err(request_error(format!(
                "samples = {n}: expected 2 to {MAX_SAMPLES}"
            )));
        }
        let methods: Vec<Method> = if req.methods.is_empty() {
            Method::value_variants().to_vec()
        } else {
            req.methods
                .iter()
                .map(|m| {
                    <Method as ValueEnum>::from_str(m, false).map_err(|_| {
                        let names: Vec<String> = Method::value_variants()
                            .iter()
                            .filter_map(|v| v.to_possible_value())
                            .map(|p| p.get_name().to_string())
                            .collect();
                        request_error(format!(
                            "unknown method {m:?} (expected one of {})",
                            names.join(", ")
                        ))
                    })
                })
                .collect::<Result<_, _>>()?
        };
        let track = read_keyframes(&req.keyframes, r, opts).map_err(failure)?;
        let (t0, t1) = (track.start(), track.end());
        let mut keys = (vec![], vec![], vec![], vec![]);
        for q in track.rotations() {
            let (a, b, c, d) = sample_json(*q, axis);
            keys.0.push(a);
            keys.1.push(b);
            keys.2.push(c);
            keys.3.push(d);
        }
        let mut out = Vec::new();
        for m in methods {
            let name = m.to_possible_value().map(|p| p.get_name().to_string());
            let curve = Curve::fit(m, track.clone())
                .map_err(|e| cli_error(CliError::args(e.to_string())))?;
            let (mut ts, mut qs, mut ax, mut rv, mut ms, mut sp) =
                (vec![], vec![], vec![], vec![], vec![], vec![]);
            for k in 0..n {
                let t = if k + 1 == n {
                    t1
                } else {
                    t0 + (t1 - t0) * k as f64 / (n - 1) as f64
                };
                let motion = curve
                    .motion(t)
                    .map_err(|e| cli_error(CliError::args(e.to_string())))?;
                let (a, b, c, d) = sample_json(motion.rotation, axis);
                ts.push(t);
                qs.push(a);
                ax.push(b);
                rv.push(c);
                ms.push(d);
                sp.push(motion.angular_velocity.length());
            }
            out.push(json!({
                "method": name, "t": ts, "quat": qs, "axis": ax, "rotvec": rv, "matrix": ms,
                "speed": sp,
            }));
        }
        Ok(json!({
            "keys": {
                "t": track.times(), "quat": keys.0, "axis": keys.1, "rotvec": keys.2,
                "matrix": keys.3,
            },
            "methods": out,
        }))
    };
    match run() {
        Ok(v) => (200, v),
        Err(a) => a,
    }
}

/// The conventions, for the Euler lab's picker: `ALL` in the library's order.
pub fn conventions() -> Vec<&'static str> {
    EulerConvention::ALL.iter().map(|c| c.name()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(a: &Answer) -> &str {
        a.1["error"].as_str().unwrap_or("")
    }

    #[test]
    fn show_matches_the_cli_schema() {
        let a = show(Some("rep=euler:ZYX&values=30,20,10&degrees=1"));
        assert_eq!(a.0, 200);
        let mut cli = Vec::new();
        crate::show::show(
            Rep::Euler(EulerConvention::INTRINSIC_ZYX),
            &["30".into(), "20".into(), "10".into()],
            Options {
                degrees: true,
                nearest: false,
            },
            true,
            None,
            crate::frames::FrameChange::NONE,
            &mut cli,
        )
        .unwrap();
        // The same text (parsing the CLI's output back could round differently).
        let api = serde_json::to_string_pretty(&a.1).unwrap() + "\n";
        assert_eq!(api, String::from_utf8(cli).unwrap());
    }

    #[test]
    fn show_errors_are_the_cli_lines() {
        let a = show(Some("rep=quat&values=1,2,3"));
        assert_eq!(a.0, 400);
        assert_eq!(
            err(&a),
            "error: arguments: expected 4 numbers for quat (x y z w), got 3"
        );
        let a = show(Some("rep=quat&values=0,0,0,0"));
        assert!(err(&a).contains("zero quaternion"), "{}", err(&a));
        let a = show(Some("rep=nope&values=1"));
        assert!(err(&a).contains("unknown representation \"nope\""));
        let a = show(Some("rep=rotvec&values=1,x,2"));
        assert_eq!(err(&a), "error: arguments: \"x\" is not a number");
        let a = show(Some("rep=rotvec&values=1,nan,2"));
        assert!(err(&a).contains("NaN or infinity"));
        let a = show(Some("rep=matrix&values=1,0,0,0,1,0,0,0,2"));
        assert!(err(&a).contains("not orthonormal"), "{}", err(&a));
        assert_eq!(
            show(Some("rep=matrix&values=1,0,0,0,1,0,0,0,2&nearest=1")).0,
            200
        );
        for q in [
            None,
            Some("values=1,2,3"),
            Some("rep=quat"),
            Some("rep=quat&values=0,0,0,1&degrees=maybe"),
            Some("rep=quat&values=0,0,0,1&bogus=1"),
            Some("rep=quat&rep=matrix&values=0,0,0,1"),
        ] {
            let a = show(q);
            assert_eq!(a.0, 400, "{q:?}");
            assert!(
                err(&a).starts_with("error: request: "),
                "{q:?}: {}",
                err(&a)
            );
        }
        let long = format!("rep=quat&values={}", "1,".repeat(MAX_QUERY));
        let a = show(Some(&long));
        assert_eq!(a.0, 400);
        assert!(err(&a).contains("longer than the limit"));
    }

    #[test]
    fn meta_lists_every_form_of_show() {
        let (status, m) = meta();
        assert_eq!(status, 200);
        let reps: Vec<&str> = m["reps"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["rep"].as_str().unwrap())
            .collect();
        for r in [
            "quat",
            "matrix",
            "rotvec",
            "axis-angle",
            "quat-wxyz",
            "mrp",
            "gibbs",
            "6d",
            "6d-rows",
            "euler:ZYX",
            "euler:xyz",
        ] {
            assert!(reps.contains(&r), "{r}");
        }
        assert_eq!(reps.len(), 9 + 24);
        assert_eq!(m["methods"].as_array().unwrap().len(), 6);
        assert_eq!(conventions().len(), 24);
    }

    #[test]
    fn euler_reports_lock() {
        let a = euler(Some("seq=ZYX&angles=30,89,10&degrees=1"));
        assert_eq!(a.0, 200);
        assert!(a.1["lock"]["near"].as_bool().unwrap());
        assert!((a.1["lock"]["distance"].as_f64().unwrap() - 1.0).abs() < 1e-9);
        assert_eq!(a.1["steps"].as_array().unwrap().len(), 3);
        assert_eq!(a.1["rotation"]["input"]["rep"], "euler:ZYX");
        let a = euler(Some("seq=ZYX&angles=30,40,10&degrees=1"));
        assert!(!a.1["lock"]["near"].as_bool().unwrap());
        let a = euler(Some("seq=ZZX&angles=1,2,3"));
        assert_eq!(a.0, 400);
        assert!(err(&a).contains("invalid Euler sequence"));
        let a = euler(Some("seq=ZYX&angles=1,2"));
        assert!(err(&a).contains("expected 3 numbers"));
    }

    fn cli_show_text(args: &[&str], from: Option<&str>, to: Option<&str>) -> String {
        let flags = FrameFlags {
            from_frame: from.map(str::to_string),
            to_frame: to.map(str::to_string),
        };
        let mut cli = Vec::new();
        crate::show::show(
            args[0].parse().unwrap(),
            &args[1..].iter().map(|s| s.to_string()).collect::<Vec<_>>(),
            Options::default(),
            true,
            None,
            flags.change().unwrap(),
            &mut cli,
        )
        .unwrap();
        String::from_utf8(cli).unwrap()
    }

    #[test]
    fn show_changes_axis_conventions_as_the_cli_does() {
        for (from, to) in [
            ("unity", "ros"),
            ("opencv", "opengl"),
            ("enu/flu", "ned/frd"),
        ] {
            let a = show(Some(&format!(
                "rep=rotvec&values=0.1,-0.2,0.3&from_frame={from}&to_frame={to}"
            )));
            assert_eq!(a.0, 200, "{}", a.1);
            let mut doc = a.1.clone();
            let frames = doc.as_object_mut().unwrap().remove("frames").unwrap();
            let api = serde_json::to_string_pretty(&doc).unwrap() + "\n";
            let cli = cli_show_text(&["rotvec", "0.1", "-0.2", "0.3"], Some(from), Some(to));
            assert_eq!(api, cli, "{from} to {to}");
            assert_ne!(
                cli,
                cli_show_text(&["rotvec", "0.1", "-0.2", "0.3"], None, None),
                "{from} to {to} changes the rotation"
            );
            assert_eq!(frames["from"], from);
            assert_eq!(frames["to"], to);
        }
        let a = show(Some(
            "rep=quat&values=0,0,0,1&from_frame=unity&to_frame=ros",
        ));
        assert_eq!(a.1["frames"]["body"]["letters"], json!(["F", "L", "U"]));
        assert_eq!(a.1["frames"]["world"]["code"], "FLU");
        assert_eq!(a.1["frames"]["world"]["handedness"], "right-handed");
        // Only one given: the same for both, so no change.
        let a = show(Some("rep=rotvec&values=0.1,-0.2,0.3&from_frame=ros"));
        assert_eq!(
            a.1["rotvec"],
            show(Some("rep=rotvec&values=0.1,-0.2,0.3")).1["rotvec"]
        );
        assert_eq!(a.1["frames"]["to"], "ros");
        // Empty fields are no frames at all: the plain document.
        let a = show(Some("rep=quat&values=0,0,0,1&from_frame=&to_frame=%20"));
        assert!(a.1.get("frames").is_none());
    }

    #[test]
    fn bad_axis_conventions_are_the_cli_lines() {
        for (q, from, to, want) in [
            ("from_frame=xyz", Some("xyz"), None, "--from-frame \"xyz\""),
            (
                "from_frame=ros&to_frame=FFU",
                Some("ros"),
                Some("FFU"),
                "--to-frame \"FFU\"",
            ),
            (
                "from_frame=enu&to_frame=flu",
                Some("enu"),
                Some("flu"),
                "needs a heading",
            ),
            (
                "from_frame=enu/flu&to_frame=enu/ruf",
                Some("enu/flu"),
                Some("enu/ruf"),
                "reflection",
            ),
        ] {
            let a = show(Some(&format!("rep=quat&values=0,0,0,1&{q}")));
            assert_eq!(a.0, 400, "{q}");
            let cli = FrameFlags {
                from_frame: from.map(str::to_string),
                to_frame: to.map(str::to_string),
            }
            .change()
            .unwrap_err();
            assert_eq!(err(&a), cli.to_string(), "{q}");
            assert!(
                err(&a).starts_with("error: arguments: "),
                "{q}: {}",
                err(&a)
            );
            assert!(err(&a).contains(want), "{q}: {}", err(&a));
        }
    }

    fn matrix_of(v: &Value) -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()))
            .collect()
    }

    #[test]
    fn expmap_steps_multiply_to_the_rotation() {
        let a = expmap(Some("rotvec=0.3,-0.4,1.2"));
        assert_eq!(a.0, 200, "{}", a.1);
        let d = &a.1;
        let steps = d["steps"].as_array().unwrap();
        assert_eq!(steps.len(), 5);
        let axes: Vec<&str> = steps.iter().map(|s| s["axis"].as_str().unwrap()).collect();
        assert_eq!(axes, ["x", "z", "x", "z", "x"]);
        assert!(d["singular"].is_null());
        assert!(d["difference"].as_f64().unwrap() < 4e-15);
        // The frames multiply left to right, the library's product right to left: a few ulps.
        let last = matrix_of(&d["steps"][4]["frame"]);
        for (f, p) in last.iter().zip(matrix_of(&d["product"])) {
            assert!((f - p).abs() < 4e-16, "{f} vs {p}");
        }
        // The rotation `versor show rotvec` reports.
        let shown = show(Some("rep=rotvec&values=0.3,-0.4,1.2")).1;
        for (p, m) in matrix_of(&d["product"])
            .iter()
            .zip(matrix_of(&shown["matrix"]))
        {
            assert!((p - m).abs() < 1e-14);
        }
        // Step 2's frame takes u onto x: its first row is u.
        let theta = (0.3f64 * 0.3 + 0.4 * 0.4 + 1.2 * 1.2).sqrt();
        assert!((d["theta"].as_f64().unwrap() - theta).abs() < 1e-15);
        let f2 = matrix_of(&d["steps"][1]["frame"]);
        for (got, want) in f2[..3].iter().zip([0.3 / theta, -0.4 / theta, 1.2 / theta]) {
            assert!((got - want).abs() < 1e-15);
        }
    }

    #[test]
    fn expmap_singular_cases() {
        let a = expmap(Some("rotvec=40,0,0&degrees=1"));
        assert_eq!(a.1["singular"], "along_x");
        assert_eq!(a.1["alpha"], 0.0);
        assert_eq!(a.1["beta"], 0.0);
        assert!((a.1["theta"].as_f64().unwrap() - 40.0).abs() < 1e-12);
        assert_eq!(a.1["angle_unit"], "degrees");
        let a = expmap(Some("rotvec=-40,0,0&degrees=1"));
        assert_eq!(a.1["singular"], "along_x");
        assert!((a.1["beta"].as_f64().unwrap() + 180.0).abs() < 1e-12);
        let a = expmap(Some("rotvec=0,0,0"));
        assert_eq!(a.1["singular"], "zero");
        let identity = json!([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
        for s in a.1["steps"].as_array().unwrap() {
            assert_eq!(s["matrix"], identity);
            assert_eq!(s["angle"], 0.0);
        }
        assert_eq!(a.1["product"], identity);
    }

    #[test]
    fn expmap_refuses_bad_input() {
        let a = expmap(Some("rotvec=1,2"));
        assert_eq!(a.0, 400);
        assert_eq!(
            err(&a),
            "error: arguments: expected 3 numbers for rotvec (x y z), got 2"
        );
        let a = expmap(Some("rotvec=1,nan,2"));
        assert!(err(&a).contains("NaN or infinity"), "{}", err(&a));
        let a = expmap(Some("rotvec=1,x,2"));
        assert_eq!(err(&a), "error: arguments: \"x\" is not a number");
        for q in [
            None,
            Some("rotvec=1,2,3&degrees=maybe"),
            Some("rotvec=1,2,3&bogus=1"),
        ] {
            let a = expmap(q);
            assert_eq!(a.0, 400, "{q:?}");
            assert!(
                err(&a).starts_with("error: request: "),
                "{q:?}: {}",
                err(&a)
            );
        }
        let long = format!("rotvec={}", "1,".repeat(MAX_QUERY));
        assert!(err(&expmap(Some(&long))).contains("longer than the limit"));
    }

    #[test]
    fn interpolate_answers_and_refuses() {
        let body = br#"{"keyframes": "0 0 0 0\n1 90 0 0\n2 90 90 0\n3 0 0 90", "rep": "euler:ZYX", "degrees": true, "samples": 50}"#;
        let a = interpolate(body);
        assert_eq!(a.0, 200, "{}", a.1);
        let methods = a.1["methods"].as_array().unwrap();
        assert_eq!(methods.len(), 6);
        for m in methods {
            assert_eq!(m["t"].as_array().unwrap().len(), 50);
            assert_eq!(m["speed"].as_array().unwrap().len(), 50);
        }
        assert_eq!(a.1["keys"]["t"].as_array().unwrap().len(), 4);
        let bad = |b: &[u8], want: &str| {
            let a = interpolate(b);
            assert!(a.0 == 400 || a.0 == 413, "{}", a.0);
            assert!(err(&a).contains(want), "{want}: {}", err(&a));
        };
        bad(
            br#"{"keyframes": "0 0 0 0 1\n0 0 0 1 0"}"#,
            "error: line 2: time 0 is not after",
        );
        bad(
            br#"{"keyframes": "0 0 0 0\n"}"#,
            "error: line 1: expected 5 numbers",
        );
        bad(
            br#"{"keyframes": "0 0 0 0 0\n"}"#,
            "error: line 1: zero quaternion",
        );
        bad(
            br#"{"keyframes": "0 0 0 a 1\n"}"#,
            "error: line 1: \"a\" is not a number",
        );
        bad(br#"{"keyframes": ""}"#, "no keyframes");
        bad(
            br#"{"keyframes": "0 0 0 0 1", "methods": ["lerp"]}"#,
            "unknown method \"lerp\"",
        );
        bad(br#"{"keyframes": "0 0 0 0 1", "axis": "w"}"#, "axis \"w\"");
        bad(
            br#"{"keyframes": "0 0 0 0 1", "samples": 1000000}"#,
            "samples",
        );
        bad(br#"{"keyframes": 3}"#, "error: request: invalid type");
        bad(b"not json", "error: request: ");
        bad(&vec![b' '; MAX_BODY + 1], "larger than the limit");
        let many: String = (0..=MAX_KEYFRAMES)
            .map(|i| format!("{i} 0 0 0 1\\n"))
            .collect();
        bad(
            format!(r#"{{"keyframes": "{many}"}}"#).as_bytes(),
            "more than 256 keyframes",
        );
    }
}
