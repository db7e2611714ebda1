//! The yardstick at the paper's evaluation starts: the game's value, the best responses to the
//! paper's evaders, and simulated games of the optimal players (`rgfacl optimal table`).

use std::path::Path;
use std::sync::Arc;

use serde::Serialize;

use crate::api::value_grids;
use crate::level::GridLevel;
use crate::player::OptimalPlayer;
use crate::solve::{Opponent, SolveSpec};
use crate::store::{load_or_solve, StoreError};
use crate::value::ValueGrid;
use pe_sim::config::CheckedGameConfig;
use pe_sim::dynamics::CarState;
use pe_sim::game::Game;
use pe_sim::paper::{GAME3_START, TABLE2_STARTS, TABLE3_STARTS};
use pe_sim::play::play_controllers;
use pe_sim::strategy::{Controller, Strategy};

/// Steps a simulated game may last (150 s at the paper's $T$).
pub const MAX_STEPS: usize = 3000;

/// One start of Tables 2-4.
#[derive(Debug, Clone, Serialize)]
pub struct YardstickRow {
    /// 2 or 3 (Table 4 has Table 3's starts and evader), or 9 for the start of Figs. 4-9
    /// (game 3, whose evader learns: no fixed law).
    pub table: u8,
    /// The evader's start (the pursuer at its configured pose).
    pub start: (f64, f64),
    /// The table's evader law (`simple`, `intelligent`), or `learned` for Figs. 4-9.
    pub evader: String,
    /// Upper value of the sampled game on the grid (s).
    pub value_upper: Option<f64>,
    /// Lower value (s).
    pub value_lower: Option<f64>,
    /// The best response's capture time against the table's evader on the grid (s).
    pub best_response_grid: Option<f64>,
    /// The best-response pursuer (lookahead on that grid) against the law, simulated (s).
    pub best_response_played: Option<f64>,
    /// The classical pursuer against the table's evader law, simulated (s).
    pub classical: Option<f64>,
    /// The optimal pursuer against the optimal evader, simulated (s).
    pub optimal_vs_optimal: Option<f64>,
    /// The classical pursuer against the optimal evader, simulated (s).
    pub classical_vs_optimal: Option<f64>,
    /// The optimal pursuer against the table's evader law, simulated (s).
    pub optimal_vs_law: Option<f64>,
}

/// A capture time of a simulated game, `None` if not captured within [`MAX_STEPS`].
pub fn played(
    cfg: &CheckedGameConfig,
    p: CarState,
    e: CarState,
    pursuer: &mut dyn Controller,
    evader: &mut dyn Controller,
) -> Option<f64> {
    let mut g = Game::from_states(cfg, p, e);
    play_controllers(&mut g, pursuer, evader, MAX_STEPS, false).capture_time
}

/// A table number, its starts and the index of its evader law's best response.
type StartSet = (u8, &'static [(f64, f64)], Option<usize>);

/// Why the yardstick could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum YardstickError {
    /// A start of the paper's tables is beyond the grid's domain.
    #[error(
        "the table's starts are up to {distance:.3} m apart (the evader start ({}, {})), beyond \
         the grid of level {level} (distance <= {r_max} m); use level 0, 1 or 2 (18 m)",
        start.0,
        start.1
    )]
    StartsOutOfDomain {
        /// The farthest start's distance (m).
        distance: f64,
        /// That start.
        start: (f64, f64),
        /// The grid's level name.
        level: String,
        /// The grid's outer radius (m).
        r_max: f64,
    },
    /// A grid could not be read or solved.
    #[error(transparent)]
    Store(#[from] StoreError),
}

/// `Ok` if every start of Tables 2-4 and Figs. 4-9 (the evader's, from the pursuer's
/// configured pose) is within `spec`'s domain; else the farthest one, named (before any grid
/// is solved).
pub fn check_starts(
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    level: &str,
) -> Result<(), YardstickError> {
    let (px, py) = (cfg.pursuer.x, cfg.pursuer.y);
    let far = TABLE2_STARTS
        .iter()
        .chain(TABLE3_STARTS.iter())
        .chain(std::iter::once(&GAME3_START))
        .map(|&(x, y)| (rgfacl_math::hypot(x - px, y - py), (x, y)))
        .fold((0.0, (0.0, 0.0)), |a, b| if b.0 > a.0 { b } else { a });
    let r_max = spec.resolution.r_max;
    if far.0 > r_max {
        return Err(YardstickError::StartsOutOfDomain {
            distance: far.0,
            start: far.1,
            level: level.trim().to_string(),
            r_max,
        });
    }
    Ok(())
}

/// The rows for every start of Tables 2-4 and Figs. 4-9, solving (or reading from `dir`) the value grids and
/// the best responses to the simple and intelligent evaders on `spec`'s grid.
pub fn yardstick(
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    dir: Option<&Path>,
    progress: &mut dyn FnMut(&str, usize, f64) -> bool,
) -> Result<Vec<YardstickRow>, YardstickError> {
    check_starts(cfg, spec, "of this spec")?;
    let [up, lo] = value_grids(cfg, spec, dir, progress)?;
    let spec = *spec;
    let mut br = Vec::new();
    for law in [Strategy::SimpleEvader, Strategy::IntelligentEvader] {
        let name = format!("best response to {law}");
        let (g, _) = load_or_solve(dir, cfg, &spec, Opponent::Law(law), &mut |k, r| {
            progress(&name, k, r)
        })?;
        br.push(Arc::new(g));
    }
    let up = Arc::new(up);
    let lo = Arc::new(lo);
    let fin = |v: f64| v.is_finite().then_some(v);
    let p = CarState::new(cfg.pursuer.x, cfg.pursuer.y, cfg.pursuer.theta);
    let mut rows = Vec::new();
    let sets: [StartSet; 3] = [
        (2, &TABLE2_STARTS, Some(0)),
        (3, &TABLE3_STARTS, Some(1)),
        (9, std::slice::from_ref(&GAME3_START), None),
    ];
    for (table, starts, law) in sets {
        for &(x, y) in starts {
            let e = CarState::new(x, y, cfg.evader.theta);
            let lawgrid = law.map(|i| br[i].clone());
            let strategy = law.map(|i| [Strategy::SimpleEvader, Strategy::IntelligentEvader][i]);
            let mut opt_p = OptimalPlayer::new(up.clone());
            let mut opt_e = OptimalPlayer::new(lo.clone());
            rows.push(YardstickRow {
                table,
                start: (x, y),
                evader: strategy.map_or("learned".into(), |s| s.to_string()),
                value_upper: fin(up.value(&p, &e)),
                value_lower: fin(lo.value(&p, &e)),
                best_response_grid: lawgrid.as_ref().and_then(|g| fin(g.value(&p, &e))),
                best_response_played: match (&lawgrid, strategy) {
                    (Some(g), Some(mut s)) => {
                        played(cfg, p, e, &mut OptimalPlayer::new(g.clone()), &mut s)
                    }
                    _ => None,
                },
                classical: strategy
                    .and_then(|mut s| played(cfg, p, e, &mut Strategy::Classical, &mut s)),
                optimal_vs_optimal: played(cfg, p, e, &mut opt_p, &mut opt_e),
                classical_vs_optimal: played(cfg, p, e, &mut Strategy::Classical, &mut opt_e),
                optimal_vs_law: strategy.and_then(|mut s| played(cfg, p, e, &mut opt_p, &mut s)),
            });
        }
    }
    Ok(rows)
}

/// The rows as a markdown table.
pub fn markdown(rows: &[YardstickRow]) -> String {
    let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.2}"));
    let mut s = String::from(
        "| table (9: Figs. 4-9) | start | evader | V upper | V lower | BR grid | BR played | classical | opt vs opt | classical vs opt evader | opt vs law |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        s += &format!(
            "| {} | ({}, {}) | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.table,
            r.start.0,
            r.start.1,
            r.evader,
            f(r.value_upper),
            f(r.value_lower),
            f(r.best_response_grid),
            f(r.best_response_played),
            f(r.classical),
            f(r.optimal_vs_optimal),
            f(r.classical_vs_optimal),
            f(r.optimal_vs_law),
        );
    }
    s
}

/// The grid for (`cfg`, `spec`, `opponent`) if it is cached in `dir` (and reads back as that
/// grid); `None` otherwise. Nothing is solved (a cached file that fails to read is not
/// replaced here: the solve such a file starts is stopped before its first sweep ends).
pub fn cached_grid(
    dir: &Path,
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    opponent: Opponent,
) -> Option<ValueGrid> {
    if !super::store::path_in(dir, cfg, spec, opponent).is_file() {
        return None;
    }
    load_or_solve(Some(dir), cfg, spec, opponent, &mut |_, _| false)
        .ok()
        .map(|(g, _)| g)
}

/// The capture time of `pursuer` (an optimal player) against `law` from each of `starts` (the
/// pursuer at its configured pose, the evader at the start with its configured heading),
/// noise-free, for at most `steps` steps: the denominator of every ratio to optimal play (the
/// sweep's `ratio_to_optimal`, `REPORT.md`'s distance from optimal play).
pub fn optimal_pursuer_times(
    cfg: &CheckedGameConfig,
    pursuer: &OptimalPlayer,
    law: Strategy,
    starts: &[(f64, f64)],
    steps: usize,
) -> Vec<Option<f64>> {
    starts
        .iter()
        .map(|&start| {
            let mut g = Game::new(cfg, start);
            let (mut p, mut e) = (pursuer.clone(), law);
            play_controllers(&mut g, &mut p, &mut e, steps, false).capture_time
        })
        .collect()
}

/// [`optimal_pursuer_times`] on `level`'s upper-value grid, if that grid is cached in `dir`;
/// `None` if it is not (nothing is solved: `rgfacl optimal solve --level 0` makes them).
pub fn cached_optimal_times(
    cfg: &CheckedGameConfig,
    level: GridLevel,
    dir: &Path,
    law: Strategy,
    starts: &[(f64, f64)],
    steps: usize,
) -> Option<Vec<Option<f64>>> {
    let spec = level.spec();
    let grid = Arc::new(cached_grid(dir, cfg, &spec, Opponent::Optimal)?);
    Some(optimal_pursuer_times(
        cfg,
        &OptimalPlayer::new(grid),
        law,
        starts,
        steps,
    ))
}
