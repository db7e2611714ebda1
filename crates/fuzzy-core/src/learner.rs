//! The fuzzy actor–critic learners: RGFACL (Algorithm 1), QLFIS and FACL.
//!
//! The three share everything but two choices (the paper's Table 1), so the mathematics lives
//! once, here:
//!
//! **TD error** (Eq. 34; Eq. 19 for QLFIS, whose FIS takes the state only):
//! $$ \Delta_t = r_t + \gamma V_t(\mathbf s_{t+1}) - V_t(\mathbf s_t) \tag{34} $$
//! with $V_t(\mathbf s_{t+1}) := 0$ on a terminal transition (capture), which then bootstraps
//! nothing.
//!
//! **Critic, residual gradient** (RGFACL; Eqs. 36–38, component-wise Eqs. 79–81):
//! $$ \psi^C_{t+1} = \psi^C_t - \alpha\thinspace\Delta_t\left[\gamma\frac{\partial V_t(\mathbf s_{t+1})}{\partial\psi^C_t} -
//!    \frac{\partial V_t(\mathbf s_t)}{\partial\psi^C_t}\right] \tag{38} $$
//!
//! **Critic, direct gradient** (QLFIS Eq. 18, FACL; Eq. 7): the same with the
//! $\partial V_t(\mathbf s_{t+1})/\partial\psi$ term set to zero,
//! $\psi^C_{t+1} = \psi^C_t + \alpha\thinspace\Delta_t\thinspace\partial V_t(\mathbf s_t)/\partial\psi^C_t$, optionally
//! with an eligibility trace $e_t = \gamma\lambda e_{t-1} + \partial V_t(\mathbf s_t)/\partial\psi$.
//!
//! **Actor** (Eq. 82, component-wise Eqs. 86–88; Eq. 23 for QLFIS), with
//! $u_c = u_t + \mathcal N(0, \sigma_n)$:
//! $$ \psi^A_{t+1} = \psi^A_t + \beta\thinspace\Delta_t\thinspace\frac{\partial u_t}{\partial\psi^A_t}\left[\frac{u_c - u_t}{\sigma_n}\right] \tag{82} $$
//!
//! **What is tuned**: means, widths and consequents (RGFACL, QLFIS) or consequents only (FACL).
//!
//! The order of one step is Algorithm 1's: actor output at $\mathbf s_t$ (step 6), critic at
//! $\mathbf s_t$ (7), act and observe (8), critic at $\mathbf s_{t+1}$ (9), $\Delta_t$ (10), critic
//! update (11), actor update with the same $\Delta_t$ (12). Both gradients are taken at the
//! parameters before either update.

use crate::math;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::approx::ValueApproximator;
use crate::error::LearnerError;
use crate::fis::{Fis, Tuned};
use crate::hyperparams::{
    ActorRule, Algorithm, CheckedLearnerConfig, CriticGradient, LearnerConfig,
};

/// A critic: a value approximator and the rule that updates it. Written against
/// [`ValueApproximator`], so a FIS, a linear function or anything else differentiable plugs in.
#[derive(Debug, Clone)]
pub struct Critic<C> {
    /// The value approximator $V_\psi$.
    pub approx: C,
    gradient: CriticGradient,
    tuned: Tuned,
    gamma: f64,
    lambda: f64,
    g_now: Vec<f64>,
    g_next: Vec<f64>,
    trace: Vec<f64>,
}

/// What one critic update saw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticStep {
    /// $\Delta_t$ (Eq. 34).
    pub td_error: f64,
    /// $V_t(\mathbf s_t)$ before the update.
    pub value: f64,
}

impl<C: ValueApproximator> Critic<C> {
    /// A critic following `gradient`, tuning `tuned`, with discount `gamma` and trace decay
    /// `lambda` (direct gradient only; 0 for none).
    pub fn new(
        approx: C,
        gradient: CriticGradient,
        tuned: Tuned,
        gamma: f64,
        lambda: f64,
    ) -> Result<Self, LearnerError> {
        if !(0.0..1.0).contains(&gamma) {
            return Err(LearnerError::Hyper {
                field: "gamma",
                value: gamma,
                expected: "must be in [0, 1)",
            });
        }
        if !(0.0..=1.0).contains(&lambda) {
            return Err(LearnerError::Hyper {
                field: "trace_lambda",
                value: lambda,
                expected: "must be in [0, 1]",
            });
        }
        let p = approx.n_params();
        Ok(Critic {
            approx,
            gradient,
            tuned,
            gamma,
            lambda,
            g_now: vec![0.0; p],
            g_next: vec![0.0; p],
            trace: vec![0.0; p],
        })
    }

    /// Forget the eligibility trace (call at the start of each episode).
    pub fn reset_trace(&mut self) {
        self.trace.fill(0.0);
    }

    /// The gradient of $V(\mathbf s_t)$ from the last [`Critic::update`] (before the update).
    pub fn last_grad_now(&self) -> &[f64] {
        &self.g_now
    }

    /// One update on the transition $(\mathbf s_t, r_t, \mathbf s_{t+1})$ with learning rate
    /// `alpha`. `terminal` means $\mathbf s_{t+1}$ ends the episode (no bootstrap).
    pub fn update(
        &mut self,
        s: &[f64],
        r: f64,
        s_next: &[f64],
        terminal: bool,
        alpha: f64,
    ) -> Result<CriticStep, LearnerError> {
        let (v, v_next) = match (terminal, self.gradient) {
            (true, _) => (self.approx.value_grad(s, &mut self.g_now)?, 0.0),
            // Both gradients at once (the same results as two calls, s first).
            (false, CriticGradient::Residual) => {
                self.approx
                    .value_grad_pair(s, s_next, &mut self.g_now, &mut self.g_next)?
            }
            (false, CriticGradient::Direct) => {
                let v = self.approx.value_grad(s, &mut self.g_now)?;
                (v, self.approx.value(s_next)?)
            }
        };
        let td = r + self.gamma * v_next - v;
        if !td.is_finite() {
            return Err(LearnerError::Diverged {
                what: "TD error",
                value: td,
            });
        }
        // Step psi += alpha * td * dir, with dir = -dDelta/dpsi for the residual gradient
        // (Eq. 38) and dir = dV(s_t)/dpsi (or its trace) for the direct gradient (Eq. 7).
        match self.gradient {
            CriticGradient::Residual => {
                // Reuse g_next as the direction so g_now stays available to callers.
                if terminal {
                    self.g_next.copy_from_slice(&self.g_now);
                } else {
                    let gamma = self.gamma;
                    for (d, g) in self.g_next.iter_mut().zip(&self.g_now) {
                        *d = g - gamma * *d;
                    }
                }
                self.approx.step(alpha * td, &self.g_next, self.tuned)?;
            }
            CriticGradient::Direct if self.lambda > 0.0 => {
                let decay = self.gamma * self.lambda;
                for (e, g) in self.trace.iter_mut().zip(&self.g_now) {
                    *e = decay * *e + g;
                }
                self.approx.step(alpha * td, &self.trace, self.tuned)?;
                if terminal {
                    self.trace.fill(0.0);
                }
            }
            CriticGradient::Direct => {
                self.approx.step(alpha * td, &self.g_now, self.tuned)?;
            }
        }
        Ok(CriticStep {
            td_error: td,
            value: v,
        })
    }
}

/// The factor an actor's gradient $\partial u_t/\partial\psi^A$ is multiplied by in one actor
/// update: $\beta\thinspace\Delta_t\thinspace(u_c - u_t)/\sigma_n$ (Eq. 82) for [`ActorRule::Gradient`], or
/// $\beta\thinspace\mathrm{sign}(\Delta_t (u_c - u_t))$ for [`ActorRule::Sign`]. `explore` is
/// $u_c - u_t$. Every actor update in this crate goes through here.
pub fn actor_scale(rule: ActorRule, beta: f64, td_error: f64, explore: f64, sigma_n: f64) -> f64 {
    match rule {
        ActorRule::Gradient => beta * td_error * explore / sigma_n,
        ActorRule::Sign => {
            let p = td_error * explore;
            if p == 0.0 {
                0.0
            } else {
                beta * p.signum()
            }
        }
    }
}

/// The action an actor chose: its noise-free output and the executed, explored one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Action {
    /// $u_t$, the actor's output.
    pub u: f64,
    /// $u_c = u_t + \mathcal N(0, \sigma_n)$ (clipped if the config says so): the one to execute.
    pub u_c: f64,
}

/// Per-episode learning rates and exploration, from the schedules.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    /// critic rate $\alpha$
    pub alpha: f64,
    /// actor rate $\beta$
    pub beta: f64,
    /// exploration $\sigma_n$
    pub sigma_n: f64,
}

/// A fuzzy actor–critic learner: RGFACL, QLFIS or FACL depending on its [`Algorithm`].
///
/// ```
/// use fuzzy_core::{learner::ActorCritic, Algorithm, Fis, LearnerConfig};
/// let actor = Fis::grid(&[(-1.0, 1.0)], 3, 0.0).unwrap();
/// let critic = actor.clone();
/// let mut ac = ActorCritic::new(Algorithm::Rgfacl, LearnerConfig::default(), actor, critic, 7).unwrap();
/// ac.begin_episode(0);
/// let s = [0.3];
/// let a = ac.act(&s).unwrap();
/// let s_next = [0.3 - 0.1 * a.u_c];
/// ac.learn(&s, a, 1.0, &s_next, false).unwrap();
/// ```
#[derive(Debug, Clone)]
pub struct ActorCritic<C = Fis> {
    algorithm: Algorithm,
    config: CheckedLearnerConfig,
    /// The actor (fuzzy logic controller).
    pub actor: Fis,
    /// The critic.
    pub critic: Critic<C>,
    g_actor: Vec<f64>,
    rng: ChaCha8Rng,
    rates: Rates,
}

impl<C: ValueApproximator> ActorCritic<C> {
    /// A learner with the given actor and critic. `noise_seed` seeds the exploration noise
    /// (a ChaCha8 stream of its own).
    pub fn new(
        algorithm: Algorithm,
        config: LearnerConfig,
        actor: Fis,
        critic: C,
        noise_seed: u64,
    ) -> Result<Self, LearnerError> {
        let config = config.check()?;
        let critic = Critic::new(
            critic,
            algorithm.critic_gradient(),
            algorithm.tuned(),
            config.gamma,
            config.trace_lambda,
        )?;
        let g_actor = vec![0.0; actor.n_params()];
        let mut ac = ActorCritic {
            algorithm,
            config,
            actor,
            critic,
            g_actor,
            rng: ChaCha8Rng::seed_from_u64(noise_seed),
            rates: Rates {
                alpha: 0.0,
                beta: 0.0,
                sigma_n: 1.0,
            },
        };
        ac.begin_episode(0);
        Ok(ac)
    }

    /// The algorithm.
    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }
    /// The checked configuration.
    pub fn config(&self) -> &LearnerConfig {
        &self.config
    }
    /// The rates in force this episode.
    pub fn rates(&self) -> Rates {
        self.rates
    }

    /// Algorithm 1, step 3: set $\alpha$, $\beta$ and $\sigma_n$ for episode `episode`, and
    /// forget the critic's trace.
    pub fn begin_episode(&mut self, episode: usize) {
        self.rates = Rates {
            alpha: self.config.alpha.at(episode),
            beta: self.config.beta.at(episode),
            sigma_n: self.config.sigma_n.at(episode),
        };
        self.critic.reset_trace();
    }

    /// Algorithm 1, step 6: the actor's output at `s` and the explored action. Must be followed
    /// by [`ActorCritic::learn`] on the same `s` (the actor's gradient is kept from here).
    pub fn act(&mut self, s: &[f64]) -> Result<Action, LearnerError> {
        let u = self.actor.eval_grad(s, &mut self.g_actor)?;
        let noise: f64 = math::standard_normal(&mut self.rng);
        let mut u_c = u + self.rates.sigma_n * noise;
        if let Some([lo, hi]) = self.config.action_clip {
            u_c = u_c.clamp(lo, hi);
        }
        Ok(Action { u, u_c })
    }

    /// The actor's noise-free output (evaluation).
    pub fn greedy(&mut self, s: &[f64]) -> Result<f64, LearnerError> {
        Ok(self.actor.eval(s)?)
    }

    /// Algorithm 1, steps 7 and 9–12: critic at $\mathbf s_t$ and $\mathbf s_{t+1}$, TD error,
    /// critic update, actor update. Returns the critic's step (with $\Delta_t$).
    pub fn learn(
        &mut self,
        s: &[f64],
        action: Action,
        r: f64,
        s_next: &[f64],
        terminal: bool,
    ) -> Result<CriticStep, LearnerError> {
        let step = self
            .critic
            .update(s, r, s_next, terminal, self.rates.alpha)?;
        let scale = actor_scale(
            self.config.actor_rule,
            self.rates.beta,
            step.td_error,
            action.u_c - action.u,
            self.rates.sigma_n,
        );
        self.actor
            .apply_step(scale, &self.g_actor, self.algorithm.tuned())?;
        Ok(step)
    }
}
