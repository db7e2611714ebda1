//! `rgfacl play` and `rgfacl eval`: one noise-free game, between named strategies or with a
//! saved controller as the pursuer. The flags go into [`PlayRequest`] and [`EvalRequest`],
//! which own every default and check.

use anyhow::Result;
use clap::Args;
use pe_sim::game::Side;
use pe_sim::paper::PaperGame;
use pe_sim::play::parse_point;
use pe_value::GridLevel;
use rgfacl_experiment::run_config::RunConfig;
use rgfacl_experiment::strategy_name::StrategyName;
use rgfacl_experiment::{
    run_play, run_play_to_csv, EvalRequest, GameRun, PlayPlan, PlayReport, PlayRequest, Solving,
};
use std::path::{Path, PathBuf};

use crate::common::{game_parser, parse_count, print_out, strategy_parser, Common};
use crate::value::first_use_progress;

#[derive(Debug, Args)]
pub struct PlayArgs {
    /// The paper's game: 1 = simple evader (600 steps), 2 = intelligent evader (3000 steps),
    /// 3 = both classical (3000 steps) [default: 1].
    #[arg(long, value_parser = game_parser())]
    game: Option<PaperGame>,

    /// The pursuer's strategy; optimal: lookahead on the game's upper-value grid
    /// (--optimal-level) [default: classical].
    #[arg(long, value_parser = strategy_parser())]
    pursuer: Option<StrategyName>,

    /// The evader's strategy; optimal: lookahead on the game's lower-value grid
    /// (--optimal-level) [default: the config's evader.strategy, else simple in game 1,
    /// intelligent in game 2, classical in game 3].
    #[arg(long, value_parser = strategy_parser())]
    evader: Option<StrategyName>,

    #[command(flatten)]
    game_run: GameRunArgs,

    #[command(flatten)]
    common: Common,
}

/// The flags of one noise-free game that `play` and `eval` share.
#[derive(Debug, Args)]
struct GameRunArgs {
    /// The evader's start, e.g. `--evader-start=-5,9` [default: the config's game.evader x, y,
    /// (-10, -10) unless changed].
    #[arg(long, value_name = "X,Y", value_parser = parse_point, allow_hyphen_values = true)]
    evader_start: Option<(f64, f64)>,

    /// Maximum number of steps [default: the game's episode length, 600 or 3000].
    #[arg(long, value_name = "N", value_parser = parse_count)]
    steps: Option<usize>,

    /// Write the trajectory (t, x_p, y_p, theta_p, x_e, y_e, theta_e, d) to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    path: Option<PathBuf>,

    /// The optimal players' grid: 0 (coarse, 18 m), 1, 2, or ci (a 3 m test grid); solved on
    /// first use, then cached [default: the config's evader.optimal_level, 0].
    #[arg(long, value_name = "L")]
    optimal_level: Option<GridLevel>,

    /// Where the optimal players' grids are cached, used as given [default: as `rgfacl value`].
    #[arg(long, value_name = "DIR")]
    cache: Option<PathBuf>,
}

impl GameRunArgs {
    /// The library's settings of the game, with the run configuration `config`.
    fn into_run(self, config: RunConfig) -> GameRun {
        GameRun {
            evader_start: self.evader_start,
            steps: self.steps,
            config,
            optimal_level: self.optimal_level,
            cache_dir: self.cache,
            record_path: self.path.is_some(),
        }
    }
}

/// One note per grid solved on first use (the pursuer's and the evader's may both be), then a
/// spinner; nothing with `quiet`.
fn solve_notes(quiet: bool) -> impl FnMut(Solving, usize, f64) -> bool {
    type Note = Box<dyn FnMut(usize, f64) -> bool>;
    let mut current: Option<(Side, Note)> = None;
    move |s: Solving, sweep, residual| match &mut current {
        Some((side, note)) if *side == s.side => note(sweep, residual),
        _ => {
            let mut note: Note = Box::new(first_use_progress(
                quiet,
                &format!("optimal {}", s.side),
                s.level.name(),
            ));
            let go = note(sweep, residual);
            current = Some((s.side, note));
            go
        }
    }
}

pub fn run_play_cmd(args: PlayArgs) -> Result<()> {
    let path = args.game_run.path.clone();
    let req = PlayRequest {
        game: args.game,
        pursuer: args.pursuer.map(Into::into),
        evader: args.evader.map(Into::into),
        run: args.game_run.into_run(args.common.run_config()?),
    };
    let plan = req.resolve_with(&mut solve_notes(args.common.quiet))?;
    play_and_print(&plan, path.as_deref(), args.common.json)
}

/// Play `plan` (streaming its path to `path`, if given) and print the report.
fn play_and_print(plan: &PlayPlan, path: Option<&Path>, json: bool) -> Result<()> {
    let report: PlayReport = match path {
        Some(p) => run_play_to_csv(plan, p)?,
        None => run_play(plan),
    };
    print_out(json, &report, || report.render_text())
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct EvalArgs {
    /// A saved controller: `controllers/<algo>_trial<NN>.json` of a run folder.
    #[arg(long, value_name = "FILE.json")]
    controller: PathBuf,

    /// The game: 1 (simple evader), 2 (intelligent evader) or 3 (the controller's own learned
    /// evader, game-3 controllers only) [default: the controller's game].
    #[arg(long, value_parser = game_parser())]
    game: Option<PaperGame>,

    /// The evader instead of the game's: a fixed strategy, or optimal (lookahead on the game's
    /// lower-value grid, --optimal-level) [default: the config's evader.strategy, else the
    /// game's evader].
    #[arg(long, value_parser = strategy_parser())]
    evader: Option<StrategyName>,

    #[command(flatten)]
    game_run: GameRunArgs,

    #[command(flatten)]
    common: Common,
}

pub fn run_eval_cmd(args: EvalArgs) -> Result<()> {
    let path = args.game_run.path.clone();
    let req = EvalRequest {
        controller: args.controller,
        game: args.game,
        evader: args.evader,
        run: args.game_run.into_run(args.common.run_config()?),
    };
    let plan = req.resolve_with(&mut solve_notes(args.common.quiet))?;
    play_and_print(&plan, path.as_deref(), args.common.json)
}
