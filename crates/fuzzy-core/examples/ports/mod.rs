//! Rust ports of two Gymnasium environments' dynamics (Pendulum-v1, MountainCarContinuous-v0),
//! for scanning agent settings fast; shared by the `pendulum_port` and `pendulum_scan`
//! examples. The documented results use Gymnasium's own environments (docs/gymnasium.md).
#![allow(dead_code)]

use fuzzy_core::episode::{Environment, Outcome};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;
use std::str::FromStr;

/// Pendulum-v1: (angle, angular velocity) in, torque in [-2, 2] out, 200 steps.
pub struct Pendulum {
    pub th: f64,
    pub thdot: f64,
    pub t: usize,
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

/// MountainCarContinuous-v0: (position, velocity) in, force in [-1, 1] out, 999 steps.
pub struct MountainCar {
    pub pos: f64,
    pub vel: f64,
    pub t: usize,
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

impl Pendulum {
    /// At rest; `reset` draws the start.
    pub fn new() -> Self {
        Pendulum {
            th: 0.0,
            thdot: 0.0,
            t: 0,
        }
    }
}

impl MountainCar {
    /// At rest; `reset` draws the start.
    pub fn new() -> Self {
        MountainCar {
            pos: 0.0,
            vel: 0.0,
            t: 0,
        }
    }
}

/// Argument `i` parsed as a `T`, or the usage and exit status 2.
pub fn arg<T: FromStr>(args: &[String], i: usize, name: &str, usage: &str) -> T {
    match args.get(i).map(|a| a.parse::<T>()) {
        Some(Ok(v)) => v,
        Some(Err(_)) => fail(&format!("bad {name} `{}`", args[i]), usage),
        None => fail(&format!("missing {name}"), usage),
    }
}

/// An optional argument `i`, `default` when absent.
pub fn opt_arg<T: FromStr>(args: &[String], i: usize, name: &str, usage: &str, default: T) -> T {
    if args.len() > i {
        arg(args, i, name, usage)
    } else {
        default
    }
}

/// The agent settings in argument `i` (JSON), or the usage and exit status 2.
pub fn config_arg(args: &[String], i: usize, usage: &str) -> fuzzy_core::AgentConfig {
    let text: String = arg(args, i, "AgentConfig JSON", usage);
    serde_json::from_str(&text).unwrap_or_else(|e| fail(&format!("AgentConfig JSON: {e}"), usage))
}

fn fail(msg: &str, usage: &str) -> ! {
    eprintln!("error: {msg}\nusage: {usage}");
    std::process::exit(2)
}
