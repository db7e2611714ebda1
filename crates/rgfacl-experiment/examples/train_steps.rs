//! A fixed number of training steps per learner, as the `train_step` bench plays them (game 2,
//! intelligent evader), timed with a wall clock and printed as ns per step. Unlike the criterion
//! bench the work is the same on every run, so `perf stat -e instructions` or
//! `valgrind --tool=callgrind` over it count instructions repeatably:
//!
//! `cargo run --release -p rgfacl-experiment --example train_steps -- [STEPS] [rgfacl|qlfis|facl ...]`
//!
//! The last line prints a checksum of the TD errors, so a change that moves results shows up.

use std::time::Instant;

use fuzzy_core::{ActorCritic, Algorithm};
use pe_sim::game::{Game, Side};
use pe_sim::paper::{PaperGame, TABLE3_STARTS};
use pe_sim::strategy::Strategy;
use rgfacl_experiment::run_config::RunConfig;

fn run(algorithm: Algorithm, n: u64) -> Result<(f64, f64), Box<dyn std::error::Error>> {
    let cfg = RunConfig::default();
    let fis = &cfg.fis;
    let mut learner = ActorCritic::new(
        algorithm,
        cfg.learner.clone(),
        fis.build(fis.actor_consequent)?,
        fis.build(fis.critic_consequent)?,
        7,
    )?;
    let start = TABLE3_STARTS[0];
    let mut game = Game::new(&cfg.game.clone().checked().unwrap(), start);
    let mut s = game.observe(Side::Pursuer);
    let steps = PaperGame::Two.episode_steps();
    learner.begin_episode();
    let mut checksum = 0.0;
    let t0 = Instant::now();
    for _ in 0..n {
        let u_c = learner.act(&s)?[0];
        let u_e = Strategy::IntelligentEvader.steer(&game, Side::Evader);
        let out = game.step(u_c, u_e);
        let s_next = game.observe(Side::Pursuer);
        let step = learner.learn(out.reward_pursuer, &s_next, out.captured)?;
        checksum += step.td_error;
        s = s_next;
        if out.captured || game.steps() == steps {
            learner.begin_episode();
            game.reset(start);
            s = game.observe(Side::Pursuer);
        }
    }
    let ns = t0.elapsed().as_secs_f64() * 1e9 / n as f64;
    Ok((ns, checksum))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let n: u64 = match args.next() {
        Some(a) => a
            .parse()
            .map_err(|e| format!("STEPS must be a whole number, got `{a}`: {e}"))?,
        None => 2_000_000,
    };
    let mut algorithms: Vec<Algorithm> = args.map(|a| a.parse()).collect::<Result<_, _>>()?;
    if algorithms.is_empty() {
        algorithms = Algorithm::ALL.to_vec();
    }
    for a in algorithms {
        let (ns, checksum) = run(a, n)?;
        println!("{a:<7} {ns:8.1} ns/step  ({n} steps, TD checksum {checksum:e})");
    }
    Ok(())
}
