//! The hyperparameter search's tool: score run configurations on the validation starts
//! ([`pe_sim::train::validation_starts`]: seeded, random, disjoint from the paper's evaluation
//! starts, which are never looked at here).
//!
//! ```text
//! cargo run --release -p pe-sim --example sweep -- GAME ALGO EPISODES TRIALS SEED 'TOML' ...
//! ```
//!
//! Each TOML snippet is one run configuration (e.g. `[learner]\ngamma = 0.95`, with `\n` for a
//! new line). It prints the classical pursuer's score on the validation starts once, then one
//! line per configuration: capture rate and mean capture time over trials x 12 validation
//! starts, the captures per trial, and the wall time.

use fuzzy_core::Algorithm;
use pe_sim::paper::PaperGame;
use pe_sim::train::{evaluate, train_trial, validation_starts, Policy, RunConfig, TrainSpec};
use rayon::prelude::*;

type Error = Box<dyn std::error::Error>;

fn main() -> std::process::ExitCode {
    match run(&std::env::args().skip(1).collect::<Vec<_>>()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            eprintln!("usage: sweep GAME ALGO EPISODES TRIALS SEED 'TOML' ...");
            std::process::ExitCode::from(2)
        }
    }
}

fn run(a: &[String]) -> Result<(), Error> {
    if a.len() < 6 {
        return Err("expected GAME ALGO EPISODES TRIALS SEED and at least one TOML snippet".into());
    }
    let game: PaperGame = a[0].parse()?;
    let algorithm: Algorithm = a[1].parse()?;
    let episodes: usize = a[2].parse()?;
    let trials: usize = a[3].parse()?;
    let seed: u64 = a[4].parse()?;
    for (i, snippet) in a[5..].iter().enumerate() {
        let text = snippet.replace("\\n", "\n");
        let config = RunConfig::from_toml_str(&text, None)?;
        let val = validation_starts(&config, 12);
        if i == 0 {
            let p = Policy::Strategy(game.pursuer_strategy());
            let e = Policy::Strategy(game.evader_strategy());
            let times: Vec<f64> = val
                .iter()
                .filter_map(|&s| {
                    evaluate(&config.game, &p, &e, s, game.episode_steps(), false).capture_time
                })
                .collect();
            println!(
                "classical: {} of {} captured, mean {:.2}",
                times.len(),
                val.len(),
                times.iter().sum::<f64>() / times.len().max(1) as f64
            );
        }
        let spec = TrainSpec::new(algorithm, game, episodes, game.episode_steps(), config)?;
        let t0 = std::time::Instant::now();
        let res: Vec<(usize, f64)> = (0..trials)
            .into_par_iter()
            .map(|t| {
                let r = train_trial(&spec, seed, t, &|| {})?;
                let (p, e) = r.policies(game);
                let times: Vec<f64> = val
                    .iter()
                    .filter_map(|&s| {
                        let cfg = &spec.config().game;
                        evaluate(cfg, &p, &e, s, spec.steps(), false).capture_time
                    })
                    .collect();
                Ok((times.len(), times.iter().sum()))
            })
            .collect::<Result<_, pe_sim::train::TrainError>>()?;
        let caught: usize = res.iter().map(|r| r.0).sum();
        let tsum: f64 = res.iter().map(|r| r.1).sum();
        let per_trial: Vec<String> = res.iter().map(|r| r.0.to_string()).collect();
        println!(
            "rate {:.3} mean_t {:.2} per-trial [{}] ({:.1}s) :: {}",
            caught as f64 / (trials * val.len()) as f64,
            if caught > 0 {
                tsum / caught as f64
            } else {
                f64::NAN
            },
            per_trial.join(","),
            t0.elapsed().as_secs_f64(),
            text.replace('\n', " | ")
        );
    }
    Ok(())
}
