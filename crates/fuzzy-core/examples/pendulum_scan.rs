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
use fuzzy_core::agent::{Agent, AgentConfig, AgentSpec};
use fuzzy_core::episode::{self, Environment, LearnOptions, Transition};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

struct Pendulum {
    th: f64,
    thdot: f64,
    t: usize,
}

fn wrap(x: f64) -> f64 {
    (x + PI).rem_euclid(2.0 * PI) - PI
}

impl Environment for Pendulum {
    type Error = String;
    fn reset(&mut self, seed: u64) -> Result<Vec<f64>, String> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        self.th = rng.random_range(-PI..PI);
        self.thdot = rng.random_range(-1.0..1.0);
        self.t = 0;
        Ok(vec![self.th, self.thdot])
    }
    fn step(&mut self, a: &[f64]) -> Result<Transition, String> {
        let u = a[0].clamp(-2.0, 2.0);
        let cost = wrap(self.th).powi(2) + 0.1 * self.thdot.powi(2) + 0.001 * u * u;
        let thdot =
            (self.thdot + (3.0 * 10.0 / 2.0 * self.th.sin() + 3.0 * u) * 0.05).clamp(-8.0, 8.0);
        self.th += thdot * 0.05;
        self.thdot = thdot;
        self.t += 1;
        Ok(Transition {
            obs: vec![wrap(self.th), self.thdot],
            reward: -cost,
            terminated: false,
            truncated: self.t >= 200,
        })
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let algorithm = args[1].parse().unwrap();
    let episodes: usize = args[2].parse().unwrap();
    let seeds: Vec<u64> = args[3].split(',').map(|s| s.parse().unwrap()).collect();
    let config: AgentConfig = serde_json::from_str(&args[4]).unwrap();
    let eval_every: usize = args.get(5).map_or(0, |a| a.parse().unwrap());
    let kb_seeds: u64 = args.get(6).map_or(20, |a| a.parse().unwrap());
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
        let mut agent = Agent::new(spec, seed).unwrap();
        let mut env = Pendulum {
            th: 0.0,
            thdot: 0.0,
            t: 0,
        };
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
