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
use serde::{Deserialize, Serialize};

use crate::config::{ConfigError, GameConfig};
use crate::game::{Game, Side};
use crate::paper::PaperGame;
use crate::play::{play_controllers, PlayResult};
use crate::strategy::{Controller, Strategy};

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

/// How the initial actor and critic FIS are laid out (the paper: 2 inputs, 3 Gaussian MFs each,
/// 9 rules; it gives no initial values). Means spread evenly over each range, neighbours
/// crossing at 1/2 ([`Fis::grid`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FisInit {
    /// MFs per input ($h$; the paper: 3).
    pub n_mfs: usize,
    /// Range of $\delta$ (rad) covered by the MFs.
    pub delta_range: [f64; 2],
    /// Range of $\dot\delta$ (rad/s) covered by the MFs.
    pub delta_dot_range: [f64; 2],
    /// Initial actor consequents (PARAMETERS.md: zero).
    pub actor_consequent: f64,
    /// Initial critic consequents (PARAMETERS.md: zero).
    pub critic_consequent: f64,
    /// Lower bound kept on every MF width while learning (rad for $\delta$, rad/s for
    /// $\dot\delta$). 0.2 by default: with the library's floor of 1e-3, residual-gradient
    /// training drove some widths to the floor (spike MFs); see `docs/hyperparameters.md`.
    pub sigma_floor: f64,
}

impl Default for FisInit {
    fn default() -> Self {
        FisInit {
            n_mfs: 3,
            delta_range: [-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2],
            delta_dot_range: [-6.0, 6.0],
            actor_consequent: 0.0,
            critic_consequent: 0.0,
            sigma_floor: 0.2,
        }
    }
}

impl FisInit {
    /// A fresh FIS with all consequents `k0`.
    pub fn build(&self, k0: f64) -> Result<Fis, TrainError> {
        let mut fis = Fis::grid(
            &[
                (self.delta_range[0], self.delta_range[1]),
                (self.delta_dot_range[0], self.delta_dot_range[1]),
            ],
            self.n_mfs,
            k0,
        )?;
        fis.set_sigma_floor(self.sigma_floor)?;
        Ok(fis)
    }
}

/// Where the evader starts in training episodes (the paper: "a random position"; the distance
/// is not given). Uniform angle around the pursuer's start and uniform distance in
/// `[min_distance, max_distance]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StartConfig {
    /// Nearest training start (m).
    pub min_distance: f64,
    /// Farthest training start (m).
    pub max_distance: f64,
}

impl Default for StartConfig {
    fn default() -> Self {
        StartConfig {
            min_distance: 5.0,
            max_distance: 15.0,
        }
    }
}

/// Everything a training run is configured by, as one TOML file:
/// `[game]`, `[learner]`, `[evader_learner]` (game 3; defaults to `[learner]`), `[fis]`,
/// `[starts]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct RunConfig {
    /// The game's constants (Section 6).
    pub game: GameConfig,
    /// The pursuer's learner settings.
    pub learner: LearnerConfig,
    /// The evader's learner settings in game 3 (default: the same as `learner`).
    pub evader_learner: Option<LearnerConfig>,
    /// Initial FIS layout.
    pub fis: FisInit,
    /// Training starts.
    pub starts: StartConfig,
}

impl RunConfig {
    /// Parse a TOML file's text; unknown keys are errors.
    pub fn from_toml_str(text: &str) -> Result<Self, TrainError> {
        toml::from_str(text).map_err(|e| TrainError::Setting {
            field: "config",
            value: e.message().to_string(),
            expected:
                "a valid run configuration (sections game, learner, evader_learner, fis, starts)",
        })
    }

    /// The resolved configuration as TOML.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Check everything once.
    pub fn validate(&self) -> Result<(), TrainError> {
        self.game.validate()?;
        self.learner.clone().check()?;
        if let Some(l) = &self.evader_learner {
            l.clone().check()?;
        }
        self.fis.build(0.0)?;
        let s = &self.starts;
        if !(s.min_distance.is_finite() && s.min_distance > self.game.capture_radius) {
            return Err(TrainError::Setting {
                field: "starts.min_distance",
                value: s.min_distance.to_string(),
                expected: "must be finite and larger than the capture radius",
            });
        }
        if !(s.max_distance.is_finite() && s.max_distance >= s.min_distance) {
            return Err(TrainError::Setting {
                field: "starts.max_distance",
                value: s.max_distance.to_string(),
                expected: "must be finite and >= starts.min_distance",
            });
        }
        Ok(())
    }
}

/// What to train: algorithm, game, episodes and steps, under a configuration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrainSpec {
    /// The learner.
    pub algorithm: Algorithm,
    /// The game (1: simple evader, 2: intelligent evader, 3: both learn).
    pub game: PaperGame,
    /// Episodes per trial.
    pub episodes: usize,
    /// Steps per episode.
    pub steps: usize,
    /// The configuration.
    pub config: RunConfig,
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

/// Train one trial. `on_episode` is called after every episode (for progress bars).
pub fn train_trial(
    spec: &TrainSpec,
    seed: u64,
    trial: usize,
    on_episode: &(dyn Fn() + Sync),
) -> Result<TrialResult, TrainError> {
    spec.config.validate()?;
    let t = trial as u64;
    let mut starts = ChaCha8Rng::seed_from_u64(derive_seed(seed, t, STREAM_STARTS));
    let mut pursuer = new_learner(
        spec,
        &spec.config.learner,
        derive_seed(seed, t, STREAM_PURSUER_NOISE),
    )?;
    let mut evader = if spec.game == PaperGame::Three {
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
    } else {
        None
    };
    let evader_strategy = spec.game.evader_strategy();
    let mut game = Game::new(&spec.config.game, (1.0, 0.0));
    let mut curve = Vec::with_capacity(spec.episodes);
    for episode in 0..spec.episodes {
        pursuer.begin_episode(episode);
        if let Some(e) = evader.as_mut() {
            e.begin_episode(episode);
        }
        game.reset(sample_start(&mut starts, &spec.config));
        let mut s_p = game.observe(Side::Pursuer);
        let mut s_e = game.observe(Side::Evader);
        let (mut ret, mut td_sum, mut captured, mut steps) = (0.0, 0.0, false, 0);
        for _ in 0..spec.steps {
            let a_p = pursuer.act(&s_p)?;
            let a_e: Option<Action> = match evader.as_mut() {
                Some(e) => Some(e.act(&s_e)?),
                None => None,
            };
            let u_e = match a_e {
                Some(a) => a.u_c,
                None => evader_strategy.steer(&game, Side::Evader),
            };
            let out = game.step(a_p.u_c, u_e);
            let s_p_next = game.observe(Side::Pursuer);
            let step = pursuer.learn(&s_p, a_p, out.reward_pursuer, &s_p_next, out.captured)?;
            if let (Some(e), Some(a)) = (evader.as_mut(), a_e) {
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
        curve.push(EpisodeStats {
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
        });
        on_episode();
    }
    Ok(TrialResult {
        trial,
        pursuer,
        evader,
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
