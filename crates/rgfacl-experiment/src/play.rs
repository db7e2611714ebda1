//! `play` and `eval`: one noise-free game, between two players named (fixed strategies or
//! `optimal`) or given (a learned actor, an optimal player already loaded), or with a saved
//! controller as the pursuer ([`EvalRequest`]).
//!
//! A request holds what the caller said, `None` for "the default"; `resolve` fills the
//! defaults, checks every value once, solves or reads an `optimal` player's grid, and returns
//! a [`PlayPlan`] that only `resolve` can make. The command line and the Python bindings parse
//! their arguments into a request and do nothing else, so both get the same defaults and the
//! same checks, in the same order.
//!
//! | field | default |
//! | --- | --- |
//! | game | 1 (`play`); the controller's game (`eval`) |
//! | pursuer | the game's (classical); `eval`: the controller's actor |
//! | evader | the config's `[evader] strategy`, else the game's evader strategy; `eval` in game 3: the controller's learned evader |
//! | evader start | the config's `game.evader` (x, y), (-10, -10) by default |
//! | steps | the game's episode length |
//! | optimal level | the config's `[evader] optimal_level`, level 0 by default |
//! | cache | `$RGFACL_CACHE_DIR`, else `$XDG_CACHE_HOME/rgfacl`, else `~/.cache/rgfacl`, then `optimal/` |
//!
//! An `optimal` player needs its game to start within its grid's domain: the start is checked
//! against the level before any grid is solved, and again on the loaded grid.

use std::path::{Path, PathBuf};

use pe_sim::config::{CheckedGameConfig, GameConfig};
use pe_sim::game::Side;
use pe_sim::paper::PaperGame;
use pe_sim::play::{PathRow, PlayResult};
use pe_value::{GridLevel, OptimalError, OptimalPlayer};
use serde::Serialize;

use crate::error::ExperimentError;
use crate::limits::{check_start, count_in, Sealed, MAX_STEPS};
use crate::policy::{evaluate, Policy};
use crate::records::Checkpoint;
use crate::run_config::RunConfig;
use crate::strategy_name::StrategyName;

/// `play`'s game when none is given.
pub const DEFAULT_PLAY_GAME: PaperGame = PaperGame::One;

/// Who steers one side in a request: a strategy by name (`optimal`: the optimal player on the
/// request's grid level, read from the cache or solved there first), or a policy already built
/// (a learned actor, an optimal player already loaded).
#[derive(Debug, Clone, PartialEq)]
pub enum Player {
    /// A fixed strategy or `optimal`, by name.
    Named(StrategyName),
    /// A policy built by the caller.
    Given(Policy),
}

impl From<StrategyName> for Player {
    fn from(n: StrategyName) -> Self {
        Player::Named(n)
    }
}

impl From<Policy> for Player {
    fn from(p: Policy) -> Self {
        Player::Given(p)
    }
}

/// A grid solved on first use while a request resolves: whose and at which level (for a
/// progress note).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Solving {
    /// The side whose optimal player needs the grid.
    pub side: Side,
    /// The grid level.
    pub level: GridLevel,
}

/// The progress of grids solved while a request resolves: called with what is solved, the
/// sweep count and the largest change of the last sweep; `false` stops the solve (an error;
/// nothing is cached).
pub type SolveProgress<'a> = &'a mut dyn FnMut(Solving, usize, f64) -> bool;

/// The settings of one noise-free game that `play` and `eval` share. `None` fields take the
/// defaults of the module table.
#[derive(Debug, Clone, Default)]
pub struct GameRun {
    /// The evader's start (m).
    pub evader_start: Option<(f64, f64)>,
    /// Most steps to play.
    pub steps: Option<usize>,
    /// The run configuration; its `game` section is the game played, its `evader` section the
    /// default evader and grid level.
    pub config: RunConfig,
    /// The grid level of `optimal` players.
    pub optimal_level: Option<GridLevel>,
    /// Where `optimal` players' grids are cached.
    pub cache_dir: Option<PathBuf>,
    /// Record the trajectory.
    pub record_path: bool,
}

/// What `play` plays: one noise-free game between two players. `None` fields take the
/// defaults of the module table.
#[derive(Debug, Clone, Default)]
pub struct PlayRequest {
    /// The paper's game: sets the default strategies and step limit.
    pub game: Option<PaperGame>,
    /// Who steers the pursuer.
    pub pursuer: Option<Player>,
    /// Who steers the evader.
    pub evader: Option<Player>,
    /// The start, the step limit, the configuration, the grids and the path.
    pub run: GameRun,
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
        Some(name) if game == PaperGame::Three => Err(OptimalError::Unsupported(format!(
            "evader.strategy = \"{}\" applies to games 1 and 2; in game 3 the evader is \
                 the game's own (classical in play, learned in eval); give the evader \
                 explicitly (--evader {}) or remove the [evader] strategy",
            name.name(),
            name.name()
        ))
        .into()),
        _ => Ok(()),
    }
}

/// `Ok` if an optimal policy of `side` covers the game of `cfg` from `start`.
pub(crate) fn check_optimal(
    side: Side,
    p: &Policy,
    cfg: &GameConfig,
    start: (f64, f64),
) -> Result<(), ExperimentError> {
    if let Policy::Optimal(o) = p {
        o.check_game(cfg, side)?;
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
        Policy::Strategy(s) => s.check_side(side).map_err(pe_sim::PlayError::from)?,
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
    /// Fill the defaults and check everything once; an `optimal` player's grid is read from
    /// the cache or solved there first, silently ([`PlayRequest::resolve_with`] tells its
    /// progress).
    pub fn resolve(self) -> Result<PlayPlan, ExperimentError> {
        self.resolve_with(&mut |_, _, _| true)
    }

    /// [`PlayRequest::resolve`], telling `progress` about every grid solved on first use.
    pub fn resolve_with(self, progress: SolveProgress<'_>) -> Result<PlayPlan, ExperimentError> {
        let game = self.game.unwrap_or(DEFAULT_PLAY_GAME);
        let run = self.run;
        if self.evader.is_none() {
            check_game3_evader(game, &run.config)?;
        }
        let pursuer = self
            .pursuer
            .unwrap_or(Player::Named(StrategyName::Fixed(game.pursuer_strategy())));
        let evader = match (self.evader, run.config.evader.strategy) {
            (Some(e), _) => e,
            (None, Some(name)) => Player::Named(name),
            (None, None) => Player::Named(StrategyName::Fixed(game.evader_strategy())),
        };
        let level = run.optimal_level.unwrap_or(run.config.evader.optimal_level);
        let (x, y) = check_start(
            "evader_start",
            run.evader_start
                .unwrap_or((run.config.game.evader.x, run.config.game.evader.y)),
        )?;
        // An optimal side's start is checked against its level before the grid is solved.
        let p = &run.config.game.pursuer;
        for (player, side) in [(&pursuer, Side::Pursuer), (&evader, Side::Evader)] {
            if *player == Player::Named(StrategyName::Optimal) {
                OptimalPlayer::level_covers(
                    level,
                    side,
                    rgfacl_math::hypot(x - p.x, y - p.y),
                    &format!("the evader start ({x}, {y})"),
                )?;
            }
        }
        let cfg = run.config.game.checked().map_err(pe_sim::PlayError::from)?;
        let dir = run.cache_dir.or_else(pe_value::store::default_dir);
        let mut policy = |player: Player, side: Side| -> Result<Policy, ExperimentError> {
            match player {
                Player::Given(p) => Ok(p),
                Player::Named(name) => Ok(Policy::from_name(
                    name,
                    side,
                    &cfg,
                    level,
                    dir.as_deref(),
                    &mut |k, r| progress(Solving { side, level }, k, r),
                )?),
            }
        };
        let pursuer = policy(pursuer, Side::Pursuer)?;
        let evader = policy(evader, Side::Evader)?;
        let start = (x, y);
        check_optimal(Side::Pursuer, &pursuer, &cfg, start)?;
        check_optimal(Side::Evader, &evader, &cfg, start)?;
        Ok(PlayPlan {
            game,
            pursuer: check_policy(Side::Pursuer, pursuer)?,
            evader: check_policy(Side::Evader, evader)?,
            evader_start: start,
            steps: count_in(
                "steps",
                run.steps.unwrap_or(game.episode_steps()),
                MAX_STEPS,
            )?,
            config: cfg,
            record_path: run.record_path,
            _sealed: Sealed,
        })
    }
}

/// What `eval` plays: one noise-free game with a saved controller's actor as the pursuer
/// (and, in game 3, its learned evader). `None` fields take the defaults of the module table.
#[derive(Debug, Clone, Default)]
pub struct EvalRequest {
    /// A saved controller: `controllers/<algo>_trial<NN>.json` of a run folder.
    pub controller: PathBuf,
    /// The game (default: the controller's).
    pub game: Option<PaperGame>,
    /// The evader instead of the game's (a name; `optimal` on the run's level).
    pub evader: Option<StrategyName>,
    /// The start, the step limit, the configuration, the grids and the path.
    pub run: GameRun,
}

impl EvalRequest {
    /// Read the controller, fill the defaults and check everything once (see
    /// [`PlayRequest::resolve`]).
    pub fn resolve(self) -> Result<PlayPlan, ExperimentError> {
        self.resolve_with(&mut |_, _, _| true)
    }

    /// [`EvalRequest::resolve`], telling `progress` about every grid solved on first use.
    pub fn resolve_with(self, progress: SolveProgress<'_>) -> Result<PlayPlan, ExperimentError> {
        if let (None, Some(game)) = (self.evader, self.game) {
            check_game3_evader(game, &self.run.config)?;
        }
        let c = Checkpoint::load(&self.controller)?;
        let game = self.game.unwrap_or(c.game);
        if self.evader.is_none() {
            check_game3_evader(game, &self.run.config)?;
        }
        let evader = match (
            game,
            &c.evader,
            self.evader.or(self.run.config.evader.strategy),
        ) {
            (_, _, Some(n)) => Player::Named(n),
            (PaperGame::Three, Some(e), None) => Player::Given(Policy::Learned(e.actor.clone())),
            (PaperGame::Three, None, None) => {
                return Err(ExperimentError::NoLearnedEvader {
                    path: self.controller,
                    game: c.game,
                })
            }
            (g, _, None) => Player::Named(StrategyName::Fixed(g.evader_strategy())),
        };
        PlayRequest {
            game: Some(game),
            pursuer: Some(Player::Given(Policy::Learned(c.pursuer.actor.clone()))),
            evader: Some(evader),
            run: self.run,
        }
        .resolve_with(progress)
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
    pub result: PlayResult,
}

impl PlayReport {
    fn of(plan: &PlayPlan, result: PlayResult) -> Self {
        PlayReport {
            game: plan.game,
            pursuer: plan.pursuer.name(),
            evader: plan.evader.name(),
            evader_start: [plan.evader_start.0, plan.evader_start.1],
            dt: plan.config.dt,
            max_steps: plan.steps,
            result,
        }
    }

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
/// one per step) rather than keeping them. The report's path is empty; `plan.record_path` is
/// ignored.
pub fn run_play_streaming(plan: &PlayPlan, on_row: impl FnMut(&PathRow)) -> PlayReport {
    let mut game = pe_sim::game::Game::new(&plan.config, plan.evader_start);
    let (mut p, mut e) = (plan.pursuer.clone(), plan.evader.clone());
    let result =
        pe_sim::play::play_controllers_streaming(&mut game, &mut p, &mut e, plan.steps, on_row);
    PlayReport::of(plan, result)
}

/// Play a checked request.
pub fn run_play(plan: &PlayPlan) -> PlayReport {
    let result = evaluate(
        &plan.config,
        &plan.pursuer,
        &plan.evader,
        plan.evader_start,
        plan.steps,
        plan.record_path,
    );
    PlayReport::of(plan, result)
}

/// Play `plan` and write its trajectory to the CSV file `path` row by row as it is made
/// (atomically: the file appears, whole, when the game is over), so memory stays constant
/// whatever the step count: what `play --path` and `eval --path` do.
pub fn run_play_to_csv(plan: &PlayPlan, path: &Path) -> Result<PlayReport, ExperimentError> {
    let mut report = None;
    pe_sim::output::write_atomic(path, |w| {
        let mut csv = csv::Writer::from_writer(w);
        let mut failed = None;
        let r = run_play_streaming(plan, |row| {
            if failed.is_none() {
                if let Err(e) = csv.serialize(row) {
                    failed = Some(e);
                }
            }
        });
        report = Some(r);
        if let Some(source) = failed {
            return Err(pe_sim::output::OutputError::Csv {
                path: path.to_path_buf(),
                source,
            });
        }
        csv.flush()
            .map_err(|source| pe_sim::output::OutputError::Io {
                path: path.to_path_buf(),
                source,
            })
    })?;
    report.ok_or(ExperimentError::Invalid {
        what: "play",
        expected: "a game played",
        found: "none".into(),
    })
}
