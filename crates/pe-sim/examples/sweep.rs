//! Hyperparameter sweeps on validation starts (random, seeded, disjoint from the paper's
//! evaluation starts, which are never looked at here).
//!
//! `cargo run --release -p pe-sim --example sweep -- GAME ALGO EPISODES TRIALS SEED 'TOML'...`
//! Each TOML snippet is one configuration (e.g. `[learner]\ngamma = 0.95`); prints one line per
//! configuration: capture rate and mean capture time over trials x validation starts.
use fuzzy_core::Algorithm;
use pe_sim::paper::PaperGame;
use pe_sim::train::{evaluate, sample_start, train_trial, RunConfig, TrainSpec};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let game = PaperGame::from_number(a[1].parse().unwrap()).unwrap();
    let algorithm: Algorithm = a[2].parse().unwrap();
    let episodes: usize = a[3].parse().unwrap();
    let trials: usize = a[4].parse().unwrap();
    let seed: u64 = a[5].parse().unwrap();
    for snippet in &a[6..] {
        let text = snippet.replace("\\n", "\n");
        let config = RunConfig::from_toml_str(&text).unwrap();
        let mut vrng = ChaCha8Rng::seed_from_u64(0xBADC0FFEE);
        let val_cfg = RunConfig {
            starts: pe_sim::train::StartConfig {
                min_distance: 8.0,
                max_distance: 14.0,
            },
            ..config.clone()
        };
        let val: Vec<(f64, f64)> = (0..12).map(|_| sample_start(&mut vrng, &val_cfg)).collect();
        let classical: Vec<Option<f64>> = val
            .iter()
            .map(|&s| {
                let p = pe_sim::train::Policy::Strategy(pe_sim::strategy::Strategy::Classical);
                let e = pe_sim::train::Policy::Strategy(game.evader_strategy());
                evaluate(&config.game, &p, &e, s, game.episode_steps(), false).capture_time
            })
            .collect();
        let cl: Vec<f64> = classical.iter().flatten().cloned().collect();
        if snippet == &a[6] {
            println!(
                "classical: {} of {} captured, mean {:.2}",
                cl.len(),
                val.len(),
                cl.iter().sum::<f64>() / cl.len().max(1) as f64
            );
        }
        let spec = TrainSpec {
            algorithm,
            game,
            episodes,
            steps: game.episode_steps(),
            config,
        };
        let t0 = std::time::Instant::now();
        let res: Vec<(usize, usize, f64)> = (0..trials)
            .into_par_iter()
            .map(|t| {
                let r = train_trial(&spec, seed, t, &|| {});
                let r = match r {
                    Ok(r) => r,
                    Err(e) => {
                        eprintln!("trial {t}: {e}");
                        return (0, val.len(), 0.0);
                    }
                };
                let (p, e) = r.policies(game);
                let mut caught = 0;
                let mut tsum = 0.0;
                for &s in &val {
                    let out = evaluate(&spec.config.game, &p, &e, s, spec.steps, false);
                    if let Some(ct) = out.capture_time {
                        caught += 1;
                        tsum += ct;
                    }
                }
                (caught, val.len(), tsum)
            })
            .collect();
        let caught: usize = res.iter().map(|r| r.0).sum();
        let total: usize = res.iter().map(|r| r.1).sum();
        let tsum: f64 = res.iter().map(|r| r.2).sum();
        let trial_rates: Vec<String> = res.iter().map(|r| format!("{}", r.0)).collect();
        println!(
            "rate {:.3} mean_t {:.2} per-trial [{}] ({:.1}s) :: {}",
            caught as f64 / total as f64,
            if caught > 0 {
                tsum / caught as f64
            } else {
                f64::NAN
            },
            trial_rates.join(","),
            t0.elapsed().as_secs_f64(),
            text.replace('\n', " | ")
        );
    }
}
