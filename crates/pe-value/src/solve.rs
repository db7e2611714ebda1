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

use crate::grid::{GridError, PolarGrid, Resolution};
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
    pub fn validate(&self, cfg: &CheckedGameConfig) -> Result<(), SolveError> {
        self.resolution.validate(cfg.capture_radius)?;
        for (name, n) in [
            ("pursuer_controls", self.pursuer_controls),
            ("evader_controls", self.evader_controls),
        ] {
            if n < 3 || n % 2 == 0 || n > 41 {
                return Err(SolveError::Controls { name, found: n });
            }
        }
        for (name, v) in [("tolerance", self.tolerance), ("v_cap", self.v_cap)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(SolveError::NotPositive { name, found: v });
            }
        }
        if cfg.pursuer.speed <= cfg.evader.speed {
            return Err(SolveError::SlowPursuer);
        }
        Ok(())
    }

    /// The same grid for the *lower* value: the evader chooses first within a sample
    /// (max-min). What the optimal evader plays on, and the second grid of `rgfacl value`.
    pub fn lower(self) -> Self {
        SolveSpec {
            evader_first: true,
            ..self
        }
    }

    /// The spec the optimal player of `side` steers by: the upper value for the pursuer, the
    /// lower value ([`SolveSpec::lower`]) for the evader.
    pub fn for_side(self, side: pe_sim::game::Side) -> Self {
        match side {
            pe_sim::game::Side::Pursuer => SolveSpec {
                evader_first: false,
                ..self
            },
            pe_sim::game::Side::Evader => self.lower(),
        }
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
) -> Result<ValueGrid, SolveError> {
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
) -> Result<f64, SolveError> {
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

/// Why a grid could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// The grid's resolution is not usable ([`Resolution::validate`]).
    #[error(transparent)]
    Grid(#[from] GridError),
    /// A control count is even, below 3 or above 41.
    #[error("`{name}` must be odd and in 3..=41, found {found}")]
    Controls {
        /// `pursuer_controls` or `evader_controls`.
        name: &'static str,
        /// The count given.
        found: usize,
    },
    /// A positive number of the spec (`tolerance`, `v_cap`) is not.
    #[error("`{name}` must be > 0, found {found}")]
    NotPositive {
        /// `tolerance` or `v_cap`.
        name: &'static str,
        /// The number given.
        found: f64,
    },
    /// The evader is at least as fast as the pursuer: there is no finite capture time to solve for.
    #[error("the solver needs a pursuer faster than the evader")]
    SlowPursuer,
    /// The fixed law cannot steer the evader.
    #[error("{0}")]
    Law(String),
    /// Initial values of another length than the grid's node count.
    #[error("{found} values for a grid of {nodes} nodes")]
    Values {
        /// Values given.
        found: usize,
        /// Nodes of the grid.
        nodes: usize,
    },
}

/// What every sweep reads: the grid, its nodes as relative states, both sides' controls and
/// the moves they give (each computed once, before the first sweep).
struct Problem<'a> {
    cfg: &'a CheckedGameConfig,
    spec: &'a SolveSpec,
    opponent: Opponent,
    model: RelativeModel,
    grid: PolarGrid,
    /// The pursuer's moves from the origin, with the sine and cosine of their headings.
    p_steps: Vec<(CarState, (f64, f64))>,
    /// The evader's control count.
    n_ue: usize,
    nodes: Vec<Relative>,
    /// The evader's moves from each node: per heading node for the optimal evader, per node
    /// for a fixed law.
    e_moves: Vec<CarState>,
    far_slope: f64,
    r_outer: f64,
}

impl<'a> Problem<'a> {
    /// Checks the spec and the opponent and computes what the sweeps share.
    fn new(
        cfg: &'a CheckedGameConfig,
        spec: &'a SolveSpec,
        opponent: Opponent,
    ) -> Result<Self, SolveError> {
        spec.validate(cfg)?;
        if let Opponent::Law(s) = opponent {
            s.check_side(pe_sim::game::Side::Evader)
                .map_err(|e| SolveError::Law(e.to_string()))?;
        }
        let model = RelativeModel::new(cfg);
        let grid = PolarGrid::new(spec.resolution, cfg.capture_radius);
        let (nb, np) = (spec.resolution.n_bearing, spec.resolution.n_psi);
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
        let r_outer = grid.r_outer();
        Ok(Problem {
            cfg,
            spec,
            opponent,
            model,
            grid,
            p_steps,
            n_ue: ue.len(),
            nodes,
            e_moves,
            far_slope,
            r_outer,
        })
    }

    /// The first values: `init` if given (of the grid's length), else the straight-approach
    /// bound $(r - d_c)/(V_p + V_e)$.
    fn initial_values(&self, init: Option<Vec<f64>>) -> Result<Vec<f64>, SolveError> {
        let (cfg, grid) = (self.cfg, &self.grid);
        let (nb, np) = (self.spec.resolution.n_bearing, self.spec.resolution.n_psi);
        match init {
            Some(v) if v.len() == grid.len() => Ok(v),
            Some(v) => Err(SolveError::Values {
                found: v.len(),
                nodes: grid.len(),
            }),
            None => Ok((0..grid.len())
                .map(|n| {
                    (grid.r(n / (nb * np)) - cfg.capture_radius)
                        / (cfg.pursuer.speed + cfg.evader.speed)
                })
                .collect()),
        }
    }

    /// T + V(next) for node `n`, pursuer control `p` and evader move `e`, with the node's own
    /// share of the interpolation solved for: the fixed point of V = T + w V(n) + rest is
    /// (T + rest) / (1 - w). That has the same fixed point as the plain update (it is on the
    /// same side of V for every pair of controls) and converges far faster where a sample
    /// moves the state by a small part of a cell.
    fn q(&self, v: &[f64], n: usize, s: &Relative, p: usize, e: &CarState) -> f64 {
        let dt = self.cfg.dt;
        match self
            .model
            .combine(s, &self.p_steps[p].0, self.p_steps[p].1, e)
        {
            Next::Captured => dt,
            Next::At(s2) => {
                let r = s2.distance();
                let st = self.grid.stencil(r, s2.bearing(), s2.psi);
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
                if r > self.r_outer {
                    rest += (r - self.r_outer) * self.far_slope;
                }
                if own >= 1.0 - 1e-12 {
                    self.spec.v_cap
                } else {
                    (rest / (1.0 - own)).min(self.spec.v_cap)
                }
            }
        }
    }

    /// The discrete Isaacs equation at node `n` (heading node `k`): min over the pursuer of
    /// max over the evader, or max-min when the evader chooses first, or the min against the
    /// law's move; capped at `v_cap`.
    fn node_value(&self, v: &[f64], n: usize, k: usize) -> f64 {
        let s = &self.nodes[n];
        let n_up = self.p_steps.len();
        let moves = &self.e_moves[k * self.n_ue..(k + 1) * self.n_ue];
        let mut best = f64::INFINITY;
        if self.spec.evader_first && self.opponent == Opponent::Optimal {
            best = f64::NEG_INFINITY;
            for e in moves {
                let mut least = f64::INFINITY;
                for p in 0..n_up {
                    least = least.min(self.q(v, n, s, p, e));
                    if least <= best {
                        break;
                    }
                }
                best = best.max(least);
            }
        }
        for p in 0..n_up {
            if self.spec.evader_first && self.opponent == Opponent::Optimal {
                break;
            }
            let val = match self.opponent {
                Opponent::Optimal => {
                    let mut worst = f64::NEG_INFINITY;
                    for e in moves {
                        worst = worst.max(self.q(v, n, s, p, e));
                        if worst >= best {
                            break;
                        }
                    }
                    worst
                }
                Opponent::Law(_) => self.q(v, n, s, p, &self.e_moves[n]),
            };
            best = best.min(val);
        }
        best.min(self.spec.v_cap)
    }

    /// One Gauss-Seidel sweep in the radial and bearing order of `sweeps % 4`: the largest
    /// change, or `None` if `poll` (asked about every [`POLL`]) said stop part-way.
    fn sweep(&self, v: &mut [f64], sweeps: usize, poll: &mut dyn FnMut() -> bool) -> Option<f64> {
        let grid = &self.grid;
        let (nb, np) = (self.spec.resolution.n_bearing, self.spec.resolution.n_psi);
        let order = sweeps % 4;
        let mut change: f64 = 0.0;
        for ii in 0..grid.n_r {
            if !poll() {
                return None;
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
                    let new = self.node_value(v, n, k);
                    change = change.max((new - v[n]).abs());
                    v[n] = new;
                }
            }
        }
        Some(change)
    }
}

fn solve_from(
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    opponent: Opponent,
    init: Option<Vec<f64>>,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<ValueGrid, SolveError> {
    let start = Instant::now();
    let problem = Problem::new(cfg, spec, opponent)?;
    let mut v = problem.initial_values(init)?;
    let grid = problem.grid;
    let mut sweeps = 0;
    let mut residual = f64::MAX;
    let mut quiet = 0;
    // Within a sweep, `progress` is also asked about every POLL (with the sweeps finished so
    // far), so that a stop is answered within a fraction of a second on any grid.
    let mut polled = Instant::now();
    while sweeps < spec.max_sweeps {
        let mut poll = || {
            if polled.elapsed() >= POLL {
                polled = Instant::now();
                progress(sweeps, residual)
            } else {
                true
            }
        };
        let Some(change) = problem.sweep(&mut v, sweeps, &mut poll) else {
            break;
        };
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
    let mut vg = ValueGrid::new(cfg.clone(), *spec, opponent, grid, v);
    vg.stats = SolveStats {
        sweeps,
        residual,
        converged: residual < spec.tolerance,
        seconds: start.elapsed().as_secs_f64(),
        nodes: grid.len(),
    };
    Ok(vg)
}
