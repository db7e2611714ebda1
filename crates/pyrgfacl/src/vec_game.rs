//! `rgfacl._core.VecGame`, the binding of [`pe_sim::vec_game::VecGame`]: `num_envs` games with
//! the evader's fixed strategy, per-game seeds and autoreset, advanced in one call with the GIL
//! released. `rgfacl.envs.PursuitEvasionVectorEnv` is the Gymnasium vector environment over it.
//!
//! Arrays in are any array-like of numbers (`float32` and integers are cast to `float64`); arrays
//! out are fresh numpy arrays, never views of one another or of the game.

use numpy::{PyArray1, PyUntypedArrayMethods};
use pe_sim::vec_game::StepOut;
use pyo3::exceptions::PyOverflowError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::config::GameConfig;
use crate::convert::{array_out, count, shape_str, ArrayIn};
use crate::error::{arg, Result};

/// `num_envs` pursuit-evasion games stepped together: the caller steers each pursuer, the evader
/// follows a fixed strategy, an episode ends on capture (terminated) or after `max_steps` steps
/// (truncated), and the next `step` resets a game whose episode ended. Random evader starts come
/// from each game's own numpy-compatible random stream (`reset(seeds=...)`).
#[pyclass(module = "rgfacl._core", name = "VecGame")]
pub struct VecGame {
    inner: pe_sim::vec_game::VecGame,
    out: StepOut,
}

/// A seed as Gymnasium takes it: a whole number `>= 0`, here below `2**128`.
pub(crate) fn seed_arg(obj: &Bound<'_, PyAny>, i: usize) -> Result<u128> {
    match obj.extract::<u128>() {
        Ok(v) => Ok(v),
        Err(e) if e.is_instance_of::<PyOverflowError>(obj.py()) => Err(arg(format!(
            "seeds[{i}] must be a whole number in 0 ..= 2**128 - 1, got {obj}"
        ))),
        Err(e) => Err(e.into()),
    }
}

fn bools<'py>(py: Python<'py>, v: &[bool]) -> Bound<'py, PyAny> {
    PyArray1::from_slice(py, v).into_any()
}

fn floats<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyAny> {
    PyArray1::from_slice(py, v).into_any()
}

/// Check the random-start settings of an environment (`start_range` a finite number > 0,
/// `min_start_distance` >= 0 and below it) and return them: the one check, shared by the
/// vector, Gymnasium and PettingZoo environments.
#[pyfunction]
pub fn check_start_square(start_range: f64, min_start_distance: f64) -> Result<(f64, f64)> {
    pe_sim::env::check_start_square(start_range, min_start_distance)?;
    Ok((start_range, min_start_distance))
}

#[pymethods]
impl VecGame {
    #[new]
    #[pyo3(signature = (num_envs, config = None, evader = "intelligent", max_steps = None,
                        start_range = pe_sim::env::DEFAULT_START_RANGE,
                        min_start_distance = pe_sim::env::DEFAULT_MIN_START_DISTANCE))]
    fn py_new(
        num_envs: &Bound<'_, PyAny>,
        config: Option<&GameConfig>,
        evader: &str,
        max_steps: Option<&Bound<'_, PyAny>>,
        start_range: f64,
        min_start_distance: f64,
    ) -> Result<Self> {
        let n = count(num_envs, "num_envs")?;
        let spec =
            crate::env::env_spec(config, evader, max_steps, start_range, min_start_distance)?;
        Ok(VecGame {
            inner: pe_sim::vec_game::VecGame::new(spec, n)?,
            out: StepOut::new(n),
        })
    }

    /// The number of games.
    #[getter]
    fn num_envs(&self) -> usize {
        self.inner.len()
    }

    /// Steps after which an episode without capture is truncated.
    #[getter]
    fn max_steps(&self) -> usize {
        self.inner.spec().max_steps
    }

    /// The evader's strategy (`"classical"`, `"simple"` or `"intelligent"`).
    #[getter]
    fn evader(&self) -> &'static str {
        self.inner.spec().evader.name()
    }

    /// The game constants (a copy).
    #[getter]
    fn config(&self) -> GameConfig {
        GameConfig {
            inner: self.inner.spec().game.clone(),
        }
    }

    /// Reset the games selected by `mask` (a sequence of `num_envs` bools; all if `None`): game
    /// `i` is reseeded with `seeds[i]` unless that is `None` (`seeds` itself may be `None`), then
    /// its evader put at `evader_start` or, if `None`, at a random start from its stream.
    /// Returns `(obs, distance, starts)`: the observations `(num_envs, 2)` of every game, the
    /// distances `(num_envs,)` and the starts `(num_envs, 2)` (NaN for a game not reset).
    #[pyo3(signature = (seeds = None, evader_start = None, mask = None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seeds: Option<Vec<Option<Bound<'py, PyAny>>>>,
        evader_start: Option<(f64, f64)>,
        mask: Option<Vec<bool>>,
    ) -> Result<Bound<'py, PyTuple>> {
        let seeds = seeds
            .map(|s| {
                s.iter()
                    .enumerate()
                    .map(|(i, v)| v.as_ref().map(|v| seed_arg(v, i)).transpose())
                    .collect::<Result<Vec<_>>>()
            })
            .transpose()?;
        let starts = self
            .inner
            .reset(seeds.as_deref(), evader_start, mask.as_deref())?;
        let n = self.inner.len();
        let start_xy = starts
            .iter()
            .flat_map(|s| match s {
                Some((x, y)) => [*x, *y],
                None => [f64::NAN; 2],
            })
            .collect();
        let distance: Vec<f64> = self.inner.games().map(|g| g.distance()).collect();
        let items = [
            self.observe(py)?,
            floats(py, &distance),
            array_out(py, &[n, 2], start_xy)?.into_any(),
        ];
        Ok(PyTuple::new(py, items)?)
    }

    /// One step of every game with the pursuers' steering `actions` (shape `(num_envs,)` or
    /// `(num_envs, 1)`, finite, rad; clamped by the game); games whose episode ended at the last
    /// step are reset instead (their action is ignored). Returns `(obs, reward, terminated,
    /// truncated, distance, time, evader_action, reset, starts)`: arrays of shape `(num_envs,)`,
    /// `obs` `(num_envs, 2)`; `reset` marks the games reset by this call and `starts` is `None`
    /// if there were none, else their evader starts `(num_envs, 2)` (NaN for the others).
    fn step<'py>(&mut self, py: Python<'py>, actions: ArrayIn<'py>) -> Result<Bound<'py, PyTuple>> {
        let n = self.inner.len();
        let ok = match actions.shape() {
            [m] => *m == n,
            [m, 1] => *m == n,
            _ => false,
        };
        if !ok {
            return Err(arg(format!(
                "actions must have shape ({n},) or ({n}, 1), got shape {}",
                shape_str(actions.shape())
            )));
        }
        let u: Vec<f64> = match actions.as_slice() {
            Ok(s) => s.to_vec(),
            Err(_) => actions.as_array().iter().copied().collect(),
        };
        drop(actions);
        let (inner, out) = (&mut self.inner, &mut self.out);
        py.detach(|| inner.step(&u, out))?;
        let out = &self.out;
        let starts = if out.reset.iter().any(|&r| r) {
            array_out(py, &[n, 2], out.start.clone())?.into_any()
        } else {
            py.None().into_bound(py)
        };
        let items = [
            array_out(py, &[n, 2], out.obs.clone())?.into_any(),
            floats(py, &out.reward),
            bools(py, &out.terminated),
            bools(py, &out.truncated),
            floats(py, &out.distance),
            floats(py, &out.time),
            floats(py, &out.evader_action),
            bools(py, &out.reset),
            starts,
        ];
        Ok(PyTuple::new(py, items)?)
    }

    /// The pursuers' current observations `[delta_p, delta_dot_p]`, shape `(num_envs, 2)`.
    fn observe<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyAny>> {
        let n = self.inner.len();
        let mut obs = vec![0.0; 2 * n];
        self.inner.observe_into(&mut obs);
        Ok(array_out(py, &[n, 2], obs)?.into_any())
    }

    /// Both cars' poses, shape `(num_envs, 6)`: `x_p, y_p, theta_p, x_e, y_e, theta_e`.
    fn poses<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyAny>> {
        let n = self.inner.len();
        let mut v = Vec::with_capacity(6 * n);
        for g in self.inner.games() {
            let (p, e) = (g.pursuer(), g.evader());
            v.extend_from_slice(&[p.x, p.y, p.theta, e.x, e.y, e.theta]);
        }
        Ok(array_out(py, &[n, 6], v)?.into_any())
    }

    /// Steps taken in each game's episode, shape `(num_envs,)`.
    fn steps<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        let v: Vec<i64> = self.inner.games().map(|g| g.steps() as i64).collect();
        PyArray1::from_vec(py, v).into_any()
    }

    /// Which games the next `step` resets (their episode ended), shape `(num_envs,)`.
    fn pending_reset<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        let v: Vec<bool> = (0..self.inner.len())
            .map(|i| self.inner.pending_reset(i))
            .collect();
        bools(py, &v)
    }

    fn __repr__(&self) -> String {
        let s = self.inner.spec();
        format!(
            "VecGame(num_envs={}, evader={:?}, max_steps={})",
            self.inner.len(),
            s.evader.name(),
            s.max_steps
        )
    }
}
