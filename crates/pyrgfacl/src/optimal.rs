//! `rgfacl._core.game_value`, the binding of [`pe_sim::optimal::api`]: the game's value of two
//! poses, from grids solved on first use and cached.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyDict;

use pe_sim::optimal::api::{check_domain, check_pose, spec_of, value_grids, value_of};
use pe_sim::optimal::store::default_dir;

use crate::error::{arg, Result};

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
#[pyo3(signature = (pursuer, evader, *, level = None, config = None, cache_dir = None, quiet = false, details = false))]
#[allow(clippy::too_many_arguments)]
pub fn game_value<'py>(
    py: Python<'py>,
    pursuer: &Bound<'py, PyAny>,
    evader: &Bound<'py, PyAny>,
    level: Option<&Bound<'py, PyAny>>,
    config: Option<PyRef<'py, crate::config::GameConfig>>,
    cache_dir: Option<PathBuf>,
    quiet: bool,
    details: bool,
) -> Result<Bound<'py, PyAny>> {
    let p = pose("pursuer", pursuer)?;
    let e = pose("evader", evader)?;
    let level = match level {
        None => "0".to_string(),
        Some(l) => {
            if let Ok(i) = l.extract::<i64>() {
                i.to_string()
            } else if let Ok(s) = l.extract::<String>() {
                s
            } else {
                return Err(arg("level must be 0, 1, 2 or \"ci\""));
            }
        }
    };
    let spec = spec_of(&level).map_err(arg)?;
    check_domain(&spec, &p, &e).map_err(arg)?;
    let cfg = config.map(|c| c.inner.clone()).unwrap_or_default();
    cfg.validate().map_err(|e| arg(e.to_string()))?;
    let dir = cache_dir.or_else(default_dir);
    let report = py
        .detach(|| {
            let mut last = 0usize;
            let grids = value_grids(&cfg, &spec, dir.as_deref(), &mut |what, k, r| {
                if !quiet && (k == 1 || k >= last + 50) {
                    last = k;
                    eprintln!("rgfacl: solving the {what}: sweep {k}, largest change {r:.2e} s");
                }
                true
            })?;
            value_of(&grids, &level, &p, &e)
        })
        .map_err(arg)?;
    if details {
        let d = PyDict::new(py);
        d.set_item("value", report.value)?;
        d.set_item("lower", report.lower)?;
        d.set_item("straight_chase_bound", report.straight_chase_bound)?;
        d.set_item("distance", report.distance)?;
        d.set_item("level", report.level)?;
        d.set_item("r_max", report.r_max)?;
        Ok(d.into_any())
    } else {
        Ok(pyo3::types::PyFloat::new(py, report.value.unwrap_or(f64::INFINITY)).into_any())
    }
}
