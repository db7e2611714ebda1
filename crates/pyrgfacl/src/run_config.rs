//! `rgfacl._core.RunConfig`, the binding of [`rgfacl_experiment::run_config::RunConfig`]: everything a training
//! run is configured by (sections `game`, `learner`, `evader_learner`, `fis`, `starts`), the
//! value of the binary's `--config FILE.toml`, always validated.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::{PyTuple, PyType};

use crate::config::GameConfig;
use crate::error::{json, Result};

/// A run configuration: game constants, learner settings, the evader's learner settings (game
/// 3), the initial FIS layout and the training starts. `RunConfig()` is the default every run
/// uses without `--config`.
#[pyclass(module = "rgfacl._core", name = "RunConfig", eq, frozen)]
#[derive(Clone, PartialEq)]
pub struct RunConfig {
    pub inner: rgfacl_experiment::run_config::RunConfig,
}

#[pymethods]
impl RunConfig {
    /// The defaults (docs/hyperparameters.md).
    #[new]
    fn py_new() -> Self {
        RunConfig {
            inner: rgfacl_experiment::run_config::RunConfig::default(),
        }
    }

    /// Parse TOML text as `--config` does (unknown keys rejected, missing keys defaulted, errors
    /// with line and column) and validate it.
    #[staticmethod]
    fn from_toml(text: &str) -> Result<Self> {
        Ok(RunConfig {
            inner: rgfacl_experiment::run_config::RunConfig::from_toml_str(text, None)?,
        })
    }

    /// Read a TOML file as `--config FILE.toml` does; errors name the file, line and column.
    #[staticmethod]
    fn from_toml_file(path: PathBuf) -> Result<Self> {
        Ok(RunConfig {
            inner: rgfacl_experiment::run_config::RunConfig::from_toml_file(&path)?,
        })
    }

    /// Parse JSON with the fields of the TOML form (unknown keys rejected) and validate it.
    #[classmethod]
    fn from_json(_cls: &Bound<'_, PyType>, text: &str) -> Result<Self> {
        let inner: rgfacl_experiment::run_config::RunConfig =
            serde_json::from_str(text).map_err(|e| json("run config", e))?;
        inner.validate()?;
        Ok(RunConfig { inner })
    }

    /// Read a mapping with the sections of the TOML form (unknown keys rejected, missing keys
    /// defaulted) and validate it; an error names the key's path (`learner.gamma`).
    #[classmethod]
    fn from_dict(_cls: &Bound<'_, PyType>, mapping: &Bound<'_, PyAny>) -> Result<Self> {
        let inner: rgfacl_experiment::run_config::RunConfig =
            crate::convert::from_py(mapping, "run config")?;
        inner.validate()?;
        Ok(RunConfig { inner })
    }

    /// The resolved configuration as TOML (what a run writes to its `config.toml`).
    fn to_toml(&self) -> Result<String> {
        Ok(self.inner.to_toml_string()?)
    }

    /// The configuration as JSON text (floats exact).
    fn to_json(&self) -> Result<String> {
        serde_json::to_string(&self.inner).map_err(|e| json("run config", e))
    }

    /// The game constants (a copy).
    #[getter]
    fn game(&self) -> GameConfig {
        GameConfig {
            inner: self.inner.game.clone(),
        }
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
            "RunConfig.from_json('{}')",
            self.to_json().unwrap_or_default()
        )
    }
}
