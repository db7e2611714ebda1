//! Training: determinism, that the learners learn game 1, game 3's two learners, config errors.

use fuzzy_core::Algorithm;
use pe_sim::paper::PaperGame;
use pe_sim::strategy::Strategy;
use rgfacl_experiment::policy::{evaluate, Policy};
use rgfacl_experiment::run_config::RunConfig;
use rgfacl_experiment::trial::{train_trial, TrainSpec};

fn spec(algorithm: Algorithm, game: PaperGame, episodes: usize) -> TrainSpec {
    TrainSpec::new(
        algorithm,
        game,
        episodes,
        game.episode_steps(),
        RunConfig::default(),
    )
    .unwrap()
}

#[test]
fn same_seed_same_trial_is_bit_identical_and_other_trials_differ() {
    let s = spec(Algorithm::Rgfacl, PaperGame::Two, 3);
    let a = train_trial(&s, 7, 0, &|| {}).unwrap();
    let b = train_trial(&s, 7, 0, &|| {}).unwrap();
    let c = train_trial(&s, 7, 1, &|| {}).unwrap();
    let bits = |r: &rgfacl_experiment::trial::TrialResult| {
        let mut v: Vec<u64> = r
            .pursuer
            .actor()
            .params()
            .iter()
            .map(|x| x.to_bits())
            .collect();
        v.extend(r.pursuer.critic.approx.params().iter().map(|x| x.to_bits()));
        v
    };
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(format!("{:?}", a.curve), format!("{:?}", b.curve));
    assert_ne!(bits(&a), bits(&c));
}

#[test]
fn every_learner_learns_to_capture_the_simple_evader() {
    // Validation starts of our own (not Table 2's).
    let starts = [(8.0, -6.0), (-6.0, 7.0), (3.0, 10.0)];
    for algorithm in Algorithm::ALL {
        let s = spec(algorithm, PaperGame::One, 60);
        let r = train_trial(&s, 3, 0, &|| {}).unwrap();
        let (p, e) = r.policies(PaperGame::One);
        for &start in &starts {
            let learned = evaluate(s.config().game(), &p, &e, start, 600, false);
            let classical = evaluate(
                s.config().game(),
                &Policy::Strategy(Strategy::Classical),
                &e,
                start,
                600,
                false,
            );
            let (tl, tc) = (learned.capture_time, classical.capture_time.unwrap());
            assert!(
                tl.is_some_and(|t| t <= tc + 1.0),
                "{algorithm} from {start:?}: learned {tl:?} vs classical {tc}"
            );
        }
        // An untrained pursuer (zero consequents) drives straight and does not capture.
        let zero = spec(algorithm, PaperGame::One, 0);
        let z = train_trial(&zero, 3, 0, &|| {}).unwrap();
        let (p0, _) = z.policies(PaperGame::One);
        assert!(!evaluate(s.config().game(), &p0, &e, (-6.0, 7.0), 600, false).captured);
    }
}

#[test]
fn facl_keeps_premises_fixed_and_game_three_trains_both_sides() {
    let s = spec(Algorithm::Facl, PaperGame::Three, 2);
    let r = train_trial(&s, 1, 0, &|| {}).unwrap();
    let init = s.config().fis.build(0.0).unwrap();
    assert_eq!(r.pursuer.actor().means(), init.means());
    assert_eq!(r.pursuer.actor().sigmas(), init.sigmas());
    let ev = r.evader.as_ref().expect("game 3 has an evader learner");
    assert_ne!(
        ev.actor().consequents(),
        init.consequents(),
        "the evader learned"
    );
    let s = spec(Algorithm::Rgfacl, PaperGame::Two, 2);
    let r = train_trial(&s, 1, 0, &|| {}).unwrap();
    assert!(r.evader.is_none());
    assert_ne!(
        r.pursuer.actor().means(),
        init.means(),
        "RGFACL tunes the premises"
    );
}

#[test]
fn run_config_rejects_unknown_keys_and_bad_values() {
    let err = |text: &str| {
        RunConfig::from_toml_str(text, None)
            .unwrap_err()
            .to_string()
    };
    assert!(err("[learner]\ngamma = 0.9\nbogus = 1\n").contains("bogus"));
    let e = err("[learner]\ngamma = 1.5\n");
    assert!(e.contains("gamma = 1.5"), "{e}");
    assert!(err("[learner]\nsigma_n = { kind = \"constant\", value = 0.0 }\n").contains("sigma_n"));
    assert!(err("[starts]\nmin_distance = 9.0\nmax_distance = 3.0\n").contains("max_distance"));
    assert!(RunConfig::from_toml_str("[fis]\ndelta_range = [1.0, -1.0]\n", None).is_err());
    assert!(err("[game]\ndt = -0.05\n").contains("dt"));
    // The resolved configuration round-trips through TOML.
    let d = RunConfig::default();
    let text = d.to_toml_string().unwrap();
    assert_eq!(RunConfig::from_toml_str(&text, None).unwrap(), d);
}

#[test]
fn specs_are_checked_when_built() {
    let bad = TrainSpec::new(Algorithm::Facl, PaperGame::One, 5, 0, RunConfig::default());
    assert!(bad.unwrap_err().to_string().contains("steps"));
    let mut cfg = RunConfig::default();
    cfg.learner.gamma = 2.0;
    assert!(TrainSpec::new(Algorithm::Facl, PaperGame::One, 5, 600, cfg).is_err());
}

/// Issue 4: the trained pursuers also capture the intelligent evader from starts outside the
/// paper's tables (and the classical pursuer captures from none of them).
#[test]
fn rgfacl_pursuers_capture_the_intelligent_evader_from_starts_outside_the_tables() {
    let starts = [
        (10.0, 0.0),
        (0.0, -12.0),
        (-11.0, 2.0),
        (7.0, 7.0),
        (-4.0, 9.0),
        (5.0, -8.0),
    ];
    let s = spec(Algorithm::Rgfacl, PaperGame::Two, 200);
    let mut caught = 0;
    let mut total = 0;
    for trial in 0..3 {
        let r = train_trial(&s, 2024, trial, &|| {}).unwrap();
        let (p, e) = r.policies(PaperGame::Two);
        for &start in &starts {
            total += 1;
            caught += evaluate(s.config().game(), &p, &e, start, 3000, false).captured as usize;
            let classical = Policy::Strategy(Strategy::Classical);
            assert!(!evaluate(s.config().game(), &classical, &e, start, 3000, false).captured);
        }
    }
    assert!(
        caught * 10 >= total * 9,
        "captured from {caught} of {total} (trial, start) pairs"
    );
}
