//! `rgfacl._core.load_checkpoint`, the binding of [`Checkpoint::load`], and the records of a
//! run as Python objects: checkpoints, learning curves as `(trials, episodes)` arrays, the
//! per-game rows and paths ([`rgfacl_experiment::records`]).

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use rgfacl_experiment::{curve_grids, Checkpoint, CurveRow, FigureRun, Records, TableRun};

use crate::convert::{array_out, json_dict, json_value};
use crate::error::Result;
use crate::fis::Fis;
use crate::play::path_dict;

/// A trained trial's controllers as a dict: `algorithm, game, trial, seed, episodes, steps`,
/// `actor` and `critic` (the pursuer's, as `Fis`), `evader_actor` and `evader_critic` (game 3;
/// `None` otherwise).
pub fn checkpoint_dict<'py>(py: Python<'py>, c: Checkpoint) -> Result<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("algorithm", c.algorithm.name())?;
    d.set_item("game", c.game.number())?;
    d.set_item("trial", c.trial)?;
    d.set_item("seed", c.seed)?;
    d.set_item("episodes", c.episodes)?;
    d.set_item("steps", c.steps)?;
    d.set_item(
        "actor",
        Fis {
            inner: c.pursuer.actor,
        },
    )?;
    d.set_item(
        "critic",
        Fis {
            inner: c.pursuer.critic,
        },
    )?;
    let (actor, critic) = match c.evader {
        Some(e) => (Some(Fis { inner: e.actor }), Some(Fis { inner: e.critic })),
        None => (None, None),
    };
    d.set_item("evader_actor", actor)?;
    d.set_item("evader_critic", critic)?;
    Ok(d)
}

fn curves_dict<'py>(
    py: Python<'py>,
    rows: &[CurveRow],
    trials: usize,
    episodes: usize,
) -> Result<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let shape = [trials, episodes];
    for g in curve_grids(rows, trials, episodes) {
        let d = PyDict::new(py);
        d.set_item("capture_time", array_out(py, &shape, g.capture_time)?)?;
        d.set_item("return", array_out(py, &shape, g.return_pursuer)?)?;
        d.set_item("mean_abs_td", array_out(py, &shape, g.mean_abs_td)?)?;
        d.set_item("steps", array_out(py, &shape, g.steps)?)?;
        d.set_item("captured", array_out(py, &shape, g.captured)?)?;
        out.set_item(g.algorithm.name(), d)?;
    }
    Ok(out)
}

/// Adds `curves`, `trial_rows` and `controllers` to `d`.
fn add_records(
    py: Python<'_>,
    d: &Bound<'_, PyDict>,
    records: Records,
    trials: usize,
    episodes: usize,
) -> Result<()> {
    d.set_item(
        "curves",
        curves_dict(py, &records.curves, trials, episodes)?,
    )?;
    d.set_item(
        "trial_rows",
        json_value(py, serde_json::to_string(&records.trials))?,
    )?;
    let controllers = PyList::empty(py);
    for c in records.checkpoints {
        controllers.append(checkpoint_dict(py, c)?)?;
    }
    d.set_item("controllers", controllers)?;
    Ok(())
}

pub(crate) fn table_run_dict(py: Python<'_>, run: TableRun) -> Result<Bound<'_, PyDict>> {
    let d = json_dict(py, serde_json::to_string(&run.result))?;
    d.set_item("text", run.result.render_text())?;
    let (trials, episodes) = (run.result.trials, run.result.episodes);
    add_records(py, &d, run.records, trials, episodes)?;
    Ok(d)
}

pub(crate) fn figure_run_dict(py: Python<'_>, run: FigureRun) -> Result<Bound<'_, PyDict>> {
    let d = json_dict(py, serde_json::to_string(&run.result))?;
    d.set_item("text", run.result.render_text())?;
    let (trials, episodes) = (run.result.trials, run.result.episodes);
    add_records(py, &d, run.records, trials, episodes)?;
    let learned = PyList::empty(py);
    for p in &run.learned_paths {
        learned.append(path_dict(py, p)?)?;
    }
    d.set_item("learned_paths", learned)?;
    d.set_item("classical_path", path_dict(py, &run.classical_path)?)?;
    Ok(d)
}

/// Read a trained trial's controllers from a `controllers/<algo>_trial<NN>.json` file written by
/// a run with `out` (or the binary's `--out`): the dict of [`checkpoint_dict`].
#[pyfunction]
pub fn load_checkpoint(py: Python<'_>, path: PathBuf) -> Result<Bound<'_, PyDict>> {
    checkpoint_dict(py, Checkpoint::load(&path)?)
}
