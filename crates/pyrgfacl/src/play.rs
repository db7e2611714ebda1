//! `rgfacl._core.play_game`, the binding of [`pe_sim::play::play_game`] (two fixed strategies)
//! and, when a side is driven by a learned actor `Fis`, of [`pe_sim::train::evaluate`]: one
//! noise-free game, with its recorded path as numpy arrays.

use pe_sim::game::Side;
use pe_sim::play::{play_game as rplay_game, PathRow, PlayResult};
use pe_sim::train::{evaluate, Policy};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::config::GameConfig;
use crate::convert::{array_out, whole};
use crate::error::{arg, Error, Result};
use crate::fis::Fis;
use crate::game::check_start;
use crate::strategy::parse_strategy;

/// A strategy name or a `Fis` (a learned actor, steering `u = Z(delta, delta_dot)`).
fn policy(who: &str, side: Side, obj: &Bound<'_, PyAny>) -> Result<Policy> {
    if let Ok(fis) = obj.cast::<Fis>() {
        return Ok(Policy::Learned(fis.borrow().inner.clone()));
    }
    match obj.extract::<String>() {
        Ok(name) => {
            let s = parse_strategy(&name)?;
            s.check_side(side)?;
            Ok(Policy::Strategy(s))
        }
        Err(_) => Err(Error::Py(PyTypeError::new_err(format!(
            "{who} must be a strategy name (str) or a Fis, got {}",
            obj.get_type().name()?
        )))),
    }
}

/// Reads one column of a path row.
type Column = fn(&PathRow) -> f64;

/// A recorded path as a dict of float64 arrays `t, x_p, y_p, theta_p, x_e, y_e, theta_e, d`,
/// one entry per row (the CSV columns of `rgfacl play --path`).
pub fn path_dict<'py>(py: Python<'py>, path: &[PathRow]) -> Result<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let columns: [(&str, Column); 8] = [
        ("t", |p| p.t),
        ("x_p", |p| p.x_p),
        ("y_p", |p| p.y_p),
        ("theta_p", |p| p.theta_p),
        ("x_e", |p| p.x_e),
        ("y_e", |p| p.y_e),
        ("theta_e", |p| p.theta_e),
        ("d", |p| p.d),
    ];
    for (name, get) in columns {
        d.set_item(
            name,
            array_out(py, &[path.len()], path.iter().map(get).collect())?,
        )?;
    }
    Ok(d)
}

/// The result as a dict: `captured`, `capture_time` (None without capture), `steps`,
/// `min_distance`, `final_distance`, and `path` ([`path_dict`]: the start and every step; empty
/// arrays when not recorded).
pub fn result_dict<'py>(py: Python<'py>, r: &PlayResult) -> Result<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("captured", r.captured)?;
    d.set_item("capture_time", r.capture_time)?;
    d.set_item("steps", r.steps)?;
    d.set_item("min_distance", r.min_distance)?;
    d.set_item("final_distance", r.final_distance)?;
    d.set_item("path", path_dict(py, &r.path)?)?;
    Ok(d)
}

/// Play one game from `evader_start` for at most `max_steps` steps or until capture, the GIL
/// released while it runs. `pursuer` and `evader` are strategy names or `Fis` actors. Checks the
/// config, the start and that each strategy can steer its side.
#[pyfunction]
#[pyo3(signature = (config, pursuer, evader, evader_start, max_steps, record_path = true))]
pub fn play_game<'py>(
    py: Python<'py>,
    config: Option<&GameConfig>,
    pursuer: &Bound<'py, PyAny>,
    evader: &Bound<'py, PyAny>,
    evader_start: (f64, f64),
    max_steps: &Bound<'py, PyAny>,
    record_path: bool,
) -> Result<Bound<'py, PyDict>> {
    let cfg = config.map(|c| c.inner.clone()).unwrap_or_default();
    let p = policy("pursuer", Side::Pursuer, pursuer)?;
    let e = policy("evader", Side::Evader, evader)?;
    let max_steps = whole(max_steps, "steps")?;
    let steps = usize::try_from(max_steps)
        .ok()
        .filter(|&s| s >= 1)
        .ok_or_else(|| {
            arg(format!(
                "steps must be a whole number >= 1, got {max_steps}"
            ))
        })?;
    let result = match (&p, &e) {
        (Policy::Strategy(p), Policy::Strategy(e)) => {
            py.detach(|| rplay_game(&cfg, *p, *e, evader_start, steps, record_path))?
        }
        _ => {
            cfg.validate()?;
            let start = check_start(evader_start)?;
            py.detach(|| evaluate(&cfg, &p, &e, start, steps, record_path))
        }
    };
    result_dict(py, &result)
}
