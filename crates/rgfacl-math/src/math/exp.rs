//! The exponential, in one branch-free core shared by the scalar function and the lane-wise one.
//!
//! The algorithm is fdlibm's `e_exp.c` (Sun Microsystems, 1993/2004; FreeBSD msun; musl's
//! `exp.c` form of the last step): $x = k \ln 2 + r$ with $|r| \le \tfrac12 \ln 2$, $\ln 2$ split in
//! two parts so that $k \cdot \mathrm{ln2_{hi}}$ is exact, $e^r$ from the degree-5 Remez
//! polynomial $R(r^2)$ as $1 + r + r\,c(r)/(2 - c(r))$, then $2^k$. fdlibm's error bound (below
//! 1 ulp) carries over. One change of form, not of method: $k$ is $x/\ln 2$ rounded to nearest
//! by adding and subtracting $1.5 \cdot 2^{52}$ (the way fdlibm's `rem_pio2` rounds), for every
//! $|x|$, where fdlibm takes $k = 0$ below $\tfrac12\ln 2$, $\pm 1$ below $\tfrac32 \ln 2$ and
//! truncates $x/\ln 2 \pm \tfrac12$ beyond: the same $k$ but at exact ties, so the result
//! differs from fdlibm's in rare last bits and is as accurate. No branch depends on $x$ inside
//! [`FAST`], which is what lets [`exp_lanes`] run the very same operations side by side.
//!
//! Original notice of `e_exp.c`: Copyright (C) 2004 by Sun Microsystems, Inc. All rights
//! reserved. Permission to use, copy, modify, and distribute this software is freely granted,
//! provided that this notice is preserved.

use super::scalbn;

const LN2HI: f64 = f64::from_bits(0x3fe62e42_fee00000); // 6.931_471_803_691_238_164_90e-1
const LN2LO: f64 = f64::from_bits(0x3dea39ef_35793c76); // 1.908_214_929_270_587_700_02e-10
const INVLN2: f64 = f64::from_bits(0x3ff71547_652b82fe); // 1.442_695_040_888_963_387_00e0
const P1: f64 = f64::from_bits(0x3fc55555_5555553e); // 1.666_666_666_666_660_190_37e-1
const P2: f64 = f64::from_bits(0xbf66c16c_16bebd93); // -2.777_777_777_701_559_338_42e-3
const P3: f64 = f64::from_bits(0x3f11566a_af25de2c); // 6.613_756_321_437_934_361_17e-5
const P4: f64 = f64::from_bits(0xbebbbd41_c5d26bf1); // -1.653_390_220_546_525_153_90e-6
const P5: f64 = f64::from_bits(0x3e663769_72bea4d0); // 4.138_136_797_057_238_460_39e-8
/// $1.5 \cdot 2^{52}$: adding it rounds a number of magnitude below $2^{51}$ to an integer.
const SHIFT: f64 = 6_755_399_441_055_744.0;

/// The inputs whose exponential [`core`] computes directly: $|x| \le 708$, where $k$ lies in
/// $[-1022, 1022]$ and $e^x$ is a normal number, so $2^k$ is an exponent add.
pub const FAST: f64 = 708.0;

/// The reduction and the rational approximation: $e^x = 2^k y$ with $y \in [0.70, 1.42]$.
#[inline(always)]
fn reduce(x: f64) -> (f64, i64) {
    let t = x * INVLN2 + SHIFT;
    let k = t.to_bits().wrapping_sub(SHIFT.to_bits()) as i64;
    let kf = t - SHIFT;
    let hi = x - kf * LN2HI; // exact: ln2hi has 32 trailing zero bits and |k| < 2^11
    let lo = kf * LN2LO;
    let r = hi - lo;
    let rr = r * r;
    let c = r - rr * (P1 + rr * (P2 + rr * (P3 + rr * (P4 + rr * P5))));
    (1.0 + (r * c / (2.0 - c) - lo + hi), k)
}

/// $e^x$ for $|x| \le$ [`FAST`] (NaN excluded): straight-line arithmetic, no branch.
#[inline(always)]
fn core(x: f64) -> f64 {
    let (y, k) = reduce(x);
    // Adding k to y's exponent is exact for the results in range.
    f64::from_bits((y.to_bits() as i64).wrapping_add(k << 52) as u64)
}

/// $e^x$, to within 1 ulp. `exp(0) = 1` exactly, `exp(-inf) = 0`, `exp(inf) = inf`, NaN for NaN,
/// overflow to `inf` above 709.78, gradual underflow to 0 below -708.4.
///
/// ```
/// use rgfacl_math::exp;
/// assert_eq!(exp(0.0), 1.0);
/// // fdlibm's known case: e rounded up, 1 ulp from the correctly rounded constant.
/// assert_eq!(exp(1.0).to_bits(), std::f64::consts::E.to_bits() + 1);
/// assert_eq!(exp(f64::NEG_INFINITY), 0.0);
/// ```
#[inline]
pub fn exp(x: f64) -> f64 {
    if x.abs() <= FAST {
        core(x)
    } else {
        exp_outside(x)
    }
}

/// The rare inputs of [`exp`]: NaN, overflow, results near or below the smallest normal.
#[cold]
#[inline(never)]
fn exp_outside(x: f64) -> f64 {
    if x.is_nan() {
        return x;
    }
    if x > 709.782_712_893_383_973_096 {
        return x * f64::from_bits(0x7fe0_0000_0000_0000); // inf, or inf for finite overflow
    }
    if x < -745.133_219_101_941_108_42 {
        return 0.0;
    }
    // 708 < |x|: the same reduction, with fdlibm's scaling (exact for normal results, one
    // rounding for subnormal ones).
    let (y, k) = reduce(x);
    scalbn(y, k as i32)
}

/// [`exp`] of every lane, in place: bit for bit what `exp` gives each lane, by construction (the
/// same [`core`] on every lane when all lie within [`FAST`], `exp` lane by lane otherwise).
/// Laid out so that the compiler runs the lanes in SIMD registers.
///
/// ```
/// use rgfacl_math::{exp, exp_lanes};
/// let mut x = [-3.0, -0.5, 0.0, 2.5];
/// let want = x.map(exp);
/// exp_lanes(&mut x);
/// assert_eq!(x.map(f64::to_bits), want.map(f64::to_bits));
/// ```
#[inline(always)]
pub fn exp_lanes<const N: usize>(x: &mut [f64; N]) {
    if x.iter().all(|v| v.abs() <= FAST) {
        for v in x.iter_mut() {
            *v = core(*v);
        }
    } else {
        for v in x.iter_mut() {
            *v = exp(*v);
        }
    }
}
