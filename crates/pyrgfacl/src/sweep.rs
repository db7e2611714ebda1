//! `rgfacl._core.sweep_*`, the bindings of [`rgfacl_experiment::sweep`]: the pieces
//! `rgfacl.sweep` puts together, for the local backend (one call, [`sweep_run`]) and for the
//! Ray backend (open the folder, one [`sweep_trials`] per Ray task, store each result, then
//! [`sweep_run`] on the complete folder, which trains nothing and writes the rows). Every piece
//! takes the *resolved* grid text ([`sweep_plan`]'s first result), which names no file, so a
//! Ray worker on another machine needs nothing but the text and its trial's key.
//!
//! | Python | Rust |
//! |---|---|
//! | `sweep_plan(text, origin=None, trials=None, seed=None)` -> `(resolved, points, axes)` | [`SweepRequest::resolve`], [`SweepPlan::resolved_toml`] |
//! | `sweep_open(resolved, out, force=False, resume=False)` -> trials still to run, `[(point, algorithm, trial)]` | [`open_sweep`] |
//! | `sweep_trials(resolved, keys)` -> the trial files' JSON, one per `(point, algorithm, trial)` key | [`train_trial_units`] |
//! | `sweep_store(resolved, out, point, algorithm, trial, unit)` | [`store_trial_unit`] |
//! | `sweep_run(resolved, out, force=False, resume=False, progress=False)` -> `rows.json`'s text | [`run_sweep`] |
//!
//! The GIL is released while trials run.

use std::path::PathBuf;

use fuzzy_core::Algorithm;
use pyo3::prelude::*;
use rgfacl_experiment::control::FolderMode;
use rgfacl_experiment::sweep::{
    open_sweep, run_sweep, store_trial_unit, train_trial_units, SweepPlan, SweepRequest, TrialKey,
};

use crate::control::{detached, folder_mode};

use crate::convert::{count, seed as seed_arg};
use crate::error::{arg, Result};

fn plan_of(resolved: &str) -> Result<SweepPlan> {
    Ok(SweepRequest {
        text: resolved.to_string(),
        ..Default::default()
    }
    .resolve()?)
}

fn key_of(point: &Bound<'_, PyAny>, algorithm: &str, trial: &Bound<'_, PyAny>) -> Result<TrialKey> {
    let index = |v: &Bound<'_, PyAny>, what: &str| -> Result<usize> {
        usize::try_from(crate::convert::whole(v, what)?)
            .map_err(|_| arg(format!("{what} must be a whole number >= 0, got {v}")))
    };
    let algorithm: Algorithm = algorithm.parse().map_err(arg)?;
    Ok(TrialKey {
        point: index(point, "point")?,
        algorithm,
        trial: index(trial, "trial")?,
    })
}

/// Resolve a grid file's text: `(resolved grid text, number of points, axes)`.
#[pyfunction]
#[pyo3(signature = (text, origin = None, trials = None, seed = None))]
pub fn sweep_plan(
    text: &str,
    origin: Option<PathBuf>,
    trials: Option<&Bound<'_, PyAny>>,
    seed: Option<&Bound<'_, PyAny>>,
) -> Result<(String, usize, Vec<String>)> {
    let trials = trials.map(|t| count(t, "trials")).transpose()?;
    let seed = seed.map(seed_arg).transpose()?;
    let plan = SweepRequest {
        text: text.to_string(),
        origin,
        trials,
        seed,
    }
    .resolve()?;
    Ok((plan.resolved_toml(), plan.len(), plan.axes.clone()))
}

/// Open `out` for the sweep (write `manifest.json` and `grid.toml`, under the folder policy of
/// `force` and `resume`) and return the trials it does not hold yet, as
/// `(point, algorithm, trial)` tuples in order.
#[pyfunction]
#[pyo3(signature = (resolved, out, force = false, resume = false))]
pub fn sweep_open(
    resolved: &str,
    out: PathBuf,
    force: bool,
    resume: bool,
) -> Result<Vec<(usize, String, usize)>> {
    let plan = plan_of(resolved)?;
    let (_, todo) = open_sweep(&plan, &out, folder_mode(force, resume)?)?;
    Ok(todo
        .into_iter()
        .map(|k| (k.point, k.algorithm.name().to_string(), k.trial))
        .collect())
}

/// Train trials of a resolved grid one after the other (on this thread) and return their trial
/// files' JSON texts, in order: one Ray task's work. Every key is checked before any trial runs.
#[pyfunction]
pub fn sweep_trials(
    py: Python<'_>,
    resolved: &str,
    keys: Vec<(Bound<'_, PyAny>, String, Bound<'_, PyAny>)>,
) -> Result<Vec<String>> {
    let plan = plan_of(resolved)?;
    let keys = keys
        .iter()
        .map(|(point, algorithm, trial)| key_of(point, algorithm, trial))
        .collect::<Result<Vec<_>>>()?;
    // Detached with signal checks: Ctrl-C stops the trial in progress between episodes.
    let r = detached(py, "", 0, false, FolderMode::New, |control| {
        train_trial_units(&plan, &keys, control)
    })?;
    Ok(r?)
}

/// Check a trial file's text (from [`sweep_trials`]) against the grid and record it in the
/// sweep folder `out` (opened by [`sweep_open`]).
#[pyfunction]
pub fn sweep_store(
    resolved: &str,
    out: PathBuf,
    point: &Bound<'_, PyAny>,
    algorithm: &str,
    trial: &Bound<'_, PyAny>,
    unit: &str,
) -> Result<()> {
    let plan = plan_of(resolved)?;
    let key = key_of(point, algorithm, trial)?;
    Ok(store_trial_unit(&plan, &out, key, unit)?)
}

/// The local backend: open `out`, train every trial still to run (all points' trials in one
/// rayon pool), write the rows and mark the folder complete; returns `rows.json`'s text. With
/// `progress`, a progress line on `sys.stderr` as the episodes go by.
#[pyfunction]
#[pyo3(signature = (resolved, out, force = false, resume = false, progress = false))]
pub fn sweep_run(
    py: Python<'_>,
    resolved: &str,
    out: PathBuf,
    force: bool,
    resume: bool,
    progress: bool,
) -> Result<String> {
    let plan = plan_of(resolved)?;
    let mode = folder_mode(force, resume)?;
    // Detached with signal checks: Ctrl-C stops the sweep; the finished trials stay on disk.
    let run = detached(
        py,
        "rgfacl sweep",
        plan.total_episodes(),
        progress,
        mode,
        |control| run_sweep(&plan, &out, mode, control),
    )??;
    Ok(run.rows_json())
}
