//! The episode loop, written once: an [`Environment`] trait (reset with a seed, step with an
//! action), a [`Learner`] trait (act, learn, predict), and the act → step → learn driver
//! between them ([`run_episode`], [`run_episode_from`]), with [`learn`] on top for an
//! [`Agent`]: periodic noise-free evaluation and best-snapshot keeping.
//!
//! One training episode (Algorithm 1, steps 3–13, with Gymnasium's end-of-episode flags):
//!
//! 1. [`Learner::begin_episode`] (rates from the schedules), $\mathbf s_0$ from `env.reset(seed)`;
//! 2. repeat: $\mathbf a_t$ = [`Learner::act`]$(\mathbf s_t)$ (explored);
//!    $(\mathbf s_{t+1}, r_t, \text{terminated}, \text{truncated})$ = `env.step`$(\mathbf a_t)$;
//!    [`Learner::learn`]$(r_t, \mathbf s_{t+1}, \text{terminated})$ (truncation bootstraps);
//! 3. until terminated or truncated (or `max_steps`, which counts as a truncation).
//!
//! An evaluation episode runs [`Learner::predict`] instead and learns nothing.
//!
//! Two learners implement [`Learner`]: the paper's [`ActorCritic`] itself, as the
//! pursuit–evasion games train it (one action, states in their own units), and the general
//! [`Agent`] around one (observation ranges, several actions, clipping; see [`crate::agent`]).
//! Both are Algorithm 1 as [`crate::learner`] writes it once. The loop passes observations through two buffers it allocates once per episode, so a
//! step allocates nothing.
//!
//! ```
//! use fuzzy_core::agent::{Agent, AgentConfig, AgentSpec};
//! use fuzzy_core::episode::{self, Environment, LearnOptions, Outcome};
//! use fuzzy_core::Algorithm;
//!
//! /// x' = x + a; reward -|x'|; 20 steps.
//! struct Line { x: f64, t: usize }
//! impl Environment for Line {
//!     type Error = std::convert::Infallible;
//!     fn reset(&mut self, seed: u64, obs: &mut [f64]) -> Result<(), Self::Error> {
//!         self.x = (seed % 7) as f64 / 3.5 - 1.0;
//!         self.t = 0;
//!         obs[0] = self.x;
//!         Ok(())
//!     }
//!     fn step(&mut self, a: &[f64], obs: &mut [f64]) -> Result<Outcome, Self::Error> {
//!         self.x += a[0];
//!         self.t += 1;
//!         obs[0] = self.x;
//!         Ok(Outcome { reward: -self.x.abs(), terminated: false, truncated: self.t == 20 })
//!     }
//! }
//! let spec = AgentSpec {
//!     algorithm: Algorithm::Qlfis,
//!     obs_low: vec![-2.0], obs_high: vec![2.0], act_low: vec![-0.2], act_high: vec![0.2],
//!     config: AgentConfig::default(),
//! };
//! let mut agent = Agent::new(spec, 0).unwrap();
//! let opts = LearnOptions { episodes: 5, ..LearnOptions::default() };
//! let report = episode::learn(&mut agent, &mut Line { x: 0.0, t: 0 }, &opts, |_| Ok(true)).unwrap();
//! assert_eq!(report.returns.len(), 5);
//! ```

use thiserror::Error;

use crate::agent::{Agent, AgentError};
use crate::approx::ValueApproximator;
use crate::error::LearnerError;
use crate::fis::Fis;
use crate::learner::{ActorCritic, CriticStep};

/// What an environment reports from one step, besides the next observation (which it writes
/// into the buffer it is handed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// The reward $r_t$ (unscaled).
    pub reward: f64,
    /// The task ended (a goal reached, a failure, a capture): nothing is bootstrapped from the
    /// next observation.
    pub terminated: bool,
    /// The episode was cut short (a time limit): the next observation's value is bootstrapped.
    pub truncated: bool,
}

/// A task with box observations and actions, Gymnasium-style. Observations are written into
/// a buffer of the learner's [`Learner::n_obs`] values, every component each time.
pub trait Environment {
    /// What can go wrong inside the environment.
    type Error;
    /// Start an episode from a state drawn with `seed`; write the first observation to `obs`.
    fn reset(&mut self, seed: u64, obs: &mut [f64]) -> Result<(), Self::Error>;
    /// Apply `action` (as the learner chose it); write the next observation to `obs`.
    fn step(&mut self, action: &[f64], obs: &mut [f64]) -> Result<Outcome, Self::Error>;
}

/// What the episode loop needs of a learner.
pub trait Learner {
    /// What can go wrong (a bad observation, a diverging step).
    type Error;
    /// Observation components.
    fn n_obs(&self) -> usize;
    /// Action components.
    fn n_actions(&self) -> usize;
    /// Start a training episode (rates and exploration from the schedules).
    fn begin_episode(&mut self);
    /// The explored action at `obs`, to send to the environment. Must be followed by
    /// [`Learner::learn`] for this transition.
    fn act(&mut self, obs: &[f64]) -> Result<&[f64], Self::Error>;
    /// Learn from the transition after the last [`Learner::act`]: reward, next observation,
    /// and whether the task terminated (no bootstrap). Returns the critic's step.
    fn learn(
        &mut self,
        reward: f64,
        next_obs: &[f64],
        terminated: bool,
    ) -> Result<CriticStep, Self::Error>;
    /// The noise-free action at `obs`, written to `action`; learns nothing.
    fn predict(&mut self, obs: &[f64], action: &mut [f64]) -> Result<(), Self::Error>;
}

impl Learner for Agent {
    type Error = AgentError;
    fn n_obs(&self) -> usize {
        Agent::n_obs(self)
    }
    fn n_actions(&self) -> usize {
        Agent::n_actions(self)
    }
    fn begin_episode(&mut self) {
        Agent::begin_episode(self)
    }
    fn act(&mut self, obs: &[f64]) -> Result<&[f64], AgentError> {
        Agent::act(self, obs)
    }
    fn learn(
        &mut self,
        reward: f64,
        next_obs: &[f64],
        terminated: bool,
    ) -> Result<CriticStep, AgentError> {
        Agent::learn(self, reward, next_obs, terminated)
    }
    fn predict(&mut self, obs: &[f64], action: &mut [f64]) -> Result<(), AgentError> {
        Agent::predict(self, obs, action)
    }
}

/// The paper's [`ActorCritic`] as an episode [`Learner`]: its own act and learn (it keeps
/// $\mathbf s_t$ and the action in between, and counts episodes for the schedules), states in
/// the task's own units.
impl<C: ValueApproximator> Learner for ActorCritic<C> {
    type Error = LearnerError;
    fn n_obs(&self) -> usize {
        ActorCritic::n_obs(self)
    }
    fn n_actions(&self) -> usize {
        ActorCritic::n_actions(self)
    }
    fn begin_episode(&mut self) {
        ActorCritic::begin_episode(self)
    }
    fn act(&mut self, obs: &[f64]) -> Result<&[f64], LearnerError> {
        ActorCritic::act(self, obs)
    }
    fn learn(
        &mut self,
        reward: f64,
        next_obs: &[f64],
        terminated: bool,
    ) -> Result<CriticStep, LearnerError> {
        ActorCritic::learn(self, reward, next_obs, terminated)
    }
    fn predict(&mut self, obs: &[f64], action: &mut [f64]) -> Result<(), LearnerError> {
        ActorCritic::predict(self, obs, action)
    }
}

/// An error from the environment or from the learner.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RunError<E, L = AgentError> {
    /// The environment (or a callback) failed.
    #[error("environment error: {0:?}")]
    Env(E),
    /// The learner rejected something (a bad observation, a diverging step).
    #[error("{0}")]
    Learner(L),
}

impl<E> From<AgentError> for RunError<E, AgentError> {
    fn from(e: AgentError) -> Self {
        RunError::Learner(e)
    }
}

/// How one episode ended, and what it earned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EpisodeStats {
    /// Sum of the unscaled rewards.
    pub ret: f64,
    /// Steps taken.
    pub steps: usize,
    /// Whether it ended by termination (rather than truncation).
    pub terminated: bool,
    /// Mean $|\Delta_t|$ of the critic over the episode's steps (0 when evaluating).
    pub mean_abs_td: f64,
}

/// Whether an episode learns (explored actions) or evaluates (noise-free actions).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Explore and learn.
    Learn,
    /// Noise-free, no learning.
    Evaluate,
}

/// Run one episode from `env.reset(seed)`. `max_steps` truncates it if the environment has no
/// time limit of its own; every episode takes at least one step, so `Some(0)` acts as
/// `Some(1)` (the Python and CLI entry points refuse 0).
pub fn run_episode<L: Learner, E: Environment>(
    learner: &mut L,
    env: &mut E,
    seed: u64,
    mode: Mode,
    max_steps: Option<usize>,
) -> Result<EpisodeStats, RunError<E::Error, L::Error>> {
    run_episode_from(
        learner,
        env,
        |env, obs| env.reset(seed, obs),
        mode,
        max_steps,
    )
}

/// Run one episode that `start` begins: it puts `env` in its first state and writes the first
/// observation (for a caller that draws starts its own way; [`run_episode`] resets with a
/// seed). This is the loop every episode in the crate, and the pursuit–evasion training, runs.
pub fn run_episode_from<L: Learner, E: Environment>(
    learner: &mut L,
    env: &mut E,
    start: impl FnOnce(&mut E, &mut [f64]) -> Result<(), E::Error>,
    mode: Mode,
    max_steps: Option<usize>,
) -> Result<EpisodeStats, RunError<E::Error, L::Error>> {
    if mode == Mode::Learn {
        learner.begin_episode();
    }
    let mut obs = vec![0.0; learner.n_obs()];
    let mut next = vec![0.0; learner.n_obs()];
    let mut action = vec![0.0; learner.n_actions()];
    start(env, &mut obs).map_err(RunError::Env)?;
    let (mut ret, mut td_sum, mut steps) = (0.0, 0.0, 0usize);
    loop {
        let out = match mode {
            Mode::Learn => {
                let a = learner.act(&obs).map_err(RunError::Learner)?;
                env.step(a, &mut next)
            }
            Mode::Evaluate => {
                learner
                    .predict(&obs, &mut action)
                    .map_err(RunError::Learner)?;
                env.step(&action, &mut next)
            }
        }
        .map_err(RunError::Env)?;
        steps += 1;
        ret += out.reward;
        if mode == Mode::Learn {
            let step = learner
                .learn(out.reward, &next, out.terminated)
                .map_err(RunError::Learner)?;
            td_sum += step.td_error.abs();
        }
        let limit = max_steps.is_some_and(|m| steps >= m);
        if out.terminated || out.truncated || limit {
            return Ok(EpisodeStats {
                ret,
                steps,
                terminated: out.terminated,
                mean_abs_td: td_sum / steps as f64,
            });
        }
        std::mem::swap(&mut obs, &mut next);
    }
}

/// The noise-free return from each of `seeds`.
pub fn evaluate<L: Learner, E: Environment>(
    learner: &mut L,
    env: &mut E,
    seeds: &[u64],
    max_steps: Option<usize>,
) -> Result<Vec<f64>, RunError<E::Error, L::Error>> {
    seeds
        .iter()
        .map(|&s| run_episode(learner, env, s, Mode::Evaluate, max_steps).map(|e| e.ret))
        .collect()
}

/// The reset seed of training episode `episode` for training seed `seed`: SplitMix64 of the
/// pair, cut to 31 bits (any environment takes it). Evaluation seeds are chosen by the caller.
pub fn train_reset_seed(seed: u64, episode: usize) -> u64 {
    let mut z = seed
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add(episode as u64)
        .wrapping_add(0x6A09_E667_F3BC_C909);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    (z ^ (z >> 31)) >> 33
}

/// Settings of [`learn`].
#[derive(Debug, Clone, PartialEq)]
pub struct LearnOptions {
    /// Training episodes.
    pub episodes: usize,
    /// Training seed: reseeds the agent's noise and picks the reset seeds
    /// ([`train_reset_seed`]). `None` continues the agent's noise stream, with reset seeds from
    /// the agent's noise seed.
    pub seed: Option<u64>,
    /// Evaluate every this many episodes (0: never).
    pub eval_every: usize,
    /// Reset seeds of the evaluation episodes (keep them apart from any final test seeds).
    pub eval_seeds: Vec<u64>,
    /// Restore the parameters of the best evaluation at the end.
    pub keep_best: bool,
    /// Truncate episodes after this many steps (for environments without a time limit).
    pub max_steps: Option<usize>,
}

/// The first of the validation reset seeds of [`LearnOptions`] when none are given: the one
/// owner of this default (`rgfacl.FuzzyActorCritic.learn`'s `eval_seed` reads it). Keep test
/// seeds elsewhere.
pub const DEFAULT_EVAL_SEED: u64 = 10_000;
/// How many validation episodes [`LearnOptions`] plays when none are given.
pub const DEFAULT_EVAL_EPISODES: usize = 10;

impl Default for LearnOptions {
    fn default() -> Self {
        LearnOptions {
            episodes: 100,
            seed: None,
            eval_every: 0,
            eval_seeds: (0..DEFAULT_EVAL_EPISODES as u64)
                .map(|k| DEFAULT_EVAL_SEED + k)
                .collect(),
            keep_best: false,
            max_steps: None,
        }
    }
}

/// What the callback sees after each training episode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Index of the episode within this call (0-based).
    pub episode: usize,
    /// Its stats.
    pub stats: EpisodeStats,
    /// The mean noise-free return, when an evaluation followed this episode.
    pub eval_mean: Option<f64>,
}

/// What [`learn`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct LearnReport {
    /// Training returns, one per episode.
    pub returns: Vec<f64>,
    /// Training steps taken in all.
    pub steps: usize,
    /// Evaluations: (episodes done, mean noise-free return over the evaluation seeds).
    pub evals: Vec<(usize, f64)>,
    /// The best evaluation (episodes done, mean), if any.
    pub best: Option<(usize, f64)>,
    /// Whether the parameters of `best` were restored.
    pub restored_best: bool,
    /// Whether the callback stopped training early.
    pub stopped: bool,
}

/// Train `agent` on `env` for `opts.episodes` episodes. After each episode `callback` gets the
/// [`Progress`]; returning `Ok(false)` stops training, an error aborts it.
pub fn learn<E: Environment>(
    agent: &mut Agent,
    env: &mut E,
    opts: &LearnOptions,
    mut callback: impl FnMut(&Progress) -> Result<bool, E::Error>,
) -> Result<LearnReport, RunError<E::Error>> {
    if opts.eval_every > 0 && opts.eval_seeds.is_empty() {
        return Err(AgentError::Setting {
            field: "eval_episodes",
            value: 0.0,
            expected: "must be >= 1 when evaluating",
        }
        .into());
    }
    let base = match opts.seed {
        Some(s) => {
            agent.reseed(s);
            s
        }
        None => agent.noise_seed(),
    };
    let first = agent.episodes();
    let mut report = LearnReport {
        returns: Vec::with_capacity(opts.episodes),
        steps: 0,
        evals: Vec::new(),
        best: None,
        restored_best: false,
        stopped: false,
    };
    let mut best_fis: Option<(Fis, Vec<Fis>)> = None;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    for episode in 0..opts.episodes {
        let seed = train_reset_seed(base, first + episode);
        let stats = run_episode(agent, env, seed, Mode::Learn, opts.max_steps)?;
        report.returns.push(stats.ret);
        report.steps += stats.steps;
        let mut eval_mean = None;
        if opts.eval_every > 0 && (episode + 1) % opts.eval_every == 0 {
            let m = mean(&evaluate(agent, env, &opts.eval_seeds, opts.max_steps)?);
            report.evals.push((episode + 1, m));
            if report.best.is_none_or(|(_, b)| m > b) {
                report.best = Some((episode + 1, m));
                if opts.keep_best {
                    best_fis = Some((agent.critic().clone(), agent.actors().to_vec()));
                }
            }
            eval_mean = Some(m);
        }
        let go_on = callback(&Progress {
            episode,
            stats,
            eval_mean,
        })
        .map_err(RunError::Env)?;
        if !go_on {
            report.stopped = true;
            break;
        }
    }
    if let Some((critic, actors)) = best_fis {
        agent.set_fis(&critic, &actors)?;
        report.restored_best = true;
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::agent::{AgentConfig, AgentSpec};
    use crate::hyperparams::Algorithm;
    use crate::schedule::Schedule;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A 2-D point pushed by a 2-D action towards the origin; reward -|p|^2 per step,
    /// termination inside radius 0.1, truncation at 50 steps.
    struct Point {
        p: [f64; 2],
        t: usize,
    }
    impl Environment for Point {
        type Error = String;
        fn reset(&mut self, seed: u64, obs: &mut [f64]) -> Result<(), String> {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            self.p = [rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)];
            self.t = 0;
            obs.copy_from_slice(&self.p);
            Ok(())
        }
        fn step(&mut self, a: &[f64], obs: &mut [f64]) -> Result<Outcome, String> {
            if a.len() != 2 || a.iter().any(|v| v.abs() > 0.1) {
                return Err(format!("bad action {a:?}"));
            }
            self.p[0] += a[0];
            self.p[1] += a[1];
            self.t += 1;
            let d2 = self.p[0] * self.p[0] + self.p[1] * self.p[1];
            obs.copy_from_slice(&self.p);
            Ok(Outcome {
                reward: -d2,
                terminated: d2 < 0.01,
                truncated: self.t >= 50,
            })
        }
    }

    fn agent(algorithm: Algorithm, seed: u64) -> Agent {
        let mut config = AgentConfig {
            n_mfs: 5,
            ..AgentConfig::default()
        };
        config.learner.gamma = 0.9;
        config.learner.alpha = Schedule::constant(0.1);
        config.learner.beta = Schedule::constant(0.05);
        config.learner.sigma_n = Schedule::constant(0.5);
        Agent::new(
            AgentSpec {
                algorithm,
                obs_low: vec![-1.5; 2],
                obs_high: vec![1.5; 2],
                act_low: vec![-0.1; 2],
                act_high: vec![0.1; 2],
                config,
            },
            seed,
        )
        .unwrap()
    }

    fn env() -> Point {
        Point { p: [0.0; 2], t: 0 }
    }

    #[test]
    fn every_learner_improves_on_a_two_dimensional_action() {
        let seeds: Vec<u64> = (500..520).collect();
        for algorithm in Algorithm::ALL {
            let mut a = agent(algorithm, 1);
            let before = evaluate(&mut a, &mut env(), &seeds, None).unwrap();
            let opts = LearnOptions {
                episodes: 300,
                seed: Some(4),
                ..LearnOptions::default()
            };
            learn(&mut a, &mut env(), &opts, |_| Ok(true)).unwrap();
            let after = evaluate(&mut a, &mut env(), &seeds, None).unwrap();
            let (b, f) = (
                before.iter().sum::<f64>() / 20.0,
                after.iter().sum::<f64>() / 20.0,
            );
            assert!(f > 0.5 * b, "{algorithm}: {b} -> {f}");
        }
    }

    #[test]
    fn same_seed_same_parameters_bit_for_bit() {
        let opts = LearnOptions {
            episodes: 30,
            seed: Some(11),
            ..LearnOptions::default()
        };
        let run = |s: LearnOptions| {
            let mut a = agent(Algorithm::Rgfacl, 0);
            learn(&mut a, &mut env(), &s, |_| Ok(true)).unwrap();
            a.state()
        };
        let (x, y) = (run(opts.clone()), run(opts.clone()));
        assert_eq!(x, y);
        let z = run(LearnOptions {
            seed: Some(12),
            ..opts
        });
        assert_ne!(x.critic, z.critic);
    }

    #[test]
    fn callback_stops_and_evaluation_keeps_the_best() {
        let mut a = agent(Algorithm::Qlfis, 0);
        let opts = LearnOptions {
            episodes: 40,
            seed: Some(2),
            eval_every: 10,
            eval_seeds: vec![900, 901, 902],
            keep_best: true,
            max_steps: None,
        };
        let mut seen = 0;
        let r = learn(&mut a, &mut env(), &opts, |p| {
            seen += 1;
            Ok(p.episode < 29)
        })
        .unwrap();
        assert_eq!((seen, r.returns.len(), r.stopped), (30, 30, true));
        assert!(r.steps >= 30 && r.steps <= 30 * 50, "{}", r.steps);
        assert_eq!(r.evals.len(), 3);
        let (_, best) = r.best.unwrap();
        assert!(r.evals.iter().all(|&(_, m)| m <= best));
        assert!(r.restored_best);
        let now = evaluate(&mut a, &mut env(), &opts.eval_seeds, None).unwrap();
        assert_eq!(now.iter().sum::<f64>() / 3.0, best);
    }

    #[test]
    fn env_errors_and_max_steps_are_honoured() {
        struct Forever;
        impl Environment for Forever {
            type Error = String;
            fn reset(&mut self, _: u64, obs: &mut [f64]) -> Result<(), String> {
                obs.fill(0.0);
                Ok(())
            }
            fn step(&mut self, _: &[f64], obs: &mut [f64]) -> Result<Outcome, String> {
                obs.fill(0.0);
                Ok(Outcome {
                    reward: 1.0,
                    terminated: false,
                    truncated: false,
                })
            }
        }
        let mut a = agent(Algorithm::Facl, 0);
        let s = run_episode(&mut a, &mut Forever, 0, Mode::Learn, Some(17)).unwrap();
        assert_eq!((s.steps, s.ret, s.terminated), (17, 17.0, false));
        struct Broken;
        impl Environment for Broken {
            type Error = String;
            fn reset(&mut self, _: u64, obs: &mut [f64]) -> Result<(), String> {
                obs.fill(0.0);
                Ok(())
            }
            fn step(&mut self, _: &[f64], _: &mut [f64]) -> Result<Outcome, String> {
                Err("never".into())
            }
        }
        let e = run_episode(&mut a, &mut Broken, 0, Mode::Learn, None).unwrap_err();
        assert!(matches!(&e, RunError::Env(m) if m == "never"), "{e:?}");
    }

    #[test]
    fn the_paper_learner_checks_its_inputs_and_its_order() {
        let fis = Fis::grid(&[(-1.0, 1.0), (-1.0, 1.0)], 3, 0.0).unwrap();
        let mut l = ActorCritic::new(
            Algorithm::Rgfacl,
            crate::LearnerConfig::default(),
            fis.clone(),
            fis,
            3,
        )
        .unwrap();
        l.begin_episode();
        assert!(matches!(
            l.learn(0.0, &[0.0, 0.0], false),
            Err(LearnerError::NoAction)
        ));
        assert!(l.act(&[0.1]).is_err());
        assert!(l.act(&[0.1, f64::NAN]).is_err());
        let u = l.act(&[0.1, 0.2]).unwrap()[0];
        assert!(u.is_finite());
        assert!(l.learn(1.0, &[0.1, 0.2, 0.3], false).is_err());
        // The failed learn used up the action: the next learn needs a new act.
        assert!(matches!(
            l.learn(1.0, &[0.1, 0.2], false),
            Err(LearnerError::NoAction)
        ));
        l.act(&[0.1, 0.2]).unwrap();
        assert!(l.learn(1.0, &[0.1, 0.2], false).is_ok());
        let mut a = [0.0; 2];
        assert!(l.predict(&[0.1, 0.2], &mut a).is_err());
        let mut a = [0.0];
        l.predict(&[0.1, 0.2], &mut a).unwrap();
        assert_eq!(a[0], l.actor().clone().eval(&[0.1, 0.2]).unwrap());
        let n = |l: &ActorCritic| (Learner::n_obs(l), Learner::n_actions(l), l.episodes());
        assert_eq!(n(&l), (2, 1, 1));
    }
}
