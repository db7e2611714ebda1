//! The homicidal chauffeur's value against Isaacs' capture condition, the radial-flight bound
//! and simulation (saddle checks), on the coarse CI grid.

use super::*;
use pe_sim::chauffeur::{play_chauffeur, ChauffeurEvader, ChauffeurPursuer};
use rand::{Rng, SeedableRng};
use std::sync::OnceLock;

/// Merz's normalised units, gamma = 0.5, beta = 0.5: above the threshold 0.3896.
fn capture_cfg() -> ChauffeurConfig {
    ChauffeurConfig::default()
}

/// gamma = 0.5, beta = 0.15: below it.
fn escape_cfg() -> ChauffeurConfig {
    ChauffeurConfig {
        capture_radius: 0.15,
        ..ChauffeurConfig::default()
    }
}

fn capture_value() -> &'static ChauffeurValue {
    static V: OnceLock<ChauffeurValue> = OnceLock::new();
    V.get_or_init(|| solve_chauffeur(&capture_cfg(), &ChauffeurSpec::ci()).unwrap())
}

#[test]
fn above_the_capture_condition_the_value_is_finite_everywhere() {
    let cfg = capture_cfg();
    assert!(cfg.captures_everywhere());
    let v = capture_value();
    assert!(v.converged(), "{} sweeps", v.sweeps());
    // Leaving the 6 m disc counts as an escape, so states on its rim behind the car escape;
    // every state within half the radius is finite.
    let half = v.spec().r_max / 2.0;
    let mut worst: f64 = 0.0;
    for i in 0..200 {
        let b = i as f64 * TAU / 200.0;
        for k in 1..=10 {
            let r = cfg.capture_radius + (half - cfg.capture_radius) * k as f64 / 10.0;
            let (s, c) = math::sin_cos(b);
            worst = worst.max(v.value(r * c, r * s));
        }
    }
    eprintln!(
        "capture side: {} nodes, {} sweeps, {} escapes (on the rim), largest value within \
         {half} m {worst:.3} s",
        v.values().len(),
        v.sweeps(),
        v.escapes()
    );
    assert!(worst.is_finite() && worst < 30.0, "{worst}");
}

/// Passes on the CI grid, but is weak evidence: on finer *uniform* grids (dr 0.025 m, 144
/// bearings, 64 evader headings) the same states get large finite values (about 38 s), and on a
/// grid graded toward the capture circle (dr 0.005 m there) the iteration has not converged
/// after 3000 sweeps with the values still rising (61 s): the escape pocket at the capture
/// circle is thin and smeared by interpolation. `docs/suite.md` gives the commands.
#[test]
fn below_the_capture_condition_states_beside_the_car_escape() {
    let cfg = escape_cfg();
    assert!(!cfg.captures_everywhere());
    let v = solve_chauffeur(&cfg, &ChauffeurSpec::ci()).unwrap();
    eprintln!(
        "escape side: {} of {} nodes escape, {} sweeps",
        v.escapes(),
        v.values().len(),
        v.sweeps()
    );
    let l = cfg.capture_radius;
    for d in [l + 0.05, l + 0.1, l + 0.2] {
        for (x, y) in [(0.0, d), (0.0, -d)] {
            assert!(
                v.value(x, y).is_infinite(),
                "V({x}, {y}) = {}",
                v.value(x, y)
            );
        }
    }
}

#[test]
fn the_radial_flight_bound_holds_at_50_random_states() {
    let cfg = capture_cfg();
    let v = capture_value();
    let err = v.error_bound();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(30);
    let mut worst: f64 = f64::NEG_INFINITY;
    for _ in 0..50 {
        let d = rng.random_range(cfg.capture_radius..3.0);
        let b = rng.random_range(0.0..TAU);
        let (s, c) = math::sin_cos(b);
        let val = v.value(d * c, d * s);
        let bound = (d - cfg.capture_radius) / (cfg.pursuer_speed - cfg.evader_speed);
        worst = worst.max(bound - val);
        assert!(
            val >= bound - err,
            "V = {val} < {bound} - {err} at d = {d}, b = {b}"
        );
    }
    eprintln!("radial bound: largest shortfall {worst:.4} s (error bound {err:.3} s)");
}

fn play(
    v: &ChauffeurValue,
    x: f64,
    y: f64,
    p: impl FnMut(&ChauffeurGame) -> f64,
    e: impl FnMut(&ChauffeurGame) -> f64,
) -> f64 {
    let cfg = ChauffeurConfig {
        dt: v.spec().dt,
        max_steps: 1000,
        ..*v.config()
    };
    let mut g = ChauffeurGame::from_relative(&cfg, x, y).unwrap();
    let r = play_chauffeur(&mut g, p, e).unwrap();
    r.capture_time.unwrap_or(f64::INFINITY)
}

#[test]
fn saddle_check_by_simulation() {
    let v = capture_value();
    let err = v.error_bound();
    for (x, y) in [
        (2.0, 0.5),
        (0.0, 0.7),
        (-1.0, 0.0),
        (-2.0, 0.0),
        (0.3, -1.5),
    ] {
        let val = v.value(x, y);
        let oo = play(v, x, y, |g| v.pursuer_turn(g), |g| v.evader_heading(g));
        let o_radial = play(
            v,
            x,
            y,
            |g| v.pursuer_turn(g),
            |g| ChauffeurEvader::Radial.heading(g),
        );
        let o_swerve = play(
            v,
            x,
            y,
            |g| v.pursuer_turn(g),
            |g| ChauffeurEvader::Swerve.heading(g),
        );
        let pp_o = play(
            v,
            x,
            y,
            |g| ChauffeurPursuer::PurePursuit.turn(g),
            |g| v.evader_heading(g),
        );
        eprintln!(
            "({x}, {y}): V {val:.3}, opt/opt {oo:.3}, opt/radial {o_radial:.3}, \
             opt/swerve {o_swerve:.3}, pure pursuit/opt {pp_o:.3}"
        );
        // The one-step lookahead evader loses some of the value where it is discontinuous
        // (Isaacs' barrier): 10% here on the CI grid (docs/suite.md).
        assert!(
            (oo - val).abs() <= err.max(0.12 * val),
            "opt vs opt {oo} far from V {val}"
        );
        assert!(o_radial <= val + err && o_swerve <= val + err);
        assert!(pp_o >= val - err);
    }
}

#[test]
fn bad_input_is_refused() {
    let cfg = capture_cfg();
    let bad_spec = ChauffeurSpec {
        dr: f64::NAN,
        ..ChauffeurSpec::ci()
    };
    assert!(solve_chauffeur(&cfg, &bad_spec).is_err());
    let fast = ChauffeurConfig {
        evader_speed: 1.5,
        ..cfg
    };
    let e = solve_chauffeur(&fast, &ChauffeurSpec::ci()).unwrap_err();
    assert!(e.to_string().contains("evader_speed"), "{e}");
    let v = capture_value();
    assert!(v.checked_value(f64::NAN, 0.0).is_err());
    assert!(v.checked_value(10.0, 0.0).is_err());
    assert!(solve_chauffeur(
        &cfg,
        &ChauffeurSpec {
            growth: -1.0,
            ..ChauffeurSpec::ci()
        }
    )
    .is_err());
    assert_eq!(v.checked_value(0.1, 0.1).unwrap(), 0.0);
}
