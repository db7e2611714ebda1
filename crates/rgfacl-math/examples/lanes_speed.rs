//! ns per value, scalar against lane-wise (8 lanes), of `sin_cos`, `sin`, `tan` and `atan2` on
//! the game's ranges, baseline target and (where the processor has it) AVX2.
//!
//! `cargo run --release -p rgfacl-math --example lanes_speed`

use std::hint::black_box;
use std::time::Instant;

use rgfacl_math::lanes::{atan2_lanes, sin_cos_lanes, sin_lanes, tan_lanes};
use rgfacl_math::{atan2, sin, sin_cos, tan};

const K: usize = 8;
const N: usize = 1 << 12;

fn inputs(scale: f64) -> Vec<[f64; K]> {
    let mut s = 0x2545_f491_4f6c_dd1du64;
    (0..N)
        .map(|_| {
            std::array::from_fn(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                scale * ((s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0)
            })
        })
        .collect()
}

/// ns per value of `$body` run over every input, `$reps` times.
macro_rules! ns {
    ($reps:expr, $body:expr) => {{
        let t0 = Instant::now();
        for _ in 0..$reps {
            $body;
        }
        t0.elapsed().as_secs_f64() * 1e9 / ($reps * N * K) as f64
    }};
}

#[inline(always)]
fn time(name: &str, xs: &[[f64; K]], ys: &[[f64; K]], reps: usize) {
    let (sc, ln) = match name {
        "sin_cos" => (
            ns!(
                reps,
                xs.iter().for_each(|x| {
                    black_box(x.map(sin_cos));
                })
            ),
            ns!(
                reps,
                xs.iter().for_each(|x| {
                    black_box(sin_cos_lanes(x));
                })
            ),
        ),
        "sin" => (
            ns!(
                reps,
                xs.iter().for_each(|x| {
                    black_box(x.map(sin));
                })
            ),
            ns!(
                reps,
                xs.iter().for_each(|x| {
                    black_box(sin_lanes(x));
                })
            ),
        ),
        "tan" => (
            ns!(
                reps,
                xs.iter().for_each(|x| {
                    black_box(x.map(tan));
                })
            ),
            ns!(
                reps,
                xs.iter().for_each(|x| {
                    black_box(tan_lanes(x));
                })
            ),
        ),
        _ => (
            ns!(
                reps,
                xs.iter().zip(ys).for_each(|(x, y)| {
                    black_box(std::array::from_fn::<f64, K, _>(|i| atan2(y[i], x[i])));
                })
            ),
            ns!(
                reps,
                xs.iter().zip(ys).for_each(|(x, y)| {
                    black_box(atan2_lanes(y, x));
                })
            ),
        ),
    };
    println!("{name:8} scalar {sc:5.1} ns, lanes {ln:5.1} ns per value");
}

#[inline(always)]
fn all(reps: usize) {
    let (a, t, c, d) = (
        inputs(4.0 * std::f64::consts::PI),
        inputs(1.0),
        inputs(1e4),
        inputs(1e4),
    );
    time("sin_cos", &a, &a, reps);
    time("sin", &t, &t, reps);
    time("tan", &t, &t, reps);
    time("atan2", &c, &d, reps);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn all_avx2(reps: usize) {
    all(reps)
}

fn main() {
    black_box((
        probe_sin_cos as fn(_) -> _,
        probe_tan as fn(_) -> _,
        probe_atan2 as fn(_, _) -> _,
    ));
    println!("baseline");
    all(50);
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        println!("avx2");
        // SAFETY: the processor has AVX2.
        unsafe { all_avx2(50) };
    }
}

#[inline(never)]
pub fn probe_sin_cos(x: &[f64; K]) -> ([f64; K], [f64; K]) {
    sin_cos_lanes(x)
}
#[inline(never)]
pub fn probe_tan(x: &[f64; K]) -> [f64; K] {
    tan_lanes(x)
}
#[inline(never)]
pub fn probe_atan2(y: &[f64; K], x: &[f64; K]) -> [f64; K] {
    atan2_lanes(y, x)
}
