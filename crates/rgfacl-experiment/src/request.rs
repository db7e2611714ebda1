//! One request type per command, owning that command's defaults: [`PlayRequest`] (`rgfacl
//! play`, `rgfacl.play`), [`TrainRequest`] (`rgfacl train`, `rgfacl.train`) and
//! [`ReproduceRequest`] (`rgfacl reproduce`, `rgfacl.reproduce`).
//!
//! A request holds what the caller said, `None` for "the default"; `resolve` fills the
//! defaults, checks every value once and returns a plan ([`PlayPlan`], [`TrainPlan`],
//! [`ReproducePlan`]) that only `resolve` can make, so a runner never sees an unchecked value
//! and never checks one again. The command line and the Python bindings parse their arguments
//! into a request and do nothing else, so both have the same defaults by construction.
//!
//! | command | default |
//! | --- | --- |
//! | play | game 1; classical pursuer; the config's `[evader] strategy`, else the game's evader strategy; evader start = the config's `game.evader` (x, y), (-10, -10) by default; the game's episode length |
//! | train | RGFACL; game 2; 200 episodes; the game's episode length; 20 trials; seed 1; the game's paper starts |
//! | reproduce | the paper's episodes, steps and trials for each table and figure; seed 1 |
//!
//! Every command takes the same run configuration ([`RunConfig`], one TOML layout with
//! sections `game`, `learner`, `evader_learner`, `fis`, `starts`, `evader`); `play` uses its
//! `game` and `evader`. A policy `optimal` ([`Policy::Optimal`]) needs its game to start within
//! its grid's domain; `resolve` refuses a start beyond it.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use fuzzy_core::Algorithm;
use serde::Serialize;

use super::catalogue::{Experiment, FigureSpec, TableSpec};
use super::error::ExperimentError;
use crate::train::{CheckedRunConfig, Policy, RunConfig, TrainSpec};
use pe_sim::config::{CheckedGameConfig, GameConfig};
use pe_sim::game::Side;
use pe_sim::paper::PaperGame;
use pe_sim::play::PlayError;

/// The run seed when none is given.
pub const DEFAULT_SEED: u64 = 1;
/// `train`'s learner when none is given.
pub const DEFAULT_ALGORITHM: Algorithm = Algorithm::Rgfacl;
/// `train`'s game when none is given.
pub const DEFAULT_TRAIN_GAME: PaperGame = PaperGame::Two;
/// `play`'s game when none is given.
pub const DEFAULT_PLAY_GAME: PaperGame = PaperGame::One;
/// `train`'s episodes per trial when none is given.
pub const DEFAULT_EPISODES: usize = 200;
/// `train`'s trials when none is given (the paper's 20).
pub const DEFAULT_TRIALS: usize = 20;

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
struct Sealed;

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

// ---------------------------------------------------------------------------------------------
// play
// ---------------------------------------------------------------------------------------------

/// What `play` plays: one noise-free game between two policies (fixed strategies or learned
/// actors). `None` fields take the defaults of the module table.
#[derive(Debug, Clone, Default)]
pub struct PlayRequest {
    /// The paper's game: sets the default evader strategy and step limit.
    pub game: Option<PaperGame>,
    /// Who steers the pursuer.
    pub pursuer: Option<Policy>,
    /// Who steers the evader.
    pub evader: Option<Policy>,
    /// The evader's start (m).
    pub evader_start: Option<(f64, f64)>,
    /// Most steps to play.
    pub steps: Option<usize>,
    /// The run configuration; its `game` section is the game played.
    pub config: RunConfig,
    /// Record the trajectory.
    pub record_path: bool,
}

/// A checked [`PlayRequest`].
#[derive(Debug, Clone)]
pub struct PlayPlan {
    /// The game.
    pub game: PaperGame,
    /// The pursuer's policy.
    pub pursuer: Policy,
    /// The evader's policy.
    pub evader: Policy,
    /// The evader's start (m).
    pub evader_start: (f64, f64),
    /// Most steps.
    pub steps: usize,
    /// The game's constants.
    pub config: CheckedGameConfig,
    /// Record the trajectory.
    pub record_path: bool,
    _sealed: Sealed,
}

/// `Ok` unless `game` is 3 and the configuration names an evader strategy (`[evader]
/// strategy = ...`): that section is for games 1 and 2 (game 3's evader is classical in
/// `play`, learned in `train` and `eval`), as `train` says too. Checked by `play` and `eval`
/// before any grid is solved; an evader given explicitly (`--evader`) is not refused.
pub fn check_game3_evader(game: PaperGame, config: &RunConfig) -> Result<(), ExperimentError> {
    match config.evader.strategy {
        Some(name) if game == PaperGame::Three => {
            Err(pe_value::OptimalError::Unsupported(format!(
                "evader.strategy = \"{}\" applies to games 1 and 2; in game 3 the evader is \
                 the game's own (classical in play, learned in eval); give the evader \
                 explicitly (--evader {}) or remove the [evader] strategy",
                name.name(),
                name.name()
            ))
            .into())
        }
        _ => Ok(()),
    }
}

/// `Ok` if an optimal policy of `side` covers the game of `cfg` from `start`.
fn check_optimal(
    side: Side,
    p: &Policy,
    cfg: &GameConfig,
    start: (f64, f64),
) -> Result<(), ExperimentError> {
    if let Policy::Optimal(o) = p {
        o.check_game(cfg, side)
            .map_err(|message| pe_value::OptimalError::Grid { side, message })?;
        let pose =
            |r: &pe_sim::config::RobotConfig| pe_sim::dynamics::CarState::new(r.x, r.y, r.theta);
        let e = pe_sim::dynamics::CarState::new(start.0, start.1, cfg.evader.theta);
        o.check_start(
            side,
            &pose(&cfg.pursuer),
            &e,
            &format!("the evader start ({}, {})", start.0, start.1),
        )?;
    }
    Ok(())
}

fn check_policy(side: Side, p: Policy) -> Result<Policy, ExperimentError> {
    match &p {
        Policy::Strategy(s) => s.check_side(side).map_err(PlayError::from)?,
        Policy::Optimal(_) => {}
        Policy::Learned(f) => {
            if f.n_inputs() != 2 {
                return Err(ExperimentError::Invalid {
                    what: match side {
                        Side::Pursuer => "pursuer",
                        Side::Evader => "evader",
                    },
                    expected: "a Fis with 2 inputs (delta, delta_dot)",
                    found: format!("a Fis with {} inputs", f.n_inputs()),
                });
            }
        }
    }
    Ok(p)
}

impl PlayRequest {
    /// Fill the defaults and check everything once.
    pub fn resolve(self) -> Result<PlayPlan, ExperimentError> {
        let game = self.game.unwrap_or(DEFAULT_PLAY_GAME);
        if self.evader.is_none() {
            check_game3_evader(game, &self.config)?;
        }
        let cfg = self.config.game.checked().map_err(PlayError::from)?;
        let pursuer = self
            .pursuer
            .unwrap_or(Policy::Strategy(game.pursuer_strategy()));
        let evader = match (self.evader, self.config.evader.strategy) {
            (Some(e), _) => e,
            (None, Some(name)) => Policy::from_name(
                name,
                Side::Evader,
                &cfg,
                &self.config.evader.optimal_level,
                pe_value::store::default_dir().as_deref(),
                &mut |_, _| true,
            )?,
            (None, None) => Policy::Strategy(game.evader_strategy()),
        };
        let start = check_start(
            "evader_start",
            self.evader_start.unwrap_or((cfg.evader.x, cfg.evader.y)),
        )?;
        check_optimal(Side::Pursuer, &pursuer, &cfg, start)?;
        check_optimal(Side::Evader, &evader, &cfg, start)?;
        Ok(PlayPlan {
            game,
            pursuer: check_policy(Side::Pursuer, pursuer)?,
            evader: check_policy(Side::Evader, evader)?,
            evader_start: start,
            steps: count_in(
                "steps",
                self.steps.unwrap_or(game.episode_steps()),
                MAX_STEPS,
            )?,
            config: cfg,
            record_path: self.record_path,
            _sealed: Sealed,
        })
    }
}

/// What `play --json` prints: what was played, then the outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlayReport {
    /// The game, 1 to 3.
    pub game: PaperGame,
    /// The pursuer's strategy name, or `fis` for a learned actor.
    pub pursuer: String,
    /// The evader's strategy name, or `fis`.
    pub evader: String,
    /// The evader's start (m).
    pub evader_start: [f64; 2],
    /// Sampling time (s).
    pub dt: f64,
    /// Most steps.
    pub max_steps: usize,
    /// The outcome (the path is not part of the JSON).
    #[serde(flatten)]
    pub result: pe_sim::play::PlayResult,
}

fn policy_name(p: &Policy) -> String {
    p.name()
}

impl PlayReport {
    /// The outcome as one sentence.
    pub fn render_text(&self) -> String {
        let who = format!(
            "game {}: {} pursuer vs {} evader from ({}, {})",
            self.game, self.pursuer, self.evader, self.evader_start[0], self.evader_start[1]
        );
        let r = &self.result;
        match r.capture_time {
            Some(t) => format!(
                "{who}: captured at t = {t:.2} s ({} steps); min distance {:.4} m\n",
                r.steps, r.min_distance
            ),
            None => format!(
                "{who}: no capture in {} steps ({:.2} s); min distance {:.4} m, final distance {:.4} m\n",
                r.steps,
                r.steps as f64 * self.dt,
                r.min_distance,
                r.final_distance
            ),
        }
    }
}

/// Play a checked request, handing every path row to `on_row` as it is made (the start, then
/// one per step) rather than keeping them: what `play --path` streams to its CSV file. The
/// report's path is empty; `plan.record_path` is ignored.
pub fn run_play_streaming(
    plan: &PlayPlan,
    on_row: impl FnMut(&pe_sim::play::PathRow),
) -> PlayReport {
    let mut game = pe_sim::game::Game::new(&plan.config, plan.evader_start);
    let (mut p, mut e) = (plan.pursuer.clone(), plan.evader.clone());
    let result =
        pe_sim::play::play_controllers_streaming(&mut game, &mut p, &mut e, plan.steps, on_row);
    PlayReport {
        game: plan.game,
        pursuer: policy_name(&plan.pursuer),
        evader: policy_name(&plan.evader),
        evader_start: [plan.evader_start.0, plan.evader_start.1],
        dt: plan.config.dt,
        max_steps: plan.steps,
        result,
    }
}

/// Play a checked request.
pub fn run_play(plan: &PlayPlan) -> PlayReport {
    let result = crate::train::evaluate(
        &plan.config,
        &plan.pursuer,
        &plan.evader,
        plan.evader_start,
        plan.steps,
        plan.record_path,
    );
    PlayReport {
        game: plan.game,
        pursuer: policy_name(&plan.pursuer),
        evader: policy_name(&plan.evader),
        evader_start: [plan.evader_start.0, plan.evader_start.1],
        dt: plan.config.dt,
        max_steps: plan.steps,
        result,
    }
}

// ---------------------------------------------------------------------------------------------
// train
// ---------------------------------------------------------------------------------------------

/// What `train` runs: one learner on one game, `trials` independent trials, each trained
/// pursuer evaluated (noise-free) from every evaluation start. `None` fields take the
/// defaults of the module table.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TrainRequest {
    /// The learner.
    pub algorithm: Option<Algorithm>,
    /// The game (game 3: the learned pursuer is evaluated against the learned evader).
    pub game: Option<PaperGame>,
    /// Episodes per trial.
    pub episodes: Option<usize>,
    /// Steps per episode, and the evaluation game's limit.
    pub steps: Option<usize>,
    /// Independent trials.
    pub trials: Option<usize>,
    /// The run seed.
    pub seed: Option<u64>,
    /// Evader starts of the evaluation games.
    pub eval_starts: Option<Vec<(f64, f64)>>,
    /// The run configuration.
    pub config: RunConfig,
}

/// A checked [`TrainRequest`].
#[derive(Debug, Clone, PartialEq)]
pub struct TrainPlan {
    /// What each trial trains.
    pub spec: TrainSpec,
    /// Independent trials.
    pub trials: usize,
    /// The run seed.
    pub seed: u64,
    /// Evader starts of the evaluation games.
    pub eval_starts: Vec<(f64, f64)>,
    _sealed: Sealed,
}

impl TrainRequest {
    /// Fill the defaults and check everything once. A configured optimal evader
    /// (`[evader] strategy = "optimal"`) has its grid read from the default cache or solved
    /// there first, silently; [`TrainRequest::resolve_with`] shows progress.
    pub fn resolve(self) -> Result<TrainPlan, ExperimentError> {
        self.resolve_with(pe_value::store::default_dir().as_deref(), &mut |_, _| true)
    }

    /// [`TrainRequest::resolve`] with the optimal evader's grid cached in `dir` and `progress`
    /// told each sweep while it solves (as in [`pe_value::OptimalPlayer::load`]).
    pub fn resolve_with(
        self,
        dir: Option<&Path>,
        progress: &mut dyn FnMut(usize, f64) -> bool,
    ) -> Result<TrainPlan, ExperimentError> {
        let algorithm = self.algorithm.unwrap_or(DEFAULT_ALGORITHM);
        let game = self.game.unwrap_or(DEFAULT_TRAIN_GAME);
        let episodes = count_in(
            "episodes",
            self.episodes.unwrap_or(DEFAULT_EPISODES),
            MAX_EPISODES,
        )?;
        let steps = count_in(
            "steps",
            self.steps.unwrap_or(game.episode_steps()),
            MAX_STEPS,
        )?;
        let trials = count_in("trials", self.trials.unwrap_or(DEFAULT_TRIALS), MAX_TRIALS)?;
        let eval_starts = self
            .eval_starts
            .unwrap_or_else(|| game.evaluation_starts().to_vec());
        if eval_starts.is_empty() {
            return Err(ExperimentError::Invalid {
                what: "eval_starts",
                expected: "at least one start",
                found: "none".into(),
            });
        }
        at_most("eval_starts", eval_starts.len(), MAX_EVAL_STARTS)?;
        for &s in &eval_starts {
            check_start("eval_starts", s)?;
        }
        let config = self.config.checked()?;
        if config.evader.strategy == Some(crate::strategy_name::StrategyName::Optimal)
            && game != PaperGame::Three
        {
            // The starts are checked against the level before its grid is solved.
            let p = &config.game.pursuer;
            for &(x, y) in &eval_starts {
                pe_value::OptimalPlayer::level_covers(
                    &config.evader.optimal_level,
                    Side::Evader,
                    rgfacl_math::hypot(x - p.x, y - p.y),
                    &format!("the evaluation start ({x}, {y})"),
                )?;
            }
        }
        let spec = TrainSpec::checked(algorithm, game, episodes, steps, config)
            .with_configured_evader(dir, progress)?;
        let cfg = &spec.config().game;
        for &s in &eval_starts {
            check_optimal(Side::Evader, &spec.evader_policy(), cfg, s)?;
        }
        Ok(TrainPlan {
            spec,
            trials,
            seed: self.seed.unwrap_or(DEFAULT_SEED),
            eval_starts,
            _sealed: Sealed,
        })
    }
}

impl TrainPlan {
    /// Episodes trained over all trials (for a progress bar).
    pub fn total_episodes(&self) -> u64 {
        (self.trials as u64).saturating_mul(self.spec.episodes() as u64)
    }

    /// The default output folder, cleanrl style: `runs/game2__rgfacl__seed7`.
    pub fn default_out(&self) -> PathBuf {
        Path::new("runs").join(format!(
            "game{}__{}__seed{}",
            self.spec.game(),
            self.spec.algorithm(),
            self.seed
        ))
    }

    /// The command that reruns this plan (with `--config config.toml` appended by the folder).
    pub fn rerun(&self) -> String {
        let s = &self.spec;
        let mut rerun = format!(
            "rgfacl train --algo {} --game {} --episodes {} --steps {} --trials {} --seed {}",
            s.algorithm(),
            s.game(),
            s.episodes(),
            s.steps(),
            self.trials,
            self.seed
        );
        for (x, y) in &self.eval_starts {
            let _ = write!(rerun, " --eval-start={x},{y}");
        }
        rerun
    }
}

// ---------------------------------------------------------------------------------------------
// reproduce
// ---------------------------------------------------------------------------------------------

/// Which of the paper's results to reproduce.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reproduce {
    /// One of Tables 2-4.
    Table(u8),
    /// One of Figures 4-9.
    Figure(u8),
    /// Tables 2-4 and Figures 4-9, plus `REPORT.md`.
    All,
}

/// What `reproduce` runs: the paper's settings for each table and figure, with optional
/// overrides (trials; episodes and steps for quick checks only).
#[derive(Debug, Clone, PartialEq)]
pub struct ReproduceRequest {
    /// Which results.
    pub what: Reproduce,
    /// The run seed.
    pub seed: Option<u64>,
    /// Trials per learner instead of the paper's (tables: 20; figures: 1).
    pub trials: Option<usize>,
    /// Episodes per trial instead of the paper's.
    pub episodes: Option<usize>,
    /// Steps per episode instead of the paper's.
    pub steps: Option<usize>,
    /// The run configuration.
    pub config: RunConfig,
}

impl ReproduceRequest {
    /// The paper's settings for `what`, seed 1, the default configuration.
    pub fn new(what: Reproduce) -> Self {
        ReproduceRequest {
            what,
            seed: None,
            trials: None,
            episodes: None,
            steps: None,
            config: RunConfig::default(),
        }
    }

    /// Check everything once.
    pub fn resolve(self) -> Result<ReproducePlan, ExperimentError> {
        let experiments = match self.what {
            Reproduce::Table(n) => vec![Experiment::Table(TableSpec::get(n)?)],
            Reproduce::Figure(n) => vec![Experiment::Figure(FigureSpec::get(n)?)],
            Reproduce::All => Experiment::all(),
        };
        for (what, v, limit) in [
            ("trials", self.trials, MAX_TRIALS),
            ("episodes", self.episodes, MAX_EPISODES),
            ("steps", self.steps, MAX_STEPS),
        ] {
            if let Some(v) = v {
                count_in(what, v, limit)?;
            }
        }
        let config = self.config.checked()?;
        if let Some(name) = config.evader.strategy {
            return Err(pe_value::OptimalError::Unsupported(format!(
                "reproduce plays the paper's evaders; [evader] strategy = {name:?} is for train \
                 (remove the [evader] section)"
            ))
            .into());
        }
        Ok(ReproducePlan {
            what: self.what,
            experiments,
            opts: RunOptions {
                seed: self.seed.unwrap_or(DEFAULT_SEED),
                trials: self.trials,
                episodes: self.episodes,
                steps: self.steps,
                config,
                _sealed: Sealed,
            },
        })
    }
}

/// Settings shared by the experiments of one `reproduce` run: seed, configuration, and the
/// overrides of the paper's trials, episodes and steps. Checked: made by
/// [`ReproduceRequest::resolve`] only.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// The run seed; trial `k` is seeded from `(seed, k)`.
    pub seed: u64,
    /// Trials per learner instead of the paper's.
    pub trials: Option<usize>,
    /// Episodes per trial instead of the paper's.
    pub episodes: Option<usize>,
    /// Steps per episode instead of the paper's.
    pub steps: Option<usize>,
    /// The run configuration, checked.
    pub config: CheckedRunConfig,
    _sealed: Sealed,
}

impl RunOptions {
    /// `(episodes, steps, trials)` with the overrides applied to the given defaults.
    pub fn resolve(&self, episodes: usize, steps: usize, trials: usize) -> (usize, usize, usize) {
        (
            self.episodes.unwrap_or(episodes),
            self.steps.unwrap_or(steps),
            self.trials.unwrap_or(trials),
        )
    }

    /// The overrides as command-line flags, for the rerun line of `config.toml`.
    pub(crate) fn override_flags(&self) -> String {
        let mut s = String::new();
        if let Some(e) = self.episodes {
            let _ = write!(s, " --episodes {e}");
        }
        if let Some(st) = self.steps {
            let _ = write!(s, " --steps {st}");
        }
        s
    }
}

/// A checked [`ReproduceRequest`].
#[derive(Debug, Clone, PartialEq)]
pub struct ReproducePlan {
    /// Which results were asked for.
    pub what: Reproduce,
    /// The experiments, tables first.
    pub experiments: Vec<Experiment>,
    /// Seed, overrides and configuration.
    pub opts: RunOptions,
}

impl ReproducePlan {
    /// Episodes trained over the whole run (for a progress bar).
    pub fn total_episodes(&self) -> u64 {
        self.experiments
            .iter()
            .map(|e| e.total_episodes(&self.opts))
            .sum()
    }

    /// The default output folder: `runs/table3`, `runs/figure6`, or `runs/paper` for all.
    pub fn default_out(&self) -> PathBuf {
        match (self.what, self.experiments.first()) {
            (Reproduce::All, _) | (_, None) => PathBuf::from("runs/paper"),
            (_, Some(e)) => Path::new("runs").join(e.name()),
        }
    }
}
