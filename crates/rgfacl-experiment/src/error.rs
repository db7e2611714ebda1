//! Why an experiment could not be set up, run or written: one enum for every runner.

use std::path::PathBuf;

use fuzzy_core::Algorithm;

use crate::trial::TrainError;
use pe_sim::output::OutputError;
use pe_sim::paper::UnknownGame;
use pe_sim::play::PlayError;

fn within_prefix(within: &str) -> String {
    if within.is_empty() {
        String::new()
    } else {
        format!("{within}: ")
    }
}

/// Why an experiment could not be set up, run or written.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// The run configuration is invalid.
    #[error(transparent)]
    Train(#[from] TrainError),
    /// A trial failed (e.g. its learner diverged).
    #[error("{}{algorithm} trial {trial}: {source}", within_prefix(within))]
    Trial {
        /// The experiment or sweep point the trial belongs to (`table3`, `point0004`; empty
        /// for `train`).
        within: String,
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
        /// The setting's name (the same on the command line and in Python).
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
    /// A game that cannot be set up (a bad start, a strategy for the wrong robot).
    #[error(transparent)]
    Play(#[from] PlayError),
    /// An optimal player could not be set up.
    #[error(transparent)]
    Optimal(#[from] pe_value::OptimalError),
    /// A game number the paper does not have.
    #[error(transparent)]
    Game(#[from] UnknownGame),
    /// Game 3 asked of a controller without a learned evader.
    #[error(
        "game 3 needs a game-3 controller (one with a learned evader); `{}` is from game {game}",
        path.display()
    )]
    NoLearnedEvader {
        /// The controller.
        path: PathBuf,
        /// Its game.
        game: pe_sim::paper::PaperGame,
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
    /// The run was stopped (Ctrl-C, SIGTERM, `KeyboardInterrupt`) before it finished.
    #[error("interrupted: {finished} of {total} trials had finished")]
    Interrupted {
        /// Trials finished (and, with an output folder, recorded for `--resume`).
        finished: usize,
        /// Trials of the whole run.
        total: usize,
    },
    /// A count or size is above its limit (checked before anything is allocated or written).
    #[error("{what} must be at most {limit}, found {found}")]
    TooLarge {
        /// What was counted (the argument's name, or a product of them).
        what: &'static str,
        /// The limit.
        limit: u64,
        /// What was asked for.
        found: u64,
    },
    /// The output folder cannot be used for this run.
    #[error("cannot use output folder `{}`: {why}", path.display())]
    FolderInUse {
        /// The folder.
        path: PathBuf,
        /// Why not, and what to do.
        why: &'static str,
    },
    /// `--resume` of a folder whose run differs from the one asked for.
    #[error("cannot resume `{}`: its run differs in {fields} (it was `{was}`); rerun that command with --resume, or use --force or another --out", path.display())]
    ResumeMismatch {
        /// The folder.
        path: PathBuf,
        /// The manifest fields that differ.
        fields: String,
        /// The folder's command.
        was: String,
    },
    /// `--resume` of a finished run.
    #[error("run folder `{}` is already complete; nothing to resume", path.display())]
    AlreadyComplete {
        /// The folder.
        path: PathBuf,
    },
    /// The output folder could not be cleared.
    #[error("cannot clear `{}`: {source}", path.display())]
    Clear {
        /// The file or folder that would not go.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}
