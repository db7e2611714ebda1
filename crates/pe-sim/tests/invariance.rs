//! Symmetries of the game: the outcome cannot depend on where the scene is or which way it faces,
//! and mirroring the scene mirrors the play.

use std::f64::consts::PI;

use pe_sim::config::GameConfig;
use pe_sim::dynamics::wrap_angle;
use pe_sim::play::{play_game, PathRow, PlayResult};
use pe_sim::strategy::Strategy as Steering;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

/// One scene: pursuer pose and evader pose.
#[derive(Debug, Clone, Copy)]
struct Scene {
    p: (f64, f64, f64),
    e: (f64, f64, f64),
}

fn play(scene: Scene, evader: Steering, max_steps: usize, record: bool) -> PlayResult {
    let mut cfg = GameConfig::default();
    (cfg.pursuer.x, cfg.pursuer.y, cfg.pursuer.theta) = scene.p;
    cfg.evader.theta = scene.e.2;
    play_game(
        &cfg,
        Steering::Classical,
        evader,
        (scene.e.0, scene.e.1),
        max_steps,
        record,
    )
    .unwrap()
}

/// Rotates the whole scene by `phi` about the origin, then translates it by `(tx, ty)`.
fn rotate_translate(s: Scene, phi: f64, tx: f64, ty: f64) -> Scene {
    let (sin, cos) = phi.sin_cos();
    let m = |(x, y, th): (f64, f64, f64)| {
        (
            cos * x - sin * y + tx,
            sin * x + cos * y + ty,
            wrap_angle(th + phi),
        )
    };
    Scene {
        p: m(s.p),
        e: m(s.e),
    }
}

/// Mirrors the scene in the x axis: y -> -y, theta -> -theta.
fn mirror(s: Scene) -> Scene {
    let m = |(x, y, th): (f64, f64, f64)| (x, -y, wrap_angle(-th));
    Scene {
        p: m(s.p),
        e: m(s.e),
    }
}

/// Evader 1 to 15 m from the pursuer in any direction; any headings; pursuer anywhere near.
fn scene() -> impl Strategy<Value = Scene> {
    (
        -20.0f64..20.0,
        -20.0f64..20.0,
        -PI..PI,
        1.0f64..15.0,
        -PI..PI,
        -PI..PI,
    )
        .prop_map(|(px, py, pth, r, bearing, eth)| Scene {
            p: (px, py, pth),
            e: (px + r * bearing.cos(), py + r * bearing.sin(), eth),
        })
}

fn assert_same_capture(a: &PlayResult, b: &PlayResult) -> Result<(), TestCaseError> {
    prop_assert_eq!(a.captured, b.captured, "{:?} vs {:?}", a, b);
    if let (Some(ta), Some(tb)) = (a.capture_time, b.capture_time) {
        prop_assert!(
            (ta - tb).abs() <= 0.05 + 1e-9,
            "capture at {} vs {}",
            ta,
            tb
        );
    }
    Ok(())
}

proptest! {
    // Shrunk failures are kept next to this file in `invariance.proptest-regressions` (the first
    // one found the Eq. (31) tie described below).
    #![proptest_config(ProptestConfig {
        cases: 256,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    /// Rotating and translating the whole initial scene (positions and headings) leaves the
    /// classical pursuer's capture time of the simple evader unchanged within one sample.
    #[test]
    fn capture_time_is_invariant_under_rotation_and_translation(
        s in scene(),
        phi in -PI..PI,
        tx in -1000.0f64..1000.0,
        ty in -1000.0f64..1000.0,
    ) {
        let base = play(s, Steering::SimpleEvader, 2000, false);
        let moved = play(rotate_translate(s, phi, tx, ty), Steering::SimpleEvader, 2000, false);
        assert_same_capture(&base, &moved)?;
    }

    /// Mirroring the scene in the x axis mirrors the trajectory (x kept, y and headings negated)
    /// against the simple evader, whose steering is continuous except exactly behind.
    #[test]
    fn mirroring_in_the_x_axis_mirrors_the_trajectory(s in scene()) {
        let a = play(s, Steering::SimpleEvader, 1000, true);
        let b = play(mirror(s), Steering::SimpleEvader, 1000, true);
        prop_assert_eq!(a.steps, b.steps);
        prop_assert_eq!(a.captured, b.captured);
        assert_mirrored(&a.path, &b.path, a.path.len())?;
    }

    /// Against the intelligent evader the mirror holds up to the first tie of Eq. (31): when the
    /// evader heads exactly along the pursuer's heading, (theta_p + pi) - theta_e is +-pi, the
    /// evader must turn around, and which way is decided by the (-pi, pi] convention (always left),
    /// so the mirrored game may turn the other way from there on.
    #[test]
    fn mirroring_holds_until_the_first_eq31_tie(s in scene()) {
        let d_bar = GameConfig::default().d_bar();
        let a = play(s, Steering::IntelligentEvader, 1000, true);
        let b = play(mirror(s), Steering::IntelligentEvader, 1000, true);
        let tie = a.path.iter().position(|r| {
            r.d <= d_bar + 1e-9 && wrap_angle(r.theta_p + PI - r.theta_e).abs() > PI - 1e-6
        });
        let upto = tie.map_or(a.path.len().max(b.path.len()), |i| i + 1);
        prop_assert!(a.path.len() >= upto && b.path.len() >= upto, "{} {} {}", a.path.len(), b.path.len(), upto);
        assert_mirrored(&a.path, &b.path, upto)?;
    }
}

fn assert_mirrored(a: &[PathRow], b: &[PathRow], rows: usize) -> Result<(), TestCaseError> {
    let close = |u: f64, v: f64| (u - v).abs() < 1e-6;
    // Headings are mirrored modulo a full turn (pi mirrors to -pi, which wraps back to pi).
    let opposite = |u: f64, v: f64| close(wrap_angle(u + v), 0.0);
    for (ra, rb) in a.iter().zip(b).take(rows) {
        prop_assert!(close(ra.t, rb.t));
        prop_assert!(
            close(ra.x_p, rb.x_p) && close(ra.y_p, -rb.y_p),
            "{:?} vs {:?}",
            ra,
            rb
        );
        prop_assert!(
            close(ra.x_e, rb.x_e) && close(ra.y_e, -rb.y_e),
            "{:?} vs {:?}",
            ra,
            rb
        );
        prop_assert!(opposite(ra.theta_p, rb.theta_p), "{:?} vs {:?}", ra, rb);
        prop_assert!(opposite(ra.theta_e, rb.theta_e), "{:?} vs {:?}", ra, rb);
        prop_assert!(close(ra.d, rb.d), "{:?} vs {:?}", ra, rb);
    }
    Ok(())
}
