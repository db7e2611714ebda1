//! The homicidal chauffeur's value (the capture time under optimal play) on its reduced state,
//! and the optimal players by lookahead on it.
//!
//! The state is the evader in the car's frame, $(x, y)$, or in polar form $(r, \beta)$ with
//! $\beta$ the bearing from the car's heading ([`pe_sim::chauffeur`]). A focused solver for
//! this 2-D state (the game of two cars' solver in [`crate::solve`](mod@crate::solve) is 3-D): semi-Lagrangian
//! value iteration of the game sampled every $h$,
//!
//! $$ V(s) = \min_{u \in \lbrace -1, 0, 1 \rbrace} \max_{\psi} \Bigl[ \tau(s, u, \psi) +
//!    \mathbb 1_{\text{not captured}}\thinspace V\bigl(f_h(s, u, \psi)\bigr) \Bigr], $$
//!
//! where $f_h$ is one exact sample (the car's arc, the evader's straight run at the heading
//! $\psi$ relative to the car, then the new car frame), $\tau = h$, or the fraction of $h$ at
//! which the distance crosses $l$ when the sample ends inside the capture circle, $\psi$ takes
//! `evader_dirs` evenly spaced values, and $V$ off the nodes is the bilinear interpolation on a
//! polar grid $r \in [l, r_{\max}]$ (uniform spacing `dr`), $\beta$ uniform over the turn. The
//! car's controls are Isaacs' bang-bang-or-straight ones. The car chooses first (the upper
//! value of the sampled game: it favours the evader by one sample's information).
//!
//! Beyond the outer radius the value is the far-field estimate of a car that turns toward the
//! evader at full rate (time $t = |\beta| R / v_p$, in which its arc brings it $R \sin|\beta|$
//! closer along the line of sight while the evader gains $v_e t$) and then chases it straight:
//! $V(r, \beta) = t + (r + v_e t - R\sin|\beta| - l)/(v_p - v_e)$, correct to $O(R^2/r)$ far from the
//! car. (Extending the grid's own outer values instead feeds back on itself behind the car,
//! where the distance grows faster than $v_p - v_e$, and turns every state into an escape.)
//!
//! **Escapes.** The iteration starts from *below*, at the straight-line closing time
//! $(r - l)/(v_p + v_e)$, and runs Gauss-Seidel sweeps in alternating radial and bearing order
//! until no node below `v_cap` changes by more than the tolerance. Values rise monotonically to
//! the least fixed point; where the evader escapes they rise without bound until they reach
//! `v_cap`, where they are held. Nodes at `v_cap` are escapes and are reported as
//! `f64::INFINITY`; the barrier between the two regions is resolved to about one cell.
//!
//! **Error.** [`ChauffeurValue::error_bound`] states $2h + 2\thinspace\Delta r / (v_p - v_e)$: one
//! sample of information for each player plus the interpolation over one radial cell at the
//! radial closing speed. The tests check the analytic bounds against it.

use rgfacl_math as math;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

use pe_sim::chauffeur::{to_car_frame, ChauffeurConfig, ChauffeurError, ChauffeurGame};
use pe_sim::dynamics::CarState;

/// Why a chauffeur value could not be solved or read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ChauffeurValueError {
    /// The game's configuration (or a state) was refused.
    #[error(transparent)]
    Game(#[from] ChauffeurError),
    /// A solver setting is out of range.
    #[error("chauffeur solver: `{field}` {message}")]
    Spec {
        /// The field.
        field: &'static str,
        /// What is wrong.
        message: String,
    },
    /// A state beyond the solved domain.
    #[error("the evader is {distance:.3} m from the car, beyond the grid's {r_max} m")]
    OutOfDomain {
        /// The distance found (m).
        distance: f64,
        /// The grid's outer radius (m).
        r_max: f64,
    },
}

/// The solver's grid and controls.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChauffeurSpec {
    /// Radial spacing at the capture circle (m).
    pub dr: f64,
    /// Radial growth $k \ge 0$: node $i$ is at $r_i = l + \tfrac{\Delta r}{k}(e^{k i} - 1)$, the
    /// spacing growing by $e^k$ per node from `dr` at the capture circle, where Isaacs' barrier
    /// meets it; 0 is uniform spacing.
    #[serde(default)]
    pub growth: f64,
    /// Outer radius (m).
    pub r_max: f64,
    /// Bearing nodes over the full turn.
    pub n_bearing: usize,
    /// Sample length $h$ of the discrete game (s).
    pub dt: f64,
    /// Evader headings tried per node.
    pub evader_dirs: usize,
    /// Stop when no finite node changes by more than this in a sweep (s).
    pub tolerance: f64,
    /// Stop after this many sweeps.
    pub max_sweeps: usize,
    /// Values at or above this (s) are escapes.
    pub v_cap: f64,
    /// The evader chooses first (max-min: the lower value of the sampled game) instead of the
    /// car (min-max, the upper value, the default).
    #[serde(default)]
    pub evader_first: bool,
    /// What lies beyond the outer radius.
    #[serde(default)]
    pub outer: Outer,
}

/// The value beyond the grid's outer radius.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outer {
    /// Leaving the disc $r \le r_{\max}$ is an escape: the value of the game restricted to the
    /// disc, an upper bound on the value that decreases to it as $r_{\max}$ grows. Assumes
    /// nothing about capture far away.
    #[default]
    Escape,
    /// The far-field chase estimate (the module's documentation): assumes the car captures
    /// from far away, so it hides escapes that pass through far states.
    FarChase,
}

impl ChauffeurSpec {
    /// A coarse grid for tests (under 3000 nodes, 6 m): seconds in a debug build. Its values
    /// near the car are within about 1 s of the `standard` grid's (see `docs/suite.md`).
    pub fn ci() -> Self {
        ChauffeurSpec {
            dr: 0.1,
            growth: 0.0,
            r_max: 6.0,
            n_bearing: 48,
            dt: 0.2,
            evader_dirs: 12,
            tolerance: 1e-5,
            max_sweeps: 3000,
            v_cap: 100.0,
            evader_first: false,
            outer: Outer::Escape,
        }
    }

    /// The default of the command line and the Python function: 8 m, 180 bearings, $h = 0.1$ s
    /// (about 10 s in a release build).
    pub fn standard() -> Self {
        ChauffeurSpec {
            dr: 0.02,
            growth: 0.0,
            r_max: 8.0,
            n_bearing: 180,
            dt: 0.1,
            evader_dirs: 32,
            tolerance: 1e-6,
            max_sweeps: 10000,
            v_cap: 200.0,
            evader_first: false,
            outer: Outer::Escape,
        }
    }

    /// Checks the numbers against the game.
    pub fn validate(&self, cfg: &ChauffeurConfig) -> Result<(), ChauffeurValueError> {
        let bad = |field, message: String| Err(ChauffeurValueError::Spec { field, message });
        for (f, v) in [
            ("dr", self.dr),
            ("r_max", self.r_max),
            ("dt", self.dt),
            ("tolerance", self.tolerance),
            ("v_cap", self.v_cap),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(f, format!("must be a finite number > 0, found {v}"));
            }
        }
        if self.r_max < cfg.capture_radius + 3.0 * self.dr {
            return bad(
                "r_max",
                format!(
                    "must exceed the capture radius by three radial steps, found {}",
                    self.r_max
                ),
            );
        }
        if !(8..=4096).contains(&self.n_bearing) {
            return bad(
                "n_bearing",
                format!("must be in 8..=4096, found {}", self.n_bearing),
            );
        }
        if !(4..=720).contains(&self.evader_dirs) {
            return bad(
                "evader_dirs",
                format!("must be in 4..=720, found {}", self.evader_dirs),
            );
        }
        if !(self.growth.is_finite() && (0.0..=1.0).contains(&self.growth)) {
            return bad(
                "growth",
                format!("must be in [0, 1], found {}", self.growth),
            );
        }
        let n_r = radial_index(self.r_max - cfg.capture_radius, self.dr, self.growth).ceil() + 1.0;
        if n_r * self.n_bearing as f64 > (1u64 << 24) as f64 {
            return bad("dr", "gives more than 2^24 nodes".into());
        }
        if self.max_sweeps == 0 {
            return bad("max_sweeps", "must be at least 1".into());
        }
        Ok(())
    }
}

const TURNS: [f64; 3] = [-1.0, 0.0, 1.0];

/// One sample of the car's turn `u` from the origin heading 0: its displacement and the sine
/// and cosine of its heading change.
#[derive(Debug, Clone, Copy)]
struct CarMove {
    px: f64,
    py: f64,
    s: f64,
    c: f64,
}

fn car_move(cfg: &ChauffeurConfig, u: f64, h: f64) -> CarMove {
    let w = u * cfg.max_turn_rate();
    if w.abs() < 1e-12 {
        return CarMove {
            px: cfg.pursuer_speed * h,
            py: 0.0,
            s: 0.0,
            c: 1.0,
        };
    }
    let (s, c) = math::sin_cos(w * h);
    let rr = cfg.pursuer_speed / w;
    CarMove {
        px: rr * s,
        py: rr * (1.0 - c),
        s,
        c,
    }
}

/// The fractional node index of the distance `dist` beyond the capture circle.
fn radial_index(dist: f64, dr: f64, k: f64) -> f64 {
    if k == 0.0 {
        dist / dr
    } else {
        math::ln_1p(k * dist.max(0.0) / dr) / k
    }
}

/// The distance beyond the capture circle of radial node `i`.
fn radial_offset(i: usize, dr: f64, k: f64) -> f64 {
    if k == 0.0 {
        i as f64 * dr
    } else {
        dr / k * (math::exp(k * i as f64) - 1.0)
    }
}

/// Linear interpolation that keeps an infinite end only where it has weight.
#[inline]
fn lerp(a: f64, b: f64, f: f64) -> f64 {
    if f <= 0.0 {
        a
    } else if f >= 1.0 {
        b
    } else {
        a * (1.0 - f) + b * f
    }
}

/// The solved value on the reduced state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChauffeurValue {
    cfg: ChauffeurConfig,
    spec: ChauffeurSpec,
    n_r: usize,
    /// Node values, radial-major; `f64::INFINITY` for escapes.
    values: Vec<f64>,
    sweeps: usize,
    converged: bool,
}

struct Ctx {
    cfg: ChauffeurConfig,
    h: f64,
    l: f64,
    dr: f64,
    growth: f64,
    n_r: usize,
    n_b: usize,
    slope: f64,
    moves: [CarMove; 3],
    outer: Outer,
    v_cap: f64,
}

impl Ctx {
    fn new(cfg: &ChauffeurConfig, spec: &ChauffeurSpec) -> Self {
        let n_r =
            radial_index(spec.r_max - cfg.capture_radius, spec.dr, spec.growth).ceil() as usize + 1;
        Ctx {
            cfg: *cfg,
            h: spec.dt,
            l: cfg.capture_radius,
            dr: spec.dr,
            growth: spec.growth,
            n_r,
            n_b: spec.n_bearing,
            slope: 1.0 / (cfg.pursuer_speed - cfg.evader_speed),
            moves: TURNS.map(|u| car_move(cfg, u, spec.dt)),
            outer: spec.outer,
            v_cap: spec.v_cap,
        }
    }

    /// Bilinear value at polar $(r, \beta)$ (`r > l`), with the outer extension.
    fn interp(&self, v: &[f64], r: f64, beta: f64) -> f64 {
        self.interp_with(v, r, beta, false)
    }

    /// Bilinear (`cautious = false`) or the smallest corner with weight (`cautious = true`).
    fn interp_with(&self, v: &[f64], r: f64, beta: f64, cautious: bool) -> f64 {
        let s = radial_index(r - self.l, self.dr, self.growth);
        let t = (beta / TAU * self.n_b as f64).rem_euclid(self.n_b as f64);
        let j0 = (t.floor() as usize).min(self.n_b - 1);
        let fb = t - j0 as f64;
        let j1 = (j0 + 1) % self.n_b;
        let last = self.n_r - 1;
        if s >= last as f64 {
            return match self.outer {
                Outer::Escape => self.v_cap,
                Outer::FarChase => self.far(r, beta),
            };
        }
        let i0 = s.floor() as usize;
        let fr = s - i0 as f64;
        if cautious {
            let mut m = f64::INFINITY;
            for (i, wi) in [(i0, 1.0 - fr), (i0 + 1, fr)] {
                for (j, wj) in [(j0, 1.0 - fb), (j1, fb)] {
                    if wi * wj > 1e-9 {
                        m = m.min(v[i * self.n_b + j]);
                    }
                }
            }
            return m;
        }
        let a = lerp(v[i0 * self.n_b + j0], v[i0 * self.n_b + j1], fb);
        let b = lerp(v[(i0 + 1) * self.n_b + j0], v[(i0 + 1) * self.n_b + j1], fb);
        lerp(a, b, fr)
    }

    /// The far-field value beyond the grid: turn toward the evader at full rate, then a straight
    /// chase of a radially fleeing evader (the module's documentation gives the formula).
    fn far(&self, r: f64, beta: f64) -> f64 {
        let b = pe_sim::dynamics::wrap_angle(beta).abs();
        let t = b / self.cfg.max_turn_rate();
        let d = r + self.cfg.evader_speed * t - self.cfg.turn_radius * math::sin(b);
        t + (d - self.l).max(0.0) * self.slope
    }

    /// $\tau + V(f_h)$ from `(x, y)` for car move `m` and evader heading `(sin psi, cos psi)`.
    fn q(&self, v: &[f64], x: f64, y: f64, m: &CarMove, sp: f64, cp: f64) -> f64 {
        self.q_with(v, x, y, m, sp, cp, false)
    }

    #[allow(clippy::too_many_arguments)]
    fn q_with(
        &self,
        v: &[f64],
        x: f64,
        y: f64,
        m: &CarMove,
        sp: f64,
        cp: f64,
        cautious: bool,
    ) -> f64 {
        let d0 = math::hypot(x, y);
        let ve = self.cfg.evader_speed * self.h;
        let (dx, dy) = (x + ve * cp - m.px, y + ve * sp - m.py);
        let (x1, y1) = (m.c * dx + m.s * dy, -m.s * dx + m.c * dy);
        let d1 = math::hypot(x1, y1);
        if d1 <= self.l {
            let frac = if d0 > d1 {
                (d0 - self.l) / (d0 - d1)
            } else {
                0.0
            };
            return self.h * frac.clamp(0.0, 1.0);
        }
        self.h + self.interp_with(v, d1, math::atan2(y1, x1), cautious)
    }
}

/// Solves the value of `cfg` on the grid of `spec` (the module's documentation gives the
/// method). Checks both.
pub fn solve_chauffeur(
    cfg: &ChauffeurConfig,
    spec: &ChauffeurSpec,
) -> Result<ChauffeurValue, ChauffeurValueError> {
    cfg.validate()?;
    spec.validate(cfg)?;
    let ctx = Ctx::new(cfg, spec);
    let (n_r, n_b) = (ctx.n_r, ctx.n_b);
    // From below: the straight-line closing at v_p + v_e is a lower bound on the value.
    let mut v: Vec<f64> = (0..n_r * n_b)
        .map(|n| {
            radial_offset(n / n_b, ctx.dr, ctx.growth) / (cfg.pursuer_speed + cfg.evader_speed)
        })
        .collect();
    let dirs: Vec<(f64, f64)> = (0..spec.evader_dirs)
        .map(|k| math::sin_cos(k as f64 * TAU / spec.evader_dirs as f64))
        .collect();
    let nodes: Vec<(f64, f64)> = (0..n_r * n_b)
        .map(|n| {
            let (i, j) = (n / n_b, n % n_b);
            let r = ctx.l + radial_offset(i, ctx.dr, ctx.growth);
            let (s, c) = math::sin_cos(j as f64 * TAU / n_b as f64);
            (r * c, r * s)
        })
        .collect();
    let mut sweeps = 0;
    let mut converged = false;
    while sweeps < spec.max_sweeps {
        let (rev_r, rev_b) = (sweeps % 2 == 1, (sweeps / 2) % 2 == 1);
        let mut change: f64 = 0.0;
        for ii in 1..n_r {
            let i = if rev_r { n_r - ii } else { ii };
            for jj in 0..n_b {
                let j = if rev_b { n_b - 1 - jj } else { jj };
                let n = i * n_b + j;
                let (x, y) = nodes[n];
                let best = if spec.evader_first {
                    let mut best = f64::NEG_INFINITY;
                    for &(sp, cp) in &dirs {
                        let mut worst = f64::INFINITY;
                        for m in &ctx.moves {
                            worst = worst.min(ctx.q(&v, x, y, m, sp, cp));
                            if worst <= best {
                                break;
                            }
                        }
                        best = best.max(worst);
                    }
                    best
                } else {
                    let mut best = f64::INFINITY;
                    for m in &ctx.moves {
                        let mut worst = f64::NEG_INFINITY;
                        for &(sp, cp) in &dirs {
                            worst = worst.max(ctx.q(&v, x, y, m, sp, cp));
                            if worst >= best {
                                break;
                            }
                        }
                        best = best.min(worst);
                    }
                    best
                };
                let new = best.min(spec.v_cap);
                let old = v[n];
                if old < spec.v_cap {
                    change = change.max((new - old).abs());
                }
                v[n] = new;
            }
        }
        sweeps += 1;
        if change < spec.tolerance {
            converged = true;
            break;
        }
    }
    for x in &mut v {
        if *x >= spec.v_cap {
            *x = f64::INFINITY;
        }
    }
    Ok(ChauffeurValue {
        cfg: *cfg,
        spec: *spec,
        n_r,
        values: v,
        sweeps,
        converged,
    })
}

impl ChauffeurValue {
    fn ctx(&self) -> Ctx {
        Ctx::new(&self.cfg, &self.spec)
    }

    /// The game.
    pub fn config(&self) -> &ChauffeurConfig {
        &self.cfg
    }
    /// The solver's settings.
    pub fn spec(&self) -> &ChauffeurSpec {
        &self.spec
    }
    /// Sweeps run.
    pub fn sweeps(&self) -> usize {
        self.sweeps
    }
    /// Whether the iteration met its tolerance before `max_sweeps`.
    pub fn converged(&self) -> bool {
        self.converged
    }
    /// Radial nodes.
    pub fn n_r(&self) -> usize {
        self.n_r
    }
    /// The node values, radial-major (`n_r` by `n_bearing`).
    pub fn values(&self) -> &[f64] {
        &self.values
    }
    /// Number of nodes that are escapes.
    pub fn escapes(&self) -> usize {
        self.values.iter().filter(|v| v.is_infinite()).count()
    }

    /// The stated error of the grid's value (s): $2h + 2\thinspace\Delta r/(v_p - v_e)$.
    pub fn error_bound(&self) -> f64 {
        2.0 * self.spec.dt + 2.0 * self.spec.dr / (self.cfg.pursuer_speed - self.cfg.evader_speed)
    }

    /// The capture time (s) from the reduced state `(x, y)`: 0 inside the capture circle,
    /// `f64::INFINITY` where the evader escapes; beyond the grid, the radial extension. An
    /// interpolation touching an escape node is an escape.
    pub fn value(&self, x: f64, y: f64) -> f64 {
        let r = math::hypot(x, y);
        if r <= self.cfg.capture_radius {
            return 0.0;
        }
        self.ctx().interp(&self.values, r, math::atan2(y, x))
    }

    /// [`ChauffeurValue::value`] refusing non-finite states and states beyond `r_max`.
    pub fn checked_value(&self, x: f64, y: f64) -> Result<f64, ChauffeurValueError> {
        pe_sim::chauffeur::finite("x", x)?;
        pe_sim::chauffeur::finite("y", y)?;
        let d = math::hypot(x, y);
        if d > self.spec.r_max {
            return Err(ChauffeurValueError::OutOfDomain {
                distance: d,
                r_max: self.spec.r_max,
            });
        }
        Ok(self.value(x, y))
    }

    /// The value from world poses.
    pub fn value_world(
        &self,
        pursuer: &CarState,
        evader: (f64, f64),
    ) -> Result<f64, ChauffeurValueError> {
        let (x, y) = to_car_frame(pursuer, evader);
        self.checked_value(x, y)
    }

    /// The lookahead table $Q(u, \psi)$ at `(x, y)`: one row per evader heading
    /// $\psi_k = 2\pi k / \text{dirs}$ in the car's frame, one column per turn $u = -1, 0, 1$.
    pub fn q_table(&self, x: f64, y: f64, dirs: usize) -> Vec<[f64; 3]> {
        self.q_table_with(x, y, dirs, false)
    }

    /// [`ChauffeurValue::q_table`], the next state's value read bilinearly (`cautious = false`)
    /// or as the smallest value of its cell's corners (`cautious = true`).
    pub fn q_table_with(&self, x: f64, y: f64, dirs: usize, cautious: bool) -> Vec<[f64; 3]> {
        let ctx = self.ctx();
        (0..dirs)
            .map(|k| {
                let (sp, cp) = math::sin_cos(k as f64 * TAU / dirs as f64);
                let mut row = [0.0; 3];
                for (slot, m) in row.iter_mut().zip(&ctx.moves) {
                    *slot = ctx.q_with(&self.values, x, y, m, sp, cp, cautious);
                }
                row
            })
            .collect()
    }

    /// The optimal car's turn command at reduced state `(x, y)`: the $u$ of $\lbrace -1, 0, 1
    /// \rbrace$ minimising the evader's best lookahead value.
    pub fn optimal_turn(&self, x: f64, y: f64) -> f64 {
        let table = self.q_table(x, y, self.spec.evader_dirs.max(32));
        let mut best = (f64::INFINITY, 0.0);
        for (a, u) in TURNS.iter().enumerate() {
            let worst = table.iter().map(|r| r[a]).fold(f64::NEG_INFINITY, f64::max);
            // Ties (e.g. all escapes) go to the pure-pursuit turn.
            if worst < best.0 {
                best = (worst, *u);
            }
        }
        if best.0.is_infinite() {
            let b = math::atan2(y, x);
            return (b / (self.cfg.max_turn_rate() * self.spec.dt)).clamp(-1.0, 1.0);
        }
        best.1
    }

    /// The optimal evader's heading in the car's frame (rad) at reduced state `(x, y)`: the
    /// $\psi$ of 64 evenly spaced headings maximising the car's best lookahead value; radial
    /// flight where every heading is an escape.
    pub fn optimal_relative_heading(&self, x: f64, y: f64) -> f64 {
        let dirs = 64;
        let table = self.q_table_with(x, y, dirs, true);
        let radial = math::atan2(y, x);
        let mut best = (f64::NEG_INFINITY, radial);
        for (k, row) in table.iter().enumerate() {
            let worst = row.iter().copied().fold(f64::INFINITY, f64::min);
            if worst > best.0 && worst.is_finite() {
                best = (worst, k as f64 * TAU / dirs as f64);
            }
        }
        // An escape heading, if any: the one closest to radial flight.
        let escape = table
            .iter()
            .enumerate()
            .filter(|(_, r)| r.iter().all(|q| q.is_infinite()))
            .map(|(k, _)| k as f64 * TAU / dirs as f64)
            .min_by(|a, b| {
                let da = pe_sim::dynamics::wrap_angle(a - radial).abs();
                let db = pe_sim::dynamics::wrap_angle(b - radial).abs();
                da.total_cmp(&db)
            });
        escape.unwrap_or(best.1)
    }

    /// The optimal car's turn in `game`.
    pub fn pursuer_turn(&self, game: &ChauffeurGame) -> f64 {
        let [x, y] = game.observe();
        self.optimal_turn(x, y)
    }

    /// The optimal evader's world heading in `game`.
    pub fn evader_heading(&self, game: &ChauffeurGame) -> f64 {
        let [x, y] = game.observe();
        game.pursuer().theta + self.optimal_relative_heading(x, y)
    }
}

#[cfg(test)]
#[path = "chauffeur_tests.rs"]
mod tests;
