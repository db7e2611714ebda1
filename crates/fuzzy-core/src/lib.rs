//! # fuzzy-core
//!
//! Zero-order Takagi–Sugeno fuzzy inference systems with exact gradients ([`fis`]), and the
//! fuzzy actor–critic learners of Awheda & Schwartz (2017): RGFACL, QLFIS and FACL
//! ([`learner`]). Nothing here knows about pursuit or evasion: a learner sees a state vector,
//! chooses an action, receives a reward and a terminal flag.
//!
//! | module | what |
//! | --- | --- |
//! | [`fis`] | the FIS, Eqs. 11–17, and its gradients, Eqs. 39, 61, 77 |
//! | [`approx`] | the differentiable value-approximator trait the critic is written against |
//! | [`baird`] | Baird's counterexample through the critic: direct diverges, residual converges |
//! | [`learner`] | Algorithm 1, once: critic (direct / residual, Eqs. 34–38) and actor (Eq. 82) updates, rates, noise, the act / learn order ([`ActorCritic`]) |
//! | [`hyperparams`] | the learners' settings, checked once |
//! | [`schedule`] | per-episode learning-rate and exploration schedules |
//! | [`agent`] | an actor–critic agent for box observation and action spaces (any control task): an [`ActorCritic`] with observation ranges, action bounds, reward scale |
//! | [`episode`] | the environment and learner traits (implemented by [`ActorCritic`] and [`Agent`]) and the one act / step / learn / evaluate loop (Gymnasium tasks and the pursuit–evasion training both run it) |
#![warn(missing_docs)]
// Index loops mirror the paper's subscripts (i, j, l); iterator chains would hide them.
#![allow(clippy::needless_range_loop)]

pub mod agent;
pub mod approx;
pub mod baird;
pub mod episode;
pub mod error;
pub mod fis;
pub mod fll;
pub mod hyperparams;
pub mod learner;
pub mod schedule;

pub use agent::{Agent, AgentConfig, AgentError, AgentSpec};
pub use error::{FisError, FllError, HyperparamsError, LearnerError, ScheduleError};
pub use fis::{Fis, FisSpec, Tuned};
pub use hyperparams::{ActorRule, Algorithm, CriticGradient, LearnerConfig};
pub use learner::{ActorCritic, Critic};
pub use schedule::Schedule;
