//! `rgfacl._core.sweep_*`, the bindings of [`pe_sim::experiment::sweep`]: the pieces
//! `rgfacl.sweep` puts together, for the local backend (one call, [`sweep_run`]) and for the
//! Ray backend (plan, prepare, one [`sweep_point`] per Ray task, save, assemble). Every piece
//! takes the *resolved* grid text ([`sweep_plan`]'s first result), which names no file, so a
//! Ray worker on another machine needs nothing but the text and its index.
//!
//! | Python | Rust |
//! |---|---|
//! | `sweep_plan(text, origin=None, trials=None, seed=None)` -> `(resolved, points, axes)` | [`SweepRequest::resolve`], [`SweepPlan::resolved_toml`] |
//! | `sweep_prepare(resolved, out, resume)` -> indices still to run | [`prepare_folder`] |
//! | `sweep_point(resolved, index, threads=None)` -> the point's JSON | [`run_point`], [`point_json`] |
//! | `sweep_save(resolved, out, point)` | [`SweepPlan::parse_point`], [`save_point`] |
//! | `sweep_assemble(resolved, out)` -> `rows.json`'s text | [`assemble`] |
//! | `sweep_run(resolved, out, resume, progress=False)` -> `rows.json`'s text | [`run_sweep`] |
//!
//! The GIL is released while points run.

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use pe_sim::control::FolderMode;
use pe_sim::experiment::sweep::{
    assemble, point_json, prepare_folder, run_point, run_sweep, save_point, SweepPlan, SweepRequest,
};
use pyo3::prelude::*;

use crate::experiment::{detached, write_stderr};

use crate::convert::{count, seed as seed_arg};
use crate::error::{arg, Result};

fn plan_of(resolved: &str) -> Result<SweepPlan> {
    Ok(SweepRequest {
        text: resolved.to_string(),
        ..Default::default()
    }
    .resolve()?)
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

/// Write `out/grid.toml` (or, with `resume`, check it) and return the points still to run.
#[pyfunction]
pub fn sweep_prepare(resolved: &str, out: PathBuf, resume: bool) -> Result<Vec<usize>> {
    Ok(prepare_folder(&plan_of(resolved)?, &out, resume)?)
}

/// Run point `index` of a resolved grid (on `threads` threads, all by default) and return its
/// result as the JSON text of `points/NNNN.json`.
#[pyfunction]
#[pyo3(signature = (resolved, index, threads = None))]
pub fn sweep_point(
    py: Python<'_>,
    resolved: &str,
    index: &Bound<'_, PyAny>,
    threads: Option<&Bound<'_, PyAny>>,
) -> Result<String> {
    let plan = plan_of(resolved)?;
    let index = usize::try_from(crate::convert::whole(index, "index")?)
        .map_err(|_| arg(format!("index must be a whole number >= 0, got {index}")))?;
    let threads = threads.map(|t| count(t, "threads")).transpose()?;
    let pool = match threads {
        None => None,
        Some(n) => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| arg(format!("cannot start {n} threads: {e}")))?,
        ),
    };
    // Detached with signal checks: Ctrl-C stops the point between episodes.
    let r = detached(py, "", 0, false, FolderMode::New, |control| {
        let work = || run_point(&plan, index, control).map(|r| point_json(&r));
        match &pool {
            None => work(),
            Some(pool) => pool.install(work),
        }
    })?;
    Ok(r?)
}

/// Check a point's JSON against the grid and write it as `out/points/NNNN.json`.
#[pyfunction]
pub fn sweep_save(resolved: &str, out: PathBuf, point: &str) -> Result<usize> {
    let plan = plan_of(resolved)?;
    let r = plan.parse_point(point, "from a worker")?;
    save_point(&out, &r)?;
    Ok(r.point)
}

/// Assemble `rows.json`, `rows.csv` and `games.csv` from the point files; returns `rows.json`'s
/// text.
#[pyfunction]
pub fn sweep_assemble(py: Python<'_>, resolved: &str, out: PathBuf) -> Result<String> {
    let plan = plan_of(resolved)?;
    let run = py.detach(|| assemble(&plan, &out))?;
    Ok(run.rows_json())
}

/// The local backend: every point still to run, points and trials in one rayon pool; returns
/// `rows.json`'s text. With `progress`, one `rgfacl sweep: k/n points` line per finished point
/// on `sys.stderr`.
#[pyfunction]
#[pyo3(signature = (resolved, out, resume = false, progress = false))]
pub fn sweep_run(
    py: Python<'_>,
    resolved: &str,
    out: PathBuf,
    resume: bool,
    progress: bool,
) -> Result<String> {
    let plan = plan_of(resolved)?;
    let total = plan.len();
    let done = AtomicUsize::new(0);
    let on_point = || {
        let k = done.fetch_add(1, Ordering::Relaxed) + 1;
        if progress {
            write_stderr(&format!("rgfacl sweep: {k}/{total} points run\n"));
        }
    };
    // Detached with signal checks: Ctrl-C stops the sweep; the finished points stay on disk.
    let run = detached(py, "", 0, false, FolderMode::New, |control| {
        run_sweep(&plan, &out, resume, &on_point, control)
    })??;
    Ok(run.rows_json())
}
