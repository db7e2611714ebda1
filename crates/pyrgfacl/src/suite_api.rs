//! `rgfacl._core.game_value(..., game="homicidal_chauffeur" | "guarding_territory")`, the
//! binding of [`pe_value::suite_api`]: the suite's other games' values (docs/suite.md).

use pyo3::prelude::*;
use pyo3::types::PyDict;

use pe_value::suite_api::{SuiteGame, SuiteValueRequest};

use crate::error::{arg, Result};
use crate::level::grid_level;

/// `n` numbers (one of `counts`) from a Python sequence, finite, or a `ValueError`.
fn numbers(what: &str, v: &Bound<'_, PyAny>) -> Result<Vec<f64>> {
    v.extract()
        .map_err(|_| arg(format!("{what} must be a sequence of numbers")))
}

/// A `dict` of numbers (or pairs of numbers) as a JSON map, bools refused.
pub(crate) fn config_map(
    config: Option<&Bound<'_, PyAny>>,
) -> Result<serde_json::Map<String, serde_json::Value>> {
    let mut map = serde_json::Map::new();
    let Some(c) = config else { return Ok(map) };
    let d = c
        .cast::<PyDict>()
        .map_err(|_| arg("config must be a dict for this game"))?;
    for (k, v) in d.iter() {
        let key: String = k
            .extract()
            .map_err(|_| arg("config keys must be strings"))?;
        crate::convert::reject_bool(&v, &key)?;
        let val = if let Ok(i) = v.extract::<u64>() {
            serde_json::Value::from(i)
        } else if let Ok(x) = v.extract::<f64>() {
            if !x.is_finite() {
                return Err(arg(format!("`{key}` must be a finite number, found {x}")));
            }
            serde_json::Value::from(x)
        } else if let Ok(xs) = v.extract::<Vec<f64>>() {
            serde_json::Value::from(xs)
        } else {
            return Err(arg(format!(
                "`{key}` must be a number or a pair of numbers"
            )));
        };
        map.insert(key, val);
    }
    Ok(map)
}

/// `game_value(..., game="homicidal_chauffeur" | "guarding_territory")`: the car's pose
/// `(x, y, theta)` and the evader's `(x, y)`, seconds (`math.inf` on escape); or the defender's
/// and the invader's `(x, y)`, metres. `config` a dict of the game's keys; `level` `"ci"`, `0`
/// or `"standard"` for the chauffeur.
#[allow(clippy::too_many_arguments)]
pub(crate) fn suite_game_value<'py>(
    py: Python<'py>,
    pursuer: &Bound<'py, PyAny>,
    evader: &Bound<'py, PyAny>,
    game: SuiteGame,
    level: Option<&Bound<'py, PyAny>>,
    config: Option<&Bound<'py, PyAny>>,
    details: bool,
) -> Result<Bound<'py, PyAny>> {
    let map = config_map(config)?;
    let level = level.map(|l| grid_level(Some(l))).transpose()?;
    let (p, e) = (numbers("pursuer", pursuer)?, numbers("evader", evader)?);
    let request = SuiteValueRequest {
        game,
        pursuer: &p,
        evader: &e,
        level,
        config: &map,
        names: ["pursuer", "evader"],
    };
    let report = py.detach(|| request.value()).map_err(arg)?;
    if details {
        let d = PyDict::new(py);
        d.set_item("value", report.value)?;
        d.set_item("escapes", report.escapes)?;
        d.set_item("error_bound", report.error_bound)?;
        d.set_item("unit", report.unit)?;
        d.set_item("method", report.method)?;
        Ok(d.into_any())
    } else {
        Ok(pyo3::types::PyFloat::new(py, report.value).into_any())
    }
}
