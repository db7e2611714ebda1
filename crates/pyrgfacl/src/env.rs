//! `rgfacl._core.GameEnv`, the binding of [`pe_sim::env::GameEnv`]: one pursuit-evasion
//! environment (start sampler, truncation, checks and defaults in Rust), which the Gymnasium
//! environment (`rgfacl.envs.PursuitEvasionEnv`) and the PettingZoo environment
//! (`rgfacl.envs.PursuitEvasionParallelEnv`) wrap; `VecGame` holds `num_envs` of them.

use numpy::{IntoPyArray, PyArray1};
use pe_sim::env::{EnvSpec, EnvStep, DEFAULT_MIN_START_DISTANCE, DEFAULT_START_RANGE};
use pyo3::exceptions::PyOverflowError;
use pyo3::prelude::*;

use crate::config::GameConfig;
use crate::convert::count;
use crate::error::{arg, Result};
use crate::game::{check_start, check_steer, parse_side, Game};
use crate::strategy::parse_strategy;

/// One pursuit-evasion environment: the caller steers the pursuer (and, with `step_both`, the
/// evader), the evader otherwise follows `evader`'s fixed law; an episode is terminated by
/// capture and truncated after `max_steps` steps; `reset()` without a start draws one from the
/// environment's numpy-compatible stream (`seed`).
#[pyclass(module = "rgfacl._core", name = "GameEnv")]
pub struct GameEnv {
    inner: pe_sim::env::GameEnv,
}

/// The spec of the Python constructors' arguments (`GameEnv` and `VecGame` take the same;
/// `max_steps` defaults to game 2's 3000).
pub(crate) fn env_spec(
    config: Option<&GameConfig>,
    evader: &str,
    max_steps: Option<&Bound<'_, PyAny>>,
    start_range: f64,
    min_start_distance: f64,
) -> Result<EnvSpec> {
    Ok(EnvSpec {
        game: config.map(|c| c.inner.clone()).unwrap_or_default(),
        evader: parse_strategy(evader)?,
        max_steps: match max_steps {
            Some(m) => count(m, "max_steps")?,
            None => pe_sim::paper::PaperGame::Two.episode_steps(),
        },
        start_range,
        min_start_distance,
    })
}

fn step_tuple(o: EnvStep) -> (bool, bool, f64, f64, f64, f64) {
    (
        o.terminated,
        o.truncated,
        o.reward,
        o.distance,
        o.time,
        o.evader_action,
    )
}

#[pymethods]
impl GameEnv {
    #[new]
    #[pyo3(signature = (config = None, evader = "intelligent", max_steps = None,
                        start_range = DEFAULT_START_RANGE,
                        min_start_distance = DEFAULT_MIN_START_DISTANCE))]
    fn py_new(
        config: Option<&GameConfig>,
        evader: &str,
        max_steps: Option<&Bound<'_, PyAny>>,
        start_range: f64,
        min_start_distance: f64,
    ) -> Result<Self> {
        let spec = env_spec(config, evader, max_steps, start_range, min_start_distance)?;
        Ok(GameEnv {
            inner: pe_sim::env::GameEnv::new(spec)?,
        })
    }

    /// The whole environment (spec, game, stream state) as JSON, for saving it part-way.
    fn to_json(&self) -> Result<String> {
        serde_json::to_string(&self.inner).map_err(|e| crate::error::json("environment", e))
    }

    /// An environment from [`GameEnv::to_json`]'s text, checked.
    #[classmethod]
    fn from_json(_cls: &Bound<'_, pyo3::types::PyType>, text: &str) -> Result<Self> {
        let inner: pe_sim::env::GameEnv =
            serde_json::from_str(text).map_err(|e| crate::error::json("environment", e))?;
        inner.check().map_err(arg)?;
        Ok(GameEnv { inner })
    }

    /// Pickle (and so `copy.deepcopy`) through the JSON form.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> Result<Bound<'py, pyo3::types::PyTuple>> {
        let py = slf.py();
        let from_json = slf.get_type().getattr("from_json")?;
        let args = pyo3::types::PyTuple::new(py, [slf.borrow().to_json()?])?;
        Ok(pyo3::types::PyTuple::new(py, [from_json, args.into_any()])?)
    }

    /// Reseed the start stream: a whole number `>= 0` below `2**128`, drawing what numpy's
    /// `default_rng(seed)` (Gymnasium's `np_random`) draws.
    fn seed(&mut self, seed: &Bound<'_, PyAny>) -> Result<()> {
        let s = match seed.extract::<u128>() {
            Ok(v) => v,
            Err(e) if e.is_instance_of::<PyOverflowError>(seed.py()) => {
                return Err(arg(format!(
                    "seed must be a whole number in 0 ..= 2**128 - 1, got {seed}"
                )))
            }
            Err(e) => return Err(e.into()),
        };
        self.inner.seed(s);
        Ok(())
    }

    /// Start a new episode with the evader at `start`, or at a random start; returns it.
    #[pyo3(signature = (start = None))]
    fn reset(&mut self, start: Option<(f64, f64)>) -> Result<(f64, f64)> {
        // The same check (and message) as `Game.reset`'s.
        let start = start.map(check_start).transpose()?;
        Ok(self.inner.reset(start)?)
    }

    /// One step, the evader steered by its law: `(terminated, truncated, reward, distance,
    /// time, evader_action)`.
    fn step(&mut self, u_p: f64) -> Result<(bool, bool, f64, f64, f64, f64)> {
        let o = self
            .inner
            .step(check_steer("u_p", u_p)?)
            .map_err(|e| arg(e.to_string()))?;
        Ok(step_tuple(o))
    }

    /// One step with both robots steered by the caller (the evader's law is not used): the
    /// same tuple as `step`.
    fn step_both(&mut self, u_p: f64, u_e: f64) -> Result<(bool, bool, f64, f64, f64, f64)> {
        let o = self
            .inner
            .step_both(check_steer("u_p", u_p)?, check_steer("u_e", u_e)?)
            .map_err(|e| arg(e.to_string()))?;
        Ok(step_tuple(o))
    }

    /// The observation of `side`: a new array `[delta, delta_dot]` (rad, rad/s).
    fn observe<'py>(&self, py: Python<'py>, side: &str) -> Result<Bound<'py, PyArray1<f64>>> {
        Ok(self
            .inner
            .game()
            .observe(parse_side(side)?)
            .to_vec()
            .into_pyarray(py))
    }

    /// A copy of the game now (for a player that steers from the game, e.g. `OptimalPlayer`).
    #[getter]
    fn game(&self) -> Game {
        Game {
            inner: self.inner.game().clone(),
        }
    }

    /// The pursuer's pose `(x, y, theta)` (m, m, rad).
    #[getter]
    fn pursuer(&self) -> (f64, f64, f64) {
        let p = self.inner.game().pursuer();
        (p.x, p.y, p.theta)
    }

    /// The evader's pose `(x, y, theta)` (m, m, rad).
    #[getter]
    fn evader(&self) -> (f64, f64, f64) {
        let e = self.inner.game().evader();
        (e.x, e.y, e.theta)
    }

    /// Distance between the cars (m).
    #[getter]
    fn distance(&self) -> f64 {
        self.inner.game().distance()
    }

    /// Elapsed time of the episode (s).
    #[getter]
    fn time(&self) -> f64 {
        self.inner.game().time()
    }

    /// Steps taken in the episode.
    #[getter]
    fn steps(&self) -> usize {
        self.inner.game().steps()
    }

    /// Steps after which an episode without capture is truncated.
    #[getter]
    fn max_steps(&self) -> usize {
        self.inner.spec().max_steps
    }

    /// Half-width of the square of random starts (m).
    #[getter]
    fn start_range(&self) -> f64 {
        self.inner.spec().start_range
    }

    /// The smallest distance of a random start from the pursuer (m).
    #[getter]
    fn min_start_distance(&self) -> f64 {
        self.inner.spec().min_start_distance
    }
}
