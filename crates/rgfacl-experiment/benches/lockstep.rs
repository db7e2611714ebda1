//! Trial-steps per second per core, scalar against lockstep, side by side in one run: 16 whole
//! training trials of game 2, RGFACL, the library's defaults (2 episodes of at most 3000 steps
//! each), trained one after another by `train_trial` (scalar) or all through one group of 4
//! or 8 lanes (`trial::lockstep::train_group`, lanes refilled as trials end), on one thread. Criterion's throughput line
//! (`thrpt`) is trial-steps per second; every mode plays the same trial-steps (the results are
//! the same bytes). Run with
//! `cargo bench -p rgfacl-experiment --bench lockstep -- --warm-up-time 1 --measurement-time 5`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use fuzzy_core::Algorithm;
use pe_sim::paper::PaperGame;
use rgfacl_experiment::run_config::RunConfig;
use rgfacl_experiment::trial::lockstep::train_group;
use rgfacl_experiment::trial::{train_trial, TrainSpec};

const TRIALS: usize = 16;

fn lockstep(c: &mut Criterion) {
    let spec = TrainSpec::new(
        Algorithm::Rgfacl,
        PaperGame::Two,
        2,
        PaperGame::Two.episode_steps(),
        RunConfig::default(),
    )
    .unwrap();
    let trials: Vec<usize> = (0..TRIALS).collect();
    let steps: usize = trials
        .iter()
        .map(|&t| train_trial(&spec, 1, t, &|| {}).unwrap())
        .flat_map(|r| r.curve)
        .map(|e| e.steps)
        .sum();
    let mut g = c.benchmark_group("lockstep/rgfacl_game2_16_trials");
    g.throughput(Throughput::Elements(steps as u64));
    g.sample_size(10);
    g.bench_function("scalar", |b| {
        b.iter(|| {
            for &t in &trials {
                black_box(train_trial(&spec, 1, t, &|| {}).unwrap());
            }
        })
    });
    g.bench_function("k4", |b| {
        b.iter(|| black_box(train_group::<4>(&spec, 1, &trials, &|| {})))
    });
    g.bench_function("k8", |b| {
        b.iter(|| black_box(train_group::<8>(&spec, 1, &trials, &|| {})))
    });
    g.finish();
}

criterion_group!(benches, lockstep);
criterion_main!(benches);
