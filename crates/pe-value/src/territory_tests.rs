//! Guarding a territory: the closed form against the grid at 50 random states, and saddle
//! checks by simulation.

use super::*;
use pe_sim::territory::{play_territory, Defender, Invader};
use rand::{Rng, SeedableRng};

fn faster() -> TerritoryConfig {
    TerritoryConfig {
        defender_speed: 1.5,
        ..TerritoryConfig::default()
    }
}

fn random_state(rng: &mut impl Rng) -> ((f64, f64), (f64, f64)) {
    loop {
        let d = (rng.random_range(-4.0..4.0), rng.random_range(-4.0..4.0));
        let i = (rng.random_range(-4.0..4.0), rng.random_range(-4.0..4.0));
        if math::hypot(d.0 - i.0, d.1 - i.1) > 0.5 {
            return (d, i);
        }
    }
}

#[test]
fn closed_form_special_cases() {
    let cfg = TerritoryConfig::default();
    // Equal speeds, both on the x axis, the defender between: the bisector at x = -2, 1.5 m
    // from the territory's edge.
    let s = solve_territory(&cfg, (-1.0, 0.0), (-3.0, 0.0)).unwrap();
    assert!((s.value - 1.5).abs() < 1e-12 && (s.target.0 + 2.0).abs() < 1e-12);
    // The invader nearer the territory than the defender: it gets in, value 0.
    assert_eq!(
        solve_territory(&cfg, (3.0, 0.0), (-1.0, 0.0))
            .unwrap()
            .value,
        0.0
    );
    // A defender twice as fast at the territory's centre, the invader 3 m away: the Apollonius
    // circle meets the axis at 3 - 1 = 2 and 3 + 3 = 6 (|p - I| = |p - D| / 2), value 2 - 0.5.
    let fast = TerritoryConfig {
        defender_speed: 2.0,
        ..cfg
    };
    let s = solve_territory(&fast, (0.0, 0.0), (3.0, 0.0)).unwrap();
    assert!((s.value - 1.5).abs() < 1e-12, "{s:?}");
    assert!(solve_territory(&cfg, (1.0, 1.0), (1.0, 1.0)).is_err());
    assert!(solve_territory(&cfg, (f64::NAN, 1.0), (1.0, 1.0)).is_err());
}

#[test]
fn the_grid_agrees_with_the_closed_form_at_50_random_states() {
    let grid = TerritoryGrid::ci();
    for cfg in [TerritoryConfig::default(), faster()] {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
        let mut worst: f64 = 0.0;
        let mut worst_abs: f64 = 0.0;
        for _ in 0..50 {
            let (d, i) = random_state(&mut rng);
            let exact = solve_territory(&cfg, d, i).unwrap().value;
            let g = grid_value(&cfg, d, i, &grid).unwrap();
            // Stated error: two node spacings plus 3% of the players' distances to the territory
            // (the 16-heading eikonal's direction error, at most 1 - cos(pi/16) = 1.9%).
            let err = 2.0 * grid.spacing() + 0.03 * (math::hypot(d.0, d.1) + math::hypot(i.0, i.1));
            worst = worst.max((g - exact).abs() / err);
            worst_abs = worst_abs.max((g - exact).abs());
            assert!(
                (g - exact).abs() <= err,
                "D {d:?} I {i:?}: grid {g}, closed form {exact}, error {err}"
            );
        }
        eprintln!(
            "v_d = {}: largest |grid - closed form| = {worst_abs:.4} m, \
             {worst:.3} of the stated error",
            cfg.defender_speed
        );
    }
}

fn play(
    cfg: &TerritoryConfig,
    d: (f64, f64),
    i: (f64, f64),
    fd: impl FnMut(&TerritoryGame) -> f64,
    fi: impl FnMut(&TerritoryGame) -> f64,
) -> f64 {
    let mut g = TerritoryGame::new(cfg, d, i).unwrap();
    play_territory(&mut g, fd, fi).unwrap().payoff
}

#[test]
fn saddle_check_by_simulation() {
    for cfg in [TerritoryConfig::default(), faster()] {
        let err = cfg.capture_radius + 2.0 * cfg.defender_speed * cfg.dt;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(32);
        for _ in 0..10 {
            let (d, i) = random_state(&mut rng);
            let v = solve_territory(&cfg, d, i).unwrap().value;
            let oo = play(&cfg, d, i, optimal_defender, optimal_invader);
            assert!(
                (oo - v).abs() <= err,
                "opt/opt {oo} vs V {v} from D {d:?} I {i:?}"
            );
            for inv in [Invader::Straight, Invader::Flank] {
                let p = play(&cfg, d, i, optimal_defender, |g| inv.heading(g));
                assert!(p >= v - err, "opt defender vs {inv:?}: {p} < V {v}");
            }
            for def in [Defender::PurePursuit, Defender::Guard] {
                let p = play(&cfg, d, i, |g| def.heading(g), optimal_invader);
                assert!(p <= v + err, "{def:?} vs opt invader: {p} > V {v}");
            }
        }
    }
}
