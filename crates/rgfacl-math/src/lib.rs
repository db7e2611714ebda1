//! # rgfacl-math
//!
//! The one place every transcendental function behind a result comes from: `exp`, `ln`,
//! `sin`, `cos`, `tan`, `atan2`, `hypot`, `powi` and the standard normal sampler, vendored from
//! fdlibm and musl (through the Rust `libm` crate) and `rand_distr`'s ziggurat, so that the
//! same source gives the same bits on every IEEE-754 target whatever its C library. The
//! algorithms, their sources and licences are listed in the module's own documentation
//! (`src/math/mod.rs`, kept byte for byte under a golden digest of its source).
//!
//! The fuzzy inference system and the learners (`fuzzy-core`), the game (`pe-sim`), its value
//! (`pe-value`) and the experiments (`rgfacl-experiment`) call these instead of the platform's
//! `f64` methods. [`lanes`] has `sin`, `sin_cos`, `tan` and `atan2` over arrays of lanes, each
//! lane the scalar function's bits (for the game's steps of trials trained in lockstep).
#![warn(missing_docs)]

pub mod lanes;
mod math;

pub use math::*;
