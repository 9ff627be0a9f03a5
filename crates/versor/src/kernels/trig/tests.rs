//! Tests of the trig kernels against a double-double reference.

extern crate std;
use super::coefficients::{ATAN_EIGHTHS, PI_DD};
use super::*;
use std::vec::Vec;

use crate::testing::dd::{add, div, mul, neg, quick, two_sum, Dd};

const PI_2_DD: Dd = (core::f64::consts::FRAC_PI_2, 6.123233995736766e-17);

/// `atan2(y, x)` for finite, not both zero, in double-double: `r = n / d`, reduced by
/// `atan(r) = atan(k/8) + atan((r - k/8) / (1 + r k/8))`, 15 Taylor terms (`|v| < 1/15`).
fn atan2_ref(y: f64, x: f64) -> Dd {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    let (n, d) = if swap { (ax, ay) } else { (ay, ax) };
    let r = div((n, 0.0), (d, 0.0));
    let k = (r.0 * 8.0).round();
    let c = (k / 8.0, 0.0);
    let v = div(add(r, neg(c)), add((1.0, 0.0), mul(r, c)));
    let v2 = mul(v, v);
    let mut term = v;
    let mut sum = v;
    for j in 1..16 {
        term = neg(mul(term, v2));
        sum = add(sum, div(term, ((2 * j + 1) as f64, 0.0)));
    }
    let mut a = add(ATAN_EIGHTHS[k as usize], sum);
    if swap {
        a = add(PI_2_DD, neg(a));
    }
    if x.is_sign_negative() {
        a = add(PI_DD, neg(a));
    }
    if y.is_sign_negative() {
        a = neg(a);
    }
    a
}

/// `sin(x)` for `|x| <= 1.6` in double-double: 24 Taylor terms.
fn sin_ref(x: f64) -> Dd {
    let x2 = mul((x, 0.0), (x, 0.0));
    let mut term = (x, 0.0);
    let mut sum = term;
    for j in 1..24 {
        let f = ((2 * j) * (2 * j + 1)) as f64;
        term = neg(div(mul(term, x2), (f, 0.0)));
        sum = add(sum, term);
    }
    sum
}

/// The error of `got` in ulps of the reference's precision (`f64` or `f32` spacing at
/// the reference's magnitude).
fn ulps(got: f64, want: Dd, f32_ulp: bool) -> f64 {
    let m = want.0.abs();
    let ulp = if f32_ulp {
        let f = m as f32;
        let f = if f as f64 > m {
            f32::from_bits(f.to_bits() - 1)
        } else {
            f
        };
        (f32::from_bits(f.to_bits() + 1) - f) as f64
    } else {
        let f = if m == 0.0 { f64::from_bits(1) } else { m };
        let below = f64::from_bits(f.to_bits() - (f.to_bits() > 0) as u64);
        let f = if f > m { below } else { f };
        f64::from_bits(f.to_bits() + 1) - f
    };
    let diff = add((got, 0.0), neg(want));
    (diff.0 + diff.1).abs() / ulp
}

use crate::testing::rng::Lcg;

/// Samples per test: `VERSOR_TRIG_SAMPLES` or 200 000 (the measurements quoted in the doc
/// comments used 20 million, in release mode).
fn samples() -> usize {
    option_env!("VERSOR_TRIG_SAMPLES")
        .and_then(|s| s.parse().ok())
        .unwrap_or(200_000)
}

/// Operand pairs: random ratios over the whole range and every sign, values straddling
/// each reduction threshold and `|y| = |x|`, and magnitudes from tiny to huge.
fn atan2_operands(count: usize) -> Vec<(f64, f64)> {
    let mut g = Lcg(0x5eed);
    let mut v = Vec::with_capacity(count + 64);
    let ratios = [
        0.0, 1e-300, 1e-20, 1e-8, T[0], T[1], T[2], 0.5, 1.0, 0.25, 0.75,
    ];
    for r in ratios {
        for k in -40i64..=40 {
            let r = r * (1.0 + k as f64 * f64::EPSILON);
            v.push((r, 1.0));
            v.push((1.0, -r));
            v.push((-r * 3.0, -3.0));
        }
    }
    while v.len() < count {
        let r = match v.len() % 4 {
            0 => g.unit(),
            1 => g.unit() * 0.3,
            2 => (2.0f64).powf(-60.0 * g.unit()),
            _ => T[v.len() / 4 % 3] + (g.unit() - 0.5) * 1e-3,
        };
        let scale = (2.0f64).powf(1800.0 * g.unit() - 900.0);
        let (mut y, mut x) = (r * scale, scale);
        if g.unit() < 0.5 {
            core::mem::swap(&mut y, &mut x);
        }
        if g.unit() < 0.5 {
            y = -y;
        }
        if g.unit() < 0.5 {
            x = -x;
        }
        v.push((y, x));
    }
    v
}

fn worst_atan2(f32_kernel: bool) -> f64 {
    let mut worst = 0.0f64;
    for (y, x) in atan2_operands(samples()) {
        let (got, y, x) = if f32_kernel {
            let (y, x) = (y as f32, x as f32);
            (atan2_f32(y, x) as f64, y as f64, x as f64)
        } else {
            (atan2(y, x, Precision::F64), y, x)
        };
        if (x == 0.0 && y == 0.0) || !(x.is_finite() && y.is_finite()) {
            continue;
        }
        let e = ulps(got, atan2_ref(y, x), f32_kernel);
        assert!(!e.is_nan(), "{y} {x}");
        worst = worst.max(e);
    }
    worst
}

fn worst_sin(f32_kernel: bool) -> f64 {
    let mut g = Lcg(0x51);
    let mut worst = 0.0f64;
    for k in 0..samples() {
        let mut x = match k % 3 {
            0 => g.unit() * SIN_RANGE,
            1 => SIN_RANGE - g.unit() * 0.3,
            _ => (2.0f64).powf(-40.0 * g.unit()),
        };
        if k % 2 == 1 {
            x = -x;
        }
        let (got, x) = if f32_kernel {
            let x = x as f32;
            (sin_f32(x) as f64, x as f64)
        } else {
            (sin_f64(x), x)
        };
        let e = ulps(got, sin_ref(x), f32_kernel);
        worst = worst.max(e);
    }
    worst
}

#[test]
fn reference_is_right() {
    // atan(1) = pi/4, atan2(1, -1) = 3 pi/4, sin(pi/6) = 1/2 (pi/6 rounded: check the
    // derivative), against the constants.
    let q = atan2_ref(1.0, 1.0);
    assert_eq!(q, (core::f64::consts::FRAC_PI_4, 3.061616997868383e-17));
    let t = atan2_ref(1.0, -1.0);
    assert!((t.0 - 3.0 * core::f64::consts::FRAC_PI_4).abs() <= 4.5e-16);
    let s = sin_ref(1.0);
    assert!(ulps(1.0f64.sin(), s, false) <= 0.5);
    let x = (3.0f64).sqrt();
    assert!(ulps(f64::atan2(x, 1.0), atan2_ref(x, 1.0), false) <= 0.5001);
}

#[test]
fn atan2_f64_within_an_ulp() {
    let w = worst_atan2(false);
    assert!(w <= 1.4, "atan2_f64 worst {w} ulps");
}

#[test]
fn atan2_on_squares_within_an_ulp() {
    // The interval chosen on the squares (operands whose squares stay normal): the same
    // accuracy as the plain kernel, in both strengths.
    let (mut w64, mut w32) = (0.0f64, 0.0f64);
    for (y, x) in atan2_operands(samples()) {
        let (y, x) = (y.abs(), x.abs());
        let (y2, x2) = (y * y, x * x);
        if !(y2 >= f64::MIN_POSITIVE && x2 >= f64::MIN_POSITIVE && y2 + x2 <= f64::MAX) {
            continue;
        }
        let want = atan2_ref(y, x);
        w64 = w64.max(ulps(
            atan2_of_roots(y, x, y2, x2, Precision::F64),
            want,
            false,
        ));
        let got = atan2_of_roots(y, x, y2, x2, Precision::F32) as f32 as f64;
        w32 = w32.max(ulps(got, want, true));
        if y <= x {
            let o = atan2_first_octant_of_roots(y, x, y2, x2, Precision::F64);
            w64 = w64.max(ulps(o, want, false));
        }
    }
    assert!(w64 <= 1.4 && w32 <= 0.501, "{w64} {w32}");
    assert!(atan2_of_roots(f64::NAN, 1.0, f64::NAN, 1.0, Precision::F64).is_nan());
    assert_eq!(
        atan2_of_roots(1.0, 0.0, 1.0, 0.0, Precision::F64),
        core::f64::consts::FRAC_PI_2
    );
}

#[test]
fn atan2_f32_correctly_rounded_but_for_ties() {
    let w = worst_atan2(true);
    assert!(w <= 0.501, "atan2_f32 worst {w} ulps");
}

#[test]
fn sin_f64_within_an_ulp() {
    let w = worst_sin(false);
    assert!(w <= 0.8, "sin_f64 worst {w} ulps");
}

#[test]
fn sin_f32_correctly_rounded_but_for_ties() {
    let w = worst_sin(true);
    assert!(w <= 0.501, "sin_f32 worst {w} ulps");
}

/// `cos(x)` for `|x| <= 1.6` in double-double: 24 Taylor terms.
fn cos_ref(x: f64) -> Dd {
    let x2 = mul((x, 0.0), (x, 0.0));
    let mut term = (1.0, 0.0);
    let mut sum = term;
    for j in 1..24 {
        let f = ((2 * j - 1) * (2 * j)) as f64;
        term = neg(div(mul(term, x2), (f, 0.0)));
        sum = add(sum, term);
    }
    sum
}

/// The worst errors (ulps) of `sin_cos` to `precision`: `(sine, cosine)`, over `[0, 1.5708]`
/// with extra samples near both ends.
fn worst_sin_cos(precision: Precision) -> (f64, f64) {
    let mut g = Lcg(0x5c);
    let f32_ulp = precision == Precision::F32;
    let (mut ws, mut wc) = (0.0f64, 0.0f64);
    for k in 0..samples() {
        let mut x = match k % 3 {
            0 => g.unit() * SIN_RANGE,
            1 => SIN_RANGE - (2.0f64).powf(-40.0 * g.unit()),
            _ => (2.0f64).powf(-40.0 * g.unit()),
        };
        if k % 7 == 3 {
            x = -x;
        }
        let (s, c) = sin_cos(x, precision);
        let (s, c) = if f32_ulp {
            (s as f32 as f64, c as f32 as f64)
        } else {
            (s, c)
        };
        let es = ulps(s, sin_ref(x), f32_ulp);
        let ec = ulps(c, cos_ref(x), f32_ulp);
        ws = ws.max(es);
        wc = wc.max(ec);
    }
    (ws, wc)
}

#[test]
fn sin_cos_within_an_ulp() {
    let (s, c) = worst_sin_cos(Precision::F64);
    assert!(s <= 0.8 && c <= 0.8, "sin_cos f64 worst {s}, {c} ulps");
    let (s, c) = worst_sin_cos(Precision::F32);
    assert!(s <= 0.501 && c <= 0.501, "sin_cos f32 worst {s}, {c} ulps");
    // sin(x) / x and cos(x) for f32 results, by the polynomial without the division.
    let mut g = Lcg(11);
    let (mut ws, mut wc) = (0.0f64, 0.0f64);
    for k in 0..samples() {
        let x = if k % 2 == 0 {
            g.unit() * SIN_RANGE
        } else {
            (2.0f64).powf(-40.0 * g.unit())
        };
        let (sinc, c) = sinc_cos_for_f32(x);
        ws = ws.max(ulps((sinc * x) as f32 as f64, sin_ref(x), true));
        wc = wc.max(ulps(c as f32 as f64, cos_ref(x), true));
    }
    assert!(
        ws <= 0.501 && wc <= 0.501,
        "sinc_cos_for_f32 worst {ws}, {wc} ulps"
    );
    let (sinc, c) = sinc_cos_for_f32(0.0);
    assert!(sinc == 1.0 && c as f32 == 1.0);
    let (sinc, c) = sinc_cos_for_f32(3.0);
    assert!(sinc == 3.0f64.sin() / 3.0 && c == 3.0f64.cos());
    // The sine is the sine kernel's, bit for bit.
    let mut g = Lcg(3);
    for _ in 0..10_000 {
        let x = (g.unit() - 0.5) * 2.0 * SIN_RANGE;
        assert_eq!(sin_cos(x, Precision::F64).0.to_bits(), sin_f64(x).to_bits());
    }
    // Beyond pi/2, infinities and NaN: the library.
    for x in [2.0, -3.0, 1e300, f64::INFINITY, f64::NAN] {
        let (s, c) = sin_cos(x, Precision::F64);
        let (ls, lc) = x.sin_cos();
        assert!(
            s.to_bits() == ls.to_bits() && c.to_bits() == lc.to_bits(),
            "{x}"
        );
    }
}

/// `sqrt(a)` in double-double (one Newton step on the `f64` root).
fn sqrt_dd(a: Dd) -> Dd {
    let s = a.0.sqrt();
    let r = add(a, neg(mul((s, 0.0), (s, 0.0))));
    quick(s, r.0 / (2.0 * s))
}

/// `sin(x)` for a double-double `|x| <= 1.6`: 24 Taylor terms.
fn sin_dd(x: Dd) -> Dd {
    let x2 = mul(x, x);
    let (mut term, mut sum) = (x, x);
    for j in 1..24 {
        let f = ((2 * j) * (2 * j + 1)) as f64;
        term = neg(div(mul(term, x2), (f, 0.0)));
        sum = add(sum, term);
    }
    sum
}

/// The worst relative error of the weights `k s` of [`slerp_weights_for_f32`] against
/// `sin(alpha h) 2 / (n x)` (`h = atan(n / x)`, `n = sqrt(n2)`, `x = sqrt(x2)`) in
/// double-double, over half angles from 0 to pi/4 (tiny ones, ones near pi/4), scales
/// over the whole domain and `t` near 0, near 1 and between, as `f32` values.
fn worst_slerp_weights_f32() -> f64 {
    let mut g = Lcg(0x51e4);
    let mut worst = 0.0f64;
    let quarter = core::f64::consts::FRAC_PI_4;
    for k in 0..samples() {
        let h = match k % 4 {
            0 => g.unit() * quarter,
            1 => quarter * (1.0 - (2.0f64).powf(-50.0 * g.unit())),
            2 => (2.0f64).powf(-60.0 * g.unit()),
            _ => (2.0f64).powf(-3.0 * g.unit()) * quarter,
        };
        // |a| = |b| = rho: n2 = 4 rho^2 sin^2 h, x2 = 4 rho^2 cos^2 h (rounded; the
        // reference takes the rounded squares as they are).
        let rho2 = (2.0f64).powf(196.0 * g.unit() - 98.0);
        let (n2, x2) = (4.0 * rho2 * h.sin().powi(2), 4.0 * rho2 * h.cos().powi(2));
        let (lo, hi) = SLERP_F32_X2_RANGE;
        if !(n2 >= f64::MIN_POSITIVE && n2 <= x2 && x2 >= lo && x2 <= hi) {
            continue;
        }
        let t = match k % 3 {
            0 => g.unit(),
            1 => (2.0f64).powf(-40.0 * g.unit()),
            _ => 1.0 - (2.0f64).powf(-24.0 * g.unit()),
        } as f32 as f64;
        if !(t > 0.0 && t < 1.0) {
            continue;
        }
        let w = slerp_weights_for_f32(n2, x2, n2, x2, t);
        let (n, x) = (sqrt_dd((n2, 0.0)), sqrt_dd((x2, 0.0)));
        let half = atan2_ref(n.0, x.0);
        // atan2_ref takes doubles: add the low parts' first-order term,
        // (n_lo x - x_lo n) / (n^2 + x^2).
        let half = add(half, ((n.1 * x.0 - x.1 * n.0) / (n2 + x2), 0.0));
        let inv_s = div((2.0, 0.0), mul(n, x));
        for (l, alpha) in [two_sum(2.0, -2.0 * t), (2.0 * t, 0.0)]
            .into_iter()
            .enumerate()
        {
            let want = mul(sin_dd(mul(alpha, half)), inv_s);
            let got = w[l];
            let d = add((got, 0.0), neg(want));
            let e = ((d.0 + d.1) / want.0).abs();
            worst = worst.max(e);
        }
    }
    worst
}

/// [`slerp_weight_factors_f32`] as written in its documentation, without the exact
/// scalings (`2 alpha` in the constant, `4 w^2` for the sine polynomial).
fn slerp_weight_factors_plain(n2: f64, x2: f64, t: f64) -> [f64; 4] {
    let (u, v) = (F64x2::splat(n2), F64x2::splat(x2));
    let (uu, uv, vv) = (u * u, u * v, v * v);
    let c = |k: usize| F64x2::load(&ATAN_PQ_F32[k]);
    let pq = (c(0) * vv + c(1) * uv) * vv + ((c(2) * vv + c(3) * uv) + c(4) * uu) * uu;
    let [p, q] = pq.to_array();
    let alpha = F64x2::new(2.0 - 2.0 * t, 2.0 * t);
    let k = (alpha * F64x2::splat(2.0 * p)).div(F64x2::splat(x2 * q));
    let z = k * (k * F64x2::splat(0.25 * (n2 * x2)));
    let s = poly(z, &SINC_F32);
    let ([k0, k1], [s0, s1]) = (k.to_array(), s.to_array());
    [k0, k1, s0, s1]
}

#[test]
fn slerp_weight_scalings_are_exact() {
    let mut g = Lcg(0x5ca1e);
    for k in 0..100000 {
        let x2 = (2.0f64).powf(200.0 * g.unit() - 100.0);
        let n2 = x2
            * if k % 2 == 0 {
                g.unit()
            } else {
                (2.0f64).powf(-150.0 * g.unit())
            };
        let t = g.unit() as f32 as f64;
        let (kk, ss) = slerp_weight_factors_f32(n2, x2, t);
        let ([k0, k1], [s0, s1]) = (kk.to_array(), ss.to_array());
        let got = [k0, k1, s0, s1].map(f64::to_bits);
        let want = slerp_weight_factors_plain(n2, x2, t).map(f64::to_bits);
        assert_eq!(got, want, "{n2:e} {x2:e} {t}");
    }
}

#[test]
fn slerp_weights_for_f32_within_1e_10() {
    // Measured: 2.62e-11 (the sine polynomial's 2.46e-11 and the rational atan's 1.66e-12
    // of the half angle, near the largest angles), well below the f32 half ulp of 3e-8.
    let w = worst_slerp_weights_f32();
    assert!(w <= 1e-10, "{w:e}");
}

#[test]
fn two_lanes_give_the_scalar_bits() {
    // F2 (SSE2 on x86_64) against the scalar code, lane by lane, for both sine kernels,
    // signed zeros and the ends of the range included.
    let mut g = Lcg(17);
    let mut xs: Vec<f64> = (0..20_000)
        .map(|_| (g.unit() - 0.5) * 2.0 * SIN_RANGE)
        .collect();
    xs.extend([
        0.0,
        -0.0,
        1e-300,
        -5e-324,
        SIN_RANGE,
        -SIN_RANGE,
        core::f64::consts::FRAC_PI_4,
    ]);
    for p in xs.chunks(2) {
        let (a, b) = (p[0], p[p.len() - 1]);
        let two = sin_kernel_f64(F64x2::new(a, b)).to_array();
        let one = [sin_kernel_f64::<f64>(a), sin_kernel_f64::<f64>(b)];
        assert_eq!(two.map(f64::to_bits), one.map(f64::to_bits), "{a} {b}");
        let two = sin_pair([a, b], Precision::F32);
        let one = [
            sin_poly::<f64, 5>(a, &SIN_F32),
            sin_poly::<f64, 5>(b, &SIN_F32),
        ];
        assert_eq!(two.map(f64::to_bits), one.map(f64::to_bits), "{a} {b}");
        let two = sin_poly(F64x2::new(a, b), &SIN_F32)
            .abs()
            .copysign(F64x2::new(-1.0, 1.0));
        let one = [-sin_poly::<f64, 5>(a, &SIN_F32).abs(), one[1].abs()];
        assert_eq!(two.to_array().map(f64::to_bits), one.map(f64::to_bits));
    }
}

#[test]
fn special_values_as_the_library() {
    let specials = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        5e-324,
        -5e-324,
        1e-310,
        1e-300,
        1e300,
        f64::MAX,
        -f64::MAX,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ];
    let same = |a: f64, b: f64| {
        (a.is_nan() && b.is_nan())
            || (a.is_sign_negative() == b.is_sign_negative() && (a - b).abs() <= 4.5e-16 * b.abs())
    };
    for y in specials {
        for x in specials {
            let (got, want) = (atan2(y, x, Precision::F64), y.atan2(x));
            assert!(same(got, want), "atan2({y}, {x}) = {got}, library {want}");
            let (y32, x32) = (y as f32, x as f32);
            let (got, want) = (atan2_f32(y32, x32) as f64, y32.atan2(x32) as f64);
            assert!(
                (got.is_nan() && want.is_nan())
                    || (got.is_sign_negative() == want.is_sign_negative()
                        && (got - want).abs() <= 1.2e-7 * want.abs()),
                "atan2f({y32}, {x32}) = {got}, library {want}"
            );
        }
        let (got, want) = (sin_f64(y), y.sin());
        assert!(same(got, want), "sin({y}) = {got}, library {want}");
        let (got, want) = (sin_f32(y as f32) as f64, (y as f32).sin() as f64);
        assert!(
            (got.is_nan() && want.is_nan())
                || (got.is_sign_negative() == want.is_sign_negative()
                    && (got - want).abs() <= 6e-8 * want.abs()),
            "sinf({y}) = {got}, library {want}"
        );
    }
    // Beyond pi/2 the library function is used.
    assert_eq!(sin_f64(3.0), 3.0f64.sin());
    assert_eq!(sin_f32(3.0), 3.0f32.sin());
    assert_eq!(sin_f64(-0.0).to_bits(), (-0.0f64).to_bits());
}

#[test]
fn two_lane_atan2_gives_the_scalar_bits() {
    // atan2_pair against atan2 lane by lane, bit for bit, in both
    // strengths: the accuracy operands (every sign, each threshold, tiny to huge), each
    // pair with its neighbour in the other lane, and every pair of special operands in
    // either lane with an ordinary or a special partner. It declines (None) exactly
    // where a lane's larger operand is outside [TINY, HUGE] or NaN.
    let takes = |y: f64, x: f64| {
        !y.is_nan() && !x.is_nan() && (TINY..=HUGE).contains(&y.abs().max(x.abs()))
    };
    let mut declined = 0usize;
    let mut check = |y: [f64; 2], x: [f64; 2]| {
        let both = takes(y[0], x[0]) && takes(y[1], x[1]);
        let one = [
            atan2(y[0], x[0], Precision::F64),
            atan2(y[1], x[1], Precision::F64),
        ];
        match atan2_pair(y, x, Precision::F64) {
            Some(two) => {
                assert!(both, "{y:?} {x:?}");
                assert_eq!(two.map(f64::to_bits), one.map(f64::to_bits), "{y:?} {x:?}");
            }
            None => {
                assert!(!both, "{y:?} {x:?}");
                declined += 1;
            }
        }
        let one = [
            atan2(y[0], x[0], Precision::F32),
            atan2(y[1], x[1], Precision::F32),
        ];
        match atan2_pair(y, x, Precision::F32) {
            Some(two) => {
                assert!(both, "{y:?} {x:?}");
                assert_eq!(two.map(f64::to_bits), one.map(f64::to_bits), "{y:?} {x:?}");
            }
            None => assert!(!both, "{y:?} {x:?}"),
        }
    };
    let ops = atan2_operands(samples());
    for p in ops.windows(2) {
        check([p[0].0, p[1].0], [p[0].1, p[1].1]);
    }
    let specials = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.3,
        -2.5,
        5e-324,
        -5e-324,
        1e-310,
        TINY,
        TINY * 0.5,
        HUGE,
        HUGE * 2.0,
        1e-300,
        1e300,
        f64::MAX,
        -f64::MAX,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        -f64::NAN,
    ];
    for &y in &specials {
        for &x in &specials {
            for &(y1, x1) in &[(0.5, -0.25), (y, x), (x, y), (-1e-20, 3.0)] {
                check([y, y1], [x, x1]);
                check([y1, y], [x1, x]);
            }
        }
    }
    assert!(declined > 1000, "{declined}");
    // And the values themselves: the quadrants and axes.
    let r = atan2_pair([1.0, -0.0], [-1.0, -1.0], Precision::F64).unwrap();
    assert_eq!(r[0], 3.0 * core::f64::consts::FRAC_PI_4);
    assert_eq!(r[1].to_bits(), (-core::f64::consts::PI).to_bits());
    let r = atan2_pair([1.0, 2.0], [0.0, -0.0], Precision::F64).unwrap();
    assert_eq!(r, [core::f64::consts::FRAC_PI_2; 2]);
}

#[test]
fn atan2_of_roots_in_range_gives_the_checked_bits() {
    // atan2_of_roots_in_range against atan2_of_roots on the operands it is for: the
    // lengths of two vectors (random, near each threshold of the ratio, one tiny, at
    // the ends of |q|^2 in [1e-30, 1e30]) and their squares.
    let mut g = Lcg(0x7357);
    let mut pairs = Vec::new();
    for k in 0..samples() {
        let scale = [1.0, 1e-15, 1e15, 1e-7, 3.0][k % 5];
        let (a, b, c, d) = (
            g.unit() - 0.5,
            g.unit() - 0.5,
            g.unit() - 0.5,
            g.unit() - 0.5,
        );
        let (a, b) = match k % 7 {
            0 => (a * 1e-12, b * 1e-9),
            1 => (a * T[k / 7 % 3] * (1.0 + (g.unit() - 0.5) * 1e-9), b),
            _ => (a, b),
        };
        pairs.push([a * scale, b * scale, c * scale, d * scale]);
    }
    pairs.extend([
        [0.0, 0.0, 1.0, 0.0],
        [1e-15, 0.0, 0.0, 0.0],
        [0.0, -0.0, 0.0, 7e-16],
    ]);
    for [a, b, c, d] in pairs {
        let (x2, y2) = (a * a + b * b, c * c + d * d);
        let (x, y) = (x2.sqrt(), y2.sqrt());
        for (y, x, y2, x2) in [(y, x, y2, x2), (x, y, x2, y2)] {
            let want = atan2_of_roots(y, x, y2, x2, Precision::F64).to_bits();
            assert_eq!(
                atan2_of_roots_in_range(y, x, y2, x2, Precision::F64).to_bits(),
                want
            );
            let want = atan2_of_roots(y, x, y2, x2, Precision::F32).to_bits();
            assert_eq!(
                atan2_of_roots_in_range(y, x, y2, x2, Precision::F32).to_bits(),
                want
            );
        }
    }
}

#[test]
fn a_wrong_coefficient_is_caught() {
    // The error measure must see a wrong coefficient: the second of the atan polynomial
    // (scaled by u z^2 <= 0.0005) off by 1e-11 relative moves results by a few ulps.
    let mut bad = ATAN_F64;
    bad[1] *= 1.0 + 1e-11;
    let mut worst = 0.0f64;
    for (y, x) in atan2_operands(20_000) {
        if x == 0.0 && y == 0.0 {
            continue;
        }
        let a = atan2_reduced(y, x, Operands::Signed, &bad, FinalSum::TwoSum);
        worst = worst.max(ulps(a, atan2_ref(y, x), false));
    }
    assert!(worst > 1.4, "{worst}");
}
