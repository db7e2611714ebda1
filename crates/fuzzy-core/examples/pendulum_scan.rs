//! Settings scan for Pendulum-v1 on the Rust port of its dynamics (the same dynamics as
//! `pendulum_port.rs`), with a larger validation set and optional best-snapshot keeping.
//! Used to choose the settings in docs/gymnasium.md; the documented results use Gymnasium's
//! own environment.
//!
//! `cargo run --release -p fuzzy-core --example pendulum_scan -- <algo> <episodes> <seeds> '<AgentConfig JSON>' [eval_every] [kb_seeds]`
//!
//! - `<seeds>`: training seeds, e.g. `0,1,2,3`.
//! - Score: mean noise-free return over the validation reset seeds 20000..20199 (200 starts),
//!   after training; also the number of starts with a return below -400 (a failed swing-up).
//! - `eval_every > 0`: evaluate every so many episodes on `kb_seeds` reset seeds from 30000 on
//!   (apart from the validation seeds) and keep the best parameters (`keep_best`).
//!
//! Prints one line per training seed and a summary line (mean over training seeds).
#[path = "ports/mod.rs"]
mod ports;

use fuzzy_core::agent::{Agent, AgentSpec};
use fuzzy_core::episode::{self, LearnOptions};
use ports::{arg, config_arg, opt_arg, Pendulum};
use std::f64::consts::PI;

const USAGE: &str =
    "pendulum_scan <rgfacl|qlfis|facl> <episodes> <seed,seed,...> '<AgentConfig JSON>' [eval_every] [kb_seeds]";

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let algorithm: fuzzy_core::Algorithm = arg(&args, 1, "algorithm", USAGE);
    let episodes: usize = arg(&args, 2, "episodes", USAGE);
    let seeds: Vec<u64> = arg::<String>(&args, 3, "seeds", USAGE)
        .split(',')
        .map(|s| {
            s.parse().unwrap_or_else(|_| {
                eprintln!("error: bad seed `{s}`\nusage: {USAGE}");
                std::process::exit(2)
            })
        })
        .collect();
    let config = config_arg(&args, 4, USAGE);
    let eval_every: usize = opt_arg(&args, 5, "eval_every", USAGE, 0);
    let kb_seeds: u64 = opt_arg(&args, 6, "kb_seeds", USAGE, 20);
    let val: Vec<u64> = (20_000..20_200).collect();
    let mut scores = Vec::new();
    let mut fails = 0;
    let mut secs = 0.0;
    for &seed in &seeds {
        let spec = AgentSpec {
            algorithm,
            obs_low: vec![-PI, -8.0],
            obs_high: vec![PI, 8.0],
            act_low: vec![-2.0],
            act_high: vec![2.0],
            config: config.clone(),
        };
        let mut agent = Agent::new(spec, seed).unwrap_or_else(|e| {
            eprintln!("error: {e}");
            std::process::exit(2)
        });
        let mut env = Pendulum::new();
        let opts = LearnOptions {
            episodes,
            seed: Some(seed),
            eval_every,
            eval_seeds: (30_000..30_000 + kb_seeds).collect(),
            keep_best: eval_every > 0,
            ..LearnOptions::default()
        };
        let t = std::time::Instant::now();
        let r = episode::learn(&mut agent, &mut env, &opts, |_| Ok(true)).unwrap();
        secs += t.elapsed().as_secs_f64();
        let rets = episode::evaluate(&mut agent, &mut env, &val, None).unwrap();
        let m = rets.iter().sum::<f64>() / rets.len() as f64;
        let f = rets.iter().filter(|&&x| x < -400.0).count();
        fails += f;
        scores.push(m);
        let best = r
            .best
            .map_or(String::new(), |(e, b)| format!(" best@{e} {b:.1}"));
        println!("  seed {seed}: val {m:.1} fails {f}{best}");
    }
    let mean = scores.iter().sum::<f64>() / scores.len() as f64;
    let worst = scores.iter().cloned().fold(f64::INFINITY, f64::min);
    println!(
        "{algorithm} ep={episodes} ee={eval_every} kb={kb_seeds} val {mean:.1} worst {worst:.1} fails {fails} time {:.2}s/seed {}",
        secs / seeds.len() as f64,
        args[4]
    );
}
