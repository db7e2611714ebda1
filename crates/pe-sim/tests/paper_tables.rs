//! The classical strategies against the paper's Tables 2 and 3.

use pe_sim::config::GameConfig;
use pe_sim::paper::{PaperGame, TABLE2_CLASSICAL_CAPTURE_TIMES, TABLE2_STARTS, TABLE3_STARTS};
use pe_sim::play::play_game;
use pe_sim::strategy::Strategy;

/// One sample, plus rounding slack for steps x T.
const ONE_SAMPLE: f64 = 0.05 + 1e-9;

/// Table 2, classical row: the classical pursuer captures the simple evader at 10.70, 12.40, 8.05
/// and 11.20 s; explicit Euler at T = 0.05 s, capture after a step with d < 0.1, must agree within
/// one sample.
#[test]
fn table2_classical_capture_times_within_one_sample() {
    let cfg = GameConfig::default();
    let mut report = Vec::new();
    for (start, want) in TABLE2_STARTS.iter().zip(TABLE2_CLASSICAL_CAPTURE_TIMES) {
        let r = play_game(
            &cfg,
            Strategy::Classical,
            Strategy::SimpleEvader,
            *start,
            PaperGame::One.episode_steps(),
            false,
        )
        .unwrap();
        let got = r.capture_time.unwrap_or(f64::NAN);
        report.push(format!(
            "{start:?}: got {got:.2} s ({} steps), paper {want:.2} s",
            r.steps
        ));
        assert!(r.captured, "{}", report.join("; "));
        assert!((got - want).abs() <= ONE_SAMPLE, "{}", report.join("; "));
    }
    eprintln!("{}", report.join("\n"));
}

/// Table 3, classical row: against the intelligent evader the classical pursuer never captures in
/// the 3000 steps of a game-2 episode.
#[test]
fn table3_classical_never_captures_in_3000_steps() {
    let cfg = GameConfig::default();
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
        assert!(r.min_distance >= cfg.capture_radius);
    }
}
