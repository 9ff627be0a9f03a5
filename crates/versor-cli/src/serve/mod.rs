//! `versor serve`: a local web server with one page that shows a rotation in every
//! representation, its frame, its Euler gimbal, interpolation paths and the spaces rotations
//! live in.
//!
//! The page's files are embedded in the binary ([`page`]), so it works offline; every rotation
//! it shows comes from the JSON API ([`api`]), whose `/api/show` answers with the document
//! `versor show --json` prints. The page itself only projects and draws.

pub mod api;
pub mod page;

use std::io::Write;
use std::net::IpAddr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Instant;

use axum::body::{to_bytes, Body};
use axum::extract::Request;
use axum::http::{header, StatusCode, Uri};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post, MethodRouter};
use axum::Router;
use serde_json::json;

use crate::error::Failure;

/// Where and how to serve.
#[derive(Clone, Debug)]
pub struct Settings {
    /// The address to listen on (loopback unless asked otherwise).
    pub bind: IpAddr,
    /// The port; 0 picks a free one.
    pub port: u16,
    /// Open the page in the desktop's browser (`xdg-open`).
    pub open: bool,
    /// One line per request on standard error.
    pub verbose: bool,
}

fn json_response(status: u16, body: &serde_json::Value) -> Response {
    let status = StatusCode::from_u16(status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
    (
        status,
        [
            (header::CONTENT_TYPE, "application/json"),
            (header::CACHE_CONTROL, "no-store"),
        ],
        body.to_string(),
    )
        .into_response()
}

/// Runs an API function, turning a panic (a bug, never bad input) into a 500 answer.
fn guarded(f: impl FnOnce() -> api::Answer) -> Response {
    let (status, body) = catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| {
        (
            500,
            json!({ "error": "error: internal: the server failed on this request" }),
        )
    });
    json_response(status, &body)
}

fn wrong_method(allowed: &'static str) -> MethodRouter {
    MethodRouter::new().fallback(move || async move {
        json_response(
            405,
            &json!({ "error": format!("error: request: use {allowed} for this address") }),
        )
    })
}

async fn interpolate(req: Request) -> Response {
    let declared = req
        .headers()
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<usize>().ok());
    let too_large = |n: String| {
        json_response(
            413,
            &json!({ "error": format!(
                "error: request: body of {n} bytes is larger than the limit of {}",
                api::MAX_BODY
            ) }),
        )
    };
    if let Some(n) = declared.filter(|&n| n > api::MAX_BODY) {
        return too_large(n.to_string());
    }
    match to_bytes(req.into_body(), api::MAX_BODY).await {
        Ok(bytes) => guarded(|| api::interpolate(&bytes)),
        Err(_) => too_large("more than that".into()),
    }
}

async fn not_found(uri: Uri) -> Response {
    json_response(
        404,
        &json!({ "error": format!("error: request: nothing at {}", uri.path()) }),
    )
}

async fn log_request(req: Request, next: Next) -> Response {
    let (method, uri) = (req.method().clone(), req.uri().clone());
    let start = Instant::now();
    let res = next.run(req).await;
    eprintln!(
        "{method} {uri} {} {:.1} ms",
        res.status().as_u16(),
        start.elapsed().as_secs_f64() * 1e3
    );
    res
}

/// The server's routes: `/` (the page), `/assets/NAME`, and the API under `/api/`. With
/// `verbose`, one line per request on standard error: method, address, status, time.
pub fn router(verbose: bool) -> Router {
    let api_get = |f: fn(Option<&str>) -> api::Answer| {
        get(move |uri: Uri| async move { guarded(|| f(uri.query())) }).merge(wrong_method("GET"))
    };
    let r = Router::new()
        .route("/", get(|| async { page::index() }))
        .route(
            "/assets/{name}",
            get(
                |axum::extract::Path(name): axum::extract::Path<String>| async move {
                    page::asset(&name)
                },
            ),
        )
        .route(
            "/api/meta",
            get(|| async { guarded(api::meta) }).merge(wrong_method("GET")),
        )
        .route("/api/show", api_get(api::show))
        .route("/api/euler", api_get(api::euler))
        .route("/api/expmap", api_get(api::expmap))
        .route(
            "/api/interpolate",
            post(interpolate).merge(wrong_method("POST")),
        )
        .fallback(not_found);
    if verbose {
        r.layer(middleware::from_fn(log_request))
    } else {
        r
    }
}

/// Serves until killed. Prints `versor serve: http://ADDR:PORT/` (the port actually bound, so
/// `--port 0` can be used by scripts) on `out` first.
///
/// # Errors
/// The address cannot be bound, or the server fails.
pub fn serve(settings: Settings, out: &mut impl Write) -> Result<(), Failure> {
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_io()
        .build()?;
    rt.block_on(async {
        let listener = tokio::net::TcpListener::bind((settings.bind, settings.port)).await?;
        let addr = listener.local_addr()?;
        let url = format!("http://{addr}/");
        writeln!(out, "versor serve: {url}")?;
        out.flush()?;
        if settings.open {
            if let Err(e) = std::process::Command::new("xdg-open").arg(&url).spawn() {
                eprintln!("versor serve: could not open a browser ({e}); open {url}");
            }
        }
        axum::serve(listener, router(settings.verbose)).await?;
        Ok(())
    })
}

/// Reads a whole response body (for tests).
#[doc(hidden)]
pub async fn body_bytes(body: Body) -> Vec<u8> {
    to_bytes(body, usize::MAX)
        .await
        .map(|b| b.to_vec())
        .unwrap_or_default()
}
