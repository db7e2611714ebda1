//! Whole training trials as `rgfacl train` and the reproduction run them (`train_trial`: fresh
//! learners, random starts, the episode driver), reported per training step. Games 1 and 2
//! (one learner against a fixed evader) and game 3 (both learn), 10 episodes each. Run with
//! `cargo bench -p rgfacl-experiment --bench train_trial -- --warm-up-time 1 --measurement-time 5`.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use fuzzy_core::Algorithm;
use pe_sim::paper::PaperGame;
use rgfacl_experiment::run_config::RunConfig;
use rgfacl_experiment::trial::{train_trial, TrainSpec};

fn bench_trial(c: &mut Criterion, algorithm: Algorithm, game: PaperGame) {
    let spec = TrainSpec::new(
        algorithm,
        game,
        10,
        game.episode_steps(),
        RunConfig::default(),
    )
    .unwrap();
    let steps: usize = train_trial(&spec, 1, 0, &|| {})
        .unwrap()
        .curve
        .iter()
        .map(|e| e.steps)
        .sum();
    let mut group = c.benchmark_group("train_trial");
    group.throughput(Throughput::Elements(steps as u64));
    group.sample_size(20);
    group.bench_function(format!("{algorithm}_game{}", game.number()), |b| {
        b.iter(|| train_trial(&spec, 1, 0, &|| {}).unwrap())
    });
    group.finish();
}

fn train_trials(c: &mut Criterion) {
    for game in [PaperGame::One, PaperGame::Two, PaperGame::Three] {
        for a in Algorithm::ALL {
            bench_trial(c, a, game);
        }
    }
}

criterion_group!(benches, train_trials);
criterion_main!(benches);
