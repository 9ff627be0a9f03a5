//! `versor serve`'s routes through the router itself (no socket): the page and its assets, the
//! API's answers, its 400s with the command line's messages, its size limits, and JSON on
//! every error.

use axum::body::Body;
use axum::http::{header, Request, StatusCode};
use serde_json::Value;
use tower::ServiceExt;
use versor_cli::serve::{api, body_bytes, page, router};

fn block<F: std::future::Future>(f: F) -> F::Output {
    tokio::runtime::Builder::new_current_thread()
        .build()
        .expect("runtime")
        .block_on(f)
}

/// Status, content type and body of one request.
fn call(req: Request<Body>) -> (StatusCode, String, Vec<u8>) {
    block(async {
        let res = router(false).oneshot(req).await.expect("infallible");
        let status = res.status();
        let ty = res
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_string();
        (status, ty, body_bytes(res.into_body()).await)
    })
}

fn get(uri: &str) -> (StatusCode, String, Vec<u8>) {
    call(Request::get(uri).body(Body::empty()).unwrap())
}

fn post(uri: &str, body: Vec<u8>) -> (StatusCode, String, Vec<u8>) {
    call(
        Request::post(uri)
            .header(header::CONTENT_TYPE, "application/json")
            .body(Body::from(body))
            .unwrap(),
    )
}

fn json(body: &[u8]) -> Value {
    serde_json::from_slice(body).expect("valid JSON")
}

#[test]
fn page_and_assets_are_served_offline() {
    let (s, ty, body) = get("/?rep=euler:ZYX&values=30,20,10&degrees=1");
    assert_eq!(s, StatusCode::OK);
    assert!(ty.starts_with("text/html"));
    let html = String::from_utf8(body).unwrap();
    for (name, ty, text) in page::ASSETS {
        if name.ends_with(".js") || name.ends_with(".css") {
            let (s, got_ty, body) = get(&format!("/assets/{name}"));
            assert_eq!(s, StatusCode::OK, "{name}");
            assert_eq!(&got_ty, ty);
            assert_eq!(body, text.as_bytes());
            // No CDN, no outside address.
            assert!(
                !text.contains("http://") && !text.contains("https://"),
                "{name}"
            );
        }
    }
    assert!(!html.contains("https://"));
    assert!(html.contains("/assets/app.js"));
    assert_eq!(get("/assets/nope.js").0, StatusCode::NOT_FOUND);
}

#[test]
fn show_answers_with_the_cli_document() {
    let (s, ty, body) = get("/api/show?rep=quat&values=0,0,0,1");
    assert_eq!(s, StatusCode::OK);
    assert_eq!(ty, "application/json");
    let doc = json(&body);
    assert_eq!(doc["quat"], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
    assert_eq!(doc["euler"].as_array().unwrap().len(), 24);
}

#[test]
fn bad_requests_are_400_with_the_cli_message() {
    for (uri, want) in [
        (
            "/api/show?rep=quat&values=1,2,3",
            "error: arguments: expected 4 numbers for quat (x y z w), got 3",
        ),
        (
            "/api/show?rep=quat&values=0,0,0,0",
            "error: arguments: zero quaternion (it has no direction)",
        ),
        (
            "/api/show?rep=euler:XXY&values=1,2,3",
            "error: arguments: invalid Euler sequence",
        ),
        ("/api/show?values=1", "error: request: missing rep"),
        (
            "/api/show?rep=quat&values=0,0,0,1&degrees=2",
            "error: request: degrees=\"2\"",
        ),
        (
            "/api/euler?seq=ZYX&angles=1,2",
            "error: arguments: expected 3 numbers",
        ),
        ("/api/euler?seq=ZYX", "error: request: missing angles"),
        (
            "/api/expmap?rotvec=1,2",
            "error: arguments: expected 3 numbers for rotvec (x y z), got 2",
        ),
        ("/api/expmap?rotvec=1,inf,2", "error: arguments: "),
        ("/api/expmap", "error: request: missing rotvec"),
        (
            "/api/show?rep=quat&values=0,0,0,1&from_frame=xyz",
            "error: arguments: --from-frame \"xyz\": invalid axis code",
        ),
        (
            "/api/show?rep=quat&values=0,0,0,1&from_frame=ros&to_frame=ned",
            "error: arguments: FLU to NED: cannot turn a world code",
        ),
        (
            "/api/show?rep=quat&values=0,0,0,1&to_frame=a/b/c",
            "error: arguments: --to-frame \"a/b/c\"",
        ),
    ] {
        let (s, ty, body) = get(uri);
        assert_eq!(s, StatusCode::BAD_REQUEST, "{uri}");
        assert_eq!(ty, "application/json");
        let e = json(&body);
        let msg = e["error"].as_str().unwrap();
        assert!(msg.starts_with(want), "{uri}: {msg}");
        assert!(!msg.contains('\n'), "one line: {msg}");
    }
}

#[test]
fn limits_wrong_methods_and_unknown_addresses_answer_json() {
    let big = vec![b' '; api::MAX_BODY + 10];
    let (s, _, body) = post("/api/interpolate", big);
    assert_eq!(s, StatusCode::PAYLOAD_TOO_LARGE);
    assert!(json(&body)["error"]
        .as_str()
        .unwrap()
        .contains("larger than the limit"));
    let long = format!("/api/show?rep=quat&values={}", "1,".repeat(api::MAX_QUERY));
    let (s, _, body) = get(&long);
    assert_eq!(s, StatusCode::BAD_REQUEST);
    assert!(json(&body)["error"]
        .as_str()
        .unwrap()
        .contains("longer than the limit"));
    let (s, _, body) = get("/api/interpolate");
    assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED);
    assert!(json(&body)["error"].as_str().unwrap().contains("use POST"));
    let (s, _, body) = post("/api/show", b"{}".to_vec());
    assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED);
    assert!(json(&body)["error"].is_string());
    let (s, _, body) = get("/api/nothing");
    assert_eq!(s, StatusCode::NOT_FOUND);
    assert!(json(&body)["error"]
        .as_str()
        .unwrap()
        .contains("/api/nothing"));
}

#[test]
fn expmap_and_axis_conventions_over_http() {
    let (s, _, body) = get("/api/expmap?rotvec=0,0,90&degrees=1");
    assert_eq!(s, StatusCode::OK);
    let doc = json(&body);
    assert_eq!(doc["steps"].as_array().unwrap().len(), 5);
    assert!(doc["singular"].is_null());
    // u = z: alpha = -90 degrees brings it to y, beta = -90 degrees onto x.
    assert!((doc["alpha"].as_f64().unwrap() + 90.0).abs() < 1e-12);
    assert!((doc["beta"].as_f64().unwrap() + 90.0).abs() < 1e-12);
    let (s, _, body) = get("/api/expmap?rotvec=0,0,0");
    assert_eq!(s, StatusCode::OK);
    assert_eq!(json(&body)["singular"], "zero");
    let (s, _, body) = post("/api/expmap", b"{}".to_vec());
    assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED);
    assert!(json(&body)["error"].as_str().unwrap().contains("use GET"));
    let (s, _, body) = get("/api/show?rep=quat&values=0,0,0,1&from_frame=unity&to_frame=ros");
    assert_eq!(s, StatusCode::OK);
    let doc = json(&body);
    assert_eq!(
        doc["frames"]["world"]["letters"],
        serde_json::json!(["F", "L", "U"])
    );
    assert_eq!(doc["quat"], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
}

#[test]
fn interpolate_over_http() {
    let body = br#"{"keyframes": "0 0 0 0 1\n1 0 0 0.7071067811865476 0.7071067811865476", "methods": ["slerp", "spline"], "samples": 11}"#;
    let (s, _, out) = post("/api/interpolate", body.to_vec());
    assert_eq!(s, StatusCode::OK);
    let doc = json(&out);
    let methods = doc["methods"].as_array().unwrap();
    assert_eq!(methods.len(), 2);
    // Slerp of a quarter turn about z in one unit of time: speed pi/2 throughout.
    for v in methods[0]["speed"].as_array().unwrap() {
        assert!((v.as_f64().unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    }
    let (s, _, out) = post(
        "/api/interpolate",
        br#"{"keyframes": "0 0 0 0 1\n0 0 0 0 1"}"#.to_vec(),
    );
    assert_eq!(s, StatusCode::BAD_REQUEST);
    assert_eq!(
        json(&out)["error"],
        "error: line 2: time 0 is not after the previous keyframe's time 0"
    );
}

#[test]
fn garbage_never_panics() {
    // Queries and bodies of every shape: each answer is JSON with a status below 500.
    let queries = [
        "",
        "rep",
        "rep=",
        "values=",
        "rep=quat&values=",
        "rep=matrix&values=1e308,1e308,1e308,0,0,0,0,0,0",
        "rep=rotvec&values=1e308,1e308,1e308",
        "rep=axis-angle&values=1,0,0,1e308",
        "rep=euler:ZYX&values=1e308,-1e308,1e308",
        "rep=quat&values=1e-320,0,0,0",
        "%00=%ff",
        "rep=quat&values=,,,,",
        "rep=quat&values=0x10,1,1,1",
    ];
    for q in queries {
        for path in ["/api/show", "/api/euler", "/api/expmap"] {
            let uri = format!("{path}?{q}").replace(' ', "%20");
            let (s, _, body) = get(&uri);
            assert!(s.as_u16() < 500, "{uri}: {s}");
            let _ = json(&body);
        }
        let (s, _, body) = get(&format!(
            "/api/euler?seq=ZYX&angles={}",
            q.replace("rep=", "")
        ));
        assert!(s.as_u16() < 500);
        let _ = json(&body);
        for uri in [
            format!("/api/expmap?rotvec={}", q.replace("rep=", "")),
            format!("/api/show?rep=quat&values=0,0,0,1&from_frame={q}&to_frame={q}"),
        ] {
            let uri = uri.replace(' ', "%20");
            let (s, _, body) = get(&uri);
            assert!(s.as_u16() < 500, "{uri}: {s}");
            let _ = json(&body);
        }
    }
    let bodies: [&[u8]; 6] = [
        b"",
        b"[]",
        b"{\"keyframes\": \"0 1e308 1e308 1e308 1\\n1e308 0 0 0 1\"}",
        b"{\"keyframes\": \"0 0 0 0 1\\n1e-300 0 0 1 0\\n2e-300 1 0 0 0\"}",
        b"{\"keyframes\": \"0 0 0 0 1\", \"samples\": -1}",
        b"\xff\xfe",
    ];
    for b in bodies {
        let (s, _, body) = post("/api/interpolate", b.to_vec());
        assert!(s.as_u16() < 500, "{:?}: {s}", String::from_utf8_lossy(b));
        let _ = json(&body);
    }
}
