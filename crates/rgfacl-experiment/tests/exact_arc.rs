//! The optional game model `integrator = "exact_arc"` with `capture_time = "steps_plus_one"`:
//! the classical pursuer against the simple evader then gives Table 2's classical row exactly,
//! and the defaults are unchanged.

use pe_sim::config::{CaptureTest, CaptureTime, GameConfig, Integrator};
use pe_sim::paper::{PaperGame, TABLE2_CLASSICAL_CAPTURE_TIMES, TABLE2_STARTS};
use pe_sim::play::play_game;
use pe_sim::strategy::Strategy;

fn table2(cfg: &GameConfig) -> Vec<(f64, usize)> {
    TABLE2_STARTS
        .iter()
        .map(|start| {
            let r = play_game(
                cfg,
                Strategy::Classical,
                Strategy::SimpleEvader,
                *start,
                PaperGame::One.episode_steps(),
                false,
            )
            .unwrap();
            assert!(r.captured, "no capture from {start:?}");
            (r.capture_time.unwrap(), r.steps)
        })
        .collect()
}

#[test]
fn exact_arc_and_steps_plus_one_give_table2_exactly() {
    let cfg =
        GameConfig::from_toml_str("integrator = \"exact_arc\"\ncapture_time = \"steps_plus_one\"")
            .unwrap();
    assert_eq!(cfg.integrator, Integrator::ExactArc);
    assert_eq!(cfg.capture_time, CaptureTime::StepsPlusOne);
    assert_eq!(cfg.capture_test, CaptureTest::AfterStep);
    let got = table2(&cfg);
    for ((t, steps), want) in got.iter().zip(TABLE2_CLASSICAL_CAPTURE_TIMES) {
        assert!(
            (t - want).abs() < 1e-9,
            "got {got:?}, paper {TABLE2_CLASSICAL_CAPTURE_TIMES:?}"
        );
        assert!((((*steps + 1) as f64) * cfg.dt - t).abs() < 1e-12);
    }
    eprintln!("exact arc, (steps + 1) T: {got:?}");
}

#[test]
fn each_option_alone_does_not_give_table2() {
    // Neither change alone reproduces the row: the count alone shifts every time by one
    // sample; the integrator alone changes where capture happens.
    let mut report = Vec::new();
    for (integrator, count) in [
        (Integrator::Euler, CaptureTime::Steps),
        (Integrator::Euler, CaptureTime::StepsPlusOne),
        (Integrator::ExactArc, CaptureTime::Steps),
    ] {
        let cfg = GameConfig {
            integrator,
            capture_time: count,
            ..GameConfig::default()
        };
        let got = table2(&cfg);
        let exact = got
            .iter()
            .zip(TABLE2_CLASSICAL_CAPTURE_TIMES)
            .filter(|((t, _), want)| (t - want).abs() < 1e-9)
            .count();
        report.push(format!(
            "{integrator:?}/{count:?}: {got:?} ({exact} of 4 exact)"
        ));
        assert!(exact < 4, "{}", report.join("; "));
    }
    eprintln!("{}", report.join("\n"));
}

#[test]
fn steps_plus_one_adds_one_sample_to_capture_times_only() {
    let base = GameConfig {
        capture_time: CaptureTime::Steps,
        ..GameConfig::default()
    };
    let plus = GameConfig {
        capture_time: CaptureTime::StepsPlusOne,
        ..GameConfig::default()
    };
    let a = play_game(
        &base,
        Strategy::Classical,
        Strategy::SimpleEvader,
        (7.0, 4.0),
        600,
        true,
    )
    .unwrap();
    let b = play_game(
        &plus,
        Strategy::Classical,
        Strategy::SimpleEvader,
        (7.0, 4.0),
        600,
        true,
    )
    .unwrap();
    assert_eq!(a.steps, b.steps);
    assert!((b.capture_time.unwrap() - a.capture_time.unwrap() - base.dt).abs() < 1e-12);
    // The path (sample times, poses) is the same; only the reported capture time differs.
    assert_eq!(a.path, b.path);
    // A capture at the start still counts as time 0.
    let r = play_game(
        &plus,
        Strategy::Classical,
        Strategy::SimpleEvader,
        (0.05, 0.0),
        10,
        false,
    )
    .unwrap();
    assert_eq!((r.steps, r.capture_time), (0, Some(0.0)));
}

#[test]
fn defaults_are_the_exact_arc_model_and_new_keys_are_checked() {
    let d = GameConfig::default();
    assert_eq!(
        (d.integrator, d.capture_time, d.capture_test),
        (
            Integrator::ExactArc,
            CaptureTime::StepsPlusOne,
            CaptureTest::AfterStep
        )
    );
    // A config always names its model, so every run folder says which one it ran.
    let toml = d.to_toml_string().unwrap();
    assert!(
        toml.contains("integrator = \"exact_arc\"")
            && toml.contains("capture_time = \"steps_plus_one\""),
        "{toml}"
    );
    let json = serde_json::to_string(&d).unwrap();
    assert!(json.contains("\"integrator\":\"exact_arc\""), "{json}");
    // configs/euler.toml is the earlier default model.
    let euler = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../configs/euler.toml"
    ))
    .unwrap();
    let e = rgfacl_experiment::run_config::RunConfig::from_toml_str(&euler, None)
        .unwrap()
        .game;
    assert_eq!(
        (e.integrator, e.capture_time, e.capture_test),
        (
            Integrator::Euler,
            CaptureTime::Steps,
            CaptureTest::AfterStep
        )
    );
    // Non-default values round-trip.
    let c = GameConfig {
        integrator: Integrator::Euler,
        capture_time: CaptureTime::Steps,
        ..GameConfig::default()
    };
    let text = c.to_toml_string().unwrap();
    assert!(text.contains("integrator = \"euler\""), "{text}");
    assert_eq!(GameConfig::from_toml_str(&text).unwrap(), c);
    let e = GameConfig::from_toml_str("integrator = \"rk4\"")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("rk4") && e.contains("euler") && e.contains("exact_arc"),
        "{e}"
    );
    let e = GameConfig::from_toml_str("capture_time = 3")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("capture_time") || e.contains("CaptureTime") || e.contains("string"),
        "{e}"
    );
}

#[test]
fn table3_classical_still_never_captures_under_the_exact_arc_model() {
    use pe_sim::paper::TABLE3_STARTS;
    let cfg = GameConfig {
        integrator: Integrator::ExactArc,
        capture_time: CaptureTime::StepsPlusOne,
        ..GameConfig::default()
    };
    for start in TABLE3_STARTS {
        let r = play_game(
            &cfg,
            Strategy::Classical,
            Strategy::IntelligentEvader,
            start,
            PaperGame::Two.episode_steps(),
            false,
        )
        .unwrap();
        eprintln!("{start:?}: min distance {:.4} m", r.min_distance);
        assert!(
            !r.captured,
            "captured from {start:?} at {:?}",
            r.capture_time
        );
        assert_eq!(r.steps, 3000);
    }
}
