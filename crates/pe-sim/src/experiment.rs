//! The paper's experiments as data, and running them: Tables 2-4 and Figures 4-9 of Section 6.
//!
//! Each table and figure is a value ([`TableSpec`], [`FigureSpec`]; all of them in [`TABLES`],
//! [`FIGURES`] and [`Experiment::all`]) holding its game, episodes, steps, trials, evaluation
//! starts, learners and the numbers the paper reports, so reproducing the paper is a loop over
//! values. The runners return plain serialisable results:
//!
//! | runner | what | result |
//! | --- | --- | --- |
//! | [`run_train`] | one learner, N trials, evaluated from chosen starts | [`TableRun`] |
//! | [`run_table`] | the classical row and the three learners of one table | [`TableRun`] |
//! | [`run_figure`] | game 3 with one learner; learned and classical paths | [`FigureRun`] |
//! | [`run_all`] | every table and figure, plus `REPORT.md` | [`AllResult`] |
//!
//! **Cells.** A table cell is the mean capture time (s) over the trials whose trained pursuer
//! captured (noise-free evaluation game, at most `steps` steps), its population standard
//! deviation, and the capture rate: captures / trials. The classical row is one deterministic
//! game per start.
//!
//! **Determinism.** Trial `k` of every learner is trained by [`train_trial`] with
//! `(seed, k)`, so the learners of one table see the same training starts (common random
//! numbers), trial `k` of `rgfacl train` equals trial `k` of the same learner in `rgfacl
//! reproduce` (same seed, episodes and steps), and nothing depends on the thread count: trials
//! run in parallel (rayon) but are collected and aggregated in trial order.
//!
//! **Output folder** (when one is given), written atomically with [`crate::output`]:
//! `config.toml` first (the full [`RunConfig`] with a header saying how to rerun it), then
//! `controllers/<algo>_trial<NN>.json` ([`Checkpoint`]), `curves.csv` ([`CurveRow`]),
//! `trials.csv` ([`TrialRow`]), for figures `learned_path_trial<NN>.csv` and
//! `classical_path.csv` ([`PathRow`]), and last `result.json` (the result printed by `--json`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use fuzzy_core::{Algorithm, Fis};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::output::{write_atomic, write_csv_atomic, write_json_atomic, OutputError};
use crate::paper::{PaperGame, GAME3_START, TABLE2_STARTS, TABLE3_STARTS};
use crate::play::{PathRow, PlayResult};
use crate::strategy::Strategy;
use crate::train::{evaluate, train_trial, Policy, RunConfig, TrainError, TrainSpec};

/// Why an experiment could not be set up, run or written.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// The run configuration is invalid.
    #[error(transparent)]
    Train(#[from] TrainError),
    /// A trial failed (e.g. its learner diverged).
    #[error("{algorithm} trial {trial}: {source}")]
    Trial {
        /// The learner.
        algorithm: Algorithm,
        /// The trial index.
        trial: usize,
        /// What went wrong.
        source: TrainError,
    },
    /// A run setting is out of range.
    #[error("{what} must be {expected}, found {found}")]
    Invalid {
        /// The setting, as on the command line.
        what: &'static str,
        /// What was expected.
        expected: &'static str,
        /// What was found.
        found: String,
    },
    /// The paper has no such table.
    #[error("the paper has no table {0} in Section 6: expected 2, 3 or 4")]
    UnknownTable(u8),
    /// The paper has no such figure.
    #[error("the paper has no figure {0} in Section 6: expected 4 to 9")]
    UnknownFigure(u8),
    /// A TOML run configuration could not be parsed (syntax, unknown key, wrong type).
    #[error("invalid config{}: {message}", location.as_deref().map(|l| format!(" at {l}")).unwrap_or_default())]
    ConfigToml {
        /// `file:line:column` of the problem, when known.
        location: Option<String>,
        /// The parser's message on one line.
        message: String,
    },
    /// A file could not be read.
    #[error("cannot read `{}`: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A checkpoint file is not a valid checkpoint.
    #[error("invalid checkpoint `{}`: {message}", path.display())]
    Checkpoint {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// The output directory could not be created.
    #[error("cannot create output directory `{}`: {source}", path.display())]
    CreateDir {
        /// The directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// An output file could not be written.
    #[error(transparent)]
    Output(#[from] OutputError),
}

// ---------------------------------------------------------------------------------------------
// The paper's experiments as data
// ---------------------------------------------------------------------------------------------

/// A row of the paper's tables: the classical strategy or one of the three learners.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// The classical pursuer, Eqs. (28)-(29).
    Classical,
    /// The proposed RGFACL.
    Rgfacl,
    /// QLFIS.
    Qlfis,
    /// FACL.
    Facl,
}

impl Method {
    /// The rows in the paper's order.
    pub const ALL: [Method; 4] = [
        Method::Classical,
        Method::Rgfacl,
        Method::Qlfis,
        Method::Facl,
    ];

    /// The learner, `None` for the classical strategy.
    pub fn algorithm(self) -> Option<Algorithm> {
        match self {
            Method::Classical => None,
            Method::Rgfacl => Some(Algorithm::Rgfacl),
            Method::Qlfis => Some(Algorithm::Qlfis),
            Method::Facl => Some(Algorithm::Facl),
        }
    }

    /// Lower-case name, as in JSON and CSV.
    pub fn name(self) -> &'static str {
        match self {
            Method::Classical => "classical",
            Method::Rgfacl => "rgfacl",
            Method::Qlfis => "qlfis",
            Method::Facl => "facl",
        }
    }

    /// The paper's row label.
    pub fn label(self) -> &'static str {
        match self {
            Method::Classical => "Classical strategy",
            Method::Rgfacl => "The proposed RGFACL",
            Method::Qlfis => "QLFIS",
            Method::Facl => "FACL",
        }
    }
}

impl From<Algorithm> for Method {
    fn from(a: Algorithm) -> Self {
        match a {
            Algorithm::Rgfacl => Method::Rgfacl,
            Algorithm::Qlfis => Method::Qlfis,
            Algorithm::Facl => Method::Facl,
        }
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One cell as the paper reports it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperCell {
    /// Mean capture time (s); `None` for "No capture".
    pub capture_time: Option<f64>,
    /// Fraction of the trials that captured (Table 2 gives no rate: 1, as every row captures).
    pub capture_rate: f64,
}

const fn cell(t: f64, rate: f64) -> PaperCell {
    PaperCell {
        capture_time: Some(t),
        capture_rate: rate,
    }
}

const NO_CAPTURE: PaperCell = PaperCell {
    capture_time: None,
    capture_rate: 0.0,
};

/// One of the paper's table rows: a method and one cell per evaluation start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperRow {
    /// The method.
    pub method: Method,
    /// One cell per start, in the table's start order.
    pub cells: &'static [PaperCell],
}

/// One of the paper's Tables 2-4.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableSpec {
    /// 2, 3 or 4.
    pub number: u8,
    /// The game.
    pub game: PaperGame,
    /// Training episodes per trial.
    pub episodes: usize,
    /// Steps per episode (also the evaluation game's limit).
    pub steps: usize,
    /// Independent trials per learner (the paper: 20).
    pub trials: usize,
    /// The evader starts of the columns.
    pub starts: &'static [(f64, f64)],
    /// The learners trained, in row order after the classical row.
    pub learners: &'static [Algorithm],
    /// The paper's rows: classical, RGFACL, QLFIS, FACL.
    pub paper: &'static [PaperRow],
}

/// One of the paper's Figures 4-9: game 3 (both learn), paths from one evader start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FigureSpec {
    /// 4 to 9.
    pub number: u8,
    /// The learner both robots use.
    pub algorithm: Algorithm,
    /// Training episodes per trial.
    pub episodes: usize,
    /// Steps per episode (also the evaluation game's limit).
    pub steps: usize,
    /// Trials by default (the paper shows one run).
    pub trials: usize,
    /// The evader start of the paths.
    pub start: (f64, f64),
    /// What the paper reports (its figures are qualitative).
    pub paper: &'static str,
}

const LEARNERS: &[Algorithm] = &Algorithm::ALL;

/// Tables 2, 3 and 4, with the paper's numbers.
pub const TABLES: [TableSpec; 3] = [
    TableSpec {
        number: 2,
        game: PaperGame::One,
        episodes: 200,
        steps: 600,
        trials: 20,
        starts: &TABLE2_STARTS,
        learners: LEARNERS,
        paper: &[
            PaperRow {
                method: Method::Classical,
                cells: &[
                    cell(10.70, 1.0),
                    cell(12.40, 1.0),
                    cell(8.05, 1.0),
                    cell(11.20, 1.0),
                ],
            },
            PaperRow {
                method: Method::Rgfacl,
                cells: &[
                    cell(10.80, 1.0),
                    cell(12.45, 1.0),
                    cell(8.05, 1.0),
                    cell(11.25, 1.0),
                ],
            },
            PaperRow {
                method: Method::Qlfis,
                cells: &[
                    cell(10.95, 1.0),
                    cell(12.50, 1.0),
                    cell(8.05, 1.0),
                    cell(11.35, 1.0),
                ],
            },
            PaperRow {
                method: Method::Facl,
                cells: &[
                    cell(11.50, 1.0),
                    cell(13.50, 1.0),
                    cell(8.65, 1.0),
                    cell(12.25, 1.0),
                ],
            },
        ],
    },
    TableSpec {
        number: 3,
        game: PaperGame::Two,
        episodes: 200,
        steps: 3000,
        trials: 20,
        starts: &TABLE3_STARTS,
        learners: LEARNERS,
        paper: &[
            PaperRow {
                method: Method::Classical,
                cells: &[NO_CAPTURE; 4],
            },
            PaperRow {
                method: Method::Rgfacl,
                cells: &[
                    cell(13.05, 1.0),
                    cell(14.30, 1.0),
                    cell(11.65, 1.0),
                    cell(11.15, 1.0),
                ],
            },
            PaperRow {
                method: Method::Qlfis,
                cells: &[
                    cell(23.20, 0.2),
                    cell(23.55, 0.2),
                    cell(25.45, 0.2),
                    cell(21.35, 0.2),
                ],
            },
            PaperRow {
                method: Method::Facl,
                cells: &[NO_CAPTURE; 4],
            },
        ],
    },
    TableSpec {
        number: 4,
        game: PaperGame::Two,
        episodes: 1000,
        steps: 3000,
        trials: 20,
        starts: &TABLE3_STARTS,
        learners: LEARNERS,
        paper: &[
            PaperRow {
                method: Method::Classical,
                cells: &[NO_CAPTURE; 4],
            },
            PaperRow {
                method: Method::Rgfacl,
                cells: &[
                    cell(12.70, 1.0),
                    cell(13.15, 1.0),
                    cell(11.30, 1.0),
                    cell(10.90, 1.0),
                ],
            },
            PaperRow {
                method: Method::Qlfis,
                cells: &[
                    cell(20.25, 0.5),
                    cell(21.60, 0.5),
                    cell(19.60, 0.5),
                    cell(19.20, 0.5),
                ],
            },
            PaperRow {
                method: Method::Facl,
                cells: &[NO_CAPTURE; 4],
            },
        ],
    },
];

const fn figure(
    number: u8,
    algorithm: Algorithm,
    episodes: usize,
    paper: &'static str,
) -> FigureSpec {
    FigureSpec {
        number,
        algorithm,
        episodes,
        steps: 3000,
        trials: 1,
        start: GAME3_START,
        paper,
    }
}

/// Figures 4-9, with what the paper says about each.
pub const FIGURES: [FigureSpec; 6] = [
    figure(
        4,
        Algorithm::Facl,
        200,
        "FACL's paths differ from the classical ones; RGFACL outperforms FACL and QLFIS after 200 episodes",
    ),
    figure(
        5,
        Algorithm::Qlfis,
        200,
        "QLFIS's paths differ from the classical ones; RGFACL outperforms FACL and QLFIS after 200 episodes",
    ),
    figure(
        6,
        Algorithm::Rgfacl,
        200,
        "RGFACL's paths are close to the classical ones after 200 episodes",
    ),
    figure(
        7,
        Algorithm::Facl,
        500,
        "FACL's paths still differ from the classical ones; RGFACL and QLFIS outperform FACL after 500 episodes",
    ),
    figure(
        8,
        Algorithm::Qlfis,
        500,
        "QLFIS's paths are close to the classical ones after 500 episodes",
    ),
    figure(
        9,
        Algorithm::Rgfacl,
        500,
        "RGFACL's paths are close to the classical ones after 500 episodes",
    ),
];

impl TableSpec {
    /// Table `number` (2, 3 or 4).
    pub fn get(number: u8) -> Result<&'static TableSpec, ExperimentError> {
        TABLES
            .iter()
            .find(|t| t.number == number)
            .ok_or(ExperimentError::UnknownTable(number))
    }

    /// The paper's cell for `method` at start index `i`.
    pub fn paper_cell(&self, method: Method, i: usize) -> Option<PaperCell> {
        self.paper
            .iter()
            .find(|r| r.method == method)
            .and_then(|r| r.cells.get(i).copied())
    }

    /// Episodes trained over the whole table under `opts` (for a progress bar).
    pub fn total_episodes(&self, opts: &RunOptions) -> u64 {
        let (episodes, _, trials) = opts.resolve(self.episodes, self.steps, self.trials);
        (self.learners.len() * trials * episodes) as u64
    }
}

impl FigureSpec {
    /// Figure `number` (4 to 9).
    pub fn get(number: u8) -> Result<&'static FigureSpec, ExperimentError> {
        FIGURES
            .iter()
            .find(|f| f.number == number)
            .ok_or(ExperimentError::UnknownFigure(number))
    }

    /// Episodes trained under `opts` (for a progress bar).
    pub fn total_episodes(&self, opts: &RunOptions) -> u64 {
        let (episodes, _, trials) = opts.resolve(self.episodes, self.steps, self.trials);
        (trials * episodes) as u64
    }
}

/// A table or a figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Experiment {
    /// One of Tables 2-4.
    Table(&'static TableSpec),
    /// One of Figures 4-9.
    Figure(&'static FigureSpec),
}

impl Experiment {
    /// Tables 2-4 then Figures 4-9.
    pub fn all() -> Vec<Experiment> {
        TABLES
            .iter()
            .map(Experiment::Table)
            .chain(FIGURES.iter().map(Experiment::Figure))
            .collect()
    }

    /// `table3`, `figure6`: the folder name under `reproduce --all`.
    pub fn name(&self) -> String {
        match self {
            Experiment::Table(t) => format!("table{}", t.number),
            Experiment::Figure(f) => format!("figure{}", f.number),
        }
    }

    /// Episodes trained under `opts`.
    pub fn total_episodes(&self, opts: &RunOptions) -> u64 {
        match self {
            Experiment::Table(t) => t.total_episodes(opts),
            Experiment::Figure(f) => f.total_episodes(opts),
        }
    }
}

fn game_description(game: PaperGame) -> &'static str {
    match game {
        PaperGame::One => "simple evader, Eq. (30)",
        PaperGame::Two => "intelligent evader, Eqs. (30)-(32)",
        PaperGame::Three => "both robots learn",
    }
}

// ---------------------------------------------------------------------------------------------
// Settings
// ---------------------------------------------------------------------------------------------

/// Settings shared by `reproduce` runs: seed, configuration, and optional overrides of the
/// paper's trials, episodes and steps.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// The run seed; trial `k` is seeded from `(seed, k)`.
    pub seed: u64,
    /// Trials per learner instead of the paper's (tables: 20; figures: 1).
    pub trials: Option<usize>,
    /// Episodes per trial instead of the paper's (for quick checks and tests).
    pub episodes: Option<usize>,
    /// Steps per episode instead of the paper's (for quick checks and tests).
    pub steps: Option<usize>,
    /// The run configuration (game, learners, FIS layout, training starts).
    pub config: RunConfig,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            seed: 1,
            trials: None,
            episodes: None,
            steps: None,
            config: RunConfig::default(),
        }
    }
}

impl RunOptions {
    /// Check the overrides and the configuration.
    pub fn validate(&self) -> Result<(), ExperimentError> {
        for (what, v) in [
            ("--trials", self.trials),
            ("--episodes", self.episodes),
            ("--steps", self.steps),
        ] {
            if v == Some(0) {
                return Err(ExperimentError::Invalid {
                    what,
                    expected: "a whole number >= 1",
                    found: "0".into(),
                });
            }
        }
        self.config.validate()?;
        Ok(())
    }

    /// `(episodes, steps, trials)` with the overrides applied to the given defaults.
    pub fn resolve(&self, episodes: usize, steps: usize, trials: usize) -> (usize, usize, usize) {
        (
            self.episodes.unwrap_or(episodes),
            self.steps.unwrap_or(steps),
            self.trials.unwrap_or(trials),
        )
    }
}

/// What `rgfacl train` runs: one learner on one game, `trials` independent trials, each
/// trained pursuer evaluated (noise-free) from every start in `eval_starts`.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainRequest {
    /// The learner.
    pub algorithm: Algorithm,
    /// The game (game 3: the learned pursuer is evaluated against the learned evader).
    pub game: PaperGame,
    /// Episodes per trial.
    pub episodes: usize,
    /// Steps per episode, and the evaluation game's limit.
    pub steps: usize,
    /// Independent trials.
    pub trials: usize,
    /// The run seed.
    pub seed: u64,
    /// Evader starts of the evaluation games.
    pub eval_starts: Vec<(f64, f64)>,
    /// The run configuration.
    pub config: RunConfig,
}

impl TrainRequest {
    /// The defaults: 200 episodes, the game's episode length, 20 trials, seed 1, the game's
    /// paper starts, the default configuration.
    pub fn new(algorithm: Algorithm, game: PaperGame) -> Self {
        TrainRequest {
            algorithm,
            game,
            episodes: 200,
            steps: game.episode_steps(),
            trials: 20,
            seed: 1,
            eval_starts: game.evaluation_starts().to_vec(),
            config: RunConfig::default(),
        }
    }

    /// Check every setting once.
    pub fn validate(&self) -> Result<(), ExperimentError> {
        for (what, v) in [
            ("--trials", self.trials),
            ("--episodes", self.episodes),
            ("--steps", self.steps),
        ] {
            if v == 0 {
                return Err(ExperimentError::Invalid {
                    what,
                    expected: "a whole number >= 1",
                    found: "0".into(),
                });
            }
        }
        if self.eval_starts.is_empty() {
            return Err(ExperimentError::Invalid {
                what: "--eval-start",
                expected: "at least one start",
                found: "none".into(),
            });
        }
        if let Some(&(x, y)) = self
            .eval_starts
            .iter()
            .find(|(x, y)| !(x.is_finite() && y.is_finite()))
        {
            return Err(ExperimentError::Invalid {
                what: "--eval-start",
                expected: "two finite numbers",
                found: format!("({x}, {y})"),
            });
        }
        self.config.validate()?;
        Ok(())
    }

    /// Episodes trained over all trials (for a progress bar).
    pub fn total_episodes(&self) -> u64 {
        (self.trials * self.episodes) as u64
    }

    fn spec(&self) -> TrainSpec {
        TrainSpec {
            algorithm: self.algorithm,
            game: self.game,
            episodes: self.episodes,
            steps: self.steps,
            config: self.config.clone(),
        }
    }

    fn header(&self) -> Header {
        let mut rerun = format!(
            "rgfacl train --algo {} --game {} --episodes {} --steps {} --trials {} --seed {}",
            self.algorithm,
            self.game.number(),
            self.episodes,
            self.steps,
            self.trials,
            self.seed
        );
        for (x, y) in &self.eval_starts {
            let _ = write!(rerun, " --eval-start={x},{y}");
        }
        Header {
            command: "train",
            experiment: train_run_name(self.game, self.algorithm, self.seed),
            rerun,
            algorithms: vec![self.algorithm],
            game: self.game,
            episodes: self.episodes,
            steps: self.steps,
            trials: self.trials,
            seed: self.seed,
        }
    }
}

/// The default `train` output folder, cleanrl style: `game2__rgfacl__seed7`.
pub fn train_run_name(game: PaperGame, algorithm: Algorithm, seed: u64) -> String {
    format!("game{}__{}__seed{}", game.number(), algorithm, seed)
}

/// Parse a TOML run configuration (sections game, learner, evader_learner, fis, starts; unknown
/// keys are errors) and check it. `origin` names the file in error messages.
pub fn parse_run_config(text: &str, origin: Option<&Path>) -> Result<RunConfig, ExperimentError> {
    let cfg: RunConfig = toml::from_str(text).map_err(|e| {
        let line_col = e.span().map(|span| {
            let upto = &text[..span.start.min(text.len())];
            let line = upto.matches('\n').count() + 1;
            let col = upto.len() - upto.rfind('\n').map_or(0, |i| i + 1) + 1;
            format!("{line}:{col}")
        });
        let location = match (origin, line_col) {
            (Some(p), Some(lc)) => Some(format!("{}:{lc}", p.display())),
            (Some(p), None) => Some(p.display().to_string()),
            (None, lc) => lc,
        };
        // Quote the offending line: toml's messages do not always name the key.
        let quoted = e
            .span()
            .and_then(|span| {
                let start = span.start.min(text.len());
                let from = text[..start].rfind('\n').map_or(0, |i| i + 1);
                let to = text[start..].find('\n').map_or(text.len(), |i| start + i);
                let line = text[from..to].trim();
                (!line.is_empty() && line.len() <= 80).then(|| format!(" (in `{line}`)"))
            })
            .unwrap_or_default();
        ExperimentError::ConfigToml {
            location,
            message: format!("{}{quoted}", one_line(e.message())),
        }
    })?;
    cfg.validate()?;
    Ok(cfg)
}

/// Read, parse and check a TOML run configuration file.
pub fn load_run_config(path: &Path) -> Result<RunConfig, ExperimentError> {
    let text = std::fs::read_to_string(path).map_err(|source| ExperimentError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    parse_run_config(&text, Some(path))
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

// ---------------------------------------------------------------------------------------------
// Results
// ---------------------------------------------------------------------------------------------

/// One table cell as we measured it: a method from one start, over the trials.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvalRow {
    /// The method.
    pub algorithm: Method,
    /// The evader start $(x, y)$ (m).
    pub start: [f64; 2],
    /// Captures / runs.
    pub capture_rate: f64,
    /// Mean capture time over the runs that captured (s); `None` if none did.
    pub mean_capture_time: Option<f64>,
    /// Population standard deviation of those capture times (s); `None` if none captured.
    pub std_capture_time: Option<f64>,
    /// Runs that captured.
    pub captures: usize,
    /// Runs: the trials, or 1 for the (deterministic) classical strategy.
    pub runs: usize,
    /// Mean over the runs of the smallest distance reached (m).
    pub mean_min_distance: f64,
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
    pub game: u8,
    /// Episodes per trial.
    pub episodes: usize,
    /// Steps per episode.
    pub steps: usize,
    /// Trials per learner.
    pub trials: usize,
    /// The run seed.
    pub seed: u64,
    /// One row per method and start: methods in the paper's order, starts in column order.
    pub rows: Vec<EvalRow>,
}

/// One evaluation game of one trial; a row of `trials.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrialRow {
    /// The method.
    pub algorithm: Method,
    /// The trial index (empty for the classical strategy).
    pub trial: Option<usize>,
    /// Evader start $x$ (m).
    pub start_x: f64,
    /// Evader start $y$ (m).
    pub start_y: f64,
    /// Whether the pursuer captured.
    pub captured: bool,
    /// Capture time (s), empty without capture.
    pub capture_time: Option<f64>,
    /// Smallest distance reached (m).
    pub min_distance: f64,
}

/// One training episode; a row of `curves.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurveRow {
    /// The learner.
    pub algorithm: Algorithm,
    /// The trial index.
    pub trial: usize,
    /// The episode index from 0.
    pub episode: usize,
    /// Whether the pursuer captured.
    pub captured: bool,
    /// Capture time (s), empty without capture.
    pub capture_time: Option<f64>,
    /// Steps played.
    pub steps: usize,
    /// Undiscounted sum of the pursuer's rewards.
    #[serde(rename = "return")]
    pub return_pursuer: f64,
    /// Mean $|\Delta_t|$ of the pursuer's critic.
    pub mean_abs_td: f64,
}

/// A trained actor and critic.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActorCriticFis {
    /// The actor (fuzzy logic controller).
    pub actor: Fis,
    /// The critic.
    pub critic: Fis,
}

/// A trained trial's controllers; `controllers/<algo>_trial<NN>.json`. Round-trips exactly
/// through JSON.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The learner.
    pub algorithm: Algorithm,
    /// The game, 1 to 3.
    pub game: u8,
    /// The trial index.
    pub trial: usize,
    /// The run seed.
    pub seed: u64,
    /// Episodes trained.
    pub episodes: usize,
    /// Steps per episode.
    pub steps: usize,
    /// The pursuer.
    pub pursuer: ActorCriticFis,
    /// The evader (game 3 only).
    pub evader: Option<ActorCriticFis>,
}

impl Checkpoint {
    /// `<algo>_trial<NN>.json`.
    pub fn file_name(&self) -> String {
        format!("{}_trial{:02}.json", self.algorithm, self.trial)
    }

    /// Read a checkpoint written by a run.
    pub fn load(path: &Path) -> Result<Checkpoint, ExperimentError> {
        let text = std::fs::read_to_string(path).map_err(|source| ExperimentError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        serde_json::from_str(&text).map_err(|e| ExperimentError::Checkpoint {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
    }

    /// The learned pursuer, and the learned evader (game 3) or the game's evader strategy.
    pub fn policies(&self) -> (Policy, Policy) {
        let p = Policy::Learned(self.pursuer.actor.clone());
        let e = match (&self.evader, PaperGame::from_number(self.game)) {
            (Some(e), _) => Policy::Learned(e.actor.clone()),
            (None, Some(g)) => Policy::Strategy(g.evader_strategy()),
            (None, None) => Policy::Strategy(Strategy::SimpleEvader),
        };
        (p, e)
    }
}

/// The per-trial records of a run: evaluation games, learning curves, controllers.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Records {
    /// `trials.csv`.
    pub trials: Vec<TrialRow>,
    /// `curves.csv`.
    pub curves: Vec<CurveRow>,
    /// `controllers/*.json`.
    pub checkpoints: Vec<Checkpoint>,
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
    fn new(trial: Option<usize>, r: &PlayResult) -> Self {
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
    pub game: u8,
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

/// What [`run_all`] returns.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AllResult {
    /// The run seed.
    pub seed: u64,
    /// One entry per experiment, tables first.
    pub experiments: Vec<ExperimentResult>,
    /// Wall time per experiment (s), same order; not part of the JSON (it varies run to run).
    #[serde(skip)]
    pub wall_times: Vec<f64>,
}

// ---------------------------------------------------------------------------------------------
// Running
// ---------------------------------------------------------------------------------------------

/// A trained and evaluated trial.
struct Trained {
    algorithm: Algorithm,
    trial: usize,
    checkpoint: Checkpoint,
    curve: Vec<CurveRow>,
    evals: Vec<PlayResult>,
}

/// Train `trials` trials of each spec in parallel and evaluate each from `starts`; results in
/// (spec, trial) order whatever the thread count. The first failing trial in that order wins.
fn train_and_evaluate(
    specs: &[TrainSpec],
    trials: usize,
    seed: u64,
    starts: &[(f64, f64)],
    record_paths: bool,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Trained>, ExperimentError> {
    let jobs: Vec<(usize, usize)> = (0..specs.len())
        .flat_map(|s| (0..trials).map(move |t| (s, t)))
        .collect();
    let done: Vec<Result<Trained, ExperimentError>> = jobs
        .par_iter()
        .map(|&(s, trial)| {
            let spec = &specs[s];
            let r = train_trial(spec, seed, trial, progress).map_err(|source| {
                ExperimentError::Trial {
                    algorithm: spec.algorithm,
                    trial,
                    source,
                }
            })?;
            let (p, e) = r.policies(spec.game);
            let evals = starts
                .iter()
                .map(|&st| evaluate(&spec.config.game, &p, &e, st, spec.steps, record_paths))
                .collect();
            let pair = |l: &fuzzy_core::ActorCritic<Fis>| ActorCriticFis {
                actor: l.actor.clone(),
                critic: l.critic.approx.clone(),
            };
            let curve = r
                .curve
                .iter()
                .map(|c| CurveRow {
                    algorithm: spec.algorithm,
                    trial,
                    episode: c.episode,
                    captured: c.captured,
                    capture_time: c.capture_time,
                    steps: c.steps,
                    return_pursuer: c.return_pursuer,
                    mean_abs_td: c.mean_abs_td,
                })
                .collect();
            Ok(Trained {
                algorithm: spec.algorithm,
                trial,
                checkpoint: Checkpoint {
                    algorithm: spec.algorithm,
                    game: spec.game.number(),
                    trial,
                    seed,
                    episodes: spec.episodes,
                    steps: spec.steps,
                    pursuer: pair(&r.pursuer),
                    evader: r.evader.as_ref().map(pair),
                },
                curve,
                evals,
            })
        })
        .collect();
    done.into_iter().collect()
}

/// Aggregate the evaluation games of one method from one start.
fn eval_row<'a>(
    method: Method,
    start: (f64, f64),
    games: impl IntoIterator<Item = &'a PlayResult>,
    paper: Option<PaperCell>,
) -> EvalRow {
    let (mut runs, mut min_d) = (0usize, 0.0);
    let mut times = Vec::new();
    for g in games {
        runs += 1;
        min_d += g.min_distance;
        if let Some(t) = g.capture_time {
            times.push(t);
        }
    }
    let n = times.len();
    let mean = (n > 0).then(|| times.iter().sum::<f64>() / n as f64);
    let std =
        mean.map(|m| (times.iter().map(|t| (t - m) * (t - m)).sum::<f64>() / n as f64).sqrt());
    EvalRow {
        algorithm: method,
        start: [start.0, start.1],
        capture_rate: if runs > 0 {
            n as f64 / runs as f64
        } else {
            0.0
        },
        mean_capture_time: mean,
        std_capture_time: std,
        captures: n,
        runs,
        mean_min_distance: if runs > 0 { min_d / runs as f64 } else { 0.0 },
        paper,
    }
}

fn trial_row(method: Method, trial: Option<usize>, start: (f64, f64), r: &PlayResult) -> TrialRow {
    TrialRow {
        algorithm: method,
        trial,
        start_x: start.0,
        start_y: start.1,
        captured: r.captured,
        capture_time: r.capture_time,
        min_distance: r.min_distance,
    }
}

/// Rows, trial rows, curves and checkpoints of trained learners, in (learner, start, trial)
/// order for the rows.
fn learner_records(
    learners: &[Algorithm],
    trained: Vec<Trained>,
    starts: &[(f64, f64)],
    paper: impl Fn(Method, usize) -> Option<PaperCell>,
    rows: &mut Vec<EvalRow>,
    records: &mut Records,
) {
    for &a in learners {
        let mine: Vec<&Trained> = trained.iter().filter(|t| t.algorithm == a).collect();
        for (i, &st) in starts.iter().enumerate() {
            rows.push(eval_row(
                a.into(),
                st,
                mine.iter().map(|t| &t.evals[i]),
                paper(a.into(), i),
            ));
        }
        for t in &mine {
            for (i, &st) in starts.iter().enumerate() {
                records
                    .trials
                    .push(trial_row(a.into(), Some(t.trial), st, &t.evals[i]));
            }
        }
    }
    for t in trained {
        records.curves.extend(t.curve);
        records.checkpoints.push(t.checkpoint);
    }
}

/// Train one learner as `rgfacl train` does; with `out`, write the run folder there
/// (`config.toml` first).
pub fn run_train(
    req: &TrainRequest,
    out: Option<&Path>,
    progress: &(dyn Fn() + Sync),
) -> Result<TableRun, ExperimentError> {
    req.validate()?;
    if let Some(dir) = out {
        write_config(dir, &req.header(), &req.config)?;
    }
    let trained = train_and_evaluate(
        &[req.spec()],
        req.trials,
        req.seed,
        &req.eval_starts,
        false,
        progress,
    )?;
    let mut rows = Vec::new();
    let mut records = Records::default();
    learner_records(
        &[req.algorithm],
        trained,
        &req.eval_starts,
        |_, _| None,
        &mut rows,
        &mut records,
    );
    let run = TableRun {
        result: TableResult {
            table: None,
            game: req.game.number(),
            episodes: req.episodes,
            steps: req.steps,
            trials: req.trials,
            seed: req.seed,
            rows,
        },
        records,
    };
    if let Some(dir) = out {
        write_records(dir, &run.records)?;
        write_json_atomic(&dir.join("result.json"), &run.result)?;
    }
    Ok(run)
}

impl TableSpec {
    fn header(&self, opts: &RunOptions) -> Header {
        let (episodes, steps, trials) = opts.resolve(self.episodes, self.steps, self.trials);
        let mut rerun = format!(
            "rgfacl reproduce --table {} --trials {trials} --seed {}",
            self.number, opts.seed
        );
        overrides(&mut rerun, opts);
        Header {
            command: "reproduce",
            experiment: format!("table{}", self.number),
            rerun,
            algorithms: self.learners.to_vec(),
            game: self.game,
            episodes,
            steps,
            trials,
            seed: opts.seed,
        }
    }
}

impl FigureSpec {
    fn header(&self, opts: &RunOptions) -> Header {
        let (episodes, steps, trials) = opts.resolve(self.episodes, self.steps, self.trials);
        let mut rerun = format!(
            "rgfacl reproduce --figure {} --trials {trials} --seed {}",
            self.number, opts.seed
        );
        overrides(&mut rerun, opts);
        Header {
            command: "reproduce",
            experiment: format!("figure{}", self.number),
            rerun,
            algorithms: vec![self.algorithm],
            game: PaperGame::Three,
            episodes,
            steps,
            trials,
            seed: opts.seed,
        }
    }
}

fn overrides(rerun: &mut String, opts: &RunOptions) {
    if let Some(e) = opts.episodes {
        let _ = write!(rerun, " --episodes {e}");
    }
    if let Some(s) = opts.steps {
        let _ = write!(rerun, " --steps {s}");
    }
}

/// Run one of Tables 2-4: the classical row and the table's learners; with `out`, write the
/// run folder there (`config.toml` first).
pub fn run_table(
    table: &TableSpec,
    opts: &RunOptions,
    out: Option<&Path>,
    progress: &(dyn Fn() + Sync),
) -> Result<TableRun, ExperimentError> {
    opts.validate()?;
    let (episodes, steps, trials) = opts.resolve(table.episodes, table.steps, table.trials);
    if let Some(dir) = out {
        write_config(dir, &table.header(opts), &opts.config)?;
    }
    let cfg = &opts.config;
    let mut rows = Vec::new();
    let mut records = Records::default();
    let classical = Policy::Strategy(table.game.pursuer_strategy());
    let evader = Policy::Strategy(table.game.evader_strategy());
    for (i, &st) in table.starts.iter().enumerate() {
        let r = evaluate(&cfg.game, &classical, &evader, st, steps, false);
        rows.push(eval_row(
            Method::Classical,
            st,
            [&r],
            table.paper_cell(Method::Classical, i),
        ));
        records
            .trials
            .push(trial_row(Method::Classical, None, st, &r));
    }
    let specs: Vec<TrainSpec> = table
        .learners
        .iter()
        .map(|&algorithm| TrainSpec {
            algorithm,
            game: table.game,
            episodes,
            steps,
            config: cfg.clone(),
        })
        .collect();
    let trained = train_and_evaluate(&specs, trials, opts.seed, table.starts, false, progress)?;
    learner_records(
        table.learners,
        trained,
        table.starts,
        |m, i| table.paper_cell(m, i),
        &mut rows,
        &mut records,
    );
    let run = TableRun {
        result: TableResult {
            table: Some(table.number),
            game: table.game.number(),
            episodes,
            steps,
            trials,
            seed: opts.seed,
            rows,
        },
        records,
    };
    if let Some(dir) = out {
        write_records(dir, &run.records)?;
        write_json_atomic(&dir.join("result.json"), &run.result)?;
    }
    Ok(run)
}

/// Run one of Figures 4-9: game 3 with the figure's learner for both robots, then the paths
/// from the figure's start (learned vs learned per trial, classical vs classical once); with
/// `out`, write the run folder there (`config.toml` first).
pub fn run_figure(
    fig: &FigureSpec,
    opts: &RunOptions,
    out: Option<&Path>,
    progress: &(dyn Fn() + Sync),
) -> Result<FigureRun, ExperimentError> {
    opts.validate()?;
    let (episodes, steps, trials) = opts.resolve(fig.episodes, fig.steps, fig.trials);
    if let Some(dir) = out {
        write_config(dir, &fig.header(opts), &opts.config)?;
    }
    let game = PaperGame::Three;
    let cfg = &opts.config;
    let spec = TrainSpec {
        algorithm: fig.algorithm,
        game,
        episodes,
        steps,
        config: cfg.clone(),
    };
    let trained = train_and_evaluate(&[spec], trials, opts.seed, &[fig.start], true, progress)?;
    let classical = evaluate(
        &cfg.game,
        &Policy::Strategy(game.pursuer_strategy()),
        &Policy::Strategy(game.evader_strategy()),
        fig.start,
        steps,
        true,
    );
    let mut records = Records::default();
    let mut learned = Vec::new();
    let mut learned_paths = Vec::new();
    for t in &trained {
        learned.push(PathSummary::new(Some(t.trial), &t.evals[0]));
        records.trials.push(trial_row(
            fig.algorithm.into(),
            Some(t.trial),
            fig.start,
            &t.evals[0],
        ));
    }
    records
        .trials
        .push(trial_row(Method::Classical, None, fig.start, &classical));
    for mut t in trained {
        learned_paths.push(std::mem::take(&mut t.evals[0].path));
        records.curves.extend(t.curve);
        records.checkpoints.push(t.checkpoint);
    }
    let run = FigureRun {
        result: FigureResult {
            figure: fig.number,
            game: game.number(),
            algorithm: fig.algorithm,
            episodes,
            steps,
            trials,
            seed: opts.seed,
            start: [fig.start.0, fig.start.1],
            learned,
            classical: PathSummary::new(None, &classical),
            paper: fig.paper,
        },
        records,
        learned_paths,
        classical_path: classical.path,
    };
    if let Some(dir) = out {
        write_records(dir, &run.records)?;
        for (t, path) in run.learned_paths.iter().enumerate() {
            write_csv_atomic(&dir.join(format!("learned_path_trial{t:02}.csv")), path)?;
        }
        write_csv_atomic(&dir.join("classical_path.csv"), &run.classical_path)?;
        write_json_atomic(&dir.join("result.json"), &run.result)?;
    }
    Ok(run)
}

impl Experiment {
    /// Run this experiment (see [`run_table`], [`run_figure`]); returns its result.
    pub fn run(
        &self,
        opts: &RunOptions,
        out: Option<&Path>,
        progress: &(dyn Fn() + Sync),
    ) -> Result<ExperimentResult, ExperimentError> {
        Ok(match self {
            Experiment::Table(t) => {
                ExperimentResult::Table(run_table(t, opts, out, progress)?.result)
            }
            Experiment::Figure(f) => {
                ExperimentResult::Figure(run_figure(f, opts, out, progress)?.result)
            }
        })
    }
}

/// Run Tables 2-4 and Figures 4-9; with `out`, each into `out/table2`, ..., `out/figure9`, and
/// the combined `out/REPORT.md` ([`report_markdown`]).
pub fn run_all(
    opts: &RunOptions,
    out: Option<&Path>,
    progress: &(dyn Fn() + Sync),
) -> Result<AllResult, ExperimentError> {
    opts.validate()?;
    let mut all = AllResult {
        seed: opts.seed,
        experiments: Vec::new(),
        wall_times: Vec::new(),
    };
    for e in Experiment::all() {
        let dir = out.map(|d| d.join(e.name()));
        let t0 = Instant::now();
        let r = e.run(opts, dir.as_deref(), progress)?;
        all.wall_times.push(t0.elapsed().as_secs_f64());
        all.experiments.push(r);
    }
    if let Some(dir) = out {
        let text = report_markdown(&all, opts);
        write_atomic(&dir.join("REPORT.md"), |w| {
            use std::io::Write as _;
            w.write_all(text.as_bytes())
                .map_err(|source| OutputError::Io {
                    path: dir.join("REPORT.md"),
                    source,
                })
        })?;
    }
    Ok(all)
}

// ---------------------------------------------------------------------------------------------
// Writing
// ---------------------------------------------------------------------------------------------

/// What the header of `config.toml` says about the run.
struct Header {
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

fn create_dir(dir: &Path) -> Result<(), ExperimentError> {
    std::fs::create_dir_all(dir).map_err(|source| ExperimentError::CreateDir {
        path: dir.to_path_buf(),
        source,
    })
}

/// `config.toml`: a comment header (how to rerun, command, algorithms, game, episodes, steps,
/// trials, seed), then the full resolved configuration, which `--config` reads back.
fn write_config(dir: &Path, h: &Header, cfg: &RunConfig) -> Result<(), ExperimentError> {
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
        h.game.number(),
        h.episodes,
        h.steps,
        h.trials,
        h.seed
    );
    text.push_str(&cfg.to_toml_string());
    if !text.ends_with('\n') {
        text.push('\n');
    }
    let path = dir.join("config.toml");
    write_atomic(&path, |w| {
        use std::io::Write as _;
        w.write_all(text.as_bytes())
            .map_err(|source| OutputError::Io {
                path: path.clone(),
                source,
            })
    })?;
    Ok(())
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

// ---------------------------------------------------------------------------------------------
// Rendering
// ---------------------------------------------------------------------------------------------

fn fmt_start((x, y): (f64, f64)) -> String {
    format!("({x}, {y})")
}

/// A cell as the paper prints it: "13.05 100%", or "No capture".
pub fn format_cell(capture_time: Option<f64>, capture_rate: f64) -> String {
    match capture_time {
        Some(t) if capture_rate > 0.0 => format!("{t:.2} {:.0}%", capture_rate * 100.0),
        _ => "No capture".to_string(),
    }
}

impl TableResult {
    fn starts(&self) -> Vec<(f64, f64)> {
        let mut s: Vec<(f64, f64)> = Vec::new();
        for r in &self.rows {
            let p = (r.start[0], r.start[1]);
            if !s.contains(&p) {
                s.push(p);
            }
        }
        s
    }

    fn methods(&self) -> Vec<Method> {
        let mut m = Vec::new();
        for r in &self.rows {
            if !m.contains(&r.algorithm) {
                m.push(r.algorithm);
            }
        }
        m
    }

    fn row(&self, m: Method, start: (f64, f64)) -> Option<&EvalRow> {
        self.rows
            .iter()
            .find(|r| r.algorithm == m && (r.start[0], r.start[1]) == start)
    }

    fn title(&self) -> String {
        let game = PaperGame::from_number(self.game).map_or("", game_description);
        let what = match self.table {
            Some(n) => format!("Table {n}"),
            None => match self.rows.first() {
                Some(r) => format!("Train {}", r.algorithm.name().to_uppercase()),
                None => "Train".to_string(),
            },
        };
        format!(
            "{what}: game {} ({game}), {} episode{} x {} steps, {} trial{}, seed {}",
            self.game,
            self.episodes,
            if self.episodes == 1 { "" } else { "s" },
            self.steps,
            self.trials,
            if self.trials == 1 { "" } else { "s" },
            self.seed
        )
    }

    /// The table in the paper's layout: one row per method, one column per start, cells
    /// "mean capture time rate" over the trials, each followed by a `paper:` line with the
    /// paper's numbers where it reports them.
    pub fn render_text(&self) -> String {
        let starts = self.starts();
        let label_w = 22;
        let col_w = 14;
        let mut s = String::new();
        let _ = writeln!(s, "{}", self.title());
        let _ = writeln!(
            s,
            "cells: mean capture time (s) over the trials that captured, and the capture rate"
        );
        let _ = write!(s, "{:<label_w$}", "Algorithm");
        for &st in &starts {
            let _ = write!(s, "{:<col_w$}", fmt_start(st));
        }
        let _ = writeln!(s);
        for m in self.methods() {
            let _ = write!(s, "{:<label_w$}", m.label());
            let mut paper = Vec::new();
            for &st in &starts {
                let cell = self
                    .row(m, st)
                    .map(|r| {
                        paper.push(r.paper);
                        format_cell(r.mean_capture_time, r.capture_rate)
                    })
                    .unwrap_or_default();
                let _ = write!(s, "{cell:<col_w$}");
            }
            let _ = writeln!(s);
            if paper.iter().any(Option::is_some) {
                let _ = write!(s, "{:<label_w$}", "  paper:");
                for p in paper {
                    let cell = p
                        .map(|p| format_cell(p.capture_time, p.capture_rate))
                        .unwrap_or_default();
                    let _ = write!(s, "{cell:<col_w$}");
                }
                let _ = writeln!(s);
            }
        }
        trim_lines(&s)
    }

    /// The table as markdown: ours (mean ± std, rate) and the paper's on the next row.
    pub fn render_markdown(&self) -> String {
        let starts = self.starts();
        let mut s = String::new();
        let _ = write!(s, "| Algorithm |");
        for &st in &starts {
            let _ = write!(s, " {} |", fmt_start(st));
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "|---|{}", "---|".repeat(starts.len()));
        for m in self.methods() {
            let _ = write!(s, "| {} |", m.label());
            let mut paper = Vec::new();
            for &st in &starts {
                let cell = match self.row(m, st) {
                    Some(r) => {
                        paper.push(r.paper);
                        match (r.mean_capture_time, r.std_capture_time) {
                            (Some(t), Some(sd)) if r.runs > 1 => format!(
                                "{t:.2} ± {sd:.2}, {:.0}% ({}/{})",
                                r.capture_rate * 100.0,
                                r.captures,
                                r.runs
                            ),
                            (t, _) => format_cell(t, r.capture_rate),
                        }
                    }
                    None => String::new(),
                };
                let _ = write!(s, " {cell} |");
            }
            let _ = writeln!(s);
            if paper.iter().any(Option::is_some) {
                let _ = write!(s, "| *paper* |");
                for p in paper {
                    let cell = p
                        .map(|p| format_cell(p.capture_time, p.capture_rate))
                        .unwrap_or_default();
                    let _ = write!(s, " *{cell}* |");
                }
                let _ = writeln!(s);
            }
        }
        s
    }
}

fn describe_path(p: &PathSummary) -> String {
    match p.capture_time {
        Some(t) => format!(
            "captured at {t:.2} s ({} steps); min distance {:.4} m",
            p.steps, p.min_distance
        ),
        None => format!(
            "no capture in {} steps; min distance {:.4} m, final distance {:.4} m",
            p.steps, p.min_distance, p.final_distance
        ),
    }
}

impl FigureResult {
    fn title(&self) -> String {
        format!(
            "Figure {}: game 3 (both robots learn with {}), {} episodes x {} steps, {} trial{}, seed {}, evader start {}",
            self.figure,
            self.algorithm.name().to_uppercase(),
            self.episodes,
            self.steps,
            self.trials,
            if self.trials == 1 { "" } else { "s" },
            self.seed,
            fmt_start((self.start[0], self.start[1]))
        )
    }

    /// A short summary: captured?, capture time and smallest distance of the learned paths
    /// and of the classical one, and what the paper says.
    pub fn render_text(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "{}", self.title());
        for p in &self.learned {
            let _ = writeln!(
                s,
                "learned (trial {}): {}",
                p.trial.unwrap_or(0),
                describe_path(p)
            );
        }
        let _ = writeln!(s, "classical:         {}", describe_path(&self.classical));
        let _ = writeln!(s, "paper: {}", self.paper);
        s
    }

    /// The summary as a markdown table.
    pub fn render_markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "| paths from {} | captured | capture time (s) | min distance (m) | file |",
            fmt_start((self.start[0], self.start[1]))
        );
        let _ = writeln!(s, "|---|---|---|---|---|");
        let line = |s: &mut String, who: String, p: &PathSummary, file: String| {
            let _ = writeln!(
                s,
                "| {who} | {} | {} | {:.4} | `{file}` |",
                if p.captured { "yes" } else { "no" },
                p.capture_time.map_or("-".into(), |t| format!("{t:.2}")),
                p.min_distance
            );
        };
        for p in &self.learned {
            let t = p.trial.unwrap_or(0);
            line(
                &mut s,
                format!("learned vs learned, trial {t}"),
                p,
                format!("figure{}/learned_path_trial{t:02}.csv", self.figure),
            );
        }
        line(
            &mut s,
            "classical vs classical".into(),
            &self.classical,
            format!("figure{}/classical_path.csv", self.figure),
        );
        let _ = writeln!(s, "\nPaper: {}.", self.paper);
        s
    }
}

impl ExperimentResult {
    /// See [`TableResult::render_text`] and [`FigureResult::render_text`].
    pub fn render_text(&self) -> String {
        match self {
            ExperimentResult::Table(t) => t.render_text(),
            ExperimentResult::Figure(f) => f.render_text(),
        }
    }
}

fn trim_lines(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for l in s.lines() {
        out.push_str(l.trim_end());
        out.push('\n');
    }
    out
}

/// `REPORT.md` of [`run_all`]: every table (ours beside the paper's) and figure summary, with
/// the seed, the trials and the wall times.
pub fn report_markdown(all: &AllResult, opts: &RunOptions) -> String {
    let mut s = String::new();
    let total: f64 = all.wall_times.iter().sum();
    let _ = writeln!(
        s,
        "# Reproduction of Awheda & Schwartz (2017), Section 6\n\n\
         Produced by `rgfacl reproduce --all`: seed {}, trials per table {} (paper: 20), trials \
         per figure {} (paper: 1), {} threads, total wall time {:.1} s. The full configuration of \
         each experiment (learner hyperparameters included) is the `config.toml` in its folder; \
         its header says how to rerun it. The configuration used is at the end of this report.\n\n\
         Table cells, ours: mean capture time (s) over the trials whose trained pursuer captured \
         the evader in the noise-free evaluation game, ± the population standard deviation, and \
         the capture rate (captures/trials). *Paper* rows: the numbers the paper reports (Table 2 \
         gives no rates; every row captured).\n",
        all.seed,
        opts.trials.map_or("20".into(), |t| t.to_string()),
        opts.trials.map_or("1".into(), |t| t.to_string()),
        rayon::current_num_threads(),
        total
    );
    for (r, wall) in all.experiments.iter().zip(&all.wall_times) {
        match r {
            ExperimentResult::Table(t) => {
                let _ = writeln!(
                    s,
                    "## {} (wall time {wall:.1} s)\n\n{}\nFiles: `table{}/`.\n",
                    t.title(),
                    t.render_markdown(),
                    t.table.unwrap_or(0)
                );
            }
            ExperimentResult::Figure(f) => {
                let _ = writeln!(
                    s,
                    "## {} (wall time {wall:.1} s)\n\n{}",
                    f.title(),
                    f.render_markdown()
                );
            }
        }
    }
    let _ = writeln!(
        s,
        "## Configuration\n\nThe resolved run configuration (`--config` reads it back; the paper \
         leaves the learner settings out, see PARAMETERS.md):\n\n```toml\n{}\n```",
        opts.config.to_toml_string().trim_end()
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::TABLE2_CLASSICAL_CAPTURE_TIMES;

    #[test]
    fn tables_and_figures_are_the_papers() {
        for (t, n) in TABLES.iter().zip(2..) {
            assert_eq!(TableSpec::get(n).unwrap(), t);
            assert_eq!(t.starts.len(), 4);
            assert_eq!(t.trials, 20);
            let methods: Vec<Method> = t.paper.iter().map(|r| r.method).collect();
            assert_eq!(methods, Method::ALL);
            assert!(t.paper.iter().all(|r| r.cells.len() == t.starts.len()));
            assert_eq!(t.steps, t.game.episode_steps());
        }
        assert_eq!(
            (TABLES[0].episodes, TABLES[1].episodes, TABLES[2].episodes),
            (200, 200, 1000)
        );
        let classical: Vec<f64> = TABLES[0].paper[0]
            .cells
            .iter()
            .map(|c| c.capture_time.unwrap())
            .collect();
        assert_eq!(classical, TABLE2_CLASSICAL_CAPTURE_TIMES);
        assert!(TableSpec::get(1).is_err() && TableSpec::get(5).is_err());
        for (f, n) in FIGURES.iter().zip(4..) {
            assert_eq!(FigureSpec::get(n).unwrap(), f);
            assert_eq!(f.episodes, if n <= 6 { 200 } else { 500 });
            assert_eq!(f.start, (-10.0, -10.0));
        }
        let algos: Vec<Algorithm> = FIGURES.iter().map(|f| f.algorithm).collect();
        use Algorithm::*;
        assert_eq!(algos, [Facl, Qlfis, Rgfacl, Facl, Qlfis, Rgfacl]);
        assert!(FigureSpec::get(3).is_err() && FigureSpec::get(10).is_err());
        assert_eq!(Experiment::all().len(), 9);
    }

    #[test]
    fn cells_aggregate_captured_trials_only() {
        let game = |t: Option<f64>, d: f64| PlayResult {
            captured: t.is_some(),
            capture_time: t,
            steps: 0,
            min_distance: d,
            final_distance: d,
            path: Vec::new(),
        };
        let g = [
            game(Some(10.0), 0.05),
            game(None, 1.0),
            game(Some(12.0), 0.07),
        ];
        let r = eval_row(Method::Rgfacl, (1.0, 2.0), &g, None);
        assert_eq!((r.captures, r.runs), (2, 3));
        assert_eq!(r.capture_rate, 2.0 / 3.0);
        assert_eq!(r.mean_capture_time, Some(11.0));
        assert_eq!(r.std_capture_time, Some(1.0));
        let none = eval_row(Method::Facl, (1.0, 2.0), &g[1..2], None);
        assert_eq!(
            (none.mean_capture_time, none.std_capture_time),
            (None, None)
        );
        assert_eq!(format_cell(none.mean_capture_time, 0.0), "No capture");
        assert_eq!(format_cell(Some(13.049), 1.0), "13.05 100%");
        assert_eq!(format_cell(Some(23.2), 0.2), "23.20 20%");
    }

    #[test]
    fn checkpoints_round_trip_exactly() {
        let req = TrainRequest {
            episodes: 2,
            steps: 50,
            trials: 1,
            ..TrainRequest::new(Algorithm::Rgfacl, PaperGame::Three)
        };
        let run = run_train(&req, None, &|| {}).unwrap();
        let c = &run.records.checkpoints[0];
        assert!(c.evader.is_some());
        let back: Checkpoint = serde_json::from_str(&serde_json::to_string(c).unwrap()).unwrap();
        assert_eq!(&back, c);
        let bits = |f: &Fis| f.params().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&back.pursuer.actor), bits(&c.pursuer.actor));
        assert_eq!(bits(&back.pursuer.critic), bits(&c.pursuer.critic));
    }

    #[test]
    fn bad_settings_are_errors() {
        let mut req = TrainRequest::new(Algorithm::Facl, PaperGame::One);
        req.trials = 0;
        assert!(matches!(
            req.validate(),
            Err(ExperimentError::Invalid {
                what: "--trials",
                ..
            })
        ));
        req.trials = 1;
        req.eval_starts = vec![(f64::NAN, 0.0)];
        assert!(req.validate().is_err());
        let opts = RunOptions {
            episodes: Some(0),
            ..RunOptions::default()
        };
        assert!(run_table(&TABLES[0], &opts, None, &|| {}).is_err());
        let msg = parse_run_config("[learner]\ngamma = 1.5\n", None)
            .unwrap_err()
            .to_string();
        assert!(msg.contains("gamma"), "{msg}");
        let msg = parse_run_config("[learner]\ngama = 0.9\n", None)
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains("unknown field `gama`") && msg.contains("2:1"),
            "{msg}"
        );
    }

    #[test]
    fn resolved_config_reads_back() {
        let cfg = RunConfig::default();
        let h = TABLES[1].header(&RunOptions::default());
        let dir = std::env::temp_dir().join(format!("pe-sim-exp-{}", std::process::id()));
        write_config(&dir, &h, &cfg).unwrap();
        let back = load_run_config(&dir.join("config.toml")).unwrap();
        assert_eq!(back, cfg);
        let text = std::fs::read_to_string(dir.join("config.toml")).unwrap();
        assert!(text.contains("# Rerun: rgfacl reproduce --table 3 --trials 20 --seed 1"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
