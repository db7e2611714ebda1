//! `rgfacl._core.Game`, the binding of [`pe_sim::game::Game`]: both cars, one step every T,
//! capture test, each side's observation (delta, delta-dot) and the reward. See the Rust module
//! (and `rgfacl.envs`) for the equations.

use numpy::{IntoPyArray, PyArray1};
use pe_sim::dynamics::CarState;
use pe_sim::game::{Game as RGame, Side};
use pyo3::prelude::*;

use crate::config::GameConfig;
use crate::error::{arg, Result};

/// `"pursuer"` or `"evader"` ([`Side`]'s `FromStr`).
pub fn parse_side(side: &str) -> Result<Side> {
    side.parse().map_err(arg)
}

/// A start the library accepts (two finite numbers within +-10 km), or its error.
pub fn check_start(start: (f64, f64)) -> Result<(f64, f64)> {
    Ok(rgfacl_experiment::limits::check_start(
        "evader_start",
        start,
    )?)
}

fn check_pose(what: &str, p: (f64, f64, f64)) -> Result<CarState> {
    let bound = rgfacl_experiment::limits::MAX_START_COORD;
    if p.0.is_finite()
        && p.1.is_finite()
        && p.2.is_finite()
        && p.0.abs() <= bound
        && p.1.abs() <= bound
    {
        Ok(CarState::new(p.0, p.1, p.2))
    } else {
        Err(arg(format!(
            "the {what} pose must be three finite numbers (x, y, theta) with |x|, |y| <= 10000 m, found ({}, {}, {})",
            p.0, p.1, p.2
        )))
    }
}

pub(crate) fn check_steer(what: &str, u: f64) -> Result<f64> {
    if u.is_finite() {
        Ok(u)
    } else {
        Err(arg(format!(
            "{what} must be a finite steering angle, got {u}"
        )))
    }
}

fn pose(c: &CarState) -> (f64, f64, f64) {
    (c.x, c.y, c.theta)
}

/// The pursuit-evasion game: `Game(config=None, evader_start=None)` puts the pursuer at its
/// configured pose and the evader at `evader_start` (default: the config's evader start).
#[pyclass(module = "rgfacl._core", name = "Game")]
#[derive(Clone)]
pub struct Game {
    pub inner: RGame,
}

#[pymethods]
impl Game {
    #[new]
    #[pyo3(signature = (config = None, evader_start = None))]
    fn py_new(config: Option<&GameConfig>, evader_start: Option<(f64, f64)>) -> Result<Self> {
        let cfg = crate::config::checked_game(config)?;
        let start = check_start(evader_start.unwrap_or((cfg.evader.x, cfg.evader.y)))?;
        Ok(Game {
            inner: RGame::new(&cfg, start),
        })
    }

    /// The whole game state as JSON (floats exact), for saving a game part-way.
    fn to_json(&self) -> Result<String> {
        serde_json::to_string(&self.inner).map_err(|e| crate::error::json("game", e))
    }

    /// A game from [`Game::to_json`]'s text, checked (valid configuration, finite state).
    #[classmethod]
    fn from_json(_cls: &Bound<'_, pyo3::types::PyType>, text: &str) -> Result<Self> {
        let inner: RGame = serde_json::from_str(text).map_err(|e| crate::error::json("game", e))?;
        inner.check().map_err(arg)?;
        Ok(Game { inner })
    }

    /// Pickle (and so `copy.deepcopy`) through the JSON form.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> Result<Bound<'py, pyo3::types::PyTuple>> {
        let py = slf.py();
        let from_json = slf.get_type().getattr("from_json")?;
        let args = pyo3::types::PyTuple::new(py, [slf.borrow().to_json()?])?;
        Ok(pyo3::types::PyTuple::new(py, [from_json, args.into_any()])?)
    }

    /// Start a new episode: pursuer at its configured pose, evader at `evader_start`.
    fn reset(&mut self, evader_start: (f64, f64)) -> Result<()> {
        self.inner.reset(check_start(evader_start)?);
        Ok(())
    }

    /// Start a new episode from arbitrary poses `(x, y, theta)` of both cars.
    fn reset_states(&mut self, pursuer: (f64, f64, f64), evader: (f64, f64, f64)) -> Result<()> {
        let p = check_pose("pursuer", pursuer)?;
        let e = check_pose("evader", evader)?;
        self.inner.reset_states(p, e);
        Ok(())
    }

    /// Advance both cars one sample with steering `u_p`, `u_e` (rad, clamped to each robot's
    /// limit); returns `(captured, distance, reward_pursuer)`.
    fn step(&mut self, u_p: f64, u_e: f64) -> Result<(bool, f64, f64)> {
        let out = self
            .inner
            .step(check_steer("u_p", u_p)?, check_steer("u_e", u_e)?);
        Ok((out.captured, out.distance, out.reward_pursuer))
    }

    /// The observation of `side`: a new array `[delta, delta_dot]` (rad, rad/s).
    fn observe<'py>(&self, py: Python<'py>, side: &str) -> Result<Bound<'py, PyArray1<f64>>> {
        let obs = self.inner.observe(parse_side(side)?);
        Ok(obs.to_vec().into_pyarray(py))
    }

    /// delta of `side` (Eq. 29, wrapped into (-pi, pi]).
    fn delta(&self, side: &str) -> Result<f64> {
        Ok(self.inner.delta(parse_side(side)?))
    }

    /// The line-of-sight angle from the pursuer to the evader (rad).
    #[getter]
    fn los_angle(&self) -> f64 {
        self.inner.los_angle()
    }

    /// Distance d (Eq. 33) (m).
    #[getter]
    fn distance(&self) -> f64 {
        self.inner.distance()
    }

    /// d < d_c now.
    #[getter]
    fn is_captured(&self) -> bool {
        self.inner.is_captured()
    }

    /// Steps since the start or the last reset.
    #[getter]
    fn steps(&self) -> usize {
        self.inner.steps()
    }

    /// Elapsed time, steps x T (s).
    #[getter]
    fn time(&self) -> f64 {
        self.inner.time()
    }

    /// The pursuer's pose `(x, y, theta)` (m, m, rad).
    #[getter]
    fn pursuer(&self) -> (f64, f64, f64) {
        pose(self.inner.pursuer())
    }

    /// The evader's pose `(x, y, theta)` (m, m, rad).
    #[getter]
    fn evader(&self) -> (f64, f64, f64) {
        pose(self.inner.evader())
    }

    /// The intelligent evader's switching distance d_bar (m).
    #[getter]
    fn d_bar(&self) -> f64 {
        self.inner.d_bar()
    }

    /// The configuration this game was built from (a copy).
    #[getter]
    fn config(&self) -> GameConfig {
        GameConfig {
            inner: self.inner.config().clone().into_inner(),
        }
    }

    /// An independent copy of the game in its current state.
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __repr__(&self) -> String {
        let (p, e) = (self.inner.pursuer(), self.inner.evader());
        format!(
            "Game(t={}, pursuer=({}, {}, {}), evader=({}, {}, {}), distance={})",
            self.inner.time(),
            p.x,
            p.y,
            p.theta,
            e.x,
            e.y,
            e.theta,
            self.inner.distance()
        )
    }
}
