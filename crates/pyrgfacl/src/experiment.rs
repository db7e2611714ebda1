//! `rgfacl._core.train`, `reproduce` and `load_checkpoint`, the bindings of
//! [`rgfacl_experiment::run_train`], [`rgfacl_experiment::run_reproduce`] and
//! [`Checkpoint::load`]: the binary's `rgfacl train` and `rgfacl reproduce`, with the GIL
//! released while they run. Arguments are parsed into the library's request types and nothing
//! else; the defaults are the library's.
//!
//! A run comes back as one dict. Its first keys are the binary's `--json` output, made by
//! serialising the same Rust result with `serde_json` and reading it with Python's `json`, so
//! keys and values are those of the binary for the same arguments, bit for bit. Then:
//!
//! | key | what |
//! |---|---|
//! | `text` | the binary's text output (the table, or the figure summary) |
//! | `curves` | `{algo: {"capture_time", "return", "mean_abs_td", "steps", "captured"}}`, arrays of shape `(trials, episodes)`; `capture_time` NaN without capture (`curves.csv`) |
//! | `trial_rows` | one dict per evaluation game (`trials.csv`) |
//! | `controllers` | one dict per trained trial ([`checkpoint_dict`]; `controllers/*.json`) |
//! | `learned_paths`, `classical_path` | figures only: path dicts ([`crate::play::path_dict`]) |
//!
//! (`trial_rows`, not `trials`: `trials` is the binary's trial count.)

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Duration;

use fuzzy_core::Algorithm;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use rgfacl_experiment::{
    curve_grids, run_reproduce, run_train, Checkpoint, CurveRow, ExperimentRun, FigureRun, Records,
    Reproduce, ReproduceRequest, ReproduceRun, TableRun, TrainRequest,
};

use rgfacl_experiment::control::{Control, FolderMode, RunControl};

use crate::convert::{array_out, count, seed as seed_arg, whole};
use crate::error::{arg, Result};
use crate::fis::Fis;
use crate::paper::paper_game;
use crate::play::path_dict;
use crate::train::RunConfig;

// ---------------------------------------------------------------------------------------------
// Running with the GIL released, with an optional progress line
// ---------------------------------------------------------------------------------------------

/// Writes `text` to Python's `sys.stderr` (so notebooks show it), re-attaching to do so.
pub(crate) fn write_stderr(text: &str) {
    Python::attach(|py| {
        if let Ok(err) = py.import("sys").and_then(|s| s.getattr("stderr")) {
            let _ = err.call_method1("write", (text,));
            let _ = err.call_method0("flush");
        }
    });
}

fn progress_line(label: &str, done: u64, total: u64) -> String {
    let pct = (100 * done).checked_div(total).unwrap_or(100);
    format!("\r{label}: {done}/{total} episodes ({pct}%)")
}

/// How often the calling thread wakes to check for signals (and redraw the progress line).
const SIGNAL_CHECK: Duration = Duration::from_millis(100);
/// How often the progress line is redrawn.
const PROGRESS_EVERY: u32 = 3;

/// Runs `work` on a scoped thread with the GIL released, and keeps this (the calling) thread
/// answering signals: it wakes every 100 ms, re-attaches and calls `check_signals`, so Ctrl-C
/// (or a Jupyter kernel interrupt) raises `KeyboardInterrupt` within about 0.1 s plus one
/// training episode. On a signal it sets the run's cancel flag, waits for the worker (which
/// stops before its next episode) and returns the signal's exception. With `show`, it also
/// writes `label: done/total episodes (p%)` to Python's `sys.stderr` about every 0.3 s, and a
/// last line with a newline at the end.
pub(crate) fn detached<T, F>(
    py: Python<'_>,
    label: &str,
    total: u64,
    show: bool,
    folder: FolderMode,
    work: F,
) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&dyn RunControl) -> T + Send,
{
    let (done, finished, cancel) = (
        &AtomicU64::new(0),
        &AtomicBool::new(false),
        &AtomicBool::new(false),
    );
    py.detach(|| {
        std::thread::scope(|s| {
            let me = std::thread::current();
            let worker = s.spawn(move || {
                let tick = || {
                    done.fetch_add(1, Ordering::Relaxed);
                };
                let control = Control::new(&tick).with_cancel(cancel).with_folder(folder);
                let r = work(&control);
                finished.store(true, Ordering::Release);
                me.unpark();
                r
            });
            let mut shown = None;
            let mut wakes = 0u32;
            let mut signal: Option<PyErr> = None;
            // `finished` wakes this thread as soon as the work is done; `is_finished` ends the
            // loop should the work panic instead (the panic is then re-raised by `join`).
            while !(finished.load(Ordering::Acquire) || worker.is_finished()) {
                std::thread::park_timeout(SIGNAL_CHECK);
                if signal.is_none() {
                    if let Err(e) = Python::attach(|py| py.check_signals()) {
                        cancel.store(true, Ordering::Relaxed);
                        signal = Some(e);
                    }
                }
                wakes = wakes.wrapping_add(1);
                if show && signal.is_none() && wakes % PROGRESS_EVERY == 0 {
                    let n = done.load(Ordering::Relaxed);
                    if shown != Some(n) {
                        shown = Some(n);
                        write_stderr(&progress_line(label, n, total));
                    }
                }
            }
            let out = match worker.join() {
                Ok(r) => r,
                Err(panic) => std::panic::resume_unwind(panic),
            };
            if show {
                let n = done.load(Ordering::Relaxed);
                let last = if shown == Some(n) {
                    String::new()
                } else {
                    progress_line(label, n, total)
                };
                write_stderr(&format!("{last}\n"));
            }
            match signal {
                Some(e) => Err(e),
                None => Ok(out),
            }
        })
    })
}

/// The folder policy of `force` and `resume`.
pub(crate) fn folder_mode(force: bool, resume: bool) -> Result<FolderMode> {
    match (force, resume) {
        (true, true) => Err(arg("give at most one of force=True and resume=True")),
        (true, false) => Ok(FolderMode::Force),
        (false, true) => Ok(FolderMode::Resume),
        (false, false) => Ok(FolderMode::New),
    }
}

// ---------------------------------------------------------------------------------------------
// Results as Python objects
// ---------------------------------------------------------------------------------------------

/// A result serialised as the binary prints it with `--json` (`serde_json::to_string`), read
/// back by Python's `json.loads`.
fn json_value(py: Python<'_>, text: serde_json::Result<String>) -> Result<Bound<'_, PyAny>> {
    let text = text.map_err(|e| arg(format!("internal error: cannot serialise a result: {e}")))?;
    Ok(py.import("json")?.call_method1("loads", (text,))?)
}

pub(crate) fn json_dict(
    py: Python<'_>,
    text: serde_json::Result<String>,
) -> Result<Bound<'_, PyDict>> {
    Ok(json_value(py, text)?
        .cast_into::<PyDict>()
        .map_err(PyErr::from)?)
}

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

fn table_run_dict(py: Python<'_>, run: TableRun) -> Result<Bound<'_, PyDict>> {
    let d = json_dict(py, serde_json::to_string(&run.result))?;
    d.set_item("text", run.result.render_text())?;
    let (trials, episodes) = (run.result.trials, run.result.episodes);
    add_records(py, &d, run.records, trials, episodes)?;
    Ok(d)
}

fn figure_run_dict(py: Python<'_>, run: FigureRun) -> Result<Bound<'_, PyDict>> {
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

// ---------------------------------------------------------------------------------------------
// The functions
// ---------------------------------------------------------------------------------------------

/// `rgfacl train`: train `algo` on `game` for `trials` independent trials (in parallel) and
/// evaluate each trained pursuer, noise-free, from `eval_starts`. Every argument left `None`
/// takes the library's default ([`TrainRequest`]). With `out`, writes the run folder there as
/// the binary does (`config.toml`, `controllers/`, `curves.csv`, `trials.csv`, `result.json`);
/// without it nothing is written.
#[pyfunction]
#[pyo3(signature = (algo = None, game = None, episodes = None, steps = None, trials = None,
                    seed = None, config = None, eval_starts = None, out = None, progress = false,
                    force = false, resume = false))]
#[allow(clippy::too_many_arguments)]
pub fn train<'py>(
    py: Python<'py>,
    algo: Option<&str>,
    game: Option<&Bound<'py, PyAny>>,
    episodes: Option<&Bound<'py, PyAny>>,
    steps: Option<&Bound<'py, PyAny>>,
    trials: Option<&Bound<'py, PyAny>>,
    seed: Option<&Bound<'py, PyAny>>,
    config: Option<&RunConfig>,
    eval_starts: Option<Vec<(f64, f64)>>,
    out: Option<PathBuf>,
    progress: bool,
    force: bool,
    resume: bool,
) -> Result<Bound<'py, PyDict>> {
    let mode = folder_mode(force, resume)?;
    let req = TrainRequest {
        algorithm: algo.map(str::parse::<Algorithm>).transpose().map_err(arg)?,
        game: game.map(paper_game).transpose()?,
        episodes: episodes.map(|e| count(e, "episodes")).transpose()?,
        steps: steps.map(|s| count(s, "steps")).transpose()?,
        trials: trials.map(|t| count(t, "trials")).transpose()?,
        seed: seed.map(seed_arg).transpose()?,
        eval_starts,
        config: config.map(|c| c.inner.clone()).unwrap_or_default(),
    };
    // A configured optimal evader's grid is solved here on first use (a note on stderr).
    let level = req.config.evader.optimal_level;
    // Ctrl-C while it solves raises KeyboardInterrupt (nothing is cached).
    let plan = crate::optimal::solving(py, |cancelled| {
        let mut note = crate::optimal::first_use_note(false, "optimal evader", level);
        req.resolve_with(pe_value::store::default_dir().as_deref(), &mut |k, r| {
            note(k, r) && !cancelled()
        })
    })??;
    let label = format!(
        "rgfacl train --algo {} --game {}",
        plan.spec.algorithm(),
        plan.spec.game()
    );
    let run = detached(py, &label, plan.total_episodes(), progress, mode, |c| {
        run_train(&plan, out.as_deref(), c)
    })??;
    table_run_dict(py, run)
}

/// `rgfacl reproduce --table N | --figure N | --all`: one of the paper's Tables 2-4 (the
/// classical row and the three learners), Figures 4-9 (game 3, learned and classical paths),
/// or all of them. `trials` defaults to the paper's (20 for tables, 1 for figures);
/// `episodes` and `steps` replace the paper's (the binary's hidden flags, for quick checks).
/// With `out`, writes the run folder there as the binary does; without it nothing is written.
#[pyfunction]
#[pyo3(signature = (table = None, figure = None, all = false, trials = None, seed = None,
                    config = None, out = None, progress = false, episodes = None, steps = None,
                    force = false, resume = false))]
#[allow(clippy::too_many_arguments)]
pub fn reproduce<'py>(
    py: Python<'py>,
    table: Option<&Bound<'py, PyAny>>,
    figure: Option<&Bound<'py, PyAny>>,
    all: bool,
    trials: Option<&Bound<'py, PyAny>>,
    seed: Option<&Bound<'py, PyAny>>,
    config: Option<&RunConfig>,
    out: Option<PathBuf>,
    progress: bool,
    episodes: Option<&Bound<'py, PyAny>>,
    steps: Option<&Bound<'py, PyAny>>,
    force: bool,
    resume: bool,
) -> Result<Bound<'py, PyDict>> {
    let mode = folder_mode(force, resume)?;
    let number = |obj: &Bound<'py, PyAny>, name: &str, expected: &str| -> Result<u8> {
        let v = whole(obj, name)?;
        u8::try_from(v).map_err(|_| {
            arg(format!(
                "the paper has no {name} {v} in Section 6: expected {expected}"
            ))
        })
    };
    let what = match (table, figure, all) {
        (Some(t), None, false) => Reproduce::Table(number(t, "table", "2, 3 or 4")?),
        (None, Some(f), false) => Reproduce::Figure(number(f, "figure", "4 to 9")?),
        (None, None, true) => Reproduce::All,
        _ => {
            return Err(arg(
                "give exactly one of table (2, 3 or 4), figure (4 to 9) or all=True",
            ))
        }
    };
    let req = ReproduceRequest {
        what,
        seed: seed.map(seed_arg).transpose()?,
        trials: trials.map(|t| count(t, "trials")).transpose()?,
        episodes: episodes.map(|e| count(e, "episodes")).transpose()?,
        steps: steps.map(|s| count(s, "steps")).transpose()?,
        config: config.map(|c| c.inner.clone()).unwrap_or_default(),
    };
    let plan = req.resolve()?;
    let label = match what {
        Reproduce::Table(n) => format!("rgfacl reproduce --table {n}"),
        Reproduce::Figure(n) => format!("rgfacl reproduce --figure {n}"),
        Reproduce::All => "rgfacl reproduce --all".to_string(),
    };
    let out = out.as_deref();
    let run = detached(py, &label, plan.total_episodes(), progress, mode, |c| {
        run_reproduce(&plan, out, c)
    })??;
    match run {
        ReproduceRun::One(one) => match *one {
            ExperimentRun::Table(t) => table_run_dict(py, t),
            ExperimentRun::Figure(f) => figure_run_dict(py, f),
        },
        ReproduceRun::All(all) => {
            let d = json_dict(py, serde_json::to_string(&all))?;
            let text: Vec<String> = all.experiments.iter().map(|e| e.render_text()).collect();
            d.set_item("text", text.join("\n"))?;
            Ok(d)
        }
    }
}

/// Read a trained trial's controllers from a `controllers/<algo>_trial<NN>.json` file written by
/// a run with `out` (or the binary's `--out`): the dict of [`checkpoint_dict`].
#[pyfunction]
pub fn load_checkpoint(py: Python<'_>, path: PathBuf) -> Result<Bound<'_, PyDict>> {
    checkpoint_dict(py, Checkpoint::load(&path)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn progress_line_counts_episodes() {
        assert_eq!(
            progress_line("rgfacl train", 50, 200),
            "\rrgfacl train: 50/200 episodes (25%)"
        );
        assert_eq!(progress_line("x", 0, 0), "\rx: 0/0 episodes (100%)");
    }
}
