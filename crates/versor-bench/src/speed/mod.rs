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

/// [`BATCH`] values of `T` on the heap, placed so that the first one starts at a chosen
/// address modulo 4096 bytes (to within one element).
///
/// The kernels put their inputs at residue 0 and their output at 2048. Otherwise the
/// allocator decides where the arrays fall relative to each other, and when a load of `a[i]`
/// has the same low 12 address bits as a recent store to `out[j]`, the CPU takes the load for
/// a possible store-to-load dependency and waits ("4K aliasing"): one full run timed
/// versor's `f32` quaternion product at 8.1 ns against 4.0 in every filtered run, with the
/// same 31 instructions. With the arrays 2048 bytes apart, such a pair is at least 2048 bytes
/// of output (16 iterations for the largest element, a 128-byte `f64` 4x4 matrix) back,
/// long out of the store buffer, for every library alike.
pub struct Placed<T> {
    buf: Vec<T>,
    start: usize,
}

impl<T: Copy> Placed<T> {
    /// Copies `values` (exactly [`BATCH`] of them) to a buffer whose element `start` is
    /// nearest to `residue` modulo 4096 bytes.
    ///
    /// # Panics
    /// If `values` does not hold [`BATCH`] values (a bug in a case's construction).
    pub fn new(values: &[T], residue: usize) -> Self {
        assert_eq!(values.len(), BATCH, "BATCH inputs");
        let size = core::mem::size_of::<T>().max(1);
        let spare = 4096 / size + 1;
        let mut buf: Vec<T> = Vec::with_capacity(BATCH + spare);
        let base = buf.as_ptr() as usize;
        let off = |k: usize| (base + k * size + 4096 - residue % 4096) % 4096;
        let start = (0..spare)
            .min_by_key(|&k| off(k).min(4096 - off(k)))
            .unwrap_or(0);
        buf.extend(core::iter::repeat_n(values[0], start));
        buf.extend_from_slice(values);
        debug_assert_eq!(buf.as_ptr() as usize, base, "no reallocation");
        Self { buf, start }
    }

    /// The values.
    pub fn array(&self) -> &[T; BATCH] {
        self.buf[self.start..].try_into().expect("BATCH values")
    }

    /// The values, for writing.
    pub fn array_mut(&mut self) -> &mut [T; BATCH] {
        (&mut self.buf[self.start..])
            .try_into()
            .expect("BATCH values")
    }
}

/// Where the kernels' inputs start, modulo 4096 bytes (see [`Placed`]).
const INPUTS_AT: usize = 0;
/// Where the kernels' outputs start, modulo 4096 bytes (see [`Placed`]).
const OUTPUT_AT: usize = 2048;

/// A kernel applying `f` to each element of `a`, writing `out`, [`BATCH`] times per batch.
///
/// The index goes through [`black_box`] so that the compiler neither vectorises across
/// elements (each call is timed as a single-value call in a loop) nor hoists work out of the
/// loop; the masked index needs no bounds check. Inputs and outputs live in memory, as they do
/// in a program, placed 2048 bytes apart modulo 4096 ([`Placed`]).
pub fn unary<A, R, F>(library: &'static str, function: &'static str, a: Vec<A>, f: F) -> Kernel
where
    A: Copy + 'static,
    R: Copy + 'static,
    F: Fn(A) -> R + 'static,
{
    let a = Placed::new(&a, INPUTS_AT);
    let mut out = Placed::new(&[f(a.array()[0]); BATCH], OUTPUT_AT);
    Kernel::new(library, function, BATCH as u64, move |reps| {
        let (a, out) = (a.array(), out.array_mut());
        for _ in 0..reps {
            for i in 0..BATCH {
                let i = black_box(i) & (BATCH - 1);
                out[i] = f(a[i]);
            }
        }
        black_box(out);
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
    let (a, b) = (Placed::new(&a, INPUTS_AT), Placed::new(&b, INPUTS_AT));
    let mut out = Placed::new(&[f(a.array()[0], b.array()[0]); BATCH], OUTPUT_AT);
    Kernel::new(library, function, BATCH as u64, move |reps| {
        let (a, b, out) = (a.array(), b.array(), out.array_mut());
        for _ in 0..reps {
            for i in 0..BATCH {
                let i = black_box(i) & (BATCH - 1);
                out[i] = f(a[i], b[i]);
            }
        }
        black_box(out);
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
    let (a, b, c) = (
        Placed::new(&a, INPUTS_AT),
        Placed::new(&b, INPUTS_AT),
        Placed::new(&c, INPUTS_AT),
    );
    let first = f(a.array()[0], b.array()[0], c.array()[0]);
    let mut out = Placed::new(&[first; BATCH], OUTPUT_AT);
    Kernel::new(library, function, BATCH as u64, move |reps| {
        let (a, b, c, out) = (a.array(), b.array(), c.array(), out.array_mut());
        for _ in 0..reps {
            for i in 0..BATCH {
                let i = black_box(i) & (BATCH - 1);
                out[i] = f(a[i], b[i], c[i]);
            }
        }
        black_box(out);
    })
}
