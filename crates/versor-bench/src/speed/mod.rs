//! Speed comparisons: versor beside glam, nalgebra, cgmath and ultraviolet, on the operations
//! of mathbench-rs ([`single`]) and on batches of points and rotations ([`batch`]).
//!
//! Every measurement is a [`Kernel`]: a closure that runs one *batch* (a fixed number of
//! operations over arrays of random inputs, made once by [`inputs`]) as often as asked. A
//! [`Case`] is one operation in one precision with one kernel per library. The same kernels
//! are timed by the criterion benchmarks (`cargo bench -p versor-bench`) and by the report
//! (`cargo run --release -p versor-bench --bin bench-report`), which interleaves them
//! ([`harness`]) and writes `BENCHMARKS.md` ([`markdown`]).

pub mod batch;
pub mod harness;
pub mod inputs;
pub mod markdown;
pub mod single;

use std::hint::black_box;

/// The libraries compared, in the order of the tables.
pub const LIBRARIES: [&str; 5] = ["versor", "glam", "nalgebra", "cgmath", "ultraviolet"];

/// The number of operations in one batch of a single-value case: enough that the loop and
/// timer overheads vanish, few enough that every input and output array stays in the L1 or
/// L2 cache (256 `f64` 4x4 matrices are 32 KiB).
pub const BATCH: usize = 256;

/// One library's way of doing one case: runs `reps` batches of [`ops`](Self::ops) operations.
pub struct Kernel {
    /// The library's name (one of [`LIBRARIES`], or a reference such as `copy`).
    pub library: &'static str,
    /// The function called, for the notes (`Quat * Vec3`).
    pub function: &'static str,
    /// Operations per batch.
    pub ops: u64,
    /// Runs the given number of batches.
    pub run: Box<dyn FnMut(u64)>,
}

impl Kernel {
    /// A kernel from its parts.
    pub fn new(
        library: &'static str,
        function: &'static str,
        ops: u64,
        run: impl FnMut(u64) + 'static,
    ) -> Self {
        Self {
            library,
            function,
            ops,
            run: Box::new(run),
        }
    }
}

/// One operation in one precision, timed for every library that offers it.
pub struct Case {
    /// The section of the report (`single`, `batch`).
    pub group: &'static str,
    /// The operation (`quat * vec3`).
    pub name: &'static str,
    /// `f32` or `f64`.
    pub precision: &'static str,
    /// A short note printed under the table (which convention, which size).
    pub note: &'static str,
    /// One kernel per library; libraries without the operation are absent.
    pub kernels: Vec<Kernel>,
}

impl Case {
    /// The case's identifier, `group/name/precision`, used by `--filter` and criterion.
    pub fn id(&self) -> String {
        format!("{}/{}/{}", self.group, self.name, self.precision)
    }
}

/// A kernel applying `f` to each element of `a`, writing `out`, [`BATCH`] times per batch.
///
/// The index goes through [`black_box`] so that the compiler neither vectorises across
/// elements (each call is timed as a single-value call in a loop) nor hoists work out of the
/// loop; the masked index needs no bounds check. Inputs and outputs live in memory, as they do
/// in a program.
pub fn unary<A, R, F>(library: &'static str, function: &'static str, a: Vec<A>, f: F) -> Kernel
where
    A: Copy + 'static,
    R: Copy + 'static,
    F: Fn(A) -> R + 'static,
{
    let a: Box<[A; BATCH]> = a.into_boxed_slice().try_into().ok().expect("BATCH inputs");
    let mut out: Box<[R; BATCH]> = Box::new([f(a[0]); BATCH]);
    Kernel::new(library, function, BATCH as u64, move |reps| {
        for _ in 0..reps {
            for i in 0..BATCH {
                let i = black_box(i) & (BATCH - 1);
                out[i] = f(a[i]);
            }
        }
        black_box(&mut out);
    })
}

/// [`unary`] for a function of two arguments.
pub fn binary<A, B, R, F>(
    library: &'static str,
    function: &'static str,
    a: Vec<A>,
    b: Vec<B>,
    f: F,
) -> Kernel
where
    A: Copy + 'static,
    B: Copy + 'static,
    R: Copy + 'static,
    F: Fn(A, B) -> R + 'static,
{
    let a: Box<[A; BATCH]> = a.into_boxed_slice().try_into().ok().expect("BATCH inputs");
    let b: Box<[B; BATCH]> = b.into_boxed_slice().try_into().ok().expect("BATCH inputs");
    let mut out: Box<[R; BATCH]> = Box::new([f(a[0], b[0]); BATCH]);
    Kernel::new(library, function, BATCH as u64, move |reps| {
        for _ in 0..reps {
            for i in 0..BATCH {
                let i = black_box(i) & (BATCH - 1);
                out[i] = f(a[i], b[i]);
            }
        }
        black_box(&mut out);
    })
}

/// [`unary`] for a function of three arguments.
pub fn ternary<A, B, C, R, F>(
    library: &'static str,
    function: &'static str,
    a: Vec<A>,
    b: Vec<B>,
    c: Vec<C>,
    f: F,
) -> Kernel
where
    A: Copy + 'static,
    B: Copy + 'static,
    C: Copy + 'static,
    R: Copy + 'static,
    F: Fn(A, B, C) -> R + 'static,
{
    let a: Box<[A; BATCH]> = a.into_boxed_slice().try_into().ok().expect("BATCH inputs");
    let b: Box<[B; BATCH]> = b.into_boxed_slice().try_into().ok().expect("BATCH inputs");
    let c: Box<[C; BATCH]> = c.into_boxed_slice().try_into().ok().expect("BATCH inputs");
    let mut out: Box<[R; BATCH]> = Box::new([f(a[0], b[0], c[0]); BATCH]);
    Kernel::new(library, function, BATCH as u64, move |reps| {
        for _ in 0..reps {
            for i in 0..BATCH {
                let i = black_box(i) & (BATCH - 1);
                out[i] = f(a[i], b[i], c[i]);
            }
        }
        black_box(&mut out);
    })
}
