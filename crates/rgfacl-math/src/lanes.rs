//! Lane-wise [`sin`], [`sin_cos`], [`tan`] and
//! [`atan2`] over `[f64; N]`: every lane gives exactly the bits of the scalar
//! function for its input, whatever the input.
//!
//! Each function runs, for all lanes at once, the branches of the fdlibm code that the game's
//! arguments take: the kernels on $|x| \le \pi/4$, the reductions by a multiple of $\pi/2$ of
//! `rem_pio2` below $2^{20}\pi/2$ (its fixed multiples up to $9\pi/4$ and its medium case
//! with one Cody–Waite step), and `atan2`'s general case. The operations are the scalar
//! code's, in its order (no FMA, no reassociation), every lane computing every candidate and
//! keeping the one its branch would have chosen, so the loops are straight-line code that
//! the compiler can keep in SIMD registers. A lane whose input needs any other branch (a
//! tiny or huge argument, NaN or infinity, the medium reduction's second and third steps, one
//! of `atan2`'s special cases) is then recomputed by the scalar function, so no result
//! depends on how much the fast path covers.
//!
//! The kernels are copies of the fdlibm ones in `src/math/fdlibm/` (which are kept byte for
//! byte under a golden digest); `tests/lanes.rs` checks every lane against the scalar
//! function, bit for bit, on random bit patterns, the game's ranges and special values.

// The constants are the fdlibm sources' digits; the loops index several lane arrays.
#![allow(
    clippy::excessive_precision,
    clippy::approx_constant,
    clippy::needless_range_loop
)]

use crate::math::{atan2, sin, sin_cos, tan};

// k_sin.rs
const S1: f64 = -1.66666666666666324348e-01;
const S2: f64 = 8.33333333332248946124e-03;
const S3: f64 = -1.98412698298579493134e-04;
const S4: f64 = 2.75573137070700676789e-06;
const S5: f64 = -2.50507602534068634195e-08;
const S6: f64 = 1.58969099521155010221e-10;
// k_cos.rs
const C1: f64 = 4.16666666666666019037e-02;
const C2: f64 = -1.38888888888741095749e-03;
const C3: f64 = 2.48015872894767294178e-05;
const C4: f64 = -2.75573143513906633035e-07;
const C5: f64 = 2.08757232129817482790e-09;
const C6: f64 = -1.13596475577881948265e-11;
// k_tan.rs
const T: [f64; 13] = [
    3.33333333333334091986e-01,
    1.33333333333201242699e-01,
    5.39682539762260521377e-02,
    2.18694882948595424599e-02,
    8.86323982359930005737e-03,
    3.59207910759131235356e-03,
    1.45620945432529025516e-03,
    5.88041240820264096874e-04,
    2.46463134818469906812e-04,
    7.81794442939557092300e-05,
    7.14072491382608190305e-05,
    -1.85586374855275456654e-05,
    2.59073051863633712884e-05,
];
const PIO4: f64 = 7.85398163397448278999e-01;
const PIO4_LO: f64 = 3.06161699786838301793e-17;
// rem_pio2.rs
const TO_INT: f64 = 1.5 / 2.2204460492503131e-16;
const INV_PIO2: f64 = 6.36619772367581382433e-01;
const PIO2_1: f64 = 1.57079632673412561417e+00;
const PIO2_1T: f64 = 6.07710050650619224932e-11;
// atan.rs, atan2.rs
const ATANHI: [f64; 4] = [
    4.63647609000806093515e-01,
    7.85398163397448278999e-01,
    9.82793723247329054082e-01,
    1.57079632679489655800e+00,
];
const ATANLO: [f64; 4] = [
    2.26987774529616870924e-17,
    3.06161699786838301793e-17,
    1.39033110312309984516e-17,
    6.12323399573676603587e-17,
];
const AT: [f64; 11] = [
    3.33333333333329318027e-01,
    -1.99999999998764832476e-01,
    1.42857142725034663711e-01,
    -1.11111104054623557880e-01,
    9.09088713343650656196e-02,
    -7.69187620504482999495e-02,
    6.66107313738753120669e-02,
    -5.83357013379057348645e-02,
    4.97687799461593236017e-02,
    -3.65315727442169155270e-02,
    1.62858201153657823623e-02,
];
const PI: f64 = 3.1415926535897931160E+00;
const PI_LO: f64 = 1.2246467991473531772E-16;

#[inline(always)]
fn high(x: f64) -> u32 {
    (x.to_bits() >> 32) as u32
}

/// `k_sin(x, y, 0)` and `k_sin(x, y, 1)`, sharing the polynomial.
#[inline(always)]
fn k_sin2(x: f64, y: f64) -> (f64, f64) {
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    (
        x + v * (S1 + z * r),
        x - ((z * (0.5 * y - v * r) - y) - v * S1),
    )
}

#[inline(always)]
fn k_cos(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

/// `-x` if `neg`, else `x` (a negation flips the sign bit only).
#[inline(always)]
fn flip(x: f64, neg: bool) -> f64 {
    f64::from_bits(x.to_bits() ^ ((neg as u64) << 63))
}

#[inline(always)]
fn zero_low_word(x: f64) -> f64 {
    f64::from_bits(x.to_bits() & 0xFFFF_FFFF_0000_0000)
}

/// fdlibm's `k_tan(x, y, odd)`, its three endings computed and one kept.
#[inline(always)]
fn k_tan<const MAY_BE_ODD: bool>(x: f64, y: f64, odd: bool) -> f64 {
    let hx = high(x);
    let big = (hx & 0x7fffffff) >= 0x3FE59428;
    let neg = hx >> 31 != 0;
    let (xs, ys) = (flip(x, neg), flip(y, neg));
    let xb = (PIO4 - xs) + (PIO4_LO - ys);
    let x = if big { xb } else { x };
    let y = if big { 0.0 } else { y };
    let z = x * x;
    let w = z * z;
    let r = T[1] + w * (T[3] + w * (T[5] + w * (T[7] + w * (T[9] + w * T[11]))));
    let v = z * (T[2] + w * (T[4] + w * (T[6] + w * (T[8] + w * (T[10] + w * T[12])))));
    let s = z * x;
    let r = y + z * (s * (r + v) + y) + s * T[0];
    let w = x + r;
    // big
    let s = 1.0 - 2.0 * (odd as i32) as f64;
    let vb = s - 2.0 * (x + (r - w * w / (w + s)));
    let big_out = flip(vb, neg);
    if !MAY_BE_ODD {
        return if big { big_out } else { w };
    }
    // odd, not big
    let w0 = zero_low_word(w);
    let v = r - (w0 - x);
    let a = -1.0 / w;
    let a0 = zero_low_word(a);
    let odd_out = a0 + a * (1.0 + a0 * w0 + a0 * v);
    if big {
        big_out
    } else if odd {
        odd_out
    } else {
        w
    }
}

/// `rem_pio2(x)` for the lanes it reduces by one Cody–Waite step, as `(n, y0, y1, ok)`; for
/// $|x| \le \pi/4$ (no reduction) `(0, x, 0, true)`; `ok` is false where the scalar code
/// takes another branch (huge, NaN, infinite, a second reduction step).
#[inline(always)]
fn reduce(x: f64) -> (i32, f64, f64, bool) {
    let ix = high(x) & 0x7fffffff;
    let neg = x.to_bits() >> 63 != 0;
    let direct = ix <= 0x3fe921fb;
    // rem_pio2's fixed multiples k pi/2 up to 9pi/4, except where it turns to `medium`.
    let k = if ix <= 0x4002d97c {
        1.0
    } else if ix <= 0x400f6a7a {
        2.0
    } else if ix <= 0x4015fdbc {
        3.0
    } else {
        4.0
    };
    let fixed = ix <= 0x401c463b
        && !(ix <= 0x400f6a7a && (ix & 0xfffff) == 0x921fb)
        && ix != 0x4012d97c
        && ix != 0x401921fb;
    // x - k pi/2 for x < 0 is x + k pi/2: the same operations with -k.
    let k = if neg { -k } else { k };
    let tmp = x * INV_PIO2 + TO_INT;
    let f_med = tmp - TO_INT;
    let f = if fixed { k } else { f_med };
    let r = x - f * PIO2_1;
    let w = f * PIO2_1T;
    let y0 = r - w;
    let y1 = (r - y0) - w;
    let ey = (y0.to_bits() >> 52) as i32 & 0x7ff;
    let ex = (ix >> 20) as i32;
    let ok = direct || fixed || (ix < 0x413921fb && ex - ey <= 16);
    if direct {
        (0, x, 0.0, true)
    } else {
        (f as i32, y0, y1, ok)
    }
}

/// [`sin_cos`] of every lane, bit for bit.
///
/// ```
/// use rgfacl_math::{lanes::sin_cos_lanes, sin_cos};
/// let x = [-7.0, -1.0, 0.25, 3.0];
/// let (s, c) = sin_cos_lanes(&x);
/// for i in 0..4 {
///     assert_eq!((s[i].to_bits(), c[i].to_bits()), {
///         let (s, c) = sin_cos(x[i]);
///         (s.to_bits(), c.to_bits())
///     });
/// }
/// ```
#[inline(always)]
pub fn sin_cos_lanes<const N: usize>(x: &[f64; N]) -> ([f64; N], [f64; N]) {
    let mut s_out = [0.0; N];
    let mut c_out = [0.0; N];
    let mut ok = [true; N];
    for i in 0..N {
        let xi = x[i];
        let ix = high(xi) & 0x7fffffff;
        let (n, y0, y1, good) = reduce(xi);
        let (s0, s1) = k_sin2(y0, y1);
        let s = if ix <= 0x3fe921fb { s0 } else { s1 };
        let c = k_cos(y0, y1);
        // n & 3 = 0: (s, c), 1: (c, -s), 2: (-s, -c), 3: (-c, s); a negation is the sign bit.
        let (so, co) = if n & 1 != 0 { (c, s) } else { (s, c) };
        let so = flip(so, n & 2 != 0);
        let co = flip(co, n.wrapping_add(1) & 2 != 0);
        let (mut so, mut co) = (so, co);
        if ix < 0x3e46a09e {
            (so, co) = (xi, 1.0);
        }
        s_out[i] = so;
        c_out[i] = co;
        ok[i] = good;
    }
    for i in 0..N {
        if !ok[i] {
            (s_out[i], c_out[i]) = sin_cos(x[i]);
        }
    }
    (s_out, c_out)
}

/// [`sin`] of every lane, bit for bit.
///
/// ```
/// use rgfacl_math::{lanes::sin_lanes, sin};
/// let x = [-7.0, -1.0, 0.25, 3.0];
/// assert_eq!(sin_lanes(&x).map(f64::to_bits), x.map(|v| sin(v).to_bits()));
/// ```
#[inline(always)]
pub fn sin_lanes<const N: usize>(x: &[f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    if x.iter().all(|v| high(*v) & 0x7fffffff <= 0x3fe921fb) {
        // |x| ~<= pi/4 everywhere: k_sin(x, 0, 0), or x itself below 2^-26.
        for i in 0..N {
            let xi = x[i];
            let s = k_sin2(xi, 0.0).0;
            out[i] = if high(xi) & 0x7fffffff < 0x3e500000 {
                xi
            } else {
                s
            };
        }
        return out;
    }
    let mut ok = [true; N];
    for i in 0..N {
        let xi = x[i];
        let ix = high(xi) & 0x7fffffff;
        let (n, y0, y1, good) = reduce(xi);
        let (s0, s1) = k_sin2(y0, y1);
        let s = if ix <= 0x3fe921fb { s0 } else { s1 };
        let c = k_cos(y0, y1);
        // n & 3 = 0: s, 1: c, 2: -s, 3: -c.
        let mut o = flip(if n & 1 != 0 { c } else { s }, n & 2 != 0);
        if ix < 0x3e500000 {
            o = xi;
        }
        out[i] = o;
        ok[i] = good;
    }
    for i in 0..N {
        if !ok[i] {
            out[i] = sin(x[i]);
        }
    }
    out
}

/// [`tan`] of every lane, bit for bit.
///
/// ```
/// use rgfacl_math::{lanes::tan_lanes, tan};
/// let x = [-0.5, -0.1, 0.7, 1.0];
/// assert_eq!(tan_lanes(&x).map(f64::to_bits), x.map(|v| tan(v).to_bits()));
/// ```
#[inline(always)]
pub fn tan_lanes<const N: usize>(x: &[f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    if x.iter().all(|v| high(*v) & 0x7fffffff <= 0x3fe921fb) {
        // |x| ~<= pi/4 everywhere: k_tan(x, 0, 0), or x itself below 2^-27.
        for i in 0..N {
            let xi = x[i];
            let t = k_tan::<false>(xi, 0.0, false);
            out[i] = if high(xi) & 0x7fffffff < 0x3e400000 {
                xi
            } else {
                t
            };
        }
        return out;
    }
    let mut ok = [true; N];
    for i in 0..N {
        let xi = x[i];
        let ix = high(xi) & 0x7fffffff;
        let (n, y0, y1, good) = reduce(xi);
        let t = k_tan::<true>(y0, y1, n & 1 != 0);
        out[i] = if ix < 0x3e400000 { xi } else { t };
        ok[i] = good;
    }
    for i in 0..N {
        if !ok[i] {
            out[i] = tan(x[i]);
        }
    }
    out
}

/// `atan_dd(x, xlo)` of `atan.rs` for finite $0 \le x < 2^{66}$.
#[inline(always)]
fn atan_dd(x: f64, xlo: f64) -> (f64, f64) {
    let corr = xlo / (1.0 + x * x);
    let ix = high(x) & 0x7fff_ffff;
    let id = if ix < 0x3fdc_0000 {
        -1
    } else if ix < 0x3fe6_0000 {
        0
    } else if ix < 0x3ff3_0000 {
        1
    } else if ix < 0x4003_8000 {
        2
    } else {
        3
    };
    // Every candidate computed, the lane's kept.
    let pick = |c: [f64; 5]| -> f64 {
        let mut v = c[0];
        for j in 0..4 {
            v = if id == j as i32 { c[j + 1] } else { v };
        }
        v
    };
    let num = pick([x, 2. * x - 1., x - 1., x - 1.5, -1.]);
    let den = pick([1.0, 2. + x, x + 1., 1. + 1.5 * x, x]);
    // x / 1.0 is x.
    let r = num / den;
    let z = r * r;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    // id < 0
    let s = r * (s1 + s2) - corr;
    let hi0 = r - s;
    let lo0 = (r - hi0) - s;
    // id >= 0
    let a = pick([0.0, ATANHI[0], ATANHI[1], ATANHI[2], ATANHI[3]]);
    let alo = pick([0.0, ATANLO[0], ATANLO[1], ATANLO[2], ATANLO[3]]);
    let b = ((r * (s1 + s2) - alo) - corr) - r;
    let hi1 = a - b;
    let lo1 = (a - hi1) - b;
    if id < 0 {
        (hi0, lo0)
    } else {
        (hi1, lo1)
    }
}

/// Whether [`atan2_lanes`] computes `atan2(y, x)` on its lane-wise path (rather than by the
/// scalar function): both finite and non-zero, away from overflow and underflow, `x != 1`,
/// $|y/x|$ within $2^{64}$ and, for $x < 0$, above $2^{-64}$.
#[doc(hidden)]
#[inline(always)]
pub fn atan2_fast(y: f64, x: f64) -> bool {
    let hx = high(x);
    let lx = x.to_bits() as u32;
    let m = ((high(y) >> 31) & 1) | ((hx >> 30) & 2);
    let ix = hx & 0x7fffffff;
    let iy = high(y) & 0x7fffffff;
    ((hx.wrapping_sub(0x3ff00000)) | lx) != 0
        && ix > 0x2000_0000
        && ix < 0x5fe0_0000
        && iy > 0x2000_0000
        && iy < 0x5fe0_0000
        && ix.wrapping_add(64 << 20) >= iy
        && !((m & 2 != 0) && iy.wrapping_add(64 << 20) < ix)
}

/// Whether the trig functions compute `x`'s lane on their lane-wise path (rather than by the
/// scalar function): below $2^{20}\pi/2$ in magnitude and, in `rem_pio2`'s medium case, one
/// Cody–Waite step enough.
#[doc(hidden)]
#[inline(always)]
pub fn trig_fast(x: f64) -> bool {
    reduce(x).3
}

#[inline(always)]
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a;
    let hi = c - (c - a);
    (hi, a - hi)
}

/// [`atan2`]`(y[i], x[i])` of every lane, bit for bit.
///
/// ```
/// use rgfacl_math::{atan2, lanes::atan2_lanes};
/// let (y, x) = ([1.0, -3.0, 0.5, -2.0], [2.0, -1.0, -4.0, 7.0]);
/// let want: Vec<u64> = (0..4).map(|i| atan2(y[i], x[i]).to_bits()).collect();
/// assert_eq!(atan2_lanes(&y, &x).map(f64::to_bits).to_vec(), want);
/// ```
#[inline(always)]
pub fn atan2_lanes<const N: usize>(y: &[f64; N], x: &[f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    let mut ok = [true; N];
    for i in 0..N {
        let (yi, xi) = (y[i], x[i]);
        let m = ((high(yi) >> 31) & 1) | ((high(xi) >> 30) & 2);
        let good = atan2_fast(yi, xi);
        let (ay, ax) = (yi.abs(), xi.abs());
        let q = ay / ax;
        let p = q * ax;
        let ((qh, ql), (bh, bl)) = (split(q), split(ax));
        let e = ((qh * bh - p) + qh * bl + ql * bh) + ql * bl;
        let (zh, zl) = atan_dd(q, ((ay - p) - e) / ax);
        let s = PI - zh;
        let bb = s - PI;
        let e = (PI - (s - bb)) + (-zh - bb);
        let pi_minus = s + (e + (PI_LO - zl));
        // m = 0: z, 1: -z, 2: pi - z, 3: -(pi - z).
        out[i] = flip(if m & 2 != 0 { pi_minus } else { zh + zl }, m & 1 != 0);
        ok[i] = good;
    }
    for i in 0..N {
        if !ok[i] {
            out[i] = atan2(y[i], x[i]);
        }
    }
    out
}
