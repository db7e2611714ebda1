//! Probe: would a sequential update (pursuer moves, capture tested, then the evader moves) change
//! the capture times of trained pursuers against the intelligent evader?
use fuzzy_core::Algorithm;
use pe_sim::paper::{PaperGame, TABLE2_STARTS};
use pe_sim::strategy::Strategy;
use pe_sim::train::{
    evaluate, sample_start, train_trial, Policy, RunConfig, StartConfig, TrainSpec,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn first_capture(path: &[pe_sim::PathRow], dc: f64) -> (Option<f64>, Option<f64>) {
    let mut sim = None;
    let mut seq = None;
    for w in path.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let d_mid = ((a.x_e - b.x_p).powi(2) + (a.y_e - b.y_p).powi(2)).sqrt();
        if seq.is_none() && (d_mid < dc || b.d < dc) {
            seq = Some(b.t);
        }
        if sim.is_none() && b.d < dc {
            sim = Some(b.t);
        }
    }
    (sim, seq)
}

fn main() {
    let cfg = RunConfig::default();
    for &s in &TABLE2_STARTS {
        let out = evaluate(
            &cfg.game,
            &Policy::Strategy(Strategy::Classical),
            &Policy::Strategy(Strategy::SimpleEvader),
            s,
            600,
            true,
        );
        println!(
            "classical vs simple {s:?}: {:?}",
            first_capture(&out.path, 0.1)
        );
    }
    let spec = TrainSpec {
        algorithm: Algorithm::Rgfacl,
        game: PaperGame::Two,
        episodes: 200,
        steps: 3000,
        config: cfg.clone(),
    };
    let rc = RunConfig {
        starts: StartConfig {
            min_distance: 8.0,
            max_distance: 14.0,
        },
        ..Default::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(0xBADC0FFEE);
    let val: Vec<(f64, f64)> = (0..12).map(|_| sample_start(&mut rng, &rc)).collect();
    let (mut a, mut b, mut n) = (0.0, 0.0, 0);
    for trial in 0..6 {
        let r = train_trial(&spec, 11, trial, &|| {}).unwrap();
        let (p, e) = r.policies(PaperGame::Two);
        for &s in &val {
            let out = evaluate(&spec.config.game, &p, &e, s, 3000, true);
            if let (Some(x), Some(y)) = first_capture(&out.path, 0.1) {
                a += x;
                b += y;
                n += 1;
            }
        }
    }
    println!(
        "{n} captures: simultaneous {:.2} s, sequential test {:.2} s",
        a / n as f64,
        b / n as f64
    );
}
