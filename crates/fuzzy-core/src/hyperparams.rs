//! Learner hyperparameters: a serde config with documented defaults, checked once into
//! [`CheckedLearnerConfig`] so a learner never holds an unchecked value.
//!
//! The paper gives none of these values (see `docs/hyperparameters.md`); every default below says
//! where it comes from. The defaults are those picked for the pursuit–evasion games by the
//! sweeps recorded in `docs/hyperparameters.md`.

use serde::{Deserialize, Serialize};

use crate::error::{HyperparamsError, LearnerError};
use crate::fis::Tuned;
use crate::schedule::{Schedule, SchedulePatch};

/// Which gradient the critic follows (the paper's Section 2.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CriticGradient {
    /// Direct (TD) gradient, Eqs. 5–7: only $\partial V(\mathbf s_t)/\partial\psi$.
    Direct,
    /// Residual gradient, Eqs. 8–10 / 36–38: $\partial V(\mathbf s_{t+1})/\partial\psi$ kept.
    Residual,
}

/// How the actor turns the TD error into a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ActorRule {
    /// Eq. 82: $\psi^A \mathrel{+}= \beta\thinspace\Delta_t\thinspace\frac{u_c - u_t}{\sigma_n}\thinspace\partial u_t/\partial\psi^A$.
    Gradient,
    /// $\psi^A \mathrel{+}= \beta\thinspace\mathrm{sign}(\Delta_t (u_c - u_t))\thinspace\partial u_t/\partial\psi^A$,
    /// the form some of the research group's FACL code uses.
    Sign,
}

/// The three learners of the paper, as the two choices of its Table 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Algorithm {
    /// Residual-gradient critic, all parameters tuned (the proposed algorithm).
    Rgfacl,
    /// Direct-gradient critic, all parameters tuned (Eqs. 18–26).
    Qlfis,
    /// Direct-gradient critic, consequents only (premises fixed).
    Facl,
}

impl Algorithm {
    /// All three, in the paper's table order after the classical row.
    pub const ALL: [Algorithm; 3] = [Algorithm::Rgfacl, Algorithm::Qlfis, Algorithm::Facl];

    /// The critic's gradient.
    pub fn critic_gradient(self) -> CriticGradient {
        match self {
            Algorithm::Rgfacl => CriticGradient::Residual,
            Algorithm::Qlfis | Algorithm::Facl => CriticGradient::Direct,
        }
    }

    /// What both FIS tune.
    pub fn tuned(self) -> Tuned {
        match self {
            Algorithm::Rgfacl | Algorithm::Qlfis => Tuned::All,
            Algorithm::Facl => Tuned::Consequents,
        }
    }

    /// Lower-case name, as on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Rgfacl => "rgfacl",
            Algorithm::Qlfis => "qlfis",
            Algorithm::Facl => "facl",
        }
    }
}

impl std::fmt::Display for Algorithm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Algorithm {
    type Err = HyperparamsError;
    fn from_str(s: &str) -> Result<Self, HyperparamsError> {
        match s {
            "rgfacl" => Ok(Algorithm::Rgfacl),
            "qlfis" => Ok(Algorithm::Qlfis),
            "facl" => Ok(Algorithm::Facl),
            other => Err(HyperparamsError::UnknownAlgorithm {
                found: other.to_string(),
            }),
        }
    }
}

/// The largest learning rate `alpha` or `beta` accepted: a step of the normalised-firing
/// gradient larger than 1 overshoots by construction (the defaults are 0.02 and 0.005).
pub const MAX_LEARNING_RATE: f64 = 1.0;
/// The largest exploration noise `sigma_n` accepted (steering limits are below pi/2, so noise
/// beyond this only saturates).
pub const MAX_SIGMA_N: f64 = 100.0;

/// The learning settings the paper leaves out. Every field has a default; in TOML, set any
/// subset under `[learner]`.
///
/// Reading one fills the fields left out from a base: [`LearnerConfig::default`] here, the
/// agent's own defaults inside an [`crate::AgentConfig`]; a schedule given in part keeps the
/// base schedule's other fields when its kind is the base's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LearnerConfig {
    /// Discount factor $\gamma \in [0, 1)$.
    pub gamma: f64,
    /// Critic learning rate $\alpha$ per episode.
    pub alpha: Schedule,
    /// Actor learning rate $\beta$ per episode.
    pub beta: Schedule,
    /// Exploration noise $\sigma_n$ per episode: $u_c = u_t + \mathcal N(0, \sigma_n)$.
    pub sigma_n: Schedule,
    /// If set, the executed action $u_c$ is clipped to `[lo, hi]` (and the clipped value is
    /// what the actor update sees). `None`: the action is used as drawn (the paper's form; the
    /// game still clamps steering to the robot's limit).
    pub action_clip: Option<[f64; 2]>,
    /// Eligibility-trace decay $\lambda$ for direct-gradient critics (the original QLFIS uses
    /// traces; the seed paper's Eqs. 18–26 have none, hence 0). Ignored by the residual critic.
    pub trace_lambda: f64,
    /// The actor's step rule.
    pub actor_rule: ActorRule,
}

impl Default for LearnerConfig {
    /// The defaults picked by the sweeps in `docs/hyperparameters.md` (game 2, RGFACL, scored on
    /// seeded random validation starts, never on the paper's evaluation starts, by the ratio of
    /// the noise-free trained pursuer's capture time to the optimal pursuer's): the discount
    /// 0.6, exploration held at 0.3 rad (within the 0.5 rad steering limit), the rates
    /// decaying by 0.997 per episode.
    fn default() -> Self {
        LearnerConfig {
            gamma: 0.6,
            alpha: Schedule::Exponential {
                start: 0.02,
                decay: 0.997,
                min: 0.0,
                hold: 0,
            },
            beta: Schedule::Exponential {
                start: 0.005,
                decay: 0.997,
                min: 0.0,
                hold: 0,
            },
            sigma_n: Schedule::Constant { value: 0.3 },
            action_clip: None,
            trace_lambda: 0.0,
            actor_rule: ActorRule::Gradient,
        }
    }
}

/// Any subset of a [`LearnerConfig`]'s fields, as a configuration file or JSON gives it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LearnerPatch {
    gamma: Option<f64>,
    alpha: Option<SchedulePatch>,
    beta: Option<SchedulePatch>,
    sigma_n: Option<SchedulePatch>,
    action_clip: Option<[f64; 2]>,
    trace_lambda: Option<f64>,
    actor_rule: Option<ActorRule>,
}

impl LearnerPatch {
    fn apply(self, base: LearnerConfig) -> Result<LearnerConfig, HyperparamsError> {
        let schedule =
            |field: &'static str, patch: Option<SchedulePatch>, base: Schedule| match patch {
                Some(p) => p
                    .apply(base)
                    .map_err(|source| HyperparamsError::Schedule { field, source }),
                None => Ok(base),
            };
        Ok(LearnerConfig {
            gamma: self.gamma.unwrap_or(base.gamma),
            alpha: schedule("alpha", self.alpha, base.alpha)?,
            beta: schedule("beta", self.beta, base.beta)?,
            sigma_n: schedule("sigma_n", self.sigma_n, base.sigma_n)?,
            action_clip: self.action_clip.or(base.action_clip),
            trace_lambda: self.trace_lambda.unwrap_or(base.trace_lambda),
            actor_rule: self.actor_rule.unwrap_or(base.actor_rule),
        })
    }
}

/// Read a [`LearnerConfig`] whose missing fields come from `base`.
pub(crate) fn deserialize_over<'de, D: serde::Deserializer<'de>>(
    d: D,
    base: LearnerConfig,
) -> Result<LearnerConfig, D::Error> {
    LearnerPatch::deserialize(d)?
        .apply(base)
        .map_err(serde::de::Error::custom)
}

impl<'de> Deserialize<'de> for LearnerConfig {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        deserialize_over(d, LearnerConfig::default())
    }
}

/// A [`LearnerConfig`] that passed [`LearnerConfig::check`].
#[derive(Debug, Clone, PartialEq)]
pub struct CheckedLearnerConfig(LearnerConfig);

impl std::ops::Deref for CheckedLearnerConfig {
    type Target = LearnerConfig;
    fn deref(&self) -> &LearnerConfig {
        &self.0
    }
}

impl LearnerConfig {
    /// Check every field, naming the first bad one.
    pub fn check(self) -> Result<CheckedLearnerConfig, LearnerError> {
        if !(self.gamma >= 0.0 && self.gamma < 1.0) {
            return Err(LearnerError::Hyper {
                field: "gamma",
                value: self.gamma,
                expected: "must be in [0, 1)",
            });
        }
        self.alpha.check("alpha", false)?;
        self.alpha
            .check_at_most("alpha", MAX_LEARNING_RATE, "must be at most 1")?;
        self.beta.check("beta", false)?;
        self.beta
            .check_at_most("beta", MAX_LEARNING_RATE, "must be at most 1")?;
        self.sigma_n.check("sigma_n", true)?;
        self.sigma_n
            .check_at_most("sigma_n", MAX_SIGMA_N, "must be at most 100")?;
        if !(0.0..=1.0).contains(&self.trace_lambda) {
            return Err(LearnerError::Hyper {
                field: "trace_lambda",
                value: self.trace_lambda,
                expected: "must be in [0, 1]",
            });
        }
        if let Some([lo, hi]) = self.action_clip {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(LearnerError::Hyper {
                    field: "action_clip",
                    value: if lo.is_finite() { hi } else { lo },
                    expected: "must be [lo, hi], finite, with lo < hi",
                });
            }
        }
        Ok(CheckedLearnerConfig(self))
    }
}
