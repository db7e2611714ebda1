//! [`StatsError`]: every bad input to this crate's functions, naming the argument and the value
//! found.

use crate::MAX_TRIALS;

/// What can go wrong: each variant names the argument and the value found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StatsError {
    /// A count that must be at least some minimum was not.
    #[error("{field} = {value}: need at least {min}")]
    TooFew {
        /// which argument
        field: &'static str,
        /// the value found
        value: u64,
        /// the smallest allowed
        min: u64,
    },
    /// More successes than trials.
    #[error("successes = {successes} is more than trials = {trials}")]
    SuccessesExceedTrials {
        /// successes given
        successes: u64,
        /// trials given
        trials: u64,
    },
    /// More trials than [`MAX_TRIALS`].
    #[error("{field} = {value} is more than the {max} allowed", max = MAX_TRIALS)]
    TooMany {
        /// which argument
        field: &'static str,
        /// the value found
        value: u64,
    },
    /// A real argument outside its range.
    #[error("{field} = {value}: {expected}")]
    Range {
        /// which argument
        field: &'static str,
        /// the value found
        value: f64,
        /// what was expected
        expected: &'static str,
    },
    /// An element of a sample was NaN or infinite.
    #[error("{field}[{index}] = {value} is not finite")]
    NonFinite {
        /// which sample
        field: &'static str,
        /// position in it
        index: usize,
        /// the value found
        value: f64,
    },
    /// Two paired samples of different lengths.
    #[error(
        "paired samples differ in length: {first} has {n_first} values, {second} has {n_second}"
    )]
    Unpaired {
        /// name of the first sample
        first: &'static str,
        /// its length
        n_first: usize,
        /// name of the second sample
        second: &'static str,
        /// its length
        n_second: usize,
    },
    /// Every paired difference is the same, so the t statistic is undefined.
    #[error(
        "all {n} paired differences equal {value}: the t statistic is undefined (zero variance)"
    )]
    ZeroVariance {
        /// number of pairs
        n: usize,
        /// the common difference
        value: f64,
    },
}
