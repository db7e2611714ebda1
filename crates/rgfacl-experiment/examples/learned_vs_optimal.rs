//! Learned pursuers against the optimal evader (`docs/optimal.md`): train `N` trials of each
//! learner on game 2 (200 episodes x 3000 steps, intelligent evader, seed 1; the defaults, or
//! the learner settings of a run configuration), then play each trained pursuer from the
//! Table 3 starts against the intelligent evader and against the optimal evader (lookahead on
//! the level-0 lower-value grid, read from or written to the cache), and print capture rate,
//! mean time and mean time minus V*. Trials train in parallel; each is seeded from (1, trial)
//! alone, so the table does not depend on the thread count.
//!
//!     cargo run --release -p rgfacl-experiment --example learned_vs_optimal -- 100
//!     cargo run --release -p rgfacl-experiment --example learned_vs_optimal -- 100 --config configs/corner.toml

use std::path::PathBuf;
use std::sync::Arc;

use rayon::prelude::*;

use fuzzy_core::Algorithm;
use pe_sim::dynamics::CarState;
use pe_sim::paper::{PaperGame, TABLE3_STARTS};
use pe_sim::strategy::Strategy;
use pe_value::api::value_grids;
use pe_value::store::default_dir;
use pe_value::yardstick::played;
use pe_value::{OptimalPlayer, SolveSpec};
use rgfacl_experiment::policy::Policy;
use rgfacl_experiment::run_config::RunConfig;
use rgfacl_experiment::trial::{train_trial, TrainSpec};

/// `[TRIALS] [--config FILE.toml]`: trials per learner (default 20) and a run configuration
/// (default: the defaults). Bad arguments end the program with a one-line message.
fn args() -> (usize, Option<PathBuf>) {
    let mut n = 20;
    let mut config = None;
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--config" => match it.next() {
                Some(f) => config = Some(PathBuf::from(f)),
                None => fail("--config needs a file"),
            },
            _ => match a.parse::<usize>() {
                Ok(k) if k >= 1 => n = k,
                _ => fail(&format!(
                    "expected [TRIALS] [--config FILE.toml], found `{a}`"
                )),
            },
        }
    }
    (n, config)
}

fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    std::process::exit(2)
}

fn main() {
    let (n, config) = args();
    let cfg = match &config {
        Some(p) => RunConfig::from_toml_file(p).unwrap_or_else(|e| fail(&e.to_string())),
        None => RunConfig::default(),
    };
    let game = cfg
        .game
        .clone()
        .checked()
        .unwrap_or_else(|e| fail(&e.to_string()));
    let dir = default_dir();
    let [up, lo] = value_grids(
        &game,
        &SolveSpec::paper(0),
        dir.as_deref(),
        &mut |w, k, _| {
            if k % 100 == 0 {
                eprintln!("solving {w}: sweep {k}");
            }
            true
        },
    )
    .expect("the paper's grids");
    let lo = Arc::new(lo);
    let p0 = CarState::new(game.pursuer.x, game.pursuer.y, game.pursuer.theta);
    println!("| learner | start | V* | vs intelligent: captured, mean (s) | vs optimal evader: captured, mean (s), mean - V* (s) |");
    println!("|---|---|---|---|---|");
    for algo in [Algorithm::Rgfacl, Algorithm::Qlfis, Algorithm::Facl] {
        let spec = TrainSpec::new(algo, PaperGame::Two, 200, 3000, cfg.clone()).expect("defaults");
        let actors: Vec<_> = (0..n)
            .into_par_iter()
            .map(|t| {
                train_trial(&spec, 1, t, &|| {})
                    .expect("training")
                    .pursuer
                    .actor()
                    .clone()
            })
            .collect();
        for &(x, y) in &TABLE3_STARTS {
            let e0 = CarState::new(x, y, game.evader.theta);
            let v = up.value(&p0, &e0);
            let mut vs_law = Vec::new();
            let mut vs_opt = Vec::new();
            for a in &actors {
                let mut p = Policy::Learned(a.clone());
                vs_law.push(played(
                    &game,
                    p0,
                    e0,
                    &mut p,
                    &mut Strategy::IntelligentEvader,
                ));
                let mut p = Policy::Learned(a.clone());
                let mut oe = OptimalPlayer::new(lo.clone());
                vs_opt.push(played(&game, p0, e0, &mut p, &mut oe));
            }
            let summary = |ts: &[Option<f64>]| {
                let c: Vec<f64> = ts.iter().flatten().copied().collect();
                let mean = c.iter().sum::<f64>() / c.len().max(1) as f64;
                (c.len(), mean)
            };
            let (cl, ml) = summary(&vs_law);
            let (co, mo) = summary(&vs_opt);
            // No capture: no mean (an empty f64 sum is -0.0).
            let law = if cl > 0 {
                format!("{cl}/{n}, {ml:.2}")
            } else {
                format!("0/{n}, -")
            };
            let opt = if co > 0 {
                format!("{co}/{n}, {mo:.2}, {:+.2}", mo - v)
            } else {
                format!("0/{n}, -, -")
            };
            println!("| {algo:?} | ({x}, {y}) | {v:.2} | {law} | {opt} |");
        }
    }
}
