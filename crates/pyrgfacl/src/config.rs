//! `rgfacl._core.GameConfig`, the binding of [`pe_sim::config::GameConfig`]: the game's
//! constants (Section 6 of the paper by default), always validated.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::{PyTuple, PyType};

use crate::error::{json, Result};

/// The game's constants: robots (speed, wheelbase, steering limit, start pose), sampling time,
/// capture radius, reward, optional switching distance. `GameConfig()` is the paper's game.
#[pyclass(module = "rgfacl._core", name = "GameConfig", eq, frozen)]
#[derive(Clone, PartialEq)]
pub struct GameConfig {
    pub inner: pe_sim::GameConfig,
}

/// What a `config=None` argument of a game means, checked: the given configuration, or the
/// paper's.
pub(crate) fn checked_game(config: Option<&GameConfig>) -> Result<pe_sim::CheckedGameConfig> {
    Ok(config
        .map(|c| c.inner.clone())
        .unwrap_or_default()
        .checked()?)
}

#[pymethods]
impl GameConfig {
    /// The paper's game (Section 6).
    #[new]
    fn py_new() -> Self {
        GameConfig {
            inner: pe_sim::GameConfig::default(),
        }
    }

    /// Parse TOML text (unknown keys rejected, missing keys defaulted) and validate it.
    #[staticmethod]
    fn from_toml(text: &str) -> Result<Self> {
        Ok(GameConfig {
            inner: pe_sim::GameConfig::from_toml_str(text)?,
        })
    }

    /// Read a TOML file and validate it; errors name the file and line.
    #[staticmethod]
    fn from_toml_file(path: PathBuf) -> Result<Self> {
        Ok(GameConfig {
            inner: pe_sim::GameConfig::from_toml_file(path)?,
        })
    }

    /// Parse JSON with the fields of the TOML form (unknown keys rejected) and validate it.
    #[classmethod]
    fn from_json(_cls: &Bound<'_, PyType>, text: &str) -> Result<Self> {
        let inner: pe_sim::GameConfig =
            serde_json::from_str(text).map_err(|e| json("game config", e))?;
        inner.validate()?;
        Ok(GameConfig { inner })
    }

    /// Read a mapping with the fields of the TOML form (unknown keys rejected, missing keys
    /// defaulted) and validate it; an error names the key's path (`pursuer.speed`).
    #[classmethod]
    fn from_dict(_cls: &Bound<'_, PyType>, mapping: &Bound<'_, PyAny>) -> Result<Self> {
        let inner: pe_sim::GameConfig = crate::convert::from_py(mapping, "game config")?;
        inner.validate()?;
        Ok(GameConfig { inner })
    }

    /// The configuration as TOML text.
    fn to_toml(&self) -> Result<String> {
        Ok(self.inner.to_toml_string()?)
    }

    /// The configuration as JSON text (floats exact).
    fn to_json(&self) -> Result<String> {
        serde_json::to_string(&self.inner).map_err(|e| json("game config", e))
    }

    /// Sampling time T (s).
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.dt
    }

    /// Capture radius d_c (m).
    #[getter]
    fn capture_radius(&self) -> f64 {
        self.inner.capture_radius
    }

    /// The intelligent evader's switching distance d_bar (m): Eq. 32 unless overridden.
    #[getter]
    fn d_bar(&self) -> f64 {
        self.inner.d_bar()
    }

    /// The pursuer's steering limit u_p,max (rad).
    #[getter]
    fn pursuer_max_steer(&self) -> f64 {
        self.inner.pursuer.max_steer
    }

    /// The evader's steering limit u_e,max (rad).
    #[getter]
    fn evader_max_steer(&self) -> f64 {
        self.inner.evader.max_steer
    }

    /// The evader's configured start position (x, y) (m).
    #[getter]
    fn evader_start(&self) -> (f64, f64) {
        (self.inner.evader.x, self.inner.evader.y)
    }

    /// Pickle through the JSON form.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> Result<Bound<'py, PyTuple>> {
        let py = slf.py();
        let from_json = slf.get_type().getattr("from_json")?;
        let args = PyTuple::new(py, [slf.get().to_json()?])?;
        Ok(PyTuple::new(py, [from_json, args.into_any()])?)
    }

    fn __repr__(&self) -> String {
        format!(
            "GameConfig.from_json('{}')",
            self.to_json().unwrap_or_default()
        )
    }
}
