//! `rgfacl._core.OptimalPlayer`, the binding of [`pe_value::OptimalPlayer`] (`pe_value::player`):
//! either side's optimal strategy.

use std::path::PathBuf;

use pyo3::prelude::*;

use pe_value::store::default_dir;

use crate::control::{first_use_note, solving};
use crate::error::{arg, Result};
use crate::level::grid_level;

/// Either side's optimal strategy: one-step lookahead on the game's value grid (the upper value
/// for the pursuer, the lower value for the evader) at `level` (`0`, `1`, `2` or `"ci"`, the
/// 3 m test grid). The grid is read from `cache_dir` (default as `rgfacl value`) or solved
/// there first (seconds at `"ci"`, minutes at level 0; a note on stderr unless `quiet`).
/// Games must start within `r_max` of the pursuer (`check_distance`); beyond it, mid-game, the
/// grid's far-field extension is read.
#[pyclass(module = "rgfacl._core", name = "OptimalPlayer", frozen)]
#[derive(Clone)]
pub struct OptimalPlayer {
    pub inner: pe_value::OptimalPlayer,
    side: pe_sim::game::Side,
}

#[pymethods]
impl OptimalPlayer {
    #[new]
    #[pyo3(signature = (side, *, level = None, config = None, cache_dir = None, quiet = false))]
    fn py_new(
        py: Python<'_>,
        side: &str,
        level: Option<&Bound<'_, PyAny>>,
        config: Option<PyRef<'_, crate::config::GameConfig>>,
        cache_dir: Option<PathBuf>,
        quiet: bool,
    ) -> Result<Self> {
        let side = crate::game::parse_side(side)?;
        let level = grid_level(level)?;
        let cfg = crate::config::checked_game(config.as_deref())?;
        let dir = cache_dir.or_else(default_dir);
        let what = format!("optimal {side}");
        let inner = solving(py, |cancelled| {
            let mut note = first_use_note(quiet, &what, level);
            pe_value::OptimalPlayer::load(&cfg, side, level, dir.as_deref(), &mut |k, r| {
                note(k, r) && !cancelled()
            })
        })?
        .map_err(arg)?;
        Ok(OptimalPlayer { inner, side })
    }

    /// `ValueError` unless the grid of `level` covers robots `distance` m apart, for the optimal
    /// player of `side` (`what` names the start in the message); checked before any grid is
    /// read or solved.
    #[staticmethod]
    fn check_level_distance(
        side: &str,
        level: &Bound<'_, PyAny>,
        distance: f64,
        what: &str,
    ) -> Result<()> {
        let side = crate::game::parse_side(side)?;
        let level = grid_level(Some(level))?;
        pe_value::OptimalPlayer::level_covers(level, side, distance, what).map_err(arg)
    }

    /// The side this player steers.
    #[getter]
    fn side(&self) -> String {
        self.side.to_string()
    }

    /// The grid level.
    #[getter]
    fn level(&self) -> String {
        self.inner.level()
    }

    /// The grid's outer radius (m): the largest distance a game may start at.
    #[getter]
    fn r_max(&self) -> f64 {
        self.inner.grid().spec.resolution.r_max
    }

    /// `ValueError` naming `what` if robots `distance` m apart are beyond the grid's domain.
    fn check_distance(&self, distance: f64, what: &str) -> Result<()> {
        self.inner
            .check_distance(self.side, distance, what)
            .map_err(|e| arg(e.to_string()))
    }

    /// The steering angle (rad) for this player's side in the current state of `game`.
    fn steer(&self, game: &crate::game::Game) -> f64 {
        use pe_sim::strategy::Controller;
        let g = &game.inner;
        self.inner.clone().steer(g.observe(self.side), g, self.side)
    }

    fn __repr__(&self) -> String {
        format!(
            "OptimalPlayer({:?}, level={:?})",
            self.side.to_string(),
            self.inner.level()
        )
    }
}

impl OptimalPlayer {
    /// `ValueError` unless this player steers `side` (`who` names the argument).
    pub fn check_side(&self, side: pe_sim::game::Side, who: &str) -> Result<()> {
        if self.side == side {
            Ok(())
        } else {
            Err(arg(format!(
                "{who} is an OptimalPlayer of the {}; make one with OptimalPlayer({:?}, ...)",
                self.side,
                side.to_string()
            )))
        }
    }
}
