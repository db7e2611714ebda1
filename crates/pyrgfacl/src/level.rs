//! Grid levels from Python: `0`, `1`, `2` or `"ci"`, parsed once into
//! [`pe_value::GridLevel`] (the binding of [`pe_value::level`]).

use pyo3::prelude::*;

use pe_value::GridLevel;

use crate::error::{arg, Result};

/// A level given as `0`, `1`, `2` or a string (`"ci"`); `None` is level 0.
pub fn grid_level(level: Option<&Bound<'_, PyAny>>) -> Result<GridLevel> {
    match level {
        None => Ok(GridLevel::default()),
        Some(l) => {
            crate::convert::reject_bool(l, "level")?;
            let name = if let Ok(i) = l.extract::<i64>() {
                i.to_string()
            } else if let Ok(s) = l.extract::<String>() {
                s
            } else {
                return Err(arg("level must be 0, 1, 2 or \"ci\""));
            };
            name.parse::<GridLevel>()
                .map_err(|e| arg(pe_value::OptimalError::from(e)))
        }
    }
}
