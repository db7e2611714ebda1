//! Trial-steps per second of whole training trials, scalar ([`train_trial`], one trial after
//! another) against lockstep (all trials through one [`train_group`] of 4 or 8 lanes, lanes
//! refilled as trials end), on one thread: `TRIALS`
//! trials of game 2, RGFACL (or the learner named), `EPISODES` episodes of at most 3000 steps,
//! the library's defaults (`RunConfig::default()`), trials 0, 1, ... of seed 1. Prints ns per
//! trial-step (wall time over the steps all trials played) and a digest of the results, which
//! must be the same for every mode.
//!
//! `cargo run --release -p rgfacl-experiment --example lockstep_steps -- [TRIALS] [EPISODES] [scalar|k4|k8 ...] [--algorithm rgfacl]`

use std::time::Instant;

use fuzzy_core::Algorithm;
use pe_sim::paper::PaperGame;
use rgfacl_experiment::trial::lockstep::train_group;
use rgfacl_experiment::trial::{train_trial, TrainSpec, TrialResult};
use rgfacl_experiment::RunConfig;

fn digest(rs: &[TrialResult]) -> u64 {
    // FNV-1a over the curves' and the final parameters' bits.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |v: u64| {
        for b in v.to_le_bytes() {
            h = (h ^ b as u64).wrapping_mul(0x100_0000_01b3);
        }
    };
    for r in rs {
        for c in &r.curve {
            eat(c.steps as u64);
            eat(c.return_pursuer.to_bits());
            eat(c.mean_abs_td.to_bits());
        }
        for p in r.pursuer.actor().params() {
            eat(p.to_bits());
        }
        for p in r.pursuer.critic.approx.params() {
            eat(p.to_bits());
        }
    }
    h
}

/// All trials through one group of `K` lanes (each lane refilled as its trial ends).
fn run<const K: usize>(spec: &TrainSpec, trials: &[usize]) -> Vec<TrialResult> {
    train_group::<K>(spec, 1, trials, &|| {})
        .into_iter()
        .map(|r| r.expect("training"))
        .collect()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut pos = Vec::new();
    let mut algorithm = Algorithm::Rgfacl;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--algorithm" {
            algorithm = args.next().ok_or("--algorithm needs a value")?.parse()?;
        } else {
            pos.push(a);
        }
    }
    let trials: usize = pos.first().map_or(Ok(8), |a| a.parse())?;
    let episodes: usize = pos.get(1).map_or(Ok(4), |a| a.parse())?;
    let mut modes: Vec<String> = pos.iter().skip(2).cloned().collect();
    if modes.is_empty() {
        modes = vec!["scalar".into(), "k4".into(), "k8".into()];
    }
    let spec = TrainSpec::new(
        algorithm,
        PaperGame::Two,
        episodes,
        PaperGame::Two.episode_steps(),
        RunConfig::default(),
    )?;
    let ids: Vec<usize> = (0..trials).collect();
    for m in modes {
        let t0 = Instant::now();
        let rs = match m.as_str() {
            "scalar" => ids
                .iter()
                .map(|&t| train_trial(&spec, 1, t, &|| {}))
                .collect::<Result<Vec<_>, _>>()?,
            "k4" => run::<4>(&spec, &ids),
            "k8" => run::<8>(&spec, &ids),
            other => return Err(format!("unknown mode {other}: scalar, k4 or k8").into()),
        };
        let secs = t0.elapsed().as_secs_f64();
        let steps: usize = rs.iter().flat_map(|r| &r.curve).map(|c| c.steps).sum();
        println!(
            "{m:<6} {:8.1} ns/trial-step  {:10.0} trial-steps/s  ({trials} trials, {steps} trial-steps, {algorithm} game 2, digest {:016x})",
            secs * 1e9 / steps as f64,
            steps as f64 / secs,
            digest(&rs)
        );
    }
    Ok(())
}
