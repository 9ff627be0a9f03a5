//! The measurement: for every conversion, input set and library, the worst error over the set.
//!
//! The error of one conversion of one input is [`reference::max_abs_diff`] between the
//! double-double matrix of the rotation the output represents and the double-double reference
//! matrix of the input (see [`reference`](mod@crate::reference) for both). A NaN or infinite output counts as an
//! infinite error.

use core::fmt::Debug;

use versor::EulerConvention;

use crate::dd::Dd;
use crate::inputs::{self, LockSet, Rotations};
use crate::libraries::{Library, Mat33, Quat4, Vec3a};
use crate::precision::Precision;
use crate::reference::{self, DdMat};
use crate::rng::SplitMix64;

/// The worst error of one library on one input set, and the input that gave it.
#[derive(Clone, Debug, PartialEq)]
pub struct Worst {
    /// The largest error (infinite for a NaN or infinite output).
    pub error: f64,
    /// The input, as Rust's `Debug` prints it (shortest round-trip decimals, so exact).
    pub input: String,
}

/// One row of a table: a label and one cell per (input set, library), set-major.
///
/// A `None` cell is a conversion the library does not offer.
#[derive(Clone, Debug)]
pub struct Row {
    /// The conversion (or Euler convention) measured.
    pub label: String,
    /// `cells[set * libraries + library]`.
    pub cells: Vec<Option<Worst>>,
}

/// One table of results.
#[derive(Clone, Debug)]
pub struct Table {
    /// The heading.
    pub title: String,
    /// What the rows are and what the libraries call, printed under the heading.
    pub note: String,
    /// The names of the input sets, in column order.
    pub sets: Vec<&'static str>,
    /// The names of the libraries, in column order within each set.
    pub libraries: Vec<&'static str>,
    /// The rows.
    pub rows: Vec<Row>,
}

impl Table {
    /// The cell of `row` for input set `set` and library `library` (indices).
    pub fn cell<'r>(&self, row: &'r Row, set: usize, library: usize) -> Option<&'r Worst> {
        row.cells[set * self.libraries.len() + library].as_ref()
    }
}

/// Inputs of one kind, in the measured precision, with the reference matrix of each.
#[derive(Clone, Debug)]
pub struct Prepared<I> {
    /// The inputs as passed to the libraries.
    pub inputs: Vec<I>,
    /// The reference rotation of each input.
    pub refs: Vec<DdMat>,
}

fn widen<T: Precision, const N: usize>(a: [T; N]) -> [Dd; N] {
    a.map(|x| Dd::new(x.widen()))
}

/// Quaternion inputs: each rounded to `T`; reference the matrix of the rounded `q / |q|`.
pub fn prepare_quats<T: Precision>(quats: &[[f64; 4]]) -> Prepared<Quat4<T>> {
    let inputs: Vec<Quat4<T>> = quats.iter().map(|q| q.map(T::round_from_f64)).collect();
    let refs = inputs
        .iter()
        .map(|&q| reference::mat_from_quat(&widen(q)))
        .collect();
    Prepared { inputs, refs }
}

/// Matrix inputs: each exact rotation rounded to `T`; reference the exact rotation.
pub fn prepare_mats<T: Precision>(mats: &[DdMat]) -> Prepared<Mat33<T>> {
    let inputs = mats
        .iter()
        .map(|m| reference::mat_to_f64(m).map(|row| row.map(T::round_from_f64)))
        .collect();
    Prepared {
        inputs,
        refs: mats.to_vec(),
    }
}

/// Rotation-vector inputs, rounded to `T`; reference by Rodrigues' formula.
pub fn prepare_rotvecs<T: Precision>(rotvecs: &[[f64; 3]]) -> Prepared<Vec3a<T>> {
    let inputs: Vec<Vec3a<T>> = rotvecs.iter().map(|r| r.map(T::round_from_f64)).collect();
    let refs = inputs
        .iter()
        .map(|&r| reference::mat_from_rotvec(widen(r)))
        .collect();
    Prepared { inputs, refs }
}

/// Axis-angle inputs, rounded to `T`; reference by Rodrigues' formula (axis normalised in
/// double-double).
pub fn prepare_axis_angles<T: Precision>(pairs: &[([f64; 3], f64)]) -> Prepared<(Vec3a<T>, T)> {
    let inputs: Vec<(Vec3a<T>, T)> = pairs
        .iter()
        .map(|(a, t)| (a.map(T::round_from_f64), T::round_from_f64(*t)))
        .collect();
    let refs = inputs
        .iter()
        .map(|&(a, t)| reference::mat_from_axis_angle(widen(a), Dd::new(t.widen())))
        .collect();
    Prepared { inputs, refs }
}

/// Euler-angle inputs in `convention`, rounded to `T`; reference the product of elementary
/// rotations.
pub fn prepare_euler<T: Precision>(
    convention: EulerConvention,
    angles: &[[f64; 3]],
) -> Prepared<Vec3a<T>> {
    let inputs: Vec<Vec3a<T>> = angles.iter().map(|a| a.map(T::round_from_f64)).collect();
    let refs = inputs
        .iter()
        .map(|&a| reference::mat_from_euler(convention, widen(a)))
        .collect();
    Prepared { inputs, refs }
}

/// The rotation a quaternion output represents (`q / |q|`).
pub fn from_quat<T: Precision>(q: Quat4<T>) -> DdMat {
    reference::mat_from_quat(&widen(q))
}

/// The rotation a matrix output represents: the matrix itself.
pub fn from_mat<T: Precision>(m: Mat33<T>) -> DdMat {
    m.map(widen)
}

/// The rotation an Euler-angle output represents.
pub fn from_euler<T: Precision>(convention: EulerConvention, a: Vec3a<T>) -> DdMat {
    reference::mat_from_euler(convention, widen(a))
}

/// The rotation a rotation-vector output represents.
pub fn from_rotvec<T: Precision>(r: Vec3a<T>) -> DdMat {
    reference::mat_from_rotvec(widen(r))
}

/// The rotation an axis-angle output represents (the axis normalised).
pub fn from_axis_angle<T: Precision>((axis, angle): (Vec3a<T>, T)) -> DdMat {
    reference::mat_from_axis_angle(widen(axis), Dd::new(angle.widen()))
}

/// The worst error of `convert` over `set`; `None` if it returns `None` (not offered).
pub fn worst<I: Debug>(set: &Prepared<I>, convert: impl Fn(&I) -> Option<DdMat>) -> Option<Worst> {
    let mut worst: Option<Worst> = None;
    for (input, r) in set.inputs.iter().zip(&set.refs) {
        let out = convert(input)?;
        let mut e = reference::max_abs_diff(&out, r);
        if e.is_nan() {
            e = f64::INFINITY;
        }
        let larger = match &worst {
            None => true,
            Some(w) => e > w.error,
        };
        if larger {
            worst = Some(Worst {
                error: e,
                input: format!("{input:?}"),
            });
        }
    }
    worst
}

/// A row: `convert` for every library over every set.
pub fn row<T, I: Debug>(
    label: impl Into<String>,
    libraries: &[&dyn Library<T>],
    sets: &[&Prepared<I>],
    convert: impl Fn(&dyn Library<T>, &I) -> Option<DdMat>,
) -> Row {
    let mut cells = Vec::new();
    for set in sets {
        for &lib in libraries {
            cells.push(worst(set, |input| convert(lib, input)));
        }
    }
    Row {
        label: label.into(),
        cells,
    }
}

/// All inputs in `f64`, generated once from [`inputs::SEED`].
#[derive(Clone, Debug)]
pub struct InputSets {
    /// The random rotations.
    pub random: Rotations,
    /// The special rotations.
    pub special: Rotations,
    /// The special Euler triples (the same for every convention).
    pub special_euler: Vec<[f64; 3]>,
    /// Per convention ([`EulerConvention::ALL`] order): random Euler angles.
    pub random_euler: Vec<Vec<[f64; 3]>>,
    /// Per convention: the gimbal-lock set.
    pub lock: Vec<LockSet>,
}

impl InputSets {
    /// Generates every input set.
    pub fn generate() -> Self {
        let mut rng = SplitMix64::new(inputs::SEED);
        let random = inputs::random_rotations(&mut rng);
        let special = inputs::special_rotations(&mut rng);
        let mut random_euler = Vec::new();
        let mut lock = Vec::new();
        for c in EulerConvention::ALL {
            random_euler.push(inputs::random_euler_angles(c, &mut rng));
            lock.push(inputs::lock_set(c, &mut rng));
        }
        Self {
            random,
            special,
            special_euler: inputs::special_euler_angles(),
            random_euler,
            lock,
        }
    }
}

/// Names of the two general input sets.
pub const GENERAL_SETS: [&str; 2] = ["random", "special"];
/// Names of the three Euler input sets.
pub const EULER_SETS: [&str; 3] = ["random", "special", "lock"];

/// Measures every conversion in precision `T` for `libraries`; returns the tables.
pub fn measure<T: Precision>(sets: &InputSets, libraries: &[&dyn Library<T>]) -> Vec<Table> {
    let names: Vec<&'static str> = libraries.iter().map(|l| l.name()).collect();
    let mut tables = vec![general_table(sets, libraries, &names)];
    tables.extend(euler_tables(sets, libraries, &names));
    tables.push(representations_table(sets, libraries, &names));
    tables
}

fn general_table<T: Precision>(
    sets: &InputSets,
    libs: &[&dyn Library<T>],
    names: &[&'static str],
) -> Table {
    let quats = [
        &prepare_quats::<T>(&sets.random.quats),
        &prepare_quats::<T>(&sets.special.quats),
    ];
    let mats = [
        &prepare_mats::<T>(&sets.random.mats),
        &prepare_mats::<T>(&sets.special.mats),
    ];
    let rotvecs = [
        &prepare_rotvecs::<T>(&sets.random.rotvecs),
        &prepare_rotvecs::<T>(&sets.special.rotvecs),
    ];
    let pairs = [
        &prepare_axis_angles::<T>(&sets.random.axis_angles),
        &prepare_axis_angles::<T>(&sets.special.axis_angles),
    ];
    let rows = vec![
        row("quat -> matrix", libs, &quats, |l, q| {
            l.quat_to_matrix(*q).map(from_mat)
        }),
        row("matrix -> quat", libs, &mats, |l, m| {
            l.matrix_to_quat(*m).map(from_quat)
        }),
        row("rotation vector -> quat", libs, &rotvecs, |l, r| {
            l.rotvec_to_quat(*r).map(from_quat)
        }),
        row("quat -> rotation vector", libs, &quats, |l, q| {
            l.quat_to_rotvec(*q).map(from_rotvec)
        }),
        row("rotation vector -> matrix", libs, &rotvecs, |l, r| {
            l.rotvec_to_matrix(*r).map(from_mat)
        }),
        row("matrix -> rotation vector", libs, &mats, |l, m| {
            l.matrix_to_rotvec(*m).map(from_rotvec)
        }),
        row("axis-angle -> quat", libs, &pairs, |l, (a, t)| {
            l.axis_angle_to_quat(*a, *t).map(from_quat)
        }),
        row("quat -> axis-angle", libs, &quats, |l, q| {
            l.quat_to_axis_angle(*q).map(from_axis_angle)
        }),
        row("axis-angle -> matrix", libs, &pairs, |l, (a, t)| {
            l.axis_angle_to_matrix(*a, *t).map(from_mat)
        }),
        row("matrix -> axis-angle", libs, &mats, |l, m| {
            l.matrix_to_axis_angle(*m).map(from_axis_angle)
        }),
        row("quat -> matrix -> quat", libs, &quats, |l, q| {
            l.quat_to_matrix(*q)
                .and_then(|m| l.matrix_to_quat(m))
                .map(from_quat)
        }),
        row("quat -> rotation vector -> quat", libs, &quats, |l, q| {
            l.quat_to_rotvec(*q)
                .and_then(|r| l.rotvec_to_quat(r))
                .map(from_quat)
        }),
        row("quat -> axis-angle -> quat", libs, &quats, |l, q| {
            l.quat_to_axis_angle(*q)
                .and_then(|(a, t)| l.axis_angle_to_quat(a, t))
                .map(from_quat)
        }),
    ];
    Table {
        title: format!(
            "Quaternion, matrix, rotation vector, axis-angle ({})",
            T::NAME
        ),
        note: String::new(),
        sets: GENERAL_SETS.to_vec(),
        libraries: names.to_vec(),
        rows,
    }
}

/// The per-convention inputs of one convention in precision `T`.
struct EulerPrepared<T> {
    angles: [Prepared<Vec3a<T>>; 3],
    lock_quats: Prepared<Quat4<T>>,
    lock_mats: Prepared<Mat33<T>>,
}

fn euler_tables<T: Precision>(
    sets: &InputSets,
    libs: &[&dyn Library<T>],
    names: &[&'static str],
) -> Vec<Table> {
    let random_quats = prepare_quats::<T>(&sets.random.quats);
    let special_quats = prepare_quats::<T>(&sets.special.quats);
    let random_mats = prepare_mats::<T>(&sets.random.mats);
    let special_mats = prepare_mats::<T>(&sets.special.mats);
    let mut rows: [Vec<Row>; 5] = Default::default();
    let mut alt_rows = Vec::new();
    for (n, c) in EulerConvention::ALL.into_iter().enumerate() {
        let p = EulerPrepared::<T> {
            angles: [
                prepare_euler(c, &sets.random_euler[n]),
                prepare_euler(c, &sets.special_euler),
                prepare_euler(c, &sets.lock[n].angles),
            ],
            lock_quats: prepare_quats(&sets.lock[n].quats),
            lock_mats: prepare_mats(&sets.lock[n].mats),
        };
        let angles = [&p.angles[0], &p.angles[1], &p.angles[2]];
        let quats = [&random_quats, &special_quats, &p.lock_quats];
        let mats = [&random_mats, &special_mats, &p.lock_mats];
        let label = c.name();
        rows[0].push(row(label, libs, &angles, |l, a| {
            l.euler_to_quat(c, *a).map(from_quat)
        }));
        rows[1].push(row(label, libs, &angles, |l, a| {
            l.euler_to_matrix(c, *a).map(from_mat)
        }));
        rows[2].push(row(label, libs, &quats, |l, q| {
            l.quat_to_euler(c, *q).map(|a| from_euler(c, a))
        }));
        rows[3].push(row(label, libs, &mats, |l, m| {
            l.matrix_to_euler(c, *m).map(|a| from_euler(c, a))
        }));
        rows[4].push(row(label, libs, &quats, |l, q| {
            l.quat_to_euler(c, *q)
                .and_then(|a| l.euler_to_quat(c, a))
                .map(from_quat)
        }));
        let alt = row(format!("{label} (alt)"), libs, &mats, |l, m| {
            l.matrix_to_euler_alt(c, *m).map(|a| from_euler(c, a))
        });
        if alt.cells.iter().any(Option::is_some) {
            alt_rows.push(alt);
        }
    }
    rows[3].extend(alt_rows);
    let titles = [
        "Euler angles -> quat",
        "Euler angles -> matrix",
        "quat -> Euler angles",
        "matrix -> Euler angles",
        "quat -> Euler angles -> quat",
    ];
    titles
        .into_iter()
        .zip(rows)
        .map(|(title, rows)| Table {
            note: if title == "matrix -> Euler angles" {
                "Rows `(alt)`: nalgebra's roll-pitch-yaw `Rotation3::euler_angles()`; the other \
                 nalgebra cells are `Rotation3::euler_angles_ordered`."
                    .to_string()
            } else {
                String::new()
            },
            title: format!("{title} ({})", T::NAME),
            sets: EULER_SETS.to_vec(),
            libraries: names.to_vec(),
            rows,
        })
        .collect()
}

/// The canonical MRP `v / (1 + w)` (`w >= 0`) of each quaternion, computed here in `f64`,
/// rounded to `T`; reference the double-double matrix of the rounded parameters.
pub fn prepare_mrps<T: Precision>(quats: &[[f64; 4]]) -> Prepared<Vec3a<T>> {
    let inputs: Vec<Vec3a<T>> = quats
        .iter()
        .map(|q| {
            let s = if q[3] < 0.0 { -1.0 } else { 1.0 };
            let k = s / (1.0 + s * q[3]);
            [q[0] * k, q[1] * k, q[2] * k].map(T::round_from_f64)
        })
        .collect();
    let refs = inputs
        .iter()
        .map(|&p| reference::mat_from_mrp(widen(p)))
        .collect();
    Prepared { inputs, refs }
}

/// The Gibbs vector `v / w` of each quaternion with `w != 0`, computed here in `f64`, rounded
/// to `T` (those that overflow in `T` are left out); reference the matrix of `(g, 1)`.
pub fn prepare_gibbs<T: Precision>(quats: &[[f64; 4]]) -> Prepared<Vec3a<T>> {
    let inputs: Vec<Vec3a<T>> = quats
        .iter()
        .filter(|q| q[3] != 0.0)
        .map(|q| [q[0] / q[3], q[1] / q[3], q[2] / q[3]].map(T::round_from_f64))
        .filter(|g| g.iter().all(|x| x.is_finite()))
        .collect();
    let refs = inputs
        .iter()
        .map(|&g| reference::mat_from_gibbs(widen(g)))
        .collect();
    Prepared { inputs, refs }
}

/// The first two columns of each exact rotation, rounded to `T`; reference their
/// double-double Gram-Schmidt.
pub fn prepare_6d<T: Precision>(mats: &[DdMat]) -> Prepared<[T; 6]> {
    let inputs: Vec<[T; 6]> = mats
        .iter()
        .map(|m| {
            let m = reference::mat_to_f64(m);
            [m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1]].map(T::round_from_f64)
        })
        .collect();
    let refs = inputs
        .iter()
        .map(|&v| reference::mat_from_6d(widen(v)))
        .collect();
    Prepared { inputs, refs }
}

/// The Davenport axis sets measured: a tilted third axis (extrinsic) and a skewed first axis
/// (intrinsic), in `f64`.
pub const DAVENPORT_AXES: [(&str, [[f64; 3]; 3], bool); 2] = [
    (
        "x, y, (x + z)/sqrt 2, extrinsic",
        [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [
                core::f64::consts::FRAC_1_SQRT_2,
                0.0,
                core::f64::consts::FRAC_1_SQRT_2,
            ],
        ],
        true,
    ),
    (
        "(0.6, 0, -0.8), y, z, intrinsic",
        [[0.6, 0.0, -0.8], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        false,
    ),
];

fn davenport_ref<T: Precision>(axes: [[f64; 3]; 3], extrinsic: bool, a: Vec3a<T>) -> DdMat {
    reference::mat_from_davenport(axes.map(|e| e.map(Dd::new)), extrinsic, widen(a))
}

/// Davenport angle inputs (the rotation vectors' components, in `[-pi, pi]`, as angle triples)
/// rounded to `T`; reference the product of the three axis rotations.
fn prepare_davenport<T: Precision>(
    triples: &[[f64; 3]],
    axes: [[f64; 3]; 3],
    extrinsic: bool,
) -> Prepared<Vec3a<T>> {
    let inputs: Vec<Vec3a<T>> = triples.iter().map(|a| a.map(T::round_from_f64)).collect();
    let refs = inputs
        .iter()
        .map(|&a| davenport_ref(axes, extrinsic, a))
        .collect();
    Prepared { inputs, refs }
}

fn representations_table<T: Precision>(
    sets: &InputSets,
    libs: &[&dyn Library<T>],
    names: &[&'static str],
) -> Table {
    let quats = [
        &prepare_quats::<T>(&sets.random.quats),
        &prepare_quats::<T>(&sets.special.quats),
    ];
    let mrps = [
        &prepare_mrps::<T>(&sets.random.quats),
        &prepare_mrps::<T>(&sets.special.quats),
    ];
    let gibbs = [
        &prepare_gibbs::<T>(&sets.random.quats),
        &prepare_gibbs::<T>(&sets.special.quats),
    ];
    // The Gibbs vector of an exact half turn is a named error (`Error::HalfTurn`), not an
    // inaccuracy: those inputs are left out of quat -> Gibbs.
    let not_half_turn =
        |qs: &[[f64; 4]]| -> Vec<[f64; 4]> { qs.iter().filter(|q| q[3] != 0.0).copied().collect() };
    let gibbs_quats = [
        &prepare_quats::<T>(&not_half_turn(&sets.random.quats)),
        &prepare_quats::<T>(&not_half_turn(&sets.special.quats)),
    ];
    let six = [
        &prepare_6d::<T>(&sets.random.mats),
        &prepare_6d::<T>(&sets.special.mats),
    ];
    let mut rows = vec![
        row("quat -> MRP", libs, &quats, |l, q| {
            l.quat_to_mrp(*q).map(|p| reference::mat_from_mrp(widen(p)))
        }),
        row("MRP -> quat", libs, &mrps, |l, p| {
            l.mrp_to_quat(*p).map(from_quat)
        }),
        row("quat -> MRP -> quat", libs, &quats, |l, q| {
            l.quat_to_mrp(*q)
                .and_then(|p| l.mrp_to_quat(p))
                .map(from_quat)
        }),
        row("quat -> Gibbs", libs, &gibbs_quats, |l, q| {
            l.quat_to_gibbs(*q)
                .map(|g| reference::mat_from_gibbs(widen(g)))
        }),
        row("Gibbs -> quat", libs, &gibbs, |l, g| {
            l.gibbs_to_quat(*g).map(from_quat)
        }),
        row("6D -> matrix", libs, &six, |l, v| {
            l.six_d_to_matrix(*v).map(from_mat)
        }),
    ];
    for (label, axes, extrinsic) in DAVENPORT_AXES {
        let axes_t = axes.map(|e| e.map(T::round_from_f64));
        let triples = [
            &prepare_davenport::<T>(&sets.random.rotvecs, axes, extrinsic),
            &prepare_davenport::<T>(&sets.special.rotvecs, axes, extrinsic),
        ];
        rows.push(row(
            format!("Davenport ({label}) -> quat"),
            libs,
            &triples,
            |l, a| l.davenport_to_quat(axes_t, extrinsic, *a).map(from_quat),
        ));
        rows.push(row(
            format!("quat -> Davenport ({label})"),
            libs,
            &quats,
            |l, q| {
                l.quat_to_davenport(axes_t, extrinsic, *q)
                    .map(|a| davenport_ref(axes, extrinsic, a))
            },
        ));
    }
    Table {
        title: format!("MRP, Gibbs vector, 6D, Davenport angles ({})", T::NAME),
        note: "Issue 16's representations. Inputs: the general sets' quaternions; MRPs \
               (`v / (1 + w)`, `w >= 0`) and Gibbs vectors (`v / w`) computed from them in `f64` (quat -> Gibbs leaves out the exact \
               half turns, `w = 0`, where versor returns `Error::HalfTurn`); \
               the exact matrices' first two columns for 6D; the rotation vectors' components as \
               Davenport angle triples. References: the double-double matrix of the input \
               (quaternion `(2p, 1 - |p|^2)`, `(g, 1)`, Gram-Schmidt, the product of the three \
               axis rotations). glam and nalgebra have none of these conversions."
            .to_string(),
        sets: GENERAL_SETS.to_vec(),
        libraries: names.to_vec(),
        rows,
    }
}
