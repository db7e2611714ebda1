//! Guarding a territory (Isaacs 1965, *Differential Games*, §8.5 "the guarding of a target";
//! the Schwartz group's second testbed for fuzzy learners): a defender $D$ and an invader $I$,
//! both with simple motion (holonomic, speeds $v_d \ge v_i$). The invader wants to get as close
//! as possible to the territory, the defender to capture it as far from it as it can.
//!
//! ## The territory, the payoff (the choice made here)
//!
//! The territory is the closed disc of radius $\rho_T$ about $T$ (Isaacs' target point when
//! $\rho_T = 0$). The game ends when the defender comes within the capture radius $l$ of the
//! invader, or when the invader reaches the territory, or after `max_steps` samples. The payoff
//! (the invader's cost, the defender's gain) is the distance from the invader to the territory at
//! the end, $P = \max(0, |I - T| - \rho_T)$: 0 when the invader reaches it. Capture is tested
//! continuously (both run straight over a sample, so the closest approach is exact); a
//! capturing sample stops both at the moment of capture. Whether the
//! Schwartz group's papers use a disc, a line or a region is not checked here; a disc keeps the
//! closed-form value (`pe-value`'s `territory` module) bounded for equal speeds.
//!
//! ## Dynamics, observation, reward
//!
//! $\dot D = v_d (\cos\phi_d, \sin\phi_d)$, $\dot I = v_i (\cos\phi_i, \sin\phi_i)$, the headings
//! held over each sample of length $T_s$. [`TerritoryGame::observe`] gives the positions
//! relative to the territory's centre, $[x_d, y_d, x_i, y_i]$. The invader's reward is its
//! progress toward the territory, $r_i = (P_t - P_{t+1}) / (v_i T_s) \in [-1, 1]$, the
//! defender's $r_d = -r_i$.
//!
//! ## Parameters
//!
//! | symbol | field | default | unit |
//! |---|---|---|---|
//! | $v_d$ | `defender_speed` | 1 | m/s |
//! | $v_i$ | `invader_speed` | 1 (Isaacs' equal speeds) | m/s |
//! | $l$ | `capture_radius` | 0.05 | m |
//! | $T$ | `territory` | (0, 0) | m |
//! | $\rho_T$ | `territory_radius` | 0.5 | m |
//! | $T_s$ | `dt` | 0.05 | s |
//! | | `max_steps` | 2000 | |
//!
//! ## Fixed strategies
//!
//! [`Defender::PurePursuit`] runs at the invader; [`Defender::Guard`] runs to the midpoint of
//! the invader and the territory's centre (staying between them). [`Invader::Straight`] runs
//! straight at the territory's centre; [`Invader::Flank`] runs at the territory's edge point
//! farthest from the defender's side. The optimal players are in `pe-value`.

use rgfacl_math as math;
use serde::{Deserialize, Serialize};

/// Why a territory configuration, strategy name, state or action was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TerritoryError {
    /// A quantity that must be finite and positive is not.
    #[error("`{field}` must be a finite number > 0, found {value}")]
    NotPositive {
        /// The field.
        field: &'static str,
        /// The value found.
        value: f64,
    },
    /// A quantity that must be finite is not (or is negative where it must not be).
    #[error("`{field}` must be a finite number{extra}, found {value}")]
    NotFinite {
        /// The field.
        field: &'static str,
        /// A range, e.g. " >= 0".
        extra: &'static str,
        /// The value found.
        value: f64,
    },
    /// The invader is faster than the defender.
    #[error("`invader_speed` ({invader}) must not exceed `defender_speed` ({defender})")]
    InvaderTooFast {
        /// $v_i$.
        invader: f64,
        /// $v_d$.
        defender: f64,
    },
    /// `max_steps` is 0.
    #[error("`max_steps` must be at least 1")]
    NoSteps,
    /// A strategy name that is not known.
    #[error("unknown {side} strategy `{name}`; expected one of: {allowed}")]
    UnknownStrategy {
        /// `defender` or `invader`.
        side: &'static str,
        /// The name given.
        name: String,
        /// The known names.
        allowed: &'static str,
    },
}

fn finite(field: &'static str, value: f64) -> Result<(), TerritoryError> {
    if value.is_finite() && value.abs() <= 1e6 {
        Ok(())
    } else {
        Err(TerritoryError::NotFinite {
            field,
            extra: " within +-1e6",
            value,
        })
    }
}

/// The game's parameters (the module's table gives the defaults).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TerritoryConfig {
    /// $v_d$ (m/s).
    pub defender_speed: f64,
    /// $v_i \le v_d$ (m/s).
    pub invader_speed: f64,
    /// Capture radius $l$ (m).
    pub capture_radius: f64,
    /// The territory's centre $T$ (m).
    pub territory: (f64, f64),
    /// The territory's radius $\rho_T \ge 0$ (m).
    pub territory_radius: f64,
    /// Sampling time (s).
    pub dt: f64,
    /// Truncation (samples).
    pub max_steps: usize,
}

impl Default for TerritoryConfig {
    fn default() -> Self {
        TerritoryConfig {
            defender_speed: 1.0,
            invader_speed: 1.0,
            capture_radius: 0.05,
            territory: (0.0, 0.0),
            territory_radius: 0.5,
            dt: 0.05,
            max_steps: 2000,
        }
    }
}

impl TerritoryConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), TerritoryError> {
        for (field, value) in [
            ("defender_speed", self.defender_speed),
            ("invader_speed", self.invader_speed),
            ("capture_radius", self.capture_radius),
            ("dt", self.dt),
        ] {
            if !(value.is_finite() && value > 0.0 && value <= 1e6) {
                return Err(TerritoryError::NotPositive { field, value });
            }
        }
        finite("territory.x", self.territory.0)?;
        finite("territory.y", self.territory.1)?;
        if !(self.territory_radius.is_finite() && (0.0..=1e6).contains(&self.territory_radius)) {
            return Err(TerritoryError::NotFinite {
                field: "territory_radius",
                extra: " in [0, 1e6]",
                value: self.territory_radius,
            });
        }
        if self.invader_speed > self.defender_speed {
            return Err(TerritoryError::InvaderTooFast {
                invader: self.invader_speed,
                defender: self.defender_speed,
            });
        }
        if self.max_steps == 0 {
            return Err(TerritoryError::NoSteps);
        }
        Ok(())
    }

    /// The payoff of an invader at `p`: its distance to the territory (0 inside).
    pub fn payoff_at(&self, p: (f64, f64)) -> f64 {
        (math::hypot(p.0 - self.territory.0, p.1 - self.territory.1) - self.territory_radius)
            .max(0.0)
    }
}

/// What one [`TerritoryGame::step`] produced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TerritoryStep {
    /// The defender is within $l$ of the invader.
    pub captured: bool,
    /// The invader reached the territory.
    pub reached: bool,
    /// The step limit was reached first.
    pub truncated: bool,
    /// The invader's distance to the territory after the step (m).
    pub payoff: f64,
    /// The invader's reward (the defender's is its negative).
    pub reward_invader: f64,
}

/// One game: plain data.
#[derive(Debug, Clone, PartialEq)]
pub struct TerritoryGame {
    cfg: TerritoryConfig,
    defender: (f64, f64),
    invader: (f64, f64),
    steps: usize,
}

impl TerritoryGame {
    /// A game from both positions; checks the configuration and the positions.
    pub fn new(
        cfg: &TerritoryConfig,
        defender: (f64, f64),
        invader: (f64, f64),
    ) -> Result<Self, TerritoryError> {
        cfg.validate()?;
        let mut g = TerritoryGame {
            cfg: *cfg,
            defender,
            invader,
            steps: 0,
        };
        g.reset(defender, invader)?;
        Ok(g)
    }

    /// Starts a new episode.
    pub fn reset(
        &mut self,
        defender: (f64, f64),
        invader: (f64, f64),
    ) -> Result<(), TerritoryError> {
        finite("defender.x", defender.0)?;
        finite("defender.y", defender.1)?;
        finite("invader.x", invader.0)?;
        finite("invader.y", invader.1)?;
        self.defender = defender;
        self.invader = invader;
        self.steps = 0;
        Ok(())
    }

    /// Starts a new episode with each player at `(radius, bearing)` (m, rad) about the
    /// territory's centre: the random start of the Gymnasium and PettingZoo environments, which
    /// draw the numbers.
    pub fn reset_polar(
        &mut self,
        defender: (f64, f64),
        invader: (f64, f64),
    ) -> Result<(), TerritoryError> {
        let (tx, ty) = self.cfg.territory;
        let at = |(r, a): (f64, f64)| {
            let (s, c) = math::sin_cos(a);
            (tx + r * c, ty + r * s)
        };
        self.reset(at(defender), at(invader))
    }

    /// One sample: the defender runs along heading `phi_d`, the invader along `phi_i` (rad).
    /// Refuses non-finite headings and steps after the end, leaving the game unchanged.
    pub fn step(&mut self, phi_d: f64, phi_i: f64) -> Result<TerritoryStep, TerritoryError> {
        finite("phi_d", phi_d)?;
        finite("phi_i", phi_i)?;
        let before = self.payoff();
        let h = self.cfg.dt;
        if !self.is_over() {
            let (d0, i0) = (self.defender, self.invader);
            let (s, c) = math::sin_cos(phi_d);
            let vd = (
                self.cfg.defender_speed * h * c,
                self.cfg.defender_speed * h * s,
            );
            let (s, c) = math::sin_cos(phi_i);
            let vi = (
                self.cfg.invader_speed * h * c,
                self.cfg.invader_speed * h * s,
            );
            // Both run straight over the sample, so their separation is linear in time: capture
            // is tested at its closest approach, not only at the sample's end (an invader could
            // otherwise pass through the defender between samples).
            let r0 = (i0.0 - d0.0, i0.1 - d0.1);
            let dr = (vi.0 - vd.0, vi.1 - vd.1);
            let dd = dr.0 * dr.0 + dr.1 * dr.1;
            let mut t = if dd > 0.0 {
                (-(r0.0 * dr.0 + r0.1 * dr.1) / dd).clamp(0.0, 1.0)
            } else {
                1.0
            };
            if math::hypot(r0.0 + t * dr.0, r0.1 + t * dr.1) > self.cfg.capture_radius {
                t = 1.0;
            } else {
                // The first time within the capture radius: |r0 + t dr| = l.
                let b = r0.0 * dr.0 + r0.1 * dr.1;
                let c0 = r0.0 * r0.0 + r0.1 * r0.1 - self.cfg.capture_radius.powi(2);
                let disc = (b * b - dd * c0).max(0.0);
                if dd > 0.0 {
                    t = ((-b - disc.sqrt()) / dd).clamp(0.0, t);
                }
            }
            self.defender = (d0.0 + t * vd.0, d0.1 + t * vd.1);
            self.invader = (i0.0 + t * vi.0, i0.1 + t * vi.1);
            self.steps += 1;
        }
        let payoff = self.payoff();
        Ok(TerritoryStep {
            captured: self.is_captured(),
            reached: self.has_reached(),
            truncated: !self.is_captured()
                && !self.has_reached()
                && self.steps >= self.cfg.max_steps,
            payoff,
            reward_invader: (before - payoff) / (self.cfg.invader_speed * h),
        })
    }

    /// $[x_d, y_d, x_i, y_i]$ relative to the territory's centre (m).
    pub fn observe(&self) -> [f64; 4] {
        let t = self.cfg.territory;
        [
            self.defender.0 - t.0,
            self.defender.1 - t.1,
            self.invader.0 - t.0,
            self.invader.1 - t.1,
        ]
    }

    /// The configuration.
    pub fn config(&self) -> &TerritoryConfig {
        &self.cfg
    }
    /// The defender's position.
    pub fn defender(&self) -> (f64, f64) {
        self.defender
    }
    /// The invader's position.
    pub fn invader(&self) -> (f64, f64) {
        self.invader
    }
    /// Samples taken.
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// Defender-invader distance (m).
    pub fn distance(&self) -> f64 {
        math::hypot(
            self.invader.0 - self.defender.0,
            self.invader.1 - self.defender.1,
        )
    }
    /// The invader's current distance to the territory (m): the payoff if the game ended now.
    pub fn payoff(&self) -> f64 {
        self.cfg.payoff_at(self.invader)
    }
    /// Whether the defender is within $l$ (and the invader had not reached the territory).
    pub fn is_captured(&self) -> bool {
        // The relative tolerance keeps a capture placed exactly on the circle by `step`.
        self.distance() <= self.cfg.capture_radius * (1.0 + 1e-9) && !self.has_reached()
    }
    /// Whether the invader is in the territory.
    pub fn has_reached(&self) -> bool {
        self.payoff() <= 0.0
    }
    /// Captured, reached or truncated.
    pub fn is_over(&self) -> bool {
        self.is_captured() || self.has_reached() || self.steps >= self.cfg.max_steps
    }
}

fn heading(from: (f64, f64), to: (f64, f64)) -> f64 {
    math::atan2(to.1 - from.1, to.0 - from.0)
}

/// The defender's fixed strategies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Defender {
    /// Run at the invader.
    PurePursuit,
    /// Run to the midpoint of the invader and the territory's centre.
    Guard,
}

impl std::str::FromStr for Defender {
    type Err = TerritoryError;
    fn from_str(s: &str) -> Result<Self, TerritoryError> {
        match s {
            "pure_pursuit" | "pure-pursuit" => Ok(Defender::PurePursuit),
            "guard" => Ok(Defender::Guard),
            other => Err(TerritoryError::UnknownStrategy {
                side: "defender",
                name: other.into(),
                allowed: "pure_pursuit, guard",
            }),
        }
    }
}

impl Defender {
    /// The heading (rad) in `game`.
    pub fn heading(self, game: &TerritoryGame) -> f64 {
        let (d, i, t) = (game.defender(), game.invader(), game.config().territory);
        match self {
            Defender::PurePursuit => heading(d, i),
            Defender::Guard => heading(d, ((i.0 + t.0) / 2.0, (i.1 + t.1) / 2.0)),
        }
    }
}

/// The invader's fixed strategies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Invader {
    /// Run straight at the territory's centre.
    Straight,
    /// Run at the point of the territory's edge at right angles to the defender's bearing
    /// from the centre, on the invader's side.
    Flank,
}

impl std::str::FromStr for Invader {
    type Err = TerritoryError;
    fn from_str(s: &str) -> Result<Self, TerritoryError> {
        match s {
            "straight" => Ok(Invader::Straight),
            "flank" => Ok(Invader::Flank),
            other => Err(TerritoryError::UnknownStrategy {
                side: "invader",
                name: other.into(),
                allowed: "straight, flank",
            }),
        }
    }
}

impl Invader {
    /// The heading (rad) in `game`.
    pub fn heading(self, game: &TerritoryGame) -> f64 {
        let [xd, yd, xi, yi] = game.observe();
        let cfg = game.config();
        let t = cfg.territory;
        match self {
            Invader::Straight => heading(game.invader(), t),
            Invader::Flank => {
                let bd = math::atan2(yd, xd);
                let side = if xd * yi - yd * xi >= 0.0 { 1.0 } else { -1.0 };
                let a = bd + side * std::f64::consts::FRAC_PI_2;
                let (s, c) = math::sin_cos(a);
                let r = cfg.territory_radius;
                heading(game.invader(), (t.0 + r * c, t.1 + r * s))
            }
        }
    }
}

/// The outcome of a played game.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TerritoryPlay {
    /// Captured before reaching the territory.
    pub captured: bool,
    /// The invader reached the territory.
    pub reached: bool,
    /// The payoff at the end: the invader's distance to the territory (m).
    pub payoff: f64,
    /// Samples played.
    pub steps: usize,
}

/// Plays `game` to its end with two controllers returning headings (rad).
pub fn play_territory(
    game: &mut TerritoryGame,
    mut defender: impl FnMut(&TerritoryGame) -> f64,
    mut invader: impl FnMut(&TerritoryGame) -> f64,
) -> Result<TerritoryPlay, TerritoryError> {
    while !game.is_over() {
        let d = defender(game);
        let i = invader(game);
        game.step(d, i)?;
    }
    Ok(TerritoryPlay {
        captured: game.is_captured(),
        reached: game.has_reached(),
        payoff: game.payoff(),
        steps: game.steps(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_configs_are_refused() {
        let d = TerritoryConfig::default();
        d.validate().unwrap();
        for bad in [
            TerritoryConfig {
                defender_speed: 0.0,
                ..d
            },
            TerritoryConfig {
                invader_speed: f64::NAN,
                ..d
            },
            TerritoryConfig {
                invader_speed: 2.0,
                ..d
            },
            TerritoryConfig {
                territory_radius: -1.0,
                ..d
            },
            TerritoryConfig {
                territory: (f64::INFINITY, 0.0),
                ..d
            },
            TerritoryConfig { max_steps: 0, ..d },
        ] {
            assert!(bad.validate().is_err(), "{bad:?}");
        }
        assert!(TerritoryGame::new(&d, (f64::NAN, 0.0), (1.0, 1.0)).is_err());
        assert!("zigzag".parse::<Invader>().is_err());
        assert_eq!("guard".parse::<Defender>().unwrap(), Defender::Guard);
    }

    #[test]
    fn a_straight_invader_reaches_an_absent_defender_and_pursuit_captures_otherwise() {
        let cfg = TerritoryConfig::default();
        // The defender far behind: the invader reaches the territory, payoff 0.
        let mut g = TerritoryGame::new(&cfg, (30.0, 0.0), (-3.0, 0.0)).unwrap();
        let r = play_territory(
            &mut g,
            |g| Defender::PurePursuit.heading(g),
            |g| Invader::Straight.heading(g),
        )
        .unwrap();
        assert!(r.reached && r.payoff == 0.0, "{r:?}");
        // The defender between the invader and the territory: capture, payoff > 0.
        let mut g = TerritoryGame::new(&cfg, (-1.0, 0.0), (-3.0, 0.0)).unwrap();
        let r = play_territory(
            &mut g,
            |g| Defender::PurePursuit.heading(g),
            |g| Invader::Straight.heading(g),
        )
        .unwrap();
        assert!(r.captured && (r.payoff - 1.5).abs() < 0.1, "{r:?}");
    }

    #[test]
    fn an_invader_cannot_pass_through_the_defender_between_samples() {
        let cfg = TerritoryConfig {
            dt: 0.5,
            ..TerritoryConfig::default()
        };
        // Head-on at 2 m/s closing, 0.5 s samples: 1 m per sample, capture radius 0.05 m.
        let mut g = TerritoryGame::new(&cfg, (-1.0, 0.0), (-1.7, 0.0)).unwrap();
        let out = g.step(std::f64::consts::PI, 0.0).unwrap();
        assert!(out.captured, "{out:?}");
        assert!((g.distance() - 0.05).abs() < 1e-9, "{}", g.distance());
    }

    #[test]
    fn rewards_are_bounded_and_bad_headings_refused() {
        let cfg = TerritoryConfig::default();
        let mut g = TerritoryGame::new(&cfg, (2.0, 2.0), (-3.0, 1.0)).unwrap();
        for k in 0..40 {
            let out = g.step(k as f64, -(k as f64)).unwrap();
            assert!(out.reward_invader.abs() <= 1.0 + 1e-9);
        }
        let before = g.clone();
        assert!(g.step(f64::NAN, 0.0).is_err());
        assert_eq!(g, before);
        let [_, _, xi, yi] = g.observe();
        assert_eq!((xi, yi), g.invader());
    }
}
