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
//!
//! **Written once.** [`ActorCritic`] is Algorithm 1's one implementation: the act/learn order,
//! the per-episode rates, the exploration noise stream and both updates. The pursuit–evasion
//! training runs it with one actor, the game's states as they are; [`crate::Agent`] (any
//! box-space task) wraps one with an actor per action component and adds only its observation
//! map, action bounds and reward scale.

pub mod lanes;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rgfacl_math as math;

use crate::approx::ValueApproximator;
use crate::error::{FisError, LearnerError};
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

/// The premise scale of an actor or critic step of consequent scale `scale`, premises moving at
/// `ratio` times the consequents' rate: none when the premises are not tuned, or frozen by a
/// zero ratio (which then leaves the FIS's caches alone). With `ratio` 1 (the paper's learner)
/// [`Fis::apply_split_step`] with this premise scale is [`Fis::apply_step`] with `tuned`.
pub(crate) fn premise_step(tuned: Tuned, ratio: f64, scale: f64) -> Option<f64> {
    match tuned {
        Tuned::All if ratio != 0.0 => Some(ratio * scale),
        _ => None,
    }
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

/// How an [`ActorCritic`] explores and where its noise stream and schedules stand: what
/// [`crate::Agent`] sets beyond the paper's learner (several actors with a noise scale each,
/// actor premises at a fraction of $\beta$) and restores from a saved state.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Exploration {
    /// Seed of the ChaCha8 noise stream.
    pub noise_seed: u64,
    /// Position in that stream (ChaCha8 word position).
    pub word_pos: u128,
    /// Episodes begun so far (the schedules' index).
    pub episodes: usize,
    /// $\nu_d$ per actor: actor $d$ explores with $\sigma_n \nu_d$.
    pub noise_scale: Vec<f64>,
    /// The actors' premise rate as a fraction $\rho$ of $\beta$.
    pub actor_premise_ratio: f64,
}

/// A fuzzy actor–critic learner: RGFACL, QLFIS or FACL depending on its [`Algorithm`]. This is
/// Algorithm 1, written once: the pursuit–evasion games train it as it is (one actor, states in
/// the game's own units, built by [`ActorCritic::new`]), and [`crate::Agent`] wraps one with
/// an actor per action component for box-space tasks. It implements the episode loop's
/// [`crate::episode::Learner`].
///
/// One step is [`ActorCritic::act`] on $\mathbf s_t$ and then [`ActorCritic::learn`] on the
/// transition that followed; the learner keeps $\mathbf s_t$, $u_t$, $u_c$ and the actors'
/// gradients in between. Actor $d$ explores with
/// $u_{c,d} = u_d + \sigma_n \nu_d\thinspace\xi$ ($\xi$ standard normal from the learner's own
/// ChaCha8 stream, drawn actor by actor; $\nu_d = 1$ for the paper's learner), clipped to
/// [`LearnerConfig::action_clip`] if set, and all actors share the critic's $\Delta_t$.
///
/// ```
/// use fuzzy_core::{learner::ActorCritic, Algorithm, Fis, LearnerConfig};
/// let actor = Fis::grid(&[(-1.0, 1.0)], 3, 0.0).unwrap();
/// let critic = actor.clone();
/// let mut ac = ActorCritic::new(Algorithm::Rgfacl, LearnerConfig::default(), actor, critic, 7).unwrap();
/// ac.begin_episode();
/// let s = [0.3];
/// let u_c = ac.act(&s).unwrap()[0];
/// let s_next = [0.3 - 0.1 * u_c];
/// ac.learn(1.0, &s_next, false).unwrap();
/// ```
#[derive(Debug, Clone)]
pub struct ActorCritic<C = Fis> {
    algorithm: Algorithm,
    config: CheckedLearnerConfig,
    actors: Vec<Fis>,
    /// The critic.
    pub critic: Critic<C>,
    noise_scale: Vec<f64>,
    actor_premise_ratio: f64,
    actor_grads: Vec<Vec<f64>>,
    rng: ChaCha8Rng,
    noise_seed: u64,
    episodes: usize,
    rates: Rates,
    s: Vec<f64>,
    u: Vec<f64>,
    u_c: Vec<f64>,
    pending: bool,
}

impl<C: ValueApproximator> ActorCritic<C> {
    /// The paper's learner: one actor, premises at the actor's consequent rate, noise stream
    /// seeded with `noise_seed` (a ChaCha8 stream of its own). No episode is begun yet.
    pub fn new(
        algorithm: Algorithm,
        config: LearnerConfig,
        actor: Fis,
        critic: C,
        noise_seed: u64,
    ) -> Result<Self, LearnerError> {
        Self::assemble(
            algorithm,
            config,
            vec![actor],
            critic,
            Exploration {
                noise_seed,
                word_pos: 0,
                episodes: 0,
                noise_scale: vec![1.0],
                actor_premise_ratio: 1.0,
            },
        )
    }

    /// A learner with any number of actors (at least one, all over the same inputs, one noise
    /// scale each: the caller checks).
    pub(crate) fn assemble(
        algorithm: Algorithm,
        config: LearnerConfig,
        actors: Vec<Fis>,
        critic: C,
        e: Exploration,
    ) -> Result<Self, LearnerError> {
        let config = config.check()?;
        let critic = Critic::new(
            critic,
            algorithm.critic_gradient(),
            algorithm.tuned(),
            config.gamma,
            config.trace_lambda,
        )?;
        let mut rng = ChaCha8Rng::seed_from_u64(e.noise_seed);
        rng.set_word_pos(e.word_pos);
        let (n, m) = (actors[0].n_inputs(), actors.len());
        let actor_grads = actors.iter().map(|a| vec![0.0; a.n_params()]).collect();
        let mut ac = ActorCritic {
            algorithm,
            config,
            actors,
            critic,
            noise_scale: e.noise_scale,
            actor_premise_ratio: e.actor_premise_ratio,
            actor_grads,
            rng,
            noise_seed: e.noise_seed,
            episodes: e.episodes,
            rates: Rates {
                alpha: 0.0,
                beta: 0.0,
                sigma_n: 1.0,
            },
            s: vec![0.0; n],
            u: vec![0.0; m],
            u_c: vec![0.0; m],
            pending: false,
        };
        ac.set_rates();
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
    /// The rates in force this episode (before the first [`ActorCritic::begin_episode`]: those
    /// of the next episode).
    pub fn rates(&self) -> Rates {
        self.rates
    }
    /// The (first) actor: the paper's learner has one.
    pub fn actor(&self) -> &Fis {
        &self.actors[0]
    }
    /// The actors, one per action component.
    pub fn actors(&self) -> &[Fis] {
        &self.actors
    }
    /// The actors, to replace their parameters (same shapes).
    pub(crate) fn actors_mut(&mut self) -> &mut [Fis] {
        &mut self.actors
    }
    /// State components (the actors' inputs).
    pub fn n_obs(&self) -> usize {
        self.s.len()
    }
    /// Action components (actors).
    pub fn n_actions(&self) -> usize {
        self.actors.len()
    }
    /// Episodes begun so far.
    pub fn episodes(&self) -> usize {
        self.episodes
    }
    /// Seed of the noise stream.
    pub fn noise_seed(&self) -> u64 {
        self.noise_seed
    }
    /// Position in the noise stream (ChaCha8 word position).
    pub fn noise_word_pos(&self) -> u128 {
        self.rng.get_word_pos()
    }
    /// Restart the noise stream from `seed`.
    pub fn reseed(&mut self, seed: u64) {
        self.noise_seed = seed;
        self.rng = ChaCha8Rng::seed_from_u64(seed);
    }
    /// Whether an [`ActorCritic::act`] awaits its [`ActorCritic::learn`].
    pub(crate) fn pending(&self) -> bool {
        self.pending
    }

    fn set_rates(&mut self) {
        let c = &self.config;
        self.rates = Rates {
            alpha: c.alpha.at(self.episodes),
            beta: c.beta.at(self.episodes),
            sigma_n: c.sigma_n.at(self.episodes),
        };
    }

    /// Algorithm 1, step 3: $\alpha$, $\beta$ and $\sigma_n$ from the schedules at the current
    /// episode index (0 for the first episode), which then advances; the critic's trace is
    /// forgotten.
    pub fn begin_episode(&mut self) {
        self.set_rates();
        self.episodes += 1;
        self.critic.reset_trace();
        self.pending = false;
    }

    /// Algorithm 1, step 6: each actor's output $u_d$ at `s` and the explored action
    /// $u_{c,d}$, returned (what to execute). Must be followed by [`ActorCritic::learn`] for
    /// this transition (the actors' gradients and `s` are kept from here).
    pub fn act(&mut self, s: &[f64]) -> Result<&[f64], LearnerError> {
        for d in 0..self.actors.len() {
            let u = self.actors[d].eval_grad(s, &mut self.actor_grads[d])?;
            let noise: f64 = math::standard_normal(&mut self.rng);
            let mut u_c = u + self.rates.sigma_n * self.noise_scale[d] * noise;
            if let Some([lo, hi]) = self.config.action_clip {
                u_c = u_c.clamp(lo, hi);
            }
            self.u[d] = u;
            self.u_c[d] = u_c;
        }
        // The first actor has checked the length.
        self.s.copy_from_slice(s);
        self.pending = true;
        Ok(&self.u_c)
    }

    /// The explored actions $u_c$ of the last [`ActorCritic::act`].
    pub fn explored(&self) -> &[f64] {
        &self.u_c
    }
    /// The noise-free actor outputs $u$ of the last [`ActorCritic::act`].
    pub fn actor_outputs(&self) -> &[f64] {
        &self.u
    }

    /// Algorithm 1, steps 7 and 9–12, on the transition that followed the last
    /// [`ActorCritic::act`] (which this uses up, also on error): critic at $\mathbf s_t$ and
    /// $\mathbf s_{t+1}$ = `s_next`, TD error, critic update, each actor's update with the same
    /// $\Delta_t$. `terminal` means nothing is bootstrapped from `s_next`. Returns the critic's
    /// step.
    pub fn learn(
        &mut self,
        r: f64,
        s_next: &[f64],
        terminal: bool,
    ) -> Result<CriticStep, LearnerError> {
        if !self.pending {
            return Err(LearnerError::NoAction);
        }
        self.pending = false;
        let step = self
            .critic
            .update(&self.s, r, s_next, terminal, self.rates.alpha)?;
        let tuned = self.algorithm.tuned();
        for d in 0..self.actors.len() {
            // Divided by the schedule's sigma_n, not by sigma_n * nu_d: the step is then
            // beta * delta * nu_d * xi (xi standard normal), in the action's own units.
            let scale = actor_scale(
                self.config.actor_rule,
                self.rates.beta,
                step.td_error,
                self.u_c[d] - self.u[d],
                self.rates.sigma_n,
            );
            let premise = premise_step(tuned, self.actor_premise_ratio, scale);
            self.actors[d].apply_split_step(premise, scale, &self.actor_grads[d])?;
        }
        Ok(step)
    }

    /// The actors' noise-free outputs at `s`, written to `out` (evaluation). Touches neither
    /// the noise stream nor the parameters.
    pub fn predict(&mut self, s: &[f64], out: &mut [f64]) -> Result<(), LearnerError> {
        if out.len() != self.actors.len() {
            return Err(FisError::Length {
                field: "action",
                expected: self.actors.len(),
                found: out.len(),
            }
            .into());
        }
        for d in 0..self.actors.len() {
            out[d] = self.actors[d].eval(s)?;
        }
        Ok(())
    }
}
