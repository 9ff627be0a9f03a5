//! The `versor` command line: see one rotation in every representation, convert streams of them.

use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use versor_cli::error::{Failure, Location};
use versor_cli::frames::FrameFlags;
use versor_cli::interpolate::Method;
use versor_cli::plot::PlotMethod;
use versor_cli::rep::{Options, Rep};
use versor_cli::{apply, compose, convert, interpolate, plot, show};

/// See one rotation in every representation, and convert streams of them.
///
/// REP is quat (x y z w), matrix (9 numbers, row-major), rotvec (x y z), axis-angle
/// (x y z angle), euler:SEQ (three angles; SEQ as in scipy: lower case extrinsic, e.g.
/// euler:xyz, upper case intrinsic, e.g. euler:ZYX), quat-wxyz (w x y z), mrp (x y z, modified
/// Rodrigues parameters), gibbs (x y z, undefined at a half turn), 6d (the first two matrix
/// columns), 6d-rows (the first two rows, PyTorch3D) or davenport:FRAME:AX1:AX2:AX3 (three
/// angles about unit axes, FRAME intrinsic or extrinsic, each AX three comma-separated
/// numbers, consecutive axes perpendicular). Numbers are separated by spaces and/or
/// commas. Angles are radians unless --degrees. Conventions: Hamilton quaternions, active
/// rotations, column vectors, right-handed frames.
#[derive(Parser, Debug)]
#[command(name = "versor", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Print one rotation in every representation: quaternion, matrix, rotation vector,
    /// axis-angle, scalar-first quaternion, MRPs, Gibbs vector, 6D (columns and rows), all 24
    /// Euler conventions (gimbal lock marked), and Davenport angles with --davenport.
    #[command(allow_negative_numbers = true)]
    Show {
        /// The representation of VALUES.
        rep: String,
        /// The rotation's numbers.
        #[arg(required = true)]
        values: Vec<String>,
        #[command(flatten)]
        opts: Options,
        #[command(flatten)]
        frames: FrameFlags,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// Also print the Davenport angles about these axes: FRAME:AX1:AX2:AX3, FRAME
        /// intrinsic or extrinsic, each AX three comma-separated numbers (e.g.
        /// extrinsic:1,0,0:0,1,0:0,0,1).
        #[arg(long, value_name = "FRAME:AX1:AX2:AX3", allow_hyphen_values = true)]
        davenport: Option<String>,
    },
    /// Convert one rotation (VALUES), or one rotation per line of standard input, from one
    /// representation to another. Streams: one output line per input line.
    #[command(allow_negative_numbers = true)]
    Convert {
        /// The input representation.
        #[arg(long)]
        from: String,
        /// The output representation.
        #[arg(long)]
        to: String,
        /// The rotation's numbers; without them, read standard input.
        values: Vec<String>,
        #[command(flatten)]
        opts: Options,
        #[command(flatten)]
        frames: FrameFlags,
    },
    /// Print the product A B C ... of the rotations (the last is applied first, as with
    /// matrices). Each argument is one rotation (quote it or separate its numbers with
    /// commas); without arguments, one rotation per line of standard input.
    #[command(allow_negative_numbers = true)]
    Compose {
        /// The representation of the inputs.
        #[arg(long)]
        from: String,
        /// The output representation (default: the input one).
        #[arg(long)]
        to: Option<String>,
        /// The rotations, in product order.
        rotations: Vec<String>,
        #[command(flatten)]
        opts: Options,
        #[command(flatten)]
        frames: FrameFlags,
    },
    /// Print the inverse rotation of VALUES, or of each line of standard input.
    #[command(allow_negative_numbers = true)]
    Inverse {
        /// The input representation.
        #[arg(long)]
        from: String,
        /// The output representation (default: the input one).
        #[arg(long)]
        to: Option<String>,
        /// The rotation's numbers; without them, read standard input.
        values: Vec<String>,
        #[command(flatten)]
        opts: Options,
        #[command(flatten)]
        frames: FrameFlags,
    },
    /// Rotate or transform points read from standard input (one `x y z` per line).
    ///
    /// The transform is a rotation in any REP, `affine` (12 numbers: the rows of [A | t]) or
    /// `matrix4` (16 numbers, row-major, with the homogeneous divide). With --from-frame and
    /// --to-frame, points are read in the input body axes and written in the output world axes.
    #[command(allow_negative_numbers = true)]
    Apply {
        /// The representation of the transform.
        #[arg(long)]
        from: String,
        /// The transform's numbers.
        #[arg(required = true)]
        values: Vec<String>,
        #[command(flatten)]
        opts: Options,
        #[command(flatten)]
        frames: FrameFlags,
    },
    /// List the axis conventions (codes and aliases, with their handedness), or draw the axes
    /// of one CODE.
    ///
    /// A code names the physical direction of +x, +y, +z: three letters over R L U D F B
    /// (right, left, up, down, forward, back) or E W N S U D (east, west, north, south, up,
    /// down), one of each pair: FLU is x forward, y left, z up (ROS).
    Frames {
        /// A code or alias to draw (case-insensitive).
        code: Option<String>,
    },
    /// Interpolate keyframes `time x y z w` from standard input (strictly increasing times) at
    /// the requested times; prints `time x y z w` per requested time (plus `wx wy wz`, the
    /// world-frame angular velocity, with --velocity).
    #[command(allow_negative_numbers = true)]
    Interpolate {
        /// The interpolation method.
        #[arg(long, value_enum, default_value = "slerp")]
        method: Method,
        /// The times, comma-separated: T1,T2,...
        #[arg(long, required = true)]
        at: String,
        /// Append the world-frame angular velocity `wx wy wz` (radians per unit of time).
        #[arg(long)]
        velocity: bool,
    },
    /// Print the mean of the rotations on standard input (one `x y z w` per line).
    ///
    /// The chordal L2 mean, as scipy's Rotation.mean: the rotation minimising the weighted sum
    /// of squared distances between rotation matrices, printed as one line `x y z w`
    /// (canonical, w >= 0). Quaternions need not be unit; their signs do not matter.
    Mean {
        /// Each line has a fifth number, the rotation's weight (zero or positive).
        #[arg(long)]
        weighted: bool,
    },
    /// Print the rotation that best maps vectors b onto vectors a, and the RMS residual.
    ///
    /// Input lines: `ax ay az bx by bz [weight]` (weight 1 if left out). Output: one line
    /// `x y z w rms`, the rotation R minimising the weighted sum of |a - R b|^2 (so a ~ R b, as
    /// scipy's align_vectors(a, b)) as a canonical quaternion (w >= 0), and the weighted
    /// root-mean-square residual. A single pair gives the shortest arc from b to a; a single
    /// antiparallel pair an exact half turn. With --primary the first line's pair is aligned
    /// exactly (scipy's infinite weight) and the rest fitted about it.
    Align {
        /// Align the first line's pair exactly (its weight is ignored); rms is that of the
        /// other pairs.
        #[arg(long)]
        primary: bool,
    },
    /// Serve the local web explorer: converter, 3D view, Euler, interpolation and
    /// representation-space labs (one page, offline; prints its URL).
    Serve {
        /// The port (0: any free port).
        #[arg(long, default_value_t = 8080)]
        port: u16,
        /// The address to listen on.
        #[arg(long, default_value = "127.0.0.1")]
        bind: std::net::IpAddr,
        /// Open the page in the desktop's browser.
        #[arg(long)]
        open: bool,
        /// Log one line per request on standard error.
        #[arg(long)]
        verbose: bool,
    },
    /// Draw pictures (SVG or PNG, by the output file's extension).
    Plot {
        #[command(subcommand)]
        what: PlotCommand,
    },
}

#[derive(Subcommand, Debug)]
enum PlotCommand {
    /// For keyframes `time x y z w` on standard input: the path each method traces with a
    /// body axis on the unit sphere, and each method's angular speed over time, side by side.
    Interpolate {
        /// The output file: FILE.svg or FILE.png.
        #[arg(short, long)]
        output: std::path::PathBuf,
        /// The methods to compare (default: all, and naive Euler-angle interpolation).
        #[arg(long, value_enum, value_delimiter = ',')]
        methods: Vec<PlotMethod>,
        /// The body axis whose path is drawn.
        #[arg(long, default_value = "x", value_parser = ["x", "y", "z"])]
        axis: String,
        /// Samples per curve.
        #[arg(long, default_value_t = 400)]
        samples: usize,
    },
    /// An Euler-angle rotation step by step: the frame after each elementary rotation with the
    /// arc of its turn, and the convention's three gimbal rings with the distance to lock.
    #[command(allow_negative_numbers = true)]
    Euler {
        /// The sequence, as in euler:SEQ (ZYX intrinsic, xyz extrinsic, ...).
        seq: String,
        /// The three angles.
        #[arg(required = true)]
        angles: Vec<String>,
        /// Angles in degrees.
        #[arg(long)]
        degrees: bool,
        /// The output file: FILE.svg or FILE.png.
        #[arg(short, long)]
        output: std::path::PathBuf,
    },
}

fn rep(s: &str) -> Result<Rep, Failure> {
    s.parse::<Rep>()
        .map_err(|e| Failure::Input(e.at(Location::Args)))
}

fn run(cli: Cli, out: &mut impl Write) -> Result<(), Failure> {
    let stdin = io::stdin().lock();
    match cli.command {
        Command::Show {
            rep: r,
            values,
            opts,
            json,
            davenport,
            frames,
        } => {
            let axes = davenport
                .as_deref()
                .map(versor_cli::rep::parse_davenport)
                .transpose()
                .map_err(|e| Failure::Input(e.at(Location::Option("--davenport"))))?;
            show::show(rep(&r)?, &values, opts, json, axes, frames.change()?, out)
        }
        Command::Convert {
            from,
            to,
            values,
            opts,
            frames,
        } => {
            let (from, to) = (rep(&from)?, rep(&to)?);
            let t = convert::Transform::Identity;
            let frames = frames.change()?;
            if values.is_empty() {
                convert::convert_stream(stdin, from, to, opts, t, frames, out)
            } else {
                convert::convert_values(&values, from, to, opts, t, frames, out)
            }
        }
        Command::Compose {
            from,
            to,
            rotations,
            opts,
            frames,
        } => {
            let f = rep(&from)?;
            let t = to.as_deref().map(rep).transpose()?.unwrap_or(f);
            compose::compose(f, t, &rotations, opts, frames.change()?, stdin, out)
        }
        Command::Inverse {
            from,
            to,
            values,
            opts,
            frames,
        } => {
            let f = rep(&from)?;
            let t = to.as_deref().map(rep).transpose()?.unwrap_or(f);
            let inv = convert::Transform::Inverse;
            let frames = frames.change()?;
            if values.is_empty() {
                convert::convert_stream(stdin, f, t, opts, inv, frames, out)
            } else {
                convert::convert_values(&values, f, t, opts, inv, frames, out)
            }
        }
        Command::Apply {
            from,
            values,
            opts,
            frames,
        } => {
            let what = from
                .parse::<apply::Transformer>()
                .map_err(|e| Failure::Input(e.at(Location::Args)))?;
            apply::apply(what, &values, opts, frames.change()?, stdin, out)
        }
        Command::Frames { code: None } => versor_cli::frames::list(out),
        Command::Frames { code: Some(c) } => versor_cli::frames::draw(&c, out),
        Command::Interpolate {
            method,
            at,
            velocity,
        } => {
            let times = interpolate::parse_times(&at)?;
            interpolate::interpolate(method, &times, velocity, stdin, out)
        }
        Command::Mean { weighted } => versor_cli::mean::mean(weighted, stdin, out),
        Command::Align { primary } => versor_cli::align::align(primary, stdin, out),
        Command::Serve {
            port,
            bind,
            open,
            verbose,
        } => {
            let settings = versor_cli::serve::Settings {
                bind,
                port,
                open,
                verbose,
            };
            versor_cli::serve::serve(settings, out)
        }
        Command::Plot {
            what:
                PlotCommand::Euler {
                    seq,
                    angles,
                    degrees,
                    output,
                },
        } => plot::plot_euler(&seq, &angles, degrees, &output),
        Command::Plot {
            what:
                PlotCommand::Interpolate {
                    output,
                    methods,
                    axis,
                    samples,
                },
        } => {
            let track = interpolate::read_keyframes(stdin)?;
            let methods = if methods.is_empty() {
                PlotMethod::ALL.to_vec()
            } else {
                methods
            };
            let axis = match axis.as_str() {
                "y" => 1,
                "z" => 2,
                _ => 0,
            };
            plot::plot_interpolation(&track, &methods, axis, samples, &output)
        }
    }
}

/// Whether `arg` is a group of numbers (split on spaces and commas, each parsing as an f64,
/// `inf` and `NaN` included so that they reach the number parser and its error message).
fn is_numbers(arg: &str) -> bool {
    let mut parts = arg
        .split(|c: char| c == ',' || c.is_ascii_whitespace())
        .filter(|p| !p.is_empty())
        .peekable();
    parts.peek().is_some() && parts.all(|p| p.parse::<f64>().is_ok())
}

/// Command-line arguments with negative numbers protected from being read as flags: clap's
/// own negative-number detection misses exponents (`-4.9e-8`), `-inf` and quoted groups
/// (`"-0.2 0.5 -0.3 0.7"`), so any argument that starts with `-` and is all numbers gets a
/// leading space, which the number parser ignores.
fn protected_args() -> Vec<std::ffi::OsString> {
    std::env::args_os()
        .map(|a| match a.to_str() {
            Some(s) if s.starts_with('-') && is_numbers(s) => format!(" {s}").into(),
            _ => a,
        })
        .collect()
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse_from(protected_args()) {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version.
            print!("{e}");
            return ExitCode::SUCCESS;
        }
        Err(e) if e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            // `versor` alone: the usage, on standard error.
            eprint!("{}", e.render());
            return ExitCode::from(2);
        }
        Err(e) => {
            // One line: clap's first line, which names the problem, with the list of possible
            // values if clap gave one.
            let text = e.to_string();
            let first = text.lines().next().unwrap_or("error: bad arguments");
            match text
                .lines()
                .find(|l| l.trim_start().starts_with("[possible values"))
            {
                Some(values) => eprintln!("{first} {}", values.trim()),
                None => eprintln!("{first}"),
            }
            return ExitCode::from(2);
        }
    };
    let stdout = io::stdout().lock();
    let mut out = BufWriter::with_capacity(1 << 16, stdout);
    let result = run(cli, &mut out);
    let flushed = out.flush();
    match result.and(flushed.map_err(Failure::Io)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Io(e)) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(Failure::Io(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
        Err(Failure::Input(e)) => {
            eprintln!("{e}");
            ExitCode::from(1)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use versor_cli::error::CliError;

    #[test]
    fn cli_definition_is_consistent() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
    }

    #[test]
    fn negative_numbers_are_recognised() {
        for s in [
            "-4.999999999999998e-8",
            "-inf",
            "-0.2 0.5 -0.3 0.7",
            "-0.2,0.5,-0.3,0.7",
            "-1",
        ] {
            assert!(is_numbers(s), "{s}");
        }
        for s in ["--degrees", "-o", "-", "--", "-x1", ""] {
            assert!(!is_numbers(s), "{s}");
        }
    }

    #[test]
    fn args_error_location() {
        let e = rep("nope").unwrap_err();
        match e {
            Failure::Input(CliError { location, .. }) => assert_eq!(location, Location::Args),
            Failure::Io(_) => panic!("not an I/O error"),
        }
    }
}
