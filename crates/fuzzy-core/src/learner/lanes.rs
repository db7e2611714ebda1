//! `K` paper learners ([`ActorCritic`] with one 2x3 actor and a 2x3 critic) advanced in
//! lockstep: the FIS passes and updates of all lanes side by side
//! ([`crate::fis::lanes::Fis2x3Lanes`]), each lane with its own rates, episode count and noise
//! stream (its own [`ActorCritic`]'s, drawn lane by lane). Every lane performs the scalar
//! [`ActorCritic::act`] / [`ActorCritic::learn`] operations in the same order, so its bits,
//! errors included, are its scalar learner's. A lane that is not `active` in a call is left
//! unchanged (no draw, no step).

use super::{actor_scale, ActorCritic, CriticStep};
use crate::error::{FisError, LearnerError};
use crate::fis::lanes::{Fis2x3Lanes, LaneParams};
use crate::fis::{Fis, Tuned};
use crate::hyperparams::{ActorRule, Algorithm, CriticGradient};
use rgfacl_math as math;

/// `K` [`ActorCritic`]s of one configuration, lane-wise.
#[derive(Debug, Clone)]
pub struct ActorCriticLanes<const K: usize> {
    scalars: Vec<ActorCritic<Fis>>,
    tuned: Tuned,
    gradient: CriticGradient,
    gamma: f64,
    lambda: f64,
    rule: ActorRule,
    actor: Fis2x3Lanes<K>,
    critic: Fis2x3Lanes<K>,
    actor_grad: LaneParams<K>,
    g_now: LaneParams<K>,
    g_next: LaneParams<K>,
    trace: LaneParams<K>,
    s: [[f64; K]; 2],
    u: [f64; K],
    u_c: [f64; K],
}

fn lane<const K: usize>(a: &LaneParams<K>, l: usize) -> Vec<f64> {
    a.iter().map(|r| r[l]).collect()
}

impl<const K: usize> ActorCriticLanes<K> {
    /// The `K` learners side by side, or them back unchanged when lockstep does not apply:
    /// not `K` of them, not the paper's learner (one actor, noise scale 1, premises at the
    /// actor's rate), FIS not 2x3, configurations differing, or an action awaiting its
    /// `learn`.
    #[allow(clippy::result_large_err)]
    pub fn new(scalars: Vec<ActorCritic<Fis>>) -> Result<Self, Vec<ActorCritic<Fis>>> {
        let fits = scalars.len() == K
            && scalars.iter().all(|a| {
                a.actors.len() == 1
                    && a.noise_scale == [1.0]
                    && a.actor_premise_ratio == 1.0
                    && !a.pending
                    && a.algorithm == scalars[0].algorithm
                    && a.config == scalars[0].config
            });
        if !fits {
            return Err(scalars);
        }
        let actors: Vec<&Fis> = scalars.iter().map(|a| &a.actors[0]).collect();
        let critics: Vec<&Fis> = scalars.iter().map(|a| &a.critic.approx).collect();
        let (Some(actor), Some(critic)) = (
            Fis2x3Lanes::<K>::from_fis(&actors),
            Fis2x3Lanes::<K>::from_fis(&critics),
        ) else {
            return Err(scalars);
        };
        let gather = |f: &dyn Fn(&ActorCritic<Fis>) -> &[f64]| {
            let mut out = [[0.0; K]; 21];
            for (l, a) in scalars.iter().enumerate() {
                for (i, v) in f(a).iter().enumerate() {
                    out[i][l] = *v;
                }
            }
            out
        };
        let actor_grad = gather(&|a| &a.actor_grads[0]);
        let g_now = gather(&|a| &a.critic.g_now);
        let g_next = gather(&|a| &a.critic.g_next);
        let trace = gather(&|a| &a.critic.trace);
        let mut s = [[0.0; K]; 2];
        let (mut u, mut u_c) = ([0.0; K], [0.0; K]);
        for (l, a) in scalars.iter().enumerate() {
            s[0][l] = a.s[0];
            s[1][l] = a.s[1];
            u[l] = a.u[0];
            u_c[l] = a.u_c[0];
        }
        let a0 = &scalars[0];
        Ok(ActorCriticLanes {
            tuned: a0.algorithm.tuned(),
            gradient: a0.critic.gradient,
            gamma: a0.critic.gamma,
            lambda: a0.critic.lambda,
            rule: a0.config.actor_rule,
            actor,
            critic,
            actor_grad,
            g_now,
            g_next,
            trace,
            s,
            u,
            u_c,
            scalars,
        })
    }

    /// The algorithm.
    pub fn algorithm(&self) -> Algorithm {
        self.scalars[0].algorithm
    }

    /// [`ActorCritic::begin_episode`] for lane `l`.
    #[inline(always)]
    pub fn begin_episode(&mut self, l: usize) {
        self.scalars[l].begin_episode();
        for row in self.trace.iter_mut() {
            row[l] = 0.0;
        }
    }

    /// [`ActorCritic::act`] on every `active` lane at `s` (lane-wise): the explored actions in
    /// `out`, or the lane's error.
    #[inline(always)]
    pub fn act(
        &mut self,
        active: &[bool; K],
        s: &[[f64; K]; 2],
        out: &mut [f64; K],
    ) -> [Option<LearnerError>; K] {
        let mut errs: [Option<LearnerError>; K] = std::array::from_fn(|_| None);
        let mut u = [0.0; K];
        let ok = self.actor.eval_grad(s, &mut u, &mut self.actor_grad);
        for l in 0..K {
            if !active[l] {
                continue;
            }
            let x = [s[0][l], s[1][l]];
            if !ok[l] {
                errs[l] = Some(grad_error(&self.actor, l, &self.scalars[l].actors[0], x));
                continue;
            }
            let sc = &mut self.scalars[l];
            let noise: f64 = math::standard_normal(&mut sc.rng);
            let mut u_c = u[l] + sc.rates.sigma_n * sc.noise_scale[0] * noise;
            if let Some([lo, hi]) = sc.config.action_clip {
                u_c = u_c.clamp(lo, hi);
            }
            self.u[l] = u[l];
            self.u_c[l] = u_c;
            self.s[0][l] = x[0];
            self.s[1][l] = x[1];
            out[l] = u_c;
        }
        errs
    }

    /// [`ActorCritic::learn`] on every `active` lane (lane-wise reward, next state, terminal
    /// flag): each lane's critic step, or its error.
    #[inline(always)]
    pub fn learn(
        &mut self,
        active: &[bool; K],
        r: &[f64; K],
        s_next: &[[f64; K]; 2],
        terminal: &[bool; K],
    ) -> [Result<CriticStep, LearnerError>; K] {
        let mut res: [Result<CriticStep, LearnerError>; K] =
            std::array::from_fn(|_| Err(LearnerError::NoAction));
        let (mut v, mut v_next) = ([0.0; K], [0.0; K]);
        let ok_now = self.critic.eval_grad(&self.s, &mut v, &mut self.g_now);
        let ok_next = match self.gradient {
            CriticGradient::Residual => {
                self.critic.eval_grad(s_next, &mut v_next, &mut self.g_next)
            }
            CriticGradient::Direct => self.critic.eval(s_next, &mut v_next),
        };
        let mut go = [false; K];
        let mut td = [0.0; K];
        for l in 0..K {
            if !active[l] {
                continue;
            }
            let like = &self.scalars[l].critic.approx;
            if !ok_now[l] {
                let x = [self.s[0][l], self.s[1][l]];
                res[l] = Err(grad_error(&self.critic, l, like, x));
                continue;
            }
            if !terminal[l] && !ok_next[l] {
                let x = [s_next[0][l], s_next[1][l]];
                res[l] = Err(value_error(&self.critic, l, like, x));
                continue;
            }
            let vn = if terminal[l] { 0.0 } else { v_next[l] };
            let t = r[l] + self.gamma * vn - v[l];
            if !t.is_finite() {
                res[l] = Err(LearnerError::Diverged {
                    what: "TD error",
                    value: t,
                });
                continue;
            }
            td[l] = t;
            go[l] = true;
        }
        let mut scale = [0.0; K];
        for l in 0..K {
            scale[l] = self.scalars[l].rates.alpha * td[l];
        }
        let gamma = self.gamma;
        let errs = match self.gradient {
            CriticGradient::Residual => {
                for i in 0..21 {
                    for l in 0..K {
                        self.g_next[i][l] = if terminal[l] {
                            self.g_now[i][l]
                        } else {
                            self.g_now[i][l] - gamma * self.g_next[i][l]
                        };
                    }
                }
                self.critic
                    .apply_step(&scale, &self.g_next, self.tuned, &go)
            }
            CriticGradient::Direct if self.lambda > 0.0 => {
                let decay = self.gamma * self.lambda;
                for i in 0..21 {
                    for l in 0..K {
                        if go[l] {
                            self.trace[i][l] = decay * self.trace[i][l] + self.g_now[i][l];
                        }
                    }
                }
                let errs = self.critic.apply_step(&scale, &self.trace, self.tuned, &go);
                for l in 0..K {
                    if go[l] && terminal[l] && errs[l].is_none() {
                        for row in self.trace.iter_mut() {
                            row[l] = 0.0;
                        }
                    }
                }
                errs
            }
            CriticGradient::Direct => self.critic.apply_step(&scale, &self.g_now, self.tuned, &go),
        };
        for (l, e) in errs.into_iter().enumerate() {
            if let Some(e) = e {
                res[l] = Err(e.into());
                go[l] = false;
            }
        }
        // The actors, with the same TD errors.
        let mut a_scale = [0.0; K];
        for l in 0..K {
            let rates = self.scalars[l].rates;
            a_scale[l] = actor_scale(
                self.rule,
                rates.beta,
                td[l],
                self.u_c[l] - self.u[l],
                rates.sigma_n,
            );
        }
        let errs = self
            .actor
            .apply_step(&a_scale, &self.actor_grad, self.tuned, &go);
        for (l, e) in errs.into_iter().enumerate() {
            if !go[l] {
                continue;
            }
            res[l] = match e {
                Some(e) => Err(e.into()),
                None => Ok(CriticStep {
                    td_error: td[l],
                    value: v[l],
                }),
            };
        }
        res
    }

    /// Write lane `l`'s state (parameters, gradients, last state and actions) into its
    /// [`ActorCritic`]: call it when the lane's last `learn` is done (later calls on other
    /// lanes overwrite its working arrays).
    pub fn store_lane(&mut self, l: usize) {
        let sc = &mut self.scalars[l];
        self.actor.store_lane(l, &mut sc.actors[0]);
        self.critic.store_lane(l, &mut sc.critic.approx);
        sc.actor_grads[0].copy_from_slice(&lane(&self.actor_grad, l));
        sc.critic.g_now.copy_from_slice(&lane(&self.g_now, l));
        sc.critic.g_next.copy_from_slice(&lane(&self.g_next, l));
        sc.critic.trace.copy_from_slice(&lane(&self.trace, l));
        sc.s.copy_from_slice(&[self.s[0][l], self.s[1][l]]);
        sc.u[0] = self.u[l];
        sc.u_c[0] = self.u_c[l];
        sc.pending = false;
    }

    /// Whether `a` can take a lane ([`ActorCriticLanes::swap_lane`]): the paper's learner
    /// with 2x3 FIS, this configuration and algorithm, no action awaiting its `learn`.
    pub fn fits(&self, a: &ActorCritic<Fis>) -> bool {
        let a0 = &self.scalars[0];
        a.actors.len() == 1
            && a.noise_scale == [1.0]
            && a.actor_premise_ratio == 1.0
            && !a.pending
            && a.algorithm == a0.algorithm
            && a.config == a0.config
            && [&a.actors[0], &a.critic.approx]
                .iter()
                .all(|f| f.n_inputs() == 2 && f.n_mfs() == 3)
    }

    /// Lane `l`'s learner as its last [`ActorCriticLanes::store_lane`] left it.
    pub fn lane(&self, l: usize) -> &ActorCritic<Fis> {
        &self.scalars[l]
    }

    /// Store lane `l` ([`ActorCriticLanes::store_lane`]) and put `next` in its place: the
    /// learner that was there comes back (`Ok`), or `next` itself (`Err`, nothing changed)
    /// when it does not fit the lanes (another configuration or shape, several actors, an
    /// action awaiting its `learn`).
    #[allow(clippy::result_large_err)]
    pub fn swap_lane(
        &mut self,
        l: usize,
        next: ActorCritic<Fis>,
    ) -> Result<ActorCritic<Fis>, ActorCritic<Fis>> {
        if !self.fits(&next) {
            return Err(next);
        }
        self.store_lane(l);
        self.actor.load_lane(l, &next.actors[0]);
        self.critic.load_lane(l, &next.critic.approx);
        let put = |a: &mut LaneParams<K>, v: &[f64]| {
            for (i, x) in v.iter().enumerate() {
                a[i][l] = *x;
            }
        };
        put(&mut self.actor_grad, &next.actor_grads[0]);
        put(&mut self.g_now, &next.critic.g_now);
        put(&mut self.g_next, &next.critic.g_next);
        put(&mut self.trace, &next.critic.trace);
        self.s[0][l] = next.s[0];
        self.s[1][l] = next.s[1];
        self.u[l] = next.u[0];
        self.u_c[l] = next.u_c[0];
        Ok(std::mem::replace(&mut self.scalars[l], next))
    }

    /// The scalar learners (each as its last [`ActorCriticLanes::store_lane`] left it).
    pub fn into_scalars(self) -> Vec<ActorCritic<Fis>> {
        self.scalars
    }
}

/// The error [`Fis::eval_grad`] gives at `x` for lane `l` of `lanes` (`like`: the lane's FIS).
#[cold]
#[inline(never)]
fn grad_error<const K: usize>(
    lanes: &Fis2x3Lanes<K>,
    l: usize,
    like: &Fis,
    x: [f64; 2],
) -> LearnerError {
    let mut f = lanes.lane_fis(l, like);
    fire_error(f.eval_grad(&x, &mut [0.0; 21])).into()
}

/// The error [`Fis::eval`] gives at `x` for lane `l` of `lanes`.
#[cold]
#[inline(never)]
fn value_error<const K: usize>(
    lanes: &Fis2x3Lanes<K>,
    l: usize,
    like: &Fis,
    x: [f64; 2],
) -> LearnerError {
    let mut f = lanes.lane_fis(l, like);
    fire_error(f.eval(&x)).into()
}

/// The error of a scalar call a lane's kernel refused (it always fails; a success would be a
/// bug in the lane kernel, reported as a non-finite input).
fn fire_error<T>(r: Result<T, FisError>) -> FisError {
    debug_assert!(
        r.is_err(),
        "the lane kernel refused what the scalar accepts"
    );
    r.err().unwrap_or(FisError::NonFiniteInput {
        index: 0,
        value: f64::NAN,
    })
}
