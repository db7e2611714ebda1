//! `rgfacl._core.ChauffeurGame`, the binding of [`pe_sim::chauffeur`]: Isaacs' homicidal
//! chauffeur, one game (docs/suite.md). The Gymnasium environment
//! `rgfacl/HomicidalChauffeur-v0` (python/rgfacl/envs/chauffeur.py) is a thin class over it.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use pe_sim::chauffeur::{ChauffeurEvader, ChauffeurGame as Game, ChauffeurPursuer};
use pe_sim::dynamics::CarState;

use crate::error::{arg, Result};

/// One homicidal-chauffeur game: the car at `pursuer` `(x, y, theta)`, the evader at `evader`
/// `(x, y)`; `config` a dict of `pursuer_speed`, `turn_radius`, `evader_speed`,
/// `capture_radius`, `dt`, `max_steps` (the rest the defaults of `docs/suite.md`).
#[pyclass(module = "rgfacl._core")]
pub struct ChauffeurGame {
    inner: Game,
}

fn car(p: (f64, f64, f64)) -> CarState {
    CarState::new(p.0, p.1, p.2)
}

#[pymethods]
impl ChauffeurGame {
    #[new]
    #[pyo3(signature = (pursuer = (0.0, 0.0, 0.0), evader = (2.0, 0.0), config = None))]
    fn new(
        pursuer: (f64, f64, f64),
        evader: (f64, f64),
        config: Option<&Bound<'_, PyAny>>,
    ) -> Result<Self> {
        let map = crate::suite_api::config_map(config)?;
        let cfg = pe_value::suite_api::chauffeur_config(&map).map_err(|e| arg(e.to_string()))?;
        let inner = Game::new(&cfg, car(pursuer), evader).map_err(|e| arg(e.to_string()))?;
        Ok(ChauffeurGame { inner })
    }

    /// Starts a new episode.
    fn reset(&mut self, pursuer: (f64, f64, f64), evader: (f64, f64)) -> Result<()> {
        self.inner
            .reset(car(pursuer), evader)
            .map_err(|e| arg(e.to_string()))
    }

    /// Starts a new episode with the car at the origin heading along x and the evader at
    /// `distance` (m) along world bearing `bearing` (rad), placed by rgfacl's own `sin_cos`.
    fn reset_polar(&mut self, distance: f64, bearing: f64) -> Result<()> {
        self.inner
            .reset_polar(distance, bearing)
            .map_err(|e| arg(e.to_string()))
    }

    /// One sample: the car's turn `u` (clamped to [-1, 1]) and the evader's world heading `phi`;
    /// returns `(captured, truncated, distance, reward_pursuer)`.
    fn step(&mut self, u: f64, phi: f64) -> Result<(bool, bool, f64, f64)> {
        let s = self.inner.step(u, phi).map_err(|e| arg(e.to_string()))?;
        Ok((s.captured, s.truncated, s.distance, s.reward_pursuer))
    }

    /// The reduced state: the evader in the car's frame `(x, y)`.
    fn observe(&self) -> (f64, f64) {
        let [x, y] = self.inner.observe();
        (x, y)
    }

    /// A fixed strategy's action: `"pure_pursuit"` gives the car's turn, `"radial"` and
    /// `"swerve"` the evader's world heading.
    fn strategy_action(&self, name: &str) -> Result<f64> {
        if let Ok(p) = name.parse::<ChauffeurPursuer>() {
            return Ok(p.turn(&self.inner));
        }
        let e: ChauffeurEvader = name.parse().map_err(|_| {
            arg(format!(
                "unknown strategy `{name}`; expected pure_pursuit, radial or swerve"
            ))
        })?;
        Ok(e.heading(&self.inner))
    }

    /// The optimal player's action from the value grid of `level` (`"ci"`, the default, or
    /// `0`; solved once per process, the GIL released): the car's turn for `side="pursuer"`,
    /// the evader's world heading for `side="evader"`.
    #[pyo3(signature = (side, level = None))]
    fn optimal_action(
        &self,
        py: Python<'_>,
        side: &str,
        level: Option<&Bound<'_, PyAny>>,
    ) -> Result<f64> {
        let level = match level {
            None => pe_value::GridLevel::Ci,
            Some(l) => crate::level::grid_level(Some(l))?,
        };
        let spec = pe_value::suite_api::chauffeur_spec(level).map_err(arg)?;
        let cfg = *self.inner.config();
        let value = py
            .detach(|| pe_value::suite_api::cached_chauffeur(&cfg, &spec))
            .map_err(|e| arg(e.to_string()))?;
        match side {
            "pursuer" => Ok(value.pursuer_turn(&self.inner)),
            "evader" => Ok(value.evader_heading(&self.inner)),
            other => Err(arg(format!(
                "side must be \"pursuer\" or \"evader\", got {other:?}"
            ))),
        }
    }

    /// The car's pose `(x, y, theta)`.
    #[getter]
    fn pursuer(&self) -> (f64, f64, f64) {
        let p = self.inner.pursuer();
        (p.x, p.y, p.theta)
    }
    /// The evader's position.
    #[getter]
    fn evader(&self) -> (f64, f64) {
        self.inner.evader()
    }
    /// Distance (m).
    #[getter]
    fn distance(&self) -> f64 {
        self.inner.distance()
    }
    /// Samples taken.
    #[getter]
    fn steps(&self) -> usize {
        self.inner.steps()
    }
    /// Time (s).
    #[getter]
    fn time(&self) -> f64 {
        self.inner.time()
    }
    /// Whether the distance is at most the capture radius.
    #[getter]
    fn captured(&self) -> bool {
        self.inner.is_captured()
    }
    /// The configuration as a dict.
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyDict>> {
        let c = self.inner.config();
        let d = PyDict::new(py);
        d.set_item("pursuer_speed", c.pursuer_speed)?;
        d.set_item("turn_radius", c.turn_radius)?;
        d.set_item("evader_speed", c.evader_speed)?;
        d.set_item("capture_radius", c.capture_radius)?;
        d.set_item("dt", c.dt)?;
        d.set_item("max_steps", c.max_steps)?;
        Ok(d)
    }
}
