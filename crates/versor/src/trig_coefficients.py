#!/usr/bin/env python3
"""Coefficients and constants of `trig.rs` (versor's polynomial atan2 and sin kernels).

Run: `python3 crates/versor/src/trig_coefficients.py` (written with Python 3.11 and mpmath
1.3.0, its only dependency). It prints the Rust constants pasted into `trig.rs` and the
error of each polynomial (coefficients rounded to `f64`, evaluated exactly) on a dense grid.

Method. The kernels have the forms (Muller, "Elementary Functions: Algorithms and
Implementation", 3rd ed. 2016, ch. 3 and 11; the same splits as Cody & Waite, "Software Manual
for the Elementary Functions", 1980):

    atan(u) = u + u z Q(z),         z = u^2, |u| <= U_MAX (after the reduction in trig.rs)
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
import mpmath
from mpmath import mp, mpf

mp.dps = 60

# atan reduction (see trig.rs): r = min/max of |y|, |x| in [0, 1] is reduced by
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


def show(name, fitted, doc):
    c64, worst = fitted
    print(f"/// {doc}")
    print(f"/// Relative error (exact arithmetic): {mpmath.nstr(worst, 3)}.")
    print(f"const {name}: [f64; {len(c64)}] = [")
    for c in c64:
        print(f"    {c!r},")
    print("];")


def hi_lo(v):
    hi = float(v)
    return hi, float(v - mpf(hi))


if __name__ == "__main__":
    print(f"// mpmath {mpmath.__version__}; u_max = {mpmath.nstr(U_MAX, 6)}")
    show("ATAN_F64", odd(mpmath.atan, U_MAX, 7), f"atan, |u| <= {mpmath.nstr(U_MAX, 6)}")
    show("ATAN_F32", odd(mpmath.atan, U_MAX, 3), f"atan, |u| <= {mpmath.nstr(U_MAX, 6)}")
    show("SIN_F64", odd(mpmath.sin, QUARTER, 6), "sin, |x| <= 0.7854")
    show("COS_F64", cosine(QUARTER, 5), "cos, |y| <= 0.7854")
    show("SIN_F32", odd(mpmath.sin, SIN_MAX, 4), "sin, |x| <= 1.5708")
    # slerp's f32 half angle: the rational atan on [0, 1] without reduction (trig.rs,
    # slerp_weights_for_f32).
    pq, worst = rational_atan(4, 4)
    print("/// [P_k, Q_k] of atan(r) = r P(r^2) / Q(r^2), 0 <= r <= 1.")
    print(f"/// Relative error (exact arithmetic): {mpmath.nstr(worst, 3)}.")
    print(f"const ATAN_PQ_F32: [[f64; 2]; {len(pq)}] = [")
    for a, b in pq:
        print(f"    [{a!r}, {b!r}],")
    print("];")
    # K = base angle atan(C[i]), then pi/2 - it (|y| > |x|), then pi minus those (x < 0).
    base = [mpmath.atan(c) for c in C]
    ks = []
    for xneg in (False, True):
        for swap in (False, True):
            for b in base:
                k = mp.pi / 2 - b if swap else b
                ks.append(mp.pi - k if xneg else k)
    print(f"const K_HI: [f64; {len(ks)}] = [")
    for k in ks:
        print(f"    {hi_lo(k)[0]!r},")
    print("];")
    print(f"const K_LO: [f64; {len(ks)}] = [")
    for k in ks:
        print(f"    {hi_lo(k)[1]!r},")
    print("];")
    print("// pi/2 as hi + lo:", hi_lo(mp.pi / 2))
    print("// Reference constants for the tests (atan(k/8), k = 0..8, as hi + lo).")
    for k in range(9):
        print(f"    {hi_lo(mpmath.atan(mpf(k) / 8))!r},")
