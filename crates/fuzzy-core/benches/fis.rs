//! Output plus full gradient of the paper's FIS (2 inputs, 3 MFs, 9 rules).
//! Run: `cargo bench -p fuzzy-core --bench fis`.
//!
//! The inputs alternate between two states: a 2x3 FIS remembers its last firing while its
//! premises are fixed (FACL), and the same input on every call would measure only that
//! shortcut. `*_same_input` measures the shortcut itself.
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
    let mut g2 = vec![0.0; fis.n_params()];
    let xs = [[0.37, -0.21], [-1.12, 0.64]];
    let mut i = 0;
    c.bench_function("fis_2x3_eval_grad", |b| {
        b.iter(|| {
            i ^= 1;
            black_box(fis.eval_grad(black_box(&xs[i]), &mut g).unwrap())
        })
    });
    c.bench_function("fis_2x3_eval", |b| {
        b.iter(|| {
            i ^= 1;
            black_box(fis.eval(black_box(&xs[i])).unwrap())
        })
    });
    c.bench_function("fis_2x3_eval_grad_pair", |b| {
        b.iter(|| {
            black_box(
                fis.eval_grad_pair(black_box(&xs[0]), black_box(&xs[1]), &mut g, &mut g2)
                    .unwrap(),
            )
        })
    });
    c.bench_function("fis_2x3_eval_same_input", |b| {
        b.iter(|| black_box(fis.eval(black_box(&xs[0])).unwrap()))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
