//! Errors of the fuzzy-core crate: one variant per way to fail, each message naming the field
//! and the value found.

use thiserror::Error;

/// What can go wrong when building, evaluating or updating a [`crate::Fis`].
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FisError {
    /// `n_inputs` was zero.
    #[error("a FIS needs at least one input, got n_inputs = 0")]
    NoInputs,
    /// `n_mfs` was zero.
    #[error("a FIS needs at least one membership function per input, got n_mfs = 0")]
    NoMfs,
    /// $h^n$ exceeds [`crate::fis::MAX_RULES`].
    #[error("n_mfs^n_inputs = {n_mfs}^{n_inputs} rules is more than the {max} allowed", max = crate::fis::MAX_RULES)]
    TooManyRules {
        /// inputs
        n_inputs: usize,
        /// MFs per input
        n_mfs: usize,
    },
    /// A vector had the wrong length.
    #[error("{field} has length {found}, expected {expected}")]
    Length {
        /// which vector
        field: &'static str,
        /// the length it must have
        expected: usize,
        /// the length it had
        found: usize,
    },
    /// A parameter was NaN or infinite.
    #[error("{field}[{index}] = {value} is not finite")]
    NonFinite {
        /// which vector
        field: &'static str,
        /// position in it
        index: usize,
        /// the value found
        value: f64,
    },
    /// A width was zero or negative.
    #[error("sigmas[{index}] = {value}: every width sigma must be > 0")]
    NonPositiveSigma {
        /// position in the widths
        index: usize,
        /// the value found
        value: f64,
    },
    /// An input value was NaN or infinite.
    #[error("input x[{index}] = {value} is not finite")]
    NonFiniteInput {
        /// which input
        index: usize,
        /// the value found
        value: f64,
    },
    /// An input so far from every mean that $((x - m)/\sigma)^2$ overflows.
    #[error(
        "input x[{index}] = {value} is so far from every mean that ((x - m)/sigma)^2 overflows"
    )]
    InputOutOfRange {
        /// which input
        index: usize,
        /// the value found
        value: f64,
    },
    /// The input vector had the wrong length.
    #[error("input has {found} values, the FIS has {expected} inputs")]
    InputLength {
        /// the number of inputs
        expected: usize,
        /// the length given
        found: usize,
    },
    /// A learning step would have produced a non-finite parameter.
    #[error("learning step rejected: parameter {index} would become non-finite (gradient or scale {value})")]
    NonFiniteStep {
        /// the parameter's flat index
        index: usize,
        /// the offending gradient entry or scale
        value: f64,
    },
    /// An input range for [`crate::Fis::grid`] was empty or not finite.
    #[error("input {input}: range ({lo}, {hi}) must be finite with lo < hi")]
    BadRange {
        /// which input
        input: usize,
        /// lower end
        lo: f64,
        /// upper end
        hi: f64,
    },
    /// The width floor was not a positive finite number.
    #[error("sigma_floor = {value} must be finite and > 0")]
    BadSigmaFloor {
        /// the value found
        value: f64,
    },
    /// A [`crate::Tuned`] name that is neither `"all"` nor `"consequents"`.
    #[error("tuned must be \"all\" or \"consequents\", got {found:?}")]
    UnknownTuned {
        /// the name given
        found: String,
    },
}

/// What can go wrong when configuring or running a learner.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LearnerError {
    /// An error from a fuzzy system (bad state, rejected step, ...).
    #[error(transparent)]
    Fis(#[from] FisError),
    /// A hyperparameter outside its allowed range.
    #[error("{field} = {value}: {expected}")]
    Hyper {
        /// which hyperparameter
        field: &'static str,
        /// the value found
        value: f64,
        /// what was expected
        expected: &'static str,
    },
    /// A linear approximator was given a feature vector of the wrong length.
    #[error("feature vector has {found} values, the approximator has {expected} weights")]
    FeatureLength {
        /// number of weights
        expected: usize,
        /// length given
        found: usize,
    },
    /// Steps held back for one synchronous update ([`crate::baird::Synchronous`]) asked to
    /// tune different parameter sets.
    #[error("one synchronous batch mixes steps tuning {first:?} and {then:?} parameters")]
    MixedTuned {
        /// what the first held-back step tuned
        first: crate::fis::Tuned,
        /// what a later step asked to tune
        then: crate::fis::Tuned,
    },
    /// A learning step without the action it learns from.
    #[error("learn() needs a preceding act() on the current observation")]
    NoAction,
    /// The TD error or a value became non-finite (the learner diverged).
    #[error("learning diverged: {what} = {value} is not finite")]
    Diverged {
        /// what became non-finite
        what: &'static str,
        /// its value
        value: f64,
    },
}

/// What can go wrong when reading the hyperparameters of [`crate::hyperparams`]: an algorithm
/// name, or a learner configuration given in part.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum HyperparamsError {
    /// An [`crate::Algorithm`] name that is none of the three.
    #[error("unknown algorithm '{found}': expected one of rgfacl, qlfis, facl")]
    UnknownAlgorithm {
        /// the name given
        found: String,
    },
    /// A schedule of the configuration (`alpha`, `beta` or `sigma_n`) that cannot be read.
    #[error("{field}: {source}")]
    Schedule {
        /// which schedule
        field: &'static str,
        /// what is wrong with it
        source: ScheduleError,
    },
}

/// What can go wrong when reading a [`crate::Schedule`] given in part over a base schedule.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ScheduleError {
    /// A field the schedule's kind needs, given neither here nor by a base of the same kind.
    #[error("missing field `{field}` for kind = \"{kind}\"")]
    MissingField {
        /// the field missing
        field: &'static str,
        /// the schedule's kind
        kind: String,
    },
    /// A field of another kind of schedule.
    #[error("field `{field}` does not belong to kind = \"{kind}\"")]
    StrayField {
        /// the field given
        field: &'static str,
        /// the schedule's kind
        kind: String,
    },
    /// A kind that is none of the three.
    #[error("unknown schedule kind `{kind}`: expected constant, exponential or linear")]
    UnknownKind {
        /// the kind given
        kind: String,
    },
}

/// What can go wrong when writing a FIS as fuzzylite FLL ([`crate::fll`]).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FllError {
    /// An engine name holding a line break.
    #[error("the engine name must be a single line")]
    MultiLineEngine,
    /// Not one input name per FIS input.
    #[error("input_names has {names} names, the FIS has {inputs} inputs")]
    InputCount {
        /// the number of names given
        names: usize,
        /// the number of FIS inputs
        inputs: usize,
    },
    /// A name that is not an FLL identifier.
    #[error("{what} {name:?} is not a valid FLL name: use ASCII letters, digits and '_', not starting with a digit")]
    BadName {
        /// what the name is for (`input name`, `output name`)
        what: String,
        /// the name given
        name: String,
    },
    /// A name that is a word of FLL's rule grammar.
    #[error("{what} {name:?} is a word of the FLL rule grammar; choose another name")]
    ReservedName {
        /// what the name is for (`input name`, `output name`)
        what: String,
        /// the name given
        name: String,
    },
    /// A variable name given twice.
    #[error("variable name {name:?} is used twice")]
    DuplicateName {
        /// the name
        name: String,
    },
}
