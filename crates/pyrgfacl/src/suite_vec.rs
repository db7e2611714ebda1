//! `rgfacl._core.ChauffeurVecGame` and `rgfacl._core.TerritoryVecGame`, the bindings of
//! [`pe_sim::suite_vec::SuiteBatch`] over the homicidal chauffeur and guarding a territory:
//! `num_envs` games against one opponent (computed in Rust), per-game seeds and next-step
//! autoreset, stepped in one call with the GIL released. `rgfacl.envs.HomicidalChauffeurVectorEnv`
//! and `rgfacl.envs.GuardingTerritoryVectorEnv` are the Gymnasium vector environments over them.
//!
//! Arrays out are fresh numpy arrays.

use std::sync::Arc;

use numpy::{PyArray1, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use pe_sim::chauffeur::{ChauffeurEvader, ChauffeurGame, ChauffeurPursuer};
use pe_sim::suite_vec::{
    ChauffeurEpisode, Episode, Opponent, SuiteBatch, SuiteOut, SuiteVecError, TerritoryEpisode,
};
use pe_sim::territory::{Defender, Invader, TerritoryGame};
use pe_value::territory::{optimal_defender, optimal_invader, solve_territory};

use crate::convert::{array_out, count, shape_str, ArrayIn};
use crate::error::{arg, Result};
use crate::vec_game::seed_arg;

fn err(e: SuiteVecError) -> crate::error::Error {
    arg(e.to_string())
}

/// `seeds` (one per game, each `None` or a whole number) as the batch takes them.
fn seed_list(seeds: Option<Vec<Option<Bound<'_, PyAny>>>>) -> Result<Option<Vec<Option<u128>>>> {
    seeds
        .map(|s| {
            s.iter()
                .enumerate()
                .map(|(i, v)| v.as_ref().map(|v| seed_arg(v, i)).transpose())
                .collect::<Result<Vec<_>>>()
        })
        .transpose()
}

/// `actions` of shape `(n,)` or `(n, 1)` as a vector.
fn action_list(actions: ArrayIn<'_>, n: usize) -> Result<Vec<f64>> {
    let ok = matches!(actions.shape(), [m] | [m, 1] if *m == n);
    if !ok {
        return Err(arg(format!(
            "actions must have shape ({n},) or ({n}, 1), got shape {}",
            shape_str(actions.shape())
        )));
    }
    Ok(match actions.as_slice() {
        Ok(s) => s.to_vec(),
        Err(_) => actions.as_array().iter().copied().collect(),
    })
}

fn observe<'py, E: Episode>(py: Python<'py>, b: &SuiteBatch<E>) -> Result<Bound<'py, PyAny>> {
    let n = b.len();
    let mut obs = vec![0.0; E::OBS * n];
    b.observe_into(&mut obs);
    Ok(array_out(py, &[n, E::OBS], obs)?.into_any())
}

fn infos<E: Episode>(b: &SuiteBatch<E>) -> Vec<f64> {
    (0..b.len()).map(|i| b.episode(i).info()).collect()
}

/// Steps `b` with the GIL released; returns `(obs, reward, terminated, truncated, info,
/// reset)` and leaves the results in `out`.
fn step_batch<'py, E: Episode + Sync>(
    py: Python<'py>,
    b: &mut SuiteBatch<E>,
    out: &mut SuiteOut,
    actions: ArrayIn<'py>,
) -> Result<Vec<Bound<'py, PyAny>>>
where
    E::Game: Sync,
{
    let n = b.len();
    let u = action_list(actions, n)?;
    py.detach(|| b.step(&u, out)).map_err(err)?;
    Ok(vec![
        array_out(py, &[n, E::OBS], out.obs.clone())?.into_any(),
        PyArray1::from_slice(py, &out.reward).into_any(),
        PyArray1::from_slice(py, &out.terminated).into_any(),
        PyArray1::from_slice(py, &out.truncated).into_any(),
        PyArray1::from_slice(py, &out.info).into_any(),
        PyArray1::from_slice(py, &out.reset).into_any(),
    ])
}

fn role_error(role: &str, allowed: &[&str]) -> crate::error::Error {
    arg(format!(
        "role must be '{}' or '{}', got {role:?}",
        allowed[0], allowed[1]
    ))
}

fn opponent_error(role: &str, allowed: &[&str], got: &str) -> crate::error::Error {
    let list = allowed
        .iter()
        .map(|a| format!("'{a}'"))
        .collect::<Vec<_>>()
        .join(", ");
    arg(format!(
        "opponent for role '{role}' must be one of ({list}), got '{got}'"
    ))
}

/// `num_envs` homicidal-chauffeur games: the agent plays `role` (`"pursuer"`, the car, or
/// `"evader"`), the other side `opponent` (`"radial"`, `"swerve"` or `"optimal"` against the
/// car; `"pure_pursuit"` or `"optimal"` against the evader; `"optimal"` plays on the value grid
/// of `level`, `"ci"` or `0`, solved on first use). Each reset puts the car at the origin
/// heading along x and the evader at a distance uniform in `start_distance` and a bearing
/// uniform on the circle, drawn from the game's own numpy-compatible stream.
#[pyclass(module = "rgfacl._core", name = "ChauffeurVecGame")]
pub struct ChauffeurVecGame {
    inner: SuiteBatch<ChauffeurEpisode>,
    out: SuiteOut,
    role: &'static str,
    opponent: String,
}

#[pymethods]
impl ChauffeurVecGame {
    #[new]
    #[pyo3(signature = (num_envs, role = "pursuer", opponent = None, config = None,
                        start_distance = (1.0, 3.0), level = None))]
    fn py_new(
        py: Python<'_>,
        num_envs: &Bound<'_, PyAny>,
        role: &str,
        opponent: Option<&str>,
        config: Option<&Bound<'_, PyAny>>,
        start_distance: (f64, f64),
        level: Option<&Bound<'_, PyAny>>,
    ) -> Result<Self> {
        let n = count(num_envs, "num_envs")?;
        let (role, allowed): (&'static str, &[&str]) = match role {
            "pursuer" => ("pursuer", &["radial", "swerve", "optimal"]),
            "evader" => ("evader", &["pure_pursuit", "optimal"]),
            _ => return Err(role_error(role, &["pursuer", "evader"])),
        };
        let opponent = opponent.unwrap_or(allowed[0]);
        if !allowed.contains(&opponent) {
            return Err(opponent_error(role, allowed, opponent));
        }
        let map = crate::suite_api::config_map(config)?;
        let cfg = pe_value::suite_api::chauffeur_config(&map).map_err(|e| arg(e.to_string()))?;
        let (lo, hi) = start_distance;
        if !(lo.is_finite() && hi.is_finite() && 0.0 < lo && lo <= hi) {
            return Err(arg(format!(
                "start_distance must be 0 < low <= high, got ({lo}, {hi})"
            )));
        }
        if lo <= cfg.capture_radius {
            return Err(arg("start_distance must start beyond the capture radius"));
        }
        let pursuer = role == "pursuer";
        let opp: Opponent<ChauffeurGame> = match opponent {
            "optimal" => {
                let level = match level {
                    None => pe_value::GridLevel::Ci,
                    Some(l) => crate::level::grid_level(Some(l))?,
                };
                let spec = pe_value::suite_api::chauffeur_spec(level).map_err(arg)?;
                let value = py
                    .detach(|| pe_value::suite_api::cached_chauffeur(&cfg, &spec))
                    .map_err(|e| arg(e.to_string()))?;
                if pursuer {
                    Arc::new(move |g: &ChauffeurGame| value.evader_heading(g))
                } else {
                    Arc::new(move |g: &ChauffeurGame| value.pursuer_turn(g))
                }
            }
            "pure_pursuit" => Arc::new(|g: &ChauffeurGame| ChauffeurPursuer::PurePursuit.turn(g)),
            name => {
                let e: ChauffeurEvader = name
                    .parse()
                    .map_err(|e: pe_sim::chauffeur::ChauffeurError| arg(e.to_string()))?;
                Arc::new(move |g: &ChauffeurGame| e.heading(g))
            }
        };
        let game = ChauffeurGame::from_relative(&cfg, 2.0, 0.0).map_err(|e| arg(e.to_string()))?;
        let episode = ChauffeurEpisode {
            game,
            pursuer,
            start_distance,
        };
        Ok(Self {
            inner: SuiteBatch::new(episode, n, opp).map_err(err)?,
            out: SuiteOut::default(),
            role,
            opponent: opponent.to_string(),
        })
    }

    /// The number of games.
    #[getter]
    fn num_envs(&self) -> usize {
        self.inner.len()
    }
    /// The agent's side.
    #[getter]
    fn role(&self) -> &'static str {
        self.role
    }
    /// The opponent's strategy.
    #[getter]
    fn opponent(&self) -> String {
        self.opponent.clone()
    }
    /// The configuration as a dict.
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyDict>> {
        let c = self.inner.episode(0).game.config();
        let d = PyDict::new(py);
        d.set_item("pursuer_speed", c.pursuer_speed)?;
        d.set_item("turn_radius", c.turn_radius)?;
        d.set_item("evader_speed", c.evader_speed)?;
        d.set_item("capture_radius", c.capture_radius)?;
        d.set_item("dt", c.dt)?;
        d.set_item("max_steps", c.max_steps)?;
        Ok(d)
    }

    /// Reset the games selected by `mask` (`num_envs` bools; all if `None`), game `i` first
    /// reseeded with `seeds[i]` unless that is `None`. Returns `(obs, distance)`: the
    /// observations `(num_envs, 2)` and distances `(num_envs,)` of every game.
    #[pyo3(signature = (seeds = None, mask = None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seeds: Option<Vec<Option<Bound<'py, PyAny>>>>,
        mask: Option<Vec<bool>>,
    ) -> Result<Bound<'py, PyTuple>> {
        let seeds = seed_list(seeds)?;
        self.inner
            .reset(seeds.as_deref(), mask.as_deref())
            .map_err(err)?;
        let items = [
            observe(py, &self.inner)?,
            PyArray1::from_vec(py, infos(&self.inner)).into_any(),
        ];
        Ok(PyTuple::new(py, items)?)
    }

    /// One step of every game with the agent's `actions` (shape `(num_envs,)` or
    /// `(num_envs, 1)`, finite); games whose episode ended at the last step are reset instead.
    /// Returns `(obs, reward, terminated, truncated, distance, reset)`.
    fn step<'py>(&mut self, py: Python<'py>, actions: ArrayIn<'py>) -> Result<Bound<'py, PyTuple>> {
        let items = step_batch(py, &mut self.inner, &mut self.out, actions)?;
        Ok(PyTuple::new(py, items)?)
    }

    /// The agent's current observations, shape `(num_envs, 2)`.
    fn observe<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyAny>> {
        observe(py, &self.inner)
    }

    fn __repr__(&self) -> String {
        format!(
            "ChauffeurVecGame(num_envs={}, role={:?}, opponent={:?})",
            self.inner.len(),
            self.role,
            self.opponent
        )
    }
}

/// `num_envs` games of guarding a territory: the agent plays `role` (`"defender"` or
/// `"invader"`), the other side `opponent` (`"optimal_invader"`, `"straight"` or `"flank"`
/// against the defender; `"optimal_defender"`, `"pure_pursuit"` or `"guard"` against the
/// invader). Each reset puts the invader 3-5 m from the territory's centre and the defender
/// 1-3 m, bearings uniform, drawn from the game's own numpy-compatible stream.
#[pyclass(module = "rgfacl._core", name = "TerritoryVecGame")]
pub struct TerritoryVecGame {
    inner: SuiteBatch<TerritoryEpisode>,
    out: SuiteOut,
    role: &'static str,
    opponent: String,
}

impl TerritoryVecGame {
    /// The closed-form value of game `i` now.
    fn value(&self, i: usize) -> Result<f64> {
        let g = &self.inner.episode(i).game;
        solve_territory(g.config(), g.defender(), g.invader())
            .map(|s| s.value)
            .map_err(|e| arg(e.to_string()))
    }

    /// The values of the games selected by `mask`, NaN for the others.
    fn values<'py>(&self, py: Python<'py>, mask: &[bool]) -> Result<Bound<'py, PyAny>> {
        let v = mask
            .iter()
            .enumerate()
            .map(|(i, &m)| if m { self.value(i) } else { Ok(f64::NAN) })
            .collect::<Result<Vec<_>>>()?;
        Ok(PyArray1::from_vec(py, v).into_any())
    }
}

#[pymethods]
impl TerritoryVecGame {
    #[new]
    #[pyo3(signature = (num_envs, role = "defender", opponent = None, config = None))]
    fn py_new(
        num_envs: &Bound<'_, PyAny>,
        role: &str,
        opponent: Option<&str>,
        config: Option<&Bound<'_, PyAny>>,
    ) -> Result<Self> {
        let n = count(num_envs, "num_envs")?;
        let (role, allowed): (&'static str, &[&str]) = match role {
            "defender" => ("defender", &["optimal_invader", "straight", "flank"]),
            "invader" => ("invader", &["optimal_defender", "pure_pursuit", "guard"]),
            _ => return Err(role_error(role, &["defender", "invader"])),
        };
        let opponent = opponent.unwrap_or(allowed[0]);
        if !allowed.contains(&opponent) {
            return Err(opponent_error(role, allowed, opponent));
        }
        let map = crate::suite_api::config_map(config)?;
        let cfg = pe_value::suite_api::territory_config(&map).map_err(|e| arg(e.to_string()))?;
        let opp: Opponent<TerritoryGame> = match opponent {
            "optimal_invader" => Arc::new(optimal_invader),
            "optimal_defender" => Arc::new(optimal_defender),
            name => {
                if let Ok(d) = name.parse::<Defender>() {
                    Arc::new(move |g: &TerritoryGame| d.heading(g))
                } else {
                    let i: Invader = name
                        .parse()
                        .map_err(|e: pe_sim::territory::TerritoryError| arg(e.to_string()))?;
                    Arc::new(move |g: &TerritoryGame| i.heading(g))
                }
            }
        };
        let game =
            TerritoryGame::new(&cfg, (1.0, 0.0), (4.0, 0.0)).map_err(|e| arg(e.to_string()))?;
        let episode = TerritoryEpisode {
            game,
            defender: role == "defender",
        };
        Ok(Self {
            inner: SuiteBatch::new(episode, n, opp).map_err(err)?,
            out: SuiteOut::default(),
            role,
            opponent: opponent.to_string(),
        })
    }

    /// The number of games.
    #[getter]
    fn num_envs(&self) -> usize {
        self.inner.len()
    }
    /// The agent's side.
    #[getter]
    fn role(&self) -> &'static str {
        self.role
    }
    /// The opponent's strategy.
    #[getter]
    fn opponent(&self) -> String {
        self.opponent.clone()
    }
    /// The capture radius (m).
    #[getter]
    fn capture_radius(&self) -> f64 {
        self.inner.episode(0).game.config().capture_radius
    }
    /// The territory's centre.
    #[getter]
    fn territory(&self) -> (f64, f64) {
        self.inner.episode(0).game.config().territory
    }

    /// Reset the games selected by `mask` (`num_envs` bools; all if `None`), game `i` first
    /// reseeded with `seeds[i]` unless that is `None`. Returns `(obs, payoff, value)`: the
    /// observations `(num_envs, 4)` and payoffs `(num_envs,)` of every game, and the
    /// closed-form values `(num_envs,)` of the games reset (NaN for the others).
    #[pyo3(signature = (seeds = None, mask = None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seeds: Option<Vec<Option<Bound<'py, PyAny>>>>,
        mask: Option<Vec<bool>>,
    ) -> Result<Bound<'py, PyTuple>> {
        let seeds = seed_list(seeds)?;
        self.inner
            .reset(seeds.as_deref(), mask.as_deref())
            .map_err(err)?;
        let chosen = mask.unwrap_or_else(|| vec![true; self.inner.len()]);
        let items = [
            observe(py, &self.inner)?,
            PyArray1::from_vec(py, infos(&self.inner)).into_any(),
            self.values(py, &chosen)?,
        ];
        Ok(PyTuple::new(py, items)?)
    }

    /// One step of every game with the agent's headings `actions` (shape `(num_envs,)` or
    /// `(num_envs, 1)`, finite, within +-1e6 rad); games whose episode ended at the last step
    /// are reset instead. Returns `(obs, reward, terminated, truncated, payoff, reset, value)`:
    /// `value` is `None` if no game was reset, else the closed-form values of the games reset
    /// (NaN for the others).
    fn step<'py>(&mut self, py: Python<'py>, actions: ArrayIn<'py>) -> Result<Bound<'py, PyTuple>> {
        let mut items = step_batch(py, &mut self.inner, &mut self.out, actions)?;
        let reset = self.out.reset.clone();
        items.push(if reset.iter().any(|&r| r) {
            self.values(py, &reset)?
        } else {
            py.None().into_bound(py)
        });
        Ok(PyTuple::new(py, items)?)
    }

    /// The agent's current observations, shape `(num_envs, 4)`.
    fn observe<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyAny>> {
        observe(py, &self.inner)
    }

    fn __repr__(&self) -> String {
        format!(
            "TerritoryVecGame(num_envs={}, role={:?}, opponent={:?})",
            self.inner.len(),
            self.role,
            self.opponent
        )
    }
}
