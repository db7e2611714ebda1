//! # rgfacl-experiment
//!
//! The experiments: training trials of the learners on the game, the paper's Tables 2-4 and
//! Figures 4-9 of Section 6 as data and running them, run folders, sweeps, exploitability, and
//! the `rgfacl` command line (`src/bin/rgfacl/`) over them. The game is `pe-sim`, its value
//! `pe-value`, the FIS and the learners `fuzzy-core`.
//!
//! One concept per module:
//!
//! | module | what |
//! | --- | --- |
//! | [`run_config`] | the run configuration: one TOML layout with sections `game`, `learner`, `evader_learner`, `fis`, `starts`, `evader` ([`RunConfig`]) |
//! | [`strategy_name`] | a strategy by name: a fixed one or `optimal` ([`strategy_name::StrategyName`]) |
//! | [`train`] | one training trial ([`train::train_trial`]), the game as a learner's environment ([`train::PursuitEnv`]), policies and the evaluation game ([`train::Policy`], [`train::evaluate`]) |
//! | [`control`] | progress, cancellation and the folder mode of a run ([`control::RunControl`]) |
//! | [`exploit`] | `rgfacl exploit`: evaders trained against a frozen pursuer |
//! | [`catalogue`] | the paper's tables and figures as values ([`TABLES`], [`FIGURES`], [`Experiment`]) with the numbers it reports |
//! | [`request`] | one request type per command with its defaults ([`PlayRequest`], [`TrainRequest`], [`ReproduceRequest`]), resolved and checked once into a plan |
//! | [`runner`] | the runners: plans in, results out ([`run_play`], [`run_train`], [`run_table`], [`run_figure`], [`run_all`], [`run_reproduce`]) |
//! | [`results`] | what `--json` prints ([`TableResult`], [`FigureResult`], [`AllResult`]) and how a cell is aggregated |
//! | [`records`] | per-trial records: evaluation games, learning curves, checkpoints |
//! | [`summary`] | one summary of evaluation games for every command, each statistic named by its estimator ([`summary::CaptureSummary`]) |
//! | [`folder`] | the run folder and its files |
//! | [`report`] | text and markdown rendering, `REPORT.md` |
//! | [`sweep`] | `rgfacl sweep`: grids of run configurations, one row per point, learner and start set ([`sweep::SweepRequest`], [`sweep::run_sweep`]) |
//! | [`error`] | [`ExperimentError`] |
//!
//! **Cells.** A table cell is the mean capture time (s) over the trials whose trained pursuer
//! captured (noise-free evaluation game, at most `steps` steps), its population standard
//! deviation, and the capture rate: captures / trials. The classical row is one deterministic
//! game per start.
//!
//! **Determinism.** Trial `k` of every learner is trained by [`train::train_trial`] with
//! `(seed, k)`, so the learners of one table see the same training starts (common random
//! numbers), trial `k` of `rgfacl train` equals trial `k` of the same learner in `rgfacl
//! reproduce` (same seed, episodes and steps), and nothing depends on the thread count: trials
//! run in parallel (rayon) but are collected and aggregated in trial order.

#![warn(missing_docs)]

pub mod catalogue;
pub mod control;
pub mod error;
pub mod exploit;
pub mod folder;
pub mod records;
pub mod report;
pub mod request;
pub mod results;
pub mod run_config;
pub mod runner;
pub mod strategy_name;
pub mod suite;
pub mod summary;
pub mod sweep;
pub mod train;

pub use catalogue::{
    Experiment, FigureSpec, Method, PaperCell, PaperRow, TableSpec, FIGURES, TABLES,
};
pub use error::ExperimentError;
pub use folder::Timings;
pub use records::{
    curve_grids, ActorCriticFis, Checkpoint, CurveGrid, CurveRow, GameRow, Records, StartSet,
};
pub use report::{format_cell, report_markdown};
pub use request::{
    check_game3_evader, run_play, run_play_streaming, PlayPlan, PlayReport, PlayRequest, Reproduce,
    ReproducePlan, ReproduceRequest, RunOptions, TrainPlan, TrainRequest,
};
pub use results::{
    AllResult, EvalRow, ExperimentResult, FigureResult, FigureRun, PathSummary, TableResult,
    TableRun,
};
pub use run_config::{CheckedRunConfig, RunConfig};
pub use runner::{
    run_all, run_figure, run_reproduce, run_table, run_train, ExperimentRun, ReproduceRun,
};

#[cfg(test)]
mod tests;
