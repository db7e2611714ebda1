//! `rgfacl._core.baird`, the binding of [`fuzzy_core::baird::run`]: Baird's counterexample run
//! through the learners' critic with both updates, each run's record as numpy arrays.

use fuzzy_core::baird::{run, BairdSettings, BairdTrace, INITIAL_WEIGHTS, N_WEIGHTS};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{array_out, count, shape_str, take, ArrayIn};
use crate::error::{arg, Result};

/// A whole-number argument that must be >= 1, as `usize`.
/// One update's record: `sweep` (int64), `weight_norm`, `value_rms`, `bellman_rms` (float64,
/// one entry per recorded sweep), `weights` (float64, `(entries, 8)`), `overflowed_at`.
fn trace_dict<'py>(py: Python<'py>, t: &BairdTrace) -> Result<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let n = t.sweep.len();
    let sweeps: Vec<i64> = t.sweep.iter().map(|&s| s as i64).collect();
    d.set_item("sweep", array_out(py, &[n], sweeps)?)?;
    d.set_item("weight_norm", array_out(py, &[n], t.weight_norm.clone())?)?;
    d.set_item("value_rms", array_out(py, &[n], t.value_rms.clone())?)?;
    d.set_item("bellman_rms", array_out(py, &[n], t.bellman_rms.clone())?)?;
    let w: Vec<f64> = t.weights.iter().flatten().copied().collect();
    d.set_item("weights", array_out(py, &[n, N_WEIGHTS], w)?)?;
    d.set_item("overflowed_at", t.overflowed_at)?;
    Ok(d)
}

/// Baird's counterexample: `sweeps` synchronous sweeps of the direct and of the residual
/// gradient critic update from `initial_weights` (default `(1, 1, 1, 1, 1, 1, 10, 1)`), step
/// `alpha`, discount `gamma`, recording every `record_every`-th sweep. Returns a dict with
/// `settings`, `direct`, `residual` (each `sweep`, `weight_norm`, `value_rms`, `bellman_rms`,
/// `weights`, `overflowed_at`) and `text` (the table `rgfacl baird` prints). The GIL is
/// released while it runs.
#[pyfunction]
#[pyo3(signature = (sweeps = None, alpha = 0.01, gamma = 0.99, initial_weights = None, record_every = None))]
pub fn baird<'py>(
    py: Python<'py>,
    sweeps: Option<&Bound<'py, PyAny>>,
    alpha: f64,
    gamma: f64,
    initial_weights: Option<ArrayIn<'py>>,
    record_every: Option<&Bound<'py, PyAny>>,
) -> Result<Bound<'py, PyDict>> {
    let defaults = BairdSettings::default();
    let sweeps = match sweeps {
        Some(s) => count(s, "sweeps")?,
        None => defaults.sweeps,
    };
    let record_every = match record_every {
        Some(r) => count(r, "record_every")?,
        None => defaults.record_every,
    };
    let initial_weights = match initial_weights {
        Some(w) => {
            let (shape, v) = take(&w);
            if shape.len() != 1 || shape[0] != N_WEIGHTS {
                return Err(arg(format!(
                    "initial_weights must have shape ({N_WEIGHTS},), got shape {}",
                    shape_str(&shape)
                )));
            }
            v
        }
        None => INITIAL_WEIGHTS.to_vec(),
    };
    let settings = BairdSettings {
        sweeps,
        alpha,
        gamma,
        initial_weights,
        record_every,
    };
    let r = py.detach(|| run(&settings))?;
    let d = PyDict::new(py);
    let s = PyDict::new(py);
    s.set_item("sweeps", r.settings.sweeps)?;
    s.set_item("alpha", r.settings.alpha)?;
    s.set_item("gamma", r.settings.gamma)?;
    s.set_item(
        "initial_weights",
        array_out(py, &[N_WEIGHTS], r.settings.initial_weights.clone())?,
    )?;
    s.set_item("record_every", r.settings.record_every)?;
    d.set_item("settings", s)?;
    d.set_item("direct", trace_dict(py, &r.direct)?)?;
    d.set_item("residual", trace_dict(py, &r.residual)?)?;
    d.set_item("text", r.render_text())?;
    Ok(d)
}
