//! `rgfacl._core.TerritoryGame`, the binding of [`pe_sim::territory`]: guarding a territory,
//! one game (docs/suite.md), with the closed-form optimal players of `pe_value::territory`.
//! The Gymnasium environment `rgfacl/GuardingTerritory-v0` (python/rgfacl/envs/territory.py)
//! is a thin class over it.

use pyo3::prelude::*;

use pe_sim::territory::{Defender, Invader, TerritoryGame as Game};
use pe_value::territory::{optimal_defender, optimal_invader, solve_territory};

use crate::error::{arg, Result};

/// One game: the defender at `defender`, the invader at `invader` (both `(x, y)`); `config` a
/// dict of `defender_speed`, `invader_speed`, `capture_radius`, `territory` (a pair),
/// `territory_radius`, `dt`, `max_steps`.
#[pyclass(module = "rgfacl._core")]
pub struct TerritoryGame {
    inner: Game,
}

#[pymethods]
impl TerritoryGame {
    #[new]
    #[pyo3(signature = (defender = (1.0, 0.0), invader = (4.0, 0.0), config = None))]
    fn new(
        defender: (f64, f64),
        invader: (f64, f64),
        config: Option<&Bound<'_, PyAny>>,
    ) -> Result<Self> {
        let map = crate::suite_api::config_map(config)?;
        let cfg = pe_value::suite_api::territory_config(&map).map_err(|e| arg(e.to_string()))?;
        let inner = Game::new(&cfg, defender, invader).map_err(|e| arg(e.to_string()))?;
        Ok(TerritoryGame { inner })
    }

    /// Starts a new episode.
    fn reset(&mut self, defender: (f64, f64), invader: (f64, f64)) -> Result<()> {
        self.inner
            .reset(defender, invader)
            .map_err(|e| arg(e.to_string()))
    }

    /// Starts a new episode with each player at `(radius, bearing)` (m, rad) about the
    /// territory's centre, placed by rgfacl's own `sin_cos`.
    fn reset_polar(&mut self, defender: (f64, f64), invader: (f64, f64)) -> Result<()> {
        self.inner
            .reset_polar(defender, invader)
            .map_err(|e| arg(e.to_string()))
    }

    /// One sample with both headings (rad); returns `(captured, reached, truncated, payoff,
    /// reward_invader)`.
    fn step(&mut self, phi_d: f64, phi_i: f64) -> Result<(bool, bool, bool, f64, f64)> {
        let s = self
            .inner
            .step(phi_d, phi_i)
            .map_err(|e| arg(e.to_string()))?;
        Ok((
            s.captured,
            s.reached,
            s.truncated,
            s.payoff,
            s.reward_invader,
        ))
    }

    /// `(x_d, y_d, x_i, y_i)` about the territory's centre.
    fn observe(&self) -> (f64, f64, f64, f64) {
        let [a, b, c, d] = self.inner.observe();
        (a, b, c, d)
    }

    /// A player's heading (rad): `"optimal_defender"`, `"optimal_invader"`, or a fixed
    /// strategy: `"pure_pursuit"`, `"guard"` (the defender), `"straight"`, `"flank"` (the
    /// invader).
    fn strategy_action(&self, name: &str) -> Result<f64> {
        match name {
            "optimal_defender" => return Ok(optimal_defender(&self.inner)),
            "optimal_invader" => return Ok(optimal_invader(&self.inner)),
            _ => {}
        }
        if let Ok(d) = name.parse::<Defender>() {
            return Ok(d.heading(&self.inner));
        }
        let i: Invader = name.parse().map_err(|_| {
            arg(format!(
                "unknown strategy `{name}`; expected optimal_defender, optimal_invader, \
                 pure_pursuit, guard, straight or flank"
            ))
        })?;
        Ok(i.heading(&self.inner))
    }

    /// The closed-form value of the current state (m).
    fn value(&self) -> Result<f64> {
        solve_territory(
            self.inner.config(),
            self.inner.defender(),
            self.inner.invader(),
        )
        .map(|s| s.value)
        .map_err(|e| arg(e.to_string()))
    }

    /// The invader's distance to the territory now (m).
    #[getter]
    fn payoff(&self) -> f64 {
        self.inner.payoff()
    }
    /// Samples taken.
    #[getter]
    fn steps(&self) -> usize {
        self.inner.steps()
    }
    /// The capture radius (m).
    #[getter]
    fn capture_radius(&self) -> f64 {
        self.inner.config().capture_radius
    }
    /// The territory's centre.
    #[getter]
    fn territory(&self) -> (f64, f64) {
        self.inner.config().territory
    }
}
