//! `rgfacl sweep`: many run configurations, each trained and scored the same way, one row per
//! (point, learner, start set). The grid file's layout, the output files and every column are
//! described in `docs/sweep.md`.
//!
//! **Flow.** A [`SweepRequest`] (the grid file's text, where it came from, the command line's
//! `--trials` and `--seed`) is resolved once into a [`SweepPlan`]: every point's
//! [`RunConfig`] is built by writing the point's dotted keys into the base configuration as TOML
//! and reading it back with the configuration's own serde rules (unknown keys are errors), then
//! checked with [`RunConfig::validate`], so a bad key or value anywhere in the grid is an error
//! before anything runs. [`run_point`] trains and scores one point; [`run_sweep`] runs every
//! point not yet on disk, writes each as `points/NNNN.json` as soon as it is done, and then
//! assembles `rows.json`, `rows.csv` and `games.csv` from the point files alone.
//!
//! **Determinism.** Trial `k` of every learner at every point is trained with `(seed, k)`
//! ([`crate::train::train_trial`]), so learners and points are compared on the same training
//! starts and exploration streams (paired comparisons), and a point's result is a function of
//! the resolved grid and its index alone: the same bytes whatever the thread count, whether the
//! point ran in this process, after a `--resume`, or in a Ray worker.

use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use fuzzy_core::Algorithm;
use rayon::prelude::*;
use serde::{Deserialize, Serialize, Serializer};

use super::catalogue::TableSpec;
use super::error::ExperimentError;
use super::request::{
    at_most, count_in, DEFAULT_EPISODES, DEFAULT_SEED, DEFAULT_TRIALS, MAX_EPISODES,
    MAX_EVAL_STARTS, MAX_STEPS, MAX_TRIALS,
};
use crate::control::RunControl;
use crate::output::{write_csv_atomic, write_json_atomic, write_text_atomic, OutputError};
use crate::paper::PaperGame;
use crate::play::PlayResult;
use crate::toml_text::describe_error;
use crate::train::{
    evaluate, train_trial, validation_starts, Policy, RunConfig, TrainError, TrainSpec,
};

/// Validation starts per point when the grid does not say (the historical search used 12).
pub const DEFAULT_VALIDATION_STARTS: usize = 12;
/// The most points one grid may have (a typo guard: 10^5 points is days of work).
pub const MAX_POINTS: usize = 100_000;

/// Why a sweep could not be set up, run or written.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The grid file is not valid TOML, or has an unknown or ill-formed entry.
    #[error("grid {location}: {message}")]
    Grid {
        /// `file:line:column`, or the file, or `text`.
        location: String,
        /// What is wrong.
        message: String,
    },
    /// One point's configuration is invalid (an unknown key, a value of the wrong type or out of
    /// range).
    #[error("grid point {index} ({params}): {message}")]
    Point {
        /// The point's index from 0.
        index: usize,
        /// The point's overrides, `key = value, ...`.
        params: String,
        /// What is wrong.
        message: String,
    },
    /// A setting of the `[sweep]` section (or `--trials`, `--seed`) is out of range, an unknown
    /// table, game or learner.
    #[error(transparent)]
    Experiment(#[from] ExperimentError),
    /// A trial failed (e.g. its learner diverged).
    #[error("grid point {index}: {algorithm} trial {trial}: {source}")]
    Trial {
        /// The point.
        index: usize,
        /// The learner.
        algorithm: Algorithm,
        /// The trial.
        trial: usize,
        /// What went wrong.
        source: TrainError,
    },
    /// The run was stopped (Ctrl-C, SIGTERM) through its control.
    #[error("interrupted: the points that had finished are kept; rerun with --resume (Python: resume=True) to continue")]
    Interrupted,
    /// A point index past the end of the grid.
    #[error("point index {index} is out of range: the grid has {points} points")]
    NoSuchPoint {
        /// The index asked for.
        index: usize,
        /// Points in the grid.
        points: usize,
    },
    /// The output folder already holds a different sweep, or a sweep without `--resume`.
    #[error("`{}` {why}", path.display())]
    Folder {
        /// The folder.
        path: PathBuf,
        /// What is wrong.
        why: String,
    },
    /// A point result (a file under `points/`, or one handed in by a Ray worker) is not a
    /// result of this grid.
    #[error("invalid point result {what}: {message}")]
    PointResult {
        /// The file or the index.
        what: String,
        /// What is wrong.
        message: String,
    },
    /// A file could not be read or a folder not made.
    #[error("cannot access `{}`: {source}", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// An output file could not be written.
    #[error(transparent)]
    Output(#[from] OutputError),
}

// ---------------------------------------------------------------------------------------------
// Statistics (from `crate::stats`)
// ---------------------------------------------------------------------------------------------

/// 95 % Wilson score interval of `k` successes in `n` trials ([`crate::stats::wilson`]);
/// `(0, 1)` for `n = 0`.
fn wilson95(k: usize, n: usize) -> (f64, f64) {
    match crate::stats::wilson(k as u64, n as u64, crate::stats::Z95) {
        Ok(i) => (i.lo, i.hi),
        Err(_) => (0.0, 1.0),
    }
}

/// Mean, sample standard deviation and 95 % t interval of `xs` ([`crate::stats::mean_interval`]):
/// `None`s where undefined (no values; one value for the deviation and the interval).
fn mean_interval(xs: &[f64]) -> (Option<f64>, Option<f64>, Option<(f64, f64)>) {
    match xs {
        [] => (None, None, None),
        [x] => (Some(*x), None, None),
        _ => match crate::stats::mean_interval(xs, 0.95) {
            Ok(m) => (
                Some(m.mean),
                Some(m.sd),
                Some((m.interval.lo, m.interval.hi)),
            ),
            // Only for non-finite values, which capture times never are.
            Err(_) => (None, None, None),
        },
    }
}

// ---------------------------------------------------------------------------------------------
// The grid file
// ---------------------------------------------------------------------------------------------

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepSection {
    table: Option<u8>,
    game: Option<i64>,
    algorithms: Option<Vec<String>>,
    episodes: Option<usize>,
    steps: Option<usize>,
    trials: Option<usize>,
    seed: Option<u64>,
    validation_starts: Option<usize>,
    base: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct GridFile {
    #[serde(default)]
    sweep: SweepSection,
    base: Option<toml::Table>,
    grid: Option<toml::Table>,
    points: Option<Vec<toml::Table>>,
}

/// What `rgfacl sweep` (and `rgfacl.sweep`) was asked: the grid file's text and the command
/// line's overrides.
#[derive(Debug, Clone, Default)]
pub struct SweepRequest {
    /// The grid file's TOML text.
    pub text: String,
    /// The grid file, for error messages and to find a relative `base` file (relative to the
    /// file's folder; to the working folder for text without a file).
    pub origin: Option<PathBuf>,
    /// Trials per learner instead of the grid's.
    pub trials: Option<usize>,
    /// Run seed instead of the grid's.
    pub seed: Option<u64>,
}

impl SweepRequest {
    /// Read a grid file.
    pub fn from_file(path: &Path) -> Result<Self, SweepError> {
        let text = crate::config::read_config_file(path).map_err(|e| SweepError::Grid {
            location: path.display().to_string(),
            message: e.to_string(),
        })?;
        Ok(SweepRequest {
            text,
            origin: Some(path.to_path_buf()),
            trials: None,
            seed: None,
        })
    }
}

/// What each point runs: one of the paper's tables (its game, starts and budget by default), or
/// a game.
#[derive(Debug, Clone, PartialEq)]
pub enum SweepTarget {
    /// One of Tables 2-4.
    Table(&'static TableSpec),
    /// A game, evaluated from its paper starts.
    Game(PaperGame),
}

/// One resolved point: its overrides and the configuration they make.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// The dotted keys this point sets, in grid order.
    pub overrides: Vec<(String, toml::Value)>,
    /// The base configuration with the overrides applied, checked.
    pub config: RunConfig,
    /// The value of every grid axis in `config` (JSON), in axis order.
    pub params: Vec<Param>,
}

/// A checked [`SweepRequest`]: every point's configuration is valid.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPlan {
    /// What every point runs.
    pub target: SweepTarget,
    /// The learners, in the grid's order.
    pub algorithms: Vec<Algorithm>,
    /// Episodes per trial.
    pub episodes: usize,
    /// Steps per episode, and the evaluation games' limit.
    pub steps: usize,
    /// Trials per learner and point.
    pub trials: usize,
    /// The run seed.
    pub seed: u64,
    /// Validation starts per point ([`validation_starts`]).
    pub validation_starts: usize,
    /// The grid's axes: every dotted key a point sets, in order of first appearance.
    pub axes: Vec<String>,
    /// The points, in index order (full product: the last axis varies fastest).
    pub points: Vec<SweepPoint>,
    base: toml::Table,
}

fn grid_err(location: impl Into<String>, message: impl Into<String>) -> SweepError {
    SweepError::Grid {
        location: location.into(),
        message: message.into(),
    }
}

/// `key = value, ...` of a point's overrides (for error messages).
fn describe_overrides(o: &[(String, toml::Value)]) -> String {
    if o.is_empty() {
        return "no overrides".into();
    }
    o.iter()
        .map(|(k, v)| format!("{k} = {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Flatten nested tables into dotted keys; every non-table value is a leaf.
fn flatten(prefix: &str, t: &toml::Table, out: &mut Vec<(String, toml::Value)>) {
    for (k, v) in t {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            toml::Value::Table(inner) => flatten(&key, inner, out),
            _ => out.push((key, v.clone())),
        }
    }
}

/// Set `key` (dotted) to `value` in `table`, making missing sections.
fn set_dotted(table: &mut toml::Table, key: &str, value: toml::Value) -> Result<(), String> {
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.trim().is_empty()) {
        return Err(format!("`{key}` is not a dotted key (an empty part)"));
    }
    let (last, sections) = parts.split_last().expect("split gives at least one part");
    let mut t = table;
    for (i, p) in sections.iter().enumerate() {
        let entry = t
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        t = match entry {
            toml::Value::Table(inner) => inner,
            _ => {
                return Err(format!(
                    "`{key}`: `{}` is a value, not a section",
                    parts[..=i].join(".")
                ))
            }
        };
    }
    t.insert(last.to_string(), value);
    Ok(())
}

fn get_dotted<'a>(table: &'a toml::Table, key: &str) -> Option<&'a toml::Value> {
    let mut parts = key.split('.');
    let mut v = table.get(parts.next()?)?;
    for p in parts {
        v = v.as_table()?.get(p)?;
    }
    Some(v)
}

fn config_table(cfg: &RunConfig) -> Result<toml::Table, SweepError> {
    toml::Table::try_from(cfg).map_err(|e| grid_err("base", format!("cannot encode: {e}")))
}

/// A grid value as JSON (for the rows).
fn to_json(v: &toml::Value) -> serde_json::Value {
    serde_json::to_value(v).unwrap_or(serde_json::Value::Null)
}

impl SweepRequest {
    /// Check everything once: the `[sweep]` settings, the base configuration, and every
    /// point's configuration.
    pub fn resolve(self) -> Result<SweepPlan, SweepError> {
        let location = self
            .origin
            .as_ref()
            .map_or_else(|| "text".to_string(), |p| p.display().to_string());
        let file: GridFile = toml::from_str(&self.text).map_err(|e| {
            let (loc, message) = describe_error(&e, &self.text, self.origin.as_deref());
            grid_err(loc.unwrap_or_else(|| location.clone()), message)
        })?;
        let s = file.sweep;

        // What each point runs.
        let target = match (s.table, s.game) {
            (Some(_), Some(_)) => {
                return Err(grid_err(
                    &location,
                    "[sweep] sets both `table` and `game`: give one",
                ))
            }
            (Some(n), None) => SweepTarget::Table(TableSpec::get(n)?),
            (None, Some(g)) => {
                SweepTarget::Game(PaperGame::from_number(g).map_err(ExperimentError::from)?)
            }
            (None, None) => {
                return Err(grid_err(
                    &location,
                    "[sweep] must say what each point runs: `table = 2|3|4` or `game = 1|2|3`",
                ))
            }
        };
        let (d_episodes, d_steps, d_trials, d_algos) = match target {
            SweepTarget::Table(t) => (t.episodes, t.steps, t.trials, t.learners.to_vec()),
            SweepTarget::Game(g) => (
                DEFAULT_EPISODES,
                g.episode_steps(),
                DEFAULT_TRIALS,
                Algorithm::ALL.to_vec(),
            ),
        };
        let algorithms = match s.algorithms {
            None => d_algos,
            Some(names) => {
                let mut seen = BTreeSet::new();
                let mut out = Vec::new();
                for n in names {
                    let a: Algorithm = n
                        .parse()
                        .map_err(|e| grid_err(&location, format!("[sweep] algorithms: {e}")))?;
                    if !seen.insert(a.name()) {
                        return Err(grid_err(
                            &location,
                            format!("[sweep] algorithms lists `{n}` twice"),
                        ));
                    }
                    out.push(a);
                }
                if out.is_empty() {
                    return Err(grid_err(&location, "[sweep] algorithms is empty"));
                }
                out
            }
        };
        let episodes = count_in("episodes", s.episodes.unwrap_or(d_episodes), MAX_EPISODES)?;
        let steps = count_in("steps", s.steps.unwrap_or(d_steps), MAX_STEPS)?;
        let trials = count_in(
            "trials",
            self.trials.or(s.trials).unwrap_or(d_trials),
            MAX_TRIALS,
        )?;
        let seed = self.seed.or(s.seed).unwrap_or(DEFAULT_SEED);
        if i64::try_from(seed).is_err() {
            return Err(ExperimentError::Invalid {
                what: "seed",
                expected: "a whole number from 0 to 2^63 - 1 (a TOML integer)",
                found: seed.to_string(),
            }
            .into());
        }
        let validation_starts = at_most(
            "validation_starts",
            s.validation_starts.unwrap_or(DEFAULT_VALIDATION_STARTS),
            MAX_EVAL_STARTS,
        )?;

        // The base configuration.
        let base_cfg = match (s.base, file.base) {
            (Some(_), Some(_)) => {
                return Err(grid_err(
                    &location,
                    "both `[sweep] base = FILE` and a `[base]` section: give one",
                ))
            }
            (Some(p), None) => {
                let dir = self
                    .origin
                    .as_deref()
                    .and_then(Path::parent)
                    .unwrap_or(Path::new(""));
                RunConfig::from_toml_file(&dir.join(p))
                    .map_err(|e| grid_err(&location, format!("base: {e}")))?
            }
            (None, Some(t)) => {
                let cfg: RunConfig = toml::Value::Table(t)
                    .try_into()
                    .map_err(|e| grid_err(&location, format!("[base]: {e}")))?;
                cfg.validate()
                    .map_err(|e| grid_err(&location, format!("[base]: {e}")))?;
                cfg
            }
            (None, None) => RunConfig::default(),
        };
        let base = config_table(&base_cfg)?;

        // The points' overrides.
        let overrides: Vec<Vec<(String, toml::Value)>> = match (file.grid, file.points) {
            (Some(_), Some(_)) => {
                return Err(grid_err(
                    &location,
                    "both `[grid]` and `[[points]]`: give one",
                ))
            }
            (Some(g), None) => {
                let mut axes = Vec::new();
                flatten("", &g, &mut axes);
                let mut lists = Vec::new();
                for (k, v) in axes {
                    match v {
                        toml::Value::Array(a) if !a.is_empty() => lists.push((k, a)),
                        _ => {
                            return Err(grid_err(
                                &location,
                                format!("[grid] `{k}` must be a non-empty list of values"),
                            ))
                        }
                    }
                }
                let total = lists
                    .iter()
                    .try_fold(1usize, |n, (_, a)| n.checked_mul(a.len()))
                    .filter(|&n| n <= MAX_POINTS)
                    .ok_or_else(|| {
                        grid_err(
                            &location,
                            format!("[grid] has more than {MAX_POINTS} points"),
                        )
                    })?;
                (0..total)
                    .map(|mut i| {
                        let mut o = vec![(String::new(), toml::Value::Boolean(false)); lists.len()];
                        for (j, (k, a)) in lists.iter().enumerate().rev() {
                            o[j] = (k.clone(), a[i % a.len()].clone());
                            i /= a.len();
                        }
                        o
                    })
                    .collect()
            }
            (None, Some(ps)) => {
                if ps.is_empty() || ps.len() > MAX_POINTS {
                    return Err(grid_err(
                        &location,
                        format!("[[points]] must list 1 to {MAX_POINTS} points"),
                    ));
                }
                ps.iter()
                    .map(|p| {
                        let mut o = Vec::new();
                        flatten("", p, &mut o);
                        o
                    })
                    .collect()
            }
            (None, None) => vec![Vec::new()],
        };
        let mut axes: Vec<String> = Vec::new();
        for o in &overrides {
            for (k, _) in o {
                if !axes.contains(k) {
                    axes.push(k.clone());
                }
            }
        }

        // Every point's configuration, checked before anything runs.
        let mut points = Vec::with_capacity(overrides.len());
        for (index, o) in overrides.into_iter().enumerate() {
            let fail = |message: String| SweepError::Point {
                index,
                params: describe_overrides(&o),
                message,
            };
            let mut t = base.clone();
            for (k, v) in &o {
                set_dotted(&mut t, k, v.clone()).map_err(&fail)?;
            }
            let config: RunConfig = toml::Value::Table(t)
                .try_into()
                .map_err(|e: toml::de::Error| fail(crate::toml_text::one_line(e.message())))?;
            config.validate().map_err(|e| fail(e.to_string()))?;
            if let Some(name) = config.evader.strategy {
                return Err(fail(format!(
                    "evader.strategy = {name:?}: sweeps play the paper's evaders; the [evader] \
                     section is for train"
                )));
            }
            let resolved = config_table(&config)?;
            let params = axes
                .iter()
                .map(|k| Param {
                    key: k.clone(),
                    value: get_dotted(&resolved, k).map_or(serde_json::Value::Null, to_json),
                })
                .collect();
            points.push(SweepPoint {
                overrides: o,
                config,
                params,
            });
        }
        Ok(SweepPlan {
            target,
            algorithms,
            episodes,
            steps,
            trials,
            seed,
            validation_starts,
            axes,
            points,
            base,
        })
    }
}

impl SweepPlan {
    /// The game every point plays.
    pub fn game(&self) -> PaperGame {
        match self.target {
            SweepTarget::Table(t) => t.game,
            SweepTarget::Game(g) => g,
        }
    }

    /// The evaluation starts: the table's, or the game's paper starts.
    pub fn eval_starts(&self) -> &'static [(f64, f64)] {
        match self.target {
            SweepTarget::Table(t) => t.starts,
            SweepTarget::Game(g) => g.evaluation_starts(),
        }
    }

    /// Points in the grid.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the grid has no points (never, for a resolved plan).
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The resolved grid as a self-contained grid file (`grid.toml` of the output folder): every
    /// `[sweep]` setting spelt out, the full base configuration as `[base]`, every point listed
    /// as `[[points]]`. Resolving it gives this plan again, with no file to read, which is how
    /// Ray workers get their work.
    pub fn resolved_toml(&self) -> String {
        let mut sweep = toml::Table::new();
        match self.target {
            SweepTarget::Table(t) => sweep.insert("table".into(), i64::from(t.number).into()),
            SweepTarget::Game(g) => sweep.insert("game".into(), i64::from(g.number()).into()),
        };
        sweep.insert(
            "algorithms".into(),
            toml::Value::Array(
                self.algorithms
                    .iter()
                    .map(|a| toml::Value::String(a.name().into()))
                    .collect(),
            ),
        );
        for (k, v) in [
            ("episodes", self.episodes),
            ("steps", self.steps),
            ("trials", self.trials),
            ("validation_starts", self.validation_starts),
        ] {
            sweep.insert(k.into(), toml::Value::Integer(v as i64));
        }
        // TOML integers are i64: `resolve` keeps seeds within it.
        sweep.insert("seed".into(), toml::Value::Integer(self.seed as i64));
        let mut doc = toml::Table::new();
        doc.insert("sweep".into(), toml::Value::Table(sweep));
        doc.insert("base".into(), toml::Value::Table(self.base.clone()));
        let points: Vec<toml::Value> = self
            .points
            .iter()
            .map(|p| toml::Value::Table(p.overrides.iter().cloned().collect::<toml::Table>()))
            .collect();
        if !self.points.iter().all(|p| p.overrides.is_empty()) {
            doc.insert("points".into(), toml::Value::Array(points));
        }
        let mut text = String::from(
            "# Resolved grid of an rgfacl sweep: every setting spelt out, every point listed.\n\
             # Rerun: rgfacl sweep --grid grid.toml --out DIR\n",
        );
        text.push_str(&toml::to_string(&doc).unwrap_or_default());
        text
    }
}

// ---------------------------------------------------------------------------------------------
// Results
// ---------------------------------------------------------------------------------------------

/// A grid axis and its value at one point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Param {
    /// The dotted key.
    pub key: String,
    /// Its value in the point's configuration (JSON; `null` where the configuration leaves an
    /// optional key unset).
    pub value: serde_json::Value,
}

/// Which starts a row scores.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StartSet {
    /// The table's (or game's) paper starts.
    Evaluation,
    /// The seeded validation starts.
    Validation,
}

/// One (point, method, start set) summary row. Column meanings: `docs/sweep.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepRow {
    /// `rgfacl`, `qlfis`, `facl`, or `classical`.
    pub algorithm: String,
    /// Which starts.
    pub starts: StartSet,
    /// Trials (1 for the deterministic classical pursuer).
    pub trials: usize,
    /// Evaluation games: trials x starts.
    pub games: usize,
    /// Games that ended in capture.
    pub captures: usize,
    /// captures / games.
    pub capture_rate: f64,
    /// Lower end of the 95 % Wilson interval of the capture rate.
    pub capture_rate_lo: f64,
    /// Upper end of it.
    pub capture_rate_hi: f64,
    /// Mean capture time over the capturing games (s).
    pub mean_capture_time: Option<f64>,
    /// Sample standard deviation of those times (s).
    pub std_capture_time: Option<f64>,
    /// Lower end of the 95 % t interval of the mean capture time (s).
    pub capture_time_lo: Option<f64>,
    /// Upper end of it (s).
    pub capture_time_hi: Option<f64>,
    /// Mean over the games of the smallest distance reached (m).
    pub mean_min_distance: f64,
    /// Captures of each trial, in trial order (paired comparisons between learners and points).
    pub trial_captures: Vec<usize>,
}

/// One evaluation game (`games.csv`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GameRow {
    /// The point.
    pub point: usize,
    /// `rgfacl`, `qlfis`, `facl`, or `classical`.
    pub algorithm: String,
    /// Which starts.
    pub starts: StartSet,
    /// The trial (empty for classical).
    pub trial: Option<usize>,
    /// Index of the start in its set.
    pub start_index: usize,
    /// Evader start x (m).
    pub start_x: f64,
    /// Evader start y (m).
    pub start_y: f64,
    /// Whether the pursuer captured.
    pub captured: bool,
    /// Capture time (s).
    pub capture_time: Option<f64>,
    /// Smallest distance (m).
    pub min_distance: f64,
}

/// One point's result: the file `points/NNNN.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointResult {
    /// The point's index.
    pub point: usize,
    /// The grid axes' values.
    pub params: Vec<Param>,
    /// Summary rows: classical first, then the learners in grid order; evaluation then
    /// validation starts for each.
    pub rows: Vec<SweepRow>,
    /// Every evaluation game, in row order, then trial, then start.
    pub games: Vec<GameRow>,
}

/// A row of `rows.json`: the point, its axes, then the summary, as one flat object.
struct FlatRow<'a> {
    point: usize,
    params: &'a [Param],
    row: &'a SweepRow,
}

impl Serialize for FlatRow<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let row = serde_json::to_value(self.row).map_err(serde::ser::Error::custom)?;
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("point", &self.point)?;
        for p in self.params {
            m.serialize_entry(&p.key, &p.value)?;
        }
        // The row's fields in declaration order (serde_json keeps struct field order when it
        // writes, but its `Value` map may not: so go through the struct's own order).
        for (k, v) in row_fields(self.row, &row) {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

const ROW_FIELDS: [&str; 14] = [
    "algorithm",
    "starts",
    "trials",
    "games",
    "captures",
    "capture_rate",
    "capture_rate_lo",
    "capture_rate_hi",
    "mean_capture_time",
    "std_capture_time",
    "capture_time_lo",
    "capture_time_hi",
    "mean_min_distance",
    "trial_captures",
];

fn row_fields<'v>(
    _row: &SweepRow,
    v: &'v serde_json::Value,
) -> impl Iterator<Item = (&'static str, &'v serde_json::Value)> {
    ROW_FIELDS
        .iter()
        .map(move |k| (*k, v.get(*k).unwrap_or(&serde_json::Value::Null)))
}

/// A JSON value as one CSV field: strings bare, `null` empty, lists space-separated, anything
/// else its JSON text.
fn csv_field(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::Null => String::new(),
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Array(a) if a.iter().all(|x| x.is_number()) => a
            .iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(" "),
        other => other.to_string(),
    }
}

// ---------------------------------------------------------------------------------------------
// Running
// ---------------------------------------------------------------------------------------------

/// The outcome of one evaluation game, as the rows need it.
#[derive(Clone, Copy)]
struct Outcome {
    captured: bool,
    capture_time: Option<f64>,
    min_distance: f64,
}

impl From<PlayResult> for Outcome {
    fn from(r: PlayResult) -> Self {
        Outcome {
            captured: r.captured,
            capture_time: r.capture_time,
            min_distance: r.min_distance,
        }
    }
}

/// Summary of `per_trial[t][i]` (trial `t`, start `i`).
fn summary(algorithm: &str, starts: StartSet, per_trial: &[Vec<Outcome>]) -> SweepRow {
    let games = per_trial.iter().map(Vec::len).sum::<usize>();
    let times: Vec<f64> = per_trial
        .iter()
        .flatten()
        .filter_map(|o| o.capture_time)
        .collect();
    let captures = per_trial.iter().flatten().filter(|o| o.captured).count();
    let (lo, hi) = wilson95(captures, games);
    let (mean, sd, ci) = mean_interval(&times);
    let min_d = per_trial
        .iter()
        .flatten()
        .map(|o| o.min_distance)
        .sum::<f64>();
    SweepRow {
        algorithm: algorithm.to_string(),
        starts,
        trials: per_trial.len(),
        games,
        captures,
        capture_rate: if games > 0 {
            captures as f64 / games as f64
        } else {
            0.0
        },
        capture_rate_lo: lo,
        capture_rate_hi: hi,
        mean_capture_time: mean,
        std_capture_time: sd,
        capture_time_lo: ci.map(|c| c.0),
        capture_time_hi: ci.map(|c| c.1),
        mean_min_distance: if games > 0 { min_d / games as f64 } else { 0.0 },
        trial_captures: per_trial
            .iter()
            .map(|t| t.iter().filter(|o| o.captured).count())
            .collect(),
    }
}

#[allow(clippy::too_many_arguments)]
fn push_games(
    out: &mut Vec<GameRow>,
    point: usize,
    algorithm: &str,
    set: StartSet,
    starts: &[(f64, f64)],
    per_trial: &[Vec<Outcome>],
    classical: bool,
) {
    for (t, games) in per_trial.iter().enumerate() {
        for (i, (o, &(x, y))) in games.iter().zip(starts).enumerate() {
            out.push(GameRow {
                point,
                algorithm: algorithm.to_string(),
                starts: set,
                trial: (!classical).then_some(t),
                start_index: i,
                start_x: x,
                start_y: y,
                captured: o.captured,
                capture_time: o.capture_time,
                min_distance: o.min_distance,
            });
        }
    }
}

/// Train and score point `index`: the classical pursuer once, then `trials` trials of every
/// learner (in parallel on rayon's pool, collected in order), each trained pursuer evaluated
/// noise-free from the evaluation and the validation starts. `control` is told of every
/// training episode and can stop the point between episodes ([`SweepError::Interrupted`]);
/// any `Fn() + Sync` closure is a control.
pub fn run_point(
    plan: &SweepPlan,
    index: usize,
    control: &dyn RunControl,
) -> Result<PointResult, SweepError> {
    let point = plan.points.get(index).ok_or(SweepError::NoSuchPoint {
        index,
        points: plan.len(),
    })?;
    let cfg = &point.config;
    let game = plan.game();
    let eval = plan.eval_starts();
    let val = validation_starts(cfg, plan.validation_starts);
    let sets = [
        (StartSet::Evaluation, eval),
        (StartSet::Validation, &val[..]),
    ];
    let play_all = |p: &Policy, e: &Policy, starts: &[(f64, f64)]| -> Vec<Outcome> {
        starts
            .iter()
            .map(|&s| evaluate(&cfg.game, p, e, s, plan.steps, false).into())
            .collect()
    };
    // One spec per learner; the plan's values and the point's configuration were checked by
    // `resolve`.
    let specs: Vec<TrainSpec> = plan
        .algorithms
        .iter()
        .map(|&a| TrainSpec::checked(a, game, plan.episodes, plan.steps, cfg.clone()))
        .collect();
    let jobs: Vec<(&TrainSpec, usize)> = specs
        .iter()
        .flat_map(|s| (0..plan.trials).map(move |t| (s, t)))
        .collect();
    crate::control::cap_threads();
    let trained: Vec<[Vec<Outcome>; 2]> = jobs
        .par_iter()
        .map(|&(spec, trial)| {
            let a = spec.algorithm();
            let r =
                train_trial(spec, plan.seed, trial, control).map_err(|source| match source {
                    TrainError::Interrupted => SweepError::Interrupted,
                    source => SweepError::Trial {
                        index,
                        algorithm: a,
                        trial,
                        source,
                    },
                })?;
            let (p, e) = r.policies(game);
            Ok([play_all(&p, &e, eval), play_all(&p, &e, &val)])
        })
        .collect::<Result<_, SweepError>>()?;

    let mut rows = Vec::new();
    let mut games = Vec::new();
    let cp = Policy::Strategy(game.pursuer_strategy());
    let ce = Policy::Strategy(game.evader_strategy());
    for (set, starts) in sets {
        let per_trial = [play_all(&cp, &ce, starts)];
        rows.push(summary("classical", set, &per_trial));
        push_games(
            &mut games,
            index,
            "classical",
            set,
            starts,
            &per_trial,
            true,
        );
    }
    for (ai, a) in plan.algorithms.iter().enumerate() {
        let mine = &trained[ai * plan.trials..(ai + 1) * plan.trials];
        for (si, (set, starts)) in sets.iter().enumerate() {
            let per_trial: Vec<Vec<Outcome>> = mine.iter().map(|t| t[si].clone()).collect();
            rows.push(summary(a.name(), *set, &per_trial));
            push_games(&mut games, index, a.name(), *set, starts, &per_trial, false);
        }
    }
    Ok(PointResult {
        point: index,
        params: point.params.clone(),
        rows,
        games,
    })
}

/// A point result as the JSON text of its file.
pub fn point_json(r: &PointResult) -> String {
    let mut s = serde_json::to_string_pretty(r).unwrap_or_default();
    s.push('\n');
    s
}

impl SweepPlan {
    /// Read a point result (from a file or a Ray worker) and check it belongs to this grid at
    /// `index` (`None`: any index): its index in range, its axes' values those of the plan.
    pub fn parse_point(&self, text: &str, what: &str) -> Result<PointResult, SweepError> {
        let bad = |message: String| SweepError::PointResult {
            what: what.to_string(),
            message,
        };
        let r: PointResult = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
        let p = self.points.get(r.point).ok_or_else(|| {
            bad(format!(
                "point {} is out of range: the grid has {} points",
                r.point,
                self.len()
            ))
        })?;
        if p.params != r.params {
            return Err(bad(format!(
                "point {} has other grid values than this grid's",
                r.point
            )));
        }
        let expected_rows = 2 * (1 + self.algorithms.len());
        if r.rows.len() != expected_rows {
            return Err(bad(format!(
                "point {} has {} rows, expected {expected_rows}",
                r.point,
                r.rows.len()
            )));
        }
        Ok(r)
    }
}

// ---------------------------------------------------------------------------------------------
// The output folder
// ---------------------------------------------------------------------------------------------

/// The file of point `index` in `out`.
pub fn point_path(out: &Path, index: usize) -> PathBuf {
    out.join("points").join(format!("{index:04}.json"))
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> SweepError + '_ {
    move |source| SweepError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Prepare `out` for the plan: write `grid.toml` (the resolved grid) and `points/`. A folder
/// that already holds a sweep is an error unless `resume`, and then only if its `grid.toml` is
/// this plan's. Returns the indices of the points still to run.
pub fn prepare_folder(
    plan: &SweepPlan,
    out: &Path,
    resume: bool,
) -> Result<Vec<usize>, SweepError> {
    let grid = out.join("grid.toml");
    let text = plan.resolved_toml();
    let points = out.join("points");
    let has_points = std::fs::read_dir(&points).is_ok_and(|mut d| d.next().is_some());
    if grid.exists() || has_points {
        if !resume || !grid.exists() {
            return Err(SweepError::Folder {
                path: out.to_path_buf(),
                why: "already holds a sweep: pass --resume (resume=True) to continue it, or choose another output folder".into(),
            });
        }
        let old = std::fs::read_to_string(&grid).map_err(io(&grid))?;
        if old != text {
            return Err(SweepError::Folder {
                path: out.to_path_buf(),
                why: "holds a different sweep (its grid.toml differs from this grid with these --trials and --seed): choose another output folder".into(),
            });
        }
    }
    std::fs::create_dir_all(&points).map_err(io(&points))?;
    if !grid.exists() {
        write_text_atomic(&grid, &text)?;
    }
    Ok((0..plan.len())
        .filter(|&i| !(resume && point_path(out, i).is_file()))
        .collect())
}

/// Write one point's result as `points/NNNN.json` (atomically: a killed sweep leaves whole
/// files or none).
pub fn save_point(out: &Path, r: &PointResult) -> Result<(), SweepError> {
    write_json_atomic(&point_path(out, r.point), r)?;
    Ok(())
}

/// What a finished sweep holds.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRun {
    /// Every point's result, in index order.
    pub points: Vec<PointResult>,
}

impl SweepRun {
    /// `rows.json`'s text: one flat object per summary row, points in order.
    pub fn rows_json(&self) -> String {
        let rows: Vec<FlatRow<'_>> = self
            .points
            .iter()
            .flat_map(|p| {
                p.rows.iter().map(|row| FlatRow {
                    point: p.point,
                    params: &p.params,
                    row,
                })
            })
            .collect();
        let mut s = serde_json::to_string_pretty(&rows).unwrap_or_default();
        s.push('\n');
        s
    }

    /// `rows.csv`'s text: the same rows and columns as `rows.json`.
    pub fn rows_csv(&self, axes: &[String]) -> String {
        let mut s = String::new();
        let mut header: Vec<&str> = vec!["point"];
        header.extend(axes.iter().map(String::as_str));
        header.extend(ROW_FIELDS);
        let _ = writeln!(s, "{}", csv_line(header.iter().map(|h| h.to_string())));
        for p in &self.points {
            for row in &p.rows {
                let v = serde_json::to_value(row).unwrap_or_default();
                let fields = std::iter::once(p.point.to_string())
                    .chain(p.params.iter().map(|x| csv_field(&x.value)))
                    .chain(row_fields(row, &v).map(|(_, x)| csv_field(x)));
                let _ = writeln!(s, "{}", csv_line(fields));
            }
        }
        s
    }
}

/// One CSV line, quoting fields that need it.
fn csv_line(fields: impl Iterator<Item = String>) -> String {
    fields
        .map(|f| {
            if f.contains([',', '"', '\n', '\r']) {
                format!("\"{}\"", f.replace('"', "\"\""))
            } else {
                f
            }
        })
        .collect::<Vec<_>>()
        .join(",")
}

/// Read every point file of `out` and write `rows.json`, `rows.csv` and `games.csv` from them
/// alone, so an interrupted and resumed sweep gives the same bytes as an uninterrupted one.
pub fn assemble(plan: &SweepPlan, out: &Path) -> Result<SweepRun, SweepError> {
    let mut points = Vec::with_capacity(plan.len());
    for i in 0..plan.len() {
        let path = point_path(out, i);
        let text = std::fs::read_to_string(&path).map_err(io(&path))?;
        let r = plan.parse_point(&text, &path.display().to_string())?;
        if r.point != i {
            return Err(SweepError::PointResult {
                what: path.display().to_string(),
                message: format!("holds point {}, expected {i}", r.point),
            });
        }
        points.push(r);
    }
    let run = SweepRun { points };
    write_text_atomic(&out.join("rows.json"), &run.rows_json())?;
    write_text_atomic(&out.join("rows.csv"), &run.rows_csv(&plan.axes))?;
    write_csv_atomic(
        &out.join("games.csv"),
        run.points.iter().flat_map(|p| p.games.iter()),
    )?;
    Ok(run)
}

/// Run the sweep into `out`: prepare the folder ([`prepare_folder`]), run every point still to
/// run (points and their trials in one rayon pool, so every core is busy; each point's file is
/// written when it is done), then [`assemble`]. `on_point` is called after each point finishes
/// (for a progress bar over points); `control` after every training episode, and it can stop
/// the sweep: the finished points' files stay, `--resume` continues ([`SweepError::Interrupted`]).
pub fn run_sweep(
    plan: &SweepPlan,
    out: &Path,
    resume: bool,
    on_point: &(dyn Fn() + Sync),
    control: &dyn RunControl,
) -> Result<SweepRun, SweepError> {
    let todo = prepare_folder(plan, out, resume)?;
    crate::control::cap_threads();
    todo.par_iter()
        .map(|&i| {
            if control.cancelled() {
                return Err(SweepError::Interrupted);
            }
            let r = run_point(plan, i, control)?;
            save_point(out, &r)?;
            on_point();
            Ok(())
        })
        .collect::<Result<Vec<()>, SweepError>>()?;
    assemble(plan, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn req(text: &str) -> SweepRequest {
        SweepRequest {
            text: text.into(),
            ..Default::default()
        }
    }

    #[test]
    fn wilson_matches_known_values() {
        // 8 of 10: (0.4902, 0.9433) (Wilson 1927; any textbook table).
        let (lo, hi) = wilson95(8, 10);
        assert!(
            (lo - 0.4902).abs() < 1e-4 && (hi - 0.9433).abs() < 1e-4,
            "{lo} {hi}"
        );
        let (lo, hi) = wilson95(0, 20);
        assert!(lo == 0.0 && (hi - 0.1611).abs() < 1e-4, "{lo} {hi}");
        assert_eq!(wilson95(0, 0), (0.0, 1.0));
    }

    /// The 97.5 % quantile of Student's t with `df` degrees of freedom.
    fn t975(df: usize) -> f64 {
        crate::stats::student_t_quantile(0.975, df as f64).unwrap()
    }

    #[test]
    fn t_quantile_is_the_students() {
        assert!((t975(2) - 4.302_652_729_911_275).abs() < 1e-9);
        assert!((t975(30) - 2.042).abs() < 1e-3);
        assert!((t975(31) - 2.0395).abs() < 1e-3, "{}", t975(31));
        assert!((t975(120) - 1.9799).abs() < 1e-3, "{}", t975(120));
        let (m, sd, ci) = mean_interval(&[1.0, 2.0, 3.0]);
        assert_eq!((m, sd), (Some(2.0), Some(1.0)));
        let (lo, hi) = ci.unwrap();
        assert!(
            (hi - 2.0 - 4.302_652_729_911_275 / 3f64.sqrt()).abs() < 1e-9
                && (2.0 - lo - (hi - 2.0)).abs() < 1e-12
        );
    }

    #[test]
    fn full_product_last_axis_fastest_and_dotted_keys_reach_the_config() {
        let plan = req("[sweep]\ngame = 1\n[grid]\n\"learner.gamma\" = [0.8, 0.9]\nlearner.sigma_n.start = [0.5, 1.0, 1.5]\n")
            .resolve()
            .unwrap();
        assert_eq!(plan.len(), 6);
        assert_eq!(plan.axes, ["learner.gamma", "learner.sigma_n.start"]);
        assert_eq!(plan.points[1].config.learner.gamma, 0.8);
        assert_eq!(plan.points[3].config.learner.gamma, 0.9);
        match plan.points[2].config.learner.sigma_n {
            fuzzy_core::Schedule::Exponential { start, .. } => assert_eq!(start, 1.5),
            other => panic!("{other:?}"),
        }
        assert_eq!(plan.points[2].params[1].value, serde_json::json!(1.5));
    }

    #[test]
    fn unknown_keys_and_bad_values_fail_before_running() {
        for (text, needle) in [
            (
                "[sweep]\ngame = 2\n[grid]\n\"learner.gama\" = [0.8]\n",
                "gama",
            ),
            (
                "[sweep]\ngame = 2\n[grid]\n\"learner.gamma\" = [0.8, 1.5]\n",
                "point 1",
            ),
            (
                "[sweep]\ngame = 2\n[grid]\n\"game.capture_test\" = [\"sometimes\"]\n",
                "sometimes",
            ),
            (
                "[sweep]\ngame = 2\n[grid]\n\"learner.gamma\" = []\n",
                "non-empty",
            ),
            ("[sweep]\ngame = 2\nepisodes = 0\n", "episodes"),
            // The limits train and reproduce have (these used to overflow an allocation).
            (
                "[sweep]\ngame = 2\nepisodes = 4611686018427387904\n",
                "episodes must be at most 1000000",
            ),
            (
                "[sweep]\ngame = 2\nvalidation_starts = 4611686018427387904\n",
                "validation_starts must be at most 1000",
            ),
            (
                "[sweep]\ngame = 2\ntrials = 10001\n",
                "trials must be at most 10000",
            ),
            (
                "[sweep]\ngame = 2\nsteps = 1000001\n",
                "steps must be at most 1000000",
            ),
            ("[sweep]\ngame = 7\n", "7"),
            ("[sweep]\ntable = 5\n", "5"),
            ("[sweep]\ngame = 2\nalgorithms = [\"sarsa\"]\n", "sarsa"),
            ("[sweep]\ngame = 2\nepisode = 3\n", "episode"),
            ("[sweep]\n", "table"),
            (
                "[sweep]\ngame = 2\n[grid]\n\"learner.gamma.x\" = [1]\n",
                "not a section",
            ),
        ] {
            let msg = req(text).resolve().unwrap_err().to_string();
            assert!(msg.contains(needle), "{text:?}: {msg}");
        }
    }

    #[test]
    fn resolved_grid_resolves_to_the_same_plan() {
        let plan = req("[sweep]\ntable = 2\ntrials = 2\n[[points]]\nlearner.gamma = 0.7\n[[points]]\n\"fis.delta_range\" = [-2.0, 2.0]\n")
            .resolve()
            .unwrap();
        let text = plan.resolved_toml();
        let again = req(&text).resolve().unwrap();
        assert_eq!(again, plan);
        assert_eq!(again.resolved_toml(), text);
        // The second point leaves gamma at the base's value, which is its column's value.
        assert_eq!(plan.points[1].params[0].value, serde_json::json!(0.8));
    }

    #[test]
    fn a_point_is_thread_count_independent_and_round_trips() {
        let plan = req("[sweep]\ngame = 1\nalgorithms = [\"qlfis\", \"rgfacl\"]\nepisodes = 2\nsteps = 40\ntrials = 3\nvalidation_starts = 2\n[grid]\n\"learner.gamma\" = [0.8, 0.9]\n")
            .resolve()
            .unwrap();
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let a = one.install(|| run_point(&plan, 1, &|| {})).unwrap();
        let b = run_point(&plan, 1, &|| {}).unwrap();
        assert_eq!(point_json(&a), point_json(&b));
        assert_eq!(a.rows.len(), 6);
        assert_eq!(a.rows[2].algorithm, "qlfis");
        assert_eq!(a.rows[2].trial_captures.len(), 3);
        let per_set = plan.eval_starts().len() + 2;
        assert_eq!(a.games.len(), per_set + 2 * 3 * per_set);
        let back = plan.parse_point(&point_json(&a), "test").unwrap();
        assert_eq!(back, a);
        assert!(matches!(
            run_point(&plan, 2, &|| {}),
            Err(SweepError::NoSuchPoint { .. })
        ));
    }

    #[test]
    fn a_cancelled_control_stops_the_sweep_and_keeps_finished_points() {
        let plan = req("[sweep]\ngame = 1\nalgorithms = [\"facl\"]\nepisodes = 3\nsteps = 40\ntrials = 2\nvalidation_starts = 1\n[grid]\n\"learner.gamma\" = [0.8, 0.9]\n")
            .resolve()
            .unwrap();
        let out = std::env::temp_dir().join(format!("pe-sim-sweep-cancel-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&out);
        let flag = std::sync::atomic::AtomicBool::new(true);
        let nothing = || {};
        let stop = crate::control::Control::new(&nothing).with_cancel(&flag);
        assert!(matches!(
            run_sweep(&plan, &out, false, &|| {}, &stop),
            Err(SweepError::Interrupted)
        ));
        assert!(!out.join("rows.json").exists());
        assert!(matches!(
            run_point(&plan, 0, &stop),
            Err(SweepError::Interrupted)
        ));
        // Resuming without the stop finishes it.
        let done = run_sweep(&plan, &out, true, &|| {}, &|| {}).unwrap();
        assert_eq!(done.points.len(), 2);
        std::fs::remove_dir_all(&out).unwrap();
    }

    #[test]
    fn every_grid_under_configs_sweeps_resolves() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/sweeps");
        let mut n = 0;
        for e in std::fs::read_dir(&dir).unwrap() {
            let path = e.unwrap().path();
            if path.extension().is_some_and(|x| x == "toml") {
                let plan = SweepRequest::from_file(&path).unwrap().resolve();
                assert!(plan.is_ok(), "{}: {}", path.display(), plan.unwrap_err());
                n += 1;
            }
        }
        assert!(n >= 2, "grids found: {n}");
    }

    #[test]
    fn a_base_file_is_read_relative_to_the_grid_and_points_override_it() {
        let dir = std::env::temp_dir().join(format!("pe-sim-sweep-base-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("sub")).unwrap();
        std::fs::write(dir.join("base.toml"), "[learner]\ngamma = 0.9\n").unwrap();
        let grid = dir.join("sub/grid.toml");
        std::fs::write(
            &grid,
            "[sweep]\ngame = 2\nbase = \"../base.toml\"\n[[points]]\n\"fis.sigma_floor\" = 0.3\n[[points]]\nlearner.gamma = 0.7\n",
        )
        .unwrap();
        let plan = SweepRequest::from_file(&grid).unwrap().resolve().unwrap();
        assert_eq!(plan.axes, ["fis.sigma_floor", "learner.gamma"]);
        assert_eq!(plan.points[0].config.learner.gamma, 0.9);
        assert_eq!(plan.points[0].config.fis.sigma_floor, 0.3);
        assert_eq!(plan.points[1].config.learner.gamma, 0.7);
        assert_eq!(plan.points[1].params[0].value, serde_json::json!(0.2));
        // The resolved grid carries the base in full: no file needed to read it back.
        let again = req(&plan.resolved_toml()).resolve().unwrap();
        assert_eq!(again.points, plan.points);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
