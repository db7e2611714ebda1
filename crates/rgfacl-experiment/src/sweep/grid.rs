//! The grid file of `rgfacl sweep`: what each point runs (`[sweep]`), the base configuration
//! (`[base]` or `base = FILE`), and the points (`[grid]`, the full product of dotted keys, or
//! `[[points]]`, listed). A [`SweepRequest`] is resolved once into a [`SweepPlan`]: every
//! point's [`RunConfig`] is built by writing the point's dotted keys into the base
//! configuration as TOML and reading it back with the configuration's own serde rules (unknown
//! keys are errors), then checked with [`RunConfig::validate`], so a bad key or value anywhere
//! in the grid is an error before anything runs.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use fuzzy_core::Algorithm;
use serde::Deserialize;

use pe_value::GridLevel;

use super::rows::Param;
use super::SweepError;
use crate::catalogue::TableSpec;
use crate::error::ExperimentError;
use crate::limits::{count_in, DEFAULT_SEED, MAX_EPISODES, MAX_EVAL_STARTS, MAX_STEPS, MAX_TRIALS};
use crate::run_config::{CheckedRunConfig, RunConfig};
use crate::train::{DEFAULT_EPISODES, DEFAULT_TRIALS};
use pe_sim::paper::PaperGame;
use pe_sim::toml_text::describe_error;

/// Validation starts per point when the grid does not say (the historical search used 12).
pub const DEFAULT_VALIDATION_STARTS: usize = 12;
/// The most points one grid may have (a typo guard: 10^5 points is days of work).
pub const MAX_POINTS: usize = 100_000;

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
    optimal_level: Option<String>,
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
        let text = pe_sim::config::read_config_file(path).map_err(|e| SweepError::Grid {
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
    pub config: CheckedRunConfig,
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
    /// Validation starts per point ([`validation_starts`](crate::trial::validation_starts)).
    pub validation_starts: usize,
    /// The grid level (`0`, `1`, `2`, `ci`) of the optimal pursuer whose capture time from
    /// each start is the denominator of the rows' `ratio_to_optimal`; `None`: no ratio (the
    /// column is empty). Games 1 and 2 only; every start is within the level's domain.
    pub optimal_level: Option<GridLevel>,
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

/// Flatten nested tables into dotted keys; every non-table value is a leaf, and so is a table
/// that names its `kind` (a schedule such as `{ kind = "constant", value = 0.3 }`, which
/// replaces the base's schedule whole, whatever the base's kind).
fn flatten(prefix: &str, t: &toml::Table, out: &mut Vec<(String, toml::Value)>) {
    for (k, v) in t {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            toml::Value::Table(inner) if !inner.contains_key("kind") => flatten(&key, inner, out),
            _ => out.push((key, v.clone())),
        }
    }
}

/// What is wrong with a sweep's point or with the plan as a whole, before anything runs.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
enum PlanError {
    /// A parameter name with an empty part.
    #[error("`{key}` is not a dotted key (an empty part)")]
    EmptyPart {
        /// the parameter name
        key: String,
    },
    /// A parameter name whose prefix is a value of the configuration.
    #[error("`{key}`: `{section}` is a value, not a section")]
    NotASection {
        /// the parameter name
        key: String,
        /// the prefix that is a value
        section: String,
    },
    /// A scoring start beyond the optimal pursuer's grid.
    #[error("the grid covers distances up to {r_max} m, but point {point}'s start ({x:.3}, {y:.3}) is {d:.3} m from the pursuer; use a level that covers it (0, 1 and 2 cover 18 m)")]
    OutsideGrid {
        /// the grid's largest distance (m)
        r_max: f64,
        /// which point
        point: usize,
        /// the start's x
        x: f64,
        /// the start's y
        y: f64,
        /// its distance from the pursuer (m)
        d: f64,
    },
}

/// Set `key` (dotted) to `value` in `table`, making missing sections.
fn set_dotted(table: &mut toml::Table, key: &str, value: toml::Value) -> Result<(), PlanError> {
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.trim().is_empty()) {
        return Err(PlanError::EmptyPart {
            key: key.to_string(),
        });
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
                return Err(PlanError::NotASection {
                    key: key.to_string(),
                    section: parts[..=i].join("."),
                })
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
    /// point's configuration, in that order (each step below names what it checks).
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
        let target = target_of(&s, &location)?;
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
            Some(names) => algorithms_of(names, &location)?,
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
        // At least one: a point's validation rows of no games would say nothing.
        let validation_starts = count_in(
            "validation_starts",
            s.validation_starts.unwrap_or(DEFAULT_VALIDATION_STARTS),
            MAX_EVAL_STARTS,
        )?;
        let optimal_level = optimal_level_of(s.optimal_level, &target, &location)?;
        let base_cfg = base_config(s.base, file.base, self.origin.as_deref(), &location)?;
        let base = config_table(&base_cfg)?;
        let overrides = point_overrides(file.grid, file.points, &location)?;
        let axes = axes_of(&overrides);
        let points = overrides
            .into_iter()
            .enumerate()
            .map(|(index, o)| point(index, o, &base, &axes))
            .collect::<Result<Vec<_>, _>>()?;
        let plan = SweepPlan {
            target,
            algorithms,
            episodes,
            steps,
            trials,
            seed,
            validation_starts,
            optimal_level,
            axes,
            points,
            base,
        };
        if let Some(level) = optimal_level {
            plan.check_optimal_domain(level.spec().resolution.r_max)
                .map_err(|m| {
                    grid_err(
                        &location,
                        format!("[sweep] optimal_level = {:?}: {m}", level.name()),
                    )
                })?;
        }
        Ok(plan)
    }
}

/// What each point runs: `table = 2|3|4` or `game = 1|2|3`, exactly one.
fn target_of(s: &SweepSection, location: &str) -> Result<SweepTarget, SweepError> {
    match (s.table, s.game) {
        (Some(_), Some(_)) => Err(grid_err(
            location,
            "[sweep] sets both `table` and `game`: give one",
        )),
        (Some(n), None) => Ok(SweepTarget::Table(TableSpec::get(n)?)),
        (None, Some(g)) => Ok(SweepTarget::Game(
            PaperGame::from_number(g).map_err(ExperimentError::from)?,
        )),
        (None, None) => Err(grid_err(
            location,
            "[sweep] must say what each point runs: `table = 2|3|4` or `game = 1|2|3`",
        )),
    }
}

/// `[sweep] algorithms`: known names, none twice, at least one.
fn algorithms_of(names: Vec<String>, location: &str) -> Result<Vec<Algorithm>, SweepError> {
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    for n in names {
        let a: Algorithm = n
            .parse()
            .map_err(|e| grid_err(location, format!("[sweep] algorithms: {e}")))?;
        if !seen.insert(a.name()) {
            return Err(grid_err(
                location,
                format!("[sweep] algorithms lists `{n}` twice"),
            ));
        }
        out.push(a);
    }
    if out.is_empty() {
        return Err(grid_err(location, "[sweep] algorithms is empty"));
    }
    Ok(out)
}

/// `[sweep] optimal_level`: a level, and games 1 and 2 only (game 3's evader learns).
fn optimal_level_of(
    level: Option<String>,
    target: &SweepTarget,
    location: &str,
) -> Result<Option<GridLevel>, SweepError> {
    let Some(level) = level else {
        return Ok(None);
    };
    let level: GridLevel = level
        .parse()
        .map_err(|e| grid_err(location, format!("[sweep] optimal_level: {e}")))?;
    if target_game(target) == PaperGame::Three {
        return Err(grid_err(
            location,
            "[sweep] optimal_level: game 3's evader learns, so there is no optimal \
             pursuer's time to compare with; use it with games 1 and 2 (tables 2-4)",
        ));
    }
    Ok(Some(level))
}

/// The base configuration: `[sweep] base = FILE` (relative to the grid file), a `[base]`
/// section, or the defaults; not both.
fn base_config(
    file: Option<String>,
    section: Option<toml::Table>,
    origin: Option<&Path>,
    location: &str,
) -> Result<RunConfig, SweepError> {
    match (file, section) {
        (Some(_), Some(_)) => Err(grid_err(
            location,
            "both `[sweep] base = FILE` and a `[base]` section: give one",
        )),
        (Some(p), None) => {
            let dir = origin.and_then(Path::parent).unwrap_or(Path::new(""));
            RunConfig::from_toml_file(&dir.join(p))
                .map_err(|e| grid_err(location, format!("base: {e}")))
        }
        (None, Some(t)) => {
            let cfg: RunConfig = toml::Value::Table(t)
                .try_into()
                .map_err(|e| grid_err(location, format!("[base]: {e}")))?;
            cfg.validate()
                .map_err(|e| grid_err(location, format!("[base]: {e}")))?;
            Ok(cfg)
        }
        (None, None) => Ok(RunConfig::default()),
    }
}

/// Every point's overrides, in index order: the full product of `[grid]`'s lists (the last
/// axis varies fastest), or the `[[points]]` as listed, or one point of no overrides.
fn point_overrides(
    grid: Option<toml::Table>,
    listed: Option<Vec<toml::Table>>,
    location: &str,
) -> Result<Vec<Vec<(String, toml::Value)>>, SweepError> {
    match (grid, listed) {
        (Some(_), Some(_)) => Err(grid_err(
            location,
            "both `[grid]` and `[[points]]`: give one",
        )),
        (Some(g), None) => {
            let mut axes = Vec::new();
            flatten("", &g, &mut axes);
            let mut lists = Vec::new();
            for (k, v) in axes {
                match v {
                    toml::Value::Array(a) if !a.is_empty() => lists.push((k, a)),
                    _ => {
                        return Err(grid_err(
                            location,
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
                        location,
                        format!("[grid] has more than {MAX_POINTS} points"),
                    )
                })?;
            Ok((0..total)
                .map(|mut i| {
                    let mut o = vec![(String::new(), toml::Value::Boolean(false)); lists.len()];
                    for (j, (k, a)) in lists.iter().enumerate().rev() {
                        o[j] = (k.clone(), a[i % a.len()].clone());
                        i /= a.len();
                    }
                    o
                })
                .collect())
        }
        (None, Some(ps)) => {
            if ps.is_empty() || ps.len() > MAX_POINTS {
                return Err(grid_err(
                    location,
                    format!("[[points]] must list 1 to {MAX_POINTS} points"),
                ));
            }
            Ok(ps
                .iter()
                .map(|p| {
                    let mut o = Vec::new();
                    flatten("", p, &mut o);
                    o
                })
                .collect())
        }
        (None, None) => Ok(vec![Vec::new()]),
    }
}

/// Every dotted key a point sets, in order of first appearance.
fn axes_of(overrides: &[Vec<(String, toml::Value)>]) -> Vec<String> {
    let mut axes: Vec<String> = Vec::new();
    for o in overrides {
        for (k, _) in o {
            if !axes.contains(k) {
                axes.push(k.clone());
            }
        }
    }
    axes
}

/// Point `index`: the base with its overrides, checked as a run configuration (the paper's
/// evaders only), with its parameters read back from the resolved configuration.
fn point(
    index: usize,
    o: Vec<(String, toml::Value)>,
    base: &toml::Table,
    axes: &[String],
) -> Result<SweepPoint, SweepError> {
    let fail = |message: String| SweepError::Point {
        index,
        params: describe_overrides(&o),
        message,
    };
    let mut t = base.clone();
    for (k, v) in &o {
        set_dotted(&mut t, k, v.clone()).map_err(|e| fail(e.to_string()))?;
    }
    let config: RunConfig = toml::Value::Table(t)
        .try_into()
        .map_err(|e: toml::de::Error| fail(pe_sim::toml_text::one_line(e.message())))?;
    let config = config.checked().map_err(|e| fail(e.to_string()))?;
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
    Ok(SweepPoint {
        overrides: o,
        config,
        params,
    })
}

/// The game a target plays.
fn target_game(t: &SweepTarget) -> PaperGame {
    match t {
        SweepTarget::Table(t) => t.game,
        SweepTarget::Game(g) => *g,
    }
}

impl SweepPlan {
    /// `Ok` if every scoring start of every point (evaluation and validation) is within the
    /// domain (`r_max`) of the optimal pursuer's grid, checked before any grid is solved.
    fn check_optimal_domain(&self, r_max: f64) -> Result<(), PlanError> {
        for (i, p) in self.points.iter().enumerate() {
            let (px, py) = (p.config.game.pursuer.x, p.config.game.pursuer.y);
            for (x, y) in self.scoring_starts(i) {
                let d = rgfacl_math::hypot(x - px, y - py);
                if d > r_max {
                    return Err(PlanError::OutsideGrid {
                        r_max,
                        point: i,
                        x,
                        y,
                        d,
                    });
                }
            }
        }
        Ok(())
    }

    /// Point `index`'s scoring starts: the evaluation starts, then its validation starts.
    pub fn scoring_starts(&self, index: usize) -> Vec<(f64, f64)> {
        let mut s = self.eval_starts().to_vec();
        s.extend(crate::trial::validation_starts(
            &self.points[index].config,
            self.validation_starts,
        ));
        s
    }
}

impl SweepPlan {
    /// The game every point plays.
    pub fn game(&self) -> PaperGame {
        target_game(&self.target)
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
        if let Some(level) = &self.optimal_level {
            sweep.insert(
                "optimal_level".into(),
                toml::Value::String(level.to_string()),
            );
        }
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
    fn full_product_last_axis_fastest_and_dotted_keys_reach_the_config() {
        let plan = req("[sweep]\ngame = 1\n[grid]\n\"learner.gamma\" = [0.8, 0.9]\nlearner.sigma_n.value = [0.5, 1.0, 1.5]\n")
            .resolve()
            .unwrap();
        assert_eq!(plan.len(), 6);
        assert_eq!(plan.axes, ["learner.gamma", "learner.sigma_n.value"]);
        assert_eq!(plan.points[1].config.learner.gamma, 0.8);
        assert_eq!(plan.points[3].config.learner.gamma, 0.9);
        match plan.points[2].config.learner.sigma_n {
            fuzzy_core::Schedule::Constant { value } => assert_eq!(value, 1.5),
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
            // Rows of no games would say nothing (issue #27).
            (
                "[sweep]\ngame = 2\nvalidation_starts = 0\n",
                "validation_starts must be a whole number >= 1",
            ),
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
    fn a_listed_point_replaces_a_schedule_of_another_kind_whole() {
        let plan = req("[sweep]\ngame = 2\n[[points]]\n\"learner.sigma_n\" = { kind = \"constant\", value = 0.3 }\n[[points]]\n\"learner.sigma_n\" = { kind = \"exponential\", start = 1.5, decay = 0.998, min = 1.0, hold = 0 }\n[[points]]\nlearner.sigma_n.value = 0.4\n")
            .resolve()
            .unwrap();
        assert_eq!(plan.axes, ["learner.sigma_n", "learner.sigma_n.value"]);
        assert_eq!(
            plan.points[0].config.learner.sigma_n,
            fuzzy_core::Schedule::Constant { value: 0.3 }
        );
        match plan.points[1].config.learner.sigma_n {
            fuzzy_core::Schedule::Exponential { start, min, .. } => {
                assert_eq!((start, min), (1.5, 1.0))
            }
            ref other => panic!("{other:?}"),
        }
        // A field alone sets that field of the base's schedule.
        assert_eq!(
            plan.points[2].config.learner.sigma_n,
            fuzzy_core::Schedule::Constant { value: 0.4 }
        );
        let again = req(&plan.resolved_toml()).resolve().unwrap();
        assert_eq!(again.points, plan.points);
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
        assert_eq!(
            plan.points[1].params[0].value,
            serde_json::json!(fuzzy_core::LearnerConfig::default().gamma)
        );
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
