//! The limits and checks every request shares: counts, starts, the run's size, the seed's
//! default; and the seal that only a request's `resolve` can make a plan with.

use crate::error::ExperimentError;
use crate::trial::TrainSpec;

/// The run seed when none is given.
pub const DEFAULT_SEED: u64 = 1;

/// The largest coordinate accepted for an evader start (m): the paper's starts are within 15 m;
/// 10 km keeps every distance and time finite with room for any real experiment.
pub const MAX_START_COORD: f64 = 1e4;

/// The most trials of one learner in one run (the paper: 20).
pub const MAX_TRIALS: usize = 10_000;
/// The most training episodes per trial (the paper: at most 1000).
pub const MAX_EPISODES: usize = 1_000_000;
/// The most steps per episode or game (the paper: at most 3000, i.e. 150 s).
pub const MAX_STEPS: usize = 1_000_000;
/// The most evaluation starts (the paper: at most 6).
pub const MAX_EVAL_STARTS: usize = 1_000;
/// The most learning-curve rows a run keeps in memory and writes (`episodes x trials x
/// learners`; about 80 bytes each, so at most about 1 GB). The paper's largest run, Table 4,
/// has 60,000.
pub const MAX_CURVE_ROWS: u64 = 10_000_000;
/// The most path rows a figure run keeps (`(steps + 1) x trials`; about 70 bytes each).
pub const MAX_PATH_ROWS: u64 = 10_000_000;

pub(crate) fn at_most(
    what: &'static str,
    v: usize,
    limit: usize,
) -> Result<usize, ExperimentError> {
    if v > limit {
        return Err(ExperimentError::TooLarge {
            what,
            limit: limit as u64,
            found: v as u64,
        });
    }
    Ok(v)
}

/// A count: at least 1, at most `limit`.
pub(crate) fn count_in(
    what: &'static str,
    v: usize,
    limit: usize,
) -> Result<usize, ExperimentError> {
    at_most(what, at_least_one(what, v)?, limit)
}

/// The sizes of one run's work, `(specs, trials, record_paths)` per experiment, against
/// [`MAX_CURVE_ROWS`] and [`MAX_PATH_ROWS`]; checked before anything is allocated or written.
pub(crate) fn check_work(works: &[(&[TrainSpec], usize, bool)]) -> Result<(), ExperimentError> {
    let (mut curve, mut path) = (0u64, 0u64);
    for &(specs, trials, record_paths) in works {
        for s in specs {
            let t = trials as u64;
            curve = curve.saturating_add(t.saturating_mul(s.episodes() as u64));
            if record_paths {
                path = path.saturating_add(t.saturating_mul(s.steps() as u64 + 1));
            }
        }
    }
    if curve > MAX_CURVE_ROWS {
        return Err(ExperimentError::TooLarge {
            what: "episodes x trials x learners (learning-curve rows)",
            limit: MAX_CURVE_ROWS,
            found: curve,
        });
    }
    if path > MAX_PATH_ROWS {
        return Err(ExperimentError::TooLarge {
            what: "(steps + 1) x trials (path rows of a figure)",
            limit: MAX_PATH_ROWS,
            found: path,
        });
    }
    Ok(())
}

/// Only `resolve` makes a plan.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Sealed;

fn at_least_one(what: &'static str, v: usize) -> Result<usize, ExperimentError> {
    if v == 0 {
        return Err(ExperimentError::Invalid {
            what,
            expected: "a whole number >= 1",
            found: "0".into(),
        });
    }
    Ok(v)
}

/// An evader start: two finite numbers within [`MAX_START_COORD`].
pub fn check_start(what: &'static str, (x, y): (f64, f64)) -> Result<(f64, f64), ExperimentError> {
    if x.is_finite() && y.is_finite() && x.abs() <= MAX_START_COORD && y.abs() <= MAX_START_COORD {
        Ok((x, y))
    } else {
        Err(ExperimentError::Invalid {
            what,
            expected: "two finite numbers within +-10000 m",
            found: format!("({x}, {y})"),
        })
    }
}
