//! `rgfacl._core.play`, the binding of [`rgfacl_experiment::PlayRequest`] and
//! [`rgfacl_experiment::run_play`]: one noise-free game between strategies or learned actors,
//! with its recorded path as numpy arrays.

use pe_sim::play::PathRow;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rgfacl_experiment::policy::Policy;
use rgfacl_experiment::{run_play, GameRun, PlayRequest, Player, Solving};

use crate::config::GameConfig;
use crate::control::first_use_note;
use crate::convert::json_dict;
use crate::convert::{array_out, count};
use crate::error::arg;
use crate::error::{Error, Result};
use crate::fis::Fis;
use crate::level::grid_level;
use crate::paper::paper_game;
use crate::run_config::RunConfig;
use pe_sim::game::Side;
use rgfacl_experiment::strategy_name::StrategyName;

/// Where an `optimal` policy's grid comes from.
/// A side of `play`: a strategy name (`str`), an `OptimalPlayer` of that side, or a `Fis`.
fn player(who: &str, obj: &Bound<'_, PyAny>) -> Result<Player> {
    if let Ok(fis) = obj.cast::<Fis>() {
        return Ok(Player::Given(Policy::Learned(fis.borrow().inner.clone())));
    }
    let side: Side = who.parse().map_err(arg)?;
    if let Ok(o) = obj.cast::<crate::player::OptimalPlayer>() {
        o.get().check_side(side, who)?;
        return Ok(Player::Given(Policy::Optimal(o.get().inner.clone())));
    }
    match obj.extract::<String>() {
        Ok(name) => Ok(Player::Named(name.parse::<StrategyName>().map_err(arg)?)),
        Err(_) => Err(Error::Py(PyTypeError::new_err(format!(
            "{who} must be a strategy name (str), an OptimalPlayer or a Fis, got {}",
            obj.get_type().name()?
        )))),
    }
}

/// One note per grid solved on first use, each side's own; nothing when `quiet`.
fn solve_notes(quiet: bool) -> impl FnMut(Solving, usize, f64) -> bool {
    type Note = Box<dyn FnMut(usize, f64) -> bool + Send>;
    let mut current: Option<(Side, Note)> = None;
    move |s: Solving, k, r| match &mut current {
        Some((side, note)) if *side == s.side => note(k, r),
        _ => {
            let mut note: Note = Box::new(first_use_note(
                quiet,
                &format!("optimal {}", s.side),
                s.level,
            ));
            let go = note(k, r);
            current = Some((s.side, note));
            go
        }
    }
}

type Column = fn(&PathRow) -> f64;

/// A recorded path as a dict of float64 arrays `t, x_p, y_p, theta_p, x_e, y_e, theta_e, d`,
/// one entry per row (the CSV columns of `rgfacl play --path`).
pub fn path_dict<'py>(py: Python<'py>, path: &[PathRow]) -> Result<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let columns: [(&str, Column); 8] = [
        ("t", |p| p.t),
        ("x_p", |p| p.x_p),
        ("y_p", |p| p.y_p),
        ("theta_p", |p| p.theta_p),
        ("x_e", |p| p.x_e),
        ("y_e", |p| p.y_e),
        ("theta_e", |p| p.theta_e),
        ("d", |p| p.d),
    ];
    for (name, get) in columns {
        d.set_item(
            name,
            array_out(py, &[path.len()], path.iter().map(get).collect())?,
        )?;
    }
    Ok(d)
}

/// `rgfacl play`: one noise-free game, the GIL released while it runs. Every argument left
/// `None` takes the library's default ([`PlayRequest`]). `pursuer` and `evader` are strategy
/// names (`optimal` included), `OptimalPlayer`s or `Fis` actors; `config` is a `RunConfig` (its
/// `game` section is played, its `[evader]` names the default evader) or a `GameConfig`.
/// `optimal_level` (default: the config's `evader.optimal_level`, `0`) and `cache_dir` (default
/// as `rgfacl value`) say where an `optimal` side's grid comes from. Returns `play --json`'s
/// keys, then `path`.
#[pyfunction]
#[pyo3(signature = (game = None, pursuer = None, evader = None, evader_start = None, steps = None,
                    config = None, record_path = true, optimal_level = None, cache_dir = None,
                    quiet = false))]
#[allow(clippy::too_many_arguments)]
pub fn play<'py>(
    py: Python<'py>,
    game: Option<&Bound<'py, PyAny>>,
    pursuer: Option<&Bound<'py, PyAny>>,
    evader: Option<&Bound<'py, PyAny>>,
    evader_start: Option<(f64, f64)>,
    steps: Option<&Bound<'py, PyAny>>,
    config: Option<&Bound<'py, PyAny>>,
    record_path: bool,
    optimal_level: Option<&Bound<'py, PyAny>>,
    cache_dir: Option<std::path::PathBuf>,
    quiet: bool,
) -> Result<Bound<'py, PyDict>> {
    let mut run_config = rgfacl_experiment::run_config::RunConfig::default();
    if let Some(c) = config {
        if let Ok(rc) = c.cast::<RunConfig>() {
            run_config = rc.get().inner.clone();
        } else if let Ok(gc) = c.cast::<GameConfig>() {
            run_config.game = gc.get().inner.clone();
        } else {
            return Err(Error::Py(PyTypeError::new_err(format!(
                "config must be a RunConfig or a GameConfig, got {}",
                c.get_type().name()?
            ))));
        }
    }
    let req = PlayRequest {
        game: game.map(paper_game).transpose()?,
        pursuer: pursuer.map(|p| player("pursuer", p)).transpose()?,
        evader: evader.map(|e| player("evader", e)).transpose()?,
        run: GameRun {
            evader_start,
            steps: steps.map(|s| count(s, "steps")).transpose()?,
            config: run_config,
            optimal_level: optimal_level.map(|l| grid_level(Some(l))).transpose()?,
            cache_dir,
            record_path,
        },
    };
    // An optimal player's grid is solved here on first use, the GIL released; Ctrl-C raises
    // KeyboardInterrupt (nothing is cached).
    let plan = crate::control::solving(py, |cancelled| {
        let mut note = solve_notes(quiet);
        req.resolve_with(&mut |s, k, r| note(s, k, r) && !cancelled())
    })??;
    let report = py.detach(|| run_play(&plan));
    let d = json_dict(py, serde_json::to_string(&report))?;
    d.set_item("path", path_dict(py, &report.result.path)?)?;
    Ok(d)
}
