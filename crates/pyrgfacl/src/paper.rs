//! `rgfacl._core.PaperGame`, the binding of [`pe_sim::paper::PaperGame`]: the paper's three
//! games as data (fixed strategies, episode length, evaluation starts).

use pe_sim::paper::PaperGame as RPaperGame;
use pyo3::prelude::*;

use crate::convert::whole;
use crate::error::{arg, Result};

/// A game number argument (`game`) as the library's [`RPaperGame`].
pub fn paper_game(number: &Bound<'_, PyAny>) -> Result<RPaperGame> {
    RPaperGame::from_number(whole(number, "game")?).map_err(|e| arg(e.to_string()))
}

/// One of the paper's three games: 1 (simple evader, 600 steps), 2 (intelligent evader, 3000
/// steps), 3 (both learn; classical baseline, 3000 steps).
#[pyclass(module = "rgfacl._core", name = "PaperGame", eq, frozen)]
#[derive(Clone, Copy, PartialEq)]
pub struct PaperGame {
    pub inner: RPaperGame,
}

#[pymethods]
impl PaperGame {
    #[new]
    fn py_new(number: &Bound<'_, PyAny>) -> Result<Self> {
        Ok(PaperGame {
            inner: paper_game(number)?,
        })
    }

    /// The game's number, 1, 2 or 3.
    #[getter]
    fn number(&self) -> u8 {
        self.inner.number()
    }

    /// The pursuer's fixed (baseline) strategy.
    #[getter]
    fn pursuer_strategy(&self) -> &'static str {
        self.inner.pursuer_strategy().name()
    }

    /// The evader's fixed strategy (game 3: the classical baseline).
    #[getter]
    fn evader_strategy(&self) -> &'static str {
        self.inner.evader_strategy().name()
    }

    /// Steps per episode (600 or 3000).
    #[getter]
    fn episode_steps(&self) -> usize {
        self.inner.episode_steps()
    }

    /// The evader starts the paper evaluates from.
    #[getter]
    fn evaluation_starts(&self) -> Vec<(f64, f64)> {
        self.inner.evaluation_starts().to_vec()
    }

    fn __repr__(&self) -> String {
        format!("PaperGame({})", self.inner.number())
    }
}
