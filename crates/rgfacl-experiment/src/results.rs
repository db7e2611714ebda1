//! Results: what `--json` prints for a table, a figure or the whole reproduction, and how a
//! table cell is aggregated from the trials' evaluation games.

use fuzzy_core::Algorithm;
use serde::Serialize;

use super::catalogue::{Method, PaperCell};
use super::records::Records;
use super::summary::{CaptureSummary, Outcome};
use pe_sim::paper::PaperGame;
use pe_sim::play::{PathRow, PlayResult};

/// One table cell as we measured it: a method from one start, over the trials (one evaluation
/// game per trial; one game for the deterministic classical strategy).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvalRow {
    /// The method.
    pub algorithm: Method,
    /// The evader start $(x, y)$ (m).
    pub start: [f64; 2],
    /// The games' summary (its fields are this row's, each named by its estimator).
    #[serde(flatten)]
    pub summary: CaptureSummary,
    /// The paper's cell, where it reports one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paper: Option<PaperCell>,
}

/// A table's result; what `reproduce --table N --json` and `train --json` print.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TableResult {
    /// The paper's table number (`None` for `train`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub table: Option<u8>,
    /// The game, 1 to 3.
    pub game: PaperGame,
    /// Episodes per trial.
    pub episodes: usize,
    /// Steps per episode.
    pub steps: usize,
    /// Trials per learner.
    pub trials: usize,
    /// The run seed.
    pub seed: u64,
    /// The evader the run configuration named (`[evader] strategy`, `train` only), in place of
    /// the game's; absent when it names none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evader: Option<String>,
    /// One row per method and start: methods in the paper's order, starts in column order.
    pub rows: Vec<EvalRow>,
}

/// A table (or `train`) run: the result and its records.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TableRun {
    /// The aggregated result.
    pub result: TableResult,
    /// Per-trial records.
    pub records: Records,
}

/// One evaluation path's outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PathSummary {
    /// The trial (`None` for the classical pair).
    pub trial: Option<usize>,
    /// Whether the pursuer captured.
    pub captured: bool,
    /// Capture time (s).
    pub capture_time: Option<f64>,
    /// Smallest distance (m).
    pub min_distance: f64,
    /// Distance at the end (m).
    pub final_distance: f64,
    /// Steps played.
    pub steps: usize,
}

impl PathSummary {
    pub(crate) fn new(trial: Option<usize>, r: &PlayResult) -> Self {
        PathSummary {
            trial,
            captured: r.captured,
            capture_time: r.capture_time,
            min_distance: r.min_distance,
            final_distance: r.final_distance,
            steps: r.steps,
        }
    }
}

/// A figure's result; what `reproduce --figure N --json` prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FigureResult {
    /// The paper's figure number.
    pub figure: u8,
    /// The game (3).
    pub game: PaperGame,
    /// The learner both robots use.
    pub algorithm: Algorithm,
    /// Episodes per trial.
    pub episodes: usize,
    /// Steps per episode.
    pub steps: usize,
    /// Trials.
    pub trials: usize,
    /// The run seed.
    pub seed: u64,
    /// The evader start of the paths.
    pub start: [f64; 2],
    /// Learned pursuer vs learned evader, one per trial.
    pub learned: Vec<PathSummary>,
    /// Classical pursuer vs classical evader.
    pub classical: PathSummary,
    /// What the paper reports.
    pub paper: &'static str,
}

/// A figure run: the result, its records and the paths.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FigureRun {
    /// The summary.
    pub result: FigureResult,
    /// Per-trial records.
    pub records: Records,
    /// Learned pursuer vs learned evader, one path per trial.
    pub learned_paths: Vec<Vec<PathRow>>,
    /// Classical pursuer vs classical evader.
    pub classical_path: Vec<PathRow>,
}

/// A table's or a figure's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum ExperimentResult {
    /// A table.
    Table(TableResult),
    /// A figure.
    Figure(FigureResult),
}

/// What [`super::run_all`] returns.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AllResult {
    /// The run seed.
    pub seed: u64,
    /// One entry per experiment, tables first.
    pub experiments: Vec<ExperimentResult>,
}

/// Aggregate the evaluation games of one method from one start.
pub(crate) fn eval_row<'a>(
    method: Method,
    start: (f64, f64),
    games: impl IntoIterator<Item = &'a PlayResult>,
    paper: Option<PaperCell>,
) -> EvalRow {
    let outcomes: Vec<Outcome> = games.into_iter().map(Outcome::from).collect();
    EvalRow {
        algorithm: method,
        start: [start.0, start.1],
        summary: CaptureSummary::of(&outcomes),
        paper,
    }
}
