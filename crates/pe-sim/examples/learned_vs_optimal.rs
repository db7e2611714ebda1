//! Learned pursuers against the optimal evader (`docs/optimal.md`): train `N` trials of each
//! learner on game 2 (the defaults: 200 episodes x 3000 steps, intelligent evader, seed 1),
//! then play each trained pursuer from the Table 3 starts against the intelligent evader and
//! against the optimal evader (lookahead on the level-0 lower-value grid, read from or written
//! to the cache), and print capture rate, mean time and mean time minus V*.
//!
//!     cargo run --release -p pe-sim --example learned_vs_optimal -- 20

use std::sync::Arc;

use fuzzy_core::Algorithm;
use pe_sim::dynamics::CarState;
use pe_sim::optimal::api::value_grids;
use pe_sim::optimal::store::default_dir;
use pe_sim::optimal::yardstick::played;
use pe_sim::optimal::{OptimalPlayer, SolveSpec};
use pe_sim::paper::{PaperGame, TABLE3_STARTS};
use pe_sim::strategy::Strategy;
use pe_sim::train::{train_trial, Policy, RunConfig, TrainSpec};

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    let cfg = RunConfig::default();
    let game = cfg.game.clone();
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
            println!(
                "| {algo:?} | ({x}, {y}) | {v:.2} | {cl}/{n}, {ml:.2} | {co}/{n}, {mo:.2}, {:+.2} |",
                mo - v
            );
        }
    }
}
