//! The run folder, written atomically file by file with [`crate::output`]:
//!
//! | file | what |
//! | --- | --- |
//! | `config.toml` | first: the full resolved [`RunConfig`], after a comment header saying how to rerun it |
//! | `controllers/<algo>_trial<NN>.json` | the trained controllers ([`super::Checkpoint`]) |
//! | `curves.csv` | one row per training episode ([`super::CurveRow`]) |
//! | `trials.csv` | one row per evaluation game ([`super::TrialRow`]) |
//! | `learned_path_trial<NN>.csv`, `classical_path.csv` | figures: the paths ([`crate::play::PathRow`]) |
//! | `result.json` | last: the result `--json` prints |
//! | `REPORT.md` | `reproduce --all`: every table and figure, ours beside the paper's |
//! | `timings.json` | `reproduce --all`: wall time and thread count, the one file that varies run to run |
//!
//! Everything but `timings.json` is a function of the command, the configuration and the
//! seed: the same bytes whatever the number of threads.

use std::fmt::Write as _;
use std::path::Path;

use fuzzy_core::Algorithm;
use serde::Serialize;

use super::catalogue::Experiment;
use super::error::ExperimentError;
use super::records::Records;
use super::report::report_markdown;
use super::request::{RunOptions, TrainPlan};
use super::results::{AllResult, FigureRun, TableRun};
use crate::output::{write_atomic, write_csv_atomic, write_json_atomic, OutputError};
use crate::paper::PaperGame;
use crate::train::RunConfig;

/// What the header of `config.toml` says about the run.
pub(crate) struct Header {
    command: &'static str,
    experiment: String,
    rerun: String,
    algorithms: Vec<Algorithm>,
    game: PaperGame,
    episodes: usize,
    steps: usize,
    trials: usize,
    seed: u64,
}

impl Header {
    pub(crate) fn train(plan: &TrainPlan) -> Header {
        let s = &plan.spec;
        Header {
            command: "train",
            experiment: format!("game{}__{}__seed{}", s.game(), s.algorithm(), plan.seed),
            rerun: plan.rerun(),
            algorithms: vec![s.algorithm()],
            game: s.game(),
            episodes: s.episodes(),
            steps: s.steps(),
            trials: plan.trials,
            seed: plan.seed,
        }
    }

    pub(crate) fn experiment(e: &Experiment, opts: &RunOptions) -> Header {
        let (flag, number, game, algorithms, (episodes, steps, trials)) = match e {
            Experiment::Table(t) => (
                "table",
                t.number,
                t.game,
                t.learners.to_vec(),
                opts.resolve(t.episodes, t.steps, t.trials),
            ),
            Experiment::Figure(f) => (
                "figure",
                f.number,
                PaperGame::Three,
                vec![f.algorithm],
                opts.resolve(f.episodes, f.steps, f.trials),
            ),
        };
        Header {
            command: "reproduce",
            experiment: e.name(),
            rerun: format!(
                "rgfacl reproduce --{flag} {number} --trials {trials} --seed {}{}",
                opts.seed,
                opts.override_flags()
            ),
            algorithms,
            game,
            episodes,
            steps,
            trials,
            seed: opts.seed,
        }
    }
}

fn create_dir(dir: &Path) -> Result<(), ExperimentError> {
    std::fs::create_dir_all(dir).map_err(|source| ExperimentError::CreateDir {
        path: dir.to_path_buf(),
        source,
    })
}

fn write_text(path: &Path, text: &str) -> Result<(), ExperimentError> {
    write_atomic(path, |w| {
        use std::io::Write as _;
        w.write_all(text.as_bytes())
            .map_err(|source| OutputError::Io {
                path: path.to_path_buf(),
                source,
            })
    })?;
    Ok(())
}

/// `config.toml`: a comment header (how to rerun, command, algorithms, game, episodes, steps,
/// trials, seed), then the full resolved configuration, which `--config` reads back.
pub(crate) fn write_config(dir: &Path, h: &Header, cfg: &RunConfig) -> Result<(), ExperimentError> {
    let body = cfg.to_toml_string()?;
    create_dir(dir)?;
    let mut text = String::new();
    let algos: Vec<String> = h.algorithms.iter().map(|a| format!("\"{a}\"")).collect();
    let _ = writeln!(
        text,
        "# Resolved configuration of an rgfacl run (Awheda & Schwartz 2017 reproduction).\n\
         # Rerun: {} --config config.toml\n\
         # command = \"{}\"\n\
         # experiment = \"{}\"\n\
         # algorithms = [{}]\n\
         # game = {}\n\
         # episodes = {}\n\
         # steps = {}\n\
         # trials = {}\n\
         # seed = {}\n",
        h.rerun,
        h.command,
        h.experiment,
        algos.join(", "),
        h.game,
        h.episodes,
        h.steps,
        h.trials,
        h.seed
    );
    text.push_str(&body);
    if !text.ends_with('\n') {
        text.push('\n');
    }
    write_text(&dir.join("config.toml"), &text)
}

fn write_records(dir: &Path, rec: &Records) -> Result<(), ExperimentError> {
    let cdir = dir.join("controllers");
    create_dir(&cdir)?;
    for c in &rec.checkpoints {
        write_json_atomic(&cdir.join(c.file_name()), c)?;
    }
    write_csv_atomic(&dir.join("curves.csv"), &rec.curves)?;
    write_csv_atomic(&dir.join("trials.csv"), &rec.trials)?;
    Ok(())
}

/// A table's (or `train`'s) records, then `result.json`.
pub(crate) fn write_table_run(dir: &Path, run: &TableRun) -> Result<(), ExperimentError> {
    write_records(dir, &run.records)?;
    write_json_atomic(&dir.join("result.json"), &run.result)?;
    Ok(())
}

/// A figure's records and paths, then `result.json`.
pub(crate) fn write_figure_run(dir: &Path, run: &FigureRun) -> Result<(), ExperimentError> {
    write_records(dir, &run.records)?;
    for (t, path) in run.learned_paths.iter().enumerate() {
        write_csv_atomic(&dir.join(format!("learned_path_trial{t:02}.csv")), path)?;
    }
    write_csv_atomic(&dir.join("classical_path.csv"), &run.classical_path)?;
    write_json_atomic(&dir.join("result.json"), &run.result)?;
    Ok(())
}

/// `REPORT.md` of `reproduce --all`.
pub(crate) fn write_report(
    dir: &Path,
    all: &AllResult,
    opts: &RunOptions,
) -> Result<(), ExperimentError> {
    write_text(&dir.join("REPORT.md"), &report_markdown(all, opts)?)
}

/// What `timings.json` holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Timings {
    /// Worker threads (rayon's pool).
    pub threads: usize,
    /// Wall time of the whole run (s).
    pub wall_seconds: f64,
}

/// `timings.json`: the one file of a run folder that varies from run to run.
pub fn write_timings(dir: &Path, t: &Timings) -> Result<(), ExperimentError> {
    write_json_atomic(&dir.join("timings.json"), t)?;
    Ok(())
}
