//! `K` FIS of the paper's 2-input, 3-MF shape side by side, in structure-of-arrays form: lane
//! `l` of every array belongs to FIS `l`. Each lane performs exactly the IEEE operations, in
//! exactly the order, of the scalar kernels ([`super::Fis::eval_grad`], [`super::Fis::eval`],
//! [`super::Fis::apply_step`]), so every lane's bits are those of its own scalar FIS; lanes are
//! never mixed. Lanes are stored next to each other so the compiler runs them in SIMD
//! registers.
//!
//! Failure (a non-finite input, an input too far from every mean, a non-finite step) is
//! reported per lane; the error itself is the scalar path's ([`Fis2x3Lanes::lane_fis`] gives
//! the lane's scalar FIS to reproduce it with).

use rgfacl_math as math;

use super::{Fis, FisError, Tuned};

/// Parameters of a 2x3 FIS: 6 means, 6 widths, 9 consequents.
pub const N_PARAMS: usize = 21;

/// A parameter-shaped array of lanes: `g[i][l]` is parameter `i` of lane `l`.
pub type LaneParams<const K: usize> = [[f64; K]; N_PARAMS];

/// `K` FIS of the 2x3 shape, one per lane.
#[derive(Debug, Clone)]
pub struct Fis2x3Lanes<const K: usize> {
    /// `[means (6), sigmas (6), consequents (9)]`, lane-wise.
    p: LaneParams<K>,
    /// $1/\sigma_j$, lane-wise (refreshed after every width change, as the scalar FIS does).
    inv: [[f64; K]; 6],
    floor: [f64; K],
}

/// [`math::exp`] of every element, lane-wise: one [`math::exp_lanes`] call over all rows for
/// 4 or 8 lanes (a loop the compiler runs in full-width registers), row by row otherwise.
#[inline(always)]
fn exp_rows<const K: usize>(mu: &mut [[f64; K]; 6]) {
    let flat = mu.as_flattened_mut();
    if let Ok(v) = <&mut [f64; 48]>::try_from(&mut *flat) {
        math::exp_lanes(v);
    } else if let Ok(v) = <&mut [f64; 24]>::try_from(&mut *flat) {
        math::exp_lanes(v);
    } else {
        for row in mu.iter_mut() {
            math::exp_lanes(row);
        }
    }
}

/// Firing at `K` inputs: shifted firing strengths, their sums, and whether each lane fired
/// (finite input, some exponent finite).
struct Firing<const K: usize> {
    w: [[f64; K]; 9],
    s: [f64; K],
    ok: [bool; K],
}

impl<const K: usize> Fis2x3Lanes<K> {
    /// The lanes of `fis` (one FIS per lane, `fis.len() == K`); `None` unless every one has
    /// 2 inputs and 3 MFs.
    pub fn from_fis(fis: &[&Fis]) -> Option<Self> {
        if fis.len() != K || fis.iter().any(|f| f.n_inputs() != 2 || f.n_mfs() != 3) {
            return None;
        }
        let mut p = [[0.0; K]; N_PARAMS];
        let mut inv = [[0.0; K]; 6];
        let mut floor = [0.0; K];
        for (l, f) in fis.iter().enumerate() {
            for (i, v) in f.params().iter().enumerate() {
                p[i][l] = *v;
            }
            for (j, v) in f.scratch.inv_sigma.iter().enumerate() {
                inv[j][l] = *v;
            }
            floor[l] = f.sigma_floor();
        }
        Some(Fis2x3Lanes { p, inv, floor })
    }

    /// Put `fis` (2 inputs, 3 MFs) into lane `l`; `false`, changing nothing, for another shape.
    pub fn load_lane(&mut self, l: usize, fis: &Fis) -> bool {
        if fis.n_inputs() != 2 || fis.n_mfs() != 3 {
            return false;
        }
        for (i, v) in fis.params().iter().enumerate() {
            self.p[i][l] = *v;
        }
        for (j, v) in fis.scratch.inv_sigma.iter().enumerate() {
            self.inv[j][l] = *v;
        }
        self.floor[l] = fis.sigma_floor();
        true
    }

    /// The parameters of lane `l`, `[means, sigmas, consequents]`.
    pub fn lane_params(&self, l: usize) -> [f64; N_PARAMS] {
        std::array::from_fn(|i| self.p[i][l])
    }

    /// Write lane `l`'s parameters into `fis` (the FIS it came from): its parameters, cached
    /// reciprocals and memo then are what the scalar path would have left.
    pub fn store_lane(&self, l: usize, fis: &mut Fis) {
        let p = self.lane_params(l);
        if fis.params[..12] != p[..12] {
            // The premises moved: the scalar steps dropped the memo and stopped remembering.
            fis.scratch.memo_valid = false;
            fis.scratch.remember = false;
        }
        fis.params.copy_from_slice(&p);
        fis.refresh_inv_sigma();
    }

    /// Lane `l` as a scalar FIS (to reproduce a lane's error with the scalar path).
    pub fn lane_fis(&self, l: usize, like: &Fis) -> Fis {
        let mut f = like.clone();
        self.store_lane(l, &mut f);
        f
    }

    /// Exponents, memberships, firing strengths and their sums, as `fire_impl` and
    /// `pair_2x3` compute them.
    #[inline(always)]
    fn fire(&self, x: &[[f64; K]; 2]) -> Firing<K> {
        let m = &self.p[..6];
        let inv = &self.inv;
        let mut ok = [true; K];
        for i in 0..2 {
            for l in 0..K {
                ok[l] &= x[i][l].is_finite();
            }
        }
        let mut mu = [[0.0f64; K]; 6];
        for i in 0..2 {
            let mut emax = [f64::NEG_INFINITY; K];
            for j in 3 * i..3 * i + 3 {
                for l in 0..K {
                    let d = (x[i][l] - m[j][l]) * inv[j][l];
                    let e = -(d * d);
                    mu[j][l] = e;
                    emax[l] = emax[l].max(e);
                }
            }
            for l in 0..K {
                ok[l] &= emax[l].is_finite();
            }
            for row in &mut mu[3 * i..3 * i + 3] {
                for l in 0..K {
                    row[l] -= emax[l];
                }
            }
        }
        exp_rows(&mut mu);
        let mut w = [[0.0f64; K]; 9];
        let mut s = [-0.0f64; K];
        for r in 0..9 {
            for l in 0..K {
                w[r][l] = 1.0 * mu[r / 3][l] * mu[3 + r % 3][l];
                s[l] += w[r][l];
            }
        }
        Firing { w, s, ok }
    }

    /// The outputs $Z$ at `x` (lane-wise), bit for bit [`Fis::eval`]; `ok[l]` false where the
    /// scalar call would fail (the values there are meaningless).
    #[inline(always)]
    pub fn eval(&self, x: &[[f64; K]; 2], z: &mut [f64; K]) -> [bool; K] {
        let f = self.fire(x);
        let k = &self.p[12..];
        let mut inv_s = [0.0f64; K];
        for l in 0..K {
            inv_s[l] = 1.0 / f.s[l];
            z[l] = 0.0;
        }
        for r in 0..9 {
            for l in 0..K {
                z[l] += f.w[r][l] * inv_s[l] * k[r][l];
            }
        }
        f.ok
    }

    /// Outputs and gradients at `x` (lane-wise), bit for bit [`Fis::eval_grad`]; `ok` as in
    /// [`Fis2x3Lanes::eval`].
    #[inline(always)]
    pub fn eval_grad(
        &self,
        x: &[[f64; K]; 2],
        z: &mut [f64; K],
        g: &mut LaneParams<K>,
    ) -> [bool; K] {
        let Firing { mut w, s, ok } = self.fire(x);
        let (m, k, inv) = (&self.p[..6], &self.p[12..], &self.inv);
        let mut inv_s = [0.0f64; K];
        for l in 0..K {
            inv_s[l] = 1.0 / s[l];
            z[l] = 0.0;
        }
        for r in 0..9 {
            for l in 0..K {
                let phi = w[r][l] * inv_s[l];
                g[12 + r][l] = phi; // Eq. 39
                z[l] += phi * k[r][l];
            }
        }
        for r in 0..9 {
            for l in 0..K {
                w[r][l] = (k[r][l] - z[l]) * w[r][l] * inv_s[l];
            }
        }
        // Per-MF sums in `grad_impl`'s order (see `pair_2x3`).
        let mut acc = [[0.0f64; K]; 6];
        for a in 0..3 {
            for l in 0..K {
                let mut t = 0.0;
                for outer in [0, 3, 6] {
                    t += -0.0 + w[outer + a][l];
                }
                acc[3 + a][l] = t;
                acc[a][l] = 0.0 + (-0.0 + w[3 * a][l] + w[3 * a + 1][l] + w[3 * a + 2][l]);
            }
        }
        for j in 0..6 {
            for l in 0..K {
                let dx = x[j / 3][l] - m[j][l];
                let t = 2.0 * dx * inv[j][l] * inv[j][l] * acc[j][l];
                g[j][l] = t; // Eq. 77
                g[6 + j][l] = t * dx * inv[j][l]; // Eq. 61
            }
        }
        ok
    }

    /// The error of a refused step on lane `l`, as [`Fis::apply_step`] names it.
    #[cold]
    #[inline(never)]
    fn step_error(&self, l: usize, scale: f64, g: &LaneParams<K>, start: usize) -> FisError {
        if !scale.is_finite() {
            return FisError::NonFiniteStep {
                index: 0,
                value: scale,
            };
        }
        let i = (start..N_PARAMS)
            .find(|&i| !(self.p[i][l] + scale * g[i][l]).is_finite())
            .unwrap_or(start);
        FisError::NonFiniteStep {
            index: i,
            value: g[i][l],
        }
    }

    /// [`Fis::apply_step`] on every lane where `active`: `psi += scale * g` on the parameters
    /// `tuned` selects, then the width floor and the reciprocals. A lane whose scale or new
    /// values would be non-finite is left unchanged and gets the scalar path's error.
    #[inline(always)]
    pub fn apply_step(
        &mut self,
        scale: &[f64; K],
        g: &LaneParams<K>,
        tuned: Tuned,
        active: &[bool; K],
    ) -> [Option<FisError>; K] {
        let start = match tuned {
            Tuned::All => 0,
            Tuned::Consequents => 12,
        };
        // The finiteness of every new value first (not kept), then the values again, the
        // same operations, where the lane commits.
        let mut fin = [true; K];
        for i in start..N_PARAMS {
            for l in 0..K {
                fin[l] &= (self.p[i][l] + scale[l] * g[i][l]).is_finite();
            }
        }
        let mut errs: [Option<FisError>; K] = std::array::from_fn(|_| None);
        let mut commit = [false; K];
        for l in 0..K {
            commit[l] = active[l] && fin[l] && scale[l].is_finite();
            if active[l] && !commit[l] {
                errs[l] = Some(self.step_error(l, scale[l], g, start));
            }
        }
        for i in start..N_PARAMS {
            for l in 0..K {
                let v = self.p[i][l] + scale[l] * g[i][l];
                self.p[i][l] = if commit[l] { v } else { self.p[i][l] };
            }
        }
        if start == 0 {
            for j in 6..12 {
                for l in 0..K {
                    // Branch-free: floored and refreshed where the lane committed.
                    let s = self.p[j][l];
                    let f = if s < self.floor[l] { self.floor[l] } else { s };
                    let inv = 1.0 / f;
                    self.p[j][l] = if commit[l] { f } else { s };
                    self.inv[j - 6][l] = if commit[l] { inv } else { self.inv[j - 6][l] };
                }
            }
        }
        errs
    }
}
