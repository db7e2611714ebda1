//! Zero-order Takagi–Sugeno fuzzy inference system (paper Section 2.2, Eqs. 11–17) with exact
//! gradients with respect to every mean, width and consequent (Eqs. 39–40, 61–62, 77–78).
//!
//! # The model
//!
//! Rule $l$ (Eq. 11): IF $s_1$ is $F_1^l$ and … and $s_n$ is $F_n^l$ THEN $z_l = k_l$.
//!
//! Gaussian membership function (Eq. 12), one per (input $i$, MF $a$), indexed
//! $j = i\thinspace h + a$ as in Eq. 13 ($\Omega(s_i)$ holds $j = (i-1)h+1,\dots,ih$ in the paper's 1-based
//! numbering):
//! $$ \mu_j(s_i) = \exp\left(-\left(\frac{s_i - m_j}{\sigma_j}\right)^2\right) \tag{12} $$
//!
//! Firing strength (Eq. 16), normalised firing strength (Eq. 15) and the centre-average output
//! with product inference (Eq. 14):
//! $$ \omega_l(\mathbf s) = \prod_{i=1}^n \mu^{F_i^l}(s_i), \qquad
//!    \Phi_l(\mathbf s) = \frac{\omega_l(\mathbf s)}{\sum_l \omega_l(\mathbf s)}, \qquad
//!    Z(\mathbf s) = \sum_{l=1}^{L} \Phi_l(\mathbf s)\thinspace k_l . $$
//!
//! There are $L = h^n$ rules in the paper's order: the **first input varies slowest**, so
//! rule $l$ (0-based here) uses MF $a_i = \lfloor l / h^{n-1-i} \rfloor \bmod h$ of input $i$.
//! For $n = 2$, $h = 3$ this gives Eq. 92 and the incidence matrix $\xi_{j,l}$ of Eq. 93
//! (see [`Fis::incidence`]).
//!
//! # Gradients
//!
//! With $\xi_{j,l} = 1$ when MF $j$ takes part in rule $l$ (Eq. 60):
//! $$ \frac{\partial Z}{\partial k_l} = \Phi_l(\mathbf s) \tag{39} $$
//! $$ \frac{\partial Z}{\partial \sigma_j} = \frac{2(s_i - m_j)^2}{\sigma_j^3}
//!    \sum_{l=1}^L \xi_{j,l}\thinspace\frac{k_l - Z(\mathbf s)}{\sum_l \omega_l(\mathbf s)}\thinspace\omega_l(\mathbf s) \tag{61} $$
//! $$ \frac{\partial Z}{\partial m_j} = \frac{2(s_i - m_j)}{\sigma_j^2}
//!    \sum_{l=1}^L \xi_{j,l}\thinspace\frac{k_l - Z(\mathbf s)}{\sum_l \omega_l(\mathbf s)}\thinspace\omega_l(\mathbf s) \tag{77} $$
//! Eqs. 40, 62 and 78 are the same expressions at $\mathbf s_{t+1}$; Eqs. 20–22, 24–26 and
//! 83–85 are the same expressions for the QLFIS FIS and for the actor.
//!
//! # Numerical safety
//!
//! Far from every mean the $\omega_l$ underflow to zero and Eq. 15 would divide $0/0$. Every
//! quantity above is invariant to scaling all $\omega_l$ by one positive constant, so we work with
//! the exponents $e_j = -((s_i - m_j)/\sigma_j)^2$ and shift each input's exponents by their
//! maximum before exponentiating. The shifted firing strengths are
//! $\tilde\omega_l = \omega_l / \max_l \omega_l$ (the maximum of a product of per-input factors
//! is the product of their maxima), so the largest is exactly 1, $\sum_l \tilde\omega_l \ge 1$,
//! and output and gradients stay finite.
//!
//! # Parameter layout
//!
//! All parameters live in one flat vector `[means (H), sigmas (H), consequents (L)]` with
//! $H = nh$; gradients use the same layout, so a learning step is one scaled vector addition
//! ([`Fis::apply_step`]). [`Fis::eval_grad`] fills a caller-owned gradient slice in one pass; the
//! FIS owns its scratch buffers, so nothing allocates per call.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use crate::error::FisError;

mod kernels;
pub mod lanes;
use kernels::{
    fire_2x3, fire_impl, floor_and_refresh, grad_impl, pair_2x3, step_fixed, step_slice, Bufs, Dyn,
    Fixed,
};

/// Default lower bound kept on every width by [`Fis::apply_step`]. A width this small already
/// makes a membership function a near-spike; the gradient of Eq. 61 grows as $1/\sigma^3$, so
/// letting widths approach zero would make learning steps explode.
pub const DEFAULT_SIGMA_FLOOR: f64 = 1e-3;

/// Largest number of rules accepted, so that a typo (say 30 inputs) fails cleanly instead of
/// trying to allocate $h^n$ rules.
pub const MAX_RULES: usize = 1 << 20;

/// Which parameters a learning step changes (the paper's Table 1 "tuned parameters" column).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Tuned {
    /// Means, widths and consequents (QLFIS, RGFACL).
    All,
    /// Consequents only, premises fixed (FACL).
    Consequents,
}

impl std::str::FromStr for Tuned {
    type Err = FisError;
    /// `"all"` or `"consequents"`, the serde names.
    fn from_str(s: &str) -> Result<Self, FisError> {
        match s {
            "all" => Ok(Tuned::All),
            "consequents" => Ok(Tuned::Consequents),
            other => Err(FisError::UnknownTuned {
                found: other.to_string(),
            }),
        }
    }
}

/// A zero-order TSK fuzzy inference system with Gaussian MFs, product inference and the
/// centre-average defuzzifier. See the module documentation for the equations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "FisSpec", into = "FisSpec")]
pub struct Fis {
    n_inputs: usize,
    n_mfs: usize,
    /// `[means (H), sigmas (H), consequents (L)]`.
    params: Vec<f64>,
    sigma_floor: f64,
    scratch: Scratch,
}

/// Per-call working memory (not part of the model; equal for any two FIS of the same shape).
#[derive(Debug, Clone)]
struct Scratch {
    /// Shifted membership values, length H.
    mu: Vec<f64>,
    /// Shifted firing strengths, then reused for $(k_l - Z)\tilde\omega_l / \sum\tilde\omega$; length L.
    w: Vec<f64>,
    /// Per-MF sums over the rules it takes part in, length H.
    acc: Vec<f64>,
    /// $1/\sigma_j$, length H; derived from the widths, refreshed whenever they change.
    inv_sigma: Vec<f64>,
    /// The last firing of the 2x3 kernel (boxed: it is only needed by FACL and would otherwise
    /// double the size of a `Fis`).
    memo: Box<FireMemo>,
    /// Whether `memo` holds a firing taken at the current premises.
    memo_valid: bool,
    /// Whether firings are remembered: true until a step changes the premises. A learner that
    /// tunes premises (RGFACL, QLFIS) changes them every step, so remembering would only cost;
    /// one that tunes consequents only (FACL) evaluates its critic at $\mathbf s_{t+1}$ and
    /// then, one step later, at the same state again.
    remember: bool,
}

/// Shifted firing strengths and their sum at one input of a 2x3 FIS (the input kept as bits,
/// so a hit means the very same input).
#[derive(Debug, Clone, Copy)]
struct FireMemo {
    x: [u64; 2],
    w: [f64; 9],
    s: f64,
}

impl PartialEq for Scratch {
    fn eq(&self, _other: &Self) -> bool {
        true
    }
}

/// The serialised form of a [`Fis`]: plain fields, checked on the way in.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FisSpec {
    /// Number of inputs $n$.
    pub n_inputs: usize,
    /// Membership functions per input $h$.
    pub n_mfs: usize,
    /// Means, $H = nh$ values, input-major (Eq. 13 order).
    pub means: Vec<f64>,
    /// Widths, same order as the means.
    pub sigmas: Vec<f64>,
    /// Consequents $k_l$, $L = h^n$ values, first input slowest.
    pub consequents: Vec<f64>,
    /// Lower bound kept on widths by learning steps.
    #[serde(default = "default_floor")]
    pub sigma_floor: f64,
}

fn default_floor() -> f64 {
    DEFAULT_SIGMA_FLOOR
}

impl TryFrom<FisSpec> for Fis {
    type Error = FisError;
    fn try_from(s: FisSpec) -> Result<Self, FisError> {
        let mut fis = Fis::new(s.n_inputs, s.n_mfs, s.means, s.sigmas, s.consequents)?;
        fis.set_sigma_floor(s.sigma_floor)?;
        Ok(fis)
    }
}

impl From<Fis> for FisSpec {
    fn from(f: Fis) -> Self {
        FisSpec {
            n_inputs: f.n_inputs,
            n_mfs: f.n_mfs,
            means: f.means().to_vec(),
            sigmas: f.sigmas().to_vec(),
            consequents: f.consequents().to_vec(),
            sigma_floor: f.sigma_floor,
        }
    }
}

fn check_finite(field: &'static str, v: &[f64]) -> Result<(), FisError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(FisError::NonFinite {
            field,
            index,
            value: v[index],
        }),
        None => Ok(()),
    }
}

fn check_sigmas(v: &[f64]) -> Result<(), FisError> {
    check_finite("sigmas", v)?;
    match v.iter().position(|&s| s <= 0.0) {
        Some(index) => Err(FisError::NonPositiveSigma {
            index,
            value: v[index],
        }),
        None => Ok(()),
    }
}

fn check_len(field: &'static str, expected: usize, found: usize) -> Result<(), FisError> {
    if expected == found {
        Ok(())
    } else {
        Err(FisError::Length {
            field,
            expected,
            found,
        })
    }
}

/// $h^n$, or an error if it exceeds [`MAX_RULES`].
pub fn rule_count(n_inputs: usize, n_mfs: usize) -> Result<usize, FisError> {
    if n_inputs == 0 {
        return Err(FisError::NoInputs);
    }
    if n_mfs == 0 {
        return Err(FisError::NoMfs);
    }
    let mut l: usize = 1;
    for _ in 0..n_inputs {
        l = l
            .checked_mul(n_mfs)
            .filter(|&l| l <= MAX_RULES)
            .ok_or(FisError::TooManyRules { n_inputs, n_mfs })?;
    }
    Ok(l)
}

impl Fis {
    /// Build a FIS from its parameters. `means` and `sigmas` hold $H = nh$ values, input-major
    /// (MF $a$ of input $i$ at index $ih + a$); `consequents` holds $L = h^n$ values, first input
    /// slowest.
    ///
    /// ```
    /// use fuzzy_core::Fis;
    /// let mut fis = Fis::new(1, 2, vec![-1.0, 1.0], vec![1.0, 1.0], vec![0.0, 2.0]).unwrap();
    /// assert!((fis.eval(&[0.0]).unwrap() - 1.0).abs() < 1e-12);
    /// ```
    pub fn new(
        n_inputs: usize,
        n_mfs: usize,
        means: Vec<f64>,
        sigmas: Vec<f64>,
        consequents: Vec<f64>,
    ) -> Result<Self, FisError> {
        let l = rule_count(n_inputs, n_mfs)?;
        let h_total = n_inputs * n_mfs;
        check_len("means", h_total, means.len())?;
        check_len("sigmas", h_total, sigmas.len())?;
        check_len("consequents", l, consequents.len())?;
        check_finite("means", &means)?;
        check_sigmas(&sigmas)?;
        check_finite("consequents", &consequents)?;
        let mut params = means;
        params.extend_from_slice(&sigmas);
        params.extend_from_slice(&consequents);
        let mut fis = Fis {
            n_inputs,
            n_mfs,
            params,
            sigma_floor: DEFAULT_SIGMA_FLOOR,
            scratch: Scratch {
                mu: vec![0.0; h_total],
                w: vec![0.0; l],
                acc: vec![0.0; h_total],
                inv_sigma: vec![0.0; h_total],
                memo: Box::new(FireMemo {
                    x: [0; 2],
                    w: [0.0; 9],
                    s: 0.0,
                }),
                memo_valid: false,
                remember: true,
            },
        };
        fis.refresh_inv_sigma();
        Ok(fis)
    }

    fn refresh_inv_sigma(&mut self) {
        let ht = self.h_total();
        for (inv, s) in self
            .scratch
            .inv_sigma
            .iter_mut()
            .zip(&self.params[ht..2 * ht])
        {
            *inv = 1.0 / s;
        }
    }

    /// A FIS whose $h$ means are spread evenly over each input's range `(lo, hi)` (end points
    /// included) and whose widths make neighbouring MFs cross at $\mu = 1/2$:
    /// $\sigma = \Delta / (2\sqrt{\ln 2})$ with $\Delta$ the spacing of the means. With $h = 1$
    /// the single MF sits at the centre with $\sigma = (hi - lo)/(2\sqrt{\ln 2})$. All
    /// consequents start at `consequent`.
    pub fn grid(ranges: &[(f64, f64)], n_mfs: usize, consequent: f64) -> Result<Self, FisError> {
        let l = rule_count(ranges.len(), n_mfs)?;
        let mut means = Vec::with_capacity(ranges.len() * n_mfs);
        let mut sigmas = Vec::with_capacity(ranges.len() * n_mfs);
        let k = 2.0 * std::f64::consts::LN_2.sqrt();
        for (i, &(lo, hi)) in ranges.iter().enumerate() {
            if !(lo.is_finite() && hi.is_finite() && hi > lo) {
                return Err(FisError::BadRange { input: i, lo, hi });
            }
            if n_mfs == 1 {
                means.push(0.5 * (lo + hi));
                sigmas.push((hi - lo) / k);
            } else {
                let step = (hi - lo) / (n_mfs - 1) as f64;
                for a in 0..n_mfs {
                    means.push(lo + step * a as f64);
                    sigmas.push(step / k);
                }
            }
        }
        Fis::new(ranges.len(), n_mfs, means, sigmas, vec![consequent; l])
    }

    /// Number of inputs $n$.
    pub fn n_inputs(&self) -> usize {
        self.n_inputs
    }
    /// Membership functions per input $h$.
    pub fn n_mfs(&self) -> usize {
        self.n_mfs
    }
    /// Number of rules $L = h^n$.
    pub fn n_rules(&self) -> usize {
        self.scratch.w.len()
    }
    /// Number of parameters $2H + L$ (the length of a gradient).
    pub fn n_params(&self) -> usize {
        self.params.len()
    }
    fn h_total(&self) -> usize {
        self.n_inputs * self.n_mfs
    }
    /// Means $m_j$, input-major.
    pub fn means(&self) -> &[f64] {
        &self.params[..self.h_total()]
    }
    /// Widths $\sigma_j$, input-major.
    pub fn sigmas(&self) -> &[f64] {
        let h = self.h_total();
        &self.params[h..2 * h]
    }
    /// Consequents $k_l$, first input slowest.
    pub fn consequents(&self) -> &[f64] {
        &self.params[2 * self.h_total()..]
    }
    /// All parameters, `[means, sigmas, consequents]`.
    pub fn params(&self) -> &[f64] {
        &self.params
    }
    /// Split a gradient (or any parameter-shaped slice) into `(means, sigmas, consequents)`.
    pub fn split<'a>(&self, v: &'a [f64]) -> (&'a [f64], &'a [f64], &'a [f64]) {
        let h = self.h_total();
        (&v[..h], &v[h..2 * h], &v[2 * h..])
    }
    /// The lower bound [`Fis::apply_step`] keeps on every width.
    pub fn sigma_floor(&self) -> f64 {
        self.sigma_floor
    }
    /// Change the width floor; it must be finite and positive.
    pub fn set_sigma_floor(&mut self, floor: f64) -> Result<(), FisError> {
        if !(floor.is_finite() && floor > 0.0) {
            return Err(FisError::BadSigmaFloor { value: floor });
        }
        self.sigma_floor = floor;
        Ok(())
    }

    /// Replace all parameters at once (same layout as [`Fis::params`]), checked as in
    /// [`Fis::new`]. On error nothing changes.
    pub fn set_params(&mut self, params: &[f64]) -> Result<(), FisError> {
        check_len("params", self.params.len(), params.len())?;
        let h = self.h_total();
        check_finite("means", &params[..h])?;
        check_sigmas(&params[h..2 * h])?;
        check_finite("consequents", &params[2 * h..])?;
        self.params.copy_from_slice(params);
        self.refresh_inv_sigma();
        self.scratch.memo_valid = false;
        Ok(())
    }

    /// Replace the consequents, checked. On error nothing changes.
    pub fn set_consequents(&mut self, k: &[f64]) -> Result<(), FisError> {
        check_len("consequents", self.n_rules(), k.len())?;
        check_finite("consequents", k)?;
        let h = self.h_total();
        self.params[2 * h..].copy_from_slice(k);
        Ok(())
    }

    /// The incidence matrix $\xi_{j,l}$ (Eq. 60): $H \times L$, entry 1 when MF $j$ takes part in
    /// rule $l$. For $n = 2$, $h = 3$ it is the matrix of Eq. 93.
    pub fn incidence(&self) -> DMatrix<f64> {
        let (n, h, l) = (self.n_inputs, self.n_mfs, self.n_rules());
        let mut xi = DMatrix::zeros(n * h, l);
        for rule in 0..l {
            for i in 0..n {
                xi[(i * h + self.rule_mf(rule, i), rule)] = 1.0;
            }
        }
        xi
    }

    /// The MF index $a_i$ (0-based) that rule `rule` uses for input `input`.
    pub fn rule_mf(&self, rule: usize, input: usize) -> usize {
        let stride = self.n_mfs.pow((self.n_inputs - 1 - input) as u32);
        (rule / stride) % self.n_mfs
    }

    /// The output $Z(\mathbf s)$ of Eq. 14.
    #[inline]
    pub fn eval(&mut self, x: &[f64]) -> Result<f64, FisError> {
        self.with_firing(x, |w, s, k| {
            // The same expression, in the same order, as in `grad_impl`, so that `eval`
            // and `eval_grad` agree to the bit.
            let inv_s = 1.0 / s;
            let mut z = 0.0;
            for (w, k) in w.iter().zip(k) {
                z += w * inv_s * k;
            }
            z
        })
    }

    /// The normalised firing strengths $\Phi_l(\mathbf s)$ of Eq. 15, written into `out`
    /// (length $L$).
    pub fn normalized_firing(&mut self, x: &[f64], out: &mut [f64]) -> Result<(), FisError> {
        check_len("out", self.n_rules(), out.len())?;
        self.with_firing(x, |w, s, _| {
            for (o, w) in out.iter_mut().zip(w) {
                *o = w / s;
            }
        })
    }

    /// The output $Z(\mathbf s)$ and, in `grad` (length [`Fis::n_params`], layout
    /// `[means, sigmas, consequents]`), its exact gradient: Eqs. 77, 61 and 39. One pass, no
    /// allocation.
    #[inline]
    pub fn eval_grad(&mut self, x: &[f64], grad: &mut [f64]) -> Result<f64, FisError> {
        check_len("grad", self.params.len(), grad.len())?;
        let sc = &mut self.scratch;
        match (self.n_inputs, self.n_mfs) {
            (2, 3) => {
                // The paper's shape: the working memory lives on the stack with compile-time
                // sizes, so the kernel is fully unrolled and stays in registers.
                let (mut mu, mut w, mut acc) = ([0.0; 6], [0.0; 9], [0.0; 6]);
                let s = fire_2x3(&self.params, sc, &mut mu, &mut w, x)?;
                let bufs = Bufs {
                    inv_sigma: &sc.inv_sigma,
                    w: &mut w,
                    acc: &mut acc,
                };
                Ok(grad_impl(Fixed::<2, 3, 9>, &self.params, bufs, s, x, grad))
            }
            (n, h) => {
                let l = sc.w.len();
                let shape = Dyn { n, h, l };
                let s = fire_impl(shape, &self.params, &sc.inv_sigma, &mut sc.mu, &mut sc.w, x)?;
                let bufs = Bufs {
                    inv_sigma: &sc.inv_sigma,
                    w: &mut sc.w,
                    acc: &mut sc.acc,
                };
                Ok(grad_impl(shape, &self.params, bufs, s, x, grad))
            }
        }
    }

    /// [`Fis::eval_grad`] at two inputs with the same parameters, as one call: bit for bit the
    /// same outputs, gradients and errors as `eval_grad(xa, ga)` followed by
    /// `eval_grad(xb, gb)`. For the paper's shape the two evaluations run side by side (the
    /// residual-gradient critic needs $V$ and $\partial V/\partial\psi$ at both
    /// $\mathbf s_t$ and $\mathbf s_{t+1}$); other shapes make the two calls.
    #[inline]
    pub fn eval_grad_pair(
        &mut self,
        xa: &[f64],
        xb: &[f64],
        ga: &mut [f64],
        gb: &mut [f64],
    ) -> Result<(f64, f64), FisError> {
        if let (true, Ok(x0), Ok(x1), Ok(g0), Ok(g1), Ok(p)) = (
            self.n_inputs == 2 && self.n_mfs == 3,
            <&[f64; 2]>::try_from(xa),
            <&[f64; 2]>::try_from(xb),
            <&mut [f64; 21]>::try_from(&mut *ga),
            <&mut [f64; 21]>::try_from(&mut *gb),
            <&[f64; 21]>::try_from(&self.params[..]),
        ) {
            let inv: &[f64; 6] = (&self.scratch.inv_sigma[..6]).try_into().expect("2x3");
            if let Some(z) = pair_2x3(p, inv, [*x0, *x1], [g0, g1]) {
                return Ok(z);
            }
        }
        // Other shapes, wrong lengths, or an input the kernel refuses: the plain calls, which
        // also produce the errors in the documented order.
        let za = self.eval_grad(xa, ga)?;
        let zb = self.eval_grad(xb, gb)?;
        Ok((za, zb))
    }

    /// Fire the rules at `x` and hand the shifted firing strengths and their sum to `then`.
    #[inline(always)]
    fn with_firing<R>(
        &mut self,
        x: &[f64],
        then: impl FnOnce(&[f64], f64, &[f64]) -> R,
    ) -> Result<R, FisError> {
        let ht = self.h_total();
        let sc = &mut self.scratch;
        match (self.n_inputs, self.n_mfs) {
            (2, 3) => {
                let (mut mu, mut w) = ([0.0; 6], [0.0; 9]);
                let s = fire_2x3(&self.params, sc, &mut mu, &mut w, x)?;
                Ok(then(&w, s, &self.params[2 * ht..]))
            }
            (n, h) => {
                let l = sc.w.len();
                let s = fire_impl(
                    Dyn { n, h, l },
                    &self.params,
                    &sc.inv_sigma,
                    &mut sc.mu,
                    &mut sc.w,
                    x,
                )?;
                Ok(then(&sc.w, s, &self.params[2 * ht..]))
            }
        }
    }

    /// One learning step $\psi \leftarrow \psi + \text{scale}\cdot g$ on the parameters selected
    /// by `tuned`, then every width is raised to at least [`Fis::sigma_floor`]. A non-finite
    /// scale or a step that would make any parameter non-finite is rejected and nothing changes.
    #[inline]
    pub fn apply_step(&mut self, scale: f64, grad: &[f64], tuned: Tuned) -> Result<(), FisError> {
        check_len("grad", self.params.len(), grad.len())?;
        if !scale.is_finite() {
            return Err(FisError::NonFiniteStep {
                index: 0,
                value: scale,
            });
        }
        let ht = self.h_total();
        let start = match tuned {
            Tuned::All => 0,
            Tuned::Consequents => 2 * ht,
        };
        // The paper's shape gets compile-time lengths (21 or 9 parameters), so both passes
        // unroll; the arithmetic is the same either way.
        let stepped = match (
            <&mut [f64; 21]>::try_from(&mut self.params[..]),
            <&[f64; 21]>::try_from(grad),
        ) {
            (Ok(p), Ok(g)) if ht == 6 => match tuned {
                Tuned::All => step_fixed(p, g, scale),
                Tuned::Consequents => match (p.last_chunk_mut::<9>(), g.last_chunk::<9>()) {
                    (Some(p), Some(g)) => step_fixed(p, g, scale),
                    _ => step_slice(&mut p[12..], &g[12..], scale),
                },
            },
            _ => step_slice(&mut self.params[start..], &grad[start..], scale),
        };
        if let Err(i) = stepped {
            return Err(FisError::NonFiniteStep {
                index: start + i,
                value: grad[start + i],
            });
        }
        if start < 2 * ht {
            self.scratch.memo_valid = false;
            self.scratch.remember = false;
            let (floor, inv) = (self.sigma_floor, &mut self.scratch.inv_sigma[..]);
            if ht == 6 {
                floor_and_refresh(&mut self.params[6..12], &mut inv[..6], floor);
            } else {
                floor_and_refresh(&mut self.params[ht..2 * ht], inv, floor);
            }
        }
        Ok(())
    }

    /// One learning step with one scale for the premises (means and widths) and another for the
    /// consequents: $m, \sigma \mathrel{+}= \text{premise}\cdot g$, $k \mathrel{+}= \text{consequent}\cdot g$.
    /// `premise = None` leaves the premises alone (FACL). Widths are then raised to at least
    /// [`Fis::sigma_floor`]. Non-finite scales, or a step that would make any parameter
    /// non-finite, are rejected and nothing changes. With equal scales (or no premise step) this
    /// is exactly [`Fis::apply_step`], which it then calls.
    pub fn apply_split_step(
        &mut self,
        premise: Option<f64>,
        consequent: f64,
        grad: &[f64],
    ) -> Result<(), FisError> {
        let prem_scale = match premise {
            None => return self.apply_step(consequent, grad, Tuned::Consequents),
            Some(p) if p.to_bits() == consequent.to_bits() => {
                return self.apply_step(consequent, grad, Tuned::All)
            }
            Some(p) => p,
        };
        check_len("grad", self.params.len(), grad.len())?;
        for scale in [prem_scale, consequent] {
            if !scale.is_finite() {
                return Err(FisError::NonFiniteStep {
                    index: 0,
                    value: scale,
                });
            }
        }
        let ht = self.h_total();
        {
            // A branch-free check first (it vectorises); the index is looked for only on failure.
            let (p_prem, p_cons) = self.params.split_at(2 * ht);
            let (g_prem, g_cons) = grad.split_at(2 * ht);
            let ok = |ps: &[f64], gs: &[f64], scale: f64| {
                ps.iter()
                    .zip(gs)
                    .fold(true, |ok, (p, g)| ok & (p + scale * g).is_finite())
            };
            if !(ok(p_prem, g_prem, prem_scale) && ok(p_cons, g_cons, consequent)) {
                let scale_at = |i: usize| if i < 2 * ht { prem_scale } else { consequent };
                let i = (0..self.params.len())
                    .find(|&i| !(self.params[i] + scale_at(i) * grad[i]).is_finite())
                    .unwrap_or(0);
                return Err(FisError::NonFiniteStep {
                    index: i,
                    value: grad[i],
                });
            }
        }
        let (prem, cons) = self.params.split_at_mut(2 * ht);
        let (g_prem, g_cons) = grad.split_at(2 * ht);
        for (p, g) in prem.iter_mut().zip(g_prem) {
            *p += prem_scale * g;
        }
        for (p, g) in cons.iter_mut().zip(g_cons) {
            *p += consequent * g;
        }
        self.scratch.memo_valid = false;
        self.scratch.remember = false;
        let (floor, inv) = (self.sigma_floor, &mut self.scratch.inv_sigma[..]);
        floor_and_refresh(&mut self.params[ht..2 * ht], inv, floor);
        Ok(())
    }
}
