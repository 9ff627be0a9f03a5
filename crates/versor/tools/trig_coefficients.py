#!/usr/bin/env python3
"""Generates `crates/versor/src/kernels/trig/coefficients.rs`: the coefficients and constants
of versor's polynomial atan2 and sin kernels (`kernels/trig/mod.rs`).

Run from anywhere (Python 3.11, mpmath 1.3.0 as pinned in `requirements.txt` beside this
file, its only dependency):

    python3 crates/versor/tools/trig_coefficients.py          # rewrites coefficients.rs
    python3 crates/versor/tools/trig_coefficients.py --check  # exits 1 if it differs

The file holds each table with the error of its polynomial (coefficients rounded to `f64`,
evaluated exactly) on a dense grid. CI runs `--check`, so the committed table is always the
one this script computes.

Method. The kernels have the forms (Muller, "Elementary Functions: Algorithms and
Implementation", 3rd ed. 2016, ch. 3 and 11; the same splits as Cody & Waite, "Software Manual
for the Elementary Functions", 1980):

    atan(u) = u + u z Q(z),         z = u^2, |u| <= U_MAX (after the reduction in kernels/trig)
    sin(x)  = x + x z Q(z),         z = x^2, |x| <= pi/4 (f64) or pi/2 (f32 results)
    cos(y)  = 1 - z/2 + z^2 Q(z),   z = y^2, |y| <= pi/4 (f64 sin above pi/4: cos(pi/2 - x))

so that the polynomial's rounding errors are scaled down by the small correction term. `Q`
is fitted by weighted least squares (weights: the relative error of the whole function) on
Chebyshev nodes of [0, zmax], at 60 digits, with the coefficients rounded to `f64` one at a
time, lowest first, each refit of the higher ones absorbing the rounding of the lower ones
(the large leading coefficients, -1/3 and -1/6, matter most). This is close to minimax
(least squares on Chebyshev nodes approximates the Chebyshev interpolant, within a small
factor of the best approximation: Trefethen, "Approximation Theory and Approximation
Practice", 2013, ch. 16); the errors printed are the ones that count. The `atan2` reduction
constants are printed as `hi + lo` pairs: `hi` the double nearest the constant, `lo` the
double nearest the rest.

The f32 slerp's half angle uses a rational `atan(r) = r P(r^2) / Q(r^2)` on all of [0, 1]
(no reduction), fitted by `rational_atan` (iterated linearised least squares, Sanathanan and
Koerner, IEEE Trans. Automatic Control 8, 1963, with Lawson's reweighting; Muller ch. 3 on
rational approximation).
"""
import sys
from pathlib import Path

import mpmath
from mpmath import mp, mpf

mp.dps = 60

# atan reduction (see kernels/trig/mod.rs): r = min/max of |y|, |x| in [0, 1] is reduced by
# atan(r) = atan(c) + atan((r - c) / (1 + r c)) with c = C[i] in [T[i-1], T[i]]. The breakpoints
# keep |atan(u)| small next to atan(c) where the two have opposite signs (so that the rounding
# of u is not amplified by cancellation), and c a power of two (so that n - c d is exact).
C = [mpf(0), mpf(1) / 4, mpf(1) / 2, mpf(1)]
T = [mpf(0.2165), mpf(0.4375), mpf(0.75)]
U_MAX = max(T[0], max(abs((t - c) / (1 + t * c)) for i, c in enumerate(C[1:])
                      for t in (T[i], T[i + 1] if i + 1 < len(T) else mpf(1))))
U_MAX = U_MAX * mpf(1.0005)  # margin for the rounding of the thresholds and of u
SIN_MAX = mpf(1.5708)        # slerp's angles are at most pi/2 (and rounding)
QUARTER = mpf(0.7854)        # pi/4 and a little


def fit(target, weight, value, zmax, degree):
    """Coefficients c_0..c_degree (f64) of Q minimising max |weight(z) (target(z) - Q(z))|."""
    m = 6 * (degree + 1)
    nodes = [zmax * (1 - mpmath.cos(mp.pi * (j + mpf(0.5)) / m)) / 2 for j in range(m)]
    weights = [weight(z) for z in nodes]
    targets = [target(z) for z in nodes]
    fixed = []
    for k in range(degree + 1):
        cols = range(k, degree + 1)
        a = mpmath.matrix([[w * z ** j for j in cols] for z, w in zip(nodes, weights)])
        b = mpmath.matrix([w * (t - sum(mpf(c) * z ** j for j, c in enumerate(fixed)))
                           for z, w, t in zip(nodes, weights, targets)])
        fixed.append(float(mpmath.lu_solve(a.T * a, a.T * b)[0]))
    worst = mpf(0)
    for k in range(1, 4001):
        z = zmax * mpf(k) / 4000
        q = mpf(0)
        for c in reversed(fixed):
            q = q * z + mpf(c)
        got, want = value(z, q)
        worst = max(worst, abs(got / want - 1))
    return fixed, worst


def odd(f, xmax, degree):
    """Q of f(x) = x + x z Q(z), f odd with f(x) = x + O(x^3)."""
    s = mpmath.sqrt
    return fit(lambda z: (f(s(z)) / s(z) - 1) / z,
               lambda z: z * s(z) / f(s(z)),
               lambda z, q: (s(z) + s(z) * z * q, f(s(z))),
               xmax * xmax, degree)


def cosine(ymax, degree):
    """Q of cos(y) = 1 - z/2 + z^2 Q(z)."""
    s = mpmath.sqrt
    return fit(lambda z: (mpmath.cos(s(z)) - 1 + z / 2) / z ** 2,
               lambda z: z ** 2 / mpmath.cos(s(z)),
               lambda z, q: (1 - z / 2 + z * z * q, mpmath.cos(s(z))),
               ymax * ymax, degree)


def rational_atan(p, q, iters=60):
    """[P_k, Q_k] (f64, Q_0 = 1) of atan(r) = r P(r^2) / Q(r^2) for 0 <= r <= 1, near minimax
    in the relative error: linearised least squares (P - f Q) / (f Q_prev) on Chebyshev nodes
    of z = r^2 in [0, 1], iterated on the previous denominator (Sanathanan and Koerner 1963),
    with Lawson's reweighting towards the minimax solution after the first iterations; the
    iterate with the smallest error on a dense grid is kept, then rounded to f64 (the error
    printed is that of the rounded coefficients)."""
    def f(z):
        return mpf(1) if z == 0 else mpmath.atan(mpmath.sqrt(z)) / mpmath.sqrt(z)

    def ev(c, z):
        return sum(ci * z ** i for i, ci in enumerate(c))

    m = 6 * (p + q + 2)
    nodes = [(1 - mpmath.cos(mp.pi * (j + mpf(0.5)) / m)) / 2 for j in range(m)]
    fs = [f(z) for z in nodes]
    grid = [mpf(k) / 1000 for k in range(1001)]
    qprev, lw, best = [mpf(1)] * m, [mpf(1)] * m, None
    for it in range(iters):
        rows, rhs = [], []
        for z, fz, qp, w in zip(nodes, fs, qprev, lw):
            sc = mpmath.sqrt(w) / (fz * qp)
            rows.append([sc * z ** k for k in range(p + 1)] +
                        [-sc * fz * z ** k for k in range(1, q + 1)])
            rhs.append(sc * fz)
        x = mpmath.qr_solve(mpmath.matrix(rows), mpmath.matrix(rhs))[0]
        pc = [x[k] for k in range(p + 1)]
        qc = [mpf(1)] + [x[p + 1 + k] for k in range(q)]
        errs = [ev(pc, z) / ev(qc, z) / fz - 1 for z, fz in zip(nodes, fs)]
        qprev = [ev(qc, z) for z in nodes]
        if it > 8:
            mx = max(abs(e) for e in errs)
            lw = [w * abs(e) / mx for w, e in zip(lw, errs)]
            lw = [w * m / sum(lw) for w in lw]
        worst = max(abs(ev(pc, z) / ev(qc, z) / f(z) - 1) for z in grid)
        if best is None or worst < best[0]:
            best = (worst, pc, qc)
    pc = [float(c) for c in best[1]]
    qc = [float(c) for c in best[2]] + [0.0] * (p - q)
    pc = pc + [0.0] * (q - p)
    dense = [mpf(k) / 20000 for k in range(20001)]
    worst = max(abs(ev([mpf(c) for c in pc], z) / ev([mpf(c) for c in qc], z) / f(z) - 1)
                for z in dense)
    return [[a, b] for a, b in zip(pc, qc)], worst


def table(name, values, doc, worst=None, vis="pub(super)", tuples=False, one_line=False):
    """A Rust `const` array of f64 (or pairs), with its doc comment lines."""
    lines = [f"/// {line}" if line else "///" for line in doc]
    if worst is not None:
        lines.append(f"/// Relative error in exact arithmetic: {mpmath.nstr(worst, 3)}.")
    if tuples:
        ty = f"[(f64, f64); {len(values)}]"
        body = [f"    ({a!r}, {b!r})," for a, b in values]
    elif isinstance(values[0], (tuple, list)):
        ty = f"[[f64; 2]; {len(values)}]"
        body = [f"    [{a!r}, {b!r}]," for a, b in values]
    else:
        ty = f"[f64; {len(values)}]"
        body = [f"    {v!r}," for v in values]
    if one_line:
        items = ", ".join(line.strip().rstrip(",") for line in body)
        return "\n".join(lines + [f"{vis} const {name}: {ty} = [{items}];", ""])
    return "\n".join(lines + [f"{vis} const {name}: {ty} = ["] + body + ["];", ""])


def hi_lo(v):
    """`v` as `hi + lo`: `hi` the double nearest `v`, `lo` the double nearest the rest."""
    hi = float(v)
    return hi, float(v - mpf(hi))


def generate():
    """The text of `coefficients.rs`."""
    umax = mpmath.nstr(U_MAX, 6)
    out = [
        "//! The coefficient tables and constants of the trig kernels, generated by",
        "//! `crates/versor/tools/trig_coefficients.py` (mpmath): do not edit by hand; change the",
        "//! script and rerun it (CI checks that this file is what the script writes).",
        "",
        "// The tables hold values such as pi/4 on purpose.",
        "#![allow(clippy::approx_constant)]",
        "",
    ]
    c, w = odd(mpmath.atan, U_MAX, 7)
    out.append(table("ATAN_F64", c, [f"`Q` of `atan(u) = u + u z Q(z)` (`z = u^2`) for `|u| <= {umax}`."], w))
    c, w = odd(mpmath.atan, U_MAX, 3)
    out.append(table("ATAN_F32", c, [f"`Q` of `atan(u) = u + u z Q(z)` for `|u| <= {umax}`, for `f32` results."], w))
    c, w = odd(mpmath.sin, QUARTER, 6)
    out.append(table("SIN_F64", c, ["`Q` of `sin(x) = x + x z Q(z)` (`z = x^2`) for `|x| <= 0.7854`."], w))
    c, w = cosine(QUARTER, 5)
    out.append(table("COS_F64", c, ["`Q` of `cos(y) = 1 - z/2 + z^2 Q(z)` (`z = y^2`) for `|y| <= 0.7854`."], w))
    c, w = odd(mpmath.sin, SIN_MAX, 4)
    out.append(table("SIN_F32", c, ["`Q` of `sin(x) = x + x z Q(z)` for `|x| <= 1.5708`, for `f32` results."], w))
    pq, w = rational_atan(4, 4)
    out.append(table("ATAN_PQ_F32", pq, [
        "`[P_k, Q_k]`, low degree first, of the rational `atan(r) = r P(r^2) / Q(r^2)` for",
        "`0 <= r <= 1`, for `f32` results (slerp's half angle), degree 4 over degree 4. Every",
        "coefficient is positive, so the evaluation on non-negative operands has no cancellation."], w))
    out.append(table("T", [float(t) for t in T], [
        "Reduction thresholds of `atan2` on `r = min / max` of `|y|, |x|`: interval `i` is",
        "`[T[i-1], T[i]]` and uses `c = C[i]`. Where `atan(u) < 0` (the lower end of an interval)",
        "it stays below 15% of the result, so the rounding of `u` is not amplified by",
        "cancellation."], one_line=True))
    out.append(table("C", [float(c) for c in C], [
        "`c` of each reduction interval: `atan(r) = atan(c) + atan((r - c) / (1 + r c))`; a power",
        "of two (or 0), so that `n - c d` is exact."], one_line=True))
    # K = base angle atan(C[i]), then pi/2 - it (|y| > |x|), then pi minus those (x < 0).
    base = [mpmath.atan(c) for c in C]
    ks = []
    for xneg in (False, True):
        for swap in (False, True):
            for b in base:
                k = mp.pi / 2 - b if swap else b
                ks.append(mp.pi - k if xneg else k)
    out.append(table("K_HI", [hi_lo(k)[0] for k in ks], [
        "`hi` parts of the constant `K` added to `+-atan(u)`, index `i + 4 swap + 8 xneg` (interval",
        "`i`, `|y| > |x|`, `x` negative): `atan(c_i)`, then `pi/2 - atan(c_i)`, then `pi` minus",
        "those. Each `hi` is the double nearest `K`."]))
    out.append(table("K_LO", [hi_lo(k)[1] for k in ks], [
        "`lo` parts: the double nearest `K - hi`, so `hi + lo` is `K` to about 107 bits."]))
    out.append("/// `pi/2 = PIO2_HI + PIO2_LO` to about 107 bits (Cody and Waite's reduction constant):")
    out.append("/// `PIO2_HI` is `FRAC_PI_2`, this the double nearest the rest.")
    out.append(f"pub(super) const PIO2_LO: f64 = {hi_lo(mp.pi / 2)[1]!r};")
    out.append("")
    out.append(table("ATAN_EIGHTHS", [hi_lo(mpmath.atan(mpf(k) / 8)) for k in range(9)], [
        "`atan(k / 8)` for k = 0..8 as `hi + lo` pairs: the tests' double-double reference."],
        vis="#[cfg(test)]\npub(super)", tuples=True))
    out.append("/// `pi` as `hi + lo`, for the tests' double-double reference.")
    out.append("#[cfg(test)]")
    out.append(f"pub(super) const PI_DD: (f64, f64) = ({hi_lo(mp.pi)[0]!r}, {hi_lo(mp.pi)[1]!r});")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    target = Path(__file__).resolve().parent.parent / "src" / "kernels" / "trig" / "coefficients.rs"
    text = generate()
    if sys.argv[1:] == ["--check"]:
        if target.read_text() != text:
            sys.exit(f"{target} differs from what {Path(__file__).name} writes: rerun it")
        print(f"{target.name} is what {Path(__file__).name} writes (mpmath {mpmath.__version__})")
    elif sys.argv[1:]:
        sys.exit("usage: trig_coefficients.py [--check]")
    else:
        target.write_text(text)
        print(f"wrote {target}")
