//! One game step: both robots' observations, both strategies' steering, both cars integrated,
//! capture test and reward. Run with
//! `cargo bench -p pe-sim --bench game_step -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use pe_sim::config::GameConfig;
use pe_sim::game::{Game, Side};
use pe_sim::paper::{TABLE2_STARTS, TABLE3_STARTS};
use pe_sim::strategy::Strategy;

fn bench_step(c: &mut Criterion, name: &str, evader: Strategy, start: (f64, f64)) {
    let cfg = GameConfig::default();
    let mut game = Game::new(&cfg.clone().checked().unwrap(), start);
    c.bench_function(name, |b| {
        b.iter(|| {
            let s_p = game.observe(Side::Pursuer);
            let s_e = game.observe(Side::Evader);
            let u_p = Strategy::Classical.steer(&game, Side::Pursuer);
            let u_e = evader.steer(&game, Side::Evader);
            let out = game.step(black_box(u_p), black_box(u_e));
            black_box((s_p, s_e, out.reward_pursuer, out.reward_evader()));
            // Episodes restart on capture or after game 2's 3000 steps, as in training.
            if out.captured || game.steps() == 3000 {
                game.reset(start);
            }
        })
    });
}

fn game_step(c: &mut Criterion) {
    bench_step(
        c,
        "game_step/classical_vs_intelligent",
        Strategy::IntelligentEvader,
        TABLE3_STARTS[0],
    );
    bench_step(
        c,
        "game_step/classical_vs_simple",
        Strategy::SimpleEvader,
        TABLE2_STARTS[0],
    );
}

criterion_group!(benches, game_step);
criterion_main!(benches);
