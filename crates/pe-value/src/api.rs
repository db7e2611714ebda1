//! The entry points' shared part: checked poses, the cached grids of the paper's game, and the
//! value of two poses (used by `rgfacl value` and Python's `rgfacl.game_value`).

use std::path::Path;

use serde::Serialize;

use crate::level::GridLevel;
use crate::solve::{Opponent, SolveSpec};
use crate::store::{load_or_solve, StoreError};
use crate::value::ValueGrid;
use pe_sim::config::CheckedGameConfig;
use pe_sim::dynamics::CarState;

/// Largest accepted coordinate (m) and heading (rad) magnitudes, as in the game's config.
const MAX_COORD: f64 = 1e4;
const MAX_HEADING: f64 = 1e3;

/// A pose that is not three finite numbers within range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PoseError {
    /// Not three numbers.
    #[error("{what} must be three numbers x, y, theta, found {found}")]
    Count {
        /// Which pose (`--pursuer`, `pursuer`).
        what: String,
        /// How many numbers were given.
        found: usize,
    },
    /// A number is NaN or infinite.
    #[error("{what} must be finite numbers, found {values:?}")]
    NotFinite {
        /// Which pose.
        what: String,
        /// The numbers given.
        values: Vec<f64>,
    },
    /// A coordinate beyond 10 km or a heading beyond 1000 rad.
    #[error("{what} must have |x|, |y| <= 10000 m and |theta| <= 1000 rad, found {values:?}")]
    TooLarge {
        /// Which pose.
        what: String,
        /// The numbers given.
        values: Vec<f64>,
    },
    /// Text that is not three numbers separated by commas.
    #[error("{what} must be X,Y,THETA (three numbers separated by commas), found `{text}`")]
    Parse {
        /// Which pose.
        what: String,
        /// The text given.
        text: String,
    },
}

/// Two poses farther apart than the solved domain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the robots are {distance:.3} m apart, beyond the solved domain (distance <= {r_max} m)")]
pub struct DomainError {
    /// Their distance (m).
    pub distance: f64,
    /// The domain's outer radius (m).
    pub r_max: f64,
}

/// Checks one pose given as three numbers `[x, y, theta]`.
pub fn check_pose(what: &str, v: &[f64]) -> Result<CarState, PoseError> {
    if v.len() != 3 {
        return Err(PoseError::Count {
            what: what.into(),
            found: v.len(),
        });
    }
    if !v.iter().all(|x| x.is_finite()) {
        return Err(PoseError::NotFinite {
            what: what.into(),
            values: v.to_vec(),
        });
    }
    if v[0].abs() > MAX_COORD || v[1].abs() > MAX_COORD || v[2].abs() > MAX_HEADING {
        return Err(PoseError::TooLarge {
            what: what.into(),
            values: v.to_vec(),
        });
    }
    Ok(CarState::new(v[0], v[1], v[2]))
}

/// Parses `X,Y,TH` (three finite numbers separated by commas).
pub fn parse_pose(what: &str, s: &str) -> Result<CarState, PoseError> {
    let parts: Vec<&str> = s.split(',').collect();
    let mut v = Vec::with_capacity(3);
    for p in &parts {
        v.push(p.trim().parse::<f64>().map_err(|_| PoseError::Parse {
            what: what.into(),
            text: s.into(),
        })?);
    }
    check_pose(what, &v)
}

/// The two grids of the game's value: the upper value (the pursuer chooses first within a
/// sample) and the lower value (the evader does).
pub fn value_grids(
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    dir: Option<&Path>,
    progress: &mut dyn FnMut(&str, usize, f64) -> bool,
) -> Result<[ValueGrid; 2], StoreError> {
    let spec = *spec;
    let lower = spec.lower();
    let (up, _) = load_or_solve(dir, cfg, &spec, Opponent::Optimal, &mut |k, r| {
        progress("upper value", k, r)
    })?;
    let (lo, _) = load_or_solve(dir, cfg, &lower, Opponent::Optimal, &mut |k, r| {
        progress("lower value", k, r)
    })?;
    Ok([up, lo])
}

/// `Ok` if the poses are no farther apart than the domain of `spec` (checked before solving).
pub fn check_domain(spec: &SolveSpec, p: &CarState, e: &CarState) -> Result<(), DomainError> {
    let d = rgfacl_math::hypot(e.x - p.x, e.y - p.y);
    let r_max = spec.resolution.r_max;
    if d > r_max {
        Err(DomainError { distance: d, r_max })
    } else {
        Ok(())
    }
}

/// What `rgfacl value` prints.
#[derive(Debug, Clone, Serialize)]
pub struct ValueReport {
    /// The game's value (s): the upper value of the sampled game, counted as the game counts
    /// capture times; `None` (JSON `null`) where the evader escapes.
    pub value: Option<f64>,
    /// The lower value (s) (the evader chooses first within a sample).
    pub lower: Option<f64>,
    /// The straight-chase lower bound $(d - d_c)/(V_p - V_e)$ (s).
    pub straight_chase_bound: f64,
    /// Distance between the robots (m).
    pub distance: f64,
    /// Grid level used.
    pub level: GridLevel,
    /// Outer radius of the solved domain (m).
    pub r_max: f64,
}

/// The value of two poses on grids from [`value_grids`]; poses farther apart than the solved
/// domain are refused.
pub fn game_value(
    grids: &[ValueGrid; 2],
    level: GridLevel,
    p: &CarState,
    e: &CarState,
) -> Result<ValueReport, DomainError> {
    let cfg = &grids[0].config;
    check_domain(&grids[0].spec, p, e)?;
    let d = rgfacl_math::hypot(e.x - p.x, e.y - p.y);
    let r_max = grids[0].spec.resolution.r_max;
    let fin = |v: f64| v.is_finite().then_some(v);
    Ok(ValueReport {
        value: fin(grids[0].value(p, e)),
        lower: fin(grids[1].value(p, e)),
        straight_chase_bound: ((d - cfg.capture_radius) / (cfg.pursuer.speed - cfg.evader.speed))
            .max(0.0),
        distance: d,
        level,
        r_max,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poses_are_checked() {
        assert_eq!(
            parse_pose("pursuer", " 1, -2.5,3 ").unwrap(),
            CarState::new(1.0, -2.5, 3.0)
        );
        for bad in [
            "", "1,2", "1,2,3,4", "a,b,c", "nan,0,0", "0,inf,0", "1e5,0,0", "0,0,2e3", "1;2;3",
        ] {
            let e = parse_pose("pursuer", bad).unwrap_err();
            assert!(e.to_string().starts_with("pursuer must"), "{bad:?}: {e}");
        }
    }
}
