//! `rgfacl._core.Agent`, the binding of [`fuzzy_core::agent::Agent`] and of the episode
//! driver [`fuzzy_core::episode`]. A Python environment (anything with Gymnasium's `reset(seed=)`
//! and `step(action)`) is adapted to [`Environment`] here, so the act / step / learn / evaluate
//! loop is the library's, run from Rust; per step it costs one call of `env.step` plus the
//! conversions. For a loop written in Python, `act` and `observe` are one Rust call each.
//!
//! Settings cross as JSON (`config`): an [`AgentConfig`] object whose keys replace the defaults
//! one by one (and, inside `"learner"`, key by key).

use fuzzy_core::agent::{AgentConfig, AgentSpec, AgentState};
use fuzzy_core::episode::{self, Environment, LearnOptions, Mode, Outcome, RunError};
use fuzzy_core::Algorithm;
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple, PyType};

use crate::convert::{array_out, shape_str, take, ArrayIn};
use crate::error::{arg, json, Error, Result};
use crate::fis::Fis;

/// A fuzzy actor-critic agent for box observation and action spaces.
#[pyclass(module = "rgfacl._core", name = "Agent")]
#[derive(Clone)]
pub struct Agent {
    inner: fuzzy_core::Agent,
}

fn vec1(a: &ArrayIn<'_>, name: &str) -> Result<Vec<f64>> {
    let (shape, v) = take(a);
    if shape.len() != 1 {
        return Err(arg(format!(
            "{name} must be a 1-D array, got shape {}",
            shape_str(&shape)
        )));
    }
    Ok(v)
}

/// The agent defaults, overridden key by key by `user` (a JSON object; learner keys and
/// schedule fields left out keep the agent's defaults, which reading [`AgentConfig`] does).
fn merged_config(user: Option<&str>) -> Result<AgentConfig> {
    let Some(text) = user else {
        return Ok(AgentConfig::default());
    };
    let user: serde_json::Value = serde_json::from_str(text).map_err(|e| json("config", e))?;
    if !user.is_object() {
        return Err(arg("config must be a JSON object (a dict)"));
    }
    serde_json::from_value(user).map_err(|e| json("config", e))
}

/// A Python environment seen through [`Environment`]; `transform` (optional) maps each raw
/// observation to the agent's.
struct PyEnv<'py> {
    env: Bound<'py, PyAny>,
    transform: Option<Bound<'py, PyAny>>,
    n_obs: usize,
}

impl<'py> PyEnv<'py> {
    /// The observation `raw` (after the transform) written into `out`, checked: a 1-D array
    /// of the agent's number of values.
    fn obs(&self, raw: Bound<'py, PyAny>, what: &str, out: &mut [f64]) -> PyResult<()> {
        let obs = match &self.transform {
            Some(t) => t.call1((raw,))?,
            None => raw,
        };
        let wrong_len = |n: usize| {
            pyo3::exceptions::PyValueError::new_err(format!(
                "{what} has {n} values, the agent expects {} (check obs_low/obs_high and obs_transform)",
                self.n_obs
            ))
        };
        // Fast paths for the usual float32 / float64 vectors, then any array-like.
        if let Ok(a) = obs.cast::<PyArray1<f32>>() {
            let a = a.readonly();
            let a = a.as_array();
            if a.len() != out.len() {
                return Err(wrong_len(a.len()));
            }
            out.iter_mut()
                .zip(a.iter())
                .for_each(|(o, &x)| *o = x as f64);
        } else if let Ok(a) = obs.cast::<PyArray1<f64>>() {
            let a = a.readonly();
            let a = a.as_array();
            if a.len() != out.len() {
                return Err(wrong_len(a.len()));
            }
            out.iter_mut().zip(a.iter()).for_each(|(o, &x)| *o = x);
        } else {
            let a: ArrayIn<'py> = obs.extract().map_err(|_| {
                pyo3::exceptions::PyValueError::new_err(format!(
                    "{what} must be an array of numbers, got {}",
                    obs.get_type()
                ))
            })?;
            if a.ndim() != 1 {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "{what} must be a 1-D array of {} values, got shape {}",
                    self.n_obs,
                    shape_str(a.shape())
                )));
            }
            let a = a.as_array();
            if a.len() != out.len() {
                return Err(wrong_len(a.len()));
            }
            out.iter_mut().zip(a.iter()).for_each(|(o, &x)| *o = x);
        }
        Ok(())
    }
}

impl<'py> Environment for PyEnv<'py> {
    type Error = PyErr;
    fn reset(&mut self, seed: u64, obs: &mut [f64]) -> PyResult<()> {
        let py = self.env.py();
        let kwargs = PyDict::new(py);
        kwargs.set_item("seed", seed)?;
        let out = self.env.call_method("reset", (), Some(&kwargs))?;
        let raw = match out.cast::<PyTuple>() {
            Ok(t) if t.len() == 2 => t.get_item(0)?,
            _ => {
                return Err(pyo3::exceptions::PyValueError::new_err(
                    "env.reset(seed=...) must return (observation, info)",
                ))
            }
        };
        self.obs(raw, "the observation from env.reset", obs)
    }
    fn step(&mut self, action: &[f64], obs: &mut [f64]) -> PyResult<Outcome> {
        let py = self.env.py();
        let a = PyArray1::from_slice(py, action);
        let out = self.env.call_method1("step", (a,))?;
        let t = match out.cast::<PyTuple>() {
            Ok(t) if t.len() == 5 => t.clone(),
            _ => return Err(pyo3::exceptions::PyValueError::new_err(
                "env.step(action) must return (observation, reward, terminated, truncated, info)",
            )),
        };
        self.obs(t.get_item(0)?, "the observation from env.step", obs)?;
        let reward: f64 = t.get_item(1)?.extract().map_err(|_| {
            pyo3::exceptions::PyValueError::new_err("the reward from env.step must be a number")
        })?;
        Ok(Outcome {
            reward,
            terminated: t.get_item(2)?.is_truthy()?,
            truncated: t.get_item(3)?.is_truthy()?,
        })
    }
}

fn run_err(e: RunError<PyErr>) -> Error {
    match e {
        RunError::Env(e) => Error::Py(e),
        RunError::Learner(e) => Error::Agent(e),
    }
}

fn seeds_from(obj: &Bound<'_, PyAny>, name: &str) -> Result<Vec<u64>> {
    let mut out = Vec::new();
    for item in obj.try_iter()? {
        let item = item?;
        out.push(item.extract::<u64>().map_err(|_| {
            arg(format!(
                "{name} must hold whole numbers in 0 ..= 2**64 - 1, got {item}"
            ))
        })?);
    }
    Ok(out)
}

impl Agent {
    fn fis_list(&self, which: Option<usize>) -> Result<Vec<Fis>> {
        let fis: Vec<fuzzy_core::Fis> = match which {
            None => vec![self.inner.critic().clone()],
            Some(_) => self.inner.actors().to_vec(),
        };
        fis.iter()
            .map(|f| {
                Ok(Fis {
                    inner: self.inner.in_obs_units(f)?,
                })
            })
            .collect()
    }
    fn env<'py>(
        &self,
        env: Bound<'py, PyAny>,
        obs_transform: Option<Bound<'py, PyAny>>,
    ) -> PyEnv<'py> {
        PyEnv {
            env,
            transform: obs_transform.filter(|t| !t.is_none()),
            n_obs: self.inner.n_obs(),
        }
    }
}

#[pymethods]
impl Agent {
    /// `Agent(algorithm, obs_low, obs_high, act_low, act_high, config=None, seed=0)`.
    /// `config` is a JSON object of agent settings (see the Rust `AgentConfig`).
    #[new]
    #[pyo3(signature = (algorithm, obs_low, obs_high, act_low, act_high, config = None, seed = None))]
    fn py_new(
        algorithm: &str,
        obs_low: ArrayIn<'_>,
        obs_high: ArrayIn<'_>,
        act_low: ArrayIn<'_>,
        act_high: ArrayIn<'_>,
        config: Option<&str>,
        seed: Option<&Bound<'_, PyAny>>,
    ) -> Result<Self> {
        let algorithm: Algorithm = algorithm
            .parse()
            .map_err(|e: fuzzy_core::HyperparamsError| arg(format!("algo: {e}")))?;
        let spec = AgentSpec {
            algorithm,
            obs_low: vec1(&obs_low, "obs_low")?,
            obs_high: vec1(&obs_high, "obs_high")?,
            act_low: vec1(&act_low, "act_low")?,
            act_high: vec1(&act_high, "act_high")?,
            config: merged_config(config)?,
        };
        Ok(Agent {
            inner: fuzzy_core::Agent::new(
                spec,
                seed.map(crate::convert::seed).transpose()?.unwrap_or(0),
            )?,
        })
    }

    /// The spec (algorithm, ranges, full config) as JSON.
    fn spec_json(&self) -> Result<String> {
        serde_json::to_string(self.inner.spec()).map_err(|e| json("agent spec", e))
    }
    /// Number of observation components.
    #[getter]
    fn n_obs(&self) -> usize {
        self.inner.n_obs()
    }
    /// Number of action components.
    #[getter]
    fn n_actions(&self) -> usize {
        self.inner.n_actions()
    }
    /// Training episodes begun so far.
    #[getter]
    fn episodes(&self) -> usize {
        self.inner.episodes()
    }
    /// The critic, as a `Fis` over raw observations.
    #[getter]
    fn critic(&self) -> Result<Fis> {
        Ok(self.fis_list(None)?.remove(0))
    }
    /// The actors (one per action component), as `Fis` over raw observations.
    #[getter]
    fn actors(&self) -> Result<Vec<Fis>> {
        self.fis_list(Some(0))
    }
    /// All parameters, critic first then each actor, over normalised inputs (for exact
    /// comparisons).
    fn params<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArrayDyn<f64>>> {
        let mut v = self.inner.critic().params().to_vec();
        for a in self.inner.actors() {
            v.extend_from_slice(a.params());
        }
        let n = v.len();
        array_out(py, &[n], v)
    }

    /// Start a training episode (rates from the schedules, episode count + 1).
    fn begin_episode(&mut self) {
        self.inner.begin_episode();
    }

    /// The explored action at `obs`, clipped to the action bounds; follow it with `observe`.
    fn act<'py>(
        &mut self,
        py: Python<'py>,
        obs: ArrayIn<'py>,
    ) -> Result<Bound<'py, PyArray1<f64>>> {
        let o = vec1(&obs, "obs")?;
        let a = self.inner.act(&o)?;
        Ok(PyArray1::from_slice(py, a))
    }

    /// The unclipped explored action of the last `act`.
    fn explored<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.explored())
    }

    /// Learn from the transition after the last `act`: `reward`, `next_obs`, `terminated`,
    /// `truncated` (truncation bootstraps, termination does not). Returns the next explored
    /// action (an `act` on `next_obs`) unless the episode ended, else `None`; `td_error` holds
    /// the TD error afterwards.
    fn observe<'py>(
        &mut self,
        py: Python<'py>,
        reward: f64,
        next_obs: ArrayIn<'py>,
        terminated: bool,
        truncated: bool,
    ) -> Result<Option<Bound<'py, PyArray1<f64>>>> {
        let o = vec1(&next_obs, "next_obs")?;
        self.inner.learn(reward, &o, terminated)?;
        if terminated || truncated {
            return Ok(None);
        }
        let a = self.inner.act(&o)?;
        Ok(Some(PyArray1::from_slice(py, a)))
    }

    /// Learn from the transition after the last `act` and return the TD error.
    fn learn_step(&mut self, reward: f64, next_obs: ArrayIn<'_>, terminated: bool) -> Result<f64> {
        let o = vec1(&next_obs, "next_obs")?;
        Ok(self.inner.learn(reward, &o, terminated)?.td_error)
    }

    /// Noise-free action(s), clipped: `obs` of shape `(n,)` gives `(m,)`, `(N, n)` gives `(N, m)`.
    fn predict<'py>(&mut self, py: Python<'py>, obs: ArrayIn<'py>) -> Result<Bound<'py, PyAny>> {
        let (shape, v) = take(&obs);
        let (n, m) = (self.inner.n_obs(), self.inner.n_actions());
        let rows = match shape[..] {
            [k] if k == n => None,
            [r, k] if k == n => Some(r),
            _ => {
                return Err(arg(format!(
                    "obs must have shape ({n},) or (N, {n}), got shape {}",
                    shape_str(&shape)
                )))
            }
        };
        let mut out = vec![0.0; rows.unwrap_or(1) * m];
        for (r, (o, a)) in v.chunks_exact(n).zip(out.chunks_exact_mut(m)).enumerate() {
            self.inner.predict(o, a).map_err(|e| match rows {
                Some(_) => arg(format!("obs[{r}]: {e}")),
                None => Error::Agent(e),
            })?;
        }
        match rows {
            None => Ok(array_out(py, &[m], out)?.into_any()),
            Some(r) => Ok(array_out(py, &[r, m], out)?.into_any()),
        }
    }

    /// The critic's value at `obs` (in scaled-reward units).
    fn value(&mut self, obs: ArrayIn<'_>) -> Result<f64> {
        let o = vec1(&obs, "obs")?;
        Ok(self.inner.value(&o)?)
    }

    /// Train on `env` with the library's episode loop. `callback(progress: dict)` is called
    /// after each episode; returning `False` stops. Returns a dict with `returns` (per
    /// episode), `steps` (in all), `eval_episodes`, `eval_means`, `best` and flags.
    #[pyo3(signature = (env, episodes, seed = None, callback = None, eval_every = 0, eval_seeds = None, keep_best = false, max_steps = None, obs_transform = None))]
    #[allow(clippy::too_many_arguments)]
    fn learn<'py>(
        &mut self,
        py: Python<'py>,
        env: Bound<'py, PyAny>,
        episodes: &Bound<'py, PyAny>,
        seed: Option<&Bound<'py, PyAny>>,
        callback: Option<Bound<'py, PyAny>>,
        eval_every: usize,
        eval_seeds: Option<&Bound<'py, PyAny>>,
        keep_best: bool,
        max_steps: Option<usize>,
        obs_transform: Option<Bound<'py, PyAny>>,
    ) -> Result<Bound<'py, PyDict>> {
        let episodes = crate::convert::count(episodes, "total_episodes")?;
        if episodes == 0 {
            return Err(arg("total_episodes must be >= 1, got 0"));
        }
        if max_steps == Some(0) {
            return Err(arg("max_steps must be >= 1, got 0"));
        }
        let opts = LearnOptions {
            episodes,
            seed: seed.map(crate::convert::seed).transpose()?,
            eval_every,
            eval_seeds: match eval_seeds {
                Some(s) => seeds_from(s, "eval_seeds")?,
                None => LearnOptions::default().eval_seeds,
            },
            keep_best,
            max_steps,
        };
        let mut penv = self.env(env, obs_transform);
        let callback = callback.filter(|c| !c.is_none());
        let report = episode::learn(&mut self.inner, &mut penv, &opts, |p| {
            let Some(cb) = &callback else {
                return Ok(true);
            };
            let d = PyDict::new(py);
            d.set_item("episode", p.episode)?;
            d.set_item("return", p.stats.ret)?;
            d.set_item("steps", p.stats.steps)?;
            d.set_item("terminated", p.stats.terminated)?;
            d.set_item("eval_mean", p.eval_mean)?;
            let r = cb.call1((d,))?;
            // SB3's convention: only an explicit False stops.
            Ok(!r.is_instance_of::<pyo3::types::PyBool>() || r.is_truthy()?)
        })
        .map_err(run_err)?;
        let d = PyDict::new(py);
        let n = report.returns.len();
        d.set_item("returns", array_out(py, &[n], report.returns)?)?;
        d.set_item("steps", report.steps)?;
        let (xs, ys): (Vec<f64>, Vec<f64>) =
            report.evals.iter().map(|&(e, m)| (e as f64, m)).unzip();
        let k = xs.len();
        d.set_item("eval_episodes", array_out(py, &[k], xs)?)?;
        d.set_item("eval_means", array_out(py, &[k], ys)?)?;
        d.set_item("best", report.best)?;
        d.set_item("restored_best", report.restored_best)?;
        d.set_item("stopped", report.stopped)?;
        Ok(d)
    }

    /// Noise-free returns on `env`, one episode per seed in `seeds`.
    #[pyo3(signature = (env, seeds, max_steps = None, obs_transform = None))]
    fn evaluate<'py>(
        &mut self,
        py: Python<'py>,
        env: Bound<'py, PyAny>,
        seeds: &Bound<'py, PyAny>,
        max_steps: Option<usize>,
        obs_transform: Option<Bound<'py, PyAny>>,
    ) -> Result<Bound<'py, PyArrayDyn<f64>>> {
        let seeds = seeds_from(seeds, "seeds")?;
        if seeds.is_empty() {
            return Err(arg("seeds must hold at least one seed"));
        }
        if max_steps == Some(0) {
            return Err(arg("max_steps must be >= 1, got 0"));
        }
        let mut penv = self.env(env, obs_transform);
        let mut out = Vec::with_capacity(seeds.len());
        for s in seeds {
            let e = episode::run_episode(&mut self.inner, &mut penv, s, Mode::Evaluate, max_steps)
                .map_err(run_err)?;
            out.push(e.ret);
        }
        let n = out.len();
        array_out(py, &[n], out)
    }

    /// The whole agent (spec, parameters, episode count, noise position) as JSON, every float
    /// exact; `Agent.from_json` reads it back.
    fn to_json(&self) -> Result<String> {
        serde_json::to_string(&self.inner.state()).map_err(|e| json("agent", e))
    }

    /// Read an agent written by `to_json`, checked as in the constructor.
    #[classmethod]
    fn from_json(_cls: &Bound<'_, PyType>, text: &str) -> Result<Self> {
        let state: AgentState = serde_json::from_str(text).map_err(|e| json("agent", e))?;
        Ok(Agent {
            inner: fuzzy_core::Agent::from_state(state)?,
        })
    }

    /// Pickle through the JSON form.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> Result<Bound<'py, PyTuple>> {
        let py = slf.py();
        let from_json = slf.get_type().getattr("from_json")?;
        let text = slf.borrow().to_json()?;
        let args = PyTuple::new(py, [text])?;
        Ok(PyTuple::new(py, [from_json, args.into_any()])?)
    }

    fn __repr__(&self) -> String {
        let s = self.inner.spec();
        format!(
            "Agent({}, n_obs={}, n_actions={}, n_mfs={}, episodes={})",
            s.algorithm,
            self.inner.n_obs(),
            self.inner.n_actions(),
            s.config.n_mfs,
            self.inner.episodes()
        )
    }
}
