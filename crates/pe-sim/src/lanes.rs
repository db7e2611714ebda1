//! [`Game::checked_step`] for `K` games side by side, bit for bit: [`step_lanes`].
//!
//! Each lane performs the operations of the scalar step in its order: the pursuer's move,
//! the sequential capture test, the evader's move, the distance, the line-of-sight angle,
//! the angle differences and their rates, the capture test and the reward. What changes is
//! only that the transcendental functions of the `K` lanes (each car's `tan` of its
//! steering, the exact arc's `sin` and `sin_cos`, or Euler's `sin_cos` of the heading, and
//! the line of sight's `atan2`) are computed together by [`rgfacl_math::lanes`], which gives
//! every lane the bits of the scalar function. [`Game`]'s own step stays the reference;
//! `tests/lanes.rs` checks this one against it on random games, steering and configurations.
//!
//! Euler's cached tangents of $\pm u_{\max}$ ([`crate::dynamics::CarStepper`]) are the values
//! `tan` returns for exactly those angles, so computing `tan` for every lane gives the same
//! bits; the stepping constants $T V$ and $T V / L$ are formed as the stepper forms them.
#![allow(clippy::needless_range_loop)]

use rgfacl_math::lanes::{atan2_lanes, sin_cos_lanes, sin_lanes, tan_lanes};

use crate::config::{CaptureTest, Integrator, RewardKind, RobotConfig};
use crate::dynamics::{clamp_steer, wrap_angle, CarState};
use crate::game::{Game, NonFiniteSteer, Side, StepOutcome};
use crate::strategy::Strategy;

/// Both cars of every lane moved by one sample: `cars[c][l]` (pursuer `c = 0`, evader 1)
/// with steering `u[c][l]` for the lanes in `on`, by `robot(c, l)`'s constants and `dt`, and
/// the integrator. The two cars' moves are independent, so each stage runs for both before
/// the next (more independent work in flight).
#[inline(always)]
fn move_cars<const K: usize>(
    integrator: Integrator,
    cars: &mut [[CarState; K]; 2],
    u: [&[f64; K]; 2],
    on: &[bool; K],
    robot: impl Fn(usize, usize) -> (RobotConfig, f64),
) {
    let mut us = [[0.0; K]; 2];
    let mut ks = [[(0.0, 0.0); K]; 2];
    for c in 0..2 {
        for l in 0..K {
            let (r, dt) = robot(c, l);
            // Lanes not moving compute tan(0): the fast path, result unused.
            us[c][l] = if on[l] {
                clamp_steer(u[c][l], r.max_steer)
            } else {
                0.0
            };
            ks[c][l] = (dt * r.speed, dt * r.speed / r.wheelbase);
        }
    }
    let tan = [tan_lanes(&us[0]), tan_lanes(&us[1])];
    match integrator {
        Integrator::Euler => {
            let th = cars.map(|cs| cs.map(|c| c.theta));
            let sc = [sin_cos_lanes(&th[0]), sin_cos_lanes(&th[1])];
            for c in 0..2 {
                let (sin, cos) = &sc[c];
                for l in 0..K {
                    if on[l] {
                        let (travel, turn) = ks[c][l];
                        let car = cars[c][l];
                        cars[c][l] = CarState {
                            x: car.x + travel * cos[l],
                            y: car.y + travel * sin[l],
                            theta: wrap_angle(car.theta + turn * tan[c][l]),
                        };
                    }
                }
            }
        }
        Integrator::ExactArc => {
            let mut turn = [[0.0; K]; 2];
            let mut half = [[0.0; K]; 2];
            let mut arc = [[0.0; K]; 2];
            for c in 0..2 {
                for l in 0..K {
                    // dt * v / L * tan(u), as step_car_exact_arc forms it.
                    turn[c][l] = ks[c][l].1 * tan[c][l];
                    half[c][l] = 0.5 * turn[c][l];
                    arc[c][l] = cars[c][l].theta + half[c][l];
                }
            }
            let sin_half = [sin_lanes(&half[0]), sin_lanes(&half[1])];
            let sc = [sin_cos_lanes(&arc[0]), sin_cos_lanes(&arc[1])];
            for c in 0..2 {
                let (sin, cos) = &sc[c];
                for l in 0..K {
                    if on[l] {
                        let sinc = if half[c][l] == 0.0 {
                            1.0
                        } else {
                            sin_half[c][l] / half[c][l]
                        };
                        let chord = ks[c][l].0 * sinc;
                        let car = cars[c][l];
                        cars[c][l] = CarState {
                            x: car.x + chord * cos[l],
                            y: car.y + chord * sin[l],
                            theta: wrap_angle(car.theta + turn[c][l]),
                        };
                    }
                }
            }
        }
    }
}

/// [`Game::checked_step`]`(u_p[l], u_e[l])` of `games[l]` for every lane `l` with `live[l]`,
/// its result in lane `l` (`None` for the lanes not live, whose games are left alone), bit for
/// bit the scalar step's. The games may have different configurations; if their integrators
/// or capture tests differ, every lane is stepped by [`Game::checked_step`] itself.
///
/// ```
/// use pe_sim::config::CheckedGameConfig;
/// use pe_sim::game::Game;
/// use pe_sim::lanes::step_lanes;
/// let cfg = CheckedGameConfig::default();
/// let mut games = [Game::new(&cfg, (-5.0, 9.0)), Game::new(&cfg, (3.0, -4.0))];
/// let mut want = games.clone();
/// let out = step_lanes(&mut games, &[true, true], &[0.5, -0.2], &[1.0, 0.3]);
/// assert_eq!(out[0], Some(Ok(want[0].checked_step(0.5, 1.0).unwrap())));
/// assert_eq!(out[1], Some(Ok(want[1].checked_step(-0.2, 0.3).unwrap())));
/// assert_eq!(games[1].evader(), want[1].evader());
/// ```
#[inline(always)]
pub fn step_lanes<const K: usize>(
    games: &mut [Game; K],
    live: &[bool; K],
    u_p: &[f64; K],
    u_e: &[f64; K],
) -> [Option<Result<StepOutcome, NonFiniteSteer>>; K] {
    let mut out = [None; K];
    let Some(first) = games.first() else {
        return out;
    };
    let (integrator, test) = (first.cfg.integrator, first.cfg.capture_test);
    if games
        .iter()
        .any(|g| g.cfg.integrator != integrator || g.cfg.capture_test != test)
    {
        for l in 0..K {
            if live[l] {
                out[l] = Some(games[l].checked_step(u_p[l], u_e[l]));
            }
        }
        return out;
    }
    // The steering check of checked_step: a refused lane's game is left unchanged.
    let mut on = [false; K];
    for l in 0..K {
        if !live[l] {
            continue;
        }
        if !u_p[l].is_finite() {
            out[l] = Some(Err(NonFiniteSteer {
                side: Side::Pursuer,
                value: u_p[l],
            }));
        } else if !u_e[l].is_finite() {
            out[l] = Some(Err(NonFiniteSteer {
                side: Side::Evader,
                value: u_e[l],
            }));
        } else {
            on[l] = true;
        }
    }
    let old_e: [CarState; K] = std::array::from_fn(|l| games[l].evader);
    let mut cars = [std::array::from_fn(|l| games[l].pursuer), old_e];
    move_cars(integrator, &mut cars, [u_p, u_e], &on, |c, l| {
        let cfg = &games[l].cfg;
        (if c == 0 { cfg.pursuer } else { cfg.evader }, cfg.dt)
    });
    let [p, e] = cars;
    // The sequential test: the pursuer moved, the evader not yet.
    let mut midway = [false; K];
    if test == CaptureTest::Sequential {
        for l in 0..K {
            let (dx, dy) = (old_e[l].x - p[l].x, old_e[l].y - p[l].y);
            midway[l] = (dx * dx + dy * dy).sqrt() < games[l].cfg.capture_radius;
        }
    }
    // The geometry: distance and line of sight.
    let mut dx = [0.0; K];
    let mut dy = [0.0; K];
    for l in 0..K {
        dx[l] = e[l].x - p[l].x;
        dy[l] = e[l].y - p[l].y;
    }
    let los = atan2_lanes(&dy, &dx);
    for l in 0..K {
        if !on[l] {
            continue;
        }
        let g = &mut games[l];
        let dt = g.cfg.dt;
        let before = g.distance;
        g.pursuer = p[l];
        g.evader = e[l];
        g.steps += 1;
        let old_delta = g.delta;
        g.distance = (dx[l] * dx[l] + dy[l] * dy[l]).sqrt();
        g.los = los[l];
        g.delta = [
            wrap_angle(g.los - g.pursuer.theta),
            wrap_angle(g.los - g.evader.theta),
        ];
        g.delta_dot = [
            wrap_angle(g.delta[0] - old_delta[0]) / dt,
            wrap_angle(g.delta[1] - old_delta[1]) / dt,
        ];
        g.captured = midway[l] || g.distance < g.cfg.capture_radius;
        let captured = g.captured;
        let mut reward_pursuer = match g.cfg.reward {
            RewardKind::ClosingDistance => (before - g.distance) * g.reward_scale,
            RewardKind::Sparse => {
                if captured {
                    1.0
                } else {
                    0.0
                }
            }
        };
        if captured {
            reward_pursuer += g.cfg.capture_reward;
        }
        out[l] = Some(Ok(StepOutcome {
            captured,
            distance: g.distance,
            reward_pursuer,
        }));
    }
    out
}

/// [`Strategy::steer`]`(strategy, &games[l], side)` for the lanes in `live` (0 elsewhere): the
/// fixed strategies read the state [`step_lanes`] left (the angle differences, the distance
/// and the headings), so no lane-wise function is needed.
#[inline(always)]
pub fn steer_lanes<const K: usize>(
    strategy: Strategy,
    games: &[Game; K],
    live: &[bool; K],
    side: Side,
) -> [f64; K] {
    std::array::from_fn(|l| {
        if live[l] {
            strategy.steer(&games[l], side)
        } else {
            0.0
        }
    })
}
