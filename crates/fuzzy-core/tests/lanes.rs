//! The lane-wise 2x3 FIS and learner against their scalar selves, bit for bit: random
//! parameters, inputs near and far from the means (far ones take `exp`'s slow path),
//! non-finite inputs (the scalar error), steps with the width floor, and lanes left inactive.

// Lanes are indexed as in the kernels.
#![allow(clippy::needless_range_loop)]

use fuzzy_core::fis::lanes::Fis2x3Lanes;
use fuzzy_core::learner::lanes::ActorCriticLanes;
use fuzzy_core::{ActorCritic, Algorithm, Fis, LearnerConfig, Tuned};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const K: usize = 4;

fn random_fis(rng: &mut ChaCha8Rng) -> Fis {
    let mut f = Fis::grid(&[(-1.5, 1.5), (-6.0, 6.0)], 3, 0.0).unwrap();
    let p: Vec<f64> = f
        .params()
        .iter()
        .enumerate()
        .map(|(i, v)| {
            if (6..12).contains(&i) {
                v * rng.random_range(0.05..2.0)
            } else {
                v + rng.random_range(-1.0..1.0)
            }
        })
        .collect();
    f.set_params(&p).unwrap();
    f.set_sigma_floor(rng.random_range(0.01..0.5)).unwrap();
    f
}

fn input(rng: &mut ChaCha8Rng) -> f64 {
    match rng.random_range(0..10) {
        0 => rng.random_range(-400.0..400.0),
        1 => f64::NAN,
        _ => rng.random_range(-3.0..3.0),
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn lane_fis_is_the_scalar_fis_bit_for_bit() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..300 {
        let mut fis: Vec<Fis> = (0..K).map(|_| random_fis(&mut rng)).collect();
        let mut lanes = Fis2x3Lanes::<K>::from_fis(&fis.iter().collect::<Vec<_>>()).unwrap();
        let x: [[f64; K]; 2] = std::array::from_fn(|_| std::array::from_fn(|_| input(&mut rng)));
        let (mut z, mut g, mut zv) = ([0.0; K], [[0.0; K]; 21], [0.0; K]);
        let ok = lanes.eval_grad(&x, &mut z, &mut g);
        let ok_v = lanes.eval(&x, &mut zv);
        assert_eq!(ok, ok_v);
        for l in 0..K {
            let xl = [x[0][l], x[1][l]];
            let mut gs = vec![0.0; 21];
            match fis[l].eval_grad(&xl, &mut gs) {
                Ok(zs) => {
                    assert!(ok[l]);
                    assert_eq!(z[l].to_bits(), zs.to_bits());
                    assert_eq!(zv[l].to_bits(), fis[l].eval(&xl).unwrap().to_bits());
                    let gl: Vec<f64> = g.iter().map(|r| r[l]).collect();
                    assert_eq!(bits(&gl), bits(&gs));
                }
                Err(_) => assert!(!ok[l]),
            }
        }
        // A step on the lanes that fired, with scales large enough to hit the width floor now
        // and then, some lanes inactive.
        let scale: [f64; K] = std::array::from_fn(|_| rng.random_range(-2.0..2.0));
        let active: [bool; K] = std::array::from_fn(|l| ok[l] && rng.random_bool(0.8));
        let tuned = if rng.random_bool(0.5) {
            Tuned::All
        } else {
            Tuned::Consequents
        };
        let errs = lanes.apply_step(&scale, &g, tuned, &active);
        for l in 0..K {
            let before = fis[l].clone();
            if active[l] {
                let gl: Vec<f64> = g.iter().map(|r| r[l]).collect();
                let r = fis[l].apply_step(scale[l], &gl, tuned);
                assert_eq!(
                    r.err().map(|e| e.to_string()),
                    errs[l].as_ref().map(|e| e.to_string())
                );
            } else {
                assert!(errs[l].is_none());
            }
            let mut back = before.clone();
            lanes.store_lane(l, &mut back);
            assert_eq!(bits(back.params()), bits(fis[l].params()));
        }
    }
}

#[test]
fn lane_learners_are_the_scalar_learners_bit_for_bit() {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for algorithm in Algorithm::ALL {
        let mk = |seed: u64, rng: &mut ChaCha8Rng| {
            ActorCritic::new(
                algorithm,
                LearnerConfig {
                    trace_lambda: if algorithm == Algorithm::Rgfacl {
                        0.0
                    } else {
                        0.4
                    },
                    ..LearnerConfig::default()
                },
                random_fis(rng),
                random_fis(rng),
                seed,
            )
            .unwrap()
        };
        let mut scalars: Vec<ActorCritic> = (0..K as u64).map(|s| mk(s, &mut rng)).collect();
        let mut lanes = ActorCriticLanes::<K>::new(scalars.clone()).unwrap();
        let mut s: [[f64; K]; 2] = std::array::from_fn(|_| std::array::from_fn(|_| 0.2));
        for l in 0..K {
            scalars[l].begin_episode();
            lanes.begin_episode(l);
        }
        for t in 0..200 {
            let active: [bool; K] = std::array::from_fn(|l| (t + l) % 7 != 0);
            let mut u = [0.0; K];
            let errs = lanes.act(&active, &s, &mut u);
            let next: [[f64; K]; 2] =
                std::array::from_fn(|_| std::array::from_fn(|_| rng.random_range(-2.0..2.0)));
            let r: [f64; K] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
            let term: [bool; K] = std::array::from_fn(|_| rng.random_bool(0.1));
            let res = lanes.learn(&active, &r, &next, &term);
            for l in 0..K {
                if !active[l] {
                    continue;
                }
                assert!(errs[l].is_none());
                let ul = scalars[l].act(&[s[0][l], s[1][l]]).unwrap()[0];
                assert_eq!(ul.to_bits(), u[l].to_bits());
                let st = scalars[l]
                    .learn(r[l], &[next[0][l], next[1][l]], term[l])
                    .unwrap();
                let lt = res[l].as_ref().unwrap();
                assert_eq!(st.td_error.to_bits(), lt.td_error.to_bits());
                assert_eq!(st.value.to_bits(), lt.value.to_bits());
                if term[l] {
                    scalars[l].begin_episode();
                    lanes.begin_episode(l);
                }
            }
            s = next;
        }
        for l in 0..K {
            lanes.store_lane(l);
        }
        for (a, b) in lanes.into_scalars().iter().zip(&scalars) {
            assert_eq!(bits(a.actor().params()), bits(b.actor().params()));
            assert_eq!(
                bits(a.critic.approx.params()),
                bits(b.critic.approx.params())
            );
            assert_eq!(a.noise_word_pos(), b.noise_word_pos());
            assert_eq!(a.episodes(), b.episodes());
        }
    }
}
