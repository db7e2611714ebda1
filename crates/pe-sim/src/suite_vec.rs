//! Many suite games advanced together: the core of the native vector environments
//! `rgfacl.envs.HomicidalChauffeurVectorEnv` and `rgfacl.envs.GuardingTerritoryVectorEnv`
//! (docs/suite.md).
//!
//! [`SuiteBatch`] holds `n` games of one kind ([`ChauffeurEpisode`] or [`TerritoryEpisode`]:
//! the game, the side the agent plays and how a random start is drawn), one numpy-compatible
//! random stream per game ([`NpRandom`]) and the opponent's strategy, a function of the game
//! ([`Opponent`]; the optimal players of `pe-value` fit as well as the fixed strategies).
//! [`SuiteBatch::step`] steps every game with the agent's action and the opponent's, writing
//! into reused buffers ([`SuiteOut`]).
//!
//! Autoreset is *next step*, as [`crate::vec_game`]'s: a game whose episode ended is reset by
//! the next step instead of stepped (its action ignored, reward 0, neither terminated nor
//! truncated). A random start draws exactly what the single Gymnasium environment draws from
//! `self.np_random` seeded alike: the environments draw the numbers, and both place the
//! players from them with the same function ([`ChauffeurGame::reset_polar`],
//! [`TerritoryGame::reset_polar`]).

use std::f64::consts::PI;
use std::sync::Arc;

use crate::chauffeur::{ChauffeurError, ChauffeurGame};
use crate::np_random::NpRandom;
use crate::territory::{TerritoryError, TerritoryGame};

/// The opponent's action as a function of the game: the car's turn or the evader's world
/// heading (chauffeur), a heading (territory).
pub type Opponent<G> = Arc<dyn Fn(&G) -> f64 + Send + Sync>;

/// Why a batch call was refused (nothing changed).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SuiteVecError {
    /// A batch of no games.
    #[error("num_envs must be at least 1")]
    NoGames,
    /// An argument with one entry per game has the wrong length.
    #[error("{what} must have {expected} entries (one per environment), got {got}")]
    Length {
        /// The argument.
        what: &'static str,
        /// `n`.
        expected: usize,
        /// Its length.
        got: usize,
    },
    /// An action the game refuses.
    #[error("actions[{index}] = {value} must be a finite number{range}")]
    BadAction {
        /// The game.
        index: usize,
        /// The action.
        value: f64,
        /// The allowed range beyond finiteness, e.g. " within +-1e6".
        range: &'static str,
    },
    /// The chauffeur game refused a state or an action.
    #[error(transparent)]
    Chauffeur(#[from] ChauffeurError),
    /// The territory game refused a state or an action.
    #[error(transparent)]
    Territory(#[from] TerritoryError),
}

/// What one step of one game gave the agent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// The agent's reward.
    pub reward: f64,
    /// The episode ended (capture, or the territory reached).
    pub terminated: bool,
    /// The step limit was reached first.
    pub truncated: bool,
}

/// One game of a batch: the game, the agent's side, its random start.
pub trait Episode: Clone + Send {
    /// The game the opponent sees.
    type Game;
    /// Observation length.
    const OBS: usize;
    /// The game.
    fn game(&self) -> &Self::Game;
    /// The agent's observation into `out` (`OBS` values).
    fn observe_into(&self, out: &mut [f64]);
    /// A new episode from a random start drawn from `rng`.
    fn reset_random(&mut self, rng: &mut NpRandom) -> Result<(), SuiteVecError>;
    /// Whether the game takes the agent's action `a`: `Err(range)` if not.
    fn check_action(a: f64) -> Result<(), &'static str>;
    /// One sample with the agent's action and the opponent's.
    fn play(&mut self, agent: f64, opponent: f64) -> Result<Outcome, SuiteVecError>;
    /// The per-step info value: the distance (chauffeur), the payoff (territory).
    fn info(&self) -> f64;
}

/// The homicidal chauffeur with the agent as the car (`pursuer`) or the evader.
#[derive(Debug, Clone, PartialEq)]
pub struct ChauffeurEpisode {
    /// The game.
    pub game: ChauffeurGame,
    /// The agent drives the car (its action the turn `u`), else it is the evader (its action
    /// the heading relative to the car's, clamped to $[-\pi, \pi]$).
    pub pursuer: bool,
    /// The start distance's range `(low, high)`; the bearing is uniform on the circle.
    pub start_distance: (f64, f64),
}

impl Episode for ChauffeurEpisode {
    type Game = ChauffeurGame;
    const OBS: usize = 2;
    fn game(&self) -> &ChauffeurGame {
        &self.game
    }
    fn observe_into(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.game.observe());
    }
    fn reset_random(&mut self, rng: &mut NpRandom) -> Result<(), SuiteVecError> {
        let d = rng.uniform(self.start_distance.0, self.start_distance.1);
        let b = rng.uniform(-PI, PI);
        Ok(self.game.reset_polar(d, b)?)
    }
    fn check_action(a: f64) -> Result<(), &'static str> {
        if a.is_finite() {
            Ok(())
        } else {
            Err("")
        }
    }
    fn play(&mut self, agent: f64, opponent: f64) -> Result<Outcome, SuiteVecError> {
        let (u, phi) = if self.pursuer {
            (agent, opponent)
        } else {
            (opponent, self.game.pursuer().theta + agent.clamp(-PI, PI))
        };
        let s = self.game.step(u, phi)?;
        Ok(Outcome {
            reward: if self.pursuer {
                s.reward_pursuer
            } else {
                -s.reward_pursuer
            },
            terminated: s.captured,
            truncated: s.truncated,
        })
    }
    fn info(&self) -> f64 {
        self.game.distance()
    }
}

/// Guarding a territory with the agent as the defender or the invader (its action a heading).
#[derive(Debug, Clone, PartialEq)]
pub struct TerritoryEpisode {
    /// The game.
    pub game: TerritoryGame,
    /// The agent is the defender, else the invader.
    pub defender: bool,
}

impl Episode for TerritoryEpisode {
    type Game = TerritoryGame;
    const OBS: usize = 4;
    fn game(&self) -> &TerritoryGame {
        &self.game
    }
    fn observe_into(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.game.observe());
    }
    /// The invader 3-5 m from the territory's centre, the defender 1-3 m, bearings uniform
    /// (drawn in that order: the invader's radius and bearing, then the defender's).
    fn reset_random(&mut self, rng: &mut NpRandom) -> Result<(), SuiteVecError> {
        let (ri, ai) = (rng.uniform(3.0, 5.0), rng.uniform(-PI, PI));
        let (rd, ad) = (rng.uniform(1.0, 3.0), rng.uniform(-PI, PI));
        Ok(self.game.reset_polar((rd, ad), (ri, ai))?)
    }
    fn check_action(a: f64) -> Result<(), &'static str> {
        if a.is_finite() && a.abs() <= 1e6 {
            Ok(())
        } else {
            Err(" within +-1e6")
        }
    }
    fn play(&mut self, agent: f64, opponent: f64) -> Result<Outcome, SuiteVecError> {
        let (d, i) = if self.defender {
            (agent, opponent)
        } else {
            (opponent, agent)
        };
        let s = self.game.step(d, i)?;
        Ok(Outcome {
            reward: if self.defender {
                -s.reward_invader
            } else {
                s.reward_invader
            },
            terminated: s.captured || s.reached,
            truncated: s.truncated,
        })
    }
    fn info(&self) -> f64 {
        self.game.payoff()
    }
}

/// What one [`SuiteBatch::step`] produced, one entry per game (`obs` `OBS` per game).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SuiteOut {
    /// The agent's observations, `OBS n` values.
    pub obs: Vec<f64>,
    /// The agent's rewards (0 for a game that was reset).
    pub reward: Vec<f64>,
    /// The episode ended in this step.
    pub terminated: Vec<bool>,
    /// The step limit was reached in this step.
    pub truncated: Vec<bool>,
    /// [`Episode::info`] after the step or the reset.
    pub info: Vec<f64>,
    /// The game was reset (autoreset) instead of stepped.
    pub reset: Vec<bool>,
}

impl SuiteOut {
    fn resize(&mut self, n: usize, obs: usize) {
        self.obs.resize(obs * n, 0.0);
        self.reward.resize(n, 0.0);
        self.terminated.resize(n, false);
        self.truncated.resize(n, false);
        self.info.resize(n, 0.0);
        self.reset.resize(n, false);
    }
}

/// `n` games of one kind against one opponent, each with its own random stream.
#[derive(Clone)]
pub struct SuiteBatch<E: Episode> {
    envs: Vec<E>,
    rngs: Vec<Option<NpRandom>>,
    pending: Vec<bool>,
    opponent: Opponent<E::Game>,
}

impl<E: Episode + std::fmt::Debug> std::fmt::Debug for SuiteBatch<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SuiteBatch")
            .field("envs", &self.envs)
            .field("pending", &self.pending)
            .finish_non_exhaustive()
    }
}

fn check_len(what: &'static str, expected: usize, got: usize) -> Result<(), SuiteVecError> {
    if expected == got {
        Ok(())
    } else {
        Err(SuiteVecError::Length {
            what,
            expected,
            got,
        })
    }
}

impl<E: Episode> SuiteBatch<E> {
    /// `n` copies of `episode` (unseeded: the first reset without a seed draws one from the
    /// operating system, as Gymnasium does).
    pub fn new(episode: E, n: usize, opponent: Opponent<E::Game>) -> Result<Self, SuiteVecError> {
        if n == 0 {
            return Err(SuiteVecError::NoGames);
        }
        Ok(Self {
            envs: vec![episode; n],
            rngs: vec![None; n],
            pending: vec![false; n],
            opponent,
        })
    }

    /// The number of games.
    pub fn len(&self) -> usize {
        self.envs.len()
    }

    /// Always `false`: a batch has at least one game.
    pub fn is_empty(&self) -> bool {
        self.envs.is_empty()
    }

    /// Game `i` (panics if `i >= len()`).
    pub fn episode(&self, i: usize) -> &E {
        &self.envs[i]
    }

    /// Whether game `i`'s episode has ended, so that the next step resets it.
    pub fn pending_reset(&self, i: usize) -> bool {
        self.pending[i]
    }

    fn reset_game(&mut self, i: usize) -> Result<(), SuiteVecError> {
        let rng = self.rngs[i].get_or_insert_with(|| NpRandom::from_seed(rand::random()));
        self.envs[i].reset_random(rng)?;
        self.pending[i] = false;
        Ok(())
    }

    /// Resets the games selected by `mask` (all if `None`): game `i` is first reseeded with
    /// `seeds[i]` if that is `Some`, then put at a random start from its stream.
    pub fn reset(
        &mut self,
        seeds: Option<&[Option<u128>]>,
        mask: Option<&[bool]>,
    ) -> Result<(), SuiteVecError> {
        let n = self.len();
        if let Some(s) = seeds {
            check_len("seeds", n, s.len())?;
        }
        if let Some(m) = mask {
            check_len("reset_mask", n, m.len())?;
        }
        for i in 0..n {
            if mask.is_some_and(|m| !m[i]) {
                continue;
            }
            if let Some(seed) = seeds.and_then(|s| s[i]) {
                self.rngs[i] = Some(NpRandom::from_seed(seed));
            }
            self.reset_game(i)?;
        }
        Ok(())
    }

    /// Every game's observation into `obs` (`OBS n` values).
    pub fn observe_into(&self, obs: &mut [f64]) {
        for (e, o) in self.envs.iter().zip(obs.chunks_exact_mut(E::OBS)) {
            e.observe_into(o);
        }
    }

    /// One step of every game with the agent's `actions[i]` and the opponent's action; a game
    /// whose episode ended at the last step is reset instead. Every action must be one the game
    /// takes (that of a game being reset included); checked before any game changes.
    pub fn step(&mut self, actions: &[f64], out: &mut SuiteOut) -> Result<(), SuiteVecError> {
        let n = self.len();
        check_len("actions", n, actions.len())?;
        for (index, &value) in actions.iter().enumerate() {
            E::check_action(value).map_err(|range| SuiteVecError::BadAction {
                index,
                value,
                range,
            })?;
        }
        out.resize(n, E::OBS);
        for (i, &a) in actions.iter().enumerate() {
            if self.pending[i] {
                self.reset_game(i)?;
                out.reward[i] = 0.0;
                out.terminated[i] = false;
                out.truncated[i] = false;
                out.reset[i] = true;
            } else {
                let other = (self.opponent)(self.envs[i].game());
                let o = self.envs[i].play(a, other)?;
                out.reward[i] = o.reward;
                out.terminated[i] = o.terminated;
                out.truncated[i] = o.truncated;
                out.reset[i] = false;
                self.pending[i] = o.terminated || o.truncated;
            }
            out.info[i] = self.envs[i].info();
            self.envs[i].observe_into(&mut out.obs[E::OBS * i..E::OBS * (i + 1)]);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chauffeur::{ChauffeurConfig, ChauffeurEvader, ChauffeurPursuer};
    use crate::territory::{Invader, TerritoryConfig};

    fn chauffeur(pursuer: bool, max_steps: usize) -> ChauffeurEpisode {
        let cfg = ChauffeurConfig {
            max_steps,
            ..ChauffeurConfig::default()
        };
        ChauffeurEpisode {
            game: ChauffeurGame::from_relative(&cfg, 2.0, 0.0).unwrap(),
            pursuer,
            start_distance: (1.0, 3.0),
        }
    }

    fn action(t: usize, i: usize) -> f64 {
        ((t * 7 + i * 13) % 11) as f64 / 5.0 - 1.0
    }

    /// The batch against independent episodes run by hand, through autoresets.
    fn matches_independent<E: Episode + PartialEq + std::fmt::Debug>(
        proto: E,
        opponent: Opponent<E::Game>,
    ) {
        let n = 4;
        let mut batch = SuiteBatch::new(proto.clone(), n, opponent.clone()).unwrap();
        let seeds: Vec<Option<u128>> = (0..n as u128).map(|i| Some(10 + i)).collect();
        batch.reset(Some(&seeds), None).unwrap();
        let mut rngs: Vec<NpRandom> = (0..n as u128)
            .map(|i| NpRandom::from_seed(10 + i))
            .collect();
        let mut singles = vec![proto; n];
        for (s, r) in singles.iter_mut().zip(&mut rngs) {
            s.reset_random(r).unwrap();
        }
        let mut pending = vec![false; n];
        let (mut out, mut resets) = (SuiteOut::default(), 0);
        for t in 0..400 {
            let actions: Vec<f64> = (0..n).map(|i| action(t, i)).collect();
            batch.step(&actions, &mut out).unwrap();
            for i in 0..n {
                if pending[i] {
                    singles[i].reset_random(&mut rngs[i]).unwrap();
                    assert!(out.reset[i] && out.reward[i] == 0.0 && !out.terminated[i]);
                    pending[i] = false;
                    resets += 1;
                } else {
                    let other = opponent(singles[i].game());
                    let o = singles[i].play(actions[i], other).unwrap();
                    assert!(!out.reset[i]);
                    assert_eq!(
                        (out.reward[i], out.terminated[i], out.truncated[i]),
                        (o.reward, o.terminated, o.truncated)
                    );
                    pending[i] = o.terminated || o.truncated;
                }
                assert_eq!(batch.episode(i), &singles[i]);
                assert_eq!(out.info[i], singles[i].info());
                assert_eq!(batch.pending_reset(i), pending[i]);
            }
        }
        assert!(resets >= n, "only {resets} autoresets");
    }

    #[test]
    fn chauffeur_batches_match_single_games() {
        matches_independent(
            chauffeur(true, 60),
            Arc::new(|g: &ChauffeurGame| ChauffeurEvader::Radial.heading(g)),
        );
        matches_independent(
            chauffeur(false, 60),
            Arc::new(|g: &ChauffeurGame| ChauffeurPursuer::PurePursuit.turn(g)),
        );
    }

    #[test]
    fn territory_batches_match_single_games() {
        let cfg = TerritoryConfig {
            max_steps: 80,
            ..TerritoryConfig::default()
        };
        let game = TerritoryGame::new(&cfg, (1.0, 0.0), (4.0, 0.0)).unwrap();
        for defender in [true, false] {
            let e = TerritoryEpisode {
                game: game.clone(),
                defender,
            };
            matches_independent(
                e,
                Arc::new(|g: &TerritoryGame| Invader::Straight.heading(g)),
            );
        }
    }

    #[test]
    fn bad_arguments_are_errors_and_change_nothing() {
        let opp: Opponent<ChauffeurGame> = Arc::new(|g| ChauffeurEvader::Radial.heading(g));
        assert_eq!(
            SuiteBatch::new(chauffeur(true, 10), 0, opp.clone()).unwrap_err(),
            SuiteVecError::NoGames
        );
        let mut b = SuiteBatch::new(chauffeur(true, 10), 2, opp).unwrap();
        b.reset(Some(&[Some(1), Some(2)]), None).unwrap();
        let before = b.episode(0).clone();
        let mut out = SuiteOut::default();
        let e = b.step(&[0.0], &mut out).unwrap_err();
        assert_eq!(
            e.to_string(),
            "actions must have 2 entries (one per environment), got 1"
        );
        let e = b.step(&[0.0, f64::NAN], &mut out).unwrap_err();
        assert_eq!(e.to_string(), "actions[1] = NaN must be a finite number");
        assert_eq!(b.episode(0), &before);
        assert!(matches!(
            b.reset(Some(&[None]), None),
            Err(SuiteVecError::Length { what: "seeds", .. })
        ));
        assert!(TerritoryEpisode::check_action(2e6).is_err());
    }
}
