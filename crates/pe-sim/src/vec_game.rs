//! Many games advanced together: the core of the native vector environment
//! (`rgfacl.envs.PursuitEvasionVectorEnv`).
//!
//! [`VecGame`] holds `n` independent [`GameEnv`]s, each what one Gymnasium
//! `rgfacl/PursuitEvasion-v0` environment is (the start sampler, the truncation, the checks and
//! the defaults live there, once). [`VecGame::step`] advances all of them in one call and
//! writes the results into caller-owned buffers ([`StepOut`]); nothing is allocated per step.
//!
//! ## Autoreset
//!
//! As Gymnasium's vector environments do by default (autoreset *next step*): a game whose
//! episode ended in one [`VecGame::step`] is reset by the next call instead of being stepped;
//! its action is ignored, its observation is the new episode's first one, its reward 0 and it is
//! neither terminated nor truncated. [`StepOut::reset`] tells which games were reset that way.
//!
//! ## Random starts
//!
//! As [`GameEnv`]'s: seeded with the same integer, a game draws the same starts as the single
//! Gymnasium environment seeded with it.

use crate::env::{EnvError, EnvSpec, GameEnv};
use crate::game::{Game, Side};

/// What one [`VecGame::step`] produced, one entry per game (`obs` has two per game,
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

/// `n` games of the same [`EnvSpec`], each with its own random stream, stepped together.
#[derive(Debug, Clone)]
pub struct VecGame {
    envs: Vec<GameEnv>,
    /// The episode ended at the last step: the next step resets the game.
    pending_reset: Vec<bool>,
}

impl VecGame {
    /// `n` games; each evader at the config's evader start until the first reset.
    pub fn new(spec: EnvSpec, n: usize) -> Result<Self, EnvError> {
        let env = GameEnv::new(spec)?;
        if n == 0 {
            return Err(EnvError::NoGames);
        }
        Ok(Self {
            envs: vec![env; n],
            pending_reset: vec![false; n],
        })
    }

    /// The number of games.
    #[inline]
    pub fn len(&self) -> usize {
        self.envs.len()
    }

    /// Always `false`: a batch has at least one game.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.envs.is_empty()
    }

    /// The shared settings.
    #[inline]
    pub fn spec(&self) -> &EnvSpec {
        self.envs[0].spec()
    }

    /// Game `i` (panics if `i >= len()`).
    #[inline]
    pub fn game(&self, i: usize) -> &Game {
        self.envs[i].game()
    }

    /// All games, in order.
    pub fn games(&self) -> impl ExactSizeIterator<Item = &Game> + '_ {
        self.envs.iter().map(GameEnv::game)
    }

    /// Whether game `i`'s episode has ended, so that the next [`VecGame::step`] resets it.
    #[inline]
    pub fn pending_reset(&self, i: usize) -> bool {
        self.pending_reset[i]
    }

    /// Replaces game `i`'s random stream with the one seeded by `seed` (panics if `i >= len()`).
    pub fn seed(&mut self, i: usize, seed: u128) {
        self.envs[i].seed(seed);
    }

    /// Starts a new episode of game `i` with the evader at `start`, or at a random start if
    /// `None`; returns the start used. Panics if `i >= len()`.
    pub fn reset_game(
        &mut self,
        i: usize,
        start: Option<(f64, f64)>,
    ) -> Result<(f64, f64), EnvError> {
        let start = self.envs[i].reset(start)?;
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
    ) -> Result<Vec<Option<(f64, f64)>>, EnvError> {
        let n = self.len();
        if let Some(s) = seeds {
            check_len("seeds", n, s.len())?;
        }
        if let Some(m) = mask {
            check_len("reset_mask", n, m.len())?;
        }
        if let Some((x, y)) = start {
            if !(x.is_finite() && y.is_finite()) {
                return Err(EnvError::BadStart { x, y });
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
        for (e, o) in self.envs.iter().zip(obs.chunks_exact_mut(2)) {
            o.copy_from_slice(&e.game().observe(Side::Pursuer));
        }
    }

    /// One step of every game with the pursuer's steering `actions[i]` (rad, clamped by the
    /// game), the evader steered by the spec's strategy; a game whose episode ended at the last
    /// step is reset instead (see the module docs). Results go into `out` (resized to `n`).
    /// Every action must be finite, that of a game being reset included.
    pub fn step(&mut self, actions: &[f64], out: &mut StepOut) -> Result<(), EnvError> {
        let n = self.len();
        check_len("actions", n, actions.len())?;
        if let Some((index, &value)) = actions.iter().enumerate().find(|(_, a)| !a.is_finite()) {
            return Err(EnvError::NonFiniteAction { index, value });
        }
        out.resize(n);
        for (i, &u_p) in actions.iter().enumerate() {
            if self.pending_reset[i] {
                let (x, y) = self.reset_game(i, None)?;
                out.reward[i] = 0.0;
                out.terminated[i] = false;
                out.truncated[i] = false;
                out.distance[i] = self.envs[i].game().distance();
                out.time[i] = 0.0;
                out.evader_action[i] = 0.0;
                out.reset[i] = true;
                out.start[2 * i] = x;
                out.start[2 * i + 1] = y;
            } else {
                let o = self.envs[i].step_checked(u_p);
                out.reward[i] = o.reward;
                out.terminated[i] = o.terminated;
                out.truncated[i] = o.truncated;
                out.distance[i] = o.distance;
                out.time[i] = o.time;
                out.evader_action[i] = o.evader_action;
                out.reset[i] = false;
                out.start[2 * i] = f64::NAN;
                out.start[2 * i + 1] = f64::NAN;
                self.pending_reset[i] = o.terminated || o.truncated;
            }
            out.obs[2 * i..2 * i + 2].copy_from_slice(&self.envs[i].game().observe(Side::Pursuer));
        }
        Ok(())
    }
}

fn check_len(what: &'static str, expected: usize, got: usize) -> Result<(), EnvError> {
    if expected == got {
        Ok(())
    } else {
        Err(EnvError::Length {
            what,
            expected,
            got,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::GameConfig;
    use crate::np_random::NpRandom;
    use crate::strategy::Strategy;

    fn spec(max_steps: usize) -> EnvSpec {
        EnvSpec {
            game: GameConfig::default(),
            evader: Strategy::IntelligentEvader,
            max_steps,
            start_range: crate::env::DEFAULT_START_RANGE,
            min_start_distance: crate::env::DEFAULT_MIN_START_DISTANCE,
        }
    }

    /// One game run the way the single environment runs it: reset with a drawn start, then
    /// step until the episode ends.
    struct Single {
        game: Game,
        rng: NpRandom,
        spec: EnvSpec,
    }

    impl Single {
        fn new(spec: &EnvSpec, seed: u128) -> Self {
            Self {
                game: Game::new(&spec.game.clone().checked().unwrap(), (1.0, 1.0)),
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
        let mut batch = VecGame::new(spec.clone(), n).unwrap();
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
        let simple = EnvSpec {
            evader: Strategy::SimpleEvader,
            ..spec(3000)
        };
        let mut batch = VecGame::new(simple, 2).unwrap();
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
            let mut b = VecGame::new(spec(10), 3).unwrap();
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
        let mut b = VecGame::new(spec(10), 3).unwrap();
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
            VecGame::new(ok.clone(), 0),
            Err(EnvError::NoGames)
        ));
        let bad = |f: fn(&mut EnvSpec)| {
            let mut s = ok.clone();
            f(&mut s);
            VecGame::new(s, 1).unwrap_err()
        };
        assert!(matches!(bad(|s| s.max_steps = 0), EnvError::ZeroMaxSteps));
        assert!(matches!(
            bad(|s| s.start_range = f64::NAN),
            EnvError::BadStartRange(_)
        ));
        assert!(matches!(
            bad(|s| s.min_start_distance = 10.0),
            EnvError::BadMinStartDistance { .. }
        ));
        assert!(matches!(bad(|s| s.game.dt = -1.0), EnvError::Config(_)));

        let mut b = VecGame::new(ok, 2).unwrap();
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
            Err(EnvError::BadStart { .. })
        ));
        assert!(matches!(
            b.reset(Some(&[None]), None, None),
            Err(EnvError::Length { what: "seeds", .. })
        ));
        assert!(matches!(
            b.reset(None, None, Some(&[true])),
            Err(EnvError::Length {
                what: "reset_mask",
                ..
            })
        ));
    }
}
