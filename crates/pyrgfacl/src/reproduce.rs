//! `rgfacl._core.reproduce`, the binding of [`rgfacl_experiment::reproduce`]
//! ([`rgfacl_experiment::ReproduceRequest`], [`rgfacl_experiment::run_reproduce`]): the
//! binary's `rgfacl reproduce`, with the GIL released while it runs; the dict's keys are those
//! of [`crate::train`].

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use rgfacl_experiment::{run_reproduce, ExperimentRun, Reproduce, ReproduceRequest, ReproduceRun};

use crate::control::{detached, folder_mode};
use crate::convert::{count, json_dict, seed as seed_arg, whole};
use crate::error::{arg, Result};
use crate::records::{figure_run_dict, table_run_dict};
use crate::run_config::RunConfig;

/// `rgfacl reproduce --table N | --figure N | --all`: one of the paper's Tables 2-4 (the
/// classical row and the three learners), Figures 4-9 (game 3, learned and classical paths),
/// or all of them. `trials` defaults to the paper's (20 for tables, 1 for figures);
/// `episodes` and `steps` replace the paper's (the binary's hidden flags, for quick checks).
/// With `out`, writes the run folder there as the binary does; without it nothing is written.
#[pyfunction]
#[pyo3(signature = (table = None, figure = None, all = false, trials = None, seed = None,
                    config = None, out = None, progress = false, episodes = None, steps = None,
                    force = false, resume = false))]
#[allow(clippy::too_many_arguments)]
pub fn reproduce<'py>(
    py: Python<'py>,
    table: Option<&Bound<'py, PyAny>>,
    figure: Option<&Bound<'py, PyAny>>,
    all: bool,
    trials: Option<&Bound<'py, PyAny>>,
    seed: Option<&Bound<'py, PyAny>>,
    config: Option<&RunConfig>,
    out: Option<PathBuf>,
    progress: bool,
    episodes: Option<&Bound<'py, PyAny>>,
    steps: Option<&Bound<'py, PyAny>>,
    force: bool,
    resume: bool,
) -> Result<Bound<'py, PyDict>> {
    let mode = folder_mode(force, resume)?;
    let number = |obj: &Bound<'py, PyAny>, name: &str, expected: &str| -> Result<u8> {
        let v = whole(obj, name)?;
        u8::try_from(v).map_err(|_| {
            arg(format!(
                "the paper has no {name} {v} in Section 6: expected {expected}"
            ))
        })
    };
    let what = match (table, figure, all) {
        (Some(t), None, false) => Reproduce::Table(number(t, "table", "2, 3 or 4")?),
        (None, Some(f), false) => Reproduce::Figure(number(f, "figure", "4 to 9")?),
        (None, None, true) => Reproduce::All,
        _ => {
            return Err(arg(
                "give exactly one of table (2, 3 or 4), figure (4 to 9) or all=True",
            ))
        }
    };
    let req = ReproduceRequest {
        what,
        seed: seed.map(seed_arg).transpose()?,
        trials: trials.map(|t| count(t, "trials")).transpose()?,
        episodes: episodes.map(|e| count(e, "episodes")).transpose()?,
        steps: steps.map(|s| count(s, "steps")).transpose()?,
        config: config.map(|c| c.inner.clone()).unwrap_or_default(),
    };
    let plan = req.resolve()?;
    let label = match what {
        Reproduce::Table(n) => format!("rgfacl reproduce --table {n}"),
        Reproduce::Figure(n) => format!("rgfacl reproduce --figure {n}"),
        Reproduce::All => "rgfacl reproduce --all".to_string(),
    };
    let out = out.as_deref();
    let run = detached(py, &label, plan.total_episodes(), progress, mode, |c| {
        run_reproduce(&plan, out, c)
    })??;
    match run {
        ReproduceRun::One(one) => match *one {
            ExperimentRun::Table(t) => table_run_dict(py, t),
            ExperimentRun::Figure(f) => figure_run_dict(py, f),
        },
        ReproduceRun::All(all) => {
            let d = json_dict(py, serde_json::to_string(&all))?;
            let text: Vec<String> = all.experiments.iter().map(|e| e.render_text()).collect();
            d.set_item("text", text.join("\n"))?;
            Ok(d)
        }
    }
}
