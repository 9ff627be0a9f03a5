//! `versor plot interpolate`: the paths that each interpolation method traces with a body axis
//! on the unit sphere, beside each method's angular speed over time.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use versor::{EulerConvention, KeyframeTrack, Quat, RotationVector, Vec3};

use crate::error::{CliError, Failure};
use crate::interpolate::{Curve, Method};

/// Every method the plot can show: the keyframe curves, plus naive Euler-angle interpolation
/// (intrinsic ZYX, piecewise linear in the angles) to show why it misbehaves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PlotMethod {
    /// Piecewise slerp.
    Slerp,
    /// Squad.
    Squad,
    /// Bezier (Shoemake).
    Bezier,
    /// Bezier with Catmull-Rom tangents.
    CatmullRom,
    /// Cumulative B-spline.
    Bspline,
    /// C2 rotation-vector spline (scipy's RotationSpline).
    Spline,
    /// Piecewise linear Euler angles (intrinsic ZYX).
    EulerLerp,
}

impl PlotMethod {
    /// All of them, in legend order.
    pub const ALL: [PlotMethod; 7] = [
        PlotMethod::Slerp,
        PlotMethod::Squad,
        PlotMethod::Bezier,
        PlotMethod::CatmullRom,
        PlotMethod::Bspline,
        PlotMethod::Spline,
        PlotMethod::EulerLerp,
    ];

    fn name(self) -> &'static str {
        match self {
            PlotMethod::Slerp => "slerp",
            PlotMethod::Squad => "squad",
            PlotMethod::Bezier => "bezier",
            PlotMethod::CatmullRom => "catmull-rom",
            PlotMethod::Bspline => "bspline",
            PlotMethod::Spline => "spline",
            PlotMethod::EulerLerp => "euler-lerp (ZYX)",
        }
    }

    fn color(self) -> RGBColor {
        match self {
            PlotMethod::Slerp => RGBColor(31, 119, 180),
            PlotMethod::Squad => RGBColor(255, 127, 14),
            PlotMethod::Bezier => RGBColor(44, 160, 44),
            PlotMethod::CatmullRom => RGBColor(214, 39, 40),
            PlotMethod::Bspline => RGBColor(148, 103, 189),
            PlotMethod::Spline => RGBColor(23, 190, 207),
            PlotMethod::EulerLerp => RGBColor(120, 120, 120),
        }
    }
}

/// One method's samples: times, body-axis points on the sphere, angular speeds.
struct Trace {
    method: PlotMethod,
    points: Vec<(f64, f64, f64)>,
    speed: Vec<(f64, f64)>,
}

/// Piecewise-linear ZYX Euler angles between neighbouring keys.
fn euler_lerp(track: &KeyframeTrack<f64>, t: f64) -> Quat<f64> {
    let conv = EulerConvention::INTRINSIC_ZYX;
    let (i, u) = track.segment(t).expect("t is inside the track");
    let r = track.rotations();
    if r.len() == 1 {
        return r[0];
    }
    r[i].to_euler(conv)
        .lerp(&r[i + 1].to_euler(conv), u)
        .to_quat()
}

fn sample(
    track: &KeyframeTrack<f64>,
    method: PlotMethod,
    axis: Vec3<f64>,
    n: usize,
) -> Result<Trace, Failure> {
    let (t0, t1) = (track.start(), track.end());
    let times: Vec<f64> = (0..n)
        .map(|k| t0 + (t1 - t0) * k as f64 / (n - 1) as f64)
        .collect();
    let mut points = Vec::with_capacity(n);
    let mut speed = Vec::with_capacity(n);
    let curve = match method {
        PlotMethod::Slerp => Some(Method::Slerp),
        PlotMethod::Squad => Some(Method::Squad),
        PlotMethod::Bezier => Some(Method::Bezier),
        PlotMethod::CatmullRom => Some(Method::CatmullRom),
        PlotMethod::Bspline => Some(Method::Bspline),
        PlotMethod::Spline => Some(Method::Spline),
        PlotMethod::EulerLerp => None,
    }
    .map(|m| Curve::fit(m, track.clone()))
    .transpose()
    .map_err(|e| CliError::args(e.to_string()))?;
    for &t in &times {
        let (q, w) = match &curve {
            Some(c) => {
                let m = c.motion(t).map_err(|e| CliError::args(e.to_string()))?;
                (m.rotation, m.angular_velocity.length())
            }
            None => {
                // Central differences of the rotation (one-sided at the ends).
                let h = (t1 - t0) * 1e-6;
                let (a, b) = ((t - h).max(t0), (t + h).min(t1));
                let (qa, qb) = (euler_lerp(track, a), euler_lerp(track, b));
                let w = RotationVector::from_quat(qa.conjugate() * qb).angle() / (b - a);
                (euler_lerp(track, t), w)
            }
        };
        let p = q.rotate(axis);
        points.push((p.x, p.y, p.z));
        speed.push((t, w));
    }
    Ok(Trace {
        method,
        points,
        speed,
    })
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    traces: &[Trace],
    keys: &[(f64, f64, f64)],
    axis_name: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (left, right) = root.split_horizontally(root.dim_in_pixel().0 / 2);
    // Left: the unit sphere, its wireframe, and the body axis paths.
    let mut sphere = ChartBuilder::on(&left)
        .caption(
            format!("path of the body {axis_name} axis on the unit sphere (dots: keyframes)"),
            ("sans-serif", 20),
        )
        .margin(10)
        .build_cartesian_3d(-1.1..1.1, -1.1..1.1, -1.1..1.1)
        .map_err(e)?;
    sphere.with_projection(|mut p| {
        p.yaw = 0.6;
        p.pitch = 0.35;
        p.scale = 0.95;
        p.into_matrix()
    });
    sphere
        .configure_axes()
        .light_grid_style(WHITE.mix(0.0))
        .max_light_lines(3)
        .draw()
        .map_err(e)?;
    let grey = RGBColor(200, 200, 200);
    for k in 0..12 {
        let lon = k as f64 * std::f64::consts::PI / 6.0;
        let meridian = (0..=60).map(|j| {
            let lat = -std::f64::consts::FRAC_PI_2 + j as f64 * std::f64::consts::PI / 60.0;
            (lat.cos() * lon.cos(), lat.sin(), lat.cos() * lon.sin())
        });
        sphere
            .draw_series(LineSeries::new(meridian, &grey))
            .map_err(e)?;
    }
    for k in 1..6 {
        let lat = -std::f64::consts::FRAC_PI_2 + k as f64 * std::f64::consts::PI / 6.0;
        let parallel = (0..=120).map(|j| {
            let lon = j as f64 * std::f64::consts::TAU / 120.0;
            (lat.cos() * lon.cos(), lat.sin(), lat.cos() * lon.sin())
        });
        sphere
            .draw_series(LineSeries::new(parallel, &grey))
            .map_err(e)?;
    }
    // One legend serves both panels (the speed panel's): the colours are the same.
    for tr in traces {
        let c = tr.method.color();
        sphere
            .draw_series(LineSeries::new(
                tr.points.iter().copied(),
                c.stroke_width(2),
            ))
            .map_err(e)?;
    }
    sphere
        .draw_series(keys.iter().map(|&p| Circle::new(p, 4, BLACK.filled())))
        .map_err(e)?;
    // Right: angular speed over time.
    let t0 = traces[0].speed.first().map_or(0.0, |p| p.0);
    let t1 = traces[0].speed.last().map_or(1.0, |p| p.0);
    let top = traces
        .iter()
        .flat_map(|tr| tr.speed.iter().map(|p| p.1))
        .fold(0.0f64, f64::max)
        .max(1e-9)
        * 1.1;
    let mut speed = ChartBuilder::on(&right)
        .caption(
            "angular speed |omega| (rad per unit time)",
            ("sans-serif", 22),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(t0..t1.max(t0 + 1e-9), 0.0..top)
        .map_err(e)?;
    speed
        .configure_mesh()
        .x_desc("time")
        .y_desc("|omega|")
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(e)?;
    for tr in traces {
        let c = tr.method.color();
        speed
            .draw_series(LineSeries::new(tr.speed.iter().copied(), c.stroke_width(2)))
            .map_err(e)?
            .label(tr.method.name())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(3)));
    }
    speed
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .border_style(BLACK)
        .background_style(WHITE.mix(0.85))
        .label_font(("sans-serif", 15))
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

/// Plots the keyframes' interpolations by `methods` to `out` (`.svg` or `.png`, by the file
/// name), tracing the body axis `axis` (0 = x, 1 = y, 2 = z) with `samples` points per curve.
///
/// # Errors
/// An unknown file extension, no methods, or a drawing / file error.
pub fn plot_interpolation(
    track: &KeyframeTrack<f64>,
    methods: &[PlotMethod],
    axis: usize,
    samples: usize,
    out: &Path,
) -> Result<(), Failure> {
    if methods.is_empty() {
        return Err(CliError::args("no methods to plot").into());
    }
    let unit = Vec3::unit(axis);
    let axis_name = ["x", "y", "z"][axis.min(2)];
    let traces = methods
        .iter()
        .map(|&m| sample(track, m, unit, samples.max(2)))
        .collect::<Result<Vec<_>, _>>()?;
    let keys: Vec<(f64, f64, f64)> = track
        .rotations()
        .iter()
        .map(|q| {
            let p = q.rotate(unit);
            (p.x, p.y, p.z)
        })
        .collect();
    let size = (1400, 700);
    let ext = out.extension().and_then(|e| e.to_str()).unwrap_or("");
    // Both backends lay text out with the registered font.
    register_font();
    let result = match ext {
        "svg" => draw(
            SVGBackend::new(out, size).into_drawing_area(),
            &traces,
            &keys,
            axis_name,
        ),
        "png" => draw(
            BitMapBackend::new(out, size).into_drawing_area(),
            &traces,
            &keys,
            axis_name,
        ),
        _ => {
            return Err(CliError::args(format!(
                "output file {:?} must end in .svg or .png",
                out.display()
            ))
            .into())
        }
    };
    result.map_err(|msg| Failure::Io(std::io::Error::other(msg)))
}

/// Registers the embedded DejaVu Sans as the bitmap backend's "sans-serif" font (once).
fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The font is valid TrueType shipped by the `dejavu` crate; failure would only mean
        // text is not drawn, so it is not an error for the plot.
        let _ = plotters::style::register_font(
            "sans-serif",
            plotters::style::FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}
