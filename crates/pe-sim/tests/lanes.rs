//! `lanes::step_lanes` is `Game::checked_step` lane by lane, bit for bit: random
//! configurations (both integrators, both capture tests, both rewards, other speeds and
//! limits), random starts, random steering (saturated, inside the limits, zero, huge, now and
//! then NaN or infinite), lanes live or not, many steps; every lane's outcome and whole state
//! (poses, distance, line of sight, observations, steps, capture) equal the scalar game's, and
//! `steer_lanes` gives each lane's strategy steering.
#![allow(clippy::needless_range_loop)]

use pe_sim::config::{CaptureTest, GameConfig, Integrator, RewardKind};
use pe_sim::game::{Game, Side};
use pe_sim::lanes::{steer_lanes, step_lanes};
use pe_sim::strategy::Strategy as Steering;
use proptest::prelude::*;

const K: usize = 8;

fn state_bits(g: &Game) -> Vec<u64> {
    let (p, e) = (g.pursuer(), g.evader());
    let mut v: Vec<u64> = [
        p.x,
        p.y,
        p.theta,
        e.x,
        e.y,
        e.theta,
        g.distance(),
        g.los_angle(),
    ]
    .iter()
    .map(|x| x.to_bits())
    .collect();
    for s in [Side::Pursuer, Side::Evader] {
        v.extend(g.observe(s).map(f64::to_bits));
    }
    v.push(g.steps() as u64);
    v.push(g.is_captured() as u64);
    v
}

fn steer() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -1.2..1.2f64,
        2 => prop_oneof![Just(0.0), Just(-0.0), Just(0.5), Just(-0.5), Just(1.0), Just(-1.0)],
        1 => -1e6..1e6f64,
        1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn step_lanes_is_checked_step_bit_for_bit(
        euler in any::<bool>(),
        sequential in any::<bool>(),
        sparse in any::<bool>(),
        speeds in (0.3..3.0f64, 0.3..3.0f64),
        capture_radius in 0.05..2.0f64,
        starts in proptest::collection::vec((-15.0..15.0f64, -15.0..15.0f64, -4.0..4.0f64), K),
        steering in proptest::collection::vec((steer(), steer(), any::<bool>()), K * 40),
        fixed in any::<bool>(),
    ) {
        let mut cfg = GameConfig {
            integrator: if euler { Integrator::Euler } else { Integrator::ExactArc },
            capture_test: if sequential { CaptureTest::Sequential } else { CaptureTest::AfterStep },
            reward: if sparse { RewardKind::Sparse } else { RewardKind::ClosingDistance },
            capture_radius,
            capture_reward: 0.25,
            ..GameConfig::default()
        };
        cfg.pursuer.speed = speeds.0;
        cfg.evader.speed = speeds.1;
        let cfg = cfg.checked().unwrap();
        let mut games: [Game; K] = std::array::from_fn(|l| {
            let (x, y, th) = starts[l];
            let mut g = Game::new(&cfg, (x, y));
            g.reset_states(*g.pursuer(), pe_sim::CarState::new(x, y, th));
            g
        });
        let mut want = games.clone();
        for t in 0..40 {
            let mut live = [false; K];
            let mut u_p = [0.0; K];
            let mut u_e = [0.0; K];
            for l in 0..K {
                let (a, b, on) = steering[t * K + l];
                live[l] = on || l == 0;
                (u_p[l], u_e[l]) = if fixed {
                    // The strategies' steering, as the games play it.
                    (
                        Steering::Classical.steer(&games[l], Side::Pursuer),
                        Steering::IntelligentEvader.steer(&games[l], Side::Evader),
                    )
                } else {
                    (a, b)
                };
            }
            for strategy in Steering::ALL {
                let lanes = steer_lanes(strategy, &games, &live, Side::Evader);
                for l in 0..K {
                    let want = if live[l] { strategy.steer(&want[l], Side::Evader) } else { 0.0 };
                    prop_assert_eq!(lanes[l].to_bits(), want.to_bits());
                }
            }
            let got = step_lanes(&mut games, &live, &u_p, &u_e);
            for l in 0..K {
                if live[l] {
                    let w = want[l].checked_step(u_p[l], u_e[l]);
                    prop_assert_eq!(
                        format!("{:?}", got[l].unwrap()),
                        format!("{:?}", w),
                        "lane {} step {}", l, t
                    );
                    if let (Some(Ok(a)), Ok(b)) = (got[l], w) {
                        prop_assert_eq!(a.reward_pursuer.to_bits(), b.reward_pursuer.to_bits());
                        prop_assert_eq!(a.distance.to_bits(), b.distance.to_bits());
                    }
                } else {
                    prop_assert!(got[l].is_none());
                }
                prop_assert_eq!(state_bits(&games[l]), state_bits(&want[l]), "lane {} step {}", l, t);
            }
        }
    }
}
