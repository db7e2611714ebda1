//! Many games advanced together: the core of the native vector environment
//! (`rgfacl.envs.PursuitEvasionVectorEnv`).
//!
//! [`BatchGame`] holds `n` independent [`Game`]s. Each is what one Gymnasium
//! `rgfacl/PursuitEvasion-v0` environment is: the learner steers the pursuer, the evader follows
//! a fixed [`Strategy`], an episode ends on capture (*terminated*) or after `max_steps` steps
//! without one (*truncated*), and a new episode puts the evader at a random start drawn from the
//! environment's own random stream. [`BatchGame::step`] advances all of them in one call and
//! writes the results into caller-owned buffers ([`StepOut`]); nothing is allocated per step.
//!
//! ## Autoreset
//!
//! As Gymnasium's vector environments do by default (autoreset *next step*): a game whose
//! episode ended in one [`BatchGame::step`] is reset by the next call instead of being stepped;
//! its action is ignored, its observation is the new episode's first one, its reward 0 and it is
//! neither terminated nor truncated. [`StepOut::reset`] tells which games were reset that way.
//!
//! ## Random starts
//!
//! The evader start is drawn uniformly from the square $[-R, R]^2$ (`start_range` $R$) and drawn
//! again while it is closer than `min_start_distance` to the pursuer's configured position,
//! from a per-game [`NpRandom`]: seeded with the same integer, a game draws the same starts as
//! the single Gymnasium environment seeded with it. A game that was never seeded gets a random
//! seed on its first draw, as Gymnasium's environments do.

use crate::config::{ConfigError, GameConfig};
use crate::game::{Game, Side};
use crate::np_random::NpRandom;
use crate::strategy::{Strategy, StrategyError};
use fuzzy_core::math;

/// Why a batch could not be built, reset or stepped.
#[derive(Debug, thiserror::Error)]
pub enum BatchError {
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
}

/// The half-width $R$ of the square of random evader starts (m) when none is given: the one
/// owner of this default (the Gymnasium, PettingZoo and vector environments read it).
pub const DEFAULT_START_RANGE: f64 = 10.0;
/// The smallest distance of a random start from the pursuer (m) when none is given.
pub const DEFAULT_MIN_START_DISTANCE: f64 = 2.0;

/// Check the random-start settings: `start_range` a finite number > 0, `min_start_distance`
/// finite, >= 0 and below it (the one check; the Python environments call it too).
pub fn check_start_square(start_range: f64, min_start_distance: f64) -> Result<(), BatchError> {
    let r = start_range;
    if !(r.is_finite() && r > 0.0) {
        return Err(BatchError::BadStartRange(r));
    }
    let m = min_start_distance;
    if !(m.is_finite() && m >= 0.0 && m < r) {
        return Err(BatchError::BadMinStartDistance {
            got: m,
            start_range: r,
        });
    }
    Ok(())
}

/// What every game of a batch shares.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchSpec {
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

impl BatchSpec {
    /// `Ok` if a batch can be built from this spec.
    pub fn validate(&self) -> Result<(), BatchError> {
        self.game.validate()?;
        self.evader.check_side(Side::Evader)?;
        if self.max_steps == 0 {
            return Err(BatchError::ZeroMaxSteps);
        }
        check_start_square(self.start_range, self.min_start_distance)
    }
}

/// What one [`BatchGame::step`] produced, one entry per game (`obs` has two per game,
/// $[\delta_p, \dot\delta_p]$ in game order). Reused from step to step.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StepOut {
    /// The pursuer's observations, `2 n` values.
    pub obs: Vec<f64>,
    /// The pursuer's rewards (0 for a game that was reset).
    pub reward: Vec<f64>,
    /// Captured in this step.
    pub terminated: Vec<bool>,
    /// `max_steps` reached in this step without capture.
    pub truncated: Vec<bool>,
    /// The distance after the step or the reset (m).
    pub distance: Vec<f64>,
    /// The episode's elapsed time (s; 0 after a reset).
    pub time: Vec<f64>,
    /// The evader's steering in this step (rad; 0 for a game that was reset).
    pub evader_action: Vec<f64>,
    /// The game was reset (autoreset) instead of stepped.
    pub reset: Vec<bool>,
    /// The new evader start of a game that was reset, `2 n` values (NaN for the others).
    pub start: Vec<f64>,
}

impl StepOut {
    /// Buffers for `n` games.
    pub fn new(n: usize) -> Self {
        Self {
            obs: vec![0.0; 2 * n],
            reward: vec![0.0; n],
            terminated: vec![false; n],
            truncated: vec![false; n],
            distance: vec![0.0; n],
            time: vec![0.0; n],
            evader_action: vec![0.0; n],
            reset: vec![false; n],
            start: vec![f64::NAN; 2 * n],
        }
    }

    fn resize(&mut self, n: usize) {
        self.obs.resize(2 * n, 0.0);
        self.reward.resize(n, 0.0);
        self.terminated.resize(n, false);
        self.truncated.resize(n, false);
        self.distance.resize(n, 0.0);
        self.time.resize(n, 0.0);
        self.evader_action.resize(n, 0.0);
        self.reset.resize(n, false);
        self.start.resize(2 * n, f64::NAN);
    }
}

/// `n` games of the same [`BatchSpec`], each with its own random stream, stepped together.
#[derive(Debug, Clone)]
pub struct BatchGame {
    spec: BatchSpec,
    games: Vec<Game>,
    rngs: Vec<Option<NpRandom>>,
    /// The episode ended at the last step: the next step resets the game.
    pending_reset: Vec<bool>,
}

impl BatchGame {
    /// `n` games; each evader at the config's evader start until the first reset.
    pub fn new(spec: BatchSpec, n: usize) -> Result<Self, BatchError> {
        spec.validate()?;
        if n == 0 {
            return Err(BatchError::NoGames);
        }
        let start = (spec.game.evader.x, spec.game.evader.y);
        let game = Game::new(&spec.game, start);
        Ok(Self {
            games: vec![game; n],
            rngs: vec![None; n],
            pending_reset: vec![false; n],
            spec,
        })
    }

    /// The number of games.
    #[inline]
    pub fn len(&self) -> usize {
        self.games.len()
    }

    /// Always `false`: a batch has at least one game.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.games.is_empty()
    }

    /// The shared settings.
    #[inline]
    pub fn spec(&self) -> &BatchSpec {
        &self.spec
    }

    /// Game `i` (panics if `i >= len()`).
    #[inline]
    pub fn game(&self, i: usize) -> &Game {
        &self.games[i]
    }

    /// All games, in order.
    #[inline]
    pub fn games(&self) -> &[Game] {
        &self.games
    }

    /// Whether game `i`'s episode has ended, so that the next [`BatchGame::step`] resets it.
    #[inline]
    pub fn pending_reset(&self, i: usize) -> bool {
        self.pending_reset[i]
    }

    /// Replaces game `i`'s random stream with the one seeded by `seed` (panics if `i >= len()`).
    pub fn seed(&mut self, i: usize, seed: u128) {
        self.rngs[i] = Some(NpRandom::from_seed(seed));
    }

    /// A random start for game `i` from its stream (seeded at random if it never was).
    fn draw_start(&mut self, i: usize) -> (f64, f64) {
        let (r, m) = (self.spec.start_range, self.spec.min_start_distance);
        let (px, py) = (self.spec.game.pursuer.x, self.spec.game.pursuer.y);
        let rng = self.rngs[i].get_or_insert_with(|| NpRandom::from_seed(rand::random()));
        loop {
            let x = rng.uniform(-r, r);
            let y = rng.uniform(-r, r);
            if math::hypot(x - px, y - py) >= m {
                return (x, y);
            }
        }
    }

    /// Starts a new episode of game `i` with the evader at `start`, or at a random start if
    /// `None`; returns the start used. Panics if `i >= len()`.
    pub fn reset_game(
        &mut self,
        i: usize,
        start: Option<(f64, f64)>,
    ) -> Result<(f64, f64), BatchError> {
        let start = match start {
            Some((x, y)) if !(x.is_finite() && y.is_finite()) => {
                return Err(BatchError::BadStart { x, y })
            }
            Some(s) => s,
            None => self.draw_start(i),
        };
        self.games[i].reset(start);
        self.pending_reset[i] = false;
        Ok(start)
    }

    /// Resets the games selected by `mask` (all if `None`), in order: game `i` is first
    /// reseeded with `seeds[i]` if that is `Some`, then reset with the evader at `start` (or at
    /// a random start if `None`). Returns the start of each game reset (`None` for the others).
    /// Checks every argument before changing any game.
    pub fn reset(
        &mut self,
        seeds: Option<&[Option<u128>]>,
        start: Option<(f64, f64)>,
        mask: Option<&[bool]>,
    ) -> Result<Vec<Option<(f64, f64)>>, BatchError> {
        let n = self.len();
        if let Some(s) = seeds {
            check_len("seeds", n, s.len())?;
        }
        if let Some(m) = mask {
            check_len("reset_mask", n, m.len())?;
        }
        if let Some((x, y)) = start {
            if !(x.is_finite() && y.is_finite()) {
                return Err(BatchError::BadStart { x, y });
            }
        }
        let mut starts = vec![None; n];
        for (i, slot) in starts.iter_mut().enumerate() {
            if mask.is_some_and(|m| !m[i]) {
                continue;
            }
            if let Some(seed) = seeds.and_then(|s| s[i]) {
                self.seed(i, seed);
            }
            *slot = Some(self.reset_game(i, start)?);
        }
        Ok(starts)
    }

    /// The pursuer's current observation of every game into `obs` (`2 n` values).
    pub fn observe_into(&self, obs: &mut [f64]) {
        for (g, o) in self.games.iter().zip(obs.chunks_exact_mut(2)) {
            o.copy_from_slice(&g.observe(Side::Pursuer));
        }
    }

    /// One step of every game with the pursuer's steering `actions[i]` (rad, clamped by the
    /// game), the evader steered by the spec's strategy; a game whose episode ended at the last
    /// step is reset instead (see the module docs). Results go into `out` (resized to `n`).
    /// Every action must be finite, that of a game being reset included.
    pub fn step(&mut self, actions: &[f64], out: &mut StepOut) -> Result<(), BatchError> {
        let n = self.len();
        check_len("actions", n, actions.len())?;
        if let Some((index, &value)) = actions.iter().enumerate().find(|(_, a)| !a.is_finite()) {
            return Err(BatchError::NonFiniteAction { index, value });
        }
        out.resize(n);
        let (evader, max_steps) = (self.spec.evader, self.spec.max_steps);
        for (i, &u_p) in actions.iter().enumerate() {
            if self.pending_reset[i] {
                let (x, y) = self.reset_game(i, None)?;
                let g = &self.games[i];
                out.reward[i] = 0.0;
                out.terminated[i] = false;
                out.truncated[i] = false;
                out.distance[i] = g.distance();
                out.time[i] = 0.0;
                out.evader_action[i] = 0.0;
                out.reset[i] = true;
                out.start[2 * i] = x;
                out.start[2 * i + 1] = y;
            } else {
                let g = &mut self.games[i];
                let u_e = evader.steer(g, Side::Evader);
                let o = g.step(u_p, u_e);
                let truncated = !o.captured && g.steps() >= max_steps;
                out.reward[i] = o.reward_pursuer;
                out.terminated[i] = o.captured;
                out.truncated[i] = truncated;
                out.distance[i] = o.distance;
                out.time[i] = g.time();
                out.evader_action[i] = u_e;
                out.reset[i] = false;
                out.start[2 * i] = f64::NAN;
                out.start[2 * i + 1] = f64::NAN;
                self.pending_reset[i] = o.captured || truncated;
            }
            out.obs[2 * i..2 * i + 2].copy_from_slice(&self.games[i].observe(Side::Pursuer));
        }
        Ok(())
    }
}

fn check_len(what: &'static str, expected: usize, got: usize) -> Result<(), BatchError> {
    if expected == got {
        Ok(())
    } else {
        Err(BatchError::Length {
            what,
            expected,
            got,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(max_steps: usize) -> BatchSpec {
        BatchSpec {
            game: GameConfig::default(),
            evader: Strategy::IntelligentEvader,
            max_steps,
            start_range: DEFAULT_START_RANGE,
            min_start_distance: DEFAULT_MIN_START_DISTANCE,
        }
    }

    /// One game run the way the single environment runs it: reset with a drawn start, then
    /// step until the episode ends.
    struct Single {
        game: Game,
        rng: NpRandom,
        spec: BatchSpec,
    }

    impl Single {
        fn new(spec: &BatchSpec, seed: u128) -> Self {
            Self {
                game: Game::new(&spec.game, (1.0, 1.0)),
                rng: NpRandom::from_seed(seed),
                spec: spec.clone(),
            }
        }
        fn reset(&mut self) -> (f64, f64) {
            let r = self.spec.start_range;
            loop {
                let (x, y) = (self.rng.uniform(-r, r), self.rng.uniform(-r, r));
                if x.hypot(y) >= self.spec.min_start_distance {
                    self.game.reset((x, y));
                    return (x, y);
                }
            }
        }
        fn step(&mut self, u_p: f64) -> (f64, bool, bool) {
            let u_e = self.spec.evader.steer(&self.game, Side::Evader);
            let o = self.game.step(u_p, u_e);
            let trunc = !o.captured && self.game.steps() >= self.spec.max_steps;
            (o.reward_pursuer, o.captured, trunc)
        }
    }

    fn action(t: usize, i: usize) -> f64 {
        ((t * 7 + i * 13) % 11) as f64 / 10.0 - 0.5
    }

    #[test]
    fn matches_independent_games_through_autoresets() {
        let spec = spec(25);
        let n = 5;
        let mut batch = BatchGame::new(spec.clone(), n).unwrap();
        let seeds: Vec<Option<u128>> = (0..n as u128).map(|i| Some(40 + i)).collect();
        let starts = batch.reset(Some(&seeds), None, None).unwrap();
        let mut singles: Vec<Single> = (0..n).map(|i| Single::new(&spec, 40 + i as u128)).collect();
        for (s, start) in singles.iter_mut().zip(&starts) {
            assert_eq!(Some(s.reset()), *start);
        }
        let mut pending = vec![false; n];
        let mut out = StepOut::new(n);
        let mut resets = 0;
        for t in 0..120 {
            let actions: Vec<f64> = (0..n).map(|i| action(t, i)).collect();
            batch.step(&actions, &mut out).unwrap();
            for (i, s) in singles.iter_mut().enumerate() {
                if pending[i] {
                    let start = s.reset();
                    assert!(out.reset[i]);
                    assert_eq!((out.start[2 * i], out.start[2 * i + 1]), start);
                    assert_eq!(out.reward[i], 0.0);
                    assert!(!out.terminated[i] && !out.truncated[i]);
                    assert_eq!(out.time[i], 0.0);
                    pending[i] = false;
                    resets += 1;
                } else {
                    let (r, term, trunc) = s.step(actions[i]);
                    assert!(!out.reset[i]);
                    assert_eq!(
                        (out.reward[i], out.terminated[i], out.truncated[i]),
                        (r, term, trunc)
                    );
                    assert_eq!(out.time[i], s.game.time());
                    pending[i] = term || trunc;
                }
                assert_eq!(out.obs[2 * i..2 * i + 2], s.game.observe(Side::Pursuer)[..]);
                assert_eq!(out.distance[i], s.game.distance());
                assert_eq!(batch.pending_reset(i), pending[i]);
            }
        }
        assert!(resets >= 4 * n, "only {resets} autoresets");
    }

    #[test]
    fn a_capture_terminates_and_the_next_step_resets() {
        let simple = BatchSpec {
            evader: Strategy::SimpleEvader,
            ..spec(3000)
        };
        let mut batch = BatchGame::new(simple, 2).unwrap();
        // Game 0 starts just ahead of the pursuer, running straight away at half its speed:
        // caught within a few steps.
        batch
            .reset(Some(&[Some(1), Some(2)]), Some((0.3, 0.0)), None)
            .unwrap();
        let mut out = StepOut::new(2);
        let mut steps = 0;
        loop {
            batch.step(&[0.0, 0.0], &mut out).unwrap();
            steps += 1;
            if out.terminated[0] {
                break;
            }
            assert!(steps < 50, "no capture");
        }
        assert!(!out.truncated[0]);
        assert!(out.distance[0] < batch.spec().game.capture_radius);
        batch.step(&[0.0, 0.0], &mut out).unwrap();
        assert!(out.reset[0] && !out.terminated[0]);
        assert_eq!(batch.game(0).steps(), 0);
        let (x, y) = (out.start[0], out.start[1]);
        assert!(x.abs() <= 10.0 && y.abs() <= 10.0 && x.hypot(y) >= 2.0);
    }

    #[test]
    fn the_same_seeds_give_the_same_starts() {
        let draw = |seed: u128| {
            let mut b = BatchGame::new(spec(10), 3).unwrap();
            b.reset(
                Some(&[Some(seed), Some(seed + 1), Some(seed + 2)]),
                None,
                None,
            )
            .unwrap()
        };
        assert_eq!(draw(7), draw(7));
        assert_ne!(draw(7), draw(8));
        let starts = draw(7);
        assert_ne!(starts[0], starts[1]);
    }

    #[test]
    fn a_reset_mask_leaves_the_other_games_alone() {
        let mut b = BatchGame::new(spec(10), 3).unwrap();
        b.reset(Some(&[Some(1), Some(2), Some(3)]), None, None)
            .unwrap();
        let mut out = StepOut::new(3);
        b.step(&[0.1, 0.1, 0.1], &mut out).unwrap();
        let kept = b.game(1).clone();
        let starts = b
            .reset(None, Some((4.0, 4.0)), Some(&[true, false, true]))
            .unwrap();
        assert_eq!(starts, vec![Some((4.0, 4.0)), None, Some((4.0, 4.0))]);
        assert_eq!(b.game(1).steps(), kept.steps());
        assert_eq!(b.game(0).steps(), 0);
    }

    #[test]
    fn bad_arguments_are_errors() {
        let ok = spec(10);
        assert!(matches!(
            BatchGame::new(ok.clone(), 0),
            Err(BatchError::NoGames)
        ));
        let bad = |f: fn(&mut BatchSpec)| {
            let mut s = ok.clone();
            f(&mut s);
            BatchGame::new(s, 1).unwrap_err()
        };
        assert!(matches!(bad(|s| s.max_steps = 0), BatchError::ZeroMaxSteps));
        assert!(matches!(
            bad(|s| s.start_range = f64::NAN),
            BatchError::BadStartRange(_)
        ));
        assert!(matches!(
            bad(|s| s.min_start_distance = 10.0),
            BatchError::BadMinStartDistance { .. }
        ));
        assert!(matches!(bad(|s| s.game.dt = -1.0), BatchError::Config(_)));

        let mut b = BatchGame::new(ok, 2).unwrap();
        let mut out = StepOut::new(2);
        let e = b.step(&[0.0], &mut out).unwrap_err();
        assert_eq!(
            e.to_string(),
            "actions must have 2 entries (one per environment), got 1"
        );
        let e = b.step(&[0.0, f64::NAN], &mut out).unwrap_err();
        assert!(e.to_string().starts_with("actions[1] = NaN"), "{e}");
        assert!(matches!(
            b.reset(None, Some((f64::INFINITY, 0.0)), None),
            Err(BatchError::BadStart { .. })
        ));
        assert!(matches!(
            b.reset(Some(&[None]), None, None),
            Err(BatchError::Length { what: "seeds", .. })
        ));
        assert!(matches!(
            b.reset(None, None, Some(&[true])),
            Err(BatchError::Length {
                what: "reset_mask",
                ..
            })
        ));
    }
}
