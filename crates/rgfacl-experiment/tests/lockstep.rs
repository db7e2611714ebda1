//! The lockstep trainer against the scalar one, bit for bit: random configurations, seeds,
//! learners and games, short episodes so that lanes end theirs (by capture or at the step
//! limit) at different steps; lane counts 1, 4 and 8, partly filled groups, errors, and
//! rayon pools of different sizes.

use fuzzy_core::schedule::Schedule;
use fuzzy_core::{ActorCritic, ActorRule, Algorithm};
use pe_sim::config::{CaptureTest, CaptureTime, Integrator, RewardKind};
use pe_sim::paper::PaperGame;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rgfacl_experiment::trial::lockstep::{
    train_group, train_group_baseline, train_trials, train_trials_each,
};
use rgfacl_experiment::trial::{train_trial, TrainError, TrainSpec, TrialResult};
use rgfacl_experiment::RunConfig;

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Everything a trained learner holds that a caller can see, as bits.
fn learner_print(ac: &ActorCritic) -> String {
    format!(
        "actor {:?} critic {:?} floor {:?} grad {:?} u {:?} u_c {:?} word {} episodes {} rates {:?}",
        bits(ac.actor().params()),
        bits(ac.critic.approx.params()),
        ac.actor().sigma_floor().to_bits(),
        bits(ac.critic.last_grad_now()),
        bits(ac.actor_outputs()),
        bits(ac.explored()),
        ac.noise_word_pos(),
        ac.episodes(),
        ac.rates(),
    )
}

fn print(r: &Result<TrialResult, TrainError>) -> String {
    match r {
        Err(e) => format!("error: {e}"),
        Ok(t) => {
            let curve: Vec<String> = t
                .curve
                .iter()
                .map(|c| {
                    format!(
                        "{} {} {:?} {} {} {}",
                        c.episode,
                        c.captured,
                        c.capture_time.map(f64::to_bits),
                        c.steps,
                        c.return_pursuer.to_bits(),
                        c.mean_abs_td.to_bits()
                    )
                })
                .collect();
            format!(
                "trial {} curve {curve:?} pursuer {} evader {:?}",
                t.trial,
                learner_print(&t.pursuer),
                t.evader.as_ref().map(learner_print)
            )
        }
    }
}

fn schedule(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> Schedule {
    let start = rng.random_range(lo..hi);
    match rng.random_range(0..3) {
        0 => Schedule::Constant { value: start },
        1 => Schedule::Exponential {
            start,
            decay: rng.random_range(0.5..1.0),
            min: 0.0,
            hold: rng.random_range(0..3),
        },
        _ => Schedule::Linear {
            start,
            end: start * rng.random_range(0.1..1.0),
            episodes: rng.random_range(1..4),
            hold: rng.random_range(0..2),
        },
    }
}

fn learner(rng: &mut ChaCha8Rng) -> fuzzy_core::LearnerConfig {
    fuzzy_core::LearnerConfig {
        gamma: rng.random_range(0.0..0.95),
        alpha: schedule(rng, 0.001, 0.3),
        beta: schedule(rng, 0.001, 0.1),
        sigma_n: schedule(rng, 0.05, 1.0),
        action_clip: rng.random_bool(0.3).then_some([-0.4, 0.3]),
        trace_lambda: if rng.random_bool(0.3) {
            rng.random_range(0.1..1.0)
        } else {
            0.0
        },
        actor_rule: if rng.random_bool(0.25) {
            ActorRule::Sign
        } else {
            ActorRule::Gradient
        },
    }
}

/// A random configuration: short training starts and a large capture radius now and then, so
/// that episodes of tens of steps end both ways.
fn config(rng: &mut ChaCha8Rng) -> RunConfig {
    let mut c = RunConfig {
        learner: learner(rng),
        ..RunConfig::default()
    };
    if rng.random_bool(0.3) {
        c.evader_learner = Some(learner(rng));
    }
    c.game.integrator = if rng.random_bool(0.5) {
        Integrator::Euler
    } else {
        Integrator::ExactArc
    };
    if rng.random_bool(0.3) {
        c.game.capture_test = CaptureTest::Sequential;
    }
    if rng.random_bool(0.3) {
        c.game.reward = RewardKind::Sparse;
    }
    if rng.random_bool(0.3) {
        c.game.capture_time = CaptureTime::StepsPlusOne;
    }
    c.game.capture_reward = if rng.random_bool(0.3) { 2.0 } else { 0.0 };
    c.game.capture_radius = rng.random_range(0.1..2.5);
    c.starts.min_distance = c.game.capture_radius + rng.random_range(0.05..1.0);
    c.starts.max_distance = c.starts.min_distance + rng.random_range(0.0..1.0);
    c.fis.sigma_floor = rng.random_range(0.01..0.5);
    c.fis.actor_consequent = rng.random_range(-0.3..0.3);
    c.fis.critic_consequent = rng.random_range(-1.0..1.0);
    c
}

fn scalar(spec: &TrainSpec, seed: u64, trials: &[usize]) -> Vec<String> {
    trials
        .iter()
        .map(|&t| print(&train_trial(spec, seed, t, &|| {})))
        .collect()
}

fn lockstep<const K: usize>(spec: &TrainSpec, seed: u64, trials: &[usize]) -> Vec<String> {
    trials
        .chunks(K)
        .flat_map(|g| train_group::<K>(spec, seed, g, &|| {}))
        .map(|r| print(&r))
        .collect()
}

/// All of `trials` through one group of `K` lanes (lanes refilled as trials finish).
fn one_group<const K: usize>(spec: &TrainSpec, seed: u64, trials: &[usize]) -> Vec<String> {
    train_group::<K>(spec, seed, trials, &|| {})
        .iter()
        .map(print)
        .collect()
}

#[test]
fn lockstep_training_is_the_scalar_training_bit_for_bit() {
    let mut rng = ChaCha8Rng::seed_from_u64(29);
    let (mut captured, mut truncated, mut uneven) = (0, 0, 0);
    for case in 0..48 {
        let algorithm = Algorithm::ALL[case % 3];
        let game = [PaperGame::One, PaperGame::Two, PaperGame::Three][(case / 3) % 3];
        let episodes = rng.random_range(1..5);
        let steps = rng.random_range(5..80);
        let seed: u64 = rng.random();
        let spec = TrainSpec::new(algorithm, game, episodes, steps, config(&mut rng)).unwrap();
        let first = rng.random_range(0..20);
        let n = rng.random_range(1..10);
        let trials: Vec<usize> = (first..first + n).collect();
        let want = scalar(&spec, seed, &trials);
        let what = format!("case {case}: {algorithm} game {} {trials:?}", game.number());
        assert_eq!(lockstep::<1>(&spec, seed, &trials), want, "K=1 {what}");
        assert_eq!(lockstep::<4>(&spec, seed, &trials), want, "K=4 {what}");
        assert_eq!(lockstep::<8>(&spec, seed, &trials), want, "K=8 {what}");
        let baseline: Vec<String> = trials
            .chunks(8)
            .flat_map(|g| train_group_baseline::<8>(&spec, seed, g, &|| {}))
            .map(|r| print(&r))
            .collect();
        assert_eq!(baseline, want, "K=8 baseline target {what}");
        assert_eq!(
            one_group::<1>(&spec, seed, &trials),
            want,
            "K=1 refilled {what}"
        );
        assert_eq!(
            one_group::<4>(&spec, seed, &trials),
            want,
            "K=4 refilled {what}"
        );
        let each = train_trials_each(&spec, seed, &trials, &|| {});
        assert_eq!(each.iter().map(print).collect::<Vec<_>>(), want, "{what}");
        // Lanes that ended their episodes at different steps, both ways.
        let rs: Vec<TrialResult> = each.into_iter().map(Result::unwrap).collect();
        for r in &rs {
            captured += r.curve.iter().filter(|c| c.captured).count();
            truncated += r.curve.iter().filter(|c| !c.captured).count();
        }
        let lens: Vec<usize> = rs
            .iter()
            .map(|r| r.curve.iter().map(|c| c.steps).sum())
            .collect();
        if lens.iter().any(|&l| l != lens[0]) {
            uneven += 1;
        }
    }
    assert!(
        captured > 20 && truncated > 20 && uneven > 10,
        "{captured} captured, {truncated} truncated, {uneven} uneven cases"
    );
}

#[test]
fn lockstep_reports_the_scalar_errors() {
    // Widths of 1e-160 on delta-dot: the first non-zero rate overflows every exponent, and the
    // actor refuses the input (InputOutOfRange) as the scalar path does.
    for game in [PaperGame::Two, PaperGame::Three] {
        for algorithm in Algorithm::ALL {
            let mut c = RunConfig::default();
            c.fis.delta_dot_range = [-1e-160, 1e-160];
            c.fis.sigma_floor = 1e-300;
            let spec = TrainSpec::new(algorithm, game, 3, 20, c).unwrap();
            let trials: Vec<usize> = (0..5).collect();
            let want = scalar(&spec, 3, &trials);
            assert!(want.iter().all(|w| w.starts_with("error")), "{want:?}");
            assert_eq!(lockstep::<4>(&spec, 3, &trials), want);
            assert_eq!(lockstep::<8>(&spec, 3, &trials), want);
            assert_eq!(one_group::<2>(&spec, 3, &trials), want);
        }
    }
    // An interruption before the first episode: every trial interrupted.
    let spec = TrainSpec::new(
        Algorithm::Rgfacl,
        PaperGame::Two,
        3,
        20,
        RunConfig::default(),
    )
    .unwrap();
    struct Stop;
    impl rgfacl_experiment::control::RunControl for Stop {
        fn cancelled(&self) -> bool {
            true
        }
    }
    let r = train_group::<4>(&spec, 1, &[0, 1, 2], &Stop);
    assert!(r.iter().all(|r| matches!(r, Err(TrainError::Interrupted))));
}

#[test]
fn lockstep_results_do_not_depend_on_the_thread_count() {
    let spec = TrainSpec::new(
        Algorithm::Rgfacl,
        PaperGame::Two,
        3,
        60,
        RunConfig::default(),
    )
    .unwrap();
    let trials: Vec<usize> = (0..11).collect();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            train_trials(&spec, 8, &trials, &|| {})
                .unwrap()
                .iter()
                .map(|r| print(&Ok(r.clone())))
                .collect::<Vec<_>>()
        })
    };
    let want = scalar(&spec, 8, &trials);
    assert_eq!(run(1), want);
    assert_eq!(run(3), want);
}
