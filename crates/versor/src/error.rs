//! [`Error`]: what was wrong with an input.

use core::fmt;

/// Why a checked constructor or conversion refused its input.
///
/// Every fallible function in versor returns `Result<_, Error>`; the variant says what was wrong
/// so a caller can report it. The `Display` text is one lower-case sentence fragment suitable for
/// an error line (`"matrix is not orthonormal (max |R^T R - I| = 3.2e-2)"`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An input number was NaN or infinite.
    NonFinite,
    /// A vector or quaternion that must be normalised has zero length (no direction).
    ZeroNorm,
    /// An axis-angle pair had a zero axis but a non-zero angle: the rotation's axis is unknown.
    ZeroAxis,
    /// A matrix has no inverse (determinant zero, or inversion overflowed).
    Singular,
    /// A 4x4 matrix that had to be affine has a bottom row other than `[0, 0, 0, 1]`.
    Projective,
    /// A homogeneous point has `w = 0` (a point at infinity), so it has no Cartesian form.
    PointAtInfinity,
    /// A matrix that had to be a rotation is not orthonormal beyond the tolerance.
    NotOrthonormal {
        /// The largest element of `|R^T R - I|`.
        deviation: f64,
    },
    /// A matrix is orthonormal but has determinant -1: a reflection, not a rotation.
    Reflection,
    /// An Euler axis sequence was malformed: it needs three axes from {x, y, z}, all lower case
    /// (extrinsic) or all upper case (intrinsic), with no axis twice in a row.
    InvalidEulerSequence,
    /// A keyframe track was given no keyframes.
    EmptyTrack,
    /// Two lists that must pair up (times and rotations) have different lengths.
    LengthMismatch,
    /// Keyframe `index` has the same time as the one before it.
    DuplicateTime {
        /// The index of the second of the two equal times.
        index: usize,
    },
    /// Keyframe `index` has an earlier time than the one before it.
    UnsortedTimes {
        /// The index of the first key out of order.
        index: usize,
    },
    /// A time outside the keyframes' range was asked for.
    OutOfRange {
        /// The time asked for.
        t: f64,
        /// The first key time.
        start: f64,
        /// The last key time.
        end: f64,
    },
    /// An estimate (a mean of rotations, an alignment of vectors) was given no input.
    EmptyInput,
    /// Weight `index` is negative (weights must be zero or positive).
    NegativeWeight {
        /// The index of the first negative weight.
        index: usize,
    },
    /// Every weight is zero, so the weighted estimate is undefined.
    ZeroWeights,
    /// An axis-convention code was neither a named alias nor three letters of one alphabet
    /// (`R L U D F B` or `E W N S U D`) with each direction pair used once.
    InvalidAxisCode,
    /// A change of axis convention between a world code (`E W N S U D`) and a body code
    /// (`R L U D F B`): relating north to forward needs a heading.
    AlphabetMismatch,
    /// A rotation between frames of opposite handedness was asked for (it would be a
    /// reflection): a change of conventions where only one of world and body changes
    /// handedness, or a look-at attitude of a left-handed body in a right-handed world.
    HandednessMismatch,
    /// A look-at direction is parallel to the up vector, so the attitude's roll is unknown.
    ParallelUp,
    /// A frame graph already has a frame of this name.
    DuplicateFrame,
    /// A frame graph has no frame of this name.
    UnknownFrame,
    /// Connecting two frames would close a loop in the frame tree.
    FrameCycle,
    /// A frame to be attached below a parent already has one.
    FrameHasParent,
    /// Two frames of a frame graph lie in different trees: no chain of transforms joins them.
    DisconnectedFrames,
    /// A frame needed an axis convention (to rename its axes) and has none.
    MissingAxes,
    /// The rotation is a half turn (angle pi), where the Gibbs vector `axis tan(theta/2)` is
    /// infinite (or it is so close to one that the vector overflows).
    HalfTurn,
    /// Two vectors that must span a plane (the two columns of a 6D representation) are zero or
    /// parallel to within the tolerance, so the second axis is undefined.
    ParallelVectors,
    /// More than one weight of a vector alignment is infinite (at most one pair can be aligned
    /// exactly, as scipy's primary vector).
    MultipleInfiniteWeights,
    /// The sensitivity matrix of a vector alignment is undefined: one vector pair, an
    /// infinite weight (a primary vector), or data whose rotation is not unique.
    NoSensitivity,
    /// Two consecutive Davenport axes are not perpendicular: `|e1 . e2|` or `|e2 . e3|`
    /// exceeds 1e-7 (after normalisation). A zero axis is [`Error::ZeroNorm`].
    NotPerpendicular {
        /// The largest `|e_i . e_(i+1)|` found.
        dot: f64,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite => f.write_str("input is NaN or infinite"),
            Error::ZeroNorm => f.write_str("input has zero norm"),
            Error::ZeroAxis => f.write_str("axis is zero but the angle is not"),
            Error::Singular => f.write_str("matrix is singular"),
            Error::Projective => {
                f.write_str("matrix is projective (bottom row is not [0, 0, 0, 1])")
            }
            Error::PointAtInfinity => f.write_str("point is at infinity (w = 0)"),
            Error::NotOrthonormal { deviation } => write!(
                f,
                "matrix is not orthonormal (max |R^T R - I| = {deviation:.3e})"
            ),
            Error::Reflection => f.write_str("matrix is a reflection (determinant -1)"),
            Error::InvalidEulerSequence => f.write_str(
                "invalid Euler sequence (three axes x/y/z, all lower or all upper case, \
                 no axis twice in a row)",
            ),
            Error::EmptyTrack => f.write_str("no keyframes"),
            Error::LengthMismatch => f.write_str("lists of different lengths"),
            Error::DuplicateTime { index } => {
                write!(f, "keyframe {index} has the same time as the one before")
            }
            Error::UnsortedTimes { index } => {
                write!(
                    f,
                    "keyframe {index} is earlier than the one before (times must increase)"
                )
            }
            Error::OutOfRange { t, start, end } => {
                write!(
                    f,
                    "time {t} is outside the keyframes' range [{start}, {end}]"
                )
            }
            Error::EmptyInput => f.write_str("no input to estimate from"),
            Error::NegativeWeight { index } => write!(f, "weight {index} is negative"),
            Error::ZeroWeights => f.write_str("all weights are zero"),
            Error::InvalidAxisCode => f.write_str(
                "invalid axis code (three letters from R L U D F B or from E W N S U D, one of \
                 each pair, or an alias such as ros, opencv, unity)",
            ),
            Error::AlphabetMismatch => f.write_str(
                "cannot convert between a world code (E W N S U D) and a body code \
                 (R L U D F B): that needs a heading",
            ),
            Error::HandednessMismatch => {
                f.write_str("the frames have opposite handedness, so no rotation relates them")
            }
            Error::ParallelUp => f.write_str("the look direction is parallel to up"),
            Error::DuplicateFrame => f.write_str("a frame of this name already exists"),
            Error::UnknownFrame => f.write_str("no frame of this name"),
            Error::FrameCycle => f.write_str("connecting these frames would close a loop"),
            Error::FrameHasParent => f.write_str("the frame already has a parent"),
            Error::DisconnectedFrames => {
                f.write_str("the frames are in different trees (no path joins them)")
            }
            Error::MissingAxes => f.write_str("the frame has no axis convention"),
            Error::MultipleInfiniteWeights => f.write_str("more than one weight is infinite"),
            Error::NoSensitivity => f.write_str(
                "sensitivity matrix undefined (one vector pair, a primary vector, or a \
                 non-unique rotation)",
            ),
            Error::HalfTurn => {
                f.write_str("rotation is a half turn (the Gibbs vector is infinite)")
            }
            Error::ParallelVectors => {
                f.write_str("the two vectors are zero or parallel (they span no plane)")
            }
            Error::NotPerpendicular { dot } => write!(
                f,
                "consecutive axes are not perpendicular (|e_i . e_i+1| = {dot:.3e} > 1e-7)"
            ),
        }
    }
}

impl core::error::Error for Error {}
