//! One RGFACL training step as `train_trial` plays it in game 2: the actor's output and
//! exploration (Algorithm 1, step 6), the intelligent evader's steering, one game step, both
//! observations, and the learner's update (critic at $s_t$ and $s_{t+1}$, TD error, critic and
//! actor updates; steps 7-12). Run with
//! `cargo bench -p rgfacl-experiment --bench train_step -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use fuzzy_core::{ActorCritic, Algorithm};
use pe_sim::game::{Game, Side};
use pe_sim::paper::{PaperGame, TABLE3_STARTS};
use pe_sim::strategy::Strategy;
use rgfacl_experiment::run_config::RunConfig;

fn bench_train_step(c: &mut Criterion, algorithm: Algorithm) {
    let cfg = RunConfig::default();
    let fis = &cfg.fis;
    let mut learner = ActorCritic::new(
        algorithm,
        cfg.learner.clone(),
        fis.build(fis.actor_consequent).unwrap(),
        fis.build(fis.critic_consequent).unwrap(),
        7,
    )
    .unwrap();
    let start = TABLE3_STARTS[0];
    let mut game = Game::new(&cfg.game.clone().checked().unwrap(), start);
    let mut s = game.observe(Side::Pursuer);
    let steps = PaperGame::Two.episode_steps();
    learner.begin_episode();
    c.bench_function(&format!("train_step/{algorithm}_game2"), |b| {
        b.iter(|| {
            let u_c = learner.act(&s).unwrap()[0];
            let u_e = Strategy::IntelligentEvader.steer(&game, Side::Evader);
            let out = game.step(u_c, u_e);
            let s_next = game.observe(Side::Pursuer);
            let step = learner
                .learn(out.reward_pursuer, &s_next, out.captured)
                .unwrap();
            black_box(step.td_error);
            s = s_next;
            // Episodes restart on capture or after game 2's 3000 steps, as in training.
            if out.captured || game.steps() == steps {
                learner.begin_episode();
                game.reset(start);
                s = game.observe(Side::Pursuer);
            }
        })
    });
}

fn train_step(c: &mut Criterion) {
    for a in Algorithm::ALL {
        bench_train_step(c, a);
    }
}

criterion_group!(benches, train_step);
criterion_main!(benches);
