//! Differentiable value approximators: the small trait the critic update is written against.
//!
//! A critic needs three things of its approximator: the value $V_\psi(\mathbf s)$, its gradient
//! $\partial V_\psi(\mathbf s) / \partial \psi$, and a way to move the parameters along a
//! direction. [`Fis`] implements it (Eqs. 14, 39, 61, 77); so does [`Linear`], a linear
//! function of a feature vector, which lets textbook examples such as Baird's counterexample run
//! through exactly the same critic code as the fuzzy critics.
//!
//! ```
//! use fuzzy_core::{approx::ValueApproximator, Fis, Tuned};
//! let mut v = Fis::grid(&[(-1.0, 1.0)], 3, 0.0).unwrap();
//! let mut g = vec![0.0; v.n_params()];
//! let value = v.value_grad(&[0.25], &mut g).unwrap();
//! v.step(0.1, &g, Tuned::All).unwrap();
//! assert!(v.value(&[0.25]).unwrap() > value);
//! ```

use crate::error::LearnerError;
use crate::fis::{Fis, Tuned};
use nalgebra::DVector;

/// A value function with an exact parameter gradient.
pub trait ValueApproximator {
    /// Number of parameters (the length of a gradient).
    fn n_params(&self) -> usize;
    /// The value at `x`, filling `grad` with $\partial V(\mathbf x) / \partial \psi$.
    fn value_grad(&mut self, x: &[f64], grad: &mut [f64]) -> Result<f64, LearnerError>;
    /// $\psi \leftarrow \psi + \text{scale} \cdot \text{direction}$, restricted to `tuned`
    /// where the approximator distinguishes premises from consequents.
    fn step(&mut self, scale: f64, direction: &[f64], tuned: Tuned) -> Result<(), LearnerError>;
    /// Values and gradients at two inputs, `(V(xa), V(xb))`: the same results (and the same
    /// error, `xa` first) as two [`ValueApproximator::value_grad`] calls, which is the default;
    /// implementors override it when the pair is cheaper together.
    fn value_grad_pair(
        &mut self,
        xa: &[f64],
        xb: &[f64],
        ga: &mut [f64],
        gb: &mut [f64],
    ) -> Result<(f64, f64), LearnerError> {
        let va = self.value_grad(xa, ga)?;
        let vb = self.value_grad(xb, gb)?;
        Ok((va, vb))
    }
    /// The value at `x`. The default computes and discards a gradient; implementors override it
    /// when a value alone is cheaper.
    fn value(&mut self, x: &[f64]) -> Result<f64, LearnerError> {
        let mut g = vec![0.0; self.n_params()];
        self.value_grad(x, &mut g)
    }
}

impl ValueApproximator for Fis {
    #[inline]
    fn n_params(&self) -> usize {
        Fis::n_params(self)
    }
    #[inline]
    fn value_grad(&mut self, x: &[f64], grad: &mut [f64]) -> Result<f64, LearnerError> {
        Ok(self.eval_grad(x, grad)?)
    }
    #[inline]
    fn step(&mut self, scale: f64, direction: &[f64], tuned: Tuned) -> Result<(), LearnerError> {
        Ok(self.apply_step(scale, direction, tuned)?)
    }
    #[inline]
    fn value_grad_pair(
        &mut self,
        xa: &[f64],
        xb: &[f64],
        ga: &mut [f64],
        gb: &mut [f64],
    ) -> Result<(f64, f64), LearnerError> {
        Ok(self.eval_grad_pair(xa, xb, ga, gb)?)
    }
    #[inline]
    fn value(&mut self, x: &[f64]) -> Result<f64, LearnerError> {
        Ok(self.eval(x)?)
    }
}

/// $V_w(\mathbf x) = w^\top \mathbf x$: the state given to it is its feature vector.
#[derive(Debug, Clone, PartialEq)]
pub struct Linear {
    /// The weights $w$.
    pub weights: DVector<f64>,
}

impl Linear {
    /// A linear approximator with the given initial weights.
    pub fn new(weights: Vec<f64>) -> Self {
        Linear {
            weights: DVector::from_vec(weights),
        }
    }
    fn check(&self, x: &[f64]) -> Result<(), LearnerError> {
        if x.len() != self.weights.len() {
            return Err(LearnerError::FeatureLength {
                expected: self.weights.len(),
                found: x.len(),
            });
        }
        Ok(())
    }
}

impl ValueApproximator for Linear {
    fn n_params(&self) -> usize {
        self.weights.len()
    }
    fn value_grad(&mut self, x: &[f64], grad: &mut [f64]) -> Result<f64, LearnerError> {
        self.check(x)?;
        grad.copy_from_slice(x);
        Ok(self.weights.iter().zip(x).map(|(w, x)| w * x).sum())
    }
    fn step(&mut self, scale: f64, direction: &[f64], _tuned: Tuned) -> Result<(), LearnerError> {
        self.check(direction)?;
        let d = DVector::from_column_slice(direction);
        let next = &self.weights + d * scale;
        if let Some(i) = next.iter().position(|v| !v.is_finite()) {
            return Err(LearnerError::Diverged {
                what: "linear weight",
                value: next[i],
            });
        }
        self.weights = next;
        Ok(())
    }
}
