//! ns per game step, scalar (`Game::checked_step` lane by lane) against `lanes::step_lanes`
//! (8 lanes), the classical pursuer and the simple evader steering, the default game (exact
//! arc), on one thread; both run the same games and check the same final states.
//!
//! `cargo run --release -p pe-sim --example step_lanes -- [STEPS] [euler]`

use std::time::Instant;

use pe_sim::config::{GameConfig, Integrator};
use pe_sim::game::{Game, Side};
use pe_sim::lanes::step_lanes;
use pe_sim::strategy::Strategy;

const K: usize = 8;

#[inline(always)]
fn steer(games: &[Game; K]) -> ([f64; K], [f64; K]) {
    (
        std::array::from_fn(|l| Strategy::Classical.steer(&games[l], Side::Pursuer) * 0.7),
        std::array::from_fn(|l| Strategy::SimpleEvader.steer(&games[l], Side::Evader) * 0.9),
    )
}

#[inline(always)]
fn run(games: &mut [Game; K], steps: usize, lanes: bool) -> f64 {
    let start: [Game; K] = games.clone();
    let t0 = Instant::now();
    for t in 0..steps {
        if t % 500 == 0 {
            *games = start.clone();
        }
        let (u_p, u_e) = steer(games);
        if lanes {
            std::hint::black_box(step_lanes(games, &[true; K], &u_p, &u_e));
        } else {
            for l in 0..K {
                std::hint::black_box(games[l].checked_step(u_p[l], u_e[l]).ok());
            }
        }
    }
    t0.elapsed().as_secs_f64() * 1e9 / (steps * K) as f64
}

fn main() {
    let steps: usize = std::env::args()
        .nth(1)
        .map_or(200_000, |a| a.parse().unwrap());
    let mut cfg = GameConfig::default();
    if std::env::args().any(|a| a == "euler") {
        cfg.integrator = Integrator::Euler;
    }
    let cfg = cfg.checked().unwrap();
    let new = || -> [Game; K] {
        std::array::from_fn(|l| Game::new(&cfg, (-9.0 + 2.5 * l as f64, 7.0 - 1.5 * l as f64)))
    };
    type Timed = unsafe fn(&mut [Game; K], &mut [Game; K], usize) -> (f64, f64);
    let mut isas: Vec<(&str, Timed)> = vec![("baseline", baseline)];
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            isas.push(("avx2", avx2));
        }
        if std::arch::is_x86_feature_detected!("avx512f") {
            isas.push(("avx512", avx512));
        }
    }
    for (name, timed) in isas {
        let (mut a, mut b) = (new(), new());
        // SAFETY: only the instruction sets the processor has are listed.
        let (scalar, lanes) = unsafe { timed(&mut a, &mut b, steps) };
        for l in 0..K {
            assert_eq!(format!("{:?}", a[l]), format!("{:?}", b[l]));
        }
        println!(
            "{name:8} scalar {scalar:5.1} ns/lane-step, lanes {lanes:5.1} ns/lane-step (K = {K})"
        );
    }
}

unsafe fn baseline(a: &mut [Game; K], b: &mut [Game; K], steps: usize) -> (f64, f64) {
    (run(a, steps, false), run(b, steps, true))
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn avx2(a: &mut [Game; K], b: &mut [Game; K], steps: usize) -> (f64, f64) {
    (run(a, steps, false), run(b, steps, true))
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn avx512(a: &mut [Game; K], b: &mut [Game; K], steps: usize) -> (f64, f64) {
    (run(a, steps, false), run(b, steps, true))
}
