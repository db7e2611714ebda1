//! Isaacs' homicidal chauffeur (Isaacs 1965, *Differential Games*, Example 1.9.2 and §10.2):
//! a car of speed $v_p$ and smallest turning radius $R$ against a holonomic evader of speed
//! $v_e < v_p$; capture when the distance drops to the capture radius $l$.
//!
//! ## Dynamics
//!
//! $$ \dot x_p = v_p \cos\theta, \quad \dot y_p = v_p \sin\theta, \quad
//!    \dot\theta = u\thinspace\frac{v_p}{R},\ u \in [-1, 1]; \qquad
//!    \dot x_e = v_e \cos\phi, \quad \dot y_e = v_e \sin\phi,\ \phi \text{ free.} $$
//!
//! Each sample of length $T$ holds $u$ and $\phi$ and is integrated exactly (a circular arc of
//! radius $R/|u|$ or a straight segment for the car, a straight segment for the evader).
//!
//! ## Reduced state (observation)
//!
//! The evader in the car's frame (Isaacs' reduced coordinates): $x$ along the car's heading,
//! $y$ to its left, [`ChauffeurGame::observe`] $= [x, y]$ (m). The value depends on it only.
//!
//! ## Reward, termination
//!
//! The closing distance like the game of two cars, $r_p = (D_t - D_{t+1}) / ((v_p + v_e) T)
//! \in [-1, 1]$, $r_e = -r_p$. Capture when $d \le l$ after a step (or at the start); the game
//! is truncated after `max_steps` samples. The capture time is (steps taken) $\times T$.
//!
//! ## Parameters and their source
//!
//! Merz (1971, *The homicidal chauffeur*, PhD thesis, Stanford) normalises $v_p = 1$, $R = 1$
//! and studies the game in the two ratios $\gamma = v_e / v_p$ and $\beta = l / R$; the defaults
//! are those normalised units with $\gamma = 0.5$ and $\beta = 0.5$, a point above Isaacs'
//! capture condition $\beta \ge \sqrt{1-\gamma^2} + \arcsin\gamma - 1 \approx 0.3896$ (the
//! car captures from everywhere).
//!
//! | symbol | field | default | unit |
//! |---|---|---|---|
//! | $v_p$ | `pursuer_speed` | 1 | m/s |
//! | $R$ | `turn_radius` | 1 | m |
//! | $v_e$ | `evader_speed` | 0.5 | m/s |
//! | $l$ | `capture_radius` | 0.5 | m |
//! | $T$ | `dt` | 0.05 | s |
//! | | `max_steps` | 2000 | |
//!
//! ## Fixed strategies
//!
//! [`ChauffeurPursuer::PurePursuit`]: turn toward the evader at full rate, or by just the bearing
//! when that is less than one sample's full turn. [`ChauffeurEvader::Radial`]: flee along the
//! line of sight (the flight of the radial bound $(d - l)/(v_p - v_e)$).
//! [`ChauffeurEvader::Swerve`]: Isaacs' swerve, radial flight until the car is within $R$, then
//! run toward the centre of the car's turning circle on the evader's side, which the car cannot
//! enter without first turning away.

use rgfacl_math as math;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::dynamics::{wrap_angle, CarState};

/// Why a chauffeur configuration, strategy name or action was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ChauffeurError {
    /// A quantity that must be finite and positive is not.
    #[error("`{field}` must be a finite number > 0, found {value}")]
    NotPositive {
        /// The field.
        field: &'static str,
        /// The value found.
        value: f64,
    },
    /// The evader is not slower than the car.
    #[error("`evader_speed` ({evader}) must be below `pursuer_speed` ({pursuer}) in the homicidal chauffeur")]
    EvaderTooFast {
        /// $v_e$.
        evader: f64,
        /// $v_p$.
        pursuer: f64,
    },
    /// `max_steps` is 0.
    #[error("`max_steps` must be at least 1")]
    NoSteps,
    /// A position, heading or action that is not finite.
    #[error("`{field}` must be a finite number, found {value}")]
    NotFinite {
        /// What it is.
        field: &'static str,
        /// The value found.
        value: f64,
    },
    /// A strategy name that is not known.
    #[error("unknown {side} strategy `{name}`; expected one of: {allowed}")]
    UnknownStrategy {
        /// `pursuer` or `evader`.
        side: &'static str,
        /// The name given.
        name: String,
        /// The known names.
        allowed: &'static str,
    },
}

fn positive(field: &'static str, value: f64) -> Result<(), ChauffeurError> {
    if value.is_finite() && value > 0.0 && value <= 1e6 {
        Ok(())
    } else {
        Err(ChauffeurError::NotPositive { field, value })
    }
}

/// Checks that `value` is finite.
pub fn finite(field: &'static str, value: f64) -> Result<(), ChauffeurError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ChauffeurError::NotFinite { field, value })
    }
}

/// The homicidal chauffeur's parameters (the module's table gives the defaults and their source).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ChauffeurConfig {
    /// $v_p$ (m/s).
    pub pursuer_speed: f64,
    /// Smallest turning radius $R$ (m).
    pub turn_radius: f64,
    /// $v_e$ (m/s), below $v_p$.
    pub evader_speed: f64,
    /// Capture radius $l$ (m).
    pub capture_radius: f64,
    /// Sampling time $T$ (s).
    pub dt: f64,
    /// Truncation (samples).
    pub max_steps: usize,
}

impl Default for ChauffeurConfig {
    fn default() -> Self {
        ChauffeurConfig {
            pursuer_speed: 1.0,
            turn_radius: 1.0,
            evader_speed: 0.5,
            capture_radius: 0.5,
            dt: 0.05,
            max_steps: 2000,
        }
    }
}

impl ChauffeurConfig {
    /// Checks every field: positive finite numbers (at most $10^6$), $v_e < v_p$, `max_steps >= 1`.
    pub fn validate(&self) -> Result<(), ChauffeurError> {
        positive("pursuer_speed", self.pursuer_speed)?;
        positive("turn_radius", self.turn_radius)?;
        positive("evader_speed", self.evader_speed)?;
        positive("capture_radius", self.capture_radius)?;
        positive("dt", self.dt)?;
        if self.evader_speed >= self.pursuer_speed {
            return Err(ChauffeurError::EvaderTooFast {
                evader: self.evader_speed,
                pursuer: self.pursuer_speed,
            });
        }
        if self.max_steps == 0 {
            return Err(ChauffeurError::NoSteps);
        }
        Ok(())
    }

    /// The speed ratio $\gamma = v_e / v_p$.
    pub fn speed_ratio(&self) -> f64 {
        self.evader_speed / self.pursuer_speed
    }

    /// The car's largest turn rate $v_p / R$ (rad/s).
    pub fn max_turn_rate(&self) -> f64 {
        self.pursuer_speed / self.turn_radius
    }

    /// Isaacs' capture threshold on $l/R$: $\sqrt{1-\gamma^2} + \arcsin\gamma - 1$.
    pub fn capture_threshold(&self) -> f64 {
        let g = self.speed_ratio();
        let c = (1.0 - g * g).sqrt();
        c + math::atan2(g, c) - 1.0
    }

    /// Isaacs' capture condition $l/R \ge \sqrt{1-\gamma^2} + \arcsin\gamma - 1$: the car
    /// captures from every state.
    pub fn captures_everywhere(&self) -> bool {
        self.capture_radius / self.turn_radius >= self.capture_threshold()
    }
}

/// The evader's position in the car's frame: `x` along the heading, `y` to the left.
pub fn to_car_frame(pursuer: &CarState, evader: (f64, f64)) -> (f64, f64) {
    let (dx, dy) = (evader.0 - pursuer.x, evader.1 - pursuer.y);
    let (s, c) = math::sin_cos(pursuer.theta);
    (c * dx + s * dy, -s * dx + c * dy)
}

/// The car after one sample of turn command `u` (clamped to $[-1, 1]$), exactly.
pub fn step_car(p: &CarState, u: f64, cfg: &ChauffeurConfig) -> CarState {
    let u = u.clamp(-1.0, 1.0);
    let v = cfg.pursuer_speed;
    let h = cfg.dt;
    let w = u * cfg.max_turn_rate();
    if w.abs() < 1e-12 {
        let (s, c) = math::sin_cos(p.theta);
        return CarState::new(p.x + v * h * c, p.y + v * h * s, p.theta);
    }
    let th1 = p.theta + w * h;
    let r = v / w;
    CarState::new(
        p.x + r * (math::sin(th1) - math::sin(p.theta)),
        p.y - r * (math::cos(th1) - math::cos(p.theta)),
        th1,
    )
}

/// What one [`ChauffeurGame::step`] produced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChauffeurStep {
    /// $d \le l$ after the step.
    pub captured: bool,
    /// The step limit was reached without capture.
    pub truncated: bool,
    /// Distance after the step (m).
    pub distance: f64,
    /// The pursuer's reward (the evader's is its negative).
    pub reward_pursuer: f64,
}

/// One homicidal-chauffeur game: plain data, no allocation when stepping.
#[derive(Debug, Clone, PartialEq)]
pub struct ChauffeurGame {
    cfg: ChauffeurConfig,
    pursuer: CarState,
    evader: (f64, f64),
    steps: usize,
    distance: f64,
    captured: bool,
}

impl ChauffeurGame {
    /// A game from the car's pose and the evader's position; checks all of them.
    pub fn new(
        cfg: &ChauffeurConfig,
        pursuer: CarState,
        evader: (f64, f64),
    ) -> Result<Self, ChauffeurError> {
        cfg.validate()?;
        let mut g = ChauffeurGame {
            cfg: *cfg,
            pursuer,
            evader,
            steps: 0,
            distance: 0.0,
            captured: false,
        };
        g.reset(pursuer, evader)?;
        Ok(g)
    }

    /// A game with the car at the origin heading along $x$ and the evader at `(x, y)` in the
    /// car's frame (the reduced state).
    pub fn from_relative(cfg: &ChauffeurConfig, x: f64, y: f64) -> Result<Self, ChauffeurError> {
        Self::new(cfg, CarState::new(0.0, 0.0, 0.0), (x, y))
    }

    /// Starts a new episode.
    pub fn reset(&mut self, pursuer: CarState, evader: (f64, f64)) -> Result<(), ChauffeurError> {
        for (f, v) in [
            ("pursuer.x", pursuer.x),
            ("pursuer.y", pursuer.y),
            ("pursuer.theta", pursuer.theta),
            ("evader.x", evader.0),
            ("evader.y", evader.1),
        ] {
            finite(f, v)?;
        }
        self.pursuer = CarState::new(pursuer.x, pursuer.y, pursuer.theta);
        self.evader = evader;
        self.steps = 0;
        self.distance = self.compute_distance();
        self.captured = self.distance <= self.cfg.capture_radius;
        Ok(())
    }

    /// Starts a new episode with the car at the origin heading along $x$ and the evader at
    /// `distance` along world bearing `bearing` (rad): the random start of the Gymnasium and
    /// PettingZoo environments, which draw the two numbers.
    pub fn reset_polar(&mut self, distance: f64, bearing: f64) -> Result<(), ChauffeurError> {
        let (s, c) = math::sin_cos(bearing);
        self.reset(CarState::new(0.0, 0.0, 0.0), (distance * c, distance * s))
    }

    fn compute_distance(&self) -> f64 {
        math::hypot(
            self.evader.0 - self.pursuer.x,
            self.evader.1 - self.pursuer.y,
        )
    }

    /// One sample: the car turns with command `u` (clamped to $[-1, 1]$), the evader runs along
    /// the world heading `phi` (rad). Refuses non-finite actions, leaving the game unchanged.
    pub fn step(&mut self, u: f64, phi: f64) -> Result<ChauffeurStep, ChauffeurError> {
        finite("u", u)?;
        finite("phi", phi)?;
        let before = self.distance;
        let h = self.cfg.dt;
        self.pursuer = step_car(&self.pursuer, u, &self.cfg);
        let (s, c) = math::sin_cos(phi);
        self.evader.0 += self.cfg.evader_speed * h * c;
        self.evader.1 += self.cfg.evader_speed * h * s;
        self.steps += 1;
        self.distance = self.compute_distance();
        self.captured = self.distance <= self.cfg.capture_radius;
        let reward_pursuer =
            (before - self.distance) / ((self.cfg.pursuer_speed + self.cfg.evader_speed) * h);
        Ok(ChauffeurStep {
            captured: self.captured,
            truncated: !self.captured && self.steps >= self.cfg.max_steps,
            distance: self.distance,
            reward_pursuer,
        })
    }

    /// The reduced state: the evader in the car's frame, $[x, y]$ (m).
    pub fn observe(&self) -> [f64; 2] {
        let (x, y) = to_car_frame(&self.pursuer, self.evader);
        [x, y]
    }

    /// The configuration.
    pub fn config(&self) -> &ChauffeurConfig {
        &self.cfg
    }
    /// The car's pose.
    pub fn pursuer(&self) -> CarState {
        self.pursuer
    }
    /// The evader's position.
    pub fn evader(&self) -> (f64, f64) {
        self.evader
    }
    /// Distance (m).
    pub fn distance(&self) -> f64 {
        self.distance
    }
    /// Samples taken.
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// Time (s).
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.cfg.dt
    }
    /// Whether $d \le l$.
    pub fn is_captured(&self) -> bool {
        self.captured
    }
    /// Captured or truncated.
    pub fn is_over(&self) -> bool {
        self.captured || self.steps >= self.cfg.max_steps
    }
}

/// The car's fixed strategies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ChauffeurPursuer {
    /// Turn toward the evader (pure pursuit), at most at full rate.
    PurePursuit,
}

impl std::str::FromStr for ChauffeurPursuer {
    type Err = ChauffeurError;
    fn from_str(s: &str) -> Result<Self, ChauffeurError> {
        match s {
            "pure_pursuit" | "pure-pursuit" => Ok(ChauffeurPursuer::PurePursuit),
            other => Err(ChauffeurError::UnknownStrategy {
                side: "pursuer",
                name: other.into(),
                allowed: "pure_pursuit",
            }),
        }
    }
}

impl ChauffeurPursuer {
    /// The turn command $u \in [-1, 1]$ in `game`.
    pub fn turn(self, game: &ChauffeurGame) -> f64 {
        let [x, y] = game.observe();
        let bearing = math::atan2(y, x);
        let cfg = game.config();
        (bearing / (cfg.max_turn_rate() * cfg.dt)).clamp(-1.0, 1.0)
    }
}

/// The evader's fixed strategies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ChauffeurEvader {
    /// Flee along the line of sight.
    Radial,
    /// Radial flight beyond $R$; within it, run toward the centre of the car's turning circle on
    /// the evader's side.
    Swerve,
}

impl std::str::FromStr for ChauffeurEvader {
    type Err = ChauffeurError;
    fn from_str(s: &str) -> Result<Self, ChauffeurError> {
        match s {
            "radial" => Ok(ChauffeurEvader::Radial),
            "swerve" => Ok(ChauffeurEvader::Swerve),
            other => Err(ChauffeurError::UnknownStrategy {
                side: "evader",
                name: other.into(),
                allowed: "radial, swerve",
            }),
        }
    }
}

impl ChauffeurEvader {
    /// The world heading $\phi$ (rad) in `game`.
    pub fn heading(self, game: &ChauffeurGame) -> f64 {
        let p = game.pursuer();
        let e = game.evader();
        let radial = math::atan2(e.1 - p.y, e.0 - p.x);
        match self {
            ChauffeurEvader::Radial => radial,
            ChauffeurEvader::Swerve => {
                let r = game.config().turn_radius;
                if game.distance() > r {
                    return radial;
                }
                let [_, y] = game.observe();
                // Centre of the turning circle on the evader's side, in the world frame.
                let side = if y >= 0.0 { 1.0 } else { -1.0 };
                let a = p.theta + side * PI / 2.0;
                let (s, c) = math::sin_cos(a);
                let (cx, cy) = (p.x + r * c, p.y + r * s);
                let (dx, dy) = (cx - e.0, cy - e.1);
                if math::hypot(dx, dy) < 1e-9 {
                    radial
                } else {
                    wrap_angle(math::atan2(dy, dx))
                }
            }
        }
    }
}

/// The outcome of one played game.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ChauffeurPlay {
    /// Whether $d \le l$ was reached.
    pub captured: bool,
    /// Capture time (s), `None` without capture.
    pub capture_time: Option<f64>,
    /// Samples played.
    pub steps: usize,
    /// Smallest distance (m).
    pub min_distance: f64,
}

/// Plays `game` to capture or truncation with two controllers: `pursuer` returns $u$, `evader`
/// returns the world heading $\phi$. Non-finite actions end the game with an error.
pub fn play_chauffeur(
    game: &mut ChauffeurGame,
    mut pursuer: impl FnMut(&ChauffeurGame) -> f64,
    mut evader: impl FnMut(&ChauffeurGame) -> f64,
) -> Result<ChauffeurPlay, ChauffeurError> {
    let mut min_distance = game.distance();
    while !game.is_over() {
        let u = pursuer(game);
        let phi = evader(game);
        let out = game.step(u, phi)?;
        min_distance = min_distance.min(out.distance);
    }
    Ok(ChauffeurPlay {
        captured: game.is_captured(),
        capture_time: game.is_captured().then(|| game.time()),
        steps: game.steps(),
        min_distance,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_on_the_capture_side() {
        let c = ChauffeurConfig::default();
        c.validate().unwrap();
        assert!((c.capture_threshold() - 0.389_6).abs() < 1e-4);
        assert!(c.captures_everywhere());
    }

    #[test]
    fn bad_configs_are_refused() {
        let d = ChauffeurConfig::default();
        for bad in [
            ChauffeurConfig {
                pursuer_speed: f64::NAN,
                ..d
            },
            ChauffeurConfig {
                turn_radius: 0.0,
                ..d
            },
            ChauffeurConfig {
                evader_speed: -1.0,
                ..d
            },
            ChauffeurConfig {
                evader_speed: 1.0,
                ..d
            },
            ChauffeurConfig {
                capture_radius: f64::INFINITY,
                ..d
            },
            ChauffeurConfig { max_steps: 0, ..d },
        ] {
            assert!(bad.validate().is_err(), "{bad:?}");
        }
        let e = ChauffeurConfig {
            evader_speed: 2.0,
            ..d
        }
        .validate()
        .unwrap_err();
        assert!(e.to_string().contains("must be below"), "{e}");
    }

    #[test]
    fn the_car_follows_its_turning_circle() {
        let cfg = ChauffeurConfig::default();
        let mut p = CarState::new(0.0, 0.0, 0.0);
        // A quarter turn left at full lock ends at (R, R) heading pi/2.
        let n = (PI / 2.0 / (cfg.max_turn_rate() * cfg.dt)).round() as usize;
        let cfg = ChauffeurConfig {
            dt: PI / 2.0 / n as f64,
            ..cfg
        };
        for _ in 0..n {
            p = step_car(&p, 1.0, &cfg);
        }
        assert!(
            (p.x - 1.0).abs() < 1e-9 && (p.y - 1.0).abs() < 1e-9,
            "{p:?}"
        );
        assert!((p.theta - PI / 2.0).abs() < 1e-9);
    }

    #[test]
    fn observe_is_the_evader_in_the_car_frame() {
        let cfg = ChauffeurConfig::default();
        let g = ChauffeurGame::new(&cfg, CarState::new(1.0, 1.0, PI / 2.0), (1.0, 3.0)).unwrap();
        let [x, y] = g.observe();
        assert!((x - 2.0).abs() < 1e-12 && y.abs() < 1e-12);
        let g = ChauffeurGame::new(&cfg, CarState::new(1.0, 1.0, PI / 2.0), (0.0, 1.0)).unwrap();
        let [x, y] = g.observe();
        assert!(x.abs() < 1e-12 && (y - 1.0).abs() < 1e-12);
    }

    #[test]
    fn pure_pursuit_captures_a_radially_fleeing_evader_no_sooner_than_the_radial_bound() {
        let cfg = ChauffeurConfig::default();
        let mut g = ChauffeurGame::from_relative(&cfg, 3.0, 0.0).unwrap();
        let r = play_chauffeur(
            &mut g,
            |g| ChauffeurPursuer::PurePursuit.turn(g),
            |g| ChauffeurEvader::Radial.heading(g),
        )
        .unwrap();
        assert!(r.captured);
        // Straight ahead: a straight chase, (d - l) / (v_p - v_e) = 5 s, to the sample.
        assert!(
            (r.capture_time.unwrap() - 5.0).abs() <= cfg.dt + 1e-9,
            "{r:?}"
        );
        let mut g = ChauffeurGame::from_relative(&cfg, -1.0, 2.0).unwrap();
        let r = play_chauffeur(
            &mut g,
            |g| ChauffeurPursuer::PurePursuit.turn(g),
            |g| ChauffeurEvader::Swerve.heading(g),
        )
        .unwrap();
        let bound = (5f64.sqrt() - 0.5) / 0.5;
        assert!(!r.captured || r.capture_time.unwrap() >= bound - cfg.dt);
    }

    #[test]
    fn rewards_are_bounded_and_bad_actions_refused() {
        let cfg = ChauffeurConfig::default();
        let mut g = ChauffeurGame::from_relative(&cfg, 2.0, 1.0).unwrap();
        for i in 0..50 {
            let out = g.step((i as f64).sin(), i as f64).unwrap();
            assert!(out.reward_pursuer.abs() <= 1.0 + 1e-12);
        }
        let before = g.clone();
        assert!(g.step(f64::NAN, 0.0).is_err());
        assert_eq!(g, before);
        assert!(ChauffeurGame::from_relative(&cfg, f64::INFINITY, 0.0).is_err());
        assert!("zigzag".parse::<ChauffeurEvader>().is_err());
        assert_eq!(
            "pure-pursuit".parse::<ChauffeurPursuer>().unwrap(),
            ChauffeurPursuer::PurePursuit
        );
    }
}
