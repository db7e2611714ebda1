//! Every error that crosses into Python is mapped here, and only here (the pattern of polars'
//! `error.rs`). A local newtype is needed because of the orphan rule: neither `PyErr` nor the
//! library error enums belong to this crate.
//!
//! Library errors (bad parameters, bad inputs, bad configurations) and argument errors found by
//! the bindings themselves (wrong shapes, unknown names) become `ValueError` with the library's
//! message. So do the errors of an experiment run, file errors included (an unreadable config or
//! checkpoint, an unwritable output folder): the path is an argument, as `--out` is for the
//! binary. Errors that are already Python exceptions (a `TypeError` from argument extraction,
//! say) pass through unchanged. Nothing here panics, so no `PanicException` reaches Python for
//! bad input.

use std::io::ErrorKind::NotFound;

use pyo3::exceptions::{PyFileNotFoundError, PyKeyboardInterrupt, PyValueError};
use pyo3::PyErr;
use rgfacl_experiment::ExperimentError;

/// The error type of every fallible binding.
#[derive(Debug)]
pub enum Error {
    /// A fuzzy-core error: bad FIS parameters or inputs.
    Fis(fuzzy_core::FisError),
    /// A fuzzy-core learner error (e.g. bad settings of the Baird run).
    Learner(fuzzy_core::LearnerError),
    /// An rgfacl-stats error (a bad count, sample or p-value).
    Stats(rgfacl_stats::StatsError),
    /// A pe-sim configuration error: a bad field, bad TOML or JSON, an unreadable file.
    Config(pe_sim::ConfigError),
    /// A pe-sim game that cannot be set up (bad config, start or strategy).
    Play(pe_sim::PlayError),
    /// A strategy used for a robot it cannot steer.
    Strategy(pe_sim::strategy::StrategyError),
    /// A pe-sim run configuration that is invalid (a learner, FIS or start setting).
    Train(rgfacl_experiment::trial::TrainError),
    /// A pe-sim experiment that cannot be set up, run or written (bad run settings, unknown
    /// table or figure, bad TOML, an unreadable checkpoint, an unwritable output folder).
    Experiment(rgfacl_experiment::ExperimentError),
    /// A pe-sim batch of games that cannot be built, reset or stepped (bad settings, wrong
    /// lengths, non-finite actions or starts).
    Batch(pe_sim::env::EnvError),
    /// A fuzzy-core agent error: bad spaces or settings, a bad observation, a diverging step.
    Agent(fuzzy_core::AgentError),
    /// A sweep that cannot be set up, run or written (a bad grid or point, a folder holding
    /// another sweep).
    Sweep(rgfacl_experiment::sweep::SweepError),
    /// An exploitability run that cannot be set up or run (a bad setting or controller file).
    Exploit(rgfacl_experiment::exploit::ExploitError),
    /// A bad argument caught by the bindings (shape, name, range), with its message.
    Arg(String),
    /// Already a Python exception; passed through as is.
    Py(PyErr),
}

/// Shorthand for binding results.
pub type Result<T> = std::result::Result<T, Error>;

/// A `ValueError` for a bad argument, with the given message.
pub fn arg(msg: impl std::fmt::Display) -> Error {
    Error::Arg(msg.to_string())
}

impl From<fuzzy_core::FisError> for Error {
    fn from(e: fuzzy_core::FisError) -> Self {
        Error::Fis(e)
    }
}

impl From<fuzzy_core::LearnerError> for Error {
    fn from(e: fuzzy_core::LearnerError) -> Self {
        Error::Learner(e)
    }
}

impl From<rgfacl_stats::StatsError> for Error {
    fn from(e: rgfacl_stats::StatsError) -> Self {
        Error::Stats(e)
    }
}

impl From<fuzzy_core::AgentError> for Error {
    fn from(e: fuzzy_core::AgentError) -> Self {
        Error::Agent(e)
    }
}

impl From<pe_sim::ConfigError> for Error {
    fn from(e: pe_sim::ConfigError) -> Self {
        Error::Config(e)
    }
}

impl From<pe_sim::PlayError> for Error {
    fn from(e: pe_sim::PlayError) -> Self {
        Error::Play(e)
    }
}

impl From<pe_sim::strategy::StrategyError> for Error {
    fn from(e: pe_sim::strategy::StrategyError) -> Self {
        Error::Strategy(e)
    }
}

impl From<rgfacl_experiment::trial::TrainError> for Error {
    fn from(e: rgfacl_experiment::trial::TrainError) -> Self {
        Error::Train(e)
    }
}

impl From<rgfacl_experiment::ExperimentError> for Error {
    fn from(e: rgfacl_experiment::ExperimentError) -> Self {
        Error::Experiment(e)
    }
}

impl From<pe_sim::env::EnvError> for Error {
    fn from(e: pe_sim::env::EnvError) -> Self {
        Error::Batch(e)
    }
}

impl From<rgfacl_experiment::sweep::SweepError> for Error {
    fn from(e: rgfacl_experiment::sweep::SweepError) -> Self {
        Error::Sweep(e)
    }
}

impl From<rgfacl_experiment::exploit::ExploitError> for Error {
    fn from(e: rgfacl_experiment::exploit::ExploitError) -> Self {
        Error::Exploit(e)
    }
}

impl From<PyErr> for Error {
    fn from(e: PyErr) -> Self {
        Error::Py(e)
    }
}

/// A JSON reading error, prefixed with what was being read (`"FIS"`, `"game config"`).
pub fn json(what: &str, e: serde_json::Error) -> Error {
    Error::Arg(format!("invalid {what} JSON: {e}"))
}

impl From<Error> for PyErr {
    fn from(e: Error) -> PyErr {
        match e {
            Error::Fis(e) => PyValueError::new_err(e.to_string()),
            Error::Learner(e) => PyValueError::new_err(e.to_string()),
            Error::Stats(e) => PyValueError::new_err(e.to_string()),
            Error::Config(e) => match &e {
                pe_sim::ConfigError::Io { source, .. } if source.kind() == NotFound => {
                    PyFileNotFoundError::new_err(e.to_string())
                }
                _ => PyValueError::new_err(e.to_string()),
            },
            Error::Play(e) => PyValueError::new_err(e.to_string()),
            Error::Strategy(e) => PyValueError::new_err(e.to_string()),
            Error::Train(e) => experiment_error(ExperimentError::Train(e)),
            Error::Experiment(e) => experiment_error(e),
            Error::Batch(e) => PyValueError::new_err(e.to_string()),
            Error::Agent(e) => PyValueError::new_err(e.to_string()),
            Error::Sweep(rgfacl_experiment::sweep::SweepError::Experiment(e)) => {
                experiment_error(e)
            }
            Error::Sweep(e) => PyValueError::new_err(e.to_string()),
            Error::Exploit(rgfacl_experiment::exploit::ExploitError::Experiment(e)) => {
                experiment_error(e)
            }
            Error::Exploit(rgfacl_experiment::exploit::ExploitError::Train(e)) => {
                experiment_error(ExperimentError::Train(e))
            }
            Error::Exploit(e @ rgfacl_experiment::exploit::ExploitError::Interrupted) => {
                PyKeyboardInterrupt::new_err(e.to_string())
            }
            Error::Exploit(e) => PyValueError::new_err(e.to_string()),
            Error::Arg(msg) => PyValueError::new_err(msg),
            Error::Py(e) => e,
        }
    }
}

/// A missing file is `FileNotFoundError`, an interrupted run `KeyboardInterrupt`, the rest
/// `ValueError`.
fn experiment_error(e: ExperimentError) -> PyErr {
    match &e {
        ExperimentError::Read { source, .. } if source.kind() == NotFound => {
            PyFileNotFoundError::new_err(e.to_string())
        }
        ExperimentError::Train(rgfacl_experiment::trial::TrainError::Config(
            pe_sim::ConfigError::Io { source, .. },
        )) if source.kind() == NotFound => PyFileNotFoundError::new_err(e.to_string()),
        ExperimentError::Interrupted { .. } => PyKeyboardInterrupt::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}
