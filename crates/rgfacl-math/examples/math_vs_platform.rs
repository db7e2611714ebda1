//! How often this platform's maths library (what `f64::exp`, `sin`, ... call) and
//! `rgfacl_math` give different bits, over 10^6 inputs per function in the ranges the game
//! and the FIS reach. The differences are last-bit ones (both are within 1 ulp); they are why a
//! result used to depend on the machine.
//!
//! `cargo run --release -p rgfacl-math --example math_vs_platform [N]`

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rgfacl_math as math;

fn main() {
    let n: usize = match std::env::args().nth(1).map(|a| a.parse()) {
        None => 1_000_000,
        Some(Ok(n)) if n > 0 => n,
        Some(_) => {
            eprintln!("usage: math_vs_platform [N > 0]");
            std::process::exit(2);
        }
    };
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut draw = |lo: f64, hi: f64| -> Vec<f64> {
        (0..n)
            .map(|_| lo + (hi - lo) * rng.random::<f64>())
            .collect()
    };
    type Unary = (&'static str, (f64, f64), fn(f64) -> f64, fn(f64) -> f64);
    let unary: [Unary; 8] = [
        ("exp (FIS exponents)", (-60.0, 0.0), math::exp, f64::exp),
        ("exp (wide)", (-745.0, 709.0), math::exp, f64::exp),
        ("ln", (1e-300, 1.0), math::ln, f64::ln),
        ("ln_1p", (-0.9, 1.0), math::ln_1p, f64::ln_1p),
        ("sin (headings)", (-3.2, 3.2), math::sin, f64::sin),
        ("cos (headings)", (-3.2, 3.2), math::cos, f64::cos),
        ("tan (steering)", (-1.0, 1.0), math::tan, f64::tan),
        ("atan", (-20.0, 20.0), math::atan, f64::atan),
    ];
    println!("| function | range | inputs | differ from the platform's |");
    println!("|---|---|---|---|");
    for (name, (lo, hi), ours, platform) in unary {
        let xs = draw(lo, hi);
        let d = xs
            .iter()
            .filter(|&&x| ours(x).to_bits() != platform(x).to_bits())
            .count();
        println!(
            "| {name} | [{lo:e}, {hi:e}] | {n} | {d} ({:.3} %) |",
            100.0 * d as f64 / n as f64
        );
    }
    let (ys, xs) = (draw(-15.0, 15.0), draw(-15.0, 15.0));
    for (name, ours, platform) in [
        (
            "atan2",
            math::atan2 as fn(f64, f64) -> f64,
            f64::atan2 as fn(f64, f64) -> f64,
        ),
        ("hypot", math::hypot, f64::hypot),
    ] {
        let d = ys
            .iter()
            .zip(&xs)
            .filter(|(&y, &x)| ours(y, x).to_bits() != platform(y, x).to_bits())
            .count();
        println!(
            "| {name} | [-15, 15]^2 | {n} | {d} ({:.3} %) |",
            100.0 * d as f64 / n as f64
        );
    }
}
