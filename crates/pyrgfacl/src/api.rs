//! `rgfacl._core.game_value` and `game_value_slice`, the bindings of [`pe_value::api`]: the
//! game's value of two poses (or over a plane slice), from grids solved on first use and
//! cached.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyDict;

use pe_value::api::{check_domain, check_pose, value_grids};
use pe_value::store::default_dir;

use crate::control::solving;
use crate::error::{arg, Result};
use crate::level::grid_level;

/// Three numbers from a Python sequence, or a `ValueError` naming `what`.
fn pose(what: &str, v: &Bound<'_, PyAny>) -> Result<pe_sim::dynamics::CarState> {
    let xs: Vec<f64> = v.extract().map_err(|_| {
        arg(format!(
            "{what} must be a sequence of three numbers (x, y, theta)"
        ))
    })?;
    check_pose(what, &xs).map_err(arg)
}

/// The game's value (s) of a pursuer and an evader pose, each `(x, y, theta)`: `math.inf`
/// where the evader escapes. `level` is `0`, `1`, `2` or `"ci"`; the grids are solved on first
/// use (minutes at level 0; progress on stderr unless `quiet`) and cached in `cache_dir`
/// (default as `rgfacl value`). With `details`, a dict as `rgfacl value --json` prints
/// instead. The GIL is released while it solves.
#[pyfunction]
#[pyo3(signature = (pursuer, evader, *, level = None, config = None, cache_dir = None, quiet = false, details = false, game = None))]
#[allow(clippy::too_many_arguments)]
pub fn game_value<'py>(
    py: Python<'py>,
    pursuer: &Bound<'py, PyAny>,
    evader: &Bound<'py, PyAny>,
    level: Option<&Bound<'py, PyAny>>,
    config: Option<&Bound<'py, PyAny>>,
    cache_dir: Option<PathBuf>,
    quiet: bool,
    details: bool,
    game: Option<String>,
) -> Result<Bound<'py, PyAny>> {
    // The suite's other games (docs/suite.md): crate::suite_api.
    match game
        .as_deref()
        .map(str::parse::<pe_value::suite_api::SuiteGame>)
    {
        Some(Err(e)) => return Err(arg(e.to_string())),
        Some(Ok(g)) if g != pe_value::suite_api::SuiteGame::TwoCars => {
            return crate::suite_api::suite_game_value(
                py, pursuer, evader, g, level, config, details,
            )
        }
        _ => {}
    }
    let config = config
        .map(|c| c.extract::<PyRef<'py, crate::config::GameConfig>>())
        .transpose()
        .map_err(|_| arg("config must be a GameConfig for the game of two cars"))?;
    let p = pose("pursuer", pursuer)?;
    let e = pose("evader", evader)?;
    let level = grid_level(level)?;
    let spec = level.spec();
    check_domain(&spec, &p, &e).map_err(arg)?;
    let cfg = crate::config::checked_game(config.as_deref())?;
    let dir = cache_dir.or_else(default_dir);
    let report = solving(py, |cancelled| {
        let mut last = 0usize;
        let grids = value_grids(&cfg, &spec, dir.as_deref(), &mut |what, k, r| {
            if !quiet && k != last && (k == 1 || k >= last + 50) {
                last = k;
                eprintln!("rgfacl: solving the {what}: sweep {k}, largest change {r:.2e} s");
            }
            !cancelled()
        })
        .map_err(|e| e.to_string())?;
        pe_value::api::game_value(&grids, level, &p, &e).map_err(|e| e.to_string())
    })?
    .map_err(arg)?;
    if details {
        let d = PyDict::new(py);
        d.set_item("value", report.value)?;
        d.set_item("lower", report.lower)?;
        d.set_item("straight_chase_bound", report.straight_chase_bound)?;
        d.set_item("distance", report.distance)?;
        d.set_item("level", report.level.name())?;
        d.set_item("r_max", report.r_max)?;
        Ok(d.into_any())
    } else {
        Ok(pyo3::types::PyFloat::new(py, report.value.unwrap_or(f64::INFINITY)).into_any())
    }
}

/// The game's value (s) over a plane slice: the pursuer at `pursuer` (x, y, theta), the evader
/// heading `evader_heading` (rad) at every `(x, y)` of the grid `xs` x `ys`. Returns a float64
/// array of shape `(len(ys), len(xs))`: `inf` where the evader escapes, `nan` beyond the
/// grid's domain. Grids as in [`game_value`]; the GIL is released while it solves and reads.
#[pyfunction]
#[pyo3(signature = (xs, ys, *, pursuer = (0.0, 0.0, 0.0), evader_heading = 0.0, level = None,
                    config = None, cache_dir = None, quiet = false))]
#[allow(clippy::too_many_arguments)]
pub fn game_value_slice<'py>(
    py: Python<'py>,
    xs: Vec<f64>,
    ys: Vec<f64>,
    pursuer: (f64, f64, f64),
    evader_heading: f64,
    level: Option<&Bound<'py, PyAny>>,
    config: Option<PyRef<'py, crate::config::GameConfig>>,
    cache_dir: Option<PathBuf>,
    quiet: bool,
) -> Result<Bound<'py, PyAny>> {
    const MAX_POINTS: usize = 4_000_000;
    if xs.is_empty() || ys.is_empty() || xs.len().saturating_mul(ys.len()) > MAX_POINTS {
        return Err(arg(format!(
            "xs and ys must be non-empty with at most {MAX_POINTS} points in all, found {} x {}",
            xs.len(),
            ys.len()
        )));
    }
    let p = check_pose("pursuer", &[pursuer.0, pursuer.1, pursuer.2]).map_err(arg)?;
    for &x in xs.iter().chain(&ys) {
        check_pose("a slice point", &[x, 0.0, evader_heading]).map_err(arg)?;
    }
    let spec = grid_level(level)?.spec();
    let cfg = crate::config::checked_game(config.as_deref())?;
    let dir = cache_dir.or_else(default_dir);
    let values = solving(
        py,
        |cancelled| -> std::result::Result<Vec<f64>, pe_value::store::StoreError> {
            let mut last = 0usize;
            let grids = value_grids(&cfg, &spec, dir.as_deref(), &mut |what, k, r| {
                if !quiet && k != last && (k == 1 || k % 50 == 0) {
                    last = k;
                    eprintln!("rgfacl: solving the {what}: sweep {k}, largest change {r:.2e} s");
                }
                !cancelled()
            })?;
            let mut out = Vec::with_capacity(xs.len() * ys.len());
            for &y in &ys {
                for &x in &xs {
                    let e = pe_sim::dynamics::CarState::new(x, y, evader_heading);
                    out.push(if check_domain(&spec, &p, &e).is_ok() {
                        grids[0].value(&p, &e)
                    } else {
                        f64::NAN
                    });
                }
            }
            Ok(out)
        },
    )?
    .map_err(arg)?;
    Ok(crate::convert::array_out(py, &[ys.len(), xs.len()], values)?.into_any())
}
