//! One training trial: the fuzzy learners on the pursuit–evasion games (Algorithm 1 around
//! the game). What they learned is played by [`crate::policy`].
//!
//! One **trial** is an independent training run: fresh actor and critic FIS, `episodes`
//! episodes of at most `steps` steps, the evader placed at a random start each episode (drawn
//! from the trial's own generator, never from the evaluation starts), the learner updated after
//! every step. Games 1 and 2: the pursuer learns against the simple or the intelligent evader.
//! Game 3: both learn at once; the evader's state is its own $(\delta_e, \dot\delta_e)$ and its
//! reward the pursuer's negated.
//!
//! **One episode loop.** Every training episode, of all three games, is one call of the
//! crate-wide episode driver [`fuzzy_core::episode::run_episode_from`] (the same loop that
//! trains [`fuzzy_core::Agent`] on Gymnasium environments): the pursuer is an
//! [`ActorCritic`] (Algorithm 1 as [`fuzzy_core::learner`] writes it once) and the game a
//! [`PursuitEnv`], whose evader is a fixed strategy
//! (games 1 and 2) or, in game 3, a second learner stepped inside [`Environment::step`]. Capture
//! terminates (no bootstrap); the step limit truncates.
//!
//! **Determinism.** Every trial derives its seeds from `(run seed, trial index)` alone, with
//! separate ChaCha8 streams for the training starts, the pursuer's exploration noise and the
//! evader's exploration noise; results do not depend on thread count or scheduling.

use fuzzy_core::episode::{self, Environment, Mode, Outcome, RunError};
use fuzzy_core::{ActorCritic, Algorithm, Fis, FisError, LearnerConfig, LearnerError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rgfacl_math as math;
use serde::Serialize;

use crate::control::RunControl;
use crate::strategy_name::StrategyName;
use pe_sim::config::ConfigError;
use pe_sim::game::{Game, Side};
use pe_sim::paper::PaperGame;
use pe_sim::strategy::{Controller, Strategy};
use pe_value::{OptimalError, OptimalPlayer};

use crate::policy::Policy;
use crate::run_config::{CheckedRunConfig, RunConfig, StartConfig};

pub mod lockstep;
pub use lockstep::{train_trials, train_trials_each};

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
    /// The configured optimal evader could not be set up.
    #[error(transparent)]
    Optimal(#[from] OptimalError),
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
    config: CheckedRunConfig,
    /// The evader of games 1 and 2 when the configuration's `[evader]` names one; `None`: the
    /// game's own.
    #[serde(skip)]
    evader: Option<Policy>,
}

impl TrainSpec {
    /// A checked spec: `steps` at least 1, `config` valid. Zero `episodes` is allowed: the
    /// untrained controllers, a baseline. A configured evader (`[evader]`) is set up here; an
    /// optimal one's grid is read from the default cache or solved there first.
    pub fn new(
        algorithm: Algorithm,
        game: PaperGame,
        episodes: usize,
        steps: usize,
        config: RunConfig,
    ) -> Result<Self, TrainError> {
        Self::new_with_cache(
            algorithm,
            game,
            episodes,
            steps,
            config,
            pe_value::store::default_dir().as_deref(),
            &mut |_, _| true,
        )
    }

    /// [`TrainSpec::new`] with a configured optimal evader's grid read from (or solved into)
    /// the cache `dir`, telling `progress` while it solves ([`TrainSpec::with_configured_evader`]);
    /// `new` uses the default cache and no progress.
    pub fn new_with_cache(
        algorithm: Algorithm,
        game: PaperGame,
        episodes: usize,
        steps: usize,
        config: RunConfig,
        dir: Option<&std::path::Path>,
        progress: &mut dyn FnMut(usize, f64) -> bool,
    ) -> Result<Self, TrainError> {
        if steps == 0 {
            return Err(TrainError::Setting {
                field: "steps",
                value: "0".into(),
                expected: "must be a whole number >= 1",
            });
        }
        Self::checked(algorithm, game, episodes, steps, config.checked()?)
            .with_configured_evader(dir, progress)
    }

    /// A spec from a checked configuration and counts the caller has checked (a resolved
    /// request).
    pub(crate) fn checked(
        algorithm: Algorithm,
        game: PaperGame,
        episodes: usize,
        steps: usize,
        config: CheckedRunConfig,
    ) -> Self {
        TrainSpec {
            algorithm,
            game,
            episodes,
            steps,
            config,
            evader: None,
        }
    }

    /// Sets up the evader the configuration's `[evader]` section names (nothing to do when it
    /// names none): a fixed strategy, or the optimal evader on its level's grid, read from the
    /// cache `dir` or solved there first (`progress` as in [`OptimalPlayer::load`]). Refuses
    /// it in game 3 (whose evader learns) and refuses training starts beyond the optimal
    /// evader's grid (`starts.max_distance` from the pursuer's start).
    pub fn with_configured_evader(
        mut self,
        dir: Option<&std::path::Path>,
        progress: &mut dyn FnMut(usize, f64) -> bool,
    ) -> Result<Self, TrainError> {
        let ev = &self.config.evader;
        let Some(name) = ev.strategy else {
            return Ok(self);
        };
        if self.game == PaperGame::Three {
            return Err(OptimalError::Unsupported(format!(
                "evader.strategy = {name:?} applies to games 1 and 2; game 3's evader learns"
            ))
            .into());
        }
        if name == StrategyName::Optimal {
            // Checked before the grid is solved (minutes at level 0).
            let d = self.config.starts.max_distance;
            OptimalPlayer::level_covers(
                ev.optimal_level,
                Side::Evader,
                d,
                &format!("starts.max_distance = {d}"),
            )?;
        }
        let policy = Policy::from_name(
            name,
            Side::Evader,
            self.config.game(),
            ev.optimal_level,
            dir,
            progress,
        )?;
        self.evader = Some(policy);
        Ok(self)
    }

    /// The evader's policy in this spec's games 1 and 2: the configured one, else the game's
    /// strategy (game 3: the game's strategy, unused, as its evader learns).
    pub fn evader_policy(&self) -> Policy {
        self.evader
            .clone()
            .unwrap_or(Policy::Strategy(self.game.evader_strategy()))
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
    pub fn config(&self) -> &CheckedRunConfig {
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
    sample_around(rng, &cfg.starts, (cfg.game.pursuer.x, cfg.game.pursuer.y))
}

fn sample_around(rng: &mut ChaCha8Rng, s: &StartConfig, (x, y): (f64, f64)) -> (f64, f64) {
    let r = if s.max_distance > s.min_distance {
        rng.random_range(s.min_distance..s.max_distance)
    } else {
        s.min_distance
    };
    let a = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
    (x + r * math::cos(a), y + r * math::sin(a))
}

/// The seed of the validation starts ([`validation_starts`]).
pub const VALIDATION_SEED: u64 = 0xBAD_C0FFEE;

/// `n` seeded random evader starts for choosing settings, never the paper's evaluation starts:
/// uniform angle around the pursuer's start and uniform distance in 8-14 m (the band of the
/// paper's evaluation starts, 8.6-13.0 m, rounded out), drawn from [`VALIDATION_SEED`]. Every
/// sweep of the hyperparameter search scored configurations on these.
pub fn validation_starts(cfg: &RunConfig, n: usize) -> Vec<(f64, f64)> {
    let band = StartConfig {
        min_distance: 8.0,
        max_distance: 14.0,
    };
    let around = (cfg.game.pursuer.x, cfg.game.pursuer.y);
    let mut rng = ChaCha8Rng::seed_from_u64(VALIDATION_SEED);
    (0..n)
        .map(|_| sample_around(&mut rng, &band, around))
        .collect()
}

/// Who plays the evader in a [`PursuitEnv`].
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)] // one per trial, never moved in the loop
enum Evader {
    /// A fixed strategy (games 1 and 2).
    Strategy(Strategy),
    /// The optimal evader (games 1 and 2, configured by `[evader] strategy = "optimal"`).
    Optimal(OptimalPlayer),
    /// A learner of its own (game 3), acting on and learning from the evader's observation.
    Learner(ActorCritic<Fis>),
}

/// The pursuit–evasion game as an episode environment ([`Environment`]) for the pursuer: the
/// observation is the pursuer's $(\delta_p, \dot\delta_p)$, the action its steering angle, the
/// reward its reward, and capture terminates (nothing bootstrapped). The evader plays a fixed
/// strategy (games 1 and 2) or, in game 3's training, learns on its own observation inside
/// [`Environment::step`]. `reset(seed)` draws a training start ([`sample_start`]) from a ChaCha8
/// stream seeded with `seed`; training trials draw theirs from the trial's own stream
/// (`start_at`).
///
/// ```
/// use fuzzy_core::episode::Environment;
/// use pe_sim::strategy::Strategy;
/// use rgfacl_experiment::run_config::CheckedRunConfig;
/// use rgfacl_experiment::trial::PursuitEnv;
/// let mut env = PursuitEnv::new(&CheckedRunConfig::default(), Strategy::SimpleEvader);
/// let mut obs = [0.0; 2];
/// env.reset(3, &mut obs).unwrap();
/// // Steering along the line of sight (the classical pursuer, Eq. 28) catches the simple evader.
/// let caught = (0..600).any(|_| env.step(&[obs[0].clamp(-0.5, 0.5)], &mut obs).unwrap().terminated);
/// assert!(caught && env.game().distance() < 0.1);
/// ```
#[derive(Debug, Clone)]
pub struct PursuitEnv {
    game: Game,
    evader: Evader,
    starts: StartConfig,
}

impl PursuitEnv {
    /// The game of `cfg` against a fixed evader `strategy`, with `cfg`'s training starts.
    pub fn new(cfg: &CheckedRunConfig, strategy: Strategy) -> Self {
        Self::with_evader(cfg, Evader::Strategy(strategy))
    }

    fn with_evader(cfg: &CheckedRunConfig, evader: Evader) -> Self {
        PursuitEnv {
            game: Game::new(cfg.game(), (1.0, 0.0)),
            evader,
            starts: cfg.starts.clone(),
        }
    }

    /// Start an episode with the evader at `evader` (the pursuer at its configured pose) and
    /// write the pursuer's first observation to `obs`: for training, whose starts are drawn
    /// checked and `obs` is the loop's own two-value buffer.
    fn start_at(&mut self, evader: (f64, f64), obs: &mut [f64]) {
        self.game.reset(evader);
        if let Evader::Learner(l) = &mut self.evader {
            l.begin_episode();
        }
        obs.copy_from_slice(&self.game.observe(Side::Pursuer));
    }

    /// The game in its current state.
    pub fn game(&self) -> &Game {
        &self.game
    }

    fn into_evader(self) -> Option<ActorCritic<Fis>> {
        match self.evader {
            Evader::Learner(l) => Some(l),
            Evader::Strategy(_) | Evader::Optimal(_) => None,
        }
    }
}

impl Environment for PursuitEnv {
    type Error = LearnerError;

    fn reset(&mut self, seed: u64, obs: &mut [f64]) -> Result<(), LearnerError> {
        check_len("observation buffer", obs, 2)?;
        let p = &self.game.config().pursuer;
        let start = sample_around(
            &mut ChaCha8Rng::seed_from_u64(seed),
            &self.starts,
            (p.x, p.y),
        );
        self.start_at(start, obs);
        Ok(())
    }

    fn step(&mut self, action: &[f64], obs: &mut [f64]) -> Result<Outcome, LearnerError> {
        check_len("action", action, 1)?;
        check_len("observation buffer", obs, 2)?;
        let game = &mut self.game;
        let u_e = match &mut self.evader {
            Evader::Strategy(s) => Strategy::steer(*s, game, Side::Evader),
            Evader::Optimal(o) => {
                Controller::steer(o, game.observe(Side::Evader), game, Side::Evader)
            }
            Evader::Learner(l) => l.act(&game.observe(Side::Evader))?[0],
        };
        let out = game
            .checked_step(action[0], u_e)
            .map_err(|e| FisError::NonFinite {
                field: match e.side {
                    Side::Pursuer => "action",
                    Side::Evader => "evader steering",
                },
                index: 0,
                value: e.value,
            })?;
        if let Evader::Learner(l) = &mut self.evader {
            l.learn(
                out.reward(Side::Evader),
                &game.observe(Side::Evader),
                out.captured,
            )?;
        }
        obs.copy_from_slice(&game.observe(Side::Pursuer));
        Ok(Outcome {
            reward: out.reward_pursuer,
            terminated: out.captured,
            truncated: false,
        })
    }
}

/// `v` has `n` values, or the error naming `field`.
pub(crate) fn check_len(field: &'static str, v: &[f64], n: usize) -> Result<(), LearnerError> {
    if v.len() == n {
        Ok(())
    } else {
        Err(FisError::Length {
            field,
            expected: n,
            found: v.len(),
        }
        .into())
    }
}

/// The learners and generators of one trial, seeded from `(run seed, trial)`.
struct Trial {
    starts: ChaCha8Rng,
    pursuer: ActorCritic<Fis>,
    env: PursuitEnv,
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
                Evader::Learner(new_learner(
                    spec,
                    l,
                    derive_seed(seed, t, STREAM_EVADER_NOISE),
                )?)
            }
            PaperGame::One | PaperGame::Two => match spec.evader_policy() {
                Policy::Optimal(o) => Evader::Optimal(o),
                Policy::Strategy(s) => Evader::Strategy(s),
                // A learned evader is never configured for training.
                Policy::Learned(_) => Evader::Strategy(spec.game.evader_strategy()),
            },
        };
        Ok(Trial {
            starts: ChaCha8Rng::seed_from_u64(derive_seed(seed, t, STREAM_STARTS)),
            pursuer,
            env: PursuitEnv::with_evader(&spec.config, evader),
        })
    }

    /// One training episode of the episode driver from a fresh random start: at most `steps`
    /// steps of act, step, learn (Algorithm 1), stopping at capture.
    fn episode(&mut self, spec: &TrainSpec, episode: usize) -> Result<EpisodeStats, TrainError> {
        let (starts, cfg) = (&mut self.starts, &spec.config);
        let e = episode::run_episode_from(
            &mut self.pursuer,
            &mut self.env,
            |env, obs| {
                env.start_at(sample_start(starts, cfg), obs);
                Ok(())
            },
            Mode::Learn,
            Some(spec.steps),
        )
        .map_err(|e| match e {
            RunError::Env(e) | RunError::Learner(e) => TrainError::Learner(e),
        })?;
        Ok(EpisodeStats {
            episode,
            captured: e.terminated,
            capture_time: e.terminated.then(|| self.env.game.capture_time()),
            steps: e.steps,
            return_pursuer: e.ret,
            mean_abs_td: e.mean_abs_td,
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
    train_trial_observed(spec, seed, trial, control, 0, &mut |_, _| {})
}

/// [`train_trial`], showing the pursuer's actor to `checkpoint` after every `every` episodes
/// (`checkpoint(episodes done, actor)`: at 0, `every`, `2 every`, ..., and after the last
/// episode; never with `every` = 0). Watching changes nothing: the trial is the same, byte for
/// byte (learning curves evaluated noise-free, `rgfacl curve`).
pub fn train_trial_observed(
    spec: &TrainSpec,
    seed: u64,
    trial: usize,
    control: &dyn RunControl,
    every: usize,
    checkpoint: &mut dyn FnMut(usize, &Fis),
) -> Result<TrialResult, TrainError> {
    let mut run = Trial::new(spec, seed, trial)?;
    let mut curve = Vec::with_capacity(spec.episodes);
    if every > 0 {
        checkpoint(0, run.pursuer.actor());
    }
    for episode in 0..spec.episodes {
        if control.cancelled() {
            return Err(TrainError::Interrupted);
        }
        curve.push(run.episode(spec, episode)?);
        control.episode_done();
        let done = episode + 1;
        if every > 0 && (done % every == 0 || done == spec.episodes) {
            checkpoint(done, run.pursuer.actor());
        }
    }
    Ok(TrialResult {
        trial,
        pursuer: run.pursuer,
        evader: run.env.into_evader(),
        curve,
    })
}

impl TrialResult {
    /// The policies to evaluate this trial with: the learned pursuer, and the learned evader
    /// (game 3) or the game's evader strategy.
    pub fn policies(&self, game: PaperGame) -> (Policy, Policy) {
        let p = Policy::Learned(self.pursuer.actor().clone());
        let e = match &self.evader {
            Some(e) => Policy::Learned(e.actor().clone()),
            None => Policy::Strategy(game.evader_strategy()),
        };
        (p, e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The training loop as it was written before training went through the episode driver
    /// (both learners stepped by hand), kept as the reference the driver must reproduce.
    fn hand_loop(
        spec: &TrainSpec,
        seed: u64,
    ) -> (Vec<EpisodeStats>, ActorCritic, Option<ActorCritic>) {
        let mut starts = ChaCha8Rng::seed_from_u64(derive_seed(seed, 0, STREAM_STARTS));
        let mut p = new_learner(
            spec,
            &spec.config.learner,
            derive_seed(seed, 0, STREAM_PURSUER_NOISE),
        )
        .unwrap();
        let mut ev = (spec.game == PaperGame::Three).then(|| {
            new_learner(
                spec,
                &spec.config.learner,
                derive_seed(seed, 0, STREAM_EVADER_NOISE),
            )
            .unwrap()
        });
        let strategy = spec.game.evader_strategy();
        let mut game = Game::new(spec.config.game(), (1.0, 0.0));
        let mut curve = Vec::new();
        for episode in 0..spec.episodes {
            p.begin_episode();
            if let Some(e) = ev.as_mut() {
                e.begin_episode();
            }
            game.reset(sample_start(&mut starts, &spec.config));
            let (mut s_p, mut s_e) = (game.observe(Side::Pursuer), game.observe(Side::Evader));
            let (mut ret, mut td, mut captured, mut steps) = (0.0, 0.0, false, 0);
            for _ in 0..spec.steps {
                let u_p = p.act(&s_p).unwrap()[0];
                let u_e = match ev.as_mut() {
                    Some(e) => e.act(&s_e).unwrap()[0],
                    None => strategy.steer(&game, Side::Evader),
                };
                let out = game.step(u_p, u_e);
                let s_p_next = game.observe(Side::Pursuer);
                let st = p
                    .learn(out.reward_pursuer, &s_p_next, out.captured)
                    .unwrap();
                if let Some(e) = ev.as_mut() {
                    let s_e_next = game.observe(Side::Evader);
                    e.learn(out.reward(Side::Evader), &s_e_next, out.captured)
                        .unwrap();
                    s_e = s_e_next;
                }
                s_p = s_p_next;
                ret += out.reward_pursuer;
                td += st.td_error.abs();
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
                mean_abs_td: td / steps as f64,
            });
        }
        (curve, p, ev)
    }

    fn params(ac: &ActorCritic) -> Vec<u64> {
        let (a, c) = (ac.actor(), &ac.critic.approx);
        [
            a.means(),
            a.sigmas(),
            a.consequents(),
            c.means(),
            c.sigmas(),
            c.consequents(),
        ]
        .concat()
        .iter()
        .map(|v| v.to_bits())
        .collect()
    }

    #[test]
    fn the_driver_trains_exactly_as_the_hand_written_loop() {
        let mut ends = Vec::new();
        for game in [PaperGame::One, PaperGame::Two, PaperGame::Three] {
            for algorithm in Algorithm::ALL {
                // Short episodes, so some end by capture and some by the step limit.
                let spec = TrainSpec::new(algorithm, game, 40, 300, RunConfig::default()).unwrap();
                let (curve, p, e) = hand_loop(&spec, 5);
                let r = train_trial(&spec, 5, 0, &|| {}).unwrap();
                assert_eq!(r.curve, curve, "{algorithm} game {}", game.number());
                ends.extend(curve.iter().map(|s| s.captured));
                assert_eq!(
                    params(&r.pursuer),
                    params(&p),
                    "{algorithm} game {}",
                    game.number()
                );
                assert_eq!(r.evader.as_ref().map(params), e.as_ref().map(params));
            }
        }
        let caught = ends.iter().filter(|&&c| c).count();
        assert!(
            caught > 0 && caught < ends.len(),
            "{caught} of {}",
            ends.len()
        );
    }

    #[test]
    fn the_game_is_an_environment_for_any_learner() {
        let cfg = RunConfig::default();
        let fis = &cfg.fis;
        let mut learner = ActorCritic::new(
            Algorithm::Qlfis,
            cfg.learner.clone(),
            fis.build(fis.actor_consequent).unwrap(),
            fis.build(fis.critic_consequent).unwrap(),
            1,
        )
        .unwrap();
        let mut env = PursuitEnv::new(&cfg.clone().checked().unwrap(), Strategy::SimpleEvader);
        // Seeded resets: the same seed, the same start.
        let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
        env.reset(9, &mut a).unwrap();
        let first = (env.game().evader().x, env.game().evader().y);
        env.reset(9, &mut b).unwrap();
        assert_eq!(
            (a, first),
            (b, (env.game().evader().x, env.game().evader().y))
        );
        let d = env.game().distance();
        assert!(
            (cfg.starts.min_distance..cfg.starts.max_distance).contains(&d),
            "{d}"
        );
        let s = episode::run_episode(&mut learner, &mut env, 9, Mode::Learn, Some(600)).unwrap();
        assert!(s.steps >= 1 && s.steps <= 600 && s.mean_abs_td > 0.0);
        let e = episode::run_episode(&mut learner, &mut env, 9, Mode::Evaluate, Some(600)).unwrap();
        assert_eq!(e.mean_abs_td, 0.0);
        assert_eq!(learner.episodes(), 1);
        // Bad actions and buffers are errors, not panics or NaN states.
        let mut obs = [0.0; 2];
        env.reset(1, &mut obs).unwrap();
        for (action, n_obs) in [
            (&[][..], 2),
            (&[0.1, 0.2][..], 2),
            (&[f64::NAN][..], 2),
            (&[0.1][..], 3),
        ] {
            let e = env
                .step(action, &mut vec![0.0; n_obs])
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("action") || e.contains("observation buffer"),
                "{e}"
            );
        }
        assert!(env.reset(1, &mut [0.0; 1]).is_err());
        assert!(env.game().distance().is_finite());
    }
}
