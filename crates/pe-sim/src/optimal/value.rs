//! A solved value grid: interpolation, the value of two poses, and the one-step lookahead the
//! optimal players steer by.

use serde::{Deserialize, Serialize};

use super::grid::PolarGrid;
use super::model::{Next, Relative, RelativeModel};
use super::solve::{controls, law_steer, Opponent, SolveSpec, SolveStats};
use crate::config::{CaptureTime, GameConfig};
use crate::dynamics::CarState;

/// The minimum capture time on a polar grid, against one [`Opponent`].
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ValueGrid {
    /// The game solved.
    pub config: GameConfig,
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
}

impl ValueGrid {
    pub(crate) fn new(
        config: GameConfig,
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
                residual: f64::INFINITY,
                converged: false,
                seconds: 0.0,
                nodes: grid.len(),
            },
        }
    }

    /// The interpolated value (s, steps $\times T$) at a relative state: 0 inside the capture
    /// radius, extended linearly beyond the grid (see [`super::solve`]). Escapes read as
    /// `v_cap` or more.
    pub fn value_rel(&self, s: &Relative) -> f64 {
        let r = s.distance();
        if r < self.config.capture_radius {
            return 0.0;
        }
        let st = self.grid.stencil(r, s.bearing(), s.psi);
        let mut acc = 0.0;
        for c in 0..8 {
            acc += st.w[c] * self.values[st.idx[c] as usize];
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
    fn q(&self, model: &RelativeModel, s: &Relative, u_p: f64, u_e: f64) -> f64 {
        match model.step(s, u_p, u_e) {
            Next::Captured => self.config.dt,
            Next::At(n) => self.config.dt + self.value_rel(&n),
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
                .map(|&u_e| self.q(&model, s, u_p, u_e))
                .fold(f64::NEG_INFINITY, f64::max);
            if worst < best.0 {
                best = (worst, u_p);
            }
        }
        best.1
    }

    /// The evader's steering at `s` by one-step lookahead: the max over its controls of the min
    /// over the pursuer's.
    pub fn evader_steer(&self, s: &Relative) -> f64 {
        let model = RelativeModel::new(&self.config);
        let up = self.pursuer_controls();
        let mut best = (f64::NEG_INFINITY, 0.0);
        for u_e in self.evader_controls() {
            let worst = up
                .iter()
                .map(|&u_p| self.q(&model, s, u_p, u_e))
                .fold(f64::INFINITY, f64::min);
            if worst > best.0 {
                best = (worst, u_e);
            }
        }
        best.1
    }
}
