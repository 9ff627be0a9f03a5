//! The page's files, embedded in the binary: plain HTML, CSS and ES modules, no build step.

use axum::http::{header, StatusCode};
use axum::response::{IntoResponse, Response};

/// Every file under `/assets/`: name, content type, text.
pub const ASSETS: &[(&str, &str, &str)] = &[
    ("style.css", "text/css", include_str!("page/style.css")),
    ("app.js", "text/javascript", include_str!("page/app.js")),
    ("api.js", "text/javascript", include_str!("page/api.js")),
    (
        "draw3d.js",
        "text/javascript",
        include_str!("page/draw3d.js"),
    ),
    (
        "converter.js",
        "text/javascript",
        include_str!("page/converter.js"),
    ),
    ("euler.js", "text/javascript", include_str!("page/euler.js")),
    (
        "interp.js",
        "text/javascript",
        include_str!("page/interp.js"),
    ),
    (
        "spaces.js",
        "text/javascript",
        include_str!("page/spaces.js"),
    ),
];

/// The page itself.
pub const INDEX: &str = include_str!("page/index.html");

/// Nothing is loaded from anywhere but this server.
const CSP: &str = "default-src 'self'; img-src 'self' data:; style-src 'self'";

/// `/`: the page.
pub fn index() -> Response {
    (
        [
            (header::CONTENT_TYPE, "text/html; charset=utf-8"),
            (header::CONTENT_SECURITY_POLICY, CSP),
            (header::CACHE_CONTROL, "no-cache"),
        ],
        INDEX,
    )
        .into_response()
}

/// `/assets/NAME`: one embedded file, or 404.
pub fn asset(name: &str) -> Response {
    match ASSETS.iter().find(|(n, _, _)| *n == name) {
        Some((_, ty, text)) => (
            [
                (header::CONTENT_TYPE, *ty),
                (header::CACHE_CONTROL, "no-cache"),
            ],
            *text,
        )
            .into_response(),
        None => (StatusCode::NOT_FOUND, "no such asset").into_response(),
    }
}
