//! Output plus full gradient of the paper's FIS (2 inputs, 3 MFs, 9 rules).
//! Run: `cargo bench -p fuzzy-core --bench fis`.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fuzzy_core::Fis;

fn bench(c: &mut Criterion) {
    let mut fis = Fis::grid(
        &[(-std::f64::consts::PI, std::f64::consts::PI), (-2.0, 2.0)],
        3,
        0.0,
    )
    .unwrap();
    let k: Vec<f64> = (0..9).map(|l| 0.1 * l as f64 - 0.4).collect();
    fis.set_consequents(&k).unwrap();
    let mut g = vec![0.0; fis.n_params()];
    let x = [0.37, -0.21];
    c.bench_function("fis_2x3_eval_grad", |b| {
        b.iter(|| black_box(fis.eval_grad(black_box(&x), &mut g).unwrap()))
    });
    c.bench_function("fis_2x3_eval", |b| {
        b.iter(|| black_box(fis.eval(black_box(&x)).unwrap()))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
