//! Guarding a territory's value in closed form, its optimal players, and a grid check of it.
//!
//! With simple motion and point capture, the invader reaches before the defender exactly the
//! points of its *dominance region* $\lbrace p : |p - I|/v_i < |p - D|/v_d \rbrace$ (Isaacs
//! 1965, §8.5): for equal speeds the half-plane on the invader's side of the perpendicular
//! bisector of $ID$; for a faster defender ($\alpha = v_i / v_d < 1$) the disc bounded by the
//! Apollonius circle, centre $c = (I - \alpha^2 D)/(1 - \alpha^2)$, radius
//! $\rho = \alpha |I - D| / (1 - \alpha^2)$. The value (the invader's distance to the territory
//! at capture, [`pe_sim::territory`]) is the distance from that region to the territory:
//!
//! $$ V = \max\bigl(0,\ \operatorname{dist}(T, \text{region}) - \rho_T\bigr), \qquad
//!    \operatorname{dist}(T, \text{half-plane}) = \max\Bigl(0, \frac{|T - I|^2 - |T - D|^2}{2|D - I|}\Bigr),
//!    \quad \operatorname{dist}(T, \text{disc}) = \max(0, |T - c| - \rho). $$
//!
//! Both optimal players run to the region's point $p^*$ nearest the territory, recomputed every
//! sample; if the territory's centre is in the region, the invader runs at it.
//!
//! **Grid check** ([`grid_value`]): the travel-time fields of both players are computed by
//! semi-Lagrangian value iteration on a square grid (the eikonal equation $|\nabla t| = 1/v$,
//! 16 headings, bilinear interpolation), the dominance region is read off as the nodes the
//! invader reaches first, and the value is the smallest distance from those nodes to the
//! territory. It uses nothing of the closed form.

use rgfacl_math as math;
use std::f64::consts::TAU;

use pe_sim::territory::{TerritoryConfig, TerritoryError, TerritoryGame};

/// Why a territory value could not be worked out.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TerritoryValueError {
    /// The configuration or a position was refused.
    #[error(transparent)]
    Game(#[from] TerritoryError),
    /// The defender and the invader start at the same point.
    #[error("the defender and the invader start at the same point")]
    SameStart,
    /// A grid setting is out of range.
    #[error("territory grid: {0}")]
    Grid(String),
}

/// The dominance region of the invader.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Region {
    /// Equal speeds: $\lbrace p : (p - m)\cdot n \le 0 \rbrace$, `m` the midpoint of $ID$ and `n`
    /// the unit vector from $I$ to $D$.
    HalfPlane {
        /// Midpoint of $I$ and $D$.
        m: (f64, f64),
        /// Unit normal pointing to the defender.
        n: (f64, f64),
    },
    /// A faster defender: the Apollonius disc.
    Disc {
        /// Centre $c$.
        c: (f64, f64),
        /// Radius $\rho$.
        rho: f64,
    },
}

/// The closed-form solution from one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TerritorySolution {
    /// The value (m).
    pub value: f64,
    /// The point both optimal players run to.
    pub target: (f64, f64),
    /// The invader's dominance region.
    pub region: Region,
}

fn check_state(
    cfg: &TerritoryConfig,
    defender: (f64, f64),
    invader: (f64, f64),
) -> Result<(), TerritoryValueError> {
    TerritoryGame::new(cfg, defender, invader)?;
    if math::hypot(invader.0 - defender.0, invader.1 - defender.1) < 1e-12 {
        return Err(TerritoryValueError::SameStart);
    }
    Ok(())
}

/// The closed-form value and the optimal target point from `defender`, `invader`.
pub fn solve_territory(
    cfg: &TerritoryConfig,
    defender: (f64, f64),
    invader: (f64, f64),
) -> Result<TerritorySolution, TerritoryValueError> {
    check_state(cfg, defender, invader)?;
    Ok(closed_form(cfg, defender, invader))
}

fn closed_form(cfg: &TerritoryConfig, d: (f64, f64), i: (f64, f64)) -> TerritorySolution {
    let t = cfg.territory;
    let alpha = cfg.invader_speed / cfg.defender_speed;
    let did = math::hypot(d.0 - i.0, d.1 - i.1);
    let (region, dist, target) = if alpha >= 1.0 - 1e-9 {
        let m = ((i.0 + d.0) / 2.0, (i.1 + d.1) / 2.0);
        let n = ((d.0 - i.0) / did, (d.1 - i.1) / did);
        let s = (t.0 - m.0) * n.0 + (t.1 - m.1) * n.1;
        let dist = s.max(0.0);
        let target = if s > 0.0 {
            (t.0 - s * n.0, t.1 - s * n.1)
        } else {
            t
        };
        (Region::HalfPlane { m, n }, dist, target)
    } else {
        let a2 = alpha * alpha;
        let c = ((i.0 - a2 * d.0) / (1.0 - a2), (i.1 - a2 * d.1) / (1.0 - a2));
        let rho = alpha * did / (1.0 - a2);
        let tc = math::hypot(t.0 - c.0, t.1 - c.1);
        let dist = (tc - rho).max(0.0);
        let target = if tc > rho {
            (c.0 + rho * (t.0 - c.0) / tc, c.1 + rho * (t.1 - c.1) / tc)
        } else {
            t
        };
        (Region::Disc { c, rho }, dist, target)
    };
    TerritorySolution {
        value: (dist - cfg.territory_radius).max(0.0),
        target,
        region,
    }
}

/// The optimal defender's heading (rad) in `game`: toward the optimal target point.
pub fn optimal_defender(game: &TerritoryGame) -> f64 {
    let s = closed_form(game.config(), game.defender(), game.invader());
    let d = game.defender();
    math::atan2(s.target.1 - d.1, s.target.0 - d.0)
}

/// The optimal invader's heading (rad) in `game`: toward the optimal target point.
pub fn optimal_invader(game: &TerritoryGame) -> f64 {
    let s = closed_form(game.config(), game.defender(), game.invader());
    let i = game.invader();
    if math::hypot(s.target.0 - i.0, s.target.1 - i.1) < 1e-12 {
        let t = game.config().territory;
        return math::atan2(t.1 - i.1, t.0 - i.0);
    }
    math::atan2(s.target.1 - i.1, s.target.0 - i.0)
}

/// The square grid of [`grid_value`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TerritoryGrid {
    /// Half-width of the square about the territory's centre (m).
    pub half_width: f64,
    /// Nodes per side.
    pub n: usize,
}

impl TerritoryGrid {
    /// A grid for tests: 12 m square, 0.2 m spacing.
    pub fn ci() -> Self {
        TerritoryGrid {
            half_width: 6.0,
            n: 61,
        }
    }

    /// A finer grid: 12 m square, 0.05 m spacing.
    pub fn fine() -> Self {
        TerritoryGrid {
            half_width: 6.0,
            n: 241,
        }
    }

    /// The node spacing (m).
    pub fn spacing(&self) -> f64 {
        2.0 * self.half_width / (self.n - 1) as f64
    }
}

/// Travel-time field of a player of speed `v` from `from` on `grid` (about `t`), by
/// semi-Lagrangian value iteration of $t(p) = \min_k [h + t(p - v h e_k)]$ over 16 headings.
fn travel_times(grid: &TerritoryGrid, centre: (f64, f64), from: (f64, f64), v: f64) -> Vec<f64> {
    let n = grid.n;
    let dx = grid.spacing();
    let x0 = centre.0 - grid.half_width;
    let y0 = centre.1 - grid.half_width;
    let h = dx / v;
    let big = 1e9;
    let node = |i: usize, j: usize| (x0 + i as f64 * dx, y0 + j as f64 * dx);
    let mut t = vec![big; n * n];
    // Exact times on the nodes of the source's cell and its neighbours seed the iteration.
    let fi = ((from.0 - x0) / dx).floor() as isize;
    let fj = ((from.1 - y0) / dx).floor() as isize;
    for di in -1..=2 {
        for dj in -1..=2 {
            let (i, j) = (fi + di, fj + dj);
            if i >= 0 && j >= 0 && (i as usize) < n && (j as usize) < n {
                let p = node(i as usize, j as usize);
                t[j as usize * n + i as usize] = math::hypot(p.0 - from.0, p.1 - from.1) / v;
            }
        }
    }
    let seeded: Vec<bool> = t.iter().map(|x| *x < big).collect();
    let dirs: Vec<(f64, f64)> = (0..16)
        .map(|k| {
            let (s, c) = math::sin_cos(k as f64 * TAU / 16.0);
            (c * v * h, s * v * h)
        })
        .collect();
    let interp = |t: &[f64], x: f64, y: f64| -> f64 {
        let fx = (x - x0) / dx;
        let fy = (y - y0) / dx;
        if fx < 0.0 || fy < 0.0 || fx > (n - 1) as f64 || fy > (n - 1) as f64 {
            return big;
        }
        let i = (fx.floor() as usize).min(n - 2);
        let j = (fy.floor() as usize).min(n - 2);
        let (a, b) = (fx - i as f64, fy - j as f64);
        let v00 = t[j * n + i];
        let v10 = t[j * n + i + 1];
        let v01 = t[(j + 1) * n + i];
        let v11 = t[(j + 1) * n + i + 1];
        (v00 * (1.0 - a) + v10 * a) * (1.0 - b) + (v01 * (1.0 - a) + v11 * a) * b
    };
    for sweep in 0..200 {
        let mut change: f64 = 0.0;
        for jj in 0..n {
            let j = if sweep % 2 == 0 { jj } else { n - 1 - jj };
            for ii in 0..n {
                let i = if (sweep / 2) % 2 == 0 { ii } else { n - 1 - ii };
                let k = j * n + i;
                if seeded[k] {
                    continue;
                }
                let p = node(i, j);
                let mut best = t[k];
                for &(ex, ey) in &dirs {
                    best = best.min(h + interp(&t, p.0 - ex, p.1 - ey));
                }
                if best < t[k] {
                    change = change.max(if t[k] >= big { big } else { t[k] - best });
                    t[k] = best;
                }
            }
        }
        if change < 1e-9 {
            break;
        }
    }
    t
}

/// The value by the grid: the smallest distance to the territory over the nodes the invader
/// reaches strictly first (the module's documentation gives the method). The defender and the
/// invader must lie within the grid's square.
pub fn grid_value(
    cfg: &TerritoryConfig,
    defender: (f64, f64),
    invader: (f64, f64),
    grid: &TerritoryGrid,
) -> Result<f64, TerritoryValueError> {
    check_state(cfg, defender, invader)?;
    if !(grid.half_width.is_finite() && grid.half_width > 0.0 && (8..=2001).contains(&grid.n)) {
        return Err(TerritoryValueError::Grid(format!(
            "half_width must be > 0 and n in 8..=2001, found {} and {}",
            grid.half_width, grid.n
        )));
    }
    let c = cfg.territory;
    for (what, p) in [("defender", defender), ("invader", invader)] {
        if (p.0 - c.0).abs() > grid.half_width || (p.1 - c.1).abs() > grid.half_width {
            return Err(TerritoryValueError::Grid(format!(
                "the {what} at ({}, {}) is outside the grid's square",
                p.0, p.1
            )));
        }
    }
    let td = travel_times(grid, c, defender, cfg.defender_speed);
    let ti = travel_times(grid, c, invader, cfg.invader_speed);
    let n = grid.n;
    let dx = grid.spacing();
    let mut best = f64::INFINITY;
    for j in 0..n {
        for i in 0..n {
            let k = j * n + i;
            if ti[k] < td[k] {
                let p = (
                    c.0 - grid.half_width + i as f64 * dx,
                    c.1 - grid.half_width + j as f64 * dx,
                );
                best = best.min(cfg.payoff_at(p));
            }
        }
    }
    Ok(best)
}

#[cfg(test)]
#[path = "territory_tests.rs"]
mod tests;
