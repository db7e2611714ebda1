//! # fuzzy-core
//!
//! Zero-order Takagi–Sugeno fuzzy inference systems with exact gradients ([`fis`]), and the
//! fuzzy actor–critic learners of Awheda & Schwartz (2017): RGFACL, QLFIS and FACL. Nothing
//! here knows about pursuit or evasion: a learner sees a state vector, chooses an action,
//! receives a reward and a terminal flag.
#![warn(missing_docs)]
// Index loops mirror the paper's subscripts (i, j, l); iterator chains would hide them.
#![allow(clippy::needless_range_loop)]

pub mod error;
pub mod fis;

pub use error::FisError;
pub use fis::{Fis, FisSpec, Tuned};
