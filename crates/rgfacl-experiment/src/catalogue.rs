//! The paper's experiments as data: Tables 2-4 and Figures 4-9 of Section 6, each a value
//! holding its game, episodes, steps, trials, evaluation starts, learners and the numbers the
//! paper reports, so reproducing the paper is a loop over values. The paper's constants that
//! other modules need too (starts, Table 2's classical row) live in [`pe_sim::paper`] and are
//! used from there, never copied.

use fuzzy_core::Algorithm;
use serde::{Deserialize, Serialize};

use super::error::ExperimentError;
use crate::reproduce::RunOptions;
use pe_sim::paper::{
    PaperGame, GAME3_START, TABLE2_CLASSICAL_CAPTURE_TIMES, TABLE2_STARTS, TABLE3_STARTS,
};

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
                    cell(TABLE2_CLASSICAL_CAPTURE_TIMES[0], 1.0),
                    cell(TABLE2_CLASSICAL_CAPTURE_TIMES[1], 1.0),
                    cell(TABLE2_CLASSICAL_CAPTURE_TIMES[2], 1.0),
                    cell(TABLE2_CLASSICAL_CAPTURE_TIMES[3], 1.0),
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

pub(crate) fn game_description(game: PaperGame) -> &'static str {
    match game {
        PaperGame::One => "simple evader, Eq. (30)",
        PaperGame::Two => "intelligent evader, Eqs. (30)-(32)",
        PaperGame::Three => "both robots learn",
    }
}
