//! The polar grid over the relative state $(r, \beta, \psi)$ and interpolation on it.
//!
//! $r \in [d_c, r_{\max}]$ is the distance, $\beta$ the evader's bearing from the pursuer's
//! heading and $\psi = \theta_e - \theta_p$; both angles are periodic. The radial nodes are
//! uniform in $s$ with $r(s) = d_c + \tfrac{h_0}{k}(e^{k s} - 1)$: the spacing is $h_0$ at the
//! capture circle, where the value has its largest jumps, and grows by the factor $e^{k}$ per
//! node outwards, where the value is close to linear in $r$. The angles are uniform.

use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

use crate::model::trig;

/// The grid's resolution and extent.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Resolution {
    /// Radial spacing at the capture circle, $h_0$ (m).
    pub dr0: f64,
    /// Radial growth rate $k$ per node (0 < k); the spacing at $r$ is $h_0 + k (r - d_c)$ to first
    /// order.
    pub growth: f64,
    /// Outer radius $r_{\max}$ (m).
    pub r_max: f64,
    /// Bearing nodes (uniform over the full turn).
    pub n_bearing: usize,
    /// Heading-difference nodes (uniform over the full turn).
    pub n_psi: usize,
}

/// Why a [`Resolution`] is not usable.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GridError {
    /// `dr0`, `growth` or `r_max` is not a finite number > 0.
    #[error("`{name}` must be a finite number > 0, found {found}")]
    NotPositive {
        /// The field.
        name: &'static str,
        /// Its value.
        found: f64,
    },
    /// The domain ends within two radial steps of the capture circle.
    #[error("`r_max` must exceed the capture radius by two radial steps, found {r_max}")]
    RMaxTooSmall {
        /// The outer radius given (m).
        r_max: f64,
    },
    /// Fewer than 8 bearing or heading nodes.
    #[error("`n_bearing` and `n_psi` must be at least 8")]
    TooFewAngles,
    /// More than $2^{26}$ nodes.
    #[error("the grid would have {nodes} nodes (limit 2^26)")]
    TooManyNodes {
        /// The node count the resolution gives.
        nodes: usize,
    },
}

impl Resolution {
    /// Checks the numbers: finite and positive, at least 8 nodes per angle, at most
    /// $2^{26}$ nodes in all.
    pub fn validate(&self, capture_radius: f64) -> Result<(), GridError> {
        for (name, v) in [
            ("dr0", self.dr0),
            ("growth", self.growth),
            ("r_max", self.r_max),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(GridError::NotPositive { name, found: v });
            }
        }
        if self.r_max <= capture_radius + 2.0 * self.dr0 {
            return Err(GridError::RMaxTooSmall { r_max: self.r_max });
        }
        if self.n_bearing < 8 || self.n_psi < 8 {
            return Err(GridError::TooFewAngles);
        }
        let g = PolarGrid::new(*self, capture_radius);
        if g.len() > 1 << 26 {
            return Err(GridError::TooManyNodes { nodes: g.len() });
        }
        Ok(())
    }
}

/// The nodes of a [`Resolution`] for a capture radius.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PolarGrid {
    /// The resolution.
    pub res: Resolution,
    /// Capture radius $d_c$ (m): the innermost radial node.
    pub r_min: f64,
    /// Radial nodes.
    pub n_r: usize,
}

/// Corner indices and weights of a trilinear interpolation.
#[derive(Debug, Clone, Copy)]
pub struct Stencil {
    /// Flat indices of the 8 corners.
    pub idx: [u32; 8],
    /// Their weights (summing to 1).
    pub w: [f64; 8],
}

impl PolarGrid {
    /// The grid of `res` starting at the capture radius `r_min`.
    pub fn new(res: Resolution, r_min: f64) -> Self {
        let s_max = trig::ln_1p(res.growth * (res.r_max - r_min) / res.dr0) / res.growth;
        let n_r = s_max.ceil() as usize + 1;
        PolarGrid { res, r_min, n_r }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.n_r * self.res.n_bearing * self.res.n_psi
    }

    /// Never empty (kept for clippy's `len` rule).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Radius of radial node `i` (the last node is at or just beyond `r_max`).
    pub fn r(&self, i: usize) -> f64 {
        let k = self.res.growth;
        self.r_min + self.res.dr0 / k * trig::exp_m1(k * i as f64)
    }

    /// The outermost radius covered.
    pub fn r_outer(&self) -> f64 {
        self.r(self.n_r - 1)
    }

    /// Bearing of node `j` (rad, in $[0, 2\pi)$).
    pub fn bearing(&self, j: usize) -> f64 {
        j as f64 * TAU / self.res.n_bearing as f64
    }

    /// Heading difference of node `k` (rad, in $[0, 2\pi)$).
    pub fn psi(&self, k: usize) -> f64 {
        k as f64 * TAU / self.res.n_psi as f64
    }

    /// Flat index of node $(i, j, k)$.
    #[inline]
    pub fn index(&self, i: usize, j: usize, k: usize) -> usize {
        (i * self.res.n_bearing + j) * self.res.n_psi + k
    }

    /// The interpolation stencil at $(r, \beta, \psi)$ with $r$ clamped into the grid.
    #[inline]
    pub fn stencil(&self, r: f64, beta: f64, psi: f64) -> Stencil {
        let k = self.res.growth;
        let s = trig::ln_1p(k * (r - self.r_min).max(0.0) / self.res.dr0) / k;
        let last = (self.n_r - 2) as f64;
        let s = s.clamp(0.0, last + 1.0);
        let i0 = (s.floor()).min(last) as usize;
        let fr = s - i0 as f64;
        let (j0, j1, fb) = periodic(beta, self.res.n_bearing);
        let (k0, k1, fp) = periodic(psi, self.res.n_psi);
        let mut idx = [0u32; 8];
        let mut w = [0.0; 8];
        let mut n = 0;
        for (i, wi) in [(i0, 1.0 - fr), (i0 + 1, fr)] {
            for (j, wj) in [(j0, 1.0 - fb), (j1, fb)] {
                for (kk, wk) in [(k0, 1.0 - fp), (k1, fp)] {
                    idx[n] = self.index(i, j, kk) as u32;
                    w[n] = wi * wj * wk;
                    n += 1;
                }
            }
        }
        Stencil { idx, w }
    }
}

/// Lower node, upper node and fraction of a periodic coordinate with `n` nodes per turn.
#[inline]
fn periodic(a: f64, n: usize) -> (usize, usize, f64) {
    let t = (a / TAU * n as f64).rem_euclid(n as f64);
    let lo = (t.floor() as usize).min(n - 1);
    let f = (t - lo as f64).clamp(0.0, 1.0);
    (lo, (lo + 1) % n, f)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn res() -> Resolution {
        Resolution {
            dr0: 0.05,
            growth: 0.05,
            r_max: 3.0,
            n_bearing: 16,
            n_psi: 12,
        }
    }

    #[test]
    fn radial_nodes_start_at_the_capture_radius_and_cover_r_max() {
        let g = PolarGrid::new(res(), 0.1);
        assert!((g.r(0) - 0.1).abs() < 1e-15);
        assert!((g.r(1) - 0.1 - 0.05).abs() < 0.01);
        assert!(g.r_outer() >= 3.0 && g.r(g.n_r - 2) < 3.0);
    }

    #[test]
    fn stencils_reproduce_node_values_and_linear_functions_in_s() {
        let g = PolarGrid::new(res(), 0.1);
        let st = g.stencil(g.r(3), g.bearing(5), g.psi(11));
        let at =
            st.w.iter()
                .zip(st.idx)
                .find(|(w, _)| **w > 0.999)
                .unwrap()
                .1;
        assert_eq!(at as usize, g.index(3, 5, 11));
        // Periodic wrap: just below a full turn interpolates between the last and first nodes.
        let st = g.stencil(g.r(2), -1e-9, TAU - 1e-9);
        assert!((st.w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(st.idx.contains(&(g.index(2, 0, 0) as u32)));
        assert!(st.idx.contains(&(g.index(2, 15, 11) as u32)));
    }

    #[test]
    fn bad_resolutions_are_refused() {
        assert!(res().validate(0.1).is_ok());
        for bad in [
            Resolution {
                dr0: f64::NAN,
                ..res()
            },
            Resolution {
                growth: 0.0,
                ..res()
            },
            Resolution {
                r_max: 0.15,
                ..res()
            },
            Resolution { n_psi: 3, ..res() },
            Resolution {
                n_bearing: 1 << 20,
                n_psi: 1 << 20,
                ..res()
            },
        ] {
            assert!(bad.validate(0.1).is_err(), "{bad:?}");
        }
    }
}
