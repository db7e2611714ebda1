//! Baird's counterexample (Baird 1995, "Residual algorithms: reinforcement learning with function
//! approximation"; the seven-state "star" of Sutton & Barto, 2nd ed., Section 11.2, Fig. 11.1),
//! run through the learners' own [`Critic`] with a [`Linear`] approximator.
//!
//! It is the textbook case where the direct (semi-gradient TD) critic update, the one QLFIS and
//! FACL use, makes the weights grow without bound, while the residual gradient update, the one
//! RGFACL uses, converges. Both are the same [`Critic::update`] code the fuzzy learners call;
//! only [`CriticGradient`] differs.
//!
//! **The problem.** Seven states, eight weights $w_1, \dots, w_8$. States $1, \dots, 6$ (the
//! "upper" states) and state 7 (the "lower" state) have the values
//! $$ \hat v(i) = 2 w_i + w_8 \quad (i = 1..6), \qquad \hat v(7) = w_7 + 2 w_8, $$
//! i.e. the feature vectors $\mathbf x(i) = 2\mathbf e_i + \mathbf e_8$ and
//! $\mathbf x(7) = \mathbf e_7 + 2\mathbf e_8$. Every reward is zero and every transition of the
//! evaluated policy goes to the lower state, with discount $\gamma = 0.99$. The true value is
//! therefore $v \equiv 0$, which the features can represent (e.g. $w = 0$), so a critic that
//! converges to the right answer drives every $\hat v(s)$ to zero.
//!
//! **The updates** (synchronous, "expected" sweeps: every state is updated towards its
//! transition under the uniform distribution over states, all from the same weights
//! $w_k$, and the sum is applied at the end of the sweep). With
//! $\delta_s = 0 + \gamma \hat v_{w_k}(7) - \hat v_{w_k}(s)$ (the TD error of Eq. 34):
//! $$ \text{direct:}\quad w_{k+1} = w_k + \frac{\alpha}{7}\sum_{s=1}^{7} \delta_s\thinspace\mathbf x(s) $$
//! $$ \text{residual:}\quad w_{k+1} = w_k - \frac{\alpha}{7}\sum_{s=1}^{7} \delta_s\thinspace\bigl(\gamma\thinspace\mathbf x(7) - \mathbf x(s)\bigr) $$
//! The second is gradient descent on the mean squared Bellman error
//! $\overline{\mathrm{BE}}(w) = \frac17\sum_s \delta_s^2$ (times one half), so it converges for a
//! small enough $\alpha$; the first is not the gradient of anything and, here, diverges for
//! every $\alpha > 0$.
//!
//! Each term of a sweep is one call of [`Critic::update`] with learning rate $\alpha / 7$ on the
//! transition $(\mathbf x(s), 0, \mathbf x(7))$; the critic's approximator is a [`Synchronous`]
//! wrapper around [`Linear`], which evaluates every term at $w_k$ and applies their sum once the
//! sweep is over.
//!
//! **Settings** ([`BairdSettings::default`]): 1000 sweeps, $\alpha = 0.01$ (Sutton & Barto's
//! value for the same experiment), $\gamma = 0.99$, $w_0 = (1, 1, 1, 1, 1, 1, 10, 1)$. What is
//! recorded after every sweep ([`BairdTrace`]): the Euclidean norm of $w$, the root mean square
//! of the value error $\sqrt{\frac17\sum_s \hat v(s)^2}$ (the true values being zero) and of the
//! Bellman error $\sqrt{\overline{\mathrm{BE}}}$, and the weights themselves.
//!
//! ```
//! use fuzzy_core::baird::{run, BairdSettings};
//! let r = run(&BairdSettings { sweeps: 300, ..BairdSettings::default() }).unwrap();
//! assert!(r.direct.weight_norm[300] > 2.0 * r.direct.weight_norm[0]);
//! assert!(r.residual.bellman_rms[300] < r.residual.bellman_rms[0]);
//! ```

use std::fmt::Write as _;

use serde::Serialize;

use crate::approx::{Linear, ValueApproximator};
use crate::error::LearnerError;
use crate::fis::Tuned;
use crate::hyperparams::CriticGradient;
use crate::learner::Critic;

/// Number of states (six upper, one lower).
pub const N_STATES: usize = 7;
/// Number of weights.
pub const N_WEIGHTS: usize = 8;
/// The lower state, where every transition goes (0-based index 6, state 7 in the text).
pub const LOWER: usize = 6;
/// Sutton & Barto's initial weights.
pub const INITIAL_WEIGHTS: [f64; N_WEIGHTS] = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 10.0, 1.0];
/// The largest number of sweeps [`run`] accepts (each sweep records 11 numbers per update kind).
pub const MAX_SWEEPS: usize = 1_000_000;

/// The feature vector $\mathbf x(s)$ of state `s` (0-based: 0..=5 upper, 6 lower).
///
/// # Panics
/// If `s >= N_STATES` (there is no such state; the function is not an entry point for user
/// input).
pub fn features(s: usize) -> [f64; N_WEIGHTS] {
    assert!(s < N_STATES, "Baird's problem has states 0..7, got {s}");
    let mut x = [0.0; N_WEIGHTS];
    if s == LOWER {
        x[6] = 1.0;
        x[7] = 2.0;
    } else {
        x[s] = 2.0;
        x[7] = 1.0;
    }
    x
}

/// A value approximator whose steps are held back: [`ValueApproximator::step`] adds
/// `scale * direction` to a pending sum, values and gradients keep coming from the unchanged
/// inner approximator, and [`Synchronous::commit`] applies the sum in one step. Driving a
/// [`Critic`] over a batch of transitions this way gives the synchronous (expected) update:
/// every transition's update is computed from the same parameters.
#[derive(Debug, Clone)]
pub struct Synchronous<A> {
    /// The approximator the committed steps are applied to.
    pub inner: A,
    pending: Vec<f64>,
    tuned: Option<Tuned>,
}

impl<A: ValueApproximator> Synchronous<A> {
    /// Wrap `inner` with nothing pending.
    pub fn new(inner: A) -> Self {
        let p = inner.n_params();
        Synchronous {
            inner,
            pending: vec![0.0; p],
            tuned: None,
        }
    }

    /// The sum of the steps held back since the last commit.
    pub fn pending(&self) -> &[f64] {
        &self.pending
    }

    /// Apply the pending sum to the inner approximator (as one step of scale 1) and clear it.
    /// The inner approximator's own checks apply (a non-finite result is an error, and leaves
    /// both the approximator and the pending sum unchanged).
    pub fn commit(&mut self) -> Result<(), LearnerError> {
        if let Some(tuned) = self.tuned {
            self.inner.step(1.0, &self.pending, tuned)?;
        }
        self.pending.fill(0.0);
        self.tuned = None;
        Ok(())
    }
}

impl<A: ValueApproximator> ValueApproximator for Synchronous<A> {
    fn n_params(&self) -> usize {
        self.inner.n_params()
    }
    fn value_grad(&mut self, x: &[f64], grad: &mut [f64]) -> Result<f64, LearnerError> {
        self.inner.value_grad(x, grad)
    }
    fn value(&mut self, x: &[f64]) -> Result<f64, LearnerError> {
        self.inner.value(x)
    }
    fn step(&mut self, scale: f64, direction: &[f64], tuned: Tuned) -> Result<(), LearnerError> {
        if direction.len() != self.pending.len() {
            return Err(LearnerError::FeatureLength {
                expected: self.pending.len(),
                found: direction.len(),
            });
        }
        if let Some(first) = self.tuned {
            if first != tuned {
                return Err(LearnerError::MixedTuned { first, then: tuned });
            }
        }
        for (p, d) in self.pending.iter_mut().zip(direction) {
            let next = *p + scale * d;
            if !next.is_finite() {
                return Err(LearnerError::Diverged {
                    what: "pending synchronous step",
                    value: next,
                });
            }
            *p = next;
        }
        self.tuned = Some(tuned);
        Ok(())
    }
}

/// The settings of a run. [`BairdSettings::default`] is Sutton & Barto's experiment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BairdSettings {
    /// Number of synchronous sweeps (1 ..= [`MAX_SWEEPS`]).
    pub sweeps: usize,
    /// Step size $\alpha$ per sweep (each state's term gets $\alpha / 7$); finite and > 0.
    pub alpha: f64,
    /// Discount $\gamma$, in [0, 1).
    pub gamma: f64,
    /// Initial weights $w_0$ (eight finite values).
    pub initial_weights: Vec<f64>,
    /// Record every `record_every`-th sweep (>= 1); sweep 0 and the last sweep run are always
    /// recorded.
    pub record_every: usize,
}

impl Default for BairdSettings {
    fn default() -> Self {
        BairdSettings {
            sweeps: 1000,
            alpha: 0.01,
            gamma: 0.99,
            initial_weights: INITIAL_WEIGHTS.to_vec(),
            record_every: 1,
        }
    }
}

impl BairdSettings {
    /// Every setting in its range, or an error naming the first one that is not.
    pub fn check(&self) -> Result<(), LearnerError> {
        if self.sweeps == 0 || self.sweeps > MAX_SWEEPS {
            return Err(LearnerError::Hyper {
                field: "sweeps",
                value: self.sweeps as f64,
                expected: "must be a whole number in 1 ..= 1000000",
            });
        }
        if self.record_every == 0 {
            return Err(LearnerError::Hyper {
                field: "record_every",
                value: 0.0,
                expected: "must be a whole number >= 1",
            });
        }
        if !(self.alpha.is_finite() && self.alpha > 0.0) {
            return Err(LearnerError::Hyper {
                field: "alpha",
                value: self.alpha,
                expected: "must be finite and > 0",
            });
        }
        if !(0.0..1.0).contains(&self.gamma) {
            return Err(LearnerError::Hyper {
                field: "gamma",
                value: self.gamma,
                expected: "must be in [0, 1)",
            });
        }
        if self.initial_weights.len() != N_WEIGHTS {
            return Err(LearnerError::FeatureLength {
                expected: N_WEIGHTS,
                found: self.initial_weights.len(),
            });
        }
        if let Some(&w) = self.initial_weights.iter().find(|w| !w.is_finite()) {
            return Err(LearnerError::Hyper {
                field: "initial_weights",
                value: w,
                expected: "every initial weight must be finite",
            });
        }
        Ok(())
    }
}

/// One update kind's run: entry `k` of each vector is after `sweep[k]` sweeps (entry 0 is
/// $w_0$, after no sweep).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BairdTrace {
    /// Which critic update.
    pub gradient: CriticGradient,
    /// The sweep each entry was recorded after: 0, `record_every`, `2 * record_every`, ...,
    /// and the last sweep run.
    pub sweep: Vec<usize>,
    /// $\lVert w_k \rVert_2$.
    pub weight_norm: Vec<f64>,
    /// $\sqrt{\frac17 \sum_s \hat v_{w_k}(s)^2}$: the RMS error against the true values (all 0).
    pub value_rms: Vec<f64>,
    /// $\sqrt{\frac17 \sum_s \delta_s^2}$: the RMS Bellman (expected TD) error.
    pub bellman_rms: Vec<f64>,
    /// $w_k$.
    pub weights: Vec<[f64; N_WEIGHTS]>,
    /// The sweep after which the weights had grown past what `f64` can measure (a squared
    /// weight or value overflowing, near $10^{154}$), if that happened; the run stops there and
    /// the vectors end with the sweep before it.
    pub overflowed_at: Option<usize>,
}

impl BairdTrace {
    /// The number of sweeps run to completion (the last entry of [`BairdTrace::sweep`]).
    pub fn sweeps(&self) -> usize {
        self.sweep.last().copied().unwrap_or(0)
    }
}

/// Both update kinds from the same settings: what `rgfacl baird` prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BairdRun {
    /// The settings used.
    pub settings: BairdSettings,
    /// The direct (semi-gradient TD) update.
    pub direct: BairdTrace,
    /// The residual gradient update.
    pub residual: BairdTrace,
}

fn measure(w: &Linear, gamma: f64) -> (f64, f64, f64) {
    let value = |s: usize| -> f64 {
        features(s)
            .iter()
            .zip(w.weights.iter())
            .map(|(x, w)| x * w)
            .sum()
    };
    let v_lower = value(LOWER);
    let (mut v2, mut be2) = (0.0, 0.0);
    for s in 0..N_STATES {
        let v = value(s);
        v2 += v * v;
        let d = gamma * v_lower - v;
        be2 += d * d;
    }
    (
        w.weights.norm(),
        (v2 / N_STATES as f64).sqrt(),
        (be2 / N_STATES as f64).sqrt(),
    )
}

/// Run one update kind for `settings.sweeps` synchronous sweeps. Weights growing past what
/// `f64` can measure end the run early (recorded in [`BairdTrace::overflowed_at`]); that is a
/// result, not an error.
pub fn run_gradient(
    settings: &BairdSettings,
    gradient: CriticGradient,
) -> Result<BairdTrace, LearnerError> {
    settings.check()?;
    let approx = Synchronous::new(Linear::new(settings.initial_weights.clone()));
    let mut critic = Critic::new(approx, gradient, Tuned::All, settings.gamma, 0.0)?;
    let n = settings.sweeps / settings.record_every + 2;
    let mut trace = BairdTrace {
        gradient,
        sweep: Vec::with_capacity(n),
        weight_norm: Vec::with_capacity(n),
        value_rms: Vec::with_capacity(n),
        bellman_rms: Vec::with_capacity(n),
        weights: Vec::with_capacity(n),
        overflowed_at: None,
    };
    let record = |trace: &mut BairdTrace, sweep: usize, w: &Linear, m: (f64, f64, f64)| {
        trace.sweep.push(sweep);
        trace.weight_norm.push(m.0);
        trace.value_rms.push(m.1);
        trace.bellman_rms.push(m.2);
        let mut ws = [0.0; N_WEIGHTS];
        ws.copy_from_slice(w.weights.as_slice());
        trace.weights.push(ws);
    };
    let w0 = &critic.approx.inner;
    record(&mut trace, 0, w0, measure(w0, settings.gamma));
    let lower = features(LOWER);
    let rate = settings.alpha / N_STATES as f64;
    // The last finite state, kept so that a run cut short still ends with its last sweep.
    let mut last: Option<(usize, Linear, (f64, f64, f64))> = None;
    for sweep in 1..=settings.sweeps {
        let mut done = Ok(());
        for s in 0..N_STATES {
            done = critic
                .update(&features(s), 0.0, &lower, false, rate)
                .map(|_| ());
            if done.is_err() {
                break;
            }
        }
        let done = done.and_then(|()| critic.approx.commit());
        let w = &critic.approx.inner;
        let m = measure(w, settings.gamma);
        let finite = m.0.is_finite() && m.1.is_finite() && m.2.is_finite();
        match done {
            Ok(()) if finite => {
                if sweep % settings.record_every == 0 || sweep == settings.sweeps {
                    record(&mut trace, sweep, w, m);
                    last = None;
                } else {
                    last = Some((sweep, w.clone(), m));
                }
            }
            Ok(()) | Err(LearnerError::Diverged { .. }) => {
                trace.overflowed_at = Some(sweep);
                break;
            }
            Err(e) => return Err(e),
        }
    }
    if let Some((sweep, w, m)) = last {
        record(&mut trace, sweep, &w, m);
    }
    Ok(trace)
}

/// Run both update kinds with the same settings.
pub fn run(settings: &BairdSettings) -> Result<BairdRun, LearnerError> {
    Ok(BairdRun {
        settings: settings.clone(),
        direct: run_gradient(settings, CriticGradient::Direct)?,
        residual: run_gradient(settings, CriticGradient::Residual)?,
    })
}

fn cell(values: &[f64], k: Option<usize>) -> String {
    match k.and_then(|k| values.get(k)) {
        Some(v) => format!("{v:.6e}"),
        None => "-".to_string(),
    }
}

impl BairdRun {
    /// A plain-text table: the settings, then one line per sweep recorded by either update with
    /// the weight norm and the RMS value error of both (`-` where an update has no record of
    /// that sweep, e.g. after its weights overflowed), then a one-line summary per update.
    pub fn render_text(&self) -> String {
        let s = &self.settings;
        let mut out = String::new();
        let _ = writeln!(
            out,
            "# Baird's counterexample: 7 states, 8 weights, gamma = {}, alpha = {}, {} synchronous sweeps, w0 = {:?}",
            s.gamma, s.alpha, s.sweeps, s.initial_weights
        );
        let _ = writeln!(
            out,
            "{:>8} {:>14} {:>14} {:>14} {:>14}",
            "sweep", "direct |w|", "direct rms(v)", "residual |w|", "residual rms(v)"
        );
        let (d, r) = (&self.direct, &self.residual);
        // One row per sweep recorded by either run (a run cut short by overflow ends with a
        // sweep the other may not have recorded).
        let (mut i, mut j) = (0, 0);
        while i < d.sweep.len() || j < r.sweep.len() {
            let sweep = match (d.sweep.get(i), r.sweep.get(j)) {
                (Some(&a), Some(&b)) => a.min(b),
                (Some(&a), None) => a,
                (None, Some(&b)) => b,
                (None, None) => break,
            };
            let di = (d.sweep.get(i) == Some(&sweep)).then_some(i);
            let rj = (r.sweep.get(j) == Some(&sweep)).then_some(j);
            let _ = writeln!(
                out,
                "{:>8} {:>14} {:>14} {:>14} {:>14}",
                sweep,
                cell(&d.weight_norm, di),
                cell(&d.value_rms, di),
                cell(&r.weight_norm, rj),
                cell(&r.value_rms, rj),
            );
            i += usize::from(di.is_some());
            j += usize::from(rj.is_some());
        }
        for t in [d, r] {
            let name = match t.gradient {
                CriticGradient::Direct => "direct",
                CriticGradient::Residual => "residual",
            };
            let last = t.weight_norm.len() - 1;
            let _ = write!(
                out,
                "# {name}: after {} sweeps |w| = {:.4e} (from {:.4e}), rms value error = {:.4e} (from {:.4e}), rms Bellman error = {:.4e} (from {:.4e})",
                t.sweeps(),
                t.weight_norm[last],
                t.weight_norm[0],
                t.value_rms[last],
                t.value_rms[0],
                t.bellman_rms[last],
                t.bellman_rms[0],
            );
            match t.overflowed_at {
                Some(k) => {
                    let _ = writeln!(out, "; the weights overflowed f64 at sweep {k}");
                }
                None => out.push('\n'),
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn features_match_the_figure() {
        let w = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0];
        let v = |s: usize| -> f64 { features(s).iter().zip(&w).map(|(x, w)| x * w).sum() };
        for i in 0..6 {
            assert_eq!(v(i), 2.0 * w[i] + w[7]);
        }
        assert_eq!(v(LOWER), w[6] + 2.0 * w[7]);
    }
}
