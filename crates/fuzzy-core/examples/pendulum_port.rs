//! A quick port of Gymnasium's Pendulum-v1 dynamics, used only to scan agent settings fast
//! (the documented results use Gymnasium's own environment, see docs/gymnasium.md).
//!
//! `cargo run --release -p fuzzy-core --example pendulum_port -- <algo> <episodes> <seed> '<AgentConfig JSON>'`
use fuzzy_core::agent::{Agent, AgentConfig, AgentSpec};
use fuzzy_core::episode::{self, Environment, LearnOptions, Outcome};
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
    fn reset(&mut self, seed: u64, obs: &mut [f64]) -> Result<(), String> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        self.th = rng.random_range(-PI..PI);
        self.thdot = rng.random_range(-1.0..1.0);
        self.t = 0;
        obs.copy_from_slice(&[self.th, self.thdot]);
        Ok(())
    }
    fn step(&mut self, a: &[f64], obs: &mut [f64]) -> Result<Outcome, String> {
        let u = a[0].clamp(-2.0, 2.0);
        let cost = wrap(self.th).powi(2) + 0.1 * self.thdot.powi(2) + 0.001 * u * u;
        let thdot =
            (self.thdot + (3.0 * 10.0 / 2.0 * self.th.sin() + 3.0 * u) * 0.05).clamp(-8.0, 8.0);
        self.th += thdot * 0.05;
        self.thdot = thdot;
        self.t += 1;
        obs.copy_from_slice(&[wrap(self.th), self.thdot]);
        Ok(Outcome {
            reward: -cost,
            terminated: false,
            truncated: self.t >= 200,
        })
    }
}

struct MountainCar {
    pos: f64,
    vel: f64,
    t: usize,
}

impl Environment for MountainCar {
    type Error = String;
    fn reset(&mut self, seed: u64, obs: &mut [f64]) -> Result<(), String> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        self.pos = rng.random_range(-0.6..-0.4);
        self.vel = 0.0;
        self.t = 0;
        obs.copy_from_slice(&[self.pos, self.vel]);
        Ok(())
    }
    fn step(&mut self, a: &[f64], obs: &mut [f64]) -> Result<Outcome, String> {
        let f = a[0].clamp(-1.0, 1.0);
        self.vel = (self.vel + f * 0.0015 - 0.0025 * (3.0 * self.pos).cos()).clamp(-0.07, 0.07);
        self.pos = (self.pos + self.vel).clamp(-1.2, 0.6);
        if self.pos == -1.2 && self.vel < 0.0 {
            self.vel = 0.0;
        }
        self.t += 1;
        let done = self.pos >= 0.45 && self.vel >= 0.0;
        obs.copy_from_slice(&[self.pos, self.vel]);
        Ok(Outcome {
            reward: if done { 100.0 } else { 0.0 } - 0.1 * f * f,
            terminated: done,
            truncated: self.t >= 999,
        })
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let algorithm = args[1].parse().unwrap();
    let episodes: usize = args[2].parse().unwrap();
    let seed: u64 = args[3].parse().unwrap();
    let config: AgentConfig = serde_json::from_str(&args[4]).unwrap();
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
    let mut agent = Agent::new(spec, seed).unwrap();
    let r = if car {
        run(
            &mut agent,
            &mut MountainCar {
                pos: 0.0,
                vel: 0.0,
                t: 0,
            },
            episodes,
            seed,
        )
    } else {
        run(
            &mut agent,
            &mut Pendulum {
                th: 0.0,
                thdot: 0.0,
                t: 0,
            },
            episodes,
            seed,
        )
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
