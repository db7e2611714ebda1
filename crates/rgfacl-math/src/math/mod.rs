//! The one place every transcendental function behind a result comes from: the same bits on
//! every IEEE-754 target, whatever the operating system, C library or CPU.
//!
//! The platform's `f64::exp`, `sin`, `cos`, `tan`, `atan2`, `ln`, `powi`/`powf` and `hypot` are
//! calls into its C maths library (glibc, Apple's libm, the MSVC runtime), whose results differ
//! between libraries in the last bit, and glibc itself picks an FMA or a non-FMA variant at run
//! time from the CPU. A last bit is enough: training is chaotic, and one ulp early in a trial
//! gives another trajectory, another capture rate and another table. So the FIS, the learners,
//! the exploration noise, the schedules, the game and the strategies call these instead.
//!
//! | function | algorithm | source |
//! |---|---|---|
//! | [`exp`], [`exp_lanes`] | fdlibm `e_exp.c`, with round-to-nearest reduction (see [`exp`]'s module) | Sun Microsystems; FreeBSD msun |
//! | [`ln`], [`ln_1p`] | fdlibm `e_log.c`, `s_log1p.c` | as above, through the Rust `libm` crate 0.2.16 |
//! | [`sin`], [`cos`], [`sin_cos`], [`tan`] | fdlibm `k_sin.c`, `k_cos.c`, `k_tan.c` after `e_rem_pio2.c` / `k_rem_pio2.c` (Payne–Hanek beyond $2^{20}\pi/2$) | as above |
//! | [`atan`], [`atan2`] | fdlibm `s_atan.c`, `e_atan2.c` | as above |
//! | [`hypot`] | musl `hypot.c` (exact squares by Dekker's split) | musl, through `libm` 0.2.16 |
//! | [`powi`] | binary powering, as LLVM's `__powidf2` does it (so `powi` keeps its old bits) | compiler-rt / compiler-builtins |
//! | [`standard_normal`] | the ziggurat of `rand_distr` 0.5 with this module's `exp` and `ln` | Marsaglia & Tsang (2000); `rand_distr` |
//!
//! The fdlibm functions are below 1 ulp (their authors' error analyses; the tests check it
//! against a 128-bit reference over the ranges the game and the FIS reach). The code is plain
//! Rust of `+ - * /`, `sqrt` and bit operations: IEEE-754 defines each of those to the bit, and
//! Rust never fuses a multiply and an add into an FMA unless asked (nothing here asks), so the
//! same source gives the same bits everywhere. The exception is a target that computes doubles
//! in x87 extended precision (32-bit x86 without SSE2), which no IEEE double code is exact on.
//! The code is vendored, not a dependency, so `cargo update` cannot change a bit; the
//! golden-digest test of the results notices if anything here does.
//!
//! The fdlibm notice, kept as its authors ask: Copyright (C) 1993, 2004 by Sun Microsystems,
//! Inc. All rights reserved. Developed at SunSoft, a Sun Microsystems, Inc. business.
//! Permission to use, copy, modify, and distribute this software is freely granted, provided
//! that this notice is preserved. The Rust `libm` crate, from which the ports are taken (the
//! `i!`/`force_eval!` helper macros written out, tests dropped), is MIT-licensed, (c) the Rust
//! project developers and musl's authors.

// The published constants are kept digit for digit as their sources print them.
#[allow(clippy::excessive_precision)]
mod exp;
#[allow(clippy::all)]
mod fdlibm;
mod normal;
#[allow(clippy::excessive_precision)]
mod ziggurat_tables;

pub use exp::{exp, exp_lanes, FAST as EXP_FAST};
pub use fdlibm::{atan, atan2, cos, hypot, log as ln, log1p as ln_1p, sin, sincos as sin_cos, tan};
pub use normal::standard_normal;

/// $a^n$ for an integer $n$ by binary powering, the operations of LLVM's `__powidf2` (what
/// `f64::powi` calls for a run-time exponent) in its order, so it gives `powi`'s bits.
///
/// ```
/// use rgfacl_math::powi;
/// assert_eq!(powi(0.99, 3), 0.99 * 0.99 * 0.99);
/// assert_eq!(powi(2.0, -2), 0.25);
/// assert_eq!(powi(5.0, 0), 1.0);
/// ```
#[inline]
pub fn powi(a: f64, n: i32) -> f64 {
    let recip = n < 0;
    let mut pow = n.unsigned_abs();
    let mut a = a;
    let mut r = 1.0;
    loop {
        if pow & 1 != 0 {
            r *= a;
        }
        pow >>= 1;
        if pow == 0 {
            break;
        }
        a *= a;
    }
    if recip {
        1.0 / r
    } else {
        r
    }
}

/// $\lfloor x \rfloor$ for the finite values `rem_pio2_large` takes (below $2^{24}$ in
/// magnitude), exactly, without the platform's `floor`.
#[inline]
fn floor(x: f64) -> f64 {
    debug_assert!(x.abs() < 4_503_599_627_370_496.0);
    let t = x as i64 as f64;
    if t > x {
        t - 1.0
    } else {
        t
    }
}

/// $x \cdot 2^n$ (musl's `scalbn`).
fn scalbn(mut x: f64, mut n: i32) -> f64 {
    let x1p1023 = f64::from_bits(0x7fe0_0000_0000_0000);
    let x1p53 = f64::from_bits(0x4340_0000_0000_0000);
    let x1p_1022 = f64::from_bits(0x0010_0000_0000_0000);
    if n > 1023 {
        x *= x1p1023;
        n -= 1023;
        if n > 1023 {
            x *= x1p1023;
            n -= 1023;
            if n > 1023 {
                n = 1023;
            }
        }
    } else if n < -1022 {
        // Scale by 2^-1022 * 2^53 at a time, so that a subnormal result is rounded once.
        x *= x1p_1022 * x1p53;
        n += 1022 - 53;
        if n < -1022 {
            x *= x1p_1022 * x1p53;
            n += 1022 - 53;
            if n < -1022 {
                n = -1022;
            }
        }
    }
    x * f64::from_bits(((0x3ff + n) as u64) << 52)
}
