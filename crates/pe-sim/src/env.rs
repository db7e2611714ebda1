//! One pursuit-evasion environment: what one Gymnasium `rgfacl/PursuitEvasion-v0`
//! environment (and one game of the vector environment, and the PettingZoo environment with the
//! evader steered from outside) is. The learner steers the pursuer; the evader follows the
//! spec's fixed [`Strategy`] ([`GameEnv::step`]) or is steered by the caller
//! ([`GameEnv::step_both`]); an episode ends on capture (*terminated*) or after `max_steps`
//! steps without one (*truncated*); a reset without a start puts the evader at a random start
//! drawn from the environment's own stream.
//!
//! Everything an environment needs is here once: the start sampler, the truncation rule, the
//! checks and the defaults ([`DEFAULT_START_RANGE`], [`DEFAULT_MIN_START_DISTANCE`]).
//! [`crate::vec_game::VecGame`] vectorises [`GameEnv`]; the Python environments wrap it
//! (`rgfacl._core.GameEnv`).
//!
//! The paper's training loop does not run on this environment, on purpose:
//! `rgfacl_experiment::trial::PursuitEnv` is the environment of Algorithm 1's trials. It holds what a
//! Gymnasium environment has no place for: in game 3 an evader that learns inside the step, and
//! the optimal evader of a configured run. Its starts are the run configuration's (`[starts]`:
//! a distance band around the pursuer, on the trial's ChaCha8 stream), not this square on
//! numpy's stream. Its episodes end at the step count the training driver gives. Both
//! environments step one [`Game`], which owns the dynamics, the capture test and the reward.
//!
//! ## Random starts
//!
//! The evader start is drawn uniformly from the square $[-R, R]^2$ (`start_range` $R$) and drawn
//! again while it is closer than `min_start_distance` to the pursuer's configured position,
//! from a [`NpRandom`]: seeded with an integer, it draws exactly what numpy's
//! `np.random.default_rng(seed).uniform(-R, R, size=2)` (Gymnasium's `np_random`) draws. An
//! environment that was never seeded gets a random seed on its first draw, as Gymnasium's
//! environments do.

use crate::config::{CheckedGameConfig, ConfigError, GameConfig};
use crate::game::{Game, NonFiniteSteer, Side};
use crate::np_random::NpRandom;
use crate::strategy::{Strategy, StrategyError};
use rgfacl_math as math;

/// Why an environment (or a batch of them) could not be built, reset or stepped.
#[derive(Debug, thiserror::Error)]
pub enum EnvError {
    /// A batch of no games.
    #[error("num_envs must be a whole number >= 1, got 0")]
    NoGames,
    /// An episode length of zero.
    #[error("max_steps must be a whole number >= 1, got 0")]
    ZeroMaxSteps,
    /// A start range that is not a positive finite number.
    #[error("start_range must be a finite number > 0, got {0}")]
    BadStartRange(f64),
    /// A smallest start distance that is negative, not finite or not below the start range.
    #[error("min_start_distance must be >= 0 and below start_range = {start_range}, got {got}")]
    BadMinStartDistance {
        /// The value given.
        got: f64,
        /// The start range it must stay below.
        start_range: f64,
    },
    /// The game configuration failed [`GameConfig::validate`].
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The evader strategy cannot steer the evader.
    #[error(transparent)]
    Strategy(#[from] StrategyError),
    /// A per-game argument with the wrong number of entries.
    #[error("{what} must have {expected} entries (one per environment), got {got}")]
    Length {
        /// The argument.
        what: &'static str,
        /// The number of games.
        expected: usize,
        /// The number given.
        got: usize,
    },
    /// A steering action that is NaN or infinite.
    #[error("actions[{index}] = {value} is not a finite steering angle")]
    NonFiniteAction {
        /// The game it was for.
        index: usize,
        /// The value.
        value: f64,
    },
    /// An evader start that is not two finite numbers.
    #[error("the evader start must be two finite numbers, found ({x}, {y})")]
    BadStart {
        /// The x given.
        x: f64,
        /// The y given.
        y: f64,
    },
    /// A (deserialised) environment whose game configuration is not its spec's.
    #[error("the game's configuration is not the environment's")]
    ConfigMismatch,
}

/// The half-width $R$ of the square of random evader starts (m) when none is given: the one
/// owner of this default (the Gymnasium, PettingZoo and vector environments read it).
pub const DEFAULT_START_RANGE: f64 = 10.0;
/// The smallest distance of a random start from the pursuer (m) when none is given.
pub const DEFAULT_MIN_START_DISTANCE: f64 = 2.0;

/// Check the random-start settings: `start_range` a finite number > 0, `min_start_distance`
/// finite, >= 0 and below it (the one check; the Python environments call it too).
pub fn check_start_square(start_range: f64, min_start_distance: f64) -> Result<(), EnvError> {
    let r = start_range;
    if !(r.is_finite() && r > 0.0) {
        return Err(EnvError::BadStartRange(r));
    }
    let m = min_start_distance;
    if !(m.is_finite() && m >= 0.0 && m < r) {
        return Err(EnvError::BadMinStartDistance {
            got: m,
            start_range: r,
        });
    }
    Ok(())
}

/// What an environment is: the game, the evader's law, the episode length and the random
/// starts. Every game of a batch shares one.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvSpec {
    /// The game's constants.
    pub game: GameConfig,
    /// The evader's fixed strategy.
    pub evader: Strategy,
    /// Steps after which an episode without capture is truncated.
    pub max_steps: usize,
    /// Half-width $R$ of the square of random evader starts (m).
    pub start_range: f64,
    /// The smallest distance of a random start from the pursuer (m).
    pub min_start_distance: f64,
}

impl EnvSpec {
    /// `Ok` if an environment can be built from this spec.
    pub fn validate(&self) -> Result<(), EnvError> {
        self.checked_game().map(|_| ())
    }

    /// Check the whole spec; its game configuration, checked.
    pub fn checked_game(&self) -> Result<CheckedGameConfig, EnvError> {
        let game = self.game.clone().checked()?;
        self.evader.check_side(Side::Evader)?;
        if self.max_steps == 0 {
            return Err(EnvError::ZeroMaxSteps);
        }
        check_start_square(self.start_range, self.min_start_distance)?;
        Ok(game)
    }
}

/// What one [`GameEnv`] step produced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvStep {
    /// The pursuer's reward.
    pub reward: f64,
    /// Captured in this step.
    pub terminated: bool,
    /// `max_steps` reached in this step without capture.
    pub truncated: bool,
    /// The distance after the step (m).
    pub distance: f64,
    /// The episode's elapsed time (s).
    pub time: f64,
    /// The evader's steering in this step (rad).
    pub evader_action: f64,
}

/// One environment: a [`Game`], its spec and its random stream. Serialises whole (spec, game,
/// stream state) for saving it part-way; reading checks it ([`GameEnv::check`]).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GameEnv {
    spec: EnvSpec,
    game: Game,
    rng: Option<NpRandom>,
}

impl GameEnv {
    /// An environment; the evader at the config's evader start until the first reset.
    pub fn new(spec: EnvSpec) -> Result<Self, EnvError> {
        let game = spec.checked_game()?;
        let start = (game.evader.x, game.evader.y);
        Ok(GameEnv {
            game: Game::new(&game, start),
            rng: None,
            spec,
        })
    }

    /// Check an environment that did not come from [`GameEnv::new`] (e.g. deserialised): a
    /// valid spec whose game configuration is the game's.
    pub fn check(&self) -> Result<(), EnvError> {
        self.spec.validate()?;
        if **self.game.config() != self.spec.game {
            return Err(EnvError::ConfigMismatch);
        }
        Ok(())
    }

    /// The spec.
    #[inline]
    pub fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    /// The game.
    #[inline]
    pub fn game(&self) -> &Game {
        &self.game
    }

    /// Replace the random stream with the one seeded by `seed` (numpy's `default_rng(seed)`).
    pub fn seed(&mut self, seed: u128) {
        self.rng = Some(NpRandom::from_seed(seed));
    }

    /// A random start from the stream (seeded at random if it never was).
    fn draw_start(&mut self) -> (f64, f64) {
        let (r, m) = (self.spec.start_range, self.spec.min_start_distance);
        let (px, py) = (self.spec.game.pursuer.x, self.spec.game.pursuer.y);
        let rng = self
            .rng
            .get_or_insert_with(|| NpRandom::from_seed(rand::random()));
        loop {
            let x = rng.uniform(-r, r);
            let y = rng.uniform(-r, r);
            if math::hypot(x - px, y - py) >= m {
                return (x, y);
            }
        }
    }

    /// Start a new episode with the evader at `start`, or at a random start if `None`; returns
    /// the start used. A start that is not two finite numbers is refused (nothing changes).
    pub fn reset(&mut self, start: Option<(f64, f64)>) -> Result<(f64, f64), EnvError> {
        let start = match start {
            Some((x, y)) if !(x.is_finite() && y.is_finite()) => {
                return Err(EnvError::BadStart { x, y })
            }
            Some(s) => s,
            None => self.draw_start(),
        };
        self.game.reset(start);
        Ok(start)
    }

    /// One step with the pursuer's steering `u_p` (rad, clamped by the game) and the evader
    /// steered by the spec's strategy. A NaN or infinite `u_p` is refused (nothing changes).
    pub fn step(&mut self, u_p: f64) -> Result<EnvStep, NonFiniteSteer> {
        let u_e = self.spec.evader.steer(&self.game, Side::Evader);
        self.step_both(u_p, u_e)
    }

    /// One step with both robots steered by the caller (the PettingZoo environment's two
    /// agents; an evader computed outside, e.g. the optimal player). A NaN or infinite
    /// steering is refused (nothing changes).
    pub fn step_both(&mut self, u_p: f64, u_e: f64) -> Result<EnvStep, NonFiniteSteer> {
        let o = self.game.checked_step(u_p, u_e)?;
        Ok(self.record(o.captured, o.reward_pursuer, o.distance, u_e))
    }

    /// [`GameEnv::step`] for a caller that has checked `u_p` (the batch checks every action
    /// before it changes any game).
    pub(crate) fn step_checked(&mut self, u_p: f64) -> EnvStep {
        let u_e = self.spec.evader.steer(&self.game, Side::Evader);
        let o = self.game.step(u_p, u_e);
        self.record(o.captured, o.reward_pursuer, o.distance, u_e)
    }

    fn record(&self, captured: bool, reward: f64, distance: f64, u_e: f64) -> EnvStep {
        EnvStep {
            reward,
            terminated: captured,
            truncated: !captured && self.game.steps() >= self.spec.max_steps,
            distance,
            time: self.game.time(),
            evader_action: u_e,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> EnvSpec {
        EnvSpec {
            game: GameConfig::default(),
            evader: Strategy::IntelligentEvader,
            max_steps: 30,
            start_range: DEFAULT_START_RANGE,
            min_start_distance: DEFAULT_MIN_START_DISTANCE,
        }
    }

    #[test]
    fn starts_are_seeded_far_enough_and_episodes_truncate() {
        let mut a = GameEnv::new(spec()).unwrap();
        let mut b = GameEnv::new(spec()).unwrap();
        a.seed(7);
        b.seed(7);
        for _ in 0..20 {
            let (s, t) = (a.reset(None).unwrap(), b.reset(None).unwrap());
            assert_eq!(s, t);
            assert!(
                s.0.abs() <= 10.0 && s.1.abs() <= 10.0 && s.0.hypot(s.1) >= 2.0,
                "{s:?}"
            );
        }
        a.reset(Some((9.0, 0.0))).unwrap();
        let mut last = None;
        for k in 1..=30 {
            let o = a.step(0.0).unwrap();
            assert!(!o.terminated, "9 m away: no capture in 30 steps");
            assert_eq!(o.truncated, k == 30);
            last = Some(o);
        }
        assert_eq!(last.unwrap().time, a.game().time());
        // Bad input changes nothing.
        let before = *a.game().evader();
        assert!(a.step(f64::NAN).is_err());
        assert!(a.step_both(0.0, f64::INFINITY).is_err());
        assert!(matches!(
            a.reset(Some((f64::NAN, 1.0))),
            Err(EnvError::BadStart { .. })
        ));
        assert_eq!(*a.game().evader(), before);
        let bad = EnvSpec {
            start_range: -1.0,
            ..spec()
        };
        assert_eq!(
            GameEnv::new(bad).unwrap_err().to_string(),
            "start_range must be a finite number > 0, got -1"
        );
    }

    #[test]
    fn step_is_step_both_with_the_specs_evader() {
        let mut a = GameEnv::new(spec()).unwrap();
        let mut b = a.clone();
        a.reset(Some((1.5, 1.0))).unwrap();
        b.reset(Some((1.5, 1.0))).unwrap();
        for k in 0..30 {
            let u = 0.3 * (k as f64).cos();
            let u_e = Strategy::IntelligentEvader.steer(b.game(), Side::Evader);
            let (x, y) = (a.step(u).unwrap(), b.step_both(u, u_e).unwrap());
            assert_eq!(x, y);
            if x.terminated {
                break;
            }
        }
    }
}
