//! Training the fuzzy learners on the pursuit–evasion games (Algorithm 1 around the game), and
//! evaluating what they learned.
//!
//! One **trial** is an independent training run: fresh actor and critic FIS, `episodes`
//! episodes of at most `steps` steps, the evader placed at a random start each episode (drawn
//! from the trial's own generator, never from the evaluation starts), the learner updated after
//! every step. Games 1 and 2: the pursuer learns against the simple or the intelligent evader.
//! Game 3: both learn at once; the evader's state is its own $(\delta_e, \dot\delta_e)$ and its
//! reward the pursuer's negated.
//!
//! **Determinism.** Every trial derives its seeds from `(run seed, trial index)` alone, with
//! separate ChaCha8 streams for the training starts, the pursuer's exploration noise and the
//! evader's exploration noise; results do not depend on thread count or scheduling.

use fuzzy_core::{Action, ActorCritic, Algorithm, Fis, FisError, LearnerConfig, LearnerError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::config::{ConfigError, GameConfig};
use crate::control::RunControl;
use crate::game::{Game, Side};
use crate::paper::PaperGame;
use crate::play::{play_controllers, PlayResult};
use crate::strategy::{Controller, Strategy};

pub use crate::run_config::{FisInit, RunConfig, StartConfig};

/// Errors of training and evaluation.
#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    /// The game configuration is invalid.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A learner setting is invalid, or learning diverged.
    #[error("learner: {0}")]
    Learner(#[from] LearnerError),
    /// A FIS could not be built.
    #[error("fis: {0}")]
    Fis(#[from] FisError),
    /// The run was stopped from outside (Ctrl-C, SIGTERM, `KeyboardInterrupt`).
    #[error("interrupted")]
    Interrupted,
    /// A training-start or FIS-initialisation setting is invalid.
    #[error("{field} = {value}: {expected}")]
    Setting {
        /// the TOML key
        field: &'static str,
        /// what was found
        value: String,
        /// what was expected
        expected: &'static str,
    },
}

/// What to train: algorithm, game, episodes and steps, under a configuration. Built checked
/// ([`TrainSpec::new`]), so a trial never re-validates it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrainSpec {
    algorithm: Algorithm,
    game: PaperGame,
    episodes: usize,
    steps: usize,
    config: RunConfig,
}

impl TrainSpec {
    /// A checked spec: `steps` at least 1, `config` valid. Zero `episodes` is allowed: the
    /// untrained controllers, a baseline.
    pub fn new(
        algorithm: Algorithm,
        game: PaperGame,
        episodes: usize,
        steps: usize,
        config: RunConfig,
    ) -> Result<Self, TrainError> {
        if steps == 0 {
            return Err(TrainError::Setting {
                field: "steps",
                value: "0".into(),
                expected: "must be a whole number >= 1",
            });
        }
        config.validate()?;
        Ok(Self::checked(algorithm, game, episodes, steps, config))
    }

    /// A spec from values the caller has already checked (a resolved request).
    pub(crate) fn checked(
        algorithm: Algorithm,
        game: PaperGame,
        episodes: usize,
        steps: usize,
        config: RunConfig,
    ) -> Self {
        TrainSpec {
            algorithm,
            game,
            episodes,
            steps,
            config,
        }
    }

    /// The learner.
    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }

    /// The game (1: simple evader, 2: intelligent evader, 3: both learn).
    pub fn game(&self) -> PaperGame {
        self.game
    }

    /// Episodes per trial.
    pub fn episodes(&self) -> usize {
        self.episodes
    }

    /// Steps per episode, and the evaluation games' limit.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The configuration.
    pub fn config(&self) -> &RunConfig {
        &self.config
    }
}

/// One episode's record, for learning curves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EpisodeStats {
    /// Episode index from 0.
    pub episode: usize,
    /// Whether the pursuer captured.
    pub captured: bool,
    /// Capture time (s), if any.
    pub capture_time: Option<f64>,
    /// Steps played.
    pub steps: usize,
    /// Undiscounted sum of the pursuer's rewards.
    pub return_pursuer: f64,
    /// Mean $|\Delta_t|$ of the pursuer's critic over the episode.
    pub mean_abs_td: f64,
}

/// A trained trial: the learned pursuer (and evader, game 3) and the learning curve.
#[derive(Debug, Clone)]
pub struct TrialResult {
    /// Trial index.
    pub trial: usize,
    /// The pursuer's learner after training.
    pub pursuer: ActorCritic<Fis>,
    /// The evader's learner after training (game 3 only).
    pub evader: Option<ActorCritic<Fis>>,
    /// One entry per episode.
    pub curve: Vec<EpisodeStats>,
}

/// SplitMix64, to derive independent seeds from (run seed, trial, stream).
pub fn derive_seed(seed: u64, trial: u64, stream: u64) -> u64 {
    let mut z = seed;
    for v in [trial, stream] {
        z = z
            .wrapping_add(0x9E37_79B9_7F4A_7C15)
            .wrapping_add(v.wrapping_mul(0xD1B5_4A32_D192_ED03));
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
    }
    z
}

const STREAM_STARTS: u64 = 0;
const STREAM_PURSUER_NOISE: u64 = 1;
const STREAM_EVADER_NOISE: u64 = 2;

fn new_learner(
    spec: &TrainSpec,
    learner: &LearnerConfig,
    noise_seed: u64,
) -> Result<ActorCritic<Fis>, TrainError> {
    let fis = &spec.config.fis;
    Ok(ActorCritic::new(
        spec.algorithm,
        learner.clone(),
        fis.build(fis.actor_consequent)?,
        fis.build(fis.critic_consequent)?,
        noise_seed,
    )?)
}

/// A random training start: uniform angle, uniform distance in the configured band, around
/// the pursuer's start.
pub fn sample_start(rng: &mut ChaCha8Rng, cfg: &RunConfig) -> (f64, f64) {
    let s = &cfg.starts;
    let r = if s.max_distance > s.min_distance {
        rng.random_range(s.min_distance..s.max_distance)
    } else {
        s.min_distance
    };
    let a = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
    (
        cfg.game.pursuer.x + r * a.cos(),
        cfg.game.pursuer.y + r * a.sin(),
    )
}

/// The seed of the validation starts ([`validation_starts`]).
pub const VALIDATION_SEED: u64 = 0xBAD_C0FFEE;

/// `n` seeded random evader starts for choosing settings, never the paper's evaluation starts:
/// uniform angle around the pursuer's start and uniform distance in 8-14 m (the band of the
/// paper's evaluation starts, 8.6-13.0 m, rounded out), drawn from [`VALIDATION_SEED`]. Every
/// sweep of the hyperparameter search scored configurations on these.
pub fn validation_starts(cfg: &RunConfig, n: usize) -> Vec<(f64, f64)> {
    let band = RunConfig {
        starts: StartConfig {
            min_distance: 8.0,
            max_distance: 14.0,
        },
        ..cfg.clone()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(VALIDATION_SEED);
    (0..n).map(|_| sample_start(&mut rng, &band)).collect()
}

/// The learners and generators of one trial, seeded from `(run seed, trial)`.
struct Trial {
    starts: ChaCha8Rng,
    pursuer: ActorCritic<Fis>,
    /// The evader's learner (game 3 only).
    evader: Option<ActorCritic<Fis>>,
    /// The evader's fixed strategy (games 1 and 2).
    evader_strategy: Strategy,
    game: Game,
}

impl Trial {
    fn new(spec: &TrainSpec, seed: u64, trial: usize) -> Result<Self, TrainError> {
        let t = trial as u64;
        let pursuer = new_learner(
            spec,
            &spec.config.learner,
            derive_seed(seed, t, STREAM_PURSUER_NOISE),
        )?;
        let evader = match spec.game {
            PaperGame::Three => {
                let l = spec
                    .config
                    .evader_learner
                    .as_ref()
                    .unwrap_or(&spec.config.learner);
                Some(new_learner(
                    spec,
                    l,
                    derive_seed(seed, t, STREAM_EVADER_NOISE),
                )?)
            }
            PaperGame::One | PaperGame::Two => None,
        };
        Ok(Trial {
            starts: ChaCha8Rng::seed_from_u64(derive_seed(seed, t, STREAM_STARTS)),
            pursuer,
            evader,
            evader_strategy: spec.game.evader_strategy(),
            game: Game::new(&spec.config.game, (1.0, 0.0)),
        })
    }

    /// One training episode from a fresh random start: at most `steps` steps of act, step,
    /// learn (Algorithm 1), stopping at capture.
    fn episode(&mut self, spec: &TrainSpec, episode: usize) -> Result<EpisodeStats, TrainError> {
        self.pursuer.begin_episode(episode);
        if let Some(e) = self.evader.as_mut() {
            e.begin_episode(episode);
        }
        let game = &mut self.game;
        game.reset(sample_start(&mut self.starts, &spec.config));
        let mut s_p = game.observe(Side::Pursuer);
        let mut s_e = game.observe(Side::Evader);
        let (mut ret, mut td_sum, mut captured, mut steps) = (0.0, 0.0, false, 0);
        for _ in 0..spec.steps {
            let a_p = self.pursuer.act(&s_p)?;
            let a_e: Option<Action> = match self.evader.as_mut() {
                Some(e) => Some(e.act(&s_e)?),
                None => None,
            };
            let u_e = match a_e {
                Some(a) => a.u_c,
                None => self.evader_strategy.steer(game, Side::Evader),
            };
            let out = game.step(a_p.u_c, u_e);
            let s_p_next = game.observe(Side::Pursuer);
            let step =
                self.pursuer
                    .learn(&s_p, a_p, out.reward_pursuer, &s_p_next, out.captured)?;
            if let (Some(e), Some(a)) = (self.evader.as_mut(), a_e) {
                let s_e_next = game.observe(Side::Evader);
                e.learn(&s_e, a, out.reward(Side::Evader), &s_e_next, out.captured)?;
                s_e = s_e_next;
            }
            s_p = s_p_next;
            ret += out.reward_pursuer;
            td_sum += step.td_error.abs();
            steps += 1;
            if out.captured {
                captured = true;
                break;
            }
        }
        Ok(EpisodeStats {
            episode,
            captured,
            capture_time: captured.then(|| game.capture_time()),
            steps,
            return_pursuer: ret,
            mean_abs_td: if steps > 0 {
                td_sum / steps as f64
            } else {
                0.0
            },
        })
    }
}

/// Train one trial: fresh learners seeded from `(seed, trial)`, then `spec.episodes()`
/// episodes. `control` is told after every episode (for progress bars) and asked whether to
/// stop before every episode ([`TrainError::Interrupted`]); a closure `&|| ...` is a control
/// that only ticks.
pub fn train_trial(
    spec: &TrainSpec,
    seed: u64,
    trial: usize,
    control: &dyn RunControl,
) -> Result<TrialResult, TrainError> {
    let mut run = Trial::new(spec, seed, trial)?;
    let mut curve = Vec::with_capacity(spec.episodes);
    for episode in 0..spec.episodes {
        if control.cancelled() {
            return Err(TrainError::Interrupted);
        }
        curve.push(run.episode(spec, episode)?);
        control.episode_done();
    }
    Ok(TrialResult {
        trial,
        pursuer: run.pursuer,
        evader: run.evader,
        curve,
    })
}

/// Who drives a side in an evaluation game.
#[derive(Debug, Clone)]
pub enum Policy {
    /// A fixed strategy.
    Strategy(Strategy),
    /// A learned actor.
    Learned(Fis),
}

impl Controller for Policy {
    #[inline]
    fn steer(&mut self, obs: [f64; 2], game: &Game, side: Side) -> f64 {
        match self {
            Policy::Strategy(s) => Strategy::steer(*s, game, side),
            // Observations are always finite and bounded (|delta| <= pi, |delta_dot| <= 2 pi / T),
            // so evaluation cannot fail; 0 (straight ahead) is the fallback all the same.
            Policy::Learned(f) => f.eval(&obs).unwrap_or(0.0),
        }
    }
}

/// Play one noise-free evaluation game between two policies from `start`.
pub fn evaluate(
    cfg: &GameConfig,
    pursuer: &Policy,
    evader: &Policy,
    start: (f64, f64),
    steps: usize,
    record_path: bool,
) -> PlayResult {
    let mut game = Game::new(cfg, start);
    let (mut p, mut e) = (pursuer.clone(), evader.clone());
    play_controllers(&mut game, &mut p, &mut e, steps, record_path)
}

impl TrialResult {
    /// The policies to evaluate this trial with: the learned pursuer, and the learned evader
    /// (game 3) or the game's evader strategy.
    pub fn policies(&self, game: PaperGame) -> (Policy, Policy) {
        let p = Policy::Learned(self.pursuer.actor.clone());
        let e = match &self.evader {
            Some(e) => Policy::Learned(e.actor.clone()),
            None => Policy::Strategy(game.evader_strategy()),
        };
        (p, e)
    }
}
