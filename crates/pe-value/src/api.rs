//! The entry points' shared part: checked poses, the cached grids of the paper's game, and the
//! value of two poses (used by `rgfacl value` and Python's `rgfacl.game_value`).

use std::path::Path;

use serde::Serialize;

use crate::solve::{Opponent, SolveSpec};
use crate::store::load_or_solve;
use crate::value::ValueGrid;
use pe_sim::config::CheckedGameConfig;
use pe_sim::dynamics::CarState;

/// Largest accepted coordinate (m) and heading (rad) magnitudes, as in the game's config.
const MAX_COORD: f64 = 1e4;
const MAX_HEADING: f64 = 1e3;

/// Checks one pose given as three numbers `[x, y, theta]`.
pub fn check_pose(what: &str, v: &[f64]) -> Result<CarState, String> {
    if v.len() != 3 {
        return Err(format!(
            "{what} must be three numbers x, y, theta, found {}",
            v.len()
        ));
    }
    if !v.iter().all(|x| x.is_finite()) {
        return Err(format!("{what} must be finite numbers, found {v:?}"));
    }
    if v[0].abs() > MAX_COORD || v[1].abs() > MAX_COORD || v[2].abs() > MAX_HEADING {
        return Err(format!(
            "{what} must have |x|, |y| <= 10000 m and |theta| <= 1000 rad, found {v:?}"
        ));
    }
    Ok(CarState::new(v[0], v[1], v[2]))
}

/// Parses `X,Y,TH` (three finite numbers separated by commas).
pub fn parse_pose(what: &str, s: &str) -> Result<CarState, String> {
    let parts: Vec<&str> = s.split(',').collect();
    let mut v = Vec::with_capacity(3);
    for p in &parts {
        v.push(p.trim().parse::<f64>().map_err(|_| {
            format!("{what} must be X,Y,THETA (three numbers separated by commas), found `{s}`")
        })?);
    }
    check_pose(what, &v)
}

/// The grid of a level name: `0` coarse (the default), `1` medium, `2` fine (all covering the
/// paper's starts, 18 m), or `ci`, the 3 m test grid.
pub fn spec_of(level: &str) -> Result<SolveSpec, String> {
    match level.trim() {
        "0" => Ok(SolveSpec::paper(0)),
        "1" => Ok(SolveSpec::paper(1)),
        "2" => Ok(SolveSpec::paper(2)),
        "ci" => Ok(SolveSpec::ci()),
        other => Err(format!(
            "level must be 0 (coarse), 1 (medium), 2 (fine) or ci (the 3 m test grid), found `{other}`"
        )),
    }
}

/// The two grids of the game's value: the upper value (the pursuer chooses first within a
/// sample) and the lower value (the evader does).
pub fn value_grids(
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    dir: Option<&Path>,
    progress: &mut dyn FnMut(&str, usize, f64) -> bool,
) -> Result<[ValueGrid; 2], String> {
    let spec = *spec;
    let lower = SolveSpec {
        evader_first: true,
        ..spec
    };
    let (up, _) = load_or_solve(dir, cfg, &spec, Opponent::Optimal, &mut |k, r| {
        progress("upper value", k, r)
    })?;
    let (lo, _) = load_or_solve(dir, cfg, &lower, Opponent::Optimal, &mut |k, r| {
        progress("lower value", k, r)
    })?;
    Ok([up, lo])
}

/// `Ok` if the poses are no farther apart than the domain of `spec` (checked before solving).
pub fn check_domain(spec: &SolveSpec, p: &CarState, e: &CarState) -> Result<(), String> {
    let d = rgfacl_math::hypot(e.x - p.x, e.y - p.y);
    let r_max = spec.resolution.r_max;
    if d > r_max {
        Err(format!(
            "the robots are {d:.3} m apart, beyond the solved domain (distance <= {r_max} m)"
        ))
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
    pub level: String,
    /// Outer radius of the solved domain (m).
    pub r_max: f64,
}

/// The value of two poses on grids from [`value_grids`]; poses farther apart than the solved
/// domain are refused.
pub fn value_of(
    grids: &[ValueGrid; 2],
    level: &str,
    p: &CarState,
    e: &CarState,
) -> Result<ValueReport, String> {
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
        level: level.to_string(),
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
            assert!(e.starts_with("pursuer must"), "{bad:?}: {e}");
        }
        assert!(spec_of("3").is_err() && spec_of("-1").is_err() && spec_of("").is_err());
        assert_eq!(spec_of("2"), Ok(SolveSpec::paper(2)));
    }
}
