//! One step of a batch of games ([`pe_sim::vec_game::VecGame::step`]): for each game the
//! intelligent evader's steering, both cars integrated, capture test, reward, truncation and,
//! after an episode ends, the autoreset with a random start. Reported per batch; divide by the
//! size for one env-step. Run with
//! `cargo bench -p pe-sim --bench batch_step -- --warm-up-time 1 --measurement-time 3`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use pe_sim::config::GameConfig;
use pe_sim::env::EnvSpec;
use pe_sim::strategy::Strategy;
use pe_sim::vec_game::{StepOut, VecGame};

fn batch_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("batch_step");
    for n in [64usize, 1024] {
        let spec = EnvSpec {
            game: GameConfig::default(),
            evader: Strategy::IntelligentEvader,
            max_steps: 3000,
            start_range: 10.0,
            min_start_distance: 2.0,
        };
        let mut batch = VecGame::new(spec, n).expect("valid spec");
        let seeds: Vec<Option<u128>> = (0..n as u128).map(Some).collect();
        batch.reset(Some(&seeds), None, None).expect("valid seeds");
        // A fixed pseudo-random steering pattern in [-0.5, 0.5].
        let actions: Vec<Vec<f64>> = (0..16)
            .map(|t| {
                (0..n)
                    .map(|i| ((t * 31 + i * 17) % 101) as f64 / 100.0 - 0.5)
                    .collect()
            })
            .collect();
        let mut out = StepOut::new(n);
        let mut t = 0;
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                batch
                    .step(black_box(&actions[t % 16]), &mut out)
                    .expect("finite actions");
                t += 1;
                black_box(&out.obs);
            })
        });
    }
    group.finish();
}

criterion_group!(benches, batch_step);
criterion_main!(benches);
