//! `rgfacl._core.train`, `reproduce` and `load_checkpoint`, the bindings of
//! [`pe_sim::experiment::run_train`], [`run_table`] / [`run_figure`] and [`Checkpoint::load`]:
//! the binary's `rgfacl train` and `rgfacl reproduce --table N | --figure N`, with the GIL
//! released while they run.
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
use pe_sim::experiment::{
    run_figure, run_table, run_train, Checkpoint, CurveRow, Experiment, FigureRun, FigureSpec,
    Records, RunOptions, TableRun, TableSpec, TrainRequest,
};
use pe_sim::paper::PaperGame;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::{array_out, count, seed as seed_arg, whole};
use crate::error::{arg, Result};
use crate::fis::Fis;
use crate::play::path_dict;
use crate::train::RunConfig;

// ---------------------------------------------------------------------------------------------
// Pure Rust: learning curves as (trials, episodes) grids
// ---------------------------------------------------------------------------------------------

/// One learner's learning curves, each a `trials x episodes` grid in row-major order (row =
/// trial, column = episode).
#[derive(Debug, Clone, PartialEq)]
pub struct CurveGrid {
    /// The learner.
    pub algorithm: Algorithm,
    /// Capture time (s), NaN without capture.
    pub capture_time: Vec<f64>,
    /// Undiscounted return of the pursuer.
    pub return_pursuer: Vec<f64>,
    /// Mean |TD error| of the pursuer's critic.
    pub mean_abs_td: Vec<f64>,
    /// Steps played.
    pub steps: Vec<i64>,
    /// Whether the pursuer captured.
    pub captured: Vec<bool>,
}

/// The rows of `curves.csv` as one grid per learner, learners in order of first appearance.
/// Cells no row fills (none, for a finished run) stay NaN / 0 / false.
pub fn curve_grids(rows: &[CurveRow], trials: usize, episodes: usize) -> Vec<CurveGrid> {
    let n = trials * episodes;
    let mut grids: Vec<CurveGrid> = Vec::new();
    for r in rows {
        if r.trial >= trials || r.episode >= episodes {
            continue;
        }
        let g = match grids.iter().position(|g| g.algorithm == r.algorithm) {
            Some(i) => &mut grids[i],
            None => {
                grids.push(CurveGrid {
                    algorithm: r.algorithm,
                    capture_time: vec![f64::NAN; n],
                    return_pursuer: vec![f64::NAN; n],
                    mean_abs_td: vec![f64::NAN; n],
                    steps: vec![0; n],
                    captured: vec![false; n],
                });
                grids.last_mut().expect("just pushed")
            }
        };
        let i = r.trial * episodes + r.episode;
        g.capture_time[i] = r.capture_time.unwrap_or(f64::NAN);
        g.return_pursuer[i] = r.return_pursuer;
        g.mean_abs_td[i] = r.mean_abs_td;
        g.steps[i] = i64::try_from(r.steps).unwrap_or(i64::MAX);
        g.captured[i] = r.captured;
    }
    grids
}

// ---------------------------------------------------------------------------------------------
// Running with the GIL released, with an optional progress line
// ---------------------------------------------------------------------------------------------

fn write_stderr(text: &str) {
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

/// Runs `work` with the GIL released. With `show`, `work` runs on a scoped thread while this
/// one writes `label: done/total episodes (p%)` to Python's `sys.stderr` every quarter second
/// (re-attaching only to write), and a last line with a newline at the end.
fn detached<T, F>(py: Python<'_>, label: &str, total: u64, show: bool, work: F) -> T
where
    T: Send,
    F: FnOnce(&(dyn Fn() + Sync)) -> T + Send,
{
    if !show {
        return py.detach(|| work(&|| {}));
    }
    let (done, finished) = (&AtomicU64::new(0), &AtomicBool::new(false));
    py.detach(|| {
        std::thread::scope(|s| {
            let me = std::thread::current();
            let worker = s.spawn(move || {
                let r = work(&|| {
                    done.fetch_add(1, Ordering::Relaxed);
                });
                finished.store(true, Ordering::Release);
                me.unpark();
                r
            });
            let mut shown = None;
            // `finished` wakes this thread as soon as the work is done; `is_finished` ends the
            // loop should the work panic instead (the panic is then re-raised by `join`).
            while !(finished.load(Ordering::Acquire) || worker.is_finished()) {
                std::thread::park_timeout(Duration::from_millis(250));
                let n = done.load(Ordering::Relaxed);
                if shown != Some(n) {
                    shown = Some(n);
                    write_stderr(&progress_line(label, n, total));
                }
            }
            let out = match worker.join() {
                Ok(r) => r,
                Err(panic) => std::panic::resume_unwind(panic),
            };
            let n = done.load(Ordering::Relaxed);
            let last = if shown == Some(n) {
                String::new()
            } else {
                progress_line(label, n, total)
            };
            write_stderr(&format!("{last}\n"));
            out
        })
    })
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

fn json_dict(py: Python<'_>, text: serde_json::Result<String>) -> Result<Bound<'_, PyDict>> {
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
    d.set_item("game", c.game)?;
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

fn number_u8(obj: &Bound<'_, PyAny>, name: &str, expected: &str) -> Result<u8> {
    let v = whole(obj, name)?;
    u8::try_from(v).map_err(|_| {
        arg(format!(
            "the paper has no {name} {v} in Section 6: expected {expected}"
        ))
    })
}

/// `rgfacl train`: train `algo` on `game` for `trials` independent trials (in parallel) and
/// evaluate each trained pursuer, noise-free, from `eval_starts` (default: the game's paper
/// starts). `steps` defaults to the game's episode length. With `out`, writes the run folder
/// there as the binary does (`config.toml`, `controllers/`, `curves.csv`, `trials.csv`,
/// `result.json`); without it nothing is written.
#[pyfunction]
#[pyo3(signature = (algo = "rgfacl", game = None, episodes = None, steps = None, trials = None,
                    seed = None, config = None, eval_starts = None, out = None, progress = false))]
#[allow(clippy::too_many_arguments)]
pub fn train<'py>(
    py: Python<'py>,
    algo: &str,
    game: Option<&Bound<'py, PyAny>>,
    episodes: Option<&Bound<'py, PyAny>>,
    steps: Option<&Bound<'py, PyAny>>,
    trials: Option<&Bound<'py, PyAny>>,
    seed: Option<&Bound<'py, PyAny>>,
    config: Option<&RunConfig>,
    eval_starts: Option<Vec<(f64, f64)>>,
    out: Option<PathBuf>,
    progress: bool,
) -> Result<Bound<'py, PyDict>> {
    let algorithm: Algorithm = algo.parse().map_err(arg)?;
    let game = match game {
        Some(g) => {
            let n = whole(g, "game")?;
            u8::try_from(n)
                .ok()
                .and_then(PaperGame::from_number)
                .ok_or_else(|| arg(format!("game must be 1, 2 or 3, got {n}")))?
        }
        None => PaperGame::Two,
    };
    let mut req = TrainRequest::new(algorithm, game);
    if let Some(e) = episodes {
        req.episodes = count(e, "episodes")?;
    }
    if let Some(s) = steps {
        req.steps = count(s, "steps")?;
    }
    if let Some(t) = trials {
        req.trials = count(t, "trials")?;
    }
    if let Some(s) = seed {
        req.seed = seed_arg(s)?;
    }
    if let Some(starts) = eval_starts {
        req.eval_starts = starts;
    }
    if let Some(c) = config {
        req.config = c.inner.clone();
    }
    req.validate()?;
    let label = format!("rgfacl train --algo {algorithm} --game {}", game.number());
    let run = detached(py, &label, req.total_episodes(), progress, |tick| {
        run_train(&req, out.as_deref(), tick)
    })?;
    table_run_dict(py, run)
}

/// `rgfacl reproduce --table N` or `--figure N`: one of the paper's Tables 2-4 (the classical
/// row and the three learners) or Figures 4-9 (game 3, learned and classical paths). `trials`
/// defaults to the paper's (20 for tables, 1 for figures); `episodes` and `steps` replace the
/// paper's (the binary's hidden flags, for quick checks). With `out`, writes the run folder
/// there as the binary does; without it nothing is written.
#[pyfunction]
#[pyo3(signature = (table = None, figure = None, trials = None, seed = None, config = None,
                    out = None, progress = false, episodes = None, steps = None))]
#[allow(clippy::too_many_arguments)]
pub fn reproduce<'py>(
    py: Python<'py>,
    table: Option<&Bound<'py, PyAny>>,
    figure: Option<&Bound<'py, PyAny>>,
    trials: Option<&Bound<'py, PyAny>>,
    seed: Option<&Bound<'py, PyAny>>,
    config: Option<&RunConfig>,
    out: Option<PathBuf>,
    progress: bool,
    episodes: Option<&Bound<'py, PyAny>>,
    steps: Option<&Bound<'py, PyAny>>,
) -> Result<Bound<'py, PyDict>> {
    let experiment = match (table, figure) {
        (Some(t), None) => Experiment::Table(TableSpec::get(number_u8(t, "table", "2, 3 or 4")?)?),
        (None, Some(f)) => Experiment::Figure(FigureSpec::get(number_u8(f, "figure", "4 to 9")?)?),
        _ => {
            return Err(arg(
                "give exactly one of table (2, 3 or 4) or figure (4 to 9)",
            ))
        }
    };
    let opts = RunOptions {
        seed: seed.map(seed_arg).transpose()?.unwrap_or(1),
        trials: trials.map(|t| count(t, "trials")).transpose()?,
        episodes: episodes.map(|e| count(e, "episodes")).transpose()?,
        steps: steps.map(|s| count(s, "steps")).transpose()?,
        config: config.map(|c| c.inner.clone()).unwrap_or_default(),
    };
    opts.validate()?;
    let label = match experiment {
        Experiment::Table(t) => format!("rgfacl reproduce --table {}", t.number),
        Experiment::Figure(f) => format!("rgfacl reproduce --figure {}", f.number),
    };
    let total = experiment.total_episodes(&opts);
    let out = out.as_deref();
    match experiment {
        Experiment::Table(t) => {
            let run = detached(py, &label, total, progress, |tick| {
                run_table(t, &opts, out, tick)
            })?;
            table_run_dict(py, run)
        }
        Experiment::Figure(f) => {
            let run = detached(py, &label, total, progress, |tick| {
                run_figure(f, &opts, out, tick)
            })?;
            figure_run_dict(py, run)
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

    fn row(algorithm: Algorithm, trial: usize, episode: usize, t: Option<f64>) -> CurveRow {
        CurveRow {
            algorithm,
            trial,
            episode,
            captured: t.is_some(),
            capture_time: t,
            steps: 7,
            return_pursuer: 1.5,
            mean_abs_td: 0.25,
        }
    }

    #[test]
    fn curve_grids_put_trial_k_episode_e_at_row_k_column_e() {
        let rows = [
            row(Algorithm::Qlfis, 1, 0, Some(3.0)),
            row(Algorithm::Rgfacl, 0, 1, None),
            row(Algorithm::Qlfis, 0, 2, Some(4.0)),
            row(Algorithm::Qlfis, 5, 0, Some(9.0)), // out of range: ignored
        ];
        let g = curve_grids(&rows, 2, 3);
        assert_eq!(g.len(), 2);
        assert_eq!(
            (g[0].algorithm, g[1].algorithm),
            (Algorithm::Qlfis, Algorithm::Rgfacl)
        );
        let q = &g[0];
        assert_eq!(q.capture_time[3], 3.0);
        assert_eq!(q.capture_time[2], 4.0);
        assert!(q.capture_time[0].is_nan() && q.capture_time[5].is_nan());
        assert_eq!(q.captured, [false, false, true, true, false, false]);
        assert_eq!(q.steps, [0, 0, 7, 7, 0, 0]);
        assert!(g[1].capture_time[1].is_nan() && !g[1].captured[1]);
        assert_eq!(g[1].return_pursuer[1], 1.5);
        assert_eq!(g[1].mean_abs_td[1], 0.25);
    }

    #[test]
    fn progress_line_counts_episodes() {
        assert_eq!(
            progress_line("rgfacl train", 50, 200),
            "\rrgfacl train: 50/200 episodes (25%)"
        );
        assert_eq!(progress_line("x", 0, 0), "\rx: 0/0 episodes (100%)");
    }
}
