//! `rgfacl._core.train`, the binding of [`rgfacl_experiment::train`]
//! ([`rgfacl_experiment::TrainRequest`], [`rgfacl_experiment::run_train`]): the binary's
//! `rgfacl train`, with the GIL released while it runs (`reproduce` is its sibling,
//! [`crate::reproduce`]). Arguments are parsed into the library's request types and nothing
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
//! | `controllers` | one dict per trained trial ([`crate::records::checkpoint_dict`]; `controllers/*.json`) |
//! | `learned_paths`, `classical_path` | figures only: path dicts ([`crate::play::path_dict`]) |
//!
//! (`trial_rows`, not `trials`: `trials` is the binary's trial count.)

use std::path::PathBuf;

use fuzzy_core::Algorithm;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rgfacl_experiment::{run_train, TrainRequest};

use crate::control::{detached, folder_mode};
use crate::convert::{count, seed as seed_arg};
use crate::error::{arg, Result};
use crate::paper::paper_game;
use crate::records::table_run_dict;
use crate::run_config::RunConfig;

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
    let plan = crate::control::solving(py, |cancelled| {
        let mut note = crate::control::first_use_note(false, "optimal evader", level);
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
