//! `rgfacl._core.Strategy`, the binding of [`pe_sim::strategy::Strategy`]: the fixed strategies
//! of Eqs. 28-32, named as on the command line (`classical`, `simple`, `intelligent`).

use pe_sim::strategy::Strategy as RStrategy;
use pyo3::prelude::*;

use crate::error::{arg, Result};
use crate::game::{parse_side, Game};

/// The strategy called `name` ([`RStrategy`]'s `FromStr`).
pub fn parse_strategy(name: &str) -> Result<RStrategy> {
    name.parse().map_err(arg)
}

/// A fixed steering strategy: `classical` (Eqs. 28-29, either robot), `simple` (Eq. 30, evader)
/// or `intelligent` (Eqs. 30-32, evader).
#[pyclass(module = "rgfacl._core", name = "Strategy", eq, frozen)]
#[derive(Clone, Copy, PartialEq)]
pub struct Strategy {
    pub inner: RStrategy,
}

#[pymethods]
impl Strategy {
    #[new]
    fn py_new(name: &str) -> Result<Self> {
        Ok(Strategy {
            inner: parse_strategy(name)?,
        })
    }

    /// The strategy's name.
    #[getter]
    fn name(&self) -> &'static str {
        self.inner.name()
    }

    /// Whether this strategy is defined for `side` (`"pursuer"` or `"evader"`).
    fn supports(&self, side: &str) -> Result<bool> {
        Ok(self.inner.supports(parse_side(side)?))
    }

    /// The steering angle (rad) this strategy chooses for `side` in the current state of `game`,
    /// clamped to that robot's limit.
    fn steer(&self, game: &Game, side: &str) -> Result<f64> {
        Ok(self.inner.steer(&game.inner, parse_side(side)?))
    }

    /// Pickle (and `copy.deepcopy`) as `Strategy(name)`.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, pyo3::types::PyType>, (&'static str,))> {
        Ok((slf.get_type(), (slf.get().inner.name(),)))
    }

    fn __repr__(&self) -> String {
        format!("Strategy({:?})", self.inner.name())
    }
}
