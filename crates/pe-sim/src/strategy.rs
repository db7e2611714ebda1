//! Fixed steering strategies (Eqs. 28-32) and the [`Controller`] interface.
//!
//! **Classical strategy** (either robot $\kappa$): steer by the angle difference to the line of
//! sight, saturated at the steering limit,
//!
//! $$ u_\kappa = \begin{cases}
//!   -u_{\kappa\max} & \delta_\kappa < -u_{\kappa\max} \cr
//!   \delta_\kappa & -u_{\kappa\max} \le \delta_\kappa \le u_{\kappa\max} \cr
//!   u_{\kappa\max} & \delta_\kappa > u_{\kappa\max}
//! \end{cases} \tag{28} $$
//!
//! $$ \delta_\kappa = \tan^{-1}\negthinspace\left(\frac{y_e - y_p}{x_e - x_p}\right) - \theta_\kappa \tag{29} $$
//!
//! **Simple evader**: run away along the line of sight,
//!
//! $$ u_e = \tan^{-1}\negthinspace\left(\frac{y_e - y_p}{x_e - x_p}\right) - \theta_e \tag{30} $$
//!
//! **Intelligent evader**: Eq. (30) while $d > \bar d$; once the pursuer is within $\bar d$ (its
//! smallest turning radius), turn to the direction opposite the pursuer's heading, exploiting the
//! evader's sharper steering:
//!
//! $$ u_e = (\theta_p + \pi) - \theta_e \tag{31} $$
//!
//! $$ \bar d = \frac{L_p}{\tan(u_{p\max})} \tag{32} $$
//!
//! Implementation choices, the same in every strategy: $\tan^{-1}$ is `atan2`, so the LoS angle
//! covers the whole circle; every angle difference is wrapped into $(-\pi, \pi]$ *before* it is
//! clamped to the steering limit (otherwise $\delta = 350°$ would steer hard left instead of
//! slightly right). With that, the evader's classical strategy (Eqs. 28-29 with $\kappa = e$) and
//! the simple evader (Eq. 30, saturated by the robot) give the same steering.
//!
//! # Extension point
//!
//! Anything that steers a robot implements [`Controller`]: it gets the side's observation
//! $[\delta, \dot\delta]$, the whole game (read only) and which side it plays. [`Strategy`] is a
//! `Controller`; a learned fuzzy controller is another (wrap the `Fis` in a struct whose `steer`
//! evaluates it on `obs`). [`crate::play::play_controllers`] runs any pair of them.

use serde::{Deserialize, Serialize};

use crate::dynamics::{clamp_steer, wrap_angle};
use crate::game::{Game, Side};

/// A strategy name used for the wrong robot.
#[derive(Debug, Clone, thiserror::Error, PartialEq, Eq)]
#[error("strategy `{strategy}` cannot steer the {side}; the {side} can use: {allowed}")]
pub struct StrategyError {
    /// The strategy asked for.
    pub strategy: Strategy,
    /// The side it was asked for.
    pub side: Side,
    /// The strategies that side can use, comma separated.
    pub allowed: &'static str,
}

/// A strategy name that is none of [`Strategy::name`]'s (the error of `Strategy`'s `FromStr`).
#[derive(Debug, Clone, thiserror::Error, PartialEq, Eq)]
#[error("unknown strategy {found:?}; expected one of: classical, simple, intelligent")]
pub struct UnknownStrategy {
    /// The name given.
    pub found: String,
}

/// The fixed strategies of Section 4. Plain `Copy` data; steering never allocates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Strategy {
    /// Eqs. (28)-(29) for either robot: steer toward $\delta_\kappa$, saturated.
    #[serde(rename = "classical")]
    Classical,
    /// Eq. (30), evader only: run along the line of sight away from the pursuer.
    #[serde(rename = "simple")]
    SimpleEvader,
    /// Eqs. (30)-(32), evader only: as `simple` while $d > \bar d$, else Eq. (31).
    #[serde(rename = "intelligent")]
    IntelligentEvader,
}

impl std::fmt::Display for Strategy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Strategy {
    type Err = UnknownStrategy;
    /// The names of [`Strategy::name`]: `classical`, `simple`, `intelligent`.
    fn from_str(s: &str) -> Result<Self, UnknownStrategy> {
        Strategy::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| UnknownStrategy {
                found: s.to_string(),
            })
    }
}

impl Strategy {
    /// Every strategy, in the order of the paper's Section 4.
    pub const ALL: [Strategy; 3] = [
        Strategy::Classical,
        Strategy::SimpleEvader,
        Strategy::IntelligentEvader,
    ];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Strategy::Classical => "classical",
            Strategy::SimpleEvader => "simple",
            Strategy::IntelligentEvader => "intelligent",
        }
    }

    /// Whether this strategy is defined for `side` (the evader strategies are evader only).
    pub fn supports(self, side: Side) -> bool {
        matches!((self, side), (Strategy::Classical, _) | (_, Side::Evader))
    }

    /// `Ok` if this strategy is defined for `side`, else an error naming the allowed ones.
    pub fn check_side(self, side: Side) -> Result<(), StrategyError> {
        if self.supports(side) {
            Ok(())
        } else {
            Err(StrategyError {
                strategy: self,
                side,
                allowed: match side {
                    Side::Pursuer => "classical",
                    Side::Evader => "classical, simple, intelligent",
                },
            })
        }
    }

    /// The steering angle (rad) this strategy chooses for `side` in the current state of `game`,
    /// already clamped to that robot's limit.
    ///
    /// An evader-only strategy asked to steer the pursuer (see [`Strategy::supports`]) steers it
    /// classically, which is also what Eq. (30) with $\kappa = p$ would give.
    #[inline]
    pub fn steer(self, game: &Game, side: Side) -> f64 {
        let max = game.robot(side).max_steer;
        match (self, side) {
            (Strategy::IntelligentEvader, Side::Evader) if game.distance() <= game.d_bar() => {
                // Eq. (31), wrapped before clamping.
                let away = game.pursuer().theta + std::f64::consts::PI;
                clamp_steer(wrap_angle(away - game.evader().theta), max)
            }
            // Eqs. (28)-(29) and Eq. (30): delta is wrapped by the game.
            _ => clamp_steer(game.delta(side), max),
        }
    }
}

/// Anything that can steer one robot: a fixed [`Strategy`], a learned fuzzy controller, a
/// closure ([`FnController`]).
///
/// `steer` is called once per step with the side's observation $[\delta, \dot\delta]$ (the same as
/// `game.observe(side)`) and must return a steering angle in radians; values beyond the robot's
/// limit are clamped by the dynamics. Implementations used in training loops should not allocate.
///
/// ```
/// use pe_sim::config::CheckedGameConfig;
/// use pe_sim::game::{Game, Side};
/// use pe_sim::strategy::{Controller, Strategy};
/// let game = Game::new(&CheckedGameConfig::default(), (-5.0, 9.0));
/// let mut pursuer = Strategy::Classical;
/// // `Strategy` also has an inherent `steer(game, side)`; name the trait to get this one.
/// let u = Controller::steer(&mut pursuer, game.observe(Side::Pursuer), &game, Side::Pursuer);
/// assert_eq!(u, 0.5); // the evader is far to the left: full left lock
/// ```
pub trait Controller {
    /// The steering angle (rad) for `side`.
    fn steer(&mut self, obs: [f64; 2], game: &Game, side: Side) -> f64;

    /// Called before each episode; stateful controllers clear their state here.
    fn reset(&mut self) {}
}

impl Controller for Strategy {
    #[inline]
    fn steer(&mut self, _obs: [f64; 2], game: &Game, side: Side) -> f64 {
        Strategy::steer(*self, game, side)
    }
}

impl<C: Controller + ?Sized> Controller for &mut C {
    #[inline]
    fn steer(&mut self, obs: [f64; 2], game: &Game, side: Side) -> f64 {
        (**self).steer(obs, game, side)
    }
    fn reset(&mut self) {
        (**self).reset()
    }
}

impl<C: Controller + ?Sized> Controller for Box<C> {
    #[inline]
    fn steer(&mut self, obs: [f64; 2], game: &Game, side: Side) -> f64 {
        (**self).steer(obs, game, side)
    }
    fn reset(&mut self) {
        (**self).reset()
    }
}

/// A controller from a closure `FnMut(obs, &Game, Side) -> f64`.
///
/// ```
/// use pe_sim::game::{Game, Side};
/// use pe_sim::strategy::{Controller, FnController};
/// // A proportional-derivative law on (delta, delta-dot).
/// let mut pd = FnController(|[d, dd]: [f64; 2], _: &Game, _: Side| 2.0 * d + 0.1 * dd);
/// let game = Game::new(&Default::default(), (5.0, 0.0));
/// assert_eq!(pd.steer([0.1, 1.0], &game, Side::Pursuer), 0.30000000000000004);
/// ```
pub struct FnController<F>(pub F);

impl<F: FnMut([f64; 2], &Game, Side) -> f64> Controller for FnController<F> {
    #[inline]
    fn steer(&mut self, obs: [f64; 2], game: &Game, side: Side) -> f64 {
        (self.0)(obs, game, side)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::GameConfig;
    use crate::dynamics::CarState;
    use std::f64::consts::PI;

    fn game(p: CarState, e: CarState) -> Game {
        Game::from_states(&Default::default(), p, e)
    }

    #[test]
    fn classical_pursuer_saturates_and_tracks() {
        // Evader straight ahead: no steering.
        let g = game(CarState::new(0.0, 0.0, 0.0), CarState::new(5.0, 0.0, 0.0));
        assert_eq!(Strategy::Classical.steer(&g, Side::Pursuer), 0.0);
        // Slightly left: steer by delta itself.
        let g = game(CarState::new(0.0, 0.0, 0.0), CarState::new(5.0, 1.0, 0.0));
        assert!((Strategy::Classical.steer(&g, Side::Pursuer) - 0.2f64.atan()).abs() < 1e-15);
        // Far right: right lock.
        let g = game(CarState::new(0.0, 0.0, 0.0), CarState::new(0.0, -5.0, 0.0));
        assert_eq!(Strategy::Classical.steer(&g, Side::Pursuer), -0.5);
    }

    #[test]
    fn angle_difference_is_wrapped_before_clamping() {
        // Pursuer heading 170 deg, evader at LoS -170 deg: delta is +20 deg (left), not -340.
        let h = 170f64.to_radians();
        let los = -170f64.to_radians();
        let g = game(
            CarState::new(0.0, 0.0, h),
            CarState::new(5.0 * los.cos(), 5.0 * los.sin(), 0.0),
        );
        let u = Strategy::Classical.steer(&g, Side::Pursuer);
        assert!((u - 20f64.to_radians()).abs() < 1e-9, "{u}");
    }

    #[test]
    fn atan2_not_atan_for_the_line_of_sight() {
        // Evader behind the pursuer: atan would say "straight ahead" (delta = 0).
        let g = game(CarState::new(0.0, 0.0, 0.0), CarState::new(-5.0, 0.01, 0.0));
        assert_eq!(Strategy::Classical.steer(&g, Side::Pursuer), 0.5);
    }

    #[test]
    fn simple_evader_runs_along_the_line_of_sight() {
        // Pursuer at origin, evader at (1, 4) heading 0: LoS 76 deg, saturates at +1 rad.
        let g = game(CarState::new(0.0, 0.0, 0.0), CarState::new(1.0, 4.0, 0.0));
        assert_eq!(Strategy::SimpleEvader.steer(&g, Side::Evader), 1.0);
        let g = game(CarState::new(0.0, 0.0, 0.0), CarState::new(3.0, 0.3, 0.0));
        assert!((Strategy::SimpleEvader.steer(&g, Side::Evader) - 0.1f64.atan()).abs() < 1e-15);
        // The evader's classical strategy is the same law.
        assert_eq!(
            Strategy::Classical.steer(&g, Side::Evader),
            Strategy::SimpleEvader.steer(&g, Side::Evader)
        );
    }

    #[test]
    fn intelligent_evader_switches_at_d_bar() {
        let d_bar = GameConfig::default().d_bar();
        // Pursuer heading +x, evader ahead of it heading +y.
        let far = game(
            CarState::new(0.0, 0.0, 0.0),
            CarState::new(d_bar + 1e-9, 0.0, PI / 2.0),
        );
        // Far: Eq. (30), LoS 0 minus heading pi/2 -> -pi/2, saturated to -1.
        assert_eq!(Strategy::IntelligentEvader.steer(&far, Side::Evader), -1.0);
        let near = game(
            CarState::new(0.0, 0.0, 0.0),
            CarState::new(d_bar, 0.0, PI / 2.0),
        );
        // Near (d <= d_bar): Eq. (31), (0 + pi) - pi/2 = +pi/2, saturated to +1.
        assert_eq!(Strategy::IntelligentEvader.steer(&near, Side::Evader), 1.0);
        let near = game(CarState::new(0.0, 0.0, 0.0), CarState::new(0.3, 0.0, 2.9));
        // (0 + pi) - 2.9 = 0.2416: unsaturated.
        let u = Strategy::IntelligentEvader.steer(&near, Side::Evader);
        assert!((u - (PI - 2.9)).abs() < 1e-15);
        // Eq. (31) is wrapped too: (theta_p + pi) - theta_e = 2 pi + 0.1 here, which is 0.1 rad
        // (slightly left), not a hard right lock.
        let near = game(
            CarState::new(0.0, 0.0, 3.0),
            CarState::new(0.3, 0.0, 3.0 - PI - 0.1),
        );
        let u = Strategy::IntelligentEvader.steer(&near, Side::Evader);
        assert!((u - 0.1).abs() < 1e-12, "{u}");
        assert!(u.abs() < 1.0, "wrapped first: {u}");
    }

    /// Regression (found by the mirror property test): when the evader heads exactly along the
    /// pursuer's heading, Eq. (31) asks for a half turn, (theta_p + pi) - theta_e = +-pi, and the
    /// (-pi, pi] convention makes it turn left in the scene and in its mirror image alike. This
    /// happens once in each Table 3 game, when the pursuer first closes to d_bar from behind.
    #[test]
    fn eq31_half_turn_tie_turns_left_in_both_mirror_images() {
        for heading in [-1.5741820537838227, 0.0, 2.0] {
            for sign in [1.0, -1.0] {
                let h = sign * heading;
                let g = game(
                    CarState::new(0.0, 0.0, h),
                    CarState::new(0.3 * h.cos(), 0.3 * h.sin(), h),
                );
                assert_eq!(
                    Strategy::IntelligentEvader.steer(&g, Side::Evader),
                    1.0,
                    "heading {h}"
                );
            }
        }
    }

    #[test]
    fn evader_strategies_are_rejected_for_the_pursuer() {
        assert!(Strategy::Classical.check_side(Side::Pursuer).is_ok());
        assert!(Strategy::Classical.check_side(Side::Evader).is_ok());
        assert!(Strategy::SimpleEvader.check_side(Side::Evader).is_ok());
        let e = Strategy::IntelligentEvader
            .check_side(Side::Pursuer)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "strategy `intelligent` cannot steer the pursuer; the pursuer can use: classical"
        );
    }

    #[test]
    fn controllers_compose() {
        let g = game(CarState::new(0.0, 0.0, 0.0), CarState::new(5.0, 1.0, 0.0));
        let mut s = Strategy::Classical;
        let mut boxed: Box<dyn Controller> = Box::new(Strategy::Classical);
        let mut f = FnController(|obs: [f64; 2], _: &Game, _| obs[0]);
        let obs = g.observe(Side::Pursuer);
        let want = Strategy::Classical.steer(&g, Side::Pursuer);
        assert_eq!(Controller::steer(&mut s, obs, &g, Side::Pursuer), want);
        assert_eq!(boxed.steer(obs, &g, Side::Pursuer), want);
        assert_eq!(f.steer(obs, &g, Side::Pursuer), want);
    }
}
