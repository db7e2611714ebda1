//! `rgfacl_math`: the lane-wise exponential is the scalar one bit for bit, the special
//! values are IEEE's, the normal sampler draws what `rand_distr` draws, `powi` is `f64::powi`,
//! and a golden digest pins every function's output over a fixed sample of inputs, so that no
//! change of the module (a constant, a reordered operation, a dependency update) goes unnoticed.
//! Accuracy against a high-precision reference is checked from Python (`test_math.py`, mpmath).
//!
//! After a deliberate change of the module: `RGFACL_BLESS=1 cargo test -p rgfacl-math --test math`
//! rewrites `tests/golden/math.sha256`; the commit says why.

use proptest::prelude::*;
use rand::{Rng, RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rgfacl_math as math;
use sha2::{Digest, Sha256};

fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Any bits (mostly far outside the fast range), a FIS-like range that crosses the
    /// subnormal boundary, and the fast range alone: every lane equals `exp` of it.
    #[test]
    fn exp_lanes_is_exp_bit_for_bit(
        bits in prop::array::uniform8(any::<u64>()),
        wide in prop::array::uniform8(-800.0f64..720.0),
        fast in prop::array::uniform8(-708.0f64..=708.0),
        fis in prop::array::uniform6(-60.0f64..=0.0),
    ) {
        for xs in [bits.map(f64::from_bits), wide, fast] {
            let mut v = xs;
            math::exp_lanes(&mut v);
            for (a, x) in v.iter().zip(xs) {
                prop_assert!(same(*a, math::exp(x)), "exp_lanes({x:e}) = {a:e}, exp = {:e}", math::exp(x));
            }
        }
        let mut v = fis;
        math::exp_lanes(&mut v);
        for (a, x) in v.iter().zip(fis) {
            prop_assert!(same(*a, math::exp(x)));
        }
    }

    #[test]
    fn sin_cos_is_sin_and_cos(x in any::<u64>().prop_map(f64::from_bits), y in -10.0f64..10.0) {
        for v in [x, y] {
            let (s, c) = math::sin_cos(v);
            prop_assert!(same(s, math::sin(v)) && same(c, math::cos(v)), "{v:e}");
        }
    }

    /// The same binary powering as LLVM's `__powidf2`, so the schedules keep `powi`'s bits.
    #[test]
    fn powi_is_std_powi(a in -10.0f64..10.0, n in -60i32..60) {
        prop_assert!(same(math::powi(a, n), a.powi(std::hint::black_box(n))));
    }
}

#[test]
fn special_values_are_ieee() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let tiny = f64::from_bits(1); // the smallest subnormal
    let pi = std::f64::consts::PI;
    // (got, want) pairs compared bit for bit (NaN: any NaN).
    let cases: &[(&str, f64, f64)] = &[
        ("exp(0)", math::exp(0.0), 1.0),
        ("exp(-0)", math::exp(-0.0), 1.0),
        ("exp(inf)", math::exp(inf), inf),
        ("exp(-inf)", math::exp(-inf), 0.0),
        ("exp(710)", math::exp(710.0), inf),
        ("exp(-746)", math::exp(-746.0), 0.0),
        ("exp(tiny)", math::exp(tiny), 1.0),
        ("exp(-tiny)", math::exp(-tiny), 1.0),
        ("exp(nan)", math::exp(nan), nan),
        ("ln(1)", math::ln(1.0), 0.0),
        ("ln(0)", math::ln(0.0), -inf),
        ("ln(-0)", math::ln(-0.0), -inf),
        ("ln(-1)", math::ln(-1.0), nan),
        ("ln(inf)", math::ln(inf), inf),
        ("ln(nan)", math::ln(nan), nan),
        ("ln(tiny)", math::ln(tiny), -744.440_071_921_381_2),
        ("ln_1p(0)", math::ln_1p(0.0), 0.0),
        ("ln_1p(-0)", math::ln_1p(-0.0), -0.0),
        ("ln_1p(-1)", math::ln_1p(-1.0), -inf),
        ("ln_1p(-2)", math::ln_1p(-2.0), nan),
        ("ln_1p(tiny)", math::ln_1p(tiny), tiny),
        ("sin(0)", math::sin(0.0), 0.0),
        ("sin(-0)", math::sin(-0.0), -0.0),
        ("sin(tiny)", math::sin(tiny), tiny),
        ("sin(-tiny)", math::sin(-tiny), -tiny),
        ("sin(inf)", math::sin(inf), nan),
        ("sin(nan)", math::sin(nan), nan),
        ("cos(0)", math::cos(0.0), 1.0),
        ("cos(-0)", math::cos(-0.0), 1.0),
        ("cos(-inf)", math::cos(-inf), nan),
        ("tan(0)", math::tan(0.0), 0.0),
        ("tan(-0)", math::tan(-0.0), -0.0),
        ("tan(tiny)", math::tan(tiny), tiny),
        ("tan(inf)", math::tan(inf), nan),
        ("atan(inf)", math::atan(inf), pi / 2.0),
        ("atan(-0)", math::atan(-0.0), -0.0),
        ("atan2(0, 0)", math::atan2(0.0, 0.0), 0.0),
        ("atan2(-0, 0)", math::atan2(-0.0, 0.0), -0.0),
        ("atan2(0, -0)", math::atan2(0.0, -0.0), pi),
        ("atan2(-0, -0)", math::atan2(-0.0, -0.0), -pi),
        ("atan2(1, 0)", math::atan2(1.0, 0.0), pi / 2.0),
        ("atan2(0, -1)", math::atan2(0.0, -1.0), pi),
        ("atan2(inf, inf)", math::atan2(inf, inf), pi / 4.0),
        ("atan2(nan, 1)", math::atan2(nan, 1.0), nan),
        ("hypot(3, 4)", math::hypot(3.0, 4.0), 5.0),
        ("hypot(inf, nan)", math::hypot(inf, nan), inf),
        ("hypot(nan, 1)", math::hypot(nan, 1.0), nan),
        ("powi(0, -1)", math::powi(0.0, -1), inf),
    ];
    for &(what, got, want) in cases {
        let ok = if want.is_nan() {
            got.is_nan()
        } else {
            same(got, want)
        };
        assert!(ok, "{what} = {got:e} ({:#x}), want {want:e}", got.to_bits());
    }
    // Results that must stay finite and in range for huge finite arguments (Payne-Hanek).
    for x in [1e22, -1e300, f64::MAX, 2f64.powi(1000) * 1.234] {
        let (s, c) = (math::sin(x), math::cos(x));
        assert!(
            s.abs() <= 1.0 && c.abs() <= 1.0 && (s * s + c * c - 1.0).abs() < 1e-15,
            "{x:e}"
        );
        assert!(math::tan(x).is_finite(), "{x:e}");
    }
    // exp's subnormal results are subnormal, not flushed.
    assert!(math::exp(-740.0) > 0.0 && math::exp(-740.0) < f64::MIN_POSITIVE);
    assert!(math::exp(709.7).is_finite());
}

/// Draw for draw the same stream as `rand_distr::StandardNormal` on the same generator (the
/// wedge test and the tail are included: 10^5 draws take both many times).
#[test]
fn the_normal_sampler_draws_what_rand_distr_draws() {
    let mut ours = ChaCha8Rng::seed_from_u64(3);
    let mut theirs = ours.clone();
    for i in 0..100_000 {
        let a = math::standard_normal(&mut ours);
        let b: f64 = StandardNormal.sample(&mut theirs);
        assert!(same(a, b), "draw {i}: {a} against rand_distr's {b}");
    }
    assert_eq!(
        ours.next_u64(),
        theirs.next_u64(),
        "the generators drifted apart"
    );
}

/// Inputs for one function: the ranges the game and the FIS reach, the wide range and raw bit
/// patterns (NaNs, infinities, subnormals, huge values included).
fn inputs(seed: u64, n: usize, ranges: &[(f64, f64)]) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut v = Vec::with_capacity(n);
    for i in 0..n {
        let x = match i % (ranges.len() + 1) {
            k if k < ranges.len() => {
                let (lo, hi) = ranges[k];
                lo + (hi - lo) * rng.random::<f64>()
            }
            _ => f64::from_bits(rng.next_u64()),
        };
        v.push(x);
    }
    v
}

fn digest(outputs: impl Iterator<Item = f64>) -> String {
    let mut h = Sha256::new();
    for y in outputs {
        // Every NaN hashes alike: the bits of a NaN payload are not promised.
        let b = if y.is_nan() {
            f64::NAN.to_bits()
        } else {
            y.to_bits()
        };
        h.update(b.to_le_bytes());
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

#[test]
fn every_function_matches_its_golden_digest() {
    const N: usize = 1 << 17;
    let angle = [(-3.5, 3.5), (-0.6, 0.6), (-1e3, 1e3)];
    let mut rows = Vec::new();
    type Unary<'a> = (&'a str, fn(f64) -> f64, &'a [(f64, f64)]);
    let unary: [Unary; 7] = [
        (
            "exp",
            math::exp,
            &[(-60.0, 0.0), (-746.0, 710.0), (-1.0, 1.0)],
        ),
        ("ln", math::ln, &[(0.0, 1.0), (1.0, 1e6)]),
        ("ln_1p", math::ln_1p, &[(-1.0, 1.0), (-1e-9, 1e-9)]),
        ("sin", math::sin, &angle),
        ("cos", math::cos, &angle),
        ("tan", math::tan, &[(-0.6, 0.6), (-1.6, 1.6), (-1e3, 1e3)]),
        ("atan", math::atan, &[(-20.0, 20.0), (-1e6, 1e6)]),
    ];
    for (i, (name, f, ranges)) in unary.into_iter().enumerate() {
        let xs = inputs(100 + i as u64, N, ranges);
        rows.push(format!("{name} {}", digest(xs.iter().map(|&x| f(x)))));
    }
    type Binary<'a> = (&'a str, fn(f64, f64) -> f64);
    let binary: [Binary; 2] = [("atan2", math::atan2), ("hypot", math::hypot)];
    for (i, (name, f)) in binary.into_iter().enumerate() {
        let ys = inputs(200 + i as u64, N, &[(-15.0, 15.0), (-1e-3, 1e-3)]);
        let xs = inputs(300 + i as u64, N, &[(-15.0, 15.0), (-1e3, 1e3)]);
        rows.push(format!(
            "{name} {}",
            digest(ys.iter().zip(&xs).map(|(&y, &x)| f(y, x)))
        ));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(400);
    let normals: Vec<f64> = (0..N).map(|_| math::standard_normal(&mut rng)).collect();
    rows.push(format!("standard_normal {}", digest(normals.into_iter())));
    golden("math.sha256", "outputs", &(rows.join("\n") + "\n"));
}

/// Compare `got` with `tests/golden/NAME`, or rewrite it under `RGFACL_BLESS`.
fn golden(name: &str, what: &str, got: &str) {
    let path = format!("{}/tests/golden/{name}", env!("CARGO_MANIFEST_DIR"));
    if std::env::var_os("RGFACL_BLESS").is_some() {
        std::fs::write(&path, got).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&path).expect("the golden file");
    assert!(
        got == want,
        "the maths module's {what} changed:\n{got}\nagainst the golden {name}\n{want}\n\
         (a deliberate change: RGFACL_BLESS=1 cargo test -p rgfacl-math --test math, and say why)"
    );
}

/// The module's source, file by file: some constants (a polynomial's last coefficient, a
/// Payne-Hanek table word) change no output over any sample a test can afford, yet a change of
/// one of them in its last bit is a change of the algorithm. Line endings are normalised.
#[test]
fn the_module_source_matches_its_golden_digest() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/src/math");
    let mut files = Vec::new();
    let mut stack = vec![std::path::PathBuf::from(root)];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                files.push(p);
            }
        }
    }
    files.sort();
    let mut rows = String::new();
    for p in &files {
        let text = std::fs::read_to_string(p).unwrap().replace("\r\n", "\n");
        let h = Sha256::digest(text.as_bytes());
        let rel = p
            .strip_prefix(root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        let hex: String = h.iter().map(|b| format!("{b:02x}")).collect();
        rows.push_str(&format!("{rel} {hex}\n"));
    }
    golden("math-source.sha256", "source", &rows);
}
