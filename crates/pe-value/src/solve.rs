//! Semi-Lagrangian value iteration for the minimum capture time.
//!
//! For every node $s$ of the [`PolarGrid`] the discrete Isaacs equation of the sampled game is
//!
//! $$ V(s) = \min_{u_p \in U_p} \max_{u_e \in U_e} \Bigl[ T + \mathbb 1_{\text{not captured}}\thinspace
//!      V\bigl(f(s, u_p, u_e)\bigr) \Bigr], $$
//!
//! where $f$ is one sample of the configured model ([`RelativeModel`]), $V$ off the nodes is the
//! trilinear interpolation of the node values, and $U_p$, $U_e$ are steering angles whose turn
//! rates are evenly spaced between the two full locks (3 gives the bang-bang-or-straight
//! controls of Isaacs' solution). The pursuer chooses first, so this is the *upper* value of the
//! sampled game. Against a fixed evader law ([`Opponent::Law`]) the max is replaced by the law's
//! steering at $s$: the pursuer's best response.
//!
//! Beyond the outer radius the value is extended linearly, $V(r, \cdot) = V(r_{\text{outer}},
//! \cdot) + (r - r_{\text{outer}}) / (V_p - V_e)$: a straight chase of a fleeing evader gains
//! $V_p - V_e$ per second. The iteration starts from $(r - d_c)/(V_p + V_e)$ and runs
//! Gauss-Seidel sweeps in alternating radial and bearing order until the largest change in a
//! sweep is below the tolerance. Values reaching `v_cap` are reported as escapes (infinite).

use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::grid::{PolarGrid, Resolution};
use crate::model::{trig, Next, Relative, RelativeModel};
use crate::value::ValueGrid;
use pe_sim::config::CheckedGameConfig;
use pe_sim::dynamics::CarState;
use pe_sim::game::Game;
use pe_sim::strategy::Strategy;

/// Who the pursuer plays against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Opponent {
    /// The optimal evader (the max of the Isaacs equation): the game's value.
    Optimal,
    /// A fixed evader law: the pursuer's best response to it.
    Law(Strategy),
}

impl std::fmt::Display for Opponent {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Opponent::Optimal => f.write_str("optimal"),
            Opponent::Law(s) => write!(f, "{s}"),
        }
    }
}

/// What to solve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolveSpec {
    /// The grid.
    pub resolution: Resolution,
    /// Number of pursuer steering values (odd, at least 3).
    pub pursuer_controls: usize,
    /// Number of evader steering values (odd, at least 3).
    pub evader_controls: usize,
    /// Stop when no node changes by more than this in a sweep (s).
    pub tolerance: f64,
    /// Stop after this many sweeps whatever the change.
    pub max_sweeps: usize,
    /// Values at or above this (s) are escapes.
    pub v_cap: f64,
    /// The evader chooses first (max-min, the *lower* value of the sampled game) instead of
    /// the pursuer (min-max, the upper value). Only for [`Opponent::Optimal`].
    #[serde(default)]
    pub evader_first: bool,
}

impl SolveSpec {
    /// The grid covering every start of the paper's Tables 2-4 and Figs. 4-9 (up to 14.2 m) with
    /// margin, at one of three resolutions: 0 coarse, 1 medium, 2 fine.
    pub fn paper(level: usize) -> Self {
        let f = [1.0, 1.5, 2.25][level.min(2)];
        SolveSpec {
            resolution: Resolution {
                dr0: 0.06 / f,
                growth: 0.04 / f,
                r_max: 18.0,
                n_bearing: (64.0 * f) as usize,
                n_psi: (48.0 * f) as usize,
            },
            pursuer_controls: 3,
            evader_controls: 3,
            tolerance: 1e-6,
            max_sweeps: 4000,
            v_cap: 200.0,
            evader_first: false,
        }
    }

    /// A small domain (4 m) for tests.
    pub fn small() -> Self {
        SolveSpec {
            resolution: Resolution {
                dr0: 0.06,
                growth: 0.06,
                r_max: 4.0,
                n_bearing: 48,
                n_psi: 36,
            },
            ..SolveSpec::paper(0)
        }
    }

    /// The CI test grid: 3 m, coarse (about 10^4 nodes).
    pub fn ci() -> Self {
        SolveSpec {
            resolution: Resolution {
                dr0: 0.06,
                growth: 0.08,
                r_max: 3.0,
                n_bearing: 40,
                n_psi: 24,
            },
            tolerance: 1e-4,
            ..SolveSpec::paper(0)
        }
    }

    /// Checks the numbers.
    pub fn validate(&self, cfg: &CheckedGameConfig) -> Result<(), String> {
        self.resolution.validate(cfg.capture_radius)?;
        for (name, n) in [
            ("pursuer_controls", self.pursuer_controls),
            ("evader_controls", self.evader_controls),
        ] {
            if n < 3 || n % 2 == 0 || n > 41 {
                return Err(format!("`{name}` must be odd and in 3..=41, found {n}"));
            }
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(format!("`tolerance` must be > 0, found {}", self.tolerance));
        }
        if !(self.v_cap.is_finite() && self.v_cap > 0.0) {
            return Err(format!("`v_cap` must be > 0, found {}", self.v_cap));
        }
        if cfg.pursuer.speed <= cfg.evader.speed {
            return Err("the solver needs a pursuer faster than the evader".into());
        }
        Ok(())
    }
}

/// `n` steering angles whose turn rates $\tan u$ are evenly spaced in $[-\tan u_{\max},
/// \tan u_{\max}]$, 0 among them.
pub fn controls(max_steer: f64, n: usize) -> Vec<f64> {
    let t = trig::tan(max_steer);
    let half = (n / 2) as f64;
    (0..n)
        .map(|i| {
            let f = (i as f64 - half) / half;
            if i == n / 2 {
                0.0
            } else if i == 0 {
                -max_steer
            } else if i == n - 1 {
                max_steer
            } else {
                trig::atan(f * t)
            }
        })
        .collect()
}

/// How the solve went.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolveStats {
    /// Sweeps run.
    pub sweeps: usize,
    /// Largest change in the last sweep (s).
    pub residual: f64,
    /// Whether the residual fell below the tolerance.
    pub converged: bool,
    /// Wall time (s).
    pub seconds: f64,
    /// Grid nodes.
    pub nodes: usize,
}

/// The evader's steering from the fixed law `s` in relative state `rel` (the pursuer at the
/// origin heading 0): exactly what [`Strategy::steer`] gives in the game.
pub fn law_steer(cfg: &CheckedGameConfig, law: Strategy, rel: &Relative) -> f64 {
    let g = Game::from_states(
        cfg,
        CarState::default(),
        CarState {
            x: rel.x,
            y: rel.y,
            theta: rel.psi,
        },
    );
    law.steer(&g, pe_sim::game::Side::Evader)
}

/// How often a long sweep asks `progress` whether to go on.
const POLL: std::time::Duration = std::time::Duration::from_millis(50);

/// Solves for the value against `opponent`; `progress(sweep, residual)` is called after each
/// sweep, and about every 50 ms within a sweep that takes longer (again with the count of
/// sweeps finished and the last residual, so the same numbers may come more than once); it
/// may return `false` to stop early (the grid is then unfinished).
pub fn solve(
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    opponent: Opponent,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<ValueGrid, String> {
    solve_from(cfg, spec, opponent, None, progress)
}

/// The largest change one sweep of the iteration makes to `values` (node values of `spec`'s
/// grid, s): at most about the tolerance for a solved grid, seconds for values that are not
/// the game's (how a grid read from a file is checked, [`super::store::load`]).
pub fn sweep_change(
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    opponent: Opponent,
    values: Vec<f64>,
) -> Result<f64, String> {
    let one = SolveSpec {
        max_sweeps: 1,
        ..*spec
    };
    Ok(
        solve_from(cfg, &one, opponent, Some(values), &mut |_, _| true)?
            .stats
            .residual,
    )
}

fn solve_from(
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    opponent: Opponent,
    init: Option<Vec<f64>>,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<ValueGrid, String> {
    spec.validate(cfg)?;
    if let Opponent::Law(s) = opponent {
        s.check_side(pe_sim::game::Side::Evader)
            .map_err(|e| e.to_string())?;
    }
    let start = Instant::now();
    let model = RelativeModel::new(cfg);
    let grid = PolarGrid::new(spec.resolution, cfg.capture_radius);
    let (nb, np) = (spec.resolution.n_bearing, spec.resolution.n_psi);
    let dt = cfg.dt;
    let far_slope = 1.0 / (cfg.pursuer.speed - cfg.evader.speed);
    let up = controls(cfg.pursuer.max_steer, spec.pursuer_controls);
    let ue = controls(cfg.evader.max_steer, spec.evader_controls);
    let p_steps: Vec<(CarState, (f64, f64))> = up
        .iter()
        .map(|&u| {
            let p = model.pursuer_step(u);
            (p, trig::sin_cos(p.theta))
        })
        .collect();
    let nodes: Vec<Relative> = (0..grid.len())
        .map(|n| {
            let (i, j, k) = (n / (nb * np), (n / np) % nb, n % np);
            Relative::from_polar(grid.r(i), grid.bearing(j), grid.psi(k))
        })
        .collect();
    // The evader's moves from each node: per heading node for the optimal evader, per node for
    // a fixed law.
    let e_moves: Vec<CarState> = match opponent {
        Opponent::Optimal => (0..np)
            .flat_map(|k| {
                let psi = nodes[k].psi;
                let model = &model;
                ue.iter()
                    .map(move |&u| model.evader_step_from_origin(psi, u))
            })
            .collect(),
        Opponent::Law(law) => nodes
            .iter()
            .map(|s| model.evader_step_from_origin(s.psi, law_steer(cfg, law, s)))
            .collect(),
    };
    let mut v: Vec<f64> = match init {
        Some(v) if v.len() == grid.len() => v,
        Some(v) => {
            return Err(format!(
                "{} values for a grid of {} nodes",
                v.len(),
                grid.len()
            ))
        }
        None => (0..grid.len())
            .map(|n| {
                (grid.r(n / (nb * np)) - cfg.capture_radius)
                    / (cfg.pursuer.speed + cfg.evader.speed)
            })
            .collect(),
    };
    let mut vg = ValueGrid::new(cfg.clone(), *spec, opponent, grid, Vec::new());
    let r_outer = grid.r_outer();
    // T + V(next) for node `n`, with the node's own share of the interpolation solved for:
    // the fixed point of V = T + w V(n) + rest is (T + rest) / (1 - w). That has the same fixed
    // point as the plain update (it is on the same side of V for every pair of controls) and
    // converges far faster where a sample moves the state by a small part of a cell.
    let q = |v: &[f64], n: usize, s: &Relative, p: usize, e: &CarState| -> f64 {
        match model.combine(s, &p_steps[p].0, p_steps[p].1, e) {
            Next::Captured => dt,
            Next::At(s2) => {
                let r = s2.distance();
                let st = grid.stencil(r, s2.bearing(), s2.psi);
                let mut rest = dt;
                let mut own = 0.0;
                for c in 0..8 {
                    let m = st.idx[c] as usize;
                    if m == n {
                        own += st.w[c];
                    } else {
                        rest += st.w[c] * v[m];
                    }
                }
                if r > r_outer {
                    rest += (r - r_outer) * far_slope;
                }
                if own >= 1.0 - 1e-12 {
                    spec.v_cap
                } else {
                    (rest / (1.0 - own)).min(spec.v_cap)
                }
            }
        }
    };
    let mut sweeps = 0;
    let mut residual = f64::MAX;
    let mut quiet = 0;
    // Within a sweep, `progress` is also asked about every POLL (with the sweeps finished so
    // far), so that a stop is answered within a fraction of a second on any grid.
    let mut polled = Instant::now();
    'sweeps: while sweeps < spec.max_sweeps {
        let order = sweeps % 4;
        let mut change: f64 = 0.0;
        for ii in 0..grid.n_r {
            if polled.elapsed() >= POLL {
                polled = Instant::now();
                if !progress(sweeps, residual) {
                    break 'sweeps;
                }
            }
            let i = if order % 2 == 0 {
                ii
            } else {
                grid.n_r - 1 - ii
            };
            for jj in 0..nb {
                let j = if order < 2 { jj } else { nb - 1 - jj };
                for k in 0..np {
                    let n = grid.index(i, j, k);
                    let s = &nodes[n];
                    let mut best = f64::INFINITY;
                    if spec.evader_first && opponent == Opponent::Optimal {
                        best = f64::NEG_INFINITY;
                        for e in &e_moves[k * ue.len()..(k + 1) * ue.len()] {
                            let mut least = f64::INFINITY;
                            for p in 0..up.len() {
                                least = least.min(q(&v, n, s, p, e));
                                if least <= best {
                                    break;
                                }
                            }
                            best = best.max(least);
                        }
                    }
                    for p in 0..up.len() {
                        if spec.evader_first && opponent == Opponent::Optimal {
                            break;
                        }
                        let val = match opponent {
                            Opponent::Optimal => {
                                let mut worst = f64::NEG_INFINITY;
                                for e in &e_moves[k * ue.len()..(k + 1) * ue.len()] {
                                    worst = worst.max(q(&v, n, s, p, e));
                                    if worst >= best {
                                        break;
                                    }
                                }
                                worst
                            }
                            Opponent::Law(_) => q(&v, n, s, p, &e_moves[n]),
                        };
                        best = best.min(val);
                    }
                    let new = best.min(spec.v_cap);
                    change = change.max((new - v[n]).abs());
                    v[n] = new;
                }
            }
        }
        sweeps += 1;
        residual = change;
        quiet = if change < spec.tolerance {
            quiet + 1
        } else {
            0
        };
        polled = Instant::now();
        if !progress(sweeps, residual) || quiet >= 2 {
            break;
        }
    }
    vg.values = v;
    vg.stats = SolveStats {
        sweeps,
        residual,
        converged: residual < spec.tolerance,
        seconds: start.elapsed().as_secs_f64(),
        nodes: grid.len(),
    };
    Ok(vg)
}
