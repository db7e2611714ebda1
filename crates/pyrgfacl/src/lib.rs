//! Python bindings (`rgfacl._core`) for `fuzzy-core`, `pe-sim` and `rgfacl-stats`. Bindings
//! only: each class converts its arguments, calls the library and converts the result back;
//! names mirror the Rust ones one to one:
//!
//! | Python | Rust |
//! |---|---|
//! | `_core.Fis` | [`fuzzy_core::Fis`] |
//! | `_core.FuzzyAgent` | [`fuzzy_core::agent::Agent`], [`fuzzy_core::episode`] |
//! | `_core.GameConfig` | [`pe_sim::config::GameConfig`] |
//! | `_core.Game` | [`pe_sim::game::Game`] |
//! | `_core.Strategy` | [`pe_sim::strategy::Strategy`] |
//! | `_core.GameEnv` | [`pe_sim::env::GameEnv`] |
//! | `_core.VecGame` | [`pe_sim::batch::BatchGame`] |
//! | `_core.PaperGame` | [`pe_sim::paper::PaperGame`] |
//! | `_core.play` | [`rgfacl_experiment::PlayRequest`], [`rgfacl_experiment::run_play`] |
//! | `_core.RunConfig` | [`rgfacl_experiment::run_config::RunConfig`] |
//! | `_core.train` | [`rgfacl_experiment::TrainRequest`], [`rgfacl_experiment::run_train`] |
//! | `_core.reproduce` | [`rgfacl_experiment::ReproduceRequest`], [`rgfacl_experiment::run_reproduce`] |
//! | `_core.sweep_*` | [`rgfacl_experiment::sweep`] (see [`sweep`]) |
//! | `_core.load_checkpoint` | [`rgfacl_experiment::Checkpoint::load`] |
//! | `_core.exploit` | [`rgfacl_experiment::exploit`] (`rgfacl exploit`) |
//! | `_core.baird` | [`fuzzy_core::baird::run`] |
//! | `_core.math` | [`rgfacl_math`] |
//! | `_core.game_value`, `_core.game_value_slice` | [`pe_value::api`] |
//! | `_core.OptimalPlayer` | [`pe_value::OptimalPlayer`] |
//! | `_core.stats_*` | [`rgfacl_stats`] |
//!
//! Errors are mapped to Python exceptions in one place, [`error`].
//!
//! Built by maturin from the repository's `pyproject.toml` (`pip install .`), which also turns on
//! `pyo3/extension-module`; without it this crate still links for `cargo test`.

use pyo3::prelude::*;

pub mod agent;
pub mod baird;
pub mod config;
pub mod convert;
pub mod env;
pub mod error;
pub mod experiment;
pub mod exploit;
pub mod fis;
pub mod game;
pub mod math;
pub mod optimal;
pub mod paper;
pub mod play;
pub mod stats;
pub mod strategy;
pub mod sweep;
pub mod train;
pub mod vector;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // Defaults with one owner in Rust, read by the Python side.
    m.add("DEFAULT_START_RANGE", pe_sim::env::DEFAULT_START_RANGE)?;
    m.add(
        "DEFAULT_MIN_START_DISTANCE",
        pe_sim::env::DEFAULT_MIN_START_DISTANCE,
    )?;
    m.add("DEFAULT_EVAL_SEED", fuzzy_core::episode::DEFAULT_EVAL_SEED)?;
    m.add(
        "DEFAULT_EVAL_EPISODES",
        fuzzy_core::episode::DEFAULT_EVAL_EPISODES,
    )?;
    m.add_function(wrap_pyfunction!(vector::check_start_square, m)?)?;
    m.add_class::<fis::Fis>()?;
    m.add_class::<agent::FuzzyAgent>()?;
    m.add_class::<config::GameConfig>()?;
    m.add_class::<game::Game>()?;
    m.add_class::<strategy::Strategy>()?;
    m.add_class::<paper::PaperGame>()?;
    m.add_class::<train::RunConfig>()?;
    m.add_class::<env::GameEnv>()?;
    m.add_class::<vector::VecGame>()?;
    m.add_function(wrap_pyfunction!(play::play, m)?)?;
    m.add_function(wrap_pyfunction!(experiment::train, m)?)?;
    m.add_function(wrap_pyfunction!(experiment::reproduce, m)?)?;
    m.add_function(wrap_pyfunction!(experiment::load_checkpoint, m)?)?;
    m.add_function(wrap_pyfunction!(baird::baird, m)?)?;
    m.add_function(wrap_pyfunction!(math::math, m)?)?;
    m.add_function(wrap_pyfunction!(optimal::game_value, m)?)?;
    m.add_class::<optimal::OptimalPlayer>()?;
    m.add_function(wrap_pyfunction!(optimal::game_value_slice, m)?)?;
    stats::register(m)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_plan, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_open, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_trials, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_store, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_run, m)?)?;
    m.add_function(wrap_pyfunction!(exploit::exploit, m)?)?;
    Ok(())
}
