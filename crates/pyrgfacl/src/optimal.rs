//! `rgfacl._core.game_value`, the binding of [`pe_value::api`]: the game's value of two
//! poses, from grids solved on first use and cached; and `rgfacl._core.OptimalPlayer`, the
//! binding of [`pe_value::OptimalPlayer`]: either side's optimal strategy.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyDict;

use pe_value::api::{check_domain, check_pose, value_grids, value_of};
use pe_value::store::default_dir;
use pe_value::GridLevel;

use crate::error::{arg, Result};

/// A level given as `0`, `1`, `2` or a string (`"ci"`); `None` is level 0.
pub fn grid_level(level: Option<&Bound<'_, PyAny>>) -> Result<GridLevel> {
    match level {
        None => Ok(GridLevel::default()),
        Some(l) => {
            crate::convert::reject_bool(l, "level")?;
            let name = if let Ok(i) = l.extract::<i64>() {
                i.to_string()
            } else if let Ok(s) = l.extract::<String>() {
                s
            } else {
                return Err(arg("level must be 0, 1, 2 or \"ci\""));
            };
            name.parse::<GridLevel>()
                .map_err(|e| arg(pe_value::OptimalError::from(e)))
        }
    }
}

/// Runs `work` (a grid solve) with the GIL released while this thread answers signals
/// ([`crate::experiment::detached`]): `work` gets a `cancelled()` to stop its solve by (return
/// `false` from the progress callback), and Ctrl-C raises `KeyboardInterrupt` within about
/// 0.1 s plus one 50 ms poll of the solver; the stopped solve writes nothing to the cache.
pub(crate) fn solving<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&(dyn Fn() -> bool + Sync)) -> T + Send,
{
    crate::experiment::detached(
        py,
        "",
        0,
        false,
        rgfacl_experiment::control::FolderMode::New,
        |control| work(&|| control.cancelled()),
    )
}

/// The progress of a grid solved on first use: one note on stderr when solving starts, then a
/// line every 50 sweeps; nothing when `quiet`.
pub fn first_use_note(quiet: bool, what: &str, level: GridLevel) -> impl FnMut(usize, f64) -> bool {
    let what = what.to_string();
    let mut last = 0usize;
    move |k, r| {
        // A long sweep repeats its count (the solver's polls): said once.
        if !quiet && k != last && (k == 1 || k >= last + 50) {
            if k == 1 {
                eprintln!(
                    "rgfacl: solving the {what}'s grid (level {level}) on first use: seconds at \
                     ci, about 2-3 minutes at level 0; it is cached for later runs"
                );
            }
            last = k;
            eprintln!("rgfacl: solving the {what}'s grid: sweep {k}, largest change {r:.2e} s");
        }
        true
    }
}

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

/// Three numbers from a Python sequence, or a `ValueError` naming `what`.
fn pose(what: &str, v: &Bound<'_, PyAny>) -> Result<pe_sim::dynamics::CarState> {
    let xs: Vec<f64> = v.extract().map_err(|_| {
        arg(format!(
            "{what} must be a sequence of three numbers (x, y, theta)"
        ))
    })?;
    check_pose(what, &xs).map_err(arg)
}

/// The game's value (s) of a pursuer and an evader pose, each `(x, y, theta)`: `math.inf`
/// where the evader escapes. `level` is `0`, `1`, `2` or `"ci"`; the grids are solved on first
/// use (minutes at level 0; progress on stderr unless `quiet`) and cached in `cache_dir`
/// (default as `rgfacl value`). With `details`, a dict as `rgfacl value --json` prints
/// instead. The GIL is released while it solves.
#[pyfunction]
#[pyo3(signature = (pursuer, evader, *, level = None, config = None, cache_dir = None, quiet = false, details = false))]
#[allow(clippy::too_many_arguments)]
pub fn game_value<'py>(
    py: Python<'py>,
    pursuer: &Bound<'py, PyAny>,
    evader: &Bound<'py, PyAny>,
    level: Option<&Bound<'py, PyAny>>,
    config: Option<PyRef<'py, crate::config::GameConfig>>,
    cache_dir: Option<PathBuf>,
    quiet: bool,
    details: bool,
) -> Result<Bound<'py, PyAny>> {
    let p = pose("pursuer", pursuer)?;
    let e = pose("evader", evader)?;
    let level = grid_level(level)?;
    let spec = level.spec();
    check_domain(&spec, &p, &e).map_err(arg)?;
    let cfg = crate::config::checked_game(config.as_deref())?;
    let dir = cache_dir.or_else(default_dir);
    let report = solving(py, |cancelled| {
        let mut last = 0usize;
        let grids = value_grids(&cfg, &spec, dir.as_deref(), &mut |what, k, r| {
            if !quiet && k != last && (k == 1 || k >= last + 50) {
                last = k;
                eprintln!("rgfacl: solving the {what}: sweep {k}, largest change {r:.2e} s");
            }
            !cancelled()
        })
        .map_err(|e| e.to_string())?;
        value_of(&grids, level, &p, &e).map_err(|e| e.to_string())
    })?
    .map_err(arg)?;
    if details {
        let d = PyDict::new(py);
        d.set_item("value", report.value)?;
        d.set_item("lower", report.lower)?;
        d.set_item("straight_chase_bound", report.straight_chase_bound)?;
        d.set_item("distance", report.distance)?;
        d.set_item("level", report.level.name())?;
        d.set_item("r_max", report.r_max)?;
        Ok(d.into_any())
    } else {
        Ok(pyo3::types::PyFloat::new(py, report.value.unwrap_or(f64::INFINITY)).into_any())
    }
}

/// The game's value (s) over a plane slice: the pursuer at `pursuer` (x, y, theta), the evader
/// heading `evader_heading` (rad) at every `(x, y)` of the grid `xs` x `ys`. Returns a float64
/// array of shape `(len(ys), len(xs))`: `inf` where the evader escapes, `nan` beyond the
/// grid's domain. Grids as in [`game_value`]; the GIL is released while it solves and reads.
#[pyfunction]
#[pyo3(signature = (xs, ys, *, pursuer = (0.0, 0.0, 0.0), evader_heading = 0.0, level = None,
                    config = None, cache_dir = None, quiet = false))]
#[allow(clippy::too_many_arguments)]
pub fn game_value_slice<'py>(
    py: Python<'py>,
    xs: Vec<f64>,
    ys: Vec<f64>,
    pursuer: (f64, f64, f64),
    evader_heading: f64,
    level: Option<&Bound<'py, PyAny>>,
    config: Option<PyRef<'py, crate::config::GameConfig>>,
    cache_dir: Option<PathBuf>,
    quiet: bool,
) -> Result<Bound<'py, PyAny>> {
    const MAX_POINTS: usize = 4_000_000;
    if xs.is_empty() || ys.is_empty() || xs.len().saturating_mul(ys.len()) > MAX_POINTS {
        return Err(arg(format!(
            "xs and ys must be non-empty with at most {MAX_POINTS} points in all, found {} x {}",
            xs.len(),
            ys.len()
        )));
    }
    let p = check_pose("pursuer", &[pursuer.0, pursuer.1, pursuer.2]).map_err(arg)?;
    for &x in xs.iter().chain(&ys) {
        check_pose("a slice point", &[x, 0.0, evader_heading]).map_err(arg)?;
    }
    let spec = grid_level(level)?.spec();
    let cfg = crate::config::checked_game(config.as_deref())?;
    let dir = cache_dir.or_else(default_dir);
    let values = solving(py, |cancelled| -> std::result::Result<Vec<f64>, String> {
        let mut last = 0usize;
        let grids = value_grids(&cfg, &spec, dir.as_deref(), &mut |what, k, r| {
            if !quiet && k != last && (k == 1 || k % 50 == 0) {
                last = k;
                eprintln!("rgfacl: solving the {what}: sweep {k}, largest change {r:.2e} s");
            }
            !cancelled()
        })
        .map_err(|e| e.to_string())?;
        let mut out = Vec::with_capacity(xs.len() * ys.len());
        for &y in &ys {
            for &x in &xs {
                let e = pe_sim::dynamics::CarState::new(x, y, evader_heading);
                out.push(if check_domain(&spec, &p, &e).is_ok() {
                    grids[0].value(&p, &e)
                } else {
                    f64::NAN
                });
            }
        }
        Ok(out)
    })?
    .map_err(arg)?;
    Ok(crate::convert::array_out(py, &[ys.len(), xs.len()], values)?.into_any())
}
