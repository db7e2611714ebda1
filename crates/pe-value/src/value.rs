//! A solved value grid: interpolation, the value of two poses, and the one-step lookahead the
//! optimal players steer by.

use serde::{Deserialize, Serialize};

use crate::grid::PolarGrid;
use crate::model::{Next, Relative, RelativeModel};
use crate::solve::{controls, law_steer, Opponent, SolveSpec, SolveStats};
use pe_sim::config::{CaptureTime, CheckedGameConfig};
use pe_sim::dynamics::CarState;

/// How a value between nodes is read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reading {
    /// Trilinear interpolation.
    Interpolated,
    /// The least of the surrounding nodes (the evader's cautious reading: it does not count on
    /// the high side of a jump the grid has smeared).
    Least,
    /// The greatest of the surrounding nodes (the pursuer's cautious reading).
    Greatest,
}

/// The minimum capture time on a polar grid, against one [`Opponent`].
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ValueGrid {
    /// The game solved.
    pub config: CheckedGameConfig,
    /// How it was solved.
    pub spec: SolveSpec,
    /// Against whom.
    pub opponent: Opponent,
    /// The nodes.
    pub grid: PolarGrid,
    /// Node values (s), steps $\times T$ to capture; `spec.v_cap` marks an escape.
    #[serde(skip)]
    pub values: Vec<f64>,
    /// How the solve went.
    pub stats: SolveStats,
    /// How the pursuer's lookahead reads the grid.
    #[serde(skip, default = "interpolated")]
    pub pursuer_reading: Reading,
    /// How the evader's lookahead reads the grid.
    #[serde(skip, default = "least")]
    pub evader_reading: Reading,
    /// Samples the evader looks ahead (at least 1).
    #[serde(skip, default = "one")]
    pub evader_depth: usize,
}

fn one() -> usize {
    1
}

fn interpolated() -> Reading {
    Reading::Interpolated
}

fn least() -> Reading {
    Reading::Least
}

impl ValueGrid {
    pub(crate) fn new(
        config: CheckedGameConfig,
        spec: SolveSpec,
        opponent: Opponent,
        grid: PolarGrid,
        values: Vec<f64>,
    ) -> Self {
        ValueGrid {
            config,
            spec,
            opponent,
            grid,
            values,
            stats: SolveStats {
                sweeps: 0,
                residual: f64::MAX,
                converged: false,
                seconds: 0.0,
                nodes: grid.len(),
            },
            pursuer_reading: Reading::Interpolated,
            evader_reading: Reading::Least,
            evader_depth: 1,
        }
    }

    /// The interpolated value (s, steps $\times T$) at a relative state: 0 inside the capture
    /// radius, extended linearly beyond the grid (see [the solver](mod@super::solve)). Escapes read as
    /// `v_cap` or more.
    pub fn value_rel(&self, s: &Relative) -> f64 {
        self.value_rel_as(s, Reading::Interpolated)
    }

    /// [`ValueGrid::value_rel`] read one of three ways (see [`Reading`]).
    pub fn value_rel_as(&self, s: &Relative, how: Reading) -> f64 {
        let r = s.distance();
        if r < self.config.capture_radius {
            return 0.0;
        }
        let st = self.grid.stencil(r, s.bearing(), s.psi);
        let mut acc = match how {
            Reading::Interpolated => 0.0,
            Reading::Least => f64::INFINITY,
            Reading::Greatest => f64::NEG_INFINITY,
        };
        for c in 0..8 {
            let v = self.values[st.idx[c] as usize];
            match how {
                Reading::Interpolated => acc += st.w[c] * v,
                Reading::Least if st.w[c] > 0.0 => acc = acc.min(v),
                Reading::Greatest if st.w[c] > 0.0 => acc = acc.max(v),
                _ => {}
            }
        }
        let outer = self.grid.r_outer();
        if r > outer {
            acc += (r - outer) / (self.config.pursuer.speed - self.config.evader.speed);
        }
        acc
    }

    /// The capture time (s) from two poses, counted as the game counts it (the config's
    /// `capture_time`); `f64::INFINITY` where the evader escapes.
    pub fn value(&self, pursuer: &CarState, evader: &CarState) -> f64 {
        let v = self.value_rel(&Relative::of(pursuer, evader));
        if v >= self.spec.v_cap {
            f64::INFINITY
        } else if v > 0.0 && self.config.capture_time == CaptureTime::StepsPlusOne {
            v + self.config.dt
        } else {
            v
        }
    }

    /// The pursuer's steering values.
    pub fn pursuer_controls(&self) -> Vec<f64> {
        controls(self.config.pursuer.max_steer, self.spec.pursuer_controls)
    }

    /// The evader's steering values.
    pub fn evader_controls(&self) -> Vec<f64> {
        controls(self.config.evader.max_steer, self.spec.evader_controls)
    }

    /// $T + V(\text{next})$ (or $T$ on capture) for one pair of steering values.
    fn q(&self, model: &RelativeModel, s: &Relative, u_p: f64, u_e: f64, how: Reading) -> f64 {
        match model.step(s, u_p, u_e) {
            Next::Captured => self.config.dt,
            Next::At(n) => self.config.dt + self.value_rel_as(&n, how),
        }
    }

    /// The pursuer's steering at `s` by one-step lookahead: the min over its controls of the
    /// max over the evader's (or of the evader law's steering, for a best-response grid).
    pub fn pursuer_steer(&self, s: &Relative) -> f64 {
        let model = RelativeModel::new(&self.config);
        let ue = match self.opponent {
            Opponent::Optimal => self.evader_controls(),
            Opponent::Law(law) => vec![law_steer(&self.config, law, s)],
        };
        let mut best = (f64::INFINITY, 0.0);
        for u_p in self.pursuer_controls() {
            let worst = ue
                .iter()
                .map(|&u_e| self.q(&model, s, u_p, u_e, self.pursuer_reading))
                .fold(f64::NEG_INFINITY, f64::max);
            if worst < best.0 {
                best = (worst, u_p);
            }
        }
        best.1
    }

    /// The evader's steering at `s` by lookahead over `evader_depth` samples: the max over its
    /// controls of the min over the pursuer's, recursively, reading the grid at the leaves.
    pub fn evader_steer(&self, s: &Relative) -> f64 {
        let model = RelativeModel::new(&self.config);
        let up = self.pursuer_controls();
        let ue = self.evader_controls();
        self.evader_search(&model, &up, &ue, s, self.evader_depth.max(1))
            .1
    }

    fn evader_search(
        &self,
        model: &RelativeModel,
        up: &[f64],
        ue: &[f64],
        s: &Relative,
        depth: usize,
    ) -> (f64, f64) {
        let mut best = (f64::NEG_INFINITY, 0.0);
        for &u_e in ue {
            let mut least = f64::INFINITY;
            for &u_p in up {
                let v = match model.step(s, u_p, u_e) {
                    Next::Captured => self.config.dt,
                    Next::At(n) if depth <= 1 => {
                        self.config.dt + self.value_rel_as(&n, self.evader_reading)
                    }
                    Next::At(n) => {
                        self.config.dt + self.evader_search(model, up, ue, &n, depth - 1).0
                    }
                };
                least = least.min(v);
                if least <= best.0 {
                    break;
                }
            }
            if least > best.0 {
                best = (least, u_e);
            }
        }
        best
    }
}
