//! Probe: capture times of PD steering laws u = k1*delta + k2*delta_dot against the intelligent
//! evader on seeded random validation starts (not the paper's). Shows what is achievable.
use pe_sim::config::GameConfig;
use pe_sim::game::{Game, Side};
use pe_sim::strategy::Strategy;
use pe_sim::train::{sample_start, RunConfig, StartConfig};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn main() {
    let cfg = GameConfig::default();
    let rc = RunConfig {
        starts: StartConfig {
            min_distance: 8.0,
            max_distance: 14.0,
        },
        ..Default::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(0xBADC0FFEE);
    let val: Vec<(f64, f64)> = (0..12).map(|_| sample_start(&mut rng, &rc)).collect();
    let mut best = vec![];
    for k1 in [0.5, 1.0, 2.0, 4.0, 8.0] {
        for k2 in [-0.5, -0.2, -0.1, 0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0] {
            let mut n = 0;
            let mut ts = 0.0;
            for &s in &val {
                let mut g = Game::new(&cfg, s);
                for _ in 0..3000 {
                    let [d, dd] = g.observe(Side::Pursuer);
                    let u = k1 * d + k2 * dd;
                    let ue = Strategy::IntelligentEvader.steer(&g, Side::Evader);
                    if g.step(u, ue).captured {
                        n += 1;
                        ts += g.time();
                        break;
                    }
                }
            }
            best.push((n, if n > 0 { ts / n as f64 } else { f64::NAN }, k1, k2));
        }
    }
    best.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.total_cmp(&b.1)));
    for b in best.iter().take(15) {
        println!("{} captured, mean {:.2} s: k1={} k2={}", b.0, b.1, b.2, b.3);
    }
}
