//! Python bindings (`rgfacl._core`) for `rgfacl-math`, `fuzzy-core`, `pe-sim`, `pe-value`,
//! `rgfacl-experiment` and `rgfacl-stats`. Bindings
//! only: each class converts its arguments, calls the library and converts the result back;
//! names mirror the Rust ones one to one:
//!
//! | Python | Rust | file |
//! |---|---|---|
//! | `_core.Fis` | [`fuzzy_core::Fis`] | `fis.rs` |
//! | `_core.Agent` | [`fuzzy_core::agent::Agent`], [`fuzzy_core::episode`] | `agent.rs` |
//! | `_core.baird` | [`fuzzy_core::baird::run`] | `baird.rs` |
//! | `_core.math` | [`rgfacl_math`] | `math.rs` |
//! | `_core.GameConfig` | [`pe_sim::config::GameConfig`] | `config.rs` |
//! | `_core.Game` | [`pe_sim::game::Game`] | `game.rs` |
//! | `_core.Strategy` | [`pe_sim::strategy::Strategy`] | `strategy.rs` |
//! | `_core.GameEnv` | [`pe_sim::env::GameEnv`] | `env.rs` |
//! | `_core.VecGame` | [`pe_sim::vec_game::VecGame`] | `vec_game.rs` |
//! | `_core.ChauffeurVecGame`, `_core.TerritoryVecGame` | [`pe_sim::suite_vec::SuiteBatch`] | `suite_vec.rs` |
//! | `_core.PaperGame` | [`pe_sim::paper::PaperGame`] | `paper.rs` |
//! | `_core.OptimalPlayer` | [`pe_value::OptimalPlayer`] (`pe_value::player`) | `player.rs` |
//! | `_core.game_value`, `_core.game_value_slice` | [`pe_value::api`] | `api.rs` |
//! | levels `0`, `1`, `2`, `"ci"` | [`pe_value::GridLevel`] (`pe_value::level`) | `level.rs` |
//! | `_core.RunConfig` | [`rgfacl_experiment::run_config::RunConfig`] | `run_config.rs` |
//! | `_core.play` | [`rgfacl_experiment::play`] ([`rgfacl_experiment::PlayRequest`], [`rgfacl_experiment::run_play`]) | `play.rs` |
//! | `_core.train` | [`rgfacl_experiment::train`] ([`rgfacl_experiment::TrainRequest`], [`rgfacl_experiment::run_train`]) | `train.rs` |
//! | `_core.reproduce` | [`rgfacl_experiment::reproduce`] ([`rgfacl_experiment::ReproduceRequest`], [`rgfacl_experiment::run_reproduce`]) | `reproduce.rs` |
//! | `_core.load_checkpoint` | [`rgfacl_experiment::Checkpoint::load`] ([`rgfacl_experiment::records`]) | `records.rs` |
//! | `_core.sweep_*` | [`rgfacl_experiment::sweep`] | `sweep.rs` |
//! | `_core.exploit` | [`rgfacl_experiment::exploit`] | `exploit.rs` |
//! | runs with the GIL released, Ctrl-C | [`rgfacl_experiment::control`] | `control.rs` |
//! | `_core.stats_*` | [`rgfacl_stats`] | `stats.rs` |
//!
//! A Python class's Rust twin has its name, in the file named after the Rust module.
//! Errors are mapped to Python exceptions in one place, [`error`].
//!
//! Built by maturin from the repository's `pyproject.toml` (`pip install .`), which also turns on
//! `pyo3/extension-module`; without it this crate still links for `cargo test`.

use pyo3::prelude::*;

pub mod agent;
pub mod api;
pub mod baird;
pub mod chauffeur;
pub mod config;
pub mod control;
pub mod convert;
pub mod env;
pub mod error;
pub mod exploit;
pub mod fis;
pub mod game;
pub mod level;
pub mod math;
pub mod paper;
pub mod play;
pub mod player;
pub mod records;
pub mod reproduce;
pub mod run_config;
pub mod stats;
pub mod strategy;
pub mod suite_api;
pub mod suite_vec;
pub mod sweep;
pub mod territory;
pub mod train;
pub mod vec_game;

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
    m.add_function(wrap_pyfunction!(vec_game::check_start_square, m)?)?;
    m.add_class::<fis::Fis>()?;
    m.add_class::<agent::Agent>()?;
    m.add_class::<config::GameConfig>()?;
    m.add_class::<game::Game>()?;
    m.add_class::<chauffeur::ChauffeurGame>()?;
    m.add_class::<territory::TerritoryGame>()?;
    m.add_class::<suite_vec::ChauffeurVecGame>()?;
    m.add_class::<suite_vec::TerritoryVecGame>()?;
    m.add_class::<strategy::Strategy>()?;
    m.add_class::<paper::PaperGame>()?;
    m.add_class::<run_config::RunConfig>()?;
    m.add_class::<env::GameEnv>()?;
    m.add_class::<vec_game::VecGame>()?;
    m.add_function(wrap_pyfunction!(play::play, m)?)?;
    m.add_function(wrap_pyfunction!(train::train, m)?)?;
    m.add_function(wrap_pyfunction!(reproduce::reproduce, m)?)?;
    m.add_function(wrap_pyfunction!(records::load_checkpoint, m)?)?;
    m.add_function(wrap_pyfunction!(baird::baird, m)?)?;
    m.add_function(wrap_pyfunction!(math::math, m)?)?;
    m.add_function(wrap_pyfunction!(api::game_value, m)?)?;
    m.add_class::<player::OptimalPlayer>()?;
    m.add_function(wrap_pyfunction!(api::game_value_slice, m)?)?;
    stats::register(m)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_plan, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_open, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_trials, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_store, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_run, m)?)?;
    m.add_function(wrap_pyfunction!(exploit::exploit, m)?)?;
    Ok(())
}
