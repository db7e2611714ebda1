//! Property tests of every loader: random bytes and mutations of valid files fed to the
//! checkpoint reader, the run-configuration TOML reader and the game-configuration TOML reader
//! (and the FIS JSON reader under them). None may panic; every failure is an error value.

use std::sync::OnceLock;

use pe_sim::config::GameConfig;
use proptest::prelude::*;
use rgfacl_experiment::run_config::RunConfig;
use rgfacl_experiment::Checkpoint;

/// A valid checkpoint, from a one-episode training run.
fn checkpoint_json() -> &'static [u8] {
    static C: OnceLock<Vec<u8>> = OnceLock::new();
    C.get_or_init(|| {
        let plan = rgfacl_experiment::TrainRequest {
            game: Some(pe_sim::paper::PaperGame::Three),
            episodes: Some(1),
            steps: Some(20),
            trials: Some(1),
            ..Default::default()
        }
        .resolve()
        .unwrap();
        let run = rgfacl_experiment::run_train(&plan, None, &|| {}).unwrap();
        serde_json::to_vec_pretty(&run.records.checkpoints[0]).unwrap()
    })
}

fn run_toml() -> &'static str {
    static T: OnceLock<String> = OnceLock::new();
    T.get_or_init(|| RunConfig::default().to_toml_string().unwrap())
}

/// A mutation of `base`: overwrite, insert or delete bytes at random places, or truncate.
fn mutated(base: &'static [u8]) -> impl Strategy<Value = Vec<u8>> {
    let n = base.len();
    (
        prop::collection::vec((0..n, any::<u8>(), 0u8..4), 1..8),
        prop::option::of(0..n),
    )
        .prop_map(move |(edits, cut)| {
            let mut b = base.to_vec();
            for (at, byte, op) in edits {
                let at = at.min(b.len().saturating_sub(1));
                match op {
                    0 if !b.is_empty() => b[at] = byte,
                    1 => b.insert(at, byte),
                    2 if !b.is_empty() => {
                        b.remove(at);
                    }
                    _ => {
                        // A digit or sign in place of a byte: numbers out of range, NaN-ish text.
                        let digits = b"0123456789-+.eE";
                        if !b.is_empty() {
                            b[at] = digits[byte as usize % digits.len()];
                        }
                    }
                }
            }
            if let Some(c) = cut {
                b.truncate(c);
            }
            b
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn checkpoint_reader_never_panics_on_random_bytes(bytes in prop::collection::vec(any::<u8>(), 0..512)) {
        let _ = Checkpoint::from_json_bytes(&bytes);
    }

    #[test]
    fn checkpoint_reader_never_panics_on_mutated_checkpoints(bytes in mutated(checkpoint_json())) {
        if let Ok(c) = Checkpoint::from_json_bytes(&bytes) {
            // Whatever loads is a checkpoint that passes its own checks and can be played.
            prop_assert!(c.validate().is_ok());
            let (p, e) = c.policies();
            let _ = rgfacl_experiment::policy::evaluate(&Default::default(), &p, &e, (-5.0, 9.0), 20, false);
        }
    }

    #[test]
    fn run_config_reader_never_panics(bytes in mutated(run_toml().as_bytes())) {
        if let Ok(text) = std::str::from_utf8(&bytes) {
            if let Ok(cfg) = RunConfig::from_toml_str(text, None) {
                prop_assert!(cfg.validate().is_ok());
            }
        }
    }

    #[test]
    fn run_config_reader_never_panics_on_random_text(text in "\\PC{0,200}") {
        let _ = RunConfig::from_toml_str(&text, None);
    }

    #[test]
    fn run_config_reader_never_panics_on_random_sections(
        section in prop::sample::select(vec!["game", "game.pursuer", "game.evader", "learner", "learner.alpha",
            "learner.beta", "learner.sigma_n", "evader_learner", "fis", "starts"]),
        key in prop::sample::select(vec!["dt", "x", "speed", "start", "decay", "kind", "value", "end", "episodes",
            "hold", "min", "n_mfs", "gamma", "min_distance", "max_distance", "capture_radius", "delta_range"]),
        value in prop::sample::select(vec!["1e308", "-1e308", "nan", "inf", "0", "-1", "1e-320", "18446744073709551616",
            "\"exponential\"", "\"linear\"", "\"constant\"", "[1.0, -1.0]", "[]", "true", "{}", "0.5"]),
    ) {
        let text = format!("[{section}]\n{key} = {value}\n");
        if let Ok(cfg) = RunConfig::from_toml_str(&text, None) {
            prop_assert!(cfg.validate().is_ok());
            // An accepted configuration trains without panicking.
            let plan = rgfacl_experiment::TrainRequest {
                episodes: Some(1), steps: Some(10), trials: Some(1), config: cfg,
                ..Default::default()
            }.resolve();
            if let Ok(plan) = plan {
                let _ = rgfacl_experiment::run_train(&plan, None, &|| {});
            }
        }
    }

    #[test]
    fn game_config_reader_never_panics(bytes in mutated(GameConfig::default().to_toml_string().unwrap().leak().as_bytes())) {
        if let Ok(text) = std::str::from_utf8(&bytes) {
            if let Ok(cfg) = GameConfig::from_toml_str(text) {
                prop_assert!(cfg.validate().is_ok());
            }
        }
    }

    #[test]
    fn fis_reader_never_panics(bytes in prop::collection::vec(any::<u8>(), 0..256)) {
        let _ = serde_json::from_slice::<fuzzy_core::Fis>(&bytes);
    }
}
