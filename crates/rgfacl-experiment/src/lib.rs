//! # rgfacl-experiment
//!
//! The experiments: training trials of the learners on the game, the paper's Tables 2-4 and
//! Figures 4-9 of Section 6 as data and running them, run folders, sweeps, exploitability, and
//! the library under the `rgfacl` command line (crate `rgfacl-cli`) and the Python module. The game is `pe-sim`, its value
//! `pe-value`, the FIS and the learners `fuzzy-core`.
//!
//! One concept per module:
//!
//! Modules by command (each holds its request with its defaults, its plan and its runner):
//!
//! | module | command | what |
//! | --- | --- | --- |
//! | [`play`] | `play`, `eval` | one noise-free game between named or given players ([`PlayRequest`], [`EvalRequest`], [`run_play`]) |
//! | [`train`] | `train` | one learner, N trials, evaluated from chosen starts ([`TrainRequest`], [`run_train`]) |
//! | [`reproduce`] | `reproduce` | the paper's tables and figures ([`ReproduceRequest`], [`run_table`], [`run_figure`], [`run_all`], [`run_reproduce`]) |
//! | [`sweep`] | `sweep`, `curve` | grids of run configurations, one row per point, learner and start set ([`sweep::SweepRequest`], [`sweep::run_sweep`]) |
//! | [`exploit`] | `exploit` | evaders trained against a frozen pursuer |
//!
//! and by concept (what the commands share):
//!
//! | module | what |
//! | --- | --- |
//! | [`run_config`] | the run configuration: one TOML layout with sections `game`, `learner`, `evader_learner`, `fis`, `starts`, `evader` ([`RunConfig`]) |
//! | [`strategy_name`] | a strategy by name: a fixed one or `optimal` ([`strategy_name::StrategyName`]) |
//! | [`trial`] | one training trial ([`trial::train_trial`]) and the game as a learner's environment ([`trial::PursuitEnv`]) |
//! | [`policy`] | who steers a side ([`policy::Policy`]) and one evaluation game ([`policy::evaluate`]) |
//! | [`work`] | the trial engine: jobs run in parallel, collected in order, kept in the run folder |
//! | [`limits`] | the limits and checks every request shares |
//! | [`control`] | progress, cancellation and the folder mode of a run ([`control::RunControl`]) |
//! | [`catalogue`] | the paper's tables and figures as values ([`TABLES`], [`FIGURES`], [`Experiment`]) with the numbers it reports |
//! | [`results`] | what `--json` prints ([`TableResult`], [`FigureResult`], [`AllResult`]) and how a cell is aggregated |
//! | [`records`] | per-trial records: evaluation games, learning curves, checkpoints |
//! | [`summary`] | one summary of evaluation games for every command, each statistic named by its estimator ([`summary::CaptureSummary`]) |
//! | [`folder`] | the run folder and its files |
//! | [`report`] | text and markdown rendering, `REPORT.md` |
//! | [`error`] | [`ExperimentError`] |
//!
//! **Cells.** A table cell is the mean capture time (s) over the trials whose trained pursuer
//! captured (noise-free evaluation game, at most `steps` steps), its population standard
//! deviation, and the capture rate: captures / trials. The classical row is one deterministic
//! game per start.
//!
//! **Determinism.** Trial `k` of every learner is trained by [`trial::train_trial`] with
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
pub mod limits;
pub mod play;
pub mod policy;
pub mod records;
pub mod report;
pub mod reproduce;
pub mod results;
pub mod run_config;
pub mod strategy_name;
pub mod summary;
pub mod sweep;
pub mod train;
pub mod trial;
pub mod work;

pub use catalogue::{
    Experiment, FigureSpec, Method, PaperCell, PaperRow, TableSpec, FIGURES, TABLES,
};
pub use error::ExperimentError;
pub use folder::Timings;
pub use play::{
    check_game3_evader, run_play, run_play_streaming, run_play_to_csv, EvalRequest, GameRun,
    PlayPlan, PlayReport, PlayRequest, Player, Solving,
};
pub use records::{
    curve_grids, ActorCriticFis, Checkpoint, CurveGrid, CurveRow, GameRow, Records, StartSet,
};
pub use report::{format_cell, report_markdown};
pub use reproduce::{
    run_all, run_figure, run_reproduce, run_table, ExperimentRun, Reproduce, ReproducePlan,
    ReproduceRequest, ReproduceRun, RunOptions,
};
pub use results::{
    AllResult, EvalRow, ExperimentResult, FigureResult, FigureRun, PathSummary, TableResult,
    TableRun,
};
pub use run_config::{CheckedRunConfig, RunConfig};
pub use train::{run_train, TrainPlan, TrainRequest};

#[cfg(test)]
mod tests;
