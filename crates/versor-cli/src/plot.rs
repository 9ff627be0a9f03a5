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
        "png" => {
            // Plotters' bitmap backend does not anti-alias: draw the SVG and rasterise it.
            let mut svg = String::new();
            draw(
                SVGBackend::with_string(&mut svg, size).into_drawing_area(),
                &traces,
                &keys,
                axis_name,
            )
            .and_then(|()| svg_to_png(&svg, out))
        }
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

/// Rasterises `svg` to an anti-aliased PNG at `out` with resvg; text is set in the embedded
/// DejaVu Sans (the plots name `sans-serif`).
fn svg_to_png(svg: &str, out: &Path) -> Result<(), String> {
    use resvg::{tiny_skia, usvg};
    let mut fonts = usvg::fontdb::Database::new();
    fonts.load_font_data(dejavu::sans::regular().to_vec());
    fonts.set_sans_serif_family("DejaVu Sans");
    let opt = usvg::Options {
        font_family: "DejaVu Sans".into(),
        fontdb: std::sync::Arc::new(fonts),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &opt).map_err(|e| e.to_string())?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| "empty picture".to_string())?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap.save_png(out).map_err(|e| e.to_string())
}

/// A fixed oblique camera for the Euler plot: world z up, seen from azimuth 35 degrees and
/// elevation 22 degrees; returns screen (right, down) in units of the panel's scale.
fn project(p: Vec3<f64>) -> (f64, f64) {
    let (az, el) = (35f64.to_radians(), 22f64.to_radians());
    let (sa, ca) = az.sin_cos();
    let (se, ce) = el.sin_cos();
    let right = -sa * p.x + ca * p.y;
    let toward = ca * p.x + sa * p.y;
    let up = ce * p.z - se * toward;
    (right, -up)
}

/// SVG drawing helpers for one square panel centred at `(cx, cy)` with `scale` pixels per unit.
struct Panel<'a> {
    svg: &'a mut String,
    cx: f64,
    cy: f64,
    scale: f64,
}

impl Panel<'_> {
    fn at(&self, p: Vec3<f64>) -> (f64, f64) {
        let (x, y) = project(p);
        (self.cx + self.scale * x, self.cy + self.scale * y)
    }

    fn polyline(&mut self, pts: &[Vec3<f64>], style: &str) {
        use std::fmt::Write as _;
        let d: Vec<String> = pts
            .iter()
            .map(|&p| {
                let (x, y) = self.at(p);
                format!("{x:.2},{y:.2}")
            })
            .collect();
        let _ = writeln!(
            self.svg,
            r#"<polyline fill="none" points="{}" {style}/>"#,
            d.join(" ")
        );
    }

    fn text(&mut self, p: Vec3<f64>, s: &str, style: &str) {
        use std::fmt::Write as _;
        let (x, y) = self.at(p);
        let _ = writeln!(
            self.svg,
            r#"<text x="{x:.2}" y="{y:.2}" {style}>{s}</text>"#
        );
    }

    /// The three axes of the frame `q` (x red, y green, z blue), `len` long.
    fn frame(&mut self, q: Quat<f64>, len: f64, style: &str, labels: bool) {
        const COLORS: [&str; 3] = ["#d62728", "#2ca02c", "#1f77b4"];
        for (i, c) in COLORS.iter().enumerate() {
            let tip = q.rotate(Vec3::unit(i)) * len;
            self.polyline(&[Vec3::ZERO, tip], &format!(r#"stroke="{c}" {style}"#));
            if labels {
                self.text(
                    tip * 1.12,
                    ["x", "y", "z"][i],
                    &format!(r#"fill="{c}" font-size="15" text-anchor="middle""#),
                );
            }
        }
    }
}

/// Draws `versor plot euler`: the frame after each elementary rotation of `seq` with the arc
/// of each turn, and the three gimbal rings with the distance to lock, to `out` (`.svg` or
/// `.png`).
///
/// # Errors
/// A bad sequence or angles (the command line's messages), an unknown file extension, or a
/// file error.
pub fn plot_euler(seq: &str, angles: &[String], degrees: bool, out: &Path) -> Result<(), Failure> {
    use crate::gimbal::Gimbal;
    use crate::rep::Rep;
    use std::fmt::Write as _;
    let conv = match format!("euler:{seq}").parse::<Rep>() {
        Ok(Rep::Euler(c)) => c,
        Ok(_) => return Err(CliError::args(format!("{seq:?} is not an Euler sequence")).into()),
        Err(e) => return Err(e.into()),
    };
    let mut v = Vec::new();
    crate::numbers::parse_numbers(&angles.join(" "), &mut v)?;
    if v.len() != 3 {
        return Err(CliError::args(format!(
            "expected 3 numbers for euler:{seq} (three angles), got {}",
            v.len()
        ))
        .into());
    }
    let ext = out.extension().and_then(|e| e.to_str()).unwrap_or("");
    if ext != "svg" && ext != "png" {
        return Err(CliError::args(format!(
            "output file {:?} must end in .svg or .png",
            out.display()
        ))
        .into());
    }
    let rad = |a: f64| if degrees { a.to_radians() } else { a };
    let g = Gimbal::new(conv, [rad(v[0]), rad(v[1]), rad(v[2])]);
    let show = |a: f64| {
        if degrees {
            format!("{:.1}°", a.to_degrees())
        } else {
            format!("{a:.3} rad")
        }
    };
    let (w, h) = (1480.0, 470.0);
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif">"#
    );
    let _ = writeln!(svg, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let frame_word = match conv.frame() {
        versor::Frame::Intrinsic => "intrinsic: each turn about the moving axis",
        versor::Frame::Extrinsic => "extrinsic: each turn about the fixed world axis",
    };
    let _ = writeln!(
        svg,
        r#"<text x="20" y="30" font-size="20">euler:{} ({frame_word}), angles {}, {}, {}</text>"#,
        conv.name(),
        show(g.angles[0]),
        show(g.angles[1]),
        show(g.angles[2])
    );
    const RING_COLORS: [&str; 3] = ["#ff7f0e", "#9467bd", "#17becf"];
    let panel_w = w / 4.0;
    let mut before = Quat::IDENTITY;
    for (k, step) in g.steps.iter().enumerate() {
        let cx = panel_w * (k as f64 + 0.5);
        let mut p = Panel {
            svg: &mut svg,
            cx,
            cy: 260.0,
            scale: 120.0,
        };
        p.frame(
            Quat::IDENTITY,
            1.0,
            r#"stroke-width="1" stroke-dasharray="4 4" opacity="0.5""#,
            false,
        );
        p.frame(before, 1.0, r#"stroke-width="2" opacity="0.3""#, false);
        p.frame(step.after, 1.0, r#"stroke-width="3""#, true);
        let axis = step.axis_world;
        p.polyline(
            &[axis * -1.35, axis * 1.35],
            r#"stroke="black" stroke-width="1.2" stroke-dasharray="8 4""#,
        );
        let arc = step.arc(before, 0.62, 96);
        p.polyline(&arc, r#"stroke="black" stroke-width="2.5""#);
        if let (Some(&a), Some(&b)) = (arc.get(arc.len().saturating_sub(4)), arc.last()) {
            // An arrow head along the arc's last piece.
            let ((x0, y0), (x1, y1)) = (p.at(a), p.at(b));
            let (dx, dy) = (x1 - x0, y1 - y0);
            let l = (dx * dx + dy * dy).sqrt().max(1e-9);
            let (ux, uy) = (dx / l * 10.0, dy / l * 10.0);
            let _ = writeln!(
                p.svg,
                r#"<polygon points="{x1:.2},{y1:.2} {:.2},{:.2} {:.2},{:.2}" fill="black"/>"#,
                x1 - ux - uy * 0.5,
                y1 - uy + ux * 0.5,
                x1 - ux + uy * 0.5,
                y1 - uy - ux * 0.5
            );
        }
        let letter = ["x", "y", "z"][step.axis_index];
        let about = match conv.frame() {
            versor::Frame::Intrinsic if k > 0 => format!("the new {letter}"),
            _ => letter.to_string(),
        };
        let _ = writeln!(
            svg,
            r#"<text x="{cx:.1}" y="75" font-size="17" text-anchor="middle">step {}: turn {} about {about}</text>"#,
            k + 1,
            show(step.angle)
        );
        before = step.after;
    }
    // The gimbal rings.
    let cx = panel_w * 3.5;
    let mut p = Panel {
        svg: &mut svg,
        cx,
        cy: 260.0,
        scale: 120.0,
    };
    for (n, ring) in g.rings.iter().enumerate() {
        let radius = 1.25 - 0.2 * n as f64;
        let start = crate::gimbal::perpendicular(
            ring.axis_world,
            ring.frame.rotate(Vec3::unit((ring.axis_index + 1) % 3)),
        );
        let pts = crate::gimbal::arc(ring.axis_world, start, radius, std::f64::consts::TAU, 96);
        let c = RING_COLORS[ring.angle_index];
        p.polyline(
            &pts,
            &format!(r#"stroke="{c}" stroke-width="5" opacity="0.85""#),
        );
        p.polyline(
            &[
                ring.axis_world * (radius + 0.12),
                ring.axis_world * (radius - 0.12),
            ],
            &format!(r#"stroke="{c}" stroke-width="3""#),
        );
    }
    p.frame(g.steps[2].after, 0.7, r#"stroke-width="3""#, true);
    let _ = writeln!(
        svg,
        r#"<text x="{cx:.1}" y="75" font-size="17" text-anchor="middle">gimbal rings (outer to inner: angles {}, {}, {})</text>"#,
        g.rings[0].angle_index + 1,
        g.rings[1].angle_index + 1,
        g.rings[2].angle_index + 1
    );
    let lock_line = if g.near_lock() {
        format!(
            "distance to lock {}: NEAR LOCK, angles 1 and 3 turn about nearly the same axis",
            show(g.distance_to_lock)
        )
    } else {
        format!("distance to lock {}", show(g.distance_to_lock))
    };
    let color = if g.near_lock() { "#c00000" } else { "black" };
    let _ = writeln!(
        svg,
        r#"<text x="{:.1}" y="445" font-size="16" text-anchor="end" fill="{color}">{lock_line}</text>"#,
        w - 20.0
    );
    let _ = writeln!(svg, "</svg>");
    let result = if ext == "svg" {
        std::fs::write(out, &svg).map_err(|e| e.to_string())
    } else {
        svg_to_png(&svg, out)
    };
    result.map_err(|msg| Failure::Io(std::io::Error::other(msg)))
}
