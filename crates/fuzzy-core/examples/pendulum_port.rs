//! A quick port of Gymnasium's Pendulum-v1 dynamics, used only to scan agent settings fast
//! (the documented results use Gymnasium's own environment, see docs/gymnasium.md).
//!
//! `cargo run --release -p fuzzy-core --example pendulum_port -- <algo> <episodes> <seed> '<AgentConfig JSON>'`
//! Add `car` after the JSON for MountainCarContinuous-v0.
#[path = "ports/mod.rs"]
mod ports;

use fuzzy_core::agent::{Agent, AgentSpec};
use fuzzy_core::episode::{self, Environment, LearnOptions};
use ports::{arg, config_arg, MountainCar, Pendulum};
use std::f64::consts::PI;

const USAGE: &str =
    "pendulum_port <rgfacl|qlfis|facl> <episodes> <seed> '<AgentConfig JSON>' [car]";

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let algorithm = arg(&args, 1, "algorithm", USAGE);
    let episodes: usize = arg(&args, 2, "episodes", USAGE);
    let seed: u64 = arg(&args, 3, "seed", USAGE);
    let config = config_arg(&args, 4, USAGE);
    let car = args.get(5).is_some_and(|a| a == "car");
    let spec = AgentSpec {
        algorithm,
        obs_low: if car {
            vec![-1.2, -0.07]
        } else {
            vec![-PI, -8.0]
        },
        obs_high: if car { vec![0.6, 0.07] } else { vec![PI, 8.0] },
        act_low: vec![if car { -1.0 } else { -2.0 }],
        act_high: vec![if car { 1.0 } else { 2.0 }],
        config,
    };
    let mut agent = Agent::new(spec, seed).unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(2)
    });
    let r = if car {
        run(&mut agent, &mut MountainCar::new(), episodes, seed)
    } else {
        run(&mut agent, &mut Pendulum::new(), episodes, seed)
    };
    println!("{} {r}", args[4]);
}

fn run<E: Environment<Error = String>>(
    agent: &mut Agent,
    env: &mut E,
    episodes: usize,
    seed: u64,
) -> String {
    let every = episodes / 10;
    let opts = LearnOptions {
        episodes,
        seed: Some(seed),
        eval_every: every,
        eval_seeds: (20_000..20_020).collect(),
        ..LearnOptions::default()
    };
    let t = std::time::Instant::now();
    let r = episode::learn(agent, env, &opts, |_| Ok(true)).unwrap();
    let evals: Vec<String> = r.evals.iter().map(|(_, m)| format!("{m:.0}")).collect();
    format!(
        "{:.2}s evals {}",
        t.elapsed().as_secs_f64(),
        evals.join(" ")
    )
}
