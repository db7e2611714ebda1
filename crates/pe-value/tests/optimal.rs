//! The value solver against analytic bounds and by simulation (saddle-point checks), on a
//! small domain solved once for the whole file (CI-sized).

use std::sync::{Arc, OnceLock};

use pe_sim::config::GameConfig;
use pe_sim::dynamics::CarState;
use pe_sim::game::{Game, Side};
use pe_sim::play::play_controllers;
use pe_sim::strategy::{Controller, Strategy};
use pe_value::{solve, Opponent, OptimalPlayer, SolveSpec, ValueGrid};
use rand::{Rng, SeedableRng};

/// The stated error of the small test grid's values and of the optimal pursuer against the
/// paper's evaders (s): see `docs/optimal.md`.
const EPS: f64 = 0.35;

/// The stated error of games involving the lookahead evader within 2 m (s), measured on this
/// grid (worst 3.49 s): the lookahead players do not realise the grid's value there.
const EPS_NEAR: f64 = 3.6;

/// The small grids, each solved once for the whole file (by whichever test needs it first):
/// the upper value (pursuer first), the lower value (evader first) and the best response to
/// the simple evader.
fn solved(which: usize) -> Arc<ValueGrid> {
    static GRIDS: [OnceLock<Arc<ValueGrid>>; 3] =
        [OnceLock::new(), OnceLock::new(), OnceLock::new()];
    GRIDS[which]
        .get_or_init(|| {
            let cfg = GameConfig::default();
            let spec = SolveSpec::ci();
            let (spec, o) = match which {
                0 => (spec, Opponent::Optimal),
                1 => (spec.lower(), Opponent::Optimal),
                _ => (spec, Opponent::Law(Strategy::SimpleEvader)),
            };
            Arc::new(solve(&cfg.clone().checked().unwrap(), &spec, o, &mut |_, _| true).unwrap())
        })
        .clone()
}

fn grid(opponent: Opponent) -> Arc<ValueGrid> {
    match opponent {
        Opponent::Optimal => solved(0),
        _ => solved(2),
    }
}

fn lower() -> Arc<ValueGrid> {
    solved(1)
}

/// Starts within 2 m, where the small domain's solution is unaffected by its 3 m edge.
fn starts(n: usize) -> Vec<(CarState, CarState)> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
    (0..n)
        .map(|_| {
            let r = rng.random_range(0.4..2.0);
            let b = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
            let th_p = rng.random_range(-3.0..3.0);
            let th_e = rng.random_range(-3.0..3.0);
            let p = CarState::new(
                rng.random_range(-5.0..5.0),
                rng.random_range(-5.0..5.0),
                th_p,
            );
            let e = CarState::new(p.x + r * (th_p + b).cos(), p.y + r * (th_p + b).sin(), th_e);
            (p, e)
        })
        .collect()
}

fn time(
    p: CarState,
    e: CarState,
    pursuer: &mut dyn Controller,
    evader: &mut dyn Controller,
) -> f64 {
    let mut g = Game::from_states(&Default::default(), p, e);
    let res = play_controllers(&mut g, pursuer, evader, 400, false);
    res.capture_time.unwrap_or(f64::INFINITY)
}

/// The optimal evader with its steering negated.
struct Negated(OptimalPlayer);
impl Controller for Negated {
    fn steer(&mut self, obs: [f64; 2], game: &Game, side: Side) -> f64 {
        -self.0.steer(obs, game, side)
    }
}

#[test]
fn a_fleeing_evader_straight_ahead_is_captured_no_earlier_than_the_bound() {
    let g = grid(Opponent::Optimal);
    let p = CarState::default();
    for d in [0.5, 1.0, 1.5, 2.0] {
        let e = CarState::new(d, 0.0, 0.0);
        let bound = (d - 0.1) / (2.0 - 1.0);
        let v = g.value(&p, &e);
        assert!(v >= bound - 1e-9, "d = {d}: V = {v} < {bound}");
        assert!(v <= bound + EPS, "d = {d}: V = {v}");
        let mut op = OptimalPlayer::new(g.clone());
        let mut oe = OptimalPlayer::new(lower());
        let t = time(p, e, &mut op, &mut oe);
        assert!(
            t >= bound - 1e-9 && t <= v + EPS,
            "d = {d}: t = {t}, V = {v}"
        );
    }
}

#[test]
fn saddle_point_checks_by_simulation() {
    let g = grid(Opponent::Optimal);
    let n = 50;
    // (t - V) of the optimal pursuer against the optimal evader, and (V - t) of the optimal
    // evader against the classical and optimal pursuers.
    let mut against_optimal = Vec::new();
    let mut shortfalls = Vec::new();
    let mut negated = Vec::new();
    for (p, e) in starts(n) {
        let v = g.value(&p, &e);
        let v_lo = lower().value(&p, &e);
        assert!(v.is_finite() && v_lo.is_finite());
        assert!(
            (v - v_lo).abs() <= EPS,
            "upper {v} and lower {v_lo} values differ"
        );
        // The optimal pursuer captures the paper's evaders no later than V + EPS ...
        for mut law in [Strategy::SimpleEvader, Strategy::IntelligentEvader] {
            let t = time(p, e, &mut OptimalPlayer::new(g.clone()), &mut law);
            assert!(
                t <= v + EPS,
                "{law} evader from {p:?} {e:?}: t = {t} > V = {v} + {EPS}"
            );
        }
        // ... and the optimal evader no later than V + EPS_NEAR.
        let t = time(
            p,
            e,
            &mut OptimalPlayer::new(g.clone()),
            &mut OptimalPlayer::new(lower()),
        );
        assert!(
            t <= v + EPS_NEAR,
            "optimal evader from {p:?} {e:?}: t = {t} > V = {v} + {EPS_NEAR}"
        );
        against_optimal.push(t - v);
        // The optimal evader is captured by every pursuer no earlier than V - EPS_NEAR.
        for pursuer in ["classical", "optimal"] {
            let mut oe = OptimalPlayer::new(lower());
            let t = match pursuer {
                "optimal" => time(p, e, &mut OptimalPlayer::new(g.clone()), &mut oe),
                _ => time(p, e, &mut Strategy::Classical, &mut oe),
            };
            assert!(
                t >= v_lo - EPS_NEAR,
                "{pursuer} pursuer from {p:?} {e:?}: t = {t} < V = {v_lo} - {EPS_NEAR}"
            );
            shortfalls.push(v_lo - t);
        }
        // The same check for an evader steering the opposite way.
        let t = time(
            p,
            e,
            &mut OptimalPlayer::new(g.clone()),
            &mut Negated(OptimalPlayer::new(lower())),
        );
        negated.push(v_lo - t);
    }
    let share = |xs: &[f64]| xs.iter().filter(|x| **x <= EPS).count() as f64 / xs.len() as f64;
    let worst = |xs: &[f64]| xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    eprintln!(
        "optimal pursuer vs optimal evader: t - V <= {EPS} in {:.0}% (worst {:.2}); optimal evader: V - t <= {EPS} in {:.0}% (worst {:.2}); negated evader: {:.0}% (worst {:.2})",
        100.0 * share(&against_optimal),
        worst(&against_optimal),
        100.0 * share(&shortfalls),
        worst(&shortfalls),
        100.0 * share(&negated),
        worst(&negated)
    );
    // Most games come within EPS of the value; the negated evader's do not.
    assert!(share(&against_optimal) >= 0.8);
    assert!(share(&shortfalls) >= 0.6);
    assert!(
        share(&negated) < 0.2,
        "the negated evader does as well as the optimal one"
    );
    assert!(
        worst(&negated) > EPS_NEAR,
        "the negated evader passes the per-start check"
    );
}

#[test]
fn best_response_to_the_simple_evader_is_no_slower_than_the_value() {
    let g = grid(Opponent::Optimal);
    let br = grid(Opponent::Law(Strategy::SimpleEvader));
    let mut worst: f64 = f64::NEG_INFINITY;
    for (p, e) in starts(50) {
        let v = g.value(&p, &e);
        let b = br.value(&p, &e);
        assert!(b <= v + EPS, "BR {b} > V {v}");
        let t = time(
            p,
            e,
            &mut OptimalPlayer::new(br.clone()),
            &mut Strategy::SimpleEvader,
        );
        worst = worst.max(t - b);
        assert!(t <= b + EPS, "BR pursuer: t = {t} > {b} + {EPS}");
        // The simple evader is no harder for the optimal pursuer than the value says either.
        let t_opt = time(
            p,
            e,
            &mut OptimalPlayer::new(g.clone()),
            &mut Strategy::SimpleEvader,
        );
        assert!(t_opt <= v + EPS);
    }
    eprintln!("worst t - V_BR: {worst:.3}");
}
