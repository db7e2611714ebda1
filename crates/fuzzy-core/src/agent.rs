//! A fuzzy actor–critic agent for any task with box-shaped observation and action spaces.
//!
//! [`crate::ActorCritic`] is the paper's learner, Algorithm 1 written once; the pursuit–evasion
//! game runs it with one actor, states in the game's own units, one rate per FIS. [`Agent`] is
//! that same learner (an [`ActorCritic`] with one actor per action component) wrapped for a
//! general control task; what it adds is listed here, and everything else (the act/learn order,
//! the rates, the noise stream, the critic and actor updates) is the learner's:
//!
//! - **Observation ranges.** Each observation component $o_i$ comes with a range
//!   $[\text{low}_i, \text{high}_i]$ and is mapped linearly to
//!   $x_i = c\thinspace(2 (o_i - \text{low}_i)/(\text{high}_i - \text{low}_i) - 1) \in [-c, c]$ with
//!   $c$ = [`AgentConfig::input_scale`]. The critic and every actor are grid FIS with
//!   [`AgentConfig::n_mfs`] MFs laid over $[-c, c]$ per input, so one set of learning rates
//!   serves observations of any units. Values outside the range are not clipped: the Gaussian
//!   MFs extend past the grid.
//! - **Several action dimensions.** One actor FIS per action component $d$, each with its own
//!   exploration noise $\sigma_d = \sigma_n(e)\thinspace\nu_d$ ($\sigma_n$ the per-episode schedule,
//!   $\nu_d$ = [`AgentConfig::noise_scale`], by default half the width of the action range) and
//!   bounds. All actors share the critic's TD error $\Delta_t$. Actor $d$ follows Eq. 82 with
//!   $(u_{c,d} - u_d)/\sigma_n = \nu_d\thinspace\xi$ ($\xi$ standard normal), so its step is in the
//!   action's own units and one $\beta$ serves actions of any range.
//! - **Clipping.** The action sent to the environment is the explored action
//!   $u_{c,d} = u_d + \mathcal N(0, \sigma_d)$ clipped to the bounds; the actor update sees the
//!   unclipped $u_{c,d}$ (clipping it would make $u_c - u$ a biased exploration signal at the
//!   bounds).
//! - **Termination and truncation**, as Gymnasium defines them: a terminated transition ends
//!   the task (no bootstrap, $V(\mathbf s_{t+1}) := 0$); a truncated one (a time limit) does
//!   bootstrap from $V(\mathbf s_{t+1})$, since the task itself would have gone on.
//! - **Reward scale.** The learner sees $r_t \cdot$ [`AgentConfig::reward_scale`]; returns are
//!   reported unscaled.
//! - **Separate premise and consequent rates.** The critic's premises (means, widths) move at
//!   $\rho\thinspace\alpha$ and the actors' at $\rho\thinspace\beta$, $\rho$ = [`AgentConfig::premise_ratio`];
//!   consequents at $\alpha$ and $\beta$. FACL never moves premises.
//! - **Seeded noise.** Exploration comes from the learner's one ChaCha8 stream seeded by a
//!   `u64`: the same seed, config and transitions give the same parameters, bit for bit; the
//!   stream's position is part of the saved state ([`AgentState`]).
//!
//! The episode loop that drives an agent through an environment is in [`crate::episode`].
//!
//! ```
//! use fuzzy_core::agent::{Agent, AgentConfig, AgentSpec};
//! use fuzzy_core::Algorithm;
//! let spec = AgentSpec {
//!     algorithm: Algorithm::Rgfacl,
//!     obs_low: vec![-1.0],
//!     obs_high: vec![1.0],
//!     act_low: vec![-0.5],
//!     act_high: vec![0.5],
//!     config: AgentConfig::default(),
//! };
//! let mut agent = Agent::new(spec, 7).unwrap();
//! agent.begin_episode();
//! let a = agent.act(&[0.3]).unwrap()[0];
//! assert!((-0.5..=0.5).contains(&a));
//! agent.learn(-0.3f64.abs(), &[0.3 + 0.1 * a], false).unwrap();
//! ```

use rgfacl_math as math;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::approx::ValueApproximator;
use crate::error::{FisError, LearnerError};
use crate::fis::{Fis, Tuned, MAX_RULES};
use crate::hyperparams::{ActorRule, Algorithm, LearnerConfig};
use crate::learner::{premise_step, ActorCritic, CriticStep, Exploration, Rates};
use crate::schedule::Schedule;

/// What can go wrong when building or running an [`Agent`].
#[derive(Debug, Clone, PartialEq, Error)]
pub enum AgentError {
    /// A learner or FIS error (a bad hyperparameter, a rejected step, divergence).
    #[error(transparent)]
    Learner(#[from] LearnerError),
    /// A vector of the wrong length.
    #[error("{field} has length {found}, expected {expected}")]
    Length {
        /// which vector
        field: &'static str,
        /// the length it must have
        expected: usize,
        /// the length it had
        found: usize,
    },
    /// An observation or action range that is not finite with low < high.
    #[error(
        "{what} range {index}: (low, high) = ({low}, {high}) must be finite with low < high{hint}"
    )]
    BadRange {
        /// `"observation"` or `"action"`
        what: &'static str,
        /// which component
        index: usize,
        /// lower end
        low: f64,
        /// upper end
        high: f64,
        /// advice appended to the message
        hint: &'static str,
    },
    /// The critic and actors would need too many rules.
    #[error("n_mfs^n_inputs = {n_mfs}^{n_inputs} = {count} rules is more than the {max} allowed; use fewer membership functions or fewer observation components", max = MAX_RULES)]
    TooManyRules {
        /// observation components $n$
        n_inputs: usize,
        /// MFs per input $h$
        n_mfs: usize,
        /// $h^n$, as text (it may not fit any integer type)
        count: String,
    },
    /// A setting outside its range.
    #[error("{field} = {value}: {expected}")]
    Setting {
        /// which setting
        field: &'static str,
        /// the value found
        value: f64,
        /// what was expected
        expected: &'static str,
    },
    /// A value that must be finite was not.
    #[error("{field}[{index}] = {value} is not finite")]
    NonFinite {
        /// which vector (`"observation"`, `"next observation"`, `"reward"`)
        field: &'static str,
        /// position in it
        index: usize,
        /// the value found
        value: f64,
    },
    /// A saved state that does not fit together.
    #[error("inconsistent agent state: {0}")]
    State(String),
}

/// The agent's settings beyond the spaces. Every field has a default; in JSON or TOML, any
/// subset can be given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AgentConfig {
    /// Discount, rates, exploration schedule, trace decay and actor rule; fields left out are
    /// the agent's defaults (below), not the game's. `action_clip` must stay unset: the agent
    /// clips to the action space itself (see the module docs).
    #[serde(deserialize_with = "agent_learner")]
    pub learner: LearnerConfig,
    /// Membership functions per observation component $h$ (the FIS have $h^n$ rules).
    pub n_mfs: usize,
    /// Half-width $c$ of the normalised input range $[-c, c]$.
    pub input_scale: f64,
    /// Factor on every reward before the learner sees it.
    pub reward_scale: f64,
    /// Premise rates as a fraction $\rho$ of the consequent rates ($\rho\alpha$ for the
    /// critic, $\rho\beta$ for the actors); 0 freezes the premises.
    pub premise_ratio: f64,
    /// Exploration noise per action component, as a multiple $\nu_d$ of the schedule
    /// $\sigma_n$. `None`: half the width of each action range.
    pub noise_scale: Option<Vec<f64>>,
}

/// An [`AgentConfig`]'s `learner`, its missing fields from the agent's defaults.
fn agent_learner<'de, D: serde::Deserializer<'de>>(d: D) -> Result<LearnerConfig, D::Error> {
    crate::hyperparams::deserialize_over(d, AgentConfig::default().learner)
}

impl Default for AgentConfig {
    /// Defaults meant as a starting point for small control tasks, between the settings that
    /// worked on Pendulum-v1 and MountainCarContinuous-v0 (`docs/gymnasium.md`): 7 MFs per input
    /// on $[-1, 1]$, $\gamma = 0.95$, $\alpha = 0.5$, $\beta = 0.1$ (constant),
    /// $\sigma_n = 0.5$ of the half action range, premises at $10^{-3}$ of the consequent rates
    /// (premise steps near the consequent rates made both tasks fail).
    fn default() -> Self {
        AgentConfig {
            learner: LearnerConfig {
                gamma: 0.95,
                alpha: Schedule::constant(0.5),
                beta: Schedule::constant(0.1),
                sigma_n: Schedule::constant(0.5),
                action_clip: None,
                trace_lambda: 0.0,
                actor_rule: ActorRule::Gradient,
            },
            n_mfs: 7,
            input_scale: 1.0,
            reward_scale: 1.0,
            premise_ratio: 1e-3,
            noise_scale: None,
        }
    }
}

/// Everything needed to build an [`Agent`]: the learner, the two spaces and the settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AgentSpec {
    /// RGFACL, QLFIS or FACL.
    pub algorithm: Algorithm,
    /// Lower ends of the observation ranges (one per component).
    pub obs_low: Vec<f64>,
    /// Upper ends of the observation ranges.
    pub obs_high: Vec<f64>,
    /// Lower action bounds (one per action component).
    pub act_low: Vec<f64>,
    /// Upper action bounds.
    pub act_high: Vec<f64>,
    /// The settings.
    #[serde(default)]
    pub config: AgentConfig,
}

/// A FIS whose premises and consequents move at different rates: the critic's approximator.
/// A step of scale $s$ moves premises by $\rho s$ and consequents by $s$.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaledPremises {
    /// The FIS.
    pub fis: Fis,
    /// $\rho$, the premise-to-consequent rate ratio.
    pub premise_ratio: f64,
}

impl ValueApproximator for ScaledPremises {
    fn n_params(&self) -> usize {
        self.fis.n_params()
    }
    fn value_grad(&mut self, x: &[f64], grad: &mut [f64]) -> Result<f64, LearnerError> {
        Ok(self.fis.eval_grad(x, grad)?)
    }
    fn step(&mut self, scale: f64, direction: &[f64], tuned: Tuned) -> Result<(), LearnerError> {
        let premise = premise_step(tuned, self.premise_ratio, scale);
        Ok(self.fis.apply_split_step(premise, scale, direction)?)
    }
    fn value(&mut self, x: &[f64]) -> Result<f64, LearnerError> {
        Ok(self.fis.eval(x)?)
    }
}

/// The saved form of an [`Agent`]: spec, parameters, episode count and noise-stream position.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AgentState {
    /// What the agent was built from.
    pub spec: AgentSpec,
    /// The critic FIS.
    pub critic: Fis,
    /// One actor FIS per action component.
    pub actors: Vec<Fis>,
    /// Episodes begun so far (the schedules' index).
    pub episodes: usize,
    /// Seed of the noise stream.
    pub noise_seed: u64,
    /// Position in the noise stream (ChaCha8 word position, as decimal text).
    pub noise_word_pos: String,
}

/// A fuzzy actor–critic agent for box spaces. See the module documentation.
#[derive(Debug, Clone)]
pub struct Agent {
    spec: AgentSpec,
    /// $1 / (\text{high} - \text{low})$ per observation component, times $2c$.
    obs_gain: Vec<f64>,
    /// Algorithm 1 over the normalised inputs: the critic, one actor per action component,
    /// the rates and the noise stream.
    learner: ActorCritic<ScaledPremises>,
    /// Scratch: the last observation normalised (the learner keeps its own copy of
    /// $\mathbf s_t$).
    x: Vec<f64>,
    /// The explored action clipped to the bounds.
    action: Vec<f64>,
}

fn check_ranges(
    what: &'static str,
    low: &[f64],
    high: &[f64],
    hint: &'static str,
) -> Result<(), AgentError> {
    if low.len() != high.len() {
        return Err(AgentError::Length {
            field: if what == "observation" {
                "obs_high"
            } else {
                "act_high"
            },
            expected: low.len(),
            found: high.len(),
        });
    }
    if low.is_empty() {
        return Err(AgentError::Length {
            field: if what == "observation" {
                "obs_low"
            } else {
                "act_low"
            },
            expected: 1,
            found: 0,
        });
    }
    for (index, (&lo, &hi)) in low.iter().zip(high).enumerate() {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(AgentError::BadRange {
                what,
                index,
                low: lo,
                high: hi,
                hint,
            });
        }
    }
    Ok(())
}

fn positive(field: &'static str, value: f64) -> Result<(), AgentError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(AgentError::Setting {
            field,
            value,
            expected: "must be finite and > 0",
        })
    }
}

fn check_finite(field: &'static str, v: &[f64]) -> Result<(), AgentError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(AgentError::NonFinite {
            field,
            index,
            value: v[index],
        }),
        None => Ok(()),
    }
}

/// $h^n$ as text, exact when it fits a `u128`.
fn rule_count_text(n: usize, h: usize) -> String {
    let mut c: u128 = 1;
    for _ in 0..n {
        match c.checked_mul(h as u128) {
            Some(v) => c = v,
            None => {
                return format!(
                    "{:.3e}",
                    math::powi(h as f64, i32::try_from(n).unwrap_or(i32::MAX))
                )
            }
        }
    }
    c.to_string()
}

impl AgentSpec {
    /// Check the spec and return the noise scale per action component.
    fn check(&self) -> Result<Vec<f64>, AgentError> {
        check_ranges(
            "observation",
            &self.obs_low,
            &self.obs_high,
            " (give explicit observation ranges for unbounded components)",
        )?;
        check_ranges("action", &self.act_low, &self.act_high, "")?;
        let c = &self.config;
        let n = self.obs_low.len();
        if c.n_mfs == 0 {
            return Err(AgentError::Setting {
                field: "n_mfs",
                value: 0.0,
                expected: "must be >= 1",
            });
        }
        match crate::fis::rule_count(n, c.n_mfs) {
            Ok(_) => {}
            Err(FisError::TooManyRules { .. }) => {
                return Err(AgentError::TooManyRules {
                    n_inputs: n,
                    n_mfs: c.n_mfs,
                    count: rule_count_text(n, c.n_mfs),
                })
            }
            Err(e) => return Err(LearnerError::from(e).into()),
        }
        positive("input_scale", c.input_scale)?;
        positive("reward_scale", c.reward_scale)?;
        if !(c.premise_ratio.is_finite() && c.premise_ratio >= 0.0) {
            return Err(AgentError::Setting {
                field: "premise_ratio",
                value: c.premise_ratio,
                expected: "must be finite and >= 0",
            });
        }
        if let Some([lo, _]) = c.learner.action_clip {
            return Err(AgentError::Setting {
                field: "action_clip",
                value: lo,
                expected: "must be unset: the agent clips actions to the action space itself",
            });
        }
        c.learner.clone().check()?;
        let half: Vec<f64> = self
            .act_low
            .iter()
            .zip(&self.act_high)
            .map(|(lo, hi)| 0.5 * (hi - lo))
            .collect();
        match &c.noise_scale {
            None => Ok(half),
            Some(v) => {
                if v.len() != half.len() {
                    return Err(AgentError::Length {
                        field: "noise_scale",
                        expected: half.len(),
                        found: v.len(),
                    });
                }
                for &s in v {
                    positive("noise_scale", s)?;
                }
                Ok(v.clone())
            }
        }
    }
}

impl Agent {
    /// A fresh agent: critic consequents 0, each actor's consequents at the middle of its
    /// action range, noise stream seeded with `noise_seed`.
    pub fn new(spec: AgentSpec, noise_seed: u64) -> Result<Self, AgentError> {
        spec.check()?;
        let c = spec.config.input_scale;
        let grid: Vec<(f64, f64)> = vec![(-c, c); spec.obs_low.len()];
        let critic = Fis::grid(&grid, spec.config.n_mfs, 0.0).map_err(LearnerError::from)?;
        let actors = spec
            .act_low
            .iter()
            .zip(&spec.act_high)
            .map(|(lo, hi)| Fis::grid(&grid, spec.config.n_mfs, 0.5 * (lo + hi)))
            .collect::<Result<Vec<_>, _>>()
            .map_err(LearnerError::from)?;
        Self::assemble(spec, critic, actors, 0, noise_seed, 0)
    }

    fn assemble(
        spec: AgentSpec,
        critic: Fis,
        actors: Vec<Fis>,
        episodes: usize,
        noise_seed: u64,
        word_pos: u128,
    ) -> Result<Self, AgentError> {
        let noise_scale = spec.check()?;
        let n = spec.obs_low.len();
        let m = spec.act_low.len();
        if actors.len() != m {
            return Err(AgentError::State(format!(
                "{} actors for {m} action components",
                actors.len()
            )));
        }
        for (name, f) in
            std::iter::once(("critic", &critic)).chain(actors.iter().map(|a| ("actor", a)))
        {
            if f.n_inputs() != n {
                return Err(AgentError::State(format!(
                    "{name} has {} inputs, the observation has {n} components",
                    f.n_inputs()
                )));
            }
            if f.n_mfs() != spec.config.n_mfs {
                return Err(AgentError::State(format!(
                    "{name} has {} membership functions per input, the config says n_mfs = {}",
                    f.n_mfs(),
                    spec.config.n_mfs
                )));
            }
        }
        let c = spec.config.input_scale;
        let obs_gain = spec
            .obs_low
            .iter()
            .zip(&spec.obs_high)
            .map(|(lo, hi)| 2.0 * c / (hi - lo))
            .collect();
        let learner = ActorCritic::assemble(
            spec.algorithm,
            spec.config.learner.clone(),
            actors,
            ScaledPremises {
                fis: critic,
                premise_ratio: spec.config.premise_ratio,
            },
            Exploration {
                noise_seed,
                word_pos,
                episodes,
                noise_scale,
                actor_premise_ratio: spec.config.premise_ratio,
            },
        )?;
        Ok(Agent {
            spec,
            obs_gain,
            learner,
            x: vec![0.0; n],
            action: vec![0.0; m],
        })
    }

    /// Rebuild an agent from its saved state (checked as in [`Agent::new`]).
    pub fn from_state(state: AgentState) -> Result<Self, AgentError> {
        let pos: u128 = state.noise_word_pos.parse().map_err(|_| {
            AgentError::State(format!(
                "noise_word_pos = {:?} is not a whole number",
                state.noise_word_pos
            ))
        })?;
        Self::assemble(
            state.spec,
            state.critic,
            state.actors,
            state.episodes,
            state.noise_seed,
            pos,
        )
    }

    /// The saved form: spec, parameters, episode count, noise-stream position. Restoring it
    /// with [`Agent::from_state`] gives an agent that continues exactly as this one would.
    pub fn state(&self) -> AgentState {
        AgentState {
            spec: self.spec.clone(),
            critic: self.learner.critic.approx.fis.clone(),
            actors: self.learner.actors().to_vec(),
            episodes: self.learner.episodes(),
            noise_seed: self.learner.noise_seed(),
            noise_word_pos: self.learner.noise_word_pos().to_string(),
        }
    }

    /// The spec the agent was built from.
    pub fn spec(&self) -> &AgentSpec {
        &self.spec
    }
    /// Number of observation components.
    pub fn n_obs(&self) -> usize {
        self.obs_gain.len()
    }
    /// Number of action components.
    pub fn n_actions(&self) -> usize {
        self.learner.n_actions()
    }
    /// The critic FIS (over normalised inputs).
    pub fn critic(&self) -> &Fis {
        &self.learner.critic.approx.fis
    }
    /// The actor FIS, one per action component (over normalised inputs).
    pub fn actors(&self) -> &[Fis] {
        self.learner.actors()
    }
    /// Replace the critic's and the actors' parameters (e.g. to restore a snapshot); same shapes
    /// required. On error nothing changes.
    pub fn set_fis(&mut self, critic: &Fis, actors: &[Fis]) -> Result<(), AgentError> {
        if actors.len() != self.n_actions() {
            return Err(AgentError::Length {
                field: "actors",
                expected: self.n_actions(),
                found: actors.len(),
            });
        }
        let same = |a: &Fis, b: &Fis| a.n_inputs() == b.n_inputs() && a.n_mfs() == b.n_mfs();
        if !same(critic, self.critic())
            || actors.iter().zip(self.actors()).any(|(a, b)| !same(a, b))
        {
            return Err(AgentError::State(
                "replacement FIS must have the agent's inputs and MFs".into(),
            ));
        }
        self.learner.critic.approx.fis = critic.clone();
        self.learner.actors_mut().clone_from_slice(actors);
        Ok(())
    }
    /// `fis` (one of the agent's, over normalised inputs) re-expressed over raw observations:
    /// the input map is affine per component, $x_i = g_i (o_i - \text{low}_i) - c$, so a
    /// Gaussian MF with mean $m$ and width $\sigma$ in $x$ is the one with mean
    /// $(m + c)/g_i + \text{low}_i$ and width $\sigma / g_i$ in $o$, and the FIS output is the
    /// same function of the observation (up to rounding).
    pub fn in_obs_units(&self, fis: &Fis) -> Result<Fis, AgentError> {
        let (n, h) = (fis.n_inputs(), fis.n_mfs());
        if n != self.n_obs() {
            return Err(AgentError::Length {
                field: "FIS inputs",
                expected: self.n_obs(),
                found: n,
            });
        }
        let c = self.spec.config.input_scale;
        let mut means = fis.means().to_vec();
        let mut sigmas = fis.sigmas().to_vec();
        for i in 0..n {
            let g = self.obs_gain[i];
            for j in i * h..(i + 1) * h {
                means[j] = (means[j] + c) / g + self.spec.obs_low[i];
                sigmas[j] /= g;
            }
        }
        let mut out = Fis::new(n, h, means, sigmas, fis.consequents().to_vec())
            .map_err(LearnerError::from)?;
        out.set_sigma_floor(
            fis.sigma_floor() / self.obs_gain.iter().fold(0.0, |a: f64, g| a.max(*g)),
        )
        .map_err(LearnerError::from)?;
        Ok(out)
    }

    /// Episodes begun so far.
    pub fn episodes(&self) -> usize {
        self.learner.episodes()
    }
    /// The rates in force for the current episode.
    pub fn rates(&self) -> Rates {
        self.learner.rates()
    }
    /// Seed of the noise stream.
    pub fn noise_seed(&self) -> u64 {
        self.learner.noise_seed()
    }
    /// Restart the noise stream from `seed`.
    pub fn reseed(&mut self, seed: u64) {
        self.learner.reseed(seed)
    }

    /// Start an episode: rates and exploration from the schedules at the current episode
    /// index, which then advances; the critic's trace is forgotten.
    pub fn begin_episode(&mut self) {
        self.learner.begin_episode()
    }

    /// Map an observation into the normalised input space: `out` = `x` of the module docs.
    fn normalise(
        spec: &AgentSpec,
        obs_gain: &[f64],
        field: &'static str,
        obs: &[f64],
        out: &mut [f64],
    ) -> Result<(), AgentError> {
        if obs.len() != obs_gain.len() {
            return Err(AgentError::Length {
                field,
                expected: obs_gain.len(),
                found: obs.len(),
            });
        }
        check_finite(field, obs)?;
        let c = spec.config.input_scale;
        for i in 0..obs.len() {
            out[i] = (obs[i] - spec.obs_low[i]) * obs_gain[i] - c;
        }
        Ok(())
    }

    /// The explored action at `obs`, clipped to the action bounds (what to send to the
    /// environment). Must be followed by [`Agent::learn`] for this transition; the unclipped
    /// explored action is [`Agent::explored`].
    pub fn act(&mut self, obs: &[f64]) -> Result<&[f64], AgentError> {
        Self::normalise(&self.spec, &self.obs_gain, "observation", obs, &mut self.x)?;
        let u_c = self.learner.act(&self.x)?;
        for d in 0..u_c.len() {
            self.action[d] = u_c[d].clamp(self.spec.act_low[d], self.spec.act_high[d]);
        }
        Ok(&self.action)
    }

    /// The unclipped explored action $u_c$ of the last [`Agent::act`].
    pub fn explored(&self) -> &[f64] {
        self.learner.explored()
    }
    /// The noise-free actor outputs $u$ of the last [`Agent::act`].
    pub fn actor_outputs(&self) -> &[f64] {
        self.learner.actor_outputs()
    }

    /// Learn from the transition that followed the last [`Agent::act`]: reward `reward`
    /// (scaled here), next observation `next_obs`, and whether the episode `terminated`
    /// (no bootstrap). A truncated episode is *not* terminated. Returns the critic step.
    /// A bad reward or next observation is refused before the action is used up.
    pub fn learn(
        &mut self,
        reward: f64,
        next_obs: &[f64],
        terminated: bool,
    ) -> Result<CriticStep, AgentError> {
        if !self.learner.pending() {
            return Err(LearnerError::NoAction.into());
        }
        if !reward.is_finite() {
            return Err(AgentError::NonFinite {
                field: "reward",
                index: 0,
                value: reward,
            });
        }
        Self::normalise(
            &self.spec,
            &self.obs_gain,
            "next observation",
            next_obs,
            &mut self.x,
        )?;
        Ok(self
            .learner
            .learn(reward * self.spec.config.reward_scale, &self.x, terminated)?)
    }

    /// The noise-free action at `obs`, clipped to the bounds, written into `out`. Touches
    /// neither the noise stream nor the parameters, and may come between `act` and `learn`.
    pub fn predict(&mut self, obs: &[f64], out: &mut [f64]) -> Result<(), AgentError> {
        if out.len() != self.n_actions() {
            return Err(AgentError::Length {
                field: "action",
                expected: self.n_actions(),
                found: out.len(),
            });
        }
        Self::normalise(&self.spec, &self.obs_gain, "observation", obs, &mut self.x)?;
        self.learner.predict(&self.x, out)?;
        for d in 0..out.len() {
            out[d] = out[d].clamp(self.spec.act_low[d], self.spec.act_high[d]);
        }
        Ok(())
    }

    /// The critic's value $V(\mathbf s)$ at `obs` (in scaled-reward units).
    pub fn value(&mut self, obs: &[f64]) -> Result<f64, AgentError> {
        Self::normalise(&self.spec, &self.obs_gain, "observation", obs, &mut self.x)?;
        Ok(self
            .learner
            .critic
            .approx
            .fis
            .eval(&self.x)
            .map_err(LearnerError::from)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(n_obs: usize, n_act: usize) -> AgentSpec {
        AgentSpec {
            algorithm: Algorithm::Rgfacl,
            obs_low: vec![-2.0; n_obs],
            obs_high: vec![2.0; n_obs],
            act_low: vec![-1.0; n_act],
            act_high: vec![1.0; n_act],
            config: AgentConfig::default(),
        }
    }

    #[test]
    fn learner_keys_left_out_are_the_agents_defaults() {
        let d = AgentConfig::default();
        let c: AgentConfig =
            serde_json::from_str(r#"{"learner": {"gamma": 0.9, "alpha": {"value": 0.3}}}"#)
                .unwrap();
        assert_eq!(c.learner.gamma, 0.9);
        assert_eq!(c.learner.alpha, Schedule::constant(0.3));
        assert_eq!(
            (c.learner.beta, c.learner.sigma_n),
            (d.learner.beta, d.learner.sigma_n)
        );
        assert_eq!(c.n_mfs, d.n_mfs);
        // A learner outside an agent keeps the game's defaults.
        let l: LearnerConfig = serde_json::from_str(r#"{"gamma": 0.9}"#).unwrap();
        assert_eq!(l.alpha, LearnerConfig::default().alpha);
        let e = serde_json::from_str::<AgentConfig>(r#"{"learner": {"alpha": {"start": 1}}}"#)
            .unwrap_err()
            .to_string();
        assert!(e.contains("alpha") && e.contains("start"), "{e}");
    }

    #[test]
    fn predict_and_value_between_act_and_learn_change_nothing() {
        let run = |peek: bool| {
            let mut a = Agent::new(spec(2, 2), 5).unwrap();
            a.begin_episode();
            a.act(&[0.3, -0.4]).unwrap();
            if peek {
                let mut out = [0.0; 2];
                a.predict(&[1.7, 1.1], &mut out).unwrap();
                a.value(&[-1.2, 0.9]).unwrap();
                assert!(a.predict(&[f64::NAN, 0.0], &mut out).is_err());
            }
            a.learn(0.5, &[0.2, -0.3], false).unwrap();
            a.state()
        };
        assert_eq!(run(true), run(false));
    }

    #[test]
    fn too_many_rules_names_n_h_and_the_count() {
        let mut s = spec(12, 1);
        s.config.n_mfs = 9;
        let e = Agent::new(s, 0).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("9^12 = 282429536481"), "{msg}");
    }

    #[test]
    fn bad_ranges_and_settings_are_rejected() {
        let mut s = spec(2, 1);
        s.obs_high[1] = f64::INFINITY;
        let msg = Agent::new(s, 0).unwrap_err().to_string();
        assert!(
            msg.contains("observation range 1") && msg.contains("explicit"),
            "{msg}"
        );
        let mut s = spec(2, 1);
        s.obs_high.pop();
        assert!(matches!(
            Agent::new(s, 0),
            Err(AgentError::Length {
                field: "obs_high",
                expected: 2,
                found: 1
            })
        ));
        let mut s = spec(2, 1);
        s.act_low[0] = 1.0;
        assert!(Agent::new(s, 0)
            .unwrap_err()
            .to_string()
            .contains("action range 0"));
        let mut s = spec(2, 1);
        s.config.learner.action_clip = Some([-1.0, 1.0]);
        assert!(Agent::new(s, 0)
            .unwrap_err()
            .to_string()
            .contains("action_clip"));
        let mut s = spec(2, 2);
        s.config.noise_scale = Some(vec![1.0]);
        assert!(Agent::new(s, 0)
            .unwrap_err()
            .to_string()
            .contains("noise_scale"));
        let mut s = spec(1, 1);
        s.config.reward_scale = 0.0;
        assert!(Agent::new(s, 0)
            .unwrap_err()
            .to_string()
            .contains("reward_scale"));
    }

    #[test]
    fn nan_observation_and_learn_without_act_are_errors() {
        let mut a = Agent::new(spec(2, 1), 0).unwrap();
        a.begin_episode();
        assert_eq!(
            a.learn(0.0, &[0.0, 0.0], false),
            Err(AgentError::Learner(LearnerError::NoAction))
        );
        let e = a.act(&[0.0, f64::NAN]).unwrap_err();
        assert!(e.to_string().starts_with("observation[1] = NaN"), "{e}");
        assert!(a
            .act(&[0.0])
            .unwrap_err()
            .to_string()
            .contains("length 1, expected 2"));
    }

    #[test]
    fn env_action_is_clipped_but_update_sees_the_explored_action() {
        let mut s = spec(1, 2);
        s.config.learner.sigma_n = Schedule::constant(5.0);
        let mut a = Agent::new(s, 3).unwrap();
        a.begin_episode();
        let mut clipped = 0;
        for _ in 0..50 {
            let act = a.act(&[0.5]).unwrap().to_vec();
            for d in 0..2 {
                assert!((-1.0..=1.0).contains(&act[d]));
                assert_eq!(act[d], a.explored()[d].clamp(-1.0, 1.0));
                if a.explored()[d].abs() > 1.0 {
                    clipped += 1;
                }
            }
            a.learn(0.0, &[0.5], false).unwrap();
        }
        assert!(clipped > 10, "{clipped}");
    }

    #[test]
    fn truncation_bootstraps_termination_does_not() {
        let mut s = spec(1, 1);
        s.config.learner.gamma = 0.5;
        let mut a = Agent::new(s, 1).unwrap();
        let mut critic = a.critic().clone();
        critic
            .set_consequents(&vec![2.0; critic.n_rules()])
            .unwrap();
        let actors = a.actors().to_vec();
        a.set_fis(&critic, &actors).unwrap();
        let b = a.clone();
        a.begin_episode();
        a.act(&[0.0]).unwrap();
        let cont = a.learn(1.0, &[0.0], false).unwrap();
        // r + gamma * V(s') - V(s) = 1 + 0.5 * 2 - 2
        assert!((cont.td_error - 0.0).abs() < 1e-12, "{cont:?}");
        let mut a = b;
        a.begin_episode();
        a.act(&[0.0]).unwrap();
        let end = a.learn(1.0, &[0.0], true).unwrap();
        assert!((end.td_error - (1.0 - 2.0)).abs() < 1e-12, "{end:?}");
    }

    #[test]
    fn reward_scale_scales_the_td_error() {
        let mut s = spec(1, 1);
        s.config.reward_scale = 0.25;
        let mut a = Agent::new(s, 1).unwrap();
        a.begin_episode();
        a.act(&[0.0]).unwrap();
        let step = a.learn(-8.0, &[0.0], true).unwrap();
        assert_eq!(step.td_error, -2.0);
    }

    #[test]
    fn premise_ratio_zero_freezes_premises() {
        let mut s = spec(2, 1);
        s.config.premise_ratio = 0.0;
        let mut a = Agent::new(s, 5).unwrap();
        let before = (a.critic().clone(), a.actors()[0].clone());
        a.begin_episode();
        for k in 0..20 {
            let o = [0.1 * k as f64 - 1.0, 0.3];
            a.act(&o).unwrap();
            a.learn(1.0 + k as f64, &[0.2, -0.1], false).unwrap();
        }
        let (c0, a0) = before;
        let h = 2 * 2 * a.spec().config.n_mfs;
        assert_eq!(&a.critic().params()[..h], &c0.params()[..h]);
        assert_eq!(&a.actors()[0].params()[..h], &a0.params()[..h]);
        assert_ne!(a.critic().consequents(), c0.consequents());
        assert_ne!(a.actors()[0].consequents(), a0.consequents());
    }

    #[test]
    fn fis_in_obs_units_is_the_same_function() {
        let mut s = spec(2, 1);
        s.obs_low = vec![-3.0, 0.0];
        s.obs_high = vec![1.0, 10.0];
        s.config.input_scale = 4.0;
        let mut a = Agent::new(s, 2).unwrap();
        a.begin_episode();
        for k in 0..30 {
            let o = [-3.0 + 0.13 * k as f64, 0.3 * k as f64];
            a.act(&o).unwrap();
            a.learn(o[0] - o[1], &[o[0] + 0.1, o[1] - 0.2], false)
                .unwrap();
        }
        let mut actor = a.in_obs_units(&a.actors()[0].clone()).unwrap();
        let mut critic = a.in_obs_units(&a.critic().clone()).unwrap();
        let mut out = [0.0];
        for o in [[-2.5, 1.0], [0.7, 9.0], [-1.0, 4.2]] {
            a.predict(&o, &mut out).unwrap();
            let z = actor.eval(&o).unwrap().clamp(-1.0, 1.0);
            assert!((z - out[0]).abs() < 1e-9, "{z} vs {}", out[0]);
            let v = a.value(&o).unwrap();
            assert!((critic.eval(&o).unwrap() - v).abs() < 1e-9);
        }
    }

    #[test]
    fn state_round_trip_continues_identically() {
        let mut a = Agent::new(spec(2, 2), 9).unwrap();
        a.begin_episode();
        for k in 0..7 {
            a.act(&[0.1 * k as f64, -0.2]).unwrap();
            a.learn(-1.0, &[0.1 * k as f64 + 0.05, -0.1], false)
                .unwrap();
        }
        let mut b = Agent::from_state(a.state()).unwrap();
        for k in 0..5 {
            let x = a.act(&[0.3, 0.1 * k as f64]).unwrap().to_vec();
            let y = b.act(&[0.3, 0.1 * k as f64]).unwrap().to_vec();
            assert_eq!(x, y);
            a.learn(0.5, &[0.2, 0.0], false).unwrap();
            b.learn(0.5, &[0.2, 0.0], false).unwrap();
        }
        assert_eq!(a.state(), b.state());
        // A state whose FIS do not fit its spec is refused.
        let mut bad = a.state();
        bad.spec.config.n_mfs = 5;
        let e = Agent::from_state(bad).unwrap_err().to_string();
        assert!(
            e.contains("membership functions") && e.contains("n_mfs = 5"),
            "{e}"
        );
    }
}
